#pragma once
// A failing gear's fixes and what its drag must give, in the words of every output that shows
// them (check's text and JSON, the report's verdict banner, whatif): the fix as the user applies
// it (--set lines, gear-prefixed in a file of several gears or under the synchroniser for a key
// both its sides share, and a TOML patch), its distance,
// time and margins; the drag reduction needed at a violated drag constraint's worst point.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/design/drag_knobs.hpp"
#include "syncopt/design/nearest_fix.hpp"

namespace syncopt::report {

std::string set_line(const design::DesignFix& f, const cases::KeyAddress& at);
/// "synchroniser S24's chamfer.pitch_diameter_mm is gear 2's too: check gear 2 again" where the
/// fix moves a value both sides of the gear's sleeve share; else empty.
std::string shared_note(const design::DesignFix& f, const cases::KeyAddress& at);
std::string toml_patch(const design::DesignFix& f, const cases::KeyAddress& at);
nlohmann::json fixes_json(const std::vector<design::DesignFix>& fixes, const cases::KeyAddress& at);
/// "gear N: the nearest feasible designs ...", one entry per feasible fix with its --set line,
/// and where none is feasible what the drag must give.
/// The --set words that take `from`'s design variables (and cone count) to `to`'s, each key where
/// `at` writes it; only the ones that differ, in file units at full precision.
std::string design_set_words(const model::Case& from, const model::Case& to, const cases::KeyAddress& at);

/// "all variables", or "chamfer.angle_deg alone" (the variable by its case key).
std::string fix_freedom(const design::DesignFix& f);
/// The re-check's nearest limit: "smallest margin 0.2 %", or on it "blocking meets its required
/// 5.0 % exactly" / "geometry exactly at its limit"; for a fix asked a margin or tolerances, its
/// smallest condition over the design and the tolerances' ends, and what was asked.
std::string fix_margin_text(const design::DesignFix& f);
/// What a search was asked beyond the case: "2.0 % above every required margin, at both ends of
/// chamfer.angle_deg +-0.25 deg"; empty for nothing.
std::string asked_text(const design::FixRequirements& asked);
/// "chamfer.angle_deg 55 to 55.81 deg; ...".
std::string fix_changes_text(const design::DesignFix& f);

/// The command that writes `set_words` into the case file `source` (quoted for a POSIX shell where it needs it).
std::string case_apply_line(const std::string& source, const std::string& set_words);

/// The fixes as `check` prints them; it ends with the `case apply` line of the nearest one.
std::string fixes_text(const std::vector<design::DesignFix>& fixes, const constraints::GearAssessment& a, const cases::KeyAddress& at,
                       const std::string& source);
/// Where no fix is feasible, what is known: "no design within the bounds restores it:
/// sync_capacity is violated over the whole box ..." where the closed forms prove it
/// (design::violated_over_bounds), else "the search found none ..." (a search, not a proof).
std::string no_fix_text(const constraints::GearAssessment& a);
/// One fix in a sentence: "all variables (distance 0.333, engages in 284.9 ms): --set ...".
std::string fix_sentence(const design::DesignFix& f, const cases::KeyAddress& at);

/// "block_out needs 12.3 N m less drag at 2-1 downshift, 6000 rpm, -20 degC (drag 52.3 N m, limit
/// 40.0 N m)", one line a reduction: constraints needing the same one at the same point together
/// ("block_out and indexing need ...").
std::vector<std::string> relief_lines(const std::vector<design::DragRelief>& relief);
nlohmann::json relief_json(const std::vector<design::DragRelief>& relief);
/// One gear of `whatif --json`: per temperature (the nominal one first) the verdict, times, the
/// failing checks and those that flipped against the nominal, a failing one's fixes and drag
/// relief; and the fixes found at every temperature.
nlohmann::json whatif_gear_json(const model::Case& c, const std::vector<double>& temps_c, const std::vector<design::TemperatureCheck>& checks,
                                const cases::KeyAddress& at);
/// One gear of `check --json`: its assessment and, when it fails, its fixes and drag relief.
nlohmann::json checked_gear_json(const constraints::GearAssessment& a, const std::vector<design::DesignFix>& fixes, const cases::KeyAddress& at,
                                 const design::KnobTable& knobs = {});

} // namespace syncopt::report
