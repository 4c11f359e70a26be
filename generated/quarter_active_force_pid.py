# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_active_force_pid
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Linear quarter aircraft with a parallel force actuator and PID control.

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['quarter_active_force_pid']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (7):
    0   z1               [m]  sprung mass: vertical displacement
    1   z2               [m]  unsprung mass: vertical displacement
    2   z1_dot           [m/s]  rate of z1
    3   z2_dot           [m/s]  rate of z2
    4   Fa               [N]  actuator force
    5   xi               [ym*s]  PID integral of the error
    6   ef               [ym]  PID filtered error (derivative filter state)

Inputs u (3):
    0   y                [m]  runway elevation under the tyre
    1   y_dot            [m/s]  runway elevation rate under the tyre
    2   r                [ym]  PID reference r for the measured signal

Parameters p (27 scalars):
    0   m1               [kg]  sprung mass (aircraft body share)
    1   m2               [kg]  unsprung mass (wheel, axle, lower strut)
    2   k1               [N/m]  strut stiffness
    3   c1               [N*s/m]  strut damping
    4   k2               [N/m]  tyre stiffness
    5   c2               [N*s/m]  tyre damping
    6   tau_a            [s]  force actuator lag time constant
    7   Fa_max           [N]  force actuator saturation limit
    8   Kp               [u/ym]  PID proportional gain (command unit per measured-signal unit)
    9   Ki               [u/(ym*s)]  PID integral gain
    10  Kd               [u*s/ym]  PID derivative gain
    11  tau_f            [s]  PID derivative filter time constant
    12  w_bd             [-]  feedback selection weight: body displacement z1
    13  w_bv             [-]  feedback selection weight: body velocity z1'
    14  w_st             [-]  feedback selection weight: stroke z1 - z2
    15  w_sv             [-]  feedback selection weight: stroke velocity z1' - z2'
    16  w_ba             [-]  feedback selection weight: body acceleration z1''
    17  Ks_ba            [u/(m/s^2)]  static feedback gain on the body acceleration
    18  Ks_bv            [u/(m/s)]  static feedback gain on the body velocity
    19  Ks_bd            [u/(m)]  static feedback gain on the body displacement
    20  Ks_st            [u/(m)]  static feedback gain on the stroke
    21  Ks_sv            [u/(m/s)]  static feedback gain on the stroke velocity
    22  sn_ba            [m/s^1.5]  noise density of the body acceleration sensor (one-sided, amplitude)
    23  sn_bv            [m/s^0.5]  noise density of the body velocity sensor (one-sided, amplitude)
    24  sn_bd            [m*s^0.5]  noise density of the body displacement sensor (one-sided, amplitude)
    25  sn_st            [m*s^0.5]  noise density of the stroke sensor (one-sided, amplitude)
    26  sn_sv            [m/s^0.5]  noise density of the stroke velocity sensor (one-sided, amplitude)

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  sprung-mass acceleration z1''
    1   wheel_acceleration [m/s^2]  unsprung-mass acceleration z2''
    2   stroke           [m]  gear travel z1 - z2
    3   strut_force      [N]  strut force on the body, compression positive
    4   tyre_force       [N]  dynamic tyre load k2 (y - z2) + c2 (y' - z2')
    5   tyre_deflection  [m]  tyre deflection y - z2
    6   actuator_force   [N]  delivered actuator force Fa
    7   control          [u]  PID command after saturation
    8   control_raw      [u]  PID command before saturation
    9   measured         [ym]  measured (fed-back) signal ym
    10  body_velocity    [m/s]  sprung-mass velocity z1' (a sensor signal)
    11  body_displacement [m]  sprung-mass displacement z1 (a sensor signal)
    12  stroke_velocity  [m/s]  gear travel rate z1' - z2' (a sensor signal)

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_active_force_pid'
TITLE = 'Linear quarter aircraft with a parallel force actuator and PID control'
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
    ('xi', 'ym*s', 'PID integral of the error'),
    ('ef', 'ym', 'PID filtered error (derivative filter state)'),
)
INPUTS = (
    ('y', 'm', 'runway elevation under the tyre'),
    ('y_dot', 'm/s', 'runway elevation rate under the tyre'),
    ('r', 'ym', 'PID reference r for the measured signal'),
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
    ('Kp', 'u/ym', 'PID proportional gain (command unit per measured-signal unit)'),
    ('Ki', 'u/(ym*s)', 'PID integral gain'),
    ('Kd', 'u*s/ym', 'PID derivative gain'),
    ('tau_f', 's', 'PID derivative filter time constant'),
    ('w_bd', '-', 'feedback selection weight: body displacement z1'),
    ('w_bv', '-', "feedback selection weight: body velocity z1'"),
    ('w_st', '-', 'feedback selection weight: stroke z1 - z2'),
    ('w_sv', '-', "feedback selection weight: stroke velocity z1' - z2'"),
    ('w_ba', '-', "feedback selection weight: body acceleration z1''"),
    ('Ks_ba', 'u/(m/s^2)', 'static feedback gain on the body acceleration'),
    ('Ks_bv', 'u/(m/s)', 'static feedback gain on the body velocity'),
    ('Ks_bd', 'u/(m)', 'static feedback gain on the body displacement'),
    ('Ks_st', 'u/(m)', 'static feedback gain on the stroke'),
    ('Ks_sv', 'u/(m/s)', 'static feedback gain on the stroke velocity'),
    ('sn_ba', 'm/s^1.5', 'noise density of the body acceleration sensor (one-sided, amplitude)'),
    ('sn_bv', 'm/s^0.5', 'noise density of the body velocity sensor (one-sided, amplitude)'),
    ('sn_bd', 'm*s^0.5', 'noise density of the body displacement sensor (one-sided, amplitude)'),
    ('sn_st', 'm*s^0.5', 'noise density of the stroke sensor (one-sided, amplitude)'),
    ('sn_sv', 'm/s^0.5', 'noise density of the stroke velocity sensor (one-sided, amplitude)'),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "sprung-mass acceleration z1''"),
    ('wheel_acceleration', 'm/s^2', "unsprung-mass acceleration z2''"),
    ('stroke', 'm', 'gear travel z1 - z2'),
    ('strut_force', 'N', 'strut force on the body, compression positive'),
    ('tyre_force', 'N', "dynamic tyre load k2 (y - z2) + c2 (y' - z2')"),
    ('tyre_deflection', 'm', 'tyre deflection y - z2'),
    ('actuator_force', 'N', 'delivered actuator force Fa'),
    ('control', 'u', 'PID command after saturation'),
    ('control_raw', 'u', 'PID command before saturation'),
    ('measured', 'ym', 'measured (fed-back) signal ym'),
    ('body_velocity', 'm/s', "sprung-mass velocity z1' (a sensor signal)"),
    ('body_displacement', 'm', 'sprung-mass displacement z1 (a sensor signal)'),
    ('stroke_velocity', 'm/s', "gear travel rate z1' - z2' (a sensor signal)"),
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
    'Kp': (0.0, 'finite', 'assumed: 0 = passive gear; tuned by ziegler_nichols / optimise_pid'),
    'Ki': (0.0, 'finite', 'assumed: 0 = passive gear'),
    'Kd': (0.0, 'finite', 'assumed: 0 = passive gear'),
    'tau_f': (0.002, '> 0', 'assumed: derivative filter 10x faster than the spool'),
    'w_bd': (1.0, 'finite', 'assumed: the default feedback is the body displacement'),
    'w_bv': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_st': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_sv': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_ba': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'Ks_ba': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_bv': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_bd': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_st': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_sv': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'sn_ba': (0.001, '> 0', 'assumed: sensor noise floor for the LQG bound: 100 ug/sqrt(Hz), an industrial MEMS accelerometer'),
    'sn_bv': (0.0001, '> 0', "assumed: sensor noise floor for the LQG bound: an inertial unit's integrated velocity"),
    'sn_bd': (0.0001, '> 0', "assumed: sensor noise floor for the LQG bound: an inertial unit's integrated height"),
    'sn_st': (1e-05, '> 0', 'assumed: sensor noise floor for the LQG bound: a stroke LVDT (10 um/sqrt(Hz))'),
    'sn_sv': (0.0001, '> 0', 'assumed: sensor noise floor for the LQG bound: the differentiated stroke LVDT'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('active_force_pid',)
KIND = 'quarter'
TRAITS = ('pid',)
EXTRA = {'actuator': 'force', 'command_unit': 'N', 'limit': 'Fa_max', 'limits': {'stroke_m': 0.4, 'parameters': {'m1': (100.0, 200000.0, "a light aircraft's main-gear share (about a third of 300 kg) up to the heaviest transport-aircraft gear (A380 body gear: 575 t x 0.95 x 6/20 wheels = 1.6e5 kg)")}}, 'sensors': ({'name': 'body_acceleration', 'output': 'body_acceleration', 'noise': 'sn_ba', 'unit': 'm/s^2', 'weight': 'w_ba', 'gain': 'Ks_ba'}, {'name': 'body_velocity', 'output': 'body_velocity', 'noise': 'sn_bv', 'unit': 'm/s', 'weight': 'w_bv', 'gain': 'Ks_bv'}, {'name': 'body_displacement', 'output': 'body_displacement', 'noise': 'sn_bd', 'unit': 'm', 'weight': 'w_bd', 'gain': 'Ks_bd'}, {'name': 'stroke', 'output': 'stroke', 'noise': 'sn_st', 'unit': 'm', 'weight': 'w_st', 'gain': 'Ks_st'}, {'name': 'stroke_velocity', 'output': 'stroke_velocity', 'noise': 'sn_sv', 'unit': 'm/s', 'weight': 'w_sv', 'gain': 'Ks_sv'})}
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
    'A': '\\left[\\begin{matrix}0 & 0 & 1 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 1 & 0 & 0 & 0\\\\- \\frac{k_{1}}{m_{1}} & \\frac{k_{1}}{m_{1}} & - \\frac{c_{1}}{m_{1}} & \\frac{c_{1}}{m_{1}} & \\frac{1}{m_{1}} & 0 & 0\\\\\\frac{k_{1}}{m_{2}} & \\frac{- k_{1} - k_{2}}{m_{2}} & \\frac{c_{1}}{m_{2}} & \\frac{- c_{1} - c_{2}}{m_{2}} & - \\frac{1}{m_{2}} & 0 & 0\\\\\\frac{\\left(\\frac{Kd \\left(\\frac{k_{1} w_{ba}}{m_{1}} - w_{bd} - w_{st}\\right)}{\\tau_{f}} + Kp \\left(\\frac{k_{1} w_{ba}}{m_{1}} - w_{bd} - w_{st}\\right) + \\frac{Ks_{ba} k_{1}}{m_{1}} - Ks_{bd} - Ks_{st}\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{a}} & \\frac{\\left(\\frac{Kd \\left(- \\frac{k_{1} w_{ba}}{m_{1}} + w_{st}\\right)}{\\tau_{f}} + Kp \\left(- \\frac{k_{1} w_{ba}}{m_{1}} + w_{st}\\right) - \\frac{Ks_{ba} k_{1}}{m_{1}} + Ks_{st}\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{a}} & \\frac{\\left(\\frac{Kd \\left(\\frac{c_{1} w_{ba}}{m_{1}} - w_{bv} - w_{sv}\\right)}{\\tau_{f}} + Kp \\left(\\frac{c_{1} w_{ba}}{m_{1}} - w_{bv} - w_{sv}\\right) + \\frac{Ks_{ba} c_{1}}{m_{1}} - Ks_{bv} - Ks_{sv}\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{a}} & \\frac{\\left(\\frac{Kd \\left(- \\frac{c_{1} w_{ba}}{m_{1}} + w_{sv}\\right)}{\\tau_{f}} + Kp \\left(- \\frac{c_{1} w_{ba}}{m_{1}} + w_{sv}\\right) - \\frac{Ks_{ba} c_{1}}{m_{1}} + Ks_{sv}\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{a}} & \\frac{\\left(- \\frac{Kd w_{ba}}{m_{1} \\tau_{f}} - \\frac{Kp w_{ba}}{m_{1}} - \\frac{Ks_{ba}}{m_{1}}\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) - 1}{\\tau_{a}} & \\frac{Ki \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{a}} & - \\frac{Kd \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{a} \\tau_{f}}\\\\\\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0\\right) \\wedge \\left(Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0 \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\wedge \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\\\\\frac{k_{1} w_{ba}}{m_{1}} - w_{bd} - w_{st} & \\text{otherwise} \\end{cases} & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0\\right) \\wedge \\left(Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0 \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\wedge \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\\\- \\frac{k_{1} w_{ba}}{m_{1}} + w_{st} & \\text{otherwise} \\end{cases} & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0\\right) \\wedge \\left(Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0 \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\wedge \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\\\\\frac{c_{1} w_{ba}}{m_{1}} - w_{bv} - w_{sv} & \\text{otherwise} \\end{cases} & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0\\right) \\wedge \\left(Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0 \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\wedge \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\\\- \\frac{c_{1} w_{ba}}{m_{1}} + w_{sv} & \\text{otherwise} \\end{cases} & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0\\right) \\wedge \\left(Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0 \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\wedge \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\\\- \\frac{w_{ba}}{m_{1}} & \\text{otherwise} \\end{cases} & 0 & 0\\\\\\frac{\\frac{k_{1} w_{ba}}{m_{1}} - w_{bd} - w_{st}}{\\tau_{f}} & \\frac{- \\frac{k_{1} w_{ba}}{m_{1}} + w_{st}}{\\tau_{f}} & \\frac{\\frac{c_{1} w_{ba}}{m_{1}} - w_{bv} - w_{sv}}{\\tau_{f}} & \\frac{- \\frac{c_{1} w_{ba}}{m_{1}} + w_{sv}}{\\tau_{f}} & - \\frac{w_{ba}}{m_{1} \\tau_{f}} & 0 & - \\frac{1}{\\tau_{f}}\\end{matrix}\\right]',
    'B': '\\left[\\begin{matrix}0 & 0 & 0\\\\0 & 0 & 0\\\\0 & 0 & 0\\\\\\frac{k_{2}}{m_{2}} & \\frac{c_{2}}{m_{2}} & 0\\\\0 & 0 & \\frac{\\left(\\frac{Kd}{\\tau_{f}} + Kp\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{a}}\\\\0 & 0 & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) + \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} + Ks_{bd} z_{1} + Ks_{bv} \\dot{z_{1}} + Ks_{st} \\left(z_{1} - z_{2}\\right) + Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0\\right) \\wedge \\left(Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) > 0 \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\wedge \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) - \\frac{Ks_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}} - Ks_{bd} z_{1} - Ks_{bv} \\dot{z_{1}} - Ks_{st} \\left(z_{1} - z_{2}\\right) - Ks_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) \\vee Ki \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) - \\frac{w_{ba} \\left(Fa - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} - k_{1} z_{1} + k_{1} z_{2}\\right)}{m_{1}}\\right) < 0\\right) \\\\1 & \\text{otherwise} \\end{cases}\\\\0 & 0 & \\frac{1}{\\tau_{f}}\\end{matrix}\\right]',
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
    _x = ca.SX.sym('x', 7)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 27)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    Fa = _x[4]
    xi = _x[5]
    ef = _x[6]
    y = _u[0]
    y_dot = _u[1]
    r = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    tau_a = _p[6]
    Fa_max = _p[7]
    Kp = _p[8]
    Ki = _p[9]
    Kd = _p[10]
    tau_f = _p[11]
    w_bd = _p[12]
    w_bv = _p[13]
    w_st = _p[14]
    w_sv = _p[15]
    w_ba = _p[16]
    Ks_ba = _p[17]
    Ks_bv = _p[18]
    Ks_bd = _p[19]
    Ks_st = _p[20]
    Ks_sv = _p[21]
    sn_ba = _p[22]
    sn_bv = _p[23]
    sn_bd = _p[24]
    sn_st = _p[25]
    sn_sv = _p[26]
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (c1*z2_dot)
    _w2 = (k1*z2)
    _w3 = (c1*z1_dot)
    _w4 = (k1*z1)
    _w5 = (_w1 + _w2 + Fa + (-_w3) + (-_w4))
    _w6 = (_w0*_w5)
    _w7 = (1.0/m2)
    _w8 = (c2*z2_dot)
    _w9 = (k2*z2)
    _w10 = (-Fa_max)
    _w11 = (-z2)
    _w12 = (_w11 + z1)
    _w13 = (z1_dot + (-z2_dot))
    _w14 = (w_bd*z1)
    _w15 = (w_bv*z1_dot)
    _w16 = (_w14 + _w15)
    _w17 = (_w16 + (-r) + (_w12*w_st) + (_w13*w_sv) + (_w6*w_ba))
    _w18 = (-_w17)
    _w19 = (1.0/tau_f)
    _w20 = ((-_w17) + (-ef))
    _w21 = ((Ks_bd*z1) + (Ks_bv*z1_dot) + (-(Ki*xi)))
    _w22 = (_w21 + (_w12*Ks_st) + (_w13*Ks_sv) + (_w6*Ks_ba) + (-(_w18*Kp)) + (-(_w19*_w20*Kd)))
    _w23 = (-_w22)
    _w24 = (_w18*Ki)
    _w25 = (_w24 > 0.0)
    _w26 = (_w24 < 0.0)
    _w27 = (Fa_max <= _w22)
    _w28 = (Fa_max <= _w23)
    _w29 = (_w0*Fa)
    _w30 = (_w0*_w1)
    _w31 = (_w0*_w2)
    _w32 = (_w0*_w3)
    _w33 = (_w0*_w4)
    _w34 = (_w19*Kd)
    _w35 = (w_st*z1)
    _w36 = (w_sv*z1_dot)
    _w37 = (_w29*w_ba)
    _w38 = (_w30*w_ba)
    _w39 = (_w31*w_ba)
    _w40 = ((-_w21) + (Kp*r) + (Ks_st*z2) + (Ks_sv*z2_dot) + (-(_w14*_w34)) + (-(_w14*Kp)) + (-(_w15*_w34)) + (-(_w15*Kp)) + (-(_w29*Ks_ba)) + (-(_w30*Ks_ba)) + (-(_w31*Ks_ba)) + (-(_w34*_w35)) + (-(_w34*_w36)) + (-(_w34*_w37)) + (-(_w34*_w38)) + (-(_w34*_w39)) + (-(_w34*ef)) + (-(_w35*Kp)) + (-(_w36*Kp)) + (-(_w37*Kp)) + (-(_w38*Kp)) + (-(_w39*Kp)) + (-(Ks_st*z1)) + (-(Ks_sv*z1_dot)) + (_w19*Kd*r) + (Kp*w_st*z2) + (Kp*w_sv*z2_dot) + (_w0*Ks_ba*c1*z1_dot) + (_w0*Ks_ba*k1*z1) + (_w19*Kd*w_st*z2) + (_w19*Kd*w_sv*z2_dot) + (_w0*Kp*c1*w_ba*z1_dot) + (_w0*Kp*k1*w_ba*z1) + (_w0*_w19*Kd*c1*w_ba*z1_dot) + (_w0*_w19*Kd*k1*w_ba*z1))
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        _w6,
        (_w7*((-_w5) + (-_w8) + (-_w9) + (c2*y_dot) + (k2*y))),
        (((-Fa) + ca.fmin(Fa_max, ca.fmax(_w10, _w23)))/(tau_a)),
        ca.if_else(ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w25, _w26), ca.logic_or(_w25, _w27)), ca.logic_or(_w26, _w28)), ca.logic_or(_w27, _w28)), 0.0, _w18),
        (_w19*_w20))
    body_acceleration = (_w29 + _w30 + _w31 + (-_w32) + (-_w33))
    wheel_acceleration = ((-(_w1*_w7)) + (-(_w2*_w7)) + (-(_w7*_w8)) + (-(_w7*_w9)) + (-(_w7*Fa)) + (_w7*c1*z1_dot) + (_w7*c2*y_dot) + (_w7*k1*z1) + (_w7*k2*y))
    stroke = _w12
    strut_force = (_w1 + _w2 + (-_w3) + (-_w4))
    tyre_force = ((-_w8) + (-_w9) + (c2*y_dot) + (k2*y))
    tyre_deflection = (_w11 + y)
    actuator_force = Fa
    control = ca.fmin(Fa_max, ca.fmax(_w10, _w40))
    control_raw = _w40
    measured = (_w16 + _w35 + _w36 + _w37 + _w38 + _w39 + (-(_w32*w_ba)) + (-(_w33*w_ba)) + (-(w_st*z2)) + (-(w_sv*z2_dot)))
    body_velocity = z1_dot
    body_displacement = z1
    stroke_velocity = _w13
    return ca.Function(
        'quarter_active_force_pid',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, strut_force, tyre_force, tyre_deflection, actuator_force, control, control_raw, measured, body_velocity, body_displacement, stroke_velocity],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection', 'actuator_force', 'control', 'control_raw', 'measured', 'body_velocity', 'body_displacement', 'stroke_velocity'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 7)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 27)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    Fa = _x[4]
    xi = _x[5]
    ef = _x[6]
    y = _u[0]
    y_dot = _u[1]
    r = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    tau_a = _p[6]
    Fa_max = _p[7]
    Kp = _p[8]
    Ki = _p[9]
    Kd = _p[10]
    tau_f = _p[11]
    w_bd = _p[12]
    w_bv = _p[13]
    w_st = _p[14]
    w_sv = _p[15]
    w_ba = _p[16]
    Ks_ba = _p[17]
    Ks_bv = _p[18]
    Ks_bd = _p[19]
    Ks_st = _p[20]
    Ks_sv = _p[21]
    sn_ba = _p[22]
    sn_bv = _p[23]
    sn_bd = _p[24]
    sn_st = _p[25]
    sn_sv = _p[26]
    _w0 = (1.0/m1)
    _w1 = (_w0*k1)
    _w2 = (_w0*c1)
    _w3 = (1.0/m2)
    _w4 = (_w1*Ks_ba)
    _w5 = (_w1*w_ba)
    _w6 = (_w5 + (-w_bd) + (-w_st))
    _w7 = (1.0/tau_f)
    _w8 = (_w6*_w7)
    _w9 = (1.0/tau_a)
    _w10 = (-Fa_max)
    _w11 = (z1 + (-z2))
    _w12 = (z1_dot + (-z2_dot))
    _w13 = (Fa + (c1*z2_dot) + (k1*z2) + (-(c1*z1_dot)) + (-(k1*z1)))
    _w14 = (_w0*Ks_ba)
    _w15 = (_w0*w_ba)
    _w16 = ((-r) + (_w11*w_st) + (_w12*w_sv) + (_w13*_w15) + (w_bd*z1) + (w_bv*z1_dot))
    _w17 = (-_w16)
    _w18 = ((_w11*Ks_st) + (_w12*Ks_sv) + (_w13*_w14) + (Ks_bd*z1) + (Ks_bv*z1_dot) + (-(_w17*Kp)) + (-(Ki*xi)) + (-(_w7*Kd*((-_w16) + (-ef)))))
    _w19 = (-_w18)
    _w20 = (ca.if_else((Fa_max + (-ca.fmax(_w10, _w19))) > 0, 1.0, ca.if_else((Fa_max + (-ca.fmax(_w10, _w19))) < 0, 0.0, (1.0/2.0)))*ca.if_else(((-_w10) + (-_w18)) > 0, 1.0, ca.if_else(((-_w10) + (-_w18)) < 0, 0.0, (1.0/2.0))))
    _w21 = (_w20*_w9)
    _w22 = (w_st + (-_w5))
    _w23 = (_w22*_w7)
    _w24 = (_w2*Ks_ba)
    _w25 = (_w2*w_ba)
    _w26 = (_w25 + (-w_bv) + (-w_sv))
    _w27 = (_w26*_w7)
    _w28 = (w_sv + (-_w25))
    _w29 = (_w28*_w7)
    _w30 = (_w7*Kd)
    _w31 = (_w17*Ki)
    _w32 = (_w31 > 0.0)
    _w33 = (_w31 < 0.0)
    _w34 = (Fa_max <= _w18)
    _w35 = (Fa_max <= _w19)
    _w36 = ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w32, _w33), ca.logic_or(_w32, _w34)), ca.logic_or(_w33, _w35)), ca.logic_or(_w34, _w35))
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        ca.horzcat((-_w1), _w1, (-_w2), _w2, _w0, 0.0, 0.0),
        ca.horzcat((_w3*k1), (_w3*((-k1) + (-k2))), (_w3*c1), (_w3*((-c1) + (-c2))), (-_w3), 0.0, 0.0),
        ca.horzcat((_w21*(_w4 + (-Ks_bd) + (-Ks_st) + (_w6*Kp) + (_w8*Kd))), (_w21*(Ks_st + (-_w4) + (_w22*Kp) + (_w23*Kd))), (_w21*(_w24 + (-Ks_bv) + (-Ks_sv) + (_w26*Kp) + (_w27*Kd))), (_w21*(Ks_sv + (-_w24) + (_w28*Kp) + (_w29*Kd))), (_w9*((-1.0) + (_w20*((-_w14) + (-(_w15*_w30)) + (-(_w15*Kp)))))), (_w21*Ki), (-(_w21*_w30))),
        ca.horzcat(ca.if_else(_w36, 0.0, _w6), ca.if_else(_w36, 0.0, _w22), ca.if_else(_w36, 0.0, _w26), ca.if_else(_w36, 0.0, _w28), ca.if_else(_w36, 0.0, (-_w15)), 0.0, 0.0),
        ca.horzcat(_w8, _w23, _w27, _w29, (-(_w15*_w7)), 0.0, (-_w7)))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat((_w3*k2), (_w3*c2), 0.0),
        ca.horzcat(0.0, 0.0, (_w21*(_w30 + Kp))),
        ca.horzcat(0.0, 0.0, ca.if_else(_w36, 0.0, 1.0)),
        ca.horzcat(0.0, 0.0, _w7))
    return ca.Function(
        'quarter_active_force_pid_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 7)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 27)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    Fa = _x[4]
    xi = _x[5]
    ef = _x[6]
    y = _u[0]
    y_dot = _u[1]
    r = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    tau_a = _p[6]
    Fa_max = _p[7]
    Kp = _p[8]
    Ki = _p[9]
    Kd = _p[10]
    tau_f = _p[11]
    w_bd = _p[12]
    w_bv = _p[13]
    w_st = _p[14]
    w_sv = _p[15]
    w_ba = _p[16]
    Ks_ba = _p[17]
    Ks_bv = _p[18]
    Ks_bd = _p[19]
    Ks_st = _p[20]
    Ks_sv = _p[21]
    sn_ba = _p[22]
    sn_bv = _p[23]
    sn_bd = _p[24]
    sn_st = _p[25]
    sn_sv = _p[26]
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
        'quarter_active_force_pid_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
