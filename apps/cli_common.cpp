#include "apps/cli_common.hpp"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace syncopt::apps {

cases::CaseSet load_cases(const CommonOptions& options) {
  const std::filesystem::path path = options.case_path.empty() ? cases::default_case_path() : std::filesystem::path(options.case_path);
  return cases::load_case_file(path, options.sets);
}

std::vector<const model::Case*> selected_gears(const cases::CaseSet& set, const std::string& choice) {
  std::vector<const model::Case*> gears;
  if (choice == "all") {
    for (const model::Case& c : set.gears) gears.push_back(&c);
  } else {
    gears.push_back(&set.gear(std::stoi(choice)));
  }
  return gears;
}

void OutputFiles::add(const std::string& name, std::string content) { files_.emplace_back(name, std::move(content)); }

std::vector<std::filesystem::path> OutputFiles::commit() const {
  std::filesystem::create_directories(dir_);
  std::vector<std::filesystem::path> written;
  for (const auto& [name, content] : files_) {
    const std::filesystem::path final_path = dir_ / name;
    const std::filesystem::path temp_path = dir_ / ("." + name + "." + std::to_string(::getpid()) + ".tmp");
    {
      std::ofstream out(temp_path, std::ios::binary | std::ios::trunc);
      out << content;
      out.close();
      if (!out) {
        std::filesystem::remove(temp_path);
        throw std::runtime_error("cannot write " + temp_path.string());
      }
    }
    std::filesystem::rename(temp_path, final_path);
    written.push_back(final_path);
  }
  return written;
}

} // namespace syncopt::apps
