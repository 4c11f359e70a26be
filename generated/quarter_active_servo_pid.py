# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_active_servo_pid
# derivation-sha256: 842b3294b93db3b9dcfd9cdce10bcdf44f6949482b94dd6f45bb2cb2f08b3dfe
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 1
"""Linear quarter aircraft with a servo-hydraulic series jack and PID control (SPEC §3.3 b, §3.4).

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

Parameters p (24):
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

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_active_servo_pid'
TITLE = 'Linear quarter aircraft with a servo-hydraulic series jack and PID control (SPEC §3.3 b, §3.4)'
DERIVATION_SHA256 = '842b3294b93db3b9dcfd9cdce10bcdf44f6949482b94dd6f45bb2cb2f08b3dfe'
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
)
EXTRA = {'actuator': 'servo', 'command_unit': 'm', 'limit': 'xv_max'}


def build_dynamics():
    """Named CasADi Function ``f(t, x, u, p) -> (xdot, <outputs>)``."""
    _t = ca.SX.sym('t', 1)
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 24)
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
    t = _t[0]
    _w0 = (1.0/m1)
    _w1 = (1.0/Aj)
    _w2 = ca.power(Aj, (-2.0))
    _w3 = (1.0/rho_oil)
    _w4 = (Cd_v*w_v*xv*ca.sqrt(2.0)*ca.sqrt(_w3))
    _w5 = (_w4*c1)
    _w6 = (_w2*_w5)
    _w7 = ca.constpow(dp_eps, 2)
    _w8 = (z1_dot + (-z2_dot))
    _w9 = (_w1*((k1*(d + z2 + (-z1))) + (-(_w8*c1))))
    _w10 = (g*m1)
    _w11 = (_w1*_w10)
    _w12 = (_w11 + _w9)
    _w13 = ca.sqrt((_w7 + ca.constpow((Ps + (-_w12)), 2)))
    _w14 = (2.0*_w9)
    _w15 = (2.0*Ps)
    _w16 = (2.0*_w11)
    _w17 = ca.constpow(c1, 2)
    _w18 = (2.0*_w17*_w3*ca.constpow(Cd_v, 2)*ca.constpow(w_v, 2)*ca.constpow(xv, 2)/(ca.constpow(Aj, 4)))
    _w19 = (_w15 + _w18 + (-_w16))
    _w20 = ((1.0/2.0)*_w11)
    _w21 = ((1.0/2.0)*_w9)
    _w22 = (2.0*_w4)
    _w23 = (xv >= 0.0)
    _w24 = (-_w6)
    _w25 = ca.sqrt((_w7 + ca.constpow((_w12 + (-Pr)), 2)))
    _w26 = (2.0*Pr)
    _w27 = (_w16 + _w18 + (-_w26))
    _w28 = (_w1*ca.if_else(_w23, (_w22*(((1.0/2.0)*_w13) + ((1.0/2.0)*Ps) + (-_w20) + (-_w21))/((_w6 + ca.sqrt((_w19 + (-_w14) + (2.0*_w13)))))), (_w22*(_w20 + _w21 + ((1.0/2.0)*_w25) + ((-1.0/2.0)*Pr))/((_w24 + ca.sqrt((_w14 + _w27 + (2.0*_w25))))))))
    _w29 = (c1*z2_dot)
    _w30 = (d*k1)
    _w31 = (k1*z2)
    _w32 = (c1*z1_dot)
    _w33 = (k1*z1)
    _w34 = (_w29 + _w30 + _w31 + (-_w32) + (-_w33))
    _w35 = (_w34 + (_w28*c1))
    _w36 = (1.0/m2)
    _w37 = (c2*z2_dot)
    _w38 = (k2*z2)
    _w39 = (-xv_max)
    _w40 = (Ki*xi)
    _w41 = (-z2)
    _w42 = (_w41 + z1)
    _w43 = (w_bd*z1)
    _w44 = (w_bv*z1_dot)
    _w45 = (_w43 + _w44)
    _w46 = (_w45 + (-r) + (_w42*w_st) + (_w8*w_sv))
    _w47 = (-_w46)
    _w48 = (1.0/tau_f)
    _w49 = (_w48*((-_w46) + (-ef)))
    _w50 = (_w40 + (_w47*Kp) + (_w49*Kd))
    _w51 = (_w1*_w29)
    _w52 = (_w1*_w30)
    _w53 = (_w1*_w31)
    _w54 = (_w1*_w32)
    _w55 = (_w1*_w33)
    _w56 = (_w17*_w2)
    _w57 = (_w2*ca.constpow(k1, 2))
    _w58 = (2.0*_w57*z1)
    _w59 = (2.0*_w2)
    _w60 = (_w32*_w59)
    _w61 = (_w33*_w59)
    _w62 = (_w29*_w59)
    _w63 = (_w10*_w59)
    _w64 = (_w7 + (_w10*_w62) + (_w30*_w62) + (_w30*_w63) + (_w31*_w62) + (_w31*_w63) + (_w33*_w60) + (_w56*ca.constpow(z1_dot, 2)) + (_w56*ca.constpow(z2_dot, 2)) + (_w57*ca.constpow(d, 2)) + (_w57*ca.constpow(z1, 2)) + (_w57*ca.constpow(z2, 2)) + (-(_w10*_w60)) + (-(_w10*_w61)) + (-(_w29*_w61)) + (-(_w30*_w60)) + (-(_w31*_w60)) + (-(_w58*d)) + (-(_w58*z2)) + (_w2*ca.constpow(g, 2)*ca.constpow(m1, 2)) + ((-2.0)*_w56*z1_dot*z2_dot) + (2.0*_w57*d*z2))
    _w65 = ca.sqrt((_w64 + ca.constpow(Ps, 2) + (_w15*_w54) + (_w15*_w55) + (-(_w11*_w15)) + (-(_w15*_w51)) + (-(_w15*_w52)) + (-(_w15*_w53))))
    _w66 = (2.0*_w51)
    _w67 = (2.0*_w52)
    _w68 = (2.0*_w53)
    _w69 = (2.0*_w54)
    _w70 = (2.0*_w55)
    _w71 = ca.sqrt((_w19 + _w69 + _w70 + (-_w66) + (-_w67) + (-_w68) + (2.0*_w65)))
    _w72 = (_w4/((_w6 + _w71)))
    _w73 = (_w1*_w5)
    _w74 = (_w4/((_w73 + (_w71*Aj))))
    _w75 = ca.sqrt((_w64 + ca.constpow(Pr, 2) + (_w26*_w54) + (_w26*_w55) + (-(_w11*_w26)) + (-(_w26*_w51)) + (-(_w26*_w52)) + (-(_w26*_w53))))
    _w76 = ca.sqrt((_w27 + _w66 + _w67 + _w68 + (-_w69) + (-_w70) + (2.0*_w75)))
    _w77 = (_w4/((_w24 + _w76)))
    _w78 = (_w4/(((-_w73) + (_w76*Aj))))
    _w79 = ca.if_else(_w23, ((_w32*_w74) + (_w33*_w74) + (_w65*_w72) + (_w72*Ps) + (-(_w10*_w74)) + (-(_w29*_w74)) + (-(_w30*_w74)) + (-(_w31*_w74))), ((_w10*_w78) + (_w29*_w78) + (_w30*_w78) + (_w31*_w78) + (_w75*_w77) + (-(_w32*_w78)) + (-(_w33*_w78)) + (-(_w77*Pr))))
    _w80 = (_w79*c1)
    _w81 = (_w1*_w80)
    _w82 = (_w34 + _w81)
    _w83 = (w_st*z1)
    _w84 = (w_sv*z1_dot)
    _w85 = (_w48*Kd)
    _w86 = (_w40 + (Kp*r) + (-(_w43*_w85)) + (-(_w43*Kp)) + (-(_w44*_w85)) + (-(_w44*Kp)) + (-(_w83*_w85)) + (-(_w83*Kp)) + (-(_w84*_w85)) + (-(_w84*Kp)) + (-(_w85*ef)) + (_w48*Kd*r) + (Kp*w_st*z2) + (Kp*w_sv*z2_dot) + (_w48*Kd*w_st*z2) + (_w48*Kd*w_sv*z2_dot))
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        (_w0*_w35),
        (_w36*((-_w35) + (-_w37) + (-_w38) + (c2*y_dot) + (k2*y))),
        (((-xv) + ca.fmin(xv_max, ca.fmax(_w39, _w50)))/(tau_v)),
        _w28,
        ca.if_else(ca.logic_or(ca.logic_and((_w46 < 0.0), (_w50 >= xv_max)), ca.logic_and((_w46 > 0.0), (_w50 <= (-xv_max)))), 0.0, _w47),
        _w49)
    body_acceleration = ((_w0*_w29) + (_w0*_w30) + (_w0*_w31) + (_w0*_w81) + (-(_w0*_w32)) + (-(_w0*_w33)))
    wheel_acceleration = ((-(_w29*_w36)) + (-(_w30*_w36)) + (-(_w31*_w36)) + (-(_w36*_w37)) + (-(_w36*_w38)) + (-(_w36*_w81)) + (_w36*c1*z1_dot) + (_w36*c2*y_dot) + (_w36*k1*z1) + (_w36*k2*y))
    stroke = _w42
    strut_force = _w82
    tyre_force = ((-_w37) + (-_w38) + (c2*y_dot) + (k2*y))
    tyre_deflection = (_w41 + y)
    actuator_force = _w82
    jack_flow = _w79
    jack_pressure = (_w11 + _w51 + _w52 + _w53 + (-_w54) + (-_w55) + (_w2*_w80))
    spool = xv
    jack_extension = d
    control = ca.fmin(xv_max, ca.fmax(_w39, _w86))
    control_raw = _w86
    measured = (_w45 + _w83 + _w84 + (-(w_st*z2)) + (-(w_sv*z2_dot)))
    return ca.Function(
        'quarter_active_servo_pid',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, strut_force, tyre_force, tyre_deflection, actuator_force, jack_flow, jack_pressure, spool, jack_extension, control, control_raw, measured],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'strut_force', 'tyre_force', 'tyre_deflection', 'actuator_force', 'jack_flow', 'jack_pressure', 'spool', 'jack_extension', 'control', 'control_raw', 'measured'],
    )


def build_jacobians():
    """Named CasADi Function ``(x, u, p) -> (A, B)``: the symbolic Jacobians of xdot."""
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 24)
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
    _w52 = (_w26*_w44)
    _w53 = (_w52*xv)
    _w54 = ca.if_else(_w37, ((_w29*_w36) + ((-2.0)*_w12*_w13*_w15*_w25*Cd_v*w_v*xv)), ((_w41*_w53) + (-(_w45*_w49))))
    _w55 = (_w1*c1)
    _w56 = (k1 + (_w54*_w55))
    _w57 = (_w0*_w56)
    _w58 = ((1.0/2.0)*_w55)
    _w59 = (_w58 + (_w11*_w58))
    _w60 = (_w55 + (_w11*_w55))
    _w61 = (_w58 + (_w40*_w58))
    _w62 = (_w55 + (_w40*_w55))
    _w63 = ca.if_else(_w37, ((_w28*_w59) + (-(_w36*_w60))), ((_w49*_w62) + ((-2.0)*_w13*_w15*_w44*_w61*Cd_v*w_v*xv)))
    _w64 = (c1 + (-(_w1*_w63*c1)))
    _w65 = ca.if_else(_w37, ((_w36*_w60) + ((-2.0)*_w13*_w15*_w25*_w59*Cd_v*w_v*xv)), ((_w53*_w61) + (-(_w49*_w62))))
    _w66 = (c1 + (_w55*_w65))
    _w67 = (_w20*xv)
    _w68 = ca.if_else(_w37, ((_w27*_w33) + (_w35*((-_w17) + (-(_w30*_w67))))), ((_w47*_w52) + (_w48*(_w17 + (-(_w46*_w67))))))
    _w69 = (_w55*_w68)
    _w70 = (1.0/m2)
    _w71 = ((-w_bd) + (-w_st))
    _w72 = (1.0/tau_f)
    _w73 = (_w71*_w72)
    _w74 = (1.0/tau_v)
    _w75 = ((-r) + (_w5*w_sv) + (w_bd*z1) + (w_bv*z1_dot) + (w_st*(z1 + (-z2))))
    _w76 = (_w72*Kd)
    _w77 = ((_w76*((-_w75) + (-ef))) + (Ki*xi) + (-(_w75*Kp)))
    _w78 = (_w74*ca.if_else((_w77 + xv_max) > 0, 1.0, ca.if_else((_w77 + xv_max) < 0, 0.0, (1.0/2.0)))*ca.if_else((xv_max + (-ca.fmax(_w77, (-xv_max)))) > 0, 1.0, ca.if_else((xv_max + (-ca.fmax(_w77, (-xv_max)))) < 0, 0.0, (1.0/2.0))))
    _w79 = (_w72*w_st)
    _w80 = ((-w_bv) + (-w_sv))
    _w81 = (_w72*_w80)
    _w82 = (_w72*w_sv)
    _w83 = (_w1*_w54)
    _w84 = ca.logic_or(ca.logic_and((_w75 < 0.0), (xv_max <= _w77)), ca.logic_and((_w75 > 0.0), (xv_max <= (-_w77))))
    A = ca.vertcat(
        ca.horzcat(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
        ca.horzcat((-(_w0*_w51)), _w57, (-(_w0*_w64)), (_w0*_w66), (_w0*_w69), _w57, 0.0, 0.0),
        ca.horzcat((_w51*_w70), (_w70*((-_w56) + (-k2))), (_w64*_w70), (_w70*((-_w66) + (-c2))), (-(_w69*_w70)), (-(_w56*_w70)), 0.0, 0.0),
        ca.horzcat((_w78*((_w71*Kp) + (_w73*Kd))), (_w78*((_w79*Kd) + (Kp*w_st))), (_w78*((_w80*Kp) + (_w81*Kd))), (_w78*((_w82*Kd) + (Kp*w_sv))), (-_w74), 0.0, (_w78*Ki), (-(_w76*_w78))),
        ca.horzcat((_w1*_w50), _w83, (_w1*_w63), (_w1*_w65), (_w1*_w68), _w83, 0.0, 0.0),
        ca.horzcat(ca.if_else(_w84, 0.0, _w71), ca.if_else(_w84, 0.0, w_st), ca.if_else(_w84, 0.0, _w80), ca.if_else(_w84, 0.0, w_sv), 0.0, 0.0, 0.0, 0.0),
        ca.horzcat(_w73, _w79, _w81, _w82, 0.0, 0.0, 0.0, (-_w72)))
    B = ca.vertcat(
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat((_w70*k2), (_w70*c2), 0.0),
        ca.horzcat(0.0, 0.0, (_w78*(_w76 + Kp))),
        ca.horzcat(0.0, 0.0, 0.0),
        ca.horzcat(0.0, 0.0, ca.if_else(_w84, 0.0, 1.0)),
        ca.horzcat(0.0, 0.0, _w72))
    return ca.Function(
        'quarter_active_servo_pid_jacobians',
        [_x, _u, _p],
        [A, B],
        ['x', 'u', 'p'],
        ['A', 'B'],
    )


def build_mck():
    """Named CasADi Function ``(x, u, p) -> (M, C, K, F)``: M q'' + C q' + K q = F."""
    _x = ca.SX.sym('x', 8)
    _u = ca.SX.sym('u', 3)
    _p = ca.SX.sym('p', 24)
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
    _w0 = (-c1)
    _w1 = (-k1)
    _w2 = ((c1*d_dot) + (d*k1))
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
        _w2,
        ((-_w2) + (c2*y_dot) + (k2*y)))
    return ca.Function(
        'quarter_active_servo_pid_mck',
        [_x, _u, _p],
        [M, C, K, F],
        ['x', 'u', 'p'],
        ['M', 'C', 'K', 'F'],
    )
