"""Derivation of the aircraft models from descriptions (issue 7): M, C, K by hand, timing, TOML, errors."""

import json
import time

import pytest
import sympy as sp

from derive import aircraft as A
from derive.assemble import assemble
from derive.export import derivation_hash, render_module


def S(name):
    return sp.Symbol(name, real=True)


def test_pitch_model_mck_equal_a_hand_derivation():
    m = assemble(A.aircraft_description(A.bundled("pitch")))
    assert [c.name for c in m.coordinates] == ["z1", "theta", "z2_nose", "z2_main"]
    m1, I, xc = S("m1"), S("I_pitch"), S("x_cg")
    # hand derivation: strut g acts at the body point z1 + a_g theta, a_g = x_g - x_cg; its force
    # F_g = k1_g (z2_g - z1 - a_g theta) + c1_g (rates) pushes the body up (moment a_g F_g) and the
    # wheel down; the tyre k2_g (y_g - z2_g) + c2_g (rates) pushes the wheel up.
    a = {g: S(f"xg_{g}") - xc for g in ("nose", "main")}
    k1, c1, k2, c2, m2 = ({g: S(f"{p}_{g}") for g in ("nose", "main")} for p in ("k1", "c1", "k2", "c2", "m2"))

    def strut_matrix(k):
        n, mn = k["nose"], k["main"]
        an, am = a["nose"], a["main"]
        return sp.Matrix([
            [n + mn, n * an + mn * am, -n, -mn],
            [n * an + mn * am, n * an ** 2 + mn * am ** 2, -n * an, -mn * am],
            [-n, -n * an, n, 0],
            [-mn, -mn * am, 0, mn]])

    M = sp.diag(m1, I, m2["nose"], m2["main"])
    K = strut_matrix(k1) + sp.diag(0, 0, k2["nose"], k2["main"])
    C = strut_matrix(c1) + sp.diag(0, 0, c2["nose"], c2["main"])
    F = sp.Matrix([0, 0, k2["nose"] * S("y_nose") + c2["nose"] * S("y_nose_dot"),
                   k2["main"] * S("y_main") + c2["main"] * S("y_main_dot")])
    for name, derived, hand in (("M", m.M, M), ("C", m.C, C), ("K", m.K, K), ("F", m.F, F)):
        assert (derived - hand).applyfunc(sp.expand) == sp.zeros(*hand.shape), f"{name} differs from the hand derivation"
    assert m.linear


def test_full_model_roll_terms_and_symmetry():
    m = assemble(A.aircraft_description(A.bundled("full")))
    assert len(m.coordinates) == 6 and len(m.states) == 12
    assert (m.K - m.K.T).applyfunc(sp.expand) == sp.zeros(6, 6) and (m.C - m.C.T).applyfunc(sp.expand) == sp.zeros(6, 6)
    b = {g: S(f"yg_{g}") - S("y_cg") for g in ("nose", "left", "right")}
    # roll stiffness sum k1_g b_g^2 (the body point moves by -b_g phi)
    assert sp.expand(m.K[2, 2] - sum(S(f"k1_{g}") * b[g] ** 2 for g in b)) == 0
    assert sp.expand(m.K[2, 4] - S("k1_left") * b["left"]) == 0


def test_full_model_derivation_and_export_take_under_30_s():
    t0 = time.perf_counter()
    text = render_module(assemble(A.aircraft_description(A.bundled("full"))), derivation_hash())
    elapsed = time.perf_counter() - t0
    assert elapsed < 30.0, f"derivation + export of the full model took {elapsed:.1f} s (limit 30 s)"
    assert "def build_mck" in text and "'aircraft_full'" in text


def test_bundled_toml_records_the_runtime_defaults():
    from sim import Model

    for name in ("pitch", "full"):
        # the description carries every parameter's default (from the TOML); the runtime class is
        # built from the generated module's PARAMETER_INFO
        defaults = {q.name: q.default for q in A.aircraft_description(A.bundled(name)).parameters()}
        cls = Model(name).params_class
        assert defaults == pytest.approx(cls().as_dict(), rel=1e-15), f"{name}.toml and {cls.__name__} disagree"


