"""syncopt: synchroniser design for wet dual clutch transmissions.

The package the command line's engine answers through, with the command line's inputs,
validation and numbers (``syncopt simulate --json`` and ``syncopt.simulate`` agree bit for bit).
Physics: ``docs/model.md`` and ``docs/drag.md``; the commands: ``docs/commands.md``.

Cases are :class:`Case` objects (:func:`load_case`, :meth:`Case.with_overrides`); results are
:class:`Result` mappings holding the fields of the command's JSON, also as attributes, with
``to_dict()`` and their provenance; an engagement's trace is a dict of NumPy arrays.

Examples
--------
>>> import syncopt
>>> case = syncopt.load_case()
>>> result = syncopt.simulate(case)
>>> result.outcome, round(result.total_time_s * 1e3, 2)
('engaged', 118.85)
>>> steeper = case.with_overrides({"cone.angle_deg": 8.0})
>>> round(syncopt.simulate(steeper).total_time_s * 1e3, 2)
127.48
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any, Optional, Union

from . import _syncopt as _core
from ._syncopt import CaseError, __version__

CaseError.__module__ = "syncopt"  # raised as syncopt.CaseError, where people catch it
CaseError.__doc__ = """Bad input (a ``ValueError``): every problem of a case, override or trace at once.

Attributes
----------
problems : list of dict
    Each problem's ``location`` (file:line:column, or the override as ``overrides['key'] =
    value``), ``key`` and ``message`` (with the accepted range); one shared by every gear of a
    transmission is listed once.
index : int or None
    The position of the bad item in a batch's ``variants`` or a sweep's ``values``; else None.

Examples
--------
>>> try:
...     syncopt.simulate_batch(variants=[{}, {"cone.angel_deg": 7}])
... except syncopt.CaseError as error:
...     print(error.index, error.problems[0]["message"])
1 unknown key; did you mean 'cone.angle_deg'?
"""

__all__ = [
    "Case", "CaseError", "Engagement", "Result", "Study", "Sweep", "__version__", "assumptions", "calibrate", "case_apply", "check", "check_transmission", "compare", "optimise_transmission", "default_case_path",
    "drag_map", "duty", "life", "load_case", "maps", "optimise", "pareto", "prices", "report", "rows", "sensitivity", "simulate", "simulate_batch", "study", "sweep",
    "to_dataframe", "validate", "whatif", "window",
]

PathLike = Union[str, "os.PathLike[str]"]
#: Where a command takes a case: a Case, or a case file's path (loaded as --case loads it).
CaseOrPath = Union["Case", PathLike]
#: A progress= argument: None (nothing), True (a tqdm bar when tqdm is importable, else a line
#: on stderr) or a callable progress(done, total).
Progress = Union[None, bool, Callable[[int, int], Any]]


class Case:
    """A case file resolved with its overrides: one validated case per gear.

    Made by :func:`load_case` or :meth:`with_overrides`, never directly. Values are read by their
    key in file units, as the case file and ``--set`` write them: ``case["cone.angle_deg"]`` (the
    default gear) or ``case["gears.3.cone.angle_deg"]``.

    Attributes
    ----------
    path : str
        The case file.
    overrides : dict
        The overrides applied to it, key to value, in the order given.

    Examples
    --------
    >>> case = syncopt.load_case(overrides={"cone.angle_deg": 7.5})
    >>> case["cone.angle_deg"], case.default_gear, case.gears
    (7.5, 4, [4])
    >>> case.with_overrides({"chamfer.angle_deg": 60}).overrides
    {'cone.angle_deg': 7.5, 'chamfer.angle_deg': 60}
    """

    __slots__ = ("_core", "path", "overrides", "_values")

    def __init__(self, core: Any, path: str, overrides: dict):
        self._core = core
        self.path = path
        self.overrides = dict(overrides)
        self._values: Optional[dict] = None

    @property
    def source(self) -> str:
        """The case file as the results name it."""
        return self._core.source

    @property
    def name(self) -> str:
        """The case's name (its ``name`` key)."""
        return self._core.name

    @property
    def default_gear(self) -> int:
        """The gear a call with ``gear=None`` uses."""
        return self._core.default_gear

    @property
    def gears(self) -> list:
        """The gear numbers the case holds."""
        return list(self._core.gears)

    @property
    def provenance(self) -> dict:
        """syncopt's version and commit, the date and the resolved case's SHA-256."""
        return self._core.provenance

    def with_overrides(self, overrides: Optional[Mapping[str, Any]] = None) -> "Case":
        """This case with more overrides (later ones win), validated as the file is.

        Parameters
        ----------
        overrides : mapping of str to value
            Keys as ``--set`` takes them (``"cone.angle_deg"``, ``"gears.3.cone.angle_deg"``) to
            values in file units (numbers, str, bool or lists of them).

        Returns
        -------
        Case
            A new case; this one is unchanged.

        Raises
        ------
        CaseError
            An unknown key or a value outside its range, naming each.

        Examples
        --------
        >>> syncopt.load_case().with_overrides({"cone.angle_deg": 9})["cone.angle_deg"]
        9.0
        """
        merged = dict(self.overrides)
        merged.update(overrides or {})
        return load_case(self.path, merged)

    def to_dict(self) -> dict:
        """The resolved case in file units, as ``syncopt case check --json`` prints it."""
        return self._core.to_dict()

    def to_toml(self, gear: Optional[int] = None) -> str:
        """One gear's resolved case as a case file that loads back to the same values.

        Parameters
        ----------
        gear : int, optional
            The gear; None: the default gear.

        Returns
        -------
        str
            TOML text with units in the keys.

        Examples
        --------
        >>> "angle_deg = 7" in syncopt.load_case().to_toml()
        True
        """
        return self._core.to_toml(_gear(gear))

    def __getitem__(self, key: str) -> Any:
        if not isinstance(key, str):
            raise TypeError(f"a case key is a str such as 'cone.angle_deg', not {type(key).__name__}")
        if self._values is None:
            self._values = self._core.to_dict()
        parts = key.split(".")
        gear = self.default_gear
        if len(parts) > 2 and parts[0] == "gears":
            if not parts[1].isdigit():
                raise KeyError(f"{key!r}: gears.N.section.key, N a gear number")
            gear, parts = int(parts[1]), parts[2:]
        found = [g for g in self._values["gears"] if g["gear"]["number"] == gear]
        if not found:
            raise KeyError(f"{key!r}: the case has no gear {gear} (its gears: {self.gears})")
        value: Any = found[0]
        for part in parts:
            if not isinstance(value, dict) or part not in value:
                raise KeyError(f"{key!r} is not a key of the case (`syncopt case check --json` lists them)")
            value = value[part]
        return value

    def __contains__(self, key: object) -> bool:
        if not isinstance(key, str):
            return False
        try:
            self[key]
        except KeyError:
            return False
        return True

    def __repr__(self) -> str:
        extra = f", overrides={self.overrides!r}" if self.overrides else ""
        return f"<syncopt.Case {self.source}, gears {self.gears}{extra}>"

    def __getattr__(self, name: str) -> Any:
        # Only reached for a slot never filled: a Case made by Case.__new__, not by load_case.
        if name in Case.__slots__:
            raise TypeError("this Case was not made by syncopt.load_case or Case.with_overrides (Case.__new__ leaves it empty)")
        raise AttributeError(f"'Case' object has no attribute {name!r}")

    def __copy__(self) -> "Case":
        return Case(self._core, self.path, self.overrides)

    def __deepcopy__(self, memo: dict) -> "Case":
        import copy

        return Case(self._core, self.path, copy.deepcopy(self.overrides, memo))  # the resolved case is never changed: shared

    def __reduce__(self) -> tuple:
        # Pickled as the file and the overrides, loaded again where it is unpickled (another
        # process): refused there if the file no longer resolves to the same case.
        return (_case_from_pickle, (self.path, self.overrides, self.provenance["case_sha256"]))


def _case_from_pickle(path: str, overrides: dict, case_sha256: str) -> Case:
    case = load_case(path, overrides)
    if case.provenance["case_sha256"] != case_sha256:
        raise ValueError(f"{path} has changed since the case was pickled (its resolved case's SHA-256 was {case_sha256}, "
                         f"is {case.provenance['case_sha256']}); load it again with syncopt.load_case")
    return case


