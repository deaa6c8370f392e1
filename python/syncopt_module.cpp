// `syncopt._syncopt`, the compiled core of the package `syncopt` (python/syncopt/__init__.py, the
// API people use): the case loader, one engagement with its trace as NumPy arrays, the checks of
// a design, a gear's drag map, sweeps and batches of engagements on the thread pool, optimisation
// and calibration, with the same inputs, validation and results as the command line (the JSON
// objects become dicts; the package wraps them).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <dlfcn.h>
#include <exception>
#include <functional>
#include <mutex>
#include <map>
#include <optional>
#include <thread>
#include <filesystem>
#include <string>
#include <vector>

#include "syncopt/calibration/calibration.hpp"
#include "syncopt/cases/number_text.hpp"
#include "syncopt/common/enum_names.hpp"
#include "syncopt/report/calibration_report.hpp"
#include "syncopt/parallel/work_pool.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/study/runner.hpp"
#include "syncopt/study/sampling.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/design/pareto.hpp"
#include "syncopt/design/sensitivity.hpp"
#include "syncopt/design/window.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/commands/assumptions.hpp"
#include "syncopt/commands/calibrate.hpp"
#include "syncopt/commands/check.hpp"
#include "syncopt/commands/compare.hpp"
#include "syncopt/commands/gears.hpp"
#include "syncopt/commands/drag_map.hpp"
#include "syncopt/commands/maps.hpp"
#include "syncopt/commands/duty.hpp"
#include "syncopt/commands/case_apply.hpp"
#include "syncopt/commands/life.hpp"
#include "syncopt/commands/transmission_check.hpp"
#include "syncopt/commands/transmission_optimum.hpp"
#include "syncopt/commands/pareto.hpp"
#include "syncopt/commands/prices.hpp"
#include "syncopt/commands/sensitivity.hpp"
#include "syncopt/commands/simulate.hpp"
#include "syncopt/commands/simulate_batch.hpp"
#include "syncopt/commands/study.hpp"
#include "syncopt/commands/sweep.hpp"
#include "syncopt/report/check_report.hpp"
#include "syncopt/report/sheets.hpp"
#include "syncopt/report/compare_report.hpp"
#include "syncopt/report/assumptions_report.hpp"
#include "syncopt/report/prices_report.hpp"
#include "syncopt/commands/whatif.hpp"
#include "syncopt/commands/window.hpp"
#include "syncopt/parallel/cancellation.hpp"
#include "syncopt/report/whatif_report.hpp"
#include "syncopt/parallel/threads.hpp"
#include "syncopt/report/drag_figures.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/report/fixes.hpp"
#include "syncopt/report/gear_report.hpp"
#include "syncopt/report/duty_report.hpp"
#include "syncopt/report/case_apply_json.hpp"
#include "syncopt/report/result_set.hpp"
#include "syncopt/report/life_report.hpp"
#include "syncopt/report/transmission_report.hpp"
#include "syncopt/report/results_json.hpp"

namespace py = pybind11;
using namespace syncopt;

namespace {

// threads=: 0 for all cores, else 1 to the CLI's --threads cap (parallel::kMaxThreads).
int worker_threads(int threads) {
  if (threads < 0 || threads > parallel::kMaxThreads)
    throw py::value_error("threads " + std::to_string(threads) + " is outside [0, " + std::to_string(parallel::kMaxThreads) +
                          "] (0: all cores)");
  return threads > 0 ? threads : parallel::default_threads();
}

// job(i) for i in [0, n) on `workers` threads without the GIL, while the calling thread takes
// the GIL back every 0.1 s to let Python see a signal (Ctrl-C, Jupyter's interrupt): then the
// workers stop after their current item and KeyboardInterrupt (or the handler's exception) is raised.
// `progress`, if not None, is called as progress(done, total) from this thread at each check and
// once at the end (an exception it raises stops the work, as a signal does).
// `count`, if given, is what progress reports instead of the items (a study's samples).
struct ProgressCount {
  std::atomic<std::size_t> done{0};
  std::size_t total = 0;
};
// Each Ctrl-C that abandoned the work in progress (parallel::Abandonment), counted: a call that
// ran while one happened returns nothing computed then, even when the Ctrl-C was not its own.
std::atomic<unsigned long> abandonments{0};

void run_interruptibly(std::size_t n, int workers, const std::function<void(std::size_t)>& job,
                       parallel::CancelToken* token = nullptr, const py::object& progress = py::none(), ProgressCount* counted = nullptr) {
  const unsigned long abandoned_before = abandonments.load();
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  std::atomic<std::size_t> running{0};
  std::vector<std::exception_ptr> errors(n);
  std::mutex m;
  std::condition_variable finished;
  auto worker = [&] {
    for (std::size_t i = next++; i < n && !cancelled; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      ++done;
    }
    std::lock_guard lock(m);
    --running;
    finished.notify_all();
  };
  const std::size_t count = std::max<std::size_t>(1, std::min<std::size_t>(n, static_cast<std::size_t>(workers)));
  running = count;
  std::vector<std::thread> pool;
  bool interrupted = false;
  {
    py::gil_scoped_release free;
    pool = parallel::start_threads(count, worker);
    {
      std::lock_guard lock(m);
      running -= count - pool.size(); // the threads the system refused
    }
    std::unique_lock lock(m);
    while (running > 0) {
      if (finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; })) break;
      lock.unlock();
      {
        py::gil_scoped_acquire python;
        bool stop = PyErr_CheckSignals() != 0;
        if (!stop && !progress.is_none()) {
          try {
            if (counted) progress(counted->done.load(), counted->total);
            else progress(done.load(), n);
          } catch (py::error_already_set& e) {
            e.restore(); // raised below, once the workers have stopped
            stop = true;
          }
        }
        if (stop) {
          interrupted = true, cancelled = true;
          if (token) token->cancel(); // a long item (a solve) stops at its next evaluation
          // An item without a token (a report's gear, a window's grid) ends at its simulation's
          // next steps; whatever any call computes meanwhile is discarded.
          ++abandonments;
          parallel::Abandonment::request();
        }
      }
      lock.lock();
    }
  }
  for (std::thread& t : pool) t.join();
  if (interrupted) parallel::Abandonment::clear();
  if (pool.empty() && !interrupted) { // no thread at all: this one works, and signals wait for it
    py::gil_scoped_release free;
    running = 1;
    worker();
  }
  if (interrupted) throw py::error_already_set();
  if (abandonments.load() != abandoned_before)
    throw std::runtime_error("interrupted: a Ctrl-C in another call abandoned the simulations this one ran; call it again");
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (!progress.is_none()) {
    if (counted) progress(counted->done.load(), counted->total);
    else progress(done.load(), n);
  }
}