def test_units_in_toml_are_converted(tmp_path):
    text = (A.BUNDLED_DIR / "pitch.toml").read_text().replace('mass = "19800 kg"', 'mass = "19.8 t"') \
        .replace('k = "81144.65 N/m"', 'k = "81.14465 kN/m"').replace('x = "9.72 m"', 'x = "9720 mm"')
    path = tmp_path / "p.toml"
    path.write_text(text)
    a = A.load_aircraft(path)
    assert a.mass == pytest.approx(19800.0, rel=1e-15)
    assert a.gears[0].strut.k == pytest.approx(81144.65, rel=1e-15) and a.gears[0].x == pytest.approx(9.72)


def _write(tmp_path, old, new):
    text = (A.BUNDLED_DIR / "full.toml").read_text()
    assert old in text
    path = tmp_path / "a.toml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize("old, new, message", [
    ('mass = "19800 kg"', 'mass = "19800 m"', r"body\.mass: inconsistent unit in '19800 m': expected mass \[kg\], found length \[m\]"),
    ('k = "1.0e6 N/m"', 'k = "1.0e6 N*s/m"', r"gears\.left\.tyre\.k: inconsistent unit .*expected stiffness \[N/m\], found damping"),
    ('x = "9.72 m"', 'x = "9.72 blorp"', r"gears\.nose\.x: unknown unit 'blorp'"),
    ('cg = { x = "1.08 m", y = "0 m" }', 'cg = { x = "1.08 m", y = "5 m" }', r"CG .* outside the gear polygon .*'right'"),
    ('cg = { x = "1.08 m", y = "0 m" }', 'cg = { x = "-1 m", y = "0 m" }', r"CG .* outside the gear polygon .*'left', 'right'"),
    ('[gears.right]', '[gears.nose2]\nx = "0 m"\n[gears.right]', r"gears\.nose2: missing 'strut', 'unsprung_mass', 'tyre'"),
    ('unsprung_mass = "90 kg"\n', '', r"gears\.nose: missing 'unsprung_mass'"),
    ('tyre = { k = "5.0e5 N/m", c = "1446.4 N*s/m" }', '', r"gears\.nose: missing 'tyre'"),
    ('type = "linear", k = "81144.65 N/m"', 'type = "hydraulic", k = "81144.65 N/m"', r"gears\.nose\.strut\.type: expected one of linear, oleo, active"),
    ('type = "linear", k = "81144.65 N/m", ', 'type = "linear", ', r"gears\.nose\.strut: missing 'k'"),
    ('unsprung_mass = "90 kg"', 'unsprung_mass = "-90 kg"', r"gear 'nose': unsprung_mass must be > 0 kg"),
    ('pitch_inertia = "4.1e5 kg*m^2"', 'pitch_inertia = "4.1e5 kg*m^2"\nwingspan = 29', r"body: unknown key\(s\) 'wingspan'"),
])
def test_toml_errors_name_the_entry(tmp_path, old, new, message):
    with pytest.raises(A.AircraftError, match=message):
        A.load_aircraft(_write(tmp_path, old, new))


def test_duplicate_names_and_collinear_gears_are_errors():
    a = A.bundled("full")
    dup = A.Aircraft(**{**a.__dict__, "gears": (a.gears[0], a.gears[1], a.gears[1])})
    with pytest.raises(A.AircraftError, match="duplicate gear name 'left'"):
        A.aircraft_description(dup)
    line = A.Aircraft(**{**a.__dict__, "gears": tuple(A.Gear(**{**g.__dict__, "y": 0.0}) for g in a.gears)})
    with pytest.raises(A.AircraftError, match="gears nose, left, right are on one line"):
        A.aircraft_description(line)
    stations = A.Aircraft(**{**a.__dict__, "stations": (a.stations[0], a.stations[0])})
    with pytest.raises(A.AircraftError, match="duplicate station name 'cockpit'"):
        A.aircraft_description(stations)
    missing = A.Aircraft(**{**a.__dict__, "gears": (A.Gear(**{**a.gears[0].__dict__, "strut": None}), *a.gears[1:])})
    with pytest.raises(A.AircraftError, match="gear 'nose': missing strut"):
        A.aircraft_description(missing)
    pitch = A.bundled("pitch")
    with pytest.raises(A.AircraftError, match="needs at least 2 gears, found 1 \\(nose\\)"):
        A.aircraft_description(A.Aircraft(**{**pitch.__dict__, "gears": pitch.gears[:1]}))


