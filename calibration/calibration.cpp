#include "syncopt/calibration/calibration.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_relations.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/common/enum_names.hpp"
#include "syncopt/common/input_error.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/model/drag_torque.hpp"

namespace syncopt::calibration {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A rig trace may run on after the end stop, but not for many times the case's t_max.
constexpr double kLongestTraceOverMaxTime = 2.0;
// Phase ends as both traces show them: synchronism once the slip is within this fraction of
// its first value, the end stop once the sleeve is this close to its end position.
constexpr double kSynchronismSlipFraction = 0.02;
constexpr double kEndStopDistanceM = 1e-4;
// Identifiability (docs/decisions.md, Calibration).
constexpr double kCorrelationWarning = 0.95;
constexpr double kRelativeErrorWarning = 0.5;
// The residuals' finite differences (a relative step of 1e-5) need the model's own error well
// below it: at the default 1e-6 a fit crawls along a correlated valley for 50 iterations, at
// 1e-8 it converges in 6 (docs/decisions.md, Calibration).
constexpr double kComparisonRelativeTolerance = 1e-8;
constexpr double kUnseenResponse = 1e-6;
// Bounds on a fit's memory: the Jacobian is residuals x unknowns doubles (at most 160 MB).
constexpr std::size_t kMaxFittedValues = 32;
constexpr std::size_t kMaxResiduals = 500000;
// Residual variance of a fit whose noise is given: 1 when the model fits; above 2 with hundreds
// of residuals is far beyond chance (chi-square).
constexpr double kLackOfFitVariance = 2.0;
constexpr double kZ95 = 1.959963984540054; // two-sided 95 % of the normal distribution
constexpr double kTimeOffsetRangeS = 0.05;

// A number for a sentence: three significant digits.
std::string brief(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string key_of_offset(std::size_t trace) { return "trace[" + std::to_string(trace + 1) + "].time_offset_ms"; }

const cases::KeySpec& number_key(std::string_view key) {
  const cases::KeySpec* spec = cases::find_key(key);
  if (spec == nullptr) {
    std::vector<std::string> keys;
    for (const cases::KeySpec& k : cases::case_schema())
      if (k.kind == cases::ValueKind::Number) keys.emplace_back(k.path);
    const std::string meant = common::likely_meant(key, keys);
    throw common::InputError("fit", "'" + std::string(key) + "' is not a case key" + (meant.empty() ? "" : "; did you mean '" + meant + "'?") +
                                        " (`syncopt case check` prints every key with its unit)");
  }
  if (spec->kind != cases::ValueKind::Number)
    throw common::InputError("fit", "'" + std::string(key) + "' is not a number key; only numbers can be fitted");
  return *spec;
}

// The first time (interpolated) at which `values` reaches `threshold` going the way `rising` says.
std::optional<double> first_crossing(const std::vector<double>& t, const std::vector<double>& values, double threshold, bool rising) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    const bool past = rising ? values[k] >= threshold : values[k] <= threshold;
    if (!past) continue;
    if (k == 0) return t[0];
    const double a = values[k - 1], b = values[k];
    const double f = b != a ? (threshold - a) / (b - a) : 1.0;
    return t[k - 1] + std::clamp(f, 0.0, 1.0) * (t[k] - t[k - 1]);
  }
  return std::nullopt;
}

std::vector<PhaseEndComparison> phase_ends(const TraceComparison& tc, double cone_contact_m, double end_m) {
  std::vector<PhaseEndComparison> out;
  auto column = [&](Channel c) -> int {
    for (std::size_t k = 0; k < tc.channels.size(); ++k)
      if (tc.channels[k].channel == c) return static_cast<int>(k);
    return -1;
  };
  if (const int x = column(Channel::SleevePosition); x >= 0) {
    out.push_back({"cone_contact", first_crossing(tc.time_s, tc.measured[x], cone_contact_m, true),
                   first_crossing(tc.time_s, tc.simulated[x], cone_contact_m, true)});
    out.push_back({"end_stop", first_crossing(tc.time_s, tc.measured[x], end_m - kEndStopDistanceM, true),
                   first_crossing(tc.time_s, tc.simulated[x], end_m - kEndStopDistanceM, true)});
  }
  if (const int s = column(Channel::Slip); s >= 0) {
    auto magnitude = [](std::vector<double> v) {
      for (double& e : v) e = std::abs(e);
      return v;
    };
    const std::vector<double> m = magnitude(tc.measured[s]), sim = magnitude(tc.simulated[s]);
    out.push_back({"synchronism", first_crossing(tc.time_s, m, kSynchronismSlipFraction * m.front(), false),
                   first_crossing(tc.time_s, sim, kSynchronismSlipFraction * sim.front(), false)});
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    static const std::vector<std::string> order = {"cone_contact", "synchronism", "end_stop"};
    return std::find(order.begin(), order.end(), a.what) < std::find(order.begin(), order.end(), b.what);
  });
  return out;
}

