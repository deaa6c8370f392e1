#include "syncopt/study/sampling.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "syncopt/common/input_error.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/study/random.hpp"

namespace syncopt::study {
namespace {

// Streams of the counter-based generator: key i draws from stream i.
constexpr std::uint64_t kAlignmentStream = 1ULL << 32;
constexpr std::uint64_t kStrataStream = 1ULL << 33; // + key: the Latin hypercube's shuffles

double number(const std::string& text, const std::string& whole) {
  double v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw common::InputError("vary", "'" + text + "' is not a finite number", whole);
  return v;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = text.find(by, start);
    out.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

bool inside(const cases::KeySpec& s, double v) {
  return (s.min_open ? v > s.min : v >= s.min) && (s.max_open ? v < s.max : v <= s.max);
}

std::string shortest(double v) { return common::shortest_number(v); }

} // namespace

UncertainKey parse_uncertain_key(const std::string& text) {
  const std::string forms = "accepted: KEY=normal:SD, KEY=uniform:LOW:HIGH, KEY=values:A,B,...";
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw common::InputError("vary", "no KEY=; " + forms, text.empty() ? "''" : text);
  UncertainKey k;
  k.key = text.substr(0, eq);
  const std::vector<std::string> parts = split(text.substr(eq + 1), ':');
  const std::string& kind = parts[0];
  if (kind == "normal" && parts.size() == 2) {
    k.distribution = Distribution::Normal;
    k.sd = number(parts[1], text);
    if (!(k.sd > 0)) throw common::InputError("vary", "the standard deviation must be positive", text);
  } else if (kind == "uniform" && parts.size() == 3) {
    k.distribution = Distribution::Uniform;
    k.low = number(parts[1], text);
    k.high = number(parts[2], text);
    if (!(k.high > k.low)) throw common::InputError("vary", "HIGH must exceed LOW", text);
  } else if (kind == "values" && parts.size() == 2) {
    k.distribution = Distribution::Values;
    for (const std::string& v : split(parts[1], ',')) k.values.push_back(number(v, text));
  } else {
    throw common::InputError("vary", forms, text);
  }
  return k;
}

std::string distribution_text(const UncertainKey& k) {
  // Appended piece by piece: GCC 12's -Wrestrict misreads "literal" + std::string&& at -O3.
  std::string out;
  switch (k.distribution) {
    case Distribution::Normal:
      out.append("normal:").append(shortest(k.sd));
      return out;
    case Distribution::Uniform:
      out.append("uniform:").append(shortest(k.low)).append(":").append(shortest(k.high));
      return out;
    case Distribution::Values: break;
  }
  out.append("values:");
  for (std::size_t i = 0; i < k.values.size(); ++i) out.append(i ? "," : "").append(shortest(k.values[i]));
  return out;
}

std::string sampling_words(Sampling s) {
  switch (s) {
    case Sampling::LatinHypercube: return "Latin hypercube";
    case Sampling::FullFactorial: return "full factorial";
    case Sampling::MonteCarlo: break;
  }
  return "Monte Carlo";
}

Sampler::Sampler(StudyPlan plan, model::Case nominal)
    : plan_(std::move(plan)), nominal_(std::move(nominal)), constraints_(constraints::design_only_constraints(nominal_)) {
  if (plan_.keys.empty()) throw common::InputError("vary", "a study needs at least one KEY=DISTRIBUTION");
  for (std::size_t i = 0; i < plan_.keys.size(); ++i) {
    const UncertainKey& k = plan_.keys[i];
    for (std::size_t j = 0; j < i; ++j)
      if (plan_.keys[j].key == k.key) throw common::InputError("vary", "given twice", k.key);
    if (k.key == "operating.alignment_rad") // every sample sets it (Sample::alignment_rad)
      throw common::InputError("vary", "the alignment is uniform over one pitch; the study's own alignment option fixes it", "operating.alignment_rad");
    const cases::KeySpec* spec = cases::find_key(k.key);
    if (!spec || spec->kind != cases::ValueKind::Number)
      throw common::InputError("vary", "not a numeric key of a gear's case (see `syncopt case check`)", k.key);
    const std::optional<double> si = spec->si(nominal_);
    if (!si) throw common::InputError("vary", "the case does not state it, so it has no nominal value", k.key);
    const double nominal_value = (*si - spec->offset) / spec->scale;
    const std::string range = cases::accepted_range(*spec);
    auto require_inside = [&](double v) {
      if (!inside(*spec, v))
        throw common::InputError("vary", shortest(v) + " is outside the key's accepted range " + range, k.key + "=" + distribution_text(k));
    };
    // A normal wider than the whole range is a uniform over it, and its truncation by inversion
    // would cancel (both tails round to 1/2): refused. With the nominal inside the range and the
    // SD at most its width, Phi(b) - Phi(a) >= Phi(1) - 1/2, so the inversion keeps its digits.
    if (k.distribution == Distribution::Normal && k.sd > spec->max - spec->min)
      throw common::InputError("vary",
                               "the standard deviation exceeds the width " + shortest(spec->max - spec->min) + " of the key's accepted range " +
                                   range + "; a normal that wide is a uniform: give uniform:LOW:HIGH",
                               k.key + "=" + distribution_text(k));
    if (k.distribution == Distribution::Uniform) require_inside(k.low), require_inside(k.high);
    for (double v : k.values) require_inside(v);
    if (k.distribution == Distribution::Values && k.values.empty()) throw common::InputError("vary", "no values", k.key);
    specs_.push_back(spec);
    nominal_values_.push_back(nominal_value);
  }
  if (plan_.sampling == Sampling::FullFactorial) {
    samples_ = 1;
    for (const UncertainKey& k : plan_.keys) {
      if (k.distribution != Distribution::Values)
        throw common::InputError("vary", "a full factorial needs every key as values:A,B,...", k.key);
      if (samples_ > kMaxSamples / k.values.size()) throw common::InputError("vary", "the full factorial has more than 1e9 combinations");
      samples_ *= k.values.size();
    }
  } else {
    samples_ = plan_.samples;
    if (samples_ < 1 || samples_ > kMaxSamples) throw common::InputError("samples", "must lie in [1, 1e9]");
  }
  if (plan_.sampling == Sampling::LatinHypercube) {
    if (samples_ > kMaxLatinHypercubeSamples)
      throw common::InputError("sampling", "holds its strata in memory: at most 1e7 samples; use mc beyond", "lhs");
    // Per key, a Fisher-Yates shuffle of the strata drawn from the key's own stream.
    strata_.resize(plan_.keys.size());
    for (std::size_t i = 0; i < plan_.keys.size(); ++i) {
      std::vector<std::uint32_t>& p = strata_[i];
      p.resize(samples_);
      std::iota(p.begin(), p.end(), 0u);
      for (std::uint64_t n = samples_; n > 1; --n) {
        const auto j = static_cast<std::uint64_t>(uniform_open(plan_.seed, n, kStrataStream + i) * static_cast<double>(n));
        std::swap(p[n - 1], p[std::min(j, n - 1)]);
      }
    }
  }
  pitch_rad_ = 2.0 * model::kPi / nominal_.chamfer.teeth;
}

double Sampler::draw(std::size_t i, std::uint64_t index) const {
  const UncertainKey& k = plan_.keys[i];
  if (plan_.sampling == Sampling::FullFactorial) { // mixed radix, the first key fastest
    std::uint64_t rest = index;
    for (std::size_t j = 0; j < i; ++j) rest /= plan_.keys[j].values.size();
    return k.values[rest % k.values.size()];
  }
  double u = uniform_open(plan_.seed, index, i);
  if (plan_.sampling == Sampling::LatinHypercube) u = (strata_[i][index] + u) / static_cast<double>(samples_);
  switch (k.distribution) {
    case Distribution::Uniform: return k.low + u * (k.high - k.low);
    case Distribution::Values: return k.values[std::min(k.values.size() - 1, static_cast<std::size_t>(u * k.values.size()))];
    case Distribution::Normal: break;
  }
  // Truncated to the accepted range by inversion: u maps onto [Phi(a), Phi(b)].
  const cases::KeySpec& s = *specs_[i];
  const double mean = nominal_values_[i];
  const double pa = normal_cdf((s.min - mean) / k.sd), pb = normal_cdf((s.max - mean) / k.sd);
  const double p = std::clamp(pa + u * (pb - pa), 1e-300, 1.0 - 1e-16);
  double v = mean + k.sd * normal_quantile(p);
  // An open end of the range is never reached, however close the draw comes.
  if (!inside(s, v)) v = std::clamp(v, std::nextafter(s.min, s.max), std::nextafter(s.max, s.min));
  return v;
}

Sample Sampler::sample(std::uint64_t index) const {
  Sample s;
  s.index = index;
  for (std::size_t i = 0; i < plan_.keys.size(); ++i) s.values.push_back(draw(i, index));
  s.alignment_rad = plan_.alignment_rad ? *plan_.alignment_rad : uniform_open(plan_.seed, index, kAlignmentStream) * pitch_rad_;
  return s;
}

model::Case Sampler::case_of(const Sample& s, std::string* problem) const {
  model::Case c = nominal_;
  for (std::size_t i = 0; i < specs_.size(); ++i) specs_[i]->set_si(c, s.values[i] * specs_[i]->scale + specs_[i]->offset);
  // A new engine speed or oil temperature is a new shift: its idle equilibrium, as `check` does.
  const double engine_rad_s = c.operating.engine_speed_rad_s, oil_k = c.oil.temperature_k;
  c.operating.engine_speed_rad_s = nominal_.operating.engine_speed_rad_s;
  c.oil.temperature_k = nominal_.oil.temperature_k;
  c = constraints::at_operating_point(c, engine_rad_s, oil_k);
  c.operating.alignment_rad = s.alignment_rad;
  if (problem) {
    problem->clear();
    for (const cases::Diagnostic& d : cases::relation_problems(c, "sample " + std::to_string(s.index)))
      *problem += (problem->empty() ? "" : "; ") + d.key + ": " + d.message;
  }
  return c;
}

} // namespace syncopt::study
