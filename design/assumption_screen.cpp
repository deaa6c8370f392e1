#include "syncopt/design/assumption_screen.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/design/evaluation.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::design {
namespace {

std::string number_text(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::optional<double> parse_number(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::vector<double>> parse_list(std::string text) {
  const auto open = text.find('['), close = text.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  text = text.substr(open + 1, close - open - 1);
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    if (item.find_first_not_of(" \t") != std::string::npos) {
      const auto v = parse_number(item);
      if (!v) return std::nullopt;
      out.push_back(*v);
    }
    start = comma + 1;
  }
  return out;
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// One assumed value made ready to move: its key, the gears it reaches and how to set it.
struct Plan {
  ScreenedAssumption out;
  const cases::KeySpec* spec = nullptr;
  std::vector<double> list_values; // file units
  std::vector<std::string> prefixes; // "" (every gear), or "gears.N." (or "synchronisers.NAME.") per reached gear
  std::vector<std::size_t> gear_index; // into the nominal set's gears
  double step = 0;
  std::string limited_by[2]; // low, high: why the end is nearer than the range asked
};

std::vector<std::string> overrides(const Plan& p, double value, const std::vector<std::string>& sets) {
  std::string text;
  if (!p.out.list) {
    text = number_text(value);
  } else {
    text = "[";
    for (std::size_t i = 0; i < p.list_values.size(); ++i) text += (i ? ", " : "") + number_text(p.list_values[i] * value);
    text += "]";
  }
  std::vector<std::string> all = sets;
  for (const std::string& prefix : p.prefixes) all.push_back(prefix + p.out.key + "=" + text);
  return all;
}

// The screen's margins of one gear's case: every registry constraint over the evaluator's map and
// the simulated shifts, and the engagement condition (M29) of the design shift's alignments.
struct Margins {
  std::vector<std::string> names;
  std::vector<double> values;
};

Margins margins_of(const model::Case& c, const DesignEvaluator& shared, int alignments) {
  std::unique_ptr<DesignEvaluator> own;
  const DesignEvaluator* evaluator = &shared;
  if (!shared.serves(c)) {
    own = std::make_unique<DesignEvaluator>(c, Objective::Design, alignments);
    evaluator = own.get();
  }
  const DesignEvaluation e = evaluator->evaluate(c);
  const std::vector<constraints::ShiftEvidence> shifts = e.all_shifts();
  Margins m;
  for (const auto& r : constraints::all_conditions({c, evaluator->drag_map(), shifts})) {
    m.names.push_back(r.condition.empty() ? r.name : r.name + " (" + r.condition + ")");
    m.values.push_back(r.margin);
  }
  double engagement = std::numeric_limits<double>::infinity();
  for (const PointResult& p : e.points) engagement = std::min(engagement, p.margin());
  m.names.push_back("engagement");
  m.values.push_back(engagement);
  return m;
}

// The smallest of the margins moved linearly by `delta` along `slopes`; the index that has it.
std::pair<double, std::size_t> smallest(const std::vector<double>& margins, const std::vector<double>& slopes, double delta) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t i = 0; i < margins.size(); ++i) {
    if (!std::isfinite(margins[i])) continue;
    const double m = margins[i] + (std::isfinite(slopes[i]) ? slopes[i] * delta : 0.0);
    if (m < best) best = m, at = i;
  }
  return {best, at};
}

// Of the way from margin m0 to zero that moving to m1 covers (positive: towards the other verdict).
double share_to_zero(double m0, double m1) {
  if (m0 == 0) return m1 < 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return (m0 - m1) / m0;
}

void throw_if_cancelled(const parallel::CancelToken* cancel) {
  if (cancel) cancel->throw_if_cancelled();
}

} // namespace

bool ScreenedGear::flips() const {
  return (low.feasible && *low.feasible != feasible) || (high.feasible && *high.feasible != feasible);
}

double ScreenedAssumption::share() const {
  double s = 0;
  for (const ScreenedGear& g : gears) s = std::max({s, g.low.share, g.high.share});
  return s;
}