bool fits_any_offset(const Manifest& m) {
  return std::any_of(m.traces.begin(), m.traces.end(), [](const TraceEntry& e) { return e.fit_time_offset; });
}

// The samples a trace compares: those up to its end_s.
std::size_t compared_samples(const TraceEntry& e, const MeasuredTrace& t) {
  if (!e.end_s) return t.time_s.size();
  return static_cast<std::size_t>(std::upper_bound(t.time_s.begin(), t.time_s.end(), *e.end_s) - t.time_s.begin());
}

// The residual weights of one trace: weight / standard deviation per channel.
struct TraceWeights {
  std::vector<double> per_channel; // in the trace's channel order
  std::vector<char> estimated;
  std::vector<double> sd;
};

// The ends of a fitted value's range that a relation of the case moved in: its message and key.
struct RelationEnds {
  std::string lower, upper, lower_key, upper_key;
};

} // namespace

class CalibrationProblem final : public optim::LeastSquaresProblem {
 public:
  // `cases`: each trace's case, resolved once; a fitted value is written into a copy with its
  // key's set_si and checked with the case's relations, not printed and re-read with the file.
  CalibrationProblem(const std::vector<model::Case>& cases, const Manifest& manifest, const std::vector<MeasuredTrace>& traces,
                     std::vector<optim::Variable> vars, std::vector<const cases::KeySpec*> keys, std::vector<int> offset_of_trace,
                     std::vector<TraceWeights> weights)
      : cases_(cases), manifest_(manifest), traces_(traces), vars_(std::move(vars)), keys_(std::move(keys)),
        offset_of_trace_(std::move(offset_of_trace)), weights_(std::move(weights)) {
    for (std::size_t i = 0; i < traces_.size(); ++i)
      count_ += static_cast<int>(compared_samples(manifest_.traces[i], traces_[i]) * traces_[i].channels.size());
    for (const model::Case& c : cases_) drags_.push_back(model::make_shift_drag(c));
  }
  std::vector<optim::Variable> variables() const override { return vars_; }
  int residual_count() const override { return count_; }
  bool concurrent_evaluation() const override { return true; }
  CalibrationProblem restarted(std::vector<optim::Variable> vars, std::vector<TraceWeights> w) const {
    CalibrationProblem again(cases_, manifest_, traces_, std::move(vars), keys_, offset_of_trace_, std::move(w));
    again.relation_ends = relation_ends;
    return again;
  }
  std::vector<RelationEnds> relation_ends; // per case value fitted (not the time offsets)

  std::vector<std::string> overrides_at(const std::vector<double>& x) const {
    std::vector<std::string> out;
    for (std::size_t j = 0; j < keys_.size(); ++j) out.push_back(std::string(keys_[j]->path) + "=" + common::shortest_number(x[j]));
    return out;
  }
  double offset_at(const std::vector<double>& x, std::size_t trace) const {
    const int j = offset_of_trace_[trace];
    return j < 0 ? manifest_.traces[trace].time_offset_s : x[static_cast<std::size_t>(j)] * 1e-3;
  }
  // Trace i's case with the fitted values x; throws for a value the case's range or relations refuse.
  model::Case case_at(const std::vector<double>& x, std::size_t i) const {
    model::Case c = cases_[i];
    for (std::size_t j = 0; j < keys_.size(); ++j) {
      const cases::KeySpec& spec = *keys_[j];
      if (!spec.accepts(x[j]))
        throw common::InputError("fit", common::shortest_number(x[j]) + " is outside the accepted range " + cases::accepted_range(spec),
                                 std::string(spec.path));
      spec.set_si(c, x[j] * spec.scale + spec.offset);
    }
    if (std::vector<cases::Diagnostic> refused = cases::relation_problems(c, "the fitted values"); !refused.empty())
      throw cases::CaseError(std::move(refused));
    return c;
  }
  TraceComparison compare(const std::vector<double>& x, std::size_t i) const {
    const model::Case c = case_at(x, i);
    // The drag table is the trace's own unless a fitted value is one of its inputs.
    if (model::same_shift_drag(c, cases_[i])) return compare_trace(c, *drags_[i], manifest_.traces[i], traces_[i], offset_at(x, i));
    const std::unique_ptr<model::ShiftDrag> drag = model::make_shift_drag(c);
    return compare_trace(c, *drag, manifest_.traces[i], traces_[i], offset_at(x, i));
  }

