#pragma once
// Where a gnuplot SVG puts its text and its plot areas, to test what a person sees: a title or a
// label running off the page, a legend over the data. A text's width is estimated from its length
// (0.6 of the font size a character: DejaVu Sans, the sans font the figures ask for, averages
// about 0.55); plot areas are the closed black borders gnuplot draws outside any plot's group.

#include <cstdio>
#include <string>
#include <vector>

#include "syncopt/tests/support/svg_series.hpp"

namespace syncopt::test {

struct SvgBox {
  double left = 0, top = 0, right = 0, bottom = 0;
  bool overlaps(const SvgBox& o) const { return left < o.right && o.left < right && top < o.bottom && o.top < bottom; }
};

struct SvgText {
  std::string text;
  double x = 0, y = 0, size = 12;
  std::string anchor = "start";
  bool rotated = false;
  bool key_entry = false; ///< inside a plot's group: its legend text
  /// The estimated box around the text as drawn (horizontal text; a rotated one: its line along y).
  SvgBox box() const {
    const double w = 0.6 * size * static_cast<double>(text.size());
    if (rotated) return {x - size, y - w / 2, x, y + w / 2};
    const double left = anchor == "middle" ? x - w / 2 : anchor == "end" ? x - w : x;
    return {left, y - size, left + w, y + 0.25 * size};
  }
};

struct SvgLayout {
  double width = 0, height = 0;
  std::vector<SvgText> texts;
  std::vector<SvgBox> plot_areas;
};

namespace svg_detail {

inline std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(name + "=\"");
  if (at == std::string::npos) return "";
  const std::size_t start = at + name.size() + 2;
  return tag.substr(start, tag.find('"', start) - start);
}

// The text between <text> and </text>, tags removed, entities counted as one character.
inline std::string plain_text(const std::string& inner) {
  std::string out;
  for (std::size_t i = 0; i < inner.size(); ++i) {
    if (inner[i] == '<') {
      i = inner.find('>', i);
      if (i == std::string::npos) break;
      continue;
    }
    if (inner[i] == '&') {
      const std::size_t semi = inner.find(';', i);
      if (semi != std::string::npos && semi - i < 8) {
        out += '?';
        i = semi;
        continue;
      }
    }
    out += inner[i];
  }
  return out;
}

} // namespace svg_detail

inline SvgLayout svg_layout(const std::string& svg) {
  SvgLayout layout;
  if (const std::size_t vb = svg.find("viewBox=\""); vb != std::string::npos)
    std::sscanf(svg.c_str() + vb + 9, "0 0 %lf %lf", &layout.width, &layout.height);
  // The spans of the plots' groups: text inside one is a legend entry.
  std::vector<std::pair<std::size_t, std::size_t>> plots;
  const std::string open = "<g id=\"gnuplot_plot_";
  for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1))
    plots.push_back({at, svg_detail::group_end(svg, at + 2)});
  const auto in_plot = [&plots](std::size_t at) {
    for (const auto& [from, to] : plots)
      if (at > from && at < to) return true;
    return false;
  };
  for (std::size_t at = svg.find("<g transform=\"translate("); at != std::string::npos; at = svg.find("<g transform=\"translate(", at + 1)) {
    const std::string tag = svg.substr(at, svg.find('>', at) - at);
    const std::size_t text_open = svg.find("<text", at), group_close = svg.find("</g>", at);
    if (text_open == std::string::npos || text_open > group_close) continue;
    const std::size_t inner = svg.find('>', text_open) + 1;
    SvgText t;
    t.text = svg_detail::plain_text(svg.substr(inner, svg.find("</text>", inner) - inner));
    std::sscanf(tag.c_str() + tag.find("translate(") + 10, "%lf,%lf", &t.x, &t.y);
    t.rotated = tag.find("rotate(") != std::string::npos;
    if (const std::string size = svg_detail::attribute(tag, "font-size"); !size.empty()) t.size = std::stod(size);
    if (const std::string anchor = svg_detail::attribute(tag, "text-anchor"); !anchor.empty()) t.anchor = anchor;
    t.key_entry = in_plot(at);
    if (!t.text.empty() && t.text.find_first_not_of(' ') != std::string::npos) layout.texts.push_back(t);
  }
  // Closed axis-parallel rectangles stroked black outside the plots' groups: the borders.
  for (std::size_t at = svg.find("<path stroke='black'"); at != std::string::npos; at = svg.find("<path stroke='black'", at + 1)) {
    if (in_plot(at)) continue;
    const std::size_t d = svg.find("d='", at);
    const std::string path = svg.substr(d + 3, svg.find('\'', d + 3) - d - 3);
    if (path.find('Z') == std::string::npos) continue;
    double x[5], y[5];
    if (std::sscanf(path.c_str(), "M%lf,%lf L%lf,%lf L%lf,%lf L%lf,%lf L%lf,%lf", &x[0], &y[0], &x[1], &y[1], &x[2], &y[2], &x[3], &y[3], &x[4], &y[4]) != 10)
      continue;
    SvgBox b{x[0], y[0], x[0], y[0]};
    for (int i = 1; i < 5; ++i) {
      b.left = std::min(b.left, x[i]);
      b.right = std::max(b.right, x[i]);
      b.top = std::min(b.top, y[i]);
      b.bottom = std::max(b.bottom, y[i]);
    }
    if (b.right - b.left > 20 && b.bottom - b.top > 20) layout.plot_areas.push_back(b);
  }
  return layout;
}

} // namespace syncopt::test
