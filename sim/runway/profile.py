"""Measured runway profile from a CSV file (docs/theory/runway.md, docs/reliability.md).

File format: two columns, distance [m] and elevation [m], one row per line, separated by a
comma (``;`` and tab are accepted too).  An optional header line (every field non-numeric)
may come first; blank lines and lines starting with ``#`` are ignored.  The file is parsed
with the :mod:`csv` module and :func:`float` only — never ``eval`` or pickle.  Rejected, with
:class:`~sim.errors.ProfileError` naming the line: a wrong number of fields, non-numeric
fields, NaN/inf, distance not strictly increasing, and fewer than 2 data rows.

The tyre is at the first distance ``x[0]`` at time ``start`` and moves at speed V, so
x(t) = x[0] + V (t − start).  The elevation is a CasADi interpolant of x (a cubic
B-spline through the points by default, so ẏ = V dy/dx exists and is continuous and the
profile can sit inside an NLP; ``interpolation="linear"`` gives a piecewise-linear profile
with piecewise-constant ẏ).  Outside the measured range the end values are held with ẏ = 0;
use :meth:`MeasuredProfile.check_covers` to refuse runs longer than the profile.
"""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass, field
from functools import cached_property

import casadi as ca
import numpy as np

from gearunits import UnitError, header_scale

from ..errors import InputError, ProfileError
from ..io.textfile import read_bounded_text
from . import _validate as v
from .base import RunwayInput

_INTERPOLATIONS = ("bspline", "linear")


def _validate_arrays(distance, elevation, where):
    """Check finite values, strictly increasing distance, >= 2 rows; ``where(i)`` names row i."""
    if distance.size < 2:
        raise ProfileError(f"runway profile needs at least 2 rows (distance, elevation), got {distance.size}")
    for name, arr, unit in (("distance", distance, "m"), ("elevation", elevation, "m")):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            i = int(bad[0])
            raise ProfileError(f"{where(i)}: {name} must be finite ({unit}), got {float(arr[i])!r}")
        bad = np.flatnonzero(np.abs(arr) > v.MAX_MAGNITUDE)
        if bad.size:
            i = int(bad[0])
            raise ProfileError(f"{where(i)}: {name} must be a physical magnitude, |{name}| <= {v.MAX_MAGNITUDE:g} "
                               f"{unit}, got {float(arr[i])!r}")
    steps = np.diff(distance)
    bad = np.flatnonzero(~(steps > 0))
    if bad.size:
        i = int(bad[0]) + 1
        raise ProfileError(
            f"{where(i)}: distance must be strictly increasing (m), got {float(distance[i])!r} "
            f"after {float(distance[i - 1])!r}"
        )


def _detect_delimiter(line: str) -> str:
    for d in (",", ";", "\t"):
        if d in line:
            return d
    return ","


#: largest profile file [bytes] and row count read (larger inputs are refused, naming the limit)
MAX_PROFILE_BYTES = 10 ** 9
MAX_PROFILE_ROWS = 10 ** 7


def _header_units(fields, name, lineno) -> list[float]:
    """Scale to metres of each header column, from a unit in brackets (``elevation [mm]``).

    Units are read by :func:`gearunits.header_scale` (pint), the one unit handling of the
    project: any length unit converts (m, cm, mm, km, ft, ...); an unknown unit or one of
    another dimension is refused naming the field, the expected and the found dimension.
    """
    try:
        return [header_scale(f, "length", f"{name}, line {lineno}") for f in fields]
    except UnitError as exc:
        raise ProfileError(f"{exc} (runway profile values are converted to metres)") from None


