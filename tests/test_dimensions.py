"""The dimension check of every derivation (derive.dimensions, issue 29): each element force in N, each
generalised force in N (heave) or N·m (rotation), each state equation in its state's unit per second.

Every bundled model passes; three wrong descriptions built from derive's own elements are refused
naming the element and the dimension found; and the dimension of a correct force is computed
exactly (an independent reference: kg·m·s⁻² written out here).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import pytest
import sympy as sp

from derive.assemble import assemble
from derive.catalog import MODELS
from derive.description import ModelDescription
from derive.dimensions import DimensionError, _units, _Walker, check_dimensions
from derive.elements import Damper, Ground, Spring, Tyre
from derive.kinematics import Kinematics, Point
from derive.models.quarter import BODY, WHEEL, c1, c2, k1, k2
from derive.symbols import Quantity, param


#: models whose assembly alone takes seconds (the servo jack's flow is solved symbolically); every
#: `landing-gear regenerate` runs the check on them too
_SLOW = {"quarter_active_servo_pid", "aircraft_pitch_active"}


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n in _SLOW else n for n in MODELS])
def test_every_bundled_model_passes(name):
    check_dimensions(assemble(MODELS[name]()))


@dataclass(frozen=True)
class CubicSpring(Spring):
    """F = k3·s³ (a user element)."""

    LINEAR_FORCE = False
    k3: Quantity = None

    def force(self, kin):
        return self.k3.symbol * self.compression(kin) ** 3

    def parameters(self):
        return [self.k3]


def _quarter(strut, tyre=None, **kw):
    tyre = tyre or Tyre("tyre", Point("z2"), Ground("y"), k=k2, c=c2)
    return ModelDescription(name="wrong_quarter", title="dimension test", bodies=(BODY, WHEEL),
                            elements=(*strut, tyre), **kw)


def _refusal(desc) -> str:
    with pytest.raises(DimensionError) as info:
        check_dimensions(assemble(desc))
    return str(info.value)


def test_a_stiffness_declared_in_a_speed_unit_is_refused():
    desc = _quarter((Spring("strut_spring", Point("z1"), Point("z2"), k=k1),
                     Damper("strut_damper", Point("z1"), Point("z2"), c=c1)),
                    parameter_overrides={"k1": {"unit": "m/s"}})
    msg = _refusal(desc)
    # (m/s)·m = m² s⁻¹
    assert "element 'strut_spring' (Spring): force k1*(-z1 + z2) has dimension [m^2 s^-1], expected force [N]" in msg


def test_a_cubic_stiffness_declared_in_n_per_m_is_refused():
    k3 = param("k3", "N/m", "cubic strut stiffness (wrong unit: N/m^3)", 5e10, "assumed: test")
    desc = _quarter((CubicSpring("strut", Point("z1"), Point("z2"), k3=k3),
                     Damper("strut_damper", Point("z1"), Point("z2"), c=c1)))
    msg = _refusal(desc)
    # (N/m)·m³ = kg m³ s⁻²
    assert "element 'strut' (CubicSpring): force k3*(-z1 + z2)**3 has dimension [kg m^3 s^-2], " \
           "expected force [N]" in msg
    # with N/m^3 it passes
    check_dimensions(assemble(_quarter((CubicSpring("strut", Point("z1"), Point("z2"),
                                                    k3=dataclasses.replace(k3, unit="N/m^3")),
                                        Damper("strut_damper", Point("z1"), Point("z2"), c=c1)))))


def test_a_damping_coefficient_declared_in_n_per_m_is_refused():
    c = dataclasses.replace(c1, unit="N/m")
    desc = _quarter((Spring("strut_spring", Point("z1"), Point("z2"), k=k1),
                     Damper("strut_damper", Point("z1"), Point("z2"), c=c)))
    msg = _refusal(desc)
    # (N/m)·(m/s) = kg m s⁻³
    assert "element 'strut_damper' (Damper): force c1*(-z1_dot + z2_dot) has dimension [kg m s^-3], " \
           "expected force [N]" in msg
    # in a sum (the tyre's k δ + c δ') the two terms disagree
    msg = _refusal(_quarter((Spring("strut_spring", Point("z1"), Point("z2"), k=k1),),
                            Tyre("tyre", Point("z2"), Ground("y"), k=k2, c=dataclasses.replace(c2, unit="N/m"))))
    assert "element 'tyre' (Tyre): force" in msg and "terms of different dimension" in msg
    assert "force [N]" in msg and "[kg m s^-3]" in msg


def test_a_wrong_mass_unit_is_refused_in_the_equation_of_motion():
    desc = _quarter((Spring("strut_spring", Point("z1"), Point("z2"), k=k1),),
                    parameter_overrides={"m1": {"unit": "N"}})
    msg = _refusal(desc)
    assert "equation of motion of 'z1_dot'" in msg and "expected [m s^-2]" in msg


def test_the_dimension_of_a_correct_force_is_exactly_the_newton():
    desc = _quarter((Spring("strut_spring", Point("z1"), Point("z2"), k=k1),
                     Damper("strut_damper", Point("z1"), Point("z2"), c=c1)))
    model = assemble(desc)
    walk = _Walker(*_units(model))
    kin = Kinematics(desc.bodies)
    newton = (("[length]", 1), ("[mass]", 1), ("[time]", -2))
    for e in desc.elements:
        assert walk(e.force(kin)) == newton, e.name
    # and of pieces: a stiffness, a transcendental argument that is not dimensionless
    assert walk(k1.symbol) == (("[mass]", 1), ("[time]", -2))
    assert walk(sp.sqrt(k1.symbol / BODY.mass.symbol)) == (("[time]", -1),)
    with pytest.raises(Exception, match="argument of tanh must be dimensionless"):
        walk(sp.tanh(sp.Symbol("z1", real=True)))
