#pragma once
// What an interrupted optimise keeps so that `--resume` goes on (optimise and optimise
// --transmission alike): every solve's evaluations as they are recorded, the records of the
// run being resumed, and the files that carry them (report/optimise_files.hpp).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "syncopt/apps/cli_common.hpp"
#include "syncopt/optim/evaluation_log.hpp"

namespace syncopt::apps {

class SolveRecords {
 public:
  /// Reads the interrupted run's records in `dir` (OutputError without --out, InputError
  /// "resume" when they are not that run's) and says on stderr how many, unless quiet.
  void resume_from(const CommonOptions& options, const std::string& fingerprint, const std::string& command);
  /// The records to replay, by solve key (empty without resume_from).
  const std::map<std::string, optim::EvaluationReplay>* replay() const { return &replay_; }
  /// Keeps each evaluation under its solve's key; safe from several solving threads.
  std::function<void(const std::string& solve, const optim::Evaluation&)> recorder();
  /// The fingerprint and one record file per solve, for the next --resume.
  void add_to(OutputFiles& files, const std::string& fingerprint) const;
  std::size_t recorded() const;

 private:
  std::map<std::string, optim::EvaluationReplay> replay_;
  std::map<std::string, std::vector<optim::Evaluation>> logs_;
  mutable std::mutex lock_;
};

} // namespace syncopt::apps
