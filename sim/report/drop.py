"""Report section: drop test of the nonlinear oleo-pneumatic gear, metering-pin optimisation,
static equilibrium and linearisation (docs/guide/drop.md; issue 4).

The seed's linear model could not study landing impact, so no figure or table here reproduces a
seed number; the force laws are the seed's Eq. 3.9–3.11 with the defaults of docs/theory/gear-models.md.
``ctx.values["drop"]`` holds every number quoted.  ``--quick`` does not reduce this section: the
full metering-pin optimisation takes seconds (compiled NLP), so quick and full reports agree.
"""

from __future__ import annotations

import numpy as np

from ..io.figures import save
from ..oleo.equilibrium import linearise_at_equilibrium
from ..oleo.pin import optimise_pin
from ..core.model import as_model

SINK_SPEED = 3.05
#: lift ratios of the static-equilibrium table (taxi with full weight, partial lift)
EQUILIBRIUM_LIFT = (0.0, 0.5)
FIGURE_ROWS = (("peak_strut_force_n", "peak strut force", "kN", 1e-3, ".2f"),
               ("peak_tyre_force_n", "peak tyre force", "kN", 1e-3, ".2f"),
               ("load_factor", "load factor Ft_max / (m1 g)", "-", 1.0, ".4f"),
               ("max_stroke_m", "maximum stroke", "mm", 1e3, ".1f"),
               ("strut_efficiency", "strut efficiency η", "-", 1.0, ".4f"))
ENERGY_ROWS = (("kinetic_in_j", "input", "kinetic energy released"), ("gravity_work_j", "input", "work of gravity"),
               ("lift_work_j", "input", "work of the wing lift"), ("orifice_j", "dissipated", "orifice"),
               ("recoil_j", "dissipated", "recoil orifice (off by default)"),
               ("friction_j", "dissipated", "seal friction"), ("tyre_damping_j", "dissipated", "tyre damping"),
               ("stop_damping_j", "dissipated", "end-stop damping"), ("gas_j", "stored", "gas spring"),
               ("tyre_j", "stored", "tyre spring"), ("stops_j", "stored", "end-stop springs"),
               ("residual_j", "residual", "input − dissipated − stored"))
#: time window of the time-history figure [s] (after lift-off the gear is airborne, λ = 1)
TIME_WINDOW = 0.8
BASE_LABEL, OPT_LABEL = "constant orifice (baseline)", "optimised metering pin"


def _force_stroke_figure(ctx, base, opt):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for r, label, style in ((base, BASE_LABEL, "C0-"), (opt, OPT_LABEL, "C1-")):
        k = r.compression_end + 1
        ax.plot(r["stroke"][:k] * 1e3, r["strut_force"][:k] / 1e3, style, label=f"{label}: compression")
        ax.plot(r["stroke"][k:] * 1e3, r["strut_force"][k:] / 1e3, style, lw=0.6, alpha=0.6,
                label=f"{label}: rebound")
    ax.plot(base["stroke"] * 1e3, base["air_spring_force"] / 1e3, "k--", lw=0.8, label="air spring Fair(s)")
    smax = base.params.s_max
    ax.axvline(smax * 1e3, color="k", lw=0.8, ls=":", label=f"s_max = {smax * 1e3:.0f} mm")
    ax.axvline(0.95 * smax * 1e3, color="r", lw=0.8, ls=":", label="stroke limit 0.95 s_max")
    peak = max(base.peak_strut_force, opt.peak_strut_force) / 1e3
    ax.set_ylim(-0.1 * peak, 1.2 * peak)  # the top-out stop impact at rebound is off-scale (see the text)
    ax.set_xlabel("stroke s [mm]")
    ax.set_ylabel("strut force Fs [kN]")
    ax.set_title(f"Drop test force–stroke loops, v0 = {base.sink_speed:g} m/s, λ = {base.params.lam:g}")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    save(fig, ctx.out / "drop_force_stroke.png")


