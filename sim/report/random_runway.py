"""Report section: random-runway statistics of the linear passive gear (docs/theory/runway.md, docs/guide/montecarlo.md; issue 5).

Monte Carlo over ISO 8608 class C realisations at 55 m/s (:func:`sim.montecarlo.monte_carlo`)
against the frequency-domain values (:mod:`sim.covariance`), the PSD check of one realisation,
a profile figure, and the RMS body acceleration against roughness class A–E.  The seed
document announces its random-runway chapter (Chapter 5) without giving it, so no figure or
table here reproduces a seed number.
"""

from __future__ import annotations

import os

import numpy as np

from ..covariance import compare_methods
from ..io.figures import save
from ..numerics.integrate import RK4_H_LAMBDA
from ..montecarlo import monte_carlo
from ..montecarlo.theory import linear_output_system
from ..runway import RandomRunway
from ..runway.psd import BAND, ISO8608_CLASSES
from ..core.model import get_model

MODEL, CLASS, SPEED = "passive", "C", 55.0
T_END, DT, T_SKIP = 10.0, 1e-3, 1.0
SEED = 2024
#: samples of the full report (about 30 s of Monte Carlo on 2 free cores) and of ``--quick``
SAMPLES, QUICK_SAMPLES = 2000, 200
#: length [m] of the long realisation whose PSD check shows the estimator converging
LONG_LENGTH = 20000.0
CLASSES = "ABCDE"
SIGNALS = (("body_acceleration", "m_s2", "body acceleration", "m/s²"),
           ("body_displacement", "m", "body displacement", "m"),
           ("stroke", "m", "strut stroke", "m"),
           ("tyre_force", "N", "tyre load", "N"))


def _mc_table(res, cmp) -> tuple[list[str], dict]:
    stats = res.statistics()
    lines = ["| RMS of | MC mean | MC 95 % CI of the mean | MC std | TF × ISO band | MC / TF − 1 |",
             "|---|---|---|---|---|---|"]
    vals = {}
    for key, unit, label, u_txt in SIGNALS:
        st = stats[f"rms_{key}_{unit}"]
        th = cmp.iso_band.rms[key]
        rel = st["mean"] / th - 1
        vals[key] = {"mean": st["mean"], "ci95": list(st["ci95"]), "std": st["std"], "iso_band": th,
                     "relative_difference": rel, "theory_inside_ci": bool(st["ci95"][0] <= th <= st["ci95"][1])}
        lines.append(f"| {label} [{u_txt}] | {st['mean']:.5g} | {st['ci95'][0]:.5g} … {st['ci95'][1]:.5g} | "
                     f"{st['std']:.4g} | {th:.5g} | {100 * rel:+.2f} % |")
    return lines, vals


def _freq_table(cmp) -> tuple[list[str], dict]:
    lines = ["| RMS of | TF × ISO band | Lyapunov (shaping filter) | TF × filter PSD | Lyapunov vs TF-filter | "
             "ISO band / Lyapunov − 1 |", "|---|---|---|---|---|---|"]
    vals = {}
    for key, _, label, u_txt in SIGNALS:
        ly, tf, iso = cmp.lyapunov.rms[key], cmp.tf_filter.rms[key], cmp.iso_band.rms[key]
        vals[key] = {"iso_band": iso, "lyapunov": ly, "tf_filter": tf,
                     "lyapunov_vs_tf_filter": cmp.relative_difference[key], "iso_vs_filter": cmp.iso_vs_filter[key]}
        lines.append(f"| {label} [{u_txt}] | {iso:.5g} | {ly:.5g} | {tf:.5g} | "
                     f"{cmp.relative_difference[key]:.1e} | {100 * cmp.iso_vs_filter[key]:+.2f} % |")
    return lines, vals


