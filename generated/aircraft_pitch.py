# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: aircraft_pitch
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Pitch-plane aircraft, Fokker 50 class: nose gear + lumped main gears (4 DOF: heave, pitch, 2 wheels).

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['aircraft_pitch']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (8):
    0   z1               [m]  aircraft body (CG): vertical displacement
    1   theta            [rad]  aircraft body (CG): pitch angle, nose up
    2   z2_nose          [m]  unsprung mass of gear nose: vertical displacement
    3   z2_main          [m]  unsprung mass of gear main: vertical displacement
    4   z1_dot           [m/s]  rate of z1
    5   theta_dot        [rad/s]  rate of theta
    6   z2_nose_dot      [m/s]  rate of z2_nose
    7   z2_main_dot      [m/s]  rate of z2_main

Inputs u (4):
    0   y_nose           [m]  runway elevation under the tyre
    1   y_nose_dot       [m/s]  runway elevation rate under the tyre
    2   y_main           [m]  runway elevation under the tyre
    3   y_main_dot       [m/s]  runway elevation rate under the tyre

Parameters p (15 scalars):
    0   m1               [kg]  sprung mass (aircraft body)
    1   I_pitch          [kg*m^2]  body pitch inertia about the CG
    2   m2_nose          [kg]  unsprung mass of gear nose
    3   m2_main          [kg]  unsprung mass of gear main
    4   k1_nose          [N/m]  strut stiffness of gear nose
    5   c1_nose          [N*s/m]  strut damping of gear nose
    6   k2_nose          [N/m]  tyre stiffness of gear nose
    7   c2_nose          [N*s/m]  tyre damping of gear nose
    8   k1_main          [N/m]  strut stiffness of gear main
    9   c1_main          [N*s/m]  strut damping of gear main
    10  k2_main          [N/m]  tyre stiffness of gear main
    11  c2_main          [N*s/m]  tyre damping of gear main
    12  x_cg             [m]  CG position, forward
    13  xg_nose          [m]  axle position of gear nose, forward
    14  xg_main          [m]  axle position of gear main, forward

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  CG heave acceleration z1''
    1   pitch_acceleration [rad/s^2]  pitch acceleration theta''
    2   stroke_nose      [m]  gear travel z_body - z2 of gear nose
    3   strut_force_nose [N]  strut force of gear nose, compression positive
    4   tyre_force_nose  [N]  tyre force of gear nose
    5   tyre_deflection_nose [m]  tyre deflection y - z2 of gear nose
    6   wheel_acceleration_nose [m/s^2]  unsprung-mass acceleration of gear nose
    7   stroke_main      [m]  gear travel z_body - z2 of gear main
    8   strut_force_main [N]  strut force of gear main, compression positive
    9   tyre_force_main  [N]  tyre force of gear main
    10  tyre_deflection_main [m]  tyre deflection y - z2 of gear main
    11  wheel_acceleration_main [m/s^2]  unsprung-mass acceleration of gear main
    12  stroke           [m]  gear travel z_body - z2 of the reference gear main
    13  strut_force      [N]  strut force of the reference gear main, compression positive
    14  tyre_force       [N]  tyre force of the reference gear main
    15  tyre_deflection  [m]  tyre deflection y - z2 of the reference gear main

