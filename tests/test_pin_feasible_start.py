"""`optimise --drop` above the design sink speed: IPOPT starts from a pin that meets the stroke
limit (issue 29, class 5); at the default 3.05 m/s the optimum is the parent commit's."""

from __future__ import annotations

import numpy as np
import pytest

from sim.oleo.drop import drop_test, oleo_model
from sim.oleo.pin import optimise_pin

#: the parent commit's (d86fe2f) optimum at 3.05 m/s, measured in the same session [m^2], [N]
PARENT_AREAS_305 = [0.00022485733735598648, 0.00031467907982681096, 0.00037262767676486593, 0.0003882609229249973,
                    0.0003794750588611661, 0.00032097840548358717, 0.00027875869969275837, 0.00025773080242462253,
                    0.0002374676401277171, 0.00021720447794013157]
PARENT_PEAK_305 = 108243.85657652827


def test_the_default_sink_speed_gives_the_parents_optimum():
    r = optimise_pin("nonlinear")
    np.testing.assert_allclose(r.areas, PARENT_AREAS_305, rtol=1e-6)
    assert r.optimised.peak_strut_force == pytest.approx(PARENT_PEAK_305, rel=1e-6)


@pytest.mark.slow
@pytest.mark.parametrize("limit", [None, 0.9])
def test_a_sink_speed_above_the_design_converges_within_the_stroke_limit(limit):
    m = oleo_model("nonlinear")
    base = m.params(None)
    r = optimise_pin(m, sink_speed=3.66, stroke_limit=limit)
    assert r.status == "Solve_Succeeded"
    bound = (0.95 if limit is None else limit) * base.s_max
    assert r.optimised.max_stroke <= bound * (1 + 1e-3)
    # independent reference: the constant net orifice of 1.6e-4 m^2 meets the limit; the optimum beats it
    const = base.with_orifice_profile(base.pin_strokes, np.full(len(base.pin_strokes), 1.6e-4))
    ref = drop_test(m, const, sink_speed=3.66)
    assert ref.max_stroke <= bound
    assert r.optimised.peak_strut_force < ref.peak_strut_force
