"""optimise_pid with the RMS, peak (epigraph) and weighted objectives (the seed's constraint set: decay
margin only, never-saturating command): convergence and gain over ZN."""

import numpy as np
import pytest

from sim import Bump, simulate
from sim.active.optimise import optimise_pid


def _independent(objective, r, wd):
    """The objective recomputed from a 1 ms re-simulation (trapezoid / node max)."""
    acc, z1 = r.outputs["body_acceleration"], r.states["z1"]
    if objective == "rms":
        return np.sqrt(np.trapezoid(acc ** 2, r.t) / (r.t[-1] - r.t[0]))
    if objective == "peak":
        return np.abs(acc).max()
    return np.trapezoid(acc ** 2 + wd * z1 ** 2, r.t)


@pytest.mark.slow
@pytest.mark.parametrize("objective", ["rms", "peak", "weighted"])
def test_objective_converges_and_beats_zn(objective):
    r = optimise_pid(objective=objective, damping_floor=None, settle_window=None, command_headroom=1.0)
    assert r.success and r.status == "Solve_Succeeded", f"{objective}: {r.status}"
    assert r.objective_name == objective
    assert r.objective < r.objective_zn * (1 - 0.05), \
        f"{objective}: optimised {r.objective:.5g} not 5 % better than ZN {r.objective_zn:.5g}"
    res = simulate("active", runway=Bump(0.10), t_end=10.0, Kp=r.kp, Ki=r.ki, Kd=r.kd)
    # weighted: w_d (ω_b² z1)² with ω_b the passive body-mode frequency (eigenvalues of the passive model)
    wb = simulate("passive", t_end=0.01).metrics().body_mode_natural_frequency_rad_s
    got = _independent(objective, res, wb ** 4)
    # 1 ms grid vs the NLP's 2 ms nodes: a peak between nodes may be a little higher
    assert got == pytest.approx(r.objective, rel=5e-3), f"{objective}: NLP {r.objective} vs re-simulation {got}"
    assert np.abs(res.outputs["stroke"]).max() <= 0.15
    assert np.abs(res.outputs["control_raw"]).max() <= 2e-3 * 1.01, "spool command beyond xv_max"
    lam = np.linalg.eigvals(res.model.linearise(res.params).A)
    assert lam.real.max() < -0.1 + 1e-4, f"{objective}: linearised loop margin violated: {lam.real.max()}"
