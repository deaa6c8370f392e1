#include "syncopt/study/runner.hpp"
#include "syncopt/common/input_error.hpp"

#include <optional>
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <limits>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "syncopt/common/text.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/parallel/threads.hpp"
#include "syncopt/model/drag_torque.hpp"

namespace syncopt::study {
namespace {

// Every number in its shortest round-trip form: the same bits give the same text on any
// thread, so files compare byte for byte. Not reached: an empty field.
void put_number(std::string& out, std::optional<double> v) {
  out += ',';
  if (v && !std::isnan(*v)) out += common::shortest_number(*v);
}

using common::csv_field;

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
      else if (ch == '"') quoted = false;
      else fields.back() += ch;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      fields.emplace_back();
    } else {
      fields.back() += ch;
    }
  }
  return fields;
}

double field_number(const std::string& text) {
  if (text.empty()) return std::nan("");
  double v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

// The engagement's drag for this thread, rebuilt only when a sample changes its inputs.
const model::ShiftDrag& drag_for(const model::Case& c) {
  thread_local model::Case cached;
  thread_local std::unique_ptr<model::ShiftDrag> drag;
  if (!drag || !model::same_shift_drag(cached, c)) {
    drag = model::make_shift_drag(c);
    cached = c;
  }
  return *drag;
}

// A row's first fields: the index, each key's value and the alignment.
std::string drawn_fields(const Sample& s) {
  std::string row = std::to_string(s.index);
  for (double v : s.values) put_number(row, v);
  put_number(row, s.alignment_rad);
  return row;
}

bool known_outcome(const std::string& name) {
  if (name == kRejectedOutcome) return true;
  for (int o = 0; o <= static_cast<int>(model::Outcome::SolverFailure); ++o)
    if (name == model::name_of(static_cast<model::Outcome>(o))) return true;
  return false;
}

std::size_t row_fields(const Sampler& sampler) {
  return 2 + sampler.plan().keys.size() + 9 + (sampler.plan().margins ? sampler.constraints().size() : 0);
}

std::string read_whole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The rows already in the file (rows_to_keep, runner.hpp).
std::uint64_t checked_rows(const Sampler& sampler, const std::filesystem::path& csv) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw StudyFileError(csv.string() + ": cannot be read to resume");
  std::string line;
  if (!std::getline(in, line) || line + "\n" != csv_header(sampler))
    throw common::InputError("", csv.string() + ": its columns are not this study's (other keys or another version); "
                                 "remove it or choose another directory");
  std::uint64_t rows = 0;
  std::streamoff whole_end = in.tellg();
  const std::size_t fields = row_fields(sampler);
  const std::size_t outcome_at = 2 + sampler.plan().keys.size();
  auto refuse = [&](const std::string& why) {
    throw common::InputError("", csv.string() + ": row " + std::to_string(rows) + " (line " + std::to_string(rows + 2) + ") " + why +
                                     "; the file is not this study's whole rows: remove it or choose another directory");
  };
  while (std::getline(in, line)) {
    if (in.eof()) break; // no line end: cut short by the kill
    if (rows >= sampler.samples())
      throw common::InputError("", csv.string() + ": holds more than this study's " + std::to_string(sampler.samples()) + " samples");
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != fields) refuse("has " + std::to_string(f.size()) + " fields, not " + std::to_string(fields));
    // The drawn fields alone say whether the row is this plan's sample (no engagement needed).
    const std::string drawn = drawn_fields(sampler.sample(rows)) + ",";
    if (line.compare(0, drawn.size(), drawn) != 0) refuse("is not what this study draws for it (another seed, distribution or sampling, or edited)");
    if (!known_outcome(f[outcome_at])) refuse("has the unknown outcome '" + f[outcome_at] + "'");
    // Each number a number (empty where not reached), the verdict one the row can have: an edited
    // row would count wrongly (a non-number as 0 ms, a block-out as feasible).
    const std::size_t feasible_at = fields - 2;
    for (std::size_t k = outcome_at + 2; k < feasible_at; ++k) {
      if (f[k].empty()) continue;
      char* end = nullptr;
      const double v = std::strtod(f[k].c_str(), &end);
      if (end != f[k].c_str() + f[k].size() || !std::isfinite(v)) refuse("has '" + f[k] + "' where a number belongs (field " + std::to_string(k + 1) + ")");
    }
    const std::string& outcome = f[outcome_at];
    const std::string& feasible = f[feasible_at];
    if (outcome == kRejectedOutcome ? !feasible.empty() : feasible != "0" && feasible != "1")
      refuse("has feasible '" + feasible + "' for its outcome " + outcome);
    if (feasible == "1" && outcome != model::name_of(model::Outcome::Engaged)) refuse("says feasible although its outcome is " + outcome);
    if (outcome == model::name_of(model::Outcome::Engaged) && f[outcome_at + 3].empty()) refuse("is engaged without a total time");
    ++rows;
    whole_end = in.tellg();
  }
  in.close();
  std::error_code ec;
  std::filesystem::resize_file(csv, static_cast<std::uintmax_t>(whole_end), ec);
  if (ec) throw StudyFileError(csv.string() + ": cannot drop its cut last row: " + ec.message());
  return rows;
}

} // namespace

