#include "syncopt/report/calibration_report.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "syncopt/common/enum_names.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/report/results_json.hpp"

namespace syncopt::report {
namespace {

using calibration::Channel;

std::string channel_name(Channel c) { return common::name_of(c); }

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string g(double v, int digits = 5) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

std::string ms(std::optional<double> s) { return s ? g(*s * 1e3, 5) + " ms" : std::string("not reached"); }

std::string signed_g(double v, int digits) { return (v > 0 ? "+" : "") + g(v, digits); }

} // namespace

nlohmann::json trace_comparison_json(const calibration::TraceComparison& t) {
  nlohmann::json j;
  j["source"] = t.source;
  j["gear"] = t.gear;
  j["outcome"] = model::name_of(t.outcome);
  j["time_offset_ms"] = t.time_offset_s * 1e3;
  j["time_offset_fitted"] = t.time_offset_fitted;
  j["channels"] = nlohmann::json::array();
  for (const auto& c : t.channels)
    j["channels"].push_back({{"channel", channel_name(c.channel)},
                             {"unit", std::string(calibration::spec_of(c.channel).unit)},
                             {"samples", c.samples},
                             {"rms", c.rms},
                             {"max_abs", c.max_abs},
                             {"noise_sd", c.noise_sd > 0 ? nlohmann::json(c.noise_sd) : nlohmann::json(nullptr)},
                             {"noise_estimated", c.noise_estimated},
                             {"rms_over_noise", c.noise_sd > 0 ? nlohmann::json(c.rms / c.noise_sd) : nlohmann::json(nullptr)},
                             {"tolerance", number_or_null(c.tolerance)},
                             {"within_tolerance", !c.tolerance || c.rms <= *c.tolerance}});
  j["phase_ends"] = nlohmann::json::array();
  for (const auto& p : t.phase_ends) {
    std::optional<double> difference;
    if (p.measured_s && p.simulated_s) difference = (*p.simulated_s - *p.measured_s) * 1e3;
    j["phase_ends"].push_back({{"what", p.what},
                               {"measured_ms", number_or_null(p.measured_s ? std::optional(*p.measured_s * 1e3) : std::nullopt)},
                               {"simulated_ms", number_or_null(p.simulated_s ? std::optional(*p.simulated_s * 1e3) : std::nullopt)},
                               {"difference_ms", number_or_null(difference)}});
  }
  j["phase_tolerance_ms"] = number_or_null(t.phase_tolerance_s ? std::optional(*t.phase_tolerance_s * 1e3) : std::nullopt);
  j["tolerance_given"] = t.tolerance_given();
  j["within_tolerance"] = t.tolerance_given() ? nlohmann::json(t.within_tolerance()) : nlohmann::json(nullptr); // null: none given
  j["validated"] = t.validated();
  return j;
}

nlohmann::json validation_json(const commands::ValidateResult& v) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& t : v.traces) list.push_back(trace_comparison_json(t));
  return {{"validated", v.validated},
          {"tolerance_given", v.tolerance_given},
          {"within_tolerance", v.tolerance_given ? nlohmann::json(v.within_tolerance) : nlohmann::json(nullptr)},
          {"traces", list}};
}

nlohmann::json calibration_json(const calibration::CalibrationResult& r) {
  nlohmann::json j;
  j["status"] = common::name_of(r.status);
  j["estimates"] = r.estimates(); // converged with every value inside its range: calibrate's exit 0
  j["message"] = r.message;
  j["iterations"] = r.iterations;
  j["simulations"] = r.evaluations;
  j["initial_cost"] = r.initial_cost;
  j["cost"] = r.cost;
  j["residuals"] = r.residual_count;
  j["residual_variance"] = r.residual_variance;
  j["condition_number"] = finite_or_null(r.condition_number);
  j["values"] = nlohmann::json::array();
  std::vector<std::string> keys;
  for (const auto& v : r.values) {
    keys.push_back(v.key);
    j["values"].push_back({{"key", v.key},
                           {"unit", v.unit},
                           {"start", v.start},
                           {"value", v.value},
                           {"standard_error", finite_or_null(v.standard_error)},
                           {"interval_95", {finite_or_null(v.low95), finite_or_null(v.high95)}},
                           {"bounds", {v.lower, v.upper}},
                           {"at_bound", v.at_bound},
                           {"bound_relation", v.at_bound && !v.stopping_relation().empty() ? nlohmann::json(v.stopping_relation()) : nlohmann::json(nullptr)},
                           {"free_by_setting", v.at_bound && !v.stopping_relation_key().empty() ? nlohmann::json(v.stopping_relation_key()) : nlohmann::json(nullptr)}});
  }
  nlohmann::json matrix = nlohmann::json::array();
  for (Eigen::Index a = 0; a < r.correlation.rows(); ++a) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index b = 0; b < r.correlation.cols(); ++b) row.push_back(finite_or_null(r.correlation(a, b)));
    matrix.push_back(row);
  }
  j["correlation"] = {{"keys", keys}, {"matrix", matrix}};
  j["warnings"] = r.warnings;
  j["overrides"] = r.overrides;
  j["traces"] = nlohmann::json::array();
  for (const auto& t : r.traces) j["traces"].push_back(trace_comparison_json(t));
  j["wall_s"] = r.wall_s;
  return j;
}

