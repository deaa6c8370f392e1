#pragma once
// The JSON of results, as `--json` prints them and the Python module returns them: one writer
// per result, shared by the CLI and the module (the keys are the README's data contract).

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/model/engagement.hpp"

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/maps.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/design/pareto.hpp"
#include "syncopt/design/sensitivity.hpp"
#include "syncopt/design/window.hpp"
#include "syncopt/study/runner.hpp"

namespace syncopt::report {

/// A value a run may not have reached: the number, or null.
nlohmann::json number_or_null(std::optional<double> v);

/// A design: each design variable by the table's name (in its unit), and the cone count.
nlohmann::json design_json(const std::vector<double>& x, int cone_count);

/// One gear's assessment as `check --json` prints it.
nlohmann::json assessment_to_json(const constraints::GearAssessment& a);

/// One optimum as `optimise --json` lists it, and the whole run with its provenance.
nlohmann::json optimum_json(const design::GearOptimum& g);
/// One gear of `sensitivity --json`: the objective, margins and each parameter's derivatives.
nlohmann::json sensitivity_json(const design::GearSensitivity& g, double relative_step);
/// One window of `window --json`: axes, zero-margin polylines, feasible share, markers.
nlohmann::json window_json(const design::DesignWindow& w);
/// `pareto --json` without its case and provenance: the front's points, trade-off, knee,
/// the case design's baseline; `relative_noise` as design::has_trade_off takes it.
nlohmann::json pareto_json(const design::Front& front, const model::Case& c, const std::string& versus, const std::string& objective,
                           double baseline_objective_s, double baseline_measure, double relative_noise);
/// `study --json`'s summary of the rows: keys, feasible share, outcomes, times, influences,
/// margins (the run's own fields, its timing and provenance, are the caller's).
nlohmann::json study_summary_json(const study::Sampler& sampler, const study::StudySummary& s);
/// `maps --json` without its provenance: the design's Pi_C and Pi_I and what the maps span.
nlohmann::json maps_json(const commands::MapsResult& r);
/// One value of `sweep --json`'s points: the value as given, outcome, times, phases.
nlohmann::json sweep_point_json(const std::string& value, const model::EngagementResult& r);
nlohmann::json optimise_json(const cases::CaseSet& set, const design::OptimiseOptions& o, const std::vector<design::GearOptimum>& results);

} // namespace syncopt::report
