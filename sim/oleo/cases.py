"""Certification landing cases of a gear (CS 25.473, 25.723; 14 CFR 25 alike): the energy-absorption set.

Each case is a drop test (:func:`sim.oleo.drop.drop_test`) of the gear at a sink speed with the
mass of a design weight and the wing lift λ·m·g (λ = 1, lift equal to weight, by default; the
regulations allow lift not greater than weight):

=================  ==========  ==================  ====================================
case               sink speed  mass per gear       regulation
=================  ==========  ==================  ====================================
limit landing      3.05 m/s    design landing      CS 25.473(a)(1), 25.723(a) (10 ft/s)
limit take-off     1.83 m/s    design take-off     CS 25.473(a)(2) (6 ft/s)
reserve energy     3.66 m/s    design landing      CS 25.723(b) (12 ft/s): may not fail
=================  ==========  ==================  ====================================

Declared limits (:class:`CaseLimits`): the load factor Ft,max/(m·g) with the case's mass at most
2.0 and a stroke margin to s_max of at least 5 % of s_max at the limit cases; at reserve energy
the strut must not bottom — a project criterion standing in for "the gear may not fail", which
only a structural analysis can show.  Every case also reports its free-drop rig equivalent: the
drop height h = v²/(2g) and the effective mass We = W·(h + (1 − L)·d)/(h + d) with L the lift
ratio and d the simulated maximum tyre + strut deflection (CS 25.723, AMC 25.723).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, check_finite
from .drag_cases import LandingSpeeds, run_spin_up_cases, static_drag_case
from .drop import drop_test, oleo_model
from .drop_result import DropResult

#: design take-off mass per gear [kg] when not given: assumed, the Fokker 50 ratio MTOW/MLW ≈ 20.8 t /
#: 19.95 t applied to the 8800 kg landing share (8800 × 20.8/19.95 ≈ 9175, rounded)
TAKEOFF_MASS = 9180.0
TAKEOFF_MASS_SOURCE = "assumed: the Fokker 50 ratio MTOW/MLW = 20.8 t / 19.95 t on the 8800 kg landing share"


@dataclass(frozen=True)
class LandingCase:
    """One landing case: a sink speed, the design weight it uses, and whether it is a limit case.

    Parameters
    ----------
    name : str
        Identifier (``"limit_landing"``).
    sink_speed : float
        Descent velocity at touchdown [m/s].
    weight : {"landing", "takeoff"}
        Which design mass per gear the case uses.
    kind : {"limit", "reserve"}
        Limit cases are checked for load factor and stroke margin, reserve cases for bottoming.
    regulation : str
        Where the case comes from, for the report.
    """

    name: str
    sink_speed: float
    weight: str
    kind: str
    regulation: str = ""

    def __post_init__(self):
        v = check_finite(f"case {self.name!r} sink_speed", self.sink_speed, "m/s")
        if not v > 0:
            raise InputError(f"case {self.name!r}: sink_speed must be > 0 m/s, got {v!r}")
        if self.weight not in ("landing", "takeoff"):
            raise InputError(f"case {self.name!r}: weight must be 'landing' or 'takeoff', got {self.weight!r}")
        if self.kind not in ("limit", "reserve"):
            raise InputError(f"case {self.name!r}: kind must be 'limit' or 'reserve', got {self.kind!r}")


#: the energy-absorption cases of CS 25.473 / 25.723 (14 CFR 25.473 / 25.723 alike)
CS25_CASES = (
    LandingCase("limit_landing", 3.05, "landing", "limit", "CS 25.473(a)(1), 25.723(a): 10 ft/s at design landing weight"),
    LandingCase("limit_takeoff", 1.83, "takeoff", "limit", "CS 25.473(a)(2): 6 ft/s at design take-off weight"),
    LandingCase("reserve_energy", 3.66, "landing", "reserve",
                "CS 25.723(b): 12 ft/s at design landing weight, the gear may not fail"),
)


@dataclass(frozen=True)
class CaseLimits:
    """Declared pass/fail limits of the landing cases.

    Parameters
    ----------
    max_load_factor : float
        Largest Ft,max/(m·g) at the limit cases [-] (default 2.0).
    min_stroke_margin : float
        Smallest s_max − max stroke at the limit cases, as a fraction of s_max (default 0.05).
    reserve_no_bottoming : bool
        Refuse bottoming at the reserve-energy case (default True: the project's stand-in for
        "the gear may not fail").
    """

    max_load_factor: float = 2.0
    min_stroke_margin: float = 0.05
    reserve_no_bottoming: bool = True

    def __post_init__(self):
        n = check_finite("max_load_factor", self.max_load_factor, "")
        if not n > 0:
            raise InputError(f"max_load_factor must be > 0, got {n!r}")
        f = check_finite("min_stroke_margin", self.min_stroke_margin, "")
        if not 0 <= f < 1:
            raise InputError(f"min_stroke_margin must be in [0, 1) (fraction of s_max), got {f!r}")


@dataclass(frozen=True)
class CaseResult:
    """One landing case run: its drop test, figures and verdict.

    Attributes
    ----------
    case : LandingCase
    mass : float
        Mass per gear [kg] the case used.
    lift_ratio : float
        λ [-].
    drop : DropResult
        The drop test (time series, energy balance, plots).
    checks : dict of str to (float, float, bool)
        ``name -> (value, limit, passed)``: ``load_factor`` and ``stroke_margin_m`` at a limit
        case, ``bottoming`` (1 if it bottomed, limit 0) at a reserve case.  A value is None when
        the drop test leaves it undefined (``drop.undefined()``); such a check fails.
    """

    case: LandingCase
    mass: float
    lift_ratio: float
    drop: DropResult
    checks: dict = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        """True when every check of the case passes and its drop test defines every figure.

        A case whose strut did not compress, or whose run ended before the maximum stroke
        (``drop.undefined()``), does not pass: its stroke margin and efficiency are undefined.
        """
        return self.drop.undefined() is None and all(ok for _, _, ok in self.checks.values())

    @property
    def load_factor(self) -> float:
        """Ft,max/(m·g) with the case's mass [-]."""
        return self.drop.peak_tyre_force / (self.mass * self.drop.params.g)

    @property
    def max_deflection(self) -> float:
        """Largest tyre + strut deflection d [m] over the run (the rig's d)."""
        o = self.drop.outputs
        return float(np.max(o["stroke"] + np.maximum(o["tyre_deflection"], 0.0)))

    def rig(self) -> dict[str, float | None]:
        """Free-drop rig equivalent: height h = v²/(2g) [m], effective mass We = W(h + (1 − L)d)/(h + d) [kg].

        The deflection d and We are None without a completed compression stroke (``drop.undefined()``).
        """
        g, v, L, d = self.drop.params.g, self.case.sink_speed, self.lift_ratio, self.max_deflection
        h = v * v / (2 * g)
        if self.drop.undefined():
            return {"drop_height_m": h, "effective_mass_kg": None, "deflection_m": None}
        return {"drop_height_m": h, "effective_mass_kg": self.mass * (h + (1 - L) * d) / (h + d),
                "deflection_m": d}

    def figures(self) -> dict:
        """Every figure of the case (JSON-ready, units in the key names)."""
        r, s_max = self.drop, self.drop.params.s_max
        why = r.undefined()
        margin = None if why else s_max - r.max_stroke
        return {"case": self.case.name, "kind": self.case.kind, "regulation": self.case.regulation,
                "sink_speed_m_s": self.case.sink_speed, "mass_kg": self.mass, "lift_ratio": self.lift_ratio,
                "peak_strut_force_n": r.peak_strut_force, "peak_tyre_force_n": r.peak_tyre_force,
                "load_factor": self.load_factor, "max_stroke_m": None if why else r.max_stroke,
                "stroke_margin_m": margin, "stroke_margin_percent": None if why else 100.0 * margin / s_max,
                "undefined": why, "bottomed_out": r.bottomed_out,
                "bottoming_time_s": r.bottoming_time, "strut_efficiency": r.strut_efficiency,
                "rebound_speed_m_s": r.rebound_speed, "liftoff_time_s": r.liftoff_time,
                "energy_balance_residual": r.energy.relative_residual, **self.rig(),
                "checks": {k: {"value": v, "limit": lim, "passed": ok} for k, (v, lim, ok) in self.checks.items()},
                "passed": self.passed}


