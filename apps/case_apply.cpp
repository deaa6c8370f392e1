// `syncopt case apply FILE --set KEY=VALUE... [--out NEW.toml | --in-place]`: commands::case_apply
// in the command line's words: the diff on stdout (or JSON), and the file written whole or not at all.

#include <iostream>

#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/case_apply.hpp"
#include "syncopt/report/case_apply_json.hpp"

namespace syncopt::apps {

int run_case_apply(const CommonOptions& options, const std::string& file, bool in_place, const std::string& date, const std::string& from,
                   const std::string& pick) {
  commands::CaseApplyOptions o;
  if (!from.empty()) o.from = from;
  o.pick.which = pick;
  o.file = file.empty() ? options.case_path : file;
  o.sets = options.sets;
  if (!options.out_dir.empty()) o.out = options.out_dir;
  o.in_place = in_place;
  o.date = date;
  const commands::CaseApplyResult r = commands::case_apply(o);
  if (options.json) {
    std::cout << report::case_apply_json(r).dump(2) << "\n";
  } else {
    std::cout << r.diff;
  }
  if (!options.quiet) {
    if (r.written)
      std::cerr << "wrote " << *r.written << ": " << r.changes.size() << " change(s); it loads to the case the changes give\n";
    else
      std::cerr << "a preview, nothing written: --out NEW.toml writes a new file, --in-place changes " << r.source << "\n";
  }
  return kSuccess;
}

} // namespace syncopt::apps
