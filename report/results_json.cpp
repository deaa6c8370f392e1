#include "syncopt/report/results_json.hpp"

#include <cmath>
#include <sstream>

#include "syncopt/design/window.hpp"

#include "syncopt/design/sensitivity.hpp"

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/report/provenance.hpp"
#include "syncopt/study/runner.hpp"

namespace syncopt::report {
namespace {

nlohmann::json constraint_to_json(const constraints::ConstraintResult& r) {
  nlohmann::json j = {{"name", r.name}, {"satisfied", r.satisfied()}, {"margin", r.margin}, {"value", r.value},
                      {"limit", r.limit}, {"unit", r.unit}, {"detail", r.detail}, {"worst_point", nullptr}};
  if (r.worst)
    j["worst_point"] = {{"what", r.worst->what},
                        {"previous_gear", r.worst->previous_gear},
                        {"shift", r.worst->upshift ? "up" : "down"},
                        {"engine_speed_rpm", r.worst->engine_speed_rpm},
                        {"oil_temp_c", r.worst->oil_temp_c}};
  return j;
}

// What "feasible" covers of the tooth alignments: the pitch sample's engaged fraction and every run.
nlohmann::json alignments_to_json(const constraints::AlignmentCoverage& c) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : c.runs)
    runs.push_back({{"what", r.what},
                    {"alignment_rad", r.alignment_rad},
                    {"outcome", model::name_of(r.result.outcome)},
                    {"indexing_case", model::name_of(r.result.indexing_case)},
                    {"total_time_s", number_or_null(r.result.total_time_s)},
                    {"cause", r.result.cause}});
  nlohmann::json bands = nlohmann::json::array();
  for (const auto& b : c.bands.bands)
    bands.push_back({{"from_rad", b.from_rad}, {"to_rad", b.to_rad}, {"fraction", b.width_rad() / c.bands.pitch_rad}, {"outcome", model::name_of(b.outcome)}});
  return {{"pitch_samples", c.pitch_samples},
          {"pitch_engaged_fraction", c.pitch_samples ? static_cast<double>(c.pitch_engaged()) / c.pitch_samples : 0.0},
          {"all_engaged", c.all_engaged()},
          {"runs", runs},
          {"scanned", c.bands.scanned},
          {"failing_fraction", c.bands.failing_fraction()},
          {"allowed_failing_fraction", c.allowed_failing_fraction},
          {"acceptable", c.acceptable()},
          {"failing_bands", bands}};
}

} // namespace

nlohmann::json assessment_to_json(const constraints::GearAssessment& a) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : a.constraints) {
    nlohmann::json j = constraint_to_json(r);
    // geometry is one constraint here and several conditions in the optimiser: name them alike.
    if (r.name == constraints::names::kGeometry) {
      j["conditions"] = nlohmann::json::array();
      for (const auto& t : constraints::geometry_terms(a.design))
        j["conditions"].push_back({{"name", t.condition}, {"margin", t.margin}, {"value", t.value}, {"limit", t.limit},
                                   {"unit", t.unit}, {"detail", t.detail}});
    }
    list.push_back(j);
  }
  const model::EngagementResult& design = a.shifts.front().result;
  return {{"gear", a.design.gear.number},
          {"feasible", a.feasible},
          {"engagement_time_s", number_or_null(a.engagement_time_s)}, // at the case's alignment
          {"mean_engagement_time_s", number_or_null(a.mean_engagement_time_s())}, // over the pitch sample, as prices and sensitivity
          {"mean_over_alignments", a.alignments.pitch_samples},
          {"scope", constraints::scope_text(a)}, // what the verdict covers
          {"sync_time_s", number_or_null(design.sync_time_s)},
          {"design_shift_outcome", model::name_of(design.outcome)},
          {"alignments", alignments_to_json(a.alignments)},
          {"constraints", list}};
}

