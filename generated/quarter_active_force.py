# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_active_force
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Linear quarter aircraft with a parallel force actuator, open loop.

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['quarter_active_force']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (5):
    0   z1               [m]  sprung mass: vertical displacement
    1   z2               [m]  unsprung mass: vertical displacement
    2   z1_dot           [m/s]  rate of z1
    3   z2_dot           [m/s]  rate of z2
    4   Fa               [N]  actuator force

Inputs u (3):
    0   y                [m]  runway elevation under the tyre
    1   y_dot            [m/s]  runway elevation rate under the tyre
    2   u                [N]  actuator force command

Parameters p (8 scalars):
    0   m1               [kg]  sprung mass (aircraft body share)
    1   m2               [kg]  unsprung mass (wheel, axle, lower strut)
    2   k1               [N/m]  strut stiffness
    3   c1               [N*s/m]  strut damping
    4   k2               [N/m]  tyre stiffness
    5   c2               [N*s/m]  tyre damping
    6   tau_a            [s]  force actuator lag time constant
    7   Fa_max           [N]  force actuator saturation limit

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  sprung-mass acceleration z1''
    1   wheel_acceleration [m/s^2]  unsprung-mass acceleration z2''
    2   stroke           [m]  gear travel z1 - z2
    3   strut_force      [N]  strut force on the body, compression positive
    4   tyre_force       [N]  dynamic tyre load k2 (y - z2) + c2 (y' - z2')
    5   tyre_deflection  [m]  tyre deflection y - z2
    6   actuator_force   [N]  delivered actuator force Fa

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_active_force'
TITLE = 'Linear quarter aircraft with a parallel force actuator, open loop'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = False
INTEGRATOR = 'rk4'
COORDINATES = ('z1', 'z2')
STATES = (
    ('z1', 'm', 'sprung mass: vertical displacement'),
    ('z2', 'm', 'unsprung mass: vertical displacement'),
    ('z1_dot', 'm/s', 'rate of z1'),
    ('z2_dot', 'm/s', 'rate of z2'),
    ('Fa', 'N', 'actuator force'),
)
INPUTS = (
    ('y', 'm', 'runway elevation under the tyre'),
    ('y_dot', 'm/s', 'runway elevation rate under the tyre'),
    ('u', 'N', 'actuator force command'),
)
PARAMETERS = (
    ('m1', 'kg', 'sprung mass (aircraft body share)'),
    ('m2', 'kg', 'unsprung mass (wheel, axle, lower strut)'),
    ('k1', 'N/m', 'strut stiffness'),
    ('c1', 'N*s/m', 'strut damping'),
    ('k2', 'N/m', 'tyre stiffness'),
    ('c2', 'N*s/m', 'tyre damping'),
    ('tau_a', 's', 'force actuator lag time constant'),
    ('Fa_max', 'N', 'force actuator saturation limit'),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "sprung-mass acceleration z1''"),
    ('wheel_acceleration', 'm/s^2', "unsprung-mass acceleration z2''"),
    ('stroke', 'm', 'gear travel z1 - z2'),
    ('strut_force', 'N', 'strut force on the body, compression positive'),
    ('tyre_force', 'N', "dynamic tyre load k2 (y - z2) + c2 (y' - z2')"),
    ('tyre_deflection', 'm', 'tyre deflection y - z2'),
    ('actuator_force', 'N', 'delivered actuator force Fa'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'm1': (8800.0, '> 0', 'seed: Table 3.1'),
    'm2': (260.0, '> 0', 'seed: Table 3.1'),
    'k1': (324578.6, '> 0', "reconstructed: k1 = (c1 / (2 zeta1))^2 / m1 with the seed's zeta1 = 0.35"),
    'c1': (37411.0, '> 0', 'seed: surviving figure (strut damping ratio zeta1 = 0.35)'),
    'k2': (1000000.0, '> 0', 'assumed: typical for a 9 t share on one gear'),
    'c2': (3711.6, '> 0', 'reconstructed: c2 = 2 zeta2 sqrt((k1 + k2) m2) with an assumed tyre damping ratio zeta2 = 0.10'),
    'tau_a': (0.01, '> 0', 'assumed: fast electro-hydraulic force loop'),
    'Fa_max': (20000.0, '> 0', 'assumed: about a quarter of the static gear load'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('active_force_open_loop',)
KIND = 'quarter'
TRAITS = ()
EXTRA = {'limits': {'stroke_m': 0.4, 'parameters': {'m1': (100.0, 200000.0, "a light aircraft's main-gear share (about a third of 300 kg) up to the heaviest transport-aircraft gear (A380 body gear: 575 t x 0.95 x 6/20 wheels = 1.6e5 kg)")}}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:strut_spring': 'k_{1} \\left(- z_{1} + z_{2}\\right)',
    'force:strut_damper': 'c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)',
    'force:tyre': 'c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + k_{2} \\left(y - z_{2}\\right)',
    'force:actuator': 'Fa',
    'eom': '\\begin{aligned}m_{1}\\,\\ddot{z_{1}} &= Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2} \\\\ m_{2}\\,\\ddot{z_{2}} &= - Fa + c_{1} \\dot{z_{1}} - c_{1} \\dot{z_{2}} + c_{2} \\dot{y} - c_{2} \\dot{z_{2}} + k_{1} z_{1} - k_{1} z_{2} + k_{2} y - k_{2} z_{2}\\end{aligned}',
    'M': '\\left[\\begin{matrix}m_{1} & 0\\\\0 & m_{2}\\end{matrix}\\right]',
    'C': '\\left[\\begin{matrix}c_{1} & - c_{1}\\\\- c_{1} & c_{1} + c_{2}\\end{matrix}\\right]',
    'K': '\\left[\\begin{matrix}k_{1} & - k_{1}\\\\- k_{1} & k_{1} + k_{2}\\end{matrix}\\right]',
    'F': '\\left[\\begin{matrix}Fa\\\\- Fa + c_{2} \\dot{y} + k_{2} y\\end{matrix}\\right]',
    'A': '\\left[\\begin{matrix}0 & 0 & 1 & 0 & 0\\\\0 & 0 & 0 & 1 & 0\\\\- \\frac{k_{1}}{m_{1}} & \\frac{k_{1}}{m_{1}} & - \\frac{c_{1}}{m_{1}} & \\frac{c_{1}}{m_{1}} & \\frac{1}{m_{1}}\\\\\\frac{k_{1}}{m_{2}} & \\frac{- k_{1} - k_{2}}{m_{2}} & \\frac{c_{1}}{m_{2}} & \\frac{- c_{1} - c_{2}}{m_{2}} & - \\frac{1}{m_{2}}\\\\0 & 0 & 0 & 0 & - \\frac{1}{\\tau_{a}}\\end{matrix}\\right]',
    'B': '\\left[\\begin{matrix}0 & 0 & 0\\\\0 & 0 & 0\\\\0 & 0 & 0\\\\\\frac{k_{2}}{m_{2}} & \\frac{c_{2}}{m_{2}} & 0\\\\0 & 0 & \\frac{\\theta\\left(Fa_{max} + u\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, u\\right)\\right)}{\\tau_{a}}\\end{matrix}\\right]',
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
    _x = ca.SX.sym('x', 5)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 8)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    Fa = _x[4]
    y = _u[0]
    y_dot = _u[1]
    u = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    tau_a = _p[6]
    Fa_max = _p[7]
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (c1*z2_dot)
    _w2 = (k1*z2)
    _w3 = (c1*z1_dot)
    _w4 = (k1*z1)
    _w5 = (_w1 + _w2 + Fa + (-_w3) + (-_w4))
    _w6 = (1.0/m2)
    _w7 = (c2*z2_dot)
    _w8 = (k2*z2)
    _w9 = (-z2)
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        (_w0*_w5),
        (_w6*((-_w5) + (-_w7) + (-_w8) + (c2*y_dot) + (k2*y))),
        (((-Fa) + ca.fmin(Fa_max, ca.fmax(u, (-Fa_max))))/(tau_a)))
    body_acceleration = ((_w0*_w1) + (_w0*_w2) + (_w0*Fa) + (-(_w0*_w3)) + (-(_w0*_w4)))
    wheel_acceleration = ((-(_w1*_w6)) + (-(_w2*_w6)) + (-(_w6*_w7)) + (-(_w6*_w8)) + (-(_w6*Fa)) + (_w6*c1*z1_dot) + (_w6*c2*y_dot) + (_w6*k1*z1) + (_w6*k2*y))
    stroke = (_w9 + z1)
    strut_force = (_w1 + _w2 + (-_w3) + (-_w4))
    tyre_force = ((-_w7) + (-_w8) + (c2*y_dot) + (k2*y))
    tyre_deflection = (_w9 + y)
    actuator_force = Fa
    return ca.Function(
        'quarter_active_force',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, strut_force, tyre_force, tyre_deflection, actuator_force],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection', 'actuator_force'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 5)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 8)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    Fa = _x[4]
    y = _u[0]
    y_dot = _u[1]
    u = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    tau_a = _p[6]
    Fa_max = _p[7]
    _w0 = (1.0/m1)
    _w1 = (_w0*k1)
    _w2 = (_w0*c1)
    _w3 = (1.0/m2)
    _w4 = (1.0/tau_a)
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 1.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 1.0, 0.0),
        ca.horzcat((-_w1), _w1, (-_w2), _w2, _w0),
        ca.horzcat((_w3*k1), (_w3*((-k1) + (-k2))), (_w3*c1), (_w3*((-c1) + (-c2))), (-_w3)),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, (-_w4)))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat((_w3*k2), (_w3*c2), 0.0),
        ca.horzcat(0.0, 0.0, (_w4*ca.if_else((Fa_max + u) > 0, 1.0, ca.if_else((Fa_max + u) < 0, 0.0, (1.0/2.0)))*ca.if_else((Fa_max + (-ca.fmax(u, (-Fa_max)))) > 0, 1.0, ca.if_else((Fa_max + (-ca.fmax(u, (-Fa_max)))) < 0, 0.0, (1.0/2.0))))))
    return ca.Function(
        'quarter_active_force_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 5)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 8)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    Fa = _x[4]
    y = _u[0]
    y_dot = _u[1]
    u = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    tau_a = _p[6]
    Fa_max = _p[7]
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
        Fa,
        ((-Fa) + (c2*y_dot) + (k2*y)))
    return ca.Function(
        'quarter_active_force_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
