"""Aircraft on oleo-pneumatic gears at run time (issue 7, docs/guide/aircraft.md): static equilibrium,
linearisation, modes, simulate() from rest and `landing-gear modes` for a user model.

One user model is derived per module (through `landing-gear derive`, i.e. the child-process
derivation of ``derive.user``): the bundled pitch aircraft with both struts replaced by oleo
struts.  The struts are the quarter model's oleo strut scaled to the gear's static load share
(areas and gas volume × load share / 8800 kg: nose × 1/4, lumped mains × 2), so each gear is the
quarter gear's gas spring at the same pressure and stroke; the defaults of ``OleoStrut`` itself
(sized for 8800 kg) would leave the nose on its top-out stop and bottom the mains, which is
checked separately with parameter overrides.
"""

import json

import numpy as np
import pytest

from sim import simulate
from sim.aircraft import aircraft_equilibrium, aircraft_modes, linearise_aircraft
from sim.cli import main
from sim.errors import InputError, IntegrationError
from sim.core.model import Model, get_model
from sim.oleo.equilibrium import linearise_at_equilibrium, static_equilibrium
from sim.runway import Bump
from sim.simulation.simulate import initial_state

PitchParams = Model("pitch").params_class
OleoParams = Model("nonlinear").params_class

NAME = "oleo_pitch_test"
G = 9.81
#: oleo strut table of docs/theory/gear-models.md, written out independently of derive/ and sim/
QUARTER_STRUT = {"P0": 2.5e6, "Aa": 0.011310, "V0": 5.655e-3, "n": 1.1, "rho": 850.0, "Ah": 0.011310, "Cd": 0.6,
                 "Ao": 4.0e-4, "mu": 0.05, "v_eps": 0.01, "s_max": 0.40, "kstop": 1e8, "cstop": 1e5}
#: load share of each gear relative to the 8800 kg quarter gear (pitch.toml: nose 2200 kg, mains 17 600 kg)
SCALE = {"nose": 0.25, "main": 2.0}
#: bundled pitch geometry and gear data (derive/models/aircraft/pitch.toml)
M1, X_CG, XG = 19800.0, 1.08, {"nose": 9.72, "main": 0.0}
M2, K2, C2 = {"nose": 90.0, "main": 520.0}, {"nose": 5.0e5, "main": 2.0e6}, {"nose": 1446.4, "main": 7423.2}


def strut(gear):
    """The quarter strut scaled to a gear's load share: areas and volume × share, pressures alike."""
    k = SCALE[gear]
    return {key: (v * k if key in ("Aa", "V0", "Ah", "Ao") else v) for key, v in QUARTER_STRUT.items()}


#: a metering pin on the nose gear, written in the TOML description (stroke m, pin area m^2; Ao = 1e-4 m^2)
NOSE_PIN = ((0.0, 0.0), (0.2, 2.0e-5), (0.35, 5.0e-5))


def _toml_strut(gear):
    body = ", ".join(f"{k} = {v!r}" for k, v in strut(gear).items())  # bare TOML numbers are SI
    pin = ", pin = [" + ", ".join(f'["{a} m", "{b} m^2"]' for a, b in NOSE_PIN) + "]" if gear == "nose" else ""
    return "strut = { type = \"oleo\", " + body + pin + " }"


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    """Derive the oleo pitch aircraft with `landing-gear derive` (child process) and load it."""
    from derive.aircraft import BUNDLED_DIR, OleoStrut, load_aircraft

    tmp = tmp_path_factory.mktemp("oleo_aircraft")
    lines = (BUNDLED_DIR / "pitch.toml").read_text().replace('name = "aircraft_pitch"', f'name = "{NAME}"').splitlines()
    gear = None
    for i, line in enumerate(lines):
        if line.startswith("[gears."):
            gear = line[len("[gears."):-1]
        if line.startswith("strut = "):
            lines[i] = _toml_strut(gear)
    toml = tmp / "oleo_pitch.toml"
    toml.write_text("\n".join(lines) + "\n")
    parsed = load_aircraft(toml)
    assert [g.strut for g in parsed.gears] == [OleoStrut(**strut("nose"), pin=NOSE_PIN), OleoStrut(**strut("main"))]
    out = tmp / "gen"
    assert main(["derive", str(toml), "--out", str(out)]) == 0
    return Model(NAME, directory=out), out


