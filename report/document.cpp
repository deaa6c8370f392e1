#include "syncopt/report/document.hpp"

#include <sstream>

#include "syncopt/report/html.hpp"

namespace syncopt::report {

Block heading(Spans text, std::string id) {
  Block b;
  b.kind = Block::Kind::Heading;
  b.spans = std::move(text);
  b.id = std::move(id);
  return b;
}
Block paragraph(Spans text, std::string css, std::string id) {
  Block b;
  b.spans = std::move(text);
  b.css = std::move(css);
  b.id = std::move(id);
  return b;
}
Block bullets(std::vector<Spans> items, std::string css) {
  Block b;
  b.kind = Block::Kind::Bullets;
  b.items = std::move(items);
  b.css = std::move(css);
  return b;
}
Block table(std::vector<Cell> header, std::vector<std::vector<Cell>> rows) {
  Block b;
  b.kind = Block::Kind::Table;
  b.header = std::move(header);
  b.rows = std::move(rows);
  return b;
}
Block definitions(std::vector<std::vector<Cell>> rows, std::string css) {
  Block b;
  b.kind = Block::Kind::Definitions;
  b.rows = std::move(rows);
  b.css = std::move(css);
  return b;
}
Block figure(int number, std::string svg, std::string svg_file, Spans caption) {
  Block b;
  b.kind = Block::Kind::Figure;
  b.figure_number = number;
  b.svg = std::move(svg);
  b.svg_file = std::move(svg_file);
  b.spans = std::move(caption);
  return b;
}
Block code_block(std::vector<std::string> lines) {
  Block b;
  b.kind = Block::Kind::Code;
  b.lines = std::move(lines);
  return b;
}

namespace {

// Markdown --------------------------------------------------------------------------------------

std::string md_spans(const Spans& spans, bool in_table) {
  std::string out;
  for (const Span& s : spans) {
    const std::string t = in_table ? md_cell(s.text) : s.text;
    switch (s.style) {
      case Span::Style::Plain: out += t; break;
      case Span::Style::Code: out += "`" + t + "`"; break;
      case Span::Style::Bold: out += "**" + t + "**"; break;
      case Span::Style::Link: out += "[" + t + "](" + s.href + ")"; break;
    }
  }
  return out;
}

void md_row(std::ostringstream& os, const std::vector<Cell>& cells) {
  os << "|";
  for (const Cell& c : cells) os << " " << md_spans(c.text, true) << " |";
  os << "\n";
}

void md_table(std::ostringstream& os, const std::vector<Cell>& header, const std::vector<std::vector<Cell>>& rows) {
  md_row(os, header);
  os << "|";
  for (std::size_t i = 0; i < header.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& r : rows) md_row(os, r);
  os << "\n";
}

void md_block(std::ostringstream& os, const Block& b) {
  switch (b.kind) {
    case Block::Kind::Heading: os << "### " << md_spans(b.spans, false) << "\n\n"; break;
    case Block::Kind::Paragraph: os << (b.css == "warning" ? "> " : "") << md_spans(b.spans, false) << "\n\n"; break;
    case Block::Kind::Bullets:
      for (const Spans& item : b.items) os << "- " << md_spans(item, false) << "\n";
      os << "\n";
      break;
    case Block::Kind::Table: md_table(os, b.header, b.rows); break;
    case Block::Kind::Definitions: md_table(os, {text_cell(""), text_cell("")}, b.rows); break;
    case Block::Kind::Figure:
      os << "![Figure " << b.figure_number << "](" << b.svg_file << ")\n\n**Figure " << b.figure_number << ".** "
         << md_spans(b.spans, false) << "\n\n";
      break;
    case Block::Kind::Code:
      os << "```\n";
      for (const std::string& l : b.lines) os << l << "\n";
      os << "```\n\n";
      break;
  }
}

// HTML ------------------------------------------------------------------------------------------

std::string attributes(const std::string& id, const std::string& css) {
  return (id.empty() ? "" : " id=\"" + html_escape(id) + "\"") + (css.empty() ? "" : " class=\"" + html_escape(css) + "\"");
}

std::string html_spans(const Spans& spans) {
  std::string out;
  for (const Span& s : spans) {
    const std::string t = html_escape(s.text);
    switch (s.style) {
      case Span::Style::Plain: out += t; break;
      case Span::Style::Code: out += "<code>" + t + "</code>"; break;
      case Span::Style::Bold: out += "<b>" + t + "</b>"; break;
      case Span::Style::Link: out += "<a href=\"" + html_escape(s.href) + "\">" + t + "</a>"; break;
    }
  }
  return out;
}

std::string cell_class(const Cell& c) {
  switch (c.tone) {
    case Tone::Ok: return "ok";
    case Tone::Tight: return "tight";
    case Tone::Bad: return "bad";
    case Tone::None: break;
  }
  return c.left ? "l" : "";
}

void html_block(std::ostringstream& os, const Block& b) {
  switch (b.kind) {
    case Block::Kind::Heading: os << "<h3" << attributes(b.id, b.css) << ">" << html_spans(b.spans) << "</h3>\n"; break;
    case Block::Kind::Paragraph: os << "<p" << attributes(b.id, b.css) << ">" << html_spans(b.spans) << "</p>\n"; break;
    case Block::Kind::Bullets:
      os << "<ul" << attributes(b.id, b.css) << ">\n";
      for (const Spans& item : b.items) os << "<li>" << html_spans(item) << "</li>\n";
      os << "</ul>\n";
      break;
    case Block::Kind::Table:
      os << "<table" << attributes(b.id, b.css) << "><tr>";
      for (const Cell& c : b.header) os << "<th" << attributes("", cell_class(c)) << ">" << html_spans(c.text) << "</th>";
      os << "</tr>\n";
      for (const auto& row : b.rows) {
        os << "<tr>";
        for (const Cell& c : row) os << "<td" << attributes("", cell_class(c)) << ">" << html_spans(c.text) << "</td>";
        os << "</tr>\n";
      }
      os << "</table>\n";
      break;
    case Block::Kind::Definitions:
      os << "<dl" << attributes(b.id, b.css) << ">";
      for (const auto& row : b.rows)
        os << "<dt>" << (row.empty() ? "" : html_spans(row[0].text)) << "</dt><dd>" << (row.size() < 2 ? "" : html_spans(row[1].text)) << "</dd>";
      os << "</dl>\n";
      break;
    case Block::Kind::Figure:
      os << "<figure" << attributes("figure-" + std::to_string(b.figure_number), b.css) << ">" << inline_svg(b.svg, b.figure_number) << "<figcaption><b>Figure "
         << b.figure_number << ".</b> " << html_spans(b.spans) << "</figcaption></figure>\n";
      break;
    case Block::Kind::Code:
      os << "<pre>";
      for (const std::string& l : b.lines) os << html_escape(l) << "\n";
      os << "</pre>\n";
      break;
  }
}

} // namespace

std::string to_markdown(const Document& d) {
  std::ostringstream os;
  for (const Section& s : d.sections) {
    // An explicit anchor: the contents' links resolve whatever a renderer makes of the heading.
    if (!s.id.empty()) os << "<a id=\"" << html_escape(s.id) << "\"></a>\n\n";
    os << (s.level == 1 ? "# " : "## ") << md_spans(s.title, false) << "\n\n";
    for (const Block& b : s.blocks) md_block(os, b);
  }
  std::string out = os.str();
  while (out.size() >= 2 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
  return out;
}

std::string to_html(const Document& d) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
     << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" << html_escape(d.title) << "</title>\n<style>"
     << d.style << "</style></head><body>\n";
  for (const Section& s : d.sections) {
    os << "<section" << attributes(s.id, s.css) << ">";
    if (s.level == 1) os << "\n<h1>" << html_spans(s.title) << "</h1>\n";
    else os << "<h2" << (s.page_break ? "" : " style=\"break-before:auto\"") << ">" << html_spans(s.title) << "</h2>\n";
    for (const Block& b : s.blocks) html_block(os, b);
    os << "</section>\n";
  }
  os << "</body></html>\n";
  return os.str();
}

namespace {
constexpr const char* kStyle = R"css(
body{font-family:"DejaVu Sans",Arial,sans-serif;margin:2em auto;max-width:1100px;color:#111;line-height:1.35}
h1{margin:0 0 .3em 0;font-size:1.6em}h2{border-bottom:2px solid #444;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:.8em 0;max-width:100%;display:block;overflow-x:auto}td,th{border:1px solid #999;padding:3px 7px;text-align:right;vertical-align:top}
td{overflow-wrap:break-word}
ul.toc{columns:2;margin:.3em 0}
th{background:#eee}td.l,th.l{text-align:left}
td.ok{background:#bfe5bf}td.tight{background:#f8e1a0}td.bad{background:#f4b6b6;font-weight:bold}
.banner{border:3px solid;padding:.8em 1.2em;margin:1em 0;border-radius:4px}
.banner.pass{border-color:#1a6b1a;background:#e6f4e6}.banner.fail{border-color:#c00000;background:#fdeaea}
.banner .verdict{font-size:1.35em;font-weight:bold;margin:.2em 0}
.warning{border-left:6px solid #d08000;background:#fff4dc;padding:.5em 1em;margin:1em 0}
figure{margin:1.2em 0;break-inside:avoid;page-break-inside:avoid}figure svg{max-width:100%;height:auto;display:block}
figcaption{font-size:.92em;color:#222;margin-top:.3em}figcaption b{color:#000}
pre{font-size:.8em;background:#f6f6f6;padding:.6em;overflow-x:auto}
dl.prov{display:grid;grid-template-columns:max-content 1fr;gap:.1em 1em}dl.prov dt{font-weight:bold}dl.prov dd{margin:0;font-family:monospace;word-break:break-all}
@media print{
  @page{size:A4;margin:14mm 12mm}
  body{margin:0;max-width:none;font-size:9.5pt}
  *{-webkit-print-color-adjust:exact;print-color-adjust:exact}
  h2{break-before:page;page-break-before:always}
  h2,h3{break-after:avoid;page-break-after:avoid}
  table{font-size:8.5pt;display:table}
  table,figure,.banner{break-inside:avoid;page-break-inside:avoid}
  figure svg{max-height:112mm;width:auto;max-width:100%}figure.tall svg{max-height:235mm}
  pre{white-space:pre-wrap}
}
)css";
} // namespace

std::string_view report_stylesheet() { return kStyle; }

} // namespace syncopt::report