Linear (xdot = A x + B u exactly): True.
"""

import casadi as ca

NAME = 'aircraft_pitch'
TITLE = 'Pitch-plane aircraft, Fokker 50 class: nose gear + lumped main gears (4 DOF: heave, pitch, 2 wheels)'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = True
INTEGRATOR = 'rk4'
COORDINATES = ('z1', 'theta', 'z2_nose', 'z2_main')
STATES = (
    ('z1', 'm', 'aircraft body (CG): vertical displacement'),
    ('theta', 'rad', 'aircraft body (CG): pitch angle, nose up'),
    ('z2_nose', 'm', 'unsprung mass of gear nose: vertical displacement'),
    ('z2_main', 'm', 'unsprung mass of gear main: vertical displacement'),
    ('z1_dot', 'm/s', 'rate of z1'),
    ('theta_dot', 'rad/s', 'rate of theta'),
    ('z2_nose_dot', 'm/s', 'rate of z2_nose'),
    ('z2_main_dot', 'm/s', 'rate of z2_main'),
)
INPUTS = (
    ('y_nose', 'm', 'runway elevation under the tyre'),
    ('y_nose_dot', 'm/s', 'runway elevation rate under the tyre'),
    ('y_main', 'm', 'runway elevation under the tyre'),
    ('y_main_dot', 'm/s', 'runway elevation rate under the tyre'),
)
PARAMETERS = (
    ('m1', 'kg', 'sprung mass (aircraft body)'),
    ('I_pitch', 'kg*m^2', 'body pitch inertia about the CG'),
    ('m2_nose', 'kg', 'unsprung mass of gear nose'),
    ('m2_main', 'kg', 'unsprung mass of gear main'),
    ('k1_nose', 'N/m', 'strut stiffness of gear nose'),
    ('c1_nose', 'N*s/m', 'strut damping of gear nose'),
    ('k2_nose', 'N/m', 'tyre stiffness of gear nose'),
    ('c2_nose', 'N*s/m', 'tyre damping of gear nose'),
    ('k1_main', 'N/m', 'strut stiffness of gear main'),
    ('c1_main', 'N*s/m', 'strut damping of gear main'),
    ('k2_main', 'N/m', 'tyre stiffness of gear main'),
    ('c2_main', 'N*s/m', 'tyre damping of gear main'),
    ('x_cg', 'm', 'CG position, forward'),
    ('xg_nose', 'm', 'axle position of gear nose, forward'),
    ('xg_main', 'm', 'axle position of gear main, forward'),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "CG heave acceleration z1''"),
    ('pitch_acceleration', 'rad/s^2', "pitch acceleration theta''"),
    ('stroke_nose', 'm', 'gear travel z_body - z2 of gear nose'),
    ('strut_force_nose', 'N', 'strut force of gear nose, compression positive'),
    ('tyre_force_nose', 'N', 'tyre force of gear nose'),
    ('tyre_deflection_nose', 'm', 'tyre deflection y - z2 of gear nose'),
    ('wheel_acceleration_nose', 'm/s^2', 'unsprung-mass acceleration of gear nose'),
    ('stroke_main', 'm', 'gear travel z_body - z2 of gear main'),
    ('strut_force_main', 'N', 'strut force of gear main, compression positive'),
    ('tyre_force_main', 'N', 'tyre force of gear main'),
    ('tyre_deflection_main', 'm', 'tyre deflection y - z2 of gear main'),
    ('wheel_acceleration_main', 'm/s^2', 'unsprung-mass acceleration of gear main'),
    ('stroke', 'm', 'gear travel z_body - z2 of the reference gear main'),
    ('strut_force', 'N', 'strut force of the reference gear main, compression positive'),
    ('tyre_force', 'N', 'tyre force of the reference gear main'),
    ('tyre_deflection', 'm', 'tyre deflection y - z2 of the reference gear main'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'm1': (19800.0, '> 0', 'assumed: Fokker 50 class, about the maximum landing weight'),
    'I_pitch': (410000.0, '> 0', 'assumed: Fokker 50 class, Roskam radius of gyration R_y = 0.36'),
    'm2_nose': (90.0, '> 0', 'assumed: nose wheel, axle and lower strut'),
    'm2_main': (520.0, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'k1_nose': (81144.65, '> 0', 'assumed: quarter strut scaled to the 2200 kg nose share (same frequency, zeta1 = 0.35)'),
    'c1_nose': (9352.75, '> 0', 'assumed: quarter strut scaled to the 2200 kg nose share (same frequency, zeta1 = 0.35)'),
    'k2_nose': (500000.0, '> 0', 'assumed: twin small nose tyres'),
    'c2_nose': (1446.4, '> 0', 'assumed: tyre damping ratio zeta2 = 0.10, as the quarter gear'),
    'k1_main': (649157.2, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'c1_main': (74822.0, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'k2_main': (2000000.0, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'c2_main': (7423.2, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'x_cg': (1.08, 'finite', 'assumed: Fokker 50 class, nose share 1/9'),
    'xg_nose': (9.72, 'finite', 'assumed: Fokker 50 class, wheelbase 9.70 m rounded'),
    'xg_main': (0.0, 'finite', 'assumed: Fokker 50 class, frame origin at the main axles'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('pitch',)
KIND = 'aircraft'
TRAITS = ('aircraft',)
EXTRA = {'aircraft': {'gears': [{'name': 'nose', 'strut': 'LinearStrut', 'x': 9.72, 'y': 0.0, 'controller': None}, {'name': 'main', 'strut': 'LinearStrut', 'x': 0.0, 'y': 0.0, 'controller': None}], 'stations': [{'name': 'cockpit', 'x': 11.5, 'y': 0.0}, {'name': 'cg', 'x': 1.08, 'y': 0.0}, {'name': 'aft_cabin', 'x': -6.0, 'y': 0.0}], 'coordinates': {'z1': 'm1', 'theta': 'I_pitch', 'z2_nose': 'm2_nose', 'z2_main': 'm2_main'}, 'reference_gear': 'main', 'roll': False, 'oleo': False}, 'limits': {'stroke_m': 0.4}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:strut_spring_nose': 'k_{1 nose} \\left(- \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)',
    'force:strut_damper_nose': 'c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right)',
    'force:tyre_nose': 'c_{2 nose} \\left(\\dot{y_{nose}} - \\dot{z_{2 nose}}\\right) + k_{2 nose} \\left(y_{nose} - z_{2 nose}\\right)',
    'force:strut_spring_main': 'k_{1 main} \\left(- \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)',
    'force:strut_damper_main': 'c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right)',
    'force:tyre_main': 'c_{2 main} \\left(\\dot{y_{main}} - \\dot{z_{2 main}}\\right) + k_{2 main} \\left(y_{main} - z_{2 main}\\right)',
    'eom': '\\begin{aligned}m_{1}\\,\\ddot{z_{1}} &= c_{1 main} \\dot{\\theta} x_{cg} - c_{1 main} \\dot{\\theta} xg_{main} - c_{1 main} \\dot{z_{1}} + c_{1 main} \\dot{z_{2 main}} + c_{1 nose} \\dot{\\theta} x_{cg} - c_{1 nose} \\dot{\\theta} xg_{nose} - c_{1 nose} \\dot{z_{1}} + c_{1 nose} \\dot{z_{2 nose}} + k_{1 main} \\theta x_{cg} - k_{1 main} \\theta xg_{main} - k_{1 main} z_{1} + k_{1 main} z_{2 main} + k_{1 nose} \\theta x_{cg} - k_{1 nose} \\theta xg_{nose} - k_{1 nose} z_{1} + k_{1 nose} z_{2 nose} \\\\ I_{pitch}\\,\\ddot{\\theta} &= - c_{1 main} \\dot{\\theta} x_{cg}^{2} + 2 c_{1 main} \\dot{\\theta} x_{cg} xg_{main} - c_{1 main} \\dot{\\theta} xg_{main}^{2} + c_{1 main} x_{cg} \\dot{z_{1}} - c_{1 main} x_{cg} \\dot{z_{2 main}} - c_{1 main} xg_{main} \\dot{z_{1}} + c_{1 main} xg_{main} \\dot{z_{2 main}} - c_{1 nose} \\dot{\\theta} x_{cg}^{2} + 2 c_{1 nose} \\dot{\\theta} x_{cg} xg_{nose} - c_{1 nose} \\dot{\\theta} xg_{nose}^{2} + c_{1 nose} x_{cg} \\dot{z_{1}} - c_{1 nose} x_{cg} \\dot{z_{2 nose}} - c_{1 nose} xg_{nose} \\dot{z_{1}} + c_{1 nose} xg_{nose} \\dot{z_{2 nose}} - k_{1 main} \\theta x_{cg}^{2} + 2 k_{1 main} \\theta x_{cg} xg_{main} - k_{1 main} \\theta xg_{main}^{2} + k_{1 main} x_{cg} z_{1} - k_{1 main} x_{cg} z_{2 main} - k_{1 main} xg_{main} z_{1} + k_{1 main} xg_{main} z_{2 main} - k_{1 nose} \\theta x_{cg}^{2} + 2 k_{1 nose} \\theta x_{cg} xg_{nose} - k_{1 nose} \\theta xg_{nose}^{2} + k_{1 nose} x_{cg} z_{1} - k_{1 nose} x_{cg} z_{2 nose} - k_{1 nose} xg_{nose} z_{1} + k_{1 nose} xg_{nose} z_{2 nose} \\\\ m_{2 nose}\\,\\ddot{z_{2 nose}} &= - c_{1 nose} \\dot{\\theta} x_{cg} + c_{1 nose} \\dot{\\theta} xg_{nose} + c_{1 nose} \\dot{z_{1}} - c_{1 nose} \\dot{z_{2 nose}} + c_{2 nose} \\dot{y_{nose}} - c_{2 nose} \\dot{z_{2 nose}} - k_{1 nose} \\theta x_{cg} + k_{1 nose} \\theta xg_{nose} + k_{1 nose} z_{1} - k_{1 nose} z_{2 nose} + k_{2 nose} y_{nose} - k_{2 nose} z_{2 nose} \\\\ m_{2 main}\\,\\ddot{z_{2 main}} &= - c_{1 main} \\dot{\\theta} x_{cg} + c_{1 main} \\dot{\\theta} xg_{main} + c_{1 main} \\dot{z_{1}} - c_{1 main} \\dot{z_{2 main}} + c_{2 main} \\dot{y_{main}} - c_{2 main} \\dot{z_{2 main}} - k_{1 main} \\theta x_{cg} + k_{1 main} \\theta xg_{main} + k_{1 main} z_{1} - k_{1 main} z_{2 main} + k_{2 main} y_{main} - k_{2 main} z_{2 main}\\end{aligned}',
    'M': '\\left[\\begin{matrix}m_{1} & 0 & 0 & 0\\\\0 & I_{pitch} & 0 & 0\\\\0 & 0 & m_{2 nose} & 0\\\\0 & 0 & 0 & m_{2 main}\\end{matrix}\\right]',
    'C': '\\left[\\begin{matrix}c_{1 main} + c_{1 nose} & - c_{1 main} x_{cg} + c_{1 main} xg_{main} - c_{1 nose} x_{cg} + c_{1 nose} xg_{nose} & - c_{1 nose} & - c_{1 main}\\\\- c_{1 main} x_{cg} + c_{1 main} xg_{main} - c_{1 nose} x_{cg} + c_{1 nose} xg_{nose} & c_{1 main} x_{cg}^{2} - 2 c_{1 main} x_{cg} xg_{main} + c_{1 main} xg_{main}^{2} + c_{1 nose} x_{cg}^{2} - 2 c_{1 nose} x_{cg} xg_{nose} + c_{1 nose} xg_{nose}^{2} & c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} & c_{1 main} x_{cg} - c_{1 main} xg_{main}\\\\- c_{1 nose} & c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} & c_{1 nose} + c_{2 nose} & 0\\\\- c_{1 main} & c_{1 main} x_{cg} - c_{1 main} xg_{main} & 0 & c_{1 main} + c_{2 main}\\end{matrix}\\right]',
    'K': '\\left[\\begin{matrix}k_{1 main} + k_{1 nose} & - k_{1 main} x_{cg} + k_{1 main} xg_{main} - k_{1 nose} x_{cg} + k_{1 nose} xg_{nose} & - k_{1 nose} & - k_{1 main}\\\\- k_{1 main} x_{cg} + k_{1 main} xg_{main} - k_{1 nose} x_{cg} + k_{1 nose} xg_{nose} & k_{1 main} x_{cg}^{2} - 2 k_{1 main} x_{cg} xg_{main} + k_{1 main} xg_{main}^{2} + k_{1 nose} x_{cg}^{2} - 2 k_{1 nose} x_{cg} xg_{nose} + k_{1 nose} xg_{nose}^{2} & k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} & k_{1 main} x_{cg} - k_{1 main} xg_{main}\\\\- k_{1 nose} & k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} & k_{1 nose} + k_{2 nose} & 0\\\\- k_{1 main} & k_{1 main} x_{cg} - k_{1 main} xg_{main} & 0 & k_{1 main} + k_{2 main}\\end{matrix}\\right]',
    'F': '\\left[\\begin{matrix}0\\\\0\\\\c_{2 nose} \\dot{y_{nose}} + k_{2 nose} y_{nose}\\\\c_{2 main} \\dot{y_{main}} + k_{2 main} y_{main}\\end{matrix}\\right]',
    'A': '\\left[\\begin{matrix}0 & 0 & 0 & 0 & 1 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 1 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0 & 1 & 0\\\\0 & 0 & 0 & 0 & 0 & 0 & 0 & 1\\\\\\frac{- k_{1 main} - k_{1 nose}}{m_{1}} & \\frac{k_{1 main} x_{cg} - k_{1 main} xg_{main} + k_{1 nose} x_{cg} - k_{1 nose} xg_{nose}}{m_{1}} & \\frac{k_{1 nose}}{m_{1}} & \\frac{k_{1 main}}{m_{1}} & \\frac{- c_{1 main} - c_{1 nose}}{m_{1}} & \\frac{c_{1 main} x_{cg} - c_{1 main} xg_{main} + c_{1 nose} x_{cg} - c_{1 nose} xg_{nose}}{m_{1}} & \\frac{c_{1 nose}}{m_{1}} & \\frac{c_{1 main}}{m_{1}}\\\\\\frac{k_{1 main} x_{cg} - k_{1 main} xg_{main} + k_{1 nose} x_{cg} - k_{1 nose} xg_{nose}}{I_{pitch}} & \\frac{- k_{1 main} x_{cg}^{2} + 2 k_{1 main} x_{cg} xg_{main} - k_{1 main} xg_{main}^{2} - k_{1 nose} x_{cg}^{2} + 2 k_{1 nose} x_{cg} xg_{nose} - k_{1 nose} xg_{nose}^{2}}{I_{pitch}} & \\frac{- k_{1 nose} x_{cg} + k_{1 nose} xg_{nose}}{I_{pitch}} & \\frac{- k_{1 main} x_{cg} + k_{1 main} xg_{main}}{I_{pitch}} & \\frac{c_{1 main} x_{cg} - c_{1 main} xg_{main} + c_{1 nose} x_{cg} - c_{1 nose} xg_{nose}}{I_{pitch}} & \\frac{- c_{1 main} x_{cg}^{2} + 2 c_{1 main} x_{cg} xg_{main} - c_{1 main} xg_{main}^{2} - c_{1 nose} x_{cg}^{2} + 2 c_{1 nose} x_{cg} xg_{nose} - c_{1 nose} xg_{nose}^{2}}{I_{pitch}} & \\frac{- c_{1 nose} x_{cg} + c_{1 nose} xg_{nose}}{I_{pitch}} & \\frac{- c_{1 main} x_{cg} + c_{1 main} xg_{main}}{I_{pitch}}\\\\\\frac{k_{1 nose}}{m_{2 nose}} & \\frac{- k_{1 nose} x_{cg} + k_{1 nose} xg_{nose}}{m_{2 nose}} & \\frac{- k_{1 nose} - k_{2 nose}}{m_{2 nose}} & 0 & \\frac{c_{1 nose}}{m_{2 nose}} & \\frac{- c_{1 nose} x_{cg} + c_{1 nose} xg_{nose}}{m_{2 nose}} & \\frac{- c_{1 nose} - c_{2 nose}}{m_{2 nose}} & 0\\\\\\frac{k_{1 main}}{m_{2 main}} & \\frac{- k_{1 main} x_{cg} + k_{1 main} xg_{main}}{m_{2 main}} & 0 & \\frac{- k_{1 main} - k_{2 main}}{m_{2 main}} & \\frac{c_{1 main}}{m_{2 main}} & \\frac{- c_{1 main} x_{cg} + c_{1 main} xg_{main}}{m_{2 main}} & 0 & \\frac{- c_{1 main} - c_{2 main}}{m_{2 main}}\\end{matrix}\\right]',
    'B': '\\left[\\begin{matrix}0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0\\\\\\frac{k_{2 nose}}{m_{2 nose}} & \\frac{c_{2 nose}}{m_{2 nose}} & 0 & 0\\\\0 & 0 & \\frac{k_{2 main}}{m_{2 main}} & \\frac{c_{2 main}}{m_{2 main}}\\end{matrix}\\right]',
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
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 4)
    _p = ca.SX.sym('p', 15)
    z1 = _x[0]
    theta = _x[1]
    z2_nose = _x[2]
    z2_main = _x[3]
    z1_dot = _x[4]
    theta_dot = _x[5]
    z2_nose_dot = _x[6]
    z2_main_dot = _x[7]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_main = _u[2]
    y_main_dot = _u[3]
    m1 = _p[0]
    I_pitch = _p[1]
    m2_nose = _p[2]
    m2_main = _p[3]
    k1_nose = _p[4]
    c1_nose = _p[5]
    k2_nose = _p[6]
    c2_nose = _p[7]
    k1_main = _p[8]
    c1_main = _p[9]
    k2_main = _p[10]
    c2_main = _p[11]
    x_cg = _p[12]
    xg_nose = _p[13]
    xg_main = _p[14]
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (c1_nose*z2_nose_dot)
    _w2 = (k1_nose*z2_nose)
    _w3 = (c1_nose*z1_dot)
    _w4 = (k1_nose*z1)
    _w5 = (theta_dot*x_cg)
    _w6 = (_w5*c1_nose)
    _w7 = (theta*x_cg)
    _w8 = (_w7*k1_nose)
    _w9 = (c1_nose*theta_dot)
    _w10 = (_w9*xg_nose)
    _w11 = (k1_nose*theta*xg_nose)
    _w12 = (_w1 + _w2 + _w6 + _w8 + (-_w10) + (-_w11) + (-_w3) + (-_w4))
    _w13 = (c1_main*z2_main_dot)
    _w14 = (k1_main*z2_main)
    _w15 = (c1_main*z1_dot)
    _w16 = (k1_main*z1)
    _w17 = (_w5*c1_main)
    _w18 = (_w7*k1_main)
    _w19 = (c1_main*theta_dot)
    _w20 = (_w19*xg_main)
    _w21 = (k1_main*theta*xg_main)
    _w22 = (_w13 + _w14 + _w17 + _w18 + (-_w15) + (-_w16) + (-_w20) + (-_w21))
    _w23 = (1.0/I_pitch)
    _w24 = (_w13*x_cg)
    _w25 = (_w15*xg_main)
    _w26 = (_w1*x_cg)
    _w27 = (_w3*xg_nose)
    _w28 = (_w14*x_cg)
    _w29 = (_w16*xg_main)
    _w30 = (_w2*x_cg)
    _w31 = (_w4*xg_nose)
    _w32 = ca.constpow(x_cg, 2)
    _w33 = (_w19*_w32)
    _w34 = ca.constpow(xg_main, 2)
    _w35 = (_w19*_w34)
    _w36 = (_w32*_w9)
    _w37 = ca.constpow(xg_nose, 2)
    _w38 = (_w37*_w9)
    _w39 = (k1_main*theta)
    _w40 = (_w32*_w39)
    _w41 = (_w34*_w39)
    _w42 = (k1_nose*theta)
    _w43 = (_w32*_w42)
    _w44 = (_w37*_w42)
    _w45 = (1.0/m2_nose)
    _w46 = (c2_nose*z2_nose_dot)
    _w47 = (k2_nose*z2_nose)
    _w48 = (1.0/m2_main)
    _w49 = (c2_main*z2_main_dot)
    _w50 = (k2_main*z2_main)
    _w51 = (_w7 + (-z1))
    _w52 = ((-_w51) + (-z2_main) + (theta*xg_main))
    _w53 = ((-_w49) + (-_w50) + (c2_main*y_main_dot) + (k2_main*y_main))
    _w54 = (y_main + (-z2_main))
    xdot = ca.vertcat(
        z1_dot,
        theta_dot,
        z2_nose_dot,
        z2_main_dot,
        (_w0*(_w12 + _w22)),
        (_w23*((-_w24) + (-_w25) + (-_w26) + (-_w27) + (-_w28) + (-_w29) + (-_w30) + (-_w31) + (-_w33) + (-_w35) + (-_w36) + (-_w38) + (-_w40) + (-_w41) + (-_w43) + (-_w44) + (c1_main*x_cg*z1_dot) + (c1_main*xg_main*z2_main_dot) + (c1_nose*x_cg*z1_dot) + (c1_nose*xg_nose*z2_nose_dot) + (k1_main*x_cg*z1) + (k1_main*xg_main*z2_main) + (k1_nose*x_cg*z1) + (k1_nose*xg_nose*z2_nose) + (2.0*c1_main*theta_dot*x_cg*xg_main) + (2.0*c1_nose*theta_dot*x_cg*xg_nose) + (2.0*k1_main*theta*x_cg*xg_main) + (2.0*k1_nose*theta*x_cg*xg_nose))),
        (_w45*((-_w12) + (-_w46) + (-_w47) + (c2_nose*y_nose_dot) + (k2_nose*y_nose))),
        (_w48*((-_w22) + (-_w49) + (-_w50) + (c2_main*y_main_dot) + (k2_main*y_main))))
    body_acceleration = ((_w0*_w1) + (_w0*_w13) + (_w0*_w14) + (_w0*_w17) + (_w0*_w18) + (_w0*_w2) + (_w0*_w6) + (_w0*_w8) + (-(_w0*_w10)) + (-(_w0*_w11)) + (-(_w0*_w15)) + (-(_w0*_w16)) + (-(_w0*_w20)) + (-(_w0*_w21)) + (-(_w0*_w3)) + (-(_w0*_w4)))
    pitch_acceleration = ((-(_w23*_w24)) + (-(_w23*_w25)) + (-(_w23*_w26)) + (-(_w23*_w27)) + (-(_w23*_w28)) + (-(_w23*_w29)) + (-(_w23*_w30)) + (-(_w23*_w31)) + (-(_w23*_w33)) + (-(_w23*_w35)) + (-(_w23*_w36)) + (-(_w23*_w38)) + (-(_w23*_w40)) + (-(_w23*_w41)) + (-(_w23*_w43)) + (-(_w23*_w44)) + (_w23*c1_main*x_cg*z1_dot) + (_w23*c1_main*xg_main*z2_main_dot) + (_w23*c1_nose*x_cg*z1_dot) + (_w23*c1_nose*xg_nose*z2_nose_dot) + (_w23*k1_main*x_cg*z1) + (_w23*k1_main*xg_main*z2_main) + (_w23*k1_nose*x_cg*z1) + (_w23*k1_nose*xg_nose*z2_nose) + (2.0*_w23*c1_main*theta_dot*x_cg*xg_main) + (2.0*_w23*c1_nose*theta_dot*x_cg*xg_nose) + (2.0*_w23*k1_main*theta*x_cg*xg_main) + (2.0*_w23*k1_nose*theta*x_cg*xg_nose))
    stroke_nose = ((-_w51) + (-z2_nose) + (theta*xg_nose))
    strut_force_nose = _w12
    tyre_force_nose = ((-_w46) + (-_w47) + (c2_nose*y_nose_dot) + (k2_nose*y_nose))
    tyre_deflection_nose = (y_nose + (-z2_nose))
    wheel_acceleration_nose = ((-(_w1*_w45)) + (-(_w2*_w45)) + (-(_w45*_w46)) + (-(_w45*_w47)) + (-(_w45*_w6)) + (-(_w45*_w8)) + (_w45*c1_nose*z1_dot) + (_w45*c2_nose*y_nose_dot) + (_w45*k1_nose*z1) + (_w45*k2_nose*y_nose) + (_w45*c1_nose*theta_dot*xg_nose) + (_w45*k1_nose*theta*xg_nose))
    stroke_main = _w52
    strut_force_main = _w22
    tyre_force_main = _w53
    tyre_deflection_main = _w54
    wheel_acceleration_main = ((-(_w13*_w48)) + (-(_w14*_w48)) + (-(_w17*_w48)) + (-(_w18*_w48)) + (-(_w48*_w49)) + (-(_w48*_w50)) + (_w48*c1_main*z1_dot) + (_w48*c2_main*y_main_dot) + (_w48*k1_main*z1) + (_w48*k2_main*y_main) + (_w48*c1_main*theta_dot*xg_main) + (_w48*k1_main*theta*xg_main))
    stroke = _w52
    strut_force = _w22
    tyre_force = _w53
    tyre_deflection = _w54
    return ca.Function(
        'aircraft_pitch',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, pitch_acceleration, stroke_nose, strut_force_nose, tyre_force_nose, tyre_deflection_nose, wheel_acceleration_nose, stroke_main, strut_force_main, tyre_force_main, tyre_deflection_main, wheel_acceleration_main, stroke, strut_force, tyre_force, tyre_deflection],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'pitch_acceleration', 'stroke_nose', 'strut_force_nose', 'tyre_force_nose', 'tyre_deflection_nose', 'wheel_acceleration_nose', 'stroke_main', 'strut_force_main', 'tyre_force_main', 'tyre_deflection_main', 'wheel_acceleration_main', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 4)
    _p = ca.SX.sym('p', 15)
    z1 = _x[0]
    theta = _x[1]
    z2_nose = _x[2]
    z2_main = _x[3]
    z1_dot = _x[4]
    theta_dot = _x[5]
    z2_nose_dot = _x[6]
    z2_main_dot = _x[7]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_main = _u[2]
    y_main_dot = _u[3]
    m1 = _p[0]
    I_pitch = _p[1]
    m2_nose = _p[2]
    m2_main = _p[3]
    k1_nose = _p[4]
    c1_nose = _p[5]
    k2_nose = _p[6]
    c2_nose = _p[7]
    k1_main = _p[8]
    c1_main = _p[9]
    k2_main = _p[10]
    c2_main = _p[11]
    x_cg = _p[12]
    xg_nose = _p[13]
    xg_main = _p[14]
    _w0 = (1.0/m1)
    _w1 = ((k1_nose*x_cg) + (-(k1_nose*xg_nose)))
    _w2 = ((k1_main*x_cg) + (-(k1_main*xg_main)))
    _w3 = (_w1 + _w2)
    _w4 = ((c1_nose*x_cg) + (-(c1_nose*xg_nose)))
    _w5 = ((c1_main*x_cg) + (-(c1_main*xg_main)))
    _w6 = (_w4 + _w5)
    _w7 = (1.0/I_pitch)
    _w8 = ca.constpow(x_cg, 2)
    _w9 = ca.constpow(xg_main, 2)
    _w10 = ca.constpow(xg_nose, 2)
    _w11 = (-_w1)
    _w12 = (-_w2)
    _w13 = (-_w4)
    _w14 = (-_w5)
    _w15 = (1.0/m2_nose)
    _w16 = (1.0/m2_main)
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0),
        ca.horzcat((_w0*((-k1_main) + (-k1_nose))), (_w0*_w3), (_w0*k1_nose), (_w0*k1_main), (_w0*((-c1_main) + (-c1_nose))), (_w0*_w6), (_w0*c1_nose), (_w0*c1_main)),
        ca.horzcat((_w3*_w7), (_w7*((-(_w10*k1_nose)) + (-(_w8*k1_main)) + (-(_w8*k1_nose)) + (-(_w9*k1_main)) + (2.0*k1_main*x_cg*xg_main) + (2.0*k1_nose*x_cg*xg_nose))), (_w11*_w7), (_w12*_w7), (_w6*_w7), (_w7*((-(_w10*c1_nose)) + (-(_w8*c1_main)) + (-(_w8*c1_nose)) + (-(_w9*c1_main)) + (2.0*c1_main*x_cg*xg_main) + (2.0*c1_nose*x_cg*xg_nose))), (_w13*_w7), (_w14*_w7)),
        ca.horzcat((_w15*k1_nose), (_w11*_w15), (_w15*((-k1_nose) + (-k2_nose))), 0.0, (_w15*c1_nose), (_w13*_w15), (_w15*((-c1_nose) + (-c2_nose))), 0.0),
        ca.horzcat((_w16*k1_main), (_w12*_w16), 0.0, (_w16*((-k1_main) + (-k2_main))), (_w16*c1_main), (_w14*_w16), 0.0, (_w16*((-c1_main) + (-c2_main)))))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w15*k2_nose), (_w15*c2_nose), 0.0, 0.0),
        ca.horzcat(0.0, 0.0, (_w16*k2_main), (_w16*c2_main)))
    return ca.Function(
        'aircraft_pitch_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 4)
    _p = ca.SX.sym('p', 15)
    z1 = _x[0]
    theta = _x[1]
    z2_nose = _x[2]
    z2_main = _x[3]
    z1_dot = _x[4]
    theta_dot = _x[5]
    z2_nose_dot = _x[6]
    z2_main_dot = _x[7]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_main = _u[2]
    y_main_dot = _u[3]
    m1 = _p[0]
    I_pitch = _p[1]
    m2_nose = _p[2]
    m2_main = _p[3]
    k1_nose = _p[4]
    c1_nose = _p[5]
    k2_nose = _p[6]
    c2_nose = _p[7]
    k1_main = _p[8]
    c1_main = _p[9]
    k2_main = _p[10]
    c2_main = _p[11]
    x_cg = _p[12]
    xg_nose = _p[13]
    xg_main = _p[14]
    _w0 = (c1_nose*xg_nose)
    _w1 = ((-_w0) + (c1_nose*x_cg))
    _w2 = (c1_main*xg_main)
    _w3 = ((-_w2) + (c1_main*x_cg))
    _w4 = ((-_w1) + (-_w3))
    _w5 = (-c1_nose)
    _w6 = (-c1_main)
    _w7 = ca.constpow(x_cg, 2)
    _w8 = ca.constpow(xg_main, 2)
    _w9 = ca.constpow(xg_nose, 2)
    _w10 = (2.0*x_cg)
    _w11 = (k1_nose*xg_nose)
    _w12 = ((-_w11) + (k1_nose*x_cg))
    _w13 = (k1_main*xg_main)
    _w14 = ((-_w13) + (k1_main*x_cg))
    _w15 = ((-_w12) + (-_w14))
    _w16 = (-k1_nose)
    _w17 = (-k1_main)
    M = ca.vertcat(
        ca.horzcat(m1, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, I_pitch, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, m2_nose, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, m2_main))
    C = ca.vertcat(
        ca.horzcat((c1_main + c1_nose), _w4, _w5, _w6),
        ca.horzcat(_w4, ((_w7*c1_main) + (_w7*c1_nose) + (_w8*c1_main) + (_w9*c1_nose) + (-(_w0*_w10)) + (-(_w10*_w2))), _w1, _w3),
        ca.horzcat(_w5, _w1, (c1_nose + c2_nose), 0.0),
        ca.horzcat(_w6, _w3, 0.0, (c1_main + c2_main)))
    K = ca.vertcat(
        ca.horzcat((k1_main + k1_nose), _w15, _w16, _w17),
        ca.horzcat(_w15, ((_w7*k1_main) + (_w7*k1_nose) + (_w8*k1_main) + (_w9*k1_nose) + (-(_w10*_w11)) + (-(_w10*_w13))), _w12, _w14),
        ca.horzcat(_w16, _w12, (k1_nose + k2_nose), 0.0),
        ca.horzcat(_w17, _w14, 0.0, (k1_main + k2_main)))
    F = ca.vertcat(
        0.0,
        0.0,
        ((c2_nose*y_nose_dot) + (k2_nose*y_nose)),
        ((c2_main*y_main_dot) + (k2_main*y_main)))
    return ca.Function(
        'aircraft_pitch_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