def _time_figure(ctx, base, opt):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(7.5, 9), sharex=True)
    t_show = min(TIME_WINDOW, float(base.t[-1]))
    for r, label, c in ((base, BASE_LABEL, "C0"), (opt, OPT_LABEL, "C1")):
        ax[0].plot(r.t, r["strut_force"] / 1e3, color=c, label=f"strut Fs, {label}")
        ax[0].plot(r.t, r["tyre_force"] / 1e3, color=c, ls="--", label=f"tyre Ft, {label}")
        ax[1].plot(r.t, r["stroke"] * 1e3, color=c, label=f"stroke, {label}")
        ax[1].plot(r.t, r["tyre_deflection"] * 1e3, color=c, ls="--", label=f"tyre deflection, {label}")
    ax[0].set(ylabel="force [kN]", title=f"Drop test time histories, v0 = {base.sink_speed:g} m/s, "
                                         f"λ = {base.params.lam:g} (first {t_show:g} s)")
    ax[1].set(ylabel="displacement [mm]", ylim=(-0.25 * base.params.s_max * 1e3, 1.1 * base.params.s_max * 1e3))
    e = base.energy
    for series, label in ((e.energy_in, "input (kinetic + gravity + lift)"), (e.dissipated, "dissipated"),
                          (e.stored, "stored"), (e.residual, "residual")):
        ax[2].plot(base.t, series / 1e3, label=f"{label}, {BASE_LABEL}")
    ax[2].set(xlabel="time t [s]", ylabel="energy [kJ]", title="Energy balance", xlim=(0.0, t_show))
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    save(fig, ctx.out / "drop_time_histories.png")


def _profile_figure(ctx, pin):
    import matplotlib.pyplot as plt

    base = pin.baseline.params
    s = np.linspace(0.0, base.s_max, 401)
    lo, hi = pin.settings["area_bounds"]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(s * 1e3, base.orifice_area(s) * 1e6, "C0-", label=BASE_LABEL)
    ax.plot(s * 1e3, pin.params.orifice_area(s) * 1e6, "C1-", label=OPT_LABEL)
    ax.plot(pin.strokes * 1e3, pin.areas * 1e6, "C1o", label=f"{len(pin.areas)} pin-table knots")
    ax.axhline(lo * base.Ao * 1e6, color="0.5", lw=0.8, ls=":", label=f"lower area bound {lo:g} Ao (upper {hi:g} Ao "
                                                                       "off-scale)")
    ax.axvline(pin.optimised.max_stroke * 1e3, color="C1", lw=0.8, ls="--", label="max stroke reached, optimised")
    ax.set_xlabel("stroke s [mm]")
    ax.set_ylabel("net orifice area Ao − Ap(s) [mm²]")
    ax.set_title("Metering-pin profile minimising the drop-test peak strut force")
    ax.set_ylim(0, max(pin.areas.max(), base.Ao) * 1.3e6)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    save(fig, ctx.out / "drop_pin_profile.png")


def _figures_table(base, opt) -> list[str]:
    lines = ["| figure | unit | constant orifice | optimised pin |", "|---|---|---|---|"]
    fb, fo = base.figures(), opt.figures()
    for key, label, unit, scale, fmt in FIGURE_ROWS:
        lines.append(f"| {label} | {unit} | {fb[key] * scale:{fmt}} | {fo[key] * scale:{fmt}} |")
    return lines


def _energy_table(base) -> tuple[list[str], dict]:
    e = base.energy
    k = base.compression_end
    cols = {"compression_end": k, "end_of_run": len(base.t) - 1}
    lines = [f"| term | kind | at max stroke, t = {base.t[k]:.3f} s [J] | end of run, t = {base.t[-1]:.1f} s [J] |",
             "|---|---|---|---|"]
    vals = {c: {} for c in cols}
    for key, kind, label in ENERGY_ROWS:
        name = key[:-2]
        series = e.residual if name == "residual" else getattr(e, name)
        for c, i in cols.items():
            vals[c][key] = float(series[i])
        lines.append(f"| {label} | {kind} | {vals['compression_end'][key]:.1f} | {vals['end_of_run'][key]:.1f} |")
    for c in cols:
        vals[c]["time_s"] = float(base.t[cols[c]])
    return lines, vals


