#pragma once
// How a command runs, the same from every front end (the CLI, Python): the thread cap, the
// cancellation token and the progress sink. A command's computation takes its typed options and
// this, and returns its typed result; the front ends only translate words and render.

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "syncopt/common/input_error.hpp"
#include "syncopt/parallel/cancellation.hpp"

namespace syncopt::commands {

struct RunControl {
  int threads = 0; ///< workers; 0: every core (parallel::run_parallel's rule)
  const parallel::CancelToken* cancel = nullptr; ///< once set, the command ends with parallel::Cancelled
  /// Items done (a count that never falls) of the total, with a note of the last or of the item
  /// under way ("gear 4 at -20 degC done"; empty: the note stays); called from the workers, one
  /// at a time, and once with done = 0 when the counted work begins (after the checks: a
  /// refused input reports no progress).
  std::function<void(std::size_t done, std::size_t total, const std::string& note)> progress;
  /// A line worth keeping about the run's course ("gear 1 fails; searching its smallest fix"),
  /// from the workers, one at a time; never results.
  std::function<void(const std::string& line)> say;
};

/// An option outside what the command accepts: `field` names the option as the options struct
/// does ("oil_temps_c"); the front ends name it in their words (--oil-temp, oil_temps_c=).
class OptionsError : public common::InputError {
 public:
  OptionsError(std::string field, const std::string& why) : common::InputError(std::move(field), why) {}
};

/// An options struct's IsValid from its problem(): true when there is none; else false with
/// `why` (if given) naming the field and its accepted range.
inline bool is_valid(const std::optional<OptionsError>& problem, std::string* why) {
  if (problem && why) *why = problem->what();
  return !problem;
}

} // namespace syncopt::commands