@dataclass(frozen=True)
class LandingCases:
    """The landing cases of one gear (:func:`landing_cases`).

    Attributes
    ----------
    results : tuple of CaseResult
    limits : CaseLimits
    params : ParameterGroup
        The gear (its m1 is the design landing mass per gear).
    spin_up : tuple of SpinUpResult
        The spin-up and spring-back cases of a gear with drag loads (:mod:`sim.oleo.drag_cases`;
        loads for the structure, no pass/fail), empty otherwise.
    """

    results: tuple
    limits: CaseLimits
    params: object
    spin_up: tuple = ()

    @property
    def passed(self) -> bool:
        """True when every case passes."""
        return all(r.passed for r in self.results)

    def __getitem__(self, name: str) -> CaseResult:
        for r in self.results:
            if r.case.name == name:
                return r
        raise KeyError(f"no case {name!r}; cases: {', '.join(r.case.name for r in self.results)}")

    @property
    def worst_load_factor(self) -> float:
        """The largest load factor over every case [-]."""
        return max(r.load_factor for r in self.results)

    def to_dict(self) -> dict:
        """Every case's figures, the limits and the verdict (JSON-ready)."""
        lim = self.limits
        out = {"cases": [r.figures() for r in self.results], "passed": self.passed,
               "worst_load_factor": self.worst_load_factor,
               "limits": {"max_load_factor": lim.max_load_factor, "min_stroke_margin_fraction": lim.min_stroke_margin,
                          "reserve_no_bottoming": lim.reserve_no_bottoming,
                          "reserve_criterion": "project criterion standing in for 'the gear may not fail'"}}
        if self.spin_up:
            out["spin_up_cases"] = [r.figures() for r in self.spin_up]
            out["static_drag_case"] = self.static_drag_case()
        return out

    def to_pandas(self, kind: str = "cases"):
        """A pandas table (the extra ``landing-gear[pandas]``; docs/guide/interop.md), ``attrs["units"]`` name → unit.

        ``kind``: ``"cases"`` one row per energy case (index ``case``, the columns of
        :meth:`CaseResult.figures` less the checks); ``"checks"`` one row per (case, check): ``value``,
        ``limit``, ``passed``, ``unit``; ``"spin_up"`` one row per spin-up case of a gear with drag
        loads (:meth:`SpinUpResult.figures`); ``"combinations"`` their drag/vertical combinations and
        the static case of CS 25.479(d)(1) (case ``static``).
        """
        from ..io import frames

        kind = frames.check_kind(kind, ("cases", "checks", "spin_up", "combinations"))
        if kind == "cases":
            return frames.record_frame([{k: v for k, v in r.figures().items() if k != "checks"} for r in self.results],
                                       index="case", units={"undefined": ""})
        if kind == "checks":
            rows = [{"case": r.case.name, "check": k, "value": v, "limit": lim, "passed": ok, "unit": frames.suffix_unit(k)}
                    for r in self.results for k, (v, lim, ok) in r.checks.items()]
            return frames.record_frame(rows, index="case", units=dict.fromkeys(("check", "value", "limit", "unit"), "")) \
                .set_index("check", append=True)
        if not self.spin_up:
            raise InputError("no spin-up cases: the gear has no drag loads (a model such as 'nonlinear_drag' has)")
        if kind == "spin_up":
            return frames.record_frame([{k: v for k, v in r.figures().items() if k not in ("combinations", "phase_events")}
                                        for r in self.spin_up], index="case")
        rows = [{"case": r.case.name, "forward_speed_m_s": r.case.forward_speed, **c} for r in self.spin_up
                for c in r.combinations()]
        return frames.record_frame([*rows, {"case": "static", **self.static_drag_case()}], index="case",
                                   units={"condition": ""}).set_index("condition", append=True)

    def static_drag_case(self) -> dict:
        """CS 25.479(d)(1) on the largest vertical (tyre) load of the limit cases: drag 25 % of it."""
        return static_drag_case(max(r.drop.peak_tyre_force for r in self.results if r.case.kind == "limit"))

    def plot(self, *, fig=None):
        """Force–stroke loops of every case as a matplotlib Figure."""
        import matplotlib.pyplot as plt

        fig = fig or plt.figure(figsize=(8, 5))
        ax = fig.subplots()
        for r in self.results:
            o = r.drop.outputs
            ax.plot(o["stroke"] * 1e3, o["strut_force"] / 1e3,
                    label=f"{r.case.name}: {r.case.sink_speed:g} m/s, {r.mass:g} kg "
                          f"({'pass' if r.passed else 'FAIL'})")
        ax.axvline(self.params.s_max * 1e3, color="k", lw=0.8, ls=":", label="s_max")
        ax.set(xlabel="stroke s [mm]", ylabel="strut force Fs [kN]", title="Landing cases: force-stroke loops")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        return fig


