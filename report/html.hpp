#pragma once
// Text for the report's HTML and markdown: escaping, and gnuplot's SVG made fit to inline.

#include <string>

namespace syncopt::report {

/// `s` as HTML text or attribute value.
std::string html_escape(const std::string& s);

/// A markdown table cell: a bare '|' would end it.
std::string md_cell(const std::string& s);

/// An SVG file's <svg> element, to inline in HTML. gnuplot names the same elements in every SVG
/// (gnuplot_canvas, gpPt0, ...): each figure's ids, and the references to them, get the prefix
/// "f<figure>-", so a page has no duplicate ids and no figure picks up another's markers.
std::string inline_svg(const std::string& svg, int figure);

} // namespace syncopt::report