class Result(Mapping):
    """A command's result: the fields of its JSON as a read-only mapping, also as attributes.

    ``result["total_time_s"]`` and ``result.total_time_s`` are the same value; ``to_dict()``
    gives a plain dict (for ``json.dump``); ``provenance`` says which syncopt and which resolved
    case made it (None for the items of a batch: the batch's case is the caller's).

    Examples
    --------
    >>> r = syncopt.simulate(syncopt.load_case())
    >>> r["outcome"] == r.outcome, sorted(r.provenance)[:2]
    (True, ['case_sha256', 'command_line'])
    """

    __slots__ = ("_fields",)

    def __init__(self, fields: dict):
        object.__setattr__(self, "_fields", fields)

    def __getitem__(self, key: str) -> Any:
        return self._fields[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._fields)

    def __len__(self) -> int:
        return len(self._fields)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):  # not a field; and copy and pickle ask before _fields is set
            raise AttributeError(name)
        try:
            return self._fields[name]
        except KeyError:
            raise AttributeError(f"{type(self).__name__} has no field {name!r} (its fields: {sorted(self._fields)})") from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"a {type(self).__name__} is read-only")

    def __reduce__(self) -> tuple:
        return (type(self), (self._fields,))  # copy.deepcopy and pickle make the same kind of result

    @property
    def provenance(self) -> Optional[dict]:
        """syncopt's version and commit, the date and the resolved case's SHA-256, or None."""
        return self._fields.get("provenance")

    def to_dict(self) -> dict:
        """The fields as a plain dict (the trace's arrays stay arrays)."""
        return dict(self._fields)

    @property
    def margins(self) -> dict:
        """Each constraint's margin by name (a check's gear: ``check(...)[0].margins["blocking"]``;
        an optimum's as its JSON gives them)."""
        if "margins" in self._fields:
            return self._fields["margins"]
        if "constraints" in self._fields:
            return {c["name"]: c["margin"] for c in self._fields["constraints"]}
        raise AttributeError(f"a {type(self).__name__} without constraints has no margins")

    def rows(self) -> list:
        """The result's table, one dict a row: a check's constraints (``name``, ``margin``,
        ``value``, ``limit``, ``unit``, ``satisfied`` and the worst point's fields as ``worst_*``),
        or the ``points`` of a sweep or a map."""
        if "constraints" in self._fields:
            out = []
            for c in self._fields["constraints"]:
                row = {k: c[k] for k in ("name", "margin", "value", "limit", "unit", "satisfied") if k in c}
                for k, v in (c.get("worst_point") or {}).items():
                    row["worst_" + k] = v
                out.append(row)
            return out
        if "points" in self._fields and isinstance(self._fields["points"], list):
            return [dict(p) for p in self._fields["points"]]
        raise TypeError(f"this {type(self).__name__} has no table (its fields: {sorted(self._fields)})")

    def to_dataframe(self) -> Any:
        """rows() as a pandas DataFrame (pandas is needed for this alone)."""
        try:
            import pandas
        except ImportError as error:
            raise ImportError("to_dataframe() needs pandas (apt install python3-pandas); rows() gives the same table as dicts") from error
        return pandas.DataFrame(self.rows())

    def _repr_html_(self) -> Optional[str]:
        """A check's gear in a notebook: its verdict and the constraint table, as the report shows them."""
        if "constraints" not in self._fields:
            return None
        import html
        feasible = self._fields.get("feasible")
        head = f"gear {self._fields.get('gear', '?')}: " + ("feasible" if feasible else "INFEASIBLE")
        cells = "".join(
            f"<tr><td>{html.escape(str(r['name']))}</td><td style=\"text-align:right;color:{'#1a7f37' if r.get('satisfied') else '#b42318'}\">"
            f"{100 * r['margin']:.1f} %</td><td style=\"text-align:right\">{r['value']:.6g}</td><td style=\"text-align:right\">{r['limit']:.6g}</td>"
            f"<td>{html.escape(str(r.get('unit', '')))}</td></tr>" for r in self.rows())
        return (f"<p><b>{html.escape(head)}</b></p><table><thead><tr><th>constraint</th><th>margin</th><th>value</th><th>limit</th>"
                f"<th>unit</th></tr></thead><tbody>{cells}</tbody></table>")

    def __repr__(self) -> str:
        shown = ", ".join(f"{k}={self._fields[k]!r}" for k in list(self._fields)[:4] if k not in ("trace", "provenance"))
        return f"<syncopt.{type(self).__name__} {shown}, ...>"


def _scalar_fields(fields: Mapping, prefix: str = "") -> dict:
    """A result's numbers, words and flags as one flat row; a nested mapping's as ``outer_inner``."""
    row = {}
    for key, value in fields.items():
        if key == "provenance":
            continue
        name = prefix + key
        if isinstance(value, Mapping):
            row.update(_scalar_fields(value, name + "_"))
        elif isinstance(value, (int, float, str, bool)) or value is None:
            row[name] = value
    return row


def rows(results: Union["Result", Sequence["Result"]]) -> list:
    """One table over a result or a list of them, one dict a row: each result's own table
    (:meth:`Result.rows`: a check gear's constraints, a sweep's points) with its ``gear`` in front,
    or where a result has none (a drag map's point, an optimised gear) its numbers, words and flags
    as one row (a nested mapping's as ``outer_inner``: ``design_cone_angle_deg``).

    Parameters
    ----------
    results : Result or sequence of Result
        What a command gave: ``check``'s gears, ``drag_map``'s points, ``optimise``'s gears, a sweep.

    Returns
    -------
    list of dict
        One dict a row, the keys of the JSON's fields.

    Raises
    ------
    TypeError
        An item that is no syncopt result.

    Examples
    --------
    >>> table = syncopt.rows(syncopt.check(syncopt.load_case()))
    >>> sorted(table[0])[:3]
    ['gear', 'limit', 'margin']
    """
    items = [results] if isinstance(results, Result) else list(results)
    out = []
    for r in items:
        if not isinstance(r, Result):
            raise TypeError(f"rows() takes syncopt results, not {type(r).__name__}")
        try:
            table = r.rows()
        except TypeError:
            out.append(_scalar_fields(r._fields))
            continue
        gear = r._fields.get("gear")
        out += [({"gear": gear, **row} if gear is not None and "gear" not in row else row) for row in table]
    return out


def to_dataframe(results: Union["Result", Sequence["Result"]]) -> Any:
    """:func:`rows` as a pandas DataFrame (pandas is needed for this alone).

    Parameters
    ----------
    results : Result or sequence of Result
        As for :func:`rows`.

    Returns
    -------
    pandas.DataFrame
        A row a dict of :func:`rows`.

    Raises
    ------
    ImportError
        Without pandas (``syncopt.rows()`` gives the same table as dicts).

    Examples
    --------
    >>> try:
    ...     frame = syncopt.to_dataframe(syncopt.check(syncopt.load_case()))
    ... except ImportError:
    ...     pass
    """
    table = rows(results)
    try:
        import pandas
    except ImportError as error:
        raise ImportError("to_dataframe() needs pandas (apt install python3-pandas); syncopt.rows() gives the same table as dicts") from error
    return pandas.DataFrame(table)


class Engagement(Result):
    """One engagement: the fields of ``syncopt simulate --json``.

    With ``trace=True`` also ``trace``: the samples as a dict of NumPy arrays of one length
    (``time_s``, ``sleeve_position_m``, ..., ``phase`` as an array of str).

    Examples
    --------
    >>> e = syncopt.simulate(syncopt.load_case(), trace=True)
    >>> e.trace["time_s"].shape == e.trace["phase"].shape
    True
    """

    __slots__ = ()

    @property
    def trace(self) -> dict:
        """The samples as NumPy arrays (only with ``trace=True``)."""
        if "trace" not in self._fields:
            raise AttributeError("this engagement was simulated without its trace: simulate(..., trace=True)")
        return self._fields["trace"]

    def to_dataframe(self) -> Any:
        """The trace as a pandas DataFrame (pandas is needed for this alone)."""
        try:
            import pandas
        except ImportError as error:
            raise ImportError("to_dataframe() needs pandas (apt install python3-pandas); the trace itself is a dict of "
                              "NumPy arrays") from error
        return pandas.DataFrame(self.trace)


