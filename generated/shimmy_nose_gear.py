# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: shimmy_nose_gear
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Nose-gear shimmy of the bundled aircraft: torsion, lateral bending, rake, saturating tyre.

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['shimmy_nose_gear']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (9):
    0   psi              [rad]  nose wheel-fork: torsion angle about the strut axis, heading right positive
    1   u                [m]  nose wheel-fork: lateral deflection of the axle, right positive
    2   psi_dot          [rad/s]  rate of psi
    3   u_dot            [m/s]  rate of u
    4   y                [m]  tyre: lateral deflection of the contact (stretched string)
    5   E_tyre           [J]  work of the tyre (side force, aligning and tread moments) on the fork
    6   E_damper         [J]  energy dissipated by the shimmy damper
    7   E_friction       [J]  energy dissipated by the Coulomb friction
    8   E_lateral        [J]  energy dissipated by the lateral structural damping

Inputs u (1):
    0   M_ext            [N*m]  external moment about the strut axis

Parameters p (22 scalars):
    0   Iz_ng            [kg*m^2]  nose gear: inertia of wheels and fork about the strut axis
    1   m_u_ng           [kg]  nose gear: effective lateral mass at the axle
    2   e_ng             [m]  nose gear: mechanical trail
    3   rake_ng          [rad]  nose gear: rake angle of the strut axis
    4   c_ng             [N*m/rad]  nose gear: torsional stiffness (torsion links)
    5   delta_c          [rad]  torsional-stiffness freeplay half-width (centred dead band)
    6   eps_f            [rad]  regularisation width of the freeplay dead bands
    7   k_ng             [N*m*s/rad]  nose gear: shimmy-damper torsional damping
    8   delta_d          [rad]  shimmy-damper freeplay half-width (centred dead band)
    9   M_f              [N*m]  Coulomb friction moment about the strut axis
    10  w_f              [rad/s]  regularisation rate of the Coulomb friction
    11  k_u_ng           [N/m]  nose gear: lateral bending stiffness of the strut at the axle
    12  c_u_ng           [N*s/m]  nose gear: lateral structural damping at the axle
    13  sigma_ng         [m]  nose gear: tyre relaxation length
    14  a_ng             [m]  nose gear: half contact length
    15  cF_ng            [1/rad]  nose gear: side-force derivative per unit vertical load
    16  cM_ng            [m/rad]  nose gear: aligning-moment derivative per unit vertical load
    17  kappa_ng         [N*m^2/rad]  nose gear: tread-width moment coefficient
    18  Fz_ng            [N]  nose gear: vertical load on the nose wheels
    19  V_ng             [m/s]  nose gear: forward speed
    20  alpha_s          [rad]  slip angle beyond which the side force saturates
    21  alpha_g          [rad]  slip angle beyond which the aligning moment vanishes

