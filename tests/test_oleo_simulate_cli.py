"""`landing-gear simulate --model nonlinear` starts from the solved static equilibrium (issue 4)."""

import csv
import json

import numpy as np
import pytest

from sim.cli import main
from sim.oleo.equilibrium import taxi

# defaults of docs/theory/gear-models.md, written out independently of the code
M1, M2, G, K2 = 8800.0, 260.0, 9.81, 1.0e6
P0, AA, V0, N = 2.5e6, 0.011310, 5.655e-3, 1.1


def spec_equilibrium(lam, y0=0.0):
    """Static equilibrium from docs/theory/gear-models.md by hand: gas force carries (1 − λ) m1 g, the tyre the rest."""
    w = (1 - lam) * M1 * G
    s = (V0 - V0 * (P0 * AA / w) ** (1 / N)) / AA  # Fair(s) = w
    d = (w + M2 * G) / K2
    return y0 - d - s, y0 - d, s


def run_json(capsys, *argv):
    assert main(["simulate", "--model", "nonlinear", "--json", *argv]) == 0
    return json.loads(capsys.readouterr().out)


def read_csv(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    cols = [c.split(" [")[0] for c in rows[0]]  # "z1 [m]" -> "z1"
    data = np.array(rows[1:], dtype=float)
    return {c: data[:, i] for i, c in enumerate(cols)}


def test_default_run_starts_at_equilibrium_and_stays_there_until_the_bump(capsys, tmp_path):
    out = run_json(capsys, "--t-end", "2", "--csv", str(tmp_path / "run.csv"))
    st = out["start"]
    assert st["start"] == "static_equilibrium" and st["lift_ratio"] == 0.0
    z1, z2, s = spec_equilibrium(0.0)
    assert st["initial_z1_m"] == pytest.approx(z1, rel=1e-9) and st["initial_z2_m"] == pytest.approx(z2, rel=1e-9)
    assert st["equilibrium"]["stroke_m"] == pytest.approx(s, rel=1e-9)
    assert st["equilibrium"]["max_residual_force_n"] < 1e-6
    assert out["parameters"]["lam"] == 0.0
    ts = read_csv(tmp_path / "run.csv")
    before = ts["t"] < 0.5  # the default bump reaches the tyre at t0 = 0.5 s
    drift = np.max(np.abs(ts["z1"][before] - z1)) + np.max(np.abs(ts["z2"][before] - z2))
    assert drift < 1e-9, f"the gear moved {drift:.2e} m before the bump: not started at rest"
    assert np.max(np.abs(ts["z1"] - z1)) > 1e-3, "the bump must move the body"
    # the CLI run is the library's taxi() over the same bump
    ref = taxi(t_end=2.0)
    assert out["metrics"]["peak_stroke_m"] == pytest.approx(ref.metrics().peak_stroke_m, rel=1e-9)
    assert st["metrics_about_start"]["peak_body_displacement_m"] == pytest.approx(
        np.max(np.abs(ref.states["z1"] - z1)), rel=1e-6)


def test_lift_ratio_and_constant_elevation_profile(capsys, tmp_path):
    """λ = 0.5 on a runway raised by 0.05 m everywhere: the equilibrium stands 0.05 m higher and stays put."""
    prof = tmp_path / "flat.csv"
    prof.write_text("distance_m,elevation_m\n" + "".join(f"{x:.1f},0.05\n" for x in np.linspace(0, 400, 41)))
    out = run_json(capsys, "--lift-ratio", "0.5", "--profile", str(prof), "--t-end", "1",
                   "--csv", str(tmp_path / "run.csv"))
    st = out["start"]
    z1, z2, s = spec_equilibrium(0.5, y0=0.05)
    assert st["start"] == "static_equilibrium" and st["lift_ratio"] == 0.5
    assert st["runway_elevation_t0_m"] == pytest.approx(0.05, abs=1e-12)
    assert st["initial_z1_m"] == pytest.approx(z1, rel=1e-9) and st["initial_z2_m"] == pytest.approx(z2, rel=1e-9)
    ts = read_csv(tmp_path / "run.csv")
    assert np.max(np.abs(ts["z1"] - z1)) < 1e-9 and np.max(np.abs(ts["z2"] - z2)) < 1e-9


def test_touchdown_start_is_reported_as_such(capsys):
    out = run_json(capsys, "--start", "touchdown", "--set", "lam=1", "--t-end", "0.2")
    assert out["start"]["start"] == "touchdown" and out["start"]["lift_ratio"] == 1.0
    assert out["start"]["initial_z1_m"] == 0.0 and out["start"]["initial_z2_m"] == 0.0


@pytest.mark.parametrize("argv,match", [
    (["--model", "passive", "--lift-ratio", "0.3"], "--lift-ratio applies to --model nonlinear only"),
    (["--model", "nonlinear", "--lift-ratio", "0.3", "--set", "lam=0.2"],
     "either as --lift-ratio or as --set lam"),
])
def test_option_errors(capsys, argv, match):
    assert main(["simulate", *argv]) == 1
    assert match in capsys.readouterr().err