std::uint64_t rows_to_keep(const Sampler& sampler, const std::filesystem::path& csv) { return checked_rows(sampler, csv); }

std::string study_fingerprint(const Sampler& sampler, const std::vector<std::pair<std::string, std::string>>& identity) {
  const StudyPlan& plan = sampler.plan();
  std::string out = "syncopt study fingerprint 1\n";
  for (const auto& [name, value] : identity) out.append(name).append(": ").append(value).append("\n");
  out.append("gear: ").append(std::to_string(plan.gear)).append("\n");
  out.append("samples: ").append(std::to_string(sampler.samples())).append("\n");
  out.append("seed: ").append(std::to_string(plan.seed)).append("\n");
  out.append("sampling: ").append(name_of(plan.sampling)).append("\n");
  std::string alignment;
  if (plan.alignment_rad) put_number(alignment, *plan.alignment_rad);
  out.append("alignment: ").append(plan.alignment_rad ? alignment.substr(1) : "uniform over one pitch").append("\n");
  out.append("margins: ").append(plan.margins ? "yes" : "no").append("\n");
  for (std::size_t i = 0; i < plan.keys.size(); ++i)
    out.append("vary ").append(std::to_string(i + 1)).append(": ").append(plan.keys[i].key).append("=").append(distribution_text(plan.keys[i])).append("\n");
  return out;
}

std::filesystem::path fingerprint_path(const std::filesystem::path& csv) { return csv.parent_path() / "study.fingerprint"; }

std::string fingerprint_difference(const std::string& a, const std::string& b, const std::string& a_name, const std::string& b_name) {
  if (a == b) return "";
  std::istringstream in_a(a), in_b(b);
  std::string la, lb;
  for (;;) {
    const bool ha = static_cast<bool>(std::getline(in_a, la)), hb = static_cast<bool>(std::getline(in_b, lb));
    if (!ha && !hb) return "they differ in their line ends";
    if (ha && hb && la == lb) continue;
    if (!hb) return a_name + " has '" + la + "', " + b_name + " none";
    if (!ha) return b_name + " has '" + lb + "', " + a_name + " none";
    const std::size_t colon = la.find(": ");
    if (colon != std::string::npos && lb.compare(0, colon + 2, la, 0, colon + 2) == 0)
      return la.substr(0, colon) + " " + la.substr(colon + 2) + " in " + a_name + ", " + lb.substr(colon + 2) + " in " + b_name;
    return "'" + la + "' in " + a_name + ", '" + lb + "' in " + b_name;
  }
}

