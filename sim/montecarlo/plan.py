"""The plan of a Monte Carlo run (:func:`plan_run`): the arguments checked against the model, the run
configuration, every sample's parameter vector and the engine that computes them (:class:`RunPlan`).

The checks run in this order, so that a call with several faults reports the same one as before the
split of :func:`sim.montecarlo.monte_carlo`: the runway tracks and the integrator for the model, the
model's own fitness for the Monte Carlo (stiff models: one tyre and a static-equilibrium
initialiser), the sample count, the seed, the roughness class, the speed, the memory bound, then the
parameters and their draws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError
from ..io.resources import check_memory
from ..runway.psd import roughness_gd_n0
from . import sampling
from .config import MonteCarloConfig
from .engine import SampleBatchEngine, engine_class, engine_for, engine_kind
from .options import Execution, TimeGrid
from .signals import check_batchable, ground_inputs, is_aircraft

if TYPE_CHECKING:
    from ..core.model import Model
    from ..core.params import ParameterGroup


@dataclass(frozen=True)
class RunPlan:
    """Everything a run computes from, checked.

    Attributes
    ----------
    model : sim.core.model.Model
        The model with its tables fitted to the base parameters.
    config : MonteCarloConfig
        The run configuration (saved as ``montecarlo.json``).
    base : ParameterGroup
        The nominal parameters (defaults with the overrides).
    uncertainty : dict
        Parameter name → :class:`~sim.montecarlo.sampling.Distribution`.
    P : numpy.ndarray, shape (N, np)
        Every sample's parameter vector [SI].
    engine : SampleBatchEngine
        The run's engine (:func:`~sim.montecarlo.engine.engine_for`).
    """

    model: Model
    config: MonteCarloConfig
    base: ParameterGroup
    uncertainty: dict
    P: np.ndarray
    engine: SampleBatchEngine

    @property
    def param_idx(self) -> list[int]:
        """Columns of ``P`` of the uncertain parameters, in the order of the table."""
        return [self.model.parameter_names.index(n) for n in self.uncertainty]


def _check_count(name: str, v, unit: str = "") -> int:
    """``v`` as int, or :class:`InputError` unless an integer > 0."""
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v <= 0:
        raise InputError(f"{name} must be an integer > 0{unit}, got {v!r}")
    return int(v)


def _check_speed(speed) -> float:
    """``speed`` [m/s] as float, or :class:`InputError` unless a finite number > 0."""
    if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not (0 < speed < math.inf):
        raise InputError(f"speed must be > 0 m/s and finite, got {speed!r}")
    return float(speed)


def _check_tracks(m, tracks) -> str | None:
    """The run's ``tracks``: None for single-tyre models, ``"same"``/``"independent"`` for aircraft."""
    if tracks is not None and tracks not in ("same", "independent"):
        raise InputError(f"tracks must be 'same' or 'independent', got {tracks!r}")
    if not is_aircraft(m) or len(ground_inputs(m)) < 2:
        if tracks not in (None, "same"):
            raise InputError(f"tracks={tracks!r} needs a multi-gear aircraft model; model {m.alias!r} has one "
                             "tyre (expected tracks=None)")
        return None
    if tracks == "independent" and not m.params_class.ROLL:
        raise InputError(f"tracks='independent' needs an aircraft model with roll (left and right gears); model "
                         f"{m.alias!r} lumps its mains on one track (expected tracks='same', or model 'full')")
    return tracks or "same"


def _check_integrator(m, integrator) -> str | None:
    """The run's integrator: for linear models ``"exact"`` (the exact discretisation, their default) or
    None (``"rk4"``: the RK4 batch, as runs stored before the exact one); None for the other non-stiff
    models (the RK4 batch only); for stiff models ``"rk4"`` (the oleo gear's fixed-step batch, its
    default) or ``"cvodes"`` (per sample)."""
    if integrator not in (None, "rk4", "exact", "cvodes"):
        raise InputError(f"integrator must be 'exact', 'rk4', 'cvodes' or None (the model's default), "
                         f"got {integrator!r}")
    if m.default_integrator != "cvodes":
        if integrator == "cvodes":
            raise InputError(f"integrator='cvodes' is the per-sample path of stiff models (the nonlinear gear); "
                             f"model {m.alias!r} runs through the RK4 batch (expected integrator=None or 'rk4')")
        if integrator == "exact" and not m.linear:
            raise InputError(f"integrator='exact' is the exact discretisation of linear models; model {m.alias!r} "
                             "is not linear (expected integrator=None or 'rk4')")
        return "exact" if m.linear and integrator in (None, "exact") else None
    if integrator == "exact":
        raise InputError(f"integrator='exact' is the exact discretisation of linear models; model {m.alias!r} is "
                         "stiff and nonlinear (expected integrator=None, 'rk4' or 'cvodes')")
    return integrator or ("rk4" if m.kind == "oleo" else "cvodes")


