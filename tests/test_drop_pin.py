"""Metering-pin optimisation (SPEC §6, issue 4): IPOPT over the RK4 drop test, CVODES check."""

import numpy as np
import pytest

from sim.oleo.pin import optimise_pin


@pytest.mark.slow
def test_optimised_pin_limits_stroke_and_raises_efficiency():
    r = optimise_pin()
    base, opt = r.baseline, r.optimised
    assert r.status == "Solve_Succeeded", r.status
    assert len(r.areas) >= 8 and np.all(r.areas > 0)
    assert opt.max_stroke <= 0.95 * opt.params.s_max, f"stroke {opt.max_stroke} m"
    assert base.strut_efficiency < 0.85, f"baseline efficiency {base.strut_efficiency}"
    assert opt.strut_efficiency > 0.85, f"optimised efficiency {opt.strut_efficiency}"
    assert opt.peak_strut_force < base.peak_strut_force
    # the RK4 discretisation of the NLP agrees with the independent CVODES check
    assert r.nlp_peak_force == pytest.approx(opt.peak_strut_force, rel=5e-3)
    # smooth: second differences within the bound (0.5 Ao)
    assert np.max(np.abs(np.diff(r.areas, 2))) <= 0.5 * base.params.Ao * (1 + 1e-6)