def quarter_params(gear, lam):
    """The quarter nonlinear gear equivalent to one aircraft gear: m1 = its static load share / g."""
    share = M1 * X_CG / XG["nose"] if gear == "nose" else M1 * (XG["nose"] - X_CG) / XG["nose"]
    return OleoParams(m1=share, m2=M2[gear], k2=K2[gear], c2=C2[gear], lam=lam, **strut(gear))


@pytest.mark.parametrize("lam", [0.0, 0.4])
def test_equilibrium_balances_forces_and_moments(model, lam):
    m, _ = model
    eq = aircraft_equilibrium(m, lift_ratio=lam)
    assert eq.max_residual < 1e-6, f"residuals {eq.residuals} [N, N*m]"
    assert set(eq.residuals) == {"z1", "theta", "z2_nose", "z2_main"}
    # independent balance written from the statics: the struts carry the body weight less lift,
    # the moments of the strut forces about the CG cancel, each tyre carries its strut and wheel
    weight = M1 * G * (1 - lam)
    fs = eq.strut_force
    assert fs["nose"] + fs["main"] == pytest.approx(weight, rel=1e-12, abs=1e-6)
    moment = sum(fs[g] * (XG[g] - X_CG) for g in XG)
    assert abs(moment) < 1e-6 * weight * XG["nose"], f"moment about the CG {moment} N*m"
    assert fs["nose"] == pytest.approx(weight * X_CG / XG["nose"], rel=1e-10)
    for g in XG:
        assert eq.tyre_force[g] == pytest.approx(fs[g] + M2[g] * G, rel=1e-12), g
        assert eq.tyre_deflection[g] == pytest.approx(eq.tyre_force[g] / K2[g], rel=1e-10), g
    # state: velocities zero; the body point above each gear is its wheel minus the stroke
    x = dict(zip(m.state_names, eq.x))
    assert all(x[f"{c}_dot"] == 0.0 for c in eq.coordinates)
    for g, xg in XG.items():
        top = x["z1"] + (xg - X_CG) * x["theta"]
        assert x[f"z2_{g}"] - top == pytest.approx(eq.stroke[g], abs=1e-12), g


@pytest.mark.parametrize("lam", [0.0, 0.4])
def test_each_gear_reduces_to_the_quarter_gear(model, lam):
    m, _ = model
    eq = aircraft_equilibrium(m, lift_ratio=lam)
    for g in XG:
        q = static_equilibrium("nonlinear", quarter_params(g, lam))
        assert abs(eq.stroke[g] - q.stroke) < 1e-6, f"{g}: stroke {eq.stroke[g]} vs quarter {q.stroke} m"
        assert abs(eq.tyre_deflection[g] - q.tyre_deflection) < 1e-6, g
        assert eq.strut_force[g] == pytest.approx(q.strut_force, rel=1e-9), g
    # scaled like the quarter strut, every gear sits at the quarter gear's stroke at 8800 kg
    ref = static_equilibrium("nonlinear", OleoParams(lam=lam)).stroke
    assert eq.stroke["nose"] == pytest.approx(ref, abs=1e-9) and eq.stroke["main"] == pytest.approx(ref, abs=1e-9)


def test_unscaled_default_struts_rest_on_their_stops(model):
    """OleoStrut() defaults (sized for 8800 kg): the nose (2200 kg) stays on its top-out stop, the
    lumped mains (17 600 kg) bottom; the stroke then follows from the stop spring in closed form."""
    m, _ = model
    q = QUARTER_STRUT
    over = {f"{k}_{g}": v for g in XG for k, v in q.items()}
    eq = aircraft_equilibrium(m, lift_ratio=0.0, **over)
    assert eq.max_residual < 1e-6
    from scipy.optimize import brentq

    f = {g: M1 * G * (X_CG / XG["nose"] if g == "nose" else 1 - X_CG / XG["nose"]) for g in XG}

    def gas(s):
        return q["P0"] * q["Aa"] * (q["V0"] / (q["V0"] - q["Aa"] * s)) ** q["n"]

    # nose: gas + top-out stop k·s (s < 0) carry the load; mains: gas + bottoming stop k·(s − s_max)
    nose = brentq(lambda s: gas(s) + q["kstop"] * s - f["nose"], -1e-2, 0.0, xtol=1e-15)
    main = brentq(lambda s: gas(s) + q["kstop"] * (s - q["s_max"]) - f["main"], q["s_max"], q["s_max"] + 1e-2,
                  xtol=1e-15)
    assert nose < 0 and main > q["s_max"]
    assert eq.stroke["nose"] == pytest.approx(nose, abs=1e-12)
    assert eq.stroke["main"] == pytest.approx(main, abs=1e-12)


