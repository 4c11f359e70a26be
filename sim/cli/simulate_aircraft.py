"""Multi-gear aircraft options of `landing-gear simulate` (registered via its hooks).

For ``--model pitch|full`` (any model whose parameters are an aircraft set) the runway built by
the other options (bump, ``--runway-class``, ``--profile``) is the profile under the foremost
gear; every gear gets it delayed by (x_front − x_gear) / ``--speed``.  ``--tracks independent``
gives the left and right tracks independent seeded realisations of a random runway.
"""

from __future__ import annotations

from ..errors import InputError
from . import simulate as _simulate
from .common import parse_overrides, resolve_model


def add_options(parser) -> None:
    """Add ``--tracks`` to the simulate parser."""
    g = parser.add_argument_group("multi-gear aircraft (--model pitch|full)")
    g.add_argument("--tracks", choices=["same", "independent"], default=None,
                   help="left/right runway tracks: the same profile (default) or independent seeded "
                        "realisations (needs --runway-class)")


def apply(args, kwargs) -> None:
    """Replace ``kwargs["runway"]`` by the per-gear mapping for aircraft models."""
    from ..aircraft import gear_runways

    model = resolve_model(args)
    if model.kind != "aircraft":
        if args.tracks is not None:
            raise InputError(f"--tracks applies to multi-gear aircraft models (pitch, full), not {args.model!r}")
        return
    params = model.params(**parse_overrides(args.overrides))
    kwargs["runway"] = gear_runways(params, kwargs["runway"], speed=args.speed, tracks=args.tracks or "same")


if add_options not in _simulate.EXTENSIONS:
    _simulate.EXTENSIONS.append(add_options)
    _simulate.ARGUMENT_HOOKS.append(apply)
