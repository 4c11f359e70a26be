# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_nonlinear_two_stage
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Nonlinear quarter aircraft with a two-stage (double-chamber) oleo-pneumatic strut.

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['quarter_nonlinear_two_stage']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (10):
    0   z1               [m]  sprung mass: vertical displacement
    1   z2               [m]  unsprung mass: vertical displacement
    2   z1_dot           [m/s]  rate of z1
    3   z2_dot           [m/s]  rate of z2
    4   E_orifice        [J]  energy dissipated by the compression orifice and pin
    5   E_recoil         [J]  energy dissipated by the recoil orifice
    6   E_friction       [J]  energy dissipated by strut friction
    7   E_tyre_damping   [J]  energy dissipated in the tyre
    8   E_stop_damping   [J]  energy dissipated by the end-stop dampers
    9   E_bearing        [J]  energy dissipated by the bearing friction

Inputs u (2):
    0   y                [m]  runway elevation under the tyre
    1   y_dot            [m/s]  runway elevation rate under the tyre

Parameters p (36 scalars, then the table knots):
    0   m1               [kg]  sprung mass (aircraft body share)
    1   m2               [kg]  unsprung mass (wheel, axle, lower strut)
    2   P0               [Pa]  gas pressure at full extension
    3   Aa               [m^2]  air (pneumatic) piston area
    4   V0               [m^3]  gas volume at full extension
    5   n                [1]  polytropic exponent
    6   P0_2             [Pa]  second-chamber charge pressure (floating piston seated below it)
    7   V0_2             [m^3]  second-chamber gas volume at its charge pressure
    8   A_2              [m^2]  floating-piston area
    9   n_2              [1]  second-chamber polytropic exponent
    10  u_max            [m]  floating-piston travel at its mechanical stop
    11  w_2              [m]  regularisation width of the floating piston's seat and stop
    12  alpha            [rad]  strut inclination from the vertical in the plane of the drop
    13  rho              [kg/m^3]  oil density (0 switches orifice damping off)
    14  Ah               [m^2]  hydraulic piston area
    15  Cd               [1]  orifice discharge coefficient
    16  Ao               [m^2]  orifice area without metering pin
    17  recoil           [1]  recoil orifice switch: 1 = the recoil orifice Ar acts while the strut extends
    18  Ar               [m^2]  recoil (rebound) orifice area
    19  Cdr              [1]  recoil orifice discharge coefficient
    20  v_eps            [m/s]  friction smoothing velocity
    21  mu               [1]  strut friction coefficient (times air-spring force)
    22  kstop            [N/m]  end-stop stiffness
    23  cstop            [N*s/m]  end-stop damping
    24  s_max            [m]  stroke at bottoming
    25  mu_b             [1]  bearing friction coefficient
    26  a_b              [m]  axle below the lower bearing at full extension
    27  b_b              [m]  bearing spacing at full extension
    28  d_ax             [m]  axle offset from the strut axis (positive adds to the tyre's normal moment)
    29  k2               [N/m]  tyre stiffness
    30  c2               [N*s/m]  tyre damping
    31  k2q              [N/m^2]  tyre curve quadratic coefficient (load k2 d + k2q d^2 + k2c d^3)
    32  k2c              [N/m^3]  tyre curve cubic coefficient
    33  tyre_table       [1]  tyre curve switch: 1 = the table tyre_d/tyre_f instead of the polynomial
    34  g                [m/s^2]  gravitational acceleration
    35  lam              [1]  wing lift ratio lambda (lift = lam * m1 * g)

Tables (any knot count N >= 2: its x column, then its y column, in p after the scalars):
    pin      pin_s [m] -> pin_a [m^2]: metering-pin cross-section area (10 knots by default, constant beyond the last)
    tyre     tyre_d [m] -> tyre_f [N]: tyre curve table static load (2 knots by default, linear beyond the last)

Outputs of build_dynamics() besides ``xdot``:
    0   body_acceleration [m/s^2]  sprung-mass acceleration z1''
    1   wheel_acceleration [m/s^2]  unsprung-mass acceleration z2''
    2   stroke           [m]  strut stroke s = (z2 - z1)/cos(alpha) from full extension (compression positive)
    3   stroke_rate      [m/s]  stroke rate s' = (z2' - z1')/cos(alpha)
    4   strut_force      [N]  axial strut force Fs = Fair + Fh + Ff + Fstop (+ bearing friction), compression positive
    5   air_spring_force [N]  polytropic air-spring force Fair
    6   orifice_force    [N]  orifice damping force Fh
    7   friction_force   [N]  seal friction force Ff
    8   stop_force       [N]  end-stop force (top-out < 0, bottoming > 0)
    9   orifice_area     [m^2]  net orifice area Ao - Ap(s)
    10  tyre_force       [N]  one-sided tyre force Ft >= 0
    11  tyre_deflection  [m]  tyre deflection y - z2 (negative: airborne)
    12  tyre_energy      [J]  energy stored by the tyre's static curve (0 airborne)
    13  gas_energy       [J]  gas energy stored (every chamber), 0 at full extension
    14  kinetic_energy   [J]  kinetic energy of body and wheel (the wheel's sideways, fore-aft and rotational motion included)
    15  bearing_friction_force [N]  bearing friction force mu_b (|N1| + |N2|) tanh(s'/v_eps)
    16  bearing_lower    [N]  lower (fixed) bearing reaction N1
    17  bearing_upper    [N]  upper (sliding) bearing reaction N2
    18  gas_pressure     [Pa]  first-chamber gas pressure
    19  piston_travel    [m]  floating-piston travel u of the second chamber
    20  onset_stroke     [m]  stroke at which the second chamber joins

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_nonlinear_two_stage'
TITLE = 'Nonlinear quarter aircraft with a two-stage (double-chamber) oleo-pneumatic strut'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = False
INTEGRATOR = 'cvodes'
COORDINATES = ('z1', 'z2')
STATES = (
    ('z1', 'm', 'sprung mass: vertical displacement'),
    ('z2', 'm', 'unsprung mass: vertical displacement'),
    ('z1_dot', 'm/s', 'rate of z1'),
    ('z2_dot', 'm/s', 'rate of z2'),
    ('E_orifice', 'J', 'energy dissipated by the compression orifice and pin'),
    ('E_recoil', 'J', 'energy dissipated by the recoil orifice'),
    ('E_friction', 'J', 'energy dissipated by strut friction'),
    ('E_tyre_damping', 'J', 'energy dissipated in the tyre'),
    ('E_stop_damping', 'J', 'energy dissipated by the end-stop dampers'),
    ('E_bearing', 'J', 'energy dissipated by the bearing friction'),
)
INPUTS = (
    ('y', 'm', 'runway elevation under the tyre'),
    ('y_dot', 'm/s', 'runway elevation rate under the tyre'),
)
PARAMETERS = (
    ('m1', 'kg', 'sprung mass (aircraft body share)'),
    ('m2', 'kg', 'unsprung mass (wheel, axle, lower strut)'),
    ('P0', 'Pa', 'gas pressure at full extension'),
    ('Aa', 'm^2', 'air (pneumatic) piston area'),
    ('V0', 'm^3', 'gas volume at full extension'),
    ('n', '1', 'polytropic exponent'),
    ('P0_2', 'Pa', 'second-chamber charge pressure (floating piston seated below it)'),
    ('V0_2', 'm^3', 'second-chamber gas volume at its charge pressure'),
    ('A_2', 'm^2', 'floating-piston area'),
    ('n_2', '1', 'second-chamber polytropic exponent'),
    ('u_max', 'm', 'floating-piston travel at its mechanical stop'),
    ('w_2', 'm', "regularisation width of the floating piston's seat and stop"),
    ('alpha', 'rad', 'strut inclination from the vertical in the plane of the drop'),
    ('rho', 'kg/m^3', 'oil density (0 switches orifice damping off)'),
    ('Ah', 'm^2', 'hydraulic piston area'),
    ('Cd', '1', 'orifice discharge coefficient'),
    ('Ao', 'm^2', 'orifice area without metering pin'),
    ('recoil', '1', 'recoil orifice switch: 1 = the recoil orifice Ar acts while the strut extends'),
    ('Ar', 'm^2', 'recoil (rebound) orifice area'),
    ('Cdr', '1', 'recoil orifice discharge coefficient'),
    ('v_eps', 'm/s', 'friction smoothing velocity'),
    ('mu', '1', 'strut friction coefficient (times air-spring force)'),
    ('kstop', 'N/m', 'end-stop stiffness'),
    ('cstop', 'N*s/m', 'end-stop damping'),
    ('s_max', 'm', 'stroke at bottoming'),
    ('mu_b', '1', 'bearing friction coefficient'),
    ('a_b', 'm', 'axle below the lower bearing at full extension'),
    ('b_b', 'm', 'bearing spacing at full extension'),
    ('d_ax', 'm', "axle offset from the strut axis (positive adds to the tyre's normal moment)"),
    ('k2', 'N/m', 'tyre stiffness'),
    ('c2', 'N*s/m', 'tyre damping'),
    ('k2q', 'N/m^2', 'tyre curve quadratic coefficient (load k2 d + k2q d^2 + k2c d^3)'),
    ('k2c', 'N/m^3', 'tyre curve cubic coefficient'),
    ('tyre_table', '1', 'tyre curve switch: 1 = the table tyre_d/tyre_f instead of the polynomial'),
    ('g', 'm/s^2', 'gravitational acceleration'),
    ('lam', '1', 'wing lift ratio lambda (lift = lam * m1 * g)'),
)
OUTPUTS = (
    ('body_acceleration', 'm/s^2', "sprung-mass acceleration z1''"),
    ('wheel_acceleration', 'm/s^2', "unsprung-mass acceleration z2''"),
    ('stroke', 'm', 'strut stroke s = (z2 - z1)/cos(alpha) from full extension (compression positive)'),
    ('stroke_rate', 'm/s', "stroke rate s' = (z2' - z1')/cos(alpha)"),
    ('strut_force', 'N', 'axial strut force Fs = Fair + Fh + Ff + Fstop (+ bearing friction), compression positive'),
    ('air_spring_force', 'N', 'polytropic air-spring force Fair'),
    ('orifice_force', 'N', 'orifice damping force Fh'),
    ('friction_force', 'N', 'seal friction force Ff'),
    ('stop_force', 'N', 'end-stop force (top-out < 0, bottoming > 0)'),
    ('orifice_area', 'm^2', 'net orifice area Ao - Ap(s)'),
    ('tyre_force', 'N', 'one-sided tyre force Ft >= 0'),
    ('tyre_deflection', 'm', 'tyre deflection y - z2 (negative: airborne)'),
    ('tyre_energy', 'J', "energy stored by the tyre's static curve (0 airborne)"),
    ('gas_energy', 'J', 'gas energy stored (every chamber), 0 at full extension'),
    ('kinetic_energy', 'J', "kinetic energy of body and wheel (the wheel's sideways, fore-aft and rotational motion included)"),
    ('bearing_friction_force', 'N', "bearing friction force mu_b (|N1| + |N2|) tanh(s'/v_eps)"),
    ('bearing_lower', 'N', 'lower (fixed) bearing reaction N1'),
    ('bearing_upper', 'N', 'upper (sliding) bearing reaction N2'),
    ('gas_pressure', 'Pa', 'first-chamber gas pressure'),
    ('piston_travel', 'm', 'floating-piston travel u of the second chamber'),
    ('onset_stroke', 'm', 'stroke at which the second chamber joins'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'm1': (8800.0, '> 0', 'seed: Table 3.1'),
    'm2': (260.0, '> 0', 'seed: Table 3.1'),
    'P0': (2500000.0, '> 0', 'assumed: typical oleo charge pressure'),
    'Aa': (0.01131, '> 0', 'assumed: 120 mm piston'),
    'V0': (0.005655, '> 0', 'assumed: Aa x 0.5 m'),
    'n': (1.1, '> 0', 'assumed: dynamic (fast) compression'),
    'P0_2': (8000000.0, '> 0', 'assumed: above the static pressure m1 g/Aa = 7.63 MPa, so the second chamber joins just past the static position (0.33 m of stroke) and the taxi stays on the soft first stage'),
    'V0_2': (0.0015, '> 0', 'assumed: a 0.13 m gas column of the 120 mm bore behind the floating piston'),
    'A_2': (0.01131, '> 0', 'assumed: the same 120 mm bore as Aa'),
    'n_2': (1.1, '> 0', 'assumed: dynamic compression, as n'),
    'u_max': (0.11, '> 0', "assumed: 83 % of the second chamber's gas column V0_2/A_2 = 0.133 m"),
    'w_2': (1e-05, '> 0', 'assumed: 10 micrometres of piston travel (exact beyond about 0.35 mm)'),
    'alpha': (0.0, '>= 0', 'assumed: 0, a vertical strut; drop rigs test 2.5 and 5.5 deg (nikitin-ea/aircraft-taxiing-vibrations)'),
    'rho': (850.0, '>= 0', 'assumed: hydraulic oil'),
    'Ah': (0.01131, '> 0', 'assumed: Ah = Aa'),
    'Cd': (0.6, '> 0', 'assumed: sharp-edged orifice'),
    'Ao': (0.0004, '> 0', 'assumed: constant-orifice baseline'),
    'recoil': (0.0, '0 or 1', 'assumed: off, the compression orifice acts both ways'),
    'Ar': (0.0002, '> 0', 'assumed: half the compression orifice Ao'),
    'Cdr': (0.6, '> 0', 'assumed: sharp-edged orifice, as Cd'),
    'v_eps': (0.01, '> 0', 'assumed: numerical smoothing'),
    'mu': (0.05, '>= 0', 'assumed: seal friction'),
    'kstop': (100000000.0, '> 0', 'assumed: near-rigid penalty stop'),
    'cstop': (100000.0, '>= 0', 'assumed: penalty stop damping'),
    's_max': (0.4, '> 0', 'assumed: 0.40 m stroke'),
    'mu_b': (0.07, '>= 0', 'assumed: 0.07, the main gear of nikitin-ea/aircraft-taxiing-vibrations (MLG_properties.json)'),
    'a_b': (0.6, '> 0', "assumed: 1.5 x the 0.40 m stroke (the peer's main gear: 875 mm for its stroke)"),
    'b_b': (0.35, '> 0', "assumed: about 0.6 x a_b, as the peer's main gear (605 mm / 875 mm)"),
    'd_ax': (0.0, 'finite', 'assumed: 0, the axle on the strut axis'),
    'k2': (1000000.0, '> 0', 'assumed: typical for a 9 t share on one gear'),
    'c2': (3711.6, '>= 0', 'reconstructed: c2 = 2 zeta2 sqrt((k1 + k2) m2) with an assumed tyre damping ratio zeta2 = 0.10'),
    'k2q': (0.0, 'finite', 'assumed: 0, the linear tyre'),
    'k2c': (0.0, 'finite', 'assumed: 0, the linear tyre'),
    'tyre_table': (0.0, '0 or 1', 'assumed: the polynomial (linear) tyre'),
    'g': (9.81, '> 0', 'assumed: standard gravity, rounded'),
    'lam': (1.0, '>= 0', 'assumed: lift = weight, the certification drop-test condition'),
}
#: table name -> columns (name, unit, description, rule), default knots, source, extrapolation
TABLES = {
    'pin': {'x': ['pin_s', 'm', 'metering-pin table stroke', 'finite'], 'y': ['pin_a', 'm^2', 'metering-pin cross-section area', '>= 0'], 'defaults': [[0.0, 0.0], [0.044444444444, 0.0], [0.088888888889, 0.0], [0.133333333333, 0.0], [0.177777777778, 0.0], [0.222222222222, 0.0], [0.266666666667, 0.0], [0.311111111111, 0.0], [0.355555555556, 0.0], [0.4, 0.0]], 'source': 'assumed: no pin (constant orifice) at 10 knots uniform over [0, s_max]', 'extrapolation': 'constant'},
    'tyre': {'x': ['tyre_d', 'm', 'tyre curve table deflection', '>= 0'], 'y': ['tyre_f', 'N', 'tyre curve table static load', '>= 0'], 'defaults': [[0.0, 0.0], [0.1, 100000.0]], 'source': 'assumed: the linear tyre k2 = 1e6 N/m as a 2-knot table', 'extrapolation': 'linear'},
}
#: default knot count per table
TABLE_SIZES = {'pin': 10, 'tyre': 2}
ALIASES = ('nonlinear_two_stage',)
KIND = 'oleo'
TRAITS = ('oleo',)
EXTRA = {'limits': {'parameters': {'alpha': (0.0, 0.5235987755982988, 'drop-rig inclinations; the rigid-strut bearing model is stated to 30 deg')}}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:air_spring': 'Aa P_{0} \\left(\\frac{V_{0}}{A_{2} \\left(u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{- u_{max} + w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} + \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)}\\right|}{w_{2}}} \\right)} - \\max\\left(0, u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} - \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)\\right)\\right) - \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n}',
    'force:orifice': '\\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\frac{\\dot{z_{1}} - \\dot{z_{2}}}{\\cos{\\left(\\alpha \\right)}}}\\right|}{2 \\cos{\\left(\\alpha \\right)}}',
    'force:friction': 'Aa P_{0} \\mu \\left(\\frac{V_{0}}{A_{2} \\left(u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{- u_{max} + w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} + \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)}\\right|}{w_{2}}} \\right)} - \\max\\left(0, u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} - \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)\\right)\\right) - \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}',
    'force:stops': '\\begin{cases} \\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + \\frac{kstop \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} & \\text{for}\\: \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} < 0 \\\\\\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + kstop \\left(- s_{max} + \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) & \\text{for}\\: s_{max} < \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\\\0 & \\text{otherwise} \\end{cases}',
    'force:wheel_guide': '',
    'force:bearings': '\\mu_{b} \\left(\\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + b_{b}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right| + \\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right|\\right) \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}',
    'force:tyre': '\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}',
    'force:weight_z1': '- g m_{1}',
    'force:lift_z1': 'g lam m_{1}',
    'force:weight_z2': '- g m_{2}',
    'eom': '\\begin{aligned}\\ddot{z_{1}} m_{1} + \\ddot{z_{1}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} - \\ddot{z_{2}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} &= \\frac{Aa P_{0} \\mu \\left(\\frac{V_{0}}{A_{2} \\left(u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{- u_{max} + w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} + \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)}\\right|}{w_{2}}} \\right)} - \\max\\left(0, u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} - \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)\\right)\\right) - \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} + \\frac{Aa P_{0} \\left(\\frac{V_{0}}{A_{2} \\left(u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{- u_{max} + w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} + \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)}\\right|}{w_{2}}} \\right)} - \\max\\left(0, u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} - \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)\\right)\\right) - \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n}}{\\cos{\\left(\\alpha \\right)}} + \\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\frac{\\dot{z_{1}} - \\dot{z_{2}}}{\\cos{\\left(\\alpha \\right)}}}\\right|}{2 \\cos^{2}{\\left(\\alpha \\right)}} + g lam m_{1} - g m_{1} + \\frac{\\mu_{b} \\left(\\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + b_{b}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right| + \\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right|\\right) \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} + \\frac{\\begin{cases} \\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + \\frac{kstop \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} & \\text{for}\\: \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} < 0 \\\\\\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + kstop \\left(- s_{max} + \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) & \\text{for}\\: s_{max} < \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\\\0 & \\text{otherwise} \\end{cases}}{\\cos{\\left(\\alpha \\right)}} \\\\ - \\ddot{z_{1}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} + \\ddot{z_{2}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} + \\ddot{z_{2}} m_{2} &= - \\frac{Aa P_{0} \\mu \\left(\\frac{V_{0}}{A_{2} \\left(u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{- u_{max} + w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} + \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)}\\right|}{w_{2}}} \\right)} - \\max\\left(0, u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} - \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)\\right)\\right) - \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} - \\frac{Aa P_{0} \\left(\\frac{V_{0}}{A_{2} \\left(u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{- u_{max} + w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} + \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)}\\right|}{w_{2}}} \\right)} - \\max\\left(0, u_{max} - w_{2} \\log{\\left(1 + e^{- \\frac{\\left|{\\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(- \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}}\\right|}{w_{2}}} \\right)} - \\max\\left(0, \\frac{V_{0 2} - V_{0 2} e^{- \\frac{\\operatorname{two}_{stage x}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}},P_{0},V_{0},Aa,n,P_{0 2},V_{0 2},n_{2} \\right)}}{n_{2}}}}{A_{2}}\\right)\\right)\\right) - \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n}}{\\cos{\\left(\\alpha \\right)}} - \\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\frac{\\dot{z_{1}} - \\dot{z_{2}}}{\\cos{\\left(\\alpha \\right)}}}\\right|}{2 \\cos^{2}{\\left(\\alpha \\right)}} - g m_{2} - \\frac{\\mu_{b} \\left(\\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + b_{b}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right| + \\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right|\\right) \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} + \\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases} - \\frac{\\begin{cases} \\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + \\frac{kstop \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} & \\text{for}\\: \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} < 0 \\\\\\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + kstop \\left(- s_{max} + \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) & \\text{for}\\: s_{max} < \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\\\0 & \\text{otherwise} \\end{cases}}{\\cos{\\left(\\alpha \\right)}}\\end{aligned}',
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


