"""`identify()`: gear parameters from drop-test records by weighted least squares (docs/guide/identification.md).

One parameter set θ (e.g. Cd, n, μ) is fitted to every record (the same gear at several sink
speeds): the model's outputs at the records' sample times, from an RK4 chain with exact
derivatives (:mod:`sim.identification.chain`), minimise the weighted sum of squares of the residuals
over every record and channel, by IPOPT with the Gauss–Newton Hessian JᵀWJ
(:mod:`sim.identification.nlp`).  The channel weights are W = 1/σ²: the noise levels σ are given, or
estimated from the residuals per record and channel and the fit repeated until they settle
(:mod:`sim.identification.setup`).  Bounds come from the parameters' rules (``> 0``, ``>= 0``, the model's
stated limits) and the caller's; the start is the gear's values or the caller's.  The covariance,
intervals and identifiability follow from J at the estimate (:mod:`sim.identification.uncertainty`).
"""

from __future__ import annotations

import time

from ..errors import InputError
from ..numerics.options import SolverOptions
from ..oleo.drop import oleo_model
from .setup import MAX_ITER, _names, as_records, chain_step, problem_bounds, record_setups
from .setup import BoundActiveWarning, IdentifiabilityWarning  # noqa: F401  (re-exported)
from .solve import run_fit


def identify(model, records, params, *, bounds=None, noise=None, start=None, base=None, step=None,
             solver: SolverOptions | None = None):
    """Fit gear parameters to drop-test records (module docstring; docs/guide/identification.md).

    Parameters
    ----------
    model : str or Model
        An oleo-pneumatic quarter gear (``"nonlinear"``).
    records : Record, path or sequence of them
        Drop tests of the gear (:mod:`sim.identification.records`): a path is read with its
        ``RECORD.json``.
    params : sequence of str or str
        The parameters to fit (``["Cd", "n", "mu"]`` or ``"Cd,n,mu"``): scalars of the model or
        table entries (``pin_a3``).
    bounds : dict of str to (float, float), optional
        Bounds [SI] within each parameter's rule (default: the rule, e.g. ``> 0``, and the model's
        stated limits).
    noise : dict of str to float, optional
        Noise standard deviation σ per channel [SI] (W = 1/σ²); channels not given are estimated
        from the residuals, and the covariance then scaled by s².
    start : dict of str to float, optional
        Starting values [SI] (default: the base gear's).
    base : ParameterGroup, optional
        The gear's other parameters (default the model's defaults); each record's conditions
        (mass, lift ratio, pin, tyre curve) are applied on top.
    step : float, optional
        RK4 step [s] of the chain, at most 1 ms.  Default: h·|λ|max = 1 at the start (four times
        the oleo step rule's step, :func:`rule_substeps`), halved and the fit repeated from its
        estimate while the chain's discretisation error exceeds a tenth of the noise level, down
        to the rule's step (:func:`sim.identification.solve.run_fit`).
    solver : SolverOptions, optional
        IPOPT's iteration limit (default 100), tolerance (default 1e-8), log and C compilation.

    Returns
    -------
    sim.identification.result.FitResult

    Raises
    ------
    InputError
        A model that is not an oleo gear, an unknown parameter, bad bounds, start, noise or step.
    RecordError
        A record that cannot be read.
    OptimisationError
        IPOPT failed (status and best point attached).

    Warns
    -----
    BoundActiveWarning, IdentifiabilityWarning, sim.oleo.fixed_step.StepRuleWarning
    """
    t0 = time.perf_counter()
    m = oleo_model(model)
    recs = as_records(records)
    names = _names(m, params)
    base = m.params(base)
    if solver is not None and not isinstance(solver, SolverOptions):
        raise InputError(f"solver must be a SolverOptions, got {type(solver).__name__}")
    solver = (solver or SolverOptions()).with_defaults(max_iter=MAX_ITER)
    setups = record_setups(m, base, recs, names)
    theta0, lo, hi = problem_bounds(m, base, names, start, bounds)
    n_res = sum(s.record.t.size * len(s.channels) for s in setups)
    if n_res <= len(names):
        raise InputError(f"{n_res} recorded samples cannot determine {len(names)} parameters")
    return run_fit(m, names, setups, base, (theta0, lo, hi), noise, chain_step(step), solver, t0)