def test_oleo_and_active_gears_derive_from_the_same_builder():
    p = A.bundled("pitch")
    oleo = A.Aircraft(**{**p.__dict__, "name": "oleo_pitch",
                         "gears": tuple(A.Gear(**{**g.__dict__, "strut": A.OleoStrut()}) for g in p.gears)})
    d = A.aircraft_description(oleo)
    m = assemble(d)
    names = {q.name for q in m.parameters}
    assert {"P0_nose", "Ao_main", "g", "lam"} <= names and not m.linear and d.integrator == "cvodes"
    mixed = A.Aircraft(**{**p.__dict__, "gears": (A.Gear(**{**p.gears[0].__dict__, "strut": A.OleoStrut()}),
                                                  p.gears[1])})
    with pytest.raises(A.AircraftError, match="'nose' are oleo .* but 'main' are small-motion"):
        A.aircraft_description(mixed)
    active = A.Aircraft(**{**p.__dict__, "name": "active_pitch", "gears": (
        p.gears[0], A.Gear(**{**p.gears[1].__dict__, "strut": A.ActiveStrut(k=649157.2, c=74822.0)}))})
    ma = assemble(A.aircraft_description(active))
    assert "u_main" in {i.name for i in ma.inputs} and "Fa_main" in {s.name for s in ma.states}
    # the actuator force acts at the main gear's body point: +Fa on the body, moment a_main Fa
    qdd_theta = ma.xdot[ma.states.index(next(s for s in ma.states if s.name == "theta_dot"))]
    assert sp.expand(sp.diff(qdd_theta, S("Fa_main")) - (S("xg_main") - S("x_cg")) / S("I_pitch")) == 0


@pytest.mark.parametrize("pin, message", [
    ([[0.0, 0.0]], r"strut\.pin must be >= 2 pairs"),
    ([[0.0, 0.0], [0.2, 1e-4], [0.1, 1e-4]], r"strut\.pin strokes must be strictly increasing, pin\[2\]"),
    ([[0.0, 0.0], [0.2, 4.0e-4]], r"strut\.pin\[1\] area must satisfy 0 <= area < Ao = 0\.0004"),
    ([[0.0, 0.0], [0.2, "1 kg"]], r"strut\.pin\[1\]\.area: inconsistent unit .* expected area"),
    ("0.2 m", r"strut\.pin: expected a list of \[stroke, pin area\] pairs"),
])
def test_toml_metering_pin_errors_name_the_entry(tmp_path, pin, message):
    text = (A.BUNDLED_DIR / "pitch.toml").read_text()
    old = 'strut = { type = "linear", k = "649157.2 N/m", c = "74822 N*s/m" }'
    assert old in text
    text = text.replace('strut = { type = "linear", k = "81144.65 N/m", c = "9352.75 N*s/m" }', 'strut = { type = "oleo" }')
    text = text.replace(old, f'strut = {{ type = "oleo", pin = {json.dumps(pin)} }}')
    path = tmp_path / "pin.toml"
    path.write_text(text)
    with pytest.raises(A.AircraftError, match=message):
        A.load_aircraft(path)


def test_tyre_curve_keys_belong_to_oleo_gears(tmp_path):
    text = (A.BUNDLED_DIR / "pitch.toml").read_text()
    old = 'tyre = { k = "5.0e5 N/m", c = "1446.4 N*s/m" }'
    path = tmp_path / "kq.toml"
    path.write_text(text.replace(old, 'tyre = { k = "5.0e5 N/m", c = "1446.4 N*s/m", kq = "1e7 N/m^2" }'))
    with pytest.raises(A.AircraftError, match=r"tyre\.kq must be finite, and 0 unless the strut is oleo"):
        A.load_aircraft(path)
