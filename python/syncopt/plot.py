"""Plot helpers on matplotlib, for a notebook (matplotlib is needed for these alone).

Each draws a syncopt result the way the report draws it and returns what it drew on, so a
caller can restyle, annotate or save it:

>>> import syncopt, syncopt.plot                            # doctest: +SKIP
>>> syncopt.plot.engagement(syncopt.simulate(case, trace=True))  # doctest: +SKIP
"""

from collections.abc import Mapping, Sequence
from typing import Any, Optional

__all__ = ["engagement", "sweep", "window"]


def _pyplot():
    try:
        import matplotlib.pyplot as pyplot
    except ImportError as error:
        raise ImportError("syncopt.plot needs matplotlib (apt install python3-matplotlib); the results themselves are "
                          "mappings and NumPy arrays") from error
    return pyplot


def engagement(result: Mapping, axes: Optional[Sequence[Any]] = None) -> Any:
    """The engagement scope: sleeve position, slip, chamber pressures and the torques on the gear
    over time, one panel each on a shared time axis (as the report's scope figure).

    Parameters
    ----------
    result : Engagement
        ``syncopt.simulate(..., trace=True)``.
    axes : sequence of 4 matplotlib Axes, optional
        Where to draw; None: a new figure of four panels.

    Returns
    -------
    list of matplotlib Axes
        The four panels, top to bottom.

    Raises
    ------
    ValueError
        A result without its trace.
    ImportError
        Without matplotlib.

    Examples
    --------
    >>> import syncopt.plot  # doctest: +SKIP
    >>> panels = syncopt.plot.engagement(syncopt.simulate(syncopt.load_case(), trace=True))  # doctest: +SKIP
    """
    trace = getattr(result, "trace", None)
    if not trace:
        raise ValueError("engagement() draws a trace: give syncopt.simulate(..., trace=True)")
    pyplot = _pyplot()
    if axes is None:
        _, axes = pyplot.subplots(4, 1, sharex=True, figsize=(8, 9))
    axes = list(axes)
    if len(axes) != 4:
        raise ValueError(f"engagement() draws 4 panels; axes has {len(axes)}")
    t_ms = trace["time_s"] * 1e3
    axes[0].plot(t_ms, trace["sleeve_position_m"] * 1e3, label="x sleeve")
    axes[0].set_ylabel("sleeve position [mm]")
    axes[1].plot(t_ms, trace["slip_rad_s"] * 60 / (2 * 3.141592653589793), label="slip")
    axes[1].set_ylabel("slip [rpm]")
    axes[2].plot(t_ms, trace["p1_pa"] * 1e-6, label="P1 (apply)")
    axes[2].plot(t_ms, trace["p2_pa"] * 1e-6, label="P2 (vented)")
    axes[2].set_ylabel("pressure [MPa]")
    axes[3].plot(t_ms, trace["cone_torque_nm"], label="cone T_C")
    axes[3].plot(t_ms, trace["chamfer_torque_nm"], label="chamfer T_I")
    axes[3].plot(t_ms, -trace["drag_opposing_nm"], label="drag -T_D (opposes)")
    axes[3].set_ylabel("torque [N m]")
    axes[3].set_xlabel("time [ms]")
    for ax in axes:
        ax.grid(True, alpha=0.4)
        ax.legend(loc="best", fontsize="small")
    total = result.get("total_time_s")
    axes[0].set_title(f"gear {result.get('gear', '?')}: {result.get('outcome', '')}" + (f" in {total * 1e3:.2f} ms" if total else ""))
    return axes


def sweep(result: Mapping, ax: Optional[Any] = None) -> Any:
    """A sweep's engagement and synchronisation times over the swept value.

    Parameters
    ----------
    result : Sweep
        ``syncopt.sweep(...)``.
    ax : matplotlib Axes, optional
        Where to draw; None: a new figure.

    Returns
    -------
    matplotlib Axes

    Raises
    ------
    ImportError
        Without matplotlib.

    Examples
    --------
    >>> import syncopt.plot  # doctest: +SKIP
    >>> ax = syncopt.plot.sweep(syncopt.sweep(syncopt.load_case(), "cone.angle_deg", [6, 7, 8]))  # doctest: +SKIP
    """
    pyplot = _pyplot()
    if ax is None:
        _, ax = pyplot.subplots(figsize=(7, 4.5))
    columns = result.columns
    ax.plot(columns["value"], columns["total_time_s"] * 1e3, marker="o", label="total engagement time")
    ax.plot(columns["value"], columns["sync_time_s"] * 1e3, marker="s", linestyle="--", label="synchronisation time")
    ax.set_xlabel(str(result.get("param", "value")))
    ax.set_ylabel("time [ms]")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize="small")
    ax.set_title(f"gear {result.get('gear', '?')}: sweep of {result.get('param', '')}")
    return ax


def window(result: Mapping, ax: Optional[Any] = None) -> Any:
    """A design window: each condition's zero-margin line (simulated ones dashed) and the case's
    design, the plane's optimum and its nearest feasible design where the window found them.

    Parameters
    ----------
    result : Result
        One gear of ``syncopt.window(...)``.
    ax : matplotlib Axes, optional
        Where to draw; None: a new figure.

    Returns
    -------
    matplotlib Axes

    Raises
    ------
    ImportError
        Without matplotlib.

    Examples
    --------
    >>> import syncopt.plot  # doctest: +SKIP
    >>> ax = syncopt.plot.window(syncopt.window(syncopt.load_case())[0])  # doctest: +SKIP
    """
    pyplot = _pyplot()
    if ax is None:
        _, ax = pyplot.subplots(figsize=(7, 6))
    x, y = result["x"], result["y"]
    for boundary in result["boundaries"]:
        style = "--" if boundary["simulated"] else "-"
        for k, line in enumerate(boundary["polylines"]):
            ax.plot([p[0] for p in line], [p[1] for p in line], style,
                    label=(boundary["condition"] + (" (simulated)" if boundary["simulated"] else "") + " = 0") if k == 0 else None)
    for name, marker in (("design", "o"), ("optimum", "^"), ("fix", "s")):
        point = result.get(name)
        if point:
            ax.plot([point[x["key"]]], [point[y["key"]]], marker, color="black" if name == "design" else None, markersize=8,
                    label={"design": "case design", "optimum": "fastest in this plane", "fix": "nearest feasible"}[name])
    ax.set_xlim(x["lower"], x["upper"])
    ax.set_ylim(y["lower"], y["upper"])
    ax.set_xlabel(f"{x['key']} [{x['unit']}]")
    ax.set_ylabel(f"{y['key']} [{y['unit']}]")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize="small")
    ax.set_title(f"gear {result.get('gear', '?')}: design window, {100 * result.get('feasible_fraction', 0):.1f} % feasible")
    return ax
