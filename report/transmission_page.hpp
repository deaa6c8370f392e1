#pragma once
// The feasibility report's transmission page (check --transmission --out): in front of the gear
// pages, a schematic of the shafts, synchronisers, gears and cone counts, the matrix side x oil
// temperature coloured by its verdict, the cycle-weighted mean, the worst shift and each
// synchroniser's verdict, all read from the one TransmissionCheckResult.

#include <string>

#include "syncopt/commands/transmission_check.hpp"
#include "syncopt/report/document.hpp"

namespace syncopt::report {

/// The schematic as a self-contained SVG: each input shaft a line with its gears' synchroniser
/// sides (gear, cone count, verdict colour) paired on their sleeves.
std::string transmission_schematic_svg(const commands::TransmissionCheckResult& r);

/// The page; `figure_number` is the schematic's, `svg_file` the name it is written under.
Section transmission_section(const commands::TransmissionCheckResult& r, int figure_number, const std::string& svg_file);

} // namespace syncopt::report
