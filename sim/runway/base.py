"""The runway-input interface shared by every profile (bump, random, measured ...), and
:class:`Delayed`, any profile reaching a later gear (:meth:`RunwayInput.delayed`)."""

from __future__ import annotations

import abc
from dataclasses import dataclass
from functools import cached_property
from types import SimpleNamespace

import casadi as ca
import numpy as np

from ..errors import InputError

#: the elementwise operations a profile is written in (:meth:`RunwayInput.profile`): CasADi's, for the
#: symbolic time of integrators and NLPs, and NumPy's, for arrays of sample times.  The same formula
#: evaluated either way gives the same numbers to the last bit or two (each library's own cos/sin).
CASADI_OPS = SimpleNamespace(cos=ca.cos, sin=ca.sin, floor=ca.floor, where=ca.if_else, logical_and=ca.logic_and,
                             fmin=ca.fmin, fmax=ca.fmax)
NUMPY_OPS = SimpleNamespace(cos=np.cos, sin=np.sin, floor=np.floor, where=np.where, logical_and=np.logical_and,
                            fmin=np.fmin, fmax=np.fmax)


class RunwayInput(abc.ABC):
    """A runway elevation seen by one tyre as a function of time.

    Subclasses are frozen dataclasses (value objects).  A closed-form profile implements
    :meth:`profile` once, in the operations it is given (:data:`CASADI_OPS` or :data:`NUMPY_OPS`):
    :meth:`expr` is then its CasADi expression of a symbolic time, so the profile can sit inside
    integrators and NLPs, and :meth:`sample` its NumPy evaluation on arrays of times, with nothing
    built per call.  A profile without a closed form (a measured one, a random realisation)
    implements :meth:`expr` itself, and :meth:`sample` maps its CasADi function (built once per
    sample count).  Delays and plotting are provided here.
    """

    def profile(self, t, ops):
        """Elevation and its rate at time ``t``, in the operations ``ops``.

        Parameters
        ----------
        t : casadi.SX, casadi.MX or numpy.ndarray
            Time [s]: a symbolic scalar with :data:`CASADI_OPS`, an array with :data:`NUMPY_OPS`.
        ops : types.SimpleNamespace
            ``cos``, ``sin``, ``floor``, ``where`` (if-else), ``logical_and``, ``fmin``, ``fmax``.

        Returns
        -------
        tuple
            ``(y, yd)``: elevation [m] and its time derivative [m/s].
        """
        raise NotImplementedError(f"{type(self).__name__} defines expr() itself")

    def expr(self, t):
        """Elevation and its rate at time ``t``.

        Parameters
        ----------
        t : casadi.SX or casadi.MX
            Symbolic time [s], scalar.

        Returns
        -------
        tuple of casadi expressions
            ``(y, yd)``: elevation [m] and its time derivative [m/s].
        """
        return self.profile(t, CASADI_OPS)

    @property
    def _closed_form(self) -> bool:
        return type(self).profile is not RunwayInput.profile

    def breakpoints(self) -> tuple[float, ...]:
        """Times [s] where the profile or its derivative is not smooth (for adaptive steps)."""
        return ()

    @cached_property
    def _function(self) -> ca.Function:
        t = ca.SX.sym("t")
        y, yd = self.expr(t)
        return ca.Function("runway", [t], [y, yd], ["t"], ["y", "yd"])

    def sample(self, t) -> tuple[np.ndarray, np.ndarray]:
        """Evaluate the profile on an array of times.

        Parameters
        ----------
        t : array_like, shape (n,)
            Times [s].

        Returns
        -------
        y, yd : numpy.ndarray, shape (n,)
            Elevation [m] and its rate [m/s].
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        if self._closed_form:
            y, yd = self.profile(t, NUMPY_OPS)
            return np.broadcast_to(np.asarray(y, float), t.shape).copy(), \
                np.broadcast_to(np.asarray(yd, float), t.shape).copy()
        y, yd = self._mapped(t.size)(t.reshape(1, -1))
        return np.asarray(y).ravel(), np.asarray(yd).ravel()

    def _mapped(self, n: int) -> ca.Function:
        """:attr:`_function` mapped over ``n`` times, built once per count (a few per object)."""
        cache = self.__dict__.setdefault("_maps", {})
        if n not in cache:
            if len(cache) >= 8:
                cache.pop(next(iter(cache)))
            cache[n] = self._function.map(n)
        return cache[n]

    def elevation_on_grid(self, t) -> tuple[np.ndarray, np.ndarray]:
        """Elevation and rate on an array of times, for batch simulations.

        Same as :meth:`sample`; profiles with a faster NumPy path (random runway) override it.

        Parameters
        ----------
        t : array_like, shape (n,)
            Times [s].

        Returns
        -------
        y, yd : numpy.ndarray, shape (n,)
            Elevation [m] and its rate [m/s].
        """
        return self.sample(t)

    def __getstate__(self):
        # pickle only the dataclass fields: cached Functions/realisations are rebuilt on demand
        # (deterministically), which keeps objects small when shipped to worker processes
        fields = getattr(self, "__dataclass_fields__", None)
        if fields is None:
            return dict(self.__dict__)
        return {k: v for k, v in self.__dict__.items() if k in fields}

    def __setstate__(self, state):
        for v in state.values():
            if isinstance(v, np.ndarray):
                v.setflags(write=False)  # array fields of value objects stay read-only
        self.__dict__.update(state)

    def delayed(self, delay: float) -> "RunwayInput":
        """The same profile reaching a tyre ``delay`` seconds later.

        Parameters
        ----------
        delay : float
            Delay [s] (distance between gears [m] / ground speed [m/s]); may be 0.

        Returns
        -------
        RunwayInput
        """
        return Delayed(self, float(delay))

    def plot(self, ax=None, t=None, *, t_end: float = 5.0, dt: float = 1e-3):
        """Plot the elevation against time.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure is made if omitted.
        t : array_like, optional
            Times [s]; default ``0 .. t_end`` every ``dt``.
        t_end, dt : float
            End time and step [s] of the default grid.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 3))
        if t is None:
            t = np.arange(0.0, t_end + dt / 2, dt)
        y, _ = self.sample(t)
        ax.plot(t, y, label=self.label())
        ax.set_xlabel("time [s]")
        ax.set_ylabel("runway elevation y [m]")
        ax.set_title(f"Runway input: {self.label()}")
        ax.legend()
        return ax

    def check_covers(self, t_end: float) -> None:
        """Raise :class:`~sim.errors.InputError` if the profile does not reach time ``t_end``.

        Inputs defined for all time (bumps, steps ...) accept any ``t_end``; finite profiles
        (measured, random) override this and name the distance needed and available.

        Parameters
        ----------
        t_end : float
            End time of the run [s].
        """
        return None

    def label(self) -> str:
        """A short human-readable description used in legends and reports."""
        return type(self).__name__