  bool residuals(const std::vector<double>& x, std::vector<double>& r, std::string& error) override {
    std::size_t k = 0;
    for (std::size_t i = 0; i < traces_.size(); ++i) {
      TraceComparison tc;
      try {
        tc = compare(x, i);
      } catch (const std::exception& e) {
        error = e.what();
        return false;
      }
      for (std::size_t c = 0; c < tc.channels.size(); ++c) {
        const double w = weights_[i].per_channel[c];
        for (std::size_t s = 0; s < tc.time_s.size(); ++s) r[k++] = w * (tc.simulated[c][s] - tc.measured[c][s]);
      }
    }
    return true;
  }

 private:
  const std::vector<model::Case>& cases_;
  std::vector<std::shared_ptr<const model::ShiftDrag>> drags_; // per trace; shared by a restart (its lookups are thread-safe)
  const Manifest& manifest_;
  const std::vector<MeasuredTrace>& traces_;
  std::vector<optim::Variable> vars_;
  std::vector<const cases::KeySpec*> keys_;
  std::vector<int> offset_of_trace_;
  std::vector<TraceWeights> weights_;
  int count_ = 0;
};

namespace {

double span_of(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

// Given standard deviations, else a first guess (1 % of the channel's span) to be replaced by
// the residuals' own once the first fit is done.
std::vector<TraceWeights> initial_weights(const Manifest& m, const std::vector<MeasuredTrace>& traces) {
  std::vector<TraceWeights> out;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    TraceWeights w;
    for (const auto& [channel, values] : traces[i].channels) {
      const auto given = m.traces[i].noise_sd.find(channel);
      const double span = span_of(values);
      const double sd = given != m.traces[i].noise_sd.end() ? given->second : (span > 0 ? 0.01 * span : 1.0);
      const auto weight = m.traces[i].weights.find(channel);
      w.sd.push_back(sd);
      w.estimated.push_back(given == m.traces[i].noise_sd.end() ? 1 : 0);
      w.per_channel.push_back((weight != m.traces[i].weights.end() ? weight->second : 1.0) / sd);
    }
    out.push_back(std::move(w));
  }
  return out;
}

} // namespace

FitKey parse_fit_key(std::string_view text) {
  FitKey f;
  const std::size_t eq = text.find('=');
  f.key = std::string(text.substr(0, eq));
  const cases::KeySpec& spec = number_key(f.key);
  if (eq == std::string_view::npos) return f;
  const std::string_view range = text.substr(eq + 1);
  const std::size_t colon = range.find(':');
  auto bound = [&](std::string_view s) -> double {
    try {
      std::size_t used = 0;
      const double v = std::stod(std::string(s), &used);
      if (used == s.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    throw common::InputError("fit", "'" + std::string(s) + "' is not a finite number; expected KEY=LOW:HIGH in " + cases::accepted_range(spec),
                             std::string(text));
  };
  if (colon == std::string_view::npos)
    throw common::InputError("fit", "expected KEY=LOW:HIGH, both in " + cases::accepted_range(spec), std::string(text));
  f.low = bound(range.substr(0, colon));
  f.high = bound(range.substr(colon + 1));
  for (const double end : {*f.low, *f.high})
    if (!spec.accepts(end))
      throw common::InputError("fit", common::shortest_number(end) + " is outside " + f.key + "'s accepted range " + cases::accepted_range(spec),
                               std::string(text));
  if (!(*f.low < *f.high)) throw common::InputError("fit", "LOW must be below HIGH", std::string(text));
  return f;
}

bool TraceComparison::tolerance_given() const {
  return phase_tolerance_s.has_value() ||
         std::any_of(channels.begin(), channels.end(), [](const ChannelComparison& c) { return c.tolerance.has_value(); });
}

bool TraceComparison::within_tolerance() const {
  for (const ChannelComparison& c : channels)
    if (c.tolerance && !(c.rms <= *c.tolerance)) return false;
  if (phase_tolerance_s)
    for (const PhaseEndComparison& p : phase_ends) {
      if (p.measured_s.has_value() != p.simulated_s.has_value()) return false;
      if (p.measured_s && !(std::abs(*p.measured_s - *p.simulated_s) <= *phase_tolerance_s)) return false;
    }
  return true;
}

TraceComparison compare_trace(const model::Case& trace_case, const model::ShiftDrag& drag, const TraceEntry& entry, const MeasuredTrace& trace,
                              double time_offset_s) {
  model::Case c = trace_case;
  c.solver.relative_tolerance = std::min(c.solver.relative_tolerance, kComparisonRelativeTolerance);
  const std::size_t n = compared_samples(entry, trace);
  model::SimulationOptions options;
  options.record_trace = true;
  options.sample_times_s.reserve(n);
  for (std::size_t k = 0; k < n; ++k) options.sample_times_s.push_back(std::max(0.0, trace.time_s[k] - time_offset_s));
  model::EngagementSimulator simulator(c, drag, options);
  const model::EngagementResult r = simulator.simulate();

  TraceComparison tc;
  tc.source = trace.source;
  tc.gear = c.gear.number;
  tc.outcome = r.outcome;
  tc.time_offset_s = time_offset_s;
  tc.phase_tolerance_s = entry.phase_tolerance_s;
  tc.time_s.assign(trace.time_s.begin(), trace.time_s.begin() + static_cast<std::ptrdiff_t>(n));
  for (const auto& [channel, values] : trace.channels) {
    const ChannelSpec& spec = spec_of(channel);
    std::vector<double> sim(n);
    for (std::size_t k = 0; k < n; ++k) sim[k] = spec.simulated(r.trace.at(k));
    ChannelComparison cc;
    cc.channel = channel;
    cc.samples = n;
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = sim[k] - values[k];
      sum += d * d;
      cc.max_abs = std::max(cc.max_abs, std::abs(d));
    }
    cc.rms = n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0;
    if (const auto tol = entry.rms_tolerance.find(channel); tol != entry.rms_tolerance.end()) cc.tolerance = tol->second;
    tc.channels.push_back(cc);
    tc.measured.emplace_back(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n));
    tc.simulated.push_back(std::move(sim));
  }
  tc.phase_ends = phase_ends(tc, c.sleeve.cone_contact_travel_m, r.sleeve_travel_m);
  return tc;
}