def _psd_figure(ctx, rw, long_rw):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for r, style in ((rw, "C0-"), (long_rw, "C1-")):
        n, G = r.psd_estimate()
        keep = (n >= 0.8 * BAND[0]) & (n <= BAND[1])
        ax.loglog(n[keep], np.maximum(G[keep], 1e-30), style, lw=0.8,
                  label=f"Welch estimate, {r.realisation_length:.0f} m realisation")
    nt = np.geomspace(*BAND, 200)
    ax.loglog(nt, rw.target_psd(nt), "k--", label=f"ISO 8608 class {CLASS} target")
    ax.set_xlabel("spatial frequency n [cycle/m]")
    ax.set_ylabel("displacement PSD Gd(n) [m³]")
    ax.set_title(f"Random runway PSD check (runway seed {rw.seed})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, ctx.out / "random_runway_psd.png")


def _class_figure(ctx, m, prm, A, B, C, D, names, mc_mean):
    import matplotlib.pyplot as plt

    rows = {}
    for c in CLASSES:
        cm = compare_methods(A, B, C, D, names, speed=SPEED, roughness=c, band=BAND)
        rows[c] = {"gd_n0_m3": ISO8608_CLASSES[c], "iso_band": cm.iso_band.rms["body_acceleration"],
                   "lyapunov": cm.lyapunov.rms["body_acceleration"]}
    fig, ax = plt.subplots(figsize=(6, 4))
    x = np.arange(len(CLASSES))
    ax.semilogy(x, [rows[c]["iso_band"] for c in CLASSES], "o-", label="transfer function × ISO band PSD")
    ax.semilogy(x, [rows[c]["lyapunov"] for c in CLASSES], "s--", label="Lyapunov, shaping-filter PSD")
    ax.semilogy([CLASSES.index(CLASS)], [mc_mean], "k*", ms=11, label=f"Monte Carlo mean, class {CLASS}")
    ax.set_xticks(x, CLASSES)
    ax.set_xlabel("ISO 8608 roughness class")
    ax.set_ylabel("RMS body acceleration [m/s²]")
    ax.set_title(f"Passive gear at {SPEED:g} m/s: RMS body acceleration vs runway class")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, ctx.out / "random_runway_classes.png")
    return rows


def section(ctx) -> str:
    """Run the random-runway study into ``ctx.out`` and return its Markdown."""
    import matplotlib.pyplot as plt

    n = QUICK_SAMPLES if ctx.quick else SAMPLES
    m = get_model(MODEL)
    prm = m.params()
    res = monte_carlo(MODEL, samples=n, seed=SEED, runway_class=CLASS, speed=SPEED, t_end=T_END, dt=DT,
                      t_skip=T_SKIP, progress=False)
    A, B, C, D, names = linear_output_system(m, prm)
    cmp = compare_methods(A, B, C, D, names, speed=SPEED, roughness=CLASS, band=BAND)

    fig = res.plot_histograms([f"rms_{k}_{u}" for k, u, _, _ in SIGNALS])
    save(fig, ctx.out / "random_runway_histograms.png")
    rw = res.config.runway(0)
    chk = rw.psd_check()
    long_rw = RandomRunway(CLASS, SPEED, length=LONG_LENGTH, seed=rw.seed)
    long_chk = long_rw.psd_check()
    _psd_figure(ctx, rw, long_rw)
    fig, ax = plt.subplots(figsize=(8, 3))
    rw.plot_distance(ax)
    ax.set_title(f"Runway profile of Monte Carlo sample 0: {rw.label()}")
    save(fig, ctx.out / "random_runway_profile.png")
    classes = _class_figure(ctx, m, prm, A, B, C, D, names, res.statistics()["rms_body_acceleration_m_s2"]["mean"])

    mc_lines, mc_vals = _mc_table(res, cmp)
    fd_lines, fd_vals = _freq_table(cmp)
    info = res.info
    acc = mc_vals["body_acceleration"]
    values = {
        "model": MODEL, "runway_class": CLASS, "speed_m_s": SPEED, "samples": n, "seed": SEED, "t_end_s": T_END,
        "dt_s": DT, "rms_window_start_s": T_SKIP, "band_cycle_per_m": list(BAND), "substeps": info["substeps"],
        "compiled": info["compiled"], "threads": os.cpu_count() or 1, "wall_time_s": info["wall_time_s"],
        "monte_carlo": mc_vals, "frequency_domain": fd_vals,
        "lyapunov_vs_tf_filter_max": cmp.max_relative_difference(),
        "psd_check": {"realisation_seed": rw.seed, "realisation_length_m": rw.realisation_length,
                      "band_edges_cycle_per_m": chk.band_edges.tolist(), "relative_error": chk.relative_error.tolist(),
                      "mean_abs_error": chk.mean_abs_error, "max_abs_error": chk.max_abs_error,
                      "variance_error": chk.variance_error,
                      "long_realisation_length_m": long_rw.realisation_length,
                      "long_mean_abs_error": long_chk.mean_abs_error, "long_max_abs_error": long_chk.max_abs_error,
                      "long_variance_error": long_chk.variance_error},
        "elevation_rms_m": float(np.sqrt(rw.target_variance())),
        "body_displacement_with_start_offset_m": float(np.hypot(fd_vals["body_displacement"]["iso_band"],
                                                                np.sqrt(rw.target_variance()))),
        "classes": classes,
    }
    ctx.values["random_runway"] = values
    return _markdown(n, rw, chk, long_rw, long_chk, cmp, acc, info, mc_lines, fd_lines, classes, values)


