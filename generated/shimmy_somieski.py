# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: shimmy_somieski
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Nose-gear shimmy: torsion and stretched-string tyre (Somieski 1997).

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['shimmy_somieski']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (3):
    0   psi              [rad]  wheel-fork: torsion angle about the strut axis, heading right positive
    1   psi_dot          [rad/s]  rate of psi
    2   y                [m]  tyre: lateral deflection of the contact (stretched string)

Inputs u (1):
    0   M_ext            [N*m]  external moment about the strut axis

Parameters p (11 scalars):
    0   Iz               [kg*m^2]  inertia of wheel and fork about the strut axis
    1   e                [m]  mechanical trail (contact centre behind the strut axis)
    2   c                [N*m/rad]  torsional stiffness of the fork about the strut axis
    3   k                [N*m*s/rad]  shimmy-damper torsional damping
    4   sigma            [m]  tyre relaxation length
    5   a                [m]  half contact length of the tyre
    6   cF_alpha         [1/rad]  side-force derivative per unit vertical load
    7   cM_alpha         [m/rad]  aligning-moment derivative per unit vertical load
    8   kappa            [N*m^2/rad]  tread-width moment coefficient
    9   Fz               [N]  vertical tyre load
    10  V                [m/s]  forward (taxi) speed

Outputs of build_dynamics() besides ``xdot``:
    0   torsion_angle    [rad]  torsion angle psi of the wheel-fork
    1   torsion_acceleration [rad/s^2]  torsion acceleration psi''
    2   slip_angle       [rad]  tyre slip angle y/sigma
    3   side_force       [N]  tyre side force, right positive
    4   aligning_moment  [N*m]  tyre aligning moment
    5   damper_moment    [N*m]  shimmy-damper moment about the strut axis

