"""Model inputs of a batch simulator on its sample times: one runway, or a batch of random runways.

A batch simulator takes the inputs as sampled sequences ``U`` of shape (n, q, nu): q sample
times per output interval, nu the model inputs (:class:`RK4Inputs`, the RK4 engines' layout:
q = 2s + 1 points at spacing h/2).  :class:`InputLayout` owns the sample times and that layout
and fills ``U``

* for one runway (:meth:`InputLayout.sequence`): any :class:`~sim.runway.RunwayInput`, or for an
  aircraft model a mapping ground-input name → profile; a :class:`~sim.runway.RandomRunway`
  (also delayed) through its spline's cached :class:`~sim.runway._spline.SplinePlan`, others by
  :meth:`~sim.runway.RunwayInput.elevation_on_grid` / :meth:`~sim.runway.RunwayInput.sample`;
* for k realisations at once (:meth:`InputLayout.sequences`, single-tyre models): a
  :class:`~sim.runway.random_batch.RandomRunwayBatch`, one plan application for all k rows and
  one gather into the layout.

Both give the same bits (the plan is the one-runway sampler of the parent commit written for
(k, m) arrays; tests/test_montecarlo_fast.py).  A simulator that samples elsewhere (the grid
points only, q = 1) builds its own layout from its times and index.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import cached_property

import numpy as np

from ...errors import InputError
from ...runway import Delayed, RandomRunway, RunwayInput
from ...runway._scratch import work
from ...runway._spline import SplinePlan
from ...runway.random_batch import RandomRunwayBatch, spline_plan
from ..signals import ground_inputs


class InputLayout:
    """Sample times of a batch simulator's inputs and their (n, q, nu) layout.

    Parameters
    ----------
    model : sim.core.model.Model
        The simulated model (input names, tyre inputs).
    times : array_like, shape (m,)
        Sample times [s], non-decreasing, from 0.
    index : array_like of int, shape (n, q)
        ``U[k, j, :] = u(times[index[k, j]])``.
    constants : dict, optional
        Values of non-runway inputs by name.
    """

    def __init__(self, model, times, index, constants: dict | None = None):
        self.model = model
        self.times = np.asarray(times, dtype=float)
        self.index = np.asarray(index, dtype=np.int64)
        self.constants = dict(constants or {})
        self.ground = ground_inputs(model)
        self._plans: dict = {}  # (geometry, delay) -> SplinePlan of self.times

    @property
    def shape(self) -> tuple[int, int, int]:
        """``(n, q, nu)`` of one sample's ``U``."""
        return (*self.index.shape, len(self.model.input_names))

    def plan(self, geometry: tuple, delay: float = 0.0) -> SplinePlan:
        """The spline plan of :attr:`times` for a random runway geometry ``(V, start, dx, N, Lp)`` (cached)."""
        key = (geometry, float(delay))
        plan = self._plans.get(key)
        if plan is None:
            plan = self._plans[key] = spline_plan(geometry, self.times, delay)
        return plan

    def blank(self, k: int | None = None) -> np.ndarray:
        """Zero inputs with the constants filled in: shape (n, q, nu), or (k, n, q, nu) for k samples."""
        U = np.zeros(self.shape if k is None else (k, *self.shape))
        for name, v in self.constants.items():
            U[..., self.model.input_names.index(name)] = v
        return U

    # ------------------------------------------------------------------ one runway
    def sequence(self, runway) -> np.ndarray:
        """``U`` of one runway, shape (n, q, nu).

        Parameters
        ----------
        runway : RunwayInput or mapping of str to RunwayInput
            The profile under the tyre, or ground-input name → profile for every tyre of an
            aircraft model (e.g. :func:`sim.aircraft.runway.gear_runways`).

        Returns
        -------
        numpy.ndarray, shape (n, q, nu)

        Raises
        ------
        InputError
            A mapping whose keys are not exactly the model's tyre inputs, or a profile that does
            not cover the times.
        """
        m, ground = self.model, self.ground
        if isinstance(runway, RunwayInput):
            if len(ground) != 1:
                raise InputError(f"model {m.alias!r} has {len(ground)} tyre inputs {ground}; expected a mapping "
                                 "ground-input name -> RunwayInput (see sim.aircraft.gear_runways), got one "
                                 f"{type(runway).__name__}")
            runway = {ground[0]: runway}
        elif not isinstance(runway, Mapping) or sorted(runway) != sorted(ground) \
                or not all(isinstance(r, RunwayInput) for r in runway.values()):
            keys = sorted(runway) if isinstance(runway, Mapping) else type(runway).__name__
            raise InputError(f"runway of model {m.alias!r} must map every tyre input {ground} to a RunwayInput, "
                             f"got {keys}")
        U = self.blank()
        for g in ground:
            y, yd = self._sample(runway[g])
            U[:, :, m.input_names.index(g)] = y[self.index]
            U[:, :, m.input_names.index(f"{g}_dot")] = yd[self.index]
        return U

    def _sample(self, runway) -> tuple[np.ndarray, np.ndarray]:
        """Elevation and rate of one profile at :attr:`times`."""
        t = self.times
        runway.check_covers(float(t[-1]))
        inner, delay = runway, 0.0
        while isinstance(inner, Delayed):  # the same realisation reaching a later gear
            inner, delay = inner.inner, delay + inner.delay
        if isinstance(inner, RandomRunway):
            sp = inner._spline
            return self.plan((inner.speed, inner.start, sp.h, sp.n, inner.realisation_length), delay)(sp._c)
        if hasattr(runway, "elevation_on_grid"):
            return runway.elevation_on_grid(t)
        return runway.sample(t)

    # ------------------------------------------------------------------ a batch
    def sequences(self, batch: RandomRunwayBatch, out: np.ndarray | None = None) -> np.ndarray:
        """``U`` of every realisation of a batch (single-tyre models), shape (k, n, q, nu).

        Parameters
        ----------
        batch : RandomRunwayBatch
            k realisations; synthesised here if not yet.
        out : numpy.ndarray, shape (k, n, q, nu), optional
            An array from :meth:`blank` (or from an earlier call) to reuse: only the tyre
            inputs are written, the constants and zeros are kept.

        Returns
        -------
        numpy.ndarray, shape (k, n, q, nu)
            Row r equals :meth:`sequence` of ``batch.runway(r)`` bit for bit.

        Raises
        ------
        InputError
            A model with several tyres, or a batch that does not cover the times.
        """
        if not isinstance(batch, RandomRunwayBatch):
            raise InputError(f"expected a RandomRunwayBatch, got {type(batch).__name__}")
        if len(self.ground) != 1:
            raise InputError(f"a runway batch drives one tyre; model {self.model.alias!r} has {self.ground} "
                             "(expected per-sample gear runways, InputLayout.sequence)")
        k = len(batch)
        batch.check_covers(float(self.times[-1]))
        ig = self.model.input_names.index(self.ground[0])
        igd = self.model.input_names.index(f"{self.ground[0]}_dot")
        plan = self.plan(batch.geometry)
        if out is None:
            C, U = batch.coefficients, self.blank(k)
        else:  # the caller's work block: the coefficients too are written into this thread's work array
            C = batch.synthesise(out=work("layout_coefficients", k, (batch.grid_size + 4,)))
            U = out
        m = self.times.size
        y, yd = work("layout_y", 2, (m,))
        sel = work("layout_u", self.index.shape[0], self.index.shape[1:])
        for r in range(k):  # row by row, in this thread's work arrays (no page faults, cache-sized)
            plan(C[r], out=(y, yd))
            np.take(y, self.index, out=sel, mode="clip")
            U[r, :, :, ig] = sel
            np.take(yd, self.index, out=sel, mode="clip")
            U[r, :, :, igd] = sel
        return U