def case_checks(case: LandingCase, drop: DropResult, mass: float, limits: CaseLimits) -> dict:
    """The checks of ``case`` on its drop test: ``name -> (value, limit, passed)``.

    Parameters
    ----------
    case : LandingCase
    drop : DropResult
    mass : float
        Mass per gear of the case [kg].
    limits : CaseLimits

    Returns
    -------
    dict
    """
    s_max = drop.params.s_max
    if case.kind == "limit":
        lf = drop.peak_tyre_force / (mass * drop.params.g)
        margin = None if drop.undefined() else s_max - drop.max_stroke   # no compression stroke: no margin
        need = limits.min_stroke_margin * s_max
        return {"load_factor": (lf, limits.max_load_factor, lf <= limits.max_load_factor),
                "stroke_margin_m": (margin, need, margin is not None and margin >= need)}
    if not limits.reserve_no_bottoming:
        return {}
    return {"bottoming": (float(drop.bottomed_out), 0.0, not drop.bottomed_out)}


def case_masses(params, landing_mass, takeoff_mass) -> dict[str, float]:
    """Design masses per gear by weight name, validated.

    Parameters
    ----------
    params : ParameterGroup
        The gear (its m1 is the default landing mass).
    landing_mass, takeoff_mass : float or None
        [kg]; None: the gear's m1, :data:`TAKEOFF_MASS`.

    Returns
    -------
    dict
        ``{"landing": kg, "takeoff": kg}``.
    """
    out = {"landing": params.m1 if landing_mass is None else landing_mass,
           "takeoff": TAKEOFF_MASS if takeoff_mass is None else takeoff_mass}
    for k, v in out.items():
        v = check_finite(f"{k}_mass", v, "kg")
        if not v > 0:
            raise InputError(f"{k}_mass must be > 0 kg, got {v!r}")
        out[k] = v
    return out