def test_equilibrium_errors(model):
    m, _ = model
    with pytest.raises(IntegrationError, match="lambda = 1.5 .*expected < 1e-06|lambda = 1.5: gear"):
        aircraft_equilibrium(m, lift_ratio=1.5)
    with pytest.raises(InputError, match="ground: unknown gear\\(s\\) 'tail'; expected nose, main"):
        aircraft_equilibrium(m, ground={"tail": 0.1})
    with pytest.raises(InputError, match="'pitch' has small-motion .* expected a model whose gears are oleo"):
        aircraft_equilibrium("pitch")
    with pytest.raises(InputError, match="'passive' is not an aircraft model"):
        aircraft_equilibrium("passive")


def test_raised_runway_shifts_the_equilibrium_rigidly(model):
    m, _ = model
    flat = aircraft_equilibrium(m, lift_ratio=0.0)
    up = aircraft_equilibrium(m, lift_ratio=0.0, ground={"nose": 0.05, "main": 0.05})
    x, x0 = dict(zip(m.state_names, up.x)), dict(zip(m.state_names, flat.x))
    for c in ("z1", "z2_nose", "z2_main"):
        assert x[c] - x0[c] == pytest.approx(0.05, abs=1e-10), c
    assert x["theta"] == pytest.approx(x0["theta"], abs=1e-12)


def test_linearisation_matches_central_differences(model):
    m, _ = model
    lin = linearise_aircraft(m, lift_ratio=0.0)
    eq = lin.equilibrium
    p = m.parameter_vector(eq.params)

    def f(x, u):
        return np.array(m.dynamics(0.0, x, u, p)[0]).ravel()

    def fd(fun, z0, h=1e-6):
        cols = []
        for j in range(len(z0)):
            dz = np.zeros(len(z0))
            dz[j] = h
            cols.append((fun(z0 + dz) - fun(z0 - dz)) / (2 * h))
        return np.array(cols).T

    A_fd = fd(lambda x: f(x, eq.u), eq.x)
    B_fd = fd(lambda u: f(eq.x, u), eq.u)
    for name, J, J_fd in (("A", lin.A, A_fd), ("B", lin.B, B_fd)):
        # an entry that is a sum of cancelling terms (∂z1''/∂θ': the nose and main moments about the
        # CG cancel) is compared against the geometric mean of its row and column magnitudes
        rows, cols = np.max(np.abs(J), axis=1, keepdims=True), np.max(np.abs(J), axis=0, keepdims=True)
        scale = np.maximum(np.abs(J), np.sqrt(rows * cols))
        err = np.max(np.abs(J - J_fd) / np.where(scale > 0, scale, 1.0))
        assert err < 1e-6, f"{name}: largest relative deviation from central differences {err:.2e}"
    assert lin.dynamic_states == m.state_names  # the oleo aircraft has no pure-integrator states
    assert np.array_equal(lin.A_dynamic, lin.A)


def _linear_pitch_params(lam):
    """PitchParams whose gears are the quarter linearisations (k1, c1, k2, c2) of the oleo gears."""
    over = {}
    for g in XG:
        q = linearise_at_equilibrium("nonlinear", quarter_params(g, lam))
        over.update({f"k1_{g}": q.k1, f"c1_{g}": q.c1, f"k2_{g}": q.k2, f"c2_{g}": q.c2, f"m2_{g}": M2[g]})
    return PitchParams(m1=M1, x_cg=X_CG, xg_nose=XG["nose"], xg_main=XG["main"], **over), over


