"""A tour of the syncopt package, in notebook cells (``# %%``: Jupyter, VS Code and Spyder run
them one by one). Run from the repository's root with the package importable:

    PYTHONPATH=build/release/python python3 python/examples/tour.py

The test suite runs it (PythonApi.test_the_notebook_style_tour_runs).
"""

# %% One engagement of the bundled case (the paper's 4th gear)
import numpy

import syncopt

case = syncopt.load_case()
engagement = syncopt.simulate(case, trace=True)
print(f"default case: {engagement.outcome} in {engagement.total_time_s * 1e3:.2f} ms")
trace = engagement.trace  # a dict of NumPy arrays of one length
synchronising = trace["phase"] == "synchronisation"
print(f"peak cone torque while synchronising: {trace['cone_torque_nm'][synchronising].max():.1f} N m")

# %% A what-if: a derived case, the original untouched
steeper = case.with_overrides({"cone.angle_deg": 8.0})
print(f"cone angle {steeper['cone.angle_deg']} deg: {syncopt.simulate(steeper).total_time_s * 1e3:.2f} ms")

# %% A sweep, as arrays
sweep = syncopt.sweep(case, "cone.angle_deg", numpy.linspace(6, 10, 9).tolist())
columns = sweep.columns
best = int(numpy.nanargmin(columns["total_time_s"]))
print(f"fastest angle of the sweep: {columns['value'][best]:g} deg ({columns['total_time_s'][best] * 1e3:.2f} ms)")

# %% Every constraint, and the margins an engineer reads
for gear in syncopt.check(case):
    tightest = min(gear.constraints, key=lambda c: c["margin"])
    print(f"gear {gear.gear}: {'feasible' if gear.feasible else 'INFEASIBLE'}, tightest {tightest['name']} "
          f"(margin {tightest['margin']:.3f})")

# %% A batch of designs on every core, with a progress callback
variants = [{"cone.angle_deg": a, "chamfer.angle_deg": c} for a in (6.5, 7.0, 7.5) for c in (56.0, 60.0)]
done = []
rows = syncopt.simulate_batch(case, variants=variants, progress=lambda n, total: done.append(n))
print(f"{len(rows)} designs, {sum(r.outcome == 'engaged' for r in rows)} engaged; progress reported {len(done)} time(s)")

# %% Where a result came from
print(f"syncopt {engagement.provenance['syncopt_version']}, case {engagement.provenance['case_sha256'][:12]}...")

# %% A DataFrame, when pandas is there
try:
    frame = engagement.to_dataframe()
    print(f"trace as a DataFrame: {len(frame)} rows")
except ImportError:
    print("pandas is not installed: the trace stays a dict of NumPy arrays")
