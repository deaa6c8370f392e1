#pragma once
// Which assumed values decide the verdict (issue 22, item 5; model.md (M31)). Each number a case
// marks as assumed is moved over a plausible range (+-20 % by default, or a range given); every
// gear it reaches is screened linearly: the margins' derivatives by central differences over the
// design shift's engagements (the optimiser's evaluation), extrapolated to both ends of the
// range. Where the smallest margin is predicted to cross zero, or to come close, `check`'s own
// assessment is re-run at that end to confirm or refute it.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/assumptions.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/parallel/cancellation.hpp"

namespace syncopt::design {

/// A range for one key, in the key's file unit (a list of numbers: factors on every element).
struct AssumptionRange {
  std::string key;
  double low = 0, high = 0;
};

/// One end of the range, for one gear.
struct ScreenedEnd {
  double value = 0;               ///< the key's value there (a list: the factor)
  double predicted_margin = 0;    ///< the smallest margin, linear from the derivatives
  std::string predicted_deciding; ///< the constraint that has it
  std::optional<double> evaluated_margin; ///< the smallest margin evaluated at this end (the screen's margins, not linear)
  std::string evaluated_deciding;
  /// Of the way from the case's smallest margin to zero (>= 1: the verdict is predicted to change),
  /// the larger of the linear prediction's and the evaluated margin's.
  double share = 0;
  std::optional<bool> feasible;   ///< `check`'s verdict at this end, where re-run
  std::string limited_by;         ///< the relation that keeps this end nearer the value than the range asks
  std::string refused;            ///< not screened: the case refuses the difference step (why)
};

struct ScreenedGear {
  int gear = 0;
  bool feasible = false;  ///< `check`'s verdict at the case
  double margin = 0;      ///< the smallest margin of the screen at the case (engagement included)
  std::string deciding;   ///< its constraint
  ScreenedEnd low, high;
  bool flips() const;     ///< a re-run end whose verdict differs from the case's
};

struct ScreenedAssumption {
  cases::AssumedValue assumed;
  std::string key;        ///< as the schema names it (without "gears.N.")
  std::string unit;
  bool list = false;      ///< a list of numbers, moved as a whole by a factor
  double value = 0;       ///< in the key's unit (a list: 1)
  double low = 0, high = 0;
  bool given_range = false;
  std::vector<ScreenedGear> gears; ///< the gears that take this value (not overriding it)
  double share() const;   ///< the largest share over gears and ends
  bool flips() const;
};

struct AssumptionScreen {
  std::vector<ScreenedAssumption> ranked; ///< confirmed flips first, then by share
  std::vector<std::string> skipped;       ///< "key: why" (integers, texts, gears not selected)
  int confirmations = 0;                  ///< `check` assessments re-run
  double confirm_share = 0;               ///< ScreenOptions::confirm_share: "close to a change" from here
};

struct ScreenOptions {
  double relative_range = 0.2;          ///< +- of each value where no range is given
  std::vector<AssumptionRange> ranges;  ///< given ranges, by key as the file writes it
  std::vector<int> gears;               ///< empty: every gear
  int alignments = 8;                   ///< of the design shift in the linear screen
  double relative_step = 1e-3;
  double confirm_share = 0.5;           ///< re-run `check` at ends predicted this far or further
  int max_confirmations = 60;
  int threads = 1;
  const parallel::CancelToken* cancel = nullptr;
  std::function<void(std::size_t done, std::size_t total)> progress; ///< from one thread at a time
};

/// `source` resolved with `sets` is the case as checked; `assumed` its assumed values
/// (cases::assumed_values_of_file). Throws cases::CaseError for a given range outside its key's
/// accepted range or naming a key that is not assumed.
AssumptionScreen screen_assumptions(const cases::CaseSource& source, const std::vector<std::string>& sets,
                                    const std::vector<cases::AssumedValue>& assumed, const ScreenOptions& options);

} // namespace syncopt::design