nlohmann::json number_or_null(std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json design_json(const std::vector<double>& x, int cone_count) {
  nlohmann::json out = nlohmann::json::object();
  for (const model::DesignVariableInfo& v : model::design_variables()) out[std::string(v.name)] = x.at(model::index_of(v.id));
  out["cone_count"] = cone_count;
  return out;
}

namespace {

nlohmann::json envelope_json(const design::DesignEvaluation& e) {
  nlohmann::json list = nlohmann::json::array();
  const double rpm = model::kRpmPerRadS;
  for (const design::PointResult& p : e.points)
    list.push_back(nlohmann::json{{"shift", std::to_string(p.point.previous_gear) + "-" + std::to_string(e.design.gear.number) +
                                  (p.point.upshift ? " upshift" : " downshift")},
                    {"engine_speed_rpm", p.point.engine_speed_rad_s * rpm},
                    {"oil_temp_c", p.point.oil_temperature_k - model::kCelsiusToKelvin},
                    {"friction", design::name_of(p.point.friction)},
                    {"weight", p.point.weight},
                    {"total_time_s", p.time_s},
                    {"slowest_alignment_s", p.slowest_s},
                    {"time_limit_s", p.point.time_limit_s},
                    {"failed_alignments", p.failed_alignments},
                    {"outcome", model::name_of(p.outcome)}});
  return list;
}

} // namespace

nlohmann::json optimum_json(const design::GearOptimum& g) {
  nlohmann::json margins = nlohmann::json::object();
  for (size_t i = 0; i < g.names.size(); ++i) margins[g.names[i]] = g.result.values.constraints[i];
  nlohmann::json multipliers = nlohmann::json::object();
  for (size_t i = 0; i < g.result.multipliers.size() && i < g.names.size(); ++i) multipliers[g.names[i]] = g.result.multipliers[i];
  const auto& x = g.result.x;
  return {{"gear", g.gear},
          {"solver", optim::name_of(g.backend)},
          {"status", optim::name_of(g.result.status)},
          {"message", g.result.message},
          {"design", design_json(x, g.cone_count)},
          {"objective_s", g.evaluation.objective_s}, // worst: the largest point time itself, not the epigraph variable
          {"baseline_objective_s", g.baseline_objective_s},
          {"baseline_feasible", g.baseline_feasible}, // the case's design over the optimum's own scope
          {"baseline_failing", g.baseline_failing},
          // One verdict, the re-check's; what each stage said is named apart: the solver's status,
          // the solver's own feasibility of its returned point, the re-check, the rounded design.
          {"feasible", g.recheck_feasible},
          {"solver_feasible", g.result.feasible},
          {"recheck_feasible", g.recheck_feasible},
          {"failed_alignments", g.failed_alignments()},
          {"objective", design::name_of(g.objective)},
          {"manufacturable", {{"design", design_json(g.rounded.x, g.cone_count)},
                              {"objective_s", g.rounded.evaluation.objective_s},
                              {"feasible", g.rounded.feasible}}},
          {"envelope", envelope_json(g.evaluation)},
          {"active_constraints", g.active_constraints()},
          {"margins", margins},
          {"multipliers_s", multipliers},
          {"evaluations", g.evaluations},
          {"wall_s", g.wall_s}};
}

nlohmann::json sweep_point_json(const std::string& value, const model::EngagementResult& r) {
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& ph : r.phases) phases.push_back({{"name", model::name_of(ph.phase)}, {"start_s", ph.start_s}, {"end_s", ph.end_s}});
  return {{"value", value},
          {"outcome", model::name_of(r.outcome)},
          {"total_time_s", number_or_null(r.total_time_s)},
          {"sync_time_s", number_or_null(r.sync_time_s)},
          {"phases", phases}};
}

nlohmann::json optimise_json(const cases::CaseSet& set, const design::OptimiseOptions& o, const std::vector<design::GearOptimum>& results) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& g : results) list.push_back(optimum_json(g));
  return with_provenance({{"case", set.source}, {"seed", o.seed}, {"objective", design::name_of(o.objective)},
                          {"versions", optim::backend_versions()}, {"gears", list}},
                         set);
}

