# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_nonlinear
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Nonlinear quarter aircraft: oleo-pneumatic strut, one-sided tyre, gravity and lift.

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['quarter_nonlinear']``.  Every model function has the signature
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

Parameters p (30 scalars, then the table knots):
    0   m1               [kg]  sprung mass (aircraft body share)
    1   m2               [kg]  unsprung mass (wheel, axle, lower strut)
    2   P0               [Pa]  gas pressure at full extension
    3   Aa               [m^2]  air (pneumatic) piston area
    4   V0               [m^3]  gas volume at full extension
    5   n                [1]  polytropic exponent
    6   alpha            [rad]  strut inclination from the vertical in the plane of the drop
    7   rho              [kg/m^3]  oil density (0 switches orifice damping off)
    8   Ah               [m^2]  hydraulic piston area
    9   Cd               [1]  orifice discharge coefficient
    10  Ao               [m^2]  orifice area without metering pin
    11  recoil           [1]  recoil orifice switch: 1 = the recoil orifice Ar acts while the strut extends
    12  Ar               [m^2]  recoil (rebound) orifice area
    13  Cdr              [1]  recoil orifice discharge coefficient
    14  v_eps            [m/s]  friction smoothing velocity
    15  mu               [1]  strut friction coefficient (times air-spring force)
    16  kstop            [N/m]  end-stop stiffness
    17  cstop            [N*s/m]  end-stop damping
    18  s_max            [m]  stroke at bottoming
    19  mu_b             [1]  bearing friction coefficient
    20  a_b              [m]  axle below the lower bearing at full extension
    21  b_b              [m]  bearing spacing at full extension
    22  d_ax             [m]  axle offset from the strut axis (positive adds to the tyre's normal moment)
    23  k2               [N/m]  tyre stiffness
    24  c2               [N*s/m]  tyre damping
    25  k2q              [N/m^2]  tyre curve quadratic coefficient (load k2 d + k2q d^2 + k2c d^3)
    26  k2c              [N/m^3]  tyre curve cubic coefficient
    27  tyre_table       [1]  tyre curve switch: 1 = the table tyre_d/tyre_f instead of the polynomial
    28  g                [m/s^2]  gravitational acceleration
    29  lam              [1]  wing lift ratio lambda (lift = lam * m1 * g)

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

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_nonlinear'
TITLE = 'Nonlinear quarter aircraft: oleo-pneumatic strut, one-sided tyre, gravity and lift'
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
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'm1': (8800.0, '> 0', 'seed: Table 3.1'),
    'm2': (260.0, '> 0', 'seed: Table 3.1'),
    'P0': (2500000.0, '> 0', 'assumed: typical oleo charge pressure'),
    'Aa': (0.01131, '> 0', 'assumed: 120 mm piston'),
    'V0': (0.005655, '> 0', 'assumed: Aa x 0.5 m'),
    'n': (1.1, '> 0', 'assumed: dynamic (fast) compression'),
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
ALIASES = ('nonlinear',)
KIND = 'oleo'
TRAITS = ('oleo',)
EXTRA = {'limits': {'parameters': {'alpha': (0.0, 0.5235987755982988, 'drop-rig inclinations; the rigid-strut bearing model is stated to 30 deg')}}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:air_spring': 'Aa P_{0} \\left(\\frac{V_{0}}{- \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n}',
    'force:orifice': '\\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\frac{\\dot{z_{1}} - \\dot{z_{2}}}{\\cos{\\left(\\alpha \\right)}}}\\right|}{2 \\cos{\\left(\\alpha \\right)}}',
    'force:friction': 'Aa P_{0} \\mu \\left(\\frac{V_{0}}{- \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}',
    'force:stops': '\\begin{cases} \\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + \\frac{kstop \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} & \\text{for}\\: \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} < 0 \\\\\\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + kstop \\left(- s_{max} + \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) & \\text{for}\\: s_{max} < \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\\\0 & \\text{otherwise} \\end{cases}',
    'force:wheel_guide': '',
    'force:bearings': '\\mu_{b} \\left(\\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + b_{b}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right| + \\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right|\\right) \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}',
    'force:tyre': '\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}',
    'force:weight_z1': '- g m_{1}',
    'force:lift_z1': 'g lam m_{1}',
    'force:weight_z2': '- g m_{2}',
    'eom': '\\begin{aligned}\\ddot{z_{1}} m_{1} + \\ddot{z_{1}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} - \\ddot{z_{2}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} &= \\frac{Aa P_{0} \\mu \\left(\\frac{V_{0}}{- \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} + \\frac{Aa P_{0} \\left(\\frac{V_{0}}{- \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n}}{\\cos{\\left(\\alpha \\right)}} + \\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\frac{\\dot{z_{1}} - \\dot{z_{2}}}{\\cos{\\left(\\alpha \\right)}}}\\right|}{2 \\cos^{2}{\\left(\\alpha \\right)}} + g lam m_{1} - g m_{1} + \\frac{\\mu_{b} \\left(\\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + b_{b}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right| + \\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right|\\right) \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} + \\frac{\\begin{cases} \\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + \\frac{kstop \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} & \\text{for}\\: \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} < 0 \\\\\\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + kstop \\left(- s_{max} + \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) & \\text{for}\\: s_{max} < \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\\\0 & \\text{otherwise} \\end{cases}}{\\cos{\\left(\\alpha \\right)}} \\\\ - \\ddot{z_{1}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} + \\ddot{z_{2}} m_{2} \\tan^{2}{\\left(\\alpha \\right)} + \\ddot{z_{2}} m_{2} &= - \\frac{Aa P_{0} \\mu \\left(\\frac{V_{0}}{- \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} - \\frac{Aa P_{0} \\left(\\frac{V_{0}}{- \\frac{Aa \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} + V_{0}}\\right)^{n}}{\\cos{\\left(\\alpha \\right)}} - \\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(\\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\frac{\\dot{z_{1}} - \\dot{z_{2}}}{\\cos{\\left(\\alpha \\right)}}}\\right|}{2 \\cos^{2}{\\left(\\alpha \\right)}} - g m_{2} - \\frac{\\mu_{b} \\left(\\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + b_{b}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right| + \\left|{\\frac{d_{ax} \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\cos{\\left(\\alpha \\right)} + \\left(a_{b} + \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} - \\left(tyre_{table} - 1\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\sin{\\left(\\alpha \\right)}}{b_{b} - \\frac{z_{1} - z_{2}}{\\cos{\\left(\\alpha \\right)}}}}\\right|\\right) \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps} \\cos{\\left(\\alpha \\right)}} \\right)}}{\\cos{\\left(\\alpha \\right)}} + \\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases} - \\frac{\\begin{cases} \\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + \\frac{kstop \\left(- z_{1} + z_{2}\\right)}{\\cos{\\left(\\alpha \\right)}} & \\text{for}\\: \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} < 0 \\\\\\frac{cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right)}{\\cos{\\left(\\alpha \\right)}} + kstop \\left(- s_{max} + \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}}\\right) & \\text{for}\\: s_{max} < \\frac{- z_{1} + z_{2}}{\\cos{\\left(\\alpha \\right)}} \\\\0 & \\text{otherwise} \\end{cases}}{\\cos{\\left(\\alpha \\right)}}\\end{aligned}',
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


def build_dynamics(tables=None):
    """Named CasADi Function ``f(t, x, u, p) -> (xdot, <outputs>)``; ``tables``: knots per table."""
    _n = table_sizes(tables)
    _t = ca.SX.sym('t', 1)
    _x = ca.SX.sym('x', 10)
    _u = ca.SX.sym('u', 2)
    _p = ca.SX.sym('p', 30 + 2 * _n['pin'] + 2 * _n['tyre'])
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
    alpha = _p[6]
    rho = _p[7]
    Ah = _p[8]
    Cd = _p[9]
    Ao = _p[10]
    recoil = _p[11]
    Ar = _p[12]
    Cdr = _p[13]
    v_eps = _p[14]
    mu = _p[15]
    kstop = _p[16]
    cstop = _p[17]
    s_max = _p[18]
    mu_b = _p[19]
    a_b = _p[20]
    b_b = _p[21]
    d_ax = _p[22]
    k2 = _p[23]
    c2 = _p[24]
    k2q = _p[25]
    k2c = _p[26]
    tyre_table = _p[27]
    g = _p[28]
    lam = _p[29]
    _o = 30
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
    _w33 = (Aa*P0)
    _w34 = (_w33*ca.power((V0/((V0 + (-(_w30*Aa))))), n))
    _w35 = (_w23*_w34)
    _w36 = (_w23*_w28)
    _w37 = (1.0/(b_b + (-_w36)))
    _w38 = ca.if_else(_w18, ca.fmax(0.0, (_w11 + _w14 + (-(_w15*_w16)))), 0.0)
    _w39 = (_w22*d_ax)
    _w40 = (_w38*_w39)
    _w41 = ca.sin(alpha)
    _w42 = (_w38*_w41)
    _w43 = (1.0/v_eps)
    _w44 = ca.tanh((_w26*_w43))
    _w45 = (_w44*mu_b*(ca.fabs((_w37*(_w40 + (_w42*(_w36 + a_b))))) + ca.fabs((_w37*(_w40 + (_w42*(a_b + b_b)))))))
    _w46 = (_w44*mu)
    _w47 = ca.constpow(_w22, 2)
    _w48 = (1.0/_w47)
    _w49 = ca.constpow(Cd, 2)
    _w50 = (1.0/_w49)
    _w51 = ca.power((Ao + (-_table_pin(_w30))), (-2.0))
    _w52 = (_w50*_w51)
    _w53 = (1.0 + (-_w44))
    _w54 = ((1.0/2.0)*_w53*recoil)
    _w55 = ca.constpow(Ar, 2)
    _w56 = (1.0/_w55)
    _w57 = ca.constpow(Cdr, 2)
    _w58 = (1.0/_w57)
    _w59 = (_w56*_w58)
    _w60 = (_w52*_w54)
    _w61 = ca.constpow(Ah, 3)
    _w62 = (_w61*rho)
    _w63 = (_w62*ca.fabs((_w23*_w24)))
    _w64 = ((1.0/2.0)*_w63)
    _w65 = (_w35 + (_w23*_w45) + (_w23*ca.if_else(_w31, (_w27 + (_w30*kstop)), ca.if_else(_w32, (_w27 + (kstop*((-s_max) + (_w23*_w29)))), 0.0))) + (_w35*_w46) + (_w25*_w48*_w64*(_w52 + (-_w60) + (_w54*_w59))))
    _w66 = (_w65 + (-_w21) + (_w21*lam))
    _w67 = (_w8*(_w19 + (-_w20) + (-_w65) + (_w1*_w3*_w66*m2)))
    _w68 = (_w48*ca.constpow(_w25, 2))
    _w69 = ((1.0/4.0)*_w59)
    _w70 = (_w22*m1)
    _w71 = (_w2*_w22)
    _w72 = (1.0/(_w70 + _w71))
    _w73 = (_w23*z1)
    _w74 = (_w23*z2)
    _w75 = (V0 + (_w73*Aa) + (-(_w74*Aa)))
    _w76 = (V0/(_w75))
    _w77 = ca.power(_w76, n)
    _w78 = (4.0*m1)
    _w79 = (_w47*_w55*_w57)
    _w80 = (4.0*_w2)
    _w81 = (_w79*_w80)
    _w82 = (1.0/(_w81 + (_w78*_w79)))
    _w83 = (_w23*z1_dot)
    _w84 = (_w23*z2_dot)
    _w85 = (_w83 + (-_w84))
    _w86 = ca.fabs(_w85)
    _w87 = (_w62*_w86)
    _w88 = (_w87*recoil)
    _w89 = (_w88*z1_dot)
    _w90 = (_w82*_w89)
    _w91 = (_w33*_w77)
    _w92 = ca.tanh(((_w43*_w83) + (-(_w43*_w84))))
    _w93 = (_w92*mu)
    _w94 = (m1*m2)
    _w95 = (_w2*m1)
    _w96 = (_w1*_w4)
    _w97 = ca.constpow(m2, 3)
    _w98 = (_w97*ca.constpow(_w0, 6))
    _w99 = (_w3*_w98)
    _w100 = (_w7*m1)
    _w101 = (1.0/(_w6 + _w94 + _w95 + _w96 + (-_w100) + (-_w99)))
    _w102 = (_w2/(((_w2*_w70) + (_w22*_w6) + (_w22*_w96) + (_w70*m2) + (-(_w22*_w99)) + (-(_w7*_w70)))))
    _w103 = (_w102*_w91)
    _w104 = ((_w73*kstop) + (_w83*cstop) + (-(_w23*cstop*z2_dot)) + (-(_w23*kstop*z2)))
    _w105 = (_w73 + (-_w74))
    _w106 = (-_w105)
    _w107 = ca.if_else((_w105 > 0.0), (-_w104), ca.if_else((_w106 > s_max), ((-_w104) + (-(kstop*s_max))), 0.0))
    _w108 = ca.constpow(m1, 2)
    _w109 = (_w108*m2)
    _w110 = (_w5*_w97)
    _w111 = (_w108*_w2)
    _w112 = (2.0*m1)
    _w113 = (_w3*ca.constpow(_w0, 8)*ca.constpow(m2, 4))
    _w114 = (_w108*_w7)
    _w115 = (1.0/(_w109 + _w110 + _w111 + _w98 + (-_w113) + (-_w114) + (_w112*_w6) + (_w112*_w96) + (-(_w112*_w99))))
    _w116 = (_w91*_w93)
    _w117 = (_w102*_w116)
    _w118 = (4.0*_w79)
    _w119 = (1.0/((_w118*_w6) + (_w118*_w94) + (_w118*_w95) + (_w118*_w96) + (-(_w100*_w118)) + (-(_w118*_w99))))
    _w120 = (_w88*z2_dot)
    _w121 = (_w120*_w2)
    _w122 = (_w119*_w121)
    _w123 = (_w2*z1_dot)
    _w124 = (_w123*_w88)
    _w125 = (_w119*_w124)
    _w126 = (2.0*_w70)
    _w127 = (1.0/((_w108*_w71) + (_w109*_w22) + (_w110*_w22) + (_w126*_w6) + (_w126*_w96) + (_w22*_w98) + (-(_w113*_w22)) + (-(_w114*_w22)) + (-(_w126*_w99))))
    _w128 = ca.constpow(Ao, 2)
    _w129 = (_w47*_w49)
    _w130 = (_w112*_w129)
    _w131 = _table_pin(_w106)
    _w132 = ca.constpow(_w131, 2)
    _w133 = (_w131*Ao)
    _w134 = (_w129*_w133)
    _w135 = (_w128*_w129)
    _w136 = (2.0*_w2)
    _w137 = (_w129*_w132)
    _w138 = ((_w135*_w136) + (_w136*_w137) + (-(_w134*_w80)))
    _w139 = (1.0/(_w138 + (_w128*_w130) + (_w130*_w132) + (-(_w134*_w78))))
    _w140 = (_w135*_w78)
    _w141 = (_w137*_w78)
    _w142 = (8.0*_w133)
    _w143 = (_w129*_w142)
    _w144 = (_w143*m1)
    _w145 = ((_w135*_w80) + (_w137*_w80) + (-(_w143*_w2)))
    _w146 = (1.0/(_w140 + _w141 + _w145 + (-_w144)))
    _w147 = (_w120*_w146)
    _w148 = (_w122*_w92)
    _w149 = (_w125*_w92)
    _w150 = (_w127*_w6)
    _w151 = (_w102*_w107)
    _w152 = (k2*y)
    _w153 = (k2*z2)
    _w154 = ca.constpow(y, 3)
    _w155 = (_w154*k2c)
    _w156 = ca.constpow(y, 2)
    _w157 = (_w156*k2q)
    _w158 = ca.constpow(z2, 2)
    _w159 = (_w158*k2q)
    _w160 = (_w152*tyre_table)
    _w161 = (2.0*k2q*y*z2)
    _w162 = ca.constpow(z2, 3)
    _w163 = (_w162*k2c)
    _w164 = (_w163*tyre_table)
    _w165 = (_w155*tyre_table)
    _w166 = (3.0*k2c)
    _w167 = (_w158*_w166*y)
    _w168 = (_w156*_w166*z2)
    _w169 = (_w157*tyre_table)
    _w170 = (_w159*tyre_table)
    _w171 = ca.if_else(_w18, ca.fmax(0.0, (_w14 + _w152 + _w155 + _w157 + _w159 + _w164 + _w167 + (-_w153) + (-_w160) + (-_w161) + (-_w163) + (-_w165) + (-_w168) + (-_w169) + (-_w170) + (_w153*tyre_table) + (_w161*tyre_table) + (_w168*tyre_table) + (c2*y_dot) + (-(_w167*tyre_table)) + (-(c2*z2_dot)))), 0.0)
    _w172 = (8.0*m1)
    _w173 = (_w172*_w79)
    _w174 = (1.0/((_w109*_w118) + (_w110*_w118) + (_w111*_w118) + (_w118*_w98) + (_w173*_w6) + (_w173*_w96) + (-(_w113*_w118)) + (-(_w114*_w118)) + (-(_w173*_w99))))
    _w175 = (_w174*_w6*_w89)
    _w176 = (_w171/((_w74 + b_b + (-_w73))))
    _w177 = (_w176*_w41)
    _w178 = ((_w176*_w39) + (_w177*a_b))
    _w179 = (_w178 + (_w177*b_b))
    _w180 = ca.fabs(_w179)
    _w181 = (_w92*mu_b)
    _w182 = (_w180*_w181)
    _w183 = (2.0*_w94)
    _w184 = (2.0*_w135)
    _w185 = (4.0*_w94)
    _w186 = (4.0*_w134)
    _w187 = (2.0*_w137)
    _w188 = (_w87/(((_w100*_w186) + (_w135*_w183) + (_w137*_w183) + (_w184*_w6) + (_w184*_w95) + (_w184*_w96) + (_w186*_w99) + (_w187*_w6) + (_w187*_w95) + (_w187*_w96) + (-(_w100*_w184)) + (-(_w100*_w187)) + (-(_w134*_w185)) + (-(_w184*_w99)) + (-(_w186*_w6)) + (-(_w186*_w95)) + (-(_w186*_w96)) + (-(_w187*_w99)))))
    _w189 = (_w188*_w2*z2_dot)
    _w190 = (_w102*_w182)
    _w191 = (_w123*_w188)
    _w192 = (4.0*_w135)
    _w193 = (4.0*_w137)
    _w194 = (1.0/((_w100*_w143) + (_w135*_w185) + (_w137*_w185) + (_w143*_w99) + (_w192*_w6) + (_w192*_w95) + (_w192*_w96) + (_w193*_w6) + (_w193*_w95) + (_w193*_w96) + (-(_w100*_w192)) + (-(_w100*_w193)) + (-(_w143*_w6)) + (-(_w143*_w94)) + (-(_w143*_w95)) + (-(_w143*_w96)) + (-(_w192*_w99)) + (-(_w193*_w99))))
    _w195 = (_w124*_w194)
    _w196 = (_w121*_w194)
    _w197 = (_w195*_w92)
    _w198 = (_w196*_w92)
    _w199 = (_w171*_w41/((z2 + (-z1) + (_w22*b_b))))
    _w200 = (_w178 + (_w199*z1) + (-(_w199*z2)))
    _w201 = ca.fabs(_w200)
    _w202 = (_w181*_w201)
    _w203 = (_w102*_w202)
    _w204 = (1.0/((_w109*_w184) + (_w109*_w187) + (_w110*_w184) + (_w110*_w187) + (_w111*_w184) + (_w111*_w187) + (_w113*_w186) + (_w114*_w186) + (_w140*_w6) + (_w140*_w96) + (_w141*_w6) + (_w141*_w96) + (_w144*_w99) + (_w184*_w98) + (_w187*_w98) + (-(_w109*_w186)) + (-(_w110*_w186)) + (-(_w111*_w186)) + (-(_w113*_w184)) + (-(_w113*_w187)) + (-(_w114*_w184)) + (-(_w114*_w187)) + (-(_w140*_w99)) + (-(_w141*_w99)) + (-(_w144*_w6)) + (-(_w144*_w96)) + (-(_w186*_w98))))
    _w205 = (_w135*_w172)
    _w206 = (16.0*_w134*m1)
    _w207 = (_w137*_w172)
    _w208 = (1.0/((_w109*_w192) + (_w109*_w193) + (_w110*_w192) + (_w110*_w193) + (_w111*_w192) + (_w111*_w193) + (_w113*_w143) + (_w114*_w143) + (_w192*_w98) + (_w193*_w98) + (_w205*_w6) + (_w205*_w96) + (_w206*_w99) + (_w207*_w6) + (_w207*_w96) + (-(_w109*_w143)) + (-(_w110*_w143)) + (-(_w111*_w143)) + (-(_w113*_w192)) + (-(_w113*_w193)) + (-(_w114*_w192)) + (-(_w114*_w193)) + (-(_w143*_w98)) + (-(_w205*_w99)) + (-(_w206*_w6)) + (-(_w206*_w96)) + (-(_w207*_w99))))
    _w209 = (_w120*_w208*_w6)
    _w210 = (1.0/(_w71 + (_w22*m2) + (-(_w22*_w7))))
    _w211 = (4.0*m2)
    _w212 = (1.0/(_w81 + (_w211*_w79) + (-(_w118*_w7))))
    _w213 = (_w120*_w212)
    _w214 = (2.0*m2)
    _w215 = (1.0/(_w138 + (_w135*_w214) + (_w137*_w214) + (_w186*_w7) + (-(_w134*_w211)) + (-(_w184*_w7)) + (-(_w187*_w7))))
    _w216 = (1.0/(_w145 + (_w135*_w211) + (_w137*_w211) + (_w143*_w7) + (-(_w143*m2)) + (-(_w192*_w7)) + (-(_w193*_w7))))
    _w217 = (_w216*_w89)
    _w218 = (_w22*_w49)
    _w219 = (2.0*_w218)
    _w220 = (4.0*_w218)
    _w221 = (1.0/((_w128*_w219) + (_w132*_w219) + (-(_w133*_w220))))
    _w222 = (_w221*_w87)
    _w223 = (_w222*z1_dot)
    _w224 = (1.0/((_w128*_w220) + (_w132*_w220) + (-(_w142*_w218))))
    _w225 = (_w120*_w224)
    _w226 = (_w225*_w92)
    _w227 = (_w69*_w88)
    _w228 = (_w227*_w83)
    _w229 = (_w228*_w92)
    _w230 = (_w182 + _w202)
    _w231 = (_w227*_w84)
    _w232 = (_w224*_w89)
    _w233 = ((1.0/2.0)*k2)
    _w234 = (_w156*_w233)
    _w235 = (_w158*_w233)
    _w236 = ((1.0/4.0)*k2c)
    _w237 = (_w236*ca.constpow(y, 4))
    _w238 = (_w236*ca.constpow(z2, 4))
    _w239 = ((1.0/3.0)*k2q)
    _w240 = (_w154*_w239)
    _w241 = (_w162*_w239)
    _w242 = ((3.0/2.0)*_w156*_w158*k2c)
    _w243 = ((-1.0) + n)
    _w244 = ca.power(V0, n)
    _w245 = (1.0/_w243)
    _w246 = ((1.0/2.0)*ca.constpow(z1_dot, 2))
    _w247 = ((1.0/2.0)*ca.constpow(z2_dot, 2))
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        (_w3*(_w66 + (_w2*_w67))),
        _w67,
        (_w64*_w68*((-_w60) + (_w50*_w51))),
        (_w53*_w63*_w68*_w69*recoil),
        (_w26*_w34*_w46),
        ca.if_else(_w18, ((_w10*_w19) + (-(_w10*_w17))), 0.0),
        (_w68*cstop*ca.if_else(ca.logic_or(_w31, _w32), 1.0, 0.0)),
        (_w26*_w45))
    body_acceleration = (_w117 + _w125 + _w149 + _w190 + _w191 + _w196 + _w198 + _w203 + (-_w103) + (-_w122) + (-_w147) + (-_w148) + (-_w151) + (-_w175) + (-_w189) + (-_w195) + (-_w197) + (-_w209) + (-_w90) + (_w107*_w72) + (-(_w116*_w150)) + (-(_w147*_w92)) + (-(_w150*_w182)) + (-(_w150*_w202)) + (-(_w175*_w92)) + (-(_w182*_w72)) + (-(_w202*_w72)) + (-(_w209*_w92)) + (-(_w21*_w3)) + (-(_w90*_w92)) + (-(_w101*_w96*g)) + (-(_w115*_w21*_w6)) + (-(_w139*_w87*z1_dot)) + (-(_w72*_w91*_w93)) + (_w1*_w101*_w171*m2) + (_w107*_w127*_w4*_w5) + (_w3*g*lam*m1) + (_w72*_w77*Aa*P0) + (-(_w204*_w6*_w87*z1_dot)) + (_w139*_w61*_w86*rho*z2_dot) + (_w115*_w4*_w5*g*lam*m1) + (_w127*_w4*_w5*_w77*Aa*P0) + (_w146*_w61*_w86*recoil*rho*z1_dot) + (_w61*_w82*_w86*recoil*rho*z2_dot) + (_w146*_w61*_w86*_w92*recoil*rho*z1_dot) + (_w204*_w4*_w5*_w61*_w86*rho*z2_dot) + (_w61*_w82*_w86*_w92*recoil*rho*z2_dot) + (_w174*_w4*_w5*_w61*_w86*recoil*rho*z2_dot) + (_w208*_w4*_w5*_w61*_w86*recoil*rho*z1_dot) + (_w174*_w4*_w5*_w61*_w86*_w92*recoil*rho*z2_dot) + (_w208*_w4*_w5*_w61*_w86*_w92*recoil*rho*z1_dot))
    wheel_acceleration = (_w103 + _w122 + _w148 + _w151 + _w189 + _w195 + _w197 + (-_w117) + (-_w125) + (-_w149) + (-_w190) + (-_w191) + (-_w196) + (-_w198) + (-_w203) + (-_w213) + (-_w217) + (_w171*_w8) + (-(_w107*_w210)) + (-(_w20*_w8)) + (-(_w210*_w91)) + (-(_w213*_w92)) + (-(_w217*_w92)) + (-(_w101*_w2*_w21)) + (-(_w215*_w87*z2_dot)) + (_w180*_w210*_w92*mu_b) + (_w201*_w210*_w92*mu_b) + (_w215*_w61*_w86*rho*z1_dot) + (_w1*_w101*g*lam*m1*m2) + (_w210*_w77*_w92*Aa*P0*mu) + (_w212*_w61*_w86*recoil*rho*z1_dot) + (_w216*_w61*_w86*recoil*rho*z2_dot) + (_w212*_w61*_w86*_w92*recoil*rho*z1_dot) + (_w216*_w61*_w86*_w92*recoil*rho*z2_dot))
    stroke = _w106
    stroke_rate = (-_w85)
    strut_force = (_w107 + (-_w116) + (-_w223) + (-_w225) + (-_w226) + (-_w228) + (-_w229) + (-_w230) + (_w77*Aa*P0) + (_w221*_w61*_w86*rho*z2_dot) + (_w224*_w61*_w86*recoil*rho*z1_dot) + (_w224*_w61*_w86*_w92*recoil*rho*z1_dot) + ((1.0/4.0)*_w23*_w56*_w58*_w61*_w86*recoil*rho*z2_dot) + ((1.0/4.0)*_w23*_w56*_w58*_w61*_w86*_w92*recoil*rho*z2_dot))
    air_spring_force = _w91
    orifice_force = (_w231 + _w232 + (-_w223) + (-_w225) + (-_w226) + (-_w228) + (-_w229) + (_w222*z2_dot) + (_w231*_w92) + (_w232*_w92))
    friction_force = (-_w116)
    stop_force = _w107
    orifice_area = (Ao + (-_w131))
    tyre_force = _w171
    tyre_deflection = _w13
    tyre_energy = ca.if_else(_w18, (_w234 + _w235 + _w237 + _w238 + _w240 + _w242 + (-_w241) + (_w159*y) + (_w160*z2) + (_w164*y) + (_w165*z2) + (_w169*z2) + (_w241*tyre_table) + (tyre_table*_table_tyre_integral(_w13)) + (-(_w152*z2)) + (-(_w155*z2)) + (-(_w157*z2)) + (-(_w163*y)) + (-(_w170*y)) + (-(_w234*tyre_table)) + (-(_w235*tyre_table)) + (-(_w237*tyre_table)) + (-(_w238*tyre_table)) + (-(_w240*tyre_table)) + (-(_w242*tyre_table))), 0.0)
    gas_energy = ca.if_else((n == 1.0), (P0*V0*ca.log(_w76)), ((_w244*_w245*P0*ca.power(_w75, (-_w243))) + (-(_w244*_w245*P0*ca.power(V0, (-_w243))))))
    kinetic_energy = ((_w2*_w246) + (_w2*_w247) + (_w246*m1) + (_w247*m2) + (-(_w123*z2_dot)))
    bearing_friction_force = (-_w230)
    bearing_lower = _w179
    bearing_upper = _w200
    return ca.Function(
        'quarter_nonlinear',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, stroke_rate, strut_force, air_spring_force, orifice_force, friction_force, stop_force, orifice_area, tyre_force, tyre_deflection, tyre_energy, gas_energy, kinetic_energy, bearing_friction_force, bearing_lower, bearing_upper],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'stroke_rate', 'strut_force', 'air_spring_force', 'orifice_force', 'friction_force', 'stop_force', 'orifice_area', 'tyre_force', 'tyre_deflection', 'tyre_energy', 'gas_energy', 'kinetic_energy', 'bearing_friction_force', 'bearing_lower', 'bearing_upper'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: xdot differentiated by CasADi AD (exact)."""
    f = build_dynamics(tables)
    _x, _u, _p = ca.SX.sym('x', f.size1_in(1)), ca.SX.sym('u', f.size1_in(2)), ca.SX.sym('p', f.size1_in(3))
    xdot = f(0, _x, _u, _p)[0]
    return ca.Function('quarter_nonlinear_jacobians', [_x, _u, _p], [ca.jacobian(xdot, _x), ca.jacobian(xdot, _u)],
                       ['x', 'u', 'p'], ['A', 'B'])