def _markdown(n, rw, chk, long_rw, long_chk, cmp, acc, info, mc_lines, fd_lines, classes, values) -> str:
    """The section's Markdown from its computed figures (see :func:`section`)."""
    band_rows = ["| octave [cycle/m] | estimate [m³] | target [m³] | error |", "|---|---|---|---|"]
    band_rows += [f"| {chk.band_edges[i]:.3g} – {chk.band_edges[i + 1]:.3g} | {chk.estimated[i]:.3e} | "
                  f"{chk.target[i]:.3e} | {100 * e:+.1f} % |" for i, e in enumerate(chk.relative_error)]
    class_rows = ["| class | Gd(n0) [m³] | TF × ISO band [m/s²] | Lyapunov [m/s²] |", "|---|---|---|---|"]
    class_rows += [f"| {c} | {r['gd_n0_m3']:.3g} | {r['iso_band']:.4g} | {r['lyapunov']:.4g} |"
                   for c, r in classes.items()]
    parts = [
        f"The linear passive quarter model (docs/theory/gear-models.md defaults) rolls at {SPEED:g} m/s over {n} independent "
        f"ISO 8608 class {CLASS} runways (Gd(n0) = {ISO8608_CLASSES[CLASS]:.3g} m³ at n0 = 0.1 cycle/m, "
        f"waviness 2, band {BAND[0]:g}–{BAND[1]:g} cycle/m), each {T_END:g} s long; RMS values cover "
        f"{T_SKIP:g}–{T_END:g} s (the start from rest is excluded). Sample i's runway phases are seeded from "
        f"(seed {SEED}, i). The seed document only announces its random-runway chapter (Chapter 5), so no "
        "figure or table here reproduces a seed number.", "",
        "### Monte Carlo vs frequency domain", "", *mc_lines, "",
        f"The frequency-domain body-acceleration RMS {acc['iso_band']:.5g} m/s² lies "
        f"{'inside' if acc['theory_inside_ci'] else 'OUTSIDE'} the Monte Carlo 95 % confidence interval "
        f"and differs from the mean by {100 * acc['relative_difference']:+.2f} % (issue 5 asks ≤ 3 %). "
        "Body displacement is the exception, for a reason of definition, not of numerics: each realisation is "
        "shifted to start at 0 m (`zero_start`) and z1 is measured from the start position, so z1 carries the "
        f"constant offset −y(0), whose standard deviation is the elevation RMS {np.sqrt(rw.target_variance()):.4g} m "
        "(the model follows it statically). Were the offset independent of the response, the expected RMS would "
        f"be √(TF² + σ_y²) = {values['body_displacement_with_start_offset_m']:.4g} m; we attribute the remaining "
        "gap (not verified separately) to the correlation of y(0) with the low-frequency response early in the "
        "window. Stroke, acceleration "
        "and tyre load are relative quantities and do not see the offset.", "",
        "![Histograms of the per-sample RMS values](random_runway_histograms.png)", "",
        "### Frequency-domain values and which PSD each uses", "", *fd_lines, "",
        "* **TF × ISO band** integrates |H(j2πf)|² G(f) with the band-limited ISO 8608 law "
        f"G(f) = Gd(f/V)/V on V·{BAND[0]:g} ≤ f ≤ V·{BAND[1]:g} Hz — the PSD the random realisations are "
        "generated from, hence the value the Monte Carlo is compared with.",
        "* **Lyapunov** appends the shaping filter y = g·ω_h / ((s + ω_c)(s + ω_h)) · w "
        f"(ω_c = 2πV·{BAND[0]:g}, ω_h = 2πV·{BAND[1]:g} rad/s, white noise w) to the model and solves "
        "A P + P Aᵀ + B Bᵀ = 0; **TF × filter PSD** integrates |H|² over the same rational PSD. These two use "
        f"the same PSD and agree to {cmp.max_relative_difference():.1e} (issue 5: 0.5 %).",
        "* The rational filter PSD follows the ISO law only between the corners; it is lower near them and "
        "has tails outside the band, so it differs from the band-limited ISO result by the percentages in the "
        "last column; the Monte Carlo realisations follow the band-limited law, not the filter.",
        "",
        "### RMS body acceleration against roughness class", "", *class_rows, "",
        "Each class step multiplies Gd(n0) by 4 and hence every RMS by 2 (linear model).", "",
        "![RMS body acceleration vs ISO 8608 class](random_runway_classes.png)", "",
        "### PSD check of one realisation", "",
        f"Welch estimate (Hann) of the realisation of sample 0 ({rw.realisation_length:.0f} m, runway seed "
        f"{rw.seed}) against the target, averaged over octave bands: mean |error| "
        f"{100 * chk.mean_abs_error:.1f} %, max {100 * chk.max_abs_error:.1f} %, band variance "
        f"{100 * chk.variance_error:+.2f} %.", "", *band_rows, "",
        "The realisation's harmonics have exactly the target power (deterministic amplitudes); the scatter of "
        "the low octaves is the estimator's: a 550 m record is a single Welch segment and the Hann window mixes "
        "neighbouring harmonics of random phase. The same generator and seed over "
        f"{long_rw.realisation_length:.0f} m give mean |error| {100 * long_chk.mean_abs_error:.1f} %, max "
        f"{100 * long_chk.max_abs_error:.1f} %, band variance {100 * long_chk.variance_error:+.2f} %.", "",
        "![Estimated vs target PSD](random_runway_psd.png)", "",
        "![Runway profile](random_runway_profile.png)", "",
        f"**How this was computed.** `monte_carlo()` ({info['backend']} backend, {values['threads']} thread(s)): "
        f"one CasADi Function integrates classical RK4 with {info['substeps']} step(s) per {1e3 * DT:g} ms output "
        f"interval (h·|λ|max ≤ {RK4_H_LAMBDA:g}), peaks and trapezoidal RMS accumulated inside the integration loop, "
        f"{'compiled to C' if info['compiled'] else 'CasADi virtual machine'}; runway inputs sampled from each "
        f"realisation's cubic B-spline at the RK4 stage times; {n} samples, seed {SEED}, {info['chunks']} chunks; "
        f"Monte Carlo wall time {info['wall_time_s']:.1f} s. Confidence intervals: Student t on the sample mean. "
        "Frequency-domain values: `sim.covariance` on the exact linearisation of the generated model "
        "(C, D rows are the Jacobians of the monitored outputs). The runway band reaches "
        f"{SPEED * BAND[1]:g} Hz at this speed; the RK4 stages sample the input every "
        f"{1e3 * DT / (2 * info['substeps']):g} ms, and the RMS values are taken from the 1 ms output samples.",
    ]
    return "\n".join(parts)
