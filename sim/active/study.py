"""Passive vs Ziegler–Nichols PID vs optimised PIDs on the 0.10 m bump and a random runway
(seed §3.9–3.10, docs/guide/active.md).

Runs of the closed-loop servo-jack model (``"active"``) over the 0.10 m × 44 m 1-cosine bump at
55 m/s (from 0.5 s), 10 s, 1 ms output grid, body-displacement feedback, for the gain sets:

- ``passive``: zero gains — the valve stays closed and the jack is a rigid link, which
  reproduces the passive gear exactly (tested in ``tests/test_active_models.py``);
- ``zn``: the Ziegler–Nichols PID gains (seed Table 3.7) of :func:`.ziegler_nichols.ziegler_nichols`;
- ``seed``: :func:`.optimise.optimise_pid` with the seed's objective ∫ z1''² dt, the decay margin
  only and a command that never saturates (the default before the damping floor);
- ``optimised``: the default :func:`.optimise.optimise_pid` (Wk RMS, ζ ≥ 0.25, settled);
- ``h2``: the H2-optimal PID (stationary Wk RMS on a class-C runway at 55 m/s);
- ``robust``: one set of gains for the default robust conditions (worst ratio to passive), with
  the damping floor :data:`~.conditions.ROBUST_DAMPING_FLOOR`.

Every bump row is an independent :func:`sim.simulate` of the full nonlinear closed loop; the table
(:data:`ROWS`) lists peak / RMS body displacement and acceleration, the Wk RMS, the settling
time, peak stroke, peak actuator (jack) force, the hydraulic energy drawn from the supply
∫ Ps·max(Q, 0) dt, peak flow and peak spool travel; then the random runway (Wk RMS of a
simulated class-C run, and the stationary value of the linearised loop) and the loop figures
(least closed-loop ζ, gain and phase margins at the spool command, sensitivity peak).  The %
change of each against the passive case.
"""

from __future__ import annotations

import csv
import io
from concurrent.futures import Future
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..io.atomic import write_text
from ..core import metrics as M
from ..errors import InputError
from ..core.model import Model, as_model
from ..numerics.jobs import borrowed
from ..runway import Bump, RandomRunway, RunwayInput
from ..simulation.simulate import simulate
from ..core.traits import feedback_weights
from .conditions import ROBUST_DAMPING_FLOOR
from .hydraulics import hydraulic_cost
from .optimise import optimise_pid
from .ziegler_nichols import model_argument, pid_model, ziegler_nichols

#: case key -> legend / column label
CASES = {"passive": "passive (zero gains)", "zn": "Ziegler-Nichols PID",
         "seed": "seed objective (ISE, decay margin only)", "optimised": "default (Wk, zeta >= 0.25, settled)",
         "h2": "H2 (class C, 55 m/s)", "robust": "robust (7 conditions)"}
#: optimise_pid settings of the optimised cases (the robust one adds conditions="default")
CASE_SETTINGS = {"seed": dict(objective="ise", damping_floor=None, settle_window=None, command_headroom=1.0),
                 "optimised": {}, "h2": dict(objective="h2"),
                 "robust": dict(conditions="default", damping_floor=ROBUST_DAMPING_FLOOR)}
#: the random runway of the comparison: ISO 8608 class, speed [m/s], duration [s], seed
RANDOM = {"roughness": "C", "speed": 55.0, "duration": 30.0, "seed": 1}
#: table row key -> (label, unit)
ROWS = {
    "peak_body_displacement_m": ("Peak body displacement", "m"),
    "rms_body_displacement_m": ("RMS body displacement", "m"),
    "peak_body_acceleration_m_s2": ("Peak body acceleration", "m/s²"),
    "rms_body_acceleration_m_s2": ("RMS body acceleration", "m/s²"),
    "peak_stroke_m": ("Peak stroke", "m"),
    "peak_actuator_force_N": ("Peak actuator (jack) force", "N"),
    "supply_energy_J": ("Hydraulic energy from the supply", "J"),
    "peak_flow_m3_s": ("Peak valve flow", "m³/s"),
    "peak_spool_travel_m": ("Peak spool travel", "m"),
    "rms_weighted_body_acceleration_m_s2": ("Wk-weighted RMS body acceleration (ISO 2631-1)", "m/s²"),
    "settling_time_s": ("Settling time (2 % band, from the bump)", "s"),
    "random_wk_rms_m_s2": ("Random runway: Wk RMS, simulated 30 s class C at 55 m/s", "m/s²"),
    "stationary_wk_rms_m_s2": ("Random runway: stationary Wk RMS of the linearised loop", "m/s²"),
    "min_damping_ratio": ("Least closed-loop damping ratio", "-"),
    "gain_margin_db": ("Gain margin at the spool command", "dB"),
    "phase_margin_deg": ("Phase margin at the spool command", "deg"),
    "sensitivity_peak": ("Sensitivity peak Ms", "-"),
}
#: time-plot series -> (file stem, y label)
PLOTS = {
    "body_acceleration": ("active_body_acceleration", "body acceleration z1'' [m/s²]"),
    "z1": ("active_body_displacement", "body displacement z1 [m]"),
    "stroke": ("active_stroke", "stroke z1 − z2 [m]"),
    "actuator_force": ("active_actuator_force", "actuator (jack) force [N]"),
}


