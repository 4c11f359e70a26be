"""What a designer reads off a tuned loop: the run's settling, comfort and cost, and the loop figures.

:func:`design_figures` simulates the closed loop (the full nonlinear generated model, CVODES, or
the fixed-step RK4 rule where CVODES cannot finish) over a runway and adds the linearised loop
figures of :func:`.loop.loop_figures`: margins at each gear's command, sensitivity peak,
closed-loop poles with ζ and ωn.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..core import metrics as M
from ..aircraft.runway import gear_runways
from ..core.comfort import weighted
from ..errors import IntegrationError
from ..simulation.simulate import simulate
from .loop import loop_figures
from .ziegler_nichols import model_argument


def design_figures(model, params, runway, *, t_end: float = 10.0) -> dict:
    """Settling, comfort, stroke and hydraulic cost of one run, and the loop figures of ``params``.

    Parameters
    ----------
    model : Model
        A quarter gear with a PID block or an aircraft with PID gears (resolved by the caller).
    params : ParameterGroup
        Parameters with the gains.
    runway : RunwayInput or Mapping
        Excitation (an aircraft's is under its foremost gear, delayed for the others, or ground
        input → profile as :func:`sim.aircraft.gear_runways` makes it).
    t_end : float
        Run length [s].

    Returns
    -------
    dict
        ``integrator`` (``"cvodes"``, or ``"rk4"`` where CVODES cannot finish the run: a loop
        chattering on its valve stops, found after CVODES's step limit, several seconds),
        ``settling_time_s`` (2 % band of the peak body displacement, from the runway's first
        breakpoint; None: not settled within the run), ``peak_body_acceleration_m_s2``,
        ``rms_weighted_body_acceleration_m_s2`` (ISO 2631-1 Wk), ``peak_stroke_m`` (per gear for
        an aircraft), ``supply_energy_J`` (∫ Ps·max(Q, 0) dt, summed over the servo gears),
        ``peak_flow_m3_s`` and ``peak_spool_m`` (per gear for an aircraft), and ``loop``
        (:meth:`~.loop.LoopAnalysis.to_dict`).
    """
    m = model_argument(model, "design_figures")
    aircraft = m.kind == "aircraft"
    if aircraft and not isinstance(runway, Mapping):
        runway = gear_runways(params, runway)
    try:  # CVODES: one run, 0.1 s, no C compilation
        res = simulate(m, params, runway, t_end=t_end, method="cvodes")
    except IntegrationError:  # a loop chattering on its valve stops: the fixed-step rule
        res = simulate(m, params, runway, t_end=t_end, method="rk4")
    gears = [g["name"] for g in m.module.EXTRA["aircraft"]["gears"]] if aircraft else [""]
    t, z1, a = res.t, res.states["z1"], res.outputs["body_acceleration"]
    t0 = min((b for r in (runway.values() if aircraft else [runway]) for b in r.breakpoints()[:1]), default=0.0)
    out = {"integrator": res.info["method"], "settling_time_s": M.settling_time(t, z1, t0),
           "peak_body_acceleration_m_s2": M.peak(a),
           "rms_weighted_body_acceleration_m_s2": float(np.sqrt(np.mean(weighted(t, a) ** 2)))}
    suffix = {g: f"_{g}" if g else "" for g in gears}
    per = {}
    for key, name in (("peak_stroke_m", "stroke"), ("peak_flow_m3_s", "jack_flow"), ("peak_spool_m", "spool")):
        per[key] = {g: M.peak(res.outputs[name + suffix[g]]) for g in gears if name + suffix[g] in res.outputs}
    ps = getattr(params, "Ps", None)
    flows = [res.outputs[f"jack_flow{suffix[g]}"] for g in gears if f"jack_flow{suffix[g]}" in res.outputs]
    out["supply_energy_J"] = float(sum(np.trapezoid(ps * np.maximum(q, 0.0), t) for q in flows)) if flows else None
    for key, values in per.items():
        out[key] = (values.get("") if values else None) if gears == [""] else values
    out["loop"] = loop_figures(m, params).to_dict()
    return out


def design_summary(result) -> str:
    """Readable lines of a tuning's design figures: the run, each loop, the poles, each condition.

    Parameters
    ----------
    result : OptimisationResult
        Of :func:`sim.active.optimise.optimise_pid`.

    Returns
    -------
    str
    """
    d = result.loop
    lines = []
    if d:
        ts = d["settling_time_s"]
        lines.append(f"run: settling {'not within the run' if ts is None else f'{ts:.3f} s'}, peak z1'' "
                     f"{d['peak_body_acceleration_m_s2']:.4g} m/s², Wk RMS {d['rms_weighted_body_acceleration_m_s2']:.4g} "
                     f"m/s², supply energy {_num(d['supply_energy_J'])} J, peak valve flow {_num(d['peak_flow_m3_s'])} m³/s")
        for lp in d["loop"]["loops"]:
            lines.append(f"loop{' ' + lp['gear'] if lp['gear'] else ''} (broken at the command): gain margin "
                         f"{_num(lp['gain_margin_db'])} dB at {_num(lp['phase_crossover_rad_s'])} rad/s, phase margin "
                         f"{_num(lp['phase_margin_deg'])}° at {_num(lp['gain_crossover_rad_s'])} rad/s, sensitivity "
                         f"peak Ms {_num(lp['sensitivity_peak'])}")
        lines.append("closed-loop poles (ζ, ωn rad/s): " + ", ".join(
            f"{_num(p['damping_ratio'])} / {_num(p['natural_frequency_rad_s'])} [{p['dominant_state']}]"
            for p in d["loop"]["poles"]["poles"]))
    if len(result.conditions) > 1:
        for name, c in result.conditions.items():
            ratio = c["objective"] / c["objective_passive"] if c["objective_passive"] else None
            lines.append(f"condition {name}: objective {c['objective']:.4g} (start {c['objective_start']:.4g}, passive "
                         f"{_num(c['objective_passive'])}, ratio to passive {_num(ratio)}), least ζ "
                         f"{c['min_damping_ratio']:.4f}")
    return "\n".join(lines)


def _num(v) -> str:
    return "n/a" if v is None else f"{v:.4g}"
