// `syncopt sensitivity`: for each gear's design, the derivative and elasticity of the objective
// and of every constraint margin with respect to the design variables and the uncertain
// parameters (design/sensitivity.hpp), ranked; gears in parallel.

#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "report/gnuplot.hpp"
#include "parallel/work_pool.hpp"
#include "design/sensitivity.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption
namespace {

nlohmann::json sensitivity_json(const design::GearSensitivity& g, double relative_step) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const design::ParameterSensitivity& p : g.parameters) {
    nlohmann::json margins = nlohmann::json::object();
    nlohmann::json analytic = nlohmann::json::array();
    for (const design::MarginDerivative& m : p.d_margins) {
      margins[m.constraint] = m.derivative;
      if (m.analytic) analytic.push_back(m.constraint);
    }
    parameters.push_back({{"key", p.key},
                          {"unit", p.unit},
                          {"value", p.value},
                          {"d_objective", p.d_objective},
                          {"d_objective_error", p.error},
                          {"elasticity", p.elasticity},
                          {"step", p.step},
                          {"one_sided", p.one_sided},
                          {"d_margins", margins},
                          {"analytic_margins", analytic}});
  }
  nlohmann::json margins = nlohmann::json::object();
  for (const auto& r : g.constraints) margins[r.name] = r.margin;
  return {{"gear", g.gear},
          {"objective", design::name_of(g.objective)},
          {"objective_s", g.objective_s},
          {"relative_step", relative_step},
          {"margins", margins},
          {"parameters", parameters}};
}

std::string sensitivity_table(const design::GearSensitivity& g) {
  std::ostringstream os;
  os << "gear " << g.gear << ", objective " << design::name_of(g.objective) << " " << std::fixed << std::setprecision(2)
     << g.objective_s * 1e3 << " ms; ranked by |elasticity|\n"
     << "  key                            value         unit     d objective [ms/unit]   error     elasticity  most sensitive margin\n";
  for (const design::ParameterSensitivity& p : g.parameters) {
    const design::MarginDerivative* most = design::most_affected(p);
    std::ostringstream value, d, error, margin;
    value << std::setprecision(6) << p.value;
    d << std::scientific << std::setprecision(3) << p.d_objective * 1e3;
    error << std::scientific << std::setprecision(1) << p.error * 1e3;
    if (!most) margin << "none changes";
    else margin << most->constraint << " " << std::scientific << std::setprecision(2) << most->derivative << (most->analytic ? " (analytic)" : "");
    os << "  " << std::left << std::setw(30) << p.key << " " << std::setw(13) << value.str() << std::setw(8) << p.unit << std::right
       << std::setw(22) << d.str() << std::setw(10) << error.str() << std::fixed << std::setprecision(4) << std::setw(14)
       << p.elasticity << "  " << margin.str() << (p.one_sided ? " [one-sided]" : "") << "\n";
  }
  for (const design::ParameterSensitivity& p : g.parameters)
    if (p.unit == "degC")
      os << "  (" << p.key << ": elasticity against kelvin, " << std::fixed << std::setprecision(0) << p.value + 273.15
         << " K, so it ranks high; per degC read d objective: " << std::setprecision(3) << p.d_objective * 1e3 << " ms)\n";
  return os.str();
}

// Horizontal bars of the objective's elasticity, largest on top: one tornado per gear.
std::vector<Figure> tornado_figures(const std::vector<design::GearSensitivity>& all) {
  std::vector<Figure> figures;
  for (const design::GearSensitivity& g : all) {
    std::ostringstream data;
    const int n = static_cast<int>(g.parameters.size());
    for (int i = 0; i < n; ++i) data << n - 1 - i << " " << g.parameters[i].elasticity << " \"" << g.parameters[i].key << "\"\n";
    const std::string stem = "tornado_gear" + std::to_string(g.gear);
    std::string script;
    for (const std::string term : {"svg size 800,450 dynamic", "pngcairo size 800,450"}) {
      const std::string ext = term.rfind("svg", 0) == 0 ? "svg" : "png";
      script += "set terminal " + term + " noenhanced\nset output '" + stem + "." + ext + "'\n" +
                "set title 'Gear " + std::to_string(g.gear) + ": elasticity of the " + design::name_of(g.objective) +
                " engagement time'\nset xlabel '(d t / t) / (d p / p)'\nset grid x\nset key off\nset style fill solid 0.6\n"
                "set yrange [-0.7:" + std::to_string(n) + "-0.3]\nset xzeroaxis\n"
                "plot '" + stem + ".dat' using (0.5*$2):1:(0.5*abs($2)):(0.35):ytic(3) with boxxyerror lc rgb '#1f77b4'\n";
    }
    for (auto& f : run_gnuplot(script, stem + ".dat", data.str(), {stem + ".svg", stem + ".png"})) figures.push_back(std::move(f));
  }
  return figures;
}

} // namespace

int run_sensitivity(const CommonOptions& options, const SensitivityOptions& o) {
  const cases::CaseSet set = load_cases(options);
  const auto gears = selected_gears(set, o.gear);
  const design::Objective objective = design::choice_from<design::Objective>("objective", o.objective);
  std::vector<design::GearSensitivity> results(gears.size());
  std::mutex progress;
  parallel::run_parallel(gears.size(), options.threads, [&](std::size_t i) {
    results[i] = design::sensitivity(*gears[i], objective, o.alignments, o.relative_step);
    std::lock_guard<std::mutex> lock(progress);
    std::cerr << "sensitivity: gear " << gears[i]->gear.number << " done (" << results[i].parameters.size() << " parameters)\n";
  });
  nlohmann::json list = nlohmann::json::array();
  for (const auto& g : results) list.push_back(sensitivity_json(g, o.relative_step));
  const nlohmann::json json = with_provenance({{"case", set.source}, {"objective", o.objective}, {"gears", list}}, set);
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "sensitivity, case " << set.source << " (central differences at " << o.relative_step
              << " of each value, error from a second step at twice it; margins of closed-form constraints analytic in the design variables)\n\n";
    for (const auto& g : results) std::cout << sensitivity_table(g) << "\n";
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("sensitivity.json", json.dump(2) + "\n");
    for (const auto& f : tornado_figures(results)) files.add(f.name, f.content);
    for (const auto& path : files.commit()) std::cerr << "wrote " << path.string() << "\n";
  }
  return kSuccess;
}

} // namespace syncopt::apps
