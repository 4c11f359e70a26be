"""pandas tables of the results: the one convention behind every ``to_pandas()`` (docs/guide/interop.md).

* **Names are the project's own.**  A column (or row) is named as the result names it: the model's
  series (``z1``, ``body_acceleration``), the keys of ``figures()`` (``peak_strut_force_n``), the
  parameter names (``k1``), the Monte Carlo metrics (``rms_body_acceleration_m_s2``).
* **Units in** ``df.attrs["units"]``: name → unit text for every column, the index and, in a long
  table, every row.  The text is the one the project writes: the model description's for model
  series and parameters (``m/s^2``, ``N*s/m``, ``1`` dimensionless), ``-`` where the model records
  none (as :meth:`sim.simulation.result.SimulationResult.to_csv` writes it), and for a name whose
  suffix names its unit (the figures' ``_n``, ``_m_s2``, ``_j``, …) the unit of :data:`SUFFIXES`;
  a number without a suffix is dimensionless (``1``), a text or a flag has the unit ``""``.
* **Time series** are indexed by the time ``t`` [s] (index name ``"t"``).
* **Long tables** (one row per quantity: figures, gains, energy terms, statistics) have a
  ``unit`` column as well, equal to ``attrs["units"]`` of the row.
* :func:`with_units` turns a table's column names into ``"name [unit]"``, the header of the
  project's CSV files (what :func:`gearunits.header_scale` reads).

An undefined figure (``None`` in the result's dicts) is a missing value (NaN) in a numeric column;
nested figures (a value per gear) become rows ``name[gear]``.  pandas is an optional extra
(``pip install 'landing-gear[pandas]'``): it is imported here only, and only when a table is made,
so ``import sim`` does not load it.  May import only :mod:`sim.errors`, the standard library and
NumPy (pandas lazily).
"""

from __future__ import annotations

import numbers

import numpy as np

from ..errors import InputError

#: how to install the extra that :func:`pandas` needs
EXTRA = "pip install 'landing-gear[pandas]'"

#: name suffix → unit, longest first (a figure's name carries its unit: ``peak_strut_force_n`` [N])
SUFFIXES = (("_m3_s", "m^3/s"), ("_rad_s2", "rad/s^2"), ("_m_s2", "m/s^2"), ("_rad_s", "rad/s"), ("_m_s", "m/s"),
            ("_1_s", "1/s"), ("_m2", "m^2"), ("_kg", "kg"), ("_deg", "deg"), ("_db", "dB"), ("_percent", "%"),
            ("_rad", "rad"), ("_hz", "Hz"), ("_n", "N"), ("_N", "N"), ("_j", "J"), ("_J", "J"), ("_m", "m"),
            ("_s", "s"))


def pandas():
    """The pandas module, imported on first use.

    Returns
    -------
    module

    Raises
    ------
    InputError
        pandas is not installed (the message names the extra to install).
    """
    try:
        import pandas as pd
    except ImportError as exc:
        raise InputError(f"to_pandas() needs pandas, an optional extra: {EXTRA}") from exc
    return pd


def check_kind(kind: str, kinds) -> str:
    """``kind`` if it is one of ``kinds``.

    Parameters
    ----------
    kind : str
        The table kind asked for.
    kinds : sequence of str
        The kinds the result has.

    Returns
    -------
    str

    Raises
    ------
    InputError
        An unknown kind (the message lists the kinds).
    """
    if kind not in kinds:
        raise InputError(f"unknown table kind {kind!r}; kinds: {', '.join(map(repr, kinds))}")
    return kind


def suffix_unit(name: str, value=0.0) -> str:
    """The unit of a quantity named ``name`` with value ``value`` (:data:`SUFFIXES`).

    Parameters
    ----------
    name : str
        A figure name (``peak_strut_force_n``), possibly with a ``[sub]`` part (``peak_stroke_m[nose]``).
    value : object
        Its value: a number without a unit suffix is dimensionless (``"1"``); a text or a flag has ``""``.

    Returns
    -------
    str
    """
    base = name.split("[", 1)[0]
    for suffix, unit in SUFFIXES:
        if base.endswith(suffix) and len(base) > len(suffix):
            return unit
    is_number = isinstance(value, numbers.Number) and not isinstance(value, (bool, np.bool_))
    return "1" if is_number or value is None else ""


def flatten(values: dict, sequences: bool = False) -> dict:
    """``values`` with nested dicts as entries ``name[key]``.

    Parameters
    ----------
    values : dict
        Figures (numbers, flags, text, nested dicts, lists).
    sequences : bool
        Keep lists and tuples as cells (default: drop them, they are tables of their own).

    Returns
    -------
    dict
    """
    out = {}
    for k, v in values.items():
        if isinstance(v, dict):
            out.update({f"{k}[{sub}]": w for sub, w in v.items() if sequences or not isinstance(w, (dict, list, tuple))})
        elif sequences or not isinstance(v, (list, tuple)):
            out[k] = v
    return out


