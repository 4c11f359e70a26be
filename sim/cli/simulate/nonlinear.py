"""Nonlinear-gear options of `landing-gear simulate` (registered via its EXTENSIONS/ARGUMENT_HOOKS).

The nonlinear model (docs/theory/gear-models.md, oleo-pneumatic gear) is written in absolute coordinates from the touchdown
configuration (strut fully extended, tyre just touching), so its zero state is not a rest point.
Taxi with this model starts from static equilibrium (solved, not guessed) at lift λ.
For ``--model nonlinear`` the hook therefore solves the static equilibrium
(:func:`sim.oleo.equilibrium.static_equilibrium`, with every ``--set`` override) at the lift ratio
of the run — ``--lift-ratio`` (default 0: the full weight on the gear), or ``--set lam=...`` —
on the runway elevation at t = 0, and passes it as ``x0``.  ``--start touchdown`` gives the
previous behaviour, x0 = 0 (strut fully extended without its top-out preload, tyre just
touching, at rest), which is not a rest point of the model.

The ``--json`` object gains ``"start"`` (:func:`starting_point`): which starting point the run
used — determined from the run's own initial state against the equilibrium solved for its
parameters — the lift ratio, the equilibrium positions, stroke and forces.  Because
``"metrics"`` are computed generically (body displacement from z1 = 0, modes of the
linearisation at x = 0, which is not a rest point of this model), ``"start"`` also carries
``"metrics_about_start"``: peak body displacement and settling time of z1 − z1(0), and the body
mode of the linearisation at the solved equilibrium.
"""

from __future__ import annotations

import numpy as np

from ...errors import InputError
from .. import simulate as _simulate
from ..common import parse_overrides, resolve_model

#: simulate --model name of the nonlinear oleo-pneumatic gear
MODEL = "nonlinear"
STARTS = ("equilibrium", "touchdown")


def add_options(parser) -> None:
    """Add ``--lift-ratio`` and ``--start`` to the simulate parser."""
    g = parser.add_argument_group("nonlinear oleo gear (--model nonlinear)")
    g.add_argument("--lift-ratio", type=float, default=None,
                   help="wing lift / weight lambda during the run (default 0: full weight on the gear; "
                        "same as --set lam=...)")
    g.add_argument("--start", choices=STARTS, default=None,
                   help="initial state: the solved static equilibrium (default), or x0 = 0 (strut fully "
                        "extended without its top-out preload, tyre just touching, at rest: not a rest point)")


def apply(args, kwargs) -> None:
    """Put the nonlinear gear's starting point (and lift ratio) into the simulate() keywords."""
    if args.model != MODEL:
        given = [f for f, v in (("--lift-ratio", args.lift_ratio), ("--start", args.start)) if v is not None]
        if given:
            raise InputError(f"{'/'.join(given)} {'apply' if len(given) > 1 else 'applies'} to --model {MODEL} only, "
                             f"got --model {args.model}")
        return
    overrides = parse_overrides(args.overrides)
    if args.lift_ratio is not None and "lam" in overrides:
        raise InputError("give the lift ratio either as --lift-ratio or as --set lam=..., not both")
    if "lam" not in overrides:
        kwargs["lam"] = 0.0 if args.lift_ratio is None else args.lift_ratio
    if (args.start or "equilibrium") == "touchdown":
        kwargs["x0"] = np.zeros(len(resolve_model(args).state_names))
        return
    from ...oleo.equilibrium import static_equilibrium

    eq = static_equilibrium(resolve_model(args), **{**overrides, "lam": overrides.get("lam", kwargs.get("lam"))})
    runway = kwargs.get("runway")
    y0 = float(np.ravel(runway.sample(np.array([0.0]))[0])[0]) if runway is not None else 0.0
    x0 = eq.x.copy()
    x0[:2] += y0  # the same equilibrium, standing on the runway elevation at t = 0
    kwargs["x0"] = x0


def starting_point(result) -> dict:
    """Which starting point a nonlinear run used, found from its initial state and parameters.

    Parameters
    ----------
    result : sim.simulation.result.SimulationResult
        A run of the ``nonlinear`` model.

    Returns
    -------
    dict
        ``start``: ``"static_equilibrium"`` (initial state = the solved equilibrium at the run's λ on
        the runway elevation at t = 0, to 1e-12 m), ``"touchdown"`` (x0 = 0) or ``"other"``; the lift
        ratio, the equilibrium (positions [m], stroke [m], forces [N], largest residual force [N]),
        and ``metrics_about_start``: peak |z1 − z1(0)| [m], its settling time [s] and the body mode of
        the linearisation at the equilibrium (docs/theory/metrics.md definitions).
    """
    from ...core import metrics as M
    from ...oleo.equilibrium import linearise_at_equilibrium

    lin = linearise_at_equilibrium(result.model, result.params)
    eq = lin.equilibrium
    x_init = np.array([result.states[k][0] for k in result.model.state_names])
    y0 = float(result.inputs["y"][0])
    ref = eq.x.copy()
    ref[:2] += y0
    if np.max(np.abs(x_init - ref)) <= 1e-12:
        start = "static_equilibrium"
    elif not np.any(x_init):
        start = "touchdown"
    else:
        start = "other"
    body = lin.body_mode            # classified by kinetic-energy share, not the lowest oscillatory pair
    dz = result.states["z1"] - result.states["z1"][0]
    return {
        "start": start, "lift_ratio": result.params.lam, "runway_elevation_t0_m": y0,
        "initial_z1_m": float(x_init[0]), "initial_z2_m": float(x_init[1]),
        "equilibrium": {"z1_m": float(ref[0]), "z2_m": float(ref[1]), "stroke_m": eq.stroke,
                        "tyre_deflection_m": eq.tyre_deflection, "strut_force_n": eq.strut_force,
                        "tyre_force_n": eq.tyre_force,
                        "max_residual_force_n": float(np.max(np.abs(eq.residual_forces)))},
        "metrics_about_start": {
            "peak_body_displacement_m": M.peak(dz),
            "settling_time_s": M.settling_time(result.t, dz, result.excitation_start),
            "body_mode_natural_frequency_rad_s": body.natural_frequency if body is not None else None,
            "body_mode_damping_ratio": body.damping_ratio if body is not None else None,
        },
    }


def report(result, out) -> None:
    """Add ``"start"`` (see :func:`starting_point`) to the --json object of a nonlinear run."""
    if result.model.alias == MODEL:
        out["start"] = starting_point(result)


if add_options not in _simulate.EXTENSIONS:
    _simulate.EXTENSIONS.append(add_options)
    _simulate.ARGUMENT_HOOKS.append(apply)
    _simulate.OUTPUT_HOOKS.append(report)
