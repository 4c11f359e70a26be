"""Table parameters of any length: column checks, entry names, and CSV files of knots.

A table (the metering pin ``pin``: strokes ``pin_s`` [m], areas ``pin_a`` [m²]; the tyre curve
``tyre``: deflections ``tyre_d`` [m], loads ``tyre_f`` [N]) is two columns of equal length N ≥ 2
with strictly increasing x.  In a model's parameter vector its entries are ``<column><k>``.

CSV files hold one knot per line, ``x, y``, in SI units; an optional header line (every field
non-numeric) may come first and may declare each column's unit in brackets (``stroke [mm]``,
``load [kN]``: values are converted to SI by :func:`gearunits.header_scale`, the one unit handling;
an unknown unit or one of another dimension is refused), blank lines and ``#`` comments are ignored.  They are parsed with
:func:`float` only, read with a size bound (a device or FIFO that never ends stops there), and
written atomically (:mod:`sim.io.atomic`).
"""

from __future__ import annotations

import os
import re

import numpy as np

from ..errors import InputError, ParameterError
from ..io.textfile import read_bounded_text

#: largest table file [bytes] and knot count: a table is a short list of knots
MAX_TABLE_BYTES = 1_000_000
MAX_TABLE_KNOTS = 10_000


def split_entry(name: str, columns) -> tuple[str | None, int]:
    """``("pin_s", 3)`` for the entry name ``"pin_s3"`` of one of ``columns``; ``(None, -1)`` otherwise.

    The longest column that ``name`` starts with, followed by digits only, wins, so a column whose
    own name ends in a digit (``pin_s_main2``: entries ``pin_s_main20`` …) is split right.

    Parameters
    ----------
    name : str
    columns : iterable of str
        Table column names.

    Returns
    -------
    (str or None, int)
    """
    for col in sorted(columns, key=len, reverse=True):
        rest = name[len(col):]
        if name.startswith(col) and rest.isdigit() and rest.isascii():
            return col, int(rest)
    return None, -1


class TableSizes:
    """Mixin of :class:`sim.core.model.Model`: one model object per knot count of its tables.

    The generated functions take each table's knot count when they are built; a model object holds
    ``table_sizes`` and ``_family`` (the objects of every size built so far, shared by them all).
    """

    def fit(self, params) -> "TableSizes":
        """This model built for the table sizes of ``params`` (``self`` when they match).

        A table parameter (the metering pin) has any knot count; the generated functions take
        it at build time.  Models of every size share the module and are cached per size, so
        the same size gives the same object (and the same compiled integrators).

        Parameters
        ----------
        params : ParameterGroup
            A parameter set of this model.

        Returns
        -------
        Model
        """
        return self.with_tables(params.table_sizes())

    def with_tables(self, sizes: dict) -> "TableSizes":
        """This model built for the knot counts ``sizes`` (``{"pin": 6}``; tables not named keep theirs).

        Parameters
        ----------
        sizes : dict of str to int
            Knot count N ≥ 2 per table name.

        Returns
        -------
        Model

        Raises
        ------
        InputError
            An unknown table name or a count below 2.
        """
        unknown = sorted(set(sizes) - set(self.table_sizes))
        if unknown:
            raise InputError(f"model {self.alias!r} has no table {', '.join(unknown)}; tables: "
                             f"{', '.join(self.table_sizes) or 'none'}")
        bad = {k: n for k, n in sizes.items() if isinstance(n, bool) or not isinstance(n, int) or n < 2}
        if bad:
            raise InputError(f"table knot counts must be whole numbers >= 2, got {bad}")
        sizes = {**self.table_sizes, **sizes}
        if sizes == self.table_sizes:
            return self
        key = tuple(sorted(sizes.items()))
        if key not in self._family:
            m = object.__new__(type(self))
            m.__dict__.update({k: self.__dict__[k] for k in ("directory", "name", "alias", "module", "params_class",
                                                               "_family")})
            m.table_sizes = dict(sizes)
            self._family[key] = m
        return self._family[key]


def table_column(name: str, value, unit: str, check) -> tuple[float, ...]:
    """A table column as a tuple of checked floats.

    Parameters
    ----------
    name : str
        Column name (``"pin_s"``).
    value : sequence of float
    unit : str
        SI unit, for messages.
    check : callable
        ``check(entry_name, value) -> float`` validating one entry.

    Returns
    -------
    tuple of float

    Raises
    ------
    ParameterError
        Not a sequence, fewer than 2 or more than :data:`MAX_TABLE_KNOTS` entries, or an entry
        that fails ``check``.
    """
    if isinstance(value, (str, bytes)):
        raise ParameterError(f"{name} is a table column: expected a sequence of numbers in {unit}, got {value!r}")
    try:
        entries = tuple(value)
    except TypeError:
        raise ParameterError(f"{name} is a table column: expected a sequence of numbers in {unit}, "
                             f"got {value!r}") from None
    if not 2 <= len(entries) <= MAX_TABLE_KNOTS:
        raise ParameterError(f"{name} must have 2 to {MAX_TABLE_KNOTS} entries (table knots), got {len(entries)}")
    return tuple(check(f"{name}[{k}]", e) for k, e in enumerate(entries))


