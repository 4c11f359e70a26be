"""Report part of the landing cases: wheel spin-up and spring-back drag loads (CS 25.479, docs/theory/spin-up.md).

The default gear with drag loads (``nonlinear_drag``) at the limit sink speed and the design landing
mass, at VL1 and 1.25·VL2 (:mod:`sim.oleo.drag_cases`), with the smooth slip law; the Coulomb law's
VL1 case beside it.  ``ctx.values["cases"]["spin_up"]`` holds every number quoted.
"""

from __future__ import annotations

from ..io.figures import save
from ..oleo.cases import landing_cases
from ..oleo.drop import drop_test


def _figure(ctx, runs) -> None:
    """Drag and vertical loads, and the wheel's rim speed, of ``runs`` ((label, DropResult, line style), ...)."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for label, r, style in runs:
        o, d, t = r.outputs, r.drag, r.t
        ax[0].plot(t, o["strut_drag_load"] / 1e3, style, label=f"strut drag, {label}")
        ax[1].plot(t, o["wheel_speed"] * o["rolling_radius"] / d.forward_speed, style, label=label)
    # the drag plane does not load the vertical motion: one vertical history for every run
    ax[0].plot(runs[0][1].t, runs[0][1].outputs["tyre_force"] / 1e3, "k--", lw=0.8, label="vertical F_z (every run)")
    ax[0].set(xlim=(0, 0.4), xlabel="t [s]", ylabel="force [kN]",
              title="strut drag load (aft +) and vertical load")
    ax[1].set(xlim=(0, 0.4), xlabel="t [s]", ylabel="omega R_e / V [-]", title="wheel rim speed over forward speed")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7, loc="upper right" if a is ax[0] else "lower right")
    fig.suptitle("Spin-up and spring-back of the default gear at the limit sink speed (CS 25.479)")
    fig.tight_layout()
    save(fig, ctx.out / "cases_spin_up.png")


def part(ctx) -> list[str]:
    """The spin-up and spring-back sub-section of the landing cases (Markdown lines)."""
    cases = landing_cases("nonlinear_drag")
    vl1 = cases.spin_up[0].case.forward_speed
    coulomb = drop_test("nonlinear_drag", forward_speed=vl1, slip_law=1.0)

    _figure(ctx, [*((f"{r.case.name} ({r.case.forward_speed:.1f} m/s)", r.drop, "-") for r in cases.spin_up),
                  (f"Coulomb law ({vl1:.1f} m/s)", coulomb, ":")])
    static = cases.static_drag_case()
    ctx.values.setdefault("cases", {})["spin_up"] = {
        "cases": [r.figures() for r in cases.spin_up], "static_drag_case": static,
        "coulomb_vl1": coulomb.drag.figures(), "energy_balance_residual": max(
            [r.drop.energy.relative_residual for r in cases.spin_up] + [coulomb.energy.relative_residual])}
    prm = cases.spin_up[0].drop.params
    rows = ["| case | V [m/s] | spin-up time [ms] | spin-up drag [kN] | vertical [kN] | spring-back drag [kN] | "
            "vertical [kN] | overshoot over ground drag | max F_x/F_z |", "|" + "---|" * 9]
    for r in cases.spin_up:
        d = r.drop.drag
        rows.append(f"| {r.case.name} | {r.case.forward_speed:.1f} | {d.spin_up_time * 1e3:.1f} | "
                    f"{d.spin_up_drag / 1e3:.1f} aft | {d.spin_up_vertical / 1e3:.1f} | "
                    f"{d.spring_back_drag / 1e3:.1f} fwd | {d.spring_back_vertical / 1e3:.1f} | "
                    f"{d.drag_overshoot:.3f} | {d.max_drag_ratio:.3f} |")
    c = coulomb.drag
    return [
        "### Spin-up and spring-back (CS 25.479)", "",
        "The gear with drag loads (`nonlinear_drag`: the wheel's rotation, I_w = "
        f"{prm.Iw:g} kg m², the rolling radius R − δ/3 of a {prm.R_w:g} m tyre, the smooth slip law with "
        f"μmax = {prm.mu_max:g} at slip {prm.slip_peak:g}, and the axle's fore-aft compliance kx = "
        f"{prm.kx / 1e6:.2f} MN/m) in the limit landing at VL1 and 1.25·VL2 (VL1 = the gear's V_fwd, VL2 the hot "
        "day's true airspeed at sea level). The wheel starts at rest; the strut's drag load (aft positive) "
        "peaks aft while the tyre slides and springs forward once the wheel rolls.", "",
        "**Table.** Spin-up and spring-back drag loads of the default gear (smooth slip law)", "", *rows, "",
        f"With the Coulomb law (μc = {prm.mu_c:g}, lock-up found as an event) at VL1 the wheel spins up in "
        f"{c.spin_up_time * 1e3:.1f} ms with a spin-up drag of {c.spin_up_drag / 1e3:.1f} kN and a spring-back of "
        f"{c.spring_back_drag / 1e3:.1f} kN. The static case of CS 25.479(d)(1): the limit cases' largest vertical "
        f"load {static['vertical_n'] / 1e3:.1f} kN with a drag of {static['drag_n'] / 1e3:.1f} kN (25 %). Energy "
        f"balance of these runs (forward work, wheel, sliding, fore-aft damping): residual ≤ "
        f"{ctx.values['cases']['spin_up']['energy_balance_residual']:.1e} of the input energy.", "",
        "![Spin-up and spring-back](cases_spin_up.png)", "",
    ]
