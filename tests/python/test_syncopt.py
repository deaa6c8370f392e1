"""The Python module against the command line (issue 13): the same case, the same validation,
the same numbers. Run by ctest with PYTHONPATH at the built module and SYNCOPT_EXE at the CLI."""

import json
import os
import subprocess
import unittest

import numpy

import syncopt

CLI = os.environ["SYNCOPT_EXE"]
CASES = os.environ["SYNCOPT_TEST_CASES_DIR"]


def cli_json(*args):
    out = subprocess.run([CLI, *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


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

    def test_check_and_drag_map_match_the_cli(self):
        dct6 = os.path.join(CASES, "dct6.toml")
        gears = syncopt.check(syncopt.load_case(dct6), gear=4)
        cli = cli_json("--case", dct6, "check", "--gear", "4")["gears"]
        self.assertEqual(gears, cli)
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
        self.assertEqual(syncopt.validate(manifest, path=case)["traces"], syncopt.validate(str(manifest))["traces"])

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
        here = os.getcwd()
        os.chdir(os.path.dirname(CASES))  # the examples name paths from the repository's root
        try:
            for function in (syncopt.calibrate, syncopt.validate):
                self.assertIn("Parameters\n----------", function.__doc__)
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
        gears = syncopt.optimise(syncopt.load_case(), **args)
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
        self.assertIn("objective 'fastest' is not one of 'design', 'mean', 'worst'", str(raised.exception))


class Reliability(unittest.TestCase):
    """Issue 20: no Python object of ours exists uninitialised, one thread cap, Ctrl-C answered."""

    def test_an_empty_case_set_cannot_be_made(self):
        with self.assertRaises(TypeError) as raised:  # before: SIGBUS or SIGSEGV on use
            syncopt.CaseSet.__new__(syncopt.CaseSet)
        self.assertIn("syncopt.load_case", str(raised.exception))
        self.assertEqual(syncopt.load_case().default_gear, 4)  # the module still makes them

    def test_threads_have_the_clis_cap(self):
        for threads in (-1, 257, 2000):  # before: 2000 threads killed the interpreter
            with self.assertRaises(ValueError) as raised:
                syncopt.simulate_batch(variants=[{}], threads=threads)
            self.assertIn("outside [0, 256]", str(raised.exception))

    def test_a_batch_answers_an_interrupt_within_a_second(self):
        import signal
        import threading
        import time
        variants = [{"cone.angle_deg": 6 + 1e-4 * i} for i in range(20000)]
        timer = threading.Timer(0.5, lambda: signal.raise_signal(signal.SIGINT))
        start = time.monotonic()
        timer.start()
        with self.assertRaises(KeyboardInterrupt):
            syncopt.simulate_batch(variants=variants, threads=2)
        # Not a timing of speed: a KeyboardInterrupt raised only after the batch returned (the
        # code before) would come after all 20,000 engagements, some 15 s on two cores.
        self.assertLess(time.monotonic() - start, 8)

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


if __name__ == "__main__":
    unittest.main()
