"""The design variables of a gain tuning: which gains, their scales, their bounds and the start.

A controller of a quarter gear with sensors feeds back one signal through its PID (``Kp``, ``Ki``,
``Kd`` on the selected signal ym) and any further measured signal through a static gain ``Ks_<key>``
(:mod:`derive.controllers`): ``feedback="body_velocity,stroke"`` tunes Kp, Ki, Kd on the body
velocity and Ks_st on the stroke.

Scales (:class:`~.options.GainSpec` ``scales="passive"``, the default): each gain is divided by the
gain that gives a command of the command limit (x_v,max for the servo jack) at the RMS of its signal in
the passive run on the design runway — for Kp and Ks_s the signal itself, for Ki its integral (the
PID's state xi), for Kd its filtered rate (e − ef)/τf; a signal that stays zero in the passive run
(the jack displacement) takes the largest RMS of the signals of its unit — so θ = 1 is "full
command at a typical signal" for every signal, also those without a Ziegler–Nichols tuning (body
and stroke velocity).
``scales="ziegler_nichols"`` divides Kp, Ki, Kd by the Ziegler–Nichols gains (as before 0.5).

Start: given gains, the Ziegler–Nichols gains where the loop has an ultimate gain, or found here
(:func:`stabilising_start`): the point θ = α·s on rays s of the design variables (all, each PID
gain with the static gains, each gain alone; α from 10⁻³ to 1) with the largest least damping ratio
among those inside the decay margin.
"""

from __future__ import annotations

import numpy as np

from collections.abc import Mapping

from ..errors import InputError, NoUltimateGainError
from ..core.traits import FEEDBACK_WEIGHTS, feedback_weights
from ..simulation.simulate import simulate
from .options import GainSpec
from .stability import damping_ratios
from .structure import marginal_basis, reduce, runway_inputs
from .tuning import GainSetup

#: the PID's gains on its selected signal
PID_GAINS = ("Kp", "Ki", "Kd")
#: ray lengths of the start search [-] (θ = α·direction, 13 points from 10⁻³ to 1)
START_ALPHAS = np.logspace(-3.0, 0.0, 13)
#: least damping ratio a found start must have [-] (the sector form of the damping floor needs ζ > 0)
START_MIN_ZETA = 0.01


def sensors(m) -> dict:
    """Signal name → its sensor record (``output``, ``noise``, ``unit``) of a model; {} without sensors.

    Parameters
    ----------
    m : Model
    """
    return {s["name"]: s for s in m.module.EXTRA.get("sensors", ())}


def parse_feedback(m, feedback) -> tuple[str, tuple]:
    """(the PID's signal, the statically fed-back others) of ``feedback`` ("a", "a,b" or a sequence).

    Parameters
    ----------
    m : Model
    feedback : str or sequence of str

    Returns
    -------
    (str, tuple of str)

    Raises
    ------
    InputError
        An unknown signal, a repeated one, or several signals on a model without sensors.
    """
    names = [f.strip() for f in feedback.split(",")] if isinstance(feedback, str) else [str(f) for f in feedback]
    known = sensors(m)
    if not names or any(not n for n in names):
        raise InputError(f"feedback must name one or more signals, got {feedback!r}")
    if len(set(names)) != len(names):
        raise InputError(f"feedback names a signal twice: {feedback!r}")
    primary, others = names[0], tuple(names[1:])
    selectable = set(FEEDBACK_WEIGHTS) | set(known)
    unknown = [n for n in names if n not in selectable]
    if unknown:
        raise InputError(f"unknown feedback signal {unknown[0]!r} of model {m.alias!r}; expected one of "
                         f"{', '.join(sorted(selectable))}")
    if others and not known:
        raise InputError(f"model {m.alias!r} declares no sensors, so it feeds back one signal through its PID; "
                         f"got {feedback!r}")
    return primary, others


def selection(m, primary: str) -> dict:
    """The selection weights (every one of the model's) that make the PID measure ``primary``.

    Parameters
    ----------
    m : Model
    primary : str
        A signal name.

    Returns
    -------
    dict of str to float
    """
    weights = dict.fromkeys(selection_weights(m), 0.0)
    if primary in FEEDBACK_WEIGHTS:
        weights.update(feedback_weights(primary))
    else:
        weights[sensors(m)[primary]["weight"]] = 1.0
    return weights