std::string trace_comparison_text(const calibration::TraceComparison& t) {
  std::ostringstream os;
  os << "trace " << t.source << " (gear " << t.gear << ", simulated " << model::name_of(t.outcome) << ", time offset " << g(t.time_offset_s * 1e3) << " ms" << (t.time_offset_fitted ? ", fitted" : "") << ")"
     << (!t.engaged() ? "  THE SIMULATED SHIFT DOES NOT ENGAGE" : "")
     << (!t.tolerance_given() ? "  no tolerance given" : t.within_tolerance() ? "" : "  OUTSIDE TOLERANCE") << "\n";
  for (const auto& c : t.channels) {
    const std::string unit(calibration::spec_of(c.channel).unit);
    os << "  " << std::left << std::setw(18) << channel_name(c.channel) << std::right << " RMS " << std::setw(10) << g(c.rms, 4) << " "
       << unit << ", largest " << g(c.max_abs, 4) << " " << unit;
    if (c.noise_sd > 0)
      os << ", noise " << g(c.noise_sd, 3) << " " << unit << (c.noise_estimated ? " (estimated)" : " (given)") << ", RMS "
         << g(c.rms / c.noise_sd, 3) << " x the noise";
    if (c.tolerance) os << ", tolerance " << g(*c.tolerance, 3) << " " << unit << (c.rms <= *c.tolerance ? " ok" : " EXCEEDED");
    os << "\n";
  }
  for (const auto& p : t.phase_ends) {
    os << "  " << std::left << std::setw(18) << p.what << std::right << " measured " << ms(p.measured_s) << ", simulated " << ms(p.simulated_s);
    if (p.measured_s && p.simulated_s) os << " (" << signed_g((*p.simulated_s - *p.measured_s) * 1e3, 3) << " ms)";
    os << "\n";
  }
  return os.str();
}

std::string calibration_text(const calibration::CalibrationResult& r) {
  std::ostringstream os;
  os << "fit: " << common::name_of(r.status) << (r.status == optim::FitStatus::Converged && !r.estimates() ? " at a bound (not an estimate)" : "") << ", " << r.iterations << " iterations, " << r.evaluations << " simulations, cost "
     << g(r.initial_cost) << " -> " << g(r.cost) << " (" << r.residual_count << " residuals, residual variance " << g(r.residual_variance, 3)
     << ")\n\n";
  os << "  " << std::left << std::setw(40) << "value" << std::right << std::setw(12) << "start" << std::setw(14) << "fitted" << std::setw(12)
     << "std. error" << "   95 % interval\n";
  for (const auto& v : r.values) {
    const std::string name = v.key + (v.unit.empty() ? "" : " [" + v.unit + "]");
    os << "  " << std::left << std::setw(40) << name << std::right << std::setw(12) << g(v.start) << std::setw(14) << g(v.value, 6) << std::setw(12)
       << g(v.standard_error, 3) << "   [" << g(v.low95, 6) << ", " << g(v.high95, 6) << "]" << (v.at_bound ? "  at a bound" : "") << "\n";
  }
  if (r.values.size() > 1 && r.correlation.rows() == static_cast<Eigen::Index>(r.values.size())) {
    os << "\ncorrelation:\n";
    for (std::size_t a = 0; a < r.values.size(); ++a) {
      os << "  " << std::left << std::setw(40) << r.values[a].key << std::right;
      for (std::size_t b = 0; b < r.values.size(); ++b)
        if (const double rho = r.correlation(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)); std::isfinite(rho))
          os << std::setw(8) << std::fixed << std::setprecision(3) << rho << std::defaultfloat;
        else
          os << std::setw(8) << "unknown";
      os << "\n";
    }
  }
  if (!r.warnings.empty()) {
    os << "\nwarnings:\n";
    for (const auto& w : r.warnings) os << "  - " << w << "\n";
  }
  os << "\n";
  for (const auto& t : r.traces) os << trace_comparison_text(t);
  return os.str();
}

