#pragma once
// The figures of a study (`study --out`): the engagement-time distribution, the failed fraction
// against each sampled key, and a scatter matrix of the keys that drive failure most.

#include <vector>

#include "syncopt/report/gnuplot.hpp"
#include "syncopt/study/runner.hpp"

namespace syncopt::report {

/// engagement_time, failure_by_key and (two keys or more) scatter_matrix, each .svg and .png.
std::vector<Figure> study_figures(const study::StudySummary& summary, const study::StudyPlan& plan);

} // namespace syncopt::report