def selection_weights(m) -> tuple:
    """The selection-weight parameters of a model's PID (``w_bd``, ...): the four of every PID and its sensors'.

    Parameters
    ----------
    m : Model
    """
    return tuple(dict.fromkeys((*FEEDBACK_WEIGHTS.values(), *(s["weight"] for s in sensors(m).values()))))


def static_gain(m, signal: str) -> str:
    """The static-gain parameter of a signal (``stroke`` → ``Ks_st``), from the model's sensors.

    Parameters
    ----------
    m : Model
    signal : str

    Raises
    ------
    InputError
        The model has no sensor (and static gain) for the signal.
    """
    known = sensors(m)
    if signal not in known:
        raise InputError(f"model {m.alias!r} has no static gain for signal {signal!r}; its sensors: "
                         f"{', '.join(known) or 'none'}")
    return known[signal]["gain"]


def passive_scales(m, base, runway, t_end: float, names, primary: str, limit: float) -> np.ndarray:
    """Each gain's scale: the gain giving a command of ``limit`` at its signal's RMS in the passive run.

    Parameters
    ----------
    m : Model
    base : ParameterGroup
        With the selection weights of ``primary``.
    runway : RunwayInput
        The design runway.
    t_end : float
        Run length [s].
    names : sequence of str
        The gains (``Kp``, ``Ki``, ``Kd``, ``Ks_<key>``).
    primary : str
        The PID's signal.
    limit : float
        The command limit (model units).

    Returns
    -------
    numpy.ndarray, shape (len(names),)

    Raises
    ------
    InputError
        A signal that stays zero in the passive run (no scale).
    """
    zero = {n: 0.0 for n in m.parameter_names if n in PID_GAINS or n.startswith("Ks_")}
    res = simulate(m, base.replace(**zero, require_stable=0.0), runway=runway, t_end=t_end, dt=1e-3)
    signal = pid_signal_rms(res, float(base.tau_f))
    known = sensors(m)
    outputs = {s["gain"]: s["output"] for s in known.values()}
    units = {s["gain"]: s["unit"] for s in known.values()}
    scales = []
    for n in names:
        r = signal[n] if n in signal else rms(res.outputs[outputs[n]])
        if not r > 0 and n in units:  # still in the passive run (the jack): the largest signal of its unit
            r = max(rms(res.outputs[outputs[k]]) for k in units if units[k] == units[n])
        if not r > 0:
            raise InputError(f"the signal of gain {n} (feedback {primary!r}) is zero in the passive run on "
                             f"{runway.label()}; give its scale (GainSpec(scales={{{n!r}: ...}}))")
        scales.append(limit / r)
    return np.array(scales)


def rms(v) -> float:
    """Root mean square of the samples of a run (uniform grid) [their unit].

    Parameters
    ----------
    v : array_like, shape (n,)
    """
    return float(np.sqrt(np.mean(np.asarray(v, float) ** 2)))


def pid_signal_rms(res, tau_f: float, suffix: str = "") -> dict:
    """RMS of the PID's error e = −ym, of its integral xi and of its filtered rate (e − ef)/τf in a run.

    The signals whose RMS scale Kp, Ki and Kd (module docstring).

    Parameters
    ----------
    res : SimulationResult
        A run of a PID model (output ``measured<suffix>``, states ``xi<suffix>``, ``ef<suffix>``).
    tau_f : float
        The derivative filter's time constant [s].
    suffix : str
        The gear's suffix of an aircraft's PID (``"_nose"``); default the quarter gear's ``""``.

    Returns
    -------
    dict
        ``{"Kp": ..., "Ki": ..., "Kd": ...}`` [ym, ym·s, ym/s].
    """
    e = -np.asarray(res.outputs[f"measured{suffix}"])
    rate = (e - np.asarray(res.states[f"ef{suffix}"])) / tau_f
    return {"Kp": rms(e), "Ki": rms(res.states[f"xi{suffix}"]), "Kd": rms(rate)}


def _zn_gains(m, base, feedback: str) -> dict:
    """The Ziegler–Nichols PID gains of ``feedback`` (NoUltimateGainError without an ultimate gain)."""
    from .ziegler_nichols import ziegler_nichols

    zn = ziegler_nichols(m, feedback, base, confirm=False)
    return {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd}