def landing_cases(model="nonlinear", params=None, *, cases=CS25_CASES, landing_mass: float | None = None,
                  takeoff_mass: float | None = None, lift_ratio: float = 1.0, limits: CaseLimits | None = None,
                  speeds: LandingSpeeds | None = None, t_end: float = 1.5, dt: float = 1e-3,
                  **overrides) -> LandingCases:
    """Run the certification landing cases of a gear and check them against declared limits.

    Parameters
    ----------
    model : str or Model
        An oleo-pneumatic quarter gear (default ``"nonlinear"``).
    params : ParameterGroup, optional
        The gear (default the model's; ``m1`` is replaced by each case's mass).
    cases : sequence of LandingCase
        Default :data:`CS25_CASES` (limit landing, limit take-off, reserve energy).
    landing_mass, takeoff_mass : float, optional
        Design masses per gear [kg]; default the gear's m1 (8800 kg) and :data:`TAKEOFF_MASS`
        (9180 kg, :data:`TAKEOFF_MASS_SOURCE`).
    lift_ratio : float
        Wing lift / weight λ in [0, 1] (default 1: lift equal to weight, the most the rules allow).
    limits : CaseLimits, optional
        Pass/fail limits (default :class:`CaseLimits`: load factor 2.0, stroke margin 5 %, no
        bottoming at reserve energy).
    speeds : LandingSpeeds, optional
        VL1 and VL2 of the spin-up cases (:mod:`sim.oleo.drag_cases`), which a gear with drag loads
        (``"nonlinear_drag"``) runs beside the energy cases; default VL1 = its ``V_fwd``.  A gear
        without drag loads refuses them.
    t_end, dt : float
        Run length [s] and output interval [s] of each drop test (peaks are located between
        output points whatever ``dt``).
    **overrides : float
        Gear parameter overrides.

    Returns
    -------
    LandingCases

    Raises
    ------
    InputError
        Bad masses, lift ratio, limits or cases.

    Examples
    --------
    >>> r = landing_cases()
    >>> [c.case.name for c in r.results], r.passed
    (['limit_landing', 'limit_takeoff', 'reserve_energy'], True)
    """
    m = oleo_model(model)
    base = m.params(params, **overrides)
    lam = check_finite("lift_ratio", lift_ratio, "")
    if not 0 <= lam <= 1:
        raise InputError(f"lift_ratio must be in [0, 1] (lift not greater than weight), got {lam!r}")
    limits = CaseLimits() if limits is None else limits
    if not isinstance(limits, CaseLimits):
        raise InputError(f"limits must be a CaseLimits, got {type(limits).__name__}")
    cases = tuple(cases)
    if not cases or not all(isinstance(c, LandingCase) for c in cases):
        raise InputError("cases must be a non-empty sequence of LandingCase")
    if len({c.name for c in cases}) != len(cases):
        raise InputError(f"case names must be unique, got {[c.name for c in cases]}")
    masses = case_masses(base, landing_mass, takeoff_mass)
    results = []
    for c in cases:
        mass = masses[c.weight]
        r = drop_test(m, base.replace(m1=mass), sink_speed=c.sink_speed, lift_ratio=lam, t_end=t_end, dt=dt)
        results.append(CaseResult(c, mass, lam, r, case_checks(c, r, mass, limits)))
    spin = ()
    if m.module.EXTRA.get("drag") or speeds is not None:
        spin = run_spin_up_cases(m, base, masses["landing"], lam, speeds, t_end, dt)
    return LandingCases(tuple(results), limits, base.replace(m1=masses["landing"]), spin)
