"""Drop-test records: time histories from a CSV file, the test conditions from ``RECORD.json`` beside it.

**The CSV file.**  A header line, then one sample per line; fields separated by ``,`` (``;`` and
tab are accepted), blank lines and ``#`` comments ignored, numbers parsed by :func:`float` only.
The header names a time column — ``time [ms]`` (any time unit in brackets or parentheses),
``time_s``, ``time`` or ``t`` (seconds) — and any of the channels of :data:`CHANNELS`, each
with its unit in brackets (``stroke [mm]``, ``tyre_force [kN]``, ``body_acceleration [m/s^2]``;
without one the column is SI).  Units are converted by :mod:`gearunits` (pint), the one unit
handling; a unit that pint does not know, or one of another dimension (``stroke [kN]``), is
refused naming the column.  Time zero is touchdown, the drop test's initial state
(docs/theory/drop-test.md); samples before it are refused.  Any sampling rate and length, also
non-uniform; the time must increase strictly.

**The conditions.**  ``RECORD.json`` in the CSV's folder holds ``sink_speed_m_s`` (required) and
optionally ``lift_ratio`` (λ, default the gear's ``lam``), ``mass_kg`` (the drop mass on the gear,
``m1``), ``pin`` and ``tyre_curve`` (CSV tables of the metering pin and the tyre's static curve,
file names relative to the folder, read as ``--pin`` / ``--tyre-curve`` read them).  A number is
SI; a string ``"<number> <unit>"`` is converted (``"10 ft/s"``).  A folder holding several records
keys their conditions by CSV file name: ``{"records": {"drop_250.csv": {...}, "drop_305.csv": {...}}}``.
For a single record the sink speed and lift ratio may come from the caller instead
(``--sink-speed``, ``--lift-ratio``).

**Refused**, each with :class:`RecordError` naming the file (and line, column): a path that is
not a regular file (a directory, a FIFO, a device), a file over :data:`MAX_RECORD_BYTES` or
:data:`MAX_RECORD_ROWS`, an empty file or one data row, a missing or non-numeric sample, NaN or
infinite values, time not strictly increasing or before touchdown, an unknown column or unit, a
channel given twice, and missing or malformed conditions.
"""

from __future__ import annotations

import json
import math
import os
import re
import stat
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..io.textfile import read_bounded_text

#: largest record file [bytes] and sample count read (a 10 s record at 100 kHz fits)
MAX_RECORD_BYTES = 100_000_000
MAX_RECORD_ROWS = 1_000_000
#: largest RECORD.json [bytes]
MAX_CONDITIONS_BYTES = 1_000_000

_FORCE = {"[mass]": 1, "[length]": 1, "[time]": -2}
#: channel name -> (dimension {base: exponent}, SI unit, meaning); the model output of the same name,
#: except body_displacement, the state z1
CHANNELS = {
    "stroke": ({"[length]": 1}, "m", "strut stroke s from full extension, compression positive"),
    "strut_force": (_FORCE, "N", "axial strut force, compression positive"),
    "tyre_force": (_FORCE, "N", "tyre force (the rig's platform load)"),
    "body_displacement": ({"[length]": 1}, "m", "sprung-mass vertical displacement z1, up positive, from the "
                                               "drop-test datum (z1(0) = the top-out preload)"),
    "body_acceleration": ({"[length]": 1, "[time]": -2}, "m/s^2", "sprung-mass vertical acceleration, up positive"),
    "wheel_acceleration": ({"[length]": 1, "[time]": -2}, "m/s^2", "unsprung-mass vertical acceleration, up positive"),
}
_TIME_NAMES = ("time", "t")
_CONDITIONS = ("sink_speed_m_s", "lift_ratio", "mass_kg", "pin", "tyre_curve")
_HEADER = re.compile(r"^(?P<name>[^\[\]()]*?)\s*(?:[\[(](?P<unit>[^\[\]()]*)[\])])?$")


class RecordError(InputError):
    """A drop-test record (its CSV file or its ``RECORD.json``) is malformed or cannot be read."""


