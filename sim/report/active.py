"""Report section: passive vs ZN-tuned PID vs optimised PIDs on the 0.10 m bump and a random runway
(seed §3.9–3.10), loop figures, robust gains and the damping floor's trade-off."""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

from ..active.figures import design_summary
from ..active.limit import limit_study
from ..active.study import CASES, PLOTS, active_study, condition_ratio, submit_optimisations
from ..active.tradeoff import damping_tradeoff
from ..core.model import get_model
from ..numerics.integrate import RK4_H_LAMBDA
from ..numerics.jobs import borrowed


def _cases(ctx) -> tuple:
    return tuple(c for c in CASES if not (ctx.quick and c == "robust"))


def _start(ctx, pool, side):
    """Submit the optimisations (and, with worker processes, the trade-off's chain on the thread ``side``)."""
    opts = submit_optimisations("active", pool, cases=_cases(ctx))
    concurrent = pool.workers > 1 and not ctx.quick
    return opts, side.submit(damping_tradeoff, "active", pool=pool) if concurrent else None


def prepare(ctx) -> None:
    """Start the section's optimisations in ``ctx.pool``'s workers, to run while other sections compute.

    Nothing is started without worker processes (``ctx.pool`` None or of one worker): then
    :func:`section` runs every job itself.
    """
    if ctx.pool is None or ctx.pool.workers == 1:
        return
    side = ThreadPoolExecutor(1)  # waits on the trade-off's jobs; never runs IPOPT itself
    ctx.pending["active"] = _start(ctx, ctx.pool, side)
    ctx.closers.append(side.shutdown)


def section(ctx) -> str:
    """Run :func:`sim.active.study.active_study` and the damping trade-off into ``ctx.out``; return the Markdown.

    ``ctx.values["active"]`` gets every number quoted: ``gains``, ``table`` (case → row → value),
    ``change_percent``, ``zn`` (Ku, Tu), ``optimisation`` (per optimised case: status,
    iterations, times, objective values, constraints, loop figures, conditions),
    ``tradeoff`` (the damping floor against the Wk RMS) and ``simulation`` (integrator
    settings).  Quick mode skips the Ziegler–Nichols confirmation simulations, the robust case
    and the trade-off curve.
    """
    pending = ctx.pending.pop("active", None)
    with borrowed(ctx.pool) as pool, ThreadPoolExecutor(1) as side:
        if pending is None:
            pending = _start(ctx, pool, side)
        opts, trade = pending
        study = active_study(out_dir=ctx.out, confirm_zn=not ctx.quick, cases=_cases(ctx), pool=pool,
                             optimisations=opts)
        ratios = {}
        if "robust" in study.optimisations:  # the default design in each robust condition (two runs each)
            rob, gains = study.optimisations["robust"], study.optimisations["optimised"].values
            tuned = get_model(rob.settings["model"])
            ratios = {name: pool.submit(condition_ratio, gains, name, rob, model=tuned) for name in rob.conditions}
        if trade is not None:
            trade = trade.result()
        elif not ctx.quick:  # one worker: every job in this process, one after the other (IPOPT is not thread-safe)
            trade = damping_tradeoff("active", pool=pool)
        ratios = {name: f.result() for name, f in ratios.items()}
    zn, info, opts = study.zn, study.simulation_info, study.optimisations
    limit = None if ctx.quick else limit_study("active", pid_gains=opts["optimised"].values, out_dir=ctx.out)
    if trade is not None:
        from ..io.figures import save

        save(trade.figure(), ctx.out / "active_damping_tradeoff.png")
    ctx.values["active"] = {
        "gains": study.gains, "table": study.values, "change_percent": study.change_percent,
        "zn": {"ultimate_gain": zn.ultimate_gain, "ultimate_period_s": zn.ultimate_period_s,
               "amplitude_ratio_10_periods": dict(zn.confirmation)},
        "optimisation": {c: {"status": o.status, "iterations": o.iterations, "wall_time_s": o.wall_time_s,
                             "compile_s": o.timings["compile_s"], "solve_s": o.timings["solve_s"],
                             "cache": o.timings["cache"], "objective": o.objective, "objective_name": o.objective_name,
                             "objective_reference": o.objective_reference, "constraints": o.constraints,
                             "settings": o.settings, "loop": o.loop, "conditions": o.conditions}
                         for c, o in opts.items()},
        "tradeoff": None if trade is None else trade.to_dict(),
        "simulation": info,
        "limit": None if limit is None else limit.as_dict(),
    }
    return _markdown(study, trade, ratios) + ("" if limit is None else "\n\n" + _limit_markdown(limit))


