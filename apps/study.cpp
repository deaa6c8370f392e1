// `syncopt study`: what fraction of shifts fails, how, and which scatter drives it. The engine
// is study/ (sampling, the streamed CSV, the summary); this file is the command's edges: options,
// the study directory, the text and JSON summaries.

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/report/interrupt.hpp"
#include "syncopt/report/provenance.hpp"
#include "syncopt/report/results_json.hpp"
#include "syncopt/report/study_figures.hpp"
#include "syncopt/commands/study.hpp"
#include "syncopt/study/runner.hpp"
#ifdef SYNCOPT_MPI
#include "syncopt/study/mpi.hpp"
#endif

namespace syncopt::apps {
namespace {

namespace fs = std::filesystem;

using study::sampling_words;


// The summary and its figures, one set: staged beside, then renamed into place together with
// interruption held off, so Ctrl-C leaves the earlier set or this one, never a mix.
void write_summary_set(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::string pattern = (dir / ".summary-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw OutputError("cannot stage the summary in " + dir.string() + ": " + std::strerror(errno));
  const report::TemporaryPath stage{fs::path(pattern)};
  for (const auto& [name, text] : files) {
    std::ofstream out(stage.path() / name, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw OutputError("cannot write " + (dir / name).string() + ": " + std::strerror(errno) + "; the rows are kept");
  }
  const auto hold = report::hold_interruption();
  for (const auto& [name, text] : files) {
    std::error_code ec;
    fs::rename(stage.path() / name, dir / name, ec);
    if (ec) throw OutputError("cannot move " + name + " into " + dir.string() + ": " + ec.message());
  }
}

// The study directory: new or empty for a new study; holding its study.csv to resume one.
fs::path study_csv(const std::string& out_dir, bool resume) {
  if (out_dir.empty()) throw common::InputError("", "study needs --out DIR: its rows stream to DIR/study.csv");
  const fs::path dir(out_dir), csv = dir / "study.csv";
  std::error_code ec;
  if (resume) {
    const fs::file_status st = fs::status(csv, ec);
    if (!fs::exists(st))
      throw OutputError("--resume: " + csv.string() + " does not exist; run the study without --resume first");
    if (!fs::is_regular_file(st))
      throw OutputError("--resume: " + csv.string() + " is " + (fs::is_directory(st) ? "a directory" : "not a regular file (a FIFO, a device?)") +
                        ", not a study's rows; give the --out of a study");
    return csv;
  }
  if (fs::exists(dir, ec) && (!fs::is_directory(dir, ec) || !fs::is_empty(dir, ec)))
    throw OutputError("--out " + out_dir + " exists and is not an empty directory; give a new one, or --resume to "
                      "continue the study it holds");
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("--out " + out_dir + ": cannot create it: " + ec.message());
  return csv;
}

std::string percent(double f) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(f < 0.001 && f > 0 ? 4 : 2) << f * 100;
  return os.str();
}

} // namespace

int run_study(const CommonOptions& options, const StudyCliOptions& o) {
  // Every rank reads and checks the same inputs before MPI starts (its start takes a while, and
  // a rank that never starts it ends the job through mpirun alike), so bad input ends them all
  // alike with exit 2.
  const cases::CaseSet set = load_cases(options);
  commands::StudyOptions typed;
  if (o.gear > 0) typed.gear = o.gear;
  typed.samples = o.samples;
  typed.seed = o.seed;
  typed.sampling = study::choice_from<study::Sampling>("--sampling", o.sampling);
  typed.alignment_rad = o.alignment_rad;
  typed.margins = o.margins;
  for (const std::string& v : o.vary) typed.vary.push_back(study::parse_uncertain_key(v));
  const report::Provenance identity = report::provenance_of(set);
  const commands::PlannedStudy planned = commands::plan_study(set, typed, {{"syncopt", identity.version}, {"case_sha256", identity.case_sha256}});
  const study::Sampler& sampler = planned.sampler;
  const study::StudyPlan& plan = sampler.plan();
#ifdef SYNCOPT_MPI
  if (const std::string problem = study::mpi_start_problem(); !problem.empty()) throw OutputError("study: " + problem);
  // Not started by mpirun, Open MPI makes its session directory itself and leaves it behind when
  // the run is interrupted: it goes into a directory of ours, removed at the end and on Ctrl-C
  // (declared before the session, so MPI_Finalize runs first).
  std::optional<report::TemporaryPath> mpi_session_files;
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("OMPI_MCA_orte_tmpdir_base")) {
    std::string pattern = (fs::temp_directory_path() / ("syncopt_mpi_" + std::to_string(::getpid()) + "_XXXXXX")).string();
    if (::mkdtemp(pattern.data())) {
      mpi_session_files.emplace(fs::path(pattern));
      ::setenv("OMPI_MCA_orte_tmpdir_base", pattern.c_str(), 1);
    }
  }
  const study::MpiSession session;
  const int rank = session.ranks() > 1 ? session.rank() : 0, ranks = session.ranks();
#else
  const int rank = 0, ranks = 1;
#endif

