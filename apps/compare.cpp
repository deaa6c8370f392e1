// `syncopt check --compare A B`: commands::compare in the command line's words, its result printed
// as text or JSON and written with --out.

#include <cstdlib>
#include <iostream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/commands/compare.hpp"
#include "syncopt/report/compare_page.hpp"
#include "syncopt/report/compare_report.hpp"

namespace syncopt::apps {

int run_check_compare(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& oil_temps_c,
                      const std::string& a_path, const std::string& b_path, const std::vector<std::string>& b_sets) {
  CommonOptions a_options = options, b_options = options;
  if (b_sets.empty()) {
    a_options.case_path = a_path;
    b_options.case_path = b_path;
  }
  b_options.sets.insert(b_options.sets.end(), b_sets.begin(), b_sets.end());
  // Before any work: --out must be new, empty or an earlier result set.
  if (!options.out_dir.empty()) check_output_dir(options.out_dir, "--out");
  const cases::CaseSet a_set = load_cases(a_options);
  const cases::CaseSet b_set = [&] {
    try {
      return load_cases(b_options);
    } catch (const cases::CaseError& e) {
      // The loader numbers B's --compare-set values after the run's --set ones: name them as given.
      std::vector<cases::Diagnostic> said = e.diagnostics();
      for (cases::Diagnostic& d : said)
        if (d.location.rfind("--set #", 0) == 0) {
          const long k = std::strtol(d.location.c_str() + 7, nullptr, 10);
          if (k > static_cast<long>(options.sets.size()))
            d.location = "--compare-set #" + std::to_string(k - static_cast<long>(options.sets.size())) + d.location.substr(d.location.find(' ', 7));
        }
      throw cases::CaseError(said);
    }
  }();
  commands::CompareOptions o;
  if (!gear_choice.empty() && gear_choice != "all") o.gear = std::stoi(gear_choice);
  o.oil_temps_c = oil_temps_c;
  std::optional<Progress> bar;
  commands::CompareResult r = commands::compare(a_set, b_set, o, counted_run(options, bar, "check --compare", "gears assessed"));
  if (!b_sets.empty()) { // B is A under changes: say which
    r.b_source = r.a_source + " with";
    for (const std::string& s : b_sets) r.b_source += " --set " + s;
  }
  nlohmann::json json = report::compare_json(r);
  json["provenance_a"] = with_provenance(nlohmann::json::object(), a_set)["provenance"];
  json = with_provenance(std::move(json), b_set);
  const std::string text = report::compare_text(r);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text;
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    std::optional<Progress> windows_bar;
    if (!options.quiet) std::cerr << "writing the comparison page (design windows, gnuplot figures)...\n";
    const std::vector<design::DesignWindow> windows = commands::compare_windows(r, counted_run(options, windows_bar, "check --compare", "design windows"));
    const report::ComparePage page = report::compare_page(r, windows);
    files.add("compare.json", json.dump(2) + "\n");
    files.add("compare.txt", text);
    files.add("compare.md", page.markdown);
    files.add("compare.html", page.html);
    for (const auto& f : page.figures) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