// A command of commands/ from Python: its options checked first (a ValueError in the library's
// words), then run on its own pool with a token that Ctrl-C cancels; `progress(done, total)`, if
// given, follows the command's count of `total` items.
template <class Options, class Command>
auto run_command(const Options& options, int threads, Command&& command, const py::object& progress = py::none(), std::size_t total = 0) {
  if (const std::optional<commands::OptionsError> p = options.problem()) throw py::value_error(p->what());
  parallel::CancelToken token;
  ProgressCount count;
  count.total = total;
  commands::RunControl run;
  run.threads = worker_threads(threads);
  run.cancel = &token;
  run.progress = [&count](std::size_t done, std::size_t, const std::string&) { count.done = done; };
  decltype(command(run)) result;
  run_interruptibly(1, 1, [&](std::size_t) { result = command(run); }, &token, progress, &count);
  return result;
}

// nlohmann::json -> Python objects, through Python's own json module (exact float round trip).
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// A `--set` value from a Python value: text as given, numbers with every digit, booleans as TOML.
std::string override_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  // NumPy's scalars (numpy.int64, numpy.float32), as the Python numbers they stand for: a whole
  // number through __index__, any other real number through __float__.
  if (py::type::of(value).attr("__name__").cast<std::string>() == "bool_") return PyObject_IsTrue(value.ptr()) == 1 ? "true" : "false";
  if (PyIndex_Check(value.ptr())) return py::repr(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()))).cast<std::string>();
  if (py::hasattr(value, "__float__") && !py::isinstance<py::sequence>(value)) {
    const py::float_ real(py::reinterpret_borrow<py::object>(value));
    if (value.equal(real)) return py::repr(real).cast<std::string>(); // not a complex number's real part
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out = "[";
    bool first = true;
    for (const py::handle& item : value) {
      out += (first ? "" : ", ") + override_text(item);
      first = false;
    }
    return out + "]";
  }
  throw py::type_error("an override's value must be a str, int, float, bool or a list of them, not " +
                       py::str(py::type::of(value)).cast<std::string>());
}

std::vector<std::string> overrides_of(const py::dict& overrides) {
  std::vector<std::string> sets;
  for (const auto& [key, value] : overrides) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error("an override's key must be a str such as 'cone.angle_deg', not " + py::str(py::type::of(key)).cast<std::string>());
    sets.push_back(key.cast<std::string>() + "=" + override_text(value));
  }
  return sets;
}

// The bundled default case: $SYNCOPT_CASES_DIR, else installed beside this module
// (<prefix>/lib/python3/dist-packages/syncopt/ and <prefix>/share/syncopt/cases), else the
// library's own search (cases::bundled_cases_dir()).
std::filesystem::path module_default_case() {
  if (const char* dir = std::getenv("SYNCOPT_CASES_DIR"); dir && *dir) return cases::default_case_path();
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&module_default_case), &info) && info.dli_fname) {
    std::error_code ec;
    const std::filesystem::path so = std::filesystem::canonical(info.dli_fname, ec);
    // <prefix>/lib/python3/dist-packages/syncopt/_syncopt.so: the prefix is five levels up.
    // (A miss sets its own error code, ENOENT: each look-up has one, and the search goes on.)
    for (std::filesystem::path dir = so.parent_path(); !ec && !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
      const std::filesystem::path installed = dir / "share" / "syncopt" / "cases" / "paper_4th_gear.toml";
      std::error_code missing;
      if (std::filesystem::is_regular_file(installed, missing)) return installed;
    }
  }
  return cases::default_case_path();
}

// A path from Python: a str or any os.PathLike (pathlib.Path). A NUL would cut it short at the
// system call: another file than the one named.
std::filesystem::path checked_path(const py::object& path, const char* what) {
  if (!py::isinstance<py::str>(path) && !py::hasattr(path, "__fspath__"))
    throw py::type_error(std::string("the ") + what + " path must be a str or an os.PathLike (pathlib.Path), not " +
                         py::str(py::type::of(path)).cast<std::string>());
  const py::object text_object = py::module_::import("os").attr("fspath")(path);
  if (!py::isinstance<py::str>(text_object)) throw py::type_error(std::string("the ") + what + " path must name a file as text, not bytes");
  const std::string text = text_object.cast<std::string>();
  if (text.find('\0') != std::string::npos)
    throw py::value_error(std::string("the ") + what + " path holds a NUL character: " + text.substr(0, text.find('\0')) + "\\0...");
  return std::filesystem::path(text);
}

std::filesystem::path case_path_or_default(const py::object& path) {
  const std::filesystem::path p = checked_path(path, "case");
  return p.empty() ? module_default_case() : p;
}

// gear=None: the case's default gear (or, for the calls over gears, every gear); else a gear number.
int gear_number(std::optional<int> gear) {
  if (!gear) return 0;
  if (*gear < 1) throw py::value_error("gear " + std::to_string(*gear) + ": gears are numbered from 1 (None: the case's default gear)");
  return *gear;
}

cases::CaseSet load_case(const py::object& path, const py::dict& overrides) {
  const std::vector<std::string> sets = overrides_of(overrides);
  const std::filesystem::path file = case_path_or_default(path);
  py::gil_scoped_release free;
  const cases::CaseSource source = cases::CaseSource::from_file(file);
  return source.resolve(sets);
}

const model::Case& gear_of(const cases::CaseSet& set, int gear) { return set.gear(gear > 0 ? gear : set.default_gear); }

// The gears a call over gears names: one, or (None) every gear of the case.
std::vector<const model::Case*> gears_of(const cases::CaseSet& set, std::optional<int> gear_choice) {
  return commands::gears_of(set, gear_choice ? std::optional<int>(gear_number(gear_choice)) : std::nullopt);
}


