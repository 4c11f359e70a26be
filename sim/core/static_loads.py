"""Static gear loads of a multi-gear aircraft from the force and moment balance (numeric)."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

G = 9.81


def static_gear_loads(params, g: float = G) -> dict[str, float]:
    """Static vertical load on every gear [N].

    Solves Σ F_i = m1 g, Σ F_i (x_i − x_cg) = 0 (and, with roll, Σ F_i (y_i − y_cg) = 0) with
    F_i = k_i (w0 + w1 (x_i − x_cg) − w2 (y_i − y_cg)), k_i the series strut–tyre rate
    k1 k2 / (k1 + k2) (1 for oleo gears): for two gears in a pitch-plane model, or three in a
    full model, this is the statically determinate moment balance (independent of k_i).

    Parameters
    ----------
    params : AircraftParams
        Aircraft parameter set (its class lists the gears).
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    dict of str to float
        Gear name → load [N], in gear order.

    Raises
    ------
    ParameterError
        If the balance is singular (gears cannot resist pitch/roll).
    """
    cls = type(params)
    xc = params.x_cg
    yc = params.y_cg if cls.ROLL else 0.0
    ks, rows = [], []
    for name, kind in cls.GEARS:
        if kind == "OleoStrut":
            k = 1.0
        else:
            k1, k2 = getattr(params, f"k1_{name}"), getattr(params, f"k2_{name}")
            k = k1 * k2 / (k1 + k2)
        r = [1.0, getattr(params, f"xg_{name}") - xc]
        if cls.ROLL:
            r.append(-(getattr(params, f"yg_{name}") - yc))
        ks.append(k)
        rows.append(r)
    R, k = np.array(rows), np.array(ks)
    Gm = R.T @ (k[:, None] * R)
    if np.linalg.cond(Gm) > 1e12:
        raise ParameterError(f"the static balance of {cls.__name__} is singular: gears "
                             f"{', '.join(n for n, _ in cls.GEARS)} cannot resist "
                             f"{'pitch and roll' if cls.ROLL else 'pitch'} at these positions")
    rhs = np.zeros(R.shape[1])
    rhs[0] = params.m1 * g
    w = np.linalg.solve(Gm, rhs)
    return {name: float(v) for (name, _), v in zip(cls.GEARS, k * (R @ w))}