def read_profile_csv(path) -> tuple[np.ndarray, np.ndarray]:
    """Parse a (distance, elevation) CSV file safely.

    A header line may declare units in brackets, ``distance [m], elevation [mm]``: values are
    converted to metres (any length unit pint knows: m, cm, mm, km, ft, ...; a unit of another
    dimension or an unknown unit is refused).

    Parameters
    ----------
    path : str or os.PathLike
        CSV file, UTF-8 (a BOM is accepted), at most :data:`MAX_PROFILE_BYTES` bytes and
        :data:`MAX_PROFILE_ROWS` rows.

    Returns
    -------
    distance : numpy.ndarray, shape (N,)
        Distance [m], strictly increasing.
    elevation : numpy.ndarray, shape (N,)
        Elevation [m].

    Raises
    ------
    ProfileError
        Malformed content, with the file name and line number; a file over the size limits.
    InputError
        The file cannot be read.
    """
    name = os.fspath(path)
    text = read_bounded_text(name, "runway profile", MAX_PROFILE_BYTES, ProfileError)
    rows = text.splitlines()
    if len(rows) > MAX_PROFILE_ROWS:
        raise ProfileError(f"{name}: runway profile has {len(rows)} lines, more than the limit of "
                           f"{MAX_PROFILE_ROWS:.0e} rows")
    dist, elev, lines = [], [], []
    scales = [1.0, 1.0]
    delim = None
    seen_any = False
    for lineno, raw in enumerate(rows, start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if delim is None:
            delim = _detect_delimiter(line)
        parts = line.split(delim) if '"' not in line else next(csv.reader([line], delimiter=delim))
        fields = [f.strip() for f in parts]
        first = not seen_any
        seen_any = True
        try:
            values = [float(f) for f in fields]
        except ValueError:
            values = []
            for f in fields:
                try:
                    values.append(float(f))
                except ValueError:
                    values.append(None)
        if first and fields and all(x is None for x in values):
            if len(fields) == 2:
                scales = _header_units(fields, name, lineno)
            continue  # header line
        if len(fields) != 2:
            raise ProfileError(
                f"{name}, line {lineno}: expected 2 fields (distance m, elevation m), got {len(fields)}: {line!r}"
            )
        for col, (f, x) in enumerate(zip(fields, values)):
            if x is None:
                what = ("distance", "elevation")[col]
                raise ProfileError(f"{name}, line {lineno}: {what} must be a number in m, got {f!r}")
        dist.append(values[0])
        elev.append(values[1])
        lines.append(lineno)
    if len(dist) < 2:
        where = f"{name}: the file is empty" if not rows else f"{name}, line {len(rows)}"
        raise ProfileError(f"{where}: runway profile needs at least 2 data rows (distance m, elevation m), got "
                           f"{len(dist)} by the end of the file")
    d, e = np.asarray(dist) * scales[0], np.asarray(elev) * scales[1]
    _validate_arrays(d, e, lambda i: f"{name}, line {lines[i]}")
    return d, e


@dataclass(frozen=True, eq=False)
class MeasuredProfile(RunwayInput):
    """A measured runway profile (distance, elevation) crossed at constant speed.

    Build it from a file with :meth:`from_csv` or from arrays directly.

    Parameters
    ----------
    distance : array_like, shape (N,)
        Distance along the runway [m], strictly increasing, N >= 2.
    elevation : array_like, shape (N,)
        Elevation [m], finite.
    speed : float
        Ground speed V [m/s], > 0. Default 55 m/s.
    start : float
        Time [s] at which the tyre is at ``distance[0]``, >= 0. Default 0.
    interpolation : {"bspline", "linear"}
        CasADi interpolant type. Default ``"bspline"`` (C² cubic through the points).  The
        cubic B-spline needs at least 8 points; shorter profiles are interpolated linearly
        (see :attr:`effective_interpolation`).
    source : str
        Where the data came from (file name), for labels.

    Examples
    --------
    >>> p = MeasuredProfile([0.0, 10.0, 20.0, 30.0], [0.0, 0.01, 0.0, -0.01], speed=10.0)
    >>> y, yd = p.sample([1.0, 2.0])
    >>> round(float(y[0]), 6)
    0.01
    >>> p.check_covers(3.0)
    """

    distance: np.ndarray
    elevation: np.ndarray
    speed: float = 55.0
    start: float = 0.0
    interpolation: str = "bspline"
    source: str = field(default="")

    def __post_init__(self):
        try:
            d = np.array(self.distance, dtype=float).ravel()
            e = np.array(self.elevation, dtype=float).ravel()
        except (TypeError, ValueError) as exc:
            raise ProfileError(f"runway profile distance and elevation must be numeric arrays (m): {exc}") from None
        if d.size != e.size:
            raise ProfileError(
                f"runway profile distance and elevation must have the same length, got {d.size} and {e.size}"
            )
        _validate_arrays(d, e, lambda i: f"runway profile row {i}")
        d.setflags(write=False)
        e.setflags(write=False)
        object.__setattr__(self, "distance", d)
        object.__setattr__(self, "elevation", e)
        v.positive("profile", "speed", self.speed, "m/s")
        v.nonnegative("profile", "start", self.start, "s")
        if self.interpolation not in _INTERPOLATIONS:
            raise InputError(
                f"profile interpolation must be one of {_INTERPOLATIONS}, got {self.interpolation!r}"
            )

    @classmethod
    def from_csv(cls, path, speed: float = 55.0, start: float = 0.0, interpolation: str = "bspline"):
        """Read a profile from a CSV file (see the module docstring for the format).

        Parameters
        ----------
        path : str or os.PathLike
            CSV file with distance [m], elevation [m] columns.
        speed : float
            Ground speed [m/s], > 0.
        start : float
            Time [s] at the first distance, >= 0.
        interpolation : {"bspline", "linear"}
            Interpolant type.

        Returns
        -------
        MeasuredProfile

        Raises
        ------
        ProfileError
            Malformed file (message names the line).
        """
        d, e = read_profile_csv(path)
        return cls(d, e, speed=speed, start=start, interpolation=interpolation, source=os.fspath(path))

    # value semantics with array fields
    def _key(self):
        return (self.distance.tobytes(), self.elevation.tobytes(), float(self.speed), float(self.start),
                self.interpolation)

    def __eq__(self, other):
        if not isinstance(other, MeasuredProfile):
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self):
        return hash(self._key())

    @property
    def profile_length(self) -> float:
        """Measured length ``distance[-1] − distance[0]`` [m]."""
        return float(self.distance[-1] - self.distance[0])

    @property
    def end_time(self) -> float:
        """Time [s] the tyre reaches the last measured point."""
        return self.start + self.profile_length / self.speed

    @property
    def effective_interpolation(self) -> str:
        """Interpolant actually used: ``"linear"`` if a B-spline was asked for fewer than 8 points."""
        if self.interpolation == "bspline" and self.distance.size < 8:
            return "linear"
        return self.interpolation

    @cached_property
    def _interpolant(self) -> ca.Function:
        f = ca.interpolant("profile", self.effective_interpolation, [self.distance.tolist()], self.elevation.tolist())
        x = ca.MX.sym("x")
        s = f(x)
        return ca.Function("profile_yd", [x], [s, ca.jacobian(s, x)], ["x"], ["s", "ds"], {"never_inline": True})

    def expr(self, t):
        x0, x1 = float(self.distance[0]), float(self.distance[-1])
        x = x0 + self.speed * (t - self.start)
        s, ds = self._interpolant(ca.fmin(ca.fmax(x, x0), x1))
        inside = ca.logic_and(x >= x0, x <= x1)
        return s, ca.if_else(inside, self.speed * ds, 0.0)

    def elevation_at_distance(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Interpolated elevation [m] and slope [m/m] at distances ``x`` [m], shape (m,)."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        t = self.start + (x - self.distance[0]) / self.speed
        y, yd = self.sample(t)
        return y, yd / self.speed

    def breakpoints(self):
        if self.effective_interpolation == "linear":
            return tuple(float(self.start + (d - self.distance[0]) / self.speed) for d in self.distance)
        return (float(self.start), float(self.end_time))

    def check_covers(self, t_end: float) -> None:
        """Raise :class:`InputError` if the profile is shorter than a run to ``t_end``.

        Parameters
        ----------
        t_end : float
            End time of the run [s].

        Raises
        ------
        InputError
            Names the distance needed and the distance available [m].
        """
        t_end = float(t_end)
        need = self.speed * (t_end - self.start)
        if need > self.profile_length * (1 + 1e-12):
            src = f" {self.source!r}" if self.source else ""
            raise InputError(
                f"runway profile{src} is too short: a run to t_end = {t_end:g} s at "
                f"{self.speed:g} m/s from t = {self.start:g} s needs {need:.3f} m of profile, "
                f"available {self.profile_length:.3f} m"
            )

    def plot_distance(self, ax=None, *, points: bool = True):
        """Plot elevation against distance: the measured points and the interpolant.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 3))
        xs = np.linspace(self.distance[0], self.distance[-1], max(200, 4 * self.distance.size))
        ys, _ = self.elevation_at_distance(xs)
        ax.plot(xs, ys, lw=0.9, label=f"{self.effective_interpolation} interpolant")
        if points:
            ax.plot(self.distance, self.elevation, ".", ms=3, label="measured")
        ax.set_xlabel("distance x [m]")
        ax.set_ylabel("runway elevation y [m]")
        ax.set_title(f"Runway profile: {self.label()}")
        ax.legend()
        return ax

    def label(self) -> str:
        src = os.path.basename(self.source) if self.source else f"{self.distance.size} points"
        return f"measured profile ({src}) at {self.speed:g} m/s"
