#include "syncopt/report/html.hpp"

#include <vector>

namespace syncopt::report {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else if (ch == '"') out += "&quot;";
    else out += ch;
  }
  return out;
}

std::string inline_svg(const std::string& svg, int figure) {
  const auto start = svg.find("<svg");
  if (start == std::string::npos) return "";
  std::string out = svg.substr(start);
  std::vector<std::string> ids;
  for (const char* open : {"id=\"", "id='"}) {
    const char close = open[3];
    for (std::size_t at = out.find(open); at != std::string::npos; at = out.find(open, at + 4)) {
      const std::size_t end = out.find(close, at + 4);
      if (end != std::string::npos) ids.push_back(out.substr(at + 4, end - at - 4));
    }
  }
  const std::string prefix = "f" + std::to_string(figure) + "-";
  auto replace_all = [&out](const std::string& from, const std::string& to) {
    for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size())) out.replace(at, from.size(), to);
  };
  for (const std::string& id : ids) {
    for (const char* q : {"\"", "'"}) {
      replace_all(std::string("id=") + q + id + q, std::string("id=") + q + prefix + id + q);
      replace_all("#" + id + q, "#" + prefix + id + q);
    }
    replace_all("#" + id + ")", "#" + prefix + id + ")");
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

} // namespace syncopt::report