nlohmann::json sensitivity_json(const design::GearSensitivity& g, double relative_step) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const design::ParameterSensitivity& p : g.parameters) {
    nlohmann::json margins = nlohmann::json::object();
    nlohmann::json analytic = nlohmann::json::array();
    for (const design::MarginDerivative& m : p.d_margins) {
      margins[m.constraint] = m.derivative;
      if (m.analytic) analytic.push_back(m.constraint);
    }
    parameters.push_back({{"key", p.key},
                          {"unit", p.unit},
                          {"value", p.value},
                          {"d_objective", p.d_objective},
                          {"d_objective_error", p.error},
                          {"elasticity", p.elasticity},
                          {"step", p.step},
                          {"one_sided", p.one_sided},
                          {"d_margins", margins},
                          {"analytic_margins", analytic}});
  }
  nlohmann::json margins = nlohmann::json::object();
  for (const auto& r : g.constraints) margins[r.name] = r.margin;
  return {{"gear", g.gear},
          {"objective", design::name_of(g.objective)},
          {"objective_s", g.objective_s},
          {"relative_step", relative_step},
          {"margins", margins},
          {"parameters", parameters}};
}

namespace {

nlohmann::json marker_json(const std::optional<design::WindowMarker>& m, const design::DesignWindow& w) {
  if (!m) return nullptr;
  return {{w.x.info->case_key, m->at[0]}, {w.y.info->case_key, m->at[1]}, {"feasible", m->feasible}, {"time_s", number_or_null(m->time_s)}};
}

} // namespace

nlohmann::json window_json(const design::DesignWindow& w) {
  nlohmann::json boundaries = nlohmann::json::array();
  for (const design::WindowBoundary& b : w.boundaries) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& line : b.lines) {
      nlohmann::json points = nlohmann::json::array();
      for (const design::PlanePoint& p : line) points.push_back({p[0], p[1]});
      lines.push_back(points);
    }
    boundaries.push_back({{"condition", b.condition}, {"simulated", b.simulated}, {"polylines", lines}});
  }
  auto axis = [](const design::BoundedVariable& v) {
    return nlohmann::json{{"key", v.info->case_key}, {"unit", v.unit()}, {"lower", v.lower}, {"upper", v.upper}, {"value", v.value}};
  };
  return {{"gear", w.gear},
          {"x", axis(w.x)},
          {"y", axis(w.y)},
          {"fine_grid", w.fine},
          {"coarse_grid", w.coarse},
          {"feasible_fraction", w.feasible_fraction},
          {"violated_everywhere", w.violated_everywhere},
          {"boundaries", boundaries},
          {"design", marker_json(w.design, w)},
          {"optimum", marker_json(w.optimum, w)},
          {"fix", marker_json(w.fix, w)}};
}

nlohmann::json pareto_json(const design::Front& front, const model::Case& c, const std::string& versus, const std::string& objective,
                           double baseline_objective_s, double baseline_measure, double relative_noise) {
  const std::string measure = design::measure_key(front.measure);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : front.points)
    list.push_back({{"design", design_json(p.x, c.cone.count)},
                    {"objective_s", p.objective_s},
                    {measure, p.measure},
                    {"epsilon", std::isfinite(p.epsilon) ? nlohmann::json(p.epsilon) : nlohmann::json(nullptr)},
                    {"solver", optim::name_of(p.backend)},
                    {"status", optim::name_of(p.status)},
                    {"feasible", p.feasible}});
  return {{"gear", c.gear.number},
          {"versus", versus},
          {"objective", objective},
          {"front", list},
          {"trade_off", design::has_trade_off(front, relative_noise)},
          {"knee", front.knee >= 0 ? nlohmann::json(front.knee) : nlohmann::json(nullptr)},
          {"baseline", {{"objective_s", baseline_objective_s}, {measure, baseline_measure}}},
          {"solves", front.solves},
          {"dropped", front.dominated}};
}

namespace {
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
} // namespace

