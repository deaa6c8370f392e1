"""The Python module against the command line (issue 13): the same case, the same validation,
the same numbers. Run by ctest with PYTHONPATH at the built module and SYNCOPT_EXE at the CLI."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy

import syncopt

CLI = os.environ["SYNCOPT_EXE"]
CASES = os.environ["SYNCOPT_TEST_CASES_DIR"]


def cli_json(*args):
    out = subprocess.run([CLI, *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def read_xlsx(path):
    """An .xlsx workbook's sheets by name, each a list of rows of (value, fill): numbers as float,
    text as str, the fill an RGB hex or None; read from its XML, so no openpyxl is needed."""
    import re
    import xml.etree.ElementTree as ET
    import zipfile
    ns = {"m": "http://schemas.openxmlformats.org/spreadsheetml/2006/main"}
    rel = "{http://schemas.openxmlformats.org/officeDocument/2006/relationships}id"
    with zipfile.ZipFile(path) as z:
        strings = [si.findtext("m:t", default="", namespaces=ns) for si in ET.fromstring(z.read("xl/sharedStrings.xml")).findall("m:si", ns)]
        styles = ET.fromstring(z.read("xl/styles.xml"))
        fills = []
        for fill in styles.find("m:fills", ns).findall("m:fill", ns):
            colour = fill.find("m:patternFill/m:fgColor", ns)
            fills.append(colour.get("rgb")[-6:] if colour is not None and colour.get("rgb") else None)
        xf_fill = [int(xf.get("fillId", 0)) for xf in styles.find("m:cellXfs", ns).findall("m:xf", ns)]
        targets = {r.get("Id"): r.get("Target") for r in ET.fromstring(z.read("xl/_rels/workbook.xml.rels"))}
        out = {}
        for sheet in ET.fromstring(z.read("xl/workbook.xml")).find("m:sheets", ns):
            rows = []
            for row in ET.fromstring(z.read("xl/" + targets[sheet.get(rel)])).find("m:sheetData", ns):
                cells = []
                for c in row:
                    column = 0
                    for ch in re.match(r"[A-Z]+", c.get("r")).group(0):
                        column = column * 26 + ord(ch) - 64
                    cells += [(None, None)] * (column - 1 - len(cells))
                    v = c.findtext("m:v", namespaces=ns)
                    value = strings[int(v)] if c.get("t") == "s" else float(v)
                    cells.append((value, fills[xf_fill[int(c.get("s", 0))]]))
                rows.append(cells)
            out[sheet.get("name")] = rows
        return out


class Engagement(unittest.TestCase):
    def test_default_total_equals_the_clis_bit_for_bit(self):
        result = syncopt.simulate(syncopt.load_case())
        self.assertEqual(result["outcome"], "engaged")
        self.assertEqual(result["total_time_s"], cli_json("simulate")["total_time_s"])
        self.assertEqual(result["phases"], cli_json("simulate")["phases"])

    def test_overrides_are_the_sets_of_the_cli(self):
        case = syncopt.load_case(overrides={"cone.angle_deg": 7.5, "drag.model": "constant", "drag.constant_nm": 2,
                                            "operating.initial_slip_rad_s": -82.1})
        cli = cli_json("simulate", "--set", "cone.angle_deg=7.5", "--set", "drag.model=constant",
                       "--set", "drag.constant_nm=2", "--set", "operating.initial_slip_rad_s=-82.1")
        self.assertEqual(syncopt.simulate(case)["total_time_s"], cli["total_time_s"])

    def test_trace_is_numpy_arrays_of_one_length(self):
        result = syncopt.simulate(syncopt.load_case(), trace=True)
        trace = result["trace"]
        n = len(trace["time_s"])
        self.assertGreater(n, 1000)
        for name in ("sleeve_position_m", "p1_pa", "p2_pa", "slip_rad_s", "cone_torque_nm", "drag_opposing_nm", "sleeve_force_n"):
            self.assertIsInstance(trace[name], numpy.ndarray)
            self.assertEqual(trace[name].shape, (n,), name)
        self.assertAlmostEqual(trace["sleeve_position_m"][-1], result["sleeve_travel_m"], delta=1e-4)
        self.assertTrue(numpy.all(numpy.diff(trace["time_s"]) > 0))


class BadInput(unittest.TestCase):
    def test_a_bad_override_raises_naming_every_key(self):
        with self.assertRaises(syncopt.CaseError) as raised:
            syncopt.load_case(overrides={"cone.angle_deg": 95, "cone.angel_deg": 7})
        problems = raised.exception.problems
        self.assertEqual(len(problems), 2)
        self.assertEqual(problems[0]["key"], "cone.angle_deg")
        self.assertIn("[1, 45] deg", problems[0]["message"])
        self.assertIn("did you mean 'cone.angle_deg'", problems[1]["message"])
        self.assertIsInstance(raised.exception, ValueError)

    def test_nan_and_a_missing_file_are_case_errors(self):
        with self.assertRaises(syncopt.CaseError):
            syncopt.load_case(overrides={"cone.angle_deg": float("nan")})
        with self.assertRaises(syncopt.CaseError):
            syncopt.load_case("/nonexistent/case.toml")
        with self.assertRaises(TypeError):
            syncopt.load_case(overrides={"cone.angle_deg": object()})


class Batches(unittest.TestCase):
    def test_a_batch_of_100_designs_in_parallel_equals_a_serial_loop(self):
        variants = [{"cone.angle_deg": 6.0 + 0.04 * i, "chamfer.angle_deg": 58.0 + 0.05 * i} for i in range(100)]
        parallel = syncopt.simulate_batch(variants=variants, threads=4)
        serial = syncopt.simulate_batch(variants=variants, threads=1)
        self.assertEqual(parallel, serial)
        for i in (0, 37, 99):
            one = syncopt.simulate(syncopt.load_case(overrides=variants[i]))
            self.assertEqual(parallel[i]["total_time_s"], one["total_time_s"])
            self.assertEqual(parallel[i]["outcome"], one["outcome"])
        cli = cli_json("simulate", "--set", "cone.angle_deg=%r" % variants[37]["cone.angle_deg"], "--set",
                       "chamfer.angle_deg=%r" % variants[37]["chamfer.angle_deg"])
        self.assertEqual(parallel[37]["total_time_s"], cli["total_time_s"])

    def test_check_and_drag_map_match_the_cli(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        gears = syncopt.check(syncopt.load_case(dct6), gear=4)
        cli = cli_json("--case", dct6, "check", "--gear", "4")["gears"]
        self.assertEqual(gears, cli)
        # A failing gear with its smallest fixes and drag relief, as the CLI's (before: no fixes).
        cold = syncopt.check(syncopt.load_case(dct6), gear=4, oil_temps_c=[-20])
        cold_cli = subprocess.run([CLI, "--case", dct6, "check", "--gear", "4", "--oil-temp", "-20", "--json"], capture_output=True,
                                  text=True)
        self.assertFalse(cold[0]["feasible"])
        self.assertIn("fixes", cold[0])
        self.assertEqual(cold, json.loads(cold_cli.stdout)["gears"])
        points = syncopt.drag_map(syncopt.load_case(dct6), gear=4, speeds=5)
        cli_points = cli_json("--case", dct6, "dragmap", "--gear", "4", "--speeds", "5")["points"]
        self.assertEqual(points, cli_points)

    def test_numbers_outside_the_clis_ranges_raise(self):
        dct6 = syncopt.load_case(os.path.join(CASES, "dct6.toml"))
        for temps in ([float("nan")], [float("inf")], [-60.0], [200.0]):
            with self.assertRaises(ValueError) as raised:
                syncopt.check(dct6, gear=4, oil_temps_c=temps)
            self.assertIn("oil_temps_c", str(raised.exception))
        with self.assertRaises(ValueError):
            syncopt.drag_map(dct6, gear=4, speeds=1)
        for alignment in (float("nan"), 7.0):  # NaN is no longer "not given": None is
            with self.assertRaises(ValueError) as raised:
                syncopt.simulate(dct6, gear=4, alignment_rad=alignment)
            self.assertIn("alignment_rad", str(raised.exception))
        self.assertEqual(syncopt.simulate(dct6, gear=4, alignment_rad=None)["total_time_s"],
                         syncopt.simulate(dct6, gear=4)["total_time_s"])


class PythonConventions(unittest.TestCase):
    """Issue 26 (part): paths as os.PathLike, gear=None for the case's default."""

    def test_a_pathlib_path_is_taken_wherever_a_path_goes(self):
        import pathlib
        case = pathlib.Path(CASES) / "paper_4th_gear.toml"
        self.assertEqual(syncopt.simulate(syncopt.load_case(case))["total_time_s"],
                         syncopt.simulate(syncopt.load_case(str(case)))["total_time_s"])
        self.assertEqual(len(syncopt.simulate_batch(case, variants=[{}])), 1)
        manifest = pathlib.Path(Calibration.MANIFEST)
        self.assertEqual(syncopt.validate(manifest, case=case)["traces"], syncopt.validate(str(manifest))["traces"])

    def test_gear_none_is_the_default_gear_and_zero_is_refused(self):
        dct6 = syncopt.load_case(os.path.join(CASES, "dct6.toml"))
        self.assertEqual(syncopt.simulate(dct6, gear=None)["gear"], dct6.default_gear)
        self.assertEqual(len(syncopt.check(dct6, gear=None)), len(dct6.gears))
        with self.assertRaises(ValueError) as raised:
            syncopt.simulate(dct6, gear=0)
        self.assertIn("gears are numbered from 1 (None: the case's default gear)", str(raised.exception))


