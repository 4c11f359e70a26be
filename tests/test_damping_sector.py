"""The damping sector of the closed-loop poles as a Hurwitz condition (building block of the
damping-ratio floor): S(A) is Hurwitz exactly when every eigenvalue of A has ζ > ζmin."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from sim import Model
from sim.active.stability import sector_matrix
from sim.errors import InputError


def _zeta_min(A) -> float:
    lam = np.linalg.eigvals(A)
    return float(np.min(-lam.real / np.abs(lam)))


@pytest.mark.parametrize("zeta", [0.0, 0.1, 0.25, 0.5, 0.9])
def test_sector_is_hurwitz_exactly_when_every_pole_is_damped_enough(zeta):
    rng = np.random.default_rng(int(zeta * 100))
    for _ in range(200):
        n = int(rng.integers(1, 4))
        poles = []
        for _ in range(n):
            wn, z = rng.uniform(0.5, 50.0), rng.uniform(0.02, 0.98)
            poles.append(complex(-z * wn, wn * np.sqrt(1 - z ** 2)))
        # a real block-diagonal matrix with these pole pairs, in a random basis
        blocks = [np.array([[p.real, p.imag], [-p.imag, p.real]]) for p in poles]
        A = np.zeros((2 * n, 2 * n))
        for k, b in enumerate(blocks):
            A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = b
        T = rng.normal(size=(2 * n, 2 * n)) + 3 * np.eye(2 * n)
        A = T @ A @ np.linalg.inv(T)
        z_min = _zeta_min(A)
        if abs(z_min - zeta) < 1e-6:
            continue  # on the boundary: either answer is right to rounding
        hurwitz = np.linalg.eigvals(sector_matrix(A, zeta)).real.max() < 0
        assert hurwitz == (z_min > zeta), (z_min, zeta)


def test_sector_eigenvalues_are_the_rotated_poles():
    A = Model("passive").linearise(outputs=()).A
    zeta = 0.3
    lam = np.linalg.eigvals(A)
    phi = np.pi / 2 - np.arccos(zeta)
    expected = np.concatenate([lam * np.exp(1j * phi), lam * np.exp(-1j * phi)])
    got = np.linalg.eigvals(sector_matrix(A, zeta))
    np.testing.assert_allclose(np.sort_complex(got), np.sort_complex(expected), rtol=1e-9)
    # the passive body mode has ζ = 0.233 < 0.3: outside the sector, by the rotated pole
    assert got.real.max() > 0 and _zeta_min(A) < zeta


def test_symbolic_and_numeric_forms_agree():
    A = np.array([[0.0, 1.0, 0.0], [-4.0, -0.4, 1.0], [0.0, 0.0, -3.0]])
    X = ca.SX.sym("A", 3, 3)
    f = ca.Function("s", [X], [sector_matrix(X, 0.2)])
    np.testing.assert_array_equal(np.array(f(A)), sector_matrix(A, 0.2))


@pytest.mark.parametrize("bad", [-0.1, 1.0, 1.5])
def test_floor_outside_zero_one_is_refused(bad):
    with pytest.raises(InputError, match="zeta_min must satisfy 0 <= zeta_min < 1"):
        sector_matrix(np.eye(2), bad)
