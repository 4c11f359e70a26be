"""A user's own model with no edit in sim/ or generated/: a Python description with a new element.

The description (written into a temporary folder) is a quarter gear whose tyre is progressive,
F = k2 δ + k3 δ³ + c2 δ', with one new parameter k3 and its default.  It is derived with
``landing-gear derive FILE.py``, simulated with ``landing-gear simulate --dir``, and compared with
an independent SciPy ``solve_ivp`` of the same equations written out here.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

REPO = Path(__file__).resolve().parent.parent

DESCRIPTION = '''
"""A quarter gear on a progressive (cubic) tyre."""
from dataclasses import dataclass

from derive.description import ModelDescription
from derive.elements import Damper, Ground, Spring, Tyre
from derive.kinematics import Point
from derive.models.quarter import BODY, WHEEL, c1, c2, k1, k2, quarter_outputs
from derive.symbols import Quantity, param

k3 = param("k3", "N/m^3", "cubic tyre stiffness", 5.0e10, "assumed: progressive tyre, +19 % force at 6 cm")


@dataclass(frozen=True)
class ProgressiveTyre(Tyre):
    """F = k δ + k3 δ³ + c δ' (always in contact)."""

    LINEAR_FORCE = False
    k3: Quantity = None

    def force(self, kin):
        d = self.compression(kin)
        return self.k.symbol * d + self.k3.symbol * d ** 3 + self.c.symbol * self.compression_rate(kin)

    def parameters(self):
        return [self.k, self.k3, self.c]


def description():
    return ModelDescription(
        name="progressive_quarter",
        title="Quarter gear on a progressive tyre (user description)",
        bodies=(BODY, WHEEL),
        elements=(Spring("strut_spring", Point("z1"), Point("z2"), k=k1),
                  Damper("strut_damper", Point("z1"), Point("z2"), c=c1),
                  ProgressiveTyre("tyre", Point("z2"), Ground("y"), k=k2, c=c2, k3=k3)),
        outputs=quarter_outputs(),
    )
