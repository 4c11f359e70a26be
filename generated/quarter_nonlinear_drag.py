# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
# model: quarter_nonlinear_drag
# derivation-sha256: 86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533
# tools: sympy 1.14.0, casadi 3.8.2, exporter format 3
"""Nonlinear quarter aircraft with wheel spin-up and fore-aft gear compliance (drag loads).

Derived by the free-body assembler in ``derive/`` from the description
``derive.catalog.MODELS['quarter_nonlinear_drag']``.  Every model function has the signature
``f(t, x, u, p)`` with named inputs ``t`` [s], ``x``, ``u``, ``p`` as listed below.

States x (16):
    0   z1               [m]  sprung mass: vertical displacement
    1   z2               [m]  unsprung mass: vertical displacement
    2   x2               [m]  wheel and axle: fore-aft deflection of the axle, forward positive
    3   theta_w          [rad]  wheel and axle: rotation angle, rolling forward positive
    4   z1_dot           [m/s]  rate of z1
    5   z2_dot           [m/s]  rate of z2
    6   x2_dot           [m/s]  rate of x2
    7   theta_w_dot      [rad/s]  rate of theta_w
    8   E_orifice        [J]  energy dissipated by the compression orifice and pin
    9   E_recoil         [J]  energy dissipated by the recoil orifice
    10  E_friction       [J]  energy dissipated by strut friction
    11  E_tyre_damping   [J]  energy dissipated in the tyre
    12  E_stop_damping   [J]  energy dissipated by the end-stop dampers
    13  E_sliding        [J]  energy dissipated by the tyre sliding on the runway
    14  E_drag_damping   [J]  energy dissipated by the gear's fore-aft damping
    15  E_forward        [J]  work of the forward motion (airframe forward kinetic energy spent)

Inputs u (2):
    0   y                [m]  runway elevation under the tyre
    1   y_dot            [m/s]  runway elevation rate under the tyre

Parameters p (36 scalars, then the table knots):
    0   m1               [kg]  sprung mass (aircraft body share)
    1   m2               [kg]  unsprung mass (wheel, axle, lower strut)
    2   Iw               [kg*m^2]  polar moment of inertia of the gear's wheels, tyres and brakes
    3   P0               [Pa]  gas pressure at full extension
    4   Aa               [m^2]  air (pneumatic) piston area
    5   V0               [m^3]  gas volume at full extension
    6   n                [1]  polytropic exponent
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
    19  kx               [N/m]  fore-aft (drag-plane) stiffness of the gear at the axle
    20  cx               [N*s/m]  fore-aft damping of the gear at the axle
    21  V_fwd            [m/s]  forward (ground) speed of the airframe, constant through the impact
    22  R_w              [m]  unloaded tyre radius
    23  mu_max           [1]  peak tyre-runway friction coefficient (smooth slip law)
    24  slip_peak        [1]  slip ratio at the friction peak (smooth slip law)
    25  C_mu             [1]  shape factor C of the smooth slip law (1 < C < 2)
    26  mu_c             [1]  sliding friction coefficient (Coulomb slip law)
    27  slip_law         [1]  slip-law switch: 0 = smooth slip curve, 1 = Coulomb sliding with lock-up
    28  wheel_phase      [1]  Coulomb phase: +1 sliding (wheel slower than the ground), 0 rolling, -1 sliding (wheel faster); set by the runtime's events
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
    15  ground_drag_force [N]  ground force on the tyre in the drag plane (aft positive)
    16  strut_drag_load  [N]  drag load the axle puts on the gear -(kx x2 + cx x2') (aft positive)
    17  slip_velocity    [m/s]  slip velocity V + x2' - omega R_e
    18  slip_ratio       [1]  slip ratio (V + x2' - omega R_e)/(V + x2')
    19  rolling_radius   [m]  rolling radius R_e = R_w - delta/3
    20  lock_force       [N]  no-slip (rolling) force of the Coulomb law
    21  wheel_speed      [rad/s]  wheel angular speed omega
    22  drag_spring_energy [J]  energy of the fore-aft spring kx x2^2/2

Linear (xdot = A x + B u exactly): False.
"""

import casadi as ca