std::string csv_header(const Sampler& sampler) {
  std::string h = "sample";
  for (const UncertainKey& k : sampler.plan().keys) h += "," + k.key;
  h += ",alignment_rad,outcome,final_phase,end_time_s,total_time_s,sync_time_s,friction_work_j,peak_sleeve_force_n";
  if (sampler.plan().margins)
    for (const constraints::ConstraintSpec* spec : sampler.constraints()) h.append(",").append(spec->name).append("_margin");
  h += ",feasible,cause\n";
  return h;
}

std::string evaluate_row(const Sampler& sampler, std::uint64_t index) {
  const Sample s = sampler.sample(index);
  std::string problem;
  const model::Case c = sampler.case_of(s, &problem);
  std::string row = drawn_fields(s);
  if (!problem.empty()) {
    row.append(",").append(kRejectedOutcome).append(",,,,,,");
    if (sampler.plan().margins) row.append(sampler.constraints().size(), ',');
    row.append(",,").append(csv_field(problem)).append("\n"); // feasible: empty, not a design
    return row;
  }
  const model::EngagementResult r = model::EngagementSimulator(c, drag_for(c)).simulate();
  row += std::string(",") + model::name_of(r.outcome) + "," + model::name_of(r.final_phase);
  put_number(row, r.end_time_s);
  put_number(row, r.total_time_s);
  put_number(row, r.sync_time_s);
  put_number(row, r.friction_work_j);
  put_number(row, r.peak_sleeve_force_n);
  // Feasible: engaged and every design-only constraint at its required margin (the drag-map and
  // thermal constraints are check's: a sample has no map).
  static const std::vector<model::DragMapPoint> no_map;
  static const std::vector<constraints::ShiftEvidence> no_shifts;
  bool feasible = r.outcome == model::Outcome::Engaged;
  for (const constraints::ConstraintSpec* spec : sampler.constraints()) {
    const double margin = spec->evaluate({c, no_map, no_shifts}).margin;
    feasible = feasible && margin >= 0;
    if (sampler.plan().margins) put_number(row, margin);
  }
  row.append(feasible ? ",1" : ",0");
  std::string cause = r.cause;
  std::replace(cause.begin(), cause.end(), '\n', ' '); // one row, one line
  row.append(",").append(csv_field(cause)).append("\n"); // appended: see distribution_text on -Wrestrict
  return row;
}

std::string block_rows(const Sampler& sampler, std::uint64_t from, std::uint64_t to, int threads) {
  const std::uint64_t n = to - from;
  const auto parts = static_cast<std::uint64_t>(std::clamp<std::uint64_t>(static_cast<std::uint64_t>(std::max(1, threads)), 1, std::max<std::uint64_t>(1, n)));
  std::vector<std::string> texts(parts);
  std::vector<std::exception_ptr> errors(parts);
  auto part = [&](std::uint64_t p) {
    try {
      for (std::uint64_t k = from + p * n / parts; k < from + (p + 1) * n / parts; ++k) texts[p] += evaluate_row(sampler, k);
    } catch (...) {
      errors[p] = std::current_exception();
    }
  };
  std::atomic<std::uint64_t> next_part{0};
  parallel::run_workers(parts - 1, [&] {
    for (std::uint64_t p = next_part++; p < parts; p = next_part++) part(p);
  });
  std::string all;
  for (std::uint64_t p = 0; p < parts; ++p) {
    if (errors[p]) std::rethrow_exception(errors[p]);
    all += texts[p];
  }
  return all;
}

