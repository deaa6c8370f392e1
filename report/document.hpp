#pragma once
// A report as a document: sections of paragraphs, lists, tables, figures and code, built once and
// rendered to Markdown and to HTML, so the two renderings say the same thing. Text is plain in
// the document; each renderer escapes it for its format.

#include <string>
#include <string_view>
#include <vector>

namespace syncopt::report {

/// A run of text: plain, code, bold, or a link (href).
struct Span {
  enum class Style { Plain, Code, Bold, Link };
  Style style = Style::Plain;
  std::string text;
  std::string href; ///< Link only
};
using Spans = std::vector<Span>;
inline Span plain(std::string t) { return {Span::Style::Plain, std::move(t), {}}; }
inline Span code(std::string t) { return {Span::Style::Code, std::move(t), {}}; }
inline Span bold(std::string t) { return {Span::Style::Bold, std::move(t), {}}; }
inline Span link(std::string t, std::string href) { return {Span::Style::Link, std::move(t), std::move(href)}; }

/// How a cell is coloured: a margin met with room, tight, or failed (the HTML's classes ok, tight, bad).
enum class Tone { None, Ok, Tight, Bad };

/// A margin's tone, one rule for every output that colours margins (the report, the comparison
/// page, the workbook): violated below 0, tight within 10 % of its limit, else ok.
inline Tone margin_tone(double margin) { return margin < 0 ? Tone::Bad : margin < 0.10 ? Tone::Tight : Tone::Ok; }

/// A table cell: numbers right-aligned, text `left`; `tone` colours it.
struct Cell {
  Spans text;
  bool left = false;
  Tone tone = Tone::None;
};
inline Cell number_cell(std::string t, Tone tone = Tone::None) { return {{plain(std::move(t))}, false, tone}; }
inline Cell text_cell(Spans t) { return {std::move(t), true, {}}; }
inline Cell text_cell(std::string t) { return {{plain(std::move(t))}, true, {}}; }

struct Block {
  enum class Kind {
    Heading,     ///< a sub-heading (spans)
    Paragraph,   ///< spans; css "warning" is a call-out (a block quote in Markdown)
    Bullets,     ///< items
    Table,       ///< header, rows
    Definitions, ///< rows of two cells: term, definition
    Figure,      ///< number, svg, svg_file, caption
    Code,        ///< lines, verbatim
  };
  Kind kind = Kind::Paragraph;
  std::string id, css; ///< HTML attributes (empty: none)
  Spans spans;
  std::vector<Spans> items;
  std::vector<Cell> header;
  std::vector<std::vector<Cell>> rows;
  int figure_number = 0;
  std::string svg, svg_file;
  std::vector<std::string> lines;
};

Block heading(Spans text, std::string id = {});
Block paragraph(Spans text, std::string css = {}, std::string id = {});
Block bullets(std::vector<Spans> items, std::string css = {});
Block table(std::vector<Cell> header, std::vector<std::vector<Cell>> rows);
Block definitions(std::vector<std::vector<Cell>> rows, std::string css = {});
Block figure(int number, std::string svg, std::string svg_file, Spans caption);
Block code_block(std::vector<std::string> lines);

struct Section {
  std::string id, css;
  int level = 2;           ///< 1: the title; 2: a section
  Spans title;
  bool page_break = true;  ///< printed on a new page (level 2)
  std::vector<Block> blocks;
};

struct Document {
  std::string title; ///< the HTML page's title
  std::string style; ///< its stylesheet
  std::vector<Section> sections;
};

/// The stylesheet of every report syncopt writes (screen and A4 print).
std::string_view report_stylesheet();

std::string to_markdown(const Document& d);
/// A self-contained page: figures inline (inline_svg), the stylesheet in the head.
std::string to_html(const Document& d);

} // namespace syncopt::report
