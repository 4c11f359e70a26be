"""A flat-runway run of an oleo gear on an output grid: the CVODES integrator and the outputs along it.

The drop test (:mod:`sim.oleo.drop`) and the Coulomb slip law's phases (:mod:`sim.oleo.spin_up`)
integrate with :func:`grid_integrator` and read the outputs with :func:`evaluate_outputs`.
"""

from __future__ import annotations

from functools import lru_cache

import casadi as ca
import numpy as np

#: outputs whose product is the strut power Fs·ṡ [W], integrated as the absorbed strut energy
STRUT_POWER = ("strut_force", "stroke_rate")

@lru_cache(maxsize=16)
def grid_integrator(m, n_steps: int, dt: float, rtol: float, atol: float, max_step: float,
                quad_outputs: tuple = STRUT_POWER):
    """CVODES on the output grid with the product of ``quad_outputs`` (the absorbed strut energy ∫Fs·ṡ dt)
    as its quadrature (0 for none)."""
    x = ca.SX.sym("x", len(m.state_names))
    p = ca.SX.sym("p", len(m.parameter_names))
    out = m.dynamics(0.0, x, ca.DM.zeros(len(m.input_names)), p)
    quad = ca.SX(1.0) if quad_outputs else ca.SX(0.0)
    for name in quad_outputs:
        quad = quad * out[1 + m.output_names.index(name)]
    grid = dt * np.arange(1, n_steps + 1)
    opts = {"reltol": rtol, "abstol": atol, "max_step_size": max_step, "max_num_steps": 10 ** 7}
    return ca.integrator("drop_cvodes", "cvodes", {"x": x, "p": p, "ode": out[0], "quad": quad}, 0.0, grid, opts)


def evaluate_outputs(model, X: np.ndarray, p: np.ndarray) -> dict[str, np.ndarray]:
    """Model outputs along a flat-runway trajectory ``X`` (nx, n) for parameters ``p``.

    Parameters
    ----------
    model : Model
    X : numpy.ndarray, shape (nx, n)
        States along the run.
    p : numpy.ndarray, shape (np,)
        Parameters in the model's order.

    Returns
    -------
    dict of str to numpy.ndarray, shape (n,)
    """
    m = model
    n = X.shape[1]
    outs = m.dynamics.map(n)(0.0, X, ca.DM.zeros(len(m.input_names), n), ca.repmat(ca.DM(p), 1, n))
    return {name: np.array(v).ravel() for name, v in zip(m.output_names, outs[1:])}