def case_values(result, random_result=None, t0: float = 0.5) -> dict:
    """The :data:`ROWS` quantities of one bump run of the servo closed-loop model (and a random-runway run).

    Parameters
    ----------
    result : SimulationResult
        The bump run.
    random_result : SimulationResult, optional
        The same gains on the random runway.
    t0 : float
        Start of the bump [s] (the settling time is counted from it).

    Returns
    -------
    dict of str to float (None where not defined: not settled, no loop to break)
    """
    from ..core.comfort import weighted
    from ..covariance import ShapingFilter
    from .h2 import closed_loop_matrices, stationary_wk_rms, wk_rms_by_frequency
    from .loop import loop_figures
    from .stability import damping_ratios

    cost = hydraulic_cost(result)
    p = result.params
    gains = [p.Kp, p.Ki, p.Kd]
    A, B, c, _ = (np.array(v) for v in closed_loop_matrices(result.model, p, gains))
    shaping = ShapingFilter(RANDOM["speed"], RANDOM["roughness"])
    passive = not any(gains)
    lp = None if passive else loop_figures(result.model, p).loops[0]
    wk = lambda r: float(np.sqrt(np.mean(weighted(r.t, r.outputs["body_acceleration"]) ** 2)))  # noqa: E731
    extra = {"rms_weighted_body_acceleration_m_s2": wk(result),
             "settling_time_s": M.settling_time(result.t, result.states["z1"], t0),
             "random_wk_rms_m_s2": None if random_result is None else wk(random_result),
             "stationary_wk_rms_m_s2": (wk_rms_by_frequency if passive else stationary_wk_rms)(A, B, c, shaping=shaping),
             "min_damping_ratio": float(damping_ratios(result.model.linearise(p, outputs=()).A).min()),
             "gain_margin_db": None if lp is None else lp.gain_margin_db,
             "phase_margin_deg": None if lp is None else lp.phase_margin_deg,
             "sensitivity_peak": None if lp is None else lp.sensitivity_peak}
    return {"peak_body_displacement_m": M.peak(result.states["z1"]),
            "rms_body_displacement_m": M.rms(result.t, result.states["z1"]),
            "peak_body_acceleration_m_s2": M.peak(result.outputs["body_acceleration"]),
            "rms_body_acceleration_m_s2": M.rms(result.t, result.outputs["body_acceleration"]),
            "peak_stroke_m": M.peak(result.outputs["stroke"]),
            "peak_actuator_force_N": cost.peak_actuator_force_N,
            "supply_energy_J": cost.supply_energy_J,
            "peak_flow_m3_s": cost.peak_flow_m3_s,
            "peak_spool_travel_m": cost.peak_spool_travel_m, **extra}



def percent_change(value: float, reference: float) -> float | None:
    """100 (value − reference) / reference [%], or None when the reference is 0 (e.g. passive energy).

    Parameters
    ----------
    value, reference : float
        The quantity and its reference (same unit).

    Returns
    -------
    float or None
    """
    return None if value is None or not reference else 100.0 * (value - reference) / reference


