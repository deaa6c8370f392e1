#pragma once
// The one table of optimiser back ends: each adapter file describes itself (name, what it can
// do, its algorithms, its solve and version); optim/backends.cpp lists the descriptions. The
// names the CLI and Python accept, the dispatch of solve(), the versions in provenance and the
// figures' line styles read the table. Adding a back end: its adapter file with its
// `describe_...()`, an id in `Backend`, one line in backends.cpp.

#include <string>
#include <string_view>
#include <vector>

#include "syncopt/optim/solve.hpp"

namespace syncopt::optim {

class Recorder;

/// What one start of a back end returns (the record is the Recorder's).
struct BackendOutcome {
  SolveStatus status = SolveStatus::Failed; ///< converged, iteration_limit, failed (infeasible: Ipopt only)
  std::string message;
  std::vector<double> u; ///< scaled point the back end returned
  std::vector<double> multipliers;
};

struct BackendCapabilities {
  bool bounds = true;          ///< keeps the variables inside their bounds
  bool constraints = true;     ///< inequality constraints (margins >= 0)
  bool uses_gradients = false; ///< asks for gradients (closed form where the problem has them, else differences)
  bool multipliers = false;    ///< returns the constraints' multipliers
};

struct BackendInfo {
  Backend id;
  std::string_view name;                    ///< as options and outputs spell it: "nlopt"
  std::string_view summary;                 ///< one line for --help
  BackendCapabilities can;
  std::vector<std::string_view> algorithms; ///< the choices of its algorithm option, the first the default; empty: none
  BackendOutcome (*solve)(Recorder& rec, const SolverOptions& options, const std::vector<double>& u0);
  std::string (*version)();
};

/// Every back end, in Backend order.
const std::vector<BackendInfo>& backends();
const BackendInfo& info_of(Backend b);
/// The names, in the table's order ("nlopt", "ipopt").
std::vector<std::string> backend_names();
/// Whether `b` has the algorithm `name` (empty is its default: every back end has that).
bool offers_algorithm(const BackendInfo& b, std::string_view name);
/// The algorithm `b` runs for `name`: `name`, or the back end's default where it is empty ("" for
/// a back end without a choice).
std::string_view resolved_algorithm(const BackendInfo& b, std::string_view name);
/// The first back end of the table that has `capability` (prices needs multipliers), or nullptr.
const BackendInfo* backend_with(bool BackendCapabilities::*capability);

} // namespace syncopt::optim
