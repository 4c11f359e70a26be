# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: aircraft_pitch_active
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Active pitch-plane aircraft, Fokker 50 class: servo jack + PID on the nose and lumped main gears (4 DOF: heave, pitch, 2 wheels).

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['aircraft_pitch_active']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (16):
    0   z1               [m]  aircraft body (CG): vertical displacement
    1   theta            [rad]  aircraft body (CG): pitch angle, nose up
    2   z2_nose          [m]  unsprung mass of gear nose: vertical displacement
    3   z2_main          [m]  unsprung mass of gear main: vertical displacement
    4   z1_dot           [m/s]  rate of z1
    5   theta_dot        [rad/s]  rate of theta
    6   z2_nose_dot      [m/s]  rate of z2_nose
    7   z2_main_dot      [m/s]  rate of z2_main
    8   xv_nose          [m]  servo-valve spool displacement
    9   d_nose           [m]  hydraulic jack extension (in series with the strut)
    10  xv_main          [m]  servo-valve spool displacement
    11  d_main           [m]  hydraulic jack extension (in series with the strut)
    12  xi_nose          [ym*s]  PID integral of the error
    13  ef_nose          [ym]  PID filtered error (derivative filter state)
    14  xi_main          [ym*s]  PID integral of the error
    15  ef_main          [ym]  PID filtered error (derivative filter state)

Inputs u (6):
    0   y_nose           [m]  runway elevation under the tyre
    1   y_nose_dot       [m/s]  runway elevation rate under the tyre
    2   y_main           [m]  runway elevation under the tyre
    3   y_main_dot       [m/s]  runway elevation rate under the tyre
    4   r_nose           [ym]  PID reference r for the measured signal
    5   r_main           [ym]  PID reference r for the measured signal

