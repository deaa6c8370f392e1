#include "syncopt/apps/cli_common.hpp"

#include "syncopt/commands/gears.hpp"

#include "syncopt/report/provenance.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "syncopt/optim/backend.hpp"
#include "syncopt/report/interrupt.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

std::vector<std::string> algorithm_choices() {
  std::vector<std::string> out;
  for (const optim::BackendInfo& b : optim::backends())
    for (std::string_view a : b.algorithms) out.emplace_back(a);
  return out;
}

cases::CaseSet load_cases(const CommonOptions& options) {
  cases::CaseSet set = case_source(options).resolve(options.sets);
  static bool warned = false; // a command that loads twice warns once
  if (!warned)
    for (const cases::Diagnostic& w : set.warnings) std::cerr << "syncopt: warning: " << w.str() << "\n";
  warned = true;
  return set;
}

cases::CaseSource case_source(const CommonOptions& options) {
  if (!options.case_path.empty()) return cases::CaseSource::from_file(options.case_path);
  try {
    return cases::CaseSource::from_file(cases::default_case_path());
  } catch (const cases::CaseError& e) {
    const char* dir = std::getenv("SYNCOPT_CASES_DIR");
    if (!dir || !*dir || std::filesystem::exists(cases::default_case_path())) throw;
    std::vector<cases::Diagnostic> diags = e.diagnostics();
    diags.push_back({"SYNCOPT_CASES_DIR", "", std::string("the environment names '") + dir +
                                                  "', which holds no paper_4th_gear.toml; unset it or give --case"});
    throw cases::CaseError(std::move(diags));
  }
}

int failure_exit(std::exception_ptr error, std::ostream& err) {
  try {
    std::rethrow_exception(error);
  } catch (const cases::CaseError& e) {
    std::vector<std::pair<std::string, int>> lines; // a problem every gear shares, once
    for (const auto& d : e.diagnostics()) {
      // An option the library names by its field ("gear", "ranges") is said as its flag.
      const std::string text = cases::Diagnostic{flag_of(d.location), flag_of(d.key), d.message}.str();
      auto it = std::find_if(lines.begin(), lines.end(), [&](const auto& l) { return l.first == text; });
      if (it == lines.end()) lines.emplace_back(text, 1);
      else ++it->second;
    }
    for (const auto& [text, count] : lines)
      err << "syncopt: error: " << text << (count > 1 ? " (in each of " + std::to_string(count) + " gears)" : "") << "\n";
    err << "syncopt: " << lines.size() << " problem(s); nothing was run or written\n";
    return kBadInput;
  } catch (const OutputError& e) {
    err << "syncopt: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const common::InputError& e) { // the library names its option; the command line, its flag
    err << "syncopt: error: " << e.said_as(e.field().empty() ? "" : flag_of(e.field())) << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) { // not input the library refuses as such: a bug
    err << "syncopt: internal error: " << e.what() << " (a std::invalid_argument that is not an input error; please report it with the "
           "command line)\n";
    return kInternalError;
  } catch (const std::bad_alloc&) { // a memory limit (ulimit -v, a container's): the machine's, not a bug
    err << "syncopt: error: out of memory (a memory limit of this process?); fewer --threads or a smaller run needs less; nothing was "
           "written\n";
    return kBadInput;
  } catch (const std::exception& e) {
    err << "syncopt: internal error: " << e.what() << "\n";
    return kInternalError;
  }
}

std::string flag_of(const std::string& field) {
  // One row per field name the commands' options use; the same name means the same flag everywhere.
  static const std::map<std::string, std::string> kFlags = {
      {"gear", "--gear"},           {"oil_temps_c", "--oil-temp"},   {"alignments", "--alignments"}, {"alignment_rad", "--alignment"},
      {"speeds", "--speeds"},       {"values", "--values"},          {"param", "--param"},           {"points", "--points"},
      {"max_evaluations", "--max-evaluations"}, {"relative_step", "--step"}, {"fine", "--fine"},     {"coarse", "--coarse"},
      {"x", "--vars"},              {"y", "--vars"},                 {"objective", "--objective"},   {"versus", "--versus"},
      {"range_pct", "--range-pct"}, {"ranges", "--range"},           {"fit", "--fit"},               {"loss", "--loss"},
      {"loss_scale", "--loss-scale"}, {"max_iterations", "--max-iterations"}, {"max_simulations", "--max-simulations"},
      {"vary", "--vary"},           {"samples", "--samples"},        {"sampling", "--sampling"},     {"seed", "--seed"},
      {"starts", "--starts"},       {"cones", "--cones"},            {"solver", "--solver"},         {"algorithm", "--algorithm"},
      {"cycle", "--cycle"},         {"counts", "--counts"},         {"distance_km", "--km"},         {"case", "--case"},         {"accelerating_m_s2", "--accelerating"}, {"decelerating_m_s2", "--decelerating"},
      {"set", "--set"},             {"out", "--out"},                {"date", "--date"},             {"file", "FILE"},
      {"from", "--from"},           {"pick", "--pick"},              {"fix_margin_pct", "--fix-margin"}, {"tolerances", "--tolerance"},
  };
  const auto it = kFlags.find(field);
  return it == kFlags.end() ? field : it->second;
}

std::vector<const model::Case*> selected_gears(const cases::CaseSet& set, const std::string& choice) {
  return commands::gears_of(set, choice == "all" ? std::nullopt : std::optional<int>(std::stoi(choice)));
}

void say_written(const std::vector<std::filesystem::path>& written, const CommonOptions& options) {
  if (options.quiet) return;
  std::cerr << "wrote " << written.size() << (written.size() == 1 ? " file" : " files") << " to " << options.out_dir
            << (options.verbose || written.empty() ? "" : " (--verbose lists them)") << "\n";
  if (options.verbose)
    for (const auto& path : written) std::cerr << "  " << path.string() << "\n";
}

std::string design_headings() {
  std::string out;
  for (const model::DesignVariableInfo& v : model::design_variables()) out += "  " + std::string(v.heading);
  return out;
}

std::string design_cells(const std::vector<double>& x) {
  std::ostringstream os;
  os << std::fixed;
  for (const model::DesignVariableInfo& v : model::design_variables())
    os << std::setprecision(v.digits) << std::setw(static_cast<int>(v.heading.size()) + 2) << x.at(model::index_of(v.id));
  return os.str();
}

} // namespace syncopt::apps
