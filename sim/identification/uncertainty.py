"""Uncertainty and identifiability of a fit: Gauss–Newton covariance, SVD of the Jacobian, correlations.

With the weighted residuals e = (ŷ − y)/σ and their Jacobian J = ∂e/∂θ at the estimate (N × p):

* **Covariance** C = (JᵀJ)⁻¹ (that is (JᵀWJ)⁻¹ of the unweighted residuals, W = 1/σ²) when the
  noise levels are given; scaled by s² = eᵀe/(N − p) when they were estimated from the residuals.
  Standard errors √C_ii, 95 % intervals θ ± t₀.₉₇₅,N−p·SE, correlations C_ij/√(C_ii C_jj).
* **Rank** by the SVD of J with its columns scaled by |θ| (relative sensitivities, so that the
  parameters' units drop out): a singular value below :data:`RANK_RTOL` times the largest is a
  direction in which the records do not change; its right singular vector is named (two
  parameters: "Cd and Ao enter only as Cd·Ao") and no inverse is reported.
* **Identifiability** warnings for the pairs with |ρ| > :data:`RHO_LIMIT`, and when the
  condition number of the column-equilibrated J exceeds :data:`COND_LIMIT` (a combination of
  several parameters that the records barely see) — with the advice of :func:`best_addition`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: a relative singular value of J below this is a null direction (rank deficiency): the records
#: determine that combination of the parameters no better than rounding (J is exact to ~1e-13)
RANK_RTOL = 1e-8
#: |correlation| beyond which two parameters are reported as not separately identifiable
RHO_LIMIT = 0.98
#: condition number of the column-equilibrated weighted Jacobian beyond which the parameters are
#: reported as not separately identifiable (a pair at |ρ| = 0.98 alone gives 9.9; 1e3 flags a
#: combination of several parameters the records determine 1000x worse than the best)
COND_LIMIT = 1e3


#: the normal distribution's 0.975 quantile
Z975 = 1.959963984540054


def t975(dof: int) -> float:
    """Student's t 0.975 quantile for ``dof`` degrees of freedom.

    Beyond 100 degrees of freedom (every drop-test fit) the Cornish–Fisher series in 1/ν to the
    third order (Abramowitz & Stegun 26.7.5), within 2e-8 of it there; below, SciPy's ``stdtrit``.

    Parameters
    ----------
    dof : int

    Returns
    -------
    float
    """
    if dof >= 100:
        z, v = Z975, float(dof)
        g1 = (z ** 3 + z) / 4
        g2 = (5 * z ** 5 + 16 * z ** 3 + 3 * z) / 96
        g3 = (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / 384
        return z + g1 / v + g2 / v ** 2 + g3 / v ** 3
    from scipy.special import stdtrit

    return float(stdtrit(dof, 0.975))


@dataclass(frozen=True)
class Uncertainty:
    """Covariance, intervals, correlation and identifiability of a fit (module docstring).

    Attributes
    ----------
    names : tuple of str
    covariance : numpy.ndarray, shape (p, p), or None
        None when J is rank-deficient.
    std_errors, ci95 : dict or None
        Per parameter [its unit]; None when rank-deficient.
    correlation : numpy.ndarray, shape (p, p), or None
    singular_values : numpy.ndarray, shape (p,)
        Of J with columns scaled by |θ| [-], descending.
    rank : int
    condition_number : float
        Of the column-equilibrated J (inf when rank-deficient).
    null_directions : list of dict
        Per null direction: ``vector`` (relative, dθ/θ), ``parameters`` involved, ``description``.
    weak_pairs : list of (str, str, float)
        Pairs with |ρ| > :data:`RHO_LIMIT`: names and ρ.
    s2 : float
        The residual variance factor applied (1 when the noise levels were given).
    dof : int
        N − p.
    """

    names: tuple
    covariance: np.ndarray | None
    std_errors: dict | None
    ci95: dict | None
    correlation: np.ndarray | None
    singular_values: np.ndarray
    rank: int
    condition_number: float
    null_directions: list = field(default_factory=list)
    weak_pairs: list = field(default_factory=list)
    s2: float = 1.0
    dof: int = 0

    @property
    def identifiable(self) -> bool:
        """True when J has full rank, no pair exceeds :data:`RHO_LIMIT` and the condition is within :data:`COND_LIMIT`."""
        return self.rank == len(self.names) and not self.weak_pairs and self.condition_number <= COND_LIMIT


def _power(p: float) -> str:
    """``·X`` exponent text: 1 → '', −1 → '/', 0.5 → '^0.5'."""
    r = round(p, 3)
    return "" if r == 1 else f"^{r:g}"


def describe_null(names, v, values) -> dict:
    """Name a null direction ``v`` (relative, dθ/θ) of the Jacobian.

    Parameters
    ----------
    names : sequence of str
    v : numpy.ndarray, shape (p,)
        Unit right singular vector in relative units.
    values : numpy.ndarray, shape (p,)
        The estimates (only their signs matter).

    Returns
    -------
    dict
        ``vector``, ``parameters`` (the components above 10 % of the largest) and ``description``.
    """
    v = np.asarray(v, float)
    v = v / v[np.argmax(np.abs(v))]
    involved = [i for i in range(len(v)) if abs(v[i]) > 0.1]
    who = [names[i] for i in involved]
    if len(involved) == 1:
        text = f"{who[0]} does not change the recorded channels (its sensitivity is zero)"
    elif len(involved) == 2:
        i, j = involved
        # along v: d ln θi = v_i t, d ln θj = v_j t, so θi^(v_j) / θj^(v_i) stays; with θi's exponent 1:
        p = -v[j] / v[i]
        combo = f"{names[i]}{'/' if p < 0 else '·'}{names[j]}{_power(abs(1 / p))}" if p != 0 else names[i]
        text = f"{names[i]} and {names[j]} enter only as {combo}"
    else:
        parts = ", ".join(f"{names[i]} {v[i]:+.3g}" for i in involved)
        text = (f"{', '.join(who[:-1])} and {who[-1]} enter only through one combination: changing them by "
                f"relative amounts proportional to ({parts}) leaves every recorded channel unchanged")
    return {"vector": v.tolist(), "parameters": who, "description": text}


def analyse(names, theta, J, scale, s2: float | None = None) -> Uncertainty:
    """The covariance, intervals, rank, correlations and identifiability of an estimate.

    Parameters
    ----------
    names : sequence of str
    theta : numpy.ndarray, shape (p,)
        Estimates [SI].
    J : numpy.ndarray, shape (N, p)
        Jacobian of the weighted residuals by θ [1/parameter unit].
    scale : numpy.ndarray, shape (p,)
        Typical magnitudes [SI], used for a parameter estimated at 0 (relative scaling).
    s2 : float, optional
        The residual variance eᵀe/(N − p) when the noise levels were estimated from the residuals:
        the covariance is scaled by it and the intervals use Student's t with N − p degrees of
        freedom.  None: the noise levels were given (no scaling, the normal quantile 1.96).

    Returns
    -------
    Uncertainty
    """
    names, theta, J = tuple(names), np.asarray(theta, float), np.asarray(J, float)
    N, p = J.shape
    ref = np.where(np.abs(theta) > 1e-12 * np.abs(scale), np.abs(theta), np.abs(scale))
    sv, vt = np.linalg.svd(J * ref[None, :], full_matrices=False)[1:]
    rank = int(np.sum(sv > RANK_RTOL * sv[0])) if sv[0] > 0 else 0
    cols = np.linalg.norm(J, axis=0)
    eq_sv = np.linalg.svd(J / np.where(cols > 0, cols, 1.0)[None, :], compute_uv=False)
    cond = float(eq_sv[0] / eq_sv[-1]) if rank == p and eq_sv[-1] > 0 else float("inf")
    dof = N - p
    if rank < p:
        nulls = [describe_null(names, vt[k], theta) for k in range(rank, p)]
        return Uncertainty(names, None, None, None, None, sv, rank, cond, nulls, [], 1.0 if s2 is None else s2, dof)
    Rinv = np.linalg.inv(np.linalg.qr(J, mode="r"))
    C = (Rinv @ Rinv.T) * (1.0 if s2 is None else s2)
    se = np.sqrt(np.diag(C))
    corr = C / np.outer(se, se)
    t = Z975 if s2 is None else t975(dof)
    pairs = [(names[i], names[j], float(corr[i, j])) for i in range(p) for j in range(i + 1, p)
             if abs(corr[i, j]) > RHO_LIMIT]
    return Uncertainty(names, C, dict(zip(names, se.tolist())),
                       {n: [float(v - t * e), float(v + t * e)] for n, v, e in zip(names, theta, se)},
                       corr, sv, rank, cond, [], pairs, 1.0 if s2 is None else s2, dof)


def _relative_info(info, ref):
    """Information matrix in relative units (θ-scaled)."""
    return info * np.outer(ref, ref)


def separation(info, ref, pair=None) -> float:
    """How well ``info`` separates a pair (|ρ|, lower is better) or the whole set (relative singular-value ratio).

    Parameters
    ----------
    info : numpy.ndarray, shape (p, p)
        JᵀJ of the weighted residuals.
    ref : numpy.ndarray, shape (p,)
        Relative scaling [SI].
    pair : (int, int), optional
        Indices of the pair; None: the worst-determined direction.

    Returns
    -------
    float
        |ρ| of the pair (1 when singular), or σ_min/σ_max of the relative Jacobian.
    """
    A = _relative_info(info, ref)
    w = np.linalg.eigvalsh(A)
    if pair is None:
        return float(np.sqrt(max(w[0], 0.0) / w[-1])) if w[-1] > 0 else 0.0
    if w[0] <= RANK_RTOL ** 2 * w[-1]:
        return 1.0
    C = np.linalg.inv(A)
    i, j = pair
    return float(abs(C[i, j]) / np.sqrt(C[i, i] * C[j, j]))


def best_addition(info, ref, candidates, pair=None):
    """The candidate measurement that best separates ``pair`` (or the null/weak direction).

    Parameters
    ----------
    info : numpy.ndarray, shape (p, p)
        JᵀJ of the records fitted.
    ref : numpy.ndarray, shape (p,)
    candidates : list of (str, numpy.ndarray)
        A description ("record tyre_force in drop_305.csv") and its JᵀJ at an assumed noise level.
    pair : (int, int), optional

    Returns
    -------
    (str, float, float) or None
        Description, the figure before and after (:func:`separation`), for the best candidate that
        separates the parameters (|ρ| below :data:`RHO_LIMIT`, or the singular-value ratio above
        1/:data:`COND_LIMIT`); None if none does.
    """
    before = separation(info, ref, pair)
    best = None
    for text, add in candidates:
        after = separation(info + add, ref, pair)
        good = after < RHO_LIMIT if pair is not None else after > 1 / COND_LIMIT
        if good and (best is None or (after < best[2] if pair is not None else after > best[2])):
            best = (text, before, after)
    return best
