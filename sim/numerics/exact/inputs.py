"""The runway inputs of an exact discretisation (:mod:`~sim.numerics.exact.discretise`): sub-grid points and values.

:func:`input_substeps_for` chooses the number of input points per output interval at which the
piecewise-cubic Hermite input of :mod:`sim.numerics.exact.discretise` is exact (or nearly) for a run's runway
profiles; :func:`subgrid_inputs` samples the profiles there.
"""

from __future__ import annotations

import math

import numpy as np

from ...runway import Delayed, MeasuredProfile, RandomRunway, RunwayInput, Superposition

#: largest number of sub-steps per output interval :func:`input_substeps_for` chooses
MAX_INPUT_SUBSTEPS = 64


def _components(runway):
    """Leaf profiles of a runway input (through delays and superpositions), with their delay [s]."""
    stack, out = [(runway, 0.0)], []
    while stack:
        r, d = stack.pop()
        if isinstance(r, Delayed):
            stack.append((r.inner, d + r.delay))
        elif isinstance(r, Superposition):
            stack.extend((c, d) for c in r.inputs)
        else:
            out.append((r, d))
    return out


def input_substeps_for(runways, dt: float, t_end: float) -> int:
    """Sub-grid points per output interval that make the cubic-Hermite input exact (or nearly).

    1. The smallest s <= :data:`MAX_INPUT_SUBSTEPS` that puts every knot of a random runway
       (every ``dx / V`` from its start, delays included) and every breakpoint of the other
       profiles inside the run (start and end of a bump, corners of a ramp) on the sub-grid: the
       input is then exactly cubic between sub-grid points and the discretisation exact (class C
       at 55 m/s, dx = 1/80 m, 1 ms: knots every 5/22 ms, s = 22; a bump starting on the grid: 1).
    2. Otherwise, for a spline runway (:class:`~sim.runway.RandomRunway`, a B-spline
       :class:`~sim.runway.MeasuredProfile`) the smallest s with h = dt/s <= (knot spacing)/4 whose
       knot phase does not drift slowly: the phase step per knot, frac(Δ/h), must alias to a
       spatial frequency of at least 2 n_max (else the Hermite errors at successive knots add up
       coherently and reach the body mode: s = 18 at 55 m/s gives 7 × 10⁻⁹ where s = 16 gives
       3 × 10⁻⁹ and s = 22 4 × 10⁻¹¹).  Without a spline, s = 16.

    Parameters
    ----------
    runways : RunwayInput or iterable of RunwayInput
        The profile(s) of the run (e.g. the values of a ground-input → profile dict).
    dt, t_end : float
        Output interval and run length [s].

    Returns
    -------
    int
        In 1 .. :data:`MAX_INPUT_SUBSTEPS`.
    """
    rws = [runways] if isinstance(runways, RunwayInput) else list(runways)
    grids, breaks, spans = [], [], []          # uniform knot grids (Δt, offset, dx, n_max); other spans
    for rw in rws:
        for leaf, delay in _components(rw):
            if isinstance(leaf, RandomRunway):
                grids.append((leaf.grid_spacing / leaf.speed, leaf.start + delay, leaf.grid_spacing, leaf.n_max))
            elif isinstance(leaf, MeasuredProfile) and leaf.effective_interpolation == "bspline":
                spans.append(float(np.diff(leaf.distance).min()) / leaf.speed)
                breaks += [b + delay for b in leaf.breakpoints()]
            else:
                breaks += [b + delay for b in leaf.breakpoints()]
    inside = np.array([b for b in breaks if 0.0 < b < t_end])

    def on_grid(x):
        x = np.asarray(x, dtype=float)
        return bool(np.all(np.abs(x - np.round(x)) <= 1e-9 * np.maximum(1.0, np.abs(x))))

    if not spans:
        for q in range(1, MAX_INPUT_SUBSTEPS + 1):
            h = dt / q
            if on_grid(inside / h) and all(on_grid([tau / h, off / h]) for tau, off, _, _ in grids):
                return q
    if not grids and not spans:
        return 16
    finest = min([g[0] for g in grids] + spans)
    s0 = max(1, math.ceil(4.0 * dt / finest - 1e-9))
    for q in range(s0, MAX_INPUT_SUBSTEPS + 1):
        ok = True
        for tau, _, dx, n_max in grids:
            phase = (tau * q / dt) % 1.0
            ok &= min(phase, 1.0 - phase) / dx >= 2.0 * n_max
        if ok:
            return q
    return MAX_INPUT_SUBSTEPS


def subgrid_inputs(model, runways: dict, constants: dict, n_steps: int, dt: float, s: int) -> np.ndarray:
    """The model inputs at the sub-grid points ``j dt/s``, j = 0 .. n_steps·s.

    Parameters
    ----------
    model : Model
    runways : dict
        Ground-input name → :class:`~sim.runway.RunwayInput`.
    constants : dict
        Other input name → constant value.
    n_steps, dt, s
        Output intervals, output interval [s], sub-steps.

    Returns
    -------
    numpy.ndarray, shape (n_steps·s + 1, nu)
    """
    t = np.arange(n_steps * s + 1) * dt / s  # (j dt) / s: the last point is t_end itself, not one ulp past it
    U = np.zeros((t.size, len(model.input_names)))
    for g, rw in runways.items():
        rw.check_covers(float(t[-1]))
        inner, delay = rw, 0.0
        while isinstance(inner, Delayed):  # the same profile reaching a later gear: its own NumPy path
            inner, delay = inner.inner, delay + inner.delay
        y, yd = inner.elevation_on_grid(t - delay)
        U[:, model.input_names.index(g)] = y
        U[:, model.input_names.index(f"{g}_dot")] = yd
    for name, v in constants.items():
        U[:, model.input_names.index(name)] = v
    return U