nlohmann::json study_summary_json(const study::Sampler& sampler, const study::StudySummary& s) {
  const study::StudyPlan& plan = sampler.plan();
  nlohmann::json keys = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.keys.size(); ++i)
    keys.push_back({{"key", plan.keys[i].key}, {"distribution", study::distribution_text(plan.keys[i])}, {"nominal", sampler.nominal_value(i)}});
  nlohmann::json outcomes = nlohmann::json::array();
  for (const auto& share : s.outcomes)
    outcomes.push_back({{"outcome", share.outcome}, {"count", share.count}, {"fraction", share.fraction},
                        {"interval_95", {share.interval.low, share.interval.high}}});
  nlohmann::json quantiles = nlohmann::json::object();
  for (std::size_t i = 0; i < s.total_time_quantiles_s.size(); ++i) {
    std::ostringstream name;
    name << study::kQuantiles[i];
    quantiles[name.str()] = finite_or_null(s.total_time_quantiles_s[i]);
  }
  nlohmann::json violations = nlohmann::json::array();
  for (std::size_t m = 0; m < s.violations.size(); ++m)
    violations.push_back({{"constraint", s.violations[m].outcome}, {"below_zero", s.violations[m].count},
                          {"fraction", s.violations[m].fraction}, {"interval_95", {s.violations[m].interval.low, s.violations[m].interval.high}},
                          {"smallest_margin", finite_or_null(s.smallest_margins[m])}});
  nlohmann::json influences = nlohmann::json::array();
  for (const auto& k : s.influences)
    influences.push_back({{"key", k.key}, {"failure_rank_correlation", finite_or_null(k.failure_rank_correlation)},
                          {"time_rank_correlation", finite_or_null(k.time_rank_correlation)}});
  std::vector<std::string> feasible_constraints; // what "feasible" asks of a sample besides engaging
  for (const constraints::ConstraintSpec* spec : sampler.constraints()) feasible_constraints.emplace_back(spec->name);
  return {{"gear", plan.gear},
          {"samples", s.samples},
          {"seed", plan.seed},
          {"sampling", common::name_of(plan.sampling)},
          {"keys", keys},
          {"alignment", plan.alignment_rad ? nlohmann::json(*plan.alignment_rad) : nlohmann::json("uniform over one pitch")},
          {"feasible", {{"count", s.feasible},
                        {"fraction", s.samples ? static_cast<double>(s.feasible) / static_cast<double>(s.samples) : 0.0},
                        {"interval_95", {s.feasible_interval.low, s.feasible_interval.high}},
                        {"engaged_infeasible", s.engaged_infeasible},
                        {"constraints", feasible_constraints}}},
          {"outcomes", outcomes},
          {"engaged", s.engaged},
          {"total_time_s", {{"mean", finite_or_null(s.mean_total_time_s)}, {"quantiles", quantiles}}},
          {"influences", influences},
          {"margins", plan.margins ? violations : nlohmann::json(nullptr)}};
}

nlohmann::json maps_json(const commands::MapsResult& r) {
  const model::Case& c = *r.gear;
  // The two angles the maps span, named and converted by the design-variable table.
  model::Case own = c; // the table reads through a non-const accessor
  nlohmann::json design = {{"cone_friction", c.cone.friction_dynamic}, {"cone_count", c.cone.count},
                           {"chamfer_friction", c.chamfer.friction}, {"radius_ratio", r.radius_ratio},
                           {"pi_c", r.pi_cone}, {"pi_i", r.pi_index}};
  for (const model::DesignVariable v : {model::DesignVariable::ConeAngle, model::DesignVariable::ChamferAngle}) {
    const model::DesignVariableInfo& info = model::info_of(v);
    design[std::string(info.name)] = info.si(own) / info.si_per_unit;
  }
  return {{"gear", c.gear.number},
          {"design", design},
          {"pi_c_map", "cone angle 6-10 deg x cone friction 0.06-0.16 (pi_c.csv)"},
          {"pi_i_map", "chamfer angle 55-75 deg x chamfer friction 0-0.1 at the design's R_I / R_C (pi_i.csv)"},
          {"case", r.source}};
}

} // namespace syncopt::report