class Sweep(Result):
    """A sweep: the fields of ``syncopt sweep --json`` (``points``: value, outcome, times, phases).

    ``columns`` gives the points as NumPy arrays: ``value`` (float), ``total_time_s`` and
    ``sync_time_s`` (NaN where the engagement did not get there), ``outcome`` (str).

    Examples
    --------
    >>> s = syncopt.sweep(syncopt.load_case(), "cone.angle_deg", [6, 7, 8])
    >>> [round(t * 1e3, 2) for t in s.columns["total_time_s"]]
    [110.25, 118.85, 127.48]
    """

    __slots__ = ()

    @property
    def columns(self) -> dict:
        """The points as arrays: value, outcome, total_time_s, sync_time_s."""
        import numpy

        points = self._fields["points"]

        def number(text: str) -> float:
            try:
                return float(text)
            except ValueError:
                return float("nan")

        def time(value: Optional[float]) -> float:
            return float("nan") if value is None else value

        return {
            "value": numpy.array([number(p["value"]) for p in points]),
            "outcome": numpy.array([p["outcome"] for p in points]),
            "total_time_s": numpy.array([time(p["total_time_s"]) for p in points]),
            "sync_time_s": numpy.array([time(p["sync_time_s"]) for p in points]),
        }


def _path_text(path: Optional[PathLike], what: str) -> str:
    if path is None:
        return ""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"the {what} path must be a str or an os.PathLike (pathlib.Path), not {type(path).__name__}")
    text = os.fspath(path)
    if not isinstance(text, str):
        raise TypeError(f"the {what} path must name a file as text, not bytes")
    return text



def _whole(name: str, value: Any, low: int, high: int = 2**31 - 1) -> int:
    """An int argument as the command line's option takes it: any whole number (numpy.int64
    too), never a bool or a float, in [low, high] (the core checks the option's own range where
    it has one); else the error says which argument and why."""
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be a whole number (int), not {type(value).__name__} {value!r}")
    whole = int(value)
    if not low <= whole <= high:
        raise ValueError(f"{name} {whole} is outside [{low}, {high}]")
    return whole


def _gear(gear: Any) -> Optional[int]:
    """gear=None (the default gear, or every gear) or a gear number."""
    return None if gear is None else _whole("gear", gear, -2**31)  # the case says which gears it has


def _threads(threads: Any) -> int:
    """threads=0: all cores."""
    return _whole("threads", threads, -2**31)  # the core says the range, as --threads does


def _as_case(case: Union[Case, PathLike], what: str = "case") -> Case:
    """A Case as given, or the case file a path names loaded without overrides (as the command
    line's --case)."""
    if isinstance(case, Case):
        return case
    if isinstance(case, (str, os.PathLike)):
        return load_case(case)
    raise TypeError(f"{what} must be a syncopt.Case (syncopt.load_case(path)) or a case file's path, not {type(case).__name__}")


def _core_case(case: Union[Case, PathLike], what: str = "case") -> Any:
    return _as_case(case, what)._core


def _case_or_path(case: Union[Case, PathLike, None]) -> Any:
    if case is None:
        return ""
    if isinstance(case, Case):
        return case
    return _path_text(case, "case")


def _progress(progress: Progress, description: str) -> tuple:
    """The callable the core calls as progress(done, total), and what to close after."""
    if progress is None or progress is False:
        return None, None
    if progress is True:
        try:
            from tqdm.auto import tqdm
        except ImportError:
            tqdm = None
        if tqdm is not None:
            bar = tqdm(desc=description, unit="item")

            def update(done: int, total: int) -> None:
                bar.total = total
                bar.n = done
                bar.refresh()

            return update, bar

        def line(done: int, total: int) -> None:
            end = "\n" if done == total else ""
            print(f"\r{description}: {done} of {total}", end=end, file=sys.stderr, flush=True)

        return line, None
    if callable(progress):
        return progress, None
    raise TypeError(f"progress must be None, True or a callable progress(done, total), not {type(progress).__name__}")


def _with_progress(progress: Progress, description: str, call: Callable[[Any], Any]) -> Any:
    update, bar = _progress(progress, description)
    try:
        return call(update)
    finally:
        if bar is not None:
            bar.close()


def default_case_path() -> str:
    """The bundled default case (``cases/paper_4th_gear.toml``, the paper's 4th gear).

    Examples
    --------
    >>> syncopt.default_case_path().endswith("paper_4th_gear.toml")
    True
    """
    return _core.default_case_path()


def load_case(path: Optional[PathLike] = None, overrides: Optional[Mapping[str, Any]] = None) -> Case:
    """Load a case file and apply overrides, validated as the command line validates them.

    Parameters
    ----------
    path : str or os.PathLike, optional
        The case file (TOML); None: the bundled default case.
    overrides : mapping of str to value, optional
        Keys as ``--set`` takes them (``"cone.angle_deg"``) to values in file units: numbers,
        str, bool or lists of them.

    Returns
    -------
    Case

    Raises
    ------
    CaseError
        Every problem at once (a ``ValueError``): ``problems`` lists each with its location, key
        and message; an override is named as ``overrides['key'] = value``.
    TypeError
        A path or an override that is not of a type named above.

    Examples
    --------
    >>> syncopt.load_case("cases/dct6.toml").gears
    [1, 2, 3, 4, 5, 6]
    >>> syncopt.load_case(overrides={"cone.angle_deg": 70})
    Traceback (most recent call last):
    ...
    syncopt.CaseError: overrides['cone.angle_deg'] = 70: cone.angle_deg: value 70 deg is outside the accepted range [1, 45] deg (cone half angle alpha)
    """
    given = dict(overrides or {})
    text = _path_text(path, "case")
    core = _core.load_case(text, given)
    return Case(core, text or _core.default_case_path(), given)


def case_apply(path: PathLike, changes: Optional[Mapping[str, Any]] = None, out: Optional[PathLike] = None, in_place: bool = False,
               date: Optional[str] = None, from_result: Optional[PathLike] = None, pick: Optional[str] = None) -> Result:
    """Write changes into a case file, keeping its comments and layout: ``syncopt case apply --json``.

    A key the file sets has its value replaced on its line; a key it inherits gets a line at
    the end of the table that should hold it, with a note of the old value, where it came from
    and the day. The written file must load to exactly the case ``load_case(path, changes)``
    gives, or nothing is written.

    Parameters
    ----------
    path : str or os.PathLike
        The case file to change.
    changes : mapping of str to value
        Keys as :func:`load_case`'s overrides take them (``"gears.4.chamfer.angle_deg"``) to values in file units.
    out : str or os.PathLike, optional
        Write the changed case to this new file (an existing one is refused).
    in_place : bool
        Change ``path`` itself. Neither ``out`` nor ``in_place``: a preview, nothing written.
    date : str, optional
        The day in the notes of added lines, YYYY-MM-DD; None: today (UTC).
    from_result : str or os.PathLike, optional
        A result's JSON whose answer to write before ``changes``: check's fix, optimise's
        optimum, calibrate's fit (as ``case apply --from``).
    pick : str, optional
        Which answer of ``from_result``: check ``"nearest"`` (default), ``"all"`` or one
        variable's case key (``"chamfer.angle_deg"``); optimise ``"best"`` (default) or ``"exact"``.

    Returns
    -------
    Result
        ``source``, ``written`` (None: a preview), ``changes`` (``set``, ``table``, ``key``,
        ``value``, ``was``, ``origin``: None where the file set the key) and ``diff`` (unified).

    Raises
    ------
    CaseError
        A change the loader refuses (nothing written).
    ValueError
        ``out`` with ``in_place``, an existing ``out``, no changes, a date not YYYY-MM-DD.

    Examples
    --------
    >>> preview = syncopt.case_apply("cases/dct6.toml", {"gears.4.chamfer.angle_deg": 55.81}, date="2026-12-25")
    >>> print(preview.diff.splitlines()[-1])
    +chamfer.angle_deg = 55.81   # case apply 2026-12-25: was 60 deg, from [chamfer]
    >>> preview.written is None
    True
    """
    if not isinstance(in_place, bool):
        raise TypeError(f"in_place must be a bool, not {type(in_place).__name__}")
    if date is not None and not isinstance(date, str):
        raise TypeError(f"date must be a str YYYY-MM-DD, not {type(date).__name__}")
    if pick is not None and not isinstance(pick, str):
        raise TypeError(f"pick must be a str, not {type(pick).__name__}")
    return Result(_core.case_apply(_path_text(path, "case"), dict(changes or {}), None if out is None else _path_text(out, "out"), in_place, date or "",
                                   None if from_result is None else _path_text(from_result, "from_result"), pick or ""))