def _linear_table(lins, ref) -> list[str]:
    lines = ["| quantity | unit | " + " | ".join(f"λ = {lam:g}" for lam in lins) + " | linear passive default |",
             "|---|---|" + "---|" * (len(lins) + 1)]
    rows = (("static stroke s", "mm", lambda L: L.equilibrium.stroke * 1e3, None, ".1f"),
            ("static tyre deflection", "mm", lambda L: L.equilibrium.tyre_deflection * 1e3, None, ".2f"),
            ("static strut force", "kN", lambda L: L.equilibrium.strut_force / 1e3, None, ".3f"),
            ("max net force on a body", "N", lambda L: float(np.max(np.abs(L.equilibrium.residual_forces))), None,
             ".1e"),
            ("k1 equivalent", "N/m", lambda L: L.k1, ref.k1, ".6g"),
            ("c1 equivalent", "N·s/m", lambda L: L.c1, ref.c1, ".6g"),
            ("k2", "N/m", lambda L: L.k2, ref.k2, ".6g"),
            ("c2", "N·s/m", lambda L: L.c2, ref.c2, ".6g"))
    for label, unit, fn, r, fmt in rows:
        ref_txt = "—" if r is None else f"{r:{fmt}}"
        lines.append(f"| {label} | {unit} | " + " | ".join(f"{fn(L):{fmt}}" for L in lins.values())
                     + f" | {ref_txt} |")
    return lines


def default_pin(ctx):
    """The metering pin optimised for the default drop test (``SINK_SPEED``), once per report."""
    return ctx.once("default_pin", lambda: optimise_pin(sink_speed=SINK_SPEED))


def section(ctx) -> str:
    """Run the drop test, the pin optimisation and the equilibrium analysis; return the Markdown."""
    pin = default_pin(ctx)
    base = pin.baseline  # the default drop test (constant orifice)
    opt = pin.optimised
    lins = {lam: linearise_at_equilibrium(lift_ratio=lam) for lam in EQUILIBRIUM_LIFT}
    ref = as_model("passive").params()
    _force_stroke_figure(ctx, base, opt)
    _time_figure(ctx, base, opt)
    _profile_figure(ctx, pin)
    fb, fo = base.figures(), opt.figures()
    e_fin = base.energy.final()
    energy_lines, energy_vals = _energy_table(base)
    info = base.info
    ps = pin.settings
    ctx.values["drop"] = {
        "sink_speed_m_s": SINK_SPEED, "lift_ratio": base.params.lam,
        "drop_test": dict(fb),
        "energy": {**energy_vals, "input_energy_j": e_fin["input_energy_j"],
                   "relative_residual": e_fin["relative_residual"]},
        "pin": {"baseline": pin.baseline.figures(), "optimised": fo, "profile_stroke_m": pin.strokes.tolist(),
                "profile_orifice_area_m2": pin.areas.tolist(), "relative_areas": pin.relative_areas.tolist(),
                "nlp_peak_strut_force_n": pin.nlp_peak_force, "status": pin.status, "iterations": pin.iterations,
                "solve_time_s": pin.solve_time_s, "wall_time_s": pin.wall_time_s, "settings": dict(ps)},
        "equilibrium": {f"lambda_{lam:g}": {"stroke_m": L.equilibrium.stroke, "tyre_deflection_m": L.equilibrium.tyre_deflection,
                              "strut_force_n": L.equilibrium.strut_force, "tyre_force_n": L.equilibrium.tyre_force,
                              "max_residual_force_n": float(np.max(np.abs(L.equilibrium.residual_forces))),
                              "k1_n_m": L.k1, "c1_n_s_m": L.c1, "k2_n_m": L.k2, "c2_n_s_m": L.c2}
                        for lam, L in lins.items()},
        "linear_defaults": {"k1_n_m": ref.k1, "c1_n_s_m": ref.c1, "k2_n_m": ref.k2, "c2_n_s_m": ref.c2},
        "integration": {k: info[k] for k in ("method", "rtol", "atol", "max_step", "dt")},
    }
    p = base.params
    top_out_base, top_out_opt = float(base["strut_force"].min()), float(opt["strut_force"].min())
    ctx.values["drop"]["drop_test"]["min_strut_force_n"] = top_out_base
    ctx.values["drop"]["pin"]["optimised_min_strut_force_n"] = top_out_opt
    L0 = lins[EQUILIBRIUM_LIFT[0]]
    fair_eq = L0.equilibrium.strut_force
    d_peak = 100 * (1 - fo["peak_strut_force_n"] / fb["peak_strut_force_n"])
    ctx.values["drop"]["pin"]["peak_force_reduction_percent"] = d_peak
    gas_at_end = p.P0 * p.Aa * (p.V0 / (p.V0 - p.Aa * fo["max_stroke_m"])) ** p.n
    ctx.values["drop"]["pin"]["gas_force_at_max_stroke_n"] = gas_at_end
    return _markdown(pin, lins, ref, energy_lines, e_fin, top_out_base, top_out_opt, fair_eq, d_peak, gas_at_end)


