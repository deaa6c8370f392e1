// `syncopt whatif --oil-temp C [...]`: the checks and simulations of every gear at other oil
// temperatures beside the nominal one, what flips, and the smallest evaluated change that
// restores each failing gear.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/work_pool.hpp"
#include "constraints/assessment.hpp"
#include "model/oil.hpp"

namespace syncopt::apps {

namespace {

constexpr double kDeg = model::kPi / 180;

struct Fix {
  std::string change; ///< "cone.count = 2", "chamfer.angle_deg = 56", ...
  bool found = false;
  double engagement_time_s = model::kNotGiven;
};

std::vector<std::string> failed(const constraints::GearAssessment& a) {
  std::vector<std::string> out;
  for (const auto& r : a.constraints)
    if (!r.satisfied()) out.push_back(r.name);
  if (a.shifts.front().result.outcome != model::Outcome::Engaged)
    out.push_back(std::string("simulation: ") + model::outcome_name(a.shifts.front().result.outcome));
  return out;
}

// Walks one family of changes in order and returns the first that makes the gear feasible.
template <typename Apply>
Fix first_feasible(const model::Case& c, const std::vector<model::DragMapPoint>& map, double t_k, int steps, Apply apply) {
  for (int i = 1; i <= steps; ++i) {
    model::Case candidate = c;
    std::string label;
    if (!apply(candidate, i, label)) break;
    const constraints::GearAssessment a = constraints::assess_design(candidate, map, t_k);
    if (a.feasible) return {label, true, a.engagement_time_s};
  }
  return {};
}

std::vector<Fix> restoring_changes(const model::Case& c, const std::vector<model::DragMapPoint>& map, double t_k) {
  std::vector<Fix> fixes;
  const model::DesignBounds& b = c.bounds;
  // More cones (single -> double -> triple).
  Fix cones = first_feasible(c, map, t_k, 2, [](model::Case& d, int i, std::string& label) {
    d.cone.count += i;
    label = "cone.count = " + std::to_string(d.cone.count);
    return d.cone.count <= 3;
  });
  if (!cones.found) cones.change = "more cones: none up to a triple cone";
  fixes.push_back(cones);
  // A more acute chamfer, 1 deg at a time, down to its bound.
  Fix chamfer = first_feasible(c, map, t_k, 40, [&](model::Case& d, int i, std::string& label) {
    d.chamfer.angle_rad -= i * kDeg;
    std::ostringstream os;
    os << "chamfer.angle_deg = " << std::round(d.chamfer.angle_rad / kDeg * 10) / 10;
    label = os.str();
    return d.chamfer.angle_rad >= b.chamfer_angle_min_rad - 1e-9;
  });
  if (!chamfer.found) chamfer.change = "more acute chamfer: none down to the bound";
  fixes.push_back(chamfer);
  // A larger cone, 2 mm of diameter at a time, the chamfer pitch radius keeping its ratio.
  Fix cone = first_feasible(c, map, t_k, 60, [&](model::Case& d, int i, std::string& label) {
    const double ratio = d.chamfer.pitch_radius_m / d.cone.mean_radius_m;
    d.cone.mean_radius_m += i * 1e-3;
    d.chamfer.pitch_radius_m = ratio * d.cone.mean_radius_m;
    std::ostringstream os;
    os << "cone.mean_diameter_mm = " << d.cone.mean_radius_m * 2e3 << " (chamfer.pitch_diameter_mm = "
       << d.chamfer.pitch_radius_m * 2e3 << ")";
    label = os.str();
    return d.cone.mean_radius_m <= b.cone_radius_max_m + 1e-9 && d.chamfer.pitch_radius_m <= b.chamfer_radius_max_m + 1e-9;
  });
  if (!cone.found) cone.change = "larger cone: none up to the bounds";
  fixes.push_back(cone);
  if (!cones.found && !chamfer.found && !cone.found) {
    // All three at their limits together: does any design in the bounds restore it?
    model::Case extreme = c;
    extreme.cone.count = 3;
    extreme.chamfer.angle_rad = b.chamfer_angle_min_rad;
    const double ratio = std::min(b.radius_ratio_max, b.chamfer_radius_max_m / b.cone_radius_max_m);
    extreme.cone.mean_radius_m = b.cone_radius_max_m;
    extreme.chamfer.pitch_radius_m = ratio * b.cone_radius_max_m;
    const constraints::GearAssessment a = constraints::assess_design(extreme, map, t_k);
    Fix all;
    all.found = a.feasible;
    all.engagement_time_s = a.engagement_time_s;
    std::ostringstream os;
    os << "all three at their limits (triple cone, chamfer " << b.chamfer_angle_min_rad / kDeg << " deg, cone "
       << b.cone_radius_max_m * 2e3 << " mm): " << (a.feasible ? "restores it" : "does not restore it");
    if (!a.feasible) {
      const constraints::ConstraintResult* worst = nullptr;
      for (const auto& r : a.constraints)
        if (!worst || r.margin < worst->margin) worst = &r;
      os << "; " << worst->name << " still needs " << std::setprecision(3) << worst->value / worst->limit
         << " x its limit (reduce the drag, e.g. evacuate the open clutch)";
    }
    all.change = os.str();
    fixes.push_back(all);
  }
  return fixes;
}

} // namespace

int run_whatif(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& temps_c) {
  const cases::CaseSet set = load_cases(options);
  const auto gears = selected_gears(set, gear_choice);
  const double nominal_c = gears.front()->oil.temperature_k - model::kCelsiusToKelvin;
  std::vector<double> all_c = {nominal_c};
  for (double t : temps_c)
    if (std::abs(t - nominal_c) > 1e-9) all_c.push_back(t);

  nlohmann::json gears_json = nlohmann::json::array();
  std::ostringstream text;
  text << "what if, case " << set.source << ": oil at";
  for (double t : all_c) text << " " << t << " degC" << (t == nominal_c ? " (nominal)" : "");
  text << "\n";
  // Every (gear, temperature) is independent: assessed, and its restoring changes searched, on the
  // pool; the report below reads the results in order.
  struct Cell {
    constraints::GearAssessment a;
    std::vector<Fix> fixes;
  };
  std::vector<Cell> cells(gears.size() * all_c.size());
  std::mutex progress;
  run_parallel(cells.size(), options.threads, [&](std::size_t i) {
    const model::Case& c = *gears[i / all_c.size()];
    const double t_k = all_c[i % all_c.size()] + model::kCelsiusToKelvin;
    const auto map = model::drag_map(c, {t_k}, c.requirements.map_speeds);
    cells[i].a = constraints::assess_design(c, map, t_k);
    if (!cells[i].a.feasible) cells[i].fixes = restoring_changes(c, map, t_k);
    std::lock_guard lock(progress);
    std::cerr << "whatif: gear " << c.gear.number << " at " << all_c[i % all_c.size()] << " degC assessed\n";
  });
  bool all_feasible = true;
  for (std::size_t g = 0; g < gears.size(); ++g) {
    const model::Case* c = gears[g];
    nlohmann::json by_t = nlohmann::json::array();
    nlohmann::json fixes_json = nlohmann::json::array();
    std::vector<std::string> nominal_failed;
    text << "\ngear " << c->gear.number << " (design shift " << c->operating.previous_gear << "-" << c->gear.number << ")\n"
         << "  oil [C]   engaged [ms]   sync [ms]   outcome              failing constraints\n";
    for (std::size_t t = 0; t < all_c.size(); ++t) {
      const double t_c = all_c[t];
      const Cell& cell = cells[g * all_c.size() + t];
      const constraints::GearAssessment& a = cell.a;
      const auto& design = a.shifts.front().result;
      const std::vector<std::string> fails = failed(a);
      if (t_c == nominal_c) nominal_failed = fails;
      all_feasible = all_feasible && a.feasible;
      std::vector<std::string> flipped;
      for (const auto& f : fails)
        if (std::find(nominal_failed.begin(), nominal_failed.end(), f) == nominal_failed.end()) flipped.push_back(f);
      std::ostringstream fail_text;
      for (size_t i = 0; i < fails.size(); ++i) fail_text << (i ? ", " : "") << fails[i];
      text << std::fixed << std::setprecision(0) << std::setw(9) << t_c << std::setprecision(1) << std::setw(15)
           << (model::given(design.total_time_s) ? design.total_time_s * 1e3 : NAN) << std::setw(12)
           << (model::given(design.sync_time_s) ? design.sync_time_s * 1e3 : NAN) << "   " << std::left << std::setw(21)
           << model::outcome_name(design.outcome) << (fails.empty() ? "none" : fail_text.str()) << std::right
           << std::defaultfloat << "\n";
      nlohmann::json entry = {{"oil_temp_c", t_c},
                              {"feasible", a.feasible},
                              {"outcome", model::outcome_name(design.outcome)},
                              {"engagement_time_s", model::given(design.total_time_s) ? nlohmann::json(design.total_time_s) : nlohmann::json(nullptr)},
                              {"sync_time_s", model::given(design.sync_time_s) ? nlohmann::json(design.sync_time_s) : nlohmann::json(nullptr)},
                              {"failing", fails},
                              {"flipped", flipped}};
      if (!a.feasible) {
        for (const Fix& f : cell.fixes) {
          text << "      change: " << f.change;
          if (f.found) text << std::fixed << std::setprecision(1) << "  (engages in " << f.engagement_time_s * 1e3 << " ms)" << std::defaultfloat;
          text << "\n";
          fixes_json.push_back({{"oil_temp_c", t_c}, {"change", f.change}, {"restores", f.found},
                                {"engagement_time_s", f.found && model::given(f.engagement_time_s) ? nlohmann::json(f.engagement_time_s) : nlohmann::json(nullptr)}});
        }
      }
      by_t.push_back(entry);
    }
    gears_json.push_back({{"gear", c->gear.number}, {"by_temperature", by_t}, {"fixes", fixes_json}});
  }
  const nlohmann::json json = with_provenance({{"case", set.source}, {"temperatures_c", all_c}, {"gears", gears_json}}, set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text.str();
  if (!options.out_dir.empty()) { // the same results as files: the report people read, the JSON scripts read
    OutputFiles files(options.out_dir);
    files.add("whatif.txt", text.str());
    files.add("whatif.json", json.dump(2) + "\n");
    for (const auto& path : files.commit()) std::cerr << "wrote " << path.string() << "\n";
  }
  (void)all_feasible;
  return kSuccess;
}

} // namespace syncopt::apps