@dataclass(frozen=True)
class Delayed(RunwayInput):
    """``inner`` seen ``delay`` seconds later: y(t) = inner.y(t − delay).

    Parameters
    ----------
    inner : RunwayInput
        The undelayed profile.
    delay : float
        Delay [s], >= 0.
    """

    inner: RunwayInput
    delay: float

    def __post_init__(self):
        if not (self.delay >= 0.0 and self.delay < float("inf")):
            raise InputError(f"delay must be >= 0 s and finite, got {self.delay!r}")

    def expr(self, t):
        return self.inner.expr(t - self.delay)

    def sample(self, t):
        """The inner profile's samples at ``t − delay`` (see :meth:`RunwayInput.sample`)."""
        return self.inner.sample(np.atleast_1d(np.asarray(t, dtype=float)) - self.delay)

    def elevation_on_grid(self, t):
        """The inner profile's NumPy path at ``t − delay`` (see :meth:`RunwayInput.elevation_on_grid`)."""
        return self.inner.elevation_on_grid(np.asarray(t, dtype=float) - self.delay)

    def breakpoints(self):
        return tuple(b + self.delay for b in self.inner.breakpoints())

    def check_covers(self, t_end: float) -> None:
        """Check that the undelayed profile reaches ``t_end − delay`` [s]."""
        self.inner.check_covers(t_end - self.delay)

    def label(self) -> str:
        return f"{self.inner.label()} delayed {self.delay:.3f} s"