def _limit_markdown(limit) -> str:
    """The paragraphs of the actuator's limit: the bound, the table of every controller, the frontier."""
    b, rows = limit.bound, limit.rows
    rec = rows["recommended"]
    return "\n".join([
        "**The actuator's limit.** On the stationary class-C runway at 55 m/s and a spool budget 3σ(xv) = xv_max "
        f"(σ(xv) = {1e3 * b.rms_spool_m:.3f} mm), no controller of this servo jack gets below the LQR bound "
        f"{b.lqr_wk_rms:.4f} m/s² ({100 * b.improvement_over_passive:.1f} % better than passive, "
        f"{b.passive_wk_rms:.4f} m/s²); from the six sensors with their noise the LQG reaches {b.lqg_wk_rms:.4f} m/s². "
        "A static gain vector on the six sensors with integral action on the body displacement, tuned by IPOPT at "
        f"the same budget, reaches {rows['unconstrained']['stationary_wk_rms_m_s2']:.4f} m/s² unconstrained and "
        f"{rec['stationary_wk_rms_m_s2']:.4f} m/s² as the recommended design (every mode ζ ≥ 0.25, the bump's stroke, "
        f"command and settling limits): {100 * (1 - rec['stationary_wk_rms_m_s2'] / b.passive_wk_rms):.1f} % better "
        "than passive, where the body-displacement PID is "
        f"{100 * (rows['pid']['stationary_wk_rms_m_s2'] / b.passive_wk_rms - 1):+.1f} %. The LQG and LQR rows' "
        "stationary figures are the bounds; their simulated figures are runs of those controllers in the nonlinear "
        "gear (the LQR with full information: the runway state from the tyre's deflection and force).", "",
        limit.markdown(), "",
        "CSV: [`table_active_limit.csv`](table_active_limit.csv).", "",
        "![The LQR bound against the spool RMS, with every controller](active_limit_frontier.png)", ""])