@dataclass(frozen=True, eq=False)
class Record:
    """One drop test as recorded: sample times, channels in SI units and the test conditions.

    Parameters
    ----------
    t : array_like, shape (K,)
        Sample times [s] from touchdown, K >= 2, strictly increasing, t[0] >= 0.
    channels : dict of str to array_like, shape (K,)
        Recorded channels by name (:data:`CHANNELS`) [SI], finite.
    sink_speed : float
        Sink speed v0 > 0 at touchdown [m/s].
    lift_ratio : float, optional
        Wing lift λ >= 0 [-] (None: the gear's ``lam``).
    mass : float, optional
        Drop mass on the gear m1 > 0 [kg] (None: the gear's ``m1``).
    tables : dict, optional
        Gear table columns of this test (``pin_s``, ``pin_a``, ``tyre_d``, ``tyre_f``, ``tyre_table``).
    name : str
        A label (the file name).

    Raises
    ------
    RecordError
        Any value outside the rules above.
    """

    t: np.ndarray
    channels: dict
    sink_speed: float
    lift_ratio: float | None = None
    mass: float | None = None
    tables: dict = field(default_factory=dict)
    name: str = "record"

    def __post_init__(self):
        t = _array("t", self.t, self.name)
        if t.size < 2:
            raise RecordError(f"{self.name}: a record needs at least 2 samples, got {t.size}")
        if t[0] < 0:
            raise RecordError(f"{self.name}: time must start at or after touchdown (t >= 0 s), got {t[0]!r} s; "
                              "shift the time axis so that t = 0 is touchdown and drop the samples before it")
        bad = np.flatnonzero(~(np.diff(t) > 0))
        if bad.size:
            k = int(bad[0]) + 1
            raise RecordError(f"{self.name}: time must increase strictly, sample {k + 1} ({t[k]!r} s) follows "
                              f"{t[k - 1]!r} s")
        if not isinstance(self.channels, dict) or not self.channels:
            raise RecordError(f"{self.name}: a record needs at least one channel of {', '.join(CHANNELS)}")
        chans = {}
        for c, v in self.channels.items():
            if c not in CHANNELS:
                raise RecordError(f"{self.name}: unknown channel {c!r}; channels: {', '.join(CHANNELS)}")
            chans[c] = _array(c, v, self.name, t.size)
        for name, value, rule, ok in (("sink_speed", self.sink_speed, "> 0 m/s", lambda v: v > 0),
                                      ("lift_ratio", self.lift_ratio, ">= 0", lambda v: v >= 0),
                                      ("mass", self.mass, "> 0 kg", lambda v: v > 0)):
            if value is None and name != "sink_speed":
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) or not math.isfinite(value) \
                    or not ok(value):
                raise RecordError(f"{self.name}: {name} must be a finite number {rule}, got {value!r}")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "channels", chans)
        object.__setattr__(self, "sink_speed", float(self.sink_speed))

    @property
    def t_end(self) -> float:
        """Last sample time [s]."""
        return float(self.t[-1])

    def conditions(self) -> dict:
        """The gear parameters this test sets: ``m1``, ``lam`` and the table columns given."""
        out = dict(self.tables)
        if self.mass is not None:
            out["m1"] = float(self.mass)
        if self.lift_ratio is not None:
            out["lam"] = float(self.lift_ratio)
        return out

    def describe(self) -> dict:
        """The record in a few numbers (JSON-ready): name, samples, span, conditions, channels."""
        return {"name": self.name, "samples": int(self.t.size), "t_start_s": float(self.t[0]), "t_end_s": self.t_end,
                "sink_speed_m_s": self.sink_speed, "lift_ratio": self.lift_ratio, "mass_kg": self.mass,
                "tables": sorted(self.tables), "channels": list(self.channels)}


def _array(name: str, value, where: str, size: int | None = None) -> np.ndarray:
    try:
        a = np.array(value, dtype=float).ravel()
    except (TypeError, ValueError):
        raise RecordError(f"{where}: {name} must be an array of numbers") from None
    if size is not None and a.size != size:
        raise RecordError(f"{where}: {name} has {a.size} samples, the time has {size}")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise RecordError(f"{where}: {name} sample {int(bad[0]) + 1} is {a[bad[0]]!r}; a record holds finite "
                          "numbers (drop or fill missing samples before fitting)")
    return a


def _column(field_text: str, where: str):
    """(name, factor to SI) of a header field."""
    from gearunits import UnitError, dimension_name, parse_unit

    m = _HEADER.match(field_text.strip())
    name, unit = (m.group("name").strip(), m.group("unit")) if m else (field_text.strip(), None)
    if unit is None and name == "time_s":
        return "time", 1.0
    if name in _TIME_NAMES:
        name, dim = "time", {"[time]": 1}
    elif name in CHANNELS:
        dim = CHANNELS[name][0]
    else:
        raise RecordError(f"{where}: unknown column {field_text.strip()!r}; a record has a time column (time [s], "
                          f"time_s) and channels {', '.join(CHANNELS)}, each with its unit in brackets")
    if unit is None:
        return name, 1.0
    try:
        factor, found = parse_unit(unit)
    except UnitError as exc:
        raise RecordError(f"{where}: column {field_text.strip()!r}: {exc}") from None
    if found != dim:
        raise RecordError(f"{where}: column {field_text.strip()!r}: expected {dimension_name(dim)}, found "
                          f"{dimension_name(found)}")
    return name, factor


