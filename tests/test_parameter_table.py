"""The parameter table, now read from the generated metadata, holds what it held before the redesign.

``tests/data/parameter_table_before.json`` is the report's parameter table of the last release
with hand-typed parameter classes (names, defaults as printed with ``%.10g``, units, and the class of
each source: seed / reconstructed / assumed).  The metering-pin tables ``pin_s``/``pin_a`` are one
row each now; their entries are compared one by one.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from sim.core.model import get_model, registry
from sim.core.params import parameter_table

pytestmark = pytest.mark.stored_reference

BEFORE = json.loads((Path(__file__).parent / "data" / "parameter_table_before.json").read_text())["rows"]


def _now() -> dict:
    rows = {}
    for r in parameter_table(*(get_model(n).params_class for n in registry())):
        cls = r["source"].split(":", 1)[0]
        if isinstance(r["default"], tuple):
            for k, v in enumerate(r["default"]):
                rows[f"{r['name']}{k}"] = (v, r["unit"], cls)
        else:
            rows[r["name"]] = (r["default"], r["unit"], cls)
    return rows


#: parameters added since: the recoil orifice and the tyre curve of the oleo gear (all "assumed", and
#: off by default: recoil = 0, k2q = k2c = 0, tyre_table = 0, so every earlier figure stays)
ADDED = {"Ar": (2.0e-4, "m^2"), "Cdr": (0.6, "1"), "recoil": (0.0, "1"), "k2q": (0.0, "N/m^2"),
         "k2c": (0.0, "N/m^3"), "tyre_table": (0.0, "1"), "tyre_d0": (0.0, "m"), "tyre_d1": (0.1, "m"),
         "tyre_f0": (0.0, "N"), "tyre_f1": (1.0e5, "N"),
         # the active gears' sensors: selection weights, static gains (off: 0) and noise densities
         "w_ba": (0.0, "-"), "w_jd": (0.0, "-"), "Ks_ba": (0.0, "u/(m/s^2)"), "Ks_bv": (0.0, "u/(m/s)"),
         "Ks_bd": (0.0, "u/(m)"), "Ks_st": (0.0, "u/(m)"), "Ks_sv": (0.0, "u/(m/s)"), "Ks_jd": (0.0, "u/(m)"),
         "sn_ba": (1e-3, "m/s^1.5"), "sn_bv": (1e-4, "m/s^0.5"), "sn_bd": (1e-4, "m*s^0.5"),
         "sn_st": (1e-5, "m*s^0.5"), "sn_sv": (1e-4, "m/s^0.5"), "sn_jd": (1e-5, "m*s^0.5"),
         # the shimmy benchmark (Somieski 1997): its own model, no name shared with the vertical ones
         "Iz": (1.0, "kg*m^2"), "e": (0.1, "m"), "c": (1.0e5, "N*m/rad"), "k": (50.0, "N*m*s/rad"),
         "sigma": (0.3, "m"), "a": (0.1, "m"), "cF_alpha": (20.0, "1/rad"), "cM_alpha": (2.0, "m/rad"),
         "kappa": (270.0, "N*m^2/rad"), "Fz": (9000.0, "N"), "V": (50.0, "m/s"),
         # its nonlinear laws (the saturating tyre; freeplay and friction off: 0) and the nose gear
         "alpha_s": (math.radians(5.0), "rad"), "alpha_g": (math.radians(10.0), "rad"), "delta_c": (0.0, "rad"),
         "delta_d": (0.0, "rad"), "eps_f": (1e-4, "rad"), "M_f": (0.0, "N*m"), "w_f": (0.01, "rad/s"),
         "Iz_ng": (4.0, "kg*m^2"), "e_ng": (0.08, "m"), "rake_ng": (math.radians(7.0), "rad"), "m_u_ng": (80.0, "kg"),
         "c_ng": (1.5e5, "N*m/rad"), "k_ng": (40.0, "N*m*s/rad"), "k_u_ng": (1.2e6, "N/m"), "c_u_ng": (600.0, "N*s/m"),
         "sigma_ng": (0.3, "m"), "a_ng": (0.08, "m"), "cF_ng": (12.0, "1/rad"), "cM_ng": (1.0, "m/rad"),
         "kappa_ng": (200.0, "N*m^2/rad"), "Fz_ng": (21582.0, "N"), "V_ng": (40.0, "m/s"),
         # the inclined strut (vertical by default: alpha = 0) and the two-stage gear's second chamber
         "alpha": (0.0, "rad"), "mu_b": (0.07, "1"), "a_b": (0.60, "m"), "b_b": (0.35, "m"), "d_ax": (0.0, "m"),
         "P0_2": (8.0e6, "Pa"), "V0_2": (1.5e-3, "m^3"), "A_2": (0.011310, "m^2"), "n_2": (1.1, "1"),
         "u_max": (0.11, "m"), "w_2": (1.0e-5, "m"),
         # the gear with drag loads: wheel spin-up, slip laws, fore-aft compliance
         "V_fwd": (45.0, "m/s"), "R_w": (0.42, "m"), "Iw": (10.0, "kg*m^2"), "mu_max": (0.8, "1"),
         "slip_peak": (0.1, "1"), "C_mu": (1.65, "1"), "mu_c": (0.5, "1"), "slip_law": (0.0, "1"),
         "wheel_phase": (1.0, "1"), "kx": (2.31e6, "N/m"), "cx": (2450.0, "N*s/m")}


def test_same_names_numbers_units_and_source_classes():
    now = _now()
    # the aircraft rows now follow the model's order
    assert sorted([*(r["name"] for r in BEFORE), *ADDED]) == sorted(now)
    for name, (default, unit) in ADDED.items():
        assert now[name] == (default, unit, "assumed"), name
    for r in BEFORE:
        default, unit, cls = now[r["name"]]
        assert float(f"{default:.10g}") == r["default"], r["name"]
        assert (unit, cls) == (r["unit"], r["source_class"]), r["name"]


def test_every_source_names_its_class_and_a_reason():
    for r in parameter_table(*(get_model(n).params_class for n in registry())):
        cls, _, reason = r["source"].partition(":")
        assert cls in ("seed", "reconstructed", "assumed") and len(reason.strip()) > 3, (r["name"], r["source"])


@pytest.mark.parametrize("name", list(registry()))
def test_defaults_come_from_the_generated_module(name):
    m = get_model(name)
    p = m.params()
    info = m.module.PARAMETER_INFO
    scalars = [n for n, _, _ in m.module.PARAMETERS]
    assert [float(v) for v in p.vector(scalars)] == [info[n][0] for n in scalars]
    for t, rec in m.module.TABLES.items():   # a table's columns hold its recorded default knots
        knots = list(zip(getattr(p, rec["x"][0]), getattr(p, rec["y"][0])))
        assert knots == [tuple(k) for k in rec["defaults"]], t
    assert len(m.parameter_names) == len(scalars) + sum(2 * n for n in m.table_sizes.values())
