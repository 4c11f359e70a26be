"""`landing-gear cases`: the certification landing cases of a gear (docs/guide/drop.md, landing cases)."""

from __future__ import annotations

import contextlib
import sys

from .common import (add_dir_option, add_json_option, add_set_option, parse_overrides, print_json, print_table,
                     resolve_model, streamed_outputs)
from .common import add_param_file_option
from .tables import add_table_options, table_overrides

#: exit status when the run completed but a case fails its limits (0: every case passes; 1: an error)
EXIT_CASE_FAILED = 3


def _mm(case) -> str:
    """The max stroke of a case result in mm, or "undefined" (no completed compression stroke)."""
    return "undefined" if case.drop.undefined() else f"{case.drop.max_stroke * 1e3:.1f} mm"


def _g(value, fmt: str = ".4g") -> str:
    """``value`` formatted, or "undefined" for None."""
    return "undefined" if value is None else format(value, fmt)


def print_case_changes(before, after, title: str) -> None:
    """Print every case's load factor and max stroke before -> after (two :class:`LandingCases`).

    Parameters
    ----------
    before, after : LandingCases
        The same cases of two gears (e.g. without and with a pin).
    title : str
        Table title.
    """
    print_table([(f"{a.case.name}: load factor, max stroke",
                  f"{b.load_factor:.4g} -> {a.load_factor:.4g}, {_mm(b)} -> {_mm(a)} ({'pass' if a.passed else 'FAIL'})",
                  "")
                 for b, a in zip(before.results, after.results)],
                title=f"{title}: worst load factor {before.worst_load_factor:.4g} -> {after.worst_load_factor:.4g}")


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("cases", help="certification landing cases (CS 25.473 / 25.723) with pass/fail",
                       description="Runs the limit landing (3.05 m/s, design landing weight), limit take-off (1.83 m/s, "
                                   "design take-off weight) and reserve-energy (3.66 m/s, landing weight) drop tests "
                                   "with lift = weight, and checks the load factor, the stroke margin and bottoming. "
                                   f"Exit status 0 when every case passes, {EXIT_CASE_FAILED} when one fails, 1 on an "
                                   "error.  A gear with drag loads (nonlinear_drag; chosen by --vl1/--vl2) adds the "
                                   "spin-up and spring-back cases of CS 25.479 at VL1 and 1.25 VL2.")
    p.add_argument("--model", default=None, metavar="MODEL",
                   help="model name or alias (default: nonlinear; with --vl1/--vl2: nonlinear_drag; a user model "
                        "with --dir)")
    add_dir_option(p)
    p.add_argument("--landing-mass", type=float, default=None,
                   help="design landing mass per gear [kg] (default: the gear's m1)")
    p.add_argument("--takeoff-mass", type=float, default=None,
                   help="design take-off mass per gear [kg] (default: 9180, the Fokker 50 MTOW/MLW ratio)")
    p.add_argument("--lift-ratio", type=float, default=1.0, help="wing lift / weight, at most 1 (default: %(default)s)")
    p.add_argument("--max-load-factor", type=float, default=2.0,
                   help="largest Ft,max/(m g) at the limit cases (default: %(default)s)")
    p.add_argument("--min-stroke-margin", type=float, default=0.05,
                   help="smallest stroke margin to s_max at the limit cases, fraction of s_max (default: %(default)s)")
    p.add_argument("--vl1", type=float, default=None, metavar="V",
                   help="VL1 [m/s] of the spin-up cases: VS0 (TAS) at landing weight, standard sea level (default: "
                        "the gear's V_fwd, 45 m/s)")
    p.add_argument("--vl2", type=float, default=None, metavar="V",
                   help="VL2 [m/s]: VS0 (TAS) on the hot day, 41 F above standard (default: VL1 sqrt(T_hot/T_std) "
                        "at sea level)")
    add_set_option(p, "Ao=5e-4")
    add_table_options(p)
    add_json_option(p)
    p.add_argument("--plot", metavar="FILE", help="write a PNG of the force-stroke loops of the cases")
    p.set_defaults(func=run)
    add_param_file_option(p)  # after func: reads the file before run


