// The [envelope] section of a case on arbitrary text (speeds, temperatures, weights, shifts,
// limits) after the shared sections of cases/dct6.toml: a case set or CaseError; and for each
// gear of an accepted case, envelope points whose weights are finite, non-negative and sum to 1.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/design/envelope.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = [] {
    std::ifstream in(SYNCOPT_CASES_DIR "/dct6.toml", std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    std::string t = text.str();
    // Without its [envelope] table: the fuzzer writes that one.
    const std::size_t at = t.find("[envelope]");
    const std::size_t next = t.find("\n[", at + 1);
    return t.substr(0, at) + t.substr(next + 1);
  }();
  const std::string text = base + "\n[envelope]\n" + std::string(reinterpret_cast<const char*>(data), size) + "\n";
  try {
    const syncopt::cases::CaseSet set = syncopt::cases::load_case_text(text, SYNCOPT_CASES_DIR "/fuzz_envelope.toml");
    for (const syncopt::model::Case& c : set.gears) {
      const auto points = syncopt::design::envelope_points(c);
      double total = 0;
      for (const auto& p : points) {
        if (!std::isfinite(p.weight) || p.weight < 0) std::abort();
        total += p.weight;
      }
      if (!points.empty() && std::abs(total - 1) > 1e-9) std::abort();
    }
  } catch (const syncopt::cases::CaseError&) {
  }
  return 0;
}