def _table(xs, ys, linear_tail, integral=False):
    """Piecewise-linear interpolant of the knots (xs, ys) as a ramp sum, or its integral from 0.

    y(s) = y0 + sum_k (m_k - m_(k-1)) max(s - x_k, 0), m_k the segment slopes, m_(-1) = 0 and
    m_(N-1) = 0 (held beyond the last knot) or m_(N-2) (``linear_tail``): exact, with exact
    derivatives in s and in every knot.
    """
    n = xs.shape[0]
    slopes = [(ys[k + 1] - ys[k]) / (xs[k + 1] - xs[k]) for k in range(n - 1)]
    slopes.append(slopes[-1] if linear_tail else 0.0)

    def value(s):
        out = ys[0] * s if integral else ys[0]
        prev = 0.0
        for k in range(n):
            r = ca.fmax(s - xs[k], 0.0)
            step = (r * r - ca.fmax(-xs[k], 0.0) ** 2) / 2 if integral else r
            out = out + (slopes[k] - prev) * step
            prev = slopes[k]
        return out

    return value


def _two_stage_x(s, P0, V0, Aa, n, P0_2, V0_2, n_2):
    """x = ln(p/P0_2) of the common pressure p of a two-stage gas spring at stroke s: 8
    Newton steps on h(x) = V0 (P0/P0_2)^(1/n) exp(-x/n) + V0_2 exp(-x/n_2) - (V0 + V0_2 - Aa s) from x = 0
    (derive/two_stage.py; h is convex and decreasing, the steps converge monotonically)."""
    c1 = V0 * (P0 / P0_2) ** (1 / n)
    total = V0 + V0_2 - Aa * s
    x = 0
    for _ in range(8):
        e1, e2 = c1 * ca.exp(-x / n), V0_2 * ca.exp(-x / n_2)
        x = x + (e1 + e2 - total) / (e1 / n + e2 / n_2)
    return x


