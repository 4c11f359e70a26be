# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: shimmy_somieski_nonlinear
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Nose-gear shimmy with saturating tyre, freeplay and friction (Somieski 1997).

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['shimmy_somieski_nonlinear']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (6):
    0   psi              [rad]  wheel-fork: torsion angle about the strut axis, heading right positive
    1   psi_dot          [rad/s]  rate of psi
    2   y                [m]  tyre: lateral deflection of the contact (stretched string)
    3   E_tyre           [J]  work of the tyre (side force, aligning and tread moments) on the fork
    4   E_damper         [J]  energy dissipated by the shimmy damper
    5   E_friction       [J]  energy dissipated by the Coulomb friction

Inputs u (1):
    0   M_ext            [N*m]  external moment about the strut axis

Parameters p (18 scalars):
    0   Iz               [kg*m^2]  inertia of wheel and fork about the strut axis
    1   e                [m]  mechanical trail (contact centre behind the strut axis)
    2   c                [N*m/rad]  torsional stiffness of the fork about the strut axis
    3   delta_c          [rad]  torsional-stiffness freeplay half-width (centred dead band)
    4   eps_f            [rad]  regularisation width of the freeplay dead bands
    5   k                [N*m*s/rad]  shimmy-damper torsional damping
    6   delta_d          [rad]  shimmy-damper freeplay half-width (centred dead band)
    7   M_f              [N*m]  Coulomb friction moment about the strut axis
    8   w_f              [rad/s]  regularisation rate of the Coulomb friction
    9   sigma            [m]  tyre relaxation length
    10  a                [m]  half contact length of the tyre
    11  cF_alpha         [1/rad]  side-force derivative per unit vertical load
    12  cM_alpha         [m/rad]  aligning-moment derivative per unit vertical load
    13  kappa            [N*m^2/rad]  tread-width moment coefficient
    14  Fz               [N]  vertical tyre load
    15  V                [m/s]  forward (taxi) speed
    16  alpha_s          [rad]  slip angle beyond which the side force saturates
    17  alpha_g          [rad]  slip angle beyond which the aligning moment vanishes