// The JSON fields of `simulate --json`, and with `trace` the samples as arrays.
// `provenance`: as the CLI's (a batch's items leave it out: one hash per item would be a tenth of its time).
py::dict result_dict(const cases::CaseSet& set, const model::Case& c, const model::EngagementResult& r, bool trace, bool provenance = true) {
  nlohmann::json j = provenance ? report::with_provenance(report::engagement_to_json(r), set) : report::engagement_to_json(r);
  j["case"] = set.source;
  j["gear"] = c.gear.number;
  py::dict out = to_python(j);
  if (trace) {
    const double toward_sync = report::toward_synchronism(r); // the CSV's sign
    auto column = [&](auto field) {
      py::array_t<double> a(static_cast<py::ssize_t>(r.trace.size()));
      auto v = a.mutable_unchecked<1>();
      for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(r.trace.size()); ++i) v(i) = field(r.trace[i]);
      return a;
    };
    py::dict t;
    t["time_s"] = column([](const model::TraceSample& s) { return s.t_s; });
    t["sleeve_position_m"] = column([](const model::TraceSample& s) { return s.x_m; });
    t["sleeve_speed_m_s"] = column([](const model::TraceSample& s) { return s.v_m_s; });
    t["p1_pa"] = column([](const model::TraceSample& s) { return s.p1_pa; });
    t["p2_pa"] = column([](const model::TraceSample& s) { return s.p2_pa; });
    t["slip_rad_s"] = column([](const model::TraceSample& s) { return s.slip_rad_s; });
    t["gear_speed_rad_s"] = column([](const model::TraceSample& s) { return s.gear_speed_rad_s; });
    t["cone_torque_nm"] = column([&](const model::TraceSample& s) { return toward_sync * s.cone_torque_nm; });
    t["chamfer_torque_nm"] = column([&](const model::TraceSample& s) { return toward_sync * s.chamfer_torque_nm; });
    t["drag_opposing_nm"] = column([&](const model::TraceSample& s) { return -toward_sync * s.drag_torque_nm; });
    t["sleeve_force_n"] = column([](const model::TraceSample& s) { return s.sleeve_force_n; });
    py::list phases;
    for (const auto& s : r.trace) phases.append(model::name_of(s.phase));
    t["phase"] = py::module_::import("numpy").attr("array")(phases); // an array like the other columns (dtype str)
    out["trace"] = t;
  }
  return out;
}

py::dict simulate(const cases::CaseSet& set, std::optional<int> gear, py::object alignment_rad, bool trace) {
  commands::SimulateOptions o;
  if (gear) o.gear = gear_number(gear);
  if (!alignment_rad.is_none()) {
    if (py::isinstance<py::bool_>(alignment_rad) || !(py::isinstance<py::float_>(alignment_rad) || py::isinstance<py::int_>(alignment_rad)))
      throw py::type_error("alignment_rad must be a number (float) or None, not " + py::str(py::type::of(alignment_rad)).cast<std::string>());
    o.alignment_rad = alignment_rad.cast<double>();
  }
  o.record_trace = trace;
  const commands::SimulateResult r = run_command(o, 1, [&](const commands::RunControl& run) { return commands::simulate(set, o, run); });
  return result_dict(set, *r.gear, r.result, trace);
}

// A CaseError of item `index` of a batch (a variant, a sweep value): Python's CaseError gets `.index`.
class IndexedCaseError : public cases::CaseError {
 public:
  IndexedCaseError(const cases::CaseError& e, std::size_t index, const std::string& what)
      : cases::CaseError(with_place(e.diagnostics(), what)), index(index) {}
  std::size_t index;

 private:
  static std::vector<cases::Diagnostic> with_place(std::vector<cases::Diagnostic> diagnostics, const std::string& what) {
    for (cases::Diagnostic& d : diagnostics) d.location = what + (d.location.empty() ? "" : ", " + d.location);
    return diagnostics;
  }
};

// The case a batch call starts from: a CaseSet's file and overrides, or a path (str, os.PathLike).
struct BatchBase {
  cases::CaseSource source;
  std::vector<std::string> sets;
  std::filesystem::path file; ///< the case file (its markings say which values are assumed)
};
BatchBase batch_base(const py::object& case_or_path, const py::dict& overrides) {
  BatchBase base;
  std::filesystem::path file;
  if (py::hasattr(case_or_path, "_core")) { // a syncopt.Case: its file, its overrides first
    const py::object c = case_or_path;
    file = checked_path(c.attr("path"), "case");
    base.sets = overrides_of(c.attr("overrides").cast<py::dict>());
  } else {
    file = checked_path(case_or_path, "case");
  }
  for (std::string& o : overrides_of(overrides)) base.sets.push_back(std::move(o));
  base.file = file.empty() ? module_default_case() : file;
  base.source = cases::CaseSource::from_file(base.file);
  return base;
}

// Engagements of many variants of one case (a list of override dicts), on `threads` workers;
// results in the order given, the same for any thread count.
py::list simulate_batch(const py::object& case_or_path, const py::dict& base_overrides, const py::list& variants,
                        std::optional<int> gear_choice, int threads, const py::object& progress) {
  const int gear = gear_number(gear_choice);
  const BatchBase base = batch_base(case_or_path, base_overrides);
  std::vector<std::vector<std::string>> sets;
  for (const py::handle& v : variants) {
    if (!py::isinstance<py::dict>(v))
      throw py::type_error("variants[" + std::to_string(sets.size()) + "] must be a dict of overrides, not " +
                           py::str(py::type::of(v)).cast<std::string>());
    sets.push_back(overrides_of(v.cast<py::dict>()));
  }
  commands::BatchOptions o;
  if (gear) o.gear = gear;
  o.variants = std::move(sets);
  const std::vector<commands::BatchItem> items = run_command(o, threads, [&](const commands::RunControl& run) {
    try {
      return commands::simulate_batch(base.source, base.sets, o, run);
    } catch (const commands::VariantError& e) {
      throw IndexedCaseError(e, e.index, "variants[" + std::to_string(e.index) + "]");
    }
  }, progress, o.variants.size());
  py::list out;
  for (const commands::BatchItem& item : items) out.append(result_dict(item.set, item.set.gear(item.gear), item.result, false, false));
  return out;
}

