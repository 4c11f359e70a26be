"""The parameter table, now read from the generated metadata, holds what it held before the redesign.

``tests/data/parameter_table_before.json`` is the report's parameter table of the last release
with hand-typed parameter classes (names, defaults as printed with ``%.10g``, units, and the class of
each source: seed / reconstructed / assumed).  The metering-pin tables ``pin_s``/``pin_a`` are one
row each now; their entries are compared one by one.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sim.model import get_model, registry
from sim.params import parameter_table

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


def test_same_names_numbers_units_and_source_classes():
    now = _now()
    assert sorted(r["name"] for r in BEFORE) == sorted(now)  # the aircraft rows now follow the model's order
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
    assert [float(v) for v in p.vector(m.parameter_names)] == [info[n][0] for n in m.parameter_names]