Calibration::Calibration(cases::CaseSource source, std::vector<std::string> set_overrides, Manifest manifest)
    : source_(std::move(source)), set_(std::move(set_overrides)), manifest_(std::move(manifest)) {
  // The command line's own overrides first, so that their problems are said in their words and
  // not blamed on a trace of the manifest.
  const cases::CaseSet command_line = source_.resolve(set_);
  for (std::size_t i = 0; i < manifest_.traces.size(); ++i) {
    const TraceEntry& e = manifest_.traces[i];
    const std::string key = "trace[" + std::to_string(i + 1) + "]";
    traces_.push_back(read_measured_trace(e.file));
    const MeasuredTrace& t = traces_.back();
    std::vector<std::string> all = set_;
    all.insert(all.end(), e.overrides.begin(), e.overrides.end());
    if (e.gear && std::none_of(command_line.gears.begin(), command_line.gears.end(), [&](const model::Case& g) { return g.gear.number == *e.gear; })) {
      std::string known;
      for (const model::Case& g : command_line.gears) known += (known.empty() ? "" : ", ") + std::to_string(g.gear.number);
      throw cases::CaseError({{e.location, key + ".gear", "the case has no gear " + std::to_string(*e.gear) + "; it has " + known}});
    }
    cases::CaseSet set;
    try {
      set = source_.resolve(all);
    } catch (const cases::CaseError& err) {
      std::vector<cases::Diagnostic> d;
      for (const auto& one : err.diagnostics()) d.push_back({e.location, key + ".set", one.str()});
      throw cases::CaseError(d);
    }
    trace_cases_.push_back(set.gear(e.gear.value_or(set.default_gear)));
    const model::Case& c = trace_cases_.back();
    const double length_s = t.time_s.back() - std::max(t.time_s.front(), e.time_offset_s);
    if (length_s > kLongestTraceOverMaxTime * c.solver.max_time_s)
      throw cases::CaseError({{t.source + ":" + std::to_string(t.time_s.size() + 1), "time_s",
                               "the trace runs " + common::shortest_number(length_s) + " s after the command, more than " +
                                   common::shortest_number(kLongestTraceOverMaxTime) + " x the case's t_max (solver.max_time_s = " +
                                   common::shortest_number(c.solver.max_time_s) + " s): cut it with end_ms in " + e.location +
                                   (length_s / 1000 <= kLongestTraceOverMaxTime * c.solver.max_time_s
                                        ? "; or is time_s in milliseconds where seconds are expected? (divide by 1000)"
                                        : "")}});
    if (compared_samples(e, t) < kMinSamples)
      throw cases::CaseError({{e.location, key + ".end_ms",
                               "leaves " + std::to_string(compared_samples(e, t)) + " samples; at least " + std::to_string(kMinSamples) + " are needed"}});
    if (t.column(Channel::GearSpeed) != nullptr && c.drag.model != model::DragModel::Full)
      throw cases::CaseError({{e.location, "gear_speed_rad_s",
                               "the gear's speed needs the output shaft's, which only drag.model = \"full\" knows; record slip_rad_s instead"}});
  }
}

std::vector<std::string> Calibration::notes() const {
  std::vector<std::string> out;
  for (const MeasuredTrace& t : traces_)
    for (const std::string& col : t.ignored_columns)
      out.push_back(t.source + ": column '" + col + "' is no channel of the model; ignored (accepted: " +
                    common::quoted_list(common::names_of<Channel>()) + ")");
  return out;
}

