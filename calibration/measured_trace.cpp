#include "syncopt/calibration/measured_trace.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/csv_table.hpp"
#include "syncopt/cases/input_guard.hpp"
#include "syncopt/common/enum_names.hpp"
#include "syncopt/common/text.hpp"

namespace syncopt::calibration {
namespace {

// Ranges wide enough for any synchroniser rig, narrow enough to catch a unit slip: a sleeve
// travels millimetres, an actuator's apply pressure reaches bar, a gear turns below 30,000 rpm.
const std::array<ChannelSpec, kChannelCount> kSpecs = {{
    {Channel::SleevePosition, "m", -0.005, 0.05, "millimetres where metres are expected? (divide by 1000)",
     [](const model::TraceSample& s) { return s.x_m; }},
    {Channel::P1, "Pa", -2e5, 1e8, "bar or MPa where pascals are expected? (1 bar = 1e5 Pa)",
     [](const model::TraceSample& s) { return s.p1_pa; }},
    {Channel::P2, "Pa", -2e5, 1e8, "bar or MPa where pascals are expected? (1 bar = 1e5 Pa)",
     [](const model::TraceSample& s) { return s.p2_pa; }},
    {Channel::GearSpeed, "rad/s", -3000, 3000, "rpm where rad/s are expected? (1 rpm = 0.10472 rad/s)",
     [](const model::TraceSample& s) { return s.gear_speed_rad_s; }},
    {Channel::Slip, "rad/s", -3000, 3000, "rpm where rad/s are expected? (1 rpm = 0.10472 rad/s)",
     [](const model::TraceSample& s) { return s.slip_rad_s; }},
    {Channel::SleeveForce, "N", -1e5, 1e5, "a force in other units than newtons?",
     [](const model::TraceSample& s) { return s.sleeve_force_n; }},
}};

// An apply chamber that never reaches 0.1 bar cannot have moved a sleeve: bar or MPa read as Pa.
constexpr double kLeastApplyPeakPa = 1e4;

[[noreturn]] void refuse(const std::string& source, std::size_t line, std::size_t column, const std::string& key, const std::string& message) {
  cases::refuse_csv(source, line, column, key, message);
}

} // namespace

const ChannelSpec& spec_of(Channel c) { return kSpecs.at(static_cast<std::size_t>(c)); }

const std::vector<double>* MeasuredTrace::column(Channel c) const {
  for (const auto& [channel, values] : channels)
    if (channel == c) return &values;
  return nullptr;
}

MeasuredTrace parse_measured_trace(std::string_view text, const std::string& source) {
  MeasuredTrace trace;
  trace.source = source;
  const std::vector<std::string_view> lines = cases::csv_lines(text);
  if (lines.empty()) refuse(source, 1, 0, "time_s", "the trace is empty: expected a header line with time_s and channel names");

  // The header: time_s, the model's channels, anything else ignored (said once).
  const std::vector<cases::CsvField> header = cases::csv_fields(lines[0]);
  std::optional<std::size_t> time_column;
  std::vector<std::pair<std::size_t, Channel>> used;
  for (std::size_t k = 0; k < header.size(); ++k) {
    const std::string name(header[k].text);
    if (name == "time_s") {
      if (time_column) refuse(source, 1, header[k].column, name, "appears twice in the header");
      time_column = k;
    } else if (const auto ch = common::parse_choice<Channel>(name)) {
      for (const auto& u : used)
        if (u.second == *ch) refuse(source, 1, header[k].column, name, "appears twice in the header");
      used.emplace_back(k, *ch);
    } else {
      trace.ignored_columns.push_back(name);
    }
  }
  if (!time_column) {
    refuse(source, 1, 0, "time_s", "the header has no time_s column (the time of each sample, in seconds)" + cases::separator_hint(lines[0]));
  }
  if (used.empty())
    refuse(source, 1, 0, "time_s",
           "the header names none of the model's channels; accepted: " + common::quoted_list(common::names_of<Channel>()));
  const std::size_t rows = lines.size() - 1;
  if (rows < kMinSamples)
    refuse(source, lines.size(), 0, "time_s",
           "the trace has " + std::to_string(rows) + " samples; at least " + std::to_string(kMinSamples) + " are needed for a fit");
  if (rows > kMaxSamples)
    refuse(source, kMaxSamples + 2, 0, "time_s",
           "the trace has " + std::to_string(rows) + " samples; accepted at most " + std::to_string(kMaxSamples) +
               " (resample it: 1 kHz is plenty for an engagement)");

  trace.time_s.reserve(rows);
  for (const auto& u : used) trace.channels.emplace_back(u.second, std::vector<double>{});
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t line_no = r + 2;
    const std::vector<cases::CsvField> fields = cases::csv_fields(lines[r + 1]);
    if (fields.size() != header.size())
      refuse(source, line_no, 0, "time_s",
             "the row has " + std::to_string(fields.size()) + " fields, the header " + std::to_string(header.size()));
    auto value_at = [&](std::size_t k, const std::string& name) {
      const std::optional<double> v = cases::csv_number(fields[k].text);
      if (!v || !std::isfinite(*v))
        refuse(source, line_no, fields[k].column, name,
               "'" + std::string(fields[k].text) + "' is not a finite number (no NaN, inf or empty field in a measured trace)");
      return *v;
    };
    const double t = value_at(*time_column, "time_s");
    if (!trace.time_s.empty() && !(t > trace.time_s.back()))
      refuse(source, line_no, fields[*time_column].column, "time_s",
             "time does not increase: " + common::shortest_number(t) + " s after " + common::shortest_number(trace.time_s.back()) + " s");
    trace.time_s.push_back(t);
    for (std::size_t c = 0; c < used.size(); ++c) {
      const ChannelSpec& spec = spec_of(used[c].second);
      const std::string name(enum_names(Channel{})[static_cast<std::size_t>(spec.channel)]);
      const double v = value_at(used[c].first, name);
      if (v < spec.min || v > spec.max) {
        std::ostringstream why;
        why << common::shortest_number(v) << " " << spec.unit << " is outside the physical range [" << spec.min << ", " << spec.max
            << "] " << spec.unit << ": " << spec.slip_hint;
        refuse(source, line_no, fields[used[c].first].column, name, why.str());
      }
      trace.channels[c].second.push_back(v);
    }
  }
  if (const auto* p1 = trace.column(Channel::P1)) {
    double peak = p1->front();
    for (double v : *p1) peak = std::max(peak, v);
    if (peak < kLeastApplyPeakPa)
      refuse(source, 2, 0, "p1_pa",
             "the apply pressure never exceeds " + common::shortest_number(peak) + " Pa, too little to move a sleeve: " +
                 std::string(spec_of(Channel::P1).slip_hint));
  }
  return trace;
}

MeasuredTrace read_measured_trace(const std::filesystem::path& path) {
  const cases::FileText file = cases::read_case_text(path);
  if (!file.problem.empty()) throw cases::CaseError({{path.string(), "file", file.problem}});
  return parse_measured_trace(file.text, path.string());
}

} // namespace syncopt::calibration
