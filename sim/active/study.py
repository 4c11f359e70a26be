"""Passive vs Ziegler–Nichols PID vs optimised PID on the 0.10 m bump (seed §3.9–3.10, docs/guide/active.md).

Three runs of the closed-loop servo-jack model (``"active"``) over the 0.10 m × 44 m 1-cosine
bump at 55 m/s (from 0.5 s), 10 s, 1 ms output grid, body-displacement feedback:

- ``passive``: zero gains — the valve stays closed and the jack is a rigid link, which
  reproduces the passive gear exactly (tested in ``tests/test_active_models.py``);
- ``zn``: the Ziegler–Nichols PID gains (seed Table 3.7) of :func:`.ziegler_nichols.ziegler_nichols`;
- ``optimised``: the gains of :func:`.optimise.optimise_pid` (default objective ∫ z1''² dt).

Every run is an independent :func:`sim.simulate` of the full nonlinear closed loop; the table
(:data:`ROWS`) lists peak / RMS body displacement and acceleration, peak stroke, peak actuator
(jack) force, the hydraulic energy drawn from the supply ∫ Ps·max(Q, 0) dt, peak flow and peak
spool travel, and the % change of each against the passive case.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path

from ..atomic import write_text
from .. import metrics as M
from ..errors import InputError
from ..runway import Bump, RunwayInput
from ..simulate import simulate
from ..traits import feedback_weights
from .hydraulics import hydraulic_cost
from .optimise import optimise_pid
from .ziegler_nichols import pid_model, ziegler_nichols

#: case key -> legend / column label
CASES = {"passive": "passive (zero gains)", "zn": "Ziegler-Nichols PID", "optimised": "optimised PID (IPOPT)"}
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
}
#: time-plot series -> (file stem, y label)
PLOTS = {
    "body_acceleration": ("active_body_acceleration", "body acceleration z1'' [m/s²]"),
    "z1": ("active_body_displacement", "body displacement z1 [m]"),
    "stroke": ("active_stroke", "stroke z1 − z2 [m]"),
    "actuator_force": ("active_actuator_force", "actuator (jack) force [N]"),
}


def case_values(result) -> dict:
    """The :data:`ROWS` quantities of one run of the servo closed-loop model.

    Parameters
    ----------
    result : SimulationResult

    Returns
    -------
    dict of str to float
    """
    cost = hydraulic_cost(result)
    return {"peak_body_displacement_m": M.peak(result.states["z1"]),
            "rms_body_displacement_m": M.rms(result.t, result.states["z1"]),
            "peak_body_acceleration_m_s2": M.peak(result.outputs["body_acceleration"]),
            "rms_body_acceleration_m_s2": M.rms(result.t, result.outputs["body_acceleration"]),
            "peak_stroke_m": M.peak(result.outputs["stroke"]),
            "peak_actuator_force_N": cost.peak_actuator_force_N,
            "supply_energy_J": cost.supply_energy_J,
            "peak_flow_m3_s": cost.peak_flow_m3_s,
            "peak_spool_travel_m": cost.peak_spool_travel_m}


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
    return None if reference == 0 else 100.0 * (value - reference) / reference


@dataclass
class ActiveStudy:
    """Result of :func:`active_study`.

    Attributes
    ----------
    gains : dict
        Case → {"Kp", "Ki", "Kd"}.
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
    files: list = field(default_factory=list)

    def markdown(self) -> str:
        """The comparison table as GitHub Markdown (values and % change vs passive)."""
        head = ("| Quantity | " + " | ".join(CASES.values()) + " | "
                + " | ".join(f"{CASES[c]}: change vs passive" for c in ("zn", "optimised")) + " |")
        lines = [head, "|---|" + "---:|" * (len(CASES) + 2)]
        for key, (label, unit) in ROWS.items():
            cells = [f"{self.values[c][key]:.4g}" for c in CASES]
            cells += ["n/a" if self.change_percent[c][key] is None else f"{self.change_percent[c][key]:+.1f} %"
                      for c in ("zn", "optimised")]
            lines.append(f"| {label} [{unit}] | " + " | ".join(cells) + " |")
        return "\n".join(lines) + "\n"

    def csv_text(self) -> str:
        """The table as CSV: quantity, one column per case, then % change columns (full precision)."""
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(["quantity", *CASES, "zn_change_percent", "optimised_change_percent"])
        for key in ROWS:
            pct = [self.change_percent[c][key] for c in ("zn", "optimised")]
            w.writerow([key, *[repr(float(self.values[c][key])) for c in CASES],
                        *["" if p is None else repr(float(p)) for p in pct]])
        return buf.getvalue()

    def figure(self, signal: str):
        """Time plot of ``signal`` (a :data:`PLOTS` key) for the three cases.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(8, 4))
        for case, label in CASES.items():
            r = self.results[case]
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
                 out_dir=None) -> ActiveStudy:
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
        Extra keyword arguments of :func:`.optimise.optimise_pid`.
    out_dir : path-like, optional
        If given, write ``table_active.csv``, ``table_active.md`` and the four
        ``active_*.png`` time plots there.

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
    m = pid_model(model)
    if "servo" not in m.traits:
        raise InputError(f"the active study reports hydraulic cost and needs a servo-jack model, got {m.alias!r}")
    runway = Bump(height=0.10) if runway is None else runway
    zn = ziegler_nichols(m, feedback, confirm=confirm_zn)
    opt = optimise_pid(m, feedback, runway=runway, t_end=t_end, **(optimiser_options or {}))
    gains = {"passive": {"Kp": 0.0, "Ki": 0.0, "Kd": 0.0}, "zn": {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd},
             "optimised": {"Kp": opt.kp, "Ki": opt.ki, "Kd": opt.kd}}
    results = {c: simulate(m, runway=runway, t_end=t_end, dt=dt, label=CASES[c],
                           **feedback_weights(feedback), **g) for c, g in gains.items()}
    values = {c: case_values(r) for c, r in results.items()}
    change = {c: {k: percent_change(values[c][k], values["passive"][k]) for k in ROWS} for c in CASES}
    study = ActiveStudy(gains, values, change, results, zn, opt, dict(results["optimised"].info))
    if out_dir is not None:
        from ..figures import save

        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        study.files.append(write_text(out / "table_active.csv", study.csv_text()))
        study.files.append(write_text(out / "table_active.md", study.markdown()))
        for signal, (stem, _) in PLOTS.items():
            study.files.append(save(study.figure(signal), out / f"{stem}.png"))
    return study
