"""Is active gear worth it on a rough runway? Every controller against the actuator's limit (docs/guide/active.md).

The study of the active section of the report: on the stationary ISO 8608 class-C runway at 55 m/s,
the H2 bound of the servo jack (:func:`~sim.active.bound.h2_bound`: LQR, and LQG from the six
sensors, at the budget 3σ(xv) = x_v,max), and these controllers, each run on the linearised loop
(stationary Wk RMS and σ(xv)) and in the nonlinear gear (the 0.10 m bump and the simulated 30 s
class-C run, spool saturation included):

- passive (zero gains);
- today's PID of the body displacement (the default :func:`~sim.active.optimise.optimise_pid`);
- the realisable controller: a static gain vector on the six sensors with integral action on the
  body displacement (:data:`REALISABLE_FEEDBACK`, :data:`REALISABLE_GAINS`), tuned by IPOPT for the
  stationary Wk RMS at the same spool budget, twice — *recommended* (with the default design's damping
  floor, decay margin and 0.10 m bump constraints: stroke, command headroom, settling) and
  *unconstrained* (only the decay margin and the budget: comparable with the bound), the latter
  started from the former;
- the LQG controller (its stationary figure is the LQG bound) and the LQR (the bound): both
  simulated as linear controllers driving the spool command (:func:`~sim.active.controlled.simulate_controlled`);
  the LQR needs the runway-filter state, which it gets here exactly from the tyre's deflection and
  force (a full-information controller, labelled so).

Every controller's stationary Wk RMS is at least the bound at its own σ(xv) (:meth:`~.bound.point.H2Bound.at`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core.comfort import wk_state_space
from ..covariance import ShapingFilter
from ..io.atomic import write_text
from ..runway import Bump
from .bound import h2_bound
from .controlled import LinearController, controller_figures, pass_through_parameters
from .gains import selection
from .bound.lqg import loop_figures_stationary
from .optimise import optimise_pid
from .options import DesignSpec, GainSpec, SolverOptions

#: the realisable controller's signals: the PID on the first (its integral), a static gain on each
REALISABLE_FEEDBACK = ("body_displacement", "body_velocity", "body_acceleration", "stroke", "stroke_velocity",
                       "jack_displacement")
#: its gains: the static gain vector (Kp on the body displacement, Ks on the others) and integral action;
#: no Kd (the derivative of the body displacement is the body velocity, already a static gain)
REALISABLE_GAINS = ("Kp", "Ki", "Ks_bv", "Ks_ba", "Ks_st", "Ks_sv", "Ks_jd")
#: IPOPT's iteration limit of the realisable designs (measured: 62 and 123 iterations)
REALISABLE_MAX_ITER = 300
#: the "unconstrained" design's limits: a stroke and raw-command bound no design reaches [m], no floor or band
UNCONSTRAINED = {"damping_floor": None, "settle_window": None, "command_headroom": 1e3, "stroke_limit": 1.0}
#: the outputs that give the LQR's full information: plant states, runway elevation and rate (through the tyre)
FULL_INFORMATION = ("body_displacement", "stroke", "body_velocity", "stroke_velocity", "spool", "jack_extension",
                    "tyre_deflection", "tyre_force")
#: plant states of the bound's augmented system, in its order
PLANT_STATES = ("z1", "z2", "z1_dot", "z2_dot", "xv", "d")
#: table rows: key -> label
CONTROLLERS = {
    "passive": "Passive",
    "pid": "PID, body displacement (default optimise_pid)",
    "recommended": "Multi-signal, recommended (floor, margin, bump limits)",
    "unconstrained": "Multi-signal, unconstrained",
    "lqg": "LQG, six sensors (stationary: the LQG bound)",
    "lqr": "LQR, full information (stationary: the LQR bound)",
}


def realisable_designs(m, rms_spool: float, *, roughness="C", speed: float = 55.0) -> dict:
    """The recommended and the unconstrained realisable controller (module docstring).

    Parameters
    ----------
    m : Model
        The servo gear (resolved).
    rms_spool : float
        Spool budget σ(xv) [m].
    roughness, speed
        The stationary runway.

    Returns
    -------
    dict
        ``"recommended"`` and ``"unconstrained"``: :class:`~.result.OptimisationResult`.
    """
    solver = SolverOptions(max_iter=REALISABLE_MAX_ITER)
    spec = dict(objective="h2", rms_spool=rms_spool, roughness=roughness, speed=speed)
    rec = optimise_pid(m, REALISABLE_FEEDBACK, spec=DesignSpec(**spec), solver=solver,
                       gains=GainSpec(gains=REALISABLE_GAINS, start="search"))
    free = optimise_pid(m, REALISABLE_FEEDBACK, spec=DesignSpec(**spec, **UNCONSTRAINED), solver=solver,
                        gains=GainSpec(gains=REALISABLE_GAINS, start=rec.values))
    return {"recommended": rec, "unconstrained": free}


def lqr_controller(m, bound) -> LinearController:
    """The bound's LQR gain as a controller of the gear's outputs: full information (module docstring).

    The plant states and the runway's (y, ẏ) are an invertible map of :data:`FULL_INFORMATION`
    (the tyre's deflection and force carry y and ẏ); the runway filter's state η follows from (y, ẏ)
    through its output matrix; the Wk filter's states are the controller's own, driven by the
    measured body acceleration.

    Parameters
    ----------
    m : Model
        The servo gear (resolved).
    bound : H2Bound
        Of :func:`~sim.active.bound.h2_bound` on ``m``.

    Returns
    -------
    LinearController
    """
    K = bound.gain.K.reshape(1, -1)
    names = list(bound.gain.state_names)
    lin = m.linearise(pass_through_parameters(m), outputs=FULL_INFORMATION)
    cols = [lin.state_names.index(s) for s in PLANT_STATES]
    ground = [lin.input_names.index("y"), lin.input_names.index("y_dot")]
    T = np.linalg.inv(np.hstack([lin.C[:, cols], lin.D[:, ground]]))  # outputs -> [x_plant, y, y_dot]
    _, _, Cu, _ = ShapingFilter(bound.speed, bound.roughness).state_space()
    to_state = np.vstack([T[:len(PLANT_STATES)], np.linalg.solve(Cu, T[len(PLANT_STATES):])])  # -> [x, eta]
    Aw, Bw, _, _ = wk_state_space()
    q = Aw.shape[0]
    iw = [names.index(f"wk_{i + 1}") for i in range(q)]
    ix = [names.index(s) for s in (*PLANT_STATES, "eta_y", "eta_y_dot")]
    D = np.hstack([-K[:, ix] @ to_state, np.zeros((1, 1))])
    B = np.hstack([np.zeros((q, len(FULL_INFORMATION))), np.asarray(Bw).reshape(q, 1)])
    return LinearController(Aw, B, -K[:, iw], D, (*FULL_INFORMATION, "body_acceleration"), "LQR (full information)")


def lqg_controller(bound) -> LinearController:
    """The bound's LQG controller as a :class:`~.controlled.LinearController` of the sensors.

    Parameters
    ----------
    bound : H2Bound

    Returns
    -------
    LinearController
    """
    c = bound.controller
    return LinearController(c.A, c.B, c.C, c.D, c.outputs, "LQG")


@dataclass
class LimitStudy:
    """Every controller of the study: stationary and simulated figures, and the bound.

    Attributes
    ----------
    bound : H2Bound
    rows : dict
        Controller key (:data:`CONTROLLERS`) → {"stationary_wk_rms_m_s2", "stationary_rms_spool_m",
        "bound_at_own_spool_m_s2", "random_wk_rms_m_s2", "bump_wk_rms_m_s2", "gains"}.
    designs : dict
        ``"recommended"``, ``"unconstrained"``: the optimisation results.
    files : list of pathlib.Path
    """

    bound: object
    rows: dict
    designs: dict
    files: list = field(default_factory=list)

    def markdown(self) -> str:
        """The table: stationary class C (Wk RMS, σ(xv), the bound there), simulated 30 s class C, 0.10 m bump."""
        head = ("| Controller | Stationary Wk RMS [m/s²] | σ(xv) [mm] | LQR bound at that σ(xv) [m/s²] "
                "| Simulated 30 s class C, Wk RMS [m/s²] | 0.10 m bump, Wk RMS [m/s²] |\n|---|---|---|---|---|---|")
        lines = [head]
        for k, r in self.rows.items():
            lines.append(f"| {CONTROLLERS[k]} | {r['stationary_wk_rms_m_s2']:.4f} | {1e3 * r['stationary_rms_spool_m']:.3f} "
                         f"| {r['bound_at_own_spool_m_s2']:.4f} | {r['random_wk_rms_m_s2']:.4f} "
                         f"| {r['bump_wk_rms_m_s2']:.4f} |")
        return "\n".join(lines)

    def csv_text(self) -> str:
        """The table as CSV (SI units)."""
        keys = ("stationary_wk_rms_m_s2", "stationary_rms_spool_m", "bound_at_own_spool_m_s2", "random_wk_rms_m_s2",
                "bump_wk_rms_m_s2")
        out = ["controller," + ",".join(keys)]
        out += [f"{k}," + ",".join(f"{r[c]:.10g}" for c in keys) for k, r in self.rows.items()]
        return "\n".join(out) + "\n"

    def figure(self):
        """The frontier (LQR Wk RMS against σ(xv)) with every controller as a point."""
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4.5))
        s, w = np.array(self.bound.frontier).T
        ax.plot(1e3 * s, w, "-", color="0.3", label="LQR bound (frontier)")
        for (k, r), mk in zip(self.rows.items(), "osD^vP"):
            ax.plot(1e3 * r["stationary_rms_spool_m"], r["stationary_wk_rms_m_s2"], mk, label=CONTROLLERS[k])
        ax.axvline(1e3 * self.bound.rms_spool_m, ls=":", color="0.5", label="budget 3σ(xv) = x_v,max")
        ax.set_xlim(0.0, 1e3 * max(s.max(), *(r["stationary_rms_spool_m"] for r in self.rows.values())) * 1.05)
        ax.set_xlabel("spool RMS σ(xv) [mm] (the passive gear at 0)")
        ax.set_ylabel("stationary Wk-weighted RMS body acceleration [m/s²]")
        ax.set_title(f"Servo jack on ISO 8608 class {self.bound.roughness} at {self.bound.speed:g} m/s: "
                     "controllers against the bound")
        ax.legend(fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        return fig

    def as_dict(self) -> dict:
        """JSON-ready: the bound's figures and every row."""
        return {"bound": {k: v for k, v in self.bound.as_dict().items() if k not in ("gain", "controller")},
                "rows": self.rows, "labels": dict(CONTROLLERS),
                "designs": {k: {"values": d.values, "status": d.status, "iterations": d.iterations,
                                "settings": d.settings} for k, d in self.designs.items()}}


def _pid_row(m, gains: dict, primary: str, roughness, speed) -> dict:
    """Stationary and simulated figures of a PID / static-gain controller of the gear's own block."""
    from ..core.comfort import weighted
    from ..runway import RandomRunway
    from ..simulation.simulate import simulate
    from .study import RANDOM

    p = m.params(require_stable=0.0).replace(**selection(m, primary), **gains)
    wk, spool, _ = loop_figures_stationary(m, p, roughness, speed)
    rw = RandomRunway(RANDOM["roughness"], RANDOM["speed"], duration=RANDOM["duration"], seed=RANDOM["seed"])
    runs = {"bump": simulate(m, p, Bump(height=0.10), t_end=10.0), "random": simulate(m, p, rw, t_end=RANDOM["duration"])}
    sim = {k: float(np.sqrt(np.mean(weighted(r.t, r.outputs["body_acceleration"]) ** 2))) for k, r in runs.items()}
    return {"stationary_wk_rms_m_s2": wk, "stationary_rms_spool_m": spool, "random_wk_rms_m_s2": sim["random"],
            "bump_wk_rms_m_s2": sim["bump"], "gains": dict(gains)}


def limit_study(model="active", *, roughness="C", speed: float = 55.0, pid_gains: dict | None = None,
                out_dir=None) -> LimitStudy:
    """Run the study of the module docstring; optionally write ``table_active_limit.{csv,md}`` and the frontier plot.

    Parameters
    ----------
    model : str or Model
        The servo gear. Default ``"active"``.
    roughness, speed
        ISO 8608 class and ground speed [m/s] of the stationary runway (the simulated run is the
        report's class C at 55 m/s).
    pid_gains : dict, optional
        Today's body-displacement PID (``Kp``, ``Ki``, ``Kd``), e.g. from the report's optimisation;
        default the default :func:`~sim.active.optimise.optimise_pid`.
    out_dir : path-like, optional
        Folder of the table and ``active_limit_frontier.png``.

    Returns
    -------
    LimitStudy
    """
    from ..core.model import as_model

    m = as_model(model)
    bound = h2_bound(m, roughness, speed)
    if pid_gains is None:
        pid_gains = {k: v for k, v in optimise_pid(m).values.items()}
    designs = realisable_designs(m, bound.rms_spool_m, roughness=roughness, speed=speed)
    rows = {"passive": _pid_row(m, {"Kp": 0.0, "Ki": 0.0, "Kd": 0.0}, "body_displacement", roughness, speed),
            "pid": _pid_row(m, pid_gains, "body_displacement", roughness, speed)}
    for k, d in designs.items():
        rows[k] = _pid_row(m, d.values, REALISABLE_FEEDBACK[0], roughness, speed)
    for k, ctrl, wk, spool in (("lqg", lqg_controller(bound), bound.lqg_wk_rms, bound.lqg_spool_rms_m),
                               ("lqr", lqr_controller(m, bound), bound.lqr_wk_rms, bound.lqr_spool_rms_m)):
        f = controller_figures(m, ctrl)
        rows[k] = {"stationary_wk_rms_m_s2": wk, "stationary_rms_spool_m": spool,
                   "random_wk_rms_m_s2": f["random_wk_rms_m_s2"], "bump_wk_rms_m_s2": f["bump_wk_rms_m_s2"],
                   "gains": None}
    for r in rows.values():  # the bound at each controller's own spool RMS (the passive gear's: no budget, its own)
        s = r["stationary_rms_spool_m"]
        r["bound_at_own_spool_m_s2"] = bound.at(s) if s > 0 else bound.passive_wk_rms
    study = LimitStudy(bound, rows, designs)
    if out_dir is not None:
        from pathlib import Path

        from ..io.figures import save

        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        study.files += [write_text(out / "table_active_limit.csv", study.csv_text()),
                        write_text(out / "table_active_limit.md", study.markdown()),
                        save(study.figure(), out / "active_limit_frontier.png")]
    return study
