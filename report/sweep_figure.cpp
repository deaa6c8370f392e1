#include "syncopt/report/sweep_figure.hpp"

#include <algorithm>
#include <sstream>

#include "syncopt/report/colours.hpp"
#include "syncopt/report/key_words.hpp"

namespace syncopt::report {
namespace {

std::vector<std::size_t> drawn_series(std::size_t count) {
  std::vector<std::size_t> out;
  const std::size_t n = std::min(count, kSweepFigureSeries);
  for (std::size_t k = 0; k < n; ++k) out.push_back(n == 1 ? 0 : k * (count - 1) / (n - 1));
  return out;
}

} // namespace

std::vector<Figure> sweep_figures(const std::string& param, const std::vector<commands::SweepPoint>& points) {
  const std::string quantity = key_meaning(param);
  const std::string unit = key_unit(param).empty() ? "" : " " + key_unit(param);
  std::ostringstream traces, plot;
  const std::vector<std::size_t> drawn = drawn_series(points.size());
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const std::size_t i = drawn[k];
    for (const auto& s : points[i].result.trace) traces << s.t_s * 1e3 << " " << s.x_m * 1e3 << "\n";
    traces << "\n\n";
    const model::EngagementResult& r = points[i].result;
    const std::string failed = r.outcome == model::Outcome::Engaged ? "" : std::string(" (") + model::name_of(r.outcome) + ")";
    plot << (k ? ", " : "") << "'traces.dat' index " << k << " with lines lw 2 " << series_colour(static_cast<int>(k))
         << (failed.empty() ? "" : " dt 2") << " title " << gnuplot_quote(quantity + " = " + points[i].value + unit + failed);
  }
  std::string script;
  const Canvas canvas{900, 600};
  for (const std::string ext : {"svg", "png"})
    script += begin_figure("sleeve_displacement", ext, canvas) + "set grid\n" + std::string(kKeyBelow) +
              title_command("Sleeve displacement, " + quantity + " (" + param + ") varied; dashed: failed" +
                                (drawn.size() < points.size() ? "; " + std::to_string(drawn.size()) + " of " + std::to_string(points.size()) +
                                                                    " values drawn"
                                                              : ""),
                            canvas) +
              "set xlabel 'time [ms]'\nset ylabel 'sleeve position [mm]'\nplot " + plot.str() + "\n";
  return run_gnuplot(script, "traces.dat", traces.str(), {"sleeve_displacement.svg", "sleeve_displacement.png"});
}

} // namespace syncopt::report
