// The case loader on arbitrary file text: it must return a case or throw CaseError, never
// crash, hang, leak or throw anything else (libFuzzer reports an escaped exception as a crash).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "syncopt/cases/case_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)syncopt::cases::load_case_text(text, SYNCOPT_CASES_DIR "/fuzz_input.toml");
  } catch (const syncopt::cases::CaseError&) {
  }
  return 0;
}