// `sweep --json`: commands::sweep, the values as text (as --values takes them).
py::object sweep(const py::object& case_or_path, const std::string& param, const py::list& values, const py::dict& base_overrides,
                 std::optional<int> gear_choice, int threads, const py::object& progress) {
  commands::SweepOptions o;
  o.param = param;
  if (gear_choice) o.gear = gear_number(gear_choice);
  // Capped before a value is converted: memory grows with the list.
  if (values.size() <= cases::kMaxListElements)
    for (const py::handle& v : values) o.values.push_back(override_text(v));
  else o.values.resize(values.size());
  if (const std::optional<commands::OptionsError> p = o.problem()) throw py::value_error(p->what()); // before the case is read
  const BatchBase base = batch_base(case_or_path, base_overrides);
  const commands::SweepResult r = run_command(o, threads, [&](const commands::RunControl& run) {
    try {
      return commands::sweep(base.source, base.sets, o, run);
    } catch (const commands::VariantError& e) {
      throw IndexedCaseError(e, e.index, "values[" + std::to_string(e.index) + "]");
    }
  }, progress, o.values.size());
  nlohmann::json list = nlohmann::json::array();
  for (const commands::SweepPoint& p : r.points) list.push_back(report::sweep_point_json(p.value, p.result));
  return to_python(report::with_provenance({{"case", r.source}, {"gear", r.gear}, {"param", r.param}, {"points", list}}, r.cases));
}

// commands::check, its options from the keyword arguments; interruptible between gears and
// inside a fix search.
commands::CheckResult checked(const cases::CaseSet& set, std::optional<int> gear_choice, const std::vector<double>& oil_temps_c, int threads,
                              double fix_margin_pct, const std::map<std::string, double>& tolerances) {
  commands::CheckOptions o;
  if (gear_choice) o.gear = gear_number(gear_choice);
  o.oil_temps_c = oil_temps_c;
  o.fix_margin_pct = fix_margin_pct;
  for (const auto& [key, plus_minus] : tolerances) o.tolerances.push_back({key, plus_minus});
  return run_command(o, threads, [&](const commands::RunControl& run) { return commands::check(set, o, run); });
}

py::list check(const cases::CaseSet& set, std::optional<int> gear_choice, const std::vector<double>& oil_temps_c, int threads,
               double fix_margin_pct, const std::map<std::string, double>& tolerances) {
  const commands::CheckResult r = checked(set, gear_choice, oil_temps_c, threads, fix_margin_pct, tolerances);
  py::list out;
  for (const commands::CheckedGear& g : r.gears) out.append(to_python(report::checked_gear_json(g.assessment, g.fixes, g.address, g.knobs)));
  return out;
}

// `check --compare --json`: commands::compare of two cases.
py::object compare(const cases::CaseSet& a, const cases::CaseSet& b, std::optional<int> gear_choice, const std::vector<double>& oil_temps_c,
                   int threads) {
  commands::CompareOptions o;
  if (gear_choice) o.gear = gear_number(gear_choice);
  o.oil_temps_c = oil_temps_c;
  const commands::CompareResult r = run_command(o, threads, [&](const commands::RunControl& run) { return commands::compare(a, b, o, run); });
  nlohmann::json json = report::compare_json(r);
  json["provenance_a"] = report::with_provenance(nlohmann::json::object(), a)["provenance"];
  return to_python(report::with_provenance(std::move(json), b));
}

py::object drag_map(const cases::CaseSet& set, std::optional<int> gear, const std::vector<double>& oil_temps_c, int speeds) {
  commands::DragMapOptions o;
  o.gear = gear_of(set, gear_number(gear)).gear.number; // None: the default gear (the CLI's default is every gear)
  o.oil_temps_c = oil_temps_c;
  o.speeds = speeds;
  const commands::DragMapResult r = run_command(o, 1, [&](const commands::RunControl& run) { return commands::drag_map(set, o, run); });
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : r.points)
    if (p.valid) list.push_back(report::dragmap_point_json(p)); // as the CLI: a point without idle speed is left out
  return to_python(list);
}

// `progress`: progress(evaluations, budget) (every start, cone count, gear and solver at its
// evaluation cap; at the end the evaluations run, twice).
py::list optimise(const cases::CaseSet& set, std::optional<int> gear_choice, const std::string& solver, const std::string& objective,
                  const std::string& algorithm, const std::string& cones, int starts, unsigned seed, int alignments,
                  int max_evaluations, int threads, const py::object& progress) {
  const std::vector<const model::Case*> gears = gears_of(set, gear_choice);
  design::OptimiseOptions o = design::options_from_words(solver, algorithm, cones, objective);
  o.starts = starts;
  o.seed = seed;
  o.alignments = alignments;
  o.max_evaluations = max_evaluations;
  if (std::string error; !o.IsValid(&error)) throw std::invalid_argument(error);
  const int workers = worker_threads(threads);
  parallel::CancelToken token;
  o.cancel = &token;
  ProgressCount count;
  const std::size_t solvers = o.backends.empty() ? optim::backends().size() : o.backends.size();
  const std::size_t counts = o.cone_counts.empty() ? 1 : o.cone_counts.size();
  count.total = gears.size() * solvers * counts * static_cast<std::size_t>(starts) * static_cast<std::size_t>(max_evaluations);
  if (!progress.is_none()) o.recorded = [&count](const std::string&, const optim::Evaluation&) { ++count.done; };
  nlohmann::json j;
  run_interruptibly(1, 1, [&](std::size_t) {
    j = report::optimise_json(set, o, design::optimise_gears(gears, o, workers));
    count.total = count.done; // the budget was a bound: the run is done
  }, &token, progress, &count);
  return to_python(j["gears"]);
}

// `sensitivity --json`'s gears: derivatives and elasticities of the objective and every margin.
py::object sensitivity(const cases::CaseSet& set, std::optional<int> gear, const std::string& objective, int alignments,
                       double relative_step, int threads) {
  commands::SensitivityOptions o;
  if (gear) o.gear = gear_number(gear);
  o.objective = common::choice_from<design::Objective>("objective", objective);
  o.alignments = alignments;
  o.relative_step = relative_step;
  const commands::SensitivityResult r =
      run_command(o, threads, [&](const commands::RunControl& run) { return commands::sensitivity(set, o, run); });
  nlohmann::json list = nlohmann::json::array();
  for (const auto& g : r.gears) list.push_back(report::sensitivity_json(g, relative_step));
  return to_python(list);
}

// `prices --json`: commands::prices.
py::object prices(const cases::CaseSet& set, std::optional<int> gear, const std::string& objective, int alignments, int max_evaluations,
                  int threads) {
  commands::PricesOptions o;
  if (gear) o.gear = gear_number(gear);
  o.objective = common::choice_from<design::Objective>("objective", objective);
  o.alignments = alignments;
  o.max_evaluations = max_evaluations;
  const commands::PricesResult r = run_command(o, threads, [&](const commands::RunControl& run) { return commands::prices(set, o, run); });
  return to_python(report::with_provenance(report::prices_json(r), set));
}

