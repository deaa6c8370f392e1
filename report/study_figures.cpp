#include "report/study_figures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace syncopt::report {

std::vector<Figure> study_figures(const study::StudySummary& s, const study::StudyPlan& plan) {
  const std::size_t keys = plan.keys.size();
  std::ostringstream data;
  data.precision(10);
  // index 0: the time histogram; 1: the CDF; 2 .. 2+keys-1: each key's bins; then the scatter.
  for (const study::Bin& b : s.time_histogram) data << b.x * 1e3 << " " << b.count << "\n";
  data << "\n\n";
  for (const auto& [t, p] : s.time_cdf) data << t * 1e3 << " " << p << "\n";
  data << "\n\n";
  for (const auto& bins : s.failure_by_key) {
    for (const study::Bin& b : bins) data << b.x << " " << b.y * 100 << " " << b.interval.low * 100 << " " << b.interval.high * 100 << "\n";
    data << "\n\n";
  }
  for (const auto& row : s.scatter) {
    for (double v : row) data << v << " ";
    data << "\n";
  }
  const std::string title = "gear " + std::to_string(plan.gear) + ", " + std::to_string(s.samples) + " samples";
  std::vector<std::string> outputs;
  std::string script;
  for (const std::string ext : {"svg", "png"}) {
    const std::string term = ext == "svg" ? "svg size 1000,450 dynamic noenhanced" : "pngcairo size 1000,450 noenhanced";
    outputs.push_back("engagement_time." + ext);
    script += "set terminal " + term + "\nset output 'engagement_time." + ext + "'\nset grid\n"
              "set multiplot layout 1,2 title " + gnuplot_quote("Engagement time of the engaged shifts, " + title) + "\n";
    if (!s.time_histogram.empty()) {
      script += "set xlabel 'total engagement time [ms]'\nset ylabel 'samples'\nset style fill solid 0.6\nset boxwidth 0.9 relative\n"
                "plot 'study.dat' index 0 using 1:2 with boxes lc rgb '#3060a0' title 'samples per bin'\n"
                "set ylabel 'fraction at or below'\nset yrange [0:1]\n"
                "plot 'study.dat' index 1 using 1:2 with lines lw 2 lc rgb '#3060a0' title 'cumulative distribution'\nset yrange [*:*]\n";
    } else {
      script += "set label 1 'no sample engaged' at screen 0.5,0.5 center\nunset border\nunset tics\nplot 1/0 notitle\nunset label 1\nset border\nset tics\n";
    }
    script += "unset multiplot\n";

    const int cols = static_cast<int>(std::min<std::size_t>(3, keys)), rows = static_cast<int>((keys + 2) / 3);
    outputs.push_back("failure_by_key." + ext);
    const std::string size = ext == "svg" ? "svg size " + std::to_string(360 * cols) + "," + std::to_string(320 * rows + 40) + " dynamic noenhanced"
                                          : "pngcairo size " + std::to_string(360 * cols) + "," + std::to_string(320 * rows + 40) + " noenhanced";
    script += "set terminal " + size + "\nset output 'failure_by_key." + ext + "'\nset grid\nset multiplot layout " + std::to_string(rows) + "," +
              std::to_string(cols) + " title " + gnuplot_quote("Failed fraction against each sampled key (95 % Wilson intervals), " + title) +
              "\nset ylabel 'failed [%]'\nset yrange [0:*]\nset xtics rotate by -30\nset key opaque box\n";
    for (std::size_t i = 0; i < keys; ++i)
      script += "set xlabel " + gnuplot_quote(plan.keys[i].key) + "\nplot 'study.dat' index " + std::to_string(2 + i) +
                " using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#b03030' title 'failed'\n";
    script += "unset multiplot\nset yrange [*:*]\n";  // the scatter keeps the rotated tics and opaque key

    if (keys >= 2) {
      // The keys that drive failure most (the summary's order), each pair once.
      std::vector<std::size_t> top;
      for (const auto& k : s.influences)
        for (std::size_t i = 0; i < keys && top.size() < 3; ++i)
          if (plan.keys[i].key == k.key) top.push_back(i);
      std::vector<std::pair<std::size_t, std::size_t>> pairs;
      for (std::size_t a = 0; a < top.size(); ++a)
        for (std::size_t b = a + 1; b < top.size(); ++b) pairs.push_back({top[a], top[b]});
      const bool any_engaged = std::any_of(s.scatter.begin(), s.scatter.end(), [](const std::vector<double>& r) { return r.back() > 0; });
      const bool any_failed = std::any_of(s.scatter.begin(), s.scatter.end(), [](const std::vector<double>& r) { return r.back() == 0; });
      const std::string flag = std::to_string(keys + 1);
      outputs.push_back("scatter_matrix." + ext);
      const std::string w = std::to_string(360 * pairs.size()), h = "400";
      script += "set terminal " + std::string(ext == "svg" ? "svg size " + w + "," + h + " dynamic noenhanced" : "pngcairo size " + w + "," + h + " noenhanced") +
                "\nset output 'scatter_matrix." + ext + "'\nset grid\nset multiplot layout 1," + std::to_string(pairs.size()) + " title " +
                gnuplot_quote("The keys that drive failure most, first " + std::to_string(s.scatter.size()) + " samples: engaged and failed") + "\n";
      for (const auto& [a, b] : pairs) {
        const std::string xa = std::to_string(a + 1), yb = std::to_string(b + 1);
        script += "set xlabel " + gnuplot_quote(plan.keys[a].key) + "\nset ylabel " + gnuplot_quote(plan.keys[b].key) + "\nplot ";
        std::string series;
        if (any_engaged)
          series += "'study.dat' index " + std::to_string(2 + keys) + " using " + xa + ":($" + flag + " > 0 ? $" + yb +
                    " : 1/0) with points pt 7 ps 0.4 lc rgb '#30a050' title 'engaged'";
        if (any_failed)
          series += std::string(series.empty() ? "" : ", ") + "'study.dat' index " + std::to_string(2 + keys) + " using " + xa + ":($" + flag +
                    " == 0 ? $" + yb + " : 1/0) with points pt 7 ps 0.6 lc rgb '#c03030' title 'failed'";
        script += series + "\n";
      }
      script += "unset multiplot\n";
    }
  }
  return run_gnuplot(script, "study.dat", data.str(), outputs);
}

} // namespace syncopt::report