'''

#: the bump the CLI simulates by default: 0.06 m x 44 m at 55 m/s from 0.5 s, 5 s run, 1 ms grid
H, L, V, T0, T_END, DT = 0.06, 44.0, 55.0, 0.5, 5.0, 1e-3
#: defaults of the bundled quarter gear, and the new parameter
M1, M2, K1, C1, K2, C2, K3 = 8800.0, 260.0, 324578.6, 37411.0, 1.0e6, 3711.6, 5.0e10


def _bump(t):
    """Runway elevation [m] and rate [m/s] of the 1-cosine bump."""
    on = (t >= T0) & (t <= T0 + L / V)
    w = 2 * np.pi * V / L
    return np.where(on, H / 2 * (1 - np.cos(w * (t - T0))), 0.0), np.where(on, H / 2 * w * np.sin(w * (t - T0)), 0.0)


def _rhs(t, x):
    z1, z2, v1, v2 = x
    y, yd = _bump(np.asarray(t))
    d = y - z2
    fs = K1 * (z2 - z1) + C1 * (v2 - v1)            # strut force on the body
    ft = K2 * d + K3 * d ** 3 + C2 * (yd - v2)      # progressive tyre force on the wheel
    return [v1, v2, fs / M1, (-fs + ft) / M2]


def _reference():
    """SciPy solve_ivp of the same equations (DOP853, rtol 1e-11), integrated piecewise across the bump's
    start and end so that the input's kinks fall on step boundaries."""
    t = DT * np.arange(round(T_END / DT) + 1)
    x = np.zeros(4)
    out = np.zeros((4, t.size))
    edges = [0.0, T0, T0 + L / V, T_END]
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (t >= a - 1e-12) & (t <= b + 1e-12)
        sol = solve_ivp(_rhs, (a, b), x, method="DOP853", rtol=1e-11, atol=1e-13, t_eval=t[sel])
        out[:, sel] = sol.y
        x = sol.y[:, -1]
    acc = np.array([_rhs(tk, out[:, k])[2] for k, tk in enumerate(t)])
    return t, out, acc


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "sim.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=600)


@pytest.fixture(scope="module")
def derived(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("user_model")
    (tmp / "progressive.py").write_text(DESCRIPTION)
    watched = [*sorted((REPO / "sim").rglob("*.py")), *sorted((REPO / "generated").iterdir())]
    before = {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in watched if p.is_file()}
    r = _cli("derive", "progressive.py", "--out", "models", cwd=tmp)
    assert r.returncode == 0, r.stderr
    after = {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in watched if p.is_file()}
    assert after == before, "deriving a user model changed a file of sim/ or generated/"
    return tmp


def test_the_new_parameter_and_element_reach_the_generated_module(derived):
    man = json.loads((derived / "models" / "manifest.json").read_text())
    entry = man["models"]["progressive_quarter"]
    assert entry["kind"] == "quarter" and entry["aliases"] == ["progressive_quarter"] and not entry["linear"]
    text = (derived / "models" / "progressive_quarter.py").read_text()
    assert "'k3': (50000000000.0, '> 0', 'assumed: progressive tyre" in text
    sys.path.insert(0, str(REPO))
    from sim import Model

    m = Model("progressive_quarter", directory=derived / "models")
    assert m.params().k3 == K3 and m.params().k1 == K1
    assert m.params_class.info()[m.params_class.names().index("k3")]["source"].startswith("assumed:")


def test_cli_simulation_matches_an_independent_scipy_solution(derived):
    r = _cli("simulate", "--dir", "models", "--model", "progressive_quarter", "--json", cwd=derived)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)["metrics"]
    t, x, acc = _reference()
    z1 = x[0]
    ref_peaks = {"peak_body_displacement_m": np.max(np.abs(z1)), "peak_body_acceleration_m_s2": np.max(np.abs(acc)),
                 "peak_stroke_m": np.max(np.abs(x[0] - x[1])),
                 "rms_body_acceleration_m_s2": np.sqrt(np.trapezoid(acc ** 2, t) / t[-1])}
    for key, ref in ref_peaks.items():
        assert got[key] == pytest.approx(ref, rel=1e-6), key
    # the tyre's nonlinearity matters here: the linear tyre gives another peak acceleration
    assert abs(ref_peaks["peak_body_acceleration_m_s2"] / 2.086467 - 1) > 1e-3
    outside = np.flatnonzero(np.abs(z1) > 0.02 * np.max(np.abs(z1)))
    assert got["settling_time_s"] == pytest.approx(t[outside[-1]] - T0, abs=DT + 1e-12)


def test_the_user_model_runs_in_monte_carlo_and_modes_too(derived):
    r = _cli("montecarlo", "--dir", "models", "--model", "progressive_quarter", "--samples", "4", "--t-end", "1",
             "--t-skip", "0.2", "--no-progress", "--json", cwd=derived)
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["model"] == "progressive_quarter" and summary["samples"] == 4


def test_a_description_without_defaults_is_refused_naming_the_file(tmp_path):
    bad = textwrap.dedent(DESCRIPTION).replace(
        'param("k3", "N/m^3", "cubic tyre stiffness", 5.0e10, "assumed: progressive tyre, +19 % force at 6 cm")',
        'param("k3", "N/m^3", "cubic tyre stiffness")')
    (tmp_path / "bad.py").write_text(bad)
    r = _cli("derive", "bad.py", "--out", "models", cwd=tmp_path)
    assert r.returncode == 1
    assert "bad.py" in r.stderr and "'k3' declares no default" in r.stderr
    assert not (tmp_path / "models" / "progressive_quarter.py").exists()


def _refused_variant(tmp_path, old, new):
    """Derive DESCRIPTION with ``old`` replaced by ``new``; return the CLI's stderr (exit 1, nothing written)."""
    text = textwrap.dedent(DESCRIPTION)
    assert old in text
    (tmp_path / "bad.py").write_text(text.replace(old, new))
    r = _cli("derive", "bad.py", "--out", "models", cwd=tmp_path)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and r.stderr.startswith("landing-gear derive: error: bad.py: ")
    assert not (tmp_path / "models").exists()
    return r.stderr


def test_a_default_breaking_its_rule_is_refused_naming_it(tmp_path):
    err = _refused_variant(tmp_path, '"cubic tyre stiffness", 5.0e10', '"cubic tyre stiffness", -5.0e10')
    assert "parameter 'k3': default -50000000000.0 N/m^3 breaks its rule '> 0'" in err


def test_a_cubic_stiffness_in_the_wrong_unit_is_refused_naming_the_element(tmp_path):
    err = _refused_variant(tmp_path, 'param("k3", "N/m^3"', 'param("k3", "N/m"')
    # k2·δ [N] + k3·δ³ [kg m^3 s^-2] + c2·δ' [N]
    assert "element 'tyre' (ProgressiveTyre): force" in err and "terms of different dimension" in err
    assert "has force [N], k3*(y - z2)**3 has [kg m^3 s^-2]" in err
