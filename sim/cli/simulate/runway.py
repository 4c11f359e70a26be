"""Random-runway and measured-profile options of `landing-gear simulate` (registered via its hooks).

``--runway-class C --seed S`` replaces the bump by an ISO 8608 random runway covering the run
(seeded by S); ``--profile FILE.csv`` by a measured (distance, elevation) profile.  Both use
``--speed``; a profile shorter than the run is an error.
"""

from __future__ import annotations

from ...errors import InputError
from .. import simulate as _simulate


def add_options(parser) -> None:
    """Add ``--runway-class``, ``--seed`` and ``--profile`` to the simulate parser."""
    g = parser.add_argument_group("random runway / measured profile (instead of the bump)")
    g.add_argument("--runway-class", metavar="C", help="ISO 8608 random runway of class A-H")
    g.add_argument("--seed", type=int, help="seed of the random runway (default 0)")
    g.add_argument("--profile", metavar="FILE.csv", help="measured profile: CSV of distance [m], elevation [m]")


def apply(args, kwargs) -> None:
    """Replace ``kwargs["runway"]`` according to the options."""
    from ...runway import MeasuredProfile, RandomRunway

    if args.runway_class and args.profile:
        raise InputError("give either --runway-class or --profile, not both")
    if args.seed is not None and not args.runway_class:
        raise InputError("--seed selects a random runway realisation; it needs --runway-class")
    bump = [f"--{k.replace('_', '-')}" for k in ("bump_height", "bump_length", "bump_start")
            if getattr(args, k) is not None]
    if bump and (args.runway_class or args.profile):
        other = "--runway-class" if args.runway_class else "--profile"
        raise InputError(f"{' '.join(bump)} and {other} both set the runway; give one of them")
    if args.runway_class:
        runway = RandomRunway(args.runway_class, args.speed, duration=args.t_end,
                              seed=0 if args.seed is None else args.seed)
    elif args.profile:
        runway = MeasuredProfile.from_csv(args.profile, speed=args.speed)
    else:
        return
    runway.check_covers(args.t_end)
    kwargs["runway"] = runway


if add_options not in _simulate.EXTENSIONS:
    _simulate.EXTENSIONS.append(add_options)
    _simulate.ARGUMENT_HOOKS.append(apply)
