#include "syncopt/report/transmission_report.hpp"

#include <iomanip>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/report/duty_report.hpp"

namespace syncopt::report {
namespace {

std::string side_name(const commands::TransmissionSide& s) {
  return (s.synchroniser.empty() ? std::string() : common::one_line(s.synchroniser) + " ") + "gear " + std::to_string(s.gear);
}

std::string celsius(double k) { return common::readable_number(k - model::kCelsiusToKelvin); }

const constraints::ConstraintResult* constraint_named(const constraints::GearAssessment& a, const std::string& name) {
  for (const constraints::ConstraintResult& r : a.constraints)
    if (r.name == name) return &r;
  return nullptr;
}

} // namespace

nlohmann::json transmission_json(const commands::TransmissionCheckResult& r) {
  nlohmann::json j;
  j["case"] = r.source;
  j["cycle"] = r.duty.cycle;
  j["feasible"] = r.feasible;
  j["acceptance"] = r.acceptance;
  j["mean_time_ms"] = r.mean_time_s * 1e3;
  j["mean_time"] = "(M45): each side's mean over its cycle shifts, weighted by the cycle's simulated engagements into it";
  j["worst"] = r.worst_side < 0 ? nlohmann::json(nullptr)
                                : nlohmann::json{{"gear", r.sides[static_cast<std::size_t>(r.worst_side)].gear},
                                                 {"point", r.worst_point},
                                                 {"time_ms", r.worst_time_s * 1e3}};
  nlohmann::json temps = nlohmann::json::array();
  for (double t : r.temperatures_k) temps.push_back(t - model::kCelsiusToKelvin);
  j["oil_temps_c"] = temps;
  nlohmann::json sides = nlohmann::json::array();
  for (const commands::TransmissionSide& s : r.sides) {
    nlohmann::json cells = nlohmann::json::array();
    for (const commands::SideCell& c : s.cells)
      cells.push_back({{"oil_temp_c", c.oil_temperature_k - model::kCelsiusToKelvin},
                       {"cold", c.cold},
                       {"time_limit_ms", c.time_limit_s * 1e3},
                       {"points", c.points},
                       {"engaged_points", c.engaged_points},
                       {"mean_time_ms", c.mean_time_s * 1e3},
                       {"worst_time_ms", c.worst_time_s * 1e3},
                       {"ok", c.ok()},
                       {"failing", c.failing.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.failing)}});
    nlohmann::json speeds = nlohmann::json::array();
    for (std::size_t k = 0; k < s.shifts.engine_speeds_rad_s.size(); ++k)
      speeds.push_back({{"engine_speed_rpm", s.shifts.engine_speeds_rad_s[k] * model::kRpmPerRadS}, {"engagements", s.shifts.speed_weights[k]}});
    nlohmann::json constraints = nlohmann::json::object();
    for (const constraints::ConstraintResult& c : s.assessment.constraints) constraints[c.name] = {{"margin", c.margin}, {"satisfied", c.satisfied()}};
    sides.push_back({{"gear", s.gear},
                     {"shaft", s.shaft},
                     {"synchroniser", s.synchroniser.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.synchroniser)},
                     {"feasible", s.assessment.feasible},
                     {"weight", s.weight},
                     {"cycle_envelope", s.cycle_envelope},
                     {"up", s.shifts.up},
                     {"down", s.shifts.down},
                     {"from_neutral", s.shifts.from_neutral},
                     {"skip_shifts", s.shifts.other_shift},
                     {"engine_speeds", speeds},
                     {"mean_time_ms", s.mean_time_s() * 1e3},
                     {"cells", cells},
                     {"constraints", constraints}});
  }
  j["sides"] = sides;
  nlohmann::json syncs = nlohmann::json::array();
  for (const commands::SynchroniserVerdict& v : r.synchronisers)
    syncs.push_back({{"name", v.name}, {"gears", v.gears}, {"feasible", v.feasible}, {"package_margin", v.package_margin}, {"package_gear", v.package_gear}});
  j["synchronisers"] = syncs;
  j["duty"] = duty_json(r.duty);
  return j;
}