def _markdown(pin, lins, ref, energy_lines, e_fin, top_out_base, top_out_opt, fair_eq, d_peak, gas_at_end) -> str:
    """The section's Markdown from its computed figures (see :func:`section`)."""
    base, opt = pin.baseline, pin.optimised
    fb, fo = base.figures(), opt.figures()
    p, info, ps = base.params, base.info, pin.settings
    L0 = lins[EQUILIBRIUM_LIFT[0]]
    parts = [
        f"Drop test (docs/theory/drop-test.md): tyre just touching, strut fully extended and preloaded against the top-out stop, "
        f"both masses descending at v0 = {SINK_SPEED:g} m/s, wing lift λ = {p.lam:g} (lift = weight), "
        f"{base.t[-1]:g} s run; defaults of docs/theory/gear-models.md (constant orifice Ao = {p.Ao * 1e6:.0f} mm², "
        f"P0 = {p.P0 / 1e6:g} MPa, V0 = {p.V0 * 1e3:.3f} L, s_max = {p.s_max * 1e3:.0f} mm).", "",
        "**Table.** Drop-test figures, constant orifice vs optimised metering pin", "",
        *_figures_table(base, opt), "",
        f"Strut efficiency η = ∫Fs ds / (Fs_max · s_reached) over the compression stroke. Baseline lift-off at "
        f"t = {base.liftoff_time:.3f} s with an upward centre-of-mass speed of {base.rebound_speed:.3f} m/s "
        f"({base.liftoff_internal_energy:.0f} J still in the strut's internal motion and gas spring). "
        f"During the rebound the extending strut hits the top-out stop (strut force down to "
        f"{top_out_base / 1e3:.0f} kN for the baseline, {top_out_opt / 1e3:.0f} kN with the pin, for about a "
        "millisecond; off-scale in the force–stroke figure).", "",
        "**Table.** Energy balance of the baseline drop test (terms relative to the initial state)", "",
        *energy_lines, "",
        f"Input energy E_in = ½(m1+m2)v0² + max_t(gravity + lift work) = {e_fin['input_energy_j']:.1f} J; "
        f"the largest residual over the run is {e_fin['relative_residual']:.2e} of E_in (the tests require "
        "< 0.5 %).", "",
        "![Drop-test force–stroke loops, constant orifice vs optimised pin](drop_force_stroke.png)", "",
        "![Drop-test strut and tyre forces, stroke and energy balance vs time](drop_time_histories.png)", "",
        "### Metering-pin optimisation", "",
        f"`optimise_pin()` chooses the net orifice area at {len(pin.areas)} knots over the stroke (bounds "
        f"{ps['area_bounds'][0]:g}–{ps['area_bounds'][1]:g} Ao, |second difference| ≤ {ps['smoothness']:g} Ao, "
        f"curvature penalty weight {ps['curvature_weight']:g}) to minimise the peak strut force of this drop test "
        f"subject to stroke ≤ {ps['stroke_limit']:g} s_max. Strut efficiency {fb['strut_efficiency']:.4f} → "
        f"{fo['strut_efficiency']:.4f}; peak strut force {fb['peak_strut_force_n'] / 1e3:.2f} → "
        f"{fo['peak_strut_force_n'] / 1e3:.2f} kN ({d_peak:.1f} % lower); maximum stroke "
        f"{fo['max_stroke_m'] * 1e3:.1f} mm ≤ {ps['stroke_limit'] * p.s_max * 1e3:.0f} mm (CVODES re-check).", "",
        f"The stroke limit is not active: at the end of the stroke the gas spring alone carries "
        f"{gas_at_end / 1e3:.2f} kN (plus seal friction), which already equals the force plateau, so a longer "
        "stroke would raise the peak force; only a softer gas spring (lower P0 or larger V0) would let the "
        "pin use the remaining stroke.", "",
        "**Table.** Optimised net orifice area profile", "",
        "| stroke [mm] | net area [mm²] | net area / Ao |", "|---|---|---|",
        *[f"| {s * 1e3:.1f} | {a * 1e6:.2f} | {a / p.Ao:.3f} |" for s, a in zip(pin.strokes, pin.areas)], "",
        "![Net orifice area vs stroke, constant orifice vs optimised pin](drop_pin_profile.png)", "",
        "### Static equilibrium and linearisation", "",
        "Static equilibrium solved by a CasADi Newton rootfinder on the generated dynamics (flat runway, zero "
        "velocities), and the generated Jacobian at that point expressed as a linear quarter model like the passive one.", "",
        *_linear_table(lins, ref), "",
        f"k1 is the polytropic gas stiffness n·Aa·Fair/(V0 − Aa·s) at the static stroke — larger than the "
        f"linear quarter default because the default gas charge puts the static point deep in the stroke "
        f"({L0.equilibrium.stroke * 1e3:.0f} mm of {p.s_max * 1e3:.0f} mm at λ = {EQUILIBRIUM_LIFT[0]:g}). "
        f"The orifice force is quadratic in s' and contributes nothing to c1 at rest; c1 is the slope "
        f"μ·Fair/vε of the smoothed seal friction ({p.mu:g} × {fair_eq / 1e3:.2f} kN / {p.v_eps:g} m/s), which "
        "describes a strut that is effectively locked by friction for small motions, not the linear model's viscous "
        "damper. The tyre terms equal the linear model's values while the tyre is in contact.", "",
        "**How this was computed.** Force laws derived symbolically (`derive/oleo.py`, seed Eq. 3.9–3.11) and "
        "exported to `generated/quarter_nonlinear.py`. Drop tests: CVODES (BDF) with "
        f"rtol {info['rtol']:g}, atol {info['atol']:g}, max step {info['max_step'] * 1e3:g} ms, "
        f"{info['dt'] * 1e3:g} ms output grid; dissipated energies integrated as model states. Pin optimisation: "
        f"IPOPT, {ps['hessian']} Hessian, exact first derivatives by CasADi AD through an RK4 single-shooting "
        f"graph (h = {ps['step_s'] * 1e3:g} ms over {ps['horizon_s']:g} s; its peak force "
        f"{pin.nlp_peak_force / 1e3:.3f} kN vs {fo['peak_strut_force_n'] / 1e3:.3f} kN by CVODES), NLP functions "
        f"compiled to C (library cache: {ps['library_cache']}); status {pin.status} after {pin.iterations} "
        f"iterations, {pin.solve_time_s:.1f} s in IPOPT, {pin.wall_time_s:.1f} s in total. Every figure of the "
        "optimised gear is from the independent CVODES re-check. `--quick` does not change this section.",
    ]
    return "\n".join(parts)