Parameters p (45 scalars):
    0   m1               [kg]  sprung mass (aircraft body)
    1   I_pitch          [kg*m^2]  body pitch inertia about the CG
    2   m2_nose          [kg]  unsprung mass of gear nose
    3   m2_main          [kg]  unsprung mass of gear main
    4   k1_nose          [N/m]  strut stiffness of gear nose
    5   c1_nose          [N*s/m]  strut damping of gear nose
    6   Ps               [Pa]  supply (accumulator) pressure
    7   Pr               [Pa]  reservoir (return) pressure
    8   rho_oil          [kg/m^3]  hydraulic oil density
    9   Cd_v             [-]  servo-valve discharge coefficient
    10  w_v_nose         [m]  servo-valve area gradient of gear nose
    11  xv_max           [m]  spool travel limit
    12  tau_v            [s]  spool time constant
    13  Aj_nose          [m^2]  jack piston area of gear nose
    14  g                [m/s^2]  gravitational acceleration (static jack pressure Pj0 = m1 g / Aj)
    15  dp_eps           [Pa]  pressure smoothing of the valve's max(drop, 0) (regularised root)
    16  k2_nose          [N/m]  tyre stiffness of gear nose
    17  c2_nose          [N*s/m]  tyre damping of gear nose
    18  k1_main          [N/m]  strut stiffness of gear main
    19  c1_main          [N*s/m]  strut damping of gear main
    20  w_v_main         [m]  servo-valve area gradient of gear main
    21  Aj_main          [m^2]  jack piston area of gear main
    22  k2_main          [N/m]  tyre stiffness of gear main
    23  c2_main          [N*s/m]  tyre damping of gear main
    24  x_cg             [m]  CG position, forward
    25  xg_nose          [m]  axle position of gear nose, forward
    26  ms_nose          [kg]  body mass carried statically by gear nose (jack static pressure)
    27  xg_main          [m]  axle position of gear main, forward
    28  ms_main          [kg]  body mass carried statically by gear main (jack static pressure)
    29  Kp_nose          [u/ym]  PID proportional gain (command unit per measured-signal unit) (nose)
    30  Ki_nose          [u/(ym*s)]  PID integral gain (nose)
    31  Kd_nose          [u*s/ym]  PID derivative gain (nose)
    32  tau_f_nose       [s]  PID derivative filter time constant (nose)
    33  w_bd_nose        [-]  feedback selection weight: body displacement z1 (nose)
    34  w_bv_nose        [-]  feedback selection weight: body velocity z1' (nose)
    35  w_st_nose        [-]  feedback selection weight: stroke z1 - z2 (nose)
    36  w_sv_nose        [-]  feedback selection weight: stroke velocity z1' - z2' (nose)
    37  Kp_main          [u/ym]  PID proportional gain (command unit per measured-signal unit) (main)
    38  Ki_main          [u/(ym*s)]  PID integral gain (main)
    39  Kd_main          [u*s/ym]  PID derivative gain (main)
    40  tau_f_main       [s]  PID derivative filter time constant (main)
    41  w_bd_main        [-]  feedback selection weight: body displacement z1 (main)
    42  w_bv_main        [-]  feedback selection weight: body velocity z1' (main)
    43  w_st_main        [-]  feedback selection weight: stroke z1 - z2 (main)
    44  w_sv_main        [-]  feedback selection weight: stroke velocity z1' - z2' (main)

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  CG heave acceleration z1''
    1   pitch_acceleration [rad/s^2]  pitch acceleration theta''
    2   stroke_nose      [m]  gear travel z_body - z2 of gear nose
    3   strut_force_nose [N]  strut force of gear nose, compression positive
    4   tyre_force_nose  [N]  tyre force of gear nose
    5   tyre_deflection_nose [m]  tyre deflection y - z2 of gear nose
    6   wheel_acceleration_nose [m/s^2]  unsprung-mass acceleration of gear nose
    7   actuator_force_nose [N]  dynamic jack force (Pj - Pj0) Aj of gear nose = its strut force
    8   jack_flow_nose   [m^3/s]  valve flow into the jack of gear nose
    9   jack_pressure_nose [Pa]  jack pressure of gear nose
    10  spool_nose       [m]  spool displacement of gear nose
    11  jack_extension_nose [m]  jack extension of gear nose
    12  control_nose     [u]  PID command of gear nose after saturation
    13  control_raw_nose [u]  PID command of gear nose before saturation
    14  measured_nose    [ym]  measured (fed-back) signal of gear nose
    15  stroke_main      [m]  gear travel z_body - z2 of gear main
    16  strut_force_main [N]  strut force of gear main, compression positive
    17  tyre_force_main  [N]  tyre force of gear main
    18  tyre_deflection_main [m]  tyre deflection y - z2 of gear main
    19  wheel_acceleration_main [m/s^2]  unsprung-mass acceleration of gear main
    20  actuator_force_main [N]  dynamic jack force (Pj - Pj0) Aj of gear main = its strut force
    21  jack_flow_main   [m^3/s]  valve flow into the jack of gear main
    22  jack_pressure_main [Pa]  jack pressure of gear main
    23  spool_main       [m]  spool displacement of gear main
    24  jack_extension_main [m]  jack extension of gear main
    25  control_main     [u]  PID command of gear main after saturation
    26  control_raw_main [u]  PID command of gear main before saturation
    27  measured_main    [ym]  measured (fed-back) signal of gear main
    28  stroke           [m]  gear travel z_body - z2 of the reference gear main
    29  strut_force      [N]  strut force of the reference gear main, compression positive
    30  tyre_force       [N]  tyre force of the reference gear main
    31  tyre_deflection  [m]  tyre deflection y - z2 of the reference gear main

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'aircraft_pitch_active'
TITLE = 'Active pitch-plane aircraft, Fokker 50 class: servo jack + PID on the nose and lumped main gears (4 DOF: heave, pitch, 2 wheels)'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = False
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
    ('xv_nose', 'm', 'servo-valve spool displacement'),
    ('d_nose', 'm', 'hydraulic jack extension (in series with the strut)'),
    ('xv_main', 'm', 'servo-valve spool displacement'),
    ('d_main', 'm', 'hydraulic jack extension (in series with the strut)'),
    ('xi_nose', 'ym*s', 'PID integral of the error'),
    ('ef_nose', 'ym', 'PID filtered error (derivative filter state)'),
    ('xi_main', 'ym*s', 'PID integral of the error'),
    ('ef_main', 'ym', 'PID filtered error (derivative filter state)'),
)
INPUTS = (
    ('y_nose', 'm', 'runway elevation under the tyre'),
    ('y_nose_dot', 'm/s', 'runway elevation rate under the tyre'),
    ('y_main', 'm', 'runway elevation under the tyre'),
    ('y_main_dot', 'm/s', 'runway elevation rate under the tyre'),
    ('r_nose', 'ym', 'PID reference r for the measured signal'),
    ('r_main', 'ym', 'PID reference r for the measured signal'),
)
PARAMETERS = (
    ('m1', 'kg', 'sprung mass (aircraft body)'),
    ('I_pitch', 'kg*m^2', 'body pitch inertia about the CG'),
    ('m2_nose', 'kg', 'unsprung mass of gear nose'),
    ('m2_main', 'kg', 'unsprung mass of gear main'),
    ('k1_nose', 'N/m', 'strut stiffness of gear nose'),
    ('c1_nose', 'N*s/m', 'strut damping of gear nose'),
    ('Ps', 'Pa', 'supply (accumulator) pressure'),
    ('Pr', 'Pa', 'reservoir (return) pressure'),
    ('rho_oil', 'kg/m^3', 'hydraulic oil density'),
    ('Cd_v', '-', 'servo-valve discharge coefficient'),
    ('w_v_nose', 'm', 'servo-valve area gradient of gear nose'),
    ('xv_max', 'm', 'spool travel limit'),
    ('tau_v', 's', 'spool time constant'),
    ('Aj_nose', 'm^2', 'jack piston area of gear nose'),
    ('g', 'm/s^2', 'gravitational acceleration (static jack pressure Pj0 = m1 g / Aj)'),
    ('dp_eps', 'Pa', "pressure smoothing of the valve's max(drop, 0) (regularised root)"),
    ('k2_nose', 'N/m', 'tyre stiffness of gear nose'),
    ('c2_nose', 'N*s/m', 'tyre damping of gear nose'),
    ('k1_main', 'N/m', 'strut stiffness of gear main'),
    ('c1_main', 'N*s/m', 'strut damping of gear main'),
    ('w_v_main', 'm', 'servo-valve area gradient of gear main'),
    ('Aj_main', 'm^2', 'jack piston area of gear main'),
    ('k2_main', 'N/m', 'tyre stiffness of gear main'),
    ('c2_main', 'N*s/m', 'tyre damping of gear main'),
    ('x_cg', 'm', 'CG position, forward'),
    ('xg_nose', 'm', 'axle position of gear nose, forward'),
    ('ms_nose', 'kg', 'body mass carried statically by gear nose (jack static pressure)'),
    ('xg_main', 'm', 'axle position of gear main, forward'),
    ('ms_main', 'kg', 'body mass carried statically by gear main (jack static pressure)'),
    ('Kp_nose', 'u/ym', 'PID proportional gain (command unit per measured-signal unit) (nose)'),
    ('Ki_nose', 'u/(ym*s)', 'PID integral gain (nose)'),
    ('Kd_nose', 'u*s/ym', 'PID derivative gain (nose)'),
    ('tau_f_nose', 's', 'PID derivative filter time constant (nose)'),
    ('w_bd_nose', '-', 'feedback selection weight: body displacement z1 (nose)'),
    ('w_bv_nose', '-', "feedback selection weight: body velocity z1' (nose)"),
    ('w_st_nose', '-', 'feedback selection weight: stroke z1 - z2 (nose)'),
    ('w_sv_nose', '-', "feedback selection weight: stroke velocity z1' - z2' (nose)"),
    ('Kp_main', 'u/ym', 'PID proportional gain (command unit per measured-signal unit) (main)'),
    ('Ki_main', 'u/(ym*s)', 'PID integral gain (main)'),
    ('Kd_main', 'u*s/ym', 'PID derivative gain (main)'),
    ('tau_f_main', 's', 'PID derivative filter time constant (main)'),
    ('w_bd_main', '-', 'feedback selection weight: body displacement z1 (main)'),
    ('w_bv_main', '-', "feedback selection weight: body velocity z1' (main)"),
    ('w_st_main', '-', 'feedback selection weight: stroke z1 - z2 (main)'),
    ('w_sv_main', '-', "feedback selection weight: stroke velocity z1' - z2' (main)"),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "CG heave acceleration z1''"),
    ('pitch_acceleration', 'rad/s^2', "pitch acceleration theta''"),
    ('stroke_nose', 'm', 'gear travel z_body - z2 of gear nose'),
    ('strut_force_nose', 'N', 'strut force of gear nose, compression positive'),
    ('tyre_force_nose', 'N', 'tyre force of gear nose'),
    ('tyre_deflection_nose', 'm', 'tyre deflection y - z2 of gear nose'),
    ('wheel_acceleration_nose', 'm/s^2', 'unsprung-mass acceleration of gear nose'),
    ('actuator_force_nose', 'N', 'dynamic jack force (Pj - Pj0) Aj of gear nose = its strut force'),
    ('jack_flow_nose', 'm^3/s', 'valve flow into the jack of gear nose'),
    ('jack_pressure_nose', 'Pa', 'jack pressure of gear nose'),
    ('spool_nose', 'm', 'spool displacement of gear nose'),
    ('jack_extension_nose', 'm', 'jack extension of gear nose'),
    ('control_nose', 'u', 'PID command of gear nose after saturation'),
    ('control_raw_nose', 'u', 'PID command of gear nose before saturation'),
    ('measured_nose', 'ym', 'measured (fed-back) signal of gear nose'),
    ('stroke_main', 'm', 'gear travel z_body - z2 of gear main'),
    ('strut_force_main', 'N', 'strut force of gear main, compression positive'),
    ('tyre_force_main', 'N', 'tyre force of gear main'),
    ('tyre_deflection_main', 'm', 'tyre deflection y - z2 of gear main'),
    ('wheel_acceleration_main', 'm/s^2', 'unsprung-mass acceleration of gear main'),
    ('actuator_force_main', 'N', 'dynamic jack force (Pj - Pj0) Aj of gear main = its strut force'),
    ('jack_flow_main', 'm^3/s', 'valve flow into the jack of gear main'),
    ('jack_pressure_main', 'Pa', 'jack pressure of gear main'),
    ('spool_main', 'm', 'spool displacement of gear main'),
    ('jack_extension_main', 'm', 'jack extension of gear main'),
    ('control_main', 'u', 'PID command of gear main after saturation'),
    ('control_raw_main', 'u', 'PID command of gear main before saturation'),
    ('measured_main', 'ym', 'measured (fed-back) signal of gear main'),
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
    'Ps': (20700000.0, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'Pr': (345000.0, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'rho_oil': (850.0, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'Cd_v': (0.61, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'w_v_nose': (0.0025, '> 0', 'assumed: quarter valve width scaled by the gear static load share'),
    'xv_max': (0.002, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'tau_v': (0.005, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'Aj_nose': (0.002051025, '> 0', 'assumed: quarter jack area scaled by the gear static load share'),
    'g': (9.81, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'dp_eps': (1000.0, '> 0', 'assumed: value of the description aircraft_pitch_active'),
    'k2_nose': (500000.0, '> 0', 'assumed: twin small nose tyres'),
    'c2_nose': (1446.4, '> 0', 'assumed: tyre damping ratio zeta2 = 0.10, as the quarter gear'),
    'k1_main': (649157.2, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'c1_main': (74822.0, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'w_v_main': (0.02, '> 0', 'assumed: quarter valve width scaled by the gear static load share'),
    'Aj_main': (0.0164082, '> 0', 'assumed: quarter jack area scaled by the gear static load share'),
    'k2_main': (2000000.0, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'c2_main': (7423.2, '> 0', 'assumed: the two quarter gears lumped (2 x the quarter defaults)'),
    'x_cg': (1.08, 'finite', 'assumed: Fokker 50 class, nose share 1/9'),
    'xg_nose': (9.72, 'finite', 'assumed: Fokker 50 class, wheelbase 9.70 m rounded'),
    'ms_nose': (2200.0, '> 0', 'assumed: static body mass share of the gear (moment balance)'),
    'xg_main': (0.0, 'finite', 'assumed: Fokker 50 class, frame origin at the main axles'),
    'ms_main': (17600.0, '> 0', 'assumed: static body mass share of the gear (moment balance)'),
    'Kp_nose': (0.0, '>= 0', 'assumed: 0 = passive; tuned by optimise_pid'),
    'Ki_nose': (0.0, '>= 0', 'assumed: 0 = passive; tuned by optimise_pid'),
    'Kd_nose': (0.0, '>= 0', 'assumed: 0 = passive; tuned by optimise_pid'),
    'tau_f_nose': (0.002, '> 0', 'assumed: derivative filter of the quarter PID'),
    'w_bd_nose': (1.0, 'finite', 'assumed: feedback selection of the description'),
    'w_bv_nose': (0.0, 'finite', 'assumed: feedback selection of the description'),
    'w_st_nose': (0.0, 'finite', 'assumed: feedback selection of the description'),
    'w_sv_nose': (0.0, 'finite', 'assumed: feedback selection of the description'),
    'Kp_main': (0.0, '>= 0', 'assumed: 0 = passive; tuned by optimise_pid'),
    'Ki_main': (0.0, '>= 0', 'assumed: 0 = passive; tuned by optimise_pid'),
    'Kd_main': (0.0, '>= 0', 'assumed: 0 = passive; tuned by optimise_pid'),
    'tau_f_main': (0.002, '> 0', 'assumed: derivative filter of the quarter PID'),
    'w_bd_main': (1.0, 'finite', 'assumed: feedback selection of the description'),
    'w_bv_main': (0.0, 'finite', 'assumed: feedback selection of the description'),
    'w_st_main': (0.0, 'finite', 'assumed: feedback selection of the description'),
    'w_sv_main': (0.0, 'finite', 'assumed: feedback selection of the description'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('pitch_active',)
KIND = 'aircraft'
TRAITS = ('aircraft',)
EXTRA = {'aircraft': {'gears': [{'name': 'nose', 'strut': 'ServoStrut', 'x': 9.72, 'y': 0.0, 'controller': 'pid'}, {'name': 'main', 'strut': 'ServoStrut', 'x': 0.0, 'y': 0.0, 'controller': 'pid'}], 'stations': [{'name': 'cockpit', 'x': 11.5, 'y': 0.0}, {'name': 'cg', 'x': 1.08, 'y': 0.0}, {'name': 'aft_cabin', 'x': -6.0, 'y': 0.0}], 'coordinates': {'z1': 'm1', 'theta': 'I_pitch', 'z2_nose': 'm2_nose', 'z2_main': 'm2_main'}, 'reference_gear': 'main', 'roll': False, 'oleo': False}, 'limits': {'stroke_m': 0.4}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:strut_spring_nose': 'k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)',
    'force:strut_damper_nose': 'c_{1 nose} \\left(\\dot{d_{nose}} - \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right)',
    'force:jack_nose': '0',
    'force:tyre_nose': 'c_{2 nose} \\left(\\dot{y_{nose}} - \\dot{z_{2 nose}}\\right) + k_{2 nose} \\left(y_{nose} - z_{2 nose}\\right)',
    'force:strut_spring_main': 'k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)',
    'force:strut_damper_main': 'c_{1 main} \\left(\\dot{d_{main}} - \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right)',
    'force:jack_main': '0',
    'force:tyre_main': 'c_{2 main} \\left(\\dot{y_{main}} - \\dot{z_{2 main}}\\right) + k_{2 main} \\left(y_{main} - z_{2 main}\\right)',
    'eom': '\\begin{aligned}m_{1}\\,\\ddot{z_{1}} &= c_{1 main} \\dot{\\theta} x_{cg} - c_{1 main} \\dot{\\theta} xg_{main} - c_{1 main} \\dot{z_{1}} + c_{1 main} \\dot{z_{2 main}} + c_{1 nose} \\dot{\\theta} x_{cg} - c_{1 nose} \\dot{\\theta} xg_{nose} - c_{1 nose} \\dot{z_{1}} + c_{1 nose} \\dot{z_{2 nose}} + d_{main} k_{1 main} + d_{nose} k_{1 nose} + k_{1 main} \\theta x_{cg} - k_{1 main} \\theta xg_{main} - k_{1 main} z_{1} + k_{1 main} z_{2 main} + k_{1 nose} \\theta x_{cg} - k_{1 nose} \\theta xg_{nose} - k_{1 nose} z_{1} + k_{1 nose} z_{2 nose} + \\frac{c_{1 nose} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}} + \\frac{c_{1 main} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}} \\\\ I_{pitch}\\,\\ddot{\\theta} &= - c_{1 main} \\dot{\\theta} x_{cg}^{2} + 2 c_{1 main} \\dot{\\theta} x_{cg} xg_{main} - c_{1 main} \\dot{\\theta} xg_{main}^{2} + c_{1 main} x_{cg} \\dot{z_{1}} - c_{1 main} x_{cg} \\dot{z_{2 main}} - c_{1 main} xg_{main} \\dot{z_{1}} + c_{1 main} xg_{main} \\dot{z_{2 main}} - c_{1 nose} \\dot{\\theta} x_{cg}^{2} + 2 c_{1 nose} \\dot{\\theta} x_{cg} xg_{nose} - c_{1 nose} \\dot{\\theta} xg_{nose}^{2} + c_{1 nose} x_{cg} \\dot{z_{1}} - c_{1 nose} x_{cg} \\dot{z_{2 nose}} - c_{1 nose} xg_{nose} \\dot{z_{1}} + c_{1 nose} xg_{nose} \\dot{z_{2 nose}} - d_{main} k_{1 main} x_{cg} + d_{main} k_{1 main} xg_{main} - d_{nose} k_{1 nose} x_{cg} + d_{nose} k_{1 nose} xg_{nose} - k_{1 main} \\theta x_{cg}^{2} + 2 k_{1 main} \\theta x_{cg} xg_{main} - k_{1 main} \\theta xg_{main}^{2} + k_{1 main} x_{cg} z_{1} - k_{1 main} x_{cg} z_{2 main} - k_{1 main} xg_{main} z_{1} + k_{1 main} xg_{main} z_{2 main} - k_{1 nose} \\theta x_{cg}^{2} + 2 k_{1 nose} \\theta x_{cg} xg_{nose} - k_{1 nose} \\theta xg_{nose}^{2} + k_{1 nose} x_{cg} z_{1} - k_{1 nose} x_{cg} z_{2 nose} - k_{1 nose} xg_{nose} z_{1} + k_{1 nose} xg_{nose} z_{2 nose} - \\frac{c_{1 nose} x_{cg} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}} + \\frac{c_{1 nose} xg_{nose} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}} - \\frac{c_{1 main} x_{cg} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}} + \\frac{c_{1 main} xg_{main} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}} \\\\ m_{2 nose}\\,\\ddot{z_{2 nose}} &= - c_{1 nose} \\dot{\\theta} x_{cg} + c_{1 nose} \\dot{\\theta} xg_{nose} + c_{1 nose} \\dot{z_{1}} - c_{1 nose} \\dot{z_{2 nose}} + c_{2 nose} \\dot{y_{nose}} - c_{2 nose} \\dot{z_{2 nose}} - d_{nose} k_{1 nose} - k_{1 nose} \\theta x_{cg} + k_{1 nose} \\theta xg_{nose} + k_{1 nose} z_{1} - k_{1 nose} z_{2 nose} + k_{2 nose} y_{nose} - k_{2 nose} z_{2 nose} - \\frac{c_{1 nose} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}} \\\\ m_{2 main}\\,\\ddot{z_{2 main}} &= - c_{1 main} \\dot{\\theta} x_{cg} + c_{1 main} \\dot{\\theta} xg_{main} + c_{1 main} \\dot{z_{1}} - c_{1 main} \\dot{z_{2 main}} + c_{2 main} \\dot{y_{main}} - c_{2 main} \\dot{z_{2 main}} - d_{main} k_{1 main} - k_{1 main} \\theta x_{cg} + k_{1 main} \\theta xg_{main} + k_{1 main} z_{1} - k_{1 main} z_{2 main} + k_{2 main} y_{main} - k_{2 main} z_{2 main} - \\frac{c_{1 main} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}}\\end{aligned}',
    'M': '\\left[\\begin{matrix}m_{1} & 0 & 0 & 0\\\\0 & I_{pitch} & 0 & 0\\\\0 & 0 & m_{2 nose} & 0\\\\0 & 0 & 0 & m_{2 main}\\end{matrix}\\right]',
    'C': '\\left[\\begin{matrix}c_{1 main} + c_{1 nose} & - c_{1 main} x_{cg} + c_{1 main} xg_{main} - c_{1 nose} x_{cg} + c_{1 nose} xg_{nose} & - c_{1 nose} & - c_{1 main}\\\\- c_{1 main} x_{cg} + c_{1 main} xg_{main} - c_{1 nose} x_{cg} + c_{1 nose} xg_{nose} & c_{1 main} x_{cg}^{2} - 2 c_{1 main} x_{cg} xg_{main} + c_{1 main} xg_{main}^{2} + c_{1 nose} x_{cg}^{2} - 2 c_{1 nose} x_{cg} xg_{nose} + c_{1 nose} xg_{nose}^{2} & c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} & c_{1 main} x_{cg} - c_{1 main} xg_{main}\\\\- c_{1 nose} & c_{1 nose} x_{cg} - c_{1 nose} xg_{nose} & c_{1 nose} + c_{2 nose} & 0\\\\- c_{1 main} & c_{1 main} x_{cg} - c_{1 main} xg_{main} & 0 & c_{1 main} + c_{2 main}\\end{matrix}\\right]',
    'K': '\\left[\\begin{matrix}k_{1 main} + k_{1 nose} & - k_{1 main} x_{cg} + k_{1 main} xg_{main} - k_{1 nose} x_{cg} + k_{1 nose} xg_{nose} & - k_{1 nose} & - k_{1 main}\\\\- k_{1 main} x_{cg} + k_{1 main} xg_{main} - k_{1 nose} x_{cg} + k_{1 nose} xg_{nose} & k_{1 main} x_{cg}^{2} - 2 k_{1 main} x_{cg} xg_{main} + k_{1 main} xg_{main}^{2} + k_{1 nose} x_{cg}^{2} - 2 k_{1 nose} x_{cg} xg_{nose} + k_{1 nose} xg_{nose}^{2} & k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} & k_{1 main} x_{cg} - k_{1 main} xg_{main}\\\\- k_{1 nose} & k_{1 nose} x_{cg} - k_{1 nose} xg_{nose} & k_{1 nose} + k_{2 nose} & 0\\\\- k_{1 main} & k_{1 main} x_{cg} - k_{1 main} xg_{main} & 0 & k_{1 main} + k_{2 main}\\end{matrix}\\right]',
    'F': '\\left[\\begin{matrix}d_{main} k_{1 main} + d_{nose} k_{1 nose} + \\frac{c_{1 nose} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}} + \\frac{c_{1 main} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}}\\\\- d_{main} k_{1 main} x_{cg} + d_{main} k_{1 main} xg_{main} - d_{nose} k_{1 nose} x_{cg} + d_{nose} k_{1 nose} xg_{nose} - \\frac{c_{1 nose} x_{cg} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}} + \\frac{c_{1 nose} xg_{nose} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}} - \\frac{c_{1 main} x_{cg} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}} + \\frac{c_{1 main} xg_{main} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}}\\\\c_{2 nose} \\dot{y_{nose}} - d_{nose} k_{1 nose} + k_{2 nose} y_{nose} - \\frac{c_{1 nose} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} - \\frac{g ms_{nose}}{2 Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{nose}}{Aj_{nose}} - \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} - \\frac{2 g ms_{nose}}{Aj_{nose}} - \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{for}\\: xv_{nose} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v nose} xv_{nose} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}}}{2} + \\frac{g ms_{nose}}{2 Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{2 Aj_{nose}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{nose}}{Aj_{nose}} + \\frac{c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)}{Aj_{nose}}\\right)^{2}} + \\frac{2 g ms_{nose}}{Aj_{nose}} + \\frac{2 \\left(c_{1 nose} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{nose}\\right) - \\dot{z_{1}} + \\dot{z_{2 nose}}\\right) + k_{1 nose} \\left(d_{nose} - \\theta \\left(- x_{cg} + xg_{nose}\\right) - z_{1} + z_{2 nose}\\right)\\right)}{Aj_{nose}} + \\frac{2 Cd_{v}^{2} c_{1 nose}^{2} w_{v nose}^{2} xv_{nose}^{2}}{Aj_{nose}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 nose} w_{v nose} xv_{nose} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{nose}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{nose}}\\\\c_{2 main} \\dot{y_{main}} - d_{main} k_{1 main} + k_{2 main} y_{main} - \\frac{c_{1 main} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} - \\frac{g ms_{main}}{2 Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g ms_{main}}{Aj_{main}} - \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} - \\frac{2 g ms_{main}}{Aj_{main}} - \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{for}\\: xv_{main} \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v main} xv_{main} \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}}}{2} + \\frac{g ms_{main}}{2 Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{2 Aj_{main}}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g ms_{main}}{Aj_{main}} + \\frac{c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)}{Aj_{main}}\\right)^{2}} + \\frac{2 g ms_{main}}{Aj_{main}} + \\frac{2 \\left(c_{1 main} \\left(- \\dot{\\theta} \\left(- x_{cg} + xg_{main}\\right) - \\dot{z_{1}} + \\dot{z_{2 main}}\\right) + k_{1 main} \\left(d_{main} - \\theta \\left(- x_{cg} + xg_{main}\\right) - z_{1} + z_{2 main}\\right)\\right)}{Aj_{main}} + \\frac{2 Cd_{v}^{2} c_{1 main}^{2} w_{v main}^{2} xv_{main}^{2}}{Aj_{main}^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1 main} w_{v main} xv_{main} \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj_{main}^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj_{main}}\\end{matrix}\\right]',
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
    _x = ca.SX.sym('x', 16)
    _u = ca.SX.sym('u', 6)
    _p = ca.SX.sym('p', 45)
    z1 = _x[0]
    theta = _x[1]
    z2_nose = _x[2]
    z2_main = _x[3]
    z1_dot = _x[4]
    theta_dot = _x[5]
    z2_nose_dot = _x[6]
    z2_main_dot = _x[7]
    xv_nose = _x[8]
    d_nose = _x[9]
    xv_main = _x[10]
    d_main = _x[11]
    xi_nose = _x[12]
    ef_nose = _x[13]
    xi_main = _x[14]
    ef_main = _x[15]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_main = _u[2]
    y_main_dot = _u[3]
    r_nose = _u[4]
    r_main = _u[5]
    m1 = _p[0]
    I_pitch = _p[1]
    m2_nose = _p[2]
    m2_main = _p[3]
    k1_nose = _p[4]
    c1_nose = _p[5]
    Ps = _p[6]
    Pr = _p[7]
    rho_oil = _p[8]
    Cd_v = _p[9]
    w_v_nose = _p[10]
    xv_max = _p[11]
    tau_v = _p[12]
    Aj_nose = _p[13]
    g = _p[14]
    dp_eps = _p[15]
    k2_nose = _p[16]
    c2_nose = _p[17]
    k1_main = _p[18]
    c1_main = _p[19]
    w_v_main = _p[20]
    Aj_main = _p[21]
    k2_main = _p[22]
    c2_main = _p[23]
    x_cg = _p[24]
    xg_nose = _p[25]
    ms_nose = _p[26]
    xg_main = _p[27]
    ms_main = _p[28]
    Kp_nose = _p[29]
    Ki_nose = _p[30]
    Kd_nose = _p[31]
    tau_f_nose = _p[32]
    w_bd_nose = _p[33]
    w_bv_nose = _p[34]
    w_st_nose = _p[35]
    w_sv_nose = _p[36]
    Kp_main = _p[37]
    Ki_main = _p[38]
    Kd_main = _p[39]
    tau_f_main = _p[40]
    w_bd_main = _p[41]
    w_bv_main = _p[42]
    w_st_main = _p[43]
    w_sv_main = _p[44]
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (1.0/Aj_nose)
    _w2 = ca.power(Aj_nose, (-2.0))
    _w3 = (1.0/rho_oil)
    _w4 = (Cd_v*ca.sqrt(2.0)*ca.sqrt(_w3))
    _w5 = (_w4*w_v_nose*xv_nose)
    _w6 = (_w5*c1_nose)
    _w7 = (_w2*_w6)
    _w8 = ca.constpow(dp_eps, 2)
    _w9 = (-Ps)
    _w10 = (xg_nose + (-x_cg))
    _w11 = (z1_dot + (_w10*theta_dot))
    _w12 = (_w11 + (-z2_nose_dot))
    _w13 = (_w10*theta)
    _w14 = (-z1)
    _w15 = (_w14 + z2_nose)
    _w16 = (_w1*((k1_nose*(_w15 + d_nose + (-_w13))) + (-(_w12*c1_nose))))
    _w17 = (g*ms_nose)
    _w18 = (_w1*_w17)
    _w19 = (_w16 + _w18)
    _w20 = ca.sqrt((_w8 + ca.constpow(((-_w19) + (-_w9)), 2)))
    _w21 = (2.0*_w16)
    _w22 = (2.0*Ps)
    _w23 = (2.0*_w18)
    _w24 = ca.constpow(c1_nose, 2)
    _w25 = (2.0*_w3*ca.constpow(Cd_v, 2))
    _w26 = (_w24*_w25*ca.constpow(w_v_nose, 2)*ca.constpow(xv_nose, 2)/(ca.constpow(Aj_nose, 4)))
    _w27 = (_w22 + _w26 + (-_w23))
    _w28 = ((1.0/2.0)*Ps)
    _w29 = ((1.0/2.0)*_w18)
    _w30 = ((1.0/2.0)*_w16)
    _w31 = (2.0*_w5)
    _w32 = (xv_nose >= 0.0)
    _w33 = (-_w7)
    _w34 = (-Pr)
    _w35 = ca.sqrt((_w8 + ca.constpow((_w19 + _w34), 2)))
    _w36 = (2.0*Pr)
    _w37 = (-_w36)
    _w38 = (_w23 + _w26 + _w37)
    _w39 = ((-1.0/2.0)*Pr)
    _w40 = ca.if_else(_w32, (_w31*(_w28 + ((1.0/2.0)*_w20) + (-_w29) + (-_w30))/((_w7 + ca.sqrt((_w27 + (-_w21) + (2.0*_w20)))))), (_w31*(_w29 + _w30 + _w39 + ((1.0/2.0)*_w35))/((_w33 + ca.sqrt((_w21 + _w38 + (2.0*_w35)))))))
    _w41 = (_w1*_w40)
    _w42 = (_w41*c1_nose)
    _w43 = (c1_nose*z2_nose_dot)
    _w44 = (d_nose*k1_nose)
    _w45 = (k1_nose*z2_nose)
    _w46 = (c1_nose*z1_dot)
    _w47 = (k1_nose*z1)
    _w48 = (theta_dot*x_cg)
    _w49 = (_w48*c1_nose)
    _w50 = (theta*x_cg)
    _w51 = (_w50*k1_nose)
    _w52 = (c1_nose*theta_dot)
    _w53 = (_w52*xg_nose)
    _w54 = (theta*xg_nose)
    _w55 = (_w54*k1_nose)
    _w56 = (_w43 + _w44 + _w45 + _w49 + _w51 + (-_w46) + (-_w47) + (-_w53) + (-_w55))
    _w57 = (_w42 + _w56)
    _w58 = (1.0/Aj_main)
    _w59 = ca.power(Aj_main, (-2.0))
    _w60 = (_w4*w_v_main*xv_main)
    _w61 = (_w60*c1_main)
    _w62 = (_w59*_w61)
    _w63 = (xg_main + (-x_cg))
    _w64 = (z1_dot + (_w63*theta_dot))
    _w65 = (_w64 + (-z2_main_dot))
    _w66 = (_w63*theta)
    _w67 = (_w14 + z2_main)
    _w68 = (_w58*((k1_main*(_w67 + d_main + (-_w66))) + (-(_w65*c1_main))))
    _w69 = (g*ms_main)
    _w70 = (_w58*_w69)
    _w71 = (_w68 + _w70)
    _w72 = ca.sqrt((_w8 + ca.constpow(((-_w71) + (-_w9)), 2)))
    _w73 = (2.0*_w68)
    _w74 = (2.0*_w70)
    _w75 = ca.constpow(c1_main, 2)
    _w76 = (_w25*_w75*ca.constpow(w_v_main, 2)*ca.constpow(xv_main, 2)/(ca.constpow(Aj_main, 4)))
    _w77 = (_w22 + _w76 + (-_w74))
    _w78 = ((1.0/2.0)*_w70)
    _w79 = ((1.0/2.0)*_w68)
    _w80 = (2.0*_w60)
    _w81 = (xv_main >= 0.0)
    _w82 = (-_w62)
    _w83 = ca.sqrt((_w8 + ca.constpow((_w34 + _w71), 2)))
    _w84 = (_w37 + _w74 + _w76)
    _w85 = ca.if_else(_w81, (_w80*(_w28 + ((1.0/2.0)*_w72) + (-_w78) + (-_w79))/((_w62 + ca.sqrt((_w77 + (-_w73) + (2.0*_w72)))))), (_w80*(_w39 + _w78 + _w79 + ((1.0/2.0)*_w83))/((_w82 + ca.sqrt((_w73 + _w84 + (2.0*_w83)))))))
    _w86 = (_w58*_w85)
    _w87 = (_w86*c1_main)
    _w88 = (c1_main*z2_main_dot)
    _w89 = (d_main*k1_main)
    _w90 = (k1_main*z2_main)
    _w91 = (c1_main*z1_dot)
    _w92 = (k1_main*z1)
    _w93 = (_w48*c1_main)
    _w94 = (_w50*k1_main)
    _w95 = (c1_main*theta_dot)
    _w96 = (_w95*xg_main)
    _w97 = (theta*xg_main)
    _w98 = (_w97*k1_main)
    _w99 = (_w88 + _w89 + _w90 + _w93 + _w94 + (-_w91) + (-_w92) + (-_w96) + (-_w98))
    _w100 = (_w87 + _w99)
    _w101 = (1.0/I_pitch)
    _w102 = (_w88*x_cg)
    _w103 = (_w91*xg_main)
    _w104 = (_w43*x_cg)
    _w105 = (_w46*xg_nose)
    _w106 = (_w89*x_cg)
    _w107 = (_w44*x_cg)
    _w108 = (_w90*x_cg)
    _w109 = (_w92*xg_main)
    _w110 = (_w45*x_cg)
    _w111 = (_w47*xg_nose)
    _w112 = ca.constpow(x_cg, 2)
    _w113 = (_w112*_w95)
    _w114 = ca.constpow(xg_main, 2)
    _w115 = (_w114*_w95)
    _w116 = (_w112*_w52)
    _w117 = ca.constpow(xg_nose, 2)
    _w118 = (_w117*_w52)
    _w119 = (k1_main*theta)
    _w120 = (_w112*_w119)
    _w121 = (_w114*_w119)
    _w122 = (k1_nose*theta)
    _w123 = (_w112*_w122)
    _w124 = (_w117*_w122)
    _w125 = (1.0/m2_nose)
    _w126 = (c2_nose*z2_nose_dot)
    _w127 = (k2_nose*z2_nose)
    _w128 = (1.0/m2_main)
    _w129 = (c2_main*z2_main_dot)
    _w130 = (k2_main*z2_main)
    _w131 = (1.0/tau_v)
    _w132 = (-xv_max)
    _w133 = (Ki_nose*xi_nose)
    _w134 = (_w13 + z1)
    _w135 = (-z2_nose)
    _w136 = ((-r_nose) + (_w11*w_bv_nose) + (_w12*w_sv_nose) + (_w134*w_bd_nose) + (w_st_nose*(_w134 + _w135)))
    _w137 = (-_w136)
    _w138 = (1.0/tau_f_nose)
    _w139 = (_w138*((-_w136) + (-ef_nose)))
    _w140 = (_w133 + (_w137*Kp_nose) + (_w139*Kd_nose))
    _w141 = (Ki_main*xi_main)
    _w142 = (_w66 + z1)
    _w143 = (-z2_main)
    _w144 = ((-r_main) + (_w142*w_bd_main) + (_w64*w_bv_main) + (_w65*w_sv_main) + (w_st_main*(_w142 + _w143)))
    _w145 = (-_w144)
    _w146 = (1.0/tau_f_main)
    _w147 = (_w146*((-_w144) + (-ef_main)))
    _w148 = (_w141 + (_w145*Kp_main) + (_w147*Kd_main))
    _w149 = (_w137*Ki_nose)
    _w150 = (_w149 > 0.0)
    _w151 = (_w149 < 0.0)
    _w152 = (xv_max <= _w140)
    _w153 = (xv_max <= (-_w140))
    _w154 = (_w145*Ki_main)
    _w155 = (_w154 > 0.0)
    _w156 = (_w154 < 0.0)
    _w157 = (xv_max <= _w148)
    _w158 = (xv_max <= (-_w148))
    _w159 = (_w58*_w88)
    _w160 = (_w58*_w89)
    _w161 = (_w58*_w90)
    _w162 = (_w58*_w91)
    _w163 = (_w58*_w92)
    _w164 = (_w58*_w93)
    _w165 = (_w58*_w94)
    _w166 = (_w58*_w96)
    _w167 = (_w58*_w98)
    _w168 = (_w8 + ca.constpow(Ps, 2))
    _w169 = ca.constpow(z1_dot, 2)
    _w170 = (_w59*_w75)
    _w171 = (_w59*ca.constpow(k1_main, 2))
    _w172 = ca.constpow(g, 2)
    _w173 = ca.constpow(z1, 2)
    _w174 = ca.constpow(theta_dot, 2)
    _w175 = (_w170*_w174)
    _w176 = ca.constpow(theta, 2)
    _w177 = (_w171*_w176)
    _w178 = (2.0*z1)
    _w179 = (_w171*_w178)
    _w180 = (2.0*z1_dot)
    _w181 = (_w170*_w180)
    _w182 = (2.0*_w171*d_main)
    _w183 = (2.0*_w59)
    _w184 = (_w183*_w91)
    _w185 = (_w183*_w92)
    _w186 = (2.0*_w171*z2_main)
    _w187 = (theta_dot*xg_main)
    _w188 = (2.0*_w170*z2_main_dot)
    _w189 = (2.0*x_cg*xg_main)
    _w190 = (_w183*_w88)
    _w191 = (_w183*_w69)
    _w192 = (_w183*_w96)
    _w193 = (_w183*_w93)
    _w194 = (_w119*_w183)
    _w195 = ((_w112*_w175) + (_w112*_w177) + (_w113*_w194) + (_w114*_w175) + (_w114*_w177) + (_w115*_w194) + (_w169*_w170) + (_w170*ca.constpow(z2_main_dot, 2)) + (_w171*_w173) + (_w171*ca.constpow(d_main, 2)) + (_w171*ca.constpow(z2_main, 2)) + (_w179*_w97) + (_w181*_w187) + (_w182*_w50) + (_w182*z2_main) + (_w184*_w92) + (_w184*_w98) + (_w185*_w96) + (_w186*_w50) + (_w188*_w48) + (_w190*_w69) + (_w190*_w89) + (_w190*_w90) + (_w190*_w94) + (_w191*_w89) + (_w191*_w90) + (_w191*_w93) + (_w191*_w94) + (_w193*_w89) + (_w193*_w90) + (-(_w175*_w189)) + (-(_w177*_w189)) + (-(_w179*_w50)) + (-(_w179*d_main)) + (-(_w179*z2_main)) + (-(_w181*_w48)) + (-(_w181*z2_main_dot)) + (-(_w182*_w97)) + (-(_w184*_w69)) + (-(_w184*_w89)) + (-(_w184*_w90)) + (-(_w184*_w94)) + (-(_w185*_w69)) + (-(_w185*_w88)) + (-(_w185*_w93)) + (-(_w186*_w97)) + (-(_w187*_w188)) + (-(_w190*_w98)) + (-(_w191*_w96)) + (-(_w191*_w98)) + (-(_w192*_w89)) + (-(_w192*_w90)) + (_w172*_w59*ca.constpow(ms_main, 2)) + ((-4.0)*_w59*_w94*_w96))
    _w196 = ca.sqrt((_w168 + _w195 + (_w162*_w22) + (_w163*_w22) + (_w166*_w22) + (_w167*_w22) + (-(_w159*_w22)) + (-(_w160*_w22)) + (-(_w161*_w22)) + (-(_w164*_w22)) + (-(_w165*_w22)) + (-(_w22*_w70))))
    _w197 = (2.0*_w159)
    _w198 = (2.0*_w160)
    _w199 = (2.0*_w161)
    _w200 = (2.0*_w162)
    _w201 = (2.0*_w163)
    _w202 = (2.0*_w164)
    _w203 = (2.0*_w165)
    _w204 = (2.0*_w166)
    _w205 = (2.0*_w167)
    _w206 = ca.sqrt((_w200 + _w201 + _w204 + _w205 + _w77 + (-_w197) + (-_w198) + (-_w199) + (-_w202) + (-_w203) + (2.0*_w196)))
    _w207 = (_w60/((_w206 + _w62)))
    _w208 = (_w58*_w61)
    _w209 = (_w60/((_w208 + (_w206*Aj_main))))
    _w210 = (_w8 + ca.constpow(Pr, 2))
    _w211 = ca.sqrt((_w195 + _w210 + (_w162*_w36) + (_w163*_w36) + (_w166*_w36) + (_w167*_w36) + (-(_w159*_w36)) + (-(_w160*_w36)) + (-(_w161*_w36)) + (-(_w164*_w36)) + (-(_w165*_w36)) + (-(_w36*_w70))))
    _w212 = ca.sqrt((_w197 + _w198 + _w199 + _w202 + _w203 + _w84 + (-_w200) + (-_w201) + (-_w204) + (-_w205) + (2.0*_w211)))
    _w213 = (_w60/((_w212 + _w82)))
    _w214 = (_w60/(((-_w208) + (_w212*Aj_main))))
    _w215 = ca.if_else(_w81, ((_w196*_w207) + (_w207*Ps) + (_w209*_w91) + (_w209*_w92) + (_w209*_w96) + (_w209*_w98) + (-(_w209*_w69)) + (-(_w209*_w88)) + (-(_w209*_w89)) + (-(_w209*_w90)) + (-(_w209*_w93)) + (-(_w209*_w94))), ((_w211*_w213) + (_w214*_w69) + (_w214*_w88) + (_w214*_w89) + (_w214*_w90) + (_w214*_w93) + (_w214*_w94) + (-(_w213*Pr)) + (-(_w214*_w91)) + (-(_w214*_w92)) + (-(_w214*_w96)) + (-(_w214*_w98))))
    _w216 = (_w215*c1_main)
    _w217 = (_w216*_w58)
    _w218 = (_w1*_w43)
    _w219 = (_w1*_w44)
    _w220 = (_w1*_w45)
    _w221 = (_w1*_w46)
    _w222 = (_w1*_w47)
    _w223 = (_w1*_w49)
    _w224 = (_w1*_w51)
    _w225 = (_w1*_w53)
    _w226 = (_w1*_w55)
    _w227 = (_w2*_w24)
    _w228 = (_w2*ca.constpow(k1_nose, 2))
    _w229 = (_w174*_w227)
    _w230 = (_w176*_w228)
    _w231 = (_w178*_w228)
    _w232 = (_w180*_w227)
    _w233 = (2.0*_w228*d_nose)
    _w234 = (2.0*_w2)
    _w235 = (_w234*_w46)
    _w236 = (_w234*_w47)
    _w237 = (2.0*_w228*z2_nose)
    _w238 = (theta_dot*xg_nose)
    _w239 = (2.0*_w227*z2_nose_dot)
    _w240 = (2.0*x_cg*xg_nose)
    _w241 = (_w234*_w43)
    _w242 = (_w17*_w234)
    _w243 = (_w234*_w53)
    _w244 = (2.0*_w2*_w55)
    _w245 = (_w234*_w49)
    _w246 = (_w122*_w234)
    _w247 = ((_w112*_w229) + (_w112*_w230) + (_w116*_w246) + (_w117*_w229) + (_w117*_w230) + (_w118*_w246) + (_w169*_w227) + (_w17*_w241) + (_w173*_w228) + (_w227*ca.constpow(z2_nose_dot, 2)) + (_w228*ca.constpow(d_nose, 2)) + (_w228*ca.constpow(z2_nose, 2)) + (_w231*_w54) + (_w232*_w238) + (_w233*_w50) + (_w233*z2_nose) + (_w235*_w47) + (_w236*_w53) + (_w237*_w50) + (_w239*_w48) + (_w241*_w44) + (_w241*_w45) + (_w241*_w51) + (_w242*_w44) + (_w242*_w45) + (_w242*_w49) + (_w242*_w51) + (_w244*_w46) + (_w245*_w44) + (_w245*_w45) + (-(_w17*_w235)) + (-(_w17*_w236)) + (-(_w17*_w244)) + (-(_w229*_w240)) + (-(_w230*_w240)) + (-(_w231*_w50)) + (-(_w231*d_nose)) + (-(_w231*z2_nose)) + (-(_w232*_w48)) + (-(_w232*z2_nose_dot)) + (-(_w233*_w54)) + (-(_w235*_w44)) + (-(_w235*_w45)) + (-(_w235*_w51)) + (-(_w236*_w43)) + (-(_w236*_w49)) + (-(_w237*_w54)) + (-(_w238*_w239)) + (-(_w242*_w53)) + (-(_w243*_w44)) + (-(_w243*_w45)) + (-(_w244*_w43)) + (_w172*_w2*ca.constpow(ms_nose, 2)) + ((-4.0)*_w2*_w49*_w55))
    _w248 = ca.sqrt((_w168 + _w247 + (_w22*_w221) + (_w22*_w222) + (_w22*_w225) + (_w22*_w226) + (-(_w18*_w22)) + (-(_w218*_w22)) + (-(_w219*_w22)) + (-(_w22*_w220)) + (-(_w22*_w223)) + (-(_w22*_w224))))
    _w249 = (2.0*_w218)
    _w250 = (2.0*_w219)
    _w251 = (2.0*_w220)
    _w252 = (2.0*_w221)
    _w253 = (2.0*_w222)
    _w254 = (2.0*_w223)
    _w255 = (2.0*_w224)
    _w256 = (2.0*_w225)
    _w257 = (2.0*_w226)
    _w258 = ca.sqrt((_w252 + _w253 + _w256 + _w257 + _w27 + (-_w249) + (-_w250) + (-_w251) + (-_w254) + (-_w255) + (2.0*_w248)))
    _w259 = (_w5/((_w258 + _w7)))
    _w260 = (_w1*_w6)
    _w261 = (_w5/((_w260 + (_w258*Aj_nose))))
    _w262 = ca.sqrt((_w210 + _w247 + (_w221*_w36) + (_w222*_w36) + (_w225*_w36) + (_w226*_w36) + (-(_w18*_w36)) + (-(_w218*_w36)) + (-(_w219*_w36)) + (-(_w220*_w36)) + (-(_w223*_w36)) + (-(_w224*_w36))))
    _w263 = ca.sqrt((_w249 + _w250 + _w251 + _w254 + _w255 + _w38 + (-_w252) + (-_w253) + (-_w256) + (-_w257) + (2.0*_w262)))
    _w264 = (_w5/((_w263 + _w33)))
    _w265 = (_w5/(((-_w260) + (_w263*Aj_nose))))
    _w266 = ca.if_else(_w32, ((_w248*_w259) + (_w259*Ps) + (_w261*_w46) + (_w261*_w47) + (_w261*_w53) + (_w261*_w55) + (-(_w17*_w261)) + (-(_w261*_w43)) + (-(_w261*_w44)) + (-(_w261*_w45)) + (-(_w261*_w49)) + (-(_w261*_w51))), ((_w17*_w265) + (_w262*_w264) + (_w265*_w43) + (_w265*_w44) + (_w265*_w45) + (_w265*_w49) + (_w265*_w51) + (-(_w264*Pr)) + (-(_w265*_w46)) + (-(_w265*_w47)) + (-(_w265*_w53)) + (-(_w265*_w55))))
    _w267 = (_w266*c1_nose)
    _w268 = (_w1*_w267)
    _w269 = (_w216*_w59)
    _w270 = (w_bd_nose*z1)
    _w271 = (w_bv_nose*z1_dot)
    _w272 = (w_st_nose*z1)
    _w273 = (w_sv_nose*z1_dot)
    _w274 = (_w54*w_bd_nose)
    _w275 = (_w54*w_st_nose)
    _w276 = (_w238*w_bv_nose)
    _w277 = (_w238*w_sv_nose)
    _w278 = (_w138*Kd_nose)
    _w279 = (_w133 + (Kp_nose*r_nose) + (-(_w270*_w278)) + (-(_w270*Kp_nose)) + (-(_w271*_w278)) + (-(_w271*Kp_nose)) + (-(_w272*_w278)) + (-(_w272*Kp_nose)) + (-(_w273*_w278)) + (-(_w273*Kp_nose)) + (-(_w274*_w278)) + (-(_w274*Kp_nose)) + (-(_w275*_w278)) + (-(_w275*Kp_nose)) + (-(_w276*_w278)) + (-(_w276*Kp_nose)) + (-(_w277*_w278)) + (-(_w277*Kp_nose)) + (-(_w278*ef_nose)) + (_w138*Kd_nose*r_nose) + (Kp_nose*w_st_nose*z2_nose) + (Kp_nose*w_sv_nose*z2_nose_dot) + (_w138*Kd_nose*w_st_nose*z2_nose) + (_w138*Kd_nose*w_sv_nose*z2_nose_dot) + (Kp_nose*theta*w_bd_nose*x_cg) + (Kp_nose*theta*w_st_nose*x_cg) + (Kp_nose*theta_dot*w_bv_nose*x_cg) + (Kp_nose*theta_dot*w_sv_nose*x_cg) + (_w138*Kd_nose*theta*w_bd_nose*x_cg) + (_w138*Kd_nose*theta*w_st_nose*x_cg) + (_w138*Kd_nose*theta_dot*w_bv_nose*x_cg) + (_w138*Kd_nose*theta_dot*w_sv_nose*x_cg))
    _w280 = ((-_w50) + (-_w67) + (theta*xg_main))
    _w281 = (_w217 + _w99)
    _w282 = ((-_w129) + (-_w130) + (c2_main*y_main_dot) + (k2_main*y_main))
    _w283 = (_w143 + y_main)
    _w284 = (w_bd_main*z1)
    _w285 = (w_bv_main*z1_dot)
    _w286 = (w_st_main*z1)
    _w287 = (w_sv_main*z1_dot)
    _w288 = (_w97*w_bd_main)
    _w289 = (_w97*w_st_main)
    _w290 = (_w187*w_bv_main)
    _w291 = (_w187*w_sv_main)
    _w292 = (_w146*Kd_main)
    _w293 = (_w141 + (Kp_main*r_main) + (-(_w284*_w292)) + (-(_w284*Kp_main)) + (-(_w285*_w292)) + (-(_w285*Kp_main)) + (-(_w286*_w292)) + (-(_w286*Kp_main)) + (-(_w287*_w292)) + (-(_w287*Kp_main)) + (-(_w288*_w292)) + (-(_w288*Kp_main)) + (-(_w289*_w292)) + (-(_w289*Kp_main)) + (-(_w290*_w292)) + (-(_w290*Kp_main)) + (-(_w291*_w292)) + (-(_w291*Kp_main)) + (-(_w292*ef_main)) + (_w146*Kd_main*r_main) + (Kp_main*w_st_main*z2_main) + (Kp_main*w_sv_main*z2_main_dot) + (_w146*Kd_main*w_st_main*z2_main) + (_w146*Kd_main*w_sv_main*z2_main_dot) + (Kp_main*theta*w_bd_main*x_cg) + (Kp_main*theta*w_st_main*x_cg) + (Kp_main*theta_dot*w_bv_main*x_cg) + (Kp_main*theta_dot*w_sv_main*x_cg) + (_w146*Kd_main*theta*w_bd_main*x_cg) + (_w146*Kd_main*theta*w_st_main*x_cg) + (_w146*Kd_main*theta_dot*w_bv_main*x_cg) + (_w146*Kd_main*theta_dot*w_sv_main*x_cg))
    xdot = ca.vertcat(
        z1_dot,
        theta_dot,
        z2_nose_dot,
        z2_main_dot,
        (_w0*(_w100 + _w57)),
        (_w101*((-_w102) + (-_w103) + (-_w104) + (-_w105) + (-_w106) + (-_w107) + (-_w108) + (-_w109) + (-_w110) + (-_w111) + (-_w113) + (-_w115) + (-_w116) + (-_w118) + (-_w120) + (-_w121) + (-_w123) + (-_w124) + (-(_w42*x_cg)) + (-(_w87*x_cg)) + (c1_main*x_cg*z1_dot) + (c1_main*xg_main*z2_main_dot) + (c1_nose*x_cg*z1_dot) + (c1_nose*xg_nose*z2_nose_dot) + (d_main*k1_main*xg_main) + (d_nose*k1_nose*xg_nose) + (k1_main*x_cg*z1) + (k1_main*xg_main*z2_main) + (k1_nose*x_cg*z1) + (k1_nose*xg_nose*z2_nose) + (_w1*_w40*c1_nose*xg_nose) + (_w58*_w85*c1_main*xg_main) + (2.0*c1_main*theta_dot*x_cg*xg_main) + (2.0*c1_nose*theta_dot*x_cg*xg_nose) + (2.0*k1_main*theta*x_cg*xg_main) + (2.0*k1_nose*theta*x_cg*xg_nose))),
        (_w125*((-_w126) + (-_w127) + (-_w57) + (c2_nose*y_nose_dot) + (k2_nose*y_nose))),
        (_w128*((-_w100) + (-_w129) + (-_w130) + (c2_main*y_main_dot) + (k2_main*y_main))),
        (_w131*((-xv_nose) + ca.fmin(xv_max, ca.fmax(_w132, _w140)))),
        _w41,
        (_w131*((-xv_main) + ca.fmin(xv_max, ca.fmax(_w132, _w148)))),
        _w86,
        ca.if_else(ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w150, _w151), ca.logic_or(_w150, _w153)), ca.logic_or(_w151, _w152)), ca.logic_or(_w152, _w153)), 0.0, _w137),
        _w139,
        ca.if_else(ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w155, _w156), ca.logic_or(_w155, _w158)), ca.logic_or(_w156, _w157)), ca.logic_or(_w157, _w158)), 0.0, _w145),
        _w147)
    body_acceleration = ((_w0*_w217) + (_w0*_w268) + (_w0*_w43) + (_w0*_w44) + (_w0*_w45) + (_w0*_w49) + (_w0*_w51) + (_w0*_w88) + (_w0*_w89) + (_w0*_w90) + (_w0*_w93) + (_w0*_w94) + (-(_w0*_w46)) + (-(_w0*_w47)) + (-(_w0*_w53)) + (-(_w0*_w55)) + (-(_w0*_w91)) + (-(_w0*_w92)) + (-(_w0*_w96)) + (-(_w0*_w98)))
    pitch_acceleration = ((-(_w101*_w102)) + (-(_w101*_w103)) + (-(_w101*_w104)) + (-(_w101*_w105)) + (-(_w101*_w106)) + (-(_w101*_w107)) + (-(_w101*_w108)) + (-(_w101*_w109)) + (-(_w101*_w110)) + (-(_w101*_w111)) + (-(_w101*_w113)) + (-(_w101*_w115)) + (-(_w101*_w116)) + (-(_w101*_w118)) + (-(_w101*_w120)) + (-(_w101*_w121)) + (-(_w101*_w123)) + (-(_w101*_w124)) + (-(_w101*_w217*x_cg)) + (-(_w101*_w268*x_cg)) + (_w101*c1_main*x_cg*z1_dot) + (_w101*c1_main*xg_main*z2_main_dot) + (_w101*c1_nose*x_cg*z1_dot) + (_w101*c1_nose*xg_nose*z2_nose_dot) + (_w101*d_main*k1_main*xg_main) + (_w101*d_nose*k1_nose*xg_nose) + (_w101*k1_main*x_cg*z1) + (_w101*k1_main*xg_main*z2_main) + (_w101*k1_nose*x_cg*z1) + (_w101*k1_nose*xg_nose*z2_nose) + (_w1*_w101*_w266*c1_nose*xg_nose) + (_w101*_w215*_w58*c1_main*xg_main) + (2.0*_w101*c1_main*theta_dot*x_cg*xg_main) + (2.0*_w101*c1_nose*theta_dot*x_cg*xg_nose) + (2.0*_w101*k1_main*theta*x_cg*xg_main) + (2.0*_w101*k1_nose*theta*x_cg*xg_nose))
    stroke_nose = ((-_w15) + (-_w50) + (theta*xg_nose))
    strut_force_nose = (_w268 + _w56)
    tyre_force_nose = ((-_w126) + (-_w127) + (c2_nose*y_nose_dot) + (k2_nose*y_nose))
    tyre_deflection_nose = (_w135 + y_nose)
    wheel_acceleration_nose = ((-(_w125*_w126)) + (-(_w125*_w127)) + (-(_w125*_w268)) + (-(_w125*_w43)) + (-(_w125*_w44)) + (-(_w125*_w45)) + (-(_w125*_w49)) + (-(_w125*_w51)) + (_w125*c1_nose*z1_dot) + (_w125*c2_nose*y_nose_dot) + (_w125*k1_nose*z1) + (_w125*k2_nose*y_nose) + (_w125*c1_nose*theta_dot*xg_nose) + (_w125*k1_nose*theta*xg_nose))
    actuator_force_nose = ((-_w17) + (_w159*Aj_nose) + (_w160*Aj_nose) + (_w161*Aj_nose) + (_w164*Aj_nose) + (_w165*Aj_nose) + (_w269*Aj_nose) + (_w70*Aj_nose) + (-(_w162*Aj_nose)) + (-(_w163*Aj_nose)) + (-(_w166*Aj_nose)) + (-(_w167*Aj_nose)))
    jack_flow_nose = _w266
    jack_pressure_nose = (_w18 + _w218 + _w219 + _w220 + _w223 + _w224 + (-_w221) + (-_w222) + (-_w225) + (-_w226) + (_w2*_w267))
    spool_nose = xv_nose
    jack_extension_nose = d_nose
    control_nose = ca.fmin(xv_max, ca.fmax(_w132, _w279))
    control_raw_nose = _w279
    measured_nose = (_w270 + _w271 + _w272 + _w273 + _w274 + _w275 + _w276 + _w277 + (-(_w48*w_bv_nose)) + (-(_w48*w_sv_nose)) + (-(_w50*w_bd_nose)) + (-(_w50*w_st_nose)) + (-(w_st_nose*z2_nose)) + (-(w_sv_nose*z2_nose_dot)))
    stroke_main = _w280
    strut_force_main = _w281
    tyre_force_main = _w282
    tyre_deflection_main = _w283
    wheel_acceleration_main = ((-(_w128*_w129)) + (-(_w128*_w130)) + (-(_w128*_w217)) + (-(_w128*_w88)) + (-(_w128*_w89)) + (-(_w128*_w90)) + (-(_w128*_w93)) + (-(_w128*_w94)) + (_w128*c1_main*z1_dot) + (_w128*c2_main*y_main_dot) + (_w128*k1_main*z1) + (_w128*k2_main*y_main) + (_w128*c1_main*theta_dot*xg_main) + (_w128*k1_main*theta*xg_main))
    actuator_force_main = _w281
    jack_flow_main = _w215
    jack_pressure_main = (_w159 + _w160 + _w161 + _w164 + _w165 + _w269 + _w70 + (-_w162) + (-_w163) + (-_w166) + (-_w167))
    spool_main = xv_main
    jack_extension_main = d_main
    control_main = ca.fmin(xv_max, ca.fmax(_w132, _w293))
    control_raw_main = _w293
    measured_main = (_w284 + _w285 + _w286 + _w287 + _w288 + _w289 + _w290 + _w291 + (-(_w48*w_bv_main)) + (-(_w48*w_sv_main)) + (-(_w50*w_bd_main)) + (-(_w50*w_st_main)) + (-(w_st_main*z2_main)) + (-(w_sv_main*z2_main_dot)))
    stroke = _w280
    strut_force = _w281
    tyre_force = _w282
    tyre_deflection = _w283
    return ca.Function(
        'aircraft_pitch_active',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, pitch_acceleration, stroke_nose, strut_force_nose, tyre_force_nose, tyre_deflection_nose, wheel_acceleration_nose, actuator_force_nose, jack_flow_nose, jack_pressure_nose, spool_nose, jack_extension_nose, control_nose, control_raw_nose, measured_nose, stroke_main, strut_force_main, tyre_force_main, tyre_deflection_main, wheel_acceleration_main, actuator_force_main, jack_flow_main, jack_pressure_main, spool_main, jack_extension_main, control_main, control_raw_main, measured_main, stroke, strut_force, tyre_force, tyre_deflection],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'pitch_acceleration', 'stroke_nose', 'strut_force_nose', 'tyre_force_nose', 'tyre_deflection_nose', 'wheel_acceleration_nose', 'actuator_force_nose', 'jack_flow_nose', 'jack_pressure_nose', 'spool_nose', 'jack_extension_nose', 'control_nose', 'control_raw_nose', 'measured_nose', 'stroke_main', 'strut_force_main', 'tyre_force_main', 'tyre_deflection_main', 'wheel_acceleration_main', 'actuator_force_main', 'jack_flow_main', 'jack_pressure_main', 'spool_main', 'jack_extension_main', 'control_main', 'control_raw_main', 'measured_main', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 16)
    _u = ca.SX.sym('u', 6)
    _p = ca.SX.sym('p', 45)
    z1 = _x[0]
    theta = _x[1]
    z2_nose = _x[2]
    z2_main = _x[3]
    z1_dot = _x[4]
    theta_dot = _x[5]
    z2_nose_dot = _x[6]
    z2_main_dot = _x[7]
    xv_nose = _x[8]
    d_nose = _x[9]
    xv_main = _x[10]
    d_main = _x[11]
    xi_nose = _x[12]
    ef_nose = _x[13]
    xi_main = _x[14]
    ef_main = _x[15]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_main = _u[2]
    y_main_dot = _u[3]
    r_nose = _u[4]
    r_main = _u[5]
    m1 = _p[0]
    I_pitch = _p[1]
    m2_nose = _p[2]
    m2_main = _p[3]
    k1_nose = _p[4]
    c1_nose = _p[5]
    Ps = _p[6]
    Pr = _p[7]
    rho_oil = _p[8]
    Cd_v = _p[9]
    w_v_nose = _p[10]
    xv_max = _p[11]
    tau_v = _p[12]
    Aj_nose = _p[13]
    g = _p[14]
    dp_eps = _p[15]
    k2_nose = _p[16]
    c2_nose = _p[17]
    k1_main = _p[18]
    c1_main = _p[19]
    w_v_main = _p[20]
    Aj_main = _p[21]
    k2_main = _p[22]
    c2_main = _p[23]
    x_cg = _p[24]
    xg_nose = _p[25]
    ms_nose = _p[26]
    xg_main = _p[27]
    ms_main = _p[28]
    Kp_nose = _p[29]
    Ki_nose = _p[30]
    Kd_nose = _p[31]
    tau_f_nose = _p[32]
    w_bd_nose = _p[33]
    w_bv_nose = _p[34]
    w_st_nose = _p[35]
    w_sv_nose = _p[36]
    Kp_main = _p[37]
    Ki_main = _p[38]
    Kd_main = _p[39]
    tau_f_main = _p[40]
    w_bd_main = _p[41]
    w_bv_main = _p[42]
    w_st_main = _p[43]
    w_sv_main = _p[44]
    _w0 = (1.0/m1)
    _w1 = (1.0/Aj_nose)
    _w2 = (_w1*k1_nose)
    _w3 = ((1.0/2.0)*_w2)
    _w4 = ca.constpow(dp_eps, 2)
    _w5 = (-Ps)
    _w6 = (x_cg + (-xg_nose))
    _w7 = (-_w6)
    _w8 = (z1_dot + (_w7*theta_dot))
    _w9 = (_w8 + (-z2_nose_dot))
    _w10 = (-z1)
    _w11 = (_w7*theta)
    _w12 = (_w1*((k1_nose*(_w10 + d_nose + z2_nose + (-_w11))) + (-(_w9*c1_nose))))
    _w13 = (_w1*g*ms_nose)
    _w14 = (_w12 + _w13)
    _w15 = ((-_w14) + (-_w5))
    _w16 = ca.sqrt((_w4 + ca.constpow(_w15, 2)))
    _w17 = (_w15/(_w16))
    _w18 = (_w3 + (_w17*_w3))
    _w19 = ca.sqrt(2.0)
    _w20 = (1.0/rho_oil)
    _w21 = ca.sqrt(_w20)
    _w22 = (_w19*_w21*Cd_v)
    _w23 = (_w22*w_v_nose)
    _w24 = (_w23*c1_nose/(ca.constpow(Aj_nose, 2)))
    _w25 = (_w24*xv_nose)
    _w26 = (2.0*Ps)
    _w27 = (2.0*_w13)
    _w28 = (2.0*_w20*ca.constpow(Cd_v, 2))
    _w29 = (_w28*ca.constpow(c1_nose, 2)*ca.constpow(w_v_nose, 2)/(ca.constpow(Aj_nose, 4)))
    _w30 = (_w29*ca.constpow(xv_nose, 2))
    _w31 = (2.0*_w12)
    _w32 = ca.sqrt((_w26 + _w30 + (-_w27) + (-_w31) + (2.0*_w16)))
    _w33 = (_w25 + _w32)
    _w34 = (1.0/_w33)
    _w35 = (2.0*_w23)
    _w36 = (_w34*_w35)
    _w37 = (_w36*xv_nose)
    _w38 = (_w2 + (_w17*_w2))
    _w39 = (1.0/_w32)
    _w40 = ((1.0/2.0)*Ps)
    _w41 = ((1.0/2.0)*_w13)
    _w42 = ((1.0/2.0)*_w12)
    _w43 = (_w40 + ((1.0/2.0)*_w16) + (-_w41) + (-_w42))
    _w44 = (_w35*xv_nose)
    _w45 = (_w43*_w44/(ca.constpow(_w33, 2)))
    _w46 = (_w39*_w45)
    _w47 = (xv_nose >= 0.0)
    _w48 = (-Pr)
    _w49 = (_w14 + _w48)
    _w50 = ca.sqrt((_w4 + ca.constpow(_w49, 2)))
    _w51 = (_w49/(_w50))
    _w52 = (_w3 + (_w3*_w51))
    _w53 = ((-2.0)*Pr)
    _w54 = ca.sqrt((_w27 + _w30 + _w31 + _w53 + (2.0*_w50)))
    _w55 = (_w54 + (-_w25))
    _w56 = (1.0/_w55)
    _w57 = (_w2 + (_w2*_w51))
    _w58 = (1.0/_w54)
    _w59 = ((-1.0/2.0)*Pr)
    _w60 = (_w41 + _w42 + _w59 + ((1.0/2.0)*_w50))
    _w61 = (_w44*_w60/(ca.constpow(_w55, 2)))
    _w62 = (_w58*_w61)
    _w63 = ca.if_else(_w47, ((_w18*_w37) + (-(_w38*_w46))), ((_w57*_w62) + ((-2.0)*_w19*_w21*_w52*_w56*Cd_v*w_v_nose*xv_nose)))
    _w64 = (_w1*c1_nose)
    _w65 = (_w63*_w64)
    _w66 = (k1_nose + (-_w65))
    _w67 = (1.0/Aj_main)
    _w68 = (_w67*k1_main)
    _w69 = ((1.0/2.0)*_w68)
    _w70 = (x_cg + (-xg_main))
    _w71 = (-_w70)
    _w72 = (z1_dot + (_w71*theta_dot))
    _w73 = (_w72 + (-z2_main_dot))
    _w74 = (_w71*theta)
    _w75 = (_w67*((k1_main*(_w10 + d_main + z2_main + (-_w74))) + (-(_w73*c1_main))))
    _w76 = (_w67*g*ms_main)
    _w77 = (_w75 + _w76)
    _w78 = ((-_w5) + (-_w77))
    _w79 = ca.sqrt((_w4 + ca.constpow(_w78, 2)))
    _w80 = (_w78/(_w79))
    _w81 = (_w69 + (_w69*_w80))
    _w82 = (_w22*w_v_main)
    _w83 = (_w82*c1_main/(ca.constpow(Aj_main, 2)))
    _w84 = (_w83*xv_main)
    _w85 = (2.0*_w76)
    _w86 = (_w28*ca.constpow(c1_main, 2)*ca.constpow(w_v_main, 2)/(ca.constpow(Aj_main, 4)))
    _w87 = (_w86*ca.constpow(xv_main, 2))
    _w88 = (2.0*_w75)
    _w89 = ca.sqrt((_w26 + _w87 + (-_w85) + (-_w88) + (2.0*_w79)))
    _w90 = (_w84 + _w89)
    _w91 = (1.0/_w90)
    _w92 = (2.0*_w82)
    _w93 = (_w91*_w92)
    _w94 = (_w93*xv_main)
    _w95 = (_w68 + (_w68*_w80))
    _w96 = (1.0/_w89)
    _w97 = ((1.0/2.0)*_w76)
    _w98 = ((1.0/2.0)*_w75)
    _w99 = (_w40 + ((1.0/2.0)*_w79) + (-_w97) + (-_w98))
    _w100 = (_w92*xv_main)
    _w101 = (_w100*_w99/(ca.constpow(_w90, 2)))
    _w102 = (_w101*_w96)
    _w103 = (xv_main >= 0.0)
    _w104 = (_w48 + _w77)
    _w105 = ca.sqrt((_w4 + ca.constpow(_w104, 2)))
    _w106 = (_w104/(_w105))
    _w107 = (_w69 + (_w106*_w69))
    _w108 = ca.sqrt((_w53 + _w85 + _w87 + _w88 + (2.0*_w105)))
    _w109 = (_w108 + (-_w84))
    _w110 = (1.0/_w109)
    _w111 = (_w68 + (_w106*_w68))
    _w112 = (1.0/_w108)
    _w113 = (_w59 + _w97 + _w98 + ((1.0/2.0)*_w105))
    _w114 = (_w100*_w113/(ca.constpow(_w109, 2)))
    _w115 = (_w112*_w114)
    _w116 = ca.if_else(_w103, ((_w81*_w94) + (-(_w102*_w95))), ((_w111*_w115) + ((-2.0)*_w107*_w110*_w19*_w21*Cd_v*w_v_main*xv_main)))
    _w117 = (_w67*c1_main)
    _w118 = (_w116*_w117)
    _w119 = (k1_main + (-_w118))
    _w120 = (_w3*_w6)
    _w121 = (_w2*_w6)
    _w122 = (_w35*_w56)
    _w123 = (_w122*xv_nose)
    _w124 = ca.if_else(_w47, ((-(_w46*((-_w121) + (-(_w121*_w17))))) + (2.0*_w19*_w21*_w34*Cd_v*w_v_nose*xv_nose*((-_w120) + (-(_w120*_w17))))), ((_w123*(_w120 + (_w120*_w51))) + (-(_w62*(_w121 + (_w121*_w51))))))
    _w125 = (_w124*_w64)
    _w126 = ((k1_nose*x_cg) + (-(k1_nose*xg_nose)))
    _w127 = (_w125 + _w126)
    _w128 = (_w69*_w70)
    _w129 = (_w68*_w70)
    _w130 = (_w110*_w92)
    _w131 = (_w130*xv_main)
    _w132 = ca.if_else(_w103, ((-(_w102*((-_w129) + (-(_w129*_w80))))) + (2.0*_w19*_w21*_w91*Cd_v*w_v_main*xv_main*((-_w128) + (-(_w128*_w80))))), ((_w131*(_w128 + (_w106*_w128))) + (-(_w115*(_w129 + (_w106*_w129))))))
    _w133 = (_w117*_w132)
    _w134 = ((k1_main*x_cg) + (-(k1_main*xg_main)))
    _w135 = (_w133 + _w134)
    _w136 = ca.if_else(_w47, ((_w38*_w46) + ((-2.0)*_w18*_w19*_w21*_w34*Cd_v*w_v_nose*xv_nose)), ((_w123*_w52) + (-(_w57*_w62))))
    _w137 = (_w136*_w64)
    _w138 = (_w137 + k1_nose)
    _w139 = (_w0*_w138)
    _w140 = ca.if_else(_w103, ((_w102*_w95) + ((-2.0)*_w19*_w21*_w81*_w91*Cd_v*w_v_main*xv_main)), ((_w107*_w131) + (-(_w111*_w115))))
    _w141 = (_w117*_w140)
    _w142 = (_w141 + k1_main)
    _w143 = (_w0*_w142)
    _w144 = ((1.0/2.0)*_w64)
    _w145 = (_w144 + (_w144*_w17))
    _w146 = (_w64 + (_w17*_w64))
    _w147 = (_w144 + (_w144*_w51))
    _w148 = (_w64 + (_w51*_w64))
    _w149 = ca.if_else(_w47, ((_w145*_w37) + (-(_w146*_w46))), ((_w148*_w62) + ((-2.0)*_w147*_w19*_w21*_w56*Cd_v*w_v_nose*xv_nose)))
    _w150 = (_w149*_w64)
    _w151 = (c1_nose + (-_w150))
    _w152 = ((1.0/2.0)*_w117)
    _w153 = (_w152 + (_w152*_w80))
    _w154 = (_w117 + (_w117*_w80))
    _w155 = (_w152 + (_w106*_w152))
    _w156 = (_w117 + (_w106*_w117))
    _w157 = ca.if_else(_w103, ((_w153*_w94) + (-(_w102*_w154))), ((_w115*_w156) + ((-2.0)*_w110*_w155*_w19*_w21*Cd_v*w_v_main*xv_main)))
    _w158 = (_w117*_w157)
    _w159 = (c1_main + (-_w158))
    _w160 = (_w144*_w6)
    _w161 = (_w6*_w64)
    _w162 = ca.if_else(_w47, ((-(_w46*((-_w161) + (-(_w161*_w17))))) + (2.0*_w19*_w21*_w34*Cd_v*w_v_nose*xv_nose*((-_w160) + (-(_w160*_w17))))), ((_w123*(_w160 + (_w160*_w51))) + (-(_w62*(_w161 + (_w161*_w51))))))
    _w163 = (_w162*_w64)
    _w164 = ((c1_nose*x_cg) + (-(c1_nose*xg_nose)))
    _w165 = (_w163 + _w164)
    _w166 = (_w152*_w70)
    _w167 = (_w117*_w70)
    _w168 = ca.if_else(_w103, ((-(_w102*((-_w167) + (-(_w167*_w80))))) + (2.0*_w19*_w21*_w91*Cd_v*w_v_main*xv_main*((-_w166) + (-(_w166*_w80))))), ((_w131*(_w166 + (_w106*_w166))) + (-(_w115*(_w167 + (_w106*_w167))))))
    _w169 = (_w117*_w168)
    _w170 = ((c1_main*x_cg) + (-(c1_main*xg_main)))
    _w171 = (_w169 + _w170)
    _w172 = ca.if_else(_w47, ((_w146*_w46) + ((-2.0)*_w145*_w19*_w21*_w34*Cd_v*w_v_nose*xv_nose)), ((_w123*_w147) + (-(_w148*_w62))))
    _w173 = (_w172*_w64)
    _w174 = (_w173 + c1_nose)
    _w175 = ca.if_else(_w103, ((_w102*_w154) + ((-2.0)*_w153*_w19*_w21*_w91*Cd_v*w_v_main*xv_main)), ((_w131*_w155) + (-(_w115*_w156))))
    _w176 = (_w117*_w175)
    _w177 = (_w176 + c1_main)
    _w178 = (_w29*xv_nose)
    _w179 = ca.if_else(_w47, ((_w36*_w43) + (_w45*((-_w24) + (-(_w178*_w39))))), ((_w122*_w60) + (_w61*(_w24 + (-(_w178*_w58))))))
    _w180 = (_w179*_w64)
    _w181 = (_w86*xv_main)
    _w182 = ca.if_else(_w103, ((_w101*((-_w83) + (-(_w181*_w96)))) + (_w93*_w99)), ((_w113*_w130) + (_w114*(_w83 + (-(_w112*_w181))))))
    _w183 = (_w117*_w182)
    _w184 = (1.0/I_pitch)
    _w185 = ca.constpow(x_cg, 2)
    _w186 = ca.constpow(xg_main, 2)
    _w187 = ca.constpow(xg_nose, 2)
    _w188 = (_w184*((-_w126) + (-(_w137*x_cg)) + (_w1*_w136*c1_nose*xg_nose)))
    _w189 = (_w184*((-_w134) + (-(_w141*x_cg)) + (_w140*_w67*c1_main*xg_main)))
    _w190 = (1.0/m2_nose)
    _w191 = (1.0/m2_main)
    _w192 = ((-w_bd_nose) + (-w_st_nose))
    _w193 = (1.0/tau_f_nose)
    _w194 = (_w192*_w193)
    _w195 = (1.0/tau_v)
    _w196 = (-xv_max)
    _w197 = (_w11 + z1)
    _w198 = ((-r_nose) + (_w197*w_bd_nose) + (_w8*w_bv_nose) + (_w9*w_sv_nose) + (w_st_nose*(_w197 + (-z2_nose))))
    _w199 = (-_w198)
    _w200 = (_w193*Kd_nose)
    _w201 = ((_w199*Kp_nose) + (_w200*((-_w198) + (-ef_nose))) + (Ki_nose*xi_nose))
    _w202 = (_w195*ca.if_else((_w201 + xv_max) > 0, 1.0, ca.if_else((_w201 + xv_max) < 0, 0.0, (1.0/2.0)))*ca.if_else((xv_max + (-ca.fmax(_w196, _w201))) > 0, 1.0, ca.if_else((xv_max + (-ca.fmax(_w196, _w201))) < 0, 0.0, (1.0/2.0))))
    _w203 = ((-(_w7*w_bd_nose)) + (-(_w7*w_st_nose)))
    _w204 = (_w193*_w203)
    _w205 = (_w193*w_st_nose)
    _w206 = ((-w_bv_nose) + (-w_sv_nose))
    _w207 = (_w193*_w206)
    _w208 = ((-(_w7*w_bv_nose)) + (-(_w7*w_sv_nose)))
    _w209 = (_w193*_w208)
    _w210 = (_w193*w_sv_nose)
    _w211 = (-_w195)
    _w212 = (_w1*_w136)
    _w213 = ((-w_bd_main) + (-w_st_main))
    _w214 = (1.0/tau_f_main)
    _w215 = (_w213*_w214)
    _w216 = (_w74 + z1)
    _w217 = ((-r_main) + (_w216*w_bd_main) + (_w72*w_bv_main) + (_w73*w_sv_main) + (w_st_main*(_w216 + (-z2_main))))
    _w218 = (-_w217)
    _w219 = (_w214*Kd_main)
    _w220 = ((_w218*Kp_main) + (_w219*((-_w217) + (-ef_main))) + (Ki_main*xi_main))
    _w221 = (_w195*ca.if_else((_w220 + xv_max) > 0, 1.0, ca.if_else((_w220 + xv_max) < 0, 0.0, (1.0/2.0)))*ca.if_else((xv_max + (-ca.fmax(_w196, _w220))) > 0, 1.0, ca.if_else((xv_max + (-ca.fmax(_w196, _w220))) < 0, 0.0, (1.0/2.0))))
    _w222 = ((-(_w71*w_bd_main)) + (-(_w71*w_st_main)))
    _w223 = (_w214*_w222)
    _w224 = (_w214*w_st_main)
    _w225 = ((-w_bv_main) + (-w_sv_main))
    _w226 = (_w214*_w225)
    _w227 = ((-(_w71*w_bv_main)) + (-(_w71*w_sv_main)))
    _w228 = (_w214*_w227)
    _w229 = (_w214*w_sv_main)
    _w230 = (_w140*_w67)
    _w231 = (_w199*Ki_nose)
    _w232 = (_w231 > 0.0)
    _w233 = (_w231 < 0.0)
    _w234 = (xv_max <= _w201)
    _w235 = (xv_max <= (-_w201))
    _w236 = ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w232, _w233), ca.logic_or(_w232, _w235)), ca.logic_or(_w233, _w234)), ca.logic_or(_w234, _w235))
    _w237 = (_w218*Ki_main)
    _w238 = (_w237 > 0.0)
    _w239 = (_w237 < 0.0)
    _w240 = (xv_max <= _w220)
    _w241 = (xv_max <= (-_w220))
    _w242 = ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w238, _w239), ca.logic_or(_w238, _w241)), ca.logic_or(_w239, _w240)), ca.logic_or(_w240, _w241))
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w0*((-_w119) + (-_w66))), (_w0*(_w127 + _w135)), _w139, _w143, (_w0*((-_w151) + (-_w159))), (_w0*(_w165 + _w171)), (_w0*_w174), (_w0*_w177), (_w0*_w180), _w139, (_w0*_w183), _w143, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w184*(_w126 + _w134 + (_w118*xg_main) + (_w65*xg_nose) + (-(_w118*x_cg)) + (-(_w65*x_cg)))), (_w184*((-(_w125*x_cg)) + (-(_w133*x_cg)) + (-(_w185*k1_main)) + (-(_w185*k1_nose)) + (-(_w186*k1_main)) + (-(_w187*k1_nose)) + (2.0*k1_main*x_cg*xg_main) + (2.0*k1_nose*x_cg*xg_nose) + (_w1*_w124*c1_nose*xg_nose) + (_w132*_w67*c1_main*xg_main))), _w188, _w189, (_w184*(_w164 + _w170 + (_w150*xg_nose) + (_w158*xg_main) + (-(_w150*x_cg)) + (-(_w158*x_cg)))), (_w184*((-(_w163*x_cg)) + (-(_w169*x_cg)) + (-(_w185*c1_main)) + (-(_w185*c1_nose)) + (-(_w186*c1_main)) + (-(_w187*c1_nose)) + (2.0*c1_main*x_cg*xg_main) + (2.0*c1_nose*x_cg*xg_nose) + (_w1*_w162*c1_nose*xg_nose) + (_w168*_w67*c1_main*xg_main))), (_w184*((-_w164) + (-(_w173*x_cg)) + (_w1*_w172*c1_nose*xg_nose))), (_w184*((-_w170) + (-(_w176*x_cg)) + (_w175*_w67*c1_main*xg_main))), (_w184*((-(_w180*x_cg)) + (_w1*_w179*c1_nose*xg_nose))), _w188, (_w184*((-(_w183*x_cg)) + (_w182*_w67*c1_main*xg_main))), _w189, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w190*_w66), (-(_w127*_w190)), (_w190*((-_w138) + (-k2_nose))), 0.0, (_w151*_w190), (-(_w165*_w190)), (_w190*((-_w174) + (-c2_nose))), 0.0, (-(_w180*_w190)), (-(_w138*_w190)), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w119*_w191), (-(_w135*_w191)), 0.0, (_w191*((-_w142) + (-k2_main))), (_w159*_w191), (-(_w171*_w191)), 0.0, (_w191*((-_w177) + (-c2_main))), 0.0, 0.0, (-(_w183*_w191)), (-(_w142*_w191)), 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w202*((_w192*Kp_nose) + (_w194*Kd_nose))), (_w202*((_w203*Kp_nose) + (_w204*Kd_nose))), (_w202*((_w205*Kd_nose) + (Kp_nose*w_st_nose))), 0.0, (_w202*((_w206*Kp_nose) + (_w207*Kd_nose))), (_w202*((_w208*Kp_nose) + (_w209*Kd_nose))), (_w202*((_w210*Kd_nose) + (Kp_nose*w_sv_nose))), 0.0, _w211, 0.0, 0.0, 0.0, (_w202*Ki_nose), (-(_w200*_w202)), 0.0, 0.0),
        ca.horzcat((_w1*_w63), (_w1*_w124), _w212, 0.0, (_w1*_w149), (_w1*_w162), (_w1*_w172), 0.0, (_w1*_w179), _w212, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w221*((_w213*Kp_main) + (_w215*Kd_main))), (_w221*((_w222*Kp_main) + (_w223*Kd_main))), 0.0, (_w221*((_w224*Kd_main) + (Kp_main*w_st_main))), (_w221*((_w225*Kp_main) + (_w226*Kd_main))), (_w221*((_w227*Kp_main) + (_w228*Kd_main))), 0.0, (_w221*((_w229*Kd_main) + (Kp_main*w_sv_main))), 0.0, 0.0, _w211, 0.0, 0.0, 0.0, (_w221*Ki_main), (-(_w219*_w221))),
        ca.horzcat((_w116*_w67), (_w132*_w67), 0.0, _w230, (_w157*_w67), (_w168*_w67), 0.0, (_w175*_w67), 0.0, 0.0, (_w182*_w67), _w230, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(ca.if_else(_w236, 0.0, _w192), ca.if_else(_w236, 0.0, _w203), ca.if_else(_w236, 0.0, w_st_nose), 0.0, ca.if_else(_w236, 0.0, _w206), ca.if_else(_w236, 0.0, _w208), ca.if_else(_w236, 0.0, w_sv_nose), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(_w194, _w204, _w205, 0.0, _w207, _w209, _w210, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, (-_w193), 0.0, 0.0),
        ca.horzcat(ca.if_else(_w242, 0.0, _w213), ca.if_else(_w242, 0.0, _w222), 0.0, ca.if_else(_w242, 0.0, w_st_main), ca.if_else(_w242, 0.0, _w225), ca.if_else(_w242, 0.0, _w227), 0.0, ca.if_else(_w242, 0.0, w_sv_main), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(_w215, _w223, 0.0, _w224, _w226, _w228, 0.0, _w229, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, (-_w214)))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((_w190*k2_nose), (_w190*c2_nose), 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, (_w191*k2_main), (_w191*c2_main), 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, (_w202*(_w200 + Kp_nose)), 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, (_w221*(_w219 + Kp_main))),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, ca.if_else(_w236, 0.0, 1.0), 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, _w193, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, ca.if_else(_w242, 0.0, 1.0)),
        ca.horzcat(0.0, 0.0, 0.0, 0.0, 0.0, _w214))
    return ca.Function(
        'aircraft_pitch_active_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 16)
    _u = ca.SX.sym('u', 6)
    _p = ca.SX.sym('p', 45)
    z1 = _x[0]
    theta = _x[1]
    z2_nose = _x[2]
    z2_main = _x[3]
    z1_dot = _x[4]
    theta_dot = _x[5]
    z2_nose_dot = _x[6]
    z2_main_dot = _x[7]
    xv_nose = _x[8]
    d_nose = _x[9]
    xv_main = _x[10]
    d_main = _x[11]
    xi_nose = _x[12]
    ef_nose = _x[13]
    xi_main = _x[14]
    ef_main = _x[15]
    y_nose = _u[0]
    y_nose_dot = _u[1]
    y_main = _u[2]
    y_main_dot = _u[3]
    r_nose = _u[4]
    r_main = _u[5]
    m1 = _p[0]
    I_pitch = _p[1]
    m2_nose = _p[2]
    m2_main = _p[3]
    k1_nose = _p[4]
    c1_nose = _p[5]
    Ps = _p[6]
    Pr = _p[7]
    rho_oil = _p[8]
    Cd_v = _p[9]
    w_v_nose = _p[10]
    xv_max = _p[11]
    tau_v = _p[12]
    Aj_nose = _p[13]
    g = _p[14]
    dp_eps = _p[15]
    k2_nose = _p[16]
    c2_nose = _p[17]
    k1_main = _p[18]
    c1_main = _p[19]
    w_v_main = _p[20]
    Aj_main = _p[21]
    k2_main = _p[22]
    c2_main = _p[23]
    x_cg = _p[24]
    xg_nose = _p[25]
    ms_nose = _p[26]
    xg_main = _p[27]
    ms_main = _p[28]
    Kp_nose = _p[29]
    Ki_nose = _p[30]
    Kd_nose = _p[31]
    tau_f_nose = _p[32]
    w_bd_nose = _p[33]
    w_bv_nose = _p[34]
    w_st_nose = _p[35]
    w_sv_nose = _p[36]
    Kp_main = _p[37]
    Ki_main = _p[38]
    Kd_main = _p[39]
    tau_f_main = _p[40]
    w_bd_main = _p[41]
    w_bv_main = _p[42]
    w_st_main = _p[43]
    w_sv_main = _p[44]
    _w0 = (c1_nose*x_cg)
    _w1 = (c1_nose*xg_nose)
    _w2 = (_w0 + (-_w1))
    _w3 = (c1_main*x_cg)
    _w4 = (c1_main*xg_main)
    _w5 = (_w3 + (-_w4))
    _w6 = ((-_w2) + (-_w5))
    _w7 = (-c1_nose)
    _w8 = (-c1_main)
    _w9 = ca.constpow(x_cg, 2)
    _w10 = ca.constpow(xg_main, 2)
    _w11 = ca.constpow(xg_nose, 2)
    _w12 = (2.0*x_cg)
    _w13 = (k1_nose*x_cg)
    _w14 = (k1_nose*xg_nose)
    _w15 = (_w13 + (-_w14))
    _w16 = (k1_main*x_cg)
    _w17 = (k1_main*xg_main)
    _w18 = (_w16 + (-_w17))
    _w19 = ((-_w15) + (-_w18))
    _w20 = (-k1_nose)
    _w21 = (-k1_main)
    _w22 = (d_main*k1_main)
    _w23 = (d_nose*k1_nose)
    _w24 = (1.0/Aj_main)
    _w25 = (1.0/rho_oil)
    _w26 = (Cd_v*ca.sqrt(2.0)*ca.sqrt(_w25))
    _w27 = (_w26*w_v_main*xv_main)
    _w28 = (_w27*c1_main/(ca.constpow(Aj_main, 2)))
    _w29 = (2.0*Ps)
    _w30 = (_w24*g*ms_main)
    _w31 = (2.0*_w30)
    _w32 = (2.0*_w25*ca.constpow(Cd_v, 2))
    _w33 = (_w32*ca.constpow(c1_main, 2)*ca.constpow(w_v_main, 2)*ca.constpow(xv_main, 2)/(ca.constpow(Aj_main, 4)))
    _w34 = (xg_main + (-x_cg))
    _w35 = (-z1)
    _w36 = (_w24*((c1_main*(z2_main_dot + (-z1_dot) + (-(_w34*theta_dot)))) + (k1_main*(_w35 + d_main + z2_main + (-(_w34*theta))))))
    _w37 = (2.0*_w36)
    _w38 = ca.constpow(dp_eps, 2)
    _w39 = (-Ps)
    _w40 = (_w30 + _w36)
    _w41 = ca.sqrt((_w38 + ca.constpow(((-_w39) + (-_w40)), 2)))
    _w42 = ((1.0/2.0)*Ps)
    _w43 = ((1.0/2.0)*_w30)
    _w44 = ((1.0/2.0)*_w36)
    _w45 = (2.0*_w27)
    _w46 = ((-2.0)*Pr)
    _w47 = (-Pr)
    _w48 = ca.sqrt((_w38 + ca.constpow((_w40 + _w47), 2)))
    _w49 = ((-1.0/2.0)*Pr)
    _w50 = ca.if_else((xv_main >= 0.0), (_w45*(_w42 + ((1.0/2.0)*_w41) + (-_w43) + (-_w44))/((_w28 + ca.sqrt((_w29 + _w33 + (-_w31) + (-_w37) + (2.0*_w41)))))), (_w45*(_w43 + _w44 + _w49 + ((1.0/2.0)*_w48))/((ca.sqrt((_w31 + _w33 + _w37 + _w46 + (2.0*_w48))) + (-_w28)))))
    _w51 = (_w24*_w50)
    _w52 = (_w51*c1_main)
    _w53 = (1.0/Aj_nose)
    _w54 = (_w26*w_v_nose*xv_nose)
    _w55 = (_w54*c1_nose/(ca.constpow(Aj_nose, 2)))
    _w56 = (_w53*g*ms_nose)
    _w57 = (2.0*_w56)
    _w58 = (_w32*ca.constpow(c1_nose, 2)*ca.constpow(w_v_nose, 2)*ca.constpow(xv_nose, 2)/(ca.constpow(Aj_nose, 4)))
    _w59 = (xg_nose + (-x_cg))
    _w60 = (_w53*((c1_nose*(z2_nose_dot + (-z1_dot) + (-(_w59*theta_dot)))) + (k1_nose*(_w35 + d_nose + z2_nose + (-(_w59*theta))))))
    _w61 = (2.0*_w60)
    _w62 = (_w56 + _w60)
    _w63 = ca.sqrt((_w38 + ca.constpow(((-_w39) + (-_w62)), 2)))
    _w64 = ((1.0/2.0)*_w56)
    _w65 = ((1.0/2.0)*_w60)
    _w66 = (2.0*_w54)
    _w67 = ca.sqrt((_w38 + ca.constpow((_w47 + _w62), 2)))
    _w68 = ca.if_else((xv_nose >= 0.0), (_w66*(_w42 + ((1.0/2.0)*_w63) + (-_w64) + (-_w65))/((_w55 + ca.sqrt((_w29 + _w58 + (-_w57) + (-_w61) + (2.0*_w63)))))), (_w66*(_w49 + _w64 + _w65 + ((1.0/2.0)*_w67))/((ca.sqrt((_w46 + _w57 + _w58 + _w61 + (2.0*_w67))) + (-_w55)))))
    _w69 = (_w53*_w68)
    _w70 = (_w69*c1_nose)
    M = ca.vertcat(
        ca.horzcat(m1, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, I_pitch, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, m2_nose, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, m2_main))
    C = ca.vertcat(
        ca.horzcat((c1_main + c1_nose), _w6, _w7, _w8),
        ca.horzcat(_w6, ((_w10*c1_main) + (_w11*c1_nose) + (_w9*c1_main) + (_w9*c1_nose) + (-(_w1*_w12)) + (-(_w12*_w4))), _w2, _w5),
        ca.horzcat(_w7, _w2, (c1_nose + c2_nose), 0.0),
        ca.horzcat(_w8, _w5, 0.0, (c1_main + c2_main)))
    K = ca.vertcat(
        ca.horzcat((k1_main + k1_nose), _w19, _w20, _w21),
        ca.horzcat(_w19, ((_w10*k1_main) + (_w11*k1_nose) + (_w9*k1_main) + (_w9*k1_nose) + (-(_w12*_w14)) + (-(_w12*_w17))), _w15, _w18),
        ca.horzcat(_w20, _w15, (k1_nose + k2_nose), 0.0),
        ca.horzcat(_w21, _w18, 0.0, (k1_main + k2_main)))
    F = ca.vertcat(
        (_w22 + _w23 + _w52 + _w70),
        ((-(_w0*_w69)) + (-(_w13*d_nose)) + (-(_w16*d_main)) + (-(_w3*_w51)) + (d_main*k1_main*xg_main) + (d_nose*k1_nose*xg_nose) + (_w24*_w50*c1_main*xg_main) + (_w53*_w68*c1_nose*xg_nose)),
        ((-_w23) + (-_w70) + (c2_nose*y_nose_dot) + (k2_nose*y_nose)),
        ((-_w22) + (-_w52) + (c2_main*y_main_dot) + (k2_main*y_main)))
    return ca.Function(
        'aircraft_pitch_active_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