def _check_model(m, overrides: dict) -> dict:
    """The nominal overrides of a run of ``m`` (a stiff model's Monte Carlo defaults under the user's), or
    :class:`InputError` for a model the Monte Carlo cannot run (with the reason)."""
    stiff = m.default_integrator == "cvodes"
    oleo = bool((getattr(m.module, "EXTRA", None) or {}).get("aircraft", {}).get("oleo"))
    if (stiff or oleo) and len(ground_inputs(m)) > 1:
        why = "oleo gears" if oleo else f"stiff {m.default_integrator!r} dynamics, e.g. oleo gears"
        raise InputError(f"Monte Carlo of model {m.alias!r} ({len(ground_inputs(m))} tyres, {why}) is not supported: "
                         "the per-sample CVODES path (from a static equilibrium) drives one tyre and the multi-gear "
                         "(delayed runways) path is fixed-step RK4 from x = 0; expected a single-tyre stiff model "
                         "or an aircraft model with linear/active struts")
    if not stiff:
        check_batchable(m)
        return overrides
    from .engines.cvodes import NOMINAL_DEFAULTS, check_cvodes_supported

    check_cvodes_supported(m)
    return {**NOMINAL_DEFAULTS.get(m.name, {}), **overrides}


def plan_run(m, samples, seed, runway_class, speed, grid: TimeGrid, execution: Execution, uncertainty, params,
             inputs, tracks, integrator, overrides: dict) -> RunPlan:
    """Check a run's arguments against the model ``m`` and draw its samples' parameters.

    Parameters
    ----------
    m : sim.core.model.Model
        The run's model (resolved by the caller).
    samples, seed, runway_class, speed, uncertainty, params, inputs, tracks, integrator, overrides
        As for :func:`sim.montecarlo.monte_carlo`.
    grid : TimeGrid
    execution : Execution

    Returns
    -------
    RunPlan

    Raises
    ------
    InputError, UnknownParameterError, ParameterError
        As listed by :func:`sim.montecarlo.monte_carlo`.
    """
    tracks = _check_tracks(m, tracks)
    integrator = _check_integrator(m, integrator)
    overrides = _check_model(m, overrides)
    samples = _check_count("sample count (samples)", samples)
    seed = sampling._check_seed(seed)
    roughness_gd_n0(runway_class)
    speed = _check_speed(speed)
    n_steps, chunk = grid.n_steps, execution.chunk_size
    # parameter draws and the sample table, plus one chunk's runway inputs and signals on the grid
    per_sample = 8.0 * (len(m.parameter_names) + 64)
    per_chunk = 8.0 * min(chunk, samples) * (n_steps + 1) * 2 * (len(m.input_names) + 8)
    check_memory(samples * per_sample + per_chunk,
                 f"a Monte Carlo run of {samples} samples of {grid.t_end:g} s at dt = {grid.dt:g} s",
                 "use fewer samples, a smaller chunk size, a shorter t_end or a larger dt")
    base = m.params(params, **overrides)
    m = m.fit(base)  # tables (a metering pin) of the base set's knot counts
    dists = sampling.parse_uncertainty(uncertainty, m.parameter_names)
    P = sampling.sample_parameters(base, dists, m.parameter_names, seed, range(samples))
    substeps = engine_class(engine_kind(m, integrator)).run_substeps(m, P, grid.dt, speed)
    roughness = runway_class.strip().upper() if isinstance(runway_class, str) else float(runway_class)
    cfg = MonteCarloConfig(m.name, samples, seed, roughness, speed, grid.t_end, grid.dt, grid.t_skip, substeps, chunk,
                           dict(sorted(overrides.items())), {k: d.label() for k, d in dists.items()},
                           {k: float(v) for k, v in sorted((inputs or {}).items())}, tracks, integrator)
    return RunPlan(m, cfg, base, dists, P, engine_for(m, cfg, n_steps))
