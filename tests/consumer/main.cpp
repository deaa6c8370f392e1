// One engagement of the installed default case through the installed library: prints the total
// engagement time in seconds with every digit (17 significant), for comparison with the CLI.
#include <cstdio>
#include <filesystem>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"

int main() {
  const std::filesystem::path file = std::filesystem::path(CONSUMER_CASES_DIR) / "paper_4th_gear.toml";
  const syncopt::cases::CaseSet set = syncopt::cases::load_case_file(file);
  const syncopt::model::Case& c = set.gear(set.default_gear);
  const auto drag = syncopt::model::make_shift_drag(c);
  const syncopt::model::EngagementResult r = syncopt::model::EngagementSimulator(c, *drag, {}).simulate();
  if (r.outcome != syncopt::model::Outcome::Engaged) {
    std::fprintf(stderr, "consumer: the default case did not engage: %s\n", r.cause.c_str());
    return 1;
  }
  std::printf("%.17g\n", r.total_time_s);
  return 0;
}