class Calibration(unittest.TestCase):
    """Issue 25: syncopt.calibrate and syncopt.validate give the CLI's results."""

    MANIFEST = os.path.join(os.path.dirname(CASES), "tests", "data", "calibration", "manifest.toml")
    FIT = ["cone.friction_dynamic", "actuator.apply_orifice_diameter_mm", "actuator.solenoid_delay_ms"]

    def test_calibrate_equals_the_clis_fit(self):
        fit = syncopt.calibrate(self.MANIFEST, self.FIT, threads=1)
        args = ["calibrate", "--traces", self.MANIFEST, "--threads", "1"]
        for key in self.FIT:
            args += ["--fit", key]
        cli = cli_json(*args)
        for key in ("status", "iterations", "simulations", "cost", "values", "correlation", "warnings", "overrides", "traces"):
            self.assertEqual(fit[key], cli[key], key)
        self.assertAlmostEqual(fit["values"][0]["value"], 0.092, delta=3 * fit["values"][0]["standard_error"])

    def test_validate_equals_the_clis_verdict(self):
        verdict = syncopt.validate(self.MANIFEST)
        cli = subprocess.run([CLI, "validate", "--traces", self.MANIFEST, "--json"], capture_output=True, text=True)
        self.assertEqual(cli.returncode, 1)  # the bundled case is outside the example's tolerances
        self.assertEqual(verdict["within_tolerance"], False)
        self.assertEqual(verdict["traces"], json.loads(cli.stdout)["traces"])

    def test_the_docstrings_examples_run(self):
        import doctest
        import inspect
        here = os.getcwd()
        os.chdir(os.path.dirname(CASES))  # the examples name paths from the repository's root
        try:
            for function in (syncopt.calibrate, syncopt.validate, syncopt.duty, syncopt.check_transmission, syncopt.optimise_transmission):
                self.assertIn("Parameters\n----------", inspect.getdoc(function))
                finder = doctest.DocTestFinder()
                runner = doctest.DocTestRunner(verbose=False)
                for test in finder.find(function, globs={"syncopt": syncopt}):
                    runner.run(test)
                self.assertEqual(runner.failures, 0, function.__name__)
                self.assertGreater(runner.tries, 0, function.__name__)
        finally:
            os.chdir(here)

    def test_bad_arguments_raise(self):
        with self.assertRaises(ValueError):
            syncopt.calibrate(self.MANIFEST, ["cone.friction"])
        with self.assertRaises(ValueError):
            syncopt.calibrate(self.MANIFEST, self.FIT, loss="l1")
        with self.assertRaises(ValueError):
            syncopt.calibrate(self.MANIFEST, self.FIT, loss_scale=float("nan"))
        with self.assertRaises(syncopt.CaseError):
            syncopt.validate(os.path.join(CASES, "absent_manifest.toml"))


class Optimisation(unittest.TestCase):
    def test_optimise_equals_the_clis_optimum(self):
        args = dict(gear=4, solver="nlopt", max_evaluations=40)
        seen = []
        gears = syncopt.optimise(syncopt.load_case(), progress=lambda done, total: seen.append((done, total)), **args)
        self.assertEqual(seen[-1][0], seen[-1][1])  # the end: every evaluation run, of as many
        self.assertLessEqual(seen[0][0], seen[0][1])
        cli = cli_json("optimise", "--gear", "4", "--solver", "nlopt", "--max-evaluations", "40")["gears"]
        self.assertEqual(len(gears), 1)
        for key in ("design", "objective_s", "baseline_objective_s", "margins", "active_constraints", "manufacturable", "status"):
            self.assertEqual(gears[0][key], cli[0][key], key)
        self.assertLess(gears[0]["objective_s"], gears[0]["baseline_objective_s"])

    def test_bad_options_raise(self):
        with self.assertRaises(ValueError):
            syncopt.optimise(syncopt.load_case(), solver="simplex")
        with self.assertRaises(ValueError) as raised:  # the CLI's range, --max-evaluations 10-100000
            syncopt.optimise(syncopt.load_case(), max_evaluations=9)
        self.assertIn("max_evaluations 9 is outside [10, 100000]", str(raised.exception))
        with self.assertRaises(ValueError):
            syncopt.optimise(syncopt.load_case(), algorithm="nelder-mead")
        with self.assertRaises(ValueError) as raised:
            syncopt.optimise(syncopt.load_case(), objective="fastest")
        self.assertIn("objective 'fastest': not one of 'design', 'mean', 'worst'", str(raised.exception))


