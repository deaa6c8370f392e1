// The study's `--vary KEY=DISTRIBUTION` parser on arbitrary text, and a sampler built from what
// it accepts: a plan or std::invalid_argument, never a crash, a hang or another exception; every
// sample it draws lies in its key's accepted range.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "syncopt/common/input_error.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/study/sampling.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const syncopt::model::Case nominal = syncopt::cases::load_case_file(SYNCOPT_CASES_DIR "/paper_4th_gear.toml").gear(4);
  const std::string text(reinterpret_cast<const char*>(data), size);
  syncopt::study::StudyPlan plan;
  plan.gear = 4;
  plan.samples = 4;
  try {
    plan.keys.push_back(syncopt::study::parse_uncertain_key(text));
  } catch (const syncopt::common::InputError&) {
    return 0;
  }
  if (plan.keys.front().distribution == syncopt::study::Distribution::Values) plan.sampling = syncopt::study::Sampling::FullFactorial;
  try {
    const syncopt::study::Sampler sampler(plan, nominal);
    const syncopt::cases::KeySpec* spec = syncopt::cases::find_key(plan.keys.front().key);
    for (std::uint64_t k = 0; k < sampler.samples() && k < 8; ++k) {
      const double v = sampler.sample(k).values.front();
      if (!std::isfinite(v) || v < spec->min || v > spec->max) std::abort(); // outside the key's range
      std::string problem;
      (void)sampler.case_of(sampler.sample(k), &problem);
    }
  } catch (const syncopt::common::InputError&) {
  }
  return 0;
}