def zn_scales(m, base, feedback: str, names) -> tuple[np.ndarray, dict]:
    """Scales from the Ziegler–Nichols gains (Kp, Ki, Kd only) and those gains.

    Parameters
    ----------
    m : Model
    base : ParameterGroup
    feedback : str
        The PID's signal.
    names : sequence of str
        The tuned gains.

    Raises
    ------
    NoUltimateGainError
        The signal has no finite ultimate gain.
    InputError
        A gain other than Kp, Ki, Kd.
    """
    g = _zn_gains(m, base, feedback)
    other = [n for n in names if n not in g]
    if other:
        raise InputError(f"Ziegler–Nichols scales exist for Kp, Ki, Kd only; give the scales of {', '.join(other)}")
    return np.array([g[n] for n in names]), g


def zn_start(m, base, feedback: str) -> dict | None:
    """The Ziegler–Nichols gains of ``feedback``, or None if the loop has no ultimate gain.

    Parameters
    ----------
    m : Model
    base : ParameterGroup
    feedback : str
        The PID's signal.
    """
    try:
        return _zn_gains(m, base, feedback)
    except NoUltimateGainError:
        return None


def tuning_basis(m, base, names, scale, outputs) -> np.ndarray | None:
    """The loop's structural zero modes for every value of the tuned gains (:func:`.structure.marginal_basis`).

    A is affine in the gains: the null vectors common to A(0) and to each gain's direction
    A(e_i) − A(0) are those of A(θ) for every θ.

    Parameters
    ----------
    m : Model
    base : ParameterGroup
    names : sequence of str
        The tuned gains.
    scale : array_like, shape (nθ,)
        Their scales (the gain directions' lengths).
    outputs : sequence of str or None
        The outputs that matter (None: every output).

    Returns
    -------
    numpy.ndarray, shape (nx, r), or None
    """
    zero = base.replace(**dict.fromkeys(names, 0.0))
    lin0 = m.linearise(zero, outputs=outputs)
    dirs = [m.linearise(zero.replace(**{n: float(s)}), outputs=()).A - lin0.A for n, s in zip(names, scale)]
    return marginal_basis([lin0.A, *dirs], lin0.B[:, runway_inputs(lin0.input_names)], lin0.C)


def stabilising_start(m, base, names, scale, basis, margin: float, lower, upper) -> tuple[np.ndarray, str]:
    """A start θ inside the decay margin with the largest least damping ratio found on rays (module docstring).

    Parameters
    ----------
    m : Model
    base : ParameterGroup
    names : sequence of str
        The tuned gains.
    scale : numpy.ndarray, shape (nθ,)
    basis : numpy.ndarray or None
        :func:`tuning_basis`.
    margin : float
        Decay margin σ [1/s].
    lower, upper : numpy.ndarray, shape (nθ,)
        Bounds on θ.

    Returns
    -------
    theta : numpy.ndarray, shape (nθ,)
    how : str
        What was found (for the result's settings).

    Raises
    ------
    InputError
        No ray point is inside the margin with ζ > :data:`START_MIN_ZETA`.
    """
    n = len(names)
    pid = [i for i, k in enumerate(names) if k in PID_GAINS]
    static = [i for i in range(n) if i not in pid]
    rays = [np.ones(n)] + [np.isin(np.arange(n), [i, *static]).astype(float) for i in pid] + list(np.eye(n))
    best, how, best_zeta = None, "", -np.inf
    for r in rays:
        for a in START_ALPHAS:
            th = np.clip(a * r, lower, upper)
            A = reduce(basis, m.linearise(base.replace(**dict(zip(names, (th * scale).tolist()))), outputs=()).A)[0]
            lam = np.linalg.eigvals(A)
            zeta = float(damping_ratios(A).min())
            if lam.real.max() < -margin and zeta > max(best_zeta, START_MIN_ZETA):
                on = [k for k, v in zip(names, r) if v]
                best, best_zeta, how = th, zeta, f"found: {a:.3g} x the scales of {', '.join(on)} (least zeta {zeta:.3g})"
    if best is None:
        raise InputError(f"no stabilising start found for gains {', '.join(names)} (rays of 1e-3..1 x their scales); "
                         "give start= gains inside the decay margin")
    return best, how


