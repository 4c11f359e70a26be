"""Modes of a multi-gear aircraft (heave, pitch, roll, wheel hop), classified by eigenvector.

Eigenvalues of the linear state matrix as in docs/theory/metrics.md (ωn = |λ|, damped frequency Im λ,
ζ = −Re λ/|λ|).  Each mode is named after the coordinate that holds the largest
share of the mode's kinetic energy, ``m_j |v_j|²`` over the coordinate part v of the
eigenvector (inertia-weighted, so metres and radians compare): ``z1`` → heave, ``theta`` →
pitch, ``phi`` → roll, ``z2_<g>`` → wheel hop of gear g.  A mode that lives in the actuator or
controller states of an active gear (spool lag, jack, PID integrator, derivative filter) is an
``"actuator"`` mode: the participation factors p_ki = |r_ki l_ik| (right and left eigenvectors,
Σ_k p_ki = 1; independent of the states' units) of the coordinates and their rates sum to < 1/2.
A spool-lag mode at 200 rad/s still moves the wheels a little; without this test it would be
named (and paired as) a wheel hop.

An aircraft on oleo gears (absolute coordinates with gravity, docs/theory/gear-models.md) is linearised at its
solved static equilibrium at the parameters' lift ratio λ (:func:`sim.aircraft.equilibrium.linearise_aircraft`),
without the states that are pure integrators (dissipation meters: nothing depends on them).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

_KINDS = {"z1": "heave", "theta": "pitch", "phi": "roll"}


@dataclass(frozen=True)
class AircraftMode:
    """One mode: an oscillatory eigenvalue pair, or an overdamped pair of real eigenvalues.

    Attributes
    ----------
    kind : str
        ``"heave"``, ``"pitch"``, ``"roll"``, ``"wheel hop"`` or ``"actuator"``.
    gear : str or None
        The gear(s) of a wheel-hop mode (``"left+right"`` when two wheels share it equally).
    eigenvalues : tuple of complex
        ``(λ,)`` with Im λ > 0 for an oscillatory mode; ``(λ1, λ2)`` (real, < 0) for an
        overdamped one; ``(λ,)`` real for an unpaired first-order mode [rad/s].
    shares : dict of str to float
        Kinetic-energy share of every coordinate [-] (sum 1).
    """

    kind: str
    gear: str | None
    eigenvalues: tuple
    shares: dict

    @property
    def name(self) -> str:
        """``"pitch"``, ``"wheel hop (nose)"`` ..."""
        return f"{self.kind} ({self.gear})" if self.gear else self.kind

    @property
    def oscillatory(self) -> bool:
        """True for a complex pair (False: overdamped or first-order)."""
        return len(self.eigenvalues) == 1 and self.eigenvalues[0].imag > 0

    @property
    def natural_frequency(self) -> float:
        """ωn [rad/s]: |λ|, or √(λ1 λ2) for an overdamped pair."""
        if len(self.eigenvalues) == 2:
            a, b = (v.real for v in self.eigenvalues)
            return float(np.sqrt(a * b))
        return float(abs(self.eigenvalues[0]))

    @property
    def frequency_hz(self) -> float:
        """ωn / 2π [Hz]."""
        return self.natural_frequency / (2 * np.pi)

    @property
    def damped_frequency(self) -> float:
        """Im λ [rad/s] (0 when overdamped)."""
        return float(self.eigenvalues[0].imag) if self.oscillatory else 0.0

    @property
    def damping_ratio(self) -> float | None:
        """ζ = −Re λ/|λ|, or −(λ1 + λ2)/(2 ωn) > 1 for an overdamped pair; None for first order."""
        if len(self.eigenvalues) == 2:
            return float(-(self.eigenvalues[0].real + self.eigenvalues[1].real) / (2 * self.natural_frequency))
        if self.oscillatory:
            return float(-self.eigenvalues[0].real / abs(self.eigenvalues[0]))
        return None

    def to_dict(self) -> dict:
        """JSON-ready fields with units in the key names."""
        return {"mode": self.name, "kind": self.kind, "gear": self.gear, "oscillatory": self.oscillatory,
                "natural_frequency_rad_s": self.natural_frequency, "natural_frequency_hz": self.frequency_hz,
                "damped_frequency_rad_s": self.damped_frequency, "damping_ratio": self.damping_ratio,
                "eigenvalues_rad_s": [[v.real, v.imag] for v in self.eigenvalues],
                "energy_shares": dict(self.shares)}


def _label(coords, shares):
    j = int(np.argmax(shares))
    c = coords[j]
    if c in _KINDS:
        return _KINDS[c], None
    wheels = [cc[len("z2_"):] for cc, s in zip(coords, shares) if cc.startswith("z2_") and s >= 0.25 * shares[j]]
    return "wheel hop", "+".join(wheels)


def _mechanical_participation(vec, n_mech: int) -> np.ndarray:
    """Σ of the participation factors of the first ``n_mech`` states (coordinates, rates) per mode."""
    try:
        left = np.linalg.inv(vec)
    except np.linalg.LinAlgError:  # defective eigenvalues: the pseudo-inverse still ranks the states
        left = np.linalg.pinv(vec)
    p = np.abs(vec * left.T)
    return p[:n_mech].sum(axis=0) / np.maximum(p.sum(axis=0), 1e-300)


def aircraft_modes(model, params=None) -> list[AircraftMode]:
    """Modes of an aircraft model at rest, sorted by natural frequency.

    Oscillatory pairs are classified by their eigenvector.  Real eigenvalues (an overdamped
    wheel hop: the quarter gear's c1 overdamps its wheel) are classified the same way and
    paired within a class by the overlap of their eigenvectors into overdamped modes with
    ωn = √(λ1 λ2) and ζ = −(λ1 + λ2)/(2 ωn) > 1.

    A model on oleo gears is linearised at its static equilibrium at ``params.lam`` (lift ratio;
    ``lam = 0`` puts the full weight on the gears) instead of at x = 0.

    Parameters
    ----------
    model : str or sim.core.model.Model
        ``"pitch"``, ``"full"`` or a model loaded from a user folder.
    params : AircraftParams, optional
        Default: the model's defaults.

    Returns
    -------
    list of AircraftMode

    Raises
    ------
    InputError
        For a model that is not an aircraft model.
    IntegrationError
        For oleo gears whose static equilibrium cannot be solved (e.g. λ > 1: no tyre in contact).
    """
    from ..core.model import as_model

    m = as_model(model)
    info = getattr(m.module, "EXTRA", {}).get("aircraft")
    if info is None:
        raise InputError(f"model {m.alias!r} is not an aircraft model (no pitch/roll coordinates)")
    prm = m.params(params)
    if info["oleo"]:
        from .equilibrium import linearise_aircraft

        A = linearise_aircraft(m, prm).A_dynamic  # coordinates first, then rates: as the linear models
    else:
        A = m.linearise(prm, outputs=()).A
    coords = list(m.module.COORDINATES)
    return classify_modes(A, coords, [getattr(prm, info["coordinates"][c]) for c in coords])


def lowest_mode(modes, kind: str):
    """The lowest second-order mode of ``kind`` (an oscillatory or an overdamped pair), or None.

    Parameters
    ----------
    modes : sequence of AircraftMode
        As :func:`classify_modes` returns them (sorted by natural frequency).
    kind : str
        ``"heave"``, ``"wheel hop"``, ...

    Returns
    -------
    AircraftMode or None
        An unpaired real eigenvalue (a first-order mode) is not one.
    """
    return next((md for md in modes if md.kind == kind and md.damping_ratio is not None), None)


def classify_modes(A, coords, inertia) -> list[AircraftMode]:
    """Modes of a state matrix classified by the kinetic-energy share of each coordinate.

    Parameters
    ----------
    A : numpy.ndarray, shape (nx, nx)
        State matrix, coordinates first, then their rates, then any further states.
    coords : sequence of str
        Coordinate names (``z1`` → heave, ``theta`` → pitch, ``phi`` → roll, ``z2...`` → wheel hop).
    inertia : sequence of float
        Mass [kg] or moment of inertia [kg·m²] of each coordinate.

    Returns
    -------
    list of AircraftMode
        Sorted by natural frequency (see :func:`aircraft_modes`).
    """
    coords = list(coords)
    nq = len(coords)
    inertia = np.asarray(inertia, float)
    lam, vec = np.linalg.eig(A)
    mechanical = _mechanical_participation(vec, 2 * nq)
    out, real = [], {}
    for k, v in enumerate(lam):
        q = vec[:nq, k]
        energy = inertia * np.abs(q) ** 2
        if mechanical[k] < 0.5 or energy.sum() <= 1e-20 * float(inertia.max()):
            out.append(AircraftMode("actuator", None, (complex(v),), {cc: 0.0 for cc in coords}))
            continue
        shares = energy / energy.sum()
        kind, gear = _label(coords, shares)
        share_map = {cc: float(s) for cc, s in zip(coords, shares)}
        if v.imag > 1e-9 * max(1.0, abs(v)):
            out.append(AircraftMode(kind, gear, (complex(v),), share_map))
        elif abs(v.imag) <= 1e-9 * max(1.0, abs(v)):
            real.setdefault((kind, gear), []).append((complex(v.real, 0.0), np.real(q) / np.linalg.norm(q), share_map))
    for (kind, gear), items in real.items():
        while items:
            a = items.pop(0)
            if not items:
                out.append(AircraftMode(kind, gear, (a[0],), a[2]))
                break
            # an overdamped pair has two real eigenvalues of one sign; a saddle (one stable, one
            # unstable: a linearisation away from a rest point) is two first-order modes
            same = [i for i, b in enumerate(items) if (b[0].real < 0) == (a[0].real < 0)]
            if not same:
                out.append(AircraftMode(kind, gear, (a[0],), a[2]))
                continue
            j = same[int(np.argmax([abs(float(a[1] @ items[i][1])) for i in same]))]
            b = items.pop(j)
            shares = {c: (a[2][c] + b[2][c]) / 2 for c in coords}
            out.append(AircraftMode(kind, gear, tuple(sorted((a[0], b[0]), key=lambda z: z.real)), shares))
    return sorted(out, key=lambda md: md.natural_frequency)
