#include "syncopt/report/life_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/common/enum_names.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/report/duty_report.hpp"

namespace syncopt::report {
namespace {

// A km that can be "never" (no work): null in JSON, "never" in text.
nlohmann::json km_json(double km) { return std::isfinite(km) ? nlohmann::json(km) : nlohmann::json(nullptr); }

std::string km_text(double km) {
  if (!std::isfinite(km)) return "never";
  std::ostringstream os;
  os << std::fixed << std::setprecision(0) << km;
  return os.str();
}

std::string ends_by_words(life::LifeEnd e) { return e == life::LifeEnd::Reserve ? "wear reserve" : "coating"; }

} // namespace

nlohmann::json life_json(const commands::LifeResult& r) {
  nlohmann::json j;
  put_duty_source(j, r.duty);
  j["case"] = r.source; // the duty's is empty where no cycle was read
  j["duty_from"] = r.per_gear_counts ? "lining.engagements_per_km (each engagement the gear's design shift, simulated)"
                   : r.duty.counted() ? "counts" : "cycle";
  j["distance_km"] = r.distance_m / 1e3;
  j["distance_from"] = r.distance_from_case ? "vehicle.life_km" : "distance_km (the option)";
  j["model"] = "docs/model.md section 18: work per surface (M51), wear and the reserve it uses (M52), km to wear-out (M53)";
  j["every_lined_gear_outlives"] = r.every_lined_gear_outlives();
  const std::optional<std::size_t> first = r.first_worn();
  j["first_worn_gear"] = first ? nlohmann::json(r.gears[*first].gear) : nlohmann::json(nullptr);
  nlohmann::json gears = nlohmann::json::array();
  for (const commands::GearLife& g : r.gears) {
    nlohmann::json one = {{"gear", g.gear},
                          {"synchroniser", g.synchroniser.empty() ? nlohmann::json(nullptr) : nlohmann::json(g.synchroniser)},
                          {"engagements_per_km", g.engagements_per_km},
                          {"friction_work_j_per_km", g.friction_work_j_per_km},
                          {"unsynchronised", g.unsynchronised},
                          {"lined", g.lining.has_value()}};
    if (g.lining) {
      const life::LiningLife& l = *g.lining;
      nlohmann::json surfaces = nlohmann::json::array();
      for (const life::FrictionSurface& s : g.surfaces)
        surfaces.push_back({{"radius_mm", s.radius_m * 1e3}, {"area_mm2", s.area_m2 * 1e6}, {"work_share", s.work_share}});
      one["surfaces"] = surfaces;
      one["energy_mj"] = l.energy_j / 1e6;
      one["reserve_used_mm"] = l.reserve_used_m * 1e3;
      one["reserve_left_mm"] = l.reserve_left_m * 1e3;
      one["deepest_wear_mm"] = l.deepest_wear_m * 1e3;
      one["coating_left_mm"] = l.coating_left_m * 1e3;
      one["km_to_reserve"] = km_json(l.km_to_reserve);
      one["km_to_coating"] = km_json(l.km_to_coating);
      one["km_to_wear_out"] = km_json(l.km_to_wear_out);
      one["ends_by"] = common::name_of(l.ends_by);
      one["outlives"] = l.outlives();
      if (g.burst) {
        const life::DesignShiftBurst& b = *g.burst;
        nlohmann::json per_shift = nlohmann::json::array();
        for (const life::BurstShift& k : b.temperatures.shifts)
          per_shift.push_back({{"bulk_before_c", k.bulk_before_k - model::kCelsiusToKelvin}, {"bulk_after_c", k.bulk_after_k - model::kCelsiusToKelvin},
                               {"peak_c", k.peak_k - model::kCelsiusToKelvin}});
        one["burst"] = {{"shifts", b.shifts},
                        {"interval_s", b.interval_s},
                        {"heat_per_shift_j", b.heat_j},
                        {"mean_flux_w_mm2", b.mean_flux_w_m2 * 1e-6},
                        {"slip_time_s", b.slip_time_s},
                        {"flash_k", b.flash_k},
                        {"limit_c", b.limit_k - model::kCelsiusToKelvin},
                        {"peak_c", b.temperatures.peak_k - model::kCelsiusToKelvin},
                        {"first_over_shift", b.temperatures.first_over ? nlohmann::json(*b.temperatures.first_over) : nlohmann::json(nullptr)},
                        {"per_shift", per_shift}};
      }
      if (g.ring_temperature)
        one["ring_temperature"] = {{"margin", g.ring_temperature->margin}, {"value", g.ring_temperature->value}, {"limit", g.ring_temperature->limit},
                                   {"satisfied", g.ring_temperature->satisfied()}, {"detail", g.ring_temperature->detail}};
      nlohmann::json worn = {{"teeth_reached", g.worn_teeth_reached}};
      if (g.worn_shift) {
        worn["outcome"] = model::name_of(g.worn_shift->outcome);
        worn["engagement_time_s"] = g.worn_shift->total_time_s ? nlohmann::json(*g.worn_shift->total_time_s) : nlohmann::json(nullptr);
      }
      one["worn_design_shift"] = worn;
      if (g.worn_blocking)
        one["blocking_end_of_life"] = {{"margin", g.worn_blocking->margin}, {"value", g.worn_blocking->value}, {"limit", g.worn_blocking->limit},
                                       {"satisfied", g.worn_blocking->satisfied()}, {"detail", g.worn_blocking->detail}};
      if (g.worn_lock)
        one["cone_lock_end_of_life"] = {{"margin", g.worn_lock->margin}, {"value", g.worn_lock->value}, {"limit", g.worn_lock->limit},
                                        {"satisfied", g.worn_lock->satisfied()}, {"detail", g.worn_lock->detail}};
    }
    gears.push_back(one);
  }
  j["gears"] = gears;
  j["notes"] = r.duty.notes;
  j["duty"] = r.per_gear_counts ? nlohmann::json(nullptr) : duty_json(r.duty);
  return j;
}

namespace {
// The worn design shift's time (M62), or why it has none.
std::string worn_time_text(const commands::GearLife& g) {
  if (g.worn_teeth_reached) return "teeth";
  if (!g.worn_shift) return "-";
  if (!g.worn_shift->total_time_s) return std::string(model::name_of(g.worn_shift->outcome));
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << *g.worn_shift->total_time_s * 1e3;
  return os.str();
}
} // namespace

std::string life_text(const commands::LifeResult& r) {
  std::ostringstream os;
  os << "lining life over " << std::fixed << std::setprecision(0) << r.distance_m / 1e3 << " km ("
     << (r.distance_from_case ? "vehicle.life_km" : "--km") << "), "
     << (r.per_gear_counts ? std::string("each gear's lining.engagements_per_km at its design shift") : duty_input_words(r.duty)) << ", case " << common::one_line(r.source) << ": ";
  if (const std::optional<std::size_t> first = r.first_worn()) {
    const commands::GearLife& g = r.gears[*first];
    os << "gear " << g.gear << " wears out first, at " << km_text(g.lining->km_to_wear_out) << " km (its " << ends_by_words(g.lining->ends_by) << ")\n";
  } else {
    os << "every lined gear outlives it\n";
  }
  for (const commands::GearLife& g : r.gears)
    if (g.worn_lock && !g.worn_lock->satisfied())
      os << "gear " << g.gear << "'s cone, worn to its end of life, locks: cone_lock_end_of_life margin " << std::setprecision(1) << g.worn_lock->margin * 100
         << " % (" << g.worn_lock->detail << ")\n";
  for (const commands::GearLife& g : r.gears)
    if (g.worn_blocking && !g.worn_blocking->satisfied())
      os << "gear " << g.gear << "'s ring, worn to its end of life, unblocks early: blocking_end_of_life margin " << std::setprecision(1)
         << g.worn_blocking->margin * 100 << " % (" << g.worn_blocking->detail << ")\n";
  os << "(docs/model.md section 18: each surface's work (M51), its wear and the axial reserve it uses (M52), km to wear-out (M53), "
        "the worn cone's lock margin (M58), the worn design shift (M62) and blocking (M63))\n\n";
  os << "  gear  sleeve  work J/km  energy MJ  reserve used mm  left mm  coating left mm  km to wear-out  ends by       worn lock  worn block  worn ms  verdict\n";
  for (const commands::GearLife& g : r.gears) {
    os << std::setw(6) << g.gear << std::setw(8) << (g.synchroniser.empty() ? "-" : common::one_line(g.synchroniser)) << std::setw(11)
       << std::setprecision(1) << g.friction_work_j_per_km;
    if (!g.lining) {
      os << "  (no [lining]: not judged)\n";
      continue;
    }
    const life::LiningLife& l = *g.lining;
    os << std::setw(11) << std::setprecision(2) << l.energy_j / 1e6 << std::setw(17) << std::setprecision(3) << l.reserve_used_m * 1e3
       << std::setw(9) << l.reserve_left_m * 1e3 << std::setw(17) << l.coating_left_m * 1e3 << std::setw(16) << km_text(l.km_to_wear_out) << "  "
       << std::left << std::setw(14) << ends_by_words(l.ends_by) << std::right << std::setw(7) << std::setprecision(1)
       << g.worn_lock->margin * 100 << " %" << std::setw(10) << g.worn_blocking->margin * 100 << " %" << std::setw(9) << worn_time_text(g) << "  "
       << (!g.worn_lock->satisfied() ? "LOCKS WORN" : !g.worn_blocking->satisfied() ? "UNBLOCKS WORN" : l.outlives() ? "outlives" : "WEARS OUT") << "\n";
  }
  for (const commands::GearLife& g : r.gears)
    if (g.lining && g.unsynchronised > 0)
      os << "note: gear " << g.gear << ": "
         << (r.per_gear_counts ? std::string("its design shift does not engage: no work counted here")
                               : std::to_string(g.unsynchronised) + " engagement(s) the cone cannot synchronise do no work counted here")
         << "\n";
  for (const commands::GearLife& g : r.gears)
    if (g.ring_temperature)
      os << "gear " << g.gear << " burst (M60): " << g.ring_temperature->detail << "; ring_temperature margin " << std::setprecision(1)
         << g.ring_temperature->margin * 100 << " %" << (g.ring_temperature->satisfied() ? "" : " OVERHEATS") << "\n";
  for (const std::string& n : r.duty.notes) os << "note: " << n << "\n";
  return os.str();
}

} // namespace syncopt::report