Outputs of build_dynamics() besides ``xdot``:
    0   torsion_angle    [rad]  torsion angle psi of the wheel-fork
    1   torsion_acceleration [rad/s^2]  torsion acceleration psi''
    2   slip_angle       [rad]  tyre slip angle y/sigma
    3   side_force       [N]  tyre side force, right positive
    4   aligning_moment  [N*m]  tyre aligning moment
    5   damper_moment    [N*m]  shimmy-damper moment about the strut axis
    6   friction_moment  [N*m]  Coulomb friction moment about the strut axis

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'shimmy_somieski_nonlinear'
TITLE = 'Nose-gear shimmy with saturating tyre, freeplay and friction (Somieski 1997)'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = False
INTEGRATOR = 'cvodes'
COORDINATES = ('psi',)
STATES = (
    ('psi', 'rad', 'wheel-fork: torsion angle about the strut axis, heading right positive'),
    ('psi_dot', 'rad/s', 'rate of psi'),
    ('y', 'm', 'tyre: lateral deflection of the contact (stretched string)'),
    ('E_tyre', 'J', 'work of the tyre (side force, aligning and tread moments) on the fork'),
    ('E_damper', 'J', 'energy dissipated by the shimmy damper'),
    ('E_friction', 'J', 'energy dissipated by the Coulomb friction'),
)
INPUTS = (
    ('M_ext', 'N*m', 'external moment about the strut axis'),
)
PARAMETERS = (
    ('Iz', 'kg*m^2', 'inertia of wheel and fork about the strut axis'),
    ('e', 'm', 'mechanical trail (contact centre behind the strut axis)'),
    ('c', 'N*m/rad', 'torsional stiffness of the fork about the strut axis'),
    ('delta_c', 'rad', 'torsional-stiffness freeplay half-width (centred dead band)'),
    ('eps_f', 'rad', 'regularisation width of the freeplay dead bands'),
    ('k', 'N*m*s/rad', 'shimmy-damper torsional damping'),
    ('delta_d', 'rad', 'shimmy-damper freeplay half-width (centred dead band)'),
    ('M_f', 'N*m', 'Coulomb friction moment about the strut axis'),
    ('w_f', 'rad/s', 'regularisation rate of the Coulomb friction'),
    ('sigma', 'm', 'tyre relaxation length'),
    ('a', 'm', 'half contact length of the tyre'),
    ('cF_alpha', '1/rad', 'side-force derivative per unit vertical load'),
    ('cM_alpha', 'm/rad', 'aligning-moment derivative per unit vertical load'),
    ('kappa', 'N*m^2/rad', 'tread-width moment coefficient'),
    ('Fz', 'N', 'vertical tyre load'),
    ('V', 'm/s', 'forward (taxi) speed'),
    ('alpha_s', 'rad', 'slip angle beyond which the side force saturates'),
    ('alpha_g', 'rad', 'slip angle beyond which the aligning moment vanishes'),
)
OUTPUTS = (
    ('torsion_angle', 'rad', 'torsion angle psi of the wheel-fork'),
    ('torsion_acceleration', 'rad/s^2', "torsion acceleration psi''"),
    ('slip_angle', 'rad', 'tyre slip angle y/sigma'),
    ('side_force', 'N', 'tyre side force, right positive'),
    ('aligning_moment', 'N*m', 'tyre aligning moment'),
    ('damper_moment', 'N*m', 'shimmy-damper moment about the strut axis'),
    ('friction_moment', 'N*m', 'Coulomb friction moment about the strut axis'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'Iz': (1.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'e': (0.1, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'c': (100000.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'delta_c': (0.0, '>= 0', 'assumed: 0, no freeplay'),
    'eps_f': (0.0001, '> 0', 'assumed: 1e-4 rad, a fiftieth of the 0.5 deg freeplay of a worn gear'),
    'k': (50.0, '>= 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'delta_d': (0.0, '>= 0', 'assumed: 0, no freeplay (a worn gear: 0.5 deg)'),
    'M_f': (0.0, '>= 0', 'assumed: 0, no dry friction'),
    'w_f': (0.01, '> 0', 'assumed: 1e-2 rad/s, a thousandth of the torsion rate on a 1 deg, 50 Hz cycle'),
    'sigma': (0.3, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'a': (0.1, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'cF_alpha': (20.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'cM_alpha': (2.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'kappa': (270.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'Fz': (9000.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'V': (50.0, '> 0', 'assumed: mid-range of the 5-100 m/s benchmark envelope'),
    'alpha_s': (0.08726646259971647, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'alpha_g': (0.17453292519943295, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('shimmy_somieski_nonlinear',)
KIND = 'shimmy'
TRAITS = ()
EXTRA = {'shimmy': {'speed': 'V', 'damping': 'k', 'load': 'Fz', 'torsion': 'psi', 'envelope_m_s': (5.0, 100.0), 'small_angle_rad': 0.17453292519943295, 'energy': {'input': 'E_tyre', 'dissipated': ['E_damper', 'E_friction']}}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:torsion_spring': '- c \\left(\\psi + \\frac{\\sqrt{eps_{f}^{2} + \\left(- \\delta_{c} + \\psi\\right)^{2}}}{2} - \\frac{\\sqrt{eps_{f}^{2} + \\left(\\delta_{c} + \\psi\\right)^{2}}}{2}\\right)',
    'force:shimmy_damper': '- k \\dot{\\psi} \\left(\\frac{- \\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(- \\delta_{d} + \\psi\\right)^{2}}} - \\frac{\\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(\\delta_{d} + \\psi\\right)^{2}}} + 1\\right)',
    'force:friction': '- M_{f} \\tanh{\\left(\\frac{\\dot{\\psi}}{w_{f}} \\right)}',
    'force:tyre': 'Fz cF_{\\alpha} \\min\\left(\\alpha_{s}, \\max\\left(- \\alpha_{s}, \\frac{y}{\\sigma}\\right)\\right),\\; \\begin{cases} - \\frac{Fz \\alpha_{g} cM_{\\alpha} \\sin{\\left(\\frac{\\pi y}{\\alpha_{g} \\sigma} \\right)}}{\\pi} & \\text{for}\\: \\alpha_{g} > \\left|{\\frac{y}{\\sigma}}\\right| \\\\0 & \\text{otherwise} \\end{cases} - \\frac{\\kappa \\dot{\\psi}}{V}',
    'force:moment': 'M_{ext}',
    'eom': '\\begin{aligned}Iz\\,\\ddot{\\psi} &= - Fz cF_{\\alpha} e \\min\\left(\\alpha_{s}, \\max\\left(- \\alpha_{s}, \\frac{y}{\\sigma}\\right)\\right) + M_{ext} - M_{f} \\tanh{\\left(\\frac{\\dot{\\psi}}{w_{f}} \\right)} - c \\left(\\psi + \\frac{\\sqrt{eps_{f}^{2} + \\left(- \\delta_{c} + \\psi\\right)^{2}}}{2} - \\frac{\\sqrt{eps_{f}^{2} + \\left(\\delta_{c} + \\psi\\right)^{2}}}{2}\\right) - k \\dot{\\psi} \\left(\\frac{- \\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(- \\delta_{d} + \\psi\\right)^{2}}} - \\frac{\\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(\\delta_{d} + \\psi\\right)^{2}}} + 1\\right) + \\begin{cases} - \\frac{Fz \\alpha_{g} cM_{\\alpha} \\sin{\\left(\\frac{\\pi y}{\\alpha_{g} \\sigma} \\right)}}{\\pi} & \\text{for}\\: \\alpha_{g} > \\left|{\\frac{y}{\\sigma}}\\right| \\\\0 & \\text{otherwise} \\end{cases} - \\frac{\\kappa \\dot{\\psi}}{V}\\end{aligned}',
}


def table_sizes(tables=None):
    """Knot count per table: ``TABLE_SIZES`` with ``tables`` ({name: N}, N >= 2) applied."""
    sizes = dict(TABLE_SIZES)
    for name, n in (tables or {}).items():
        if name not in sizes:
            raise ValueError(f"model {NAME!r} has no table {name!r}; tables: {sorted(sizes)}")
        if isinstance(n, bool) or int(n) != n or n < 2:
            raise ValueError(f"table {name!r} needs a whole number >= 2 of knots, got {n!r}")
        sizes[name] = int(n)
    return sizes


def build_dynamics(tables=None):
    """Named CasADi Function ``f(t, x, u, p) -> (xdot, <outputs>)``; ``tables``: knots per table."""
    table_sizes(tables)
    _t = ca.SX.sym('t', 1)
    _x = ca.SX.sym('x', 6)
    _u = ca.SX.sym('u', 1)
    _p = ca.SX.sym('p', 18)
    psi = _x[0]
    psi_dot = _x[1]
    y = _x[2]
    E_tyre = _x[3]
    E_damper = _x[4]
    E_friction = _x[5]
    M_ext = _u[0]
    Iz = _p[0]
    e = _p[1]
    c = _p[2]
    delta_c = _p[3]
    eps_f = _p[4]
    k = _p[5]
    delta_d = _p[6]
    M_f = _p[7]
    w_f = _p[8]
    sigma = _p[9]
    a = _p[10]
    cF_alpha = _p[11]
    cM_alpha = _p[12]
    kappa = _p[13]
    Fz = _p[14]
    V = _p[15]
    alpha_s = _p[16]
    alpha_g = _p[17]
    t = _t[0]
    _w0 = (1.0/Iz)
    _w1 = (kappa*psi_dot/(V))
    _w2 = (M_f*ca.tanh((psi_dot/(w_f))))
    _w3 = (y/(sigma))
    _w4 = (Fz*cF_alpha*ca.fmin(alpha_s, ca.fmax(_w3, (-alpha_s))))
    _w5 = (_w4*e)
    _w6 = ca.constpow(eps_f, 2)
    _w7 = (-psi)
    _w8 = ca.if_else((alpha_g > ca.fabs(_w3)), (-(Fz*alpha_g*cM_alpha*ca.sin((3.141592653589793*_w3/(alpha_g)))/(3.141592653589793))), 0.0)
    _w9 = (delta_d + psi)
    _w10 = ((-_w7) + (-delta_d))
    _w11 = (1.0 + ((1.0/2.0)*_w10/(ca.sqrt((_w6 + ca.constpow(_w10, 2))))) + ((-1.0/2.0)*_w9/(ca.sqrt((_w6 + ca.constpow(_w9, 2))))))
    _w12 = (k*psi_dot)
    _w13 = (_w0*c)
    _w14 = (_w0*_w12)
    _w15 = (2.0*psi)
    _w16 = (_w15*delta_c)
    _w17 = (_w6 + ca.constpow(psi, 2))
    _w18 = (_w17 + ca.constpow(delta_c, 2))
    _w19 = (_w15*delta_d)
    _w20 = (_w17 + ca.constpow(delta_d, 2))
    _w21 = ca.power((_w20 + (-_w19)), (-1.0/2.0))
    _w22 = ca.power((_w19 + _w20), (-1.0/2.0))
    _w23 = ((1.0/2.0)*_w12)
    _w24 = (_w23*delta_d)
    _w25 = (_w23*psi)
    xdot = ca.vertcat(
        psi_dot,
        (_w0*(_w8 + M_ext + (-_w1) + (-_w2) + (-_w5) + (-(_w11*_w12)) + (-(c*(psi + ((1.0/2.0)*ca.sqrt((_w6 + ca.constpow(((-_w7) + (-delta_c)), 2)))) + ((-1.0/2.0)*ca.sqrt((_w6 + ca.constpow((delta_c + psi), 2))))))))),
        ((V*psi) + (-(_w3*V)) + (-(psi_dot*(a + (-e))))),
        ((psi_dot*(_w8 + (-_w1))) + (-(_w5*psi_dot))),
        (_w11*k*ca.constpow(psi_dot, 2)),
        (_w2*psi_dot))
    torsion_angle = psi
    torsion_acceleration = ((-_w14) + (_w0*_w8) + (_w0*M_ext) + (-(_w0*_w1)) + (-(_w0*_w2)) + (-(_w0*_w5)) + (-(_w13*psi)) + ((-1.0/2.0)*_w13*ca.sqrt((_w18 + (-_w16)))) + ((1.0/2.0)*_w0*c*ca.sqrt((_w16 + _w18))) + ((-1.0/2.0)*_w14*_w21*psi) + ((1.0/2.0)*_w0*_w21*delta_d*k*psi_dot) + ((1.0/2.0)*_w0*_w22*delta_d*k*psi_dot) + ((1.0/2.0)*_w0*_w22*k*psi*psi_dot))
    slip_angle = _w3
    side_force = _w4
    aligning_moment = _w8
    damper_moment = ((-_w12) + (_w21*_w24) + (_w22*_w24) + (_w22*_w25) + (-(_w21*_w25)))
    friction_moment = (-_w2)
    return ca.Function(
        'shimmy_somieski_nonlinear',
        [_t, _x, _u, _p],
        [xdot, torsion_angle, torsion_acceleration, slip_angle, side_force, aligning_moment, damper_moment, friction_moment],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'torsion_angle', 'torsion_acceleration', 'slip_angle', 'side_force', 'aligning_moment', 'damper_moment', 'friction_moment'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: xdot differentiated by CasADi AD (exact)."""
    f = build_dynamics(tables)
    _x, _u, _p = ca.SX.sym('x', f.size1_in(1)), ca.SX.sym('u', f.size1_in(2)), ca.SX.sym('p', f.size1_in(3))
    xdot = f(0, _x, _u, _p)[0]
    return ca.Function('shimmy_somieski_nonlinear_jacobians', [_x, _u, _p], [ca.jacobian(xdot, _x), ca.jacobian(xdot, _u)],
                       ['x', 'u', 'p'], ['A', 'B'])
