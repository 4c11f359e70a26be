# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_passive
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Linear passive quarter aircraft (seed Eq. 3.1-3.3).

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['quarter_passive']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (4):
    0   z1               [m]  sprung mass: vertical displacement
    1   z2               [m]  unsprung mass: vertical displacement
    2   z1_dot           [m/s]  rate of z1
    3   z2_dot           [m/s]  rate of z2

Inputs u (2):
    0   y                [m]  runway elevation under the tyre
    1   y_dot            [m/s]  runway elevation rate under the tyre

Parameters p (6 scalars):
    0   m1               [kg]  sprung mass (aircraft body share)
    1   m2               [kg]  unsprung mass (wheel, axle, lower strut)
    2   k1               [N/m]  strut stiffness
    3   c1               [N*s/m]  strut damping
    4   k2               [N/m]  tyre stiffness
    5   c2               [N*s/m]  tyre damping

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  sprung-mass acceleration z1''
    1   wheel_acceleration [m/s^2]  unsprung-mass acceleration z2''
    2   stroke           [m]  gear travel z1 - z2
    3   strut_force      [N]  strut force on the body, compression positive
    4   tyre_force       [N]  dynamic tyre load k2 (y - z2) + c2 (y' - z2')
    5   tyre_deflection  [m]  tyre deflection y - z2