def _regular_file(name: str, what: str) -> None:
    try:
        mode = os.stat(name).st_mode
    except OSError as exc:
        raise RecordError(f"cannot read {what} {name!r}: {exc.strerror or exc}") from None
    if not stat.S_ISREG(mode):
        kind = "a directory" if stat.S_ISDIR(mode) else "a FIFO" if stat.S_ISFIFO(mode) else "not a regular file"
        raise RecordError(f"cannot read {what} {name!r}: it is {kind}; a record is a regular CSV file")


def read_record_csv(path) -> tuple[np.ndarray, dict]:
    """The sample times [s] and channels [SI] of a record's CSV file (module docstring).

    Parameters
    ----------
    path : path-like

    Returns
    -------
    t : numpy.ndarray, shape (K,)
    channels : dict of str to numpy.ndarray, shape (K,)

    Raises
    ------
    RecordError
        See the module docstring.
    """
    name = os.fspath(path)
    _regular_file(name, "drop-test record")
    text = read_bounded_text(name, "drop-test record", MAX_RECORD_BYTES, RecordError)
    lines = [(i, raw.strip()) for i, raw in enumerate(text.splitlines(), start=1)]
    lines = [(i, s) for i, s in lines if s and not s.startswith("#")]
    if not lines:
        raise RecordError(f"{name}: the record is empty (expected a header line and at least 2 samples)")
    if len(lines) - 1 > MAX_RECORD_ROWS:
        raise RecordError(f"{name}: {len(lines) - 1} samples, more than the limit of {MAX_RECORD_ROWS:.0e}")
    delim = next((d for d in (",", ";", "\t") if d in lines[0][1]), ",")
    head_no, head = lines[0]
    cols = [_column(f, f"{name}, line {head_no}") for f in head.split(delim)]
    names = [c for c, _ in cols]
    for c in set(names):
        if names.count(c) > 1:
            raise RecordError(f"{name}, line {head_no}: column {c!r} is given {names.count(c)} times")
    if "time" not in names:
        raise RecordError(f"{name}, line {head_no}: no time column (time [s], time [ms], time_s)")
    if len(cols) < 2:
        raise RecordError(f"{name}, line {head_no}: no channel besides the time; channels: {', '.join(CHANNELS)}")
    data = np.empty((len(lines) - 1, len(cols)))
    for r, (no, line) in enumerate(lines[1:]):
        fields = line.split(delim)
        if len(fields) != len(cols):
            raise RecordError(f"{name}, line {no}: expected {len(cols)} fields ({', '.join(names)}), got {len(fields)}")
        for c, f in enumerate(fields):
            try:
                data[r, c] = float(f)
            except ValueError:
                what = "missing" if not f.strip() else f"not a number ({f.strip()!r})"
                raise RecordError(f"{name}, line {no}: {names[c]} is {what}") from None
            if not math.isfinite(data[r, c]):
                raise RecordError(f"{name}, line {no}: {names[c]} is {f.strip()}; a record holds finite numbers "
                                  "(drop or fill missing samples before fitting)")
    if data.shape[0] < 2:
        raise RecordError(f"{name}: a record needs at least 2 samples, got {data.shape[0]}")
    scaled = {c: data[:, k] * factor for k, (c, factor) in enumerate(cols)}
    t = scaled.pop("time")
    bad = np.flatnonzero(~(np.diff(t) > 0))
    if bad.size:
        no = lines[int(bad[0]) + 2][0]
        raise RecordError(f"{name}, line {no}: time must increase strictly, got {t[bad[0] + 1]!r} s after "
                          f"{t[bad[0]]!r} s")
    return t, scaled


def _conditions_entry(doc, csv_name: str, where: str) -> dict:
    if not isinstance(doc, dict):
        raise RecordError(f"{where}: expected a JSON object of test conditions")
    if "records" in doc:
        per = doc["records"]
        if not isinstance(per, dict) or csv_name not in per:
            raise RecordError(f"{where}: no conditions for {csv_name!r} under \"records\" "
                              f"(it lists {', '.join(map(repr, per)) if isinstance(per, dict) else 'nothing'})")
        doc, where = per[csv_name], f"{where}, records.{csv_name}"
        if not isinstance(doc, dict):
            raise RecordError(f"{where}: expected a JSON object of test conditions")
    unknown = sorted(set(doc) - set(_CONDITIONS))
    if unknown:
        raise RecordError(f"{where}: unknown key(s) {', '.join(unknown)}; the conditions are {', '.join(_CONDITIONS)}")
    return doc