def test_modes_at_the_equilibrium_match_the_equivalent_linear_pitch_model(model):
    """The linearisation of the aircraft is the assembly of the per-gear linearisations (each strut
    and tyre force depends on its own stroke/deflection only, and the kinematics are the same
    small-angle lever arms), so the linear pitch model on the quarter gears' equivalent k1, c1,
    k2, c2 must have the same modes up to rounding: 1e-6 relative is far below any physical
    difference (a 1 % error in a gear load changes k1 of the gas spring by about 2 %) and far above
    the ~1e-12 rounding of the two eigen-solutions."""
    m, _ = model
    lam = 0.0
    modes = aircraft_modes(m, m.params(lam=lam))
    kinds = {(md.name, md.oscillatory): md for md in modes}
    assert {("heave", True), ("pitch", True), ("wheel hop (nose)", False), ("wheel hop (main)", False)} <= set(kinds), \
        sorted(kinds)
    assert all(np.isfinite(md.natural_frequency) and md.natural_frequency > 0 for md in modes)
    lin_params, over = _linear_pitch_params(lam)
    lin = aircraft_modes("pitch", lin_params)
    assert [(md.name, md.oscillatory) for md in lin] == [(md.name, md.oscillatory) for md in modes]
    for md, ref in zip(modes, lin):
        assert md.natural_frequency == pytest.approx(ref.natural_frequency, rel=1e-6), md.name
        if md.damping_ratio is not None:
            assert md.damping_ratio == pytest.approx(ref.damping_ratio, rel=1e-6), md.name
    # the per-gear equivalents reported by the aircraft linearisation are the quarter ones
    gears = linearise_aircraft(m, lift_ratio=lam).gears
    for g in XG:
        for k in ("k1", "c1", "k2", "c2"):
            assert gears[g][k] == pytest.approx(over[f"{k}_{g}"], rel=1e-9), f"{k}_{g}"
    # the oscillatory heave is the body bouncing on the tyres with the struts held by the linearised
    # seal friction (c1 = mu·F/v_eps); the struts creep under it in first-order "heave"/"pitch" modes
    assert 1.0 < kinds[("heave", True)].frequency_hz < 3.0


def test_simulate_starts_from_the_equilibrium_and_stays_at_rest(model):
    m, _ = model
    p = m.params(lam=0.0)
    eq = aircraft_equilibrium(m, p)
    flat = Bump(start=50.0)  # reaches no gear within the run: a flat runway
    r = simulate(m, p, {"y_nose": flat, "y_main": flat}, t_end=1.0, dt=1e-3)
    X = np.array([r.states[k] for k in m.state_names])
    assert np.max(np.abs(X[:, 0] - eq.x)) == 0.0, "default x0 must be the solved equilibrium"
    drift = np.max(np.abs(X - eq.x[:, None]))
    assert drift < 1e-8, f"|x(t) - x_eq| reached {drift:.2e} over 1 s on a flat runway"
    # the quarter models keep x0 = 0 (nonlinear: touchdown, as before)
    for name in ("nonlinear", "pitch"):
        q = get_model(name)
        assert not np.any(initial_state(q, q.params())), name