  if (o.sample && rank > 0) return 0;
  if (o.sample) { // one sample's case, loadable as a case file
    if (*o.sample >= sampler.samples())
      throw common::InputError("", "--sample " + std::to_string(*o.sample) + ": the study has samples 0 to " +
                                  std::to_string(sampler.samples() - 1));
    const study::Sample s = sampler.sample(*o.sample);
    std::string problem;
    const model::Case c = sampler.case_of(s, &problem);
    std::cout << "# sample " << s.index << " of a syncopt study (seed " << plan.seed << ", " << sampling_words(plan.sampling)
              << ", " << sampler.samples() << " samples) of gear " << plan.gear << " from " << set.source << "\n";
    for (std::size_t i = 0; i < plan.keys.size(); ++i)
      std::cout << "# " << plan.keys[i].key << " = " << std::setprecision(17) << s.values[i] << " ("
                << study::distribution_text(plan.keys[i]) << ")\n";
    std::cout << "# operating.alignment_rad = " << s.alignment_rad << "\n";
    if (!problem.empty()) std::cout << "# rejected: " << problem << "\n";
    std::cout << cases::case_to_toml(c);
    return 0;
  }

  study::StudyOptions run; // the ranks' workers (study/mpi.hpp); rank 0 runs through commands::run_study
  run.threads = options.threads;
  run.resume = o.resume;
  run.fingerprint = planned.fingerprint;
  std::optional<Progress> bar;
  if (rank == 0) bar.emplace(options, "study", sampler.samples(), "samples");
  commands::RunControl control;
  control.threads = options.threads;
  bool began = false;
  control.progress = [&](std::size_t done, std::size_t, const std::string&) {
    if (!began) bar->begin_at(done); // the first report: the rows a resumed study held, not this run's rate
    began = true;
    bar->set(done);
  };
  commands::StudyResult result;
  fs::path csv;
  if (rank == 0 && !options.out_dir.empty())
    report::set_interrupt_note("the finished rows are kept in " + (fs::path(options.out_dir) / "study.csv").string() +
                               "; the same command with --resume continues the study (the summary and figures there, if "
                               "any, are an earlier run's)");
#ifdef SYNCOPT_MPI
  if (ranks > 1) {
    // Past this point one rank's failure would leave the others waiting: it ends them all.
    try {
      // Every rank must run the one study rank 0 writes: its fingerprint against each rank's own.
      const std::string first = study::broadcast_from_first_rank(session, run.fingerprint);
      if (const std::string difference = study::fingerprint_difference(first, run.fingerprint, "rank 0", "rank " + std::to_string(rank));
          !difference.empty())
        throw common::InputError("", "rank " + std::to_string(rank) + " was given another study than rank 0 (" + difference +
                                    "); give every rank the same options");
      if (rank > 0) {
        study::serve_as_remote(session, sampler, run);
        return 0;
      }
      csv = study_csv(options.out_dir, o.resume);
      const auto remote = study::mpi_remote_workers(session);
      result = commands::run_study(planned, csv, o.resume, control, remote.get());
    } catch (const std::exception& e) {
      const bool input = dynamic_cast<const common::InputError*>(&e) || dynamic_cast<const cases::CaseError*>(&e) || dynamic_cast<const OutputError*>(&e) ||
                         dynamic_cast<const study::StudyFileError*>(&e);
      std::cerr << "syncopt: " << (input ? "error: " : "internal error: ") << e.what() << " (rank " << rank << ")\n";
      session.abort(input ? kBadInput : kInternalError);
    }
  }
#endif
  if (ranks == 1) {
    csv = study_csv(options.out_dir, o.resume);
    try {
      result = commands::run_study(planned, csv, o.resume, control);
    } catch (const study::StudyFileError& e) {
      throw OutputError(e.what()); // exit 2: the rows written so far stay, for --resume
    }
  }
  if (bar) bar->finish();
  const std::uint64_t ran = result.ran;
  const double run_s = result.run_s;
  const study::StudySummary& s = result.summary;