def column(cells: list):
    """A column's cells as pandas reads them.

    Parameters
    ----------
    cells : list
        One column's values.

    Returns
    -------
    list or numpy.ndarray
        ``cells`` itself, or an object array when a cell is a sequence (kept whole, as a tuple).
    """
    if not any(isinstance(c, (list, tuple, np.ndarray)) for c in cells):
        return cells
    out = np.empty(len(cells), dtype=object)
    for i, c in enumerate(cells):
        out[i] = tuple(c) if isinstance(c, (list, np.ndarray)) else c
    return out


def _units_for(names, values, units) -> dict:
    units = units or {}
    return {n: units[n] if n in units else suffix_unit(n, v) for n, v in zip(names, values)}


def series_frame(t, columns: dict, units: dict, *, missing: str = "-"):
    """A time-series table indexed by ``t`` [s].

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Times [s].
    columns : dict of str to numpy.ndarray, shape (n,)
        The series, in column order.
    units : dict of str to str
        Unit of each series; a series it lacks gets ``missing``.
    missing : str

    Returns
    -------
    pandas.DataFrame
        Index ``t``; ``attrs["units"]`` for ``t`` and every column.
    """
    pd = pandas()
    df = pd.DataFrame({k: np.asarray(v) for k, v in columns.items()}, index=pd.Index(np.asarray(t), name="t"))
    df.attrs["units"] = {"t": "s", **{k: units.get(k, missing) for k in columns}}
    return df


def quantity_frame(values: dict, *, index: str = "figure", units: dict | None = None, columns: dict | None = None):
    """A long table: one row per quantity, its ``value`` and ``unit`` (and further columns).

    Parameters
    ----------
    values : dict
        Name → value (nested dicts become rows ``name[key]``, lists are dropped: :func:`flatten`).
    index : str
        Name of the index (``"figure"``, ``"parameter"``, ``"term"``).
    units : dict, optional
        Name → unit where the name's suffix does not tell it (:func:`suffix_unit`).
    columns : dict of str to dict, optional
        Further columns: column name → (row name → value).

    Returns
    -------
    pandas.DataFrame
        Columns ``value``, ``unit`` (and ``columns``); ``attrs["units"]`` row name → unit.
    """
    pd = pandas()
    flat = flatten(values)
    names = list(flat)
    unit = _units_for(names, flat.values(), units)
    data = {"value": column(list(flat.values())), "unit": [unit[n] for n in names]}
    for col, cells in (columns or {}).items():
        data[col] = [cells.get(n) for n in names]
    df = pd.DataFrame(data, index=pd.Index(names, name=index))
    df.attrs["units"] = unit
    return df


def record_frame(rows: list, *, index: str, units: dict | None = None, columns=(), sequences: bool = False):
    """A wide table: one row per record (a case, a pole, a sample), one column per quantity.

    Parameters
    ----------
    rows : list of dict
        The records (nested dicts flattened, lists dropped: :func:`flatten`); each holds ``index``.
    index : str
        The key whose values index the rows.
    units : dict, optional
        Column → unit where the name's suffix does not tell it.
    columns : sequence of str
        Columns first in this order (and those of a table without rows).
    sequences : bool
        Keep list and tuple values as cells (a parameter table's defaults) instead of dropping them.

    Returns
    -------
    pandas.DataFrame
        ``attrs["units"]`` for the index (a label: ``""`` unless ``units`` gives one) and every column.
    """
    pd = pandas()
    flat = [flatten(r, sequences) for r in rows]
    names = list(dict.fromkeys([*columns, *(k for r in flat for k in r)]))
    first = {n: next((r[n] for r in flat if r.get(n) is not None), None) for n in names}
    unit = {**_units_for(names, first.values(), units), index: (units or {}).get(index, "")}
    df = pd.DataFrame({n: column([r.get(n) for r in flat]) for n in names}, columns=names).set_index(index)
    df.attrs["units"] = {n: unit[n] for n in names}
    return df


def with_units(df):
    """A copy of ``df`` whose column and index names are ``"name [unit]"`` (``attrs["units"]``).

    The header of the project's CSV files: ``with_units(result.to_pandas()).to_csv(path)`` writes
    the header of :meth:`SimulationResult.to_csv` (names without a unit, ``""``, stay as they are).

    Parameters
    ----------
    df : pandas.DataFrame
        A table of a ``to_pandas()``.

    Returns
    -------
    pandas.DataFrame
    """
    units = df.attrs.get("units", {})
    label = lambda n: f"{n} [{units[n]}]" if units.get(n) else n  # noqa: E731
    out = df.rename(columns={c: label(c) for c in df.columns})
    if df.index.name is not None:
        out.index = out.index.rename(label(df.index.name))
    return out
