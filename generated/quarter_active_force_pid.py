# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_active_force_pid
# derivation-sha256: a8fdd707e04ae15a622a0c7fe7a175316a5696564b888c4175d2f48c06fb7604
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

Parameters p (16 scalars):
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

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_active_force_pid'
TITLE = 'Linear quarter aircraft with a parallel force actuator and PID control'
DERIVATION_SHA256 = 'a8fdd707e04ae15a622a0c7fe7a175316a5696564b888c4175d2f48c06fb7604'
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
    'Kp': (0.0, '>= 0', 'assumed: 0 = passive gear; tuned by ziegler_nichols / optimise_pid'),
    'Ki': (0.0, '>= 0', 'assumed: 0 = passive gear'),
    'Kd': (0.0, '>= 0', 'assumed: 0 = passive gear'),
    'tau_f': (0.002, '> 0', 'assumed: derivative filter 10x faster than the spool'),
    'w_bd': (1.0, 'finite', 'assumed: the default feedback is the body displacement'),
    'w_bv': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_st': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
    'w_sv': (0.0, 'finite', 'assumed: one measured signal at a time, body displacement by default'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
}
#: default knot count per table
TABLE_SIZES = {}
ALIASES = ('active_force_pid',)
KIND = 'quarter'
TRAITS = ('pid',)
EXTRA = {'actuator': 'force', 'command_unit': 'N', 'limit': 'Fa_max', 'limits': {'stroke_m': 0.4, 'parameters': {'m1': (100.0, 200000.0, "a light aircraft's main-gear share (about a third of 300 kg) up to the heaviest transport-aircraft gear (A380 body gear: 575 t x 0.95 x 6/20 wheels = 1.6e5 kg)")}}}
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
    'A': '\\left[\\begin{matrix}0 & 0 & 1 & 0 & 0 & 0 & 0\\\\0 & 0 & 0 & 1 & 0 & 0 & 0\\\\- \\frac{k_{1}}{m_{1}} & \\frac{k_{1}}{m_{1}} & - \\frac{c_{1}}{m_{1}} & \\frac{c_{1}}{m_{1}} & \\frac{1}{m_{1}} & 0 & 0\\\\\\frac{k_{1}}{m_{2}} & \\frac{- k_{1} - k_{2}}{m_{2}} & \\frac{c_{1}}{m_{2}} & \\frac{- c_{1} - c_{2}}{m_{2}} & - \\frac{1}{m_{2}} & 0 & 0\\\\\\frac{\\left(\\frac{Kd \\left(- w_{bd} - w_{st}\\right)}{\\tau_{f}} + Kp \\left(- w_{bd} - w_{st}\\right)\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)}{\\tau_{a}} & \\frac{\\left(\\frac{Kd w_{st}}{\\tau_{f}} + Kp w_{st}\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)}{\\tau_{a}} & \\frac{\\left(\\frac{Kd \\left(- w_{bv} - w_{sv}\\right)}{\\tau_{f}} + Kp \\left(- w_{bv} - w_{sv}\\right)\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)}{\\tau_{a}} & \\frac{\\left(\\frac{Kd w_{sv}}{\\tau_{f}} + Kp w_{sv}\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)}{\\tau_{a}} & - \\frac{1}{\\tau_{a}} & \\frac{Ki \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)}{\\tau_{a}} & - \\frac{Kd \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)}{\\tau_{a} \\tau_{f}}\\\\\\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) > 0\\right) \\vee \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) < 0\\right) \\\\- w_{bd} - w_{st} & \\text{otherwise} \\end{cases} & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) > 0\\right) \\vee \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) < 0\\right) \\\\w_{st} & \\text{otherwise} \\end{cases} & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) > 0\\right) \\vee \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) < 0\\right) \\\\- w_{bv} - w_{sv} & \\text{otherwise} \\end{cases} & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) > 0\\right) \\vee \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) < 0\\right) \\\\w_{sv} & \\text{otherwise} \\end{cases} & 0 & 0 & 0\\\\\\frac{- w_{bd} - w_{st}}{\\tau_{f}} & \\frac{w_{st}}{\\tau_{f}} & \\frac{- w_{bv} - w_{sv}}{\\tau_{f}} & \\frac{w_{sv}}{\\tau_{f}} & 0 & 0 & - \\frac{1}{\\tau_{f}}\\end{matrix}\\right]',
    'B': '\\left[\\begin{matrix}0 & 0 & 0\\\\0 & 0 & 0\\\\0 & 0 & 0\\\\\\frac{k_{2}}{m_{2}} & \\frac{c_{2}}{m_{2}} & 0\\\\0 & 0 & \\frac{\\left(\\frac{Kd}{\\tau_{f}} + Kp\\right) \\theta\\left(Fa_{max} - \\max\\left(- Fa_{max}, \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)\\right) \\theta\\left(Fa_{max} + \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)\\right)}{\\tau_{a}}\\\\0 & 0 & \\begin{cases} 0 & \\text{for}\\: \\left(Fa_{max} \\leq - \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} - Ki \\xi - Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) > 0\\right) \\vee \\left(Fa_{max} \\leq \\frac{Kd \\left(- ef + r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right)}{\\tau_{f}} + Ki \\xi + Kp \\left(r - w_{bd} z_{1} - w_{bv} \\dot{z_{1}} - w_{st} \\left(z_{1} - z_{2}\\right) - w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right)\\right) \\wedge - r + w_{bd} z_{1} + w_{bv} \\dot{z_{1}} + w_{st} \\left(z_{1} - z_{2}\\right) + w_{sv} \\left(\\dot{z_{1}} - \\dot{z_{2}}\\right) < 0\\right) \\\\1 & \\text{otherwise} \\end{cases}\\\\0 & 0 & \\frac{1}{\\tau_{f}}\\end{matrix}\\right]',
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
    _p = ca.SX.sym('p', 16)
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
    _w9 = (-Fa_max)
    _w10 = (Ki*xi)
    _w11 = (-z2)
    _w12 = (_w11 + z1)
    _w13 = (w_bd*z1)
    _w14 = (w_bv*z1_dot)
    _w15 = (_w13 + _w14)
    _w16 = (_w15 + (-r) + (_w12*w_st) + (w_sv*(z1_dot + (-z2_dot))))
    _w17 = (-_w16)
    _w18 = (1.0/tau_f)
    _w19 = (_w18*((-_w16) + (-ef)))
    _w20 = (_w10 + (_w17*Kp) + (_w19*Kd))
    _w21 = (w_st*z1)
    _w22 = (w_sv*z1_dot)
    _w23 = (_w18*Kd)
    _w24 = (_w10 + (Kp*r) + (-(_w13*_w23)) + (-(_w13*Kp)) + (-(_w14*_w23)) + (-(_w14*Kp)) + (-(_w21*_w23)) + (-(_w21*Kp)) + (-(_w22*_w23)) + (-(_w22*Kp)) + (-(_w23*ef)) + (_w18*Kd*r) + (Kp*w_st*z2) + (Kp*w_sv*z2_dot) + (_w18*Kd*w_st*z2) + (_w18*Kd*w_sv*z2_dot))
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        (_w0*_w5),
        (_w6*((-_w5) + (-_w7) + (-_w8) + (c2*y_dot) + (k2*y))),
        (((-Fa) + ca.fmin(Fa_max, ca.fmax(_w20, _w9)))/(tau_a)),
        ca.if_else(ca.logic_or(ca.logic_and((Fa_max <= (-_w20)), (_w16 > 0.0)), ca.logic_and((Fa_max <= _w20), (_w16 < 0.0))), 0.0, _w17),
        _w19)
    body_acceleration = ((_w0*_w1) + (_w0*_w2) + (_w0*Fa) + (-(_w0*_w3)) + (-(_w0*_w4)))
    wheel_acceleration = ((-(_w1*_w6)) + (-(_w2*_w6)) + (-(_w6*_w7)) + (-(_w6*_w8)) + (-(_w6*Fa)) + (_w6*c1*z1_dot) + (_w6*c2*y_dot) + (_w6*k1*z1) + (_w6*k2*y))
    stroke = _w12
    strut_force = (_w1 + _w2 + (-_w3) + (-_w4))
    tyre_force = ((-_w7) + (-_w8) + (c2*y_dot) + (k2*y))
    tyre_deflection = (_w11 + y)
    actuator_force = Fa
    control = ca.fmin(Fa_max, ca.fmax(_w24, _w9))
    control_raw = _w24
    measured = (_w15 + _w21 + _w22 + (-(w_st*z2)) + (-(w_sv*z2_dot)))
    return ca.Function(
        'quarter_active_force_pid',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, strut_force, tyre_force, tyre_deflection, actuator_force, control, control_raw, measured],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection', 'actuator_force', 'control', 'control_raw', 'measured'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    table_sizes(tables)
    _x = ca.SX.sym('x', 7)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 16)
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
    _w0 = (1.0/m1)
    _w1 = (_w0*k1)
    _w2 = (_w0*c1)
    _w3 = (1.0/m2)
    _w4 = ((-w_bd) + (-w_st))
    _w5 = (1.0/tau_f)
    _w6 = (_w4*_w5)
    _w7 = (1.0/tau_a)
    _w8 = ((-r) + (w_bd*z1) + (w_bv*z1_dot) + (w_st*(z1 + (-z2))) + (w_sv*(z1_dot + (-z2_dot))))
    _w9 = (_w5*Kd)
    _w10 = ((_w9*((-_w8) + (-ef))) + (Ki*xi) + (-(_w8*Kp)))
    _w11 = (_w7*ca.if_else((_w10 + Fa_max) > 0, 1.0, ca.if_else((_w10 + Fa_max) < 0, 0.0, (1.0/2.0)))*ca.if_else((Fa_max + (-ca.fmax(_w10, (-Fa_max)))) > 0, 1.0, ca.if_else((Fa_max + (-ca.fmax(_w10, (-Fa_max)))) < 0, 0.0, (1.0/2.0))))
    _w12 = (_w5*w_st)
    _w13 = ((-w_bv) + (-w_sv))
    _w14 = (_w13*_w5)
    _w15 = (_w5*w_sv)
    _w16 = ca.logic_or(ca.logic_and((Fa_max <= (-_w10)), (_w8 > 0.0)), ca.logic_and((Fa_max <= _w10), (_w8 < 0.0)))
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        ca.horzcat((-_w1), _w1, (-_w2), _w2, _w0, 0.0, 0.0),
        ca.horzcat((_w3*k1), (_w3*((-k1) + (-k2))), (_w3*c1), (_w3*((-c1) + (-c2))), (-_w3), 0.0, 0.0),
        ca.horzcat((_w11*((_w4*Kp) + (_w6*Kd))), (_w11*((_w12*Kd) + (Kp*w_st))), (_w11*((_w13*Kp) + (_w14*Kd))), (_w11*((_w15*Kd) + (Kp*w_sv))), (-_w7), (_w11*Ki), (-(_w11*_w9))),
        ca.horzcat(ca.if_else(_w16, 0.0, _w4), ca.if_else(_w16, 0.0, w_st), ca.if_else(_w16, 0.0, _w13), ca.if_else(_w16, 0.0, w_sv), 0.0, 0.0, 0.0),
        ca.horzcat(_w6, _w12, _w14, _w15, 0.0, 0.0, (-_w5)))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat((_w3*k2), (_w3*c2), 0.0),
        ca.horzcat(0.0, 0.0, (_w11*(_w9 + Kp))),
        ca.horzcat(0.0, 0.0, ca.if_else(_w16, 0.0, 1.0)),
        ca.horzcat(0.0, 0.0, _w5))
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
    _p = ca.SX.sym('p', 16)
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