  std::vector<std::string> feasible_constraints; // what "feasible" asks of a sample besides engaging
  for (const constraints::ConstraintSpec* spec : sampler.constraints()) feasible_constraints.emplace_back(spec->name);
  std::string feasible_words;
  for (const std::string& n : feasible_constraints) feasible_words += (feasible_words.empty() ? "" : ", ") + n;
  nlohmann::json fields = report::study_summary_json(sampler, s);
  fields["case"] = set.source;
  fields["samples_run_now"] = ran;
  fields["ranks"] = ranks;
  fields["threads"] = options.threads;
  fields["version"] = identity.version;
  fields["csv"] = csv.string();
  // What differs between identical studies, kept apart for comparing them.
  fields["timing"] = {{"run_s", run_s}, {"samples_per_s", run_s > 0 ? static_cast<double>(ran) / run_s : 0.0}};
  const nlohmann::json json = with_provenance(fields, set);
  std::ostringstream text;
  text << "study of gear " << plan.gear << ", case " << set.source << ": " << s.samples << " samples ("
       << sampling_words(plan.sampling) << ", seed " << plan.seed << "), " << ranks << (ranks == 1 ? " rank, " : " ranks, ")
       << options.threads << (options.threads == 1 ? " thread" : " threads") << (ranks > 1 ? " each" : "") << ", syncopt "
       << identity.version << "\n";
  // A resumed study says what it resumed from and what this run added.
  if (o.resume)
    text << "  resumed from " << csv.string() << ": " << (s.samples - ran) << " samples were there, " << ran << " run now\n";
  for (const auto& k : plan.keys) text << "  " << k.key << ": " << study::distribution_text(k) << "\n";
  text << "  tooth alignment: " << (plan.alignment_rad ? std::to_string(*plan.alignment_rad) + " rad" : "uniform over one pitch") << "\n\n";
  const double feasible_fraction = s.samples ? static_cast<double>(s.feasible) / static_cast<double>(s.samples) : 0.0;
  text << "feasible: " << s.feasible << " of " << s.samples << " samples, " << percent(feasible_fraction) << " %   ["
       << percent(s.feasible_interval.low) << ", " << percent(s.feasible_interval.high) << "] % (Wilson 95 %)\n"
       << "  feasible = engaged, and " << feasible_words << " at their required margins (the drag-map constraints are check's)\n"
       << "  engaged but infeasible: " << s.engaged_infeasible << " (a design constraint violated, a locking cone among them)\n\n"
       << std::left << std::setw(22) << "simulated outcome" << std::right << std::setw(10) << "count" << std::setw(11) << "fraction"
       << "   95 % interval (Wilson)\n";
  for (const auto& share : s.outcomes)
    text << std::left << std::setw(22) << share.outcome << std::right << std::setw(10) << share.count << std::setw(9)
         << percent(share.fraction) << " %   [" << percent(share.interval.low) << ", " << percent(share.interval.high) << "] %\n";
  text << "\nengagement time of the " << s.engaged << " engaged [ms]: mean " << std::fixed << std::setprecision(2)
       << s.mean_total_time_s * 1e3;
  for (std::size_t i = 0; i < s.total_time_quantiles_s.size(); ++i)
    text << ", " << std::defaultfloat << study::kQuantiles[i] * 100 << " % " << std::fixed << std::setprecision(2)
         << s.total_time_quantiles_s[i] * 1e3;
  if (plan.margins) {
    text << "\n\nconstraint margins below zero (samples not rejected; zero is the case's required margin):";
    for (std::size_t m = 0; m < s.violations.size(); ++m)
      text << "\n  " << std::left << std::setw(20) << s.violations[m].outcome << std::right << std::setw(10) << s.violations[m].count
           << std::setw(9) << percent(s.violations[m].fraction) << " %   [" << percent(s.violations[m].interval.low) << ", "
           << percent(s.violations[m].interval.high) << "] %, smallest margin " << std::setprecision(4) << s.smallest_margins[m];
    text << std::fixed << std::setprecision(2);
  }
  text << "\n\nwhat drives failure and time (Spearman rank correlation with not engaging; with the time, engaged only):\n"
       << std::left << std::setw(36) << "key" << std::right << std::setw(10) << "failure" << std::setw(10) << "time" << "\n";
  for (const auto& k : s.influences)
    text << std::left << std::setw(36) << k.key << std::right << std::setprecision(3) << std::setw(10)
         << k.failure_rank_correlation << std::setw(10) << k.time_rank_correlation << "\n";
  text << "\nrows: " << csv.string() << "\n";

  std::vector<std::pair<std::string, std::string>> summary = {{"summary.json", json.dump(2) + "\n"}, {"summary.txt", text.str()}};
  for (const report::Figure& f : report::study_figures(s, plan)) summary.emplace_back(f.name, f.content);
  write_summary_set(csv.parent_path(), summary);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text.str();
  return 0;
}

} // namespace syncopt::apps
