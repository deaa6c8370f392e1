#pragma once
// optimise's files: each solve's evaluations as CSV, the convergence figure, and what an
// interrupted run keeps so that a resumed one answers the same points from its records (the
// fingerprint of the case and the options, one record file per solve).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/optim/evaluation_log.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

/// Every evaluation of one solve: index, start, the design variables, the objective, each
/// constraint's margin, ok, feasible.
std::string evaluations_csv(const design::GearOptimum& g);

/// The best feasible objective against evaluations, each gear and solver (convergence.svg/.png).
std::vector<Figure> convergence_figures(const std::vector<design::GearOptimum>& all);

inline constexpr const char* kFingerprintFile = "resume.fingerprint";

/// What a resumed run must share with the interrupted one for its records to answer the same
/// points: the resolved case and every option that changes a solve's path, as the typed options
/// have it (a default spelt out is the same run as the default left out). `gear`: the choice as given.
std::string resume_fingerprint(const cases::CaseSet& set, const std::string& gear, const design::OptimiseOptions& o);

/// The file name of a solve's records ("resume_gear4_nlopt_cones1.evaluations").
std::string resume_log_name(const std::string& solve_key);

/// The records of the interrupted run in `dir`, by solve key; common::InputError ("resume") when
/// `dir` holds none, they were made by another case or other options, or a record is not one.
std::map<std::string, optim::EvaluationReplay> read_resume(const std::filesystem::path& dir, const std::string& fingerprint);

} // namespace syncopt::report