def build_dynamics(tables=None):
    """Named CasADi Function ``f(t, x, u, p) -> (xdot, <outputs>)``; ``tables``: knots per table."""
    _n = table_sizes(tables)
    _t = ca.SX.sym('t', 1)
    _x = ca.SX.sym('x', 10)
    _u = ca.SX.sym('u', 2)
    _p = ca.SX.sym('p', 36 + 2 * _n['pin'] + 2 * _n['tyre'])
    z1 = _x[0]
    z2 = _x[1]
    z1_dot = _x[2]
    z2_dot = _x[3]
    E_orifice = _x[4]
    E_recoil = _x[5]
    E_friction = _x[6]
    E_tyre_damping = _x[7]
    E_stop_damping = _x[8]
    E_bearing = _x[9]
    y = _u[0]
    y_dot = _u[1]
    m1 = _p[0]
    m2 = _p[1]
    P0 = _p[2]
    Aa = _p[3]
    V0 = _p[4]
    n = _p[5]
    P0_2 = _p[6]
    V0_2 = _p[7]
    A_2 = _p[8]
    n_2 = _p[9]
    u_max = _p[10]
    w_2 = _p[11]
    alpha = _p[12]
    rho = _p[13]
    Ah = _p[14]
    Cd = _p[15]
    Ao = _p[16]
    recoil = _p[17]
    Ar = _p[18]
    Cdr = _p[19]
    v_eps = _p[20]
    mu = _p[21]
    kstop = _p[22]
    cstop = _p[23]
    s_max = _p[24]
    mu_b = _p[25]
    a_b = _p[26]
    b_b = _p[27]
    d_ax = _p[28]
    k2 = _p[29]
    c2 = _p[30]
    k2q = _p[31]
    k2c = _p[32]
    tyre_table = _p[33]
    g = _p[34]
    lam = _p[35]
    _o = 36
    pin_s = _p[_o:_o + _n['pin']]
    _o += _n['pin']
    pin_a = _p[_o:_o + _n['pin']]
    _o += _n['pin']
    _table_pin = _table(pin_s, pin_a, False)
    _table_pin_integral = _table(pin_s, pin_a, False, integral=True)
    tyre_d = _p[_o:_o + _n['tyre']]
    _o += _n['tyre']
    tyre_f = _p[_o:_o + _n['tyre']]
    _o += _n['tyre']
    _table_tyre = _table(tyre_d, tyre_f, True)
    _table_tyre_integral = _table(tyre_d, tyre_f, True, integral=True)
    t = _t[0]
    _w0 = ca.tan(alpha)
    _w1 = ca.constpow(_w0, 2)
    _w2 = (_w1*m2)
    _w3 = (1.0/(_w2 + m1))
    _w4 = ca.constpow(m2, 2)
    _w5 = ca.constpow(_w0, 4)
    _w6 = (_w4*_w5)
    _w7 = (_w3*_w6)
    _w8 = (1.0/(_w2 + m2 + (-_w7)))
    _w9 = (-z2_dot)
    _w10 = (_w9 + y_dot)
    _w11 = (_w10*c2)
    _w12 = (-z2)
    _w13 = (_w12 + y)
    _w14 = (tyre_table*_table_tyre(_w13))
    _w15 = ((-1.0) + tyre_table)
    _w16 = ((_w13*k2) + (k2c*ca.constpow(_w13, 3)) + (k2q*ca.constpow(_w13, 2)))
    _w17 = (_w14 + (-(_w15*_w16)))
    _w18 = (_w13 > 0.0)
    _w19 = ca.if_else(_w18, ca.fmax(0.0, (_w11 + _w17)), 0.0)
    _w20 = (g*m2)
    _w21 = (g*m1)
    _w22 = ca.cos(alpha)
    _w23 = (1.0/_w22)
    _w24 = (_w9 + z1_dot)
    _w25 = (-_w24)
    _w26 = (_w23*_w25)
    _w27 = (_w26*cstop)
    _w28 = (_w12 + z1)
    _w29 = (-_w28)
    _w30 = (_w23*_w29)
    _w31 = (_w30 < 0.0)
    _w32 = (s_max < _w30)
    _w33 = (-u_max)
    _w34 = (1.0/A_2)
    _w35 = (1.0/n_2)
    _w36 = (1.0/w_2)
    _w37 = (_w23*_w28)
    _w38 = (-_w37)
    _w39 = (_w34*(V0_2 + (-(V0_2*ca.exp((-(_w35*_two_stage_x(_w38, P0, V0, Aa, n, P0_2, V0_2, n_2))))))))
    _w40 = (_w33 + (w_2*ca.log((1.0 + ca.exp((-(_w36*ca.fabs(_w39))))))))
    _w41 = (Aa*P0*ca.power((V0/((V0 + (A_2*((-_w33) + (-ca.fmax(0.0, ((-_w40) + (-ca.fmax(0.0, (_w34*(V0_2 + (-(V0_2*ca.exp((-(_w35*_two_stage_x(_w30, P0, V0, Aa, n, P0_2, V0_2, n_2))))))))))))) + (-(w_2*ca.log((1.0 + ca.exp((-(_w36*ca.fabs((_w40 + ca.fmax(0.0, _w39)))))))))))) + (-(_w30*Aa))))), n))
    _w42 = (_w23*_w41)
    _w43 = (1.0/(_w38 + b_b))
    _w44 = ca.if_else(_w18, ca.fmax(0.0, (_w11 + _w14 + (-(_w15*_w16)))), 0.0)
    _w45 = (_w22*d_ax)
    _w46 = (_w44*_w45)
    _w47 = ca.sin(alpha)
    _w48 = (_w44*_w47)
    _w49 = (1.0/v_eps)
    _w50 = ca.tanh((_w26*_w49))
    _w51 = (_w50*mu_b*(ca.fabs((_w43*(_w46 + (_w48*(_w37 + a_b))))) + ca.fabs((_w43*(_w46 + (_w48*(a_b + b_b)))))))
    _w52 = (_w50*mu)
    _w53 = ca.constpow(_w22, 2)
    _w54 = (1.0/_w53)
    _w55 = ca.constpow(Cd, 2)
    _w56 = (1.0/_w55)
    _w57 = ca.power((Ao + (-_table_pin(_w30))), (-2.0))
    _w58 = (_w56*_w57)
    _w59 = (1.0 + (-_w50))
    _w60 = ((1.0/2.0)*_w59*recoil)
    _w61 = ca.constpow(Ar, 2)
    _w62 = (1.0/_w61)
    _w63 = ca.constpow(Cdr, 2)
    _w64 = (1.0/_w63)
    _w65 = (_w62*_w64)
    _w66 = (_w58*_w60)
    _w67 = ca.constpow(Ah, 3)
    _w68 = (_w67*rho)
    _w69 = (_w68*ca.fabs((_w23*_w24)))
    _w70 = ((1.0/2.0)*_w69)
    _w71 = (_w42 + (_w23*_w51) + (_w23*ca.if_else(_w31, (_w27 + (_w30*kstop)), ca.if_else(_w32, (_w27 + (kstop*((-s_max) + (_w23*_w29)))), 0.0))) + (_w42*_w52) + (_w25*_w54*_w70*(_w58 + (-_w66) + (_w60*_w65))))
    _w72 = (_w71 + (-_w21) + (_w21*lam))
    _w73 = (_w8*(_w19 + (-_w20) + (-_w71) + (_w1*_w3*_w72*m2)))
    _w74 = (_w54*ca.constpow(_w25, 2))
    _w75 = ((1.0/4.0)*_w65)
    _w76 = (4.0*m1)
    _w77 = (_w53*_w61*_w63)
    _w78 = (4.0*_w2)
    _w79 = (_w77*_w78)
    _w80 = (1.0/(_w79 + (_w76*_w77)))
    _w81 = (_w23*z1_dot)
    _w82 = (_w23*z2_dot)
    _w83 = (_w81 + (-_w82))
    _w84 = ca.fabs(_w83)
    _w85 = (_w68*_w84)
    _w86 = (_w85*recoil)
    _w87 = (_w86*z1_dot)
    _w88 = (_w80*_w87)
    _w89 = ca.tanh(((_w49*_w81) + (-(_w49*_w82))))
    _w90 = (m1*m2)
    _w91 = (_w2*m1)
    _w92 = (_w1*_w4)
    _w93 = ca.constpow(m2, 3)
    _w94 = (_w93*ca.constpow(_w0, 6))
    _w95 = (_w3*_w94)
    _w96 = (_w7*m1)
    _w97 = (1.0/(_w6 + _w90 + _w91 + _w92 + (-_w95) + (-_w96)))
    _w98 = (_w22*m1)
    _w99 = (_w2*_w22)
    _w100 = (1.0/(_w98 + _w99))
    _w101 = (_w23*z1)
    _w102 = ((_w101*kstop) + (_w81*cstop) + (-(_w23*cstop*z2_dot)) + (-(_w23*kstop*z2)))
    _w103 = (_w23*z2)
    _w104 = (_w101 + (-_w103))
    _w105 = (-_w104)
    _w106 = ca.if_else((_w104 > 0.0), (-_w102), ca.if_else((_w105 > s_max), ((-_w102) + (-(kstop*s_max))), 0.0))
    _w107 = ca.constpow(m1, 2)
    _w108 = (_w107*m2)
    _w109 = (_w5*_w93)
    _w110 = (_w107*_w2)
    _w111 = (2.0*m1)
    _w112 = (_w3*ca.constpow(_w0, 8)*ca.constpow(m2, 4))
    _w113 = (_w107*_w7)
    _w114 = (1.0/(_w108 + _w109 + _w110 + _w94 + (-_w112) + (-_w113) + (_w111*_w6) + (_w111*_w92) + (-(_w111*_w95))))
    _w115 = (4.0*_w77)
    _w116 = (1.0/((_w115*_w6) + (_w115*_w90) + (_w115*_w91) + (_w115*_w92) + (-(_w115*_w95)) + (-(_w115*_w96))))
    _w117 = (_w86*z2_dot)
    _w118 = (_w117*_w2)
    _w119 = (_w116*_w118)
    _w120 = (_w2*z1_dot)
    _w121 = (_w120*_w86)
    _w122 = (_w116*_w121)
    _w123 = ca.constpow(Ao, 2)
    _w124 = (_w53*_w55)
    _w125 = (_w111*_w124)
    _w126 = _table_pin(_w105)
    _w127 = ca.constpow(_w126, 2)
    _w128 = (_w126*Ao)
    _w129 = (_w124*_w128)
    _w130 = (_w123*_w124)
    _w131 = (2.0*_w2)
    _w132 = (_w124*_w127)
    _w133 = ((_w130*_w131) + (_w131*_w132) + (-(_w129*_w78)))
    _w134 = (1.0/(_w133 + (_w123*_w125) + (_w125*_w127) + (-(_w129*_w76))))
    _w135 = (_w130*_w76)
    _w136 = (_w132*_w76)
    _w137 = (8.0*_w128)
    _w138 = (_w124*_w137)
    _w139 = (_w138*m1)
    _w140 = ((_w130*_w78) + (_w132*_w78) + (-(_w138*_w2)))
    _w141 = (1.0/(_w135 + _w136 + _w140 + (-_w139)))
    _w142 = (_w117*_w141)
    _w143 = (_w119*_w89)
    _w144 = (_w122*_w89)
    _w145 = (_w2/(((_w2*_w98) + (_w22*_w6) + (_w22*_w92) + (_w98*m2) + (-(_w22*_w95)) + (-(_w7*_w98)))))
    _w146 = (_w106*_w145)
    _w147 = (k2*y)
    _w148 = (k2*z2)
    _w149 = ca.constpow(y, 3)
    _w150 = (_w149*k2c)
    _w151 = ca.constpow(y, 2)
    _w152 = (_w151*k2q)
    _w153 = ca.constpow(z2, 2)
    _w154 = (_w153*k2q)
    _w155 = (_w147*tyre_table)
    _w156 = (2.0*k2q*y*z2)
    _w157 = ca.constpow(z2, 3)
    _w158 = (_w157*k2c)
    _w159 = (_w158*tyre_table)
    _w160 = (_w150*tyre_table)
    _w161 = (3.0*k2c)
    _w162 = (_w153*_w161*y)
    _w163 = (_w151*_w161*z2)
    _w164 = (_w152*tyre_table)
    _w165 = (_w154*tyre_table)
    _w166 = ca.if_else(_w18, ca.fmax(0.0, (_w14 + _w147 + _w150 + _w152 + _w154 + _w159 + _w162 + (-_w148) + (-_w155) + (-_w156) + (-_w158) + (-_w160) + (-_w163) + (-_w164) + (-_w165) + (_w148*tyre_table) + (_w156*tyre_table) + (_w163*tyre_table) + (c2*y_dot) + (-(_w162*tyre_table)) + (-(c2*z2_dot)))), 0.0)
    _w167 = (8.0*m1)
    _w168 = (_w167*_w77)
    _w169 = (1.0/((_w108*_w115) + (_w109*_w115) + (_w110*_w115) + (_w115*_w94) + (_w168*_w6) + (_w168*_w92) + (-(_w112*_w115)) + (-(_w113*_w115)) + (-(_w168*_w95))))
    _w170 = (_w169*_w6*_w87)
    _w171 = (2.0*_w98)
    _w172 = (1.0/((_w107*_w99) + (_w108*_w22) + (_w109*_w22) + (_w171*_w6) + (_w171*_w92) + (_w22*_w94) + (-(_w112*_w22)) + (-(_w113*_w22)) + (-(_w171*_w95))))
    _w173 = (A_2*u_max)
    _w174 = (_w34*V0_2)
    _w175 = (_w174 + (-(_w174*ca.exp((-(_w35*_two_stage_x(_w105, P0, V0, Aa, n, P0_2, V0_2, n_2)))))))
    _w176 = (_w33 + (w_2*ca.log((1.0 + ca.exp((-(_w36*ca.fabs(_w175))))))) + ca.fmax(0.0, _w175))
    _w177 = ca.fmax(0.0, (-_w176))
    _w178 = (_w177*A_2)
    _w179 = (w_2*ca.log((1.0 + ca.exp((-(_w36*ca.fabs(_w176)))))))
    _w180 = (_w179*A_2)
    _w181 = (_w173 + V0 + (-_w178) + (-_w180) + (_w101*Aa) + (-(_w103*Aa)))
    _w182 = (V0/(_w181))
    _w183 = ca.power(_w182, n)
    _w184 = (_w183*P0)
    _w185 = (_w184*Aa)
    _w186 = (_w89*mu)
    _w187 = (_w145*_w185)
    _w188 = (_w185*_w186)
    _w189 = (_w145*_w188)
    _w190 = (_w172*_w6)
    _w191 = (_w166/((_w103 + b_b + (-_w101))))
    _w192 = (_w191*_w47)
    _w193 = ((_w191*_w45) + (_w192*a_b))
    _w194 = (_w193 + (_w192*b_b))
    _w195 = ca.fabs(_w194)
    _w196 = (_w89*mu_b)
    _w197 = (_w195*_w196)
    _w198 = (2.0*_w90)
    _w199 = (2.0*_w130)
    _w200 = (4.0*_w90)
    _w201 = (4.0*_w129)
    _w202 = (2.0*_w132)
    _w203 = (_w85/(((_w130*_w198) + (_w132*_w198) + (_w199*_w6) + (_w199*_w91) + (_w199*_w92) + (_w201*_w95) + (_w201*_w96) + (_w202*_w6) + (_w202*_w91) + (_w202*_w92) + (-(_w129*_w200)) + (-(_w199*_w95)) + (-(_w199*_w96)) + (-(_w201*_w6)) + (-(_w201*_w91)) + (-(_w201*_w92)) + (-(_w202*_w95)) + (-(_w202*_w96)))))
    _w204 = (_w2*_w203*z2_dot)
    _w205 = (_w145*_w197)
    _w206 = (_w120*_w203)
    _w207 = (4.0*_w130)
    _w208 = (4.0*_w132)
    _w209 = (1.0/((_w130*_w200) + (_w132*_w200) + (_w138*_w95) + (_w138*_w96) + (_w207*_w6) + (_w207*_w91) + (_w207*_w92) + (_w208*_w6) + (_w208*_w91) + (_w208*_w92) + (-(_w138*_w6)) + (-(_w138*_w90)) + (-(_w138*_w91)) + (-(_w138*_w92)) + (-(_w207*_w95)) + (-(_w207*_w96)) + (-(_w208*_w95)) + (-(_w208*_w96))))
    _w210 = (_w121*_w209)
    _w211 = (_w118*_w209)
    _w212 = (_w210*_w89)
    _w213 = (_w211*_w89)
    _w214 = (_w166*_w47/((z2 + (-z1) + (_w22*b_b))))
    _w215 = (_w193 + (_w214*z1) + (-(_w214*z2)))
    _w216 = ca.fabs(_w215)
    _w217 = (_w196*_w216)
    _w218 = (_w145*_w217)
    _w219 = (1.0/((_w108*_w199) + (_w108*_w202) + (_w109*_w199) + (_w109*_w202) + (_w110*_w199) + (_w110*_w202) + (_w112*_w201) + (_w113*_w201) + (_w135*_w6) + (_w135*_w92) + (_w136*_w6) + (_w136*_w92) + (_w139*_w95) + (_w199*_w94) + (_w202*_w94) + (-(_w108*_w201)) + (-(_w109*_w201)) + (-(_w110*_w201)) + (-(_w112*_w199)) + (-(_w112*_w202)) + (-(_w113*_w199)) + (-(_w113*_w202)) + (-(_w135*_w95)) + (-(_w136*_w95)) + (-(_w139*_w6)) + (-(_w139*_w92)) + (-(_w201*_w94))))
    _w220 = (_w130*_w167)
    _w221 = (16.0*_w129*m1)
    _w222 = (_w132*_w167)
    _w223 = (1.0/((_w108*_w207) + (_w108*_w208) + (_w109*_w207) + (_w109*_w208) + (_w110*_w207) + (_w110*_w208) + (_w112*_w138) + (_w113*_w138) + (_w207*_w94) + (_w208*_w94) + (_w220*_w6) + (_w220*_w92) + (_w221*_w95) + (_w222*_w6) + (_w222*_w92) + (-(_w108*_w138)) + (-(_w109*_w138)) + (-(_w110*_w138)) + (-(_w112*_w207)) + (-(_w112*_w208)) + (-(_w113*_w207)) + (-(_w113*_w208)) + (-(_w138*_w94)) + (-(_w220*_w95)) + (-(_w221*_w6)) + (-(_w221*_w92)) + (-(_w222*_w95))))
    _w224 = (_w117*_w223*_w6)
    _w225 = (4.0*m2)
    _w226 = (1.0/(_w79 + (_w225*_w77) + (-(_w115*_w7))))
    _w227 = (_w117*_w226)
    _w228 = (1.0/(_w99 + (_w22*m2) + (-(_w22*_w7))))
    _w229 = (2.0*m2)
    _w230 = (1.0/(_w133 + (_w130*_w229) + (_w132*_w229) + (_w201*_w7) + (-(_w129*_w225)) + (-(_w199*_w7)) + (-(_w202*_w7))))
    _w231 = (1.0/(_w140 + (_w130*_w225) + (_w132*_w225) + (_w138*_w7) + (-(_w138*m2)) + (-(_w207*_w7)) + (-(_w208*_w7))))
    _w232 = (_w231*_w87)
    _w233 = (_w22*_w55)
    _w234 = (2.0*_w233)
    _w235 = (4.0*_w233)
    _w236 = (1.0/((_w123*_w234) + (_w127*_w234) + (-(_w128*_w235))))
    _w237 = (_w236*_w85)
    _w238 = (_w237*z1_dot)
    _w239 = (1.0/((_w123*_w235) + (_w127*_w235) + (-(_w137*_w233))))
    _w240 = (_w117*_w239)
    _w241 = (_w240*_w89)
    _w242 = (_w75*_w86)
    _w243 = (_w242*_w81)
    _w244 = (_w243*_w89)
    _w245 = (_w197 + _w217)
    _w246 = (_w242*_w82)
    _w247 = (_w239*_w87)
    _w248 = ((1.0/2.0)*k2)
    _w249 = (_w151*_w248)
    _w250 = (_w153*_w248)
    _w251 = ((1.0/4.0)*k2c)
    _w252 = (_w251*ca.constpow(y, 4))
    _w253 = (_w251*ca.constpow(z2, 4))
    _w254 = ((1.0/3.0)*k2q)
    _w255 = (_w149*_w254)
    _w256 = (_w157*_w254)
    _w257 = ((3.0/2.0)*_w151*_w153*k2c)
    _w258 = (_w178 + _w180 + V0_2 + (-_w173))
    _w259 = ((-1.0) + n_2)
    _w260 = ca.power(V0_2, n_2)
    _w261 = (1.0/_w259)
    _w262 = ((-1.0) + n)
    _w263 = ca.power(V0, n)
    _w264 = (1.0/_w262)
    _w265 = ((1.0/2.0)*ca.constpow(z1_dot, 2))
    _w266 = ((1.0/2.0)*ca.constpow(z2_dot, 2))
    _w267 = (1.0/Aa)
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        (_w3*(_w72 + (_w2*_w73))),
        _w73,
        (_w70*_w74*((-_w66) + (_w56*_w57))),
        (_w59*_w69*_w74*_w75*recoil),
        (_w26*_w41*_w52),
        ca.if_else(_w18, ((_w10*_w19) + (-(_w10*_w17))), 0.0),
        (_w74*cstop*ca.if_else(ca.logic_or(_w31, _w32), 1.0, 0.0)),
        (_w26*_w51))
    body_acceleration = (_w122 + _w144 + _w189 + _w205 + _w206 + _w211 + _w213 + _w218 + (-_w119) + (-_w142) + (-_w143) + (-_w146) + (-_w170) + (-_w187) + (-_w204) + (-_w210) + (-_w212) + (-_w224) + (-_w88) + (_w100*_w106) + (-(_w100*_w197)) + (-(_w100*_w217)) + (-(_w142*_w89)) + (-(_w170*_w89)) + (-(_w188*_w190)) + (-(_w190*_w197)) + (-(_w190*_w217)) + (-(_w21*_w3)) + (-(_w224*_w89)) + (-(_w88*_w89)) + (-(_w100*_w185*_w186)) + (-(_w114*_w21*_w6)) + (-(_w134*_w85*z1_dot)) + (-(_w92*_w97*g)) + (_w1*_w166*_w97*m2) + (_w100*_w183*Aa*P0) + (_w106*_w172*_w4*_w5) + (_w3*g*lam*m1) + (-(_w219*_w6*_w85*z1_dot)) + (_w134*_w67*_w84*rho*z2_dot) + (_w114*_w4*_w5*g*lam*m1) + (_w141*_w67*_w84*recoil*rho*z1_dot) + (_w172*_w183*_w4*_w5*Aa*P0) + (_w67*_w80*_w84*recoil*rho*z2_dot) + (_w141*_w67*_w84*_w89*recoil*rho*z1_dot) + (_w219*_w4*_w5*_w67*_w84*rho*z2_dot) + (_w67*_w80*_w84*_w89*recoil*rho*z2_dot) + (_w169*_w4*_w5*_w67*_w84*recoil*rho*z2_dot) + (_w223*_w4*_w5*_w67*_w84*recoil*rho*z1_dot) + (_w169*_w4*_w5*_w67*_w84*_w89*recoil*rho*z2_dot) + (_w223*_w4*_w5*_w67*_w84*_w89*recoil*rho*z1_dot))
    wheel_acceleration = (_w119 + _w143 + _w146 + _w187 + _w204 + _w210 + _w212 + (-_w122) + (-_w144) + (-_w189) + (-_w205) + (-_w206) + (-_w211) + (-_w213) + (-_w218) + (-_w227) + (-_w232) + (_w166*_w8) + (-(_w106*_w228)) + (-(_w185*_w228)) + (-(_w20*_w8)) + (-(_w227*_w89)) + (-(_w232*_w89)) + (-(_w2*_w21*_w97)) + (-(_w230*_w85*z2_dot)) + (_w195*_w228*_w89*mu_b) + (_w216*_w228*_w89*mu_b) + (_w230*_w67*_w84*rho*z1_dot) + (_w1*_w97*g*lam*m1*m2) + (_w183*_w228*_w89*Aa*P0*mu) + (_w226*_w67*_w84*recoil*rho*z1_dot) + (_w231*_w67*_w84*recoil*rho*z2_dot) + (_w226*_w67*_w84*_w89*recoil*rho*z1_dot) + (_w231*_w67*_w84*_w89*recoil*rho*z2_dot))
    stroke = _w105
    stroke_rate = (-_w83)
    strut_force = (_w106 + (-_w188) + (-_w238) + (-_w240) + (-_w241) + (-_w243) + (-_w244) + (-_w245) + (_w183*Aa*P0) + (_w236*_w67*_w84*rho*z2_dot) + (_w239*_w67*_w84*recoil*rho*z1_dot) + (_w239*_w67*_w84*_w89*recoil*rho*z1_dot) + ((1.0/4.0)*_w23*_w62*_w64*_w67*_w84*recoil*rho*z2_dot) + ((1.0/4.0)*_w23*_w62*_w64*_w67*_w84*_w89*recoil*rho*z2_dot))
    air_spring_force = _w185
    orifice_force = (_w246 + _w247 + (-_w238) + (-_w240) + (-_w241) + (-_w243) + (-_w244) + (_w237*z2_dot) + (_w246*_w89) + (_w247*_w89))
    friction_force = (-_w188)
    stop_force = _w106
    orifice_area = (Ao + (-_w126))
    tyre_force = _w166
    tyre_deflection = _w13
    tyre_energy = ca.if_else(_w18, (_w249 + _w250 + _w252 + _w253 + _w255 + _w257 + (-_w256) + (_w154*y) + (_w155*z2) + (_w159*y) + (_w160*z2) + (_w164*z2) + (_w256*tyre_table) + (tyre_table*_table_tyre_integral(_w13)) + (-(_w147*z2)) + (-(_w150*z2)) + (-(_w152*z2)) + (-(_w158*y)) + (-(_w165*y)) + (-(_w249*tyre_table)) + (-(_w250*tyre_table)) + (-(_w252*tyre_table)) + (-(_w253*tyre_table)) + (-(_w255*tyre_table)) + (-(_w257*tyre_table))), 0.0)
    gas_energy = (ca.if_else((n == 1.0), (P0*V0*ca.log(_w182)), ((_w263*_w264*P0*ca.power(_w181, (-_w262))) + (-(_w263*_w264*P0*ca.power(V0, (-_w262)))))) + ca.if_else((n_2 == 1.0), (P0_2*V0_2*ca.log((V0_2/(_w258)))), ((_w260*_w261*P0_2*ca.power(_w258, (-_w259))) + (-(_w260*_w261*P0_2*ca.power(V0_2, (-_w259)))))))
    kinetic_energy = ((_w2*_w265) + (_w2*_w266) + (_w265*m1) + (_w266*m2) + (-(_w120*z2_dot)))
    bearing_friction_force = (-_w245)
    bearing_lower = _w194
    bearing_upper = _w215
    gas_pressure = _w184
    piston_travel = ((-_w177) + (-_w179) + (-_w33))
    onset_stroke = ((_w267*V0) + (-(_w267*V0*ca.power((P0/(P0_2)), (1.0/n)))))
    return ca.Function(
        'quarter_nonlinear_two_stage',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, stroke_rate, strut_force, air_spring_force, orifice_force, friction_force, stop_force, orifice_area, tyre_force, tyre_deflection, tyre_energy, gas_energy, kinetic_energy, bearing_friction_force, bearing_lower, bearing_upper, gas_pressure, piston_travel, onset_stroke],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'stroke_rate', 'strut_force', 'air_spring_force', 'orifice_force', 'friction_force', 'stop_force', 'orifice_area', 'tyre_force', 'tyre_deflection', 'tyre_energy', 'gas_energy', 'kinetic_energy', 'bearing_friction_force', 'bearing_lower', 'bearing_upper', 'gas_pressure', 'piston_travel', 'onset_stroke'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: xdot differentiated by CasADi AD (exact)."""
    f = build_dynamics(tables)
    _x, _u, _p = ca.SX.sym('x', f.size1_in(1)), ca.SX.sym('u', f.size1_in(2)), ca.SX.sym('p', f.size1_in(3))
    xdot = f(0, _x, _u, _p)[0]
    return ca.Function('quarter_nonlinear_two_stage_jacobians', [_x, _u, _p], [ca.jacobian(xdot, _x), ca.jacobian(xdot, _u)],
                       ['x', 'u', 'p'], ['A', 'B'])