def simulate(case: CaseOrPath, gear: Optional[int] = None, alignment_rad: Optional[float] = None, trace: bool = False) -> Engagement:
    """Simulate one engagement: the result of ``syncopt simulate --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        The gear to engage; None: the case's default gear.
    alignment_rad : float, optional
        The tooth alignment psi_0 at the start of indexing [rad]; None: the case's, else the ideal gap.
    trace : bool
        Also the samples, as NumPy arrays (``result.trace``).

    Returns
    -------
    Engagement
        outcome, total_time_s, sync_time_s, phases, ..., provenance.

    Raises
    ------
    ValueError
        A gear below 1 or an alignment outside its range.
    CaseError
        A gear the case does not hold.

    Examples
    --------
    >>> e = syncopt.simulate(syncopt.load_case())
    >>> e.outcome, [p["name"] for p in e.phases][:3]
    ('engaged', ['pressure_build_up', 'first_free_travel', 'synchronisation'])
    """
    return Engagement(_core.simulate(_core_case(case), _gear(gear), alignment_rad, trace))


def simulate_batch(case: Union[Case, PathLike, None] = None, overrides: Optional[Mapping[str, Any]] = None,
                   variants: Sequence[Mapping[str, Any]] = (), gear: Optional[int] = None, threads: int = 0,
                   progress: Progress = None) -> list:
    """Simulate many variants of one case on a pool of threads, without the GIL.

    Parameters
    ----------
    case : Case or str or os.PathLike, optional
        The case (its file and its overrides) or a case file; None: the bundled default case.
    overrides : mapping, optional
        Overrides for every variant, applied after the case's own.
    variants : sequence of mappings
        One override mapping per engagement, applied last.
    gear : int, optional
        None: the case's default gear.
    threads : int
        Workers (0: all cores; at most 256). Results are the same for any count.
    progress : None, True or callable
        True: a tqdm bar when tqdm is importable, else a line on stderr; a callable is called as
        ``progress(done, total)`` about ten times a second and at the end.

    Returns
    -------
    list of Engagement
        In the order of ``variants`` (without provenance: the batch's case is the caller's).

    Raises
    ------
    CaseError
        A bad variant, with ``index`` its position in ``variants``.
    KeyboardInterrupt
        Ctrl-C (or Jupyter's interrupt) within about a second; the workers stop after their item.

    Examples
    --------
    >>> rows = syncopt.simulate_batch(variants=[{"cone.angle_deg": a} for a in (6, 7)], threads=2)
    >>> [round(r.total_time_s * 1e3, 2) for r in rows]
    [110.25, 118.85]
    """
    base = _case_or_path(case)

    def call(update: Any) -> list:
        return _core.simulate_batch(base, dict(overrides or {}), list(variants), _gear(gear), _threads(threads), update)

    return [Engagement(r) for r in _with_progress(progress, "simulate_batch", call)]


def sweep(case: Union[Case, PathLike, None], param: str, values: Sequence[Any], gear: Optional[int] = None, threads: int = 0,
          progress: Progress = None) -> Sweep:
    """Vary one case value and simulate each: the result of ``syncopt sweep --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike or None
        The case or a case file (None: the bundled default).
    param : str
        The key to vary, as ``--set`` names it (``"cone.angle_deg"``).
    values : sequence
        Its values in file units, each validated as ``--set`` is.
    gear : int, optional
        None: the case's default gear.
    threads : int
        Workers (0: all cores).
    progress : None, True or callable
        As for :func:`simulate_batch`.

    Returns
    -------
    Sweep
        ``points`` (value, outcome, total_time_s, sync_time_s, phases), ``columns`` as arrays.

    Raises
    ------
    CaseError
        A bad value, with ``index`` its position in ``values``.
    KeyboardInterrupt
        Ctrl-C within about a second.

    Examples
    --------
    >>> s = syncopt.sweep(None, "cone.angle_deg", [6, 10])
    >>> [p["outcome"] for p in s.points]
    ['engaged', 'engaged']
    """
    if not isinstance(param, str):
        raise TypeError(f"param must be a case key (str) such as 'cone.angle_deg', not {type(param).__name__}")
    if isinstance(values, (str, bytes)):  # "678" would sweep 6, 7 and 8
        raise TypeError(f"values must be a sequence of values such as [6, 7, 8], not a {type(values).__name__}")
    base = _case_or_path(case)

    def call(update: Any) -> Any:
        return _core.sweep(base, param, list(values), {}, _gear(gear), _threads(threads), update)

    return Sweep(_with_progress(progress, "sweep", call))


def check(case: CaseOrPath, gear: Optional[int] = None, oil_temps_c: Sequence[float] = (), threads: int = 0,
          fix_margin_pct: float = 0.0, tolerances: Optional[Mapping[str, float]] = None) -> list:
    """Every constraint of each gear (or one): the gears of ``syncopt check --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        None: every gear.
    oil_temps_c : sequence of float, optional
        Drag-map oil temperatures [degC]; empty: the case's ``constraints.oil_temps_c``.
    threads : int
        Workers (0: all cores).
    fix_margin_pct : float
        A failing gear's fixes keep every condition this many points above its required margin
        [%], 0 to 50 (``--fix-margin``).
    tolerances : mapping of str to float, optional
        Drawing tolerances the fixes hold at both ends, each design variable's case key to its
        +- in the key's unit, e.g. ``{"chamfer.angle_deg": 0.25}`` (``--tolerance``); each finite,
        above 0 and below half the span of the gear's bounds.

    Returns
    -------
    list of Result
        Per gear: feasible, engagement_time_s, constraints (each with its margin), ...

    Raises
    ------
    ValueError
        A temperature outside [-50, 150] degC or not finite; a fix margin outside [0, 50] %; a
        tolerance on a key that is no design variable, not above 0 or too wide for the bounds.

    Examples
    --------
    >>> [g.feasible for g in syncopt.check(syncopt.load_case())]
    [True]
    """
    return [Result(g) for g in _core.check(_core_case(case), _gear(gear), list(oil_temps_c), _threads(threads),
                                           float(fix_margin_pct), dict(tolerances or {}))]


def compare(a: "CaseOrPath", b: "CaseOrPath", gear: Optional[int] = None, oil_temps_c: Sequence[float] = (), threads: int = 0) -> Result:
    """Two variants of a design side by side per gear: ``syncopt check --compare A B --json``.

    Parameters
    ----------
    a, b : Case or str or os.PathLike
        The variants; B must hold every compared gear of A.
    gear : int, optional
        None: every gear of A.
    oil_temps_c : sequence of float, optional
        Drag-map oil temperatures [degC]; empty: each case's ``constraints.oil_temps_c``.
    threads : int
        Workers (0: all cores).

    Returns
    -------
    Result
        a, b (the sources), gears: per gear its verdict and engagement time in each, every
        constraint's margins and their difference, and the case keys that differ.

    Raises
    ------
    ValueError
        A gear B lacks when ``gear`` names it, or a temperature outside [-50, 150] degC.
    CaseError
        A gear of A that B lacks when every gear is compared.

    Examples
    --------
    >>> a = syncopt.load_case()
    >>> [g["changed"][0]["key"] for g in syncopt.compare(a, a.with_overrides({"cone.angle_deg": 7.5})).gears]
    ['cone.angle_deg']
    """
    return Result(_core.compare(_core_case(a, "a"), _core_case(b, "b"), _gear(gear), list(oil_temps_c), _threads(threads)))


