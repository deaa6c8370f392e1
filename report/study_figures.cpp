#include "syncopt/report/study_figures.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/report/colours.hpp"
#include "syncopt/report/key_words.hpp"

namespace syncopt::report {

namespace {

// A tick step (1, 2 or 5 times a power of ten) giving about `count` ticks over `span`.
std::string tick_step(double span, int count) {
  if (!(span > 0)) return "autofreq";
  const double raw = span / count, power = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / power < 1.5 ? power : raw / power < 3.5 ? 2 * power : raw / power < 7.5 ? 5 * power : 10 * power;
  std::ostringstream os;
  os << std::setprecision(6) << step;
  return os.str();
}

} // namespace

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
  const std::string title = "gear " + std::to_string(plan.gear) + ", " + std::to_string(s.engaged) + " of " + std::to_string(s.samples) +
                            " samples engaged";
  // The 5 %, 50 % and 95 % quantiles of the engaged times, dashed across both panels.
  std::string quantiles;
  for (std::size_t q = 0; q < s.total_time_quantiles_s.size() && q < 3; ++q) {
    const double ms = s.total_time_quantiles_s[q] * 1e3;
    const int pct = static_cast<int>(std::lround(study::kQuantiles[q] * 100));
    std::ostringstream line;
    line << std::setprecision(10) << "set arrow " << q + 1 << " from " << ms << ", graph 0 to " << ms
         << ", graph 1 nohead dt 2 lw 1.5 lc rgb '#444444' front\nset label " << q + 1 << " '" << pct << " %: " << std::setprecision(4) << ms
         << " ms' at " << std::setprecision(10) << ms << ", graph " << (1.03 + 0.05 * static_cast<double>(q)) << " center font ',9'\n";
    quantiles += line.str();
  }
  std::vector<std::string> outputs;
  std::string script;
  for (const std::string ext : {"svg", "png"}) {
    const Canvas times{1000, 500};
    outputs.push_back("engagement_time." + ext);
    script += begin_figure("engagement_time", ext, times) + "set grid\n" + std::string(kKeyBelow) + "set tmargin 6\n"
              "set multiplot layout 1,2 title " + gnuplot_quote("Engagement time of the engaged shifts, " + title + "; dashed: quantiles") + "\n";
    if (!s.time_histogram.empty()) {
      script += quantiles + "set xlabel 'total engagement time [ms]'\nset ylabel 'samples per bin'\nset style fill solid 0.6\nset boxwidth 0.9 relative\n"
                "plot 'study.dat' index 0 using 1:2 with boxes lc rgb '#0072b2' title 'samples per bin'\n"
                "set ylabel 'fraction engaged at or below'\nset yrange [0:1]\n"
                "plot 'study.dat' index 1 using 1:2 with lines lw 2 lc rgb '#0072b2' title 'cumulative distribution'\nset yrange [*:*]\nunset arrow\nunset label\n";
    } else {
      script += "set label 1 'no sample engaged' at screen 0.5,0.5 center\nunset border\nunset tics\nplot 1/0 notitle\nunset label 1\nset border\nset tics\n";
    }
    script += "unset multiplot\nset tmargin -1\n";

    // One panel per key, its few ticks unrotated (as many as fit the panel), the key in words.
    const int cols = static_cast<int>(std::min<std::size_t>(3, keys)), rows = static_cast<int>((keys + 2) / 3);
    outputs.push_back("failure_by_key." + ext);
    script += begin_figure("failure_by_key", ext, Canvas{380 * cols, 330 * rows + 50}) + "set multiplot layout " + std::to_string(rows) + "," +
              std::to_string(cols) + " title " + gnuplot_quote("Failed fraction against each sampled key, 95 % Wilson intervals; " + title) +
              "\nset ylabel 'failed [%]'\nset yrange [0:*]\n" + std::string(kKeyBelow);
    for (std::size_t i = 0; i < keys; ++i) {
      const auto& bins = s.failure_by_key[i];
      double low = bins.empty() ? 0 : bins.front().x, high = low;
      for (const study::Bin& b : bins) {
        low = std::min(low, b.x);
        high = std::max(high, b.x);
      }
      script += "set xlabel " + gnuplot_quote(key_axis_label(plan.keys[i].key)) + "\nset xtics " + tick_step(high - low, 4) + "\n" +
                "plot 'study.dat' index " + std::to_string(2 + i) + " using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '" + kFailColour + "' title 'failed'\n";
    }
    script += "unset multiplot\nset yrange [*:*]\nset xtics autofreq\n";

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
      script += begin_figure("scatter_matrix", ext, Canvas{static_cast<int>(400 * pairs.size()), 460}) + std::string(kKeyBelow) +
                "set multiplot layout 1," + std::to_string(pairs.size()) + " title " +
                gnuplot_quote("The keys that drive failure most, " + std::to_string(s.scatter.size()) +
                              " samples (the first simulated; rejected ones are not drawn)") + "\n";
      for (const auto& [a, b] : pairs) {
        const std::string xa = std::to_string(a + 1), yb = std::to_string(b + 1);
        script += "set xlabel " + gnuplot_quote(key_axis_label(plan.keys[a].key)) + "\nset ylabel " + gnuplot_quote(key_axis_label(plan.keys[b].key)) + "\nplot ";
        std::string series;
        if (any_engaged)
          series += "'study.dat' index " + std::to_string(2 + keys) + " using " + xa + ":($" + flag + " > 0 ? $" + yb +
                    " : 1/0) with points pt 7 ps 0.5 lc rgb '" + kPassColour + "' title 'engaged'";
        if (any_failed)
          series += std::string(series.empty() ? "" : ", ") + "'study.dat' index " + std::to_string(2 + keys) + " using " + xa + ":($" + flag +
                    " == 0 ? $" + yb + " : 1/0) with points pt 2 ps 0.7 lw 1.5 lc rgb '" + kFailColour + "' title 'failed'";
        script += series + "\n";
      }
      script += "unset multiplot\n";
    }
  }
  return run_gnuplot(script, "study.dat", data.str(), outputs);
}

} // namespace syncopt::report
