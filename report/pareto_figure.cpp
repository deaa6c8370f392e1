#include "syncopt/report/pareto_figure.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/optim/backend.hpp"

namespace syncopt::report {

// The measure and its epsilon bound get their own column names, so a measure that is also a
// variable (the cone diameter) is not a second column of the same name.
std::string front_csv(const design::Front& f) {
  std::ostringstream os;
  os << std::setprecision(10) << "index,knee,";
  for (const model::DesignVariableInfo& v : model::design_variables()) os << v.name << ",";
  os << "objective_s,measure_" << design::measure_key(f.measure) << ",epsilon_" << design::measure_key(f.measure) << ",solver,status,feasible\n";
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    const design::FrontPoint& p = f.points[i];
    os << i << "," << (static_cast<int>(i) == f.knee) << ",";
    for (std::size_t k = 0; k < model::kDesignVariableCount; ++k) os << p.x[k] << ",";
    os << p.objective_s << "," << p.measure << "," << (std::isfinite(p.epsilon) ? std::to_string(p.epsilon) : "") << "," << optim::name_of(p.backend)
       << "," << optim::name_of(p.status) << "," << p.feasible << "\n";
  }
  return os.str();
}

std::vector<Figure> front_figures(const design::Front& f, double baseline_s, double baseline_measure) {
  std::ostringstream data;
  for (const auto& p : f.points) data << p.objective_s * 1e3 << " " << p.measure << "\n";
  data << "\n\n";
  if (f.knee >= 0) data << f.points[f.knee].objective_s * 1e3 << " " << f.points[f.knee].measure << "\n";
  data << "\n\n" << baseline_s * 1e3 << " " << baseline_measure << "\n";
  // Each point numbered as its front_N.toml.
  std::ostringstream numbers;
  numbers << std::setprecision(10);
  for (std::size_t i = 0; i < f.points.size(); ++i)
    numbers << "set label " << i + 1 << " '" << i << "' at " << f.points[i].objective_s * 1e3 << ", " << f.points[i].measure
            << " offset 0.8, 0.8 font ',9'\n";
  std::string script;
  const Canvas canvas{800, 560};
  for (const std::string ext : {"svg", "png"})
    script += begin_figure("pareto", ext, canvas) + "set grid\n" + std::string(kKeyBelow) +
              title_command("Front of engagement time against " + design::name_of(f.measure) + "; each point numbered as its front_N.toml", canvas) +
              numbers.str() + "set xlabel 'engagement time [ms]'\nset ylabel " + gnuplot_quote(design::measure_words(f.measure)) + "\n" +
              "plot 'pareto.dat' index 0 with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'front', "
              "'pareto.dat' index 1 with points pt 9 ps 2 lc rgb '#d62728' title 'knee', "
              "'pareto.dat' index 2 with points pt 5 ps 1.5 lc rgb '#2ca02c' title 'case design'\nunset label\n";
  return run_gnuplot(script, "pareto.dat", data.str(), {"pareto.svg", "pareto.png"});
}

} // namespace syncopt::report
