"""Loop figures of PID-controlled gears: margins at the command, sensitivity peak, closed-loop poles.

Each gear's loop is broken at its PID command (spool travel [m] of a servo jack, force [N] of a
force actuator), the other gears' loops staying closed.  No model has the command as an input, so
the loop is extracted from the linearised closed loop at rest: the PID output enters only through
the command, so A(K) is affine in the gear's gains and ΔA = A(K) − A0 = b cᵀ is rank one, with
A0 = A(this gear's Kp = Ki = Kd = 0) (checked: σ₂/σ₁ ≤ :data:`RANK_TOLERANCE`, else
:class:`~sim.errors.LoopStructureError`); b is the command column (actuator row xv or Fa only),
cᵀ the PID row.  x' = A0 x + b u with u = cᵀ x closing it gives, in the negative-feedback convention,

    L(s) = −cᵀ (sI − A0)⁻¹ b,        det(sI − A0 − b cᵀ) = det(sI − A0) (1 + L(s)),

independent of the split of ΔA.  A0 has exact zero eigenvalues (the jack's d' = Q/Aj, the PID
integral xi), so L is evaluated at ω > 0 only.

Margins: python-control's ``stability_margins`` roots polynomials in ω (ill-conditioned for the
16-state aircraft loop) or interpolates a response; here L(jω) is evaluated exactly (a complex solve
per ω) on a log grid from 1/100 of the slowest to 100 × the fastest nonzero pole of A0 and A(K), and
each sign change of Im L with Re L < 0 (phase crossover) or of log|L| (gain crossover) is refined by
Brent's method.  Reported: the GM of smallest |log GM|, the PM of smallest |PM| (python-control's
choice); Ms = max |S(jω)|, S = 1/(1 + L) = 1 + cᵀ (jωI − A(K))⁻¹ b (finite at ω → 0), grid maximum
refined by a golden-section search in log ω; delay margin min PM (in [0°, 360°)) / ω_gc.  Poles: eigenvalues
of A(K), labelled by the state of largest participation factor |v_k w_k| (unit-independent).

Examples
--------
>>> from sim.active.ziegler_nichols import ziegler_nichols
>>> zn = ziegler_nichols("active", "body_displacement", confirm=False)
>>> res = loop_figures("active", Kp=zn.kp, Ki=zn.ki, Kd=zn.kd)
>>> res.loops[0].gear is None, res.loops[0].gain_margin > 1, res.poles.min_damping > 0
(True, True, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import GeneratedCodeError, InputError, LoopStructureError
from ..core.model import Model, as_model, bundled_models, check_kind
from ..numerics.scalar import brent_root, golden_max

#: largest σ₂/σ₁ of ΔA accepted as rank one [-] (the bundled models give exactly 0)
RANK_TOLERANCE = 1e-12
#: frequency-grid density [points per decade]: spacing 0.58 % in ω resolves peaks of ζ ≳ 0.003
POINTS_PER_DECADE = 400
#: the grid extends this factor below the slowest and above the fastest nonzero pole [-]
GRID_EXTENSION = 100.0


def _pid_loops(m: Model) -> tuple[Model, dict]:
    """(Model, gear name or None → its (Kp, Ki, Kd) parameter names); InputError without a PID block."""
    if m.kind == "aircraft":
        gears = _pid_gears(m)
        if not gears:
            raise InputError(f"model {m.alias!r} has no gear with a PID controller; expected an aircraft with PID "
                             f"gears ({', '.join(_pid_aircraft())}) or a quarter gear with a PID block")
        loops = {g: (f"Kp_{g}", f"Ki_{g}", f"Kd_{g}") for g in gears}
    else:
        m = check_kind(m, lambda kind, traits: kind == "quarter" and "pid" in traits,
                       "a quarter gear with a PID controller",
                       f"(or an aircraft with PID gears: {', '.join(_pid_aircraft())})")
        loops = {None: ("Kp", "Ki", "Kd")}
    missing = [n for gains in loops.values() for n in gains if n not in m.parameter_names]
    if missing:
        raise GeneratedCodeError(f"model {m.alias!r} declares PID control without the gain parameters {missing}")
    return m, loops


def _pid_gears(m: Model) -> list[str]:
    return [g["name"] for g in m.module.EXTRA["aircraft"]["gears"] if g.get("controller") == "pid"]


def _pid_aircraft() -> list[str]:
    """The bundled aircraft with PID gears, for a message (a registry look-up, not the caller's model)."""
    return [m.alias for m in bundled_models(lambda kind, traits: kind == "aircraft") if _pid_gears(m)]


@dataclass(frozen=True, eq=False)
class BrokenLoop:
    """One gear's loop broken at its command: x' = A0 x + b u, u = cᵀ x closes it.

    Attributes
    ----------
    gear : str or None
    A0 : numpy.ndarray, shape (n, n)
        Linearised closed loop with this gear's gains zeroed [1/s].
    b, c : numpy.ndarray, shape (n,)
        Command column [state unit / (s · command unit)] and PID row [command unit / state unit].
    state_names : tuple of str
    rank_ratio : float
        σ₂/σ₁ of ΔA = b cᵀ [-].
    """

    gear: str | None
    A0: np.ndarray
    b: np.ndarray
    c: np.ndarray
    state_names: tuple
    rank_ratio: float

    @property
    def closed(self) -> np.ndarray:
        """A(K) = A0 + b cᵀ [1/s], shape (n, n)."""
        return self.A0 + np.outer(self.b, self.c)

    @property
    def command_state(self) -> str:
        """The state whose equation the command drives (largest |b| entry): ``xv``/``Fa`` (+ ``_<gear>``)."""
        return self.state_names[int(np.argmax(np.abs(self.b)))]

    def _resolvent(self, A, omega) -> np.ndarray:  # cᵀ (jωI − A)⁻¹ b, shape (N,)
        w = np.atleast_1d(np.asarray(omega, float))
        n, out = A.shape[0], np.empty(w.shape, complex)
        for k in range(0, w.size, 20000):  # chunks bound the (N, n, n) stack to ~80 MB at n = 16
            M = 1j * w[k:k + 20000, None, None] * np.eye(n) - A
            out[k:k + 20000] = np.linalg.solve(M, np.broadcast_to(self.b, (len(M), n))[..., None])[..., 0] @ self.c
        return out

    def transfer(self, omega) -> np.ndarray:
        """L(jω) = −cᵀ (jωI − A0)⁻¹ b [-] at ω > 0 [rad/s], shape like ``omega`` (1-d)."""
        return -self._resolvent(self.A0, omega)

    def sensitivity(self, omega) -> np.ndarray:
        """S(jω) = 1/(1 + L(jω)) = 1 + cᵀ (jωI − A(K))⁻¹ b [-] at ω ≥ 0 [rad/s]."""
        return 1.0 + self._resolvent(self.closed, omega)

    def to_control(self):
        """L as a python-control ``StateSpace`` (A0, b, −cᵀ, 0), states named."""
        import control

        return control.ss(self.A0, self.b[:, None], -self.c[None, :], 0.0, states=list(self.state_names),
                          inputs=["command"], outputs=["loop_return"], name=f"L_{self.gear or 'quarter'}")


def broken_loop(model, params=None, gear: str | None = None, **overrides) -> BrokenLoop:
    """Break one gear's PID loop at its command (see the module docstring).

    Parameters
    ----------
    model, params, **overrides
        As in :func:`loop_figures`.
    gear : str, optional
        Gear name (aircraft); None: the quarter gear's loop.

    Returns
    -------
    BrokenLoop

    Raises
    ------
    InputError, LoopStructureError
        As :func:`loop_figures`, or an unknown gear.
    """
    m, loops = _pid_loops(as_model(model))  # a user's entry point: a name is resolved once, here
    if gear not in loops:
        raise InputError(f"model {m.alias!r} has no PID loop for gear {gear!r}; expected one of {list(loops)}")
    return _break(m, m.parameter_vector(m.params(params, **overrides)), gear, loops[gear])


def _state_matrix(m: Model, p: np.ndarray) -> np.ndarray:  # A at rest (x = 0, u = 0) [1/s], shape (n, n)
    return np.array(m.jacobians(np.zeros(len(m.state_names)), np.zeros(len(m.input_names)), p)[0])


def _break(m: Model, p: np.ndarray, gear, gains) -> BrokenLoop:
    idx = [m.parameter_names.index(n) for n in gains]
    if not np.any(p[idx]):
        raise InputError(f"gear {gear or 'quarter'}: {' = '.join(gains)} = 0, its loop is open and there is no "
                         "loop to break; set its gains (e.g. the Ziegler–Nichols gains)")
    p0 = p.copy()
    p0[idx] = 0.0
    A, A0 = _state_matrix(m, p), _state_matrix(m, p0)
    U, s, Vt = np.linalg.svd(A - A0)
    ratio = float(s[1] / s[0])
    if not ratio <= RANK_TOLERANCE:
        raise LoopStructureError(f"the gains {', '.join(gains)} of model {m.alias!r} do not enter through a single "
                                 f"command: ΔA has σ2/σ1 = {ratio:.3g}, expected <= {RANK_TOLERANCE:g} (rank one)")
    return BrokenLoop(gear, A0, U[:, 0] * math.sqrt(s[0]), Vt[0] * math.sqrt(s[0]), m.state_names, ratio)


def _num(v):
    """JSON value of a float: None for ±inf and nan (no crossing: infinite margin, undefined frequency)."""
    return float(v) if np.isfinite(v) else None


@dataclass(frozen=True)
class LoopFigures:
    """Margins of one loop broken at the command; ``inf`` margins and ``nan`` frequencies: no crossing.

    Attributes
    ----------
    gear : str or None
        None for the quarter gear.
    gain_margin, gain_margin_db, phase_crossover_rad_s : float
        GM = 1/|L(jω_pc)| [-] (the crossing of smallest |log GM|), 20 log10 GM [dB] and ω_pc [rad/s];
        inf, inf and nan if the phase never crosses −180°.
    phase_margin_deg, gain_crossover_rad_s : float
        PM = ∠L(jω_gc) + 180° in [−180°, 180°) [deg] (smallest |PM|) and ω_gc [rad/s]; inf and nan if |L|
        never crosses 1.
    sensitivity_peak, sensitivity_peak_rad_s : float
        Ms = max_ω |1/(1 + L(jω))| [-] and its ω [rad/s].
    delay_margin_s : float
        Smallest destabilising pure delay [s]; 0 for an unstable closed loop, inf without a gain crossover.
    stable : bool
        Every closed-loop eigenvalue has Re < 0.
    gain_margins, phase_crossovers_rad_s, phase_margins_deg, gain_crossovers_rad_s : tuple of float
        Every crossing found, by increasing frequency.
    """

    gear: str | None
    gain_margin: float
    gain_margin_db: float
    phase_crossover_rad_s: float
    phase_margin_deg: float
    gain_crossover_rad_s: float
    sensitivity_peak: float
    sensitivity_peak_rad_s: float
    delay_margin_s: float
    stable: bool
    gain_margins: tuple = ()
    phase_crossovers_rad_s: tuple = ()
    phase_margins_deg: tuple = ()
    gain_crossovers_rad_s: tuple = ()

    def to_dict(self) -> dict:
        """JSON-ready dict; infinite margins and undefined frequencies are None."""
        return {k: (v if isinstance(v, (str, bool)) or v is None else
                    [_num(x) for x in v] if isinstance(v, tuple) else _num(v)) for k, v in self.__dict__.items()}

    def summary(self) -> str:
        """One line: GM, PM, Ms and delay margin with their frequencies."""
        gm = "GM inf (phase never crosses -180 deg)" if not np.isfinite(self.gain_margin) else \
            f"GM {self.gain_margin:.4g} ({self.gain_margin_db:.3g} dB) at {self.phase_crossover_rad_s:.4g} rad/s"
        pm = "PM inf (|L| never crosses 1)" if not np.isfinite(self.phase_margin_deg) else \
            f"PM {self.phase_margin_deg:.4g} deg at {self.gain_crossover_rad_s:.4g} rad/s"
        return (f"{'gear ' + self.gear if self.gear else 'quarter gear'}: {gm}, {pm}, Ms {self.sensitivity_peak:.4g} at "
                f"{self.sensitivity_peak_rad_s:.4g} rad/s, delay margin {self.delay_margin_s:.4g} s"
                + ("" if self.stable else " (closed loop UNSTABLE)"))


def _grid(*mats) -> np.ndarray:
    mag = np.abs(np.concatenate([np.linalg.eigvals(a) for a in mats]))
    nz = mag[mag > 1e-9 * mag.max()]  # |λ| below 1e-9 of the fastest: the exact integrators of A0
    lo, hi = nz.min() / GRID_EXTENSION, nz.max() * GRID_EXTENSION
    return np.logspace(np.log10(lo), np.log10(hi), int(np.ceil(np.log10(hi / lo) * POINTS_PER_DECADE)) + 1)


def _crossings(f, w, values) -> list[float]:
    """Brent-refined roots of the real function f(ω) in every grid cell where ``values`` change sign."""
    cells = np.flatnonzero(np.signbit(values[:-1]) != np.signbit(values[1:]))
    return [float(brent_root(f, w[i], w[i + 1], xtol=1e-15 * w[i], rtol=4 * np.finfo(float).eps)) for i in cells]


def figures_of(loop: BrokenLoop) -> LoopFigures:
    """Margins, crossovers, Ms and delay margin of a broken loop (method: the module docstring).

    Parameters
    ----------
    loop : BrokenLoop

    Returns
    -------
    LoopFigures
    """
    Acl = loop.closed
    w = _grid(loop.A0, Acl)
    L = loop.transfer(w)
    one = lambda x: loop.transfer(x)[0]  # noqa: E731
    wpc = [x for x in _crossings(lambda x: one(x).imag, w, L.imag) if one(x).real < 0]
    wgc = _crossings(lambda x: math.log(abs(one(x))), w, np.log(np.abs(L)))
    gms = [float(1.0 / abs(one(x))) for x in wpc]
    pms = [float(np.remainder(np.angle(one(x), deg=True), 360.0) - 180.0) for x in wgc]
    stable = bool(np.linalg.eigvals(Acl).real.max() < 0)
    gm, pc = min(zip(gms, wpc), key=lambda v: abs(math.log(v[0]))) if gms else (math.inf, math.nan)
    pm, gc = min(zip(pms, wgc), key=lambda v: abs(v[0])) if pms else (math.inf, math.nan)
    S = np.abs(loop.sensitivity(w))
    i = int(np.argmax(S))
    lo, hi = math.log(w[max(i - 1, 0)]), math.log(w[min(i + 1, w.size - 1)])
    t = golden_max(lambda t: abs(loop.sensitivity(math.exp(t))[0]), lo, hi, xatol=1e-12)
    peak = abs(loop.sensitivity(math.exp(t))[0])
    ms, wms = (peak, math.exp(t)) if peak > S[i] else (S[i], w[i])
    delays = [math.radians(np.remainder(pm, 360.0)) / x for pm, x in zip(pms, wgc)]
    dm = (min(delays) if delays else math.inf) if stable else 0.0
    return LoopFigures(loop.gear, gm, 20 * math.log10(gm), pc, pm, gc, float(ms), float(wms), dm, stable,
                       tuple(gms), tuple(wpc), tuple(pms), tuple(wgc))


@dataclass(frozen=True, eq=False)
class ClosedLoopPoles:
    """Closed-loop poles, one per conjugate pair (Im λ ≥ 0), sorted by natural frequency.

    Attributes
    ----------
    eigenvalues : numpy.ndarray of complex, shape (m,)
        λ [1/s].
    damping_ratio, natural_frequency_rad_s : numpy.ndarray, shape (m,)
        ζ = −Re λ/|λ| [-] (±1 for real poles, nan at λ = 0) and ωn = |λ| [rad/s].
    dominant_state : tuple of str, length m
        State with the largest participation factor in the pole.
    """

    eigenvalues: np.ndarray
    damping_ratio: np.ndarray
    natural_frequency_rad_s: np.ndarray
    dominant_state: tuple

    @classmethod
    def of(cls, A, state_names) -> "ClosedLoopPoles":
        """The poles of the state matrix ``A`` (n, n) [1/s] with states ``state_names``."""
        lam, V = np.linalg.eig(np.asarray(A, float))
        part = np.abs(V * np.linalg.inv(V).T)  # participation factor of state k in pole i: |V[k, i] W[i, k]|
        keep = np.flatnonzero(lam.imag >= 0)
        keep = keep[np.argsort(np.abs(lam[keep]), kind="stable")]
        wn = np.abs(lam[keep])
        with np.errstate(invalid="ignore", divide="ignore"):
            zeta = np.where(wn > 0, -lam[keep].real / wn, np.nan)
        return cls(lam[keep], zeta, wn, tuple(state_names[int(np.argmax(part[:, i]))] for i in keep))

    @property
    def min_damping(self) -> float:
        """Smallest ζ over the poles [-] (poles at the origin ignored)."""
        return float(np.nanmin(self.damping_ratio))

    def rows(self) -> list[dict]:
        """One dict per pole: real [1/s], imag [rad/s], damping_ratio, natural_frequency_rad_s, dominant_state."""
        return [{"real_1_s": float(v.real), "imag_rad_s": float(v.imag), "damping_ratio": _num(z),
                 "natural_frequency_rad_s": float(w), "dominant_state": s} for v, z, w, s in
                zip(self.eigenvalues, self.damping_ratio, self.natural_frequency_rad_s, self.dominant_state)]

    def to_dict(self) -> dict:
        """JSON-ready dict: ``min_damping`` and ``poles`` (:meth:`rows`)."""
        return {"min_damping": _num(self.min_damping), "poles": self.rows()}


@dataclass(frozen=True)
class LoopAnalysis:
    """Result of :func:`loop_figures`: ``model`` alias, ``gains`` [command unit per measured unit (·s, /s)],
    ``loops`` (one :class:`LoopFigures` per PID gear) and the closed-loop ``poles``."""

    model: str
    gains: dict
    loops: list
    poles: ClosedLoopPoles

    def to_dict(self) -> dict:
        """JSON-ready dict (infinite margins and undefined frequencies as None)."""
        return {"model": self.model, "gains": dict(self.gains), "loops": [lp.to_dict() for lp in self.loops],
                "poles": self.poles.to_dict()}

    def summary(self) -> str:
        """Readable lines: one per loop, then the least damped pole."""
        k = int(np.nanargmin(self.poles.damping_ratio))
        lam = self.poles.eigenvalues[k]
        return "\n".join([f"{self.model}: " + ", ".join(f"{n} = {v:.4g}" for n, v in self.gains.items()),
                          *("  " + lp.summary() for lp in self.loops),
                          f"  least damped pole {lam.real:.4g}{lam.imag:+.4g}j 1/s: zeta {self.poles.min_damping:.4g}, "
                          f"wn {abs(lam):.4g} rad/s ({self.poles.dominant_state[k]})"])


def loop_figures(model, params=None, **overrides) -> LoopAnalysis:
    """Margins at each PID gear's command (others closed) and the closed-loop poles, linearised at rest.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a PID block (``"active"``, ``"active_force_pid"``) or an aircraft with PID
        gears (``"pitch_active"``).
    params : ParameterGroup, optional
        Parameters of ``model`` (default its defaults, whose gains are 0: pass gains).
    **overrides : float
        Parameter overrides, e.g. ``Kp=..., Ki=..., Kd=...`` (unknown names raise UnknownParameterError).

    Returns
    -------
    LoopAnalysis

    Raises
    ------
    InputError
        No PID block, or a gear whose gains are all zero.
    LoopStructureError
        A gear's gains do not enter through a single command (ΔA not rank one).
    """
    m, loops = _pid_loops(as_model(model))  # a user's entry point: a name is resolved once, here
    prm = m.params(params, **overrides)
    p = m.parameter_vector(prm)
    return LoopAnalysis(m.alias, {n: float(getattr(prm, n)) for gains in loops.values() for n in gains},
                        [figures_of(_break(m, p, g, gains)) for g, gains in loops.items()],
                        ClosedLoopPoles.of(_state_matrix(m, p), m.state_names))


if __name__ == "__main__":  # python -m sim.active.loop: the quarter gear at its Ziegler–Nichols gains
    from .ziegler_nichols import ziegler_nichols
    zn = ziegler_nichols("active", "body_displacement", confirm=False)
    print(loop_figures("active", Kp=zn.kp, Ki=zn.ki, Kd=zn.kd).summary())
