# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: aircraft_full
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Full aircraft, Fokker 50 class: nose gear + left and right main gears (6 DOF: heave, pitch, roll, 3 wheels).

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['aircraft_full']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (12):
    0   z1               [m]  aircraft body (CG): vertical displacement
    1   theta            [rad]  aircraft body (CG): pitch angle, nose up
    2   phi              [rad]  aircraft body (CG): roll angle, right wing down
    3   z2_nose          [m]  unsprung mass of gear nose: vertical displacement
    4   z2_left          [m]  unsprung mass of gear left: vertical displacement
    5   z2_right         [m]  unsprung mass of gear right: vertical displacement
    6   z1_dot           [m/s]  rate of z1
    7   theta_dot        [rad/s]  rate of theta
    8   phi_dot          [rad/s]  rate of phi
    9   z2_nose_dot      [m/s]  rate of z2_nose
    10  z2_left_dot      [m/s]  rate of z2_left
    11  z2_right_dot     [m/s]  rate of z2_right

Inputs u (6):
    0   y_nose           [m]  runway elevation under the tyre
    1   y_nose_dot       [m/s]  runway elevation rate under the tyre
    2   y_left           [m]  runway elevation under the tyre
    3   y_left_dot       [m/s]  runway elevation rate under the tyre
    4   y_right          [m]  runway elevation under the tyre
    5   y_right_dot      [m/s]  runway elevation rate under the tyre

Parameters p (26 scalars):
    0   m1               [kg]  sprung mass (aircraft body)
    1   I_pitch          [kg*m^2]  body pitch inertia about the CG
    2   I_roll           [kg*m^2]  body roll inertia about the CG
    3   m2_nose          [kg]  unsprung mass of gear nose
    4   m2_left          [kg]  unsprung mass of gear left
    5   m2_right         [kg]  unsprung mass of gear right
    6   k1_nose          [N/m]  strut stiffness of gear nose
    7   c1_nose          [N*s/m]  strut damping of gear nose
    8   k2_nose          [N/m]  tyre stiffness of gear nose
    9   c2_nose          [N*s/m]  tyre damping of gear nose
    10  k1_left          [N/m]  strut stiffness of gear left
    11  c1_left          [N*s/m]  strut damping of gear left
    12  k2_left          [N/m]  tyre stiffness of gear left
    13  c2_left          [N*s/m]  tyre damping of gear left
    14  k1_right         [N/m]  strut stiffness of gear right
    15  c1_right         [N*s/m]  strut damping of gear right
    16  k2_right         [N/m]  tyre stiffness of gear right
    17  c2_right         [N*s/m]  tyre damping of gear right
    18  x_cg             [m]  CG position, forward
    19  y_cg             [m]  CG position, to the right
    20  xg_nose          [m]  axle position of gear nose, forward
    21  yg_nose          [m]  axle position of gear nose, to the right
    22  xg_left          [m]  axle position of gear left, forward
    23  yg_left          [m]  axle position of gear left, to the right
    24  xg_right         [m]  axle position of gear right, forward
    25  yg_right         [m]  axle position of gear right, to the right

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  CG heave acceleration z1''
    1   pitch_acceleration [rad/s^2]  pitch acceleration theta''
    2   roll_acceleration [rad/s^2]  roll acceleration phi''
    3   stroke_nose      [m]  gear travel z_body - z2 of gear nose
    4   strut_force_nose [N]  strut force of gear nose, compression positive
    5   tyre_force_nose  [N]  tyre force of gear nose
    6   tyre_deflection_nose [m]  tyre deflection y - z2 of gear nose
    7   wheel_acceleration_nose [m/s^2]  unsprung-mass acceleration of gear nose
    8   stroke_left      [m]  gear travel z_body - z2 of gear left
    9   strut_force_left [N]  strut force of gear left, compression positive
    10  tyre_force_left  [N]  tyre force of gear left
    11  tyre_deflection_left [m]  tyre deflection y - z2 of gear left
    12  wheel_acceleration_left [m/s^2]  unsprung-mass acceleration of gear left
    13  stroke_right     [m]  gear travel z_body - z2 of gear right
    14  strut_force_right [N]  strut force of gear right, compression positive
    15  tyre_force_right [N]  tyre force of gear right
    16  tyre_deflection_right [m]  tyre deflection y - z2 of gear right
    17  wheel_acceleration_right [m/s^2]  unsprung-mass acceleration of gear right
    18  stroke           [m]  gear travel z_body - z2 of the reference gear left
    19  strut_force      [N]  strut force of the reference gear left, compression positive
    20  tyre_force       [N]  tyre force of the reference gear left
    21  tyre_deflection  [m]  tyre deflection y - z2 of the reference gear left