class Reliability(unittest.TestCase):
    """Issue 20: no Python object of ours exists uninitialised, one thread cap, Ctrl-C answered."""

    def test_an_empty_case_set_cannot_be_made(self):
        with self.assertRaises(TypeError) as raised:  # before: SIGBUS or SIGSEGV on use
            syncopt._syncopt.CaseSet.__new__(syncopt._syncopt.CaseSet)
        self.assertIn("syncopt.load_case", str(raised.exception))
        self.assertEqual(syncopt.load_case().default_gear, 4)  # the module still makes them

    def test_membership_and_sweeps_values_as_the_cli_takes_them(self):
        """Issue 36 item 13: 'key' in case raised; sweep took a str, repeats and 1,001 values."""
        case = syncopt.load_case()
        self.assertIn("cone.angle_deg", case)
        self.assertNotIn("cone.angle", case)
        self.assertNotIn(5, case)
        with self.assertRaises(TypeError):
            syncopt.sweep(case, "cone.angle_deg", "678")  # before: 6, 7 and 8
        with self.assertRaises(ValueError) as repeated:
            syncopt.sweep(case, "cone.angle_deg", [7, 8, 7])
        self.assertIn("values: value 3 ('7') repeats value 1", str(repeated.exception))
        with self.assertRaises(ValueError) as many:
            syncopt.sweep(case, "cone.angle_deg", [6 + i * 1e-3 for i in range(1001)])
        self.assertIn("accepted at most 1000", str(many.exception))

    def test_threads_have_the_clis_cap(self):
        for threads in (-1, 257, 2000):  # before: 2000 threads killed the interpreter
            with self.assertRaises(ValueError) as raised:
                syncopt.simulate_batch(variants=[{}], threads=threads)
            self.assertIn("outside [0, 256]", str(raised.exception))

    def test_a_batch_answers_an_interrupt_within_two_seconds_and_leaves_no_thread(self):
        import signal
        import threading
        import time
        variants = [{"cone.angle_deg": 6 + 1e-4 * i} for i in range(20000)]
        for call in (lambda: syncopt.simulate_batch(variants=variants, threads=2),
                     # a sweep takes at most 1,000 values (as --values): each made slow by a small step instead
                     lambda: syncopt.sweep(syncopt.load_case().with_overrides({"solver.max_step_ms": 0.01}), "cone.angle_deg",
                                           [6 + 1e-3 * i for i in range(1000)], threads=2)):
            threads_before = threading.active_count()
            raised_at = []
            timer = threading.Timer(0.5, lambda: (raised_at.append(time.monotonic()), signal.raise_signal(signal.SIGINT)))
            timer.start()
            try:
                with self.assertRaises(KeyboardInterrupt):
                    call()
            finally:
                timer.cancel()
            # Not a timing of speed: a KeyboardInterrupt raised only after the batch returned (the
            # code before) would come after all 20,000 engagements, some 15 s on two cores.
            self.assertLess(time.monotonic() - raised_at[0], 2)
            timer.join()
            self.assertEqual(threading.active_count(), threads_before)  # the workers are joined
            self.assertEqual(len(syncopt.simulate_batch(variants=variants[:3])), 3)  # and the module works on

    def test_wrong_types_and_odd_numbers_have_clear_errors(self):
        case = syncopt.load_case()
        with self.assertRaises(TypeError) as raised:  # before: RuntimeError "Unable to cast"
            syncopt.simulate(case, alignment_rad="0.01")
        self.assertIn("alignment_rad must be a number", str(raised.exception))
        with self.assertRaises(TypeError) as raised:
            syncopt.load_case(overrides={4: 7.0})
        self.assertIn("override's key must be a str", str(raised.exception))
        with self.assertRaises(ValueError) as raised:  # before: the path was cut at the NUL
            syncopt.load_case(os.path.join(CASES, "dct6.toml") + "\0.txt")
        self.assertIn("NUL", str(raised.exception))
        # A subnormal is a finite number, judged by the range (before: "not a finite number").
        self.assertEqual(syncopt.simulate(case, alignment_rad=1e-320)["outcome"], "engaged")

    def test_optimise_answers_an_interrupt(self):
        import signal
        import threading
        import time
        dct6 = syncopt.load_case(os.path.join(CASES, "dct6.toml"))
        timer = threading.Timer(0.5, lambda: signal.raise_signal(signal.SIGINT))
        start = time.monotonic()
        timer.start()
        with self.assertRaises(KeyboardInterrupt):  # before: only after the whole run, ~9 s
            syncopt.optimise(dct6, gear=4, objective="mean", solver="both", threads=1)
        self.assertLess(time.monotonic() - start, 8)