def gain_setup(m, base, feedback, gspec: GainSpec, spec, runway, t_end: float) -> tuple[GainSetup, str, dict | None]:
    """The quarter gear's :class:`~.tuning.GainSetup` for ``feedback`` and ``gspec`` (module docstring).

    Parameters
    ----------
    m : Model
        A quarter gear with a PID block.
    base : ParameterGroup
        With the selection weights of the PID's signal.
    feedback : str or sequence of str
    gspec : GainSpec
    spec : DesignSpec
        Resolved (stroke limit, command headroom, decay margin).
    runway : RunwayInput
        The design runway (the passive run of the scales).
    t_end : float
        Run length [s].

    Returns
    -------
    setup : GainSetup
    how : str
        Where the start came from (``"given"``, ``"ziegler_nichols"`` or ``"found: ..."``).
    zn : dict or None
        The Ziegler–Nichols gains where they were computed.

    Raises
    ------
    InputError
        An unknown gain, a start outside the bounds or no stabilising start.
    NoUltimateGainError
        ``scales`` or ``start`` ``"ziegler_nichols"`` for a signal without an ultimate gain.
    """
    primary, others = parse_feedback(m, feedback)
    names = gspec.gains or (*PID_GAINS, *(static_gain(m, o) for o in others))
    bad = [n for n in names if n not in m.parameter_names or not (n in PID_GAINS or n.startswith("Ks_"))]
    if bad:
        known = [n for n in m.parameter_names if n in PID_GAINS or n.startswith("Ks_")]
        raise InputError(f"unknown gain {bad[0]!r} of model {m.alias!r}; expected some of {', '.join(known)}")
    limit = float(getattr(base, m.module.EXTRA["limit"]))
    zn = None
    if gspec.scales == "ziegler_nichols":
        scale, zn = zn_scales(m, base, primary, names)
    else:
        given = dict(gspec.scales) if not isinstance(gspec.scales, str) else {}
        missing = [n for n in names if n not in given]
        found = dict(zip(missing, passive_scales(m, base, runway, t_end, missing, primary, limit))) if missing else {}
        scale = np.array([given.get(n, found.get(n)) for n in names], float)
    # PID gains >= 0 unless signed; a static gain's sign is the design's (negative: positive feedback)
    lo = np.array([-np.inf if gspec.signed or n not in PID_GAINS else 0.0 for n in names])
    hi = np.full(len(names), np.inf)
    for k, (a, b) in dict(gspec.bounds or {}).items():
        if k not in names:
            raise InputError(f"bounds name gain {k!r}, which is not tuned; tuned: {', '.join(names)}")
        i = names.index(k)
        lo[i], hi[i] = a / scale[i], b / scale[i]
    basis = tuning_basis(m, base, names, scale, outputs=None)
    if isinstance(gspec.start, Mapping) or not isinstance(gspec.start, str):
        st = dict(gspec.start)
        extra = [k for k in st if k not in names]
        if extra:
            raise InputError(f"start gain {extra[0]!r} is not tuned; tuned: {', '.join(names)}")
        th0, how = np.array([st.get(n, float(getattr(base, n))) for n in names]) / scale, "given"
    else:
        zn_g = zn if gspec.start != "search" and zn is not None else (
            zn_start(m, base, primary) if gspec.start in ("auto", "ziegler_nichols") else None)
        if zn_g is None and gspec.start == "ziegler_nichols":
            raise NoUltimateGainError(f"start='ziegler_nichols': the loop of {primary!r} has no ultimate gain")
        zn = zn if zn is not None else zn_g
        if zn_g is not None:
            th0, how = np.array([zn_g.get(n, 0.0) for n in names]) / scale, "ziegler_nichols"
        else:
            th0, how = stabilising_start(m, base, names, scale, basis, spec.stability_margin, lo, hi)
    if np.any(th0 < lo - 1e-12) or np.any(th0 > hi + 1e-12):
        raise InputError(f"the start {dict(zip(names, (th0 * scale).tolist()))} is outside the gain bounds "
                         "(gains >= 0 unless GainSpec(signed=True) or bounds= say otherwise)")
    setup = GainSetup(m, base, tuple(names), scale, th0, {"stroke": spec.stroke_limit},
                      {"control_raw": spec.command_headroom * limit}, "routh", lower=lo, upper=hi, basis=basis)
    return setup, how, zn