std::uint64_t run_study(const Sampler& sampler, const std::filesystem::path& csv, const StudyOptions& options,
                        const std::function<void(const Progress&)>& progress, RemoteWorkers* remote) {
  const bool exists = std::filesystem::exists(csv);
  if (exists && !options.resume)
    throw common::InputError("", csv.string() + " exists: resuming continues its study, or remove it");
  const std::filesystem::path print = fingerprint_path(csv);
  if (exists && !options.fingerprint.empty()) { // what defines the study first, then every row's form
    std::error_code ec;
    if (!std::filesystem::is_regular_file(print, ec))
      throw common::InputError("", print.string() + " is missing: the study's definition is unknown, so its rows cannot be "
                                       "continued safely; run the study again into a new directory");
    const std::string difference = fingerprint_difference(read_whole(print), options.fingerprint, "the file's study", "this command");
    if (!difference.empty())
      throw common::InputError("resume", csv.parent_path().string() + " holds another study (" + difference +
                                             "); resume it with its own options, or choose another directory");
  }
  const std::uint64_t first = exists ? checked_rows(sampler, csv) : 0;
  if (!exists && !options.fingerprint.empty()) {
    const std::filesystem::path part = print.string() + ".part";
    {
      std::ofstream f(part, std::ios::binary | std::ios::trunc);
      f << options.fingerprint;
      f.close();
      if (!f) throw StudyFileError(print.string() + ": cannot be written");
    }
    std::error_code ec;
    std::filesystem::rename(part, print, ec);
    if (ec) throw StudyFileError(print.string() + ": cannot be written: " + ec.message());
  }
  std::ofstream out(csv, std::ios::binary | std::ios::app);
  if (!out) throw StudyFileError(csv.string() + ": cannot be opened for writing");
  if (!exists) out << csv_header(sampler) << std::flush;
  if (remote) remote->start(first);

  const std::uint64_t total = sampler.samples(), block = std::max<std::uint64_t>(1, options.block_samples);
  const std::uint64_t blocks = (total - first + block - 1) / block;
  const int threads = static_cast<int>(std::clamp<std::uint64_t>(static_cast<std::uint64_t>(std::max(1, options.threads)), 1, std::max<std::uint64_t>(1, blocks)));
  // Workers take blocks in order; at most `window` blocks wait for the writer, so memory stays
  // bounded even when one slow block holds the file back.
  const std::uint64_t window = 4 * static_cast<std::uint64_t>(threads + (remote ? remote->ranks() - 1 : 0));
  std::mutex m;
  std::condition_variable changed;
  std::map<std::uint64_t, std::string> finished;
  std::uint64_t written = 0, next = 0;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      std::uint64_t b;
      {
        std::unique_lock lock(m);
        changed.wait(lock, [&] { return error || next >= blocks || next < written + window; });
        if (error || next >= blocks) return;
        if (options.cancel && options.cancel->cancelled()) {
          error = std::make_exception_ptr(parallel::Cancelled());
          changed.notify_all();
          return;
        }
        b = next++;
      }
      std::string text;
      try {
        const std::uint64_t from = first + b * block;
        text = block_rows(sampler, from, std::min(total, from + block));
      } catch (...) {
        std::lock_guard lock(m);
        if (!error) error = std::current_exception();
        changed.notify_all();
        return;
      }
      std::lock_guard lock(m);
      finished.emplace(b, std::move(text));
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool = parallel::start_threads(static_cast<std::size_t>(threads), worker);
  if (pool.empty()) throw StudyFileError("the system refused every worker thread (a process or memory limit); nothing was run");
  const auto t0 = std::chrono::steady_clock::now();
  auto last_report = t0;
  // The other processes' requests and rows, served between writes (never under the lock).
  auto take = [&]() -> std::int64_t {
    std::lock_guard lock(m);
    if (next >= blocks) return -1;
    if (next >= written + window) return -2;
    return static_cast<std::int64_t>(next++);
  };
  auto deliver = [&](std::uint64_t b, std::string text) {
    std::lock_guard lock(m);
    finished.emplace(b, std::move(text));
    changed.notify_all();
  };
  {
    std::unique_lock lock(m);
    while (written < blocks || (remote && !remote->all_released())) {
      if (remote) {
        changed.wait_for(lock, std::chrono::milliseconds(1), [&] { return error || finished.count(written); });
        lock.unlock();
        try {
          remote->serve(take, deliver);
        } catch (...) {
          lock.lock();
          if (!error) error = std::current_exception();
          break;
        }
        lock.lock();
        if (error) break;
        if (!finished.count(written)) continue;
      } else {
        changed.wait(lock, [&] { return error || finished.count(written); });
      }
      if (error) break;
      const std::string text = std::move(finished.at(written));
      finished.erase(written);
      lock.unlock();
      out << text << std::flush;
      lock.lock();
      if (!out) {
        error = std::make_exception_ptr(StudyFileError(csv.string() + ": writing failed (disk full?); resuming continues from what was written"));
        break;
      }
      ++written;
      changed.notify_all();
      const auto now = std::chrono::steady_clock::now();
      if (progress && (now - last_report > std::chrono::milliseconds(200) || written == blocks)) {
        last_report = now;
        Progress p;
        p.total = total;
        p.first = first;
        p.done = std::min(total, first + written * block);
        const double seconds = std::chrono::duration<double>(now - t0).count();
        p.samples_per_s = seconds > 0 ? static_cast<double>(p.done - first) / seconds : 0;
        p.seconds_left = p.samples_per_s > 0 ? static_cast<double>(total - p.done) / p.samples_per_s : 0;
        lock.unlock();
        progress(p);
        lock.lock();
      }
    }
    changed.notify_all();
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return total - first;
}

StudySummary summarise(const Sampler& sampler, const std::filesystem::path& csv) {
  std::ifstream in(csv, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || line + "\n" != csv_header(sampler))
    throw common::InputError("", csv.string() + ": not this study's file");
  const std::size_t keys = sampler.plan().keys.size();
  const std::size_t outcome_at = 2 + keys, total_at = outcome_at + 3; // outcome, final_phase, end_time_s, total_time_s
  std::vector<std::vector<double>> values(keys);
  std::vector<double> failed, totals;
  std::vector<std::vector<double>> engaged_values(keys);
  std::map<std::string, std::uint64_t> counts;
  std::vector<std::uint64_t> violated;
  std::vector<double> smallest;
  std::uint64_t shifts = 0; // not rejected
  StudySummary s;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    const std::size_t margins = sampler.plan().margins ? sampler.constraints().size() : 0;
    if (f.size() != outcome_at + 9 + margins) throw common::InputError("", csv.string() + ": row " + std::to_string(s.samples) + " is incomplete");
    ++counts[f[outcome_at]];
    ++s.samples;
    if (f[outcome_at] == kRejectedOutcome) continue; // not a shift: in the fractions, not in the rankings
    for (std::size_t m = 0; m < margins; ++m) {
      const double margin = field_number(f[outcome_at + 7 + m]);
      if (violated.size() < margins) violated.resize(margins, 0), smallest.resize(margins, std::numeric_limits<double>::infinity());
      violated[m] += margin < 0 ? 1 : 0;
      smallest[m] = std::min(smallest[m], margin);
    }
    ++shifts;
    const bool engaged = f[outcome_at] == model::name_of(model::Outcome::Engaged);
    const bool feasible = f[outcome_at + 7 + margins] == "1";
    s.feasible += feasible ? 1 : 0;
    s.engaged_infeasible += engaged && !feasible ? 1 : 0;
    failed.push_back(engaged ? 0.0 : 1.0);
    for (std::size_t i = 0; i < keys; ++i) {
      values[i].push_back(field_number(f[1 + i]));
      if (engaged) engaged_values[i].push_back(values[i].back());
    }
    if (engaged) totals.push_back(field_number(f[total_at]));
    if (s.scatter.size() < kScatterSamples) {
      std::vector<double> row;
      for (std::size_t i = 0; i < keys; ++i) row.push_back(values[i].back());
      row.push_back(engaged ? 1.0 : 0.0);
      s.scatter.push_back(std::move(row));
    }
  }
  if (s.samples != sampler.samples())
    throw common::InputError("", csv.string() + ": holds " + std::to_string(s.samples) + " of the study's " +
                                std::to_string(sampler.samples()) + " samples; resuming completes it");
  for (const auto& [name, count] : counts)
    s.outcomes.push_back({name, count, static_cast<double>(count) / static_cast<double>(s.samples), wilson_interval(count, s.samples)});
  std::stable_sort(s.outcomes.begin(), s.outcomes.end(), [](const OutcomeShare& a, const OutcomeShare& b) { return a.count > b.count; });
  if (sampler.plan().margins) {
    violated.resize(sampler.constraints().size(), 0);
    smallest.resize(sampler.constraints().size(), std::nan(""));
    for (std::size_t m = 0; m < violated.size(); ++m)
      s.violations.push_back({std::string(sampler.constraints()[m]->name), violated[m],
                              shifts ? static_cast<double>(violated[m]) / static_cast<double>(shifts) : 0.0,
                              wilson_interval(violated[m], shifts)});
    s.smallest_margins = smallest;
  }
  s.engaged = totals.size();
  s.feasible_interval = wilson_interval(s.feasible, s.samples);
  double sum = 0;
  for (double t : totals) sum += t;
  s.mean_total_time_s = totals.empty() ? std::nan("") : sum / static_cast<double>(totals.size());
  std::vector<double> sorted = totals;
  std::sort(sorted.begin(), sorted.end());
  for (double p : kQuantiles) s.total_time_quantiles_s.push_back(quantile_of_sorted(sorted, p));
  if (!sorted.empty()) {
    const double lo = sorted.front(), hi = sorted.back(), width = hi > lo ? (hi - lo) / kTimeBins : 1.0;
    s.time_histogram.resize(kTimeBins);
    for (std::size_t b = 0; b < kTimeBins; ++b) s.time_histogram[b].x = lo + (static_cast<double>(b) + 0.5) * width;
    for (double t : sorted) ++s.time_histogram[std::min(kTimeBins - 1, static_cast<std::size_t>((t - lo) / width))].count;
    for (std::size_t b = 0; b < kTimeBins; ++b) s.time_histogram[b].y = static_cast<double>(s.time_histogram[b].count);
    const std::size_t points = std::min<std::size_t>(sorted.size(), 500);
    for (std::size_t k = 0; k < points; ++k) {
      const std::size_t at = points == 1 ? sorted.size() - 1 : k * (sorted.size() - 1) / (points - 1);
      s.time_cdf.push_back({sorted[at], static_cast<double>(at + 1) / static_cast<double>(sorted.size())});
    }
  }
  for (std::size_t i = 0; i < keys; ++i) { // equal-count bins of the key, each bin's failed fraction
    std::vector<std::size_t> order(values[i].size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[i][a] < values[i][b]; });
    std::vector<Bin> bins;
    const std::size_t n = order.size(), count = std::min(kKeyBins, n);
    for (std::size_t b = 0; b < count; ++b) {
      Bin bin;
      std::uint64_t failures = 0;
      double sum = 0;
      for (std::size_t k = b * n / count; k < (b + 1) * n / count; ++k) {
        sum += values[i][order[k]];
        failures += failed[order[k]] > 0 ? 1 : 0;
        ++bin.count;
      }
      if (bin.count == 0) continue;
      bin.x = sum / static_cast<double>(bin.count);
      bin.y = static_cast<double>(failures) / static_cast<double>(bin.count);
      bin.interval = wilson_interval(failures, bin.count);
      bins.push_back(bin);
    }
    s.failure_by_key.push_back(std::move(bins));
  }
  for (std::size_t i = 0; i < keys; ++i)
    s.influences.push_back({sampler.plan().keys[i].key, spearman(values[i], failed), spearman(engaged_values[i], totals)});
  auto strength = [](double rho) { return std::isnan(rho) ? -1.0 : std::abs(rho); };
  std::stable_sort(s.influences.begin(), s.influences.end(), [&](const KeyInfluence& a, const KeyInfluence& b) {
    if (strength(a.failure_rank_correlation) != strength(b.failure_rank_correlation))
      return strength(a.failure_rank_correlation) > strength(b.failure_rank_correlation);
    return strength(a.time_rank_correlation) > strength(b.time_rank_correlation);
  });
  return s;
}

} // namespace syncopt::study
