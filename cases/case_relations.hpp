#pragma once
// The one table of relations between case keys (static friction above dynamic, one entry per
// gear in every per-gear list, bounds in order, ...), beside the schema that checks each key on
// its own. The loader applies it to every resolved gear and reports each violation where the
// user last changed one of its keys; relation_problems() and validate() apply it to a Case built
// in code.

#include <string>
#include <string_view>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::cases {

/// One relation a case breaks: the key it is reported under, the message, the key whose
/// location the message points at (empty: `key`'s own), and the other keys the relation reads:
/// the loader names the one of them the user changed last instead of `key` when `key` was not.
struct Violation {
  std::string key;
  std::string message;
  std::string located_at;
  std::vector<std::string> also = {};
};

struct Relation {
  std::string_view rule; ///< in words, for maintainers and `docs`: "cone.friction_static >= cone.friction_dynamic"
  void (*check)(const model::Case& c, std::vector<Violation>& out);
};

/// Every relation, in the order the loader reports them.
const std::vector<Relation>& case_relations();

/// The violations of every relation by `c` (keys each valid on their own).
std::vector<Violation> violations_of(const model::Case& c);

/// Values accepted but implausible, for a warning: a design variable ten times outside its own
/// [bounds] (or a tenth of the lower bound), with the unit slip that would bring it inside
/// (metres or micrometres typed as mm, radians as degrees) when there is one.
std::vector<Violation> implausible_values(const model::Case& c);

} // namespace syncopt::cases
