#pragma once
// `check --compare A B`: two variants of a design side by side, gear by gear: each one's verdict
// and engagement time, every constraint's margin in both, and the case keys that differ.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/window.hpp"

namespace syncopt::commands {

struct CompareOptions {
  std::optional<int> gear;         ///< nothing: every gear of A (B must hold each)
  std::vector<double> oil_temps_c; ///< the drag map's temperatures; empty: each case's constraints.oil_temps_c

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

/// A case key whose value differs, as the case file writes it ("cone.angle_deg"); a value is null
/// where that variant lacks the key. JSON values: a key's value is a number, a string, a list.
struct KeyChange {
  std::string key;
  nlohmann::json a, b;
};

struct ComparedGear {
  int gear = 0;
  constraints::GearAssessment a, b;
  std::vector<KeyChange> changed; ///< in the key's order, then B's keys that A lacks
};

struct CompareResult {
  std::string a_source, b_source;
  std::vector<ComparedGear> gears;
};

/// Throws OptionsError, cases::CaseError when B lacks a gear A has (named as B's), or
/// parallel::Cancelled once run.cancel is set. run.progress counts the 2 x gears assessed.
CompareResult compare(const cases::CaseSet& a, const cases::CaseSet& b, const CompareOptions& options, const RunControl& run = {});

/// The comparison page's design windows: each gear's window of A in the report's plane and grid
/// (cone angle x chamfer angle, commands::kReportWindowCoarse), B's design marked with its own
/// verdict and time ("B"). On run.threads workers; throws parallel::Cancelled once run.cancel is set.
std::vector<design::DesignWindow> compare_windows(const CompareResult& r, const RunControl& run = {});

} // namespace syncopt::commands