def drag_map(case: CaseOrPath, gear: Optional[int] = None, oil_temps_c: Sequence[float] = (), speeds: int = 50) -> list:
    """A gear's drag map: the points of ``syncopt dragmap --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        None: the default gear.
    oil_temps_c : sequence of float, optional
        Oil temperatures [degC]; empty: the case's oil.
    speeds : int
        Engine speeds from idle to maximum (2 to 1000).

    Returns
    -------
    list of Result
        One per shift into the gear, engine speed and temperature: the drag opposing synchronisation.

    Examples
    --------
    >>> len(syncopt.drag_map(syncopt.load_case("cases/dct6.toml"), gear=4, speeds=5)) > 0
    True
    """
    return [Result(p) for p in _core.drag_map(_core_case(case), _gear(gear), list(oil_temps_c), _whole("speeds", speeds, 0))]


def optimise(case: CaseOrPath, gear: Optional[int] = None, solver: str = "nlopt", objective: str = "design", algorithm: str = "",
             cones: str = "", starts: int = 1, seed: int = 1, alignments: int = 8, max_evaluations: int = 300,
             threads: int = 0, progress: Progress = None) -> list:
    """The fastest feasible geometry of each gear (or one): the gears of ``syncopt optimise --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        None: every gear.
    solver : {"nlopt", "ipopt", "both"}
    objective : {"design", "mean", "worst"}
        The design shift's time, or the envelope's weighted mean or worst time.
    algorithm : {"", "cobyla", "slsqp", "isres"}
        NLopt's algorithm ("": COBYLA).
    cones : {"", "1", "2", "3", "auto"}
        "": the case's cone count.
    starts, seed, alignments, max_evaluations, threads : int
        As the command's options of those names.
    progress : None, True or callable
        As for :func:`simulate_batch`, counting evaluations against the budget (every solve at
        its cap); the last call is ``(evaluations, evaluations)``.

    Returns
    -------
    list of Result
        Per gear and solver: design, objective_s, margins, active constraints, the manufacturable design, ...

    Raises
    ------
    ValueError
        A word or number outside the accepted ones, naming them.
    KeyboardInterrupt
        Ctrl-C, after the evaluation running then.

    Examples
    --------
    >>> best = syncopt.optimise(syncopt.load_case(), gear=4, max_evaluations=20)[0]
    >>> best.objective_s < best.baseline_objective_s
    True
    """
    core = _core_case(case)

    def call(update: Any) -> list:
        return _core.optimise(core, _gear(gear), solver, objective, algorithm, cones, _whole("starts", starts, 0), _whole("seed", seed, 0, 2**32 - 1),
                              _whole("alignments", alignments, 0), _whole("max_evaluations", max_evaluations, 0), _threads(threads), update)

    return [Result(g) for g in _with_progress(progress, "optimise", call)]


def _calibration_case(case: Union[Case, PathLike, None]) -> tuple:
    if isinstance(case, Case):
        return case.path, dict(case.overrides)
    return _path_text(case, "case"), {}


def calibrate(traces: PathLike, fit: Sequence[str], case: Union[Case, PathLike, None] = None, loss: str = "none",
              loss_scale: float = 3.0, max_iterations: int = 50, max_simulations: int = 5000, threads: int = 0) -> Result:
    """Fit case values to the measured traces of a manifest: the result of ``syncopt calibrate --json``.

    Parameters
    ----------
    traces : str or os.PathLike
        The manifest (TOML) listing the traces, their operating points, noise and tolerances.
    fit : sequence of str
        Case keys to fit, each optionally with bounds in its file unit: ``"KEY"`` or ``"KEY=LOW:HIGH"``.
    case : Case or str or os.PathLike, optional
        The case (its file and overrides) or a case file; None: the bundled one.
    loss : {"none", "huber", "cauchy"}
        Robust loss for outliers; ``loss_scale`` (0.1-100 standard deviations) is where it begins.
    max_iterations, max_simulations : int
        Budgets per stage (1-1000 and 10-1000000).
    threads : int
        Workers for a Jacobian's columns (0: all cores).

    Returns
    -------
    Result
        ``status``, ``values`` (each with ``value``, ``standard_error``, ``interval_95``),
        ``correlation``, ``warnings``, ``traces``, ...

    Raises
    ------
    CaseError
        A bad trace, manifest or override, naming the file, line and column.
    ValueError
        An unknown key or bound in ``fit``, or an option outside its range.
    KeyboardInterrupt
        On Ctrl-C, within about a second.

    Examples
    --------
    >>> fit = syncopt.calibrate("tests/data/calibration/manifest.toml",
    ...                         ["cone.friction_dynamic", "actuator.apply_orifice_diameter_mm", "actuator.solenoid_delay_ms"])
    >>> fit.status
    'converged'
    """
    path, overrides = _calibration_case(case)
    if isinstance(fit, str):
        raise TypeError("fit must be a list of case keys, e.g. ['cone.friction_dynamic'], not one str")
    return Result(_core.calibrate(_path_text(traces, "manifest"), list(fit), path, overrides, loss, loss_scale,
                                  _whole("max_iterations", max_iterations, 0), _whole("max_simulations", max_simulations, 0),
                                  _threads(threads)))


def validate(traces: PathLike, case: Union[Case, PathLike, None] = None) -> Result:
    """Compare the measured traces of a manifest with the case as it is: ``syncopt validate --json``.

    Parameters
    ----------
    traces : str or os.PathLike
        The manifest; the trigger offsets it marks ``fit_time_offset`` are fitted alone.
    case : Case or str or os.PathLike, optional
        The case or a case file; None: the bundled one.

    Returns
    -------
    Result
        ``validated`` (every simulated shift engaged and every stated tolerance met),
        ``tolerance_given``, ``within_tolerance`` (None where the manifest states none) and per
        trace its errors (each channel's RMS also over the given noise) and phase ends.

    Raises
    ------
    CaseError
        A bad trace, manifest or override.

    Examples
    --------
    >>> syncopt.validate("tests/data/calibration/manifest.toml").within_tolerance
    False
    """
    path, overrides = _calibration_case(case)
    return Result(_core.validate(_path_text(traces, "manifest"), path, overrides))


def assumptions(case: CaseOrPath, gear: Optional[int] = None, range_pct: float = 20.0,
                ranges: Optional[Mapping[str, Sequence[float]]] = None, alignments: int = 8, threads: int = 0) -> Result:
    """Which of the case's assumed values can change a gear's verdict: ``syncopt assumptions --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
        Its file's markings say which values are assumed.
    gear : int, optional
        None: every gear.
    range_pct : float
        +- of each assumed value where ``ranges`` gives none [%] (0.1-90).
    ranges : mapping of str to (low, high), optional
        A key's range in its file unit, e.g. ``{"cone.friction_static": (0.1, 0.13)}``.
    alignments : int
        Tooth alignments of the design shift in the linear screen (1-64).
    threads : int
        Workers (0: all cores).

    Returns
    -------
    Result
        case, relative_range, assumptions (ranked: key, value, low, high, changes_verdict, share,
        gears), skipped, check_reruns.

    Raises
    ------
    ValueError
        A range outside the key's accepted range, a key not assumed, or a count out of range.

    Examples
    --------
    >>> a = syncopt.assumptions(syncopt.load_case(), range_pct=10)
    >>> a.relative_range, len(a.assumptions) > 20
    (0.1, True)
    """
    case = _as_case(case)  # its file and overrides are what is screened
    return Result(_core.assumptions(case, _gear(gear), float(range_pct), dict(ranges or {}), _whole("alignments", alignments, 0),
                                    _threads(threads)))


def prices(case: CaseOrPath, gear: Optional[int] = None, objective: str = "design", alignments: int = 8, max_evaluations: int = 300,
           threads: int = 0) -> Result:
    """What each limit costs at each gear's optimum: ``syncopt prices --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        None: every gear.
    objective : {"design", "mean"}
    alignments : int
        Tooth alignments of the design objective (1-64).
    max_evaluations : int
        Per solve (10-100000).
    threads : int
        Workers for each solve's finite differences (0: all cores).

    Returns
    -------
    Result
        case, objective, gears: per gear its optimum and ``prices`` (kind, what, step, unit,
        change_s, multiplier_change_s), or its ``least_violation`` where none is feasible.

    Raises
    ------
    ValueError
        objective "worst" (a worst case has no multipliers to price) or a count out of range.

    Examples
    --------
    >>> g = syncopt.prices(syncopt.load_case(), max_evaluations=10).gears[0]
    >>> g["gear"], g["feasible"], {p["kind"] for p in g["prices"]} <= {"bound", "condition", "parameter"}
    (4, True, True)
    """
    return Result(_core.prices(_core_case(case), _gear(gear), objective, _whole("alignments", alignments, 0),
                               _whole("max_evaluations", max_evaluations, 0), _threads(threads)))