def test_cli_modes_for_the_user_oleo_model(model, capsys):
    m, out = model
    assert main(["modes", "--dir", str(out), "--model", NAME, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    api = aircraft_modes(m, m.params(lam=0.0))
    assert data["model"] == NAME and data["parameters"]["lam"] == 0.0
    assert [d["mode"] for d in data["modes"]] == [md.name for md in api]
    for d, md in zip(data["modes"], api):
        assert d["natural_frequency_rad_s"] == pytest.approx(md.natural_frequency, rel=1e-12)
    e = data["equilibrium"]
    assert e["lift_ratio"] == 0.0 and e["max_residual"] < 1e-6
    assert e["stroke_m"]["main"] == pytest.approx(static_equilibrium("nonlinear", quarter_params("main", 0.0)).stroke,
                                                  abs=1e-9)
    assert main(["modes", "--dir", str(out), "--model", NAME, "--lift-ratio", "0.4", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["equilibrium"]["lift_ratio"] == 0.4
    assert main(["modes", "--dir", str(out), "--model", NAME, "--lift-ratio", "0.4", "--set", "lam=0.2"]) == 1
    assert "either as --lift-ratio or as --set lam" in capsys.readouterr().err
    assert main(["modes", "--model", "pitch", "--lift-ratio", "0.4"]) == 1
    assert "--lift-ratio applies to aircraft models on oleo gears, not 'pitch'" in capsys.readouterr().err


def test_recoil_orifice_and_tyre_curve_of_each_gear_are_the_quarter_gears(model):
    """With the recoil orifice on, a cubic tyre curve and a 5-knot metering pin on the nose (its TOML
    has 3), every gear's strut and tyre forces equal the quarter gear's at the same stroke, rates and
    tyre deflection (level body, 12 states)."""
    m, _ = model
    curve = {"nose": (3e6, 4e7), "main": (1e7, 2e8)}             # k2q [N/m^2], k2c [N/m^3]
    over = {}
    for g, (kq, kc) in curve.items():
        over.update({f"recoil_{g}": 1.0, f"Ar_{g}": 0.5 * strut(g)["Ao"], f"Cdr_{g}": 0.55, f"k2q_{g}": kq,
                     f"k2c_{g}": kc})
    pin5 = ((0.0, 0.1, 0.2, 0.3, 0.38), (0.0, 1e-5, 3e-5, 6e-5, 8e-5))   # 5 knots instead of the TOML's 3
    prm = m.params(**over, pin_s_nose=pin5[0], pin_a_nose=pin5[1])
    assert list(m.module.TABLES) == ["pin_nose"] and m.fit(prm).table_sizes == {"pin_nose": 5}
    m = m.fit(prm)
    rng = np.random.default_rng(16)
    names = list(m.state_names)
    for _ in range(12):
        x = np.zeros(len(names))
        x[names.index("z1")], x[names.index("z1_dot")] = rng.uniform(-0.3, 0.0), rng.uniform(-3, 3)
        for g in XG:
            x[names.index(f"z2_{g}")] = x[names.index("z1")] + rng.uniform(0.0, 0.38)        # stroke
            x[names.index(f"z2_{g}_dot")] = x[names.index("z1_dot")] + rng.uniform(-2, 2)   # stroke rate
        u = np.zeros(len(m.input_names))
        for g, d in zip(XG, rng.uniform(0.0, 0.08, 2)):   # runway under each tyre: the wheel plus a deflection d
            u[list(m.input_names).index(f"y_{g}")] = x[names.index(f"z2_{g}")] + d
        out = {k: v[0] for k, v in _outputs(m, x, u, prm).items()}
        for g, (kq, kc) in curve.items():
            q = quarter_params(g, 1.0).replace(recoil=1.0, Ar=0.5 * strut(g)["Ao"], Cdr=0.55, k2q=kq, k2c=kc)
            q = q.with_pin(*pin5) if g == "nose" else q
            qm = Model("nonlinear").fit(q)
            xq = np.zeros(len(qm.state_names))
            xq[:4] = [x[names.index("z1")], x[names.index(f"z2_{g}")], x[names.index("z1_dot")],
                      x[names.index(f"z2_{g}_dot")]]
            uq = np.array([u[list(m.input_names).index(f"y_{g}")], 0.0])
            ref = {k: v[0] for k, v in _outputs(qm, xq, uq, q).items()}
            assert out[f"strut_force_{g}"] == pytest.approx(ref["strut_force"], rel=1e-12), g
            assert out[f"tyre_force_{g}"] == pytest.approx(ref["tyre_force"], rel=1e-12), g


def _outputs(m, x, u, prm):
    """Every output of model ``m`` at state ``x`` and input ``u`` (shape (1,) arrays by name)."""
    import casadi as ca

    res = m.dynamics(0.0, ca.DM(x), ca.DM(u), ca.DM(m.parameter_vector(prm)))
    return {name: np.array(v).ravel() for name, v in zip(m.output_names, res[1:])}


def test_bump_peaks_of_an_oleo_aircraft_are_located_between_output_points(model):
    """simulate() of the oleo aircraft over a bump keeps a refiner: its peaks are >= every sample of
    the 5 ms grid and equal the 0.1 ms run's grid peaks to the sampling error of that fine grid."""
    m, _ = model
    p = m.params(lam=0.0)
    runway = {"y_nose": Bump(height=0.06, length=10.0, speed=30.0, start=0.3 + XG["nose"] / 30.0),
              "y_main": Bump(height=0.06, length=10.0, speed=30.0, start=0.3)}
    coarse = simulate(m, p, runway, t_end=1.2, dt=5e-3)
    fine = simulate(m, p, runway, t_end=1.2, dt=1e-4)
    assert coarse.refiner is not None
    got, ref = coarse.metrics().to_dict(), fine.metrics().to_dict()
    for key in ("peak_body_acceleration_m_s2", "peak_stroke_m", "peak_body_displacement_m"):
        sampled = {"peak_body_acceleration_m_s2": np.max(np.abs(coarse["body_acceleration"])),
                   "peak_stroke_m": np.max(np.abs(coarse["stroke"] - coarse["stroke"][0])),
                   "peak_body_displacement_m": np.max(np.abs(coarse["z1"] - coarse["z1"][0]))}[key]
        assert got[key] >= sampled * (1 - 1e-12), key
        assert got[key] == pytest.approx(ref[key], rel=1e-4), key   # the 0.1 ms grid samples to ~1e-5
    # the 5 ms samples alone read the peak body acceleration 7.7e-4 low: the refinement is what passes
    assert np.max(np.abs(coarse["body_acceleration"])) < ref["peak_body_acceleration_m_s2"] * (1 - 1e-4)