Linear (xdot = A x + B u exactly): True.
"""

import casadi as ca

NAME = 'shimmy_somieski'
TITLE = 'Nose-gear shimmy: torsion and stretched-string tyre (Somieski 1997)'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = True
INTEGRATOR = 'cvodes'
COORDINATES = ('psi',)
STATES = (
    ('psi', 'rad', 'wheel-fork: torsion angle about the strut axis, heading right positive'),
    ('psi_dot', 'rad/s', 'rate of psi'),
    ('y', 'm', 'tyre: lateral deflection of the contact (stretched string)'),
)
INPUTS = (
    ('M_ext', 'N*m', 'external moment about the strut axis'),
)
PARAMETERS = (
    ('Iz', 'kg*m^2', 'inertia of wheel and fork about the strut axis'),
    ('e', 'm', 'mechanical trail (contact centre behind the strut axis)'),
    ('c', 'N*m/rad', 'torsional stiffness of the fork about the strut axis'),
    ('k', 'N*m*s/rad', 'shimmy-damper torsional damping'),
    ('sigma', 'm', 'tyre relaxation length'),
    ('a', 'm', 'half contact length of the tyre'),
    ('cF_alpha', '1/rad', 'side-force derivative per unit vertical load'),
    ('cM_alpha', 'm/rad', 'aligning-moment derivative per unit vertical load'),
    ('kappa', 'N*m^2/rad', 'tread-width moment coefficient'),
    ('Fz', 'N', 'vertical tyre load'),
    ('V', 'm/s', 'forward (taxi) speed'),
)
OUTPUTS = (
    ('torsion_angle', 'rad', 'torsion angle psi of the wheel-fork'),
    ('torsion_acceleration', 'rad/s^2', "torsion acceleration psi''"),
    ('slip_angle', 'rad', 'tyre slip angle y/sigma'),
    ('side_force', 'N', 'tyre side force, right positive'),
    ('aligning_moment', 'N*m', 'tyre aligning moment'),
    ('damper_moment', 'N*m', 'shimmy-damper moment about the strut axis'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'Iz': (1.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'e': (0.1, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'c': (100000.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'k': (50.0, '>= 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'sigma': (0.3, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'a': (0.1, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'cF_alpha': (20.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'cM_alpha': (2.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'kappa': (270.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'Fz': (9000.0, '> 0', 'assumed: Somieski (1997) benchmark, the parameter set of its public implementations'),
    'V': (50.0, '> 0', 'assumed: mid-range of the 5-100 m/s benchmark envelope'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('shimmy_somieski',)
KIND = 'shimmy'
TRAITS = ()
EXTRA = {'shimmy': {'speed': 'V', 'damping': 'k', 'load': 'Fz', 'torsion': 'psi', 'envelope_m_s': (5.0, 100.0)}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:torsion_spring': '- c \\psi',
    'force:shimmy_damper': '- k \\dot{\\psi}',
    'force:tyre': '\\frac{Fz cF_{\\alpha} y}{\\sigma},\\; - \\frac{Fz cM_{\\alpha} y}{\\sigma} - \\frac{\\kappa \\dot{\\psi}}{V}',
    'force:moment': 'M_{ext}',
    'eom': '\\begin{aligned}Iz\\,\\ddot{\\psi} &= - \\frac{Fz cF_{\\alpha} e y}{\\sigma} - \\frac{Fz cM_{\\alpha} y}{\\sigma} + M_{ext} - c \\psi - k \\dot{\\psi} - \\frac{\\kappa \\dot{\\psi}}{V}\\end{aligned}',
    'M': '\\left[\\begin{matrix}Iz\\end{matrix}\\right]',
    'C': '\\left[\\begin{matrix}k + \\frac{\\kappa}{V}\\end{matrix}\\right]',
    'K': '\\left[\\begin{matrix}c\\end{matrix}\\right]',
    'F': '\\left[\\begin{matrix}- \\frac{Fz cF_{\\alpha} e y}{\\sigma} - \\frac{Fz cM_{\\alpha} y}{\\sigma} + M_{ext}\\end{matrix}\\right]',
    'A': '\\left[\\begin{matrix}0 & 1 & 0\\\\- \\frac{c}{Iz} & \\frac{- k - \\frac{\\kappa}{V}}{Iz} & \\frac{- \\frac{Fz cF_{\\alpha} e}{\\sigma} - \\frac{Fz cM_{\\alpha}}{\\sigma}}{Iz}\\\\V & - a + e & - \\frac{V}{\\sigma}\\end{matrix}\\right]',
    'B': '\\left[\\begin{matrix}0\\\\\\frac{1}{Iz}\\\\0\\end{matrix}\\right]',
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
    _x = ca.SX.sym('x', 3)
    _u = ca.SX.sym('u', 1)
    _p = ca.SX.sym('p', 11)
    psi = _x[0]
    psi_dot = _x[1]
    y = _x[2]
    M_ext = _u[0]
    Iz = _p[0]
    e = _p[1]
    c = _p[2]
    k = _p[3]
    sigma = _p[4]
    a = _p[5]
    cF_alpha = _p[6]
    cM_alpha = _p[7]
    kappa = _p[8]
    Fz = _p[9]
    V = _p[10]
    t = _t[0]
    _w0 = (1.0/Iz)
    _w1 = (c*psi)
    _w2 = (k*psi_dot)
    _w3 = (kappa*psi_dot/(V))
    _w4 = (y/(sigma))
    _w5 = (_w4*Fz)
    _w6 = (_w5*cM_alpha)
    _w7 = (_w5*cF_alpha)
    _w8 = (_w7*e)
    xdot = ca.vertcat(
        psi_dot,
        (_w0*(M_ext + (-_w1) + (-_w2) + (-_w3) + (-_w6) + (-_w8))),
        ((V*psi) + (-(_w4*V)) + (-(psi_dot*(a + (-e))))))
    torsion_angle = psi
    torsion_acceleration = ((_w0*M_ext) + (-(_w0*_w1)) + (-(_w0*_w2)) + (-(_w0*_w3)) + (-(_w0*_w6)) + (-(_w0*_w8)))
    slip_angle = _w4
    side_force = _w7
    aligning_moment = (-_w6)
    damper_moment = (-_w2)
    return ca.Function(
        'shimmy_somieski',
        [_t, _x, _u, _p],
        [xdot, torsion_angle, torsion_acceleration, slip_angle, side_force, aligning_moment, damper_moment],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'torsion_angle', 'torsion_acceleration', 'slip_angle', 'side_force', 'aligning_moment', 'damper_moment'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 3)
    _u = ca.SX.sym('u', 1)
    _p = ca.SX.sym('p', 11)
    psi = _x[0]
    psi_dot = _x[1]
    y = _x[2]
    M_ext = _u[0]
    Iz = _p[0]
    e = _p[1]
    c = _p[2]
    k = _p[3]
    sigma = _p[4]
    a = _p[5]
    cF_alpha = _p[6]
    cM_alpha = _p[7]
    kappa = _p[8]
    Fz = _p[9]
    V = _p[10]
    _w0 = (1.0/Iz)
    _w1 = (1.0/sigma)
    _w2 = (_w1*Fz)
    A = ca.vertcat(
        ca.horzcat(0.0, 1.0, 0.0),
        ca.horzcat((-(_w0*c)), (_w0*((-k) + (-(kappa/(V))))), (_w0*((-(_w2*cM_alpha)) + (-(_w2*cF_alpha*e))))),
        ca.horzcat(V, (e + (-a)), (-(_w1*V))))
    B = ca.vertcat(
        0.0,
        _w0,
        0.0)
    return ca.Function(
        'shimmy_somieski_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 3)
    _u = ca.SX.sym('u', 1)
    _p = ca.SX.sym('p', 11)
    psi = _x[0]
    psi_dot = _x[1]
    y = _x[2]
    M_ext = _u[0]
    Iz = _p[0]
    e = _p[1]
    c = _p[2]
    k = _p[3]
    sigma = _p[4]
    a = _p[5]
    cF_alpha = _p[6]
    cM_alpha = _p[7]
    kappa = _p[8]
    Fz = _p[9]
    V = _p[10]
    _w0 = (Fz*y/(sigma))
    M = Iz
    C = (k + (kappa/(V)))
    K = c
    F = (M_ext + (-(_w0*cM_alpha)) + (-(_w0*cF_alpha*e)))
    return ca.Function(
        'shimmy_somieski_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