std::vector<TraceComparison> Calibration::validate() const {
  // A rig's trigger is the trace's, not the model's: where the manifest says to fit it, the
  // offsets alone are fitted (no case value), and the comparison is made there.
  const bool any_offset = fits_any_offset(manifest_);
  if (any_offset) return calibrate(CalibrationOptions{}).traces; // offsets only
  std::vector<TraceComparison> out;
  for (std::size_t i = 0; i < traces_.size(); ++i) {
    const std::unique_ptr<model::ShiftDrag> drag = model::make_shift_drag(trace_cases_[i]);
    TraceComparison tc = compare_trace(trace_cases_[i], *drag, manifest_.traces[i], traces_[i], manifest_.traces[i].time_offset_s);
    for (ChannelComparison& c : tc.channels) // the noise the manifest gives, to compare the RMS with
      if (const auto given = manifest_.traces[i].noise_sd.find(c.channel); given != manifest_.traces[i].noise_sd.end()) {
        c.noise_sd = given->second;
        c.noise_estimated = false;
      }
    out.push_back(std::move(tc));
  }
  return out;
}

std::unique_ptr<CalibrationProblem> Calibration::problem_for(const std::vector<FitKey>& fit) const {
  const bool any_offset = fits_any_offset(manifest_);
  if (fit.empty() && !any_offset) throw common::InputError("fit", "name at least one case key to fit");
  const cases::CaseSet base = source_.resolve(set_);
  model::Case start_case = base.gear(manifest_.traces.front().gear.value_or(base.default_gear));
  std::vector<optim::Variable> vars;
  std::vector<const cases::KeySpec*> keys;
  std::vector<RelationEnds> relation_ends;
  std::set<std::string> seen;
  // The first relation the case (with every trace's operating point) refuses with `key` at
  // `value` in its file unit, the other values at their starts.
  auto refusal_at = [&](const cases::KeySpec& spec, double value) -> std::optional<cases::Diagnostic> {
    for (const model::Case& trace_case : trace_cases_) {
      model::Case c = trace_case;
      spec.set_si(c, value * spec.scale + spec.offset);
      if (std::vector<cases::Diagnostic> refused = cases::relation_problems(c, "the fitted values"); !refused.empty()) return refused.front();
    }
    return std::nullopt;
  };
  for (const FitKey& f : fit) {
    const cases::KeySpec& spec = number_key(f.key);
    if (!seen.insert(f.key).second) throw common::InputError("fit", "'" + f.key + "' is given twice");
    // A trace that sets the key itself, or for its gear ("gears.4.cone.friction_dynamic", which
    // would silently beat the fitted shared value), is refused: the key of each override, exactly.
    for (const TraceEntry& e : manifest_.traces)
      for (const std::string& o : e.overrides) {
        std::string set_key = o.substr(0, o.find('='));
        while (!set_key.empty() && set_key.back() == ' ') set_key.pop_back();
        if (set_key.rfind("gears.", 0) == 0 && set_key.find('.', 6) != std::string::npos) set_key = set_key.substr(set_key.find('.', 6) + 1);
        if (set_key == f.key)
          throw common::InputError("fit", e.location + " sets it for one trace ('" + o + "'); a fitted value is shared by all", f.key);
      }
    // One fitted value replaces the key in every gear the traces drive: where the case gives
    // those gears different values (dct6's cone.mean_diameter_mm: 100 mm in gear 1, 95 mm in
    // gear 4) that would erase a difference the case states, without a word.
    std::map<int, double> per_gear;
    for (const TraceEntry& e : manifest_.traces) {
      const int g = e.gear.value_or(base.default_gear);
      model::Case gear_case = base.gear(g); // KeySpec::si reads through a non-const accessor
      if (const std::optional<double> v = spec.si(gear_case)) per_gear[g] = (*v - spec.offset) / spec.scale;
    }
    if (std::any_of(per_gear.begin(), per_gear.end(), [&](const auto& g) { return g.second != per_gear.begin()->second; })) {
      std::string values;
      for (const auto& [g, v] : per_gear) values += (values.empty() ? "" : ", ") + ("gear " + std::to_string(g) + ": ") + common::shortest_number(v) + " " + std::string(spec.unit);
      throw common::InputError("fit",
                               "the case gives it per gear (" + values +
                                   ") and the traces drive those gears; one fitted value would replace each gear's. Fit it with the traces "
                                   "of one gear at a time (the manifest's `gear`)",
                               f.key);
    }
    const std::optional<double> si = spec.si(start_case);
    if (!si) throw common::InputError("fit", "the case does not give it; give it a start value (in the case, or as an override of " + f.key + ")", f.key);
    optim::Variable v;
    v.name = f.key;
    v.unit = std::string(spec.unit);
    v.start = (*si - spec.offset) / spec.scale;
    // An open end of the schema's range is not itself a value: stay a hair inside it.
    const double room = 1e-9 * std::max({1.0, std::abs(spec.min), std::abs(spec.max)});
    v.lower = f.low.value_or(spec.min_open ? spec.min + room : spec.min);
    v.upper = f.high.value_or(spec.max_open ? spec.max - room : spec.max);
    if (!(v.start >= v.lower && v.start <= v.upper))
      throw common::InputError("fit", "the start " + common::shortest_number(v.start) + " is outside the bounds [" + common::shortest_number(v.lower) +
                                          ", " + common::shortest_number(v.upper) + "]",
                               f.key);
    // A relation of the case moves the end in: the fit sees a bound there, not a point the
    // case refuses (which the solver would take as a failed step, ending on the relation with
    // a one-sided Jacobian that says nothing responds to the value).
    RelationEnds ends;
    for (int e = 0; e < 2; ++e) {
      double& end = e ? v.upper : v.lower;
      const std::optional<cases::Diagnostic> refused = refusal_at(spec, end);
      if (!refused) continue;
      double good = v.start, bad = end;
      for (int i = 0; i < 60 && good != bad; ++i) {
        const double mid = 0.5 * (good + bad);
        if (mid == good || mid == bad) break;
        (refusal_at(spec, mid) ? bad : good) = mid;
      }
      end = good;
      // The key to free: the relation's other key (the loader blames the one set, the fitted).
      std::string other = refused->key;
      model::Case beyond = start_case;
      spec.set_si(beyond, bad * spec.scale + spec.offset);
      for (const cases::Violation& broken : cases::violations_of(beyond)) {
        std::vector<std::string> involved = {broken.key};
        involved.insert(involved.end(), broken.also.begin(), broken.also.end());
        const auto it = std::find_if(involved.begin(), involved.end(), [&](const std::string& k) { return k != f.key; });
        if (it != involved.end()) {
          other = *it;
          break;
        }
      }
      (e ? ends.upper : ends.lower) = refused->message;
      (e ? ends.upper_key : ends.lower_key) = other;
    }
    relation_ends.push_back(ends);
    vars.push_back(v);
    keys.push_back(&spec);
  }
  std::vector<int> offset_of_trace(manifest_.traces.size(), -1);
  for (std::size_t i = 0; i < manifest_.traces.size(); ++i) {
    const TraceEntry& e = manifest_.traces[i];
    if (!e.fit_time_offset) continue;
    offset_of_trace[i] = static_cast<int>(vars.size());
    vars.push_back({key_of_offset(i), "ms", (e.time_offset_s - kTimeOffsetRangeS) * 1e3, (e.time_offset_s + kTimeOffsetRangeS) * 1e3,
                    e.time_offset_s * 1e3});
  }

  if (vars.size() > kMaxFittedValues)
    throw common::InputError("", "the fit has " + std::to_string(vars.size()) + " unknowns (case values and time offsets); accepted at most " +
                                std::to_string(kMaxFittedValues));
  auto problem = std::make_unique<CalibrationProblem>(trace_cases_, manifest_, traces_, vars, keys, offset_of_trace,
                                                      initial_weights(manifest_, traces_));
  problem->relation_ends = std::move(relation_ends);
  if (static_cast<std::size_t>(problem->residual_count()) <= vars.size())
    throw common::InputError("", "the traces give " + std::to_string(problem->residual_count()) + " values for " + std::to_string(vars.size()) +
                                " fitted ones; a fit needs more measurements than unknowns");
  if (static_cast<std::size_t>(problem->residual_count()) > kMaxResiduals)
    throw common::InputError("", "the traces give " + std::to_string(problem->residual_count()) + " values (samples x channels); accepted at most " +
                                std::to_string(kMaxResiduals) + ": resample them (1 kHz is plenty for an engagement) or cut them with end_ms");
  return problem;
}

