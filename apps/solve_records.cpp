#include "syncopt/apps/solve_records.hpp"

#include <iostream>

#include "syncopt/report/optimise_files.hpp"

namespace syncopt::apps {

void SolveRecords::resume_from(const CommonOptions& options, const std::string& fingerprint, const std::string& command) {
  if (options.out_dir.empty()) throw OutputError("--resume continues the interrupted run in --out DIR; give --out DIR");
  replay_ = report::read_resume(options.out_dir, fingerprint);
  if (options.quiet) return;
  std::size_t recorded = 0;
  for (const auto& [key, r] : replay_) recorded += r.size();
  std::cerr << command << ": resuming from " << recorded << " recorded evaluations of " << replay_.size() << " solves in "
            << options.out_dir << "\n";
}

std::function<void(const std::string&, const optim::Evaluation&)> SolveRecords::recorder() {
  return [this](const std::string& key, const optim::Evaluation& e) {
    std::lock_guard hold(lock_);
    logs_[key].push_back(e);
  };
}

void SolveRecords::add_to(OutputFiles& files, const std::string& fingerprint) const {
  std::lock_guard hold(lock_);
  files.add(report::kFingerprintFile, fingerprint);
  for (const auto& [key, evaluations] : logs_) files.add(report::resume_log_name(key), optim::evaluations_text(evaluations));
}

std::size_t SolveRecords::recorded() const {
  std::lock_guard hold(lock_);
  std::size_t n = 0;
  for (const auto& [key, evaluations] : logs_) n += evaluations.size();
  return n;
}

} // namespace syncopt::apps