std::string calibrated_case_toml(const std::string& case_toml, const calibration::CalibrationResult& r) {
  std::string sources;
  for (const auto& t : r.traces) sources += (sources.empty() ? "" : ", ") + common::one_line(t.source);
  std::ostringstream head;
  head << "# Calibrated by `syncopt calibrate` to " << r.traces.size() << " measured trace(s): " << sources << "\n"
       << "# fit " << common::name_of(r.status) << "; fitted values marked on their lines, with their 95 % intervals.\n";
  for (const auto& v : r.values)
    if (v.key.rfind("trace[", 0) == 0) head << "# " << v.key << " = " << g(v.value, 6) << " (not a case value)\n";
  for (const auto& w : r.warnings) head << "# warning: " << common::one_line(w) << "\n";
  // Each fitted key's line: "[section]" then "name = value".
  std::vector<std::string> lines;
  std::istringstream in(case_toml);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (const auto& v : r.values) {
    const std::size_t dot = v.key.find('.');
    if (dot == std::string::npos || v.key.rfind("trace[", 0) == 0) continue;
    const std::string section = "[" + v.key.substr(0, dot) + "]", name = v.key.substr(dot + 1);
    bool in_section = false;
    for (std::string& line : lines) {
      if (!line.empty() && line[0] == '[') in_section = line.rfind(section, 0) == 0;
      if (in_section && line.rfind(name + " ", 0) == 0) {
        std::ostringstream note;
        note << "  # fitted: " << g(v.value, 6) << " +- " << g(v.standard_error, 3) << " (95 %: [" << g(v.low95, 6) << ", " << g(v.high95, 6)
             << "]) from " << sources;
        const std::size_t hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        line += note.str();
        break;
      }
    }
  }
  std::string out = head.str();
  for (const auto& line : lines) out += line + "\n";
  return out;
}

std::string overlay_csv(const calibration::TraceComparison& t) {
  std::ostringstream os;
  os << "time_s";
  for (const auto& c : t.channels) {
    const std::string n = channel_name(c.channel);
    os << ",measured_" << n << ",simulated_" << n << ",residual_" << n;
  }
  os << "\n";
  for (std::size_t k = 0; k < t.time_s.size(); ++k) {
    os << common::shortest_number(t.time_s[k]);
    for (std::size_t c = 0; c < t.channels.size(); ++c)
      os << "," << common::shortest_number(t.measured[c][k]) << "," << common::shortest_number(t.simulated[c][k]) << ","
         << common::shortest_number(t.simulated[c][k] - t.measured[c][k]);
    os << "\n";
  }
  return os.str();
}

std::vector<Figure> overlay_figures(const calibration::TraceComparison& t, const std::string& stem) {
  if (t.channels.empty() || t.time_s.empty()) return {};
  // Each channel in the unit an engineer reads it in.
  struct Shown {
    std::string label;
    double factor;
  };
  auto shown = [](Channel c) -> Shown {
    switch (c) {
      case Channel::SleevePosition: return {"sleeve position [mm]", 1e3};
      case Channel::P1: return {"P1 apply [bar]", 1e-5};
      case Channel::P2: return {"P2 vented [bar]", 1e-5};
      case Channel::GearSpeed: return {"gear speed [rad/s]", 1};
      case Channel::Slip: return {"slip [rad/s]", 1};
      case Channel::SleeveForce: return {"sleeve force [N]", 1};
    }
    return {"", 1};
  };
  const int n = static_cast<int>(t.channels.size());
  const Canvas canvas{1000, 120 + 300 * n};
  const std::string title = "measured and simulated: " + std::filesystem::path(t.source).filename().string() + " (gear " +
                            std::to_string(t.gear) + ", time offset " + g(t.time_offset_s * 1e3, 4) + " ms)";
  const std::string xmax = g(t.time_s.back() * 1e3 * 1.01, 6);
  std::string script;
  std::vector<std::string> outputs;
  for (const std::string ext : {"svg", "png"}) {
    outputs.push_back(stem + "." + ext);
    script += begin_figure(stem, ext, canvas);
    script += "set datafile separator ','\nset grid lc rgb '#bbbbbb'\nset xrange [0:" + xmax + "]\n";
    script += "set lmargin 12\nset rmargin 4\nset key top left opaque font ',9'\n";
    script += "set multiplot layout " + std::to_string(2 * n) + ",1 title " + gnuplot_quote(title) + " font ',11'\n";
    for (int c = 0; c < n; ++c) {
      const calibration::ChannelComparison& cc = t.channels[static_cast<std::size_t>(c)];
      const Shown s = shown(cc.channel);
      const std::string unit = s.label.substr(s.label.find('['));
      if (c == 1) script += "set key off\n"; // the first panel's legend says it for all
      const std::string k = g(s.factor, 10);
      const int m = 2 + 3 * c;
      script += "set ylabel " + gnuplot_quote(s.label) + "\nunset xlabel\n";
      script += "plot 'overlay.csv' using ($1*1e3):($" + std::to_string(m) + "*" + k + ") every ::1 with points pt 7 ps 0.35 lc rgb '#777777' title 'measured', " +
                "'' using ($1*1e3):($" + std::to_string(m + 1) + "*" + k + ") every ::1 with lines lw 2 lc rgb '#1f77b4' title 'simulated'\n";
      script += "set ylabel " + gnuplot_quote("residual " + unit) + "\n";
      script += "set label 1 " + gnuplot_quote("RMS " + g(cc.rms * s.factor, 3) + " " + unit.substr(1, unit.size() - 2)) +
                " at graph 0.99, graph 0.88 right front font ',9'\n";
      if (c == n - 1) script += "set xlabel 'time on the rig clock [ms]'\n";
      script += "plot 'overlay.csv' using ($1*1e3):($" + std::to_string(m + 2) + "*" + k + ") every ::1 with points pt 7 ps 0.3 lc rgb '#d62728' notitle, " +
                "0 with lines lc rgb '#444444' notitle\n";
      script += "unset label 1\n";
    }
    script += "unset multiplot\nunset output\n";
  }
  return run_gnuplot(script, "overlay.csv", overlay_csv(t), outputs);
}