NAME = 'quarter_nonlinear_drag'
TITLE = 'Nonlinear quarter aircraft with wheel spin-up and fore-aft gear compliance (drag loads)'
DERIVATION_SHA256 = '86c15b422375a52cc4b2370ec8b7124360822209bd42355518ffb042d58c4533'
LINEAR = False
INTEGRATOR = 'cvodes'
COORDINATES = ('z1', 'z2', 'x2', 'theta_w')
STATES = (
    ('z1', 'm', 'sprung mass: vertical displacement'),
    ('z2', 'm', 'unsprung mass: vertical displacement'),
    ('x2', 'm', 'wheel and axle: fore-aft deflection of the axle, forward positive'),
    ('theta_w', 'rad', 'wheel and axle: rotation angle, rolling forward positive'),
    ('z1_dot', 'm/s', 'rate of z1'),
    ('z2_dot', 'm/s', 'rate of z2'),
    ('x2_dot', 'm/s', 'rate of x2'),
    ('theta_w_dot', 'rad/s', 'rate of theta_w'),
    ('E_orifice', 'J', 'energy dissipated by the compression orifice and pin'),
    ('E_recoil', 'J', 'energy dissipated by the recoil orifice'),
    ('E_friction', 'J', 'energy dissipated by strut friction'),
    ('E_tyre_damping', 'J', 'energy dissipated in the tyre'),
    ('E_stop_damping', 'J', 'energy dissipated by the end-stop dampers'),
    ('E_sliding', 'J', 'energy dissipated by the tyre sliding on the runway'),
    ('E_drag_damping', 'J', "energy dissipated by the gear's fore-aft damping"),
    ('E_forward', 'J', 'work of the forward motion (airframe forward kinetic energy spent)'),
)
INPUTS = (
    ('y', 'm', 'runway elevation under the tyre'),
    ('y_dot', 'm/s', 'runway elevation rate under the tyre'),
)
PARAMETERS = (
    ('m1', 'kg', 'sprung mass (aircraft body share)'),
    ('m2', 'kg', 'unsprung mass (wheel, axle, lower strut)'),
    ('Iw', 'kg*m^2', "polar moment of inertia of the gear's wheels, tyres and brakes"),
    ('P0', 'Pa', 'gas pressure at full extension'),
    ('Aa', 'm^2', 'air (pneumatic) piston area'),
    ('V0', 'm^3', 'gas volume at full extension'),
    ('n', '1', 'polytropic exponent'),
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
    ('kx', 'N/m', 'fore-aft (drag-plane) stiffness of the gear at the axle'),
    ('cx', 'N*s/m', 'fore-aft damping of the gear at the axle'),
    ('V_fwd', 'm/s', 'forward (ground) speed of the airframe, constant through the impact'),
    ('R_w', 'm', 'unloaded tyre radius'),
    ('mu_max', '1', 'peak tyre-runway friction coefficient (smooth slip law)'),
    ('slip_peak', '1', 'slip ratio at the friction peak (smooth slip law)'),
    ('C_mu', '1', 'shape factor C of the smooth slip law (1 < C < 2)'),
    ('mu_c', '1', 'sliding friction coefficient (Coulomb slip law)'),
    ('slip_law', '1', 'slip-law switch: 0 = smooth slip curve, 1 = Coulomb sliding with lock-up'),
    ('wheel_phase', '1', "Coulomb phase: +1 sliding (wheel slower than the ground), 0 rolling, -1 sliding (wheel faster); set by the runtime's events"),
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
    ('ground_drag_force', 'N', 'ground force on the tyre in the drag plane (aft positive)'),
    ('strut_drag_load', 'N', "drag load the axle puts on the gear -(kx x2 + cx x2') (aft positive)"),
    ('slip_velocity', 'm/s', "slip velocity V + x2' - omega R_e"),
    ('slip_ratio', '1', "slip ratio (V + x2' - omega R_e)/(V + x2')"),
    ('rolling_radius', 'm', 'rolling radius R_e = R_w - delta/3'),
    ('lock_force', 'N', 'no-slip (rolling) force of the Coulomb law'),
    ('wheel_speed', 'rad/s', 'wheel angular speed omega'),
    ('drag_spring_energy', 'J', 'energy of the fore-aft spring kx x2^2/2'),
)
#: name -> (default [SI], validation rule, source), from the description
PARAMETER_INFO = {
    'm1': (8800.0, '> 0', 'seed: Table 3.1'),
    'm2': (260.0, '> 0', 'seed: Table 3.1'),
    'Iw': (10.0, '> 0', 'assumed: two wheels of 4.6 kg m^2 each (30 kg tyre at 0.35 m, 40 kg wheel and brake at 0.15 m) plus 10 %'),
    'P0': (2500000.0, '> 0', 'assumed: typical oleo charge pressure'),
    'Aa': (0.01131, '> 0', 'assumed: 120 mm piston'),
    'V0': (0.005655, '> 0', 'assumed: Aa x 0.5 m'),
    'n': (1.1, '> 0', 'assumed: dynamic (fast) compression'),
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
    'kx': (2310000.0, '> 0', 'assumed: places the fore-aft mode of the 260 kg unsprung mass at 15 Hz; no measured value for this gear'),
    'cx': (2450.0, '> 0', 'assumed: 5 % of critical, 2 zeta sqrt(kx m2), structural damping'),
    'V_fwd': (45.0, '> 0', 'assumed: VL1 = VS0 of a 20 t turboprop at landing weight (about 87 kt), CS 25.479(a)'),
    'R_w': (0.42, '> 0', 'assumed: a 33-in main-gear tyre of a 20 t turboprop'),
    'mu_max': (0.8, '> 0', 'assumed: dry concrete, up to about 0.8 (Sawyer & Kolnick, NASA TR R-20, 1959)'),
    'slip_peak': (0.1, '> 0', 'assumed: 0.1, longitudinal peak slip of pneumatic tyres 0.1-0.2 (Pacejka, Tyre and Vehicle Dynamics, 3rd ed., 2012, ch. 1)'),
    'C_mu': (1.65, '> 0', 'assumed: 1.65, the longitudinal shape factor of Bakker, Nyborg & Pacejka (SAE 870421, 1987)'),
    'mu_c': (0.5, '> 0', "assumed: 0.5, near the smooth law's full-slip value mu_max sin(C atan B) = 0.495 with its defaults"),
    'slip_law': (0.0, '0 or 1', 'assumed: the smooth slip curve'),
    'wheel_phase': (1.0, '-1, 0 or 1', 'assumed: +1, the wheel does not turn at touchdown'),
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
ALIASES = ('nonlinear_drag',)
KIND = 'oleo'
TRAITS = ('oleo',)
EXTRA = {'drag': {'speed': 'V_fwd', 'law': 'slip_law', 'phase': 'wheel_phase', 'sliding_friction': 'mu_c', 'slip': 'slip_velocity', 'lock': 'lock_force', 'ground': 'ground_drag_force', 'strut': 'strut_drag_load', 'wheel_speed': 'wheel_speed'}, 'limits': {'parameters': {'V_fwd': (1.0, 120.0, "spin-up at touchdown forward speeds; V_x = V + x' > 0 needs V well above |x'|"), 'C_mu': (1.000000001, 1.999999999, 'the smooth slip law peaks at slip_peak only for 1 < C_mu < 2')}}}
#: LaTeX of the derivation, for reports and notebooks (rendered there, not evaluated)
LATEX = {
    'force:air_spring': 'Aa P_{0} \\left(\\frac{V_{0}}{- Aa \\left(- z_{1} + z_{2}\\right) + V_{0}}\\right)^{n}',
    'force:orifice': '\\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(- z_{1} + z_{2} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(- z_{1} + z_{2} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\dot{z_{1}} - \\dot{z_{2}}}\\right|}{2}',
    'force:friction': 'Aa P_{0} \\mu \\left(\\frac{V_{0}}{- Aa \\left(- z_{1} + z_{2}\\right) + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)}',
    'force:stops': '\\begin{cases} cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + kstop \\left(- z_{1} + z_{2}\\right) & \\text{for}\\: z_{1} - z_{2} > 0 \\\\cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + kstop \\left(- s_{max} - z_{1} + z_{2}\\right) & \\text{for}\\: s_{max} < - z_{1} + z_{2} \\\\0 & \\text{otherwise} \\end{cases}',
    'force:drag_compliance': '- cx \\dot{x_{2}} - kx x_{2}',
    'force:ground_friction': '\\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\left(\\frac{slip_{law} \\left(1 - wheel_{phase}^{2}\\right) \\left(- cx \\dot{x_{2}} - kx x_{2} + m_{2} \\dot{\\theta_{w}} \\left(\\begin{cases} \\frac{\\dot{y}}{3} - \\frac{\\dot{z_{2}}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)\\right)}{1 + \\frac{m_{2} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)^{2}}{Iw}} + \\left(\\mu_{c} slip_{law} wheel_{phase} + \\mu_{max} \\left(1 - slip_{law}\\right) \\sin{\\left(C_{\\mu} \\operatorname{atan}{\\left(\\frac{\\left(V_{fwd} - \\dot{\\theta_{w}} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) + \\dot{x_{2}}\\right) \\tan{\\left(\\frac{\\pi}{2 C_{\\mu}} \\right)}}{slip_{peak} \\left(V_{fwd} + \\dot{x_{2}}\\right)} \\right)} \\right)}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)\\right),\\; - \\frac{slip_{law} \\left(1 - wheel_{phase}^{2}\\right) \\left(- cx \\dot{x_{2}} - kx x_{2} + m_{2} \\dot{\\theta_{w}} \\left(\\begin{cases} \\frac{\\dot{y}}{3} - \\frac{\\dot{z_{2}}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)\\right)}{1 + \\frac{m_{2} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)^{2}}{Iw}} - \\left(\\mu_{c} slip_{law} wheel_{phase} + \\mu_{max} \\left(1 - slip_{law}\\right) \\sin{\\left(C_{\\mu} \\operatorname{atan}{\\left(\\frac{\\left(V_{fwd} - \\dot{\\theta_{w}} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) + \\dot{x_{2}}\\right) \\tan{\\left(\\frac{\\pi}{2 C_{\\mu}} \\right)}}{slip_{peak} \\left(V_{fwd} + \\dot{x_{2}}\\right)} \\right)} \\right)}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)',
    'force:tyre': '\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}',
    'force:weight_z1': '- g m_{1}',
    'force:lift_z1': 'g lam m_{1}',
    'force:weight_z2': '- g m_{2}',
    'eom': '\\begin{aligned}m_{1}\\,\\ddot{z_{1}} &= Aa P_{0} \\mu \\left(\\frac{V_{0}}{- Aa \\left(- z_{1} + z_{2}\\right) + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)} + Aa P_{0} \\left(\\frac{V_{0}}{- Aa \\left(- z_{1} + z_{2}\\right) + V_{0}}\\right)^{n} + \\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(- z_{1} + z_{2} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(- z_{1} + z_{2} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\dot{z_{1}} - \\dot{z_{2}}}\\right|}{2} + g lam m_{1} - g m_{1} + \\begin{cases} cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + kstop \\left(- z_{1} + z_{2}\\right) & \\text{for}\\: z_{1} - z_{2} > 0 \\\\cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + kstop \\left(- s_{max} - z_{1} + z_{2}\\right) & \\text{for}\\: s_{max} < - z_{1} + z_{2} \\\\0 & \\text{otherwise} \\end{cases} \\\\ m_{2}\\,\\ddot{z_{2}} &= - Aa P_{0} \\mu \\left(\\frac{V_{0}}{- Aa \\left(- z_{1} + z_{2}\\right) + V_{0}}\\right)^{n} \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)} - Aa P_{0} \\left(\\frac{V_{0}}{- Aa \\left(- z_{1} + z_{2}\\right) + V_{0}}\\right)^{n} - \\frac{Ah^{3} \\rho \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) \\left(- \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)}\\right)}{2 Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(- z_{1} + z_{2} \\right)}\\right)^{2}} + \\frac{1}{Cd^{2} \\left(Ao - \\operatorname{table}_{pin}{\\left(- z_{1} + z_{2} \\right)}\\right)^{2}} + \\frac{recoil \\left(1 - \\tanh{\\left(\\frac{- \\dot{z_{1}} + \\dot{z_{2}}}{v_{eps}} \\right)}\\right)}{2 Ar^{2} Cdr^{2}}\\right) \\left|{\\dot{z_{1}} - \\dot{z_{2}}}\\right|}{2} - g m_{2} + \\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases} - \\begin{cases} cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + kstop \\left(- z_{1} + z_{2}\\right) & \\text{for}\\: z_{1} - z_{2} > 0 \\\\cstop \\left(- \\dot{z_{1}} + \\dot{z_{2}}\\right) + kstop \\left(- s_{max} - z_{1} + z_{2}\\right) & \\text{for}\\: s_{max} < - z_{1} + z_{2} \\\\0 & \\text{otherwise} \\end{cases} \\\\ m_{2}\\,\\ddot{x_{2}} &= - cx \\dot{x_{2}} - kx x_{2} - \\frac{slip_{law} \\left(1 - wheel_{phase}^{2}\\right) \\left(- cx \\dot{x_{2}} - kx x_{2} + m_{2} \\dot{\\theta_{w}} \\left(\\begin{cases} \\frac{\\dot{y}}{3} - \\frac{\\dot{z_{2}}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)\\right)}{1 + \\frac{m_{2} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)^{2}}{Iw}} - \\left(\\mu_{c} slip_{law} wheel_{phase} + \\mu_{max} \\left(1 - slip_{law}\\right) \\sin{\\left(C_{\\mu} \\operatorname{atan}{\\left(\\frac{\\left(V_{fwd} - \\dot{\\theta_{w}} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) + \\dot{x_{2}}\\right) \\tan{\\left(\\frac{\\pi}{2 C_{\\mu}} \\right)}}{slip_{peak} \\left(V_{fwd} + \\dot{x_{2}}\\right)} \\right)} \\right)}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\\\ Iw\\,\\ddot{\\theta_{w}} &= \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) \\left(\\frac{slip_{law} \\left(1 - wheel_{phase}^{2}\\right) \\left(- cx \\dot{x_{2}} - kx x_{2} + m_{2} \\dot{\\theta_{w}} \\left(\\begin{cases} \\frac{\\dot{y}}{3} - \\frac{\\dot{z_{2}}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)\\right)}{1 + \\frac{m_{2} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)^{2}}{Iw}} + \\left(\\mu_{c} slip_{law} wheel_{phase} + \\mu_{max} \\left(1 - slip_{law}\\right) \\sin{\\left(C_{\\mu} \\operatorname{atan}{\\left(\\frac{\\left(V_{fwd} - \\dot{\\theta_{w}} \\left(R_{w} - \\begin{cases} \\frac{y}{3} - \\frac{z_{2}}{3} & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right) + \\dot{x_{2}}\\right) \\tan{\\left(\\frac{\\pi}{2 C_{\\mu}} \\right)}}{slip_{peak} \\left(V_{fwd} + \\dot{x_{2}}\\right)} \\right)} \\right)}\\right) \\left(\\begin{cases} \\max\\left(0, c_{2} \\left(\\dot{y} - \\dot{z_{2}}\\right) + tyre_{table} \\operatorname{table}_{tyre}{\\left(y - z_{2} \\right)} + \\left(1 - tyre_{table}\\right) \\left(k_{2} \\left(y - z_{2}\\right) + k2c \\left(y - z_{2}\\right)^{3} + k2q \\left(y - z_{2}\\right)^{2}\\right)\\right) & \\text{for}\\: y - z_{2} > 0 \\\\0 & \\text{otherwise} \\end{cases}\\right)\\right)\\end{aligned}',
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
    _x = ca.SX.sym('x', 16)
    _u = ca.SX.sym('u', 2)
    _p = ca.SX.sym('p', 36 + 2 * _n['pin'] + 2 * _n['tyre'])
    z1 = _x[0]
    z2 = _x[1]
    x2 = _x[2]
    theta_w = _x[3]
    z1_dot = _x[4]
    z2_dot = _x[5]
    x2_dot = _x[6]
    theta_w_dot = _x[7]
    E_orifice = _x[8]
    E_recoil = _x[9]
    E_friction = _x[10]
    E_tyre_damping = _x[11]
    E_stop_damping = _x[12]
    E_sliding = _x[13]
    E_drag_damping = _x[14]
    E_forward = _x[15]
    y = _u[0]
    y_dot = _u[1]
    m1 = _p[0]
    m2 = _p[1]
    Iw = _p[2]
    P0 = _p[3]
    Aa = _p[4]
    V0 = _p[5]
    n = _p[6]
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
    kx = _p[19]
    cx = _p[20]
    V_fwd = _p[21]
    R_w = _p[22]
    mu_max = _p[23]
    slip_peak = _p[24]
    C_mu = _p[25]
    mu_c = _p[26]
    slip_law = _p[27]
    wheel_phase = _p[28]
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
    _w0 = (1.0/m1)
    _w1 = (g*m1)
    _w2 = (-z2)
    _w3 = (_w2 + z1)
    _w4 = (-_w3)
    _w5 = (Aa*P0)
    _w6 = (_w5*ca.power((V0/((V0 + (-(_w4*Aa))))), n))
    _w7 = (1.0/v_eps)
    _w8 = (-z2_dot)
    _w9 = (_w8 + z1_dot)
    _w10 = (-_w9)
    _w11 = ca.tanh((_w10*_w7))
    _w12 = (_w11*_w6*mu)
    _w13 = ca.constpow(Cd, 2)
    _w14 = (1.0/_w13)
    _w15 = _table_pin(_w4)
    _w16 = (Ao + (-_w15))
    _w17 = ca.power(_w16, (-2.0))
    _w18 = (_w14*_w17)
    _w19 = (1.0 + (-_w11))
    _w20 = ((1.0/2.0)*_w19*recoil)
    _w21 = ca.power(Ar, (-2.0))
    _w22 = ca.power(Cdr, (-2.0))
    _w23 = (_w21*_w22)
    _w24 = (_w18*_w20)
    _w25 = ca.constpow(Ah, 3)
    _w26 = ca.fabs(_w9)
    _w27 = (_w25*_w26*rho)
    _w28 = ((1.0/2.0)*_w27)
    _w29 = (_w10*cstop)
    _w30 = (_w3 > 0.0)
    _w31 = (s_max < _w4)
    _w32 = (_w12 + _w6 + (_w10*_w28*(_w18 + (-_w24) + (_w20*_w23))) + ca.if_else(_w30, (_w29 + (_w4*kstop)), ca.if_else(_w31, (_w29 + (kstop*((-_w3) + (-s_max)))), 0.0)))
    _w33 = (1.0/m2)
    _w34 = (_w8 + y_dot)
    _w35 = (_w2 + y)
    _w36 = (tyre_table*_table_tyre(_w35))
    _w37 = (_w36 + ((1.0 + (-tyre_table))*((_w35*k2) + (k2c*ca.constpow(_w35, 3)) + (k2q*ca.constpow(_w35, 2)))))
    _w38 = (_w35 > 0.0)
    _w39 = ca.if_else(_w38, ca.fmax(0.0, (_w37 + (_w34*c2))), 0.0)
    _w40 = ca.constpow(wheel_phase, 2)
    _w41 = ca.if_else(_w38, (((-1.0/3.0)*z2_dot) + ((1.0/3.0)*y_dot)), 0.0)
    _w42 = (cx*x2_dot)
    _w43 = (kx*x2)
    _w44 = (_w42 + _w43)
    _w45 = ca.if_else(_w38, (((-1.0/3.0)*z2) + ((1.0/3.0)*y)), 0.0)
    _w46 = (R_w + (-_w45))
    _w47 = (1.0/Iw)
    _w48 = (_w47*m2)
    _w49 = (mu_c*slip_law*wheel_phase)
    _w50 = (V_fwd + x2_dot)
    _w51 = (1.0/_w50)
    _w52 = ca.tan(((1.0/2.0)*3.141592653589793/(C_mu)))
    _w53 = (_w50 + (-(_w46*theta_w_dot)))
    _w54 = ((_w39*(_w49 + (mu_max*(1.0 + (-slip_law))*ca.sin((C_mu*ca.atan((_w51*_w52*_w53/(slip_peak)))))))) + (slip_law*(1.0 + (-_w40))*((-_w44) + (_w41*m2*theta_w_dot))/((1.0 + (_w48*ca.constpow(_w46, 2))))))
    _w55 = ca.constpow(_w10, 2)
    _w56 = (_w27*recoil)
    _w57 = ((1.0/4.0)*_w23*_w56)
    _w58 = ca.constpow(x2_dot, 2)
    _w59 = (V0 + (Aa*z1) + (-(Aa*z2)))
    _w60 = (V0/(_w59))
    _w61 = ca.power(_w60, n)
    _w62 = (_w5*_w61)
    _w63 = (_w0*_w62)
    _w64 = (_w57*z1_dot)
    _w65 = (_w0*_w64)
    _w66 = (_w57*z2_dot)
    _w67 = (_w0*_w66)
    _w68 = ca.tanh(((_w7*z1_dot) + (-(_w7*z2_dot))))
    _w69 = (_w68*mu)
    _w70 = ca.constpow(Ao, 2)
    _w71 = (2.0*_w13)
    _w72 = (_w70*_w71)
    _w73 = (4.0*_w13)
    _w74 = (_w15*Ao)
    _w75 = (_w73*_w74)
    _w76 = ca.constpow(_w15, 2)
    _w77 = (_w71*_w76)
    _w78 = (_w27/(((_w72*m1) + (_w77*m1) + (-(_w75*m1)))))
    _w79 = (_w70*_w73)
    _w80 = (8.0*_w13*_w74)
    _w81 = (_w73*_w76)
    _w82 = (_w56/(((_w79*m1) + (_w81*m1) + (-(_w80*m1)))))
    _w83 = (_w82*z1_dot)
    _w84 = (_w82*z2_dot)
    _w85 = ((cstop*z1_dot) + (kstop*z1) + (-(cstop*z2_dot)) + (-(kstop*z2)))
    _w86 = ca.if_else(_w30, (-_w85), ca.if_else(_w31, ((-_w85) + (-(kstop*s_max))), 0.0))
    _w87 = (_w33*_w66)
    _w88 = (1.0/((_w72*m2) + (_w77*m2) + (-(_w75*m2))))
    _w89 = (1.0/((_w79*m2) + (_w81*m2) + (-(_w80*m2))))
    _w90 = (_w56*_w89*z1_dot)
    _w91 = (k2*y)
    _w92 = (k2*z2)
    _w93 = ca.constpow(y, 3)
    _w94 = (_w93*k2c)
    _w95 = ca.constpow(y, 2)
    _w96 = (_w95*k2q)
    _w97 = ca.constpow(z2, 2)
    _w98 = (_w97*k2q)
    _w99 = (_w91*tyre_table)
    _w100 = (y*z2)
    _w101 = (2.0*_w100*k2q)
    _w102 = ca.constpow(z2, 3)
    _w103 = (_w102*k2c)
    _w104 = (_w103*tyre_table)
    _w105 = (_w94*tyre_table)
    _w106 = (3.0*k2c)
    _w107 = (_w106*_w97*y)
    _w108 = (_w106*_w95*z2)
    _w109 = (_w96*tyre_table)
    _w110 = (_w98*tyre_table)
    _w111 = ca.if_else(_w38, ca.fmax(0.0, (_w104 + _w107 + _w36 + _w91 + _w94 + _w96 + _w98 + (-_w101) + (-_w103) + (-_w105) + (-_w108) + (-_w109) + (-_w110) + (-_w92) + (-_w99) + (_w101*tyre_table) + (_w108*tyre_table) + (_w92*tyre_table) + (c2*y_dot) + (-(_w107*tyre_table)) + (-(c2*z2_dot)))), 0.0)
    _w112 = (-(_w62*_w69))
    _w113 = (_w27/((_w72 + _w77 + (-_w75))))
    _w114 = (_w56/((_w79 + _w81 + (-_w80))))
    _w115 = (_w114*z1_dot)
    _w116 = (_w114*z2_dot)
    _w117 = (_w115 + _w66 + (-_w116) + (-_w64) + (_w113*z2_dot) + (_w115*_w68) + (_w66*_w68) + (-(_w113*z1_dot)) + (-(_w116*_w68)) + (-(_w64*_w68)))
    _w118 = ((1.0/2.0)*k2)
    _w119 = (_w118*_w95)
    _w120 = (_w118*_w97)
    _w121 = ((1.0/4.0)*k2c)
    _w122 = (_w121*ca.constpow(y, 4))
    _w123 = (_w121*ca.constpow(z2, 4))
    _w124 = ((1.0/3.0)*k2q)
    _w125 = (_w124*_w93)
    _w126 = (_w102*_w124)
    _w127 = ((3.0/2.0)*_w95*_w97*k2c)
    _w128 = ((-1.0) + n)
    _w129 = ca.power(V0, n)
    _w130 = (1.0/_w128)
    _w131 = ((1.0/2.0)*m2)
    _w132 = (1.0/(1.0 + (_w48*ca.constpow(R_w, 2)) + (_w48*ca.if_else(_w38, (((-2.0/9.0)*_w100) + ((1.0/9.0)*_w95) + ((1.0/9.0)*_w97)), 0.0)) + ((-2.0)*_w45*_w48*R_w)))
    _w133 = (_w132*_w42)
    _w134 = (_w133*slip_law)
    _w135 = (_w132*_w43)
    _w136 = (_w135*slip_law)
    _w137 = (_w132*_w41*m2*slip_law*theta_w_dot)
    _w138 = (_w52/(((V_fwd*slip_peak) + (slip_peak*x2_dot))))
    _w139 = (R_w*theta_w_dot)
    _w140 = (_w45*theta_w_dot)
    _w141 = (_w111*mu_max*ca.sin((C_mu*ca.atan(((_w138*_w140) + (_w138*V_fwd) + (_w138*x2_dot) + (-(_w138*_w139)))))))
    xdot = ca.vertcat(
        z1_dot,
        z2_dot,
        x2_dot,
        theta_w_dot,
        (_w0*(_w32 + (-_w1) + (_w1*lam))),
        (_w33*(_w39 + (-_w32) + (-(g*m2)))),
        (_w33*((-_w44) + (-_w54))),
        (_w46*_w47*_w54),
        (_w28*_w55*((-_w24) + (_w14*_w17))),
        (_w19*_w55*_w57),
        (_w10*_w12),
        ca.if_else(_w38, ((_w34*_w39) + (-(_w34*_w37))), 0.0),
        (_w55*cstop*ca.if_else(ca.logic_or(_w30, _w31), 1.0, 0.0)),
        (_w53*_w54),
        (_w58*cx),
        (_w54*V_fwd))
    body_acceleration = (_w63 + _w67 + _w83 + (-_w65) + (-_w84) + (-g) + (_w0*_w86) + (_w67*_w68) + (_w68*_w83) + (_w78*z2_dot) + (g*lam) + (-(_w63*_w69)) + (-(_w65*_w68)) + (-(_w68*_w84)) + (-(_w78*z1_dot)))
    wheel_acceleration = ((-_w87) + (-_w90) + (-g) + (_w111*_w33) + (-(_w33*_w62)) + (-(_w33*_w86)) + (-(_w68*_w87)) + (-(_w68*_w90)) + (-(_w27*_w88*z2_dot)) + (_w25*_w26*_w88*rho*z1_dot) + (_w25*_w26*_w89*recoil*rho*z2_dot) + (_w33*_w61*_w68*Aa*P0*mu) + (_w25*_w26*_w68*_w89*recoil*rho*z2_dot) + ((1.0/4.0)*_w21*_w22*_w25*_w26*_w33*recoil*rho*z1_dot) + ((1.0/4.0)*_w21*_w22*_w25*_w26*_w33*_w68*recoil*rho*z1_dot))
    stroke = _w4
    stroke_rate = _w10
    strut_force = (_w112 + _w117 + _w62 + _w86)
    air_spring_force = _w62
    orifice_force = _w117
    friction_force = _w112
    stop_force = _w86
    orifice_area = _w16
    tyre_force = _w111
    tyre_deflection = _w35
    tyre_energy = ca.if_else(_w38, (_w119 + _w120 + _w122 + _w123 + _w125 + _w127 + (-_w126) + (_w104*y) + (_w105*z2) + (_w109*z2) + (_w126*tyre_table) + (_w98*y) + (_w99*z2) + (tyre_table*_table_tyre_integral(_w35)) + (-(_w103*y)) + (-(_w110*y)) + (-(_w119*tyre_table)) + (-(_w120*tyre_table)) + (-(_w122*tyre_table)) + (-(_w123*tyre_table)) + (-(_w125*tyre_table)) + (-(_w127*tyre_table)) + (-(_w91*z2)) + (-(_w94*z2)) + (-(_w96*z2))), 0.0)
    gas_energy = ca.if_else((n == 1.0), (P0*V0*ca.log(_w60)), ((_w129*_w130*P0*ca.power(_w59, (-_w128))) + (-(_w129*_w130*P0*ca.power(V0, (-_w128))))))
    kinetic_energy = ((_w131*_w58) + (_w131*ca.constpow(z2_dot, 2)) + ((1.0/2.0)*Iw*ca.constpow(theta_w_dot, 2)) + ((1.0/2.0)*m1*ca.constpow(z1_dot, 2)))
    ground_drag_force = (_w137 + _w141 + (-_w134) + (-_w136) + (_w111*_w49) + (_w134*_w40) + (_w136*_w40) + (-(_w137*_w40)) + (-(_w141*slip_law)))
    strut_drag_load = (-_w44)
    slip_velocity = (_w140 + _w50 + (-_w139))
    slip_ratio = ((_w140*_w51) + (_w51*V_fwd) + (_w51*x2_dot) + (-(_w139*_w51)))
    rolling_radius = _w46
    lock_force = ((-_w133) + (-_w135) + (_w132*_w41*m2*theta_w_dot))
    wheel_speed = theta_w_dot
    drag_spring_energy = ((1.0/2.0)*kx*ca.constpow(x2, 2))
    return ca.Function(
        'quarter_nonlinear_drag',
        [_t, _x, _u, _p],
        [xdot, body_acceleration, wheel_acceleration, stroke, stroke_rate, strut_force, air_spring_force, orifice_force, friction_force, stop_force, orifice_area, tyre_force, tyre_deflection, tyre_energy, gas_energy, kinetic_energy, ground_drag_force, strut_drag_load, slip_velocity, slip_ratio, rolling_radius, lock_force, wheel_speed, drag_spring_energy],
        ['t', 'x', 'u', 'p'],
        ['xdot', 'body_acceleration', 'wheel_acceleration', 'stroke', 'stroke_rate', 'strut_force', 'air_spring_force', 'orifice_force', 'friction_force', 'stop_force', 'orifice_area', 'tyre_force', 'tyre_deflection', 'tyre_energy', 'gas_energy', 'kinetic_energy', 'ground_drag_force', 'strut_drag_load', 'slip_velocity', 'slip_ratio', 'rolling_radius', 'lock_force', 'wheel_speed', 'drag_spring_energy'],
    )


def build_jacobians(tables=None):
    """Named CasADi Function ``(x, u, p) -> (A, B)``: xdot differentiated by CasADi AD (exact)."""
    f = build_dynamics(tables)
    _x, _u, _p = ca.SX.sym('x', f.size1_in(1)), ca.SX.sym('u', f.size1_in(2)), ca.SX.sym('p', f.size1_in(3))
    xdot = f(0, _x, _u, _p)[0]
    return ca.Function('quarter_nonlinear_drag_jacobians', [_x, _u, _p], [ca.jacobian(xdot, _x), ca.jacobian(xdot, _u)],
                       ['x', 'u', 'p'], ['A', 'B'])
