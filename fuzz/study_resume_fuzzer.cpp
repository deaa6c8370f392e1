// A study file's resume on arbitrary rows after this study's header: the rows it keeps are a
// prefix of whole rows, each this sampler's, or std::invalid_argument names the first that is
// not; never a crash. Nothing is simulated (rows_to_keep only reads and cuts the file).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "syncopt/common/input_error.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/study/runner.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const syncopt::model::Case nominal = syncopt::cases::load_case_file(SYNCOPT_CASES_DIR "/paper_4th_gear.toml").gear(4);
  static const syncopt::study::Sampler sampler = [] {
    syncopt::study::StudyPlan plan;
    plan.gear = 4;
    plan.samples = 16;
    plan.keys.push_back(syncopt::study::parse_uncertain_key("cone.angle_deg=normal:0.1"));
    return syncopt::study::Sampler(plan, nominal);
  }();
  static const std::filesystem::path csv =
      std::filesystem::temp_directory_path() / ("syncopt_fuzz_resume_" + std::to_string(::getpid()) + ".csv");
  static const struct Remove { // the scratch file goes with the process
    ~Remove() {
      std::error_code ignored;
      std::filesystem::remove(csv, ignored);
    }
  } remove_at_exit;
  {
    std::ofstream out(csv, std::ios::binary | std::ios::trunc);
    out << syncopt::study::csv_header(sampler);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const std::uint64_t kept = syncopt::study::rows_to_keep(sampler, csv);
    if (kept > sampler.samples()) std::abort();
  } catch (const syncopt::common::InputError&) {
  }
  return 0;
}