Document calibration_document(const calibration::CalibrationResult& r, const std::string& case_source, const std::string& manifest,
                              const std::vector<std::string>& figure_svgs, const std::vector<std::string>& figure_files,
                              const Provenance& p) {
  Document doc;
  doc.title = "syncopt calibration report: " + case_source;
  doc.style = std::string(report_stylesheet());
  const bool trusted = r.status == optim::FitStatus::Converged && r.warnings.empty();

  Section banner;
  banner.id = "verdict";
  banner.css = std::string("banner ") + (trusted ? "pass" : "fail");
  banner.level = 1;
  banner.title = {plain("Calibration report")};
  banner.blocks.push_back(paragraph({plain("Case "), code(case_source), plain(" fitted to the " + std::to_string(r.traces.size()) +
                                                                              " trace(s) of "),
                                     code(manifest)}));
  banner.blocks.push_back(paragraph({bold("Fit: " + common::name_of(r.status) + (r.warnings.empty() ? ", no warnings" : ", " +
                                                                                   std::to_string(r.warnings.size()) + " warning(s)"))},
                                    "verdict"));
  banner.blocks.push_back(paragraph({plain(std::to_string(r.iterations) + " iterations, " + std::to_string(r.evaluations) +
                                           " simulations; cost " + g(r.initial_cost) + " -> " + g(r.cost) + " over " +
                                           std::to_string(r.residual_count) + " residuals (residual variance " + g(r.residual_variance, 3) +
                                           ": 1 when the traces' noise is what the manifest says)")}));
  doc.sections.push_back(banner);

  Section values;
  values.id = "values";
  values.title = {plain("Fitted values")};
  values.page_break = false;
  std::vector<std::vector<Cell>> rows;
  for (const auto& v : r.values)
    rows.push_back({text_cell({code(v.key)}), text_cell(v.unit), number_cell(g(v.start)), number_cell(g(v.value, 6)),
                    number_cell(g(v.standard_error, 3)), number_cell("[" + g(v.low95, 6) + ", " + g(v.high95, 6) + "]"),
                    number_cell("[" + g(v.lower) + ", " + g(v.upper) + "]", v.at_bound ? Tone::Bad : Tone::None)});
  values.blocks.push_back(table({text_cell("value"), text_cell("unit"), number_cell("start"), number_cell("fitted"), number_cell("std. error"),
                                 number_cell("95 % interval"), number_cell("bounds")},
                                rows));
  values.blocks.push_back(paragraph({plain("The intervals are +-1.96 standard errors of the Gauss-Newton covariance scaled by the residual "
                                           "variance. The fitted case values as overrides: ")}));
  std::vector<std::string> sets;
  for (const auto& o : r.overrides) sets.push_back("--set " + o);
  values.blocks.push_back(code_block(sets.empty() ? std::vector<std::string>{"(none)"} : sets));
  if (!r.warnings.empty()) {
    std::vector<Spans> items;
    for (const auto& w : r.warnings) items.push_back({plain(w)});
    values.blocks.push_back(paragraph({bold("Before trusting these values:")}, "warning"));
    values.blocks.push_back(bullets(items, "warning"));
  }
  if (r.values.size() > 1 && r.correlation.rows() == static_cast<Eigen::Index>(r.values.size())) {
    values.blocks.push_back(heading({plain("Correlation")}));
    std::vector<Cell> header = {text_cell("")};
    for (const auto& v : r.values) header.push_back(text_cell({code(v.key)}));
    std::vector<std::vector<Cell>> corr;
    for (std::size_t a = 0; a < r.values.size(); ++a) {
      std::vector<Cell> row = {text_cell({code(r.values[a].key)})};
      for (std::size_t b = 0; b < r.values.size(); ++b) {
        const double rho = r.correlation(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
        std::ostringstream cell;
        if (std::isfinite(rho)) cell << std::fixed << std::setprecision(3) << rho;
        else cell << "unknown";
        row.push_back(number_cell(cell.str(), a != b && std::abs(rho) > 0.95 ? Tone::Bad : (a != b && std::abs(rho) > 0.8 ? Tone::Tight : Tone::None)));
      }
      corr.push_back(row);
    }
    values.blocks.push_back(table(header, corr));
  }
  doc.sections.push_back(values);

  for (std::size_t i = 0; i < r.traces.size(); ++i) {
    const auto& t = r.traces[i];
    Section s;
    s.id = "trace" + std::to_string(i + 1);
    s.title = {plain("Trace " + std::to_string(i + 1) + ": "), code(t.source)};
    s.blocks.push_back(paragraph({plain("Gear " + std::to_string(t.gear) + ", simulated " + std::string(model::name_of(t.outcome)) + ", time offset " +
                                        g(t.time_offset_s * 1e3) + " ms" + (t.time_offset_fitted ? " (fitted)" : "") + "; " +
                                        (!t.tolerance_given() ? "no tolerance given" : t.within_tolerance() ? "within the manifest's tolerances" : "OUTSIDE the manifest's tolerances"))}));
    std::vector<std::vector<Cell>> channels;
    for (const auto& c : t.channels) {
      const std::string unit(calibration::spec_of(c.channel).unit);
      const bool ok = !c.tolerance || c.rms <= *c.tolerance;
      channels.push_back({text_cell({code(channel_name(c.channel))}), number_cell(g(c.rms, 4) + " " + unit, c.tolerance ? (ok ? Tone::Ok : Tone::Bad) : Tone::None),
                          number_cell(g(c.max_abs, 4) + " " + unit),
                          number_cell(c.noise_sd > 0 ? g(c.noise_sd, 3) + " " + unit + (c.noise_estimated ? " (estimated)" : " (given)") : "-"),
                          number_cell(c.tolerance ? g(*c.tolerance, 3) + " " + unit : "-")});
    }
    s.blocks.push_back(table({text_cell("channel"), number_cell("RMS error"), number_cell("largest"), number_cell("noise"), number_cell("tolerance")},
                             channels));
    std::vector<std::vector<Cell>> ends;
    for (const auto& e : t.phase_ends) {
      std::string diff = "-";
      if (e.measured_s && e.simulated_s) diff = signed_g((*e.simulated_s - *e.measured_s) * 1e3, 3) + " ms";
      ends.push_back({text_cell(e.what), number_cell(ms(e.measured_s)), number_cell(ms(e.simulated_s)), number_cell(diff)});
    }
    if (!ends.empty())
      s.blocks.push_back(table({text_cell("phase end"), number_cell("measured"), number_cell("simulated"), number_cell("difference")}, ends));
    if (i < figure_svgs.size() && !figure_svgs[i].empty())
      s.blocks.push_back(figure(static_cast<int>(i + 1), figure_svgs[i], i < figure_files.size() ? figure_files[i] : "",
                                {bold("Figure " + std::to_string(i + 1) + "."),
                                 plain(" Measured samples (grey) and the calibrated model (blue) per channel, the residuals below, "
                                       "on the rig's clock.")}));
    doc.sections.push_back(s);
  }

  Section prov;
  prov.id = "provenance";
  prov.title = {plain("Provenance")};
  prov.blocks.push_back(definitions({{text_cell("syncopt"), text_cell(p.version + ", commit " + p.git_commit)},
                                     {text_cell("command line"), text_cell({code(p.command_line)})},
                                     {text_cell("date (UTC)"), text_cell(p.date_utc)},
                                     {text_cell("case SHA-256"), text_cell({code(p.case_sha256)})},
                                     {text_cell("solver"), text_cell(optim::least_squares_version())}},
                                    "prov"));
  doc.sections.push_back(prov);
  return doc;
}

} // namespace syncopt::report