Linear (xdot = A x + B u exactly): True.
"""

import casadi as ca

NAME = 'aircraft_full'
TITLE = 'Full aircraft, Fokker 50 class: nose gear + left and right main gears (6 DOF: heave, pitch, roll, 3 wheels)'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = True
INTEGRATOR = 'rk4'
COORDINATES = ('z1', 'theta', 'phi', 'z2_nose', 'z2_left', 'z2_right')
STATES = (
    ('z1', 'm', 'aircraft body (CG): vertical displacement'),
    ('theta', 'rad', 'aircraft body (CG): pitch angle, nose up'),
    ('phi', 'rad', 'aircraft body (CG): roll angle, right wing down'),
    ('z2_nose', 'm', 'unsprung mass of gear nose: vertical displacement'),
    ('z2_left', 'm', 'unsprung mass of gear left: vertical displacement'),
    ('z2_right', 'm', 'unsprung mass of gear right: vertical displacement'),
    ('z1_dot', 'm/s', 'rate of z1'),
    ('theta_dot', 'rad/s', 'rate of theta'),
    ('phi_dot', 'rad/s', 'rate of phi'),
    ('z2_nose_dot', 'm/s', 'rate of z2_nose'),
    ('z2_left_dot', 'm/s', 'rate of z2_left'),
    ('z2_right_dot', 'm/s', 'rate of z2_right'),
)
INPUTS = (
    ('y_nose', 'm', 'runway elevation under the tyre'),
    ('y_nose_dot', 'm/s', 'runway elevation rate under the tyre'),
    ('y_left', 'm', 'runway elevation under the tyre'),
    ('y_left_dot', 'm/s', 'runway elevation rate under the tyre'),
    ('y_right', 'm', 'runway elevation under the tyre'),
    ('y_right_dot', 'm/s', 'runway elevation rate under the tyre'),
)
PARAMETERS = (
    ('m1', 'kg', 'sprung mass (aircraft body)'),
    ('I_pitch', 'kg*m^2', 'body pitch inertia about the CG'),
    ('I_roll', 'kg*m^2', 'body roll inertia about the CG'),
    ('m2_nose', 'kg', 'unsprung mass of gear nose'),
    ('m2_left', 'kg', 'unsprung mass of gear left'),
    ('m2_right', 'kg', 'unsprung mass of gear right'),
    ('k1_nose', 'N/m', 'strut stiffness of gear nose'),
    ('c1_nose', 'N*s/m', 'strut damping of gear nose'),
    ('k2_nose', 'N/m', 'tyre stiffness of gear nose'),
    ('c2_nose', 'N*s/m', 'tyre damping of gear nose'),
    ('k1_left', 'N/m', 'strut stiffness of gear left'),
    ('c1_left', 'N*s/m', 'strut damping of gear left'),
    ('k2_left', 'N/m', 'tyre stiffness of gear left'),
    ('c2_left', 'N*s/m', 'tyre damping of gear left'),
    ('k1_right', 'N/m', 'strut stiffness of gear right'),
    ('c1_right', 'N*s/m', 'strut damping of gear right'),
    ('k2_right', 'N/m', 'tyre stiffness of gear right'),
    ('c2_right', 'N*s/m', 'tyre damping of gear right'),
    ('x_cg', 'm', 'CG position, forward'),
    ('y_cg', 'm', 'CG position, to the right'),
    ('xg_nose', 'm', 'axle position of gear nose, forward'),
    ('yg_nose', 'm', 'axle position of gear nose, to the right'),
    ('xg_left', 'm', 'axle position of gear left, forward'),
    ('yg_left', 'm', 'axle position of gear left, to the right'),
    ('xg_right', 'm', 'axle position of gear right, forward'),
    ('yg_right', 'm', 'axle position of gear right, to the right'),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "CG heave acceleration z1''"),
    ('pitch_acceleration', 'rad/s^2', "pitch acceleration theta''"),
    ('roll_acceleration', 'rad/s^2', "roll acceleration phi''"),
    ('stroke_nose', 'm', 'gear travel z_body - z2 of gear nose'),
    ('strut_force_nose', 'N', 'strut force of gear nose, compression positive'),
    ('tyre_force_nose', 'N', 'tyre force of gear nose'),
    ('tyre_deflection_nose', 'm', 'tyre deflection y - z2 of gear nose'),
    ('wheel_acceleration_nose', 'm/s^2', 'unsprung-mass acceleration of gear nose'),
    ('stroke_left', 'm', 'gear travel z_body - z2 of gear left'),
    ('strut_force_left', 'N', 'strut force of gear left, compression positive'),
    ('tyre_force_left', 'N', 'tyre force of gear left'),
    ('tyre_deflection_left', 'm', 'tyre deflection y - z2 of gear left'),
    ('wheel_acceleration_left', 'm/s^2', 'unsprung-mass acceleration of gear left'),
    ('stroke_right', 'm', 'gear travel z_body - z2 of gear right'),
    ('strut_force_right', 'N', 'strut force of gear right, compression positive'),
    ('tyre_force_right', 'N', 'tyre force of gear right'),
    ('tyre_deflection_right', 'm', 'tyre deflection y - z2 of gear right'),
    ('wheel_acceleration_right', 'm/s^2', 'unsprung-mass acceleration of gear right'),
    ('stroke', 'm', 'gear travel z_body - z2 of the reference gear left'),
    ('strut_force', 'N', 'strut force of the reference gear left, compression positive'),
    ('tyre_force', 'N', 'tyre force of the reference gear left'),
    ('tyre_deflection', 'm', 'tyre deflection y - z2 of the reference gear left'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'm1': (19800.0, '> 0', 'assumed: Fokker 50 class, about the maximum landing weight'),
    'I_pitch': (410000.0, '> 0', 'assumed: Fokker 50 class, Roskam radius of gyration R_y = 0.36'),
    'I_roll': (240000.0, '> 0', 'assumed: Fokker 50 class, Roskam radius of gyration R_x = 0.24'),
    'm2_nose': (90.0, '> 0', 'assumed: nose wheel, axle and lower strut'),
    'm2_left': (260.0, '> 0', 'assumed: each main gear is the quarter gear'),
    'm2_right': (260.0, '> 0', 'assumed: each main gear is the quarter gear'),
    'k1_nose': (81144.65, '> 0', 'assumed: quarter strut scaled to the 2200 kg nose share (same frequency, zeta1 = 0.35)'),
    'c1_nose': (9352.75, '> 0', 'assumed: quarter strut scaled to the 2200 kg nose share (same frequency, zeta1 = 0.35)'),
    'k2_nose': (500000.0, '> 0', 'assumed: twin small nose tyres'),
    'c2_nose': (1446.4, '> 0', 'assumed: tyre damping ratio zeta2 = 0.10, as the quarter gear'),
    'k1_left': (324578.6, '> 0', 'assumed: each main gear is the quarter gear'),
    'c1_left': (37411.0, '> 0', 'assumed: each main gear is the quarter gear'),
    'k2_left': (1000000.0, '> 0', 'assumed: each main gear is the quarter gear'),
    'c2_left': (3711.6, '> 0', 'assumed: each main gear is the quarter gear'),
    'k1_right': (324578.6, '> 0', 'assumed: each main gear is the quarter gear'),
    'c1_right': (37411.0, '> 0', 'assumed: each main gear is the quarter gear'),
    'k2_right': (1000000.0, '> 0', 'assumed: each main gear is the quarter gear'),
    'c2_right': (3711.6, '> 0', 'assumed: each main gear is the quarter gear'),
    'x_cg': (1.08, 'finite', 'assumed: Fokker 50 class, nose share 1/9'),
    'y_cg': (0.0, 'finite', 'assumed: Fokker 50 class, centreline'),
    'xg_nose': (9.72, 'finite', 'assumed: Fokker 50 class, wheelbase 9.70 m rounded'),
    'yg_nose': (0.0, 'finite', 'assumed: Fokker 50 class, track 7.20 m'),
    'xg_left': (0.0, 'finite', 'assumed: Fokker 50 class, frame origin at the main axles'),
    'yg_left': (-3.6, 'finite', 'assumed: Fokker 50 class, track 7.20 m'),
    'xg_right': (0.0, 'finite', 'assumed: Fokker 50 class, frame origin at the main axles'),
    'yg_right': (3.6, 'finite', 'assumed: Fokker 50 class, track 7.20 m'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('full',)
KIND = 'aircraft'
TRAITS = ('aircraft',)
EXTRA = {'aircraft': {'gears': [{'name': 'nose', 'strut': 'LinearStrut', 'x': 9.72, 'y': 0.0, 'controller': None}, {'name': 'left', 'strut': 'LinearStrut', 'x': 0.0, 'y': -3.6, 'controller': None}, {'name': 'right', 'strut': 'LinearStrut', 'x': 0.0, 'y': 3.6, 'controller': None}], 'stations': [{'name': 'cockpit', 'x': 11.5, 'y': 0.0}, {'name': 'cg', 'x': 1.08, 'y': 0.0}, {'name': 'aft_cabin', 'x': -6.0, 'y': 0.0}], 'coordinates': {'z1': 'm1', 'theta': 'I_pitch', 'phi': 'I_roll', 'z2_nose': 'm2_nose', 'z2_left': 'm2_left', 'z2_right': 'm2_right'}, 'reference_gear': 'left', 'roll': True, 'oleo': False}, 'limits': {'stroke_m': 0.4}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:strut_spring_nose': 'k_{1 nose} \\left(\\phi \\left(- y_{cg} + yg_{nose}\\right) - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)',
    'force:strut_damper_nose': 'c_{1 nose} \\left(\\dot{\\phi} \\left(- y_{cg} + yg_{nose}\\right) - \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right)',
    'force:tyre_nose': 'c_{2 nose} \\left(\\dot{y_{nose}} - \\dot{z_{2 nose}}\\right) + k_{2 nose} \\left(y_{nose} - z_{2 nose}\\right)',
    'force:strut_spring_left': 'k_{1 left} \\left(\\phi \\left(- y_{cg} + yg_{left}\\right) - \\theta \\left(- x_{cg} + xg_{left}\\right) - z_{1} + z_{2 left}\\right)',
    'force:strut_damper_left': 'c_{1 left} \\left(\\dot{\\phi} \\left(- y_{cg} + yg_{left}\\right) - \\dot{\\theta} \\left(- x_{cg} + xg_{left}\\right) - \\dot{z_{1}} + \\dot{z_{2 left}}\\right)',
    'force:tyre_left': 'c_{2 left} \\left(\\dot{y_{left}} - \\dot{z_{2 left}}\\right) + k_{2 left} \\left(y_{left} - z_{2 left}\\right)',
    'force:strut_spring_right': 'k_{1 right} \\left(\\phi \\left(- y_{cg} + yg_{right}\\right) - \\theta \\left(- x_{cg} + xg_{right}\\right) - z_{1} + z_{2 right}\\right)',
    'force:strut_damper_right': 'c_{1 right} \\left(\\dot{\\phi} \\left(- y_{cg} + yg_{right}\\right) - \\dot{\\theta} \\left(- x_{cg} + xg_{right}\\right) - \\dot{z_{1}} + \\dot{z_{2 right}}\\right)',
    'force:tyre_right': 'c_{2 right} \\left(\\dot{y_{right}} - \\dot{z_{2 right}}\\right) + k_{2 right} \\left(y_{right} - z_{2 right}\\right)',
    'eom': '\\begin{aligned}m_{1}\\,\\ddot{z_{1}} &= - c_{1 left} \\dot{\\phi} y_{cg} + c_{1 left} \\dot{\\phi} yg_{left} + c_{1 left} \\dot{\\theta} x_{cg} - c_{1 left} \\dot{\\theta} xg_{left} - c_{1 left} \\dot{z_{1}} + c_{1 left} \\dot{z_{2 left}} - c_{1 nose} \\dot{\\phi} y_{cg} + c_{1 nose} \\dot{\\phi} yg_{nose} + c_{1 nose} \\dot{\\theta} x_{cg} - c_{1 nose} \\dot{\\theta} xg_{nose} - c_{1 nose} \\dot{z_{1}} + c_{1 nose} \\dot{z_{2 nose}} - c_{1 right} \\dot{\\phi} y_{cg} + c_{1 right} \\dot{\\phi} yg_{right} + c_{1 right} \\dot{\\theta} x_{cg} - c_{1 right} \\dot{\\theta} xg_{right} - c_{1 right} \\dot{z_{1}} + c_{1 right} \\dot{z_{2 right}} - k_{1 left} \\phi y_{cg} + k_{1 left} \\phi yg_{left} + k_{1 left} \\theta x_{cg} - k_{1 left} \\theta xg_{left} - k_{1 left} z_{1} + k_{1 left} z_{2 left} - k_{1 nose} \\phi y_{cg} + k_{1 nose} \\phi yg_{nose} + k_{1 nose} \\theta x_{cg} - k_{1 nose} \\theta xg_{nose} - k_{1 nose} z_{1} + k_{1 nose} z_{2 nose} - k_{1 right} \\phi y_{cg} + k_{1 right} \\phi yg_{right} + k_{1 right} \\theta x_{cg} - k_{1 right} \\theta xg_{right} - k_{1 right} z_{1} + k_{1 right} z_{2 right} \\\\ I_{pitch}\\,\\ddot{\\theta} &= c_{1 left} \\dot{\\phi} x_{cg} y_{cg} - c_{1 left} \\dot{\\phi} x_{cg} yg_{left} - c_{1 left} \\dot{\\phi} xg_{left} y_{cg} + c_{1 left} \\dot{\\phi} xg_{left} yg_{left} - c_{1 left} \\dot{\\theta} x_{cg}^{2} + 2 c_{1 left} \\dot{\\theta} x_{cg} xg_{left} - c_{1 left} \\dot{\\theta} xg_{left}^{2} + c_{1 left} x_{cg} \\dot{z_{1}} - c_{1 left} x_{cg} \\dot{z_{2 left}} - c_{1 left} xg_{left} \\dot{z_{1}} + c_{1 left} xg_{left} \\dot{z_{2 left}} + c_{1 nose} \\dot{\\phi} x_{cg} y_{cg} - c_{1 nose} \\dot{\\phi} x_{cg} yg_{nose} - c_{1 nose} \\dot{\\phi} xg_{nose} y_{cg} + c_{1 nose} \\dot{\\phi} xg_{nose} yg_{nose} - c_{1 nose} \\dot{\\theta} x_{cg}^{2} + 2 c_{1 nose} \\dot{\\theta} x_{cg} xg_{nose} - c_{1 nose} \\dot{\\theta} xg_{nose}^{2} + c_{1 nose} x_{cg} \\dot{z_{1}} - c_{1 nose} x_{cg} \\dot{z_{2 nose}} - c_{1 nose} xg_{nose} \\dot{z_{1}} + c_{1 nose} xg_{nose} \\dot{z_{2 nose}} + c_{1 right} \\dot{\\phi} x_{cg} y_{cg} - c_{1 right} \\dot{\\phi} x_{cg} yg_{right} - c_{1 right} \\dot{\\phi} xg_{right} y_{cg} + c_{1 right} \\dot{\\phi} xg_{right} yg_{right} - c_{1 right} \\dot{\\theta} x_{cg}^{2} + 2 c_{1 right} \\dot{\\theta} x_{cg} xg_{right} - c_{1 right} \\dot{\\theta} xg_{right}^{2} + c_{1 right} x_{cg} \\dot{z_{1}} - c_{1 right} x_{cg} \\dot{z_{2 right}} - c_{1 right} xg_{right} \\dot{z_{1}} + c_{1 right} xg_{right} \\dot{z_{2 right}} + k_{1 left} \\phi x_{cg} y_{cg} - k_{1 left} \\phi x_{cg} yg_{left} - k_{1 left} \\phi xg_{left} y_{cg} + k_{1 left} \\phi xg_{left} yg_{left} - k_{1 left} \\theta x_{cg}^{2} + 2 k_{1 left} \\theta x_{cg} xg_{left} - k_{1 left} \\theta xg_{left}^{2} + k_{1 left} x_{cg} z_{1} - k_{1 left} x_{cg} z_{2 left} - k_{1 left} xg_{left} z_{1} + k_{1 left} xg_{left} z_{2 left} + k_{1 nose} \\phi x_{cg} y_{cg} - k_{1 nose} \\phi x_{cg} yg_{nose} - k_{1 nose} \\phi xg_{nose} y_{cg} + k_{1 nose} \\phi xg_{nose} yg_{nose} - k_{1 nose} \\theta x_{cg}^{2} + 2 k_{1 nose} \\theta x_{cg} xg_{nose} - k_{1 nose} \\theta xg_{nose}^{2} + k_{1 nose} x_{cg} z_{1} - k_{1 nose} x_{cg} z_{2 nose} - k_{1 nose} xg_{nose} z_{1} + k_{1 nose} xg_{nose} z_{2 nose} + k_{1 right} \\phi x_{cg} y_{cg} - k_{1 right} \\phi x_{cg} yg_{right} - k_{1 right} \\phi xg_{right} y_{cg} + k_{1 right} \\phi xg_{right} yg_{right} - k_{1 right} \\theta x_{cg}^{2} + 2 k_{1 right} \\theta x_{cg} xg_{right} - k_{1 right} \\theta xg_{right}^{2} + k_{1 right} x_{cg} z_{1} - k_{1 right} x_{cg} z_{2 right} - k_{1 right} xg_{right} z_{1} + k_{1 right} xg_{right} z_{2 right} \\\\ I_{roll}\\,\\ddot{\\phi} &= - c_{1 left} \\dot{\\phi} y_{cg}^{2} + 2 c_{1 left} \\dot{\\phi} y_{cg} yg_{left} - c_{1 left} \\dot{\\phi} yg_{left}^{2} + c_{1 left} \\dot{\\theta} x_{cg} y_{cg} - c_{1 left} \\dot{\\theta} x_{cg} yg_{left} - c_{1 left} \\dot{\\theta} xg_{left} y_{cg} + c_{1 left} \\dot{\\theta} xg_{left} yg_{left} - c_{1 left} y_{cg} \\dot{z_{1}} + c_{1 left} y_{cg} \\dot{z_{2 left}} + c_{1 left} yg_{left} \\dot{z_{1}} - c_{1 left} yg_{left} \\dot{z_{2 left}} - c_{1 nose} \\dot{\\phi} y_{cg}^{2} + 2 c_{1 nose} \\dot{\\phi} y_{cg} yg_{nose} - c_{1 nose} \\dot{\\phi} yg_{nose}^{2} + c_{1 nose} \\dot{\\theta} x_{cg} y_{cg} - c_{1 nose} \\dot{\\theta} x_{cg} yg_{nose} - c_{1 nose} \\dot{\\theta} xg_{nose} y_{cg} + c_{1 nose} \\dot{\\theta} xg_{nose} yg_{nose} - c_{1 nose} y_{cg} \\dot{z_{1}} + c_{1 nose} y_{cg} \\dot{z_{2 nose}} + c_{1 nose} yg_{nose} \\dot{z_{1}} - c_{1 nose} yg_{nose} \\dot{z_{2 nose}} - c_{1 right} \\dot{\\phi} y_{cg}^{2} + 2 c_{1 right} \\dot{\\phi} y_{cg} yg_{right} - c_{1 right} \\dot{\\phi} yg_{right}^{2} + c_{1 right} \\dot{\\theta} x_{cg} y_{cg} - c_{1 right} \\dot{\\theta} x_{cg} yg_{right} - c_{1 right} \\dot{\\theta} xg_{right} y_{cg} + c_{1 right} \\dot{\\theta} xg_{right} yg_{right} - c_{1 right} y_{cg} \\dot{z_{1}} + c_{1 right} y_{cg} \\dot{z_{2 right}} + c_{1 right} yg_{right} \\dot{z_{1}} - c_{1 right} yg_{right} \\dot{z_{2 right}} - k_{1 left} \\phi y_{cg}^{2} + 2 k_{1 left} \\phi y_{cg} yg_{left} - k_{1 left} \\phi yg_{left}^{2} + k_{1 left} \\theta x_{cg} y_{cg} - k_{1 left} \\theta x_{cg} yg_{left} - k_{1 left} \\theta xg_{left} y_{cg} + k_{1 left} \\theta xg_{left} yg_{left} - k_{1 left} y_{cg} z_{1} + k_{1 left} y_{cg} z_{2 left} + k_{1 left} yg_{left} z_{1} - k_{1 left} yg_{left} z_{2 left} - k_{1 nose} \\phi y_{cg}^{2} + 2 k_{1 nose} \\phi y_{cg} yg_{nose} - k_{1 nose} \\phi yg_{nose}^{2} + k_{1 nose} \\theta x_{cg} y_{cg} - k_{1 nose} \\theta x_{cg} yg_{nose} - k_{1 nose} \\theta xg_{nose} y_{cg} + k_{1 nose} \\theta xg_{nose} yg_{nose} - k_{1 nose} y_{cg} z_{1} + k_{1 nose} y_{cg} z_{2 nose} + k_{1 nose} yg_{nose} z_{1} - k_{1 nose} yg_{nose} z_{2 nose} - k_{1 right} \\phi y_{cg}^{2} + 2 k_{1 right} \\phi y_{cg} yg_{right} - k_{1 right} \\phi yg_{right}^{2} + k_{1 right} \\theta x_{cg} y_{cg} - k_{1 right} \\theta x_{cg} yg_{right} - k_{1 right} \\theta xg_{right} y_{cg} + k_{1 right} \\theta xg_{right} yg_{right} - k_{1 right} y_{cg} z_{1} + k_{1 right} y_{cg} z_{2 right} + k_{1 right} yg_{right} z_{1} - k_{1 right} yg_{right} z_{2 right} \\\\ m_{2 nose}\\,\\ddot{z_{2 nose}} &= c_{1 nose} \\dot{\\phi} y_{cg} - c_{1 nose} \\dot{\\phi} yg_{nose} - c_{1 nose} \\dot{\\theta} x_{cg} + c_{1 nose} \\dot{\\theta} xg_{nose} + c_{1 nose} \\dot{z_{1}} - c_{1 nose} \\dot{z_{2 nose}} + c_{2 nose} \\dot{y_{nose}} - c_{2 nose} \\dot{z_{2 nose}} + k_{1 nose} \\phi y_{cg} - k_{1 nose} \\phi yg_{nose} - k_{1 nose} \\theta x_{cg} + k_{1 nose} \\theta xg_{nose} + k_{1 nose} z_{1} - k_{1 nose} z_{2 nose} + k_{2 nose} y_{nose} - k_{2 nose} z_{2 nose} \\\\ m_{2 left}\\,\\ddot{z_{2 left}} &= c_{1 left} \\dot{\\phi} y_{cg} - c_{1 left} \\dot{\\phi} yg_{left} - c_{1 left} \\dot{\\theta} x_{cg} + c_{1 left} \\dot{\\theta} xg_{left} + c_{1 left} \\dot{z_{1}} - c_{1 left} \\dot{z_{2 left}} + c_{2 left} \\dot{y_{left}} - c_{2 left} \\dot{z_{2 left}} + k_{1 left} \\phi y_{cg} - k_{1 left} \\phi yg_{left} - k_{1 left} \\theta x_{cg} + k_{1 left} \\theta xg_{left} + k_{1 left} z_{1} - k_{1 left} z_{2 left} + k_{2 left} y_{left} - k_{2 left} z_{2 left} \\\\ m_{2 right}\\,\\ddot{z_{2 right}} &= c_{1 right} \\dot{\\phi} y_{cg} - c_{1 right} \\dot{\\phi} yg_{right} - c_{1 right} \\dot{\\theta} x_{cg} + c_{1 right} \\dot{\\theta} xg_{right} + c_{1 right} \\dot{z_{1}} - c_{1 right} \\dot{z_{2 right}} + c_{2 right} \\dot{y_{right}} - c_{2 right} \\dot{z_{2 right}} + k_{1 right} \\phi y_{cg} - k_{1 right} \\phi yg_{right} - k_{1 right} \\theta x_{cg} + k_{1 right} \\theta xg_{right} + k_{1 right} z_{1} - k_{1 right} z_{2 right} + k_{2 right} y_{right} - k_{2 right} z_{2 right}\\end{aligned}',
    'M': '\\left[\\begin{matrix}m_{1} & 0 & 0 & 0 & 0 & 0\\\\0 & I_{pitch} & 0 & 0 & 0 & 0\\\\0 & 0 & I_{roll} & 0 & 0 & 0\\\\0 & 0 & 0 & m_{2 nose} & 0 & 0\\\\0 & 0 & 0 & 0 & m_{2 left} & 0\\\\0 & 0 & 0 & 0 & 0 & m_{2 right}\\end{matrix}\\right]',
    'C': '\\left[\\begin{matrix}c_{1 left} + c_{1 nose} + c_{1 right} & - c_{1 left} x_{cg} + c_{1 left} xg_{left} - c_{1 nose} x_{cg} + c_{1 nose} xg_{nose} - c_{1 right} x_{cg} + c_{1 right} xg_{right} & c_{1 left} y_{cg} - c_{1 left} yg_{left} + c_{1 nose} y_{cg} - c_{1 nose} yg_{nose} + c_{1 right} y_{cg} - c_{1 right} yg_{right} & - c_{1 nose} & - c_{1 left} & - c_{1 right}\\\\- c_{1 left} x_{cg} + c_{1 left} xg_{left} - c_{1 nose} x_{cg} + c_{1 nose} xg_{nose} - c_{1 right} x_{cg} + c_{1 right} xg_{right} & c_{1 left} x_{cg}^{2} - 2 c_{1 left} x_{cg} xg_{left} + c_{1 left} xg_{left}^{2} + c_{1 nose} x_{cg}^{2} - 2 c_{1 nose} x_{cg} xg_{nose} + c_{1 nose} xg_{nose}^{2} + c_{1 right} x_{cg}^{2} - 2 c_{1 right} x_{cg} xg_{right} + c_{1 right} xg_{right}^{2} & - c_{1 left} x_{cg} y_{cg} + c_{1 left} x_{cg} yg_{left} + c_{1 left} xg_{left} y_{cg} - c_{1 left} xg_{left} yg_{left} - c_{1 nose} x_{cg} y_{cg} + c_{1 nose} x_{cg} yg_{nose} + c_{1 nose} xg_{nose} y_{cg} - c_{1 nose} xg_{nose} yg_{nose} - c_{1 right} x_{cg} y_{cg} + c_{1 right} x_{cg} yg_{right} + c_{1 right} xg_{right} y_{cg} - c_{1 right} xg_{right} yg_{right} & c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} & c_{1 left} x_{cg} - c_{1 left} xg_{left} & c_{1 right} x_{cg} - c_{1 right} xg_{right}\\\\c_{1 left} y_{cg} - c_{1 left} yg_{left} + c_{1 nose} y_{cg} - c_{1 nose} yg_{nose} + c_{1 right} y_{cg} - c_{1 right} yg_{right} & - c_{1 left} x_{cg} y_{cg} + c_{1 left} x_{cg} yg_{left} + c_{1 left} xg_{left} y_{cg} - c_{1 left} xg_{left} yg_{left} - c_{1 nose} x_{cg} y_{cg} + c_{1 nose} x_{cg} yg_{nose} + c_{1 nose} xg_{nose} y_{cg} - c_{1 nose} xg_{nose} yg_{nose} - c_{1 right} x_{cg} y_{cg} + c_{1 right} x_{cg} yg_{right} + c_{1 right} xg_{right} y_{cg} - c_{1 right} xg_{right} yg_{right} & c_{1 left} y_{cg}^{2} - 2 c_{1 left} y_{cg} yg_{left} + c_{1 left} yg_{left}^{2} + c_{1 nose} y_{cg}^{2} - 2 c_{1 nose} y_{cg} yg_{nose} + c_{1 nose} yg_{nose}^{2} + c_{1 right} y_{cg}^{2} - 2 c_{1 right} y_{cg} yg_{right} + c_{1 right} yg_{right}^{2} & - c_{1 nose} y_{cg} + c_{1 nose} yg_{nose} & - c_{1 left} y_{cg} + c_{1 left} yg_{left} & - c_{1 right} y_{cg} + c_{1 right} yg_{right}\\\\- c_{1 nose} & c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} & - c_{1 nose} y_{cg} + c_{1 nose} yg_{nose} & c_{1 nose} + c_{2 nose} & 0 & 0\\\\- c_{1 left} & c_{1 left} x_{cg} - c_{1 left} xg_{left} & - c_{1 left} y_{cg} + c_{1 left} yg_{left} & 0 & c_{1 left} + c_{2 left} & 0\\\\- c_{1 right} & c_{1 right} x_{cg} - c_{1 right} xg_{right} & - c_{1 right} y_{cg} + c_{1 right} yg_{right} & 0 & 0 & c_{1 right} + c_{2 right}\\end{matrix}\\right]',
    'K': '\\left[\\begin{matrix}k_{1 left} + k_{1 nose} + k_{1 right} & - k_{1 left} x_{cg} + k_{1 left} xg_{left} - k_{1 nose} x_{cg} + k_{1 nose} xg_{nose} - k_{1 right} x_{cg} + k_{1 right} xg_{right} & k_{1 left} y_{cg} - k_{1 left} yg_{left} + k_{1 nose} y_{cg} - k_{1 nose} yg_{nose} + k_{1 right} y_{cg} - k_{1 right} yg_{right} & - k_{1 nose} & - k_{1 left} & - k_{1 right}\\\\- k_{1 left} x_{cg} + k_{1 left} xg_{left} - k_{1 nose} x_{cg} + k_{1 nose} xg_{nose} - k_{1 right} x_{cg} + k_{1 right} xg_{right} & k_{1 left} x_{cg}^{2} - 2 k_{1 left} x_{cg} xg_{left} + k_{1 left} xg_{left}^{2} + k_{1 nose} x_{cg}^{2} - 2 k_{1 nose} x_{cg} xg_{nose} + k_{1 nose} xg_{nose}^{2} + k_{1 right} x_{cg}^{2} - 2 k_{1 right} x_{cg} xg_{right} + k_{1 right} xg_{right}^{2} & - k_{1 left} x_{cg} y_{cg} + k_{1 left} x_{cg} yg_{left} + k_{1 left} xg_{left} y_{cg} - k_{1 left} xg_{left} yg_{left} - k_{1 nose} x_{cg} y_{cg} + k_{1 nose} x_{cg} yg_{nose} + k_{1 nose} xg_{nose} y_{cg} - k_{1 nose} xg_{nose} yg_{nose} - k_{1 right} x_{cg} y_{cg} + k_{1 right} x_{cg} yg_{right} + k_{1 right} xg_{right} y_{cg} - k_{1 right} xg_{right} yg_{right} & k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} & k_{1 left} x_{cg} - k_{1 left} xg_{left} & k_{1 right} x_{cg} - k_{1 right} xg_{right}\\\\k_{1 left} y_{cg} - k_{1 left} yg_{left} + k_{1 nose} y_{cg} - k_{1 nose} yg_{nose} + k_{1 right} y_{cg} - k_{1 right} yg_{right} & - k_{1 left} x_{cg} y_{cg} + k_{1 left} x_{cg} yg_{left} + k_{1 left} xg_{left} y_{cg} - k_{1 left} xg_{left} yg_{left} - k_{1 nose} x_{cg} y_{cg} + k_{1 nose} x_{cg} yg_{nose} + k_{1 nose} xg_{nose} y_{cg} - k_{1 nose} xg_{nose} yg_{nose} - k_{1 right} x_{cg} y_{cg} + k_{1 right} x_{cg} yg_{right} + k_{1 right} xg_{right} y_{cg} - k_{1 right} xg_{right} yg_{right} & k_{1 left} y_{cg}^{2} - 2 k_{1 left} y_{cg} yg_{left} + k_{1 left} yg_{left}^{2} + k_{1 nose} y_{cg}^{2} - 2 k_{1 nose} y_{cg} yg_{nose} + k_{1 nose} yg_{nose}^{2} + k_{1 right} y_{cg}^{2} - 2 k_{1 right} y_{cg} yg_{right} + k_{1 right} yg_{right}^{2} & - k_{1 nose} y_{cg} + k_{1 nose} yg_{nose} & - k_{1 left} y_{cg} + k_{1 left} yg_{left} & - k_{1 right} y_{cg} + k_{1 right} yg_{right}\\\\- k_{1 nose} & k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} & - k_{1 nose} y_{cg} + k_{1 nose} yg_{nose} & k_{1 nose} + k_{2 nose} & 0 & 0\\\\- k_{1 left} & k_{1 left} x_{cg} - k_{1 left} xg_{left} & - k_{1 left} y_{cg} + k_{1 left} yg_{left} & 0 & k_{1 left} + k_{2 left} & 0\\\\- k_{1 right} & k_{1 right} x_{cg} - k_{1 right} xg_{right} & - k_{1 right} y_{cg} + k_{1 right} yg_{right} & 0 & 0 & k_{1 right} + k_{2 right}\\end{matrix}\\right]',
    'F': '\\left[\\begin{matrix}0\\\\0\\\\0\\\\c_{2 nose} \\dot{y_{nose}} + k_{2 nose} y_{nose}\\\\c_{2 left} \\dot{y_{left}} + k_{2 left} y_{left}\\\\c_{2 right} \\dot{y_{right}} + k_{2 right} y_{right}\\end{matrix}\\right]',
    'A': '\\left[\\begin{array}{cccccccccccc}0 & 0 & 0 & 0 & 0 & 0 & 1 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0 & 0 & 1 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 1 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 1 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 1 & 0\\\\0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 0 & 1\\\\\\frac{- k_{1 left} - k_{1 nose} - k_{1 right}}{m_{1}} & \\frac{k_{1 left} x_{cg} - k_{1 left} xg_{left} + k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} + k_{1 right} x_{cg} - k_{1 right} xg_{right}}{m_{1}} & \\frac{- k_{1 left} y_{cg} + k_{1 left} yg_{left} - k_{1 nose} y_{cg} + k_{1 nose} yg_{nose} - k_{1 right} y_{cg} + k_{1 right} yg_{right}}{m_{1}} & \\frac{k_{1 nose}}{m_{1}} & \\frac{k_{1 left}}{m_{1}} & \\frac{k_{1 right}}{m_{1}} & \\frac{- c_{1 left} - c_{1 nose} - c_{1 right}}{m_{1}} & \\frac{c_{1 left} x_{cg} - c_{1 left} xg_{left} + c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} + c_{1 right} x_{cg} - c_{1 right} xg_{right}}{m_{1}} & \\frac{- c_{1 left} y_{cg} + c_{1 left} yg_{left} - c_{1 nose} y_{cg} + c_{1 nose} yg_{nose} - c_{1 right} y_{cg} + c_{1 right} yg_{right}}{m_{1}} & \\frac{c_{1 nose}}{m_{1}} & \\frac{c_{1 left}}{m_{1}} & \\frac{c_{1 right}}{m_{1}}\\\\\\frac{k_{1 left} x_{cg} - k_{1 left} xg_{left} + k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} + k_{1 right} x_{cg} - k_{1 right} xg_{right}}{I_{pitch}} & \\frac{- k_{1 left} x_{cg}^{2} + 2 k_{1 left} x_{cg} xg_{left} - k_{1 left} xg_{left}^{2} - k_{1 nose} x_{cg}^{2} + 2 k_{1 nose} x_{cg} xg_{nose} - k_{1 nose} xg_{nose}^{2} - k_{1 right} x_{cg}^{2} + 2 k_{1 right} x_{cg} xg_{right} - k_{1 right} xg_{right}^{2}}{I_{pitch}} & \\frac{k_{1 left} x_{cg} y_{cg} - k_{1 left} x_{cg} yg_{left} - k_{1 left} xg_{left} y_{cg} + k_{1 left} xg_{left} yg_{left} + k_{1 nose} x_{cg} y_{cg} - k_{1 nose} x_{cg} yg_{nose} - k_{1 nose} xg_{nose} y_{cg} + k_{1 nose} xg_{nose} yg_{nose} + k_{1 right} x_{cg} y_{cg} - k_{1 right} x_{cg} yg_{right} - k_{1 right} xg_{right} y_{cg} + k_{1 right} xg_{right} yg_{right}}{I_{pitch}} & \\frac{- k_{1 nose} x_{cg} + k_{1 nose} xg_{nose}}{I_{pitch}} & \\frac{- k_{1 left} x_{cg} + k_{1 left} xg_{left}}{I_{pitch}} & \\frac{- k_{1 right} x_{cg} + k_{1 right} xg_{right}}{I_{pitch}} & \\frac{c_{1 left} x_{cg} - c_{1 left} xg_{left} + c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} + c_{1 right} x_{cg} - c_{1 right} xg_{right}}{I_{pitch}} & \\frac{- c_{1 left} x_{cg}^{2} + 2 c_{1 left} x_{cg} xg_{left} - c_{1 left} xg_{left}^{2} - c_{1 nose} x_{cg}^{2} + 2 c_{1 nose} x_{cg} xg_{nose} - c_{1 nose} xg_{nose}^{2} - c_{1 right} x_{cg}^{2} + 2 c_{1 right} x_{cg} xg_{right} - c_{1 right} xg_{right}^{2}}{I_{pitch}} & \\frac{c_{1 left} x_{cg} y_{cg} - c_{1 left} x_{cg} yg_{left} - c_{1 left} xg_{left} y_{cg} + c_{1 left} xg_{left} yg_{left} + c_{1 nose} x_{cg} y_{cg} - c_{1 nose} x_{cg} yg_{nose} - c_{1 nose} xg_{nose} y_{cg} + c_{1 nose} xg_{nose} yg_{nose} + c_{1 right} x_{cg} y_{cg} - c_{1 right} x_{cg} yg_{right} - c_{1 right} xg_{right} y_{cg} + c_{1 right} xg_{right} yg_{right}}{I_{pitch}} & \\frac{- c_{1 nose} x_{cg} + c_{1 nose} xg_{nose}}{I_{pitch}} & \\frac{- c_{1 left} x_{cg} + c_{1 left} xg_{left}}{I_{pitch}} & \\frac{- c_{1 right} x_{cg} + c_{1 right} xg_{right}}{I_{pitch}}\\\\\\frac{- k_{1 left} y_{cg} + k_{1 left} yg_{left} - k_{1 nose} y_{cg} + k_{1 nose} yg_{nose} - k_{1 right} y_{cg} + k_{1 right} yg_{right}}{I_{roll}} & \\frac{k_{1 left} x_{cg} y_{cg} - k_{1 left} x_{cg} yg_{left} - k_{1 left} xg_{left} y_{cg} + k_{1 left} xg_{left} yg_{left} + k_{1 nose} x_{cg} y_{cg} - k_{1 nose} x_{cg} yg_{nose} - k_{1 nose} xg_{nose} y_{cg} + k_{1 nose} xg_{nose} yg_{nose} + k_{1 right} x_{cg} y_{cg} - k_{1 right} x_{cg} yg_{right} - k_{1 right} xg_{right} y_{cg} + k_{1 right} xg_{right} yg_{right}}{I_{roll}} & \\frac{- k_{1 left} y_{cg}^{2} + 2 k_{1 left} y_{cg} yg_{left} - k_{1 left} yg_{left}^{2} - k_{1 nose} y_{cg}^{2} + 2 k_{1 nose} y_{cg} yg_{nose} - k_{1 nose} yg_{nose}^{2} - k_{1 right} y_{cg}^{2} + 2 k_{1 right} y_{cg} yg_{right} - k_{1 right} yg_{right}^{2}}{I_{roll}} & \\frac{k_{1 nose} y_{cg} - k_{1 nose} yg_{nose}}{I_{roll}} & \\frac{k_{1 left} y_{cg} - k_{1 left} yg_{left}}{I_{roll}} & \\frac{k_{1 right} y_{cg} - k_{1 right} yg_{right}}{I_{roll}} & \\frac{- c_{1 left} y_{cg} + c_{1 left} yg_{left} - c_{1 nose} y_{cg} + c_{1 nose} yg_{nose} - c_{1 right} y_{cg} + c_{1 right} yg_{right}}{I_{roll}} & \\frac{c_{1 left} x_{cg} y_{cg} - c_{1 left} x_{cg} yg_{left} - c_{1 left} xg_{left} y_{cg} + c_{1 left} xg_{left} yg_{left} + c_{1 nose} x_{cg} y_{cg} - c_{1 nose} x_{cg} yg_{nose} - c_{1 nose} xg_{nose} y_{cg} + c_{1 nose} xg_{nose} yg_{nose} + c_{1 right} x_{cg} y_{cg} - c_{1 right} x_{cg} yg_{right} - c_{1 right} xg_{right} y_{cg} + c_{1 right} xg_{right} yg_{right}}{I_{roll}} & \\frac{- c_{1 left} y_{cg}^{2} + 2 c_{1 left} y_{cg} yg_{left} - c_{1 left} yg_{left}^{2} - c_{1 nose} y_{cg}^{2} + 2 c_{1 nose} y_{cg} yg_{nose} - c_{1 nose} yg_{nose}^{2} - c_{1 right} y_{cg}^{2} + 2 c_{1 right} y_{cg} yg_{right} - c_{1 right} yg_{right}^{2}}{I_{roll}} & \\frac{c_{1 nose} y_{cg} - c_{1 nose} yg_{nose}}{I_{roll}} & \\frac{c_{1 left} y_{cg} - c_{1 left} yg_{left}}{I_{roll}} & \\frac{c_{1 right} y_{cg} - c_{1 right} yg_{right}}{I_{roll}}\\\\\\frac{k_{1 nose}}{m_{2 nose}} & \\frac{- k_{1 nose} x_{cg} + k_{1 nose} xg_{nose}}{m_{2 nose}} & \\frac{k_{1 nose} y_{cg} - k_{1 nose} yg_{nose}}{m_{2 nose}} & \\frac{- k_{1 nose} - k_{2 nose}}{m_{2 nose}} & 0 & 0 & \\frac{c_{1 nose}}{m_{2 nose}} & \\frac{- c_{1 nose} x_{cg} + c_{1 nose} xg_{nose}}{m_{2 nose}} & \\frac{c_{1 nose} y_{cg} - c_{1 nose} yg_{nose}}{m_{2 nose}} & \\frac{- c_{1 nose} - c_{2 nose}}{m_{2 nose}} & 0 & 0\\\\\\frac{k_{1 left}}{m_{2 left}} & \\frac{- k_{1 left} x_{cg} + k_{1 left} xg_{left}}{m_{2 left}} & \\frac{k_{1 left} y_{cg} - k_{1 left} yg_{left}}{m_{2 left}} & 0 & \\frac{- k_{1 left} - k_{2 left}}{m_{2 left}} & 0 & \\frac{c_{1 left}}{m_{2 left}} & \\frac{- c_{1 left} x_{cg} + c_{1 left} xg_{left}}{m_{2 left}} & \\frac{c_{1 left} y_{cg} - c_{1 left} yg_{left}}{m_{2 left}} & 0 & \\frac{- c_{1 left} - c_{2 left}}{m_{2 left}} & 0\\\\\\frac{k_{1 right}}{m_{2 right}} & \\frac{- k_{1 right} x_{cg} + k_{1 right} xg_{right}}{m_{2 right}} & \\frac{k_{1 right} y_{cg} - k_{1 right} yg_{right}}{m_{2 right}} & 0 & 0 & \\frac{- k_{1 right} - k_{2 right}}{m_{2 right}} & \\frac{c_{1 right}}{m_{2 right}} & \\frac{- c_{1 right} x_{cg} + c_{1 right} xg_{right}}{m_{2 right}} & \\frac{c_{1 right} y_{cg} - c_{1 right} yg_{right}}{m_{2 right}} & 0 & 0 & \\frac{- c_{1 right} - c_{2 right}}{m_{2 right}}\\end{array}\\right]',
    'B': '\\left[\\begin{matrix}0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 0 & 0 & 0\\\\\\frac{k_{2 nose}}{m_{2 nose}} & \\frac{c_{2 nose}}{m_{2 nose}} & 0 & 0 & 0 & 0\\\\0 & 0 & \\frac{k_{2 left}}{m_{2 left}} & \\frac{c_{2 left}}{m_{2 left}} & 0 & 0\\\\0 & 0 & 0 & 0 & \\frac{k_{2 right}}{m_{2 right}} & \\frac{c_{2 right}}{m_{2 right}}\\end{matrix}\\right]',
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
    _x = ca.SX.sym('x', 12)
    _u = ca.SX.sym('u', 6)
    _p = ca.SX.sym('p', 26)
    z1 = _x[0]
    theta = _x[1]
    phi = _x[2]
    z2_nose = _x[3]
    z2_left = _x[4]
    z2_right = _x[5]
    z1_dot = _x[6]
    theta_dot = _x[7]
    phi_dot = _x[8]
    z2_nose_dot = _x[9]
    z2_left_dot = _x[10]
    z2_right_dot = _x[11]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_left = _u[2]
    y_left_dot = _u[3]
    y_right = _u[4]
    y_right_dot = _u[5]
    m1 = _p[0]
    I_pitch = _p[1]
    I_roll = _p[2]
    m2_nose = _p[3]
    m2_left = _p[4]
    m2_right = _p[5]
    k1_nose = _p[6]
    c1_nose = _p[7]
    k2_nose = _p[8]
    c2_nose = _p[9]
    k1_left = _p[10]
    c1_left = _p[11]
    k2_left = _p[12]
    c2_left = _p[13]
    k1_right = _p[14]
    c1_right = _p[15]
    k2_right = _p[16]
    c2_right = _p[17]
    x_cg = _p[18]
    y_cg = _p[19]
    xg_nose = _p[20]
    yg_nose = _p[21]
    xg_left = _p[22]
    yg_left = _p[23]
    xg_right = _p[24]
    yg_right = _p[25]
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (c1_nose*z1_dot)
    _w2 = (k1_nose*z1)
    _w3 = (c1_nose*z2_nose_dot)
    _w4 = (k1_nose*z2_nose)
    _w5 = (c1_nose*phi_dot)
    _w6 = (_w5*y_cg)
    _w7 = (c1_nose*theta_dot)
    _w8 = (_w7*xg_nose)
    _w9 = (phi*y_cg)
    _w10 = (_w9*k1_nose)
    _w11 = (theta*xg_nose)
    _w12 = (_w11*k1_nose)
    _w13 = (_w5*yg_nose)
    _w14 = (theta_dot*x_cg)
    _w15 = (_w14*c1_nose)
    _w16 = (phi*yg_nose)
    _w17 = (_w16*k1_nose)
    _w18 = (theta*x_cg)
    _w19 = (_w18*k1_nose)
    _w20 = (_w1 + _w10 + _w12 + _w2 + _w6 + _w8 + (-_w13) + (-_w15) + (-_w17) + (-_w19) + (-_w3) + (-_w4))
    _w21 = (c1_left*z1_dot)
    _w22 = (k1_left*z1)
    _w23 = (c1_left*z2_left_dot)
    _w24 = (k1_left*z2_left)
    _w25 = (c1_left*phi_dot)
    _w26 = (_w25*y_cg)
    _w27 = (c1_left*theta_dot)
    _w28 = (_w27*xg_left)
    _w29 = (_w9*k1_left)
    _w30 = (theta*xg_left)
    _w31 = (_w30*k1_left)
    _w32 = (_w25*yg_left)
    _w33 = (_w14*c1_left)
    _w34 = (phi*yg_left)
    _w35 = (_w34*k1_left)
    _w36 = (_w18*k1_left)
    _w37 = (_w21 + _w22 + _w26 + _w28 + _w29 + _w31 + (-_w23) + (-_w24) + (-_w32) + (-_w33) + (-_w35) + (-_w36))
    _w38 = (c1_right*z1_dot)
    _w39 = (k1_right*z1)
    _w40 = (c1_right*z2_right_dot)
    _w41 = (k1_right*z2_right)
    _w42 = (c1_right*phi_dot)
    _w43 = (_w42*y_cg)
    _w44 = (c1_right*theta_dot)
    _w45 = (_w44*xg_right)
    _w46 = (_w9*k1_right)
    _w47 = (theta*xg_right)
    _w48 = (_w47*k1_right)
    _w49 = (_w42*yg_right)
    _w50 = (_w14*c1_right)
    _w51 = (phi*yg_right)
    _w52 = (_w51*k1_right)
    _w53 = (_w18*k1_right)
    _w54 = (_w38 + _w39 + _w43 + _w45 + _w46 + _w48 + (-_w40) + (-_w41) + (-_w49) + (-_w50) + (-_w52) + (-_w53))
    _w55 = (1.0/I_pitch)
    _w56 = (_w23*x_cg)
    _w57 = (_w21*xg_left)
    _w58 = (_w3*x_cg)
    _w59 = (_w1*xg_nose)
    _w60 = (_w40*x_cg)
    _w61 = (_w38*xg_right)
    _w62 = (_w24*x_cg)
    _w63 = (_w22*xg_left)
    _w64 = (_w4*x_cg)
    _w65 = (_w2*xg_nose)
    _w66 = (_w41*x_cg)
    _w67 = (_w39*xg_right)
    _w68 = (_w32*x_cg)
    _w69 = (_w26*xg_left)
    _w70 = (_w13*x_cg)
    _w71 = (_w6*xg_nose)
    _w72 = (_w49*x_cg)
    _w73 = (_w43*xg_right)
    _w74 = (_w35*x_cg)
    _w75 = (_w29*xg_left)
    _w76 = (_w17*x_cg)
    _w77 = (_w10*xg_nose)
    _w78 = (_w52*x_cg)
    _w79 = (_w46*xg_right)
    _w80 = ca.constpow(x_cg, 2)
    _w81 = (_w27*_w80)
    _w82 = ca.constpow(xg_left, 2)
    _w83 = (_w27*_w82)
    _w84 = (_w7*_w80)
    _w85 = ca.constpow(xg_nose, 2)
    _w86 = (_w7*_w85)
    _w87 = (_w44*_w80)
    _w88 = ca.constpow(xg_right, 2)
    _w89 = (_w44*_w88)
    _w90 = (k1_left*theta)
    _w91 = (_w80*_w90)
    _w92 = (_w82*_w90)
    _w93 = (k1_nose*theta)
    _w94 = (_w80*_w93)
    _w95 = (_w85*_w93)
    _w96 = (k1_right*theta)
    _w97 = (_w80*_w96)
    _w98 = (_w88*_w96)
    _w99 = (1.0/I_roll)
    _w100 = (_w21*y_cg)
    _w101 = (_w23*yg_left)
    _w102 = (_w1*y_cg)
    _w103 = (_w3*yg_nose)
    _w104 = (_w38*y_cg)
    _w105 = (_w40*yg_right)
    _w106 = (_w22*y_cg)
    _w107 = (_w24*yg_left)
    _w108 = (_w2*y_cg)
    _w109 = (_w4*yg_nose)
    _w110 = (_w39*y_cg)
    _w111 = (_w41*yg_right)
    _w112 = (_w33*yg_left)
    _w113 = (_w28*y_cg)
    _w114 = (_w15*yg_nose)
    _w115 = (_w8*y_cg)
    _w116 = (_w50*yg_right)
    _w117 = (_w45*y_cg)
    _w118 = (_w36*yg_left)
    _w119 = (_w31*y_cg)
    _w120 = (_w19*yg_nose)
    _w121 = (_w12*y_cg)
    _w122 = (_w53*yg_right)
    _w123 = (_w48*y_cg)
    _w124 = ca.constpow(y_cg, 2)
    _w125 = (_w124*_w25)
    _w126 = ca.constpow(yg_left, 2)
    _w127 = (_w126*_w25)
    _w128 = (_w124*_w5)
    _w129 = ca.constpow(yg_nose, 2)
    _w130 = (_w129*_w5)
    _w131 = (_w124*_w42)
    _w132 = ca.constpow(yg_right, 2)
    _w133 = (_w132*_w42)
    _w134 = (k1_left*phi)
    _w135 = (_w124*_w134)
    _w136 = (_w126*_w134)
    _w137 = (k1_nose*phi)
    _w138 = (_w124*_w137)
    _w139 = (_w129*_w137)
    _w140 = (k1_right*phi)
    _w141 = (_w124*_w140)
    _w142 = (_w132*_w140)
    _w143 = (1.0/m2_nose)
    _w144 = (c2_nose*y_nose_dot)
    _w145 = (k2_nose*y_nose)
    _w146 = (c2_nose*z2_nose_dot)
    _w147 = (k2_nose*z2_nose)
    _w148 = (_w144 + _w145 + (-_w146) + (-_w147))
    _w149 = (1.0/m2_left)
    _w150 = (c2_left*y_left_dot)
    _w151 = (k2_left*y_left)
    _w152 = (c2_left*z2_left_dot)
    _w153 = (k2_left*z2_left)
    _w154 = (_w150 + _w151 + (-_w152) + (-_w153))
    _w155 = (1.0/m2_right)
    _w156 = (c2_right*y_right_dot)
    _w157 = (k2_right*y_right)
    _w158 = (c2_right*z2_right_dot)
    _w159 = (k2_right*z2_right)
    _w160 = (_w156 + _w157 + (-_w158) + (-_w159))
    _w161 = (-z2_nose)
    _w162 = (_w9 + z1 + (-_w18))
    _w163 = (-z2_left)
    _w164 = (_w162 + _w163 + _w30 + (-_w34))
    _w165 = (-_w37)
    _w166 = (_w163 + y_left)
    _w167 = (-z2_right)
    xdot = ca.vertcat(
        z1_dot,
        theta_dot,
        phi_dot,
        z2_nose_dot,
        z2_left_dot,
        z2_right_dot,
        (_w0*((-_w20) + (-_w37) + (-_w54))),
        (_w55*((-_w56) + (-_w57) + (-_w58) + (-_w59) + (-_w60) + (-_w61) + (-_w62) + (-_w63) + (-_w64) + (-_w65) + (-_w66) + (-_w67) + (-_w68) + (-_w69) + (-_w70) + (-_w71) + (-_w72) + (-_w73) + (-_w74) + (-_w75) + (-_w76) + (-_w77) + (-_w78) + (-_w79) + (-_w81) + (-_w83) + (-_w84) + (-_w86) + (-_w87) + (-_w89) + (-_w91) + (-_w92) + (-_w94) + (-_w95) + (-_w97) + (-_w98) + (c1_left*x_cg*z1_dot) + (c1_left*xg_left*z2_left_dot) + (c1_nose*x_cg*z1_dot) + (c1_nose*xg_nose*z2_nose_dot) + (c1_right*x_cg*z1_dot) + (c1_right*xg_right*z2_right_dot) + (k1_left*x_cg*z1) + (k1_left*xg_left*z2_left) + (k1_nose*x_cg*z1) + (k1_nose*xg_nose*z2_nose) + (k1_right*x_cg*z1) + (k1_right*xg_right*z2_right) + (c1_left*phi_dot*x_cg*y_cg) + (c1_left*phi_dot*xg_left*yg_left) + (c1_nose*phi_dot*x_cg*y_cg) + (c1_nose*phi_dot*xg_nose*yg_nose) + (c1_right*phi_dot*x_cg*y_cg) + (c1_right*phi_dot*xg_right*yg_right) + (k1_left*phi*x_cg*y_cg) + (k1_left*phi*xg_left*yg_left) + (k1_nose*phi*x_cg*y_cg) + (k1_nose*phi*xg_nose*yg_nose) + (k1_right*phi*x_cg*y_cg) + (k1_right*phi*xg_right*yg_right) + (2.0*c1_left*theta_dot*x_cg*xg_left) + (2.0*c1_nose*theta_dot*x_cg*xg_nose) + (2.0*c1_right*theta_dot*x_cg*xg_right) + (2.0*k1_left*theta*x_cg*xg_left) + (2.0*k1_nose*theta*x_cg*xg_nose) + (2.0*k1_right*theta*x_cg*xg_right))),
        (_w99*((-_w100) + (-_w101) + (-_w102) + (-_w103) + (-_w104) + (-_w105) + (-_w106) + (-_w107) + (-_w108) + (-_w109) + (-_w110) + (-_w111) + (-_w112) + (-_w113) + (-_w114) + (-_w115) + (-_w116) + (-_w117) + (-_w118) + (-_w119) + (-_w120) + (-_w121) + (-_w122) + (-_w123) + (-_w125) + (-_w127) + (-_w128) + (-_w130) + (-_w131) + (-_w133) + (-_w135) + (-_w136) + (-_w138) + (-_w139) + (-_w141) + (-_w142) + (c1_left*y_cg*z2_left_dot) + (c1_left*yg_left*z1_dot) + (c1_nose*y_cg*z2_nose_dot) + (c1_nose*yg_nose*z1_dot) + (c1_right*y_cg*z2_right_dot) + (c1_right*yg_right*z1_dot) + (k1_left*y_cg*z2_left) + (k1_left*yg_left*z1) + (k1_nose*y_cg*z2_nose) + (k1_nose*yg_nose*z1) + (k1_right*y_cg*z2_right) + (k1_right*yg_right*z1) + (c1_left*theta_dot*x_cg*y_cg) + (c1_left*theta_dot*xg_left*yg_left) + (c1_nose*theta_dot*x_cg*y_cg) + (c1_nose*theta_dot*xg_nose*yg_nose) + (c1_right*theta_dot*x_cg*y_cg) + (c1_right*theta_dot*xg_right*yg_right) + (k1_left*theta*x_cg*y_cg) + (k1_left*theta*xg_left*yg_left) + (k1_nose*theta*x_cg*y_cg) + (k1_nose*theta*xg_nose*yg_nose) + (k1_right*theta*x_cg*y_cg) + (k1_right*theta*xg_right*yg_right) + (2.0*c1_left*phi_dot*y_cg*yg_left) + (2.0*c1_nose*phi_dot*y_cg*yg_nose) + (2.0*c1_right*phi_dot*y_cg*yg_right) + (2.0*k1_left*phi*y_cg*yg_left) + (2.0*k1_nose*phi*y_cg*yg_nose) + (2.0*k1_right*phi*y_cg*yg_right))),
        (_w143*(_w148 + _w20)),
        (_w149*(_w154 + _w37)),
        (_w155*(_w160 + _w54)))
    body_acceleration = ((-(_w0*_w1)) + (-(_w0*_w10)) + (-(_w0*_w12)) + (-(_w0*_w2)) + (-(_w0*_w21)) + (-(_w0*_w22)) + (-(_w0*_w26)) + (-(_w0*_w28)) + (-(_w0*_w29)) + (-(_w0*_w31)) + (-(_w0*_w38)) + (-(_w0*_w39)) + (-(_w0*_w43)) + (-(_w0*_w45)) + (-(_w0*_w46)) + (-(_w0*_w48)) + (-(_w0*_w6)) + (-(_w0*_w8)) + (_w0*c1_left*z2_left_dot) + (_w0*c1_nose*z2_nose_dot) + (_w0*c1_right*z2_right_dot) + (_w0*k1_left*z2_left) + (_w0*k1_nose*z2_nose) + (_w0*k1_right*z2_right) + (_w0*c1_left*phi_dot*yg_left) + (_w0*c1_left*theta_dot*x_cg) + (_w0*c1_nose*phi_dot*yg_nose) + (_w0*c1_nose*theta_dot*x_cg) + (_w0*c1_right*phi_dot*yg_right) + (_w0*c1_right*theta_dot*x_cg) + (_w0*k1_left*phi*yg_left) + (_w0*k1_left*theta*x_cg) + (_w0*k1_nose*phi*yg_nose) + (_w0*k1_nose*theta*x_cg) + (_w0*k1_right*phi*yg_right) + (_w0*k1_right*theta*x_cg))
    pitch_acceleration = ((-(_w55*_w56)) + (-(_w55*_w57)) + (-(_w55*_w58)) + (-(_w55*_w59)) + (-(_w55*_w60)) + (-(_w55*_w61)) + (-(_w55*_w62)) + (-(_w55*_w63)) + (-(_w55*_w64)) + (-(_w55*_w65)) + (-(_w55*_w66)) + (-(_w55*_w67)) + (-(_w55*_w68)) + (-(_w55*_w69)) + (-(_w55*_w70)) + (-(_w55*_w71)) + (-(_w55*_w72)) + (-(_w55*_w73)) + (-(_w55*_w74)) + (-(_w55*_w75)) + (-(_w55*_w76)) + (-(_w55*_w77)) + (-(_w55*_w78)) + (-(_w55*_w79)) + (-(_w55*_w81)) + (-(_w55*_w83)) + (-(_w55*_w84)) + (-(_w55*_w86)) + (-(_w55*_w87)) + (-(_w55*_w89)) + (-(_w55*_w91)) + (-(_w55*_w92)) + (-(_w55*_w94)) + (-(_w55*_w95)) + (-(_w55*_w97)) + (-(_w55*_w98)) + (_w55*c1_left*x_cg*z1_dot) + (_w55*c1_left*xg_left*z2_left_dot) + (_w55*c1_nose*x_cg*z1_dot) + (_w55*c1_nose*xg_nose*z2_nose_dot) + (_w55*c1_right*x_cg*z1_dot) + (_w55*c1_right*xg_right*z2_right_dot) + (_w55*k1_left*x_cg*z1) + (_w55*k1_left*xg_left*z2_left) + (_w55*k1_nose*x_cg*z1) + (_w55*k1_nose*xg_nose*z2_nose) + (_w55*k1_right*x_cg*z1) + (_w55*k1_right*xg_right*z2_right) + (_w55*c1_left*phi_dot*x_cg*y_cg) + (_w55*c1_left*phi_dot*xg_left*yg_left) + (_w55*c1_nose*phi_dot*x_cg*y_cg) + (_w55*c1_nose*phi_dot*xg_nose*yg_nose) + (_w55*c1_right*phi_dot*x_cg*y_cg) + (_w55*c1_right*phi_dot*xg_right*yg_right) + (_w55*k1_left*phi*x_cg*y_cg) + (_w55*k1_left*phi*xg_left*yg_left) + (_w55*k1_nose*phi*x_cg*y_cg) + (_w55*k1_nose*phi*xg_nose*yg_nose) + (_w55*k1_right*phi*x_cg*y_cg) + (_w55*k1_right*phi*xg_right*yg_right) + (2.0*_w55*c1_left*theta_dot*x_cg*xg_left) + (2.0*_w55*c1_nose*theta_dot*x_cg*xg_nose) + (2.0*_w55*c1_right*theta_dot*x_cg*xg_right) + (2.0*_w55*k1_left*theta*x_cg*xg_left) + (2.0*_w55*k1_nose*theta*x_cg*xg_nose) + (2.0*_w55*k1_right*theta*x_cg*xg_right))
    roll_acceleration = ((-(_w100*_w99)) + (-(_w101*_w99)) + (-(_w102*_w99)) + (-(_w103*_w99)) + (-(_w104*_w99)) + (-(_w105*_w99)) + (-(_w106*_w99)) + (-(_w107*_w99)) + (-(_w108*_w99)) + (-(_w109*_w99)) + (-(_w110*_w99)) + (-(_w111*_w99)) + (-(_w112*_w99)) + (-(_w113*_w99)) + (-(_w114*_w99)) + (-(_w115*_w99)) + (-(_w116*_w99)) + (-(_w117*_w99)) + (-(_w118*_w99)) + (-(_w119*_w99)) + (-(_w120*_w99)) + (-(_w121*_w99)) + (-(_w122*_w99)) + (-(_w123*_w99)) + (-(_w125*_w99)) + (-(_w127*_w99)) + (-(_w128*_w99)) + (-(_w130*_w99)) + (-(_w131*_w99)) + (-(_w133*_w99)) + (-(_w135*_w99)) + (-(_w136*_w99)) + (-(_w138*_w99)) + (-(_w139*_w99)) + (-(_w141*_w99)) + (-(_w142*_w99)) + (_w99*c1_left*y_cg*z2_left_dot) + (_w99*c1_left*yg_left*z1_dot) + (_w99*c1_nose*y_cg*z2_nose_dot) + (_w99*c1_nose*yg_nose*z1_dot) + (_w99*c1_right*y_cg*z2_right_dot) + (_w99*c1_right*yg_right*z1_dot) + (_w99*k1_left*y_cg*z2_left) + (_w99*k1_left*yg_left*z1) + (_w99*k1_nose*y_cg*z2_nose) + (_w99*k1_nose*yg_nose*z1) + (_w99*k1_right*y_cg*z2_right) + (_w99*k1_right*yg_right*z1) + (_w99*c1_left*theta_dot*x_cg*y_cg) + (_w99*c1_left*theta_dot*xg_left*yg_left) + (_w99*c1_nose*theta_dot*x_cg*y_cg) + (_w99*c1_nose*theta_dot*xg_nose*yg_nose) + (_w99*c1_right*theta_dot*x_cg*y_cg) + (_w99*c1_right*theta_dot*xg_right*yg_right) + (_w99*k1_left*theta*x_cg*y_cg) + (_w99*k1_left*theta*xg_left*yg_left) + (_w99*k1_nose*theta*x_cg*y_cg) + (_w99*k1_nose*theta*xg_nose*yg_nose) + (_w99*k1_right*theta*x_cg*y_cg) + (_w99*k1_right*theta*xg_right*yg_right) + (2.0*_w99*c1_left*phi_dot*y_cg*yg_left) + (2.0*_w99*c1_nose*phi_dot*y_cg*yg_nose) + (2.0*_w99*c1_right*phi_dot*y_cg*yg_right) + (2.0*_w99*k1_left*phi*y_cg*yg_left) + (2.0*_w99*k1_nose*phi*y_cg*yg_nose) + (2.0*_w99*k1_right*phi*y_cg*yg_right))
    stroke_nose = (_w11 + _w161 + _w162 + (-_w16))
    strut_force_nose = (-_w20)
    tyre_force_nose = _w148
    tyre_deflection_nose = (_w161 + y_nose)
    wheel_acceleration_nose = ((_w1*_w143) + (_w10*_w143) + (_w12*_w143) + (_w143*_w144) + (_w143*_w145) + (_w143*_w2) + (_w143*_w6) + (_w143*_w8) + (-(_w13*_w143)) + (-(_w143*_w146)) + (-(_w143*_w147)) + (-(_w143*_w15)) + (-(_w143*_w17)) + (-(_w143*_w19)) + (-(_w143*_w3)) + (-(_w143*_w4)))
    stroke_left = _w164
    strut_force_left = _w165
    tyre_force_left = _w154
    tyre_deflection_left = _w166
    wheel_acceleration_left = ((_w149*_w150) + (_w149*_w151) + (_w149*_w21) + (_w149*_w22) + (_w149*_w26) + (_w149*_w28) + (_w149*_w29) + (_w149*_w31) + (-(_w149*_w152)) + (-(_w149*_w153)) + (-(_w149*_w23)) + (-(_w149*_w24)) + (-(_w149*_w32)) + (-(_w149*_w33)) + (-(_w149*_w35)) + (-(_w149*_w36)))
    stroke_right = (_w162 + _w167 + _w47 + (-_w51))
    strut_force_right = (-_w54)
    tyre_force_right = _w160
    tyre_deflection_right = (_w167 + y_right)
    wheel_acceleration_right = ((_w155*_w156) + (_w155*_w157) + (_w155*_w38) + (_w155*_w39) + (_w155*_w43) + (_w155*_w45) + (_w155*_w46) + (_w155*_w48) + (-(_w155*_w158)) + (-(_w155*_w159)) + (-(_w155*_w40)) + (-(_w155*_w41)) + (-(_w155*_w49)) + (-(_w155*_w50)) + (-(_w155*_w52)) + (-(_w155*_w53)))
    stroke = _w164
    strut_force = _w165
    tyre_force = _w154
    tyre_deflection = _w166
    return ca.Function(
        'aircraft_full',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, pitch_acceleration, roll_acceleration, stroke_nose, strut_force_nose, tyre_force_nose, tyre_deflection_nose, wheel_acceleration_nose, stroke_left, strut_force_left, tyre_force_left, tyre_deflection_left, wheel_acceleration_left, stroke_right, strut_force_right, tyre_force_right, tyre_deflection_right, wheel_acceleration_right, stroke, strut_force, tyre_force, tyre_deflection],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'pitch_acceleration', 'roll_acceleration', 'stroke_nose', 'strut_force_nose', 'tyre_force_nose', 'tyre_deflection_nose', 'wheel_acceleration_nose', 'stroke_left', 'strut_force_left', 'tyre_force_left', 'tyre_deflection_left', 'wheel_acceleration_left', 'stroke_right', 'strut_force_right', 'tyre_force_right', 'tyre_deflection_right', 'wheel_acceleration_right', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 12)
    _u = ca.SX.sym('u', 6)
    _p = ca.SX.sym('p', 26)
    z1 = _x[0]
    theta = _x[1]
    phi = _x[2]
    z2_nose = _x[3]
    z2_left = _x[4]
    z2_right = _x[5]
    z1_dot = _x[6]
    theta_dot = _x[7]
    phi_dot = _x[8]
    z2_nose_dot = _x[9]
    z2_left_dot = _x[10]
    z2_right_dot = _x[11]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_left = _u[2]
    y_left_dot = _u[3]
    y_right = _u[4]
    y_right_dot = _u[5]
    m1 = _p[0]
    I_pitch = _p[1]
    I_roll = _p[2]
    m2_nose = _p[3]
    m2_left = _p[4]
    m2_right = _p[5]
    k1_nose = _p[6]
    c1_nose = _p[7]
    k2_nose = _p[8]
    c2_nose = _p[9]
    k1_left = _p[10]
    c1_left = _p[11]
    k2_left = _p[12]
    c2_left = _p[13]
    k1_right = _p[14]
    c1_right = _p[15]
    k2_right = _p[16]
    c2_right = _p[17]
    x_cg = _p[18]
    y_cg = _p[19]
    xg_nose = _p[20]
    yg_nose = _p[21]
    xg_left = _p[22]
    yg_left = _p[23]
    xg_right = _p[24]
    yg_right = _p[25]
    _w0 = (1.0/m1)
    _w1 = (k1_nose*x_cg)
    _w2 = (k1_nose*xg_nose)
    _w3 = (_w1 + (-_w2))
    _w4 = (k1_left*x_cg)
    _w5 = (k1_left*xg_left)
    _w6 = (_w4 + (-_w5))
    _w7 = (k1_right*x_cg)
    _w8 = (k1_right*xg_right)
    _w9 = (_w7 + (-_w8))
    _w10 = (_w3 + _w6 + _w9)
    _w11 = ((k1_nose*y_cg) + (-(k1_nose*yg_nose)))
    _w12 = ((k1_left*y_cg) + (-(k1_left*yg_left)))
    _w13 = ((k1_right*y_cg) + (-(k1_right*yg_right)))
    _w14 = ((-_w11) + (-_w12) + (-_w13))
    _w15 = (c1_nose*x_cg)
    _w16 = (c1_nose*xg_nose)
    _w17 = (_w15 + (-_w16))
    _w18 = (c1_left*x_cg)
    _w19 = (c1_left*xg_left)
    _w20 = (_w18 + (-_w19))
    _w21 = (c1_right*x_cg)
    _w22 = (c1_right*xg_right)
    _w23 = (_w21 + (-_w22))
    _w24 = (_w17 + _w20 + _w23)
    _w25 = ((c1_nose*y_cg) + (-(c1_nose*yg_nose)))
    _w26 = ((c1_left*y_cg) + (-(c1_left*yg_left)))
    _w27 = ((c1_right*y_cg) + (-(c1_right*yg_right)))
    _w28 = ((-_w25) + (-_w26) + (-_w27))
    _w29 = (1.0/I_pitch)
    _w30 = ca.constpow(x_cg, 2)
    _w31 = ca.constpow(xg_left, 2)
    _w32 = ca.constpow(xg_nose, 2)
    _w33 = ca.constpow(xg_right, 2)
    _w34 = ((_w1*y_cg) + (_w2*yg_nose) + (_w4*y_cg) + (_w5*yg_left) + (_w7*y_cg) + (_w8*yg_right) + (-(_w1*yg_nose)) + (-(_w2*y_cg)) + (-(_w4*yg_left)) + (-(_w5*y_cg)) + (-(_w7*yg_right)) + (-(_w8*y_cg)))
    _w35 = (-_w3)
    _w36 = (-_w6)
    _w37 = (-_w9)
    _w38 = ((_w15*y_cg) + (_w16*yg_nose) + (_w18*y_cg) + (_w19*yg_left) + (_w21*y_cg) + (_w22*yg_right) + (-(_w15*yg_nose)) + (-(_w16*y_cg)) + (-(_w18*yg_left)) + (-(_w19*y_cg)) + (-(_w21*yg_right)) + (-(_w22*y_cg)))
    _w39 = (-_w17)
    _w40 = (-_w20)
    _w41 = (-_w23)
    _w42 = (1.0/I_roll)
    _w43 = ca.constpow(y_cg, 2)
    _w44 = ca.constpow(yg_left, 2)
    _w45 = ca.constpow(yg_nose, 2)
    _w46 = ca.constpow(yg_right, 2)
    _w47 = (1.0/m2_nose)
    _w48 = (1.0/m2_left)
    _w49 = (1.0/m2_right)
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0),
        ca.horzcat((_w0*((-k1_left) + (-k1_nose) + (-k1_right))), (_w0*_w10), (_w0*_w14), (_w0*k1_nose), (_w0*k1_left), (_w0*k1_right), (_w0*((-c1_left) + (-c1_nose) + (-c1_right))), (_w0*_w24), (_w0*_w28), (_w0*c1_nose), (_w0*c1_left), (_w0*c1_right)),
        ca.horzcat((_w10*_w29), (_w29*((-(_w30*k1_left)) + (-(_w30*k1_nose)) + (-(_w30*k1_right)) + (-(_w31*k1_left)) + (-(_w32*k1_nose)) + (-(_w33*k1_right)) + (2.0*k1_left*x_cg*xg_left) + (2.0*k1_nose*x_cg*xg_nose) + (2.0*k1_right*x_cg*xg_right))), (_w29*_w34), (_w29*_w35), (_w29*_w36), (_w29*_w37), (_w24*_w29), (_w29*((-(_w30*c1_left)) + (-(_w30*c1_nose)) + (-(_w30*c1_right)) + (-(_w31*c1_left)) + (-(_w32*c1_nose)) + (-(_w33*c1_right)) + (2.0*c1_left*x_cg*xg_left) + (2.0*c1_nose*x_cg*xg_nose) + (2.0*c1_right*x_cg*xg_right))), (_w29*_w38), (_w29*_w39), (_w29*_w40), (_w29*_w41)),
        ca.horzcat((_w14*_w42), (_w34*_w42), (_w42*((-(_w43*k1_left)) + (-(_w43*k1_nose)) + (-(_w43*k1_right)) + (-(_w44*k1_left)) + (-(_w45*k1_nose)) + (-(_w46*k1_right)) + (2.0*k1_left*y_cg*yg_left) + (2.0*k1_nose*y_cg*yg_nose) + (2.0*k1_right*y_cg*yg_right))), (_w11*_w42), (_w12*_w42), (_w13*_w42), (_w28*_w42), (_w38*_w42), (_w42*((-(_w43*c1_left)) + (-(_w43*c1_nose)) + (-(_w43*c1_right)) + (-(_w44*c1_left)) + (-(_w45*c1_nose)) + (-(_w46*c1_right)) + (2.0*c1_left*y_cg*yg_left) + (2.0*c1_nose*y_cg*yg_nose) + (2.0*c1_right*y_cg*yg_right))), (_w25*_w42), (_w26*_w42), (_w27*_w42)),
        ca.horzcat((_w47*k1_nose), (_w35*_w47), (_w11*_w47), (_w47*((-k1_nose) + (-k2_nose))), 0.0, 0.0, (_w47*c1_nose), (_w39*_w47), (_w25*_w47), (_w47*((-c1_nose) + (-c2_nose))), 0.0, 0.0),
        ca.horzcat((_w48*k1_left), (_w36*_w48), (_w12*_w48), 0.0, (_w48*((-k1_left) + (-k2_left))), 0.0, (_w48*c1_left), (_w40*_w48), (_w26*_w48), 0.0, (_w48*((-c1_left) + (-c2_left))), 0.0),
        ca.horzcat((_w49*k1_right), (_w37*_w49), (_w13*_w49), 0.0, 0.0, (_w49*((-k1_right) + (-k2_right))), (_w49*c1_right), (_w41*_w49), (_w27*_w49), 0.0, 0.0, (_w49*((-c1_right) + (-c2_right)))))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w47*k2_nose), (_w47*c2_nose), 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, (_w48*k2_left), (_w48*c2_left), 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, (_w49*k2_right), (_w49*c2_right)))
    return ca.Function(
        'aircraft_full_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 12)
    _u = ca.SX.sym('u', 6)
    _p = ca.SX.sym('p', 26)
    z1 = _x[0]
    theta = _x[1]
    phi = _x[2]
    z2_nose = _x[3]
    z2_left = _x[4]
    z2_right = _x[5]
    z1_dot = _x[6]
    theta_dot = _x[7]
    phi_dot = _x[8]
    z2_nose_dot = _x[9]
    z2_left_dot = _x[10]
    z2_right_dot = _x[11]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_left = _u[2]
    y_left_dot = _u[3]
    y_right = _u[4]
    y_right_dot = _u[5]
    m1 = _p[0]
    I_pitch = _p[1]
    I_roll = _p[2]
    m2_nose = _p[3]
    m2_left = _p[4]
    m2_right = _p[5]
    k1_nose = _p[6]
    c1_nose = _p[7]
    k2_nose = _p[8]
    c2_nose = _p[9]
    k1_left = _p[10]
    c1_left = _p[11]
    k2_left = _p[12]
    c2_left = _p[13]
    k1_right = _p[14]
    c1_right = _p[15]
    k2_right = _p[16]
    c2_right = _p[17]
    x_cg = _p[18]
    y_cg = _p[19]
    xg_nose = _p[20]
    yg_nose = _p[21]
    xg_left = _p[22]
    yg_left = _p[23]
    xg_right = _p[24]
    yg_right = _p[25]
    _w0 = (c1_nose*x_cg)
    _w1 = (c1_nose*xg_nose)
    _w2 = (_w0 + (-_w1))
    _w3 = (c1_left*x_cg)
    _w4 = (c1_left*xg_left)
    _w5 = (_w3 + (-_w4))
    _w6 = (c1_right*x_cg)
    _w7 = (c1_right*xg_right)
    _w8 = (_w6 + (-_w7))
    _w9 = ((-_w2) + (-_w5) + (-_w8))
    _w10 = (c1_nose*y_cg)
    _w11 = (_w10 + (-(c1_nose*yg_nose)))
    _w12 = (c1_left*y_cg)
    _w13 = (_w12 + (-(c1_left*yg_left)))
    _w14 = (c1_right*y_cg)
    _w15 = (_w14 + (-(c1_right*yg_right)))
    _w16 = (_w11 + _w13 + _w15)
    _w17 = (-c1_nose)
    _w18 = (-c1_left)
    _w19 = (-c1_right)
    _w20 = ca.constpow(x_cg, 2)
    _w21 = ca.constpow(xg_left, 2)
    _w22 = ca.constpow(xg_nose, 2)
    _w23 = ca.constpow(xg_right, 2)
    _w24 = (2.0*x_cg)
    _w25 = ((-(_w0*y_cg)) + (-(_w1*yg_nose)) + (-(_w3*y_cg)) + (-(_w4*yg_left)) + (-(_w6*y_cg)) + (-(_w7*yg_right)) + (c1_left*x_cg*yg_left) + (c1_left*xg_left*y_cg) + (c1_nose*x_cg*yg_nose) + (c1_nose*xg_nose*y_cg) + (c1_right*x_cg*yg_right) + (c1_right*xg_right*y_cg))
    _w26 = ca.constpow(y_cg, 2)
    _w27 = ca.constpow(yg_left, 2)
    _w28 = ca.constpow(yg_nose, 2)
    _w29 = ca.constpow(yg_right, 2)
    _w30 = (2.0*yg_left)
    _w31 = (2.0*yg_nose)
    _w32 = (2.0*yg_right)
    _w33 = (-_w11)
    _w34 = (-_w13)
    _w35 = (-_w15)
    _w36 = (k1_nose*x_cg)
    _w37 = (k1_nose*xg_nose)
    _w38 = (_w36 + (-_w37))
    _w39 = (k1_left*x_cg)
    _w40 = (k1_left*xg_left)
    _w41 = (_w39 + (-_w40))
    _w42 = (k1_right*x_cg)
    _w43 = (k1_right*xg_right)
    _w44 = (_w42 + (-_w43))
    _w45 = ((-_w38) + (-_w41) + (-_w44))
    _w46 = (k1_nose*y_cg)
    _w47 = (_w46 + (-(k1_nose*yg_nose)))
    _w48 = (k1_left*y_cg)
    _w49 = (_w48 + (-(k1_left*yg_left)))
    _w50 = (k1_right*y_cg)
    _w51 = (_w50 + (-(k1_right*yg_right)))
    _w52 = (_w47 + _w49 + _w51)
    _w53 = (-k1_nose)
    _w54 = (-k1_left)
    _w55 = (-k1_right)
    _w56 = ((-(_w36*y_cg)) + (-(_w37*yg_nose)) + (-(_w39*y_cg)) + (-(_w40*yg_left)) + (-(_w42*y_cg)) + (-(_w43*yg_right)) + (k1_left*x_cg*yg_left) + (k1_left*xg_left*y_cg) + (k1_nose*x_cg*yg_nose) + (k1_nose*xg_nose*y_cg) + (k1_right*x_cg*yg_right) + (k1_right*xg_right*y_cg))
    _w57 = (-_w47)
    _w58 = (-_w49)
    _w59 = (-_w51)
    M = ca.vertcat(
        ca.horzcat(m1, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, I_pitch, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, I_roll, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, m2_nose, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, m2_left, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, m2_right))
    C = ca.vertcat(
        ca.horzcat((c1_left + c1_nose + c1_right), _w9, _w16, _w17, _w18, _w19),
        ca.horzcat(_w9, ((_w20*c1_left) + (_w20*c1_nose) + (_w20*c1_right) + (_w21*c1_left) + (_w22*c1_nose) + (_w23*c1_right) + (-(_w1*_w24)) + (-(_w24*_w4)) + (-(_w24*_w7))), _w25, _w2, _w5, _w8),
        ca.horzcat(_w16, _w25, ((_w26*c1_left) + (_w26*c1_nose) + (_w26*c1_right) + (_w27*c1_left) + (_w28*c1_nose) + (_w29*c1_right) + (-(_w10*_w31)) + (-(_w12*_w30)) + (-(_w14*_w32))), _w33, _w34, _w35),
        ca.horzcat(_w17, _w2, _w33, (c1_nose + c2_nose), 0.0, 0.0),
        ca.horzcat(_w18, _w5, _w34, 0.0, (c1_left + c2_left), 0.0),
        ca.horzcat(_w19, _w8, _w35, 0.0, 0.0, (c1_right + c2_right)))
    K = ca.vertcat(
        ca.horzcat((k1_left + k1_nose + k1_right), _w45, _w52, _w53, _w54, _w55),
        ca.horzcat(_w45, ((_w20*k1_left) + (_w20*k1_nose) + (_w20*k1_right) + (_w21*k1_left) + (_w22*k1_nose) + (_w23*k1_right) + (-(_w24*_w37)) + (-(_w24*_w40)) + (-(_w24*_w43))), _w56, _w38, _w41, _w44),
        ca.horzcat(_w52, _w56, ((_w26*k1_left) + (_w26*k1_nose) + (_w26*k1_right) + (_w27*k1_left) + (_w28*k1_nose) + (_w29*k1_right) + (-(_w30*_w48)) + (-(_w31*_w46)) + (-(_w32*_w50))), _w57, _w58, _w59),
        ca.horzcat(_w53, _w38, _w57, (k1_nose + k2_nose), 0.0, 0.0),
        ca.horzcat(_w54, _w41, _w58, 0.0, (k1_left + k2_left), 0.0),
        ca.horzcat(_w55, _w44, _w59, 0.0, 0.0, (k1_right + k2_right)))
    F = ca.vertcat(
        0.0,
        0.0,
        0.0,
        ((c2_nose*y_nose_dot) + (k2_nose*y_nose)),
        ((c2_left*y_left_dot) + (k2_left*y_left)),
        ((c2_right*y_right_dot) + (k2_right*y_right)))
    return ca.Function(
        'aircraft_full_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