def sensitivity(case: CaseOrPath, gear: Optional[int] = None, objective: str = "design", alignments: int = 8,
                relative_step: float = 1e-3, threads: int = 0) -> list:
    """Derivatives and elasticities of the objective and every margin: the gears of ``syncopt sensitivity --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        None: every gear.
    objective : {"design", "mean", "worst"}
    alignments : int
        Tooth alignments of the design objective (1-64).
    relative_step : float
        The difference step relative to each value (1e-6 to 0.05).
    threads : int
        Workers, one gear each (0: all cores).

    Returns
    -------
    list of Result
        Per gear: objective_s, margins, and ``parameters`` ranked by |elasticity| (key, unit,
        value, d_objective, its error, elasticity, d_margins).

    Examples
    --------
    >>> g = syncopt.sensitivity(syncopt.load_case())[0]
    >>> g.gear, g.parameters[0]["key"] in [p["key"] for p in g.parameters]
    (4, True)
    """
    return [Result(g) for g in _core.sensitivity(_core_case(case), _gear(gear), objective, _whole("alignments", alignments, 0), relative_step, _threads(threads))]


def window(case: CaseOrPath, gear: Optional[int] = None, vars: Sequence[str] = ("cone.angle_deg", "chamfer.angle_deg"), fine: int = 81,
           coarse: int = 11, search: bool = True, threads: int = 0) -> list:
    """Each gear's design window in the plane of two design variables: ``syncopt window --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        None: every gear.
    vars : pair of str
        The plane's two design variables (case keys or names).
    fine, coarse : int
        Grid points a side for the closed-form (5-401) and the simulated conditions (3-41).
    search : bool
        Also search the plane's fastest and nearest feasible designs.
    threads : int
        Workers for a grid's simulations (0: all cores).

    Returns
    -------
    list of Result
        Per gear: the axes, each condition's zero-margin polylines, the feasible share of the
        plane, the case's design, the plane's optimum and the nearest feasible design.

    Examples
    --------
    >>> w = syncopt.window(syncopt.load_case(), fine=21, coarse=5, search=False)[0]
    >>> w.x["key"], 0 <= w.feasible_fraction <= 1
    ('cone.angle_deg', True)
    """
    if isinstance(vars, str):
        raise TypeError("vars must be two design variables, e.g. ('cone.angle_deg', 'chamfer.angle_deg'), not one str")
    return [Result(w) for w in _core.window(_core_case(case), _gear(gear), list(vars), _whole("fine", fine, 0), _whole("coarse", coarse, 0), search, _threads(threads))]


def pareto(case: CaseOrPath, versus: str, gear: Optional[int] = None, points: int = 10, solver: str = "nlopt", objective: str = "design",
           alignments: int = 8, max_evaluations: int = 300, threads: int = 0) -> Result:
    """The front of the engagement time against a second measure: ``syncopt pareto --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    versus : {"friction_work", "peak_force", "cone_diameter"}
        The second measure: the severe shift's specific friction work, the design shift's peak
        sleeve force, or the mean cone diameter.
    gear : int, optional
        None: the default gear.
    points : int
        Points of the front, its two ends included (2-50).
    solver : {"nlopt", "ipopt", "both"}
        "both": the better answer per point.
    objective : {"design", "mean", "worst"}
    alignments, max_evaluations, threads : int
        As the command's options of those names.

    Returns
    -------
    Result
        ``front`` (each point's design, objective_s, measure, epsilon, solver, status),
        ``trade_off``, ``knee``, ``baseline``, ``solves``, ``dropped``.

    Raises
    ------
    ValueError
        A word or number outside the accepted ones.
    KeyboardInterrupt
        Ctrl-C, after the evaluation running then.

    Examples
    --------
    >>> f = syncopt.pareto(syncopt.load_case(), "cone_diameter", points=2, max_evaluations=30)
    >>> f.solves, len(f.front) >= 1
    (3, True)
    """
    return Result(_core.pareto(_core_case(case), versus, _gear(gear), _whole("points", points, 0), solver, objective, _whole("alignments", alignments, 0),
                               _whole("max_evaluations", max_evaluations, 0), _threads(threads)))


def whatif(case: CaseOrPath, oil_temps_c: Sequence[float], gear: Optional[int] = None, threads: int = 0) -> Result:
    """Each gear at other oil temperatures beside the nominal one: ``syncopt whatif --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    oil_temps_c : sequence of float
        Oil temperatures [degC] (-50 to 150) beside the case's nominal one.
    gear : int, optional
        None: every gear.
    threads : int
        Workers, one gear and temperature each (0: all cores).

    Returns
    -------
    Result
        ``temperatures_c`` (the nominal first) and per gear ``by_temperature`` (verdict, times,
        the failing checks, those that flipped against the nominal, a failing one's fixes and
        drag relief) and the ``fixes`` found at every temperature.

    Raises
    ------
    ValueError
        No temperature, or one outside the range or not finite.

    Examples
    --------
    >>> w = syncopt.whatif(syncopt.load_case("cases/dct6.toml"), [-20], gear=4)
    >>> [(t["oil_temp_c"], t["feasible"]) for t in w.gears[0]["by_temperature"]]
    [(40.0, True), (-20.0, False)]
    """
    return Result(_core.whatif(_core_case(case), list(oil_temps_c), _gear(gear), _threads(threads)))


class Study(Result):
    """A study: the summary of ``syncopt study --json`` and, in ``rows``, every sample's row.

    ``rows`` holds the columns of ``study.csv`` as NumPy arrays: numbers as floats (NaN where a
    cell is empty: a time not reached), text (``outcome``, ``final_phase``, ...) as str.

    Examples
    --------
    >>> s = syncopt.study(syncopt.load_case(), ["cone.friction_dynamic=normal:0.005"], samples=50, seed=2)
    >>> s.samples, len(s.rows["cone.friction_dynamic"]), s.feasible["count"] <= 50
    (50, 50, True)
    """

    __slots__ = ()

    @property
    def rows(self) -> dict:
        """Every sample's row (the columns of study.csv) as NumPy arrays."""
        return self._fields["rows"]


def _csv_columns(path: str) -> dict:
    import csv

    import numpy

    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cells = [[] for _ in header]
        for row in reader:
            for i, cell in enumerate(row):
                cells[i].append(cell)
    columns = {}
    for name, values in zip(header, cells):
        try:
            columns[name] = numpy.array([float(v) if v != "" else float("nan") for v in values])
        except ValueError:
            columns[name] = numpy.array(values)
    return columns


