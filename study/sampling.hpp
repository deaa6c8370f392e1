#pragma once
// A study's plan and its samples: which case keys are uncertain and how they are distributed,
// how the sample points are drawn, and the case of any one sample. A sample's values depend on
// (seed, sample index) alone (study/random.hpp), never on how many workers draw them.

#include <array>
#include <cstdint>
#include <string_view>

#include "syncopt/common/enum_names.hpp"
#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::study {

enum class Distribution {
  Normal,  ///< mean: the case's value; truncated to the key's accepted range
  Uniform, ///< over [low, high], inside the key's accepted range
  Values,  ///< one of a list, equally likely (the levels of a full factorial)
};

/// One uncertain case key, in the key's file units (`cone.angle_deg`: degrees).
struct UncertainKey {
  std::string key;
  Distribution distribution = Distribution::Normal;
  double sd = 0;                 ///< Normal
  double low = 0, high = 0;      ///< Uniform
  std::vector<double> values;    ///< Values
};

enum class Sampling {
  MonteCarlo,     ///< independent draws
  LatinHypercube, ///< each key's range cut in `samples` strata of equal probability, each used once
  FullFactorial,  ///< every combination of the keys' values (every key a Values list)
};

/// Its option names (common/enum_names.hpp: name_of, choice_from), and its words for a reader.
constexpr std::array<std::string_view, 3> enum_names(Sampling) { return {"mc", "lhs", "factorial"}; }
using common::choice_from;
using common::name_of;
std::string sampling_words(Sampling s);

struct StudyPlan {
  int gear = 0;
  std::uint64_t samples = 0; ///< ignored by a full factorial (the product of the levels)
  std::uint64_t seed = 1;
  Sampling sampling = Sampling::MonteCarlo;
  std::vector<UncertainKey> keys;
  std::optional<double> alignment_rad; ///< fixed psi_0; absent: uniform over one tooth pitch
  bool margins = false; ///< also each sample's design-only constraint margins (Sampler::constraints())
};

/// Most samples of a Latin hypercube (its strata permutations are held in memory: 4 bytes per
/// sample and key) and of any study (a CSV row is about 200 bytes: 200 GB at this cap).
inline constexpr std::uint64_t kMaxLatinHypercubeSamples = 10'000'000;
inline constexpr std::uint64_t kMaxSamples = 1'000'000'000;

/// "cone.friction_dynamic=normal:0.005", "oil.temperature_c=uniform:-20:100",
/// "operating.engine_speed_rpm=values:1500,3000,4500". Throws std::invalid_argument naming the
/// text and the accepted forms.
UncertainKey parse_uncertain_key(const std::string& text);
std::string distribution_text(const UncertainKey& k); ///< the form parse_uncertain_key reads

/// One sample: each key's value in file units, in plan order, and the tooth alignment.
struct Sample {
  std::uint64_t index = 0;
  std::vector<double> values;
  double alignment_rad = 0;
};

class Sampler {
 public:
  /// Checks every key against the schema and the nominal case (a number the case states, a
  /// distribution inside the key's accepted range); throws std::invalid_argument naming the key.
  Sampler(StudyPlan plan, model::Case nominal);

  std::uint64_t samples() const { return samples_; }
  const StudyPlan& plan() const { return plan_; }
  const model::Case& nominal() const { return nominal_; }
  /// The constraints a sample's margins cover: those of the nominal case that depend on the
  /// design alone (closed form, microseconds); the drag-map ones would need a drag map per sample.
  const std::vector<const constraints::ConstraintSpec*>& constraints() const { return constraints_; }
  /// The nominal value of key i, in file units (a Normal's mean).
  double nominal_value(std::size_t i) const { return nominal_values_[i]; }

  Sample sample(std::uint64_t index) const;
  /// The case a sample describes; `problem` receives the relation it breaks (static friction
  /// below dynamic, ...), empty when none.
  model::Case case_of(const Sample& s, std::string* problem) const;

 private:
  double draw(std::size_t key, std::uint64_t index) const;
  StudyPlan plan_;
  model::Case nominal_;
  std::vector<const constraints::ConstraintSpec*> constraints_;
  std::vector<const cases::KeySpec*> specs_;
  std::vector<double> nominal_values_;
  std::uint64_t samples_ = 0;
  std::vector<std::vector<std::uint32_t>> strata_; ///< Latin hypercube: per key, sample -> stratum
  double pitch_rad_ = 0;
};

} // namespace syncopt::study