// `assumptions --json`: commands::assumptions of a syncopt.Case (its file's markings), each given
// range a (low, high) pair in the key's file unit.
py::object assumptions(const py::object& case_obj, std::optional<int> gear, double range_pct, const py::dict& ranges, int alignments,
                       int threads) {
  commands::AssumptionsOptions o;
  if (gear) o.gear = gear_number(gear);
  o.range_pct = range_pct;
  o.alignments = alignments;
  for (const auto& [key, value] : ranges) {
    const std::string name = py::str(key).cast<std::string>();
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::len(value) != 2)
      throw py::type_error("ranges['" + name + "'] must be a (low, high) pair in the key's file unit");
    const py::sequence pair = py::reinterpret_borrow<py::sequence>(value);
    o.ranges.push_back({name, py::float_(pair[0]).cast<double>(), py::float_(pair[1]).cast<double>()});
  }
  const BatchBase base = batch_base(case_obj, py::dict());
  const commands::AssumptionsResult r = run_command(o, threads, [&](const commands::RunControl& run) {
    return commands::assumptions(base.source, base.sets, base.file.string(), o, run);
  });
  return to_python(report::with_provenance(report::assumptions_json(r), base.source.resolve(base.sets)));
}

// `window --json`'s windows: each gear's zero-margin lines in the plane of two design variables.
py::object window(const cases::CaseSet& set, std::optional<int> gear, const std::vector<std::string>& vars, int fine, int coarse,
                  bool search, int threads) {
  if (vars.size() != 2) throw py::value_error("vars: give two design variables, e.g. ['cone.angle_deg', 'chamfer.angle_deg']");
  commands::WindowOptions o;
  if (gear) o.gear = gear_number(gear);
  o.x = vars[0];
  o.y = vars[1];
  o.fine = fine;
  o.coarse = coarse;
  o.markers = search;
  const commands::WindowResult r = run_command(o, threads, [&](const commands::RunControl& run) { return commands::window(set, o, run); });
  nlohmann::json list = nlohmann::json::array();
  for (const auto& win : r.windows) list.push_back(report::window_json(win));
  return to_python(list);
}

// `check --out`'s result set: check.json, report.md, report.html and their figures, as
// (name, bytes) pairs for the package to write (PNG figures are binary).
py::list feasibility_report(const cases::CaseSet& set, std::optional<int> gear_choice, const std::vector<double>& oil_temps_c, int threads,
                            double fix_margin_pct, const std::map<std::string, double>& tolerances) {
  const commands::CheckResult r = checked(set, gear_choice, oil_temps_c, threads, fix_margin_pct, tolerances);
  report::GearReport report;
  run_interruptibly(1, 1, [&](std::size_t) {
    commands::RunControl run;
    run.threads = worker_threads(threads);
    report = report::feasibility_report(set, r, commands::feasibility_evidence(set, r, run));
  });
  const nlohmann::json json = report::with_provenance(report::check_json(r), set);
  py::list files;
  files.append(py::make_tuple("report.md", py::bytes(report.markdown)));
  files.append(py::make_tuple("report.html", py::bytes(report.html)));
  files.append(py::make_tuple("check.json", py::bytes(json.dump(2) + "\n")));
  for (const auto& [name, csv] : report::check_csv_files(r, json.at("provenance"))) files.append(py::make_tuple(name, py::bytes(csv)));
  for (const auto& f : report.figures) files.append(py::make_tuple(f.name, py::bytes(f.content)));
  return files;
}

// `study`: the samples' rows streamed to `csv` (as `study --out DIR` writes DIR/study.csv, with its
// fingerprint beside it) and the summary of `study --json`.
py::object run_study(const cases::CaseSet& set, const std::vector<std::string>& vary, std::uint64_t samples, std::uint64_t seed,
                     const std::string& sampling, std::optional<int> gear, py::object alignment_rad, bool margins, const py::object& csv_path,
                     int threads, const py::object& progress) {
  commands::StudyOptions o;
  if (gear) o.gear = gear_number(gear);
  o.samples = samples;
  o.seed = seed;
  o.sampling = common::choice_from<study::Sampling>("sampling", sampling);
  if (!alignment_rad.is_none()) o.alignment_rad = alignment_rad.cast<double>();
  o.margins = margins;
  for (const std::string& v : vary) o.vary.push_back(study::parse_uncertain_key(v));
  const report::Provenance identity = report::provenance_of(set);
  const commands::PlannedStudy planned = commands::plan_study(set, o, {{"syncopt", identity.version}, {"case_sha256", identity.case_sha256}});
  const std::filesystem::path csv = checked_path(csv_path, "rows");
  const commands::StudyResult r = run_command(o, threads, [&](const commands::RunControl& run) { return commands::run_study(planned, csv, false, run); },
                                              progress, planned.sampler.samples());
  nlohmann::json j = report::with_provenance(report::study_summary_json(planned.sampler, r.summary), set);
  j["case"] = set.source;
  j["csv"] = csv.string();
  return to_python(j);
}

// `whatif --json`: commands::whatif, its options from the keyword arguments.
py::object whatif(const cases::CaseSet& set, const std::vector<double>& oil_temps_c, std::optional<int> gear, int threads) {
  commands::WhatifOptions o;
  o.gear = gear ? std::optional<int>(gear_number(gear)) : std::nullopt;
  o.oil_temps_c = oil_temps_c;
  const commands::WhatifResult r = run_command(o, threads, [&](const commands::RunControl& run) { return commands::whatif(set, o, run); });
  nlohmann::json j = report::with_provenance(report::whatif_json(r), set);
  return to_python(j);
}

