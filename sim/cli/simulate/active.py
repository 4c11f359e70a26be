"""Active-gear options of `landing-gear simulate` (registered via its EXTENSIONS/ARGUMENT_HOOKS).

``--model active --kp KP --ki KI --kd KD [--feedback SIGNAL]`` simulates a closed-loop PID gear
(``active`` = ``active_servo_pid``, the servo jack; ``active_force_pid``, the force actuator).
Gains must be ≥ 0 and the feedback one of the PID
controller's feedback signals (typed errors otherwise); an unstable linearised closed loop is refused by the
parameter set (:class:`~sim.errors.UnstableError`, exit status 1 with the eigenvalue).  The JSON
output of every servo-jack run gains a ``"hydraulics"`` key (supply energy ∫Ps·max(Q,0)dt [J],
peak flow [m³/s], peak spool travel [m], peak actuator force [N]); ``"metrics"`` is unchanged.
"""

from __future__ import annotations

from ...errors import InputError, ParameterError
from .. import simulate as _simulate


def active_models() -> tuple[str, ...]:
    """``simulate --model`` names (aliases) of the bundled quarter gears with a PID block."""
    from ...core.model import model_aliases

    return tuple(model_aliases(select=lambda e: "pid" in e.get("traits", ()) and e["kind"] == "quarter"))


def add_options(parser) -> None:
    """Add ``--kp``, ``--ki``, ``--kd`` and ``--feedback`` to the simulate parser."""
    from ...core.traits import FEEDBACK_WEIGHTS

    g = parser.add_argument_group("active gear (--model active): PID on the servo jack or force actuator")
    g.add_argument("--kp", type=float, help="PID proportional gain (>= 0; command per measured unit)")
    g.add_argument("--ki", type=float, help="PID integral gain (>= 0; per second)")
    g.add_argument("--kd", type=float, help="PID derivative gain (>= 0; times s)")
    g.add_argument("--feedback", metavar="SIGNAL",
                   help=f"measured signal: one of {', '.join(FEEDBACK_WEIGHTS)} (default body_displacement)")


def _requested(args) -> bool:
    return any(getattr(args, k) is not None for k in ("kp", "ki", "kd", "feedback"))


def apply(args, kwargs) -> None:
    """Validate the active options and put the gains/feedback into the simulate() keywords."""
    from ...core.traits import feedback_weights

    if getattr(args, "dir", None) or args.model not in active_models():
        if _requested(args):
            raise InputError(f"--kp/--ki/--kd/--feedback need a model with a PID (--model active or "
                             f"active_force_pid), got --model {args.model}")
        return
    for flag in ("kp", "ki", "kd"):
        v = getattr(args, flag)
        if v is not None and not v >= 0:
            raise ParameterError(f"--{flag} (PID gain {flag[0].upper()}{flag[1:]}) must be >= 0 and finite, got {v!r}")
        if v is not None:
            kwargs[flag[0].upper() + flag[1:]] = v
    if args.feedback is not None:
        kwargs.update(feedback_weights(args.feedback))


def report(result, out: dict) -> None:
    """Add the hydraulic cost of a PID-gear run to the JSON object ``out`` (key ``"hydraulics"``).

    Servo jack: :func:`~sim.active.hydraulics.hydraulic_cost` as a dict; force actuator (no
    hydraulics): ``None``.  Runs of other models are left unchanged.
    """
    from ...active.hydraulics import hydraulic_cost

    if not hasattr(result.params, "Kp"):
        return
    out["hydraulics"] = hydraulic_cost(result).to_dict() if "jack_flow" in result.outputs else None


if add_options not in _simulate.EXTENSIONS:
    _simulate.EXTENSIONS.append(add_options)
    _simulate.ARGUMENT_HOOKS.append(apply)
    _simulate.OUTPUT_HOOKS.append(report)
