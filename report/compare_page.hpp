#pragma once
// `check --compare A B --out DIR`'s page (issue 40 item 3): the two designs side by side in the
// report's style, HTML and Markdown from one document. Per gear: both verdicts and engagement
// times, every margin in both with the difference, the inputs that differ, the two design shifts
// overlaid in one scope figure (A solid, B dashed), both drag maps' lines, and A's design window
// with both designs marked. It renders commands::CompareResult and the windows it is given;
// the only thing it computes is the traced simulation its scope figure draws (as the report's).

#include <string>
#include <vector>

#include "syncopt/commands/compare.hpp"
#include "syncopt/design/window.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

struct ComparePage {
  std::string markdown;
  std::string html;
  std::vector<Figure> figures; ///< fig01_gear4_engagement.svg and .png, ... (the files the page links)
};

/// `windows`: one per compared gear (A's, B's design marked as `compared`), or none.
ComparePage compare_page(const commands::CompareResult& r, const std::vector<design::DesignWindow>& windows);

} // namespace syncopt::report