def check_table(table: str, xname: str, xs, yname: str, ys) -> None:
    """Raise ParameterError unless the columns have equal length and ``xs`` strictly increases.

    Parameters
    ----------
    table : str
        Table name, for messages.
    xname, yname : str
        Column names.
    xs, ys : sequence of float
    """
    if len(xs) != len(ys):
        raise ParameterError(f"table {table!r}: {xname} and {yname} must have the same number of knots, got "
                             f"{len(xs)} and {len(ys)}")
    bad = np.flatnonzero(np.diff(np.asarray(xs, float)) <= 0)
    if bad.size:
        k = int(bad[0])
        raise ParameterError(f"table {table!r}: {xname} must be strictly increasing: {xname}[{k + 1}] = "
                             f"{xs[k + 1]!r} is not > {xname}[{k}] = {xs[k]!r}")


def read_table_csv(path, columns: tuple[str, str] = ("x", "y"),
                   dimensions: tuple[str, str] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The knots (x, y) of a two-column CSV file [SI].

    Parameters
    ----------
    path : path-like
        UTF-8 text, at most :data:`MAX_TABLE_BYTES` bytes.
    columns : (str, str)
        Column meanings with units, for messages (``("stroke m", "pin area m^2")``).
    dimensions : (str, str), optional
        Dimension of each column, keys of :data:`gearunits.DIMENSIONS` (``("length", "area")``):
        a unit in the header (``stroke [mm]``) converts that column to SI and a unit of another
        dimension is refused.  Without it a header's units convert to SI whatever their dimension.

    Returns
    -------
    x, y : numpy.ndarray, shape (N,)
        N ≥ 2, x strictly increasing, every value finite.

    Raises
    ------
    InputError
        The file cannot be read, is too large, is not text, or a line is malformed (the message
        names the file and the line); a header unit that is unknown or of another dimension.
    """
    from gearunits import UnitError, header_scale

    name = os.fspath(path)
    text = read_bounded_text(name, "table", MAX_TABLE_BYTES)
    xs, ys, seen, scales = [], [], False, (1.0, 1.0)
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        fields = [f.strip() for f in re.split(r"[,;\t]", line)]
        values = []
        for f in fields:
            try:
                values.append(float(f))
            except ValueError:
                values.append(None)
        if not seen and all(v is None for v in values):
            seen = True
            if len(fields) == 2:
                try:
                    scales = tuple(header_scale(f, d, f"{name}, line {lineno}")
                                   for f, d in zip(fields, dimensions or (None, None)))
                except UnitError as exc:
                    raise InputError(f"{exc} (columns: {columns[0]}, {columns[1]})") from None
            continue                                          # header line
        seen = True
        if len(fields) != 2 or None in values:
            raise InputError(f"{name}, line {lineno}: expected 2 numbers ({columns[0]}, {columns[1]}), got {line!r}")
        if not all(np.isfinite(values)):
            raise InputError(f"{name}, line {lineno}: values must be finite, got {line!r}")
        xs.append(values[0])
        ys.append(values[1])
        if len(xs) > MAX_TABLE_KNOTS:
            raise InputError(f"{name}: a table has at most {MAX_TABLE_KNOTS} knots")
    if len(xs) < 2:
        raise InputError(f"{name}: a table needs at least 2 knots ({columns[0]}, {columns[1]}), got {len(xs)}")
    x = np.array(xs) * scales[0]
    bad = np.flatnonzero(np.diff(x) <= 0)
    if bad.size:
        raise InputError(f"{name}: {columns[0]} must be strictly increasing, knot {int(bad[0]) + 2} "
                         f"({x[bad[0] + 1]!r}) is not > knot {int(bad[0]) + 1} ({x[bad[0]]!r})")
    return x, np.array(ys) * scales[1]


def write_table_csv(path, x, y, header: tuple[str, str] = ("x", "y")):
    """Write knots (x, y) as a two-column CSV file with a header line, atomically.

    Parameters
    ----------
    path : path-like
        Target (a link, device, FIFO or directory there is refused, :mod:`sim.io.atomic`).
    x, y : array_like, shape (N,)
    header : (str, str)
        Column names with units, e.g. ``("stroke [m]", "pin area [m^2]")``.

    Returns
    -------
    pathlib.Path or None
        The file written (None for a stream).
    """
    from ..io.atomic import write_text

    rows = "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(np.ravel(x), np.ravel(y)))
    return write_text(path, f"{header[0]},{header[1]}\n" + rows)