class PythonApi(unittest.TestCase):
    """Issue 26: the conventions of scientific Python, every call against the CLI."""

    ROOT = os.path.dirname(CASES)

    def test_every_public_name_documents_itself_and_its_examples_run(self):
        import doctest
        import inspect
        for name in syncopt.__all__:
            thing = getattr(syncopt, name)
            if name.startswith("__") or not (inspect.isfunction(thing) or inspect.isclass(thing)):
                continue
            doc = inspect.getdoc(thing) or ""
            self.assertIn("Examples\n--------", doc, name)
            if inspect.isfunction(thing) and inspect.signature(thing).parameters:
                self.assertIn("Parameters\n----------", doc, name)
                self.assertIn("Returns\n-------", doc, name)
        here = os.getcwd()
        os.chdir(self.ROOT)  # the examples name paths from the repository's root
        try:
            result = doctest.testmod(syncopt, extraglobs={"syncopt": syncopt}, optionflags=doctest.ELLIPSIS, verbose=False)
        finally:
            os.chdir(here)
        self.assertEqual(result.failed, 0)
        self.assertGreater(result.attempted, 30)

    def test_every_readme_python_snippet_runs(self):
        """Issue 36 item 13: the README's calibrate example read ``fit.values``, the Mapping method."""
        with open(os.path.join(self.ROOT, "README.md"), encoding="utf-8") as f:
            readme = f.read()
        snippets = []
        at = 0
        while True:
            start = readme.find("```python\n", at)
            if start < 0:
                break
            end = readme.find("\n```", start + 10)
            snippets.append(readme[start + 10:end + 1])
            at = end + 4
        self.assertGreater(len(snippets), 0)
        here = os.getcwd()
        os.chdir(self.ROOT)  # the snippets name paths from the repository's root
        try:
            for code in snippets:
                import contextlib
                import io
                with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
                    exec(compile(code, "README.md", "exec"), {"__name__": "readme"})
        finally:
            os.chdir(here)

    def test_the_notebook_style_tour_runs(self):
        tour = os.path.join(self.ROOT, "python", "examples", "tour.py")
        env = dict(os.environ, MPLBACKEND="Agg")
        run = subprocess.run([sys.executable, tour], capture_output=True, text=True, cwd=self.ROOT, env=env, timeout=300)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("default case: engaged in 118.85 ms", run.stdout)
        self.assertIn("fastest angle of the sweep: 6 deg", run.stdout)

    def test_a_case_derives_writes_and_reads_its_values(self):
        case = syncopt.load_case(os.path.join(CASES, "dct6.toml"), {"gears.3.cone.angle_deg": 8.5})
        derived = case.with_overrides({"cone.angle_deg": 7.25})
        self.assertEqual(case.overrides, {"gears.3.cone.angle_deg": 8.5})  # unchanged
        self.assertEqual(derived["cone.angle_deg"], 7.25)
        both = cli_json("--case", os.path.join(CASES, "dct6.toml"), "--set", "gears.3.cone.angle_deg=8.5", "--set",
                        "cone.angle_deg=7.25", "case", "check")["gears"]
        self.assertEqual(derived["gears.3.cone.angle_deg"], both[2]["cone"]["angle_deg"])  # a gear's own key, as the CLI
        self.assertEqual(derived["gears.4.cone.angle_deg"], both[3]["cone"]["angle_deg"])
        self.assertEqual(case["gears.3.cone.angle_deg"], 8.5)
        self.assertEqual(case["gears.3.cone.angle_deg"],
                         cli_json("--case", os.path.join(CASES, "dct6.toml"), "--set", "gears.3.cone.angle_deg=8.5", "case",
                                  "check")["gears"][2]["cone"]["angle_deg"])
        with self.assertRaises(KeyError):
            case["cone.angel_deg"]
        with self.assertRaises(KeyError):
            case["gears.9.cone.angle_deg"]
        # to_toml loads back to the same resolved gear.
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "gear3.toml")
            with open(path, "w") as f:
                f.write(case.to_toml(gear=3))
            back = syncopt.load_case(path)
            self.assertEqual(back["cone.angle_deg"], 8.5)
            self.assertEqual(syncopt.simulate(back).total_time_s, syncopt.simulate(case, gear=3).total_time_s)
        self.assertIn("overrides={'gears.3.cone.angle_deg': 8.5}", repr(case))

    def test_results_are_mappings_with_attributes_and_the_clis_provenance(self):
        result = syncopt.simulate(syncopt.load_case(), trace=True)
        cli = cli_json("simulate")
        self.assertEqual(result.total_time_s, result["total_time_s"])
        self.assertEqual(result.provenance["case_sha256"], cli["provenance"]["case_sha256"])
        self.assertEqual(set(result.to_dict()) - {"trace"}, set(cli))  # the CLI's fields, and the trace
        self.assertIsInstance(result.trace["phase"], numpy.ndarray)
        self.assertEqual(result.trace["phase"][0], "pressure_build_up")
        self.assertEqual(result.trace["phase"].shape, result.trace["time_s"].shape)
        with self.assertRaises(AttributeError):
            result.total_time = 1
        with self.assertRaises(AttributeError) as raised:
            result.totl_time_s
        self.assertIn("total_time_s", str(raised.exception))
        with self.assertRaises(AttributeError):
            syncopt.simulate(syncopt.load_case()).trace  # simulated without it
        import copy
        import pickle
        for again in (copy.deepcopy(result), pickle.loads(pickle.dumps(result))):  # before: RecursionError
            self.assertIsInstance(again, syncopt.Engagement)
            self.assertEqual(again.total_time_s, result.total_time_s)
            self.assertTrue(numpy.array_equal(again.trace["time_s"], result.trace["time_s"]))
        try:
            import pandas  # noqa: F401
        except ImportError:
            with self.assertRaises(ImportError):
                result.to_dataframe()
        else:
            self.assertEqual(len(result.to_dataframe()), len(result.trace["time_s"]))

    def test_sweep_equals_the_clis(self):
        sweep = syncopt.sweep(syncopt.load_case(), "cone.angle_deg", [6, 7.5, 9], threads=2)
        cli = cli_json("sweep", "--param", "cone.angle_deg", "--values", "6,7.5,9")
        self.assertEqual(sweep.points, cli["points"])
        self.assertEqual(sweep.provenance["case_sha256"], cli["provenance"]["case_sha256"])
        self.assertEqual(list(sweep.columns["value"]), [6.0, 7.5, 9.0])
        self.assertEqual(list(sweep.columns["total_time_s"]), [p["total_time_s"] for p in cli["points"]])
        dct6 = os.path.join(CASES, "dct6.toml")
        by_path = syncopt.sweep(dct6, "cone.angle_deg", [7], gear=3)
        self.assertEqual(by_path.points, cli_json("--case", dct6, "sweep", "--param", "cone.angle_deg", "--values", "7", "--gear",
                                                  "3")["points"])

    def test_errors_name_the_dict_entry_and_the_batch_index_once(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        with self.assertRaises(syncopt.CaseError) as raised:
            syncopt.simulate_batch(dct6, variants=[{}, {"cone.angle_deg": 70}])
        error = raised.exception
        self.assertEqual(error.index, 1)
        # before: "--set #1 'cone.angle_deg=70': ..." six times (once per gear), without the index
        self.assertEqual(str(error).count("\n"), 0, str(error))
        self.assertTrue(str(error).startswith("variants[1], overrides['cone.angle_deg'] = 70: cone.angle_deg: value 70 deg"), str(error))
        with self.assertRaises(syncopt.CaseError) as raised:
            syncopt.sweep(None, "cone.angle_deg", [7, 8, "x"])
        self.assertEqual(raised.exception.index, 2)
        with self.assertRaises(syncopt.CaseError) as raised:
            syncopt.load_case(overrides={"cone.angle_deg": 70})
        self.assertIsNone(raised.exception.index)
        self.assertNotIn("--set", str(raised.exception))
        with self.assertRaises(TypeError):
            syncopt.simulate_batch(variants=[7.0])
        with self.assertRaises(TypeError):
            syncopt.simulate(42)  # neither a Case nor a path: said as a TypeError
        with self.assertRaises(TypeError):
            syncopt.calibrate(Calibration.MANIFEST, "cone.friction_dynamic")

    def test_progress_reaches_a_callback_a_tqdm_bar_or_stderr(self):
        variants = [{"cone.angle_deg": 6 + 0.01 * i} for i in range(300)]
        seen = []
        rows = syncopt.simulate_batch(variants=variants, threads=2, progress=lambda done, total: seen.append((done, total)))
        self.assertEqual(len(rows), 300)
        self.assertEqual(seen[-1], (300, 300))
        self.assertEqual(seen, sorted(seen))  # never backwards
        # A callback that raises stops the work, and its exception is the caller's.
        def stop(done, total):
            if done > 0:
                raise RuntimeError("enough")
        with self.assertRaises(RuntimeError):
            syncopt.simulate_batch(variants=variants * 20, threads=2, progress=stop)
        # progress=True: tqdm when importable (a stand-in here), else a line on stderr.
        import io
        import types
        from contextlib import redirect_stderr
        bars = []

        class FakeTqdm:
            def __init__(self, **kwargs):
                self.kwargs, self.n, self.total, self.closed = kwargs, 0, None, False
                bars.append(self)

            def refresh(self):
                pass

            def close(self):
                self.closed = True

        fake = types.ModuleType("tqdm.auto")
        fake.tqdm = FakeTqdm
        saved = {name: sys.modules.get(name) for name in ("tqdm", "tqdm.auto")}
        sys.modules["tqdm"], sys.modules["tqdm.auto"] = types.ModuleType("tqdm"), fake
        try:
            syncopt.sweep(None, "cone.angle_deg", [6, 7, 8], progress=True)
        finally:
            for name, module in saved.items():
                if module is None:
                    sys.modules.pop(name, None)
                else:
                    sys.modules[name] = module
        self.assertEqual((bars[0].n, bars[0].total, bars[0].closed, bars[0].kwargs["desc"]), (3, 3, True, "sweep"))
        sys.modules["tqdm.auto"] = None  # importing it fails: the plain line
        try:
            err = io.StringIO()
            with redirect_stderr(err):
                syncopt.simulate_batch(variants=variants[:5], progress=True)
        finally:
            sys.modules.pop("tqdm.auto", None)
        self.assertIn("simulate_batch: 5 of 5\n", err.getvalue())
        with self.assertRaises(TypeError):
            syncopt.simulate_batch(variants=variants[:1], progress="yes")

    def test_sensitivity_and_window_equal_the_clis(self):
        case = syncopt.load_case()
        self.assertEqual(syncopt.sensitivity(case, alignments=2, threads=2),
                         cli_json("sensitivity", "--alignments", "2")["gears"])
        windows = syncopt.window(case, fine=21, coarse=5, search=False)
        self.assertEqual(windows, cli_json("window", "--fine", "21", "--coarse", "5", "--no-search")["windows"])
        with self.assertRaises(ValueError):
            syncopt.window(case, vars=("cone.angle_deg", "cone.angle_deg"))
        with self.assertRaises(ValueError):
            syncopt.window(case, fine=4)
        with self.assertRaises(ValueError):
            syncopt.sensitivity(case, relative_step=float("nan"))
        with self.assertRaises(ValueError):
            syncopt.sensitivity(case, objective="fastest")

    def test_prices_and_compare_equal_the_clis(self):
        case = syncopt.load_case()
        got = syncopt.prices(case, max_evaluations=10, threads=1).to_dict()
        cli = cli_json("prices", "--max-evaluations", "10", "--threads", "1")
        self.assertEqual(got["gears"], cli["gears"])
        with self.assertRaisesRegex(ValueError, "objective: worst is not priced"):
            syncopt.prices(case, objective="worst")
        b = case.with_overrides({"cone.angle_deg": 7.5})
        compared = syncopt.compare(case, b, oil_temps_c=[40]).to_dict()
        self.assertEqual([c["key"] for c in compared["gears"][0]["changed"]], ["cone.angle_deg"])
        with tempfile.TemporaryDirectory() as d:
            b_path = os.path.join(d, "b.toml")
            with open(b_path, "w") as f:
                f.write(b.to_toml())
            self.assertEqual(compared["gears"], cli_json("check", "--compare", case.source, b_path, "--oil-temp", "40")["gears"])
        with self.assertRaisesRegex(ValueError, "oil_temps_c: .*outside"):
            syncopt.compare(case, b, oil_temps_c=[400])

    def test_assumptions_equals_the_clis(self):
        case = syncopt.load_case(overrides={"oil.temperature_c": 60})
        got = syncopt.assumptions(case, range_pct=10, ranges={"actuator.supply_pressure_bar": (18, 21)}, threads=1).to_dict()
        cli = cli_json("assumptions", "--set", "oil.temperature_c=60", "--range-pct", "10", "--range", "actuator.supply_pressure_bar=18:21",
                       "--threads", "1")
        for key in ("assumptions", "skipped", "check_reruns", "relative_range"):
            self.assertEqual(got[key], cli[key], key)
        with self.assertRaisesRegex(ValueError, "range_pct: 95 is outside"):
            syncopt.assumptions(case, range_pct=95)
        with self.assertRaises(TypeError):
            syncopt.assumptions(case, ranges={"actuator.supply_pressure_bar": 18})

    def test_pareto_equals_the_clis(self):
        front = syncopt.pareto(syncopt.load_case(), "cone_diameter", points=3, max_evaluations=40, threads=2)
        cli = cli_json("pareto", "--versus", "cone_diameter", "--points", "3", "--max-evaluations", "40")
        for key in ("front", "trade_off", "knee", "baseline", "solves", "dropped", "gear", "versus", "objective", "case"):
            self.assertEqual(front[key], cli[key], key)
        self.assertEqual(front.provenance["case_sha256"], cli["provenance"]["case_sha256"])
        with self.assertRaises(ValueError):
            syncopt.pareto(syncopt.load_case(), "mass")
        with self.assertRaises(ValueError):
            syncopt.pareto(syncopt.load_case(), "peak_force", points=1)

    def test_study_equals_the_clis_rows_and_summary(self):
        import tempfile
        vary = ["cone.friction_dynamic=normal:0.005", "cone.angle_deg=uniform:6.5:7.5"]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "cli")
            args = ["study", "--samples", "64", "--seed", "5", "--sampling", "lhs", "--margins", "--out", out]
            for v in vary:
                args += ["--vary", v]
            cli = cli_json(*args)
            mine = syncopt.study(syncopt.load_case(), vary, samples=64, seed=5, sampling="lhs", margins=True, threads=2,
                                 out_dir=os.path.join(tmp, "py"))
            with open(os.path.join(out, "study.csv")) as a, open(os.path.join(tmp, "py", "study.csv")) as b:
                self.assertEqual(a.read(), b.read())  # every row, byte for byte
            for key in ("gear", "samples", "seed", "sampling", "keys", "alignment", "feasible", "outcomes", "engaged", "total_time_s",
                        "influences", "margins", "case"):
                self.assertEqual(mine[key], cli[key], key)
        self.assertEqual(len(mine.rows["outcome"]), 64)
        self.assertIsInstance(mine.rows["total_time_s"], numpy.ndarray)
        self.assertEqual(mine.rows["outcome"].dtype.kind, "U")
        with self.assertRaises(ValueError):
            syncopt.study(syncopt.load_case(), ["cone.angle_deg=normal"], samples=10)
        with self.assertRaises(ValueError):
            syncopt.study(syncopt.load_case(), vary, samples=0)
        with self.assertRaises(ValueError):
            syncopt.study(syncopt.load_case(), vary, sampling="sobol")

    def test_whole_number_arguments_numpy_scalars_and_temperature_lists_as_the_cli_takes_them(self):
        """Issue 36 item 13: pybind's "incompatible function arguments" for samples=-1, seed=-1 and
        threads=1.5; numpy.int64 refused where numpy.float64 is taken; whatif took [0.0, -0.0]
        and 1,001 temperatures, which --oil-temp refuses."""
        case = syncopt.load_case()
        vary = ["cone.angle_deg=normal:0.1"]
        for kwargs, error, words in (({"samples": -1}, ValueError, "samples -1 is outside [1, 1000000000]"),
                                     ({"seed": -1}, ValueError, "seed -1 is outside [0, "),
                                     ({"threads": 1.5}, TypeError, "threads must be a whole number (int), not float 1.5"),
                                     ({"samples": True}, TypeError, "samples must be a whole number")):
            with self.assertRaises(error) as raised:
                syncopt.study(case, vary, **kwargs)
            self.assertIn(words, str(raised.exception))
        with self.assertRaises(TypeError) as raised:
            syncopt.simulate(case, gear=4.0)
        self.assertIn("gear must be a whole number", str(raised.exception))
        self.assertEqual(syncopt.simulate(case, gear=numpy.int64(4)).outcome, "engaged")
        self.assertEqual(syncopt.load_case(overrides={"cone.angle_deg": numpy.int64(8)})["cone.angle_deg"], 8.0)
        self.assertEqual(syncopt.load_case(overrides={"cone.angle_deg": numpy.float32(7.5)})["cone.angle_deg"], 7.5)
        self.assertEqual(syncopt.load_case(overrides={"cone.count": numpy.int32(2)})["cone.count"], 2)
        with self.assertRaises(ValueError) as raised:
            syncopt.whatif(case, [0.0, -0.0])
        self.assertIn("oil_temps_c: element 2 ('-0') repeats element 1 ('0')", str(raised.exception))
        with self.assertRaises(ValueError) as raised:
            syncopt.whatif(case, [-40 + 0.1 * i for i in range(1001)])
        self.assertIn("a list of 1001 values; accepted at most 1000", str(raised.exception))

    def test_a_case_pickles_and_copies_and_an_empty_one_says_so(self):
        """Issue 36 item 13: a Case could not be pickled or deep-copied; Case.__new__(Case) gave an
        object whose first use raised AttributeError."""
        import copy
        import pickle
        case = syncopt.load_case(os.path.join(CASES, "dct6.toml"), {"gears.3.cone.angle_deg": 7.25})
        for made in (pickle.loads(pickle.dumps(case)), copy.deepcopy(case), copy.copy(case)):
            self.assertEqual(made["gears.3.cone.angle_deg"], 7.25)
            self.assertEqual(made.provenance["case_sha256"], case.provenance["case_sha256"])
            self.assertEqual(made.overrides, case.overrides)
        deep = copy.deepcopy(case)
        deep.overrides["x"] = 1
        self.assertNotIn("x", case.overrides)
        with self.assertRaises(TypeError) as raised:
            syncopt.Case.__new__(syncopt.Case).gears
        self.assertIn("not made by syncopt.load_case", str(raised.exception))

    def test_a_report_a_mean_sensitivity_and_a_long_validation_answer_an_interrupt_within_two_seconds(self):
        """Issue 36 item 13: Ctrl-C waited 43 s in report, 7.8 s in sensitivity(objective="mean")
        and 16 s in validate of a 100,000-sample trace (their simulations ran on in the workers)."""
        import signal
        import tempfile
        import threading
        import time
        dct6 = syncopt.load_case(os.path.join(CASES, "dct6.toml"))
        with tempfile.TemporaryDirectory() as tmp:
            shipped = os.path.join(os.path.dirname(CASES), "tests", "data", "calibration")
            measured = numpy.genfromtxt(os.path.join(shipped, "example_trace.csv"), delimiter=",", names=True)
            t = numpy.linspace(measured["time_s"][0], measured["time_s"][-1], 100000)
            columns = [t] + [numpy.interp(t, measured["time_s"], measured[c]) for c in ("sleeve_position_m", "p1_pa", "slip_rad_s")]
            numpy.savetxt(os.path.join(tmp, "long.csv"), numpy.column_stack(columns), delimiter=",", fmt="%.9g",
                          header="time_s,sleeve_position_m,p1_pa,slip_rad_s", comments="")
            with open(os.path.join(shipped, "manifest.toml")) as src, open(os.path.join(tmp, "manifest.toml"), "w") as dst:
                dst.write(src.read().replace("example_trace.csv", "long.csv"))
            for name, call in (("report", lambda: syncopt.report(dct6, os.path.join(tmp, "r"))),
                               ("sensitivity", lambda: syncopt.sensitivity(dct6, gear=4, objective="mean")),
                               ("validate", lambda: syncopt.validate(os.path.join(tmp, "manifest.toml")))):
                raised_at = []
                timer = threading.Timer(1.0, lambda: (raised_at.append(time.monotonic()), signal.raise_signal(signal.SIGINT)))
                timer.start()
                try:
                    with self.assertRaises(KeyboardInterrupt, msg=name):
                        call()
                finally:
                    timer.cancel()
                timer.join()
                self.assertLess(time.monotonic() - raised_at[0], 2, name)
            self.assertFalse(os.path.exists(os.path.join(tmp, "r")), "an interrupted report leaves nothing")
        self.assertEqual(syncopt.simulate(syncopt.load_case()).outcome, "engaged")  # nothing stays abandoned

    def test_a_study_answers_an_interrupt_within_two_seconds(self):
        import signal
        import threading
        import time
        raised_at = []
        timer = threading.Timer(0.5, lambda: (raised_at.append(time.monotonic()), signal.raise_signal(signal.SIGINT)))
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                syncopt.study(syncopt.load_case(), ["cone.angle_deg=normal:0.1"], samples=100000, threads=2)
        finally:
            timer.cancel()  # a study that ended early must not leave the signal to a later test
        self.assertLess(time.monotonic() - raised_at[0], 2)
        timer.join()

    def test_report_writes_the_clis_result_set(self):
        import tempfile
        dct6 = os.path.join(CASES, "dct6.toml")
        with tempfile.TemporaryDirectory() as tmp:
            cli_dir, py_dir = os.path.join(tmp, "cli"), os.path.join(tmp, "py")
            subprocess.run([CLI, "--case", dct6, "check", "--gear", "2", "--out", cli_dir], check=True, capture_output=True)
            written = syncopt.report(syncopt.load_case(dct6), py_dir, gear=2)
            names = sorted(os.path.basename(p) for p in written)
            self.assertEqual(names, sorted(n for n in os.listdir(cli_dir) if not n.startswith(".")))
            for name in ("report.md", "check.json"):
                with open(os.path.join(cli_dir, name)) as a, open(os.path.join(py_dir, name)) as b:
                    mine, theirs = b.read(), a.read()
                if name == "check.json":
                    mine, theirs = json.loads(mine), json.loads(theirs)
                    mine.pop("provenance"), theirs.pop("provenance")
                    self.assertEqual(mine, theirs)
                else:  # every line is the CLI's but the provenance table's build, command line and date
                    run_rows = ("| syncopt |", "| command line |", "| date (UTC) |")
                    differ = [(x, y) for x, y in zip(theirs.splitlines(), mine.splitlines())
                              if x != y and not (x.startswith(run_rows) and y.startswith(run_rows))]
                    self.assertEqual(differ, [])
                    self.assertEqual(len(theirs.splitlines()), len(mine.splitlines()))
            again = syncopt.report(dct6, py_dir, gear=2)  # a notebook cell run twice: its own set replaced whole
            self.assertEqual(sorted(again), sorted(written))
            self.assertTrue(os.path.exists(os.path.join(py_dir, ".syncopt-result")))
            foreign = os.path.join(tmp, "foreign")
            os.makedirs(foreign)
            with open(os.path.join(foreign, "notes.txt"), "w") as f:
                f.write("mine")
            with self.assertRaisesRegex(ValueError, "out_dir .*did not write"):
                syncopt.report(dct6, foreign, gear=2)  # files syncopt did not write: refused before the work, nothing touched
            self.assertEqual(os.listdir(foreign), ["notes.txt"])

    def test_maps_equals_the_clis(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        mine = syncopt.maps(syncopt.load_case(dct6), gear=3)
        cli = cli_json("--case", dct6, "maps", "--gear", "3")
        for key in ("design", "gear", "pi_c_map", "pi_i_map", "case"):
            self.assertEqual(mine[key], cli[key], key)

    def test_duty_equals_the_clis_and_names_a_bad_threshold_by_its_keyword(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        cycle = os.path.join(CASES, "cycles", "example_cycle.csv")
        mine = syncopt.duty(syncopt.load_case(dct6), cycle)
        cli = cli_json("--case", dct6, "duty", "--cycle", cycle)
        for key in ("engagements", "gears", "distance_km", "driver_shifts", "rule", "case", "cycle"):
            self.assertEqual(mine[key], cli[key], key)
        with self.assertRaisesRegex(ValueError, "accelerating_m_s2"):
            syncopt.duty(syncopt.load_case(dct6), cycle, accelerating_m_s2=float("nan"))
        with self.assertRaises(syncopt.CaseError):
            syncopt.duty(syncopt.load_case(dct6), os.path.join(CASES, "dct6.toml"))

    def test_duty_and_check_transmission_take_counts_as_the_cli_does(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        counts = os.path.join(CASES, "cycles", "example_counts.csv")
        cycle = os.path.join(CASES, "cycles", "example_cycle.csv")
        mine = syncopt.duty(syncopt.load_case(dct6), counts=counts)
        cli = cli_json("--case", dct6, "duty", "--counts", counts)
        for key in ("engagements", "gears", "distance_km", "counts", "cycle", "rule", "notes"):
            self.assertEqual(mine[key], cli[key], key)
        self.assertIsNone(mine["cycle"])
        with self.assertRaisesRegex(ValueError, "not both"):
            syncopt.duty(syncopt.load_case(dct6), cycle, counts=counts)
        with self.assertRaisesRegex(ValueError, "engagement counts"):
            syncopt.duty(syncopt.load_case(dct6))
        checked = syncopt.check_transmission(syncopt.load_case(dct6), counts=counts, threads=2)
        cli = cli_json("--case", dct6, "check", "--transmission", "--counts", counts)
        for key in ("feasible", "mean_time_ms", "sides", "counts"):
            self.assertEqual(checked[key], cli[key], key)

    def test_life_equals_the_clis(self):
        lined = os.path.join(CASES, "dct6_lined.toml")
        cycle = os.path.join(CASES, "cycles", "example_cycle.csv")
        mine = syncopt.life(syncopt.load_case(lined), cycle)
        cli = cli_json("--case", lined, "life", "--cycle", cycle)
        for key in ("gears", "distance_km", "first_worn_gear", "every_lined_gear_outlives", "cycle"):
            self.assertEqual(mine[key], cli[key], key)
        worn = mine.gears[0]["cone_lock_end_of_life"]  # no rise given: the worn cone releases as the new
        self.assertTrue(worn["satisfied"])
        self.assertAlmostEqual(worn["limit"], 0.95)
        shorter = syncopt.life(syncopt.load_case(lined), cycle, km=100000)
        self.assertTrue(shorter.every_lined_gear_outlives)
        with self.assertRaisesRegex(ValueError, "distance_km"):
            syncopt.life(syncopt.load_case(lined), cycle, km=float("nan"))
        with self.assertRaisesRegex(ValueError, "no \\[lining\\]"):
            syncopt.life(syncopt.load_case(os.path.join(CASES, "dct6.toml")), cycle)

    def test_a_checks_margins_rows_and_html_are_its_json(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        gear = syncopt.check(dct6, gear=4, oil_temps_c=[40])[0]
        cli = cli_json("--case", dct6, "check", "--gear", "4", "--oil-temp", "40")["gears"][0]
        self.assertEqual(gear.margins, {c["name"]: c["margin"] for c in cli["constraints"]})
        self.assertAlmostEqual(gear.margins["blocking"], 0.166, places=3)
        rows = gear.rows()
        self.assertEqual([r["name"] for r in rows], [c["name"] for c in cli["constraints"]])
        thermal = next(r for r in rows if r["name"] == "thermal")
        self.assertEqual(thermal["worst_engine_speed_rpm"], 4000.0)
        html = gear._repr_html_()
        self.assertIn("gear 4: feasible", html)
        self.assertIn("<td>blocking</td>", html)
        self.assertEqual(html.count("<tr>"), len(rows) + 1)
        self.assertIsNone(syncopt.simulate(dct6)._repr_html_())
        with self.assertRaises(TypeError):
            syncopt.simulate(dct6).rows()
        try:
            import pandas  # noqa: F401
        except ImportError:
            with self.assertRaisesRegex(ImportError, "rows\\(\\) gives the same table"):
                gear.to_dataframe()
        else:
            self.assertEqual(list(gear.to_dataframe()["name"]), [r["name"] for r in rows])

    def test_check_asks_its_fixes_for_a_margin_and_tolerances_as_the_cli_does(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        case = syncopt.load_case(dct6, {"gears.4.chamfer.angle_deg": 55})
        gear = syncopt.check(case, gear=4, fix_margin_pct=2, tolerances={"chamfer.angle_deg": 0.25})[0]
        cli = cli_json("--case", dct6, "--set", "gears.4.chamfer.angle_deg=55", "check", "--gear", "4", "--fix-margin", "2",
                       "--tolerance", "chamfer.angle_deg=+-0.25")["gears"][0]
        self.assertEqual(gear.to_dict()["fixes"], cli["fixes"])
        nearest = cli["fixes"][0]
        self.assertEqual(nearest["asked"]["margin_pct"], 2)
        self.assertGreaterEqual(nearest["smallest_condition"]["margin"], 0.02)
        with self.assertRaisesRegex(ValueError, "^tolerances: 'chamfer.angle' is not a design variable"):
            syncopt.check(case, gear=4, tolerances={"chamfer.angle": 0.25})
        with self.assertRaisesRegex(ValueError, "^fix_margin_pct: 60 is outside \\[0, 50\\] %"):
            syncopt.check(case, gear=4, fix_margin_pct=60)

    def test_checks_workbook_and_csv_tables_hold_the_jsons_numbers(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        with tempfile.TemporaryDirectory() as tmp:
            book, out = os.path.join(tmp, "check.xlsx"), os.path.join(tmp, "report")
            subprocess.run([CLI, "--case", dct6, "--set", "gears.4.chamfer.angle_deg=55", "check", "--gear", "4", "--xlsx", book,
                            "--out", out, "--quiet"], check=True, stdout=subprocess.DEVNULL)
            with open(os.path.join(out, "check.json")) as f:
                data = json.load(f)
            sheets = read_xlsx(book)
            self.assertEqual(list(sheets), ["summary", "margins", "fixes", "inputs", "provenance"])
            gear = data["gears"][0]
            summary = sheets["summary"]
            self.assertEqual([c[0] for c in summary[0][:3]], ["gear", "verdict", "engagement time [ms]"])
            self.assertEqual(summary[1][1], ("INFEASIBLE", "F4B6B6"), "the verdict coloured as the report's")
            self.assertAlmostEqual(summary[1][2][0], gear["engagement_time_s"] * 1e3, places=9)
            margins = {row[1][0]: row for row in sheets["margins"][1:]}
            for c in gear["constraints"]:
                self.assertAlmostEqual(margins[c["name"]][2][0], c["margin"] * 100, places=9, msg=c["name"])
                self.assertEqual(margins[c["name"]][2][1], "F4B6B6" if c["margin"] < 0 else ("F8E1A0" if c["margin"] < 0.1 else "BFE5BF"))
            nearest = gear["fixes"][0]
            fix_rows = [row for row in sheets["fixes"][1:] if row[1][0] == 1.0]
            self.assertEqual([(r[3][0], r[5][0]) for r in fix_rows], [(ch["key"], ch["to"]) for ch in nearest["changes"]])
            inputs = {row[1][0]: row[2][0] for row in sheets["inputs"][1:]}
            self.assertEqual(inputs["chamfer.angle_deg"], 55.0)
            self.assertEqual(inputs["cone.angle_deg"], 7.0)
            # The same tables as CSV beside the report, numbers at full precision.
            import csv
            with open(os.path.join(out, "check_margins.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([float(r["margin_pct"]) for r in rows], [c["margin"] * 100 for c in gear["constraints"]])
            swept = os.path.join(tmp, "sweep.xlsx")
            sweep_json = json.loads(subprocess.run([CLI, "--case", dct6, "sweep", "--gear", "4", "--param", "cone.angle_deg", "--values", "5,7,9",
                                                    "--xlsx", swept, "--json", "--quiet"], check=True, capture_output=True, text=True).stdout)
            rows = read_xlsx(swept)["sweep"]
            self.assertEqual(rows[0][0][0], "cone.angle_deg")
            self.assertEqual([r[0][0] for r in rows[1:]], [5.0, 7.0, 9.0])
            for row, point in zip(rows[1:], sweep_json["points"]):
                self.assertEqual(row[1][0], point["outcome"])
                if point["total_time_s"] is not None:
                    self.assertAlmostEqual(row[3][0], point["total_time_s"] * 1e3, places=9)
            bad = subprocess.run([CLI, "--case", dct6, "check", "--gear", "4", "--xlsx", tmp], capture_output=True, text=True)
            self.assertEqual(bad.returncode, 2)
            self.assertIn("--xlsx: " + tmp + " is a directory", bad.stderr)

    def test_rows_tabulates_a_list_of_results(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        gears = syncopt.check(dct6, oil_temps_c=[40])
        table = syncopt.rows(gears)
        self.assertEqual(len(table), sum(len(g["constraints"]) for g in gears))
        self.assertEqual({r["gear"] for r in table}, {1, 2, 3, 4, 5, 6})
        blocking4 = next(r for r in table if r["gear"] == 4 and r["name"] == "blocking")
        self.assertEqual(blocking4["margin"], gears[3].margins["blocking"])
        points = syncopt.drag_map(dct6, gear=4, speeds=5)
        mapped = syncopt.rows(points)
        self.assertEqual(len(mapped), len(points))
        self.assertEqual([r["t_d_nm"] for r in mapped], [p["t_d_nm"] for p in points])
        self.assertEqual(mapped[0]["breakdown_clutch"], points[0]["breakdown"]["clutch"], "a nested mapping flattened")
        optimised = syncopt.rows(syncopt.optimise(dct6, gear=6, max_evaluations=20))
        self.assertEqual(len(optimised), 1)
        self.assertIn("design_cone_angle_deg", optimised[0])
        self.assertNotIn("provenance", optimised[0])
        with self.assertRaisesRegex(TypeError, "rows\\(\\) takes syncopt results, not dict"):
            syncopt.rows([{"a": 1}])

    def test_plot_helpers_draw_the_results_own_numbers(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        try:
            import matplotlib
        except ImportError:
            import syncopt.plot
            with self.assertRaisesRegex(ImportError, "syncopt.plot needs matplotlib"):
                syncopt.plot.sweep(syncopt.sweep(dct6, "cone.angle_deg", [6, 7]))
            return
        matplotlib.use("Agg")
        import io
        import syncopt.plot
        e = syncopt.simulate(dct6, gear=4, trace=True)
        panels = syncopt.plot.engagement(e)
        self.assertEqual(len(panels), 4)
        numpy.testing.assert_array_equal(panels[0].lines[0].get_ydata(), e.trace["sleeve_position_m"] * 1e3)
        numpy.testing.assert_array_equal(panels[3].lines[0].get_ydata(), e.trace["cone_torque_nm"])
        self.assertIn("118.85 ms", panels[0].get_title())
        with self.assertRaisesRegex(ValueError, "trace=True"):
            syncopt.plot.engagement(syncopt.simulate(dct6, gear=4))
        s = syncopt.sweep(dct6, "cone.angle_deg", [6, 7, 8])
        ax = syncopt.plot.sweep(s)
        numpy.testing.assert_array_equal(ax.lines[0].get_ydata(), s.columns["total_time_s"] * 1e3)
        self.assertEqual(ax.get_xlabel(), "cone.angle_deg")
        w = syncopt.window(dct6, gear=4, coarse=3, fine=11)[0]
        ax = syncopt.plot.window(w)
        lines = sum(len(b["polylines"]) for b in w["boundaries"])
        markers = sum(1 for m in ("design", "optimum", "fix") if w.get(m))
        self.assertEqual(len(ax.lines), lines + markers)
        self.assertEqual(list(ax.lines[-markers].get_xdata()), [w["design"]["cone.angle_deg"]])
        png = io.BytesIO()
        ax.figure.savefig(png, format="png")
        self.assertGreater(len(png.getvalue()), 10000)

    def test_every_command_takes_a_path_or_a_case(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        case = syncopt.load_case(dct6)
        self.assertEqual(syncopt.simulate(dct6, gear=4).total_time_s, syncopt.simulate(case, gear=4).total_time_s)
        self.assertEqual(syncopt.maps(dct6, gear=4).to_dict(), syncopt.maps(case, gear=4).to_dict())
        self.assertEqual([p.to_dict() for p in syncopt.drag_map(dct6, gear=4, speeds=5)], [p.to_dict() for p in syncopt.drag_map(case, gear=4, speeds=5)])
        self.assertEqual(syncopt.compare(dct6, case, gear=4).to_dict()["gears"], syncopt.compare(case, case, gear=4).to_dict()["gears"])
        with self.assertRaises(syncopt.CaseError):
            syncopt.simulate(os.path.join(CASES, "no_such_case.toml"))

    def test_case_apply_equals_the_clis_and_writes_only_what_loads(self):
        import shutil
        with tempfile.TemporaryDirectory() as tmp:
            copy = os.path.join(tmp, "my_dct.toml")
            shutil.copy(os.path.join(CASES, "dct6.toml"), copy)
            with open(copy) as f:
                original = f.read()
            mine = syncopt.case_apply(copy, {"gears.4.chamfer.angle_deg": 55.81}, date="2026-12-25")
            cli = cli_json("case", "apply", copy, "--set", "gears.4.chamfer.angle_deg=55.81", "--date", "2026-12-25")
            self.assertEqual(mine.to_dict(), cli)
            self.assertIsNone(mine.written)
            self.assertEqual(mine.changes[0]["origin"], "[chamfer]")
            self.assertIn("+chamfer.angle_deg = 55.81   # case apply 2026-12-25: was 60 deg, from [chamfer]", mine.diff)
            with self.assertRaises(syncopt.CaseError):
                syncopt.case_apply(copy, {"gears.4.chamfer.angle_deg": float("nan")}, in_place=True)
            with self.assertRaisesRegex(ValueError, "out"):
                syncopt.case_apply(copy, {"gears.4.chamfer.angle_deg": 56}, out=os.path.join(tmp, "x.toml"), in_place=True)
            with open(copy) as f:
                self.assertEqual(f.read(), original)
            fit = os.path.join(tmp, "fit.json")
            with open(fit, "w") as f:
                json.dump({"estimates": True, "status": "converged", "values": [{"key": "cone.friction_dynamic", "value": 0.1037}]}, f)
            self.assertEqual(syncopt.case_apply(copy, from_result=fit, date="2026-12-25").diff,
                             syncopt.case_apply(copy, {"cone.friction_dynamic": 0.1037}, date="2026-12-25").diff)
            with self.assertRaisesRegex(ValueError, "pick"):
                syncopt.case_apply(copy, from_result=fit, pick="exact")
            written = syncopt.case_apply(copy, {"gears.4.chamfer.angle_deg": 55.81}, in_place=True)
            self.assertEqual(written.written, copy)
            self.assertEqual(syncopt.load_case(copy).to_dict()["gears"], syncopt.load_case(os.path.join(CASES, "dct6.toml"), {"gears.4.chamfer.angle_deg": 55.81}).to_dict()["gears"])

    def test_check_transmission_equals_the_clis(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        cycle = os.path.join(CASES, "cycles", "example_cycle.csv")
        seen = []
        mine = syncopt.check_transmission(syncopt.load_case(dct6), cycle, threads=2, progress=lambda done, total: seen.append((done, total)))
        cli = cli_json("--case", dct6, "check", "--transmission", "--cycle", cycle)
        for key in ("feasible", "mean_time_ms", "worst", "sides", "synchronisers", "acceptance", "oil_temps_c"):
            self.assertEqual(mine[key], cli[key], key)
        self.assertEqual(seen[-1], (6, 6))
        with self.assertRaisesRegex(ValueError, "decelerating_m_s2"):
            syncopt.check_transmission(syncopt.load_case(dct6), cycle, decelerating_m_s2=5)

    def test_optimise_transmission_equals_the_clis(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        cycle = os.path.join(CASES, "cycles", "example_cycle.csv")
        mine = syncopt.optimise_transmission(syncopt.load_case(dct6), cycle, objective="design", max_evaluations=10, alignments=1, threads=2)
        cli = cli_json("--case", dct6, "optimise", "--transmission", "--cycle", cycle, "--objective", "design", "--max-evaluations", "10",
                       "--alignments", "1")
        for key in ("variables", "lower_bound_ms", "sides", "best"):
            self.assertEqual(mine[key], cli[key], key)
        self.assertEqual([s["objective_ms"] for s in mine["solves"]], [s["objective_ms"] for s in cli["solves"]])
        with self.assertRaisesRegex(ValueError, "objective"):
            syncopt.optimise_transmission(syncopt.load_case(dct6), cycle, objective="slowest")
        # cones= is --cones: the same sides alone and the same joint answer.
        mine = syncopt.optimise_transmission(syncopt.load_case(dct6), cycle, solver="nlopt", objective="design", max_evaluations=10,
                                             alignments=1, threads=2, cones="auto")
        cli = cli_json("--case", dct6, "optimise", "--transmission", "--cycle", cycle, "--solver", "nlopt", "--objective", "design",
                       "--max-evaluations", "10", "--alignments", "1", "--cones", "auto")
        for key in ("variables", "lower_bound_ms", "sides", "cone_counts_enumerated"):
            self.assertEqual(mine[key], cli[key], key)
        with self.assertRaisesRegex(ValueError, "cones"):
            syncopt.optimise_transmission(syncopt.load_case(dct6), cycle, cones="4")

    def test_whatif_equals_the_clis(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        answer = syncopt.whatif(syncopt.load_case(dct6), [-20, 40], gear=4, threads=2)
        cli = cli_json("--case", dct6, "whatif", "--gear", "4", "--oil-temp", "-20,40")
        for key in ("temperatures_c", "gears", "case"):
            self.assertEqual(answer[key], cli[key], key)
        with self.assertRaises(ValueError):
            syncopt.whatif(syncopt.load_case(dct6), [])
        with self.assertRaises(ValueError):
            syncopt.whatif(syncopt.load_case(dct6), [float("nan")])

    def test_check_drag_map_and_optimise_take_the_same_case_objects(self):
        case = syncopt.load_case(overrides={"cone.angle_deg": 7.5})
        self.assertEqual(syncopt.check(case), cli_json("--set", "cone.angle_deg=7.5", "check")["gears"])
        self.assertEqual(syncopt.drag_map(case, speeds=5),
                         cli_json("--set", "cone.angle_deg=7.5", "dragmap", "--speeds", "5")["points"])
        self.assertEqual(syncopt.simulate_batch(case, variants=[{}])[0].total_time_s, syncopt.simulate(case).total_time_s)
        fit = syncopt.validate(Calibration.MANIFEST, case=case)
        self.assertEqual(fit.case, case.path)


if __name__ == "__main__":
    unittest.main()
