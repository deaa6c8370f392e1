// The `--set` parser on arbitrary overrides: each input line is one `key.path=value`, applied to
// the bundled transmission case. A case or a CaseError, nothing else.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"

namespace {

const std::string& transmission_text() {
  static const std::string text = [] {
    std::ifstream in(SYNCOPT_CASES_DIR "/dct6.toml", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> sets;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line) && sets.size() < 16;) sets.push_back(line);
  try {
    (void)syncopt::cases::load_case_text(transmission_text(), SYNCOPT_CASES_DIR "/dct6.toml", sets);
  } catch (const syncopt::cases::CaseError&) {
  }
  return 0;
}