Linear (xdot = A x + B u exactly): True.
"""

import casadi as ca

NAME = 'quarter_passive'
TITLE = 'Linear passive quarter aircraft (seed Eq. 3.1-3.3)'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = True
INTEGRATOR = 'rk4'
COORDINATES = ('z1', 'z2')
STATES = (
    ('z1', 'm', 'sprung mass: vertical displacement'),
    ('z2', 'm', 'unsprung mass: vertical displacement'),
    ('z1_dot', 'm/s', 'rate of z1'),
    ('z2_dot', 'm/s', 'rate of z2'),
)
INPUTS = (
    ('y', 'm', 'runway elevation under the tyre'),
    ('y_dot', 'm/s', 'runway elevation rate under the tyre'),
)
PARAMETERS = (
    ('m1', 'kg', 'sprung mass (aircraft body share)'),
    ('m2', 'kg', 'unsprung mass (wheel, axle, lower strut)'),
    ('k1', 'N/m', 'strut stiffness'),
    ('c1', 'N*s/m', 'strut damping'),
    ('k2', 'N/m', 'tyre stiffness'),
    ('c2', 'N*s/m', 'tyre damping'),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "sprung-mass acceleration z1''"),
    ('wheel_acceleration', 'm/s^2', "unsprung-mass acceleration z2''"),
    ('stroke', 'm', 'gear travel z1 - z2'),
    ('strut_force', 'N', 'strut force on the body, compression positive'),
    ('tyre_force', 'N', "dynamic tyre load k2 (y - z2) + c2 (y' - z2')"),
    ('tyre_deflection', 'm', 'tyre deflection y - z2'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'm1': (8800.0, '> 0', 'seed: Table 3.1'),
    'm2': (260.0, '> 0', 'seed: Table 3.1'),
    'k1': (324578.6, '> 0', "reconstructed: k1 = (c1 / (2 zeta1))^2 / m1 with the seed's zeta1 = 0.35"),
    'c1': (37411.0, '> 0', 'seed: surviving figure (strut damping ratio zeta1 = 0.35)'),
    'k2': (1000000.0, '> 0', 'assumed: typical for a 9 t share on one gear'),
    'c2': (3711.6, '> 0', 'reconstructed: c2 = 2 zeta2 sqrt((k1 + k2) m2) with an assumed tyre damping ratio zeta2 = 0.10'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('passive',)
KIND = 'quarter'
TRAITS = ()
EXTRA = {'limits': {'stroke_m': 0.4, 'parameters': {'m1': (100.0, 200000.0, "a light aircraft's main-gear share (about a third of 300 kg) up to the heaviest transport-aircraft gear (A380 body gear: 575 t x 0.95 x 6/20 wheels = 1.6e5 kg)")}}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:strut_spring': 'k_{1} \\left(- z_{1} + z_{2}\\right)',
    'force:strut_damper': 'c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)',
    'force:tyre': 'c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + k_{2} \\left(y - z_{2}\\right)',
    'eom': '\\begin{aligned}m_{1}\\,\\ddot{z_{1}} &= - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2} \\\\ m_{2}\\,\\ddot{z_{2}} &= c_{1} \\dot{z_{1}} - c_{1} \\dot{z_{2}} + c_{2} \\dot{y} - c_{2} \\dot{z_{2}} + k_{1} z_{1} - k_{1} z_{2} + k_{2} y - k_{2} z_{2}\\end{aligned}',
    'M': '\\left[\\begin{matrix}m_{1} & 0\\\\0 & m_{2}\\end{matrix}\\right]',
    'C': '\\left[\\begin{matrix}c_{1} & - c_{1}\\\\- c_{1} & c_{1} + c_{2}\\end{matrix}\\right]',
    'K': '\\left[\\begin{matrix}k_{1} & - k_{1}\\\\- k_{1} & k_{1} + k_{2}\\end{matrix}\\right]',
    'F': '\\left[\\begin{matrix}0\\\\c_{2} \\dot{y} + k_{2} y\\end{matrix}\\right]',
    'A': '\\left[\\begin{matrix}0 & 0 & 1 & 0\\\\0 & 0 & 0 & 1\\\\- \\frac{k_{1}}{m_{1}} & \\frac{k_{1}}{m_{1}} & - \\frac{c_{1}}{m_{1}} & \\frac{c_{1}}{m_{1}}\\\\\\frac{k_{1}}{m_{2}} & \\frac{- k_{1} - k_{2}}{m_{2}} & \\frac{c_{1}}{m_{2}} & \\frac{- c_{1} - c_{2}}{m_{2}}\\end{matrix}\\right]',
    'B': '\\left[\\begin{matrix}0 & 0\\\\0 & 0\\\\0 & 0\\\\\\frac{k_{2}}{m_{2}} & \\frac{c_{2}}{m_{2}}\\end{matrix}\\right]',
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
    _x = ca.SX.sym('x', 4)
    _u = ca.SX.sym('u', 2)
    _p = ca.SX.sym('p', 6)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    y = _u[0]
    y_dot = _u[1]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (c1*z1_dot)
    _w2 = (k1*z1)
    _w3 = (c1*z2_dot)
    _w4 = (k1*z2)
    _w5 = (_w1 + _w2 + (-_w3) + (-_w4))
    _w6 = (-_w5)
    _w7 = (1.0/m2)
    _w8 = (c2*y_dot)
    _w9 = (k2*y)
    _w10 = (c2*z2_dot)
    _w11 = (k2*z2)
    _w12 = (_w8 + _w9 + (-_w10) + (-_w11))
    _w13 = (-z2)
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        (_w0*_w6),
        (_w7*(_w12 + _w5)))
    body_acceleration = ((-(_w0*_w1)) + (-(_w0*_w2)) + (_w0*c1*z2_dot) + (_w0*k1*z2))
    wheel_acceleration = ((_w1*_w7) + (_w2*_w7) + (_w7*_w8) + (_w7*_w9) + (-(_w10*_w7)) + (-(_w11*_w7)) + (-(_w3*_w7)) + (-(_w4*_w7)))
    stroke = (_w13 + z1)
    strut_force = _w6
    tyre_force = _w12
    tyre_deflection = (_w13 + y)
    return ca.Function(
        'quarter_passive',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, strut_force, tyre_force, tyre_deflection],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 4)
    _u = ca.SX.sym('u', 2)
    _p = ca.SX.sym('p', 6)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    y = _u[0]
    y_dot = _u[1]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    _w0 = (1.0/m1)
    _w1 = (_w0*k1)
    _w2 = (_w0*c1)
    _w3 = (1.0/m2)
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 1.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 1.0),
        ca.horzcat((-_w1), _w1, (-_w2), _w2),
        ca.horzcat((_w3*k1), (_w3*((-k1) + (-k2))), (_w3*c1), (_w3*((-c1) + (-c2)))))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0),
        ca.horzcat(0.0, 0.0),
        ca.horzcat(0.0, 0.0),
        ca.horzcat((_w3*k2), (_w3*c2)))
    return ca.Function(
        'quarter_passive_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 4)
    _u = ca.SX.sym('u', 2)
    _p = ca.SX.sym('p', 6)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    y = _u[0]
    y_dot = _u[1]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    _w0 = (-c1)
    _w1 = (-k1)
    M = ca.vertcat(
        ca.horzcat(m1, 0.0),
        ca.horzcat(0.0, m2))
    C = ca.vertcat(
        ca.horzcat(c1, _w0),
        ca.horzcat(_w0, (c1 + c2)))
    K = ca.vertcat(
        ca.horzcat(k1, _w1),
        ca.horzcat(_w1, (k1 + k2)))
    F = ca.vertcat(
        0.0,
        ((c2*y_dot) + (k2*y)))
    return ca.Function(
        'quarter_passive_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
