#include "syncopt/report/duty_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/common/enum_names.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::report {
namespace {

// A quantity the trace may not have: empty in the CSV.
std::string csv_maybe(double v) { return std::isnan(v) ? "" : common::readable_number(v); }

} // namespace

nlohmann::json duty_json(const commands::DutyResult& r) {
  nlohmann::json j;
  j["case"] = r.source;
  j["cycle"] = r.cycle;
  j["rule"] = {{"name", "preselection by the sign of the vehicle's acceleration (docs/model.md section 13)"},
               {"accelerating_m_s2", r.rule.accelerating_m_s2},
               {"decelerating_m_s2", r.rule.decelerating_m_s2}};
  j["distance_km"] = r.distance_km();
  j["duration_s"] = r.count.duration_s;
  j["driver_shifts"] = r.count.driver_shifts;
  j["engagements"] = r.total();
  j["engagements_per_km"] = r.distance_km() > 0 ? nlohmann::json(r.total() / r.distance_km()) : nlohmann::json(nullptr);
  nlohmann::json gears = nlohmann::json::array();
  for (const commands::GearDuty& g : r.gears)
    gears.push_back({{"gear", g.gear},
                     {"shaft", g.shaft},
                     {"up", g.up},
                     {"down", g.down},
                     {"up_per_km", g.up_per_km},
                     {"down_per_km", g.down_per_km},
                     {"preselections", g.preselections},
                     {"shifts", g.shifts}});
  j["gears"] = gears;
  j["notes"] = r.notes;
  return j;
}

std::string duty_text(const commands::DutyResult& r) {
  std::ostringstream os;
  os << "duty cycle " << common::one_line(r.cycle) << " for " << common::one_line(r.source) << ": " << std::fixed << std::setprecision(2)
     << r.distance_km() << " km in " << std::setprecision(0) << r.count.duration_s << " s, " << r.count.driver_shifts << " driver shifts, "
     << r.total() << " synchroniser engagements";
  if (r.distance_km() > 0) os << " (" << std::setprecision(2) << r.total() / r.distance_km() << " per km)";
  os << "\npreselection: up above +" << common::readable_number(r.rule.accelerating_m_s2) << " m/s^2, down below -"
     << common::readable_number(r.rule.decelerating_m_s2) << " m/s^2 (docs/model.md section 13)\n\n";
  os << "  gear  shaft      up   up/km    down  down/km   preselected  shift\n";
  for (const commands::GearDuty& g : r.gears)
    os << std::setw(6) << g.gear << std::setw(7) << g.shaft << std::setw(8) << g.up << std::setw(8) << std::setprecision(2) << g.up_per_km
       << std::setw(8) << g.down << std::setw(9) << g.down_per_km << std::setw(14) << g.preselections << std::setw(7) << g.shifts << "\n";
  for (const std::string& n : r.notes) os << "note: " << n << "\n";
  return os.str();
}

std::string duty_engagements_csv(const commands::DutyResult& r) {
  std::ostringstream os;
  os << "time_s,gear,engaged_gear,direction,trigger,vehicle_speed_kmh,engine_speed_rpm,oil_temp_c\n";
  for (const duty::SynchroniserEngagement& e : r.count.engagements)
    os << common::readable_number(e.time_s) << "," << e.gear << "," << e.engaged_gear << "," << common::name_of(e.direction) << ","
       << common::name_of(e.trigger) << "," << common::readable_number(e.vehicle_speed_m_s / model::kMetresPerSecondPerKmh) << ","
       << csv_maybe(e.engine_speed_rad_s * model::kRpmPerRadS) << "," << csv_maybe(e.oil_temperature_k - model::kCelsiusToKelvin) << "\n";
  return os.str();
}

} // namespace syncopt::report
