"""`landing-gear drop`: drop test of the nonlinear oleo-pneumatic gear (docs/theory/drop-test.md)."""

from __future__ import annotations

import contextlib
import math
import sys

from ..errors import InputError
from .common import (add_dir_option, add_json_option, add_set_option, parse_overrides, print_json, print_table,
                     resolve_model, streamed_outputs)
from .common import add_param_file_option
from .tables import add_table_options, table_overrides

UNITS = {"peak_strut_force_n": "N", "peak_tyre_force_n": "N", "load_factor": "", "max_stroke_m": "m",
         "strut_efficiency": "", "energy_balance_residual": "", "input_energy_j": "J", "bottomed_out": "",
         "bottoming_time_s": "s", "liftoff_time_s": "s", "rebound_speed_m_s": "m/s",
         "liftoff_internal_energy_j": "J", "compression_strut_work_j": "J", "peak_body_acceleration_m_s2": "m/s^2",
         "peak_wheel_acceleration_m_s2": "m/s^2", "time_of_peak_strut_force_s": "s", "time_of_peak_tyre_force_s": "s",
         "time_of_max_stroke_s": "s", "time_of_peak_body_acceleration_s": "s",
         "time_of_peak_wheel_acceleration_s": "s", "forward_speed_m_s": "m/s", "spin_up_time_s": "s",
         "spin_up_drag_n": "N", "spin_up_drag_time_s": "s", "spin_up_vertical_n": "N", "spin_up_strut_force_n": "N",
         "spring_back_drag_n": "N", "spring_back_time_s": "s", "spring_back_vertical_n": "N",
         "peak_ground_drag_n": "N", "drag_overshoot": "", "drag_to_mu_fz": "", "max_drag_ratio": ""}
#: --slip-law names -> the model's slip_law switch
SLIP_LAWS = {"smooth": 0.0, "coulomb": 1.0}


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("drop", help="drop test of the nonlinear oleo-pneumatic gear",
                       description="Drop test (docs/theory/drop-test.md): tyre just touching, strut fully extended and "
                                   "preloaded, both masses descending at the sink speed; CVODES on an output grid of "
                                   "--dt; peaks are located between output points.")
    p.add_argument("--model", default=None, metavar="MODEL",
                   help="model name or alias (default: nonlinear; with --forward-speed: nonlinear_drag; a user model "
                        "with --dir)")
    add_dir_option(p)
    p.add_argument("--sink-speed", type=float, default=3.05, help="sink speed v0 [m/s] (default: %(default)s)")
    p.add_argument("--lift-ratio", type=float, default=None, help="wing lift / weight lambda (default: 1.0)")
    p.add_argument("--t-end", type=float, default=1.5, help="run length [s] (default: %(default)s)")
    p.add_argument("--dt", type=float, default=1e-3,
                   help="output interval [s]; peaks and efficiency do not depend on it (default: %(default)s)")
    p.add_argument("--angle", type=float, default=None, metavar="DEG",
                   help="strut inclination from the vertical in the plane of the drop [deg] (the parameter alpha; "
                        "default 0: a vertical strut); bearing friction from the bearing reactions")
    p.add_argument("--forward-speed", type=float, default=None, metavar="V",
                   help="forward speed V [m/s] of a gear with drag loads (default model nonlinear_drag): the wheel "
                        "spins up from rest; spin-up time, spin-up and spring-back drag peaks with their vertical "
                        "loads (docs/theory/spin-up.md)")
    p.add_argument("--slip-law", choices=sorted(SLIP_LAWS), default=None,
                   help="tyre friction in the drag plane: smooth (slip curve, the default) or coulomb (sliding "
                        "with lock-up and break-away events)")
    add_set_option(p, "mu=0.02")
    add_table_options(p)
    add_json_option(p)
    p.add_argument("--csv", metavar="FILE", help="write every time series and energy term to FILE")
    p.add_argument("--plot", metavar="FILE", help="write a PNG of the force-stroke loop and time histories")
    p.set_defaults(func=run)
    add_param_file_option(p)  # after func: reads the file before run


def run(args) -> int:
    """Execute the subcommand."""
    from ..oleo.drop import drop_test
    from ..oleo.drop_result import COMPRESSION_FIGURES

    # the text report goes to stderr while a --csv/--plot stream holds stdout
    report_to = sys.stderr if streamed_outputs(args) else sys.stdout
    overrides = parse_overrides(args.overrides)
    if args.angle is not None:
        if "alpha" in overrides:
            raise InputError("give the strut angle either as --angle DEG or as --set alpha=RAD, not both")
        if not math.isfinite(args.angle) or not 0.0 <= args.angle < 30.0:
            raise InputError(f"--angle must be in [0, 30) deg (a drop-rig inclination), got {args.angle!r}")
        overrides["alpha"] = math.radians(args.angle)
    if args.slip_law is not None:
        if "slip_law" in overrides:
            raise InputError("give the slip law either as --slip-law or as --set slip_law=..., not both")
        overrides["slip_law"] = SLIP_LAWS[args.slip_law]
    if args.model is None:
        args.model = "nonlinear" if args.forward_speed is None and args.slip_law is None else "nonlinear_drag"
    r = drop_test(resolve_model(args), sink_speed=args.sink_speed, lift_ratio=args.lift_ratio,
                  forward_speed=args.forward_speed, t_end=args.t_end, dt=args.dt, **table_overrides(args, overrides))
    if args.csv:
        r.to_csv(args.csv)
    if args.plot:
        from ..io.figures import save

        save(r.plot(), args.plot)
    figs = r.figures()
    if args.json:
        print_json({"model": args.model, "metrics": figs, "energy": {**r.energy.final(), "strut_work_j": float(r.strut_work[-1])},
                    "parameters": r.params.as_dict(), "info": r.info})
        return 0
    with contextlib.redirect_stdout(report_to):
        # an undefined compression-stroke figure (the warning said why) reads "undefined", never a number
        events = figs.pop("phase_events", [])
        print_table([(k, "undefined", "") if v is None and k in COMPRESSION_FIGURES else (k, v, UNITS.get(k, ""))
                     for k, v in figs.items()],
                    title=f"Drop test, v0 = {r.sink_speed:g} m/s, lambda = {r.params.lam:g}"
                          + (f", forward speed {r.drag.forward_speed:g} m/s" if r.drag is not None else ""))
        if events:
            print_table([(f"{e['kind']} at", e["time_s"], "s") for e in events],
                        title="Coulomb slip law: phase changes (lock-up: the wheel rolls)")
        print_table([(k, v, "J" if k.endswith("_j") else "") for k, v in r.energy.final().items()],
                    title="Energy at the end of the run (dissipated, stored, put in)")
        if r.bottomed_out:
            print(f"  WARNING: the strut bottomed out (stroke > s_max = {r.params.s_max:g} m) at t = "
                  f"{r.bottoming_time:.4f} s")
    return 0