std::unique_ptr<optim::LeastSquaresProblem> Calibration::least_squares_problem(const std::vector<FitKey>& fit) const { return problem_for(fit); }

CalibrationResult Calibration::calibrate(const CalibrationOptions& options) const {
  const std::unique_ptr<CalibrationProblem> owned = problem_for(options.fit);
  CalibrationProblem& problem = *owned;
  const std::vector<optim::Variable> vars = problem.variables();
  CalibrationResult out;
  optim::LeastSquaresResult fit = optim::fit_least_squares(problem, options.solver);
  out.iterations = fit.iterations;
  out.evaluations = fit.evaluations;
  out.initial_cost = fit.initial_cost;
  out.wall_s = fit.wall_s;

  // The standard deviations not given, from the first fit's residuals; then the fit again from there.
  std::vector<TraceWeights> weights = initial_weights(manifest_, traces_);
  bool estimated = false;
  if (!fit.x.empty() && fit.status != optim::FitStatus::Cancelled && fit.status != optim::FitStatus::Failed) {
    for (std::size_t i = 0; i < traces_.size(); ++i) {
      const TraceComparison tc = problem.compare(fit.x, i);
      for (std::size_t c = 0; c < tc.channels.size(); ++c) {
        if (!weights[i].estimated[c]) continue;
        const double floor = 1e-9 * std::max(1.0, span_of(tc.measured[c]));
        const auto weight = manifest_.traces[i].weights.find(tc.channels[c].channel);
        weights[i].sd[c] = std::max(tc.channels[c].rms, floor);
        weights[i].per_channel[c] = (weight != manifest_.traces[i].weights.end() ? weight->second : 1.0) / weights[i].sd[c];
        estimated = true;
      }
    }
  }
  if (estimated) {
    std::vector<optim::Variable> restart = vars;
    for (std::size_t j = 0; j < vars.size(); ++j) restart[j].start = fit.x[j];
    CalibrationProblem second = problem.restarted(restart, weights);
    const double first_wall = fit.wall_s;
    fit = optim::fit_least_squares(second, options.solver);
    out.iterations += fit.iterations;
    out.evaluations += fit.evaluations;
    out.wall_s = first_wall + fit.wall_s;
  }
  out.status = fit.status;
  out.message = fit.message;
  out.cost = fit.cost;
  out.residual_count = fit.residuals.size();

  // A variable nothing measured responds to: its column of J, per unit of its own value, is
  // nil beside the others'. It is left out of the covariance (its interval is unknown), so that
  // it does not take away every other value's.
  std::vector<char> unseen(vars.size(), 0);
  if (fit.jacobian.cols() == static_cast<Eigen::Index>(vars.size()) && !vars.empty()) {
    std::vector<double> response(vars.size());
    double largest = 0;
    for (std::size_t j = 0; j < vars.size(); ++j) {
      response[j] = fit.jacobian.col(static_cast<Eigen::Index>(j)).norm() * std::max(std::abs(fit.x[j]), 1e-12);
      largest = std::max(largest, response[j]);
    }
    for (std::size_t j = 0; j < vars.size(); ++j) unseen[j] = !(response[j] > kUnseenResponse * largest);
  }
  std::vector<std::size_t> seen_columns;
  for (std::size_t j = 0; j < vars.size(); ++j)
    if (!unseen[j]) seen_columns.push_back(j);
  optim::FitCovariance cov;
  if (fit.jacobian.size() > 0) {
    if (seen_columns.size() == vars.size() || seen_columns.empty()) {
      cov = optim::fit_covariance(fit);
    } else {
      optim::LeastSquaresResult seen = fit;
      seen.jacobian.resize(fit.jacobian.rows(), static_cast<Eigen::Index>(seen_columns.size()));
      for (std::size_t k = 0; k < seen_columns.size(); ++k)
        seen.jacobian.col(static_cast<Eigen::Index>(k)) = fit.jacobian.col(static_cast<Eigen::Index>(seen_columns[k]));
      const optim::FitCovariance part = optim::fit_covariance(seen);
      const Eigen::Index n = static_cast<Eigen::Index>(vars.size());
      cov.covariance = Eigen::MatrixXd::Constant(n, n, kInf);
      cov.standard_error = Eigen::VectorXd::Constant(n, kInf);
      cov.correlation = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN()); // unknown, not uncorrelated
      for (Eigen::Index a = 0; a < n; ++a) cov.correlation(a, a) = 1;
      for (std::size_t a = 0; a < seen_columns.size(); ++a) {
        const auto ia = static_cast<Eigen::Index>(seen_columns[a]);
        cov.standard_error(ia) = part.standard_error(static_cast<Eigen::Index>(a));
        for (std::size_t b = 0; b < seen_columns.size(); ++b) {
          const auto ib = static_cast<Eigen::Index>(seen_columns[b]);
          cov.covariance(ia, ib) = part.covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
          cov.correlation(ia, ib) = part.correlation(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
        }
      }
      cov.residual_variance = part.residual_variance;
      cov.condition_number = part.condition_number;
      cov.singular = part.singular;
      cov.weakest_direction = Eigen::VectorXd::Zero(n);
      for (std::size_t k = 0; k < seen_columns.size() && k < static_cast<std::size_t>(part.weakest_direction.size()); ++k)
        cov.weakest_direction(static_cast<Eigen::Index>(seen_columns[k])) = part.weakest_direction(static_cast<Eigen::Index>(k));
    }
  }
  out.correlation = cov.correlation;
  out.residual_variance = cov.residual_variance;
  out.condition_number = cov.condition_number;
  for (std::size_t j = 0; j < vars.size(); ++j) {
    FittedValue v;
    v.key = vars[j].name;
    v.unit = vars[j].unit;
    v.start = vars[j].start;
    v.lower = vars[j].lower;
    v.upper = vars[j].upper;
    v.value = fit.x.empty() ? v.start : fit.x[j];
    v.standard_error = cov.standard_error.size() > 0 ? cov.standard_error(static_cast<Eigen::Index>(j)) : kInf;
    v.low95 = v.value - kZ95 * v.standard_error;
    v.high95 = v.value + kZ95 * v.standard_error;
    const double width = v.upper - v.lower;
    v.at_bound = std::abs(v.value - v.lower) <= 1e-6 * width || std::abs(v.value - v.upper) <= 1e-6 * width;
    if (j < problem.relation_ends.size()) {
      const RelationEnds& r = problem.relation_ends[j];
      v.lower_relation = r.lower, v.upper_relation = r.upper, v.lower_relation_key = r.lower_key, v.upper_relation_key = r.upper_key;
    }
    out.values.push_back(v);
  }
  // What the engineer must know before trusting the numbers.
  if (fit.status != optim::FitStatus::Converged)
    out.warnings.push_back("the fit did not converge (" + common::name_of(fit.status) + "): " + fit.message);
  for (std::size_t j = 0; j < vars.size(); ++j)
    if (unseen[j] && !out.values[j].at_bound) // a value stopped at a bound is said so below, not blamed on the traces
      out.warnings.push_back("nothing in these traces responds to " + vars[j].name +
                             ": too few channels or samples for it; record a channel that does (slip_rad_s for friction and drag, "
                             "p1_pa for the hydraulics), or fix it");
  // The noise given and the residuals disagree: the model, or a value left out of the fit, does
  // not reproduce the traces; the intervals are then scaled by the residuals, not the noise.
  const bool all_noise_given = std::all_of(weights.begin(), weights.end(), [](const TraceWeights& w) {
    return std::none_of(w.estimated.begin(), w.estimated.end(), [](char e) { return e != 0; });
  });
  if (all_noise_given && cov.residual_variance > kLackOfFitVariance)
    out.warnings.push_back("the residuals are " + common::shortest_number(std::round(std::sqrt(cov.residual_variance) * 10) / 10) +
                           " times the noise the manifest gives: the model, or a value not fitted, does not reproduce these traces "
                           "(the intervals are widened by that factor); fit more values or question the model");
  if (cov.singular) {
    std::vector<std::string> involved;
    for (Eigen::Index j = 0; j < cov.weakest_direction.size(); ++j)
      if (std::abs(cov.weakest_direction(j)) > 0.3) involved.push_back(vars[static_cast<std::size_t>(j)].name);
    out.warnings.push_back("near-singular fit (condition number " + brief(cov.condition_number) + "): " +
                           common::quoted_list(involved) + " cannot be told apart from these traces: fix one, or add a channel or a trace that separates them");
  }
  for (std::size_t a = 0; a < vars.size(); ++a)
    for (std::size_t b = a + 1; b < vars.size(); ++b) {
      const double rho = cov.correlation.size() > 0 ? cov.correlation(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) : 0;
      if (std::abs(rho) > kCorrelationWarning)
        out.warnings.push_back(vars[a].name + " and " + vars[b].name + " cannot be told apart from these traces (correlation " +
                               common::shortest_number(std::round(rho * 1000) / 1000) + "): fix one");
    }
  for (const FittedValue& v : out.values) {
    if (v.at_bound && !v.stopping_relation().empty())
      out.warnings.push_back(v.key + " stopped at " + brief(v.value) + " " + v.unit + ", where a relation of the case ends its range (" +
                             v.stopping_relation() + "): a bound, not an estimate; set " + v.stopping_relation_key() +
                             " to free it (an override) and fit again");
    else if (v.at_bound) out.warnings.push_back(v.key + " ended at a bound (" + brief(v.value) + " " + v.unit + "): widen it or question the model");
    else if (std::isfinite(v.standard_error) && v.standard_error > kRelativeErrorWarning * std::abs(v.value))
      out.warnings.push_back(v.key + " is poorly determined (standard error " + brief(v.standard_error) + " " + v.unit + " on " + brief(v.value) +
                             "): too few channels respond to it; record one that does, or fix it");
  }
  if (!fit.x.empty()) {
    out.overrides = problem.overrides_at(fit.x);
    for (std::size_t i = 0; i < traces_.size(); ++i) {
      TraceComparison tc = problem.compare(fit.x, i);
      tc.time_offset_fitted = manifest_.traces[i].fit_time_offset;
      for (std::size_t c = 0; c < tc.channels.size(); ++c) {
        tc.channels[c].noise_sd = weights[i].sd[c];
        tc.channels[c].noise_estimated = weights[i].estimated[c] != 0;
      }
      out.traces.push_back(std::move(tc));
    }
  }
  return out;
}

} // namespace syncopt::calibration
