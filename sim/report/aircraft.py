"""Report section: pitch-plane and full aircraft (docs/guide/aircraft.md) — static gear loads, modes, bump response."""

from __future__ import annotations

import numpy as np

G = 9.81


def _figure(r, p, delay, path):
    import matplotlib.pyplot as plt

    from ..aircraft import station_accelerations
    from ..io.figures import save

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax = axes[0]
    ax.plot(r.t, r["y_nose"], label="under the nose tyre, y_nose")
    ax.plot(r.t, r["y_main"], "--", label=f"under the main tyres, y_main (delayed {delay:.3f} s)")
    ax.set_ylabel("runway elevation [m]")
    ax.set_title("Pitch-plane aircraft, 0.06 m x 44 m bump at 55 m/s\n"
                 f"main tyres delayed by wheelbase / speed = {delay:.3f} s")
    ax.legend(loc="upper right")
    ax = axes[1]
    ax.plot(r.t, np.degrees(r["theta"]), label="pitch angle theta (nose up +)")
    ax.set_ylabel("pitch angle [deg]")
    ax.legend(loc="upper right")
    ax = axes[2]
    for name, a in station_accelerations(r).items():
        ax.plot(r.t, a, label=f"{name.replace('_', ' ')} station")
    ax.set_ylabel("vertical acceleration a_z [m/s²]")
    ax.set_xlabel("time [s]")
    ax.legend(loc="upper right")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save(fig, path)


def section(ctx) -> str:
    """Static gear loads and modes of ``pitch`` and ``full``, and the pitch model's bump response."""
    from ..aircraft import (
        aircraft_modes,
        gear_runways,
        static_gear_loads,
        station_accelerations,
    )
    from ..runway import Bump
    from ..core.model import get_model
    from ..simulation.simulate import simulate

    values: dict = {}
    parts = ["Multi-gear models derived from the declarative descriptions `derive/models/aircraft/pitch.toml` "
             "(heave + pitch, nose gear + lumped mains, 4 DOF) and `full.toml` (heave + pitch + roll, nose + left "
             "+ right mains, 6 DOF) by the same free-body assembler as the quarter models. Defaults: a Fokker "
             "50-class aircraft (assumed values, sources in the TOML files): 19 800 kg, wheelbase 9.72 m, track "
             "7.20 m, CG 1.08 m ahead of the main axles.", "",
             "**Static gear loads** (force and moment balance):", "",
             "| model | gear | x [m] | y [m] | load [N] | load / g [kg] | share [%] |", "|---|---|---|---|---|---|---|"]
    for model in ("pitch", "full"):
        p = get_model(model).params()
        loads = static_gear_loads(p)
        values[f"static_loads_{model}_n"] = loads
        for g, F in loads.items():
            y = getattr(p, f"yg_{g}", 0.0)
            parts.append(f"| {model} | {g} | {getattr(p, f'xg_{g}'):.2f} | {y:.2f} | {F:.1f} | {F / G:.1f} | "
                         f"{100 * F / (p.m1 * G):.2f} |")
    parts += ["", "Each main gear of the full model carries the quarter model's sprung mass (8800 kg); the lumped "
              "main gear of the pitch model carries two of them.", "",
              "**Modes** (eigenvalues of the linear state matrix, classified by the coordinate holding the largest "
              "share of the mode's kinetic energy; overdamped pairs of real eigenvalues are reported with "
              "ωn = √(λ1 λ2), ζ = −(λ1 + λ2)/(2 ωn) > 1):", "",
              "| model | mode | fn [Hz] | ωn [rad/s] | ζ [-] |", "|---|---|---|---|---|"]
    for model in ("pitch", "full"):
        modes = aircraft_modes(model)
        values[f"modes_{model}"] = [m.to_dict() for m in modes]
        for m in modes:
            z = "—" if m.damping_ratio is None else f"{m.damping_ratio:.3f}" + ("" if m.oscillatory else " (overdamped)")
            parts.append(f"| {model} | {m.name} | {m.frequency_hz:.3f} | {m.natural_frequency:.2f} | {z} |")
    p = get_model("pitch").params()
    bump = Bump()
    r = simulate("pitch", p, runway=gear_runways(p, bump), t_end=4.0)
    delay = (p.xg_nose - p.xg_main) / bump.speed
    _figure(r, p, delay, ctx.out / "figure_aircraft_pitch_bump.png")
    acc = {k: float(np.max(np.abs(v))) for k, v in station_accelerations(r).items()}
    values["pitch_bump"] = {"delay_s": delay, "peak_pitch_rad": float(np.max(np.abs(r["theta"]))),
                            "peak_station_acceleration_m_s2": acc,
                            "peak_tyre_force_n": {g: float(np.max(np.abs(r[f"tyre_force_{g}"]))) for g in ("nose", "main")}}
    rough_lines, values["random_runway"] = _random_runway(ctx)
    ctx.values["aircraft"] = values
    parts += ["", f"**Bump response of the pitch model** (0.06 m x 44 m 1-cosine bump at 55 m/s from 0.5 s under "
              f"the nose; the mains meet it {delay:.4f} s later = wheelbase 9.72 m / 55 m/s). Peak pitch angle "
              f"{np.degrees(values['pitch_bump']['peak_pitch_rad']):.3f}°; peak vertical acceleration "
              + ", ".join(f"{k.replace('_', ' ')} {v:.3f} m/s²" for k, v in acc.items()) + ".", "",
              "![Pitch-plane aircraft bump response](figure_aircraft_pitch_bump.png)", "",
              "*Figure A.1 (beyond the seed): runway input under each tyre, pitch angle, and vertical acceleration "
              "at the cockpit, CG and aft-cabin stations, a_z = z1'' + (x − x_cg) θ''.*", "",
              *rough_lines,
              f"**How this was computed.** `generated/aircraft_pitch.py`, `generated/aircraft_full.py`; RK4 with "
              f"{r.info['substeps']} step(s) per 1 ms output interval; `landing-gear modes --model pitch|full`, "
              "`landing-gear simulate --model pitch|full` and `landing-gear montecarlo --model pitch|full "
              "[--tracks independent]` reproduce these numbers."]
    return "\n".join(parts)