// `pareto --json`: the front of the engagement time against a second measure, one gear.
py::object pareto(const cases::CaseSet& set, const std::string& versus, std::optional<int> gear, int points, const std::string& solver,
                  const std::string& objective, int alignments, int max_evaluations, int threads) {
  commands::ParetoOptions o;
  if (gear) o.gear = gear_number(gear);
  o.measure = common::choice_from<design::Measure>("versus", versus);
  o.points = points;
  o.backends = design::options_from_words(solver, "", "", objective).backends;
  o.objective = common::choice_from<design::Objective>("objective", objective);
  o.alignments = alignments;
  o.max_evaluations = max_evaluations;
  const commands::ParetoResult r = run_command(o, threads, [&](const commands::RunControl& run) { return commands::pareto(set, o, run); });
  nlohmann::json j = report::with_provenance(report::pareto_json(r.front, *r.gear, versus, objective, r.baseline_s, r.baseline_measure,
                                                                 r.trade_off_tolerance),
                                             set);
  j["case"] = set.source;
  return to_python(j);
}

py::object calibrate(const py::object& traces_path, const std::vector<std::string>& fit, const py::object& path, const py::dict& overrides,
                     const std::string& loss, double loss_scale, int max_iterations, int max_simulations, int threads) {
  commands::CalibrateOptions o;
  for (const std::string& f : fit) o.fit.push_back(calibration::parse_fit_key(f));
  o.loss = common::choice_from<optim::RobustLoss>("loss", loss);
  o.loss_scale = loss_scale;
  o.max_iterations = max_iterations;
  o.max_simulations = max_simulations;
  const std::filesystem::path traces = checked_path(traces_path, "manifest"), case_file = case_path_or_default(path);
  if (traces.empty()) throw py::value_error("traces: the manifest's path is empty");
  const std::vector<std::string> sets = overrides_of(overrides);
  const commands::CalibrateResult r = run_command(o, threads, [&](const commands::RunControl& run) {
    return commands::calibrate(cases::CaseSource::from_file(case_file), sets, traces, o, run);
  });
  nlohmann::json j = report::calibration_json(r.result);
  j["manifest"] = traces.string();
  j["case"] = case_file.string();
  return to_python(j);
}

py::object validate(const py::object& traces_path, const py::object& path, const py::dict& overrides) {
  const std::filesystem::path traces = checked_path(traces_path, "manifest"), case_file = case_path_or_default(path);
  if (traces.empty()) throw py::value_error("traces: the manifest's path is empty");
  const std::vector<std::string> sets = overrides_of(overrides);
  commands::ValidateResult v;
  run_interruptibly(1, 1, [&](std::size_t) { v = commands::validate(cases::CaseSource::from_file(case_file), sets, traces); });
  nlohmann::json j = report::validation_json(v); // as `validate --json`
  j["manifest"] = traces.string();
  j["case"] = case_file.string();
  return to_python(j);
}

} // namespace

