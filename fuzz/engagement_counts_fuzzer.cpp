// The engagement-counts reader (`duty --counts`, `life --counts`, `check --transmission --counts`)
// on arbitrary CSV text, then its expansion over dct6's transmission: rates or a CaseError,
// nothing else; every kept row inside the layout and its ranges, their sum within the cap, and
// the expansion exactly each row's rounded count, at finite speeds.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/duty/engagement_counts.hpp"

namespace {
struct Dct6 {
  syncopt::cases::CaseSet set = syncopt::cases::load_case_file(std::string(SYNCOPT_CASES_DIR) + "/dct6.toml");
  // dct6: gears 1-6 alternate input shafts; sleeves 1/3 and 2/4 have two sides, 5 and 6 one.
  syncopt::duty::CountLayout layout{{1, 2, 1, 2, 1, 2}, {3, 4, 1, 2, 0, 0}};
};
const Dct6& dct6() {
  static const Dct6 d;
  return d;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Dct6& d = dct6();
  try {
    const syncopt::duty::EngagementRates r = syncopt::duty::parse_engagement_rates(text, "fuzz.csv", d.layout);
    if (r.rows.size() > syncopt::duty::kMaxCountRows) std::abort();
    double total = 0;
    long expected = 0;
    for (const syncopt::duty::EngagementRate& row : r.rows) {
      if (row.gear < 1 || row.gear > d.layout.gear_count()) std::abort();
      if (!std::isfinite(row.per_km) || row.per_km < 0 || !std::isfinite(row.engine_speed_rad_s)) std::abort();
      total += row.per_km;
      expected += std::lround(row.per_km * syncopt::duty::kCountsReferenceDistanceM / 1e3);
    }
    if (total > syncopt::duty::kMaxEngagementsPerKm * (1 + 1e-12)) std::abort();
    const syncopt::model::Case& front = d.set.gears.front();
    const syncopt::duty::EngagementCount c =
        syncopt::duty::expand_engagement_rates(r, front.transmission, *front.vehicle.tyre_rolling_radius_m, d.layout);
    if (static_cast<long>(c.engagements.size()) != expected) std::abort();
    for (const auto& e : c.engagements)
      if (!std::isfinite(e.vehicle_speed_m_s) || e.vehicle_speed_m_s < 0 || e.gear < 1 || e.gear > d.layout.gear_count()) std::abort();
  } catch (const syncopt::cases::CaseError&) {
  }
  return 0;
}