#: random-runway case of the aircraft models: ISO 8608 class, speed [m/s], samples (quick), seed
ROUGH = {"runway_class": "C", "speed": 55.0, "seed": 7}
ROUGH_SAMPLES, ROUGH_QUICK_SAMPLES = 200, 40
#: (model, tracks, signals) of the table
ROUGH_CASES = (("pitch", "same", ("body_acceleration", "pitch_acceleration", "station_cockpit_acceleration",
                                  "station_aft_cabin_acceleration")),
               ("full", "independent", ("body_acceleration", "pitch_acceleration", "roll_acceleration",
                                        "station_cockpit_acceleration", "station_aft_cabin_acceleration")))


def _random_runway(ctx):
    """Monte Carlo on the pitch and full models vs the delayed cross-spectrum theory: (lines, values)."""
    from ..montecarlo import monte_carlo

    n = ROUGH_QUICK_SAMPLES if ctx.quick else ROUGH_SAMPLES
    units = {"body": "m/s²", "pitch": "rad/s²", "roll": "rad/s²", "station": "m/s²"}
    lines = ["", f"**Random runway** (ISO 8608 class {ROUGH['runway_class']}, {ROUGH['speed']:g} m/s, {n} "
             "seeded realisations of 10 s, RMS over 1–10 s; every gear sees the realisation delayed by its "
             "distance behind the nose gear / speed; the full model's left and right tracks are independent "
             "realisations). Mean RMS with its 95 % confidence interval vs the frequency-domain value of the "
             "same band-limited PSD through the delayed cross-spectrum:", "",
             "| model | tracks | signal | MC mean RMS | 95 % CI | frequency domain | difference [%] |",
             "|---|---|---|---|---|---|---|"]
    values = {}
    for model, tracks, signals in ROUGH_CASES:
        res = monte_carlo(model, samples=n, tracks=tracks, progress=False, **ROUGH)
        st, fd = res.statistics(), res.summary()["frequency_domain"]
        for sig in signals:
            unit = units[sig.split("_")[0]]
            key = next(k for k in st if k.startswith(f"rms_{sig}_"))
            mean, (lo, hi) = st[key]["mean"], st[key]["ci95"]
            values[f"{model}_{sig}"] = {"mean": mean, "ci95": [lo, hi], "frequency_domain": fd[sig]}
            lines.append(f"| {model} | {tracks} | {sig.replace('_', ' ')} [{unit}] | {mean:.4g} | {lo:.4g}–{hi:.4g} "
                         f"| {fd[sig]:.4g} | {100 * (mean / fd[sig] - 1):+.2f} |")
    return lines + [""], {"samples": n, **ROUGH, "cases": values}