def study(case: CaseOrPath, vary: Sequence[str], samples: int = 1000, seed: int = 1, sampling: str = "mc", gear: Optional[int] = None,
          alignment_rad: Optional[float] = None, margins: bool = False, out_dir: Optional[PathLike] = None, threads: int = 0,
          progress: Progress = None) -> Study:
    """Monte Carlo or a design of experiments over uncertain case values: ``syncopt study``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    vary : sequence of str
        The uncertain keys, in their file units: ``"KEY=normal:SD"`` (mean: the case's value),
        ``"KEY=uniform:LOW:HIGH"``, ``"KEY=values:A,B,..."``.
    samples : int
        Number of samples (a full factorial: every combination).
    seed : int
        Seed of the counter-based generator: the same seed, the same samples.
    sampling : {"mc", "lhs", "factorial"}
    gear : int, optional
        None: the default gear.
    alignment_rad : float, optional
        Fix the tooth alignment [rad]; None: uniform over one pitch.
    margins : bool
        Also each sample's cone-lock, blocking and geometry margins.
    out_dir : str or os.PathLike, optional
        Keep the rows there (``study.csv`` and ``study.fingerprint``, as ``--out DIR``); None: a
        temporary directory, removed once the rows are read.
    threads : int
        Workers (0: all cores); the rows are the same for any count.
    progress : None, True or callable
        As for :func:`simulate_batch`, counting samples.

    Returns
    -------
    Study
        The summary (feasible share with its interval, outcomes, time quantiles, influences,
        margins) and ``rows``.

    Raises
    ------
    ValueError
        A bad ``vary`` entry, sampling or number.
    KeyboardInterrupt
        Ctrl-C within about a second; with ``out_dir`` the rows written so far stay.

    Examples
    --------
    >>> s = syncopt.study(syncopt.load_case(), ["cone.angle_deg=uniform:6:8"], samples=20)
    >>> s.sampling, s.samples, len(s.rows["outcome"])
    ('mc', 20, 20)
    """
    import tempfile

    if isinstance(vary, str):
        raise TypeError("vary must be a list of uncertain keys, e.g. ['cone.friction_dynamic=normal:0.005'], not one str")
    samples = _whole("samples", samples, 1, 10**9)
    seed = _whole("seed", seed, 0, 2**64 - 1)
    core = _core_case(case)

    def run(directory: str) -> Study:
        os.makedirs(directory, exist_ok=True)
        rows = os.path.join(directory, "study.csv")
        if os.path.exists(rows):
            raise ValueError(f"{rows} exists: give a new or empty out_dir (the command line's --resume continues a study)")

        def call(update: Any) -> dict:
            return _core.study(core, list(vary), samples, seed, sampling, _gear(gear), alignment_rad, margins, rows, _threads(threads), update)

        fields = _with_progress(progress, "study", call)
        fields["rows"] = _csv_columns(rows)
        return Study(fields)

    if out_dir is not None:
        return run(_path_text(out_dir, "out_dir"))
    with tempfile.TemporaryDirectory(prefix="syncopt_study_") as directory:
        result = run(directory)
    result._fields.pop("csv")  # gone with its directory
    return result


def report(case: CaseOrPath, out_dir: PathLike, gear: Optional[int] = None, oil_temps_c: Sequence[float] = (), threads: int = 0,
           fix_margin_pct: float = 0.0, tolerances: Optional[Mapping[str, float]] = None) -> list:
    """Write the feasibility report of ``syncopt check --out DIR``: report.html, report.md, check.json, figures.

    Parameters
    ----------
    case : Case or str or os.PathLike
    out_dir : str or os.PathLike
        A new or empty directory (made if missing), or an earlier result set syncopt wrote (it is
        replaced whole, as the CLI's ``--out``: a notebook cell can run twice); the report's files
        go there, written whole or not at all.
    gear : int, optional
        None: every gear.
    oil_temps_c : sequence of float, optional
        Drag-map oil temperatures [degC]; empty: the case's ``constraints.oil_temps_c``.
    threads : int
        Workers (0: all cores).
    fix_margin_pct, tolerances
        What a failing gear's fixes must hold, as for :func:`check`.

    Returns
    -------
    list of str
        The paths written, report.html first after report.md.

    Raises
    ------
    ValueError
        ``out_dir`` exists and is not an empty directory, or a temperature outside its range.

    Examples
    --------
    >>> import os, tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     written = syncopt.report(syncopt.load_case(), os.path.join(tmp, "report"))
    ...     [os.path.basename(p) for p in written[:3]]
    ['report.md', 'report.html', 'check.json']
    """
    directory = _path_text(out_dir, "out_dir")
    _core.check_result_dir(directory)  # before the work: new, empty, or an earlier result set (replaced whole)
    files = _core.feasibility_report(_core_case(case), _gear(gear), list(oil_temps_c), _threads(threads),
                                     float(fix_margin_pct), dict(tolerances or {}))
    return _core.write_result_set(directory, files)


def maps(case: CaseOrPath, gear: Optional[int] = None) -> Result:
    """The design's dimensionless torques Pi_C (cone) and Pi_I (indexing): ``syncopt maps --json``.

    Parameters
    ----------
    case : Case or str or os.PathLike
    gear : int, optional
        None: the default gear.

    Returns
    -------
    Result
        ``design``: cone and chamfer angles and frictions, the radius ratio R_I / R_C, ``pi_c``
        and ``pi_i`` (docs/model.md); and what the command's maps span.

    Examples
    --------
    >>> d = syncopt.maps(syncopt.load_case()).design
    >>> d["cone_angle_deg"], d["pi_c"] > 0
    (7.0, True)
    """
    return Result(_core.maps(_core_case(case), _gear(gear)))


def duty(case: CaseOrPath, cycle: Optional[PathLike] = None, accelerating_m_s2: float = 0.1, decelerating_m_s2: float = 0.1,
         counts: Optional[PathLike] = None) -> Result:
    """A drive cycle's synchroniser engagements per gear and direction: ``syncopt duty --json``.

    The DCT preselects the next gear on the idle half, up while the vehicle accelerates and down
    while it decelerates (docs/model.md section 13); a driver shift to the gear preselected
    engages no synchroniser. Or a fleet logger's counts per km, expanded over 1,000 km
    (``--counts``, docs/model.md (M50)).

    Parameters
    ----------
    case : Case or str or os.PathLike
        Its transmission gives the gears and which input shaft carries each.
    cycle : str or os.PathLike
        The gear trace: CSV with ``time_s``, ``gear`` (0: neutral), ``vehicle_speed_kmh``, and
        ``engine_speed_rpm``, ``oil_temp_c`` where logged.
    accelerating_m_s2, decelerating_m_s2 : float
        The intent is up above the first acceleration, down below minus the second, unchanged
        between; each in [0.01, 2] m/s^2.
    counts : str or os.PathLike, optional
        Instead of ``cycle``: CSV with ``gear``, ``direction`` (``up``, ``down``, ``neutral``),
        ``engagements_per_km``, ``engine_speed_rpm``, and ``oil_temp_c``, ``from_other_side``
        (0 or 1) where logged; one row per bin.

    Returns
    -------
    Result
        ``engagements``, ``engagements_per_km``, ``distance_km``, ``driver_shifts``, ``life_km``,
        and per gear (``gears``) its synchroniser and shaft, engagements ``up`` and ``down``, each
        per km and over the life, how many were preselections and shifts and how many crossed
        from the sleeve's other side, the mean and largest slip from the idle shaft's equilibrium
        (``mean_slip_rpm``, ``max_slip_rpm``), the friction work (``friction_work_kj``, per km,
        ``friction_work_mj_over_life``; docs/model.md (M43)) and the engine-speed and
        oil-temperature distributions (``engine_speed_bins_rpm``, ``oil_temperature_bins_c``).

    Raises
    ------
    CaseError
        The gear trace or counts: its file, line and column.
    ValueError
        A threshold outside its range; neither or both of ``cycle`` and ``counts``.

    Examples
    --------
    >>> import os
    >>> cycle = os.path.join(os.path.dirname(syncopt.default_case_path()), "cycles", "example_cycle.csv")
    >>> d = syncopt.duty(syncopt.load_case(os.path.join(os.path.dirname(cycle), "..", "dct6.toml")), cycle)
    >>> len(d.gears), d.engagements == sum(g["up"] + g["down"] for g in d.gears)
    (6, True)
    >>> d.gears[2]["synchroniser"], d.gears[2]["friction_work_kj_per_km"] > 0
    ('S13', True)
    """
    return Result(_core.duty(_core_case(case), _path_text(cycle, "cycle"), float(accelerating_m_s2), float(decelerating_m_s2),
                             _path_text(counts, "counts")))


