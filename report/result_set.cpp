#include "syncopt/report/result_set.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include "syncopt/report/interrupt.hpp"

namespace syncopt::report {

void OutputFiles::add(const std::string& name, std::string content) { files_.emplace_back(name, std::move(content)); }

namespace {

std::filesystem::path absolute_of(const std::filesystem::path& dir, const std::string& option) {
  std::error_code ec;
  std::filesystem::path abs = std::filesystem::absolute(dir, ec);
  if (ec) throw OutputError(option + " " + dir.string() + ": " + ec.message());
  abs = abs.lexically_normal();
  if (!abs.has_filename()) abs = abs.parent_path(); // "out/" names "out"
  return abs;
}

// A new directory beside `dir` (same file system, so a rename can swap it in).
std::filesystem::path make_sibling(const std::filesystem::path& dir, const std::string& option) {
  std::string pattern = (dir.parent_path() / ("." + dir.filename().string() + ".syncopt-XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    throw OutputError(option + " " + dir.string() + ": cannot create a directory in " + dir.parent_path().string() + ": " +
                      std::strerror(errno));
  return pattern;
}

} // namespace

void check_output_dir(const std::filesystem::path& given, const std::string& option) {
  namespace fs = std::filesystem;
  const fs::path dir = absolute_of(given, option);
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(dir, ec);
  if (fs::exists(status)) {
    if (fs::is_symlink(status))
      throw OutputError(option + " " + given.string() + " is a symbolic link; give the directory it points to, or a new one (a "
                        "result directory is replaced whole, which would replace the link)");
    if (!fs::is_directory(status))
      throw OutputError(option + " " + given.string() + " exists and is not a directory; give a new directory");
    const bool empty = fs::is_empty(dir, ec);
    if (ec) throw OutputError(option + " " + given.string() + ": cannot read it: " + ec.message());
    if (!empty && !fs::exists(dir / OutputFiles::kMarker))
      throw OutputError(option + " " + given.string() +
                        " holds files syncopt did not write; give a new or empty directory, or an earlier result "
                        "directory (it is replaced whole)");
    if (!empty) { // a result directory: every entry must be one the marker lists as written
      std::ifstream marker(dir / OutputFiles::kMarker, std::ios::binary);
      std::string line;
      std::set<std::string> written;
      std::getline(marker, line); // the marker's sentence
      while (std::getline(marker, line))
        if (!line.empty()) written.insert(line);
      for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name != OutputFiles::kMarker && !written.count(name))
          throw OutputError(option + " " + given.string() + " is an earlier result directory, but '" + name +
                            "' in it was not written by syncopt (the next run replaces the directory whole and would "
                            "delete it); move it out, or give another directory");
      }
      if (ec) throw OutputError(option + " " + given.string() + ": cannot read it: " + ec.message());
    }
  }
  fs::create_directories(dir.parent_path(), ec);
  if (ec) throw OutputError(option + " " + given.string() + ": cannot create " + dir.parent_path().string() + ": " + ec.message());
  fs::remove(make_sibling(dir, option), ec); // proves that commit() will be able to stage the set
}

std::vector<std::filesystem::path> OutputFiles::commit() const {
  namespace fs = std::filesystem;
  check_output_dir(dir_, option_);
  const fs::path dir = absolute_of(dir_, option_);
  const TemporaryPath stage(make_sibling(dir, option_));
  auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream out(stage.path() / name, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) throw OutputError("cannot write " + (dir_ / name).string() + ": " + std::strerror(errno) + "; nothing was written");
  };
  for (const auto& [name, content] : files_) write(name, content);
  // The marker lists what syncopt wrote, so a file someone adds later is never deleted unseen.
  std::string manifest = "a result set written by syncopt; the directory is replaced whole by the next run; its files:\n";
  for (const auto& [name, content] : files_) manifest += name + "\n";
  write(kMarker, manifest);
  std::error_code ec;
  fs::permissions(stage.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                    fs::perms::others_read | fs::perms::others_exec, ec);
  {
    const auto hold = hold_interruption(); // a swap is never interrupted halfway
    const bool replace = fs::exists(fs::symlink_status(dir));
    const int rc = replace ? ::renameat2(AT_FDCWD, stage.path().c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE)
                           : ::rename(stage.path().c_str(), dir.c_str());
    if (rc != 0) throw OutputError("cannot move the result set into " + dir_.string() + ": " + std::strerror(errno) + "; nothing was written");
  } // the stage now holds the previous set (or nothing): removed with it
  std::vector<fs::path> written;
  for (const auto& [name, content] : files_) written.push_back(dir_ / name);
  return written;
}

} // namespace syncopt::report
