"""Multi-gear aircraft options of `landing-gear simulate` (registered via its hooks).

For ``--model pitch|full`` (any model whose parameters are an aircraft set) the runway built by
the other options (bump, ``--runway-class``, ``--profile``) is the profile under the foremost
gear; every gear gets it delayed by (x_front − x_gear) / ``--speed``.  ``--tracks independent``
gives the left and right tracks independent seeded realisations of a random runway.
"""

from __future__ import annotations

from ...errors import InputError
from .. import simulate as _simulate
from ..common import parse_overrides, resolve_model


def add_options(parser) -> None:
    """Add ``--tracks`` to the simulate parser."""
    g = parser.add_argument_group("multi-gear aircraft (--model pitch|full)")
    g.add_argument("--tracks", choices=["same", "independent"], default=None,
                   help="left/right runway tracks: the same profile (default) or independent seeded "
                        "realisations (needs --runway-class)")


def apply(args, kwargs) -> None:
    """Replace ``kwargs["runway"]`` by the per-gear mapping for aircraft models."""
    from ...aircraft import gear_runways

    model = resolve_model(args)
    if model.kind != "aircraft":
        if args.tracks is not None:
            raise InputError(f"--tracks applies to multi-gear aircraft models (pitch, full), not {args.model!r}")
        return
    params = model.params(**parse_overrides(args.overrides))
    kwargs["runway"] = gear_runways(params, kwargs["runway"], speed=args.speed, tracks=args.tracks or "same")


def _figures(result) -> dict | None:
    if result.model.kind != "aircraft":
        return None
    from ...aircraft.response import aircraft_figures

    return aircraft_figures(result)


def report(result, out: dict) -> None:
    """Add the aircraft's own figures to the JSON object (key ``"aircraft"``); quarter runs unchanged."""
    figures = _figures(result)
    if figures is not None:
        out["aircraft"] = figures


def sections(result) -> list:
    """The aircraft's figures as a text table (none for other models)."""
    figures = _figures(result)
    if figures is None:
        return []
    unit = {"_m": "m", "_m_s2": "m/s^2", "_rad": "rad", "_rad_s2": "rad/s^2", "_n": "N"}
    rows = [(k, v, next((u for suffix, u in sorted(unit.items(), key=lambda kv: -len(kv[0])) if k.endswith(suffix)), ""))
            for k, v in figures.items()]
    return [("aircraft: CG, attitude, fuselage stations (ISO 2631 Wk-weighted RMS), gear loads and strokes", rows)]


if add_options not in _simulate.EXTENSIONS:
    _simulate.EXTENSIONS.append(add_options)
    _simulate.ARGUMENT_HOOKS.append(apply)
    _simulate.OUTPUT_HOOKS.append(report)
    _simulate.TEXT_HOOKS.append(sections)