def life(case: CaseOrPath, cycle: Optional[PathLike] = None, counts: Optional[PathLike] = None, km: Optional[float] = None,
         accelerating_m_s2: float = 0.1, decelerating_m_s2: float = 0.1) -> Result:
    """Each gear's lining over a life of a drive cycle: ``syncopt life --json``.

    The cycle's (or counts') friction work per km wears each lined gear's cone stack
    (docs/model.md section 18): each surface takes its torque's share of the work (M51), wears
    k_E W / A deep, and the stack uses the depths over sin(alpha) of its axial reserve (M52); the
    life ends at the least reserve or the coating worn through (M53).

    Parameters
    ----------
    case : Case or str or os.PathLike
        A transmission with a ``[lining]`` on at least one gear and ``vehicle.tyre_rolling_radius_mm``.
    cycle, counts : str or os.PathLike
        The gear trace or the engagement counts, as :func:`duty` reads them (exactly one).
    km : float, optional
        The distance to judge, in [1, 1e7] km; default the case's ``vehicle.life_km``.
    accelerating_m_s2, decelerating_m_s2 : float
        The preselection rule's thresholds, as for :func:`duty`.

    Returns
    -------
    Result
        ``distance_km``, ``every_lined_gear_outlives``, ``first_worn_gear``, and per gear
        (``gears``) its ``friction_work_j_per_km`` and, where lined, ``surfaces``, ``energy_mj``,
        ``reserve_used_mm``, ``reserve_left_mm``, ``coating_left_mm``, ``km_to_wear_out`` (None:
        never), ``ends_by``, ``outlives`` and ``cone_lock_end_of_life`` (``margin``, ``value``,
        ``limit``, ``satisfied``, ``detail``: the worn cone's lock as ``check`` judges it, (M58)),
        ``blocking_end_of_life`` (the same keys: the worn ring's blocking at its worn dynamic friction, (M63));
        ``worn_design_shift`` (``teeth_reached``, ``outcome``, ``engagement_time_s``: the design
        shift worn to its end of life, (M62)); with a hot body and a burst in the lining, ``burst`` (per shift ``bulk_before_c``,
        ``peak_c``; ``peak_c``, ``first_over_shift``, ``flash_k``, ...) and ``ring_temperature``
        (as ``cone_lock_end_of_life``, (M60)); ``duty``: :func:`duty`'s result.

    Raises
    ------
    CaseError
        The gear trace or counts: its file, line and column.
    ValueError
        An option outside its range; a case without a lining or a life distance.

    Examples
    --------
    >>> import os
    >>> cycle = os.path.join(os.path.dirname(syncopt.default_case_path()), "cycles", "example_cycle.csv")
    >>> r = syncopt.life(syncopt.load_case(os.path.join(os.path.dirname(cycle), "..", "dct6_lined.toml")), cycle)
    >>> r.first_worn_gear, r.gears[0]["ends_by"], len(r.gears[0]["surfaces"])
    (1, 'wear_reserve', 3)
    """
    kilometres = None if km is None else float(km)
    return Result(_core.life(_core_case(case), _path_text(cycle, "cycle"), _path_text(counts, "counts"), kilometres,
                             float(accelerating_m_s2), float(decelerating_m_s2)))


def check_transmission(case: CaseOrPath, cycle: Optional[PathLike] = None, accelerating_m_s2: float = 0.1, decelerating_m_s2: float = 0.1,
                       threads: int = 0, progress: Progress = None, counts: Optional[PathLike] = None) -> Result:
    """The whole transmission over a drive cycle: ``syncopt check --transmission --json``.

    Every synchroniser side judged over the shifts the cycle makes into it, at the case's
    envelope temperatures, hot and cold by the envelope's rule, with every constraint
    (docs/model.md section 16).

    Parameters
    ----------
    case : Case or str or os.PathLike
        A transmission with an ``[envelope]`` (its temperatures, corners and time limits) and
        ``vehicle.tyre_rolling_radius_mm``.
    cycle : str or os.PathLike
        The gear trace, as :func:`duty` reads it.
    accelerating_m_s2, decelerating_m_s2 : float
        The preselection rule's thresholds, as for :func:`duty`.
    counts : str or os.PathLike, optional
        Instead of ``cycle``: engagement counts, as :func:`duty` reads them.
    threads : int
        Workers; 0: every core.
    progress : None, True or callable
        progress(done, total) over the sides.

    Returns
    -------
    Result
        ``feasible``, ``acceptance`` (the rule in words), ``mean_time_ms`` (the cycle-weighted
        mean, (M45)), ``worst`` (``gear``, ``point``, ``time_ms``), ``oil_temps_c``, per side
        (``sides``) its verdict, weight, cycle shifts (``crossings``: those from the sleeve's
        other gear, and which directions start there, (M47)) and ``cells`` per temperature, and each
        synchroniser's verdict (``synchronisers``); ``duty``: :func:`duty`'s result.

    Raises
    ------
    CaseError
        The gear trace: its file, line and column.
    ValueError
        A threshold outside its range; a case without envelope temperatures or tyre radius.

    Examples
    --------
    >>> import os
    >>> cycle = os.path.join(os.path.dirname(syncopt.default_case_path()), "cycles", "example_cycle.csv")
    >>> t = syncopt.check_transmission(syncopt.load_case(os.path.join(os.path.dirname(cycle), "..", "dct6.toml")), cycle)
    >>> len(t.sides), [s["name"] for s in t.synchronisers if s["feasible"]]
    (6, ['S24', 'S5', 'S6'])
    """
    core, path, counted = _core_case(case), _path_text(cycle, "cycle"), _path_text(counts, "counts")

    def call(update: Any) -> Any:
        return _core.check_transmission(core, path, float(accelerating_m_s2), float(decelerating_m_s2), _threads(threads), update, counted)

    return Result(_with_progress(progress, "check_transmission", call))


def optimise_transmission(case: CaseOrPath, cycle: Optional[PathLike] = None, solver: str = "both", objective: str = "mean", max_evaluations: int = 300,
                          alignments: int = 8, threads: int = 0, progress: Progress = None, cones: str = "",
                          counts: Optional[PathLike] = None) -> Result:
    """Every synchroniser side at once over a drive cycle: ``syncopt optimise --transmission --json``.

    Each side's cone and chamfer geometry its own, each synchroniser's spline pitch diameter one
    variable, the objective the cycle-weighted mean (docs/model.md section 17); beside it each
    side alone, the lower bound.

    Parameters
    ----------
    case : Case or str or os.PathLike
        A transmission with ``[synchronisers]`` (its shared splines) and
        ``vehicle.tyre_rolling_radius_mm``; for ``mean``, an ``[envelope]``.
    cycle : str or os.PathLike
        The gear trace, as :func:`duty` reads it.
    solver : str
        ``nlopt``, ``ipopt`` or ``both``.
    objective : str
        ``mean`` (each side over its cycle shifts), ``design`` (each side's design shift), both
        weighted by the cycle, or ``worst`` (the slowest of every side's cycle shifts, (M49)).
    max_evaluations : int
        Per side and solve.
    alignments : int
        Tooth alignments of the design objective.
    threads : int
        Workers; 0: every core.
    progress : None, True or callable
        progress(done, total) over the solves.
    cones : str
        ``""`` (each side's case count), ``"1"``, ``"2"``, ``"3"`` or ``"auto"``: each side's
        counts tried alone, its best kept for the joint problem (``--cones``).
    counts : str or os.PathLike, optional
        Instead of ``cycle``: engagement counts, as :func:`duty` reads them.

    Returns
    -------
    Result
        ``variables``, ``actuator_variables`` (the bounded supplies and pistons, (M48): name,
        case value and each back end's), ``lower_bound_ms``, ``cost_ms``, ``cost_fraction``,
        ``agreement_fraction``, ``best``, per side (``sides``) its weight and its design and time
        alone and in each joint answer, and per back end (``solves``) its status, objective,
        feasibility, the side evaluations the structure ran against those it saved, and the
        conditions its answer fails.

    Raises
    ------
    CaseError
        The gear trace: its file, line and column.
    ValueError
        An option outside its range.

    Examples
    --------
    >>> import os
    >>> cycle = os.path.join(os.path.dirname(syncopt.default_case_path()), "cycles", "example_cycle.csv")
    >>> dct6 = syncopt.load_case(os.path.join(os.path.dirname(cycle), "..", "dct6.toml"))
    >>> r = syncopt.optimise_transmission(dct6, cycle, solver="ipopt", objective="design", max_evaluations=10, alignments=1)
    >>> len(r.variables), [s["backend"] for s in r.solves], r.actuator_variables[0]["name"]
    (28, ['ipopt'], 'input_shaft1.supply_pressure_bar')
    """
    core, path, counted = _core_case(case), _path_text(cycle, "cycle"), _path_text(counts, "counts")

    def call(update: Any) -> Any:
        return _core.optimise_transmission(core, path, str(solver), str(objective), _whole("max_evaluations", max_evaluations, 0),
                                           _whole("alignments", alignments, 0), _threads(threads), update, str(cones), counted)

    return Result(_with_progress(progress, "optimise_transmission", call))