def read_conditions(csv_path) -> dict:
    """The test conditions of a record from ``RECORD.json`` in its folder (module docstring).

    Parameters
    ----------
    csv_path : path-like
        The record's CSV file.

    Returns
    -------
    dict
        ``sink_speed`` [m/s] (if given), ``lift_ratio`` [-], ``mass`` [kg] and ``tables``
        (gear table columns); an empty dict when the folder has no ``RECORD.json``.

    Raises
    ------
    RecordError
        A malformed file, an unknown key, a value of the wrong dimension, a table that cannot be read.
    """
    from gearunits import UnitError, quantity

    from ..core.tables import read_table_csv

    folder = os.path.dirname(os.path.abspath(os.fspath(csv_path)))
    where = os.path.join(folder, "RECORD.json")
    if not os.path.lexists(where):
        return {}
    _regular_file(where, "record conditions")
    text = read_bounded_text(where, "record conditions", MAX_CONDITIONS_BYTES, RecordError)
    try:
        doc = json.loads(text, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(f"{c} is not a number")))
    except ValueError as exc:
        raise RecordError(f"{where}: not valid JSON ({exc})") from None
    doc = _conditions_entry(doc, os.path.basename(os.fspath(csv_path)), where)
    out: dict = {"tables": {}}
    try:
        for key, target, dim in (("sink_speed_m_s", "sink_speed", "velocity"), ("lift_ratio", "lift_ratio", "dimensionless"),
                                 ("mass_kg", "mass", "mass")):
            if key in doc:
                out[target] = quantity(doc[key], dim, f"{where}: {key}")
    except UnitError as exc:
        raise RecordError(str(exc)) from None
    for key, (cols, dims, xn, yn, extra) in {
            "pin": (("stroke m", "pin area m^2"), ("length", "area"), "pin_s", "pin_a", {}),
            "tyre_curve": (("deflection m", "static load N"), ("length", "force"), "tyre_d", "tyre_f",
                           {"tyre_table": 1.0})}.items():
        if key in doc:
            if not isinstance(doc[key], str):
                raise RecordError(f"{where}: {key} must be a file name (a CSV table beside RECORD.json)")
            try:
                x, y = read_table_csv(os.path.join(folder, doc[key]), cols, dims)
            except InputError as exc:
                raise RecordError(f"{where}: {key}: {exc}") from None
            out["tables"].update({xn: tuple(x.tolist()), yn: tuple(y.tolist()), **extra})
    return out


def read_record(path, sink_speed: float | None = None, lift_ratio: float | None = None) -> Record:
    """A drop-test record from its CSV file and the ``RECORD.json`` beside it.

    Parameters
    ----------
    path : path-like
        The CSV file (module docstring).
    sink_speed : float, optional
        v0 [m/s], instead of ``sink_speed_m_s`` in ``RECORD.json`` (not both).
    lift_ratio : float, optional
        λ [-], instead of ``lift_ratio`` in ``RECORD.json`` (not both).

    Returns
    -------
    Record

    Raises
    ------
    RecordError
        A malformed record or conditions; no sink speed; a condition given twice.
    """
    t, channels = read_record_csv(path)
    cond = read_conditions(path)
    for key, value, option in (("sink_speed", sink_speed, "--sink-speed"), ("lift_ratio", lift_ratio, "--lift-ratio")):
        if value is not None:
            if key in cond:
                raise RecordError(f"{os.fspath(path)}: the {key.replace('_', ' ')} is given twice ({option} {value!r} "
                                  f"and {cond[key]!r} in RECORD.json); give it once")
            cond[key] = value
    if "sink_speed" not in cond:
        raise RecordError(f"{os.fspath(path)}: no sink speed: put sink_speed_m_s in RECORD.json beside the record "
                          "(or give --sink-speed for a single record)")
    return Record(t, channels, cond["sink_speed"], cond.get("lift_ratio"), cond.get("mass"), cond.get("tables", {}),
                  name=os.path.basename(os.fspath(path)))


def write_record_csv(path, record: Record, units: dict | None = None):
    """Write a record's channels as a CSV file with units in the header, atomically.

    Parameters
    ----------
    path : path-like
    record : Record
    units : dict of str to (str, float), optional
        Per column (``"time"`` or a channel) the unit written and its factor to SI, e.g.
        ``{"time": ("ms", 1e-3), "stroke": ("mm", 1e-3)}``; default SI.

    Returns
    -------
    pathlib.Path or None
    """
    from ..io.atomic import write_text

    units = units or {}
    cols = {"time": record.t, **record.channels}
    head = [f"{c} [{units.get(c, ('s' if c == 'time' else CHANNELS[c][1], 1.0))[0]}]" for c in cols]
    data = np.column_stack([v / units.get(c, ("", 1.0))[1] for c, v in cols.items()])
    rows = "".join(",".join(repr(float(x)) for x in row) + "\n" for row in data)
    return write_text(path, ",".join(head) + "\n" + rows)
