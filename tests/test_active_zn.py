"""Ziegler–Nichols vs an independent eigen-analysis of hand-built matrices of docs/theory/gear-models.md."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from sim.active.ziegler_nichols import ziegler_nichols, zn_gains
from sim.errors import InputError, NoUltimateGainError, UnstableError
from sim import Model, simulate
from sim.core.traits import feedback_weights

M1, M2, K1, C1, K2, C2 = 8800.0, 260.0, 324578.6, 37411.0, 1.0e6, 3711.6


def servo_matrix(kp):
    """States z1, z2, z1', z2', xv, d; u = -kp z1; Fs = k1 (z2-z1+d) + c1 (z2'-z1'+d'), d' = Kq xv / Aj."""
    Ps, Pr, rho, Cd, w, tv, Aj = 20.7e6, 0.345e6, 850.0, 0.61, 1e-2, 5e-3, 8.2041e-3
    kq = Cd * w * math.sqrt((Ps - Pr) / rho)
    A = np.zeros((6, 6))
    A[0, 2] = A[1, 3] = 1
    # Fs row in (z1, z2, z1d, z2d, xv, d)
    fs = np.array([-K1, K1, -C1, C1, C1 * kq / Aj, K1])
    A[2] = fs / M1
    A[3] = (-fs + np.array([0, -K2, 0, -C2, 0, 0])) / M2
    A[4, 4] = -1 / tv
    A[4, 0] = -kp / tv
    A[5, 4] = kq / Aj
    return A


def force_matrix(kp):
    """States z1, z2, z1', z2', Fa; Fa' = (-kp z1 - Fa)/tau_a."""
    ta = 0.010
    A = np.zeros((5, 5))
    A[0, 2] = A[1, 3] = 1
    A[2] = np.array([-K1, K1, -C1, C1, 1]) / M1
    A[3] = np.array([K1, -K1 - K2, C1, -C1 - C2, -1]) / M2
    A[4] = np.array([-kp / ta, 0, 0, 0, -1 / ta])
    return A


def reference_ku(build, lo, hi):
    def g(k):
        lam = np.linalg.eigvals(build(k))
        return lam[np.abs(lam.imag) > 1e-6].real.max()
    ku = brentq(g, lo, hi, xtol=1e-14, rtol=1e-13)
    lam = np.linalg.eigvals(build(ku))
    osc = lam[np.abs(lam.imag) > 1e-6]
    return ku, 2 * math.pi / abs(osc[np.argmax(osc.real)].imag)


@pytest.mark.parametrize("model,build,bracket", [("active", servo_matrix, (1e-3, 1.0)),
                                                 ("active_force_pid", force_matrix, (1e4, 5e6))])
def test_ku_tu_match_hand_built_eigen_analysis(model, build, bracket):
    ku_ref, tu_ref = reference_ku(build, *bracket)
    zn = ziegler_nichols(model, "body_displacement", confirm=True)
    assert zn.ultimate_gain == pytest.approx(ku_ref, rel=5e-3), f"Ku {zn.ultimate_gain} vs reference {ku_ref}"
    assert zn.ultimate_period_s == pytest.approx(tu_ref, rel=5e-3), f"Tu {zn.ultimate_period_s} vs {tu_ref}"
    r = zn.confirmation
    assert abs(r[1.0] - 1) < 0.03, f"amplitude ratio over 10 periods at Ku = {r[1.0]}, expected 1 +- 3 %"
    assert r[1.1] > 1.1, f"at 1.1 Ku the oscillation must grow, ratio {r[1.1]}"
    assert r[0.9] < 0.9, f"at 0.9 Ku the oscillation must decay, ratio {r[0.9]}"
    g = zn.gains
    assert g["PID"]["kp"] == pytest.approx(0.6 * zn.ultimate_gain)
    assert g["PID"]["ki"] == pytest.approx(0.6 * zn.ultimate_gain / (zn.ultimate_period_s / 2))
    assert g["PID"]["kd"] == pytest.approx(0.6 * zn.ultimate_gain * zn.ultimate_period_s / 8)
    assert g["PI"]["kp"] == pytest.approx(zn.ultimate_gain / 2.2)
    assert g["P"]["kp"] == pytest.approx(0.5 * zn.ultimate_gain)


@pytest.mark.parametrize("model", ["active", "active_force_pid"])
def test_body_velocity_has_no_ultimate_gain(model):
    with pytest.raises(NoUltimateGainError, match="no finite ultimate gain"):
        ziegler_nichols(model, "body_velocity", confirm=False)


def test_zn_table():
    g = zn_gains(2.0, 1.0)
    assert g["PI"]["ki"] == pytest.approx((2 / 2.2) / (1 / 1.2))


def test_errors():
    # gains are signed (positive feedback where asked); this one destabilises the loop, which is refused
    with pytest.raises(UnstableError, match="Kp = -1, .*eigenvalue 17.4"):
        Model("active").params(Kp=-1.0)
    assert Model("active").params(Kp=-1.0, require_stable=0.0).Kp == -1.0
    with pytest.raises(InputError, match="unknown feedback signal 'accel'"):
        Model("active").params(**feedback_weights("accel"))
    with pytest.raises(InputError, match="unknown model 'hydraulic'"):   # the actuator is chosen by the model
        Model("hydraulic")
    with pytest.raises(UnstableError, match="unstable"):
        simulate("active", Kp=1.0, t_end=1.0)