Outputs of build_dynamics() besides ``xdot``:
    0   torsion_angle    [rad]  torsion angle psi of the wheel-fork
    1   lateral_deflection [m]  lateral deflection u of the axle
    2   slip_angle       [rad]  tyre slip angle y/sigma
    3   side_force       [N]  tyre side force, right positive
    4   aligning_moment  [N*m]  tyre aligning moment
    5   damper_moment    [N*m]  shimmy-damper moment about the strut axis

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'shimmy_nose_gear'
TITLE = 'Nose-gear shimmy of the bundled aircraft: torsion, lateral bending, rake, saturating tyre'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = False
INTEGRATOR = 'cvodes'
COORDINATES = ('psi', 'u')
STATES = (
    ('psi', 'rad', 'nose wheel-fork: torsion angle about the strut axis, heading right positive'),
    ('u', 'm', 'nose wheel-fork: lateral deflection of the axle, right positive'),
    ('psi_dot', 'rad/s', 'rate of psi'),
    ('u_dot', 'm/s', 'rate of u'),
    ('y', 'm', 'tyre: lateral deflection of the contact (stretched string)'),
    ('E_tyre', 'J', 'work of the tyre (side force, aligning and tread moments) on the fork'),
    ('E_damper', 'J', 'energy dissipated by the shimmy damper'),
    ('E_friction', 'J', 'energy dissipated by the Coulomb friction'),
    ('E_lateral', 'J', 'energy dissipated by the lateral structural damping'),
)
INPUTS = (
    ('M_ext', 'N*m', 'external moment about the strut axis'),
)
PARAMETERS = (
    ('Iz_ng', 'kg*m^2', 'nose gear: inertia of wheels and fork about the strut axis'),
    ('m_u_ng', 'kg', 'nose gear: effective lateral mass at the axle'),
    ('e_ng', 'm', 'nose gear: mechanical trail'),
    ('rake_ng', 'rad', 'nose gear: rake angle of the strut axis'),
    ('c_ng', 'N*m/rad', 'nose gear: torsional stiffness (torsion links)'),
    ('delta_c', 'rad', 'torsional-stiffness freeplay half-width (centred dead band)'),
    ('eps_f', 'rad', 'regularisation width of the freeplay dead bands'),
    ('k_ng', 'N*m*s/rad', 'nose gear: shimmy-damper torsional damping'),
    ('delta_d', 'rad', 'shimmy-damper freeplay half-width (centred dead band)'),
    ('M_f', 'N*m', 'Coulomb friction moment about the strut axis'),
    ('w_f', 'rad/s', 'regularisation rate of the Coulomb friction'),
    ('k_u_ng', 'N/m', 'nose gear: lateral bending stiffness of the strut at the axle'),
    ('c_u_ng', 'N*s/m', 'nose gear: lateral structural damping at the axle'),
    ('sigma_ng', 'm', 'nose gear: tyre relaxation length'),
    ('a_ng', 'm', 'nose gear: half contact length'),
    ('cF_ng', '1/rad', 'nose gear: side-force derivative per unit vertical load'),
    ('cM_ng', 'm/rad', 'nose gear: aligning-moment derivative per unit vertical load'),
    ('kappa_ng', 'N*m^2/rad', 'nose gear: tread-width moment coefficient'),
    ('Fz_ng', 'N', 'nose gear: vertical load on the nose wheels'),
    ('V_ng', 'm/s', 'nose gear: forward speed'),
    ('alpha_s', 'rad', 'slip angle beyond which the side force saturates'),
    ('alpha_g', 'rad', 'slip angle beyond which the aligning moment vanishes'),
)
OUTPUTS = (
    ('torsion_angle', 'rad', 'torsion angle psi of the wheel-fork'),
    ('lateral_deflection', 'm', 'lateral deflection u of the axle'),
    ('slip_angle', 'rad', 'tyre slip angle y/sigma'),
    ('side_force', 'N', 'tyre side force, right positive'),
    ('aligning_moment', 'N*m', 'tyre aligning moment'),
    ('damper_moment', 'N*m', 'shimmy-damper moment about the strut axis'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'Iz_ng': (4.0, '> 0', 'assumed: two 15 kg wheels 0.2 m either side of the axis (1.2 kg m^2), their own yaw inertia and the fork'),
    'm_u_ng': (80.0, '> 0', 'assumed: lower strut, axle and two wheels'),
    'e_ng': (0.08, '> 0', 'assumed: typical nose-gear trail 0.05-0.15 m'),
    'rake_ng': (0.12217304763960307, '> 0', 'assumed: 7 deg, a common nose-gear rake'),
    'c_ng': (150000.0, '> 0', 'assumed: a 31 Hz torsion mode with Iz_ng'),
    'delta_c': (0.0, '>= 0', 'assumed: 0, no freeplay'),
    'eps_f': (0.0001, '> 0', 'assumed: 1e-4 rad, a fiftieth of the 0.5 deg freeplay of a worn gear'),
    'k_ng': (40.0, '>= 0', 'assumed: a small damper, below the design'),
    'delta_d': (0.0, '>= 0', 'assumed: 0, no freeplay (a worn gear: 0.5 deg)'),
    'M_f': (0.0, '>= 0', 'assumed: 0, no dry friction'),
    'w_f': (0.01, '> 0', 'assumed: 1e-2 rad/s, a thousandth of the torsion rate on a 1 deg, 50 Hz cycle'),
    'k_u_ng': (1200000.0, '> 0', 'assumed: a 20 Hz lateral bending mode with m_u_ng'),
    'c_u_ng': (600.0, '> 0', 'assumed: structural damping ratio 0.03'),
    'sigma_ng': (0.3, '> 0', 'assumed: about 1.4 tyre radii of a 22 x 6.5-10 tyre'),
    'a_ng': (0.08, '> 0', 'assumed: a 22 x 6.5-10 tyre at half the nose load'),
    'cF_ng': (12.0, '> 0', 'assumed: aircraft tyres 10-20 /rad'),
    'cM_ng': (1.0, '> 0', 'assumed: pneumatic trail 0.08 m'),
    'kappa_ng': (200.0, '> 0', "assumed: Somieski's 270 for one narrower tyre pair"),
    'Fz_ng': (21582.0, '> 0', 'assumed: the static nose-gear load of the bundled aircraft_full, 2200 kg x 9.81 m/s^2'),
    'V_ng': (40.0, '> 0', 'assumed: mid-range of the 5-75 m/s taxi-to-landing envelope'),
    'alpha_s': (0.08726646259971647, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'alpha_g': (0.17453292519943295, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('nose_gear',)
KIND = 'shimmy'
TRAITS = ()
EXTRA = {'shimmy': {'speed': 'V_ng', 'damping': 'k_ng', 'load': 'Fz_ng', 'torsion': 'psi', 'envelope_m_s': (5.0, 75.0), 'small_angle_rad': 0.17453292519943295, 'energy': {'input': 'E_tyre', 'dissipated': ['E_damper', 'E_friction', 'E_lateral']}}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:torsion_spring': '- c_{ng} \\left(\\psi + \\frac{\\sqrt{eps_{f}^{2} + \\left(- \\delta_{c} + \\psi\\right)^{2}}}{2} - \\frac{\\sqrt{eps_{f}^{2} + \\left(\\delta_{c} + \\psi\\right)^{2}}}{2}\\right)',
    'force:shimmy_damper': '- k_{ng} \\dot{\\psi} \\left(\\frac{- \\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(- \\delta_{d} + \\psi\\right)^{2}}} - \\frac{\\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(\\delta_{d} + \\psi\\right)^{2}}} + 1\\right)',
    'force:friction': '- M_{f} \\tanh{\\left(\\frac{\\dot{\\psi}}{w_{f}} \\right)}',
    'force:lateral_spring': '- k_{u ng} u',
    'force:lateral_damper': '- c_{u ng} \\dot{u}',
    'force:tyre': 'Fz_{ng} cF_{ng} \\min\\left(\\alpha_{s}, \\max\\left(- \\alpha_{s}, \\frac{y}{\\sigma_{ng}}\\right)\\right),\\; \\begin{cases} - \\frac{Fz_{ng} \\alpha_{g} cM_{ng} \\sin{\\left(\\frac{\\pi y}{\\alpha_{g} \\sigma_{ng}} \\right)}}{\\pi} & \\text{for}\\: \\alpha_{g} > \\left|{\\frac{y}{\\sigma_{ng}}}\\right| \\\\0 & \\text{otherwise} \\end{cases} - \\frac{\\kappa_{ng} \\dot{\\psi} \\cos{\\left(rake_{ng} \\right)}}{V_{ng}}',
    'force:moment': 'M_{ext}',
    'eom': '\\begin{aligned}Iz_{ng}\\,\\ddot{\\psi} &= - Fz_{ng} cF_{ng} e_{ng} \\cos{\\left(rake_{ng} \\right)} \\min\\left(\\alpha_{s}, \\max\\left(- \\alpha_{s}, \\frac{y}{\\sigma_{ng}}\\right)\\right) + M_{ext} - M_{f} \\tanh{\\left(\\frac{\\dot{\\psi}}{w_{f}} \\right)} - c_{ng} \\left(\\psi + \\frac{\\sqrt{eps_{f}^{2} + \\left(- \\delta_{c} + \\psi\\right)^{2}}}{2} - \\frac{\\sqrt{eps_{f}^{2} + \\left(\\delta_{c} + \\psi\\right)^{2}}}{2}\\right) - k_{ng} \\dot{\\psi} \\left(\\frac{- \\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(- \\delta_{d} + \\psi\\right)^{2}}} - \\frac{\\delta_{d} + \\psi}{2 \\sqrt{eps_{f}^{2} + \\left(\\delta_{d} + \\psi\\right)^{2}}} + 1\\right) + \\left(\\begin{cases} - \\frac{Fz_{ng} \\alpha_{g} cM_{ng} \\sin{\\left(\\frac{\\pi y}{\\alpha_{g} \\sigma_{ng}} \\right)}}{\\pi} & \\text{for}\\: \\alpha_{g} > \\left|{\\frac{y}{\\sigma_{ng}}}\\right| \\\\0 & \\text{otherwise} \\end{cases} - \\frac{\\kappa_{ng} \\dot{\\psi} \\cos{\\left(rake_{ng} \\right)}}{V_{ng}}\\right) \\cos{\\left(rake_{ng} \\right)} \\\\ m_{u ng}\\,\\ddot{u} &= Fz_{ng} cF_{ng} \\min\\left(\\alpha_{s}, \\max\\left(- \\alpha_{s}, \\frac{y}{\\sigma_{ng}}\\right)\\right) - c_{u ng} \\dot{u} - k_{u ng} u\\end{aligned}',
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
    _x = ca.SX.sym('x', 9)
    _u = ca.SX.sym('u', 1)
    _p = ca.SX.sym('p', 22)
    psi = _x[0]
    u = _x[1]
    psi_dot = _x[2]
    u_dot = _x[3]
    y = _x[4]
    E_tyre = _x[5]
    E_damper = _x[6]
    E_friction = _x[7]
    E_lateral = _x[8]
    M_ext = _u[0]
    Iz_ng = _p[0]
    m_u_ng = _p[1]
    e_ng = _p[2]
    rake_ng = _p[3]
    c_ng = _p[4]
    delta_c = _p[5]
    eps_f = _p[6]
    k_ng = _p[7]
    delta_d = _p[8]
    M_f = _p[9]
    w_f = _p[10]
    k_u_ng = _p[11]
    c_u_ng = _p[12]
    sigma_ng = _p[13]
    a_ng = _p[14]
    cF_ng = _p[15]
    cM_ng = _p[16]
    kappa_ng = _p[17]
    Fz_ng = _p[18]
    V_ng = _p[19]
    alpha_s = _p[20]
    alpha_g = _p[21]
    t = _t[0]
    _w0 = (M_f*ca.tanh((psi_dot/(w_f))))
    _w1 = ca.cos(rake_ng)
    _w2 = (y/(sigma_ng))
    _w3 = ca.fmin(alpha_s, ca.fmax(_w2, (-alpha_s)))
    _w4 = (_w3*Fz_ng*cF_ng)
    _w5 = ca.constpow(eps_f, 2)
    _w6 = (-psi)
    _w7 = (delta_d + psi)
    _w8 = ((-_w6) + (-delta_d))
    _w9 = (1.0 + ((1.0/2.0)*_w8/(ca.sqrt((_w5 + ca.constpow(_w8, 2))))) + ((-1.0/2.0)*_w7/(ca.sqrt((_w5 + ca.constpow(_w7, 2))))))
    _w10 = (k_ng*psi_dot)
    _w11 = (_w1*psi_dot)
    _w12 = ca.if_else((alpha_g > ca.fabs(_w2)), (-(Fz_ng*alpha_g*cM_ng*ca.sin((3.141592653589793*_w2/(alpha_g)))/(3.141592653589793))), 0.0)
    _w13 = (_w12 + (-(_w11*kappa_ng/(V_ng))))
    _w14 = (2.0*delta_d*psi)
    _w15 = (_w5 + ca.constpow(delta_d, 2) + ca.constpow(psi, 2))
    _w16 = ca.power((_w15 + (-_w14)), (-1.0/2.0))
    _w17 = ((1.0/2.0)*_w10)
    _w18 = (_w17*delta_d)
    _w19 = ca.power((_w14 + _w15), (-1.0/2.0))
    _w20 = (_w17*psi)
    xdot = ca.vertcat(
        psi_dot,
        u_dot,
        ((M_ext + (-_w0) + (_w1*_w13) + (-(_w10*_w9)) + (-(c_ng*(psi + ((1.0/2.0)*ca.sqrt((_w5 + ca.constpow(((-_w6) + (-delta_c)), 2)))) + ((-1.0/2.0)*ca.sqrt((_w5 + ca.constpow((delta_c + psi), 2))))))) + (-(_w1*_w4*e_ng)))/(Iz_ng)),
        (((-(c_u_ng*u_dot)) + (-(k_u_ng*u)) + (_w3*Fz_ng*cF_ng))/(m_u_ng)),
        ((-u_dot) + (-(_w11*(a_ng + (-e_ng)))) + (-(_w2*V_ng)) + (_w1*V_ng*psi)),
        ((_w4*(u_dot + (-(_w11*e_ng)))) + (_w1*_w13*psi_dot)),
        (_w9*k_ng*ca.constpow(psi_dot, 2)),
        (_w0*psi_dot),
        (c_u_ng*ca.constpow(u_dot, 2)))
    torsion_angle = psi
    lateral_deflection = u
    slip_angle = _w2
    side_force = _w4
    aligning_moment = _w12
    damper_moment = ((-_w10) + (_w16*_w18) + (_w18*_w19) + (_w19*_w20) + (-(_w16*_w20)))
    return ca.Function(
        'shimmy_nose_gear',
        [_t, _x, _u, _p],
        [xdot, torsion_angle, lateral_deflection, slip_angle, side_force, aligning_moment, damper_moment],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'torsion_angle', 'lateral_deflection', 'slip_angle', 'side_force', 'aligning_moment', 'damper_moment'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: xdot differentiated by CasADi AD (exact)."""
    f = build_dynamics(tables)
    _x, _u, _p = ca.SX.sym('x', f.size1_in(1)), ca.SX.sym('u', f.size1_in(2)), ca.SX.sym('p', f.size1_in(3))
    xdot = f(0, _x, _u, _p)[0]
    return ca.Function('shimmy_nose_gear_jacobians', [_x, _u, _p], [ca.jacobian(xdot, _x), ca.jacobian(xdot, _u)],
                       ['x', 'u', 'p'], ['A', 'B'])