class RK4Inputs:
    """The input sampling of the RK4 engines (mixin of :class:`~sim.montecarlo.engines.rk4.BatchSimulator`).

    The RK4 layout: the model inputs at the 2s+1 evaluation points of every output interval (s the
    substeps, spacing h/2 = dt/(2s)), and the ``T`` argument of interval starts and RMS-window
    weights.  The class using it sets ``model``, ``n_steps``, ``dt``, ``substeps``, ``t_skip`` and
    ``constants``.
    """

    @cached_property
    def inputs(self) -> InputLayout:
        """The input layout: the fine times and the 2s+1 points of every output interval (built on first use,
        so that subclasses with their own constructor inherit it)."""
        s2 = 2 * self.substeps
        return InputLayout(self.model, self.fine_times(), s2 * np.arange(self.n_steps)[:, None]
                           + np.arange(s2 + 1)[None, :], self.constants)

    @property
    def n_fine(self) -> int:
        """Number of input sample times, ``2·s·n + 1`` (spacing h/2)."""
        return 2 * self.substeps * self.n_steps + 1

    def fine_times(self) -> np.ndarray:
        """Input sample times [s], shape (n_fine,): ``j · dt / (2 s)``."""
        return np.arange(self.n_fine) * (self.dt / (2 * self.substeps))

    def input_sequence(self, runway) -> np.ndarray:
        """The ``U`` argument for one runway, shape (n, 2s+1, nu), C order (its ``.T`` per sample
        is the Fortran-ordered (nu·(2s+1), n) matrix the Function takes).

        Parameters
        ----------
        runway : RunwayInput or mapping of str to RunwayInput
            The profile under the tyre, or ground-input name (``y_<g>``) → profile for every tyre of
            an aircraft model (:func:`sim.aircraft.runway.gear_runways`); see :meth:`InputLayout.sequence
            <sim.montecarlo.engines.inputs.InputLayout.sequence>` (which raises InputError for a wrong mapping or
            a profile that does not cover the run).

        Returns
        -------
        numpy.ndarray, shape (n_steps, 2s+1, nu)
        """
        return self.inputs.sequence(runway)

    def input_sequences(self, batch: RandomRunwayBatch) -> np.ndarray:
        """The ``U`` arguments of every realisation of a runway batch, shape (k, n, 2s+1, nu)
        (row r equals :meth:`input_sequence` of ``batch.runway(r)``; single-tyre models)."""
        return self.inputs.sequences(batch)

    def time_input(self) -> np.ndarray:
        """The ``T`` argument, shape (2, n): interval starts [s] and RMS-window weights."""
        t = self.dt * np.arange(self.n_steps)
        w = (t >= self.t_skip - 1e-9 * self.dt).astype(float)
        return np.vstack([t, w])