bool ScreenedAssumption::flips() const {
  return std::any_of(gears.begin(), gears.end(), [](const ScreenedGear& g) { return g.flips(); });
}

AssumptionScreen screen_assumptions(const cases::CaseSource& source, const std::vector<std::string>& sets,
                                    const std::vector<cases::AssumedValue>& assumed, const ScreenOptions& options) {
  const cases::CaseSet nominal = source.resolve(sets);
  AssumptionScreen screen;
  screen.confirm_share = options.confirm_share;
  std::vector<std::size_t> selected; // indices into nominal.gears
  for (std::size_t i = 0; i < nominal.gears.size(); ++i)
    if (options.gears.empty() || std::count(options.gears.begin(), options.gears.end(), nominal.gears[i].gear.number))
      selected.push_back(i);

  // Given ranges name assumed keys, inside their accepted ranges.
  std::vector<cases::Diagnostic> problems;
  for (std::size_t i = 0; i < options.ranges.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (options.ranges[i].key == options.ranges[j].key) problems.push_back({"ranges", options.ranges[i].key, "is given twice"});
  for (const AssumptionRange& r : options.ranges)
    if (std::none_of(assumed.begin(), assumed.end(), [&](const cases::AssumedValue& a) { return a.key == r.key; }))
      problems.push_back({"ranges", r.key, "is not a value the case marks as assumed"});

  std::vector<Plan> plans;
  for (const cases::AssumedValue& a : assumed) {
    Plan p;
    p.out.assumed = a;
    p.out.key = a.key;
    int only_gear = 0;
    if (a.key.rfind("gears.", 0) == 0) {
      const auto dot = a.key.find('.', 6);
      only_gear = std::atoi(a.key.substr(6, dot - 6).c_str());
      p.out.key = dot == std::string::npos ? "" : a.key.substr(dot + 1);
    }
    p.spec = cases::find_key(p.out.key);
    if (!p.spec) {
      screen.skipped.push_back(a.key + ": not a number of the schema");
      continue;
    }
    p.out.unit = std::string(p.spec->unit);
    if (p.spec->kind == cases::ValueKind::Number) {
      const auto v = parse_number(a.value);
      if (!v) {
        screen.skipped.push_back(a.key + ": '" + a.value + "' is not a number");
        continue;
      }
      p.out.value = *v;
    } else if (p.spec->kind == cases::ValueKind::NumberList && !p.spec->integral) {
      const auto v = parse_list(a.value);
      if (!v || v->empty()) {
        screen.skipped.push_back(a.key + ": '" + a.value + "' is not a list of numbers");
        continue;
      }
      p.out.list = true;
      p.out.value = 1.0;
      p.list_values = *v;
    } else {
      screen.skipped.push_back(a.key + ": " + (p.spec->kind == cases::ValueKind::Text ? "a text" : "a whole number or flag") +
                               ", a choice rather than a scatter");
      continue;
    }
    // The gears that take the value: its own gear, or those not overriding the shared value.
    for (std::size_t i : selected) {
      model::Case c = nominal.gears[i];
      if (only_gear && c.gear.number != only_gear) continue;
      bool takes = true;
      if (!only_gear) {
        if (p.out.list) {
          const std::vector<double>& now = p.spec->numbers(c);
          takes = now.size() == p.list_values.size();
          for (std::size_t k = 0; takes && k < now.size(); ++k)
            takes = same_value(now[k], p.list_values[k] * p.spec->scale + p.spec->offset);
        } else {
          const std::optional<double> si = p.spec->si(c);
          takes = si && same_value(*si, p.out.value * p.spec->scale + p.spec->offset);
        }
      }
      if (takes) p.gear_index.push_back(i);
    }
    if (p.gear_index.empty()) {
      screen.skipped.push_back(a.key + ": " + (only_gear ? "its gear is not selected" : "every selected gear overrides it"));
      continue;
    }
    if (!only_gear && p.gear_index.size() == nominal.gears.size()) {
      p.prefixes = {""};
    } else {
      // "gears.N.", the synchroniser's for a key both sides of a sleeve share, each gear of the
      // half for the supply (cases::CaseSet::override_prefixes), each once.
      for (std::size_t i : p.gear_index)
        for (const std::string& prefix : nominal.override_prefixes(nominal.gears[i].gear.number, a.key))
          if (std::find(p.prefixes.begin(), p.prefixes.end(), prefix) == p.prefixes.end()) p.prefixes.push_back(prefix);
    }
    // The range: given, else relative; kept inside the key's accepted range.
    const auto given = std::find_if(options.ranges.begin(), options.ranges.end(), [&](const AssumptionRange& r) { return r.key == a.key; });
    double lo = 0, hi = 0;
    if (given != options.ranges.end()) {
      lo = given->low, hi = given->high;
      p.out.given_range = true;
    } else if (p.out.value == 0) {
      screen.skipped.push_back(a.key + ": zero has no relative range; give it a range (" + a.key + "=LOW:HIGH)");
      continue;
    } else {
      lo = p.out.value * (1 - options.relative_range), hi = p.out.value * (1 + options.relative_range);
      if (lo > hi) std::swap(lo, hi);
    }
    auto inside = [&](double v) {
      if (!p.out.list) return p.spec->accepts(v);
      return std::all_of(p.list_values.begin(), p.list_values.end(), [&](double e) { return p.spec->accepts(e * v); });
    };
    if (p.out.given_range) {
      if (!(lo < hi)) {
        problems.push_back({"ranges", a.key, "LOW must be below HIGH"});
        continue;
      }
      if (!inside(lo) || !inside(hi)) {
        const double outside = inside(lo) ? hi : lo;
        problems.push_back({"ranges", a.key,
                            number_text(outside) + (p.out.list ? " (a factor on every element) takes an element outside " : " is outside ") +
                                "the key's accepted range " + cases::accepted_range(*p.spec)});
        continue;
      }
    } else {
      // Shrink an end towards the value until the key accepts it (a fraction of 1 %, a share, ...).
      for (double* end : {&lo, &hi})
        for (int k = 0; k < 60 && !inside(*end); ++k) *end = p.out.value + 0.5 * (*end - p.out.value);
    }
    // An end the case refuses (a relation: static friction above dynamic) is brought in to the
    // farthest value it accepts.
    for (int e = 0; e < 2; ++e) {
      double& end = e ? hi : lo;
      try {
        source.resolve(overrides(p, end, sets));
        continue;
      } catch (const cases::CaseError& error) {
        p.limited_by[e] = error.diagnostics().empty() ? error.what() : error.diagnostics().front().message;
      }
      const double asked = end;
      double good = p.out.value, bad = end;
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (good + bad);
        try {
          source.resolve(overrides(p, mid, sets));
          good = mid;
        } catch (const cases::CaseError&) {
          bad = mid;
        }
      }
      // Not a hair inside the relation (a Couette gap of 3e-12 mm is no design anyone screens):
      // the last point of a grid of 1/1000 of the asked range, counted from the value, that the
      // case accepts.
      const double grid = std::abs(asked - p.out.value) / 1000;
      end = grid > 0 ? p.out.value + std::trunc((good - p.out.value) / grid) * grid : good;
    }
    p.out.low = lo, p.out.high = hi;
    p.step = options.relative_step * std::max(std::abs(p.out.value), 1e-300);
    plans.push_back(std::move(p));
  }
  if (!problems.empty()) throw cases::CaseError(problems);

  // The case as it is, per selected gear: its evaluator, the screen's margins and check's verdict.
  std::map<std::size_t, std::unique_ptr<DesignEvaluator>> evaluators;
  for (std::size_t i : selected) evaluators[i] = nullptr;
  std::map<std::size_t, Margins> base_margins;
  std::map<std::size_t, bool> base_feasible;
  std::mutex lock;
  // The total counts every end re-checked from the start (refused steps take theirs off) and
  // grows only by the confirmations, which are known once the ends are evaluated.
  std::size_t done = 0, total = 2 * selected.size() + 2 * plans.size();
  for (const Plan& p : plans) total += 2 * p.gear_index.size();
  auto tick = [&] {
    std::lock_guard<std::mutex> guard(lock);
    ++done;
    if (options.progress) options.progress(done, total);
  };
  parallel::run_parallel(2 * selected.size(), options.threads, [&](std::size_t t) {
    throw_if_cancelled(options.cancel);
    const std::size_t i = selected[t / 2];
    const model::Case& c = nominal.gears[i];
    if (t % 2 == 0) {
      auto evaluator = std::make_unique<DesignEvaluator>(c, Objective::Design, options.alignments);
      Margins m = margins_of(c, *evaluator, options.alignments);
      std::lock_guard<std::mutex> guard(lock);
      evaluators[i] = std::move(evaluator);
      base_margins[i] = std::move(m);
    } else {
      const bool feasible = constraints::assess_gear(c).feasible;
      std::lock_guard<std::mutex> guard(lock);
      base_feasible[i] = feasible;
    }
    tick();
  });

  // Central differences of every margin of every gear a value reaches.
  std::vector<std::map<std::size_t, std::vector<double>>> plus(plans.size()), minus(plans.size());
  std::vector<std::string> step_refused(plans.size());
  parallel::run_parallel(2 * plans.size(), options.threads, [&](std::size_t t) {
    throw_if_cancelled(options.cancel);
    const Plan& p = plans[t / 2];
    const double sign = t % 2 == 0 ? 1.0 : -1.0;
    std::map<std::size_t, std::vector<double>> values;
    try {
      const cases::CaseSet moved = source.resolve(overrides(p, p.out.value + sign * p.step, sets));
      for (std::size_t i : p.gear_index)
        values[i] = margins_of(moved.gears[i], *evaluators.at(i), options.alignments).values;
    } catch (const cases::CaseError& e) {
      std::lock_guard<std::mutex> guard(lock);
      step_refused[t / 2] = e.diagnostics().empty() ? e.what() : e.diagnostics().front().message;
    }
    {
      std::lock_guard<std::mutex> guard(lock);
      (sign > 0 ? plus : minus)[t / 2] = std::move(values);
    }
    tick();
  });

  // Each end predicted, and the ends to confirm.
  struct Confirmation {
    std::size_t plan, gear_slot;
    bool high;
    double share;
  };
  std::vector<Confirmation> to_confirm;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    Plan& p = plans[k];
    for (std::size_t slot = 0; slot < p.gear_index.size(); ++slot) {
      const std::size_t i = p.gear_index[slot];
      const Margins& m = base_margins.at(i);
      ScreenedGear g;
      g.gear = nominal.gears[i].gear.number;
      g.feasible = base_feasible.at(i);
      std::vector<double> slopes(m.values.size(), 0.0);
      const bool differenced = step_refused[k].empty() && plus[k].count(i) && minus[k].count(i);
      if (differenced)
        for (std::size_t c = 0; c < slopes.size(); ++c) slopes[c] = (plus[k][i][c] - minus[k][i][c]) / (2 * p.step);
      const auto [m0, at0] = smallest(m.values, slopes, 0.0);
      g.margin = m0;
      g.deciding = m.names[at0];
      for (int e = 0; e < 2; ++e) {
        ScreenedEnd& end = e ? g.high : g.low;
        end.value = e ? p.out.high : p.out.low;
        end.limited_by = p.limited_by[e];
        if (!differenced) {
          end.refused = "the difference step is refused: " + step_refused[k];
          continue;
        }
        const auto [m1, at1] = smallest(m.values, slopes, end.value - p.out.value);
        end.predicted_margin = m1;
        end.predicted_deciding = m.names[at1];
        end.share = share_to_zero(m0, m1);
      }
      p.out.gears.push_back(std::move(g));
    }
  }

  // Every end evaluated as well as predicted (one evaluation of the design shift's alignments and
  // the closed forms, as a difference step): the linear prediction misses margins that bend over
  // the range (an open clutch's radius, a relation's end where nothing engages). The share and
  // the deciding margin are the larger of predicted and evaluated.
  struct EndJob {
    std::size_t plan, gear_slot;
    bool high;
  };
  std::vector<EndJob> ends;
  for (std::size_t k = 0; k < plans.size(); ++k)
    for (std::size_t slot = 0; slot < plans[k].out.gears.size(); ++slot)
      for (bool high : {false, true})
        if ((high ? plans[k].out.gears[slot].high : plans[k].out.gears[slot].low).refused.empty()) ends.push_back({k, slot, high});
  {
    std::lock_guard<std::mutex> guard(lock);
    for (const Plan& p : plans) total -= 2 * p.gear_index.size();
    total += ends.size();
  }
  parallel::run_parallel(ends.size(), options.threads, [&](std::size_t t) {
    throw_if_cancelled(options.cancel);
    const EndJob& j = ends[t];
    Plan& p = plans[j.plan];
    ScreenedGear& g = p.out.gears[j.gear_slot];
    ScreenedEnd& end = j.high ? g.high : g.low;
    const std::size_t i = p.gear_index[j.gear_slot];
    const cases::CaseSet moved = source.resolve(overrides(p, end.value, sets));
    const Margins m = margins_of(moved.gears[i], *evaluators.at(i), options.alignments);
    const auto [m1, at1] = smallest(m.values, std::vector<double>(m.values.size(), 0.0), 0.0);
    {
      std::lock_guard<std::mutex> guard(lock);
      end.evaluated_margin = m1;
      end.evaluated_deciding = m.names[at1];
      const double evaluated_share = share_to_zero(g.margin, m1);
      end.share = std::max(end.share, evaluated_share);
    }
    tick();
  });
  for (const EndJob& j : ends) { // the ends not refused, as evaluated
    const ScreenedGear& g = plans[j.plan].out.gears[j.gear_slot];
    const ScreenedEnd& end = j.high ? g.high : g.low;
    if (end.share >= options.confirm_share) to_confirm.push_back({j.plan, j.gear_slot, j.high, end.share});
  }

  // `check` at the ends nearest to a change of verdict, the most likely first.
  std::stable_sort(to_confirm.begin(), to_confirm.end(), [](const Confirmation& a, const Confirmation& b) { return a.share > b.share; });
  if (static_cast<int>(to_confirm.size()) > options.max_confirmations) to_confirm.resize(static_cast<std::size_t>(options.max_confirmations));
  {
    std::lock_guard<std::mutex> guard(lock);
    total += to_confirm.size();
  }
  parallel::run_parallel(to_confirm.size(), options.threads, [&](std::size_t t) {
    throw_if_cancelled(options.cancel);
    const Confirmation& c = to_confirm[t];
    Plan& p = plans[c.plan];
    ScreenedEnd& end = c.high ? p.out.gears[c.gear_slot].high : p.out.gears[c.gear_slot].low;
    const cases::CaseSet moved = source.resolve(overrides(p, end.value, sets));
    const bool feasible = constraints::assess_gear(moved.gears[p.gear_index[c.gear_slot]]).feasible;
    {
      std::lock_guard<std::mutex> guard(lock);
      end.feasible = feasible;
    }
    tick();
  });
  screen.confirmations = static_cast<int>(to_confirm.size());

  for (Plan& p : plans) screen.ranked.push_back(std::move(p.out));
  std::stable_sort(screen.ranked.begin(), screen.ranked.end(), [](const ScreenedAssumption& a, const ScreenedAssumption& b) {
    if (a.flips() != b.flips()) return a.flips();
    return a.share() > b.share();
  });
  return screen;
}

} // namespace syncopt::design