@dataclass
class ActiveStudy:
    """Result of :func:`active_study`.

    Attributes
    ----------
    gains : dict
        Case → {"Kp", "Ki", "Kd"}.
    optimisations : dict
        Optimised case → OptimisationResult.
    values : dict
        Case → :func:`case_values` dict.
    change_percent : dict
        Case → row key → % change vs passive (None where the passive value is 0).
    results : dict
        Case → SimulationResult.
    zn : ZieglerNicholsResult
    optimisation : OptimisationResult
    simulation_info : dict
        ``info`` of the optimised run (integrator, tolerances, steps).
    files : list of pathlib.Path
    """

    gains: dict
    values: dict
    change_percent: dict
    results: dict
    zn: object
    optimisation: object
    simulation_info: dict
    optimisations: dict = field(default_factory=dict)
    files: list = field(default_factory=list)

    def markdown(self) -> str:
        """The comparison table as GitHub Markdown (values, and % change vs passive in brackets)."""
        cases = list(self.values)
        lines = ["| Quantity | " + " | ".join(CASES[c] for c in cases) + " |", "|---|" + "---:|" * len(cases)]
        for key, (label, unit) in ROWS.items():
            cells = []
            for c in cases:
                v, pct = self.values[c][key], self.change_percent[c][key]
                cells.append(("n/a" if v is None else f"{v:.4g}") + ("" if c == "passive" or pct is None
                                                                     else f" ({pct:+.1f} %)"))
            lines.append(f"| {label} [{unit}] | " + " | ".join(cells) + " |")
        return "\n".join(lines) + "\n"

    def csv_text(self) -> str:
        """The table as CSV: quantity, one column per case, then % change columns (full precision; empty = n/a)."""
        cases = list(self.values)
        others = [c for c in cases if c != "passive"]
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(["quantity", *cases, *[f"{c}_change_percent" for c in others]])
        for key in ROWS:
            cell = lambda v: "" if v is None else repr(float(v))  # noqa: E731
            w.writerow([key, *[cell(self.values[c][key]) for c in cases],
                        *[cell(self.change_percent[c][key]) for c in others]])
        return buf.getvalue()

    def figure(self, signal: str):
        """Time plot of ``signal`` (a :data:`PLOTS` key) for the three cases.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(8, 4))
        for case in self.results:
            r, label = self.results[case], CASES[case]
            ax.plot(r.t, r[signal], label=label, lw=1.2)
        ax.set_title(f"Active gear, 0.10 m bump: {PLOTS[signal][1].split(' [')[0]}")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(PLOTS[signal][1])
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        return fig




def active_study(model="active", *, runway: RunwayInput | None = None, t_end: float = 10.0, dt: float = 1e-3,
                 feedback: str = "body_displacement", confirm_zn: bool = True, optimiser_options=None,
                 cases=tuple(CASES), out_dir=None, pool=None, optimisations=None) -> ActiveStudy:
    """Run the passive / ZN-PID / optimised-PID comparison.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a servo-hydraulic jack and a PID block (the table's hydraulic rows
        need the jack). Default ``"active"``.
    runway : RunwayInput, optional
        Excitation (default ``Bump(height=0.10)``: 44 m at 55 m/s from 0.5 s).
    t_end, dt : float
        Run length and output interval [s]. Default 10, 1e-3.
    feedback : str
        Measured signal. Default ``"body_displacement"``.
    confirm_zn : bool
        Confirm Ku by the simulations of :func:`.ziegler_nichols.ziegler_nichols`.
    optimiser_options : dict, optional
        Extra keyword arguments of :func:`.optimise.optimise_pid` (every optimised case).
    cases : sequence of str
        Cases of :data:`CASES` to run (passive, zn and optimised always run).
    out_dir : path-like, optional
        If given, write ``table_active.csv``, ``table_active.md`` and the four
        ``active_*.png`` time plots there.
    pool : sim.numerics.jobs.JobPool, optional
        Worker processes for the optimisations (they run side by side, the longest first, while
        this process simulates the passive and ZN cases); default a :class:`~sim.numerics.jobs.JobPool`
        of :func:`~sim.numerics.jobs.default_workers` workers.
    optimisations : dict, optional
        Case → future (or result) of its optimisation, as :func:`submit_optimisations` returns
        (started earlier, e.g. while other report sections compute); default: submitted here.

    Returns
    -------
    ActiveStudy

    Raises
    ------
    InputError
        For a model without a servo jack and PID.
    OptimisationError
        If IPOPT does not converge (never reported as a result).
    """
    m = pid_model(as_model(model))
    if "servo" not in m.traits:
        raise InputError(f"the active study reports hydraulic cost and needs a servo-jack model, got {m.alias!r}")
    runway = Bump(height=0.10) if runway is None else runway
    with borrowed(pool) as jobs:
        futures = submit_optimisations(m, jobs, runway=runway, t_end=t_end, feedback=feedback,
                                       optimiser_options=optimiser_options, cases=cases) \
            if optimisations is None else optimisations
        zn = ziegler_nichols(m, feedback, confirm=confirm_zn)
        rw = RandomRunway(RANDOM["roughness"], RANDOM["speed"], duration=RANDOM["duration"], seed=RANDOM["seed"])
        t0 = (runway.breakpoints() or (0.0,))[0]

        def run(c, g):  # the compiled RK4 loop serves every runway (one library per step count)
            res = simulate(m, runway=runway, t_end=t_end, dt=dt, label=CASES[c], **feedback_weights(feedback), **g)
            rand = simulate(m, runway=rw, t_end=RANDOM["duration"], dt=dt, **feedback_weights(feedback), **g)
            return res, case_values(res, rand, t0)

        fixed = {"passive": {"Kp": 0.0, "Ki": 0.0, "Kd": 0.0}, "zn": {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd}}
        runs = {c: run(c, g) for c, g in fixed.items()}  # while the optimisations run
        opts = {c: futures[c].result() if isinstance(futures[c], Future) else futures[c]
                for c in CASE_SETTINGS if c in futures}
    gains = {**fixed, **{c: {"Kp": o.kp, "Ki": o.ki, "Kd": o.kd} for c, o in opts.items()}}
    gains = {c: gains[c] for c in CASES if c in gains}
    runs.update({c: run(c, g) for c, g in gains.items() if c not in runs})
    results = {c: runs[c][0] for c in gains}
    values = {c: runs[c][1] for c in gains}
    change = {c: {k: percent_change(values[c][k], values["passive"][k]) for k in ROWS} for c in gains}
    study = ActiveStudy(gains, values, change, results, zn, opts["optimised"], dict(results["optimised"].info),
                        optimisations=opts)
    if out_dir is not None:
        from ..io.figures import save

        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        study.files.append(write_text(out / "table_active.csv", study.csv_text()))
        study.files.append(write_text(out / "table_active.md", study.markdown()))
        for signal, (stem, _) in PLOTS.items():
            study.files.append(save(study.figure(signal), out / f"{stem}.png"))
    return study


def submit_optimisations(model, pool, *, runway: RunwayInput | None = None, t_end: float = 10.0,
                         feedback: str = "body_displacement", optimiser_options=None, cases=tuple(CASES)) -> dict:
    """Start the optimised cases of :func:`active_study` in ``pool``'s workers, the longest first.

    Parameters
    ----------
    model : str or Model
        As in :func:`active_study`.
    pool : sim.numerics.jobs.JobPool
        Where they run.
    runway, t_end, feedback, optimiser_options, cases
        As in :func:`active_study`.

    Returns
    -------
    dict
        Case → :class:`concurrent.futures.Future` of its :class:`~.result.OptimisationResult`.
    """
    runway = Bump(height=0.10) if runway is None else runway
    # robust first: a nominal solve, then seven conditions
    return {c: pool.submit(optimise_pid, model, feedback, runway=runway, t_end=t_end,
                           **{**CASE_SETTINGS[c], **(optimiser_options or {})})
            for c in sorted(CASE_SETTINGS, key=lambda c: c != "robust") if c in cases}


def condition_ratio(gains: dict, name: str, robust, runway: RunwayInput | None = None, *, model: Model) -> float:
    """A gain set's objective relative to the passive gear in one condition of a robust result.

    Parameters
    ----------
    gains : dict
        ``{"Kp", "Ki", "Kd"}``.
    name : str
        Condition name in ``robust.conditions``.
    robust : OptimisationResult
        Of ``optimise_pid(..., conditions="default")`` (its settings name the model and feedback).
    runway : Bump, optional
        The robust set's nominal bump (default ``Bump(height=0.10)``).
    model : Model
        The tuned model (``robust.settings["model"]`` names it; the caller resolves it).

    Returns
    -------
    float
        Wk RMS on the condition's bump (a simulation, the report's weighting) or the stationary Wk RMS of the
        linearised loop, divided by the passive gear's value in the same condition.
    """
    from ..core.comfort import weighted
    from ..covariance import ShapingFilter
    from .conditions import robust_conditions
    from .h2 import closed_loop_matrices, stationary_wk_rms, wk_rms_by_frequency

    m = model_argument(model, "condition_ratio")
    cond = {c.name: c for c in robust_conditions(runway)}[name]
    base = cond.apply(m.params(**feedback_weights(robust.settings["feedback"]), require_stable=0))
    if cond.stationary:
        shaping = ShapingFilter(cond.speed, cond.roughness)
        A, B, c, _ = (np.array(v) for v in closed_loop_matrices(m, base, [gains[k] for k in ("Kp", "Ki", "Kd")]))
        A0, B0, c0, _ = (np.array(v) for v in closed_loop_matrices(m, base, [0.0, 0.0, 0.0]))
        return stationary_wk_rms(A, B, c, shaping=shaping) / wk_rms_by_frequency(A0, B0, c0, shaping=shaping)
    t_end = robust.settings["t_end_s"]
    wk = [np.sqrt(np.mean(weighted(r.t, r.outputs["body_acceleration"]) ** 2)) for r in
          (simulate(m, base.replace(**g), cond.runway, t_end=t_end)
           for g in (gains, {"Kp": 0.0, "Ki": 0.0, "Kd": 0.0}))]
    return float(wk[0] / wk[1])
