"""pandas tables of an optimisation result (:meth:`OptimisationResult.to_pandas`), on :mod:`sim.io.frames`.

The names and units follow :mod:`sim.io.frames` (docs/guide/interop.md): the result's own names,
``attrs["units"]`` name → unit, long tables with a ``unit`` column.  The units of the optimised
values and of the per-output figures (``peak_stroke``, ``command_limit[control_raw]``) are the
model's (``result.units``), the objective's :data:`~sim.active.options.OBJECTIVE_UNITS`.
"""

from __future__ import annotations

import math

from ..errors import InputError
from ..io import frames
from .options import OBJECTIVE_UNITS

#: the table kinds of :func:`optimisation_frame`
KINDS = ("gains", "figures", "design", "loop", "poles", "conditions")
#: loop figures that are infinite where the JSON form has None (no crossing: :class:`~sim.active.loop.LoopFigures`)
INFINITE_MARGINS = ("gain_margin", "gain_margin_db", "phase_margin_deg", "delay_margin_s")


def _unit(result, name: str, value=0.0) -> str:
    """The unit of ``name``: the objective's, a model name's (also as ``peak_<name>`` or ``...[<name>]``), its suffix's."""
    if name == "objective" or name.startswith("objective_"):
        return OBJECTIVE_UNITS.get(result.objective_name, "")
    base, _, sub = name.partition("[")
    own = frames.suffix_unit(name, value)
    if own not in ("1", ""):
        return own
    for candidate in (sub.rstrip("]"), base.removeprefix("peak_")):
        if candidate in result.units:
            return result.units[candidate]
    return own


def _units(result, rows: dict) -> dict:
    return {k: _unit(result, k, v) for k, v in frames.flatten(rows).items()}


def _need(result, part: str):
    if not result.loop:
        raise InputError(f"this result has no {part}: they are the gain tuning's (optimise_pid), computed for a converged "
                         "solve; optimise_damping has none")
    return result.loop


def optimisation_frame(result, kind: str = "gains"):
    """A pandas table of an :class:`~sim.active.result.OptimisationResult`.

    Parameters
    ----------
    result : OptimisationResult
    kind : {"gains", "figures", "design", "loop", "poles", "conditions"}
        ``"gains"``: the optimised values (index ``parameter``) with ``value``, ``unit`` and their
        ``start``; ``"figures"``: the objective, its references (``objective_zn``, ...), the
        constraints and the solver's ``status``, ``success``, ``iterations``, ``wall_time_s``;
        ``"design"``: the nominal run's design figures (settling, comfort, stroke, hydraulic cost);
        ``"loop"``: one row per loop broken at a command (index ``gear``, ``quarter`` for the
        quarter gear): margins and crossover frequencies, a margin without a crossing ``inf``;
        ``"poles"``: the closed-loop poles (index ``pole``); ``"conditions"``: one row per tuning
        condition (index ``condition``).

    Returns
    -------
    pandas.DataFrame
        ``attrs["units"]``: name → unit.

    Raises
    ------
    InputError
        An unknown kind, or a kind the result lacks (the loop tables of a damping result).
    """
    kind = frames.check_kind(kind, KINDS)
    if kind == "gains":
        units = {k: result.units.get(k, "-") for k in result.values}
        return frames.quantity_frame(result.values, index="parameter", units=units, columns={"start": result.start})
    if kind == "figures":
        rows = {"objective": result.objective, **{f"objective_{k}": v for k, v in result.objective_reference.items()},
                **result.constraints, "status": result.status, "success": result.success,
                "iterations": result.iterations, "wall_time_s": result.wall_time_s}
        return frames.quantity_frame(rows, units=_units(result, rows))
    if kind == "conditions":
        if not result.conditions:
            raise InputError("this result has no tuning conditions (optimise_damping, or optimise_pid before them)")
        rows = [{"condition": name, **figs} for name, figs in result.conditions.items()]
        return frames.record_frame(rows, index="condition", units=_units(result, rows[0]))
    loop = _need(result, f"{kind} figures")
    if kind == "design":
        rows = {k: v for k, v in loop.items() if k != "loop"}
        return frames.quantity_frame(rows, units=_units(result, rows))
    if kind == "poles":
        rows = [{"pole": i, **p} for i, p in enumerate(loop["loop"]["poles"]["poles"])]
        return frames.record_frame(rows, index="pole", units={"dominant_state": ""})
    rows = [{**lp, "gear": lp["gear"] or "quarter",
             **{k: math.inf if lp[k] is None else lp[k] for k in INFINITE_MARGINS}} for lp in loop["loop"]["loops"]]
    return frames.record_frame(rows, index="gear", units={"stable": ""})
