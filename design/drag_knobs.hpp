#pragma once
// Cold start, actionable (issue 40 item 2): where no geometry in the bounds carries the drag, what
// each of the drag model's own knobs gives. Each knob is a case key the model has (the open
// clutches' cooling flow and clearance, the oil's grade, the windage multiplier, the bearings'
// Palmgren factors), moved by one stated engineering step; its row says how much drag it removes
// at the failing point and whether the gear then passes. No knob the model lacks is invented.

#include <string>
#include <vector>

#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/nearest_fix.hpp"

namespace syncopt::design {

/// One change of a knob: a case key from its value to another, in the key's unit.
struct KnobChange {
  std::string key; ///< "clutch1.open_flow_l_min"
  std::string unit;
  double from = 0, to = 0;
};

/// One row of the table: a knob's step (or every step together), its effect at the failing point
/// and the gear's verdict with it.
struct KnobEffect {
  std::string what;                 ///< "half the cooling flow to the open pack K1", "every knob above together"
  std::vector<KnobChange> changes;  ///< one key, two for the oil's grade, every key for the row of all
  double drag_before_nm = 0;        ///< the binding drag constraint's value at its failing point
  double drag_after_nm = 0;         ///< the same constraint at the same point with the change
  double removed_nm() const { return drag_before_nm - drag_after_nm; }
  bool passes = false;              ///< the gear, with the change, passes check (assessed in full where its drag map passes)
  std::vector<std::string> still_failing; ///< the checks it still fails (design::failing_checks), empty when it passes
};

struct KnobTable {
  DragRelief at;                    ///< the failing point: the violated drag constraint needing the most relief
  std::vector<KnobEffect> rows;     ///< each knob the case's drag model has, then all together
};

/// The table for a gear that fails a drag-map constraint (else empty rows): `c` as assessed (its
/// drag map's temperatures written in), `a` its assessment. A knob of a drag source the model does
/// not use (the constant drag model has none) gives no row.
KnobTable drag_knob_table(const model::Case& c, const constraints::GearAssessment& a);

/// `c` with `change` applied (the key in its unit); throws std::invalid_argument for a key that is
/// no knob. The same value `--set key=to` gives the loaded case (tested).
model::Case with_knob(model::Case c, const KnobChange& change);

} // namespace syncopt::design
