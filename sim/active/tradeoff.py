"""The damping floor against comfort: the feasibility boundary of an actuator (docs/guide/active.md).

:func:`damping_tradeoff` finds the largest reachable damping floor (``optimise_pid`` with
``objective="damping"``: maximise ζv subject to every constraint of the default design) and the
default design's Wk RMS at a set of floors from 0.05 up to just below it.  The lowest floor is
solved first; a higher floor that its optimum already meets has the same optimum (the constraint
does not bind there: the feasible set shrinks around the optimum), so only the floors above its
least damping are solved again (on the defaults, one of the four others).  Each floor is solved
from the damping optimum's gains first: they meet every constraint at any floor up to the
largest, and from them the low floors reach a better optimum than from the Ziegler–Nichols gains
(Wk RMS 0.26743 against 0.26952 m/s² on the defaults).  Near the largest floor IPOPT may still
end with ``Infeasible_Problem_Detected`` from either start (seen at 0.005, 0.0099 and 0.01
below it, not at 0.0101 or 0.012), so a floor that fails from one start is solved again from the other.
"""

from __future__ import annotations

from concurrent.futures import Future
from dataclasses import dataclass, field

import numpy as np

from ..errors import OptimisationError
from ..numerics.jobs import borrowed
from .optimise import optimise_pid

#: the lowest floor of the curve [-] and how far below the largest reachable one its last point is [-]
#: (on the defaults, from the damping optimum: 0.012 below, 15 IPOPT iterations; 0.005 and 0.01 below,
#: Infeasible_Problem_Detected; 0.002 below, 93 iterations)
LOWEST_FLOOR, BELOW_MAX = 0.05, 0.012


@dataclass
class DampingTradeoff:
    """The Wk RMS of the optimised design at each damping floor, and the largest reachable floor.

    Attributes
    ----------
    zeta_max : float
        Largest reachable damping floor [-] (every other constraint of the design holding).
    floors : numpy.ndarray, shape (n,)
        Damping floors ζmin [-].
    objective : numpy.ndarray, shape (n,)
        Optimised Wk RMS of z1'' on the bump [m/s²] (NaN where IPOPT failed).
    min_damping : numpy.ndarray, shape (n,)
        Least closed-loop damping ratio of each optimum [-].
    settling_time_s : list of float or None
    passive : float
        The passive gear's Wk RMS on the same bump [m/s²].
    results : list of OptimisationResult or OptimisationError
        One per floor (the lowest floor's result again where it was reused).
    damping_optimum : OptimisationResult or None
        ``optimise_pid(objective="damping")``: the gains that reach ``zeta_max``.
    """

    zeta_max: float
    floors: np.ndarray
    objective: np.ndarray
    min_damping: np.ndarray
    settling_time_s: list
    passive: float
    results: list = field(default_factory=list)
    damping_optimum: object = None

    def to_dict(self) -> dict:
        """JSON-ready dict."""
        return {"zeta_max": self.zeta_max, "floors": self.floors.tolist(), "objective_m_s2": self.objective.tolist(),
                "min_damping": self.min_damping.tolist(), "settling_time_s": self.settling_time_s,
                "passive_m_s2": self.passive,
                "damping_optimum_gains": None if self.damping_optimum is None else self.damping_optimum.values}

    def figure(self):
        """Wk RMS against the damping floor, with the passive gear and the largest reachable floor.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(self.floors, self.objective, "o-", label="optimised PID (Wk objective)")
        ax.axhline(self.passive, color="k", ls="--", lw=1, label="passive gear")
        ax.axvline(self.zeta_max, color="r", ls=":", lw=1.2, label=f"largest reachable floor {self.zeta_max:.3f}")
        ax.set_title("Damping floor against comfort: the servo jack's feasibility boundary")
        ax.set_xlabel("damping floor ζmin of every closed-loop mode [-]")
        ax.set_ylabel("Wk-weighted RMS body acceleration [m/s²]")
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        return fig


def damping_tradeoff(model="active", *, floors=None, points: int = 5, pool=None, **kwargs) -> DampingTradeoff:
    """The trade-off of the damping floor against the Wk objective, up to the largest reachable floor.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a PID block (default ``"active"``).
    floors : sequence of float, optional
        Floors to optimise at; default ``points`` floors from 0.05 to 0.012 below the largest.
    points : int
        Number of default floors (≥ 2).
    pool : sim.numerics.jobs.JobPool, optional
        Worker processes: the floors are optimised side by side once the largest is known (the
        highest and the lowest at once, then the floors above the lowest's least damping)
        (default a :class:`~sim.numerics.jobs.JobPool` of :func:`~sim.numerics.jobs.default_workers` workers).
    **kwargs
        Further :func:`.optimise.optimise_pid` arguments (the same for every point).  A point
        starts from ``start`` when given, else from the damping optimum's gains and, if IPOPT
        fails there, from the Ziegler–Nichols gains (:func:`floor_point`).

    Returns
    -------
    DampingTradeoff
    """
    with borrowed(pool) as jobs:
        top = jobs.submit(optimise_pid, model, objective="damping", damping_floor=0.0, **kwargs).result()
        zeta_max = float(top.constraints["min_damping_ratio"])
        floors = np.linspace(LOWEST_FLOOR, zeta_max - BELOW_MAX, max(int(points), 2)) if floors is None \
            else np.asarray(floors, float)
        starts = [kwargs.pop("start")] if "start" in kwargs else [top.values, None]
        order = np.argsort(floors, kind="stable")
        # the highest floor (the longest solve, near the boundary) and the lowest first
        futures = {i: jobs.submit(floor_point, model, float(floors[i]), starts, **kwargs)
                   for i in dict.fromkeys([order[-1], order[0]])}
        low = _outcome(futures[order[0]])
        free = low.constraints["min_damping_ratio"] if not isinstance(low, Exception) else -np.inf
        for i in order[1:-1]:  # a floor the lowest floor's optimum meets has that optimum: not solved again
            futures[i] = low if floors[i] <= free else \
                jobs.submit(floor_point, model, float(floors[i]), starts, **kwargs)
        results = [_outcome(futures[i]) for i in range(len(floors))]
    J, zeta, ts = [], [], []
    passive = None
    for r in results:
        if isinstance(r, OptimisationError):
            J.append(np.nan), zeta.append(np.nan), ts.append(None)
            continue
        passive = r.objective_passive
        J.append(r.objective), zeta.append(r.constraints["min_damping_ratio"]), ts.append(r.loop["settling_time_s"])
    return DampingTradeoff(zeta_max, floors, np.array(J), np.array(zeta), ts, passive, results, top)


def _outcome(job):
    """A job's OptimisationResult, its OptimisationError, or ``job`` itself when it is already a result."""
    if not isinstance(job, Future):
        return job
    try:
        return job.result()
    except OptimisationError as err:
        return err


def floor_point(model, floor: float, starts, **kwargs):
    """``optimise_pid(model, damping_floor=floor, start=s, **kwargs)`` from the first start that converges.

    Parameters
    ----------
    model : str or Model
    floor : float
        Damping floor ζmin [-].
    starts : sequence of dict or None
        Starting gains to try in order (None: the Ziegler–Nichols gains).
    **kwargs
        Further :func:`.optimise.optimise_pid` arguments.

    Returns
    -------
    OptimisationResult

    Raises
    ------
    OptimisationError
        The last start's failure, when none converges.
    """
    for start in starts[:-1]:
        try:
            return optimise_pid(model, damping_floor=floor, start=start, **kwargs)
        except OptimisationError:
            pass
    return optimise_pid(model, damping_floor=floor, start=starts[-1], **kwargs)
