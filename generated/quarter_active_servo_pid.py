# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_active_servo_pid
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Linear quarter aircraft with a servo-hydraulic series jack and PID control.

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['quarter_active_servo_pid']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (8):
    0   z1               [m]  sprung mass: vertical displacement
    1   z2               [m]  unsprung mass: vertical displacement
    2   z1_dot           [m/s]  rate of z1
    3   z2_dot           [m/s]  rate of z2
    4   xv               [m]  servo-valve spool displacement
    5   d                [m]  hydraulic jack extension (in series with the strut)
    6   xi               [ym*s]  PID integral of the error
    7   ef               [ym]  PID filtered error (derivative filter state)

Inputs u (3):
    0   y                [m]  runway elevation under the tyre
    1   y_dot            [m/s]  runway elevation rate under the tyre
    2   r                [ym]  PID reference r for the measured signal

Parameters p (38 scalars):
    0   m1               [kg]  sprung mass (aircraft body share)
    1   m2               [kg]  unsprung mass (wheel, axle, lower strut)
    2   k1               [N/m]  strut stiffness
    3   c1               [N*s/m]  strut damping
    4   k2               [N/m]  tyre stiffness
    5   c2               [N*s/m]  tyre damping
    6   Ps               [Pa]  supply (accumulator) pressure
    7   Pr               [Pa]  reservoir (return) pressure
    8   rho_oil          [kg/m^3]  hydraulic oil density
    9   Cd_v             [-]  servo-valve discharge coefficient
    10  w_v              [m]  servo-valve area gradient (orifice width)
    11  xv_max           [m]  spool travel limit
    12  tau_v            [s]  spool time constant
    13  Aj               [m^2]  jack piston area
    14  g                [m/s^2]  gravitational acceleration (static jack pressure Pj0 = m1 g / Aj)
    15  dp_eps           [Pa]  pressure smoothing of the valve's max(drop, 0) (regularised root)
    16  Kp               [u/ym]  PID proportional gain (command unit per measured-signal unit)
    17  Ki               [u/(ym*s)]  PID integral gain
    18  Kd               [u*s/ym]  PID derivative gain
    19  tau_f            [s]  PID derivative filter time constant
    20  w_bd             [-]  feedback selection weight: body displacement z1
    21  w_bv             [-]  feedback selection weight: body velocity z1'
    22  w_st             [-]  feedback selection weight: stroke z1 - z2
    23  w_sv             [-]  feedback selection weight: stroke velocity z1' - z2'
    24  w_ba             [-]  feedback selection weight: body acceleration z1''
    25  w_jd             [-]  feedback selection weight: jack displacement d
    26  Ks_ba            [u/(m/s^2)]  static feedback gain on the body acceleration
    27  Ks_bv            [u/(m/s)]  static feedback gain on the body velocity
    28  Ks_bd            [u/(m)]  static feedback gain on the body displacement
    29  Ks_st            [u/(m)]  static feedback gain on the stroke
    30  Ks_sv            [u/(m/s)]  static feedback gain on the stroke velocity
    31  Ks_jd            [u/(m)]  static feedback gain on the jack displacement
    32  sn_ba            [m/s^1.5]  noise density of the body acceleration sensor (one-sided, amplitude)
    33  sn_bv            [m/s^0.5]  noise density of the body velocity sensor (one-sided, amplitude)
    34  sn_bd            [m*s^0.5]  noise density of the body displacement sensor (one-sided, amplitude)
    35  sn_st            [m*s^0.5]  noise density of the stroke sensor (one-sided, amplitude)
    36  sn_sv            [m/s^0.5]  noise density of the stroke velocity sensor (one-sided, amplitude)
    37  sn_jd            [m*s^0.5]  noise density of the jack displacement sensor (one-sided, amplitude)

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  sprung-mass acceleration z1''
    1   wheel_acceleration [m/s^2]  unsprung-mass acceleration z2''
    2   stroke           [m]  gear travel z1 - z2
    3   strut_force      [N]  strut force on the body, compression positive
    4   tyre_force       [N]  dynamic tyre load k2 (y - z2) + c2 (y' - z2')
    5   tyre_deflection  [m]  tyre deflection y - z2
    6   actuator_force   [N]  dynamic jack force (Pj - Pj0) Aj = strut force
    7   jack_flow        [m^3/s]  valve flow into the jack Q
    8   jack_pressure    [Pa]  jack pressure Pj
    9   spool            [m]  spool displacement xv
    10  jack_extension   [m]  jack extension d
    11  control          [u]  PID command after saturation
    12  control_raw      [u]  PID command before saturation
    13  measured         [ym]  measured (fed-back) signal ym
    14  body_velocity    [m/s]  sprung-mass velocity z1' (a sensor signal)
    15  body_displacement [m]  sprung-mass displacement z1 (a sensor signal)
    16  stroke_velocity  [m/s]  gear travel rate z1' - z2' (a sensor signal)

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_active_servo_pid'
TITLE = 'Linear quarter aircraft with a servo-hydraulic series jack and PID control'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = False
INTEGRATOR = 'rk4'
COORDINATES = ('z1', 'z2')
STATES = (
    ('z1', 'm', 'sprung mass: vertical displacement'),
    ('z2', 'm', 'unsprung mass: vertical displacement'),
    ('z1_dot', 'm/s', 'rate of z1'),
    ('z2_dot', 'm/s', 'rate of z2'),
    ('xv', 'm', 'servo-valve spool displacement'),
    ('d', 'm', 'hydraulic jack extension (in series with the strut)'),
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
    ('Ps', 'Pa', 'supply (accumulator) pressure'),
    ('Pr', 'Pa', 'reservoir (return) pressure'),
    ('rho_oil', 'kg/m^3', 'hydraulic oil density'),
    ('Cd_v', '-', 'servo-valve discharge coefficient'),
    ('w_v', 'm', 'servo-valve area gradient (orifice width)'),
    ('xv_max', 'm', 'spool travel limit'),
    ('tau_v', 's', 'spool time constant'),
    ('Aj', 'm^2', 'jack piston area'),
    ('g', 'm/s^2', 'gravitational acceleration (static jack pressure Pj0 = m1 g / Aj)'),
    ('dp_eps', 'Pa', "pressure smoothing of the valve's max(drop, 0) (regularised root)"),
    ('Kp', 'u/ym', 'PID proportional gain (command unit per measured-signal unit)'),
    ('Ki', 'u/(ym*s)', 'PID integral gain'),
    ('Kd', 'u*s/ym', 'PID derivative gain'),
    ('tau_f', 's', 'PID derivative filter time constant'),
    ('w_bd', '-', 'feedback selection weight: body displacement z1'),
    ('w_bv', '-', "feedback selection weight: body velocity z1'"),
    ('w_st', '-', 'feedback selection weight: stroke z1 - z2'),
    ('w_sv', '-', "feedback selection weight: stroke velocity z1' - z2'"),
    ('w_ba', '-', "feedback selection weight: body acceleration z1''"),
    ('w_jd', '-', 'feedback selection weight: jack displacement d'),
    ('Ks_ba', 'u/(m/s^2)', 'static feedback gain on the body acceleration'),
    ('Ks_bv', 'u/(m/s)', 'static feedback gain on the body velocity'),
    ('Ks_bd', 'u/(m)', 'static feedback gain on the body displacement'),
    ('Ks_st', 'u/(m)', 'static feedback gain on the stroke'),
    ('Ks_sv', 'u/(m/s)', 'static feedback gain on the stroke velocity'),
    ('Ks_jd', 'u/(m)', 'static feedback gain on the jack displacement'),
    ('sn_ba', 'm/s^1.5', 'noise density of the body acceleration sensor (one-sided, amplitude)'),
    ('sn_bv', 'm/s^0.5', 'noise density of the body velocity sensor (one-sided, amplitude)'),
    ('sn_bd', 'm*s^0.5', 'noise density of the body displacement sensor (one-sided, amplitude)'),
    ('sn_st', 'm*s^0.5', 'noise density of the stroke sensor (one-sided, amplitude)'),
    ('sn_sv', 'm/s^0.5', 'noise density of the stroke velocity sensor (one-sided, amplitude)'),
    ('sn_jd', 'm*s^0.5', 'noise density of the jack displacement sensor (one-sided, amplitude)'),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "sprung-mass acceleration z1''"),
    ('wheel_acceleration', 'm/s^2', "unsprung-mass acceleration z2''"),
    ('stroke', 'm', 'gear travel z1 - z2'),
    ('strut_force', 'N', 'strut force on the body, compression positive'),
    ('tyre_force', 'N', "dynamic tyre load k2 (y - z2) + c2 (y' - z2')"),
    ('tyre_deflection', 'm', 'tyre deflection y - z2'),
    ('actuator_force', 'N', 'dynamic jack force (Pj - Pj0) Aj = strut force'),
    ('jack_flow', 'm^3/s', 'valve flow into the jack Q'),
    ('jack_pressure', 'Pa', 'jack pressure Pj'),
    ('spool', 'm', 'spool displacement xv'),
    ('jack_extension', 'm', 'jack extension d'),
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
    'Ps': (20700000.0, '> 0', 'seed: 3000 psi accumulator'),
    'Pr': (345000.0, '> 0', 'seed: 50 psi (10-90 psi range)'),
    'rho_oil': (850.0, '> 0', 'assumed: mineral hydraulic oil'),
    'Cd_v': (0.61, '> 0', 'assumed: sharp-edged orifice'),
    'w_v': (0.01, '> 0', 'assumed: servo-valve port width'),
    'xv_max': (0.002, '> 0', 'assumed: servo-valve spool stroke'),
    'tau_v': (0.005, '> 0', 'assumed: servo-valve bandwidth about 30 Hz'),
    'Aj': (0.0082041, '> 0', 'assumed: m1 g / ((Ps + Pr)/2), so the valve is centred at rest'),
    'g': (9.81, '> 0', 'assumed: standard gravity, rounded'),
    'dp_eps': (1000.0, '> 0', 'assumed: numerical regularisation, 5e-5 Ps'),
    'Kp': (0.0, 'finite', 'assumed: 0 = passive gear; tuned by ziegler_nichols / optimise_pid'),
    'Ki': (0.0, 'finite', 'assumed: 0 = passive gear'),
    'Kd': (0.0, 'finite', 'assumed: 0 = passive gear'),
    'tau_f': (0.002, '> 0', 'assumed: derivative filter 10x faster than the spool'),
    'w_bd': (1.0, 'finite', 'assumed: the default feedback is the body displacement'),
    'w_bv': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_st': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_sv': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_ba': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_jd': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'Ks_ba': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_bv': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_bd': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_st': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_sv': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'Ks_jd': (0.0, 'finite', 'assumed: 0 = no static feedback; tuned by optimise_pid'),
    'sn_ba': (0.001, '> 0', 'assumed: sensor noise floor for the LQG bound: 100 ug/sqrt(Hz), an industrial MEMS accelerometer'),
    'sn_bv': (0.0001, '> 0', "assumed: sensor noise floor for the LQG bound: an inertial unit's integrated velocity"),
    'sn_bd': (0.0001, '> 0', "assumed: sensor noise floor for the LQG bound: an inertial unit's integrated height"),
    'sn_st': (1e-05, '> 0', 'assumed: sensor noise floor for the LQG bound: a stroke LVDT (10 um/sqrt(Hz))'),
    'sn_sv': (0.0001, '> 0', 'assumed: sensor noise floor for the LQG bound: the differentiated stroke LVDT'),
    'sn_jd': (1e-05, '> 0', 'assumed: sensor noise floor for the LQG bound: a jack LVDT (10 um/sqrt(Hz))'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('active_servo_pid', 'active')
KIND = 'quarter'
TRAITS = ('pid', 'servo')
EXTRA = {'actuator': 'servo', 'command_unit': 'm', 'limit': 'xv_max', 'limits': {'stroke_m': 0.4, 'parameters': {'m1': (100.0, 200000.0, "a light aircraft's main-gear share (about a third of 300 kg) up to the heaviest transport-aircraft gear (A380 body gear: 575 t x 0.95 x 6/20 wheels = 1.6e5 kg)")}}, 'sensors': ({'name': 'body_acceleration', 'output': 'body_acceleration', 'noise': 'sn_ba', 'unit': 'm/s^2', 'weight': 'w_ba', 'gain': 'Ks_ba'}, {'name': 'body_velocity', 'output': 'body_velocity', 'noise': 'sn_bv', 'unit': 'm/s', 'weight': 'w_bv', 'gain': 'Ks_bv'}, {'name': 'body_displacement', 'output': 'body_displacement', 'noise': 'sn_bd', 'unit': 'm', 'weight': 'w_bd', 'gain': 'Ks_bd'}, {'name': 'stroke', 'output': 'stroke', 'noise': 'sn_st', 'unit': 'm', 'weight': 'w_st', 'gain': 'Ks_st'}, {'name': 'stroke_velocity', 'output': 'stroke_velocity', 'noise': 'sn_sv', 'unit': 'm/s', 'weight': 'w_sv', 'gain': 'Ks_sv'}, {'name': 'jack_displacement', 'output': 'jack_extension', 'noise': 'sn_jd', 'unit': 'm', 'weight': 'w_jd', 'gain': 'Ks_jd'})}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:strut_spring': 'k_{1} \\left(d - z_{1} + z_{2}\\right)',
    'force:strut_damper': 'c_{1} \\left(\\dot{d} - \\dot{z_{1}} + \\dot{z_{2}}\\right)',
    'force:tyre': 'c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + k_{2} \\left(y - z_{2}\\right)',
    'force:jack': '0',
    'eom': '\\begin{aligned}m_{1}\\,\\ddot{z_{1}} &= - c_{1} \\dot{z_{1}} + c_{1} \\dot{z_{2}} + d k_{1} - k_{1} z_{1} + k_{1} z_{2} + \\frac{c_{1} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} - \\frac{g m_{1}}{2 Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} - \\frac{2 g m_{1}}{Aj} - \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{for}\\: xv \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} + \\frac{g m_{1}}{2 Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} + \\frac{2 g m_{1}}{Aj} + \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj} \\\\ m_{2}\\,\\ddot{z_{2}} &= c_{1} \\dot{z_{1}} - c_{1} \\dot{z_{2}} + c_{2} \\dot{y} - c_{2} \\dot{z_{2}} - d k_{1} + k_{1} z_{1} - k_{1} z_{2} + k_{2} y - k_{2} z_{2} - \\frac{c_{1} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} - \\frac{g m_{1}}{2 Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} - \\frac{2 g m_{1}}{Aj} - \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{for}\\: xv \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} + \\frac{g m_{1}}{2 Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} + \\frac{2 g m_{1}}{Aj} + \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj}\\end{aligned}',
    'M': '\\left[\\begin{matrix}m_{1} & 0\\\\0 & m_{2}\\end{matrix}\\right]',
    'C': '\\left[\\begin{matrix}c_{1} & - c_{1}\\\\- c_{1} & c_{1} + c_{2}\\end{matrix}\\right]',
    'K': '\\left[\\begin{matrix}k_{1} & - k_{1}\\\\- k_{1} & k_{1} + k_{2}\\end{matrix}\\right]',
    'F': '\\left[\\begin{matrix}d k_{1} + \\frac{c_{1} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} - \\frac{g m_{1}}{2 Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} - \\frac{2 g m_{1}}{Aj} - \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{for}\\: xv \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} + \\frac{g m_{1}}{2 Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} + \\frac{2 g m_{1}}{Aj} + \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj}\\\\c_{2} \\dot{y} - d k_{1} + k_{2} y - \\frac{c_{1} \\left(\\begin{cases} \\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(\\frac{Ps}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} - \\frac{g m_{1}}{2 Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{2 Ps + 2 \\sqrt{dp_{eps}^{2} + \\left(Ps - \\frac{g m_{1}}{Aj} - \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} - \\frac{2 g m_{1}}{Aj} - \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} + \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{for}\\: xv \\geq 0 \\\\\\frac{2 \\sqrt{2} Cd_{v} w_{v} xv \\left(- \\frac{Pr}{2} + \\frac{\\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}}}{2} + \\frac{g m_{1}}{2 Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{2 Aj}\\right) \\sqrt{\\frac{1}{\\rho_{oil}}}}{\\sqrt{- 2 Pr + 2 \\sqrt{dp_{eps}^{2} + \\left(- Pr + \\frac{g m_{1}}{Aj} + \\frac{c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)}{Aj}\\right)^{2}} + \\frac{2 g m_{1}}{Aj} + \\frac{2 \\left(c_{1} \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + k_{1} \\left(d - z_{1} + z_{2}\\right)\\right)}{Aj} + \\frac{2 Cd_{v}^{2} c_{1}^{2} w_{v}^{2} xv^{2}}{Aj^{4} \\rho_{oil}}} - \\frac{\\sqrt{2} Cd_{v} c_{1} w_{v} xv \\sqrt{\\frac{1}{\\rho_{oil}}}}{Aj^{2}}} & \\text{otherwise} \\end{cases}\\right)}{Aj}\\end{matrix}\\right]',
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
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 38)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    xv = _x[4]
    d = _x[5]
    xi = _x[6]
    ef = _x[7]
    y = _u[0]
    y_dot = _u[1]
    r = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    Ps = _p[6]
    Pr = _p[7]
    rho_oil = _p[8]
    Cd_v = _p[9]
    w_v = _p[10]
    xv_max = _p[11]
    tau_v = _p[12]
    Aj = _p[13]
    g = _p[14]
    dp_eps = _p[15]
    Kp = _p[16]
    Ki = _p[17]
    Kd = _p[18]
    tau_f = _p[19]
    w_bd = _p[20]
    w_bv = _p[21]
    w_st = _p[22]
    w_sv = _p[23]
    w_ba = _p[24]
    w_jd = _p[25]
    Ks_ba = _p[26]
    Ks_bv = _p[27]
    Ks_bd = _p[28]
    Ks_st = _p[29]
    Ks_sv = _p[30]
    Ks_jd = _p[31]
    sn_ba = _p[32]
    sn_bv = _p[33]
    sn_bd = _p[34]
    sn_st = _p[35]
    sn_sv = _p[36]
    sn_jd = _p[37]
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (1.0/Aj)
    _w2 = (1.0/rho_oil)
    _w3 = (Cd_v*w_v*xv*ca.sqrt(2.0)*ca.sqrt(_w2))
    _w4 = (2.0*_w3)
    _w5 = ca.power(Aj, (-2.0))
    _w6 = (_w3*c1)
    _w7 = (_w5*_w6)
    _w8 = ca.constpow(dp_eps, 2)
    _w9 = (z1_dot + (-z2_dot))
    _w10 = (_w1*((k1*(d + z2 + (-z1))) + (-(_w9*c1))))
    _w11 = (g*m1)
    _w12 = (_w1*_w11)
    _w13 = (_w10 + _w12)
    _w14 = ca.sqrt((_w8 + ca.constpow((Ps + (-_w13)), 2)))
    _w15 = (2.0*_w10)
    _w16 = (2.0*Ps)
    _w17 = (2.0*_w12)
    _w18 = ca.constpow(c1, 2)
    _w19 = (2.0*_w18*_w2*ca.constpow(Cd_v, 2)*ca.constpow(w_v, 2)*ca.constpow(xv, 2)/(ca.constpow(Aj, 4)))
    _w20 = (_w16 + _w19 + (-_w17))
    _w21 = ((1.0/2.0)*_w12)
    _w22 = ((1.0/2.0)*_w10)
    _w23 = ((((1.0/2.0)*_w14) + ((1.0/2.0)*Ps) + (-_w21) + (-_w22))/((_w7 + ca.sqrt((_w20 + (-_w15) + (2.0*_w14))))))
    _w24 = (xv >= 0.0)
    _w25 = (-_w7)
    _w26 = ca.sqrt((_w8 + ca.constpow((_w13 + (-Pr)), 2)))
    _w27 = (2.0*Pr)
    _w28 = (_w17 + _w19 + (-_w27))
    _w29 = ((_w21 + _w22 + ((1.0/2.0)*_w26) + ((-1.0/2.0)*Pr))/((_w25 + ca.sqrt((_w15 + _w28 + (2.0*_w26))))))
    _w30 = (_w1*ca.if_else(_w24, (_w23*_w4), (_w29*_w4)))
    _w31 = (c1*z2_dot)
    _w32 = (d*k1)
    _w33 = (k1*z2)
    _w34 = (c1*z1_dot)
    _w35 = (k1*z1)
    _w36 = (_w31 + _w32 + _w33 + (-_w34) + (-_w35))
    _w37 = (_w36 + (_w30*c1))
    _w38 = (_w0*_w37)
    _w39 = (1.0/m2)
    _w40 = (c2*z2_dot)
    _w41 = (k2*z2)
    _w42 = (-xv_max)
    _w43 = (-z2)
    _w44 = (_w43 + z1)
    _w45 = (d*w_jd)
    _w46 = (w_bd*z1)
    _w47 = (w_bv*z1_dot)
    _w48 = (_w45 + _w46 + _w47)
    _w49 = (_w48 + (-r) + (_w44*w_st) + (_w9*w_sv))
    _w50 = (_w49 + (_w38*w_ba))
    _w51 = (-_w50)
    _w52 = (1.0/tau_f)
    _w53 = ((-_w50) + (-ef))
    _w54 = ((Ks_bd*z1) + (Ks_bv*z1_dot) + (Ks_jd*d) + (-(Ki*xi)))
    _w55 = (_w54 + (_w44*Ks_st) + (_w9*Ks_sv))
    _w56 = (_w1*_w6)
    _w57 = (2.0*_w56)
    _w58 = (_w0*(_w36 + (_w23*_w57)))
    _w59 = (_w49 + (_w58*w_ba))
    _w60 = (-_w59)
    _w61 = (_w60*Ki)
    _w62 = (_w61 > 0.0)
    _w63 = (_w61 < 0.0)
    _w64 = (_w52*Kd)
    _w65 = (_w55 + (_w58*Ks_ba) + (-(_w60*Kp)) + (-(_w64*((-_w59) + (-ef)))))
    _w66 = (xv_max <= _w65)
    _w67 = (xv_max <= (-_w65))
    _w68 = (_w0*(_w36 + (_w29*_w57)))
    _w69 = (_w49 + (_w68*w_ba))
    _w70 = (-_w69)
    _w71 = (_w70*Ki)
    _w72 = (_w71 > 0.0)
    _w73 = (_w71 < 0.0)
    _w74 = (_w55 + (_w68*Ks_ba) + (-(_w64*((-_w69) + (-ef)))) + (-(_w70*Kp)))
    _w75 = (xv_max <= _w74)
    _w76 = (xv_max <= (-_w74))
    _w77 = (_w0*_w31)
    _w78 = (_w0*_w32)
    _w79 = (_w0*_w33)
    _w80 = (_w0*_w34)
    _w81 = (_w0*_w35)
    _w82 = (_w1*_w31)
    _w83 = (_w1*_w32)
    _w84 = (_w1*_w33)
    _w85 = (_w1*_w34)
    _w86 = (_w1*_w35)
    _w87 = (_w18*_w5)
    _w88 = (_w5*ca.constpow(k1, 2))
    _w89 = (2.0*_w88*z1)
    _w90 = (2.0*_w5)
    _w91 = (_w34*_w90)
    _w92 = (_w35*_w90)
    _w93 = (_w31*_w90)
    _w94 = (_w11*_w90)
    _w95 = (_w8 + (_w11*_w93) + (_w32*_w93) + (_w32*_w94) + (_w33*_w93) + (_w33*_w94) + (_w35*_w91) + (_w87*ca.constpow(z1_dot, 2)) + (_w87*ca.constpow(z2_dot, 2)) + (_w88*ca.constpow(d, 2)) + (_w88*ca.constpow(z1, 2)) + (_w88*ca.constpow(z2, 2)) + (-(_w11*_w91)) + (-(_w11*_w92)) + (-(_w31*_w92)) + (-(_w32*_w91)) + (-(_w33*_w91)) + (-(_w89*d)) + (-(_w89*z2)) + (_w5*ca.constpow(g, 2)*ca.constpow(m1, 2)) + ((-2.0)*_w87*z1_dot*z2_dot) + (2.0*_w88*d*z2))
    _w96 = ca.sqrt((_w95 + ca.constpow(Ps, 2) + (_w16*_w85) + (_w16*_w86) + (-(_w12*_w16)) + (-(_w16*_w82)) + (-(_w16*_w83)) + (-(_w16*_w84))))
    _w97 = (2.0*_w82)
    _w98 = (2.0*_w83)
    _w99 = (2.0*_w84)
    _w100 = (2.0*_w85)
    _w101 = (2.0*_w86)
    _w102 = ca.sqrt((_w100 + _w101 + _w20 + (-_w97) + (-_w98) + (-_w99) + (2.0*_w96)))
    _w103 = (_w3/((_w102 + _w7)))
    _w104 = (_w3/((_w56 + (_w102*Aj))))
    _w105 = ca.sqrt((_w95 + ca.constpow(Pr, 2) + (_w27*_w85) + (_w27*_w86) + (-(_w12*_w27)) + (-(_w27*_w82)) + (-(_w27*_w83)) + (-(_w27*_w84))))
    _w106 = ca.sqrt((_w28 + _w97 + _w98 + _w99 + (-_w100) + (-_w101) + (2.0*_w105)))
    _w107 = (_w3/((_w106 + _w25)))
    _w108 = (_w3/(((-_w56) + (_w106*Aj))))
    _w109 = ca.if_else(_w24, ((_w103*_w96) + (_w103*Ps) + (_w104*_w34) + (_w104*_w35) + (-(_w104*_w11)) + (-(_w104*_w31)) + (-(_w104*_w32)) + (-(_w104*_w33))), ((_w105*_w107) + (_w108*_w11) + (_w108*_w31) + (_w108*_w32) + (_w108*_w33) + (-(_w107*Pr)) + (-(_w108*_w34)) + (-(_w108*_w35))))
    _w110 = (_w109*c1)
    _w111 = (_w1*_w110)
    _w112 = (_w0*_w111)
    _w113 = (_w111 + _w36)
    _w114 = (w_st*z1)
    _w115 = (w_sv*z1_dot)
    _w116 = (_w77*w_ba)
    _w117 = (_w78*w_ba)
    _w118 = (_w79*w_ba)
    _w119 = (_w112*w_ba)
    _w120 = ((-_w54) + (Kp*r) + (Ks_st*z2) + (Ks_sv*z2_dot) + (-(_w112*Ks_ba)) + (-(_w114*_w64)) + (-(_w114*Kp)) + (-(_w115*_w64)) + (-(_w115*Kp)) + (-(_w116*_w64)) + (-(_w116*Kp)) + (-(_w117*_w64)) + (-(_w117*Kp)) + (-(_w118*_w64)) + (-(_w118*Kp)) + (-(_w119*_w64)) + (-(_w119*Kp)) + (-(_w45*_w64)) + (-(_w45*Kp)) + (-(_w46*_w64)) + (-(_w46*Kp)) + (-(_w47*_w64)) + (-(_w47*Kp)) + (-(_w64*ef)) + (-(_w77*Ks_ba)) + (-(_w78*Ks_ba)) + (-(_w79*Ks_ba)) + (-(Ks_st*z1)) + (-(Ks_sv*z1_dot)) + (_w52*Kd*r) + (Kp*w_st*z2) + (Kp*w_sv*z2_dot) + (_w0*Ks_ba*c1*z1_dot) + (_w0*Ks_ba*k1*z1) + (_w52*Kd*w_st*z2) + (_w52*Kd*w_sv*z2_dot) + (_w0*Kp*c1*w_ba*z1_dot) + (_w0*Kp*k1*w_ba*z1) + (_w0*_w52*Kd*c1*w_ba*z1_dot) + (_w0*_w52*Kd*k1*w_ba*z1))
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        _w38,
        (_w39*((-_w37) + (-_w40) + (-_w41) + (c2*y_dot) + (k2*y))),
        (((-xv) + ca.fmin(xv_max, ca.fmax(_w42, ((-_w55) + (_w51*Kp) + (-(_w38*Ks_ba)) + (_w52*_w53*Kd)))))/(tau_v)),
        _w30,
        ca.if_else(ca.if_else(_w24, ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w62, _w63), ca.logic_or(_w62, _w66)), ca.logic_or(_w63, _w67)), ca.logic_or(_w66, _w67)), ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w72, _w73), ca.logic_or(_w72, _w75)), ca.logic_or(_w73, _w76)), ca.logic_or(_w75, _w76))), 0.0, _w51),
        (_w52*_w53))
    body_acceleration = (_w112 + _w77 + _w78 + _w79 + (-_w80) + (-_w81))
    wheel_acceleration = ((-(_w111*_w39)) + (-(_w31*_w39)) + (-(_w32*_w39)) + (-(_w33*_w39)) + (-(_w39*_w40)) + (-(_w39*_w41)) + (_w39*c1*z1_dot) + (_w39*c2*y_dot) + (_w39*k1*z1) + (_w39*k2*y))
    stroke = _w44
    strut_force = _w113
    tyre_force = ((-_w40) + (-_w41) + (c2*y_dot) + (k2*y))
    tyre_deflection = (_w43 + y)
    actuator_force = _w113
    jack_flow = _w109
    jack_pressure = (_w12 + _w82 + _w83 + _w84 + (-_w85) + (-_w86) + (_w110*_w5))
    spool = xv
    jack_extension = d
    control = ca.fmin(xv_max, ca.fmax(_w120, _w42))
    control_raw = _w120
    measured = (_w114 + _w115 + _w116 + _w117 + _w118 + _w119 + _w48 + (-(_w80*w_ba)) + (-(_w81*w_ba)) + (-(w_st*z2)) + (-(w_sv*z2_dot)))
    body_velocity = z1_dot
    body_displacement = z1
    stroke_velocity = _w9
    return ca.Function(
        'quarter_active_servo_pid',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, strut_force, tyre_force, tyre_deflection, actuator_force, jack_flow, jack_pressure, spool, jack_extension, control, control_raw, measured, body_velocity, body_displacement, stroke_velocity],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection', 'actuator_force', 'jack_flow', 'jack_pressure', 'spool', 'jack_extension', 'control', 'control_raw', 'measured', 'body_velocity', 'body_displacement', 'stroke_velocity'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 38)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    xv = _x[4]
    d = _x[5]
    xi = _x[6]
    ef = _x[7]
    y = _u[0]
    y_dot = _u[1]
    r = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    Ps = _p[6]
    Pr = _p[7]
    rho_oil = _p[8]
    Cd_v = _p[9]
    w_v = _p[10]
    xv_max = _p[11]
    tau_v = _p[12]
    Aj = _p[13]
    g = _p[14]
    dp_eps = _p[15]
    Kp = _p[16]
    Ki = _p[17]
    Kd = _p[18]
    tau_f = _p[19]
    w_bd = _p[20]
    w_bv = _p[21]
    w_st = _p[22]
    w_sv = _p[23]
    w_ba = _p[24]
    w_jd = _p[25]
    Ks_ba = _p[26]
    Ks_bv = _p[27]
    Ks_bd = _p[28]
    Ks_st = _p[29]
    Ks_sv = _p[30]
    Ks_jd = _p[31]
    sn_ba = _p[32]
    sn_bv = _p[33]
    sn_bd = _p[34]
    sn_st = _p[35]
    sn_sv = _p[36]
    sn_jd = _p[37]
    _w0 = (1.0/m1)
    _w1 = (1.0/Aj)
    _w2 = (_w1*k1)
    _w3 = ((1.0/2.0)*_w2)
    _w4 = ca.constpow(dp_eps, 2)
    _w5 = (z1_dot + (-z2_dot))
    _w6 = (_w1*((k1*(d + z2 + (-z1))) + (-(_w5*c1))))
    _w7 = (_w1*g*m1)
    _w8 = (_w6 + _w7)
    _w9 = (Ps + (-_w8))
    _w10 = ca.sqrt((_w4 + ca.constpow(_w9, 2)))
    _w11 = (_w9/(_w10))
    _w12 = (_w3 + (_w11*_w3))
    _w13 = ca.sqrt(2.0)
    _w14 = (1.0/rho_oil)
    _w15 = ca.sqrt(_w14)
    _w16 = (_w13*_w15*Cd_v*w_v)
    _w17 = (_w16*c1/(ca.constpow(Aj, 2)))
    _w18 = (_w17*xv)
    _w19 = (2.0*_w7)
    _w20 = (2.0*_w14*ca.constpow(Cd_v, 2)*ca.constpow(c1, 2)*ca.constpow(w_v, 2)/(ca.constpow(Aj, 4)))
    _w21 = (_w20*ca.constpow(xv, 2))
    _w22 = (2.0*_w6)
    _w23 = ca.sqrt((_w21 + (-_w19) + (-_w22) + (2.0*_w10) + (2.0*Ps)))
    _w24 = (_w18 + _w23)
    _w25 = (1.0/_w24)
    _w26 = (2.0*_w16)
    _w27 = (_w25*_w26)
    _w28 = (_w27*xv)
    _w29 = (_w2 + (_w11*_w2))
    _w30 = (1.0/_w23)
    _w31 = ((1.0/2.0)*_w7)
    _w32 = ((1.0/2.0)*_w6)
    _w33 = (((1.0/2.0)*_w10) + ((1.0/2.0)*Ps) + (-_w31) + (-_w32))
    _w34 = (_w26*xv)
    _w35 = (_w33*_w34/(ca.constpow(_w24, 2)))
    _w36 = (_w30*_w35)
    _w37 = (xv >= 0.0)
    _w38 = (_w8 + (-Pr))
    _w39 = ca.sqrt((_w4 + ca.constpow(_w38, 2)))
    _w40 = (_w38/(_w39))
    _w41 = (_w3 + (_w3*_w40))
    _w42 = ca.sqrt((_w19 + _w21 + _w22 + ((-2.0)*Pr) + (2.0*_w39)))
    _w43 = (_w42 + (-_w18))
    _w44 = (1.0/_w43)
    _w45 = (_w2 + (_w2*_w40))
    _w46 = (1.0/_w42)
    _w47 = (_w31 + _w32 + ((1.0/2.0)*_w39) + ((-1.0/2.0)*Pr))
    _w48 = (_w34*_w47/(ca.constpow(_w43, 2)))
    _w49 = (_w46*_w48)
    _w50 = ca.if_else(_w37, ((_w12*_w28) + (-(_w29*_w36))), ((_w45*_w49) + ((-2.0)*_w13*_w15*_w41*_w44*Cd_v*w_v*xv)))
    _w51 = (k1 + (-(_w1*_w50*c1)))
    _w52 = (-(_w0*_w51))
    _w53 = (_w26*_w44)
    _w54 = (_w53*xv)
    _w55 = ca.if_else(_w37, ((_w29*_w36) + ((-2.0)*_w12*_w13*_w15*_w25*Cd_v*w_v*xv)), ((_w41*_w54) + (-(_w45*_w49))))
    _w56 = (_w1*c1)
    _w57 = (k1 + (_w55*_w56))
    _w58 = (_w0*_w57)
    _w59 = ((1.0/2.0)*_w56)
    _w60 = (_w59 + (_w11*_w59))
    _w61 = (_w56 + (_w11*_w56))
    _w62 = (_w59 + (_w40*_w59))
    _w63 = (_w56 + (_w40*_w56))
    _w64 = ca.if_else(_w37, ((_w28*_w60) + (-(_w36*_w61))), ((_w49*_w63) + ((-2.0)*_w13*_w15*_w44*_w62*Cd_v*w_v*xv)))
    _w65 = (c1 + (-(_w1*_w64*c1)))
    _w66 = (-(_w0*_w65))
    _w67 = ca.if_else(_w37, ((_w36*_w61) + ((-2.0)*_w13*_w15*_w25*_w60*Cd_v*w_v*xv)), ((_w54*_w62) + (-(_w49*_w63))))
    _w68 = (c1 + (_w56*_w67))
    _w69 = (_w0*_w68)
    _w70 = (_w27*_w33)
    _w71 = (_w20*xv)
    _w72 = (_w47*_w53)
    _w73 = ca.if_else(_w37, (_w70 + (_w35*((-_w17) + (-(_w30*_w71))))), (_w72 + (_w48*(_w17 + (-(_w46*_w71))))))
    _w74 = (_w56*_w73)
    _w75 = (_w0*_w74)
    _w76 = (1.0/m2)
    _w77 = ((-w_bd) + (-w_st) + (-(_w52*w_ba)))
    _w78 = (1.0/tau_f)
    _w79 = (1.0/tau_v)
    _w80 = (-xv_max)
    _w81 = (_w70*xv)
    _w82 = (_w72*xv)
    _w83 = ((c1*z2_dot) + (d*k1) + (k1*z2) + (-(c1*z1_dot)) + (-(k1*z1)))
    _w84 = (_w0*(_w83 + (_w56*ca.if_else(_w37, _w81, _w82))))
    _w85 = (z1 + (-z2))
    _w86 = ((-r) + (_w5*w_sv) + (_w85*w_st) + (d*w_jd) + (w_bd*z1) + (w_bv*z1_dot))
    _w87 = (_w86 + (_w84*w_ba))
    _w88 = ((_w5*Ks_sv) + (_w85*Ks_st) + (Ks_bd*z1) + (Ks_bv*z1_dot) + (Ks_jd*d) + (-(Ki*xi)))
    _w89 = (_w88 + (_w84*Ks_ba) + (_w87*Kp) + (-(_w78*Kd*((-_w87) + (-ef)))))
    _w90 = (ca.if_else((xv_max + (-ca.fmax(_w80, (-_w89)))) > 0, 1.0, ca.if_else((xv_max + (-ca.fmax(_w80, (-_w89)))) < 0, 0.0, (1.0/2.0)))*ca.if_else(((-_w80) + (-_w89)) > 0, 1.0, ca.if_else(((-_w80) + (-_w89)) < 0, 0.0, (1.0/2.0))))
    _w91 = (_w79*_w90)
    _w92 = (-(_w58*Ks_ba))
    _w93 = (_w58*w_ba)
    _w94 = (w_st + (-_w93))
    _w95 = (_w78*_w94)
    _w96 = ((-w_bv) + (-w_sv) + (-(_w66*w_ba)))
    _w97 = (w_sv + (-(_w69*w_ba)))
    _w98 = (_w78*_w97)
    _w99 = (_w75*w_ba)
    _w100 = (_w78*Kd)
    _w101 = ((-_w93) + (-w_jd))
    _w102 = (_w101*_w78)
    _w103 = (_w1*_w55)
    _w104 = (_w0*(_w83 + (_w56*_w81)))
    _w105 = (_w86 + (_w104*w_ba))
    _w106 = (-_w105)
    _w107 = (_w106*Ki)
    _w108 = (_w107 > 0.0)
    _w109 = (_w107 < 0.0)
    _w110 = (_w88 + (_w104*Ks_ba) + (-(_w100*((-_w105) + (-ef)))) + (-(_w106*Kp)))
    _w111 = (xv_max <= _w110)
    _w112 = (xv_max <= (-_w110))
    _w113 = (_w0*(_w83 + (_w56*_w82)))
    _w114 = (_w86 + (_w113*w_ba))
    _w115 = (-_w114)
    _w116 = (_w115*Ki)
    _w117 = (_w116 > 0.0)
    _w118 = (_w116 < 0.0)
    _w119 = (_w88 + (_w113*Ks_ba) + (-(_w100*((-_w114) + (-ef)))) + (-(_w115*Kp)))
    _w120 = (xv_max <= _w119)
    _w121 = (xv_max <= (-_w119))
    _w122 = ca.if_else(_w37, ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w108, _w109), ca.logic_or(_w108, _w111)), ca.logic_or(_w109, _w112)), ca.logic_or(_w111, _w112)), ca.logic_and(ca.logic_and(ca.logic_and(ca.logic_or(_w117, _w118), ca.logic_or(_w117, _w120)), ca.logic_or(_w118, _w121)), ca.logic_or(_w120, _w121)))
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(_w52, _w58, _w66, _w69, _w75, _w58, 0.0, 0.0),
        ca.horzcat((_w51*_w76), (_w76*((-_w57) + (-k2))), (_w65*_w76), (_w76*((-_w68) + (-c2))), (-(_w74*_w76)), (-(_w57*_w76)), 0.0, 0.0),
        ca.horzcat((_w91*((-Ks_bd) + (-Ks_st) + (_w77*Kp) + (-(_w52*Ks_ba)) + (_w77*_w78*Kd))), (_w91*(_w92 + Ks_st + (_w94*Kp) + (_w95*Kd))), (_w91*((-Ks_bv) + (-Ks_sv) + (_w96*Kp) + (-(_w66*Ks_ba)) + (_w78*_w96*Kd))), (_w91*(Ks_sv + (_w97*Kp) + (_w98*Kd) + (-(_w69*Ks_ba)))), (_w79*((-1.0) + (_w90*((-(_w100*_w99)) + (-(_w75*Ks_ba)) + (-(_w99*Kp)))))), (_w91*(_w92 + (-Ks_jd) + (_w101*Kp) + (_w102*Kd))), (_w91*Ki), (-(_w100*_w91))),
        ca.horzcat((_w1*_w50), _w103, (_w1*_w64), (_w1*_w67), (_w1*_w73), _w103, 0.0, 0.0),
        ca.horzcat(ca.if_else(_w122, 0.0, _w77), ca.if_else(_w122, 0.0, _w94), ca.if_else(_w122, 0.0, _w96), ca.if_else(_w122, 0.0, _w97), ca.if_else(_w122, 0.0, (-_w99)), ca.if_else(_w122, 0.0, _w101), 0.0, 0.0),
        ca.horzcat((_w77*_w78), _w95, (_w78*_w96), _w98, (-(_w78*_w99)), _w102, 0.0, (-_w78)))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat((_w76*k2), (_w76*c2), 0.0),
        ca.horzcat(0.0, 0.0, (_w91*(_w100 + Kp))),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, ca.if_else(_w122, 0.0, 1.0)),
        ca.horzcat(0.0, 0.0, _w78))
    return ca.Function(
        'quarter_active_servo_pid_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck(tables=None):
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 38)
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    xv = _x[4]
    d = _x[5]
    xi = _x[6]
    ef = _x[7]
    y = _u[0]
    y_dot = _u[1]
    r = _u[2]
    m1 = _p[0]
    m2 = _p[1]
    k1 = _p[2]
    c1 = _p[3]
    k2 = _p[4]
    c2 = _p[5]
    Ps = _p[6]
    Pr = _p[7]
    rho_oil = _p[8]
    Cd_v = _p[9]
    w_v = _p[10]
    xv_max = _p[11]
    tau_v = _p[12]
    Aj = _p[13]
    g = _p[14]
    dp_eps = _p[15]
    Kp = _p[16]
    Ki = _p[17]
    Kd = _p[18]
    tau_f = _p[19]
    w_bd = _p[20]
    w_bv = _p[21]
    w_st = _p[22]
    w_sv = _p[23]
    w_ba = _p[24]
    w_jd = _p[25]
    Ks_ba = _p[26]
    Ks_bv = _p[27]
    Ks_bd = _p[28]
    Ks_st = _p[29]
    Ks_sv = _p[30]
    Ks_jd = _p[31]
    sn_ba = _p[32]
    sn_bv = _p[33]
    sn_bd = _p[34]
    sn_st = _p[35]
    sn_sv = _p[36]
    sn_jd = _p[37]
    _w0 = (-c1)
    _w1 = (-k1)
    _w2 = (d*k1)
    _w3 = (1.0/Aj)
    _w4 = (1.0/rho_oil)
    _w5 = (Cd_v*w_v*xv*ca.sqrt(2.0)*ca.sqrt(_w4))
    _w6 = (_w5*c1/(ca.constpow(Aj, 2)))
    _w7 = (_w3*g*m1)
    _w8 = (2.0*_w7)
    _w9 = (2.0*_w4*ca.constpow(Cd_v, 2)*ca.constpow(c1, 2)*ca.constpow(w_v, 2)*ca.constpow(xv, 2)/(ca.constpow(Aj, 4)))
    _w10 = (_w3*((c1*(z2_dot + (-z1_dot))) + (k1*(d + z2 + (-z1)))))
    _w11 = (2.0*_w10)
    _w12 = ca.constpow(dp_eps, 2)
    _w13 = (_w10 + _w7)
    _w14 = ca.sqrt((_w12 + ca.constpow((Ps + (-_w13)), 2)))
    _w15 = ((1.0/2.0)*_w7)
    _w16 = ((1.0/2.0)*_w10)
    _w17 = (2.0*_w5)
    _w18 = ca.sqrt((_w12 + ca.constpow((_w13 + (-Pr)), 2)))
    _w19 = (_w3*c1*ca.if_else((xv >= 0.0), (_w17*(((1.0/2.0)*_w14) + ((1.0/2.0)*Ps) + (-_w15) + (-_w16))/((_w6 + ca.sqrt((_w9 + (-_w11) + (-_w8) + (2.0*_w14) + (2.0*Ps)))))), (_w17*(_w15 + _w16 + ((1.0/2.0)*_w18) + ((-1.0/2.0)*Pr))/((ca.sqrt((_w11 + _w8 + _w9 + ((-2.0)*Pr) + (2.0*_w18))) + (-_w6))))))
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
        (_w19 + _w2),
        ((-_w19) + (-_w2) + (c2*y_dot) + (k2*y)))
    return ca.Function(
        'quarter_active_servo_pid_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