std::string transmission_text(const commands::TransmissionCheckResult& r) {
  std::ostringstream os;
  int simulated = 0, neutral = 0;
  for (const commands::TransmissionSide& s : r.sides) simulated += s.shifts.simulated(), neutral += s.shifts.from_neutral;
  os << "check --transmission, case " << common::one_line(r.source) << ", cycle " << common::one_line(r.duty.cycle) << ": "
     << (r.feasible ? "every side feasible" : "INFEASIBLE") << "\n"
     << r.duty.total() << " engagements over " << std::fixed << std::setprecision(2) << r.duty.distance_km() << " km; " << simulated
     << " simulated as the shifts the DCT makes into each gear, " << neutral << " from neutral at rest counted, not simulated\n"
     << "acceptance: " << r.acceptance << "\n\n";
  os << "side            shaft  engaged  weight";
  for (double t : r.temperatures_k) {
    std::string head = celsius(t) + " degC";
    for (const commands::SideCell& c : r.sides.front().cells)
      if (c.oil_temperature_k == t && c.cold) head += " (cold)";
    os << std::setw(17) << head;
  }
  os << "  package    verdict\n";
  for (const commands::TransmissionSide& s : r.sides) {
    os << std::left << std::setw(16) << side_name(s) << std::right << std::setw(5) << s.shaft << std::setw(9) << s.shifts.simulated()
       << std::setw(7) << std::setprecision(1) << s.weight * 100 << " %";
    for (const commands::SideCell& c : s.cells) {
      std::ostringstream cell;
      if (c.ok()) cell << std::fixed << std::setprecision(1) << c.mean_time_s * 1e3 << " ms ";
      else cell << c.points - c.engaged_points << " of " << c.points << " fail!";
      os << std::setw(17) << cell.str();
    }
    const constraints::ConstraintResult* package = constraint_named(s.assessment, "package");
    std::ostringstream pack;
    if (package) pack << std::fixed << std::setprecision(1) << package->margin * 100 << " %" << (package->satisfied() ? " " : "!");
    os << std::setw(10) << (package ? pack.str() : "-") << "    " << (s.assessment.feasible ? "feasible" : "INFEASIBLE")
       << (s.cycle_envelope ? "" : " (never engaged: the case's envelope)") << "\n";
  }
  os << "(each cell: the mean over the side's cycle shifts at that oil temperature and the envelope's friction corners; "
        "'!': points that fail their limit)\n\n";
  os << "cycle-weighted mean engagement time: " << std::setprecision(1) << r.mean_time_s * 1e3 << " ms (docs/model.md (M45))\n";
  if (r.worst_side >= 0)
    os << "worst shift: gear " << r.sides[static_cast<std::size_t>(r.worst_side)].gear << ", " << r.worst_point << ": "
       << r.worst_time_s * 1e3 << " ms (slowest alignment)\n";
  if (!r.synchronisers.empty()) {
    os << "\nsynchronisers:\n";
    for (const commands::SynchroniserVerdict& v : r.synchronisers) {
      os << "  " << std::left << std::setw(6) << common::one_line(v.name) << std::right << " gears";
      for (int g : v.gears) os << " " << g;
      os << ": " << (v.feasible ? "feasible" : "INFEASIBLE") << ", smallest package margin " << v.package_margin * 100 << " % (gear "
         << v.package_gear << ")\n";
    }
  }
  bool header = false;
  for (const commands::TransmissionSide& s : r.sides) {
    std::vector<std::string> why;
    for (const commands::SideCell& c : s.cells)
      if (!c.ok()) why.push_back("at " + celsius(c.oil_temperature_k) + " degC: " + c.failing);
    for (const constraints::ConstraintResult& c : s.assessment.constraints)
      if (!c.satisfied()) {
        std::ostringstream m;
        m << std::fixed << std::setprecision(1) << c.margin * 100;
        why.push_back(c.name + " violated (margin " + m.str() + " %)");
      }
    if (!s.assessment.feasible && why.empty()) why.push_back("the design shift fails at a tooth alignment (see check)");
    if (why.empty()) continue;
    if (!header) os << "\nwhat fails:\n";
    header = true;
    for (const std::string& w : why) os << "  " << side_name(s) << " " << w << "\n";
  }
  return os.str();
}

} // namespace syncopt::report
