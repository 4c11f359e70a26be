"""The active gear against the actuator's limit: every controller of the report against the H2 bound.

The bound (LQR, LQG) is :func:`sim.active.bound.h2_bound`; the controllers are the report's
(:func:`sim.active.limit.limit_study`).  The stationary figures are checked by an independent method
(the frequency-domain integral over the full linearised loop, no zero-mode reduction, no Lyapunov
solve); the LQR realised from the gear's outputs is closed around the linearised gear here and its
covariance solved by SciPy.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sl

from sim.active.bound import h2_bound
from sim.active.controlled import pass_through_parameters
from sim.active.gains import selection
from sim.active.h2 import wk_rms_by_frequency
from sim.active.limit import REALISABLE_FEEDBACK, limit_study, lqr_controller
from sim.active.stability import damping_ratios
from sim.active.structure import loop_basis, reduce
from sim.core.comfort import wk_state_space
from sim.core.model import Model
from sim.covariance import ShapingFilter

SHAPING = ShapingFilter(55.0, "C")


@pytest.fixture(scope="module")
def bound():
    return h2_bound("active", "C", 55.0)


def _closed_stationary(m, controller):
    """Wk RMS and σ(xv) of the linearised gear closed by a LinearController (SciPy Lyapunov on [gear; controller; runway; Wk])."""
    lin = m.linearise(pass_through_parameters(m), outputs=(*controller.sensors, "spool"))
    keep = [i for i, s in enumerate(lin.state_names) if s not in ("xi", "ef")]   # r drives the spool directly
    A, B, C, D = lin.A[np.ix_(keep, keep)], lin.B[keep], lin.C[:, keep], lin.D
    iy, ir = [lin.input_names.index("y"), lin.input_names.index("y_dot")], lin.input_names.index("r")
    ns = len(controller.sensors)
    Cs, Ds = C[:ns], D[:ns][:, iy]                                   # sensors = Cs x + Ds [y, y_dot]
    Ac, Bc, Cc, Dc = (np.atleast_2d(np.asarray(M, float)) for M in (controller.A, controller.B, controller.C,
                                                                     controller.D))
    nc = Ac.shape[0] if Ac.size else 0
    b = B[:, [ir]]
    # x' = A x + b (Cc xc + Dc (Cs x + Ds w)) + By w ; xc' = Ac xc + Bc (Cs x + Ds w)
    Acl = np.block([[A + b @ Dc @ Cs, b @ Cc], [Bc @ Cs, Ac]]) if nc else A + b @ Dc @ Cs
    Bcl = np.vstack([B[:, iy] + b @ Dc @ Ds, Bc @ Ds]) if nc else B[:, iy] + b @ Dc @ Ds
    n = Acl.shape[0]
    acc = m.linearise(pass_through_parameters(m), outputs=("body_acceleration",))
    ca_row = np.hstack([acc.C[:, keep], np.zeros((1, nc))])
    assert np.all(acc.D[:, iy] == 0)
    sp_row = np.hstack([C[ns:ns + 1], np.zeros((1, nc))])
    Af, Bf, Cu, Du = SHAPING.state_space()
    Aw, Bw, Cw, _ = wk_state_space()
    k, q = Af.shape[0], Aw.shape[0]
    Aa = np.block([[Acl, Bcl @ Cu, np.zeros((n, q))], [np.zeros((k, n)), Af, np.zeros((k, q))],
                   [Bw @ ca_row, np.zeros((q, k)), Aw]])
    Ga = np.vstack([Bcl @ Du, Bf, np.zeros((q, 1))])
    P = sl.solve_continuous_lyapunov(Aa, -Ga @ Ga.T)
    cw = np.hstack([np.zeros((1, n + k)), Cw])
    cx = np.hstack([sp_row, np.zeros((1, k + q))])
    return float(np.sqrt((cw @ P @ cw.T)[0, 0])), float(np.sqrt((cx @ P @ cx.T)[0, 0]))


def test_lqr_realised_from_the_gears_outputs_is_the_bound(bound):
    """The full-information LQR of the report (runway state from the tyre) closes the linearised gear at the bound."""
    m = Model("active")
    wk, spool = _closed_stationary(m, lqr_controller(m, bound))
    assert wk == pytest.approx(bound.lqr_wk_rms, rel=1e-6)
    assert spool == pytest.approx(bound.rms_spool_m, rel=1e-6)


@pytest.fixture(scope="module")
def study():
    return limit_study("active")


@pytest.mark.slow
def test_no_controller_beats_the_bound_at_its_own_spool_rms(study):
    """A bound that a controller beats is a bug: every row >= the LQR bound at its own σ(xv)."""
    b = study.bound
    for key, r in study.rows.items():
        floor = b.at(r["stationary_rms_spool_m"]) if r["stationary_rms_spool_m"] > 0 else b.passive_wk_rms
        assert r["bound_at_own_spool_m_s2"] == pytest.approx(floor, rel=1e-12)
        assert r["stationary_wk_rms_m_s2"] >= floor * (1 - 1e-9), key
    assert b.lqg_wk_rms >= b.lqr_wk_rms * (1 - 1e-9)


@pytest.mark.slow
def test_realisable_controller_within_ten_percent_of_the_lqg_bound(study):
    b, rows = study.bound, study.rows
    free = rows["unconstrained"]
    assert free["stationary_rms_spool_m"] <= b.rms_spool_m * (1 + 1e-6)          # the same budget
    assert free["stationary_wk_rms_m_s2"] <= 1.10 * b.lqg_wk_rms                  # measured: 0.6 % above
    assert rows["recommended"]["stationary_wk_rms_m_s2"] >= free["stationary_wk_rms_m_s2"] * (1 - 1e-6)


@pytest.mark.slow
def test_recommended_design_beats_passive_everywhere_when_the_bound_says_it_can(study):
    b, rows = study.bound, study.rows
    assert b.improvement_over_passive >= 0.15                                     # measured 20.4 %
    rec, passive = rows["recommended"], rows["passive"]
    for key in ("stationary_wk_rms_m_s2", "random_wk_rms_m_s2", "bump_wk_rms_m_s2"):
        assert rec[key] < passive[key], key


@pytest.mark.slow
def test_realisable_designs_hold_their_constraints_by_independent_figures(study):
    m = Model("active")
    for key, d in study.designs.items():
        assert d.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"), key
        p = m.params(require_stable=0.0).replace(**selection(m, REALISABLE_FEEDBACK[0]), **d.values)
        lin = m.linearise(p, outputs=("body_acceleration",))
        iy = [lin.input_names.index("y"), lin.input_names.index("y_dot")]
        # the frequency-domain integral on the whole loop (no reduction) equals the table's Lyapunov figure
        assert wk_rms_by_frequency(lin.A, lin.B[:, iy], lin.C, shaping=SHAPING) == pytest.approx(
            study.rows[key]["stationary_wk_rms_m_s2"], rel=1e-6)
        A = reduce(loop_basis(lin), lin.A)[0]
        full = np.linalg.eigvals(lin.A)
        assert np.sum(np.abs(full) < 1e-9) == lin.A.shape[0] - A.shape[0]     # only exact zeros removed
        assert np.linalg.eigvals(A).real.max() < -0.1 + 1e-6                   # the decay margin
        if key == "recommended":
            assert damping_ratios(A).min() >= 0.25 - 1e-6
