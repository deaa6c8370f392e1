#pragma once
// optimise's files: each solve's evaluations as CSV, the convergence figure, and what an
// interrupted run keeps so that a resumed one answers the same points from its records (the
// fingerprint of the case and the options, one record file per solve).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/transmission_optimum.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/optim/evaluation_log.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

/// Every evaluation of one solve: index, start, the design variables, the objective, each
/// constraint's margin, ok, feasible.
std::string evaluations_csv(const design::GearOptimum& g);

/// The manufacturing grid as the design-variable table gives it, each step once with its unit:
/// "0.01 deg and 0.1 mm" (`joint` " and "), "0.01 deg / 0.1 mm".
std::string manufacturing_grid_words(const std::string& joint);

/// A solve's optimised case file: the design as a drawing states it, on the manufacturing grid
/// where a grid point around the optimum passes the re-check, else the exact optimum, its header
/// saying which, the back end, the seed and the source case.
std::string optimised_case_file(const design::GearOptimum& g, unsigned seed, const std::string& source);

/// The best feasible objective against evaluations, each gear and solver (convergence.svg/.png).
std::vector<Figure> convergence_figures(const std::vector<design::GearOptimum>& all);

inline constexpr const char* kFingerprintFile = "resume.fingerprint";

/// What a resumed run must share with the interrupted one for its records to answer the same
/// points: the resolved case and every option that changes a solve's path, as the typed options
/// have it (a default spelt out is the same run as the default left out). `gear`: the choice as given.
std::string resume_fingerprint(const cases::CaseSet& set, const std::string& gear, const design::OptimiseOptions& o);

/// The same for `optimise --transmission`: the resolved case, the cycle file's bytes and every
/// option that changes a solve's path.
std::string transmission_resume_fingerprint(const cases::CaseSet& set, const commands::TransmissionOptimiseOptions& o);

/// The file name of a solve's records ("resume_gear4_nlopt_cones1.evaluations").
std::string resume_log_name(const std::string& solve_key);

/// The records of the interrupted run in `dir`, by solve key; common::InputError ("resume") when
/// `dir` holds none, they were made by another case or other options, or a record is not one.
std::map<std::string, optim::EvaluationReplay> read_resume(const std::filesystem::path& dir, const std::string& fingerprint);

} // namespace syncopt::report
