"""Report section: passive vs ZN-tuned PID vs optimised PID on the 0.10 m bump (seed §3.9–3.10)."""

from __future__ import annotations

from ..active.study import CASES, PLOTS, active_study
from ..integrate import RK4_H_LAMBDA


def section(ctx) -> str:
    """Run :func:`sim.active.study.active_study` into ``ctx.out`` and return its Markdown.

    ``ctx.values["active"]`` gets every number quoted: ``gains``, ``table`` (case → row → value),
    ``change_percent``, ``zn`` (Ku, Tu), ``optimisation`` (status, iterations, times, objective
    values) and ``simulation`` (integrator settings).  Quick mode skips the Ziegler–Nichols
    confirmation simulations (the gains come from the eigen-analysis either way).
    """
    study = active_study(out_dir=ctx.out, confirm_zn=not ctx.quick)
    opt, zn, info = study.optimisation, study.zn, study.simulation_info
    t = opt.timings
    ctx.values["active"] = {
        "gains": study.gains, "table": study.values, "change_percent": study.change_percent,
        "zn": {"ultimate_gain": zn.ultimate_gain, "ultimate_period_s": zn.ultimate_period_s,
               "amplitude_ratio_10_periods": dict(zn.confirmation)},
        "optimisation": {"status": opt.status, "iterations": opt.iterations, "wall_time_s": opt.wall_time_s,
                         "compile_s": t["compile_s"], "solve_s": t["solve_s"], "cache": t["cache"],
                         "objective": opt.objective, "objective_zn": opt.objective_zn,
                         "objective_passive": opt.objective_passive, "constraints": opt.constraints,
                         "settings": opt.settings},
        "simulation": info,
    }
    g = study.gains
    conf = ("; simulated amplitude ratio over 10 periods "
            + ", ".join(f"{k:g} Ku: {v:.3f}" for k, v in zn.confirmation.items())) if zn.confirmation else ""
    parts = [
        "The closed-loop servo-hydraulic gear (jack in series with the strut, PID on the spool, "
        "body-displacement feedback; docs/theory/gear-models.md) crosses the 0.10 m × 44 m 1-cosine bump at 55 m/s "
        "(from t0 = 0.5 s, 10 s run, 1 ms output grid). Three cases: zero gains (valve closed: the passive "
        f"gear); the Ziegler–Nichols PID gains from Ku = {zn.ultimate_gain:.6g} m/m, Tu = "
        f"{zn.ultimate_period_s:.6g} s{conf}; and the gains of `optimise_pid()` (objective ∫ z1''² dt). "
        "Gains (spool m per m of body displacement): "
        + "; ".join(f"{CASES[c]}: Kp = {g[c]['Kp']:.4g}, Ki = {g[c]['Ki']:.4g} 1/s, Kd = {g[c]['Kd']:.4g} s"
                    for c in ("zn", "optimised")) + ".", "",
        "**Table.** Passive vs active gear on the 0.10 m bump (seed §3.9–3.10 comparison)", "", study.markdown(),
        "CSV: [`table_active.csv`](table_active.csv). The actuator force is the jack's dynamic load "
        "(Pj − Pj0)·Aj, which in the series arrangement equals the dynamic strut force (so it is not zero "
        "for the passive case); the hydraulic energy is ∫ Ps·max(Q, 0) dt, zero with the valve closed.", "",
    ]
    for signal, (stem, label) in PLOTS.items():
        parts += [f"![{label.split(' [')[0]}, passive vs ZN vs optimised PID]({stem}.png)", ""]
    parts += [
        "**How this was computed.** Closed-loop equations derived symbolically (`derive/actuators.py`, "
        "`derive/controllers.py`, algebraic jack-pressure loop solved in the derivation), exported to "
        "`generated/quarter_active_servo_pid.py`; each table row is from an independent "
        f"`simulate(\"active\", ...)` run ({_integrator(info)}). Ziegler–Nichols Ku/Tu from the eigenvalues of the "
        "linearised P-only loop (Brent's method on the "
        "pole-pair crossing). `optimise_pid()`: IPOPT (limited-memory Hessian, tol 1e-8) over θ = K/K_ZN ≥ 0, "
        f"started at the ZN gains, exact derivatives by CasADi AD through a {opt.settings['integrator']} "
        f"graph (h = {opt.settings['step_s'] * 1e3:g} ms, {opt.settings['nodes']} constraint nodes): stroke "
        f"≤ {opt.constraints['stroke_limit_m']:g} m, unsaturated spool command ≤ xv_max, Routh–Hurwitz "
        f"conditions of the linearised loop with margin Re λ ≤ −{opt.constraints['stability_margin_1_s']:g} 1/s. "
        f"IPOPT status {opt.status} after {opt.iterations} iterations; objective {opt.objective:.6g} (m/s²)²·s "
        f"vs {opt.objective_zn:.6g} for ZN and {opt.objective_passive:.6g} passive; peak stroke "
        f"{opt.constraints['peak_stroke_m']:.4g} m; wall time {opt.wall_time_s:.1f} s "
        f"(compile {t['compile_s']:.1f} s, NLP library cache {t['cache']}; solve {t['solve_s']:.1f} s).",
    ]
    return "\n".join(parts)


def _integrator(info: dict) -> str:
    """Integrator description from a SimulationResult ``info``."""
    if info.get("method") == "cvodes":
        return f"CVODES, rtol {info['rtol']:g} / atol {info['atol']:g}"
    return (f"classical RK4, {info['substeps']} fixed steps per {info['dt'] * 1e3:g} ms output interval, "
            f"chosen so h·|λ|max ≤ {RK4_H_LAMBDA:g} (the accuracy rule verified against CVODES at rtol 1e-8 / atol 1e-10), "
            f"{'compiled to C' if info.get('compiled') else 'CasADi virtual machine'}")