def _markdown(study, trade, ratios: dict) -> str:
    """The section's Markdown from the study, the damping trade-off and the robust ratios (see :func:`section`)."""
    zn, info, opts = study.zn, study.simulation_info, study.optimisations
    g = study.gains
    conf = ("; simulated amplitude ratio over 10 periods "
            + ", ".join(f"{k:g} Ku: {v:.3f}" for k, v in zn.confirmation.items())) if zn.confirmation else ""
    d = opts["optimised"]
    parts = [
        "The closed-loop servo-hydraulic gear (jack in series with the strut, PID on the spool, "
        "body-displacement feedback; docs/theory/gear-models.md) crosses the 0.10 m × 44 m 1-cosine bump at 55 m/s "
        "(from t0 = 0.5 s, 10 s run, 1 ms output grid) and a simulated 30 s class-C random runway at 55 m/s. Cases: "
        "zero gains (valve closed: the passive gear); the Ziegler–Nichols PID gains from Ku = "
        f"{zn.ultimate_gain:.6g} m/m, Tu = {zn.ultimate_period_s:.6g} s{conf}; and `optimise_pid()` with the seed's "
        "objective (∫ z1''² dt with the decay margin only and a never-saturating command), with the default design "
        "(ISO 2631-1 Wk RMS, every closed-loop mode with ζ ≥ 0.25 and Re λ ≤ −0.1 1/s, |z1| within 2 % of its peak "
        "over the last 2 s, unsaturated command ≤ 2 xv_max), with the stationary random-runway objective (H2: the "
        "Wk RMS of the linearised loop on class C at 55 m/s)"
        + (", and robust over seven conditions (sprung mass ±20 %, 30 and 70 m/s, a 0.06 m bump, class C; the "
           "worst Wk ratio to the passive gear; damping floor 0.2: at 0.25 IPOPT finds no common feasible gains "
           "for the seven conditions)" if "robust" in g else "") + ". Gains (spool m per m of body "
        "displacement): " + "; ".join(f"{CASES[c]}: Kp = {g[c]['Kp']:.4g}, Ki = {g[c]['Ki']:.4g} 1/s, "
                                      f"Kd = {g[c]['Kd']:.4g} s" for c in g if c != "passive") + ".", "",
        "**Table.** Passive vs active gear on the 0.10 m bump and a random runway (% change vs passive in brackets)",
        "", study.markdown(),
        "CSV: [`table_active.csv`](table_active.csv). The actuator force is the jack's dynamic load "
        "(Pj − Pj0)·Aj, which in the series arrangement equals the dynamic strut force (so it is not zero "
        "for the passive case); the hydraulic energy is ∫ Ps·max(Q, 0) dt, zero with the valve closed. The seed "
        "objective's optimum has the least damped mode the table shows and does not settle within the run: "
        "its objective cannot see a slow, lightly damped oscillation.", "",
        f"**Loop figures of the default design.** {design_summary(d).replace(chr(10), '; ')}.", "",
    ]
    if "robust" in opts:
        rob = opts["robust"]
        rows = ["| Condition | default design: Wk ratio to passive | robust design: Wk ratio to passive | "
                "robust: least ζ |", "|---|---:|---:|---:|"]
        for name, c in rob.conditions.items():
            rows.append(f"| {name} | {ratios[name]:.4f} | {c['objective'] / c['objective_passive']:.4f} | "
                        f"{c['min_damping_ratio']:.4f} |")
        parts += ["**Robust gains.** Each condition's objective (the Wk RMS of its run: the bumps and a seeded 10 s "
                  "class-C realisation) relative to the passive gear in that condition, for the default "
                  "(nominal-only) gains and the robust gains (the default gains also exceed the command headroom at "
                  "70 m/s and m1 x1.2, which the robust gains meet):", "", "\n".join(rows), ""]
    if trade is not None:
        parts += [f"**Damping floor against comfort.** The largest floor the servo jack can reach with every "
                  f"other constraint of the design holding is ζmin = {trade.zeta_max:.4f} (`optimise_pid(objective="
                  f"'damping')`); the Wk RMS of the optimised design at floors from {trade.floors[0]:g} to "
                  f"{trade.floors[-1]:.3f}: " + ", ".join(
                      f"{z:.3f}: {v:.4g} m/s²" if not math.isnan(v) else f"{z:.3f}: no solution (IPOPT failed)"
                      for z, v in zip(trade.floors, trade.objective))
                  + f" (passive {trade.passive:.4g} m/s²).", "",
                  "![Damping floor against the Wk RMS, with the passive gear](active_damping_tradeoff.png)", ""]
    for signal, (stem, label) in PLOTS.items():
        parts += [f"![{label.split(' [')[0]}, passive vs ZN vs optimised PIDs]({stem}.png)", ""]
    parts += [
        "**How this was computed.** Closed-loop equations derived symbolically (`derive/actuators.py`, "
        "`derive/controllers.py`, algebraic jack-pressure loop solved in the derivation), exported to "
        "`generated/quarter_active_servo_pid.py`; each table row is from an independent "
        f"`simulate(\"active\", ...)` run ({_integrator(info)}). Ziegler–Nichols Ku/Tu from the eigenvalues of the "
        "linearised P-only loop (Brent's method on the pole-pair crossing). `optimise_pid()`: IPOPT "
        "(limited-memory Hessian) over θ = K/scale ≥ 0 (each gain's scale: a full command at its signal's RMS in "
        "the passive run; from the Ziegler–Nichols gains), exact derivatives by CasADi AD through a "
        f"{d.settings['integrator']} graph (h = {d.settings['step_s'] * 1e3:g} ms, {d.settings['nodes']} constraint "
        "nodes) with the Wk filter's states integrated alongside; decay margin by the Routh–Hurwitz conditions on "
        "A + σI, damping floor by the Lyapunov equation of the sector matrix, H2 by the covariance Lyapunov "
        "equation of [loop; runway shaping filter; Wk filter] in the graph. "
        + " ".join(f"{CASES[c]}: {o.status}, {o.iterations} iterations, {o.wall_time_s:.1f} s (compile "
                   f"{o.timings['compile_s']:.1f} s, cache {o.timings['cache']})." for c, o in opts.items()),
    ]
    return "\n".join(parts)


def _integrator(info: dict) -> str:
    """Integrator description from a SimulationResult ``info``."""
    if info.get("method") == "cvodes":
        return f"CVODES, rtol {info['rtol']:g} / atol {info['atol']:g}"
    return (f"classical RK4, {info['substeps']} fixed steps per {info['dt'] * 1e3:g} ms output interval, "
            f"chosen so h·|λ|max ≤ {RK4_H_LAMBDA:g} (the accuracy rule verified against CVODES at rtol 1e-8 / atol 1e-10), "
            f"{'compiled to C' if info.get('compiled') else 'CasADi virtual machine'}")
