// The measured-trace reader (`calibrate`, `validate`) on arbitrary CSV text: a trace or a
// CaseError, nothing else; every value it keeps finite and inside its channel's range.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "syncopt/calibration/measured_trace.hpp"
#include "syncopt/cases/case_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const syncopt::calibration::MeasuredTrace t = syncopt::calibration::parse_measured_trace(text, "fuzz.csv");
    for (std::size_t k = 1; k < t.time_s.size(); ++k)
      if (!(t.time_s[k] > t.time_s[k - 1])) std::abort();
    for (const auto& [channel, values] : t.channels) {
      const auto& spec = syncopt::calibration::spec_of(channel);
      if (values.size() != t.time_s.size()) std::abort();
      for (double v : values)
        if (!std::isfinite(v) || v < spec.min || v > spec.max) std::abort();
    }
  } catch (const syncopt::cases::CaseError&) {
  }
  return 0;
}