def run(args) -> int:
    """Execute the subcommand."""
    from ..oleo.cases import CaseLimits, landing_cases
    from ..oleo.drag_cases import LandingSpeeds

    report_to = sys.stderr if streamed_outputs(args) else sys.stdout
    speeds = None if args.vl1 is None and args.vl2 is None else LandingSpeeds(args.vl1, args.vl2)
    if args.model is None:
        args.model = "nonlinear" if speeds is None else "nonlinear_drag"
    r = landing_cases(resolve_model(args), landing_mass=args.landing_mass, takeoff_mass=args.takeoff_mass,
                      lift_ratio=args.lift_ratio, speeds=speeds,
                      limits=CaseLimits(args.max_load_factor, args.min_stroke_margin),
                      **table_overrides(args, parse_overrides(args.overrides)))
    if args.plot:
        from ..io.figures import save

        save(r.plot(), args.plot)
    status = 0 if r.passed else EXIT_CASE_FAILED
    if args.json:
        print_json({"model": args.model, **r.to_dict(), "parameters": r.params.as_dict()})
        return status
    with contextlib.redirect_stdout(report_to):
        for c in r.results:
            f = c.figures()
            rows = [("sink speed", f["sink_speed_m_s"], "m/s"), ("mass per gear", f["mass_kg"], "kg"),
                    ("peak strut force", f["peak_strut_force_n"], "N"), ("peak tyre force", f["peak_tyre_force_n"], "N"),
                    ("load factor Ft/(m g)", f["load_factor"], ""),
                    ("max stroke", _g(f["max_stroke_m"], ".6g") + ("" if f["undefined"] else " m"), ""),
                    ("stroke margin", "undefined" if f["undefined"] else
                     f"{f['stroke_margin_m'] * 1e3:.1f} mm ({f['stroke_margin_percent']:.1f} %)", ""),
                    ("bottomed", f["bottomed_out"] if not f["bottomed_out"] else f"at {f['bottoming_time_s']:.4f} s", ""),
                    ("strut efficiency", _g(f["strut_efficiency"], ".6g"), ""), ("rebound speed", f["rebound_speed_m_s"], "m/s"),
                    ("rig drop height", f["drop_height_m"], "m"),
                    ("rig effective mass", _g(f["effective_mass_kg"], ".6g") + ("" if f["undefined"] else " kg"), "")]
            for name, (value, limit, ok) in c.checks.items():
                rows.append((f"check {name}", f"{_g(value)} vs limit {limit:.4g}: {'pass' if ok else 'FAIL'}", ""))
            if f["undefined"]:
                rows.append(("undefined figures", f["undefined"], ""))
            print_table(rows, title=f"{c.case.name} ({c.case.regulation}): {'PASS' if c.passed else 'FAIL'}")
        for c in r.spin_up:
            d = c.drop.drag
            rows = [("forward speed", c.case.forward_speed, "m/s"), ("spin-up time", _g(d.spin_up_time), "s"),
                    *((f"{k['condition']}: drag, vertical at {k['time_s']:.4f} s",
                       f"{k['drag_n'] / 1e3:.2f} kN, {k['vertical_n'] / 1e3:.2f} kN (ratio {k['drag_over_vertical']:.3f})",
                       "") for k in c.combinations()),
                    ("drag overshoot over the ground drag", d.drag_overshoot, ""),
                    ("largest ground drag / vertical", d.max_drag_ratio, "")]
            print_table(rows, title=f"{c.case.name} ({c.case.regulation}; drag aft positive)")
        if r.spin_up:
            s = r.static_drag_case()
            print(f"{s['condition']}: vertical {s['vertical_n'] / 1e3:.2f} kN with drag {s['drag_n'] / 1e3:.2f} kN")
        print(f"landing cases: {'every case passes' if r.passed else 'a case FAILS'} "
              f"(worst load factor {r.worst_load_factor:.4g}); reserve-energy check: no bottoming, a project "
              "criterion standing in for 'the gear may not fail'")
    return status