PYBIND11_MODULE(_syncopt, m) {
  m.doc() = "The compiled core of syncopt; use the package (import syncopt), whose functions document themselves.";
  m.attr("__version__") = SYNCOPT_PYTHON_VERSION;

  // CaseError lists every problem of the input, as the CLI does before it exits 2, in Python's
  // words: an override is named as the dict entry it came from, not as the CLI's "--set #N"; a
  // problem every gear of a transmission shares is listed once; a batch's item has `.index`.
  static py::exception<cases::CaseError> case_error(m, "CaseError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    auto python_words = [](std::string location) {
      // "--set #3 'cone.angle_deg=70'" -> "overrides['cone.angle_deg'] = 70"
      const std::size_t quote = location.find(" '");
      if (location.rfind("--set #", 0) != 0 || quote == std::string::npos || location.back() != '\'') return location;
      const std::string pair = location.substr(quote + 2, location.size() - quote - 3);
      const std::size_t eq = pair.find('=');
      if (eq == std::string::npos) return location;
      return "overrides['" + pair.substr(0, eq) + "'] = " + pair.substr(eq + 1);
    };
    auto raise = [&](const cases::CaseError& e, py::object index) {
      py::list problems;
      std::string text;
      std::vector<std::string> seen;
      for (const auto& d : e.diagnostics()) {
        std::string location = d.location;
        for (std::size_t at = 0; (at = location.find("--set #", at)) != std::string::npos;) {
          const std::string words = python_words(location.substr(at));
          location = location.substr(0, at) + words;
          at += words.size();
        }
        const cases::Diagnostic said{location, d.key, d.message};
        if (std::find(seen.begin(), seen.end(), said.str()) != seen.end()) continue;
        seen.push_back(said.str());
        problems.append(py::dict(py::arg("location") = said.location, py::arg("key") = said.key, py::arg("message") = said.message));
        text += (text.empty() ? "" : "\n") + said.str();
      }
      const py::object type = case_error; // exception's own operator() would only set the error
      py::object error = type(text);
      error.attr("problems") = problems;
      error.attr("index") = index;
      PyErr_SetObject(case_error.ptr(), error.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const IndexedCaseError& e) {
      raise(e, py::int_(e.index));
    } catch (const cases::CaseError& e) {
      raise(e, py::none());
    }
  });

  py::class_<cases::CaseSet> case_set(m, "CaseSet", "A case file resolved with its overrides: one validated case per gear.");
  // No CaseSet exists uninitialised: CaseSet.__new__(CaseSet) would make one (pybind11 allocates
  // without constructing), and a call on it would read garbage. Instances come from C++ casts,
  // which do not go through __new__.
  case_set.attr("__new__") = py::staticmethod(py::cpp_function([](const py::args&, const py::kwargs&) -> py::object {
    throw py::type_error("a CaseSet is made by syncopt.load_case(path, overrides), not directly");
  }));
  case_set
      .def_readonly("source", &cases::CaseSet::source)
      .def_readonly("name", &cases::CaseSet::name)
      .def_readonly("default_gear", &cases::CaseSet::default_gear)
      .def_property_readonly("gears", [](const cases::CaseSet& s) {
        std::vector<int> gears;
        for (const auto& c : s.gears) gears.push_back(c.gear.number);
        return gears;
      })
      .def("to_dict", [](const cases::CaseSet& s) { return to_python(cases::case_set_to_json(s)); },
           "The resolved case in file units, as `syncopt case check --json` prints it.")
      .def("to_toml", [](const cases::CaseSet& s, std::optional<int> gear) { return cases::case_to_toml(gear_of(s, gear_number(gear))); },
           py::arg("gear") = py::none(), "One gear's resolved case as a case file (TOML) that loads back to the same values.")
      .def_property_readonly("provenance", [](const cases::CaseSet& s) { return to_python(report::provenance_json(report::provenance_of(s))); })
      .def("__repr__", [](const cases::CaseSet& s) {
        return "<syncopt.CaseSet " + s.source + ", " + std::to_string(s.gears.size()) + " gear(s)>";
      });

  m.def("default_case_path", []() { return module_default_case().string(); }, "The bundled default case.");
  m.def("load_case", &load_case, py::arg("path") = "", py::arg("overrides") = py::dict(),
        "Loads a case file (default: the bundled one); `overrides` maps keys as for --set to values "
        "(\"cone.angle_deg\": 7.5), validated as the file is. Raises syncopt.CaseError listing every problem.");
  m.def("simulate", &simulate, py::arg("case"), py::arg("gear") = py::none(), py::arg("alignment_rad") = py::none(),
        py::arg("trace") = false,
        "One engagement: the fields of `syncopt simulate --json`; with trace=True also 'trace', the samples as NumPy arrays.");
  m.def("simulate_batch", &simulate_batch, py::arg("case") = "", py::arg("overrides") = py::dict(), py::arg("variants") = py::list(),
        py::arg("gear") = py::none(), py::arg("threads") = 0, py::arg("progress") = py::none(),
        "Engagements of many variants of one case (a syncopt.Case or a path; `variants`: override dicts applied after "
        "`overrides`) on `threads` workers (0: all cores), without the GIL; results in order; progress(done, total) if given.");
  m.def("sweep", &sweep, py::arg("case"), py::arg("param"), py::arg("values"), py::arg("overrides") = py::dict(),
        py::arg("gear") = py::none(), py::arg("threads") = 0, py::arg("progress") = py::none(),
        "One case value varied over `values`, each simulated: the object of `syncopt sweep --json`.");
  m.def("check", &check, py::arg("case"), py::arg("gear") = py::none(), py::arg("oil_temps_c") = std::vector<double>{}, py::arg("threads") = 0,
        py::arg("fix_margin_pct") = 0.0, py::arg("tolerances") = std::map<std::string, double>{},
        "Every constraint of each gear (or one): the gear objects of `syncopt check --json`.");
  m.def("optimise", &optimise, py::arg("case"), py::arg("gear") = py::none(), py::arg("solver") = "nlopt",
        py::arg("objective") = "design", py::arg("algorithm") = "", py::arg("cones") = "", py::arg("starts") = 1,
        py::arg("seed") = 1u, py::arg("alignments") = 8, py::arg("max_evaluations") = 300, py::arg("threads") = 0,
        py::arg("progress") = py::none(),
        "The fastest feasible geometry of each gear (or one): the gear objects of `syncopt optimise --json` "
        "(design, objective_s, margins, active constraints, the manufacturable design, ...).");
  m.def("calibrate", &calibrate, py::arg("traces"), py::arg("fit"), py::arg("path") = "", py::arg("overrides") = py::dict(),
        py::arg("loss") = "none", py::arg("loss_scale") = 3.0, py::arg("max_iterations") = 50, py::arg("max_simulations") = 5000,
        py::arg("threads") = 0, "The object of `syncopt calibrate --json` (syncopt.calibrate documents it).");
  m.def("validate", &validate, py::arg("traces"), py::arg("path") = "", py::arg("overrides") = py::dict(),
        "The object of `syncopt validate --json` (syncopt.validate documents it).");
  m.def("maps", [](const cases::CaseSet& set, std::optional<int> gear) {
          commands::MapsOptions o;
          if (gear) o.gear = gear_number(gear);
          return to_python(report::with_provenance(report::maps_json(commands::maps(set, o)), set));
        }, py::arg("case"), py::arg("gear") = py::none(), "The object of `syncopt maps --json`.");
  m.def("duty", [](const cases::CaseSet& set, const std::string& cycle, double accelerating_m_s2, double decelerating_m_s2, const std::string& counts) {
          commands::DutyOptions o;
          o.cycle = cycle;
          o.counts = counts;
          o.rule.accelerating_m_s2 = accelerating_m_s2;
          o.rule.decelerating_m_s2 = decelerating_m_s2;
          if (const std::optional<commands::OptionsError> p = o.problem()) throw py::value_error(p->what()); // in the keywords' names
          return to_python(report::with_provenance(report::duty_json(commands::duty(set, o)), set));
        }, py::arg("case"), py::arg("cycle"), py::arg("accelerating_m_s2"), py::arg("decelerating_m_s2"), py::arg("counts"),
        "The object of `syncopt duty --json`.");
  m.def("life", [](const cases::CaseSet& set, const std::string& cycle, const std::string& counts, std::optional<double> km,
                   double accelerating_m_s2, double decelerating_m_s2) {
          commands::LifeOptions o;
          o.duty.cycle = cycle;
          o.duty.counts = counts;
          o.duty.rule.accelerating_m_s2 = accelerating_m_s2;
          o.duty.rule.decelerating_m_s2 = decelerating_m_s2;
          if (km) o.distance_m = *km * 1e3;
          if (const std::optional<commands::OptionsError> p = o.problem()) throw py::value_error(p->what()); // in the keywords' names
          return to_python(report::with_provenance(report::life_json(commands::life(set, o)), set));
        }, py::arg("case"), py::arg("cycle"), py::arg("counts"), py::arg("km"), py::arg("accelerating_m_s2"), py::arg("decelerating_m_s2"),
        "The object of `syncopt life --json`.");
  m.def("case_apply", [](const py::object& path, const py::dict& changes, const py::object& out, bool in_place, const std::string& date,
                         const py::object& from_result, const std::string& pick) {
          commands::CaseApplyOptions o;
          if (!from_result.is_none()) o.from = checked_path(from_result, "from_result");
          o.pick.which = pick;
          o.file = checked_path(path, "path");
          o.sets = overrides_of(changes);
          if (!out.is_none()) o.out = checked_path(out, "out");
          o.in_place = in_place;
          o.date = date;
          if (const std::optional<commands::OptionsError> p = o.problem()) throw py::value_error(p->what()); // in the keywords' names
          std::optional<commands::CaseApplyResult> r;
          {
            py::gil_scoped_release free;
            r = commands::case_apply(o);
          }
          return to_python(report::case_apply_json(*r));
        }, py::arg("path"), py::arg("changes"), py::arg("out"), py::arg("in_place"), py::arg("date"), py::arg("from_result"), py::arg("pick"),
        "The object of `syncopt case apply --json`.");
  m.def("check_transmission", [](const cases::CaseSet& set, const std::string& cycle, double accelerating_m_s2, double decelerating_m_s2,
                                 int threads, const py::object& progress, const std::string& counts) {
          commands::TransmissionCheckOptions o;
          o.duty.cycle = cycle;
          o.duty.counts = counts;
          o.duty.rule.accelerating_m_s2 = accelerating_m_s2;
          o.duty.rule.decelerating_m_s2 = decelerating_m_s2;
          const commands::TransmissionCheckResult r = run_command(o, threads, [&](const commands::RunControl& run) {
            return commands::check_transmission(set, o, run);
          }, progress, set.gears.size());
          return to_python(report::with_provenance(report::transmission_json(r), set));
        }, py::arg("case"), py::arg("cycle"), py::arg("accelerating_m_s2"), py::arg("decelerating_m_s2"), py::arg("threads"), py::arg("progress"),
        py::arg("counts"), "The object of `syncopt check --transmission --json`.");
  m.def("optimise_transmission", [](const cases::CaseSet& set, const std::string& cycle, const std::string& solver, const std::string& objective,
                                    int max_evaluations, int alignments, int threads, const py::object& progress, const std::string& cones,
                                    const std::string& counts) {
          commands::TransmissionOptimiseOptions o;
          o.duty.cycle = cycle;
          o.duty.counts = counts;
          try {
            const design::OptimiseOptions words = design::options_from_words(solver, "", cones, objective);
            o.backends = words.backends;
            o.cone_counts = words.cone_counts;
            o.objective = design::choice_from<design::Objective>("objective", objective);
          } catch (const std::invalid_argument& e) {
            throw py::value_error(e.what());
          }
          o.max_evaluations = max_evaluations;
          o.alignments = alignments;
          const commands::TransmissionOptimum r = run_command(o, threads, [&](const commands::RunControl& run) {
            return commands::optimise_transmission(set, o, run);
          }, progress, set.gears.size() + o.backends.size());
          return to_python(report::with_provenance(report::transmission_optimum_json(r), set));
        }, py::arg("case"), py::arg("cycle"), py::arg("solver"), py::arg("objective"), py::arg("max_evaluations"), py::arg("alignments"),
        py::arg("threads"), py::arg("progress"), py::arg("cones"), py::arg("counts"), "The object of `syncopt optimise --transmission --json`.");
  m.def("check_result_dir", [](const std::string& dir) {
          try {
            report::check_output_dir(dir, "out_dir");
          } catch (const report::OutputError& e) {
            throw py::value_error(e.what());
          }
        }, py::arg("dir"), "Whether `dir` can take a result set (new, empty or one syncopt wrote); ValueError naming why not.");
  m.def("write_result_set", [](const std::string& dir, const py::list& files) {
          report::OutputFiles out(dir, "out_dir");
          for (const py::handle& f : files) {
            const py::tuple pair = f.cast<py::tuple>();
            out.add(pair[0].cast<std::string>(), pair[1].cast<std::string>());
          }
          try {
            std::vector<std::string> written;
            for (const std::filesystem::path& p : out.commit()) written.push_back(p.string());
            return written;
          } catch (const report::OutputError& e) {
            throw py::value_error(e.what());
          }
        }, py::arg("dir"), py::arg("files"),
        "Writes (name, bytes) pairs into `dir` whole, replacing an earlier result set there, as the CLI's --out does.");
  m.def("feasibility_report", &feasibility_report, py::arg("case"), py::arg("gear"), py::arg("oil_temps_c"), py::arg("threads"),
        py::arg("fix_margin_pct"), py::arg("tolerances"),
        "The files of `syncopt check --out DIR` as (name, bytes) pairs.");
  m.def("study", &run_study, py::arg("case"), py::arg("vary"), py::arg("samples"), py::arg("seed"), py::arg("sampling"), py::arg("gear"),
        py::arg("alignment_rad"), py::arg("margins"), py::arg("csv"), py::arg("threads"), py::arg("progress"),
        "The summary of `syncopt study --json`, the rows streamed to `csv`.");
  m.def("whatif", &whatif, py::arg("case"), py::arg("oil_temps_c"), py::arg("gear") = py::none(), py::arg("threads") = 0,
        "The object of `syncopt whatif --json`.");
  m.def("pareto", &pareto, py::arg("case"), py::arg("versus"), py::arg("gear") = py::none(), py::arg("points") = 10,
        py::arg("solver") = "nlopt", py::arg("objective") = "design", py::arg("alignments") = 8, py::arg("max_evaluations") = 300,
        py::arg("threads") = 0, "The object of `syncopt pareto --json`.");
  m.def("sensitivity", &sensitivity, py::arg("case"), py::arg("gear") = py::none(), py::arg("objective") = "design",
        py::arg("alignments") = 8, py::arg("relative_step") = 1e-3, py::arg("threads") = 0, "The gears of `syncopt sensitivity --json`.");
  m.def("window", &window, py::arg("case"), py::arg("gear") = py::none(),
        py::arg("vars") = std::vector<std::string>{"cone.angle_deg", "chamfer.angle_deg"}, py::arg("fine") = 81, py::arg("coarse") = 11,
        py::arg("search") = true, py::arg("threads") = 0, "The windows of `syncopt window --json`.");
  m.def("compare", &compare, py::arg("a"), py::arg("b"), py::arg("gear") = py::none(), py::arg("oil_temps_c") = std::vector<double>{},
        py::arg("threads") = 0, "Two cases side by side per gear: the object of `syncopt check --compare A B --json`.");
  m.def("assumptions", &assumptions, py::arg("case"), py::arg("gear") = py::none(), py::arg("range_pct") = 20.0, py::arg("ranges") = py::dict(),
        py::arg("alignments") = 8, py::arg("threads") = 0, "Which assumed values can change a verdict: the object of `syncopt assumptions --json`.");
  m.def("prices", &prices, py::arg("case"), py::arg("gear") = py::none(), py::arg("objective") = "design", py::arg("alignments") = 8,
        py::arg("max_evaluations") = 300, py::arg("threads") = 0, "What each limit costs at each gear's optimum: the object of `syncopt prices --json`.");
  m.def("drag_map", &drag_map, py::arg("case"), py::arg("gear") = py::none(), py::arg("oil_temps_c") = std::vector<double>{},
        py::arg("speeds") = 50, "A gear's drag map: the points of `syncopt dragmap --json` (defaults as there: the case's oil, 50 speeds).");
}
