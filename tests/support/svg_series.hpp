#pragma once
// What a gnuplot SVG draws, series by series, read the way a person looks at the figure: for each
// plot its legend text, whether its legend sample is a visible line, and how much of it is drawn
// (continuous polylines and their segments, point markers). gnuplot writes each plot as
// <g id="gnuplot_plot_N"> holding its key entry and its paths.

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace syncopt::test {

struct SvgSeries {
  std::string title;           ///< the legend text; empty for a plot without one
  std::string stroke;          ///< the first stroke colour, "rgb(r,g,b)" or "#rrggbb"
  bool visible_stroke = false; ///< not white and not near-white on a white page
  bool key_sample = false;     ///< a horizontal legend line before the data
  int subpaths = 0;            ///< continuous polylines of the data (the key sample not counted)
  int longest_subpath = 0;     ///< segments of the longest of them
  int points = 0;              ///< point markers
};

namespace svg_detail {

inline bool near_white(int r, int g, int b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b > 0.85 * 255; }

// "rgb(31,119,180)" or "#1f77b4": visible on white?
inline bool visible(const std::string& colour) {
  int r = 0, g = 0, b = 0;
  unsigned hr = 0, hg = 0, hb = 0;
  if (std::sscanf(colour.c_str(), "rgb(%d,%d,%d)", &r, &g, &b) == 3) return !near_white(r, g, b);
  if (std::sscanf(colour.c_str(), "#%2x%2x%2x", &hr, &hg, &hb) == 3) return !near_white(int(hr), int(hg), int(hb));
  return colour == "black" || colour == "currentColor";
}

inline std::string squeeze(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

// From `at` (just inside a <g>) to the end of its matching </g>.
inline std::size_t group_end(const std::string& svg, std::size_t at) {
  std::size_t pos = at;
  int depth = 1;
  while (depth > 0) {
    const std::size_t next_open = svg.find("<g", pos), next_close = svg.find("</g>", pos);
    if (next_close == std::string::npos) return svg.size();
    if (next_open != std::string::npos && next_open < next_close) {
      ++depth;
      pos = next_open + 2;
    } else {
      --depth;
      pos = next_close + 4;
    }
  }
  return pos;
}

} // namespace svg_detail

inline std::vector<SvgSeries> svg_series(const std::string& svg) {
  std::vector<SvgSeries> out;
  const std::string open = "<g id=\"gnuplot_plot_";
  for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    const std::string group = svg.substr(at, svg_detail::group_end(svg, at + 2) - at);
    SvgSeries s;
    if (const auto t = group.find("<text>"); t != std::string::npos) s.title = group.substr(t + 6, group.find("</text>", t) - t - 6);
    for (std::size_t u = group.find("<use"); u != std::string::npos; u = group.find("<use", u + 1)) ++s.points;
    bool first_subpath = true;
    for (std::size_t p = group.find("<path"); p != std::string::npos; p = group.find("<path", p + 1)) {
      const std::string tag = group.substr(p, group.find('>', p) - p);
      if (const auto st = tag.find("stroke='"); st != std::string::npos && s.stroke.empty())
        s.stroke = svg_detail::squeeze(tag.substr(st + 8, tag.find('\'', st + 8) - st - 8));
      const auto d = tag.find("d='");
      if (d == std::string::npos) continue;
      const std::string path = tag.substr(d + 3, tag.find('\'', d + 3) - d - 3);
      // Subpaths "M x,y L x,y L ..."; the first of a titled plot is its legend sample.
      std::vector<std::vector<std::pair<double, double>>> polylines;
      for (std::size_t i = 0; i < path.size(); ++i) {
        const char c = path[i];
        if (c != 'M' && c != 'L') continue;
        double x = 0, y = 0;
        if (std::sscanf(path.c_str() + i + 1, "%lf,%lf", &x, &y) != 2) continue;
        if (c == 'M' || polylines.empty()) polylines.emplace_back();
        polylines.back().push_back({x, y});
      }
      for (const auto& line : polylines) {
        const bool sample = first_subpath && !s.title.empty() && line.size() == 2 && line[0].second == line[1].second;
        first_subpath = false;
        if (sample) {
          s.key_sample = true;
          continue;
        }
        ++s.subpaths;
        s.longest_subpath = std::max(s.longest_subpath, static_cast<int>(line.size()) - 1);
      }
    }
    s.visible_stroke = svg_detail::visible(s.stroke);
    out.push_back(s);
  }
  return out;
}

inline const SvgSeries* series_titled(const std::vector<SvgSeries>& all, const std::string& title) {
  for (const auto& s : all)
    if (s.title == title) return &s;
  return nullptr;
}

} // namespace syncopt::test
