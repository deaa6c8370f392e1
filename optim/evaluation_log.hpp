#pragma once
// The evaluations of a solve as text that restores every bit (hexadecimal floats), and a replay
// of them: a solve started again with the same problem and options asks for the same points in
// the same order (every back end here is deterministic), so each recorded point is answered from
// the record instead of the model, and the solve goes on from where it was stopped.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/optim/solve.hpp"

namespace syncopt::optim {

/// One evaluation a line: start, the variables, the objective, the margins, ok, the error.
std::string evaluations_text(const std::vector<Evaluation>& evaluations);

/// The evaluations of evaluations_text(); std::invalid_argument naming `what` and the line of
/// anything else (a truncated last line, written while the run was killed, is left out).
std::vector<Evaluation> evaluations_from_text(const std::string& text, const std::string& what);

/// Recorded values by their exact point.
class EvaluationReplay {
 public:
  explicit EvaluationReplay(const std::vector<Evaluation>& evaluations);
  /// The recorded values at exactly x (the variables' own units), if any.
  const PointValues* find(const std::vector<double>& x) const;
  std::size_t size() const { return values_.size(); }

 private:
  std::map<std::vector<double>, PointValues> values_;
};

} // namespace syncopt::optim
