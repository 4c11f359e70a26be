"""Aircraft descriptions from TOML (:func:`load_aircraft`, :func:`aircraft_from_dict`) and the bundled
models (:func:`bundled`, ``derive/models/aircraft/<name>.toml``)."""

from __future__ import annotations

import tomllib
from dataclasses import fields
from pathlib import Path

from ..symbols import SOURCE_CLASSES
from gearunits import UnitError, quantity
from .definition import (ActiveStrut, Aircraft, AircraftError, Gear, LinearStrut, OleoStrut, PIDControl, ServoStrut,
                         Station, Tyre)
from .validation import validate

BUNDLED_DIR = Path(__file__).resolve().parents[1] / "models" / "aircraft"
_STRUTS = {"linear": LinearStrut, "oleo": OleoStrut, "active": ActiveStrut, "servo": ServoStrut}
_STRUT_DIMS = {"k": "stiffness", "c": "damping", "tau": "time", "fmax": "force", "Aj": "area", "w_v": "length",
               "P0": "pressure", "Aa": "area",
               "V0": "volume", "n": "dimensionless", "rho": "density", "Ah": "area", "Cd": "dimensionless",
               "Ao": "area", "mu": "dimensionless", "v_eps": "velocity", "s_max": "length",
               "kstop": "stiffness", "cstop": "damping", "recoil": "dimensionless", "Ar": "area",
               "Cdr": "dimensionless"}


def _table(data, entry: str, required: tuple, optional: tuple = ()) -> dict:
    if not isinstance(data, dict):
        raise AircraftError(f"{entry}: expected a table, got {type(data).__name__}")
    unknown = sorted(set(data) - set(required) - set(optional))
    if unknown:
        raise AircraftError(f"{entry}: unknown key(s) {', '.join(map(repr, unknown))}; expected "
                            f"{', '.join([*required, *optional])}")
    missing = [k for k in required if k not in data]
    if missing:
        raise AircraftError(f"{entry}: missing {', '.join(map(repr, missing))}")
    return data


def _q(data: dict, key: str, dimension: str, entry: str) -> float:
    try:
        return quantity(data[key], dimension, f"{entry}.{key}")
    except UnitError as exc:
        raise AircraftError(str(exc)) from None


def _pin(data, entry: str) -> tuple:
    """Metering-pin knots from ``[[stroke, area], ...]`` (numbers in SI or quantities, "0.2 m", "1e-4 m^2")."""
    if not isinstance(data, list) or not all(isinstance(k, list) and len(k) == 2 for k in data):
        raise AircraftError(f"{entry}: expected a list of [stroke, pin area] pairs, got {data!r}")
    return tuple((_q({"stroke": a}, "stroke", "length", f"{entry}[{i}]"), _q({"area": b}, "area", "area", f"{entry}[{i}]"))
                 for i, (a, b) in enumerate(data))


def _controller(data, entry: str):
    """A :class:`PIDControl` from ``{type = "pid", feedback = ..., Kp, Ki, Kd (numbers), tau_f}``."""
    if data is None:
        return None
    c = _table(data, entry, ("type",), ("feedback", "Kp", "Ki", "Kd", "tau_f"))
    if c["type"] != "pid":
        raise AircraftError(f"{entry}.type: expected 'pid', got {c['type']!r}")
    values = {}
    for k in ("Kp", "Ki", "Kd"):
        if k in c:
            v = c[k]
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise AircraftError(f"{entry}.{k}: expected a number (command unit per measured unit, SI), got {v!r}")
            values[k] = float(v)
    if "tau_f" in c:
        values["tau_f"] = _q(c, "tau_f", "time", entry)
    if "feedback" in c:
        values["feedback"] = c["feedback"]
    return PIDControl(**values)


def aircraft_from_dict(data: dict, source: str = "<dict>") -> Aircraft:
    """Build an :class:`Aircraft` from parsed TOML (see :func:`load_aircraft` for the layout).

    Parameters
    ----------
    data : dict
    source : str
        File name for messages.

    Returns
    -------
    Aircraft
        Not yet validated (:func:`validate`).

    Raises
    ------
    AircraftError
        Unknown or missing keys, non-numeric values, inconsistent units (naming the entry).
    """
    top = _table(data, source, ("name", "body", "gears"), ("title", "stations", "sources"))
    sources = top.get("sources") or {}
    if not isinstance(sources, dict) or not all(isinstance(v, str) for v in sources.values()):
        raise AircraftError(f"{source}: [sources] must map parameter-name patterns to strings "
                            "('k1_* = \"assumed: reason\"')")
    for pattern, text in sources.items():
        if text.split(":", 1)[0].strip() not in SOURCE_CLASSES:
            raise AircraftError(f"sources.{pattern}: must start with one of {', '.join(SOURCE_CLASSES)} "
                                f"('assumed: reason'), got {text!r}")
    body = _table(top["body"], "body", ("mass", "pitch_inertia", "cg"), ("roll_inertia",))
    cg = _table(body["cg"], "body.cg", ("x",), ("y",))
    gears = []
    if not isinstance(top["gears"], dict) or not top["gears"]:
        raise AircraftError(f"{source}: 'gears' must be a table of [gears.<name>] tables, one per gear")
    for name, g in top["gears"].items():
        e = f"gears.{name}"
        g = _table(g, e, ("x", "strut", "unsprung_mass", "tyre"), ("y", "controller"))
        s = _table(g["strut"], f"{e}.strut", ("type",), (*_STRUT_DIMS, "pin"))
        cls = _STRUTS.get(s["type"])
        if cls is None:
            raise AircraftError(f"{e}.strut.type: expected one of {', '.join(_STRUTS)}, got {s['type']!r}")
        names = [f.name for f in fields(cls)]
        required = {OleoStrut: ("type",), ServoStrut: ("type", "k", "c", "Aj", "w_v")}.get(cls, ("type", "k", "c"))
        _table(s, f"{e}.strut", required, tuple(names))
        strut = cls(**{k: _q(s, k, _STRUT_DIMS[k], f"{e}.strut") for k in names if k in s and k != "pin"},
                    **({"pin": _pin(s["pin"], f"{e}.strut.pin")} if "pin" in s else {}))
        tyre = _table(g["tyre"], f"{e}.tyre", ("k", "c"), ("kq", "kc"))
        curve = {k: _q(tyre, k, dim, f"{e}.tyre") for k, dim in (("kq", "stiffness/length"), ("kc", "stiffness/area"))
                 if k in tyre}
        gears.append(Gear(name, _q(g, "x", "length", e), _q(g, "y", "length", e) if "y" in g else 0.0, strut,
                          _q(g, "unsprung_mass", "mass", e),
                          Tyre(_q(tyre, "k", "stiffness", f"{e}.tyre"), _q(tyre, "c", "damping", f"{e}.tyre"), **curve),
                          _controller(g.get("controller"), f"{e}.controller")))
    stations = []
    for name, s in (top.get("stations") or {}).items():
        s = _table(s, f"stations.{name}", ("x",), ("y",))
        stations.append(Station(name, _q(s, "x", "length", f"stations.{name}"),
                                _q(s, "y", "length", f"stations.{name}") if "y" in s else 0.0))
    return Aircraft(
        name=top["name"],
        mass=_q(body, "mass", "mass", "body"),
        pitch_inertia=_q(body, "pitch_inertia", "inertia", "body"),
        roll_inertia=_q(body, "roll_inertia", "inertia", "body") if "roll_inertia" in body else None,
        cg=(_q(cg, "x", "length", "body.cg"), _q(cg, "y", "length", "body.cg") if "y" in cg else 0.0),
        gears=tuple(gears), stations=tuple(stations), title=str(top.get("title", "")),
        sources=tuple(sources.items()))


def load_aircraft(path) -> Aircraft:
    """Read and validate an aircraft TOML file.

    Layout::

        name = "my_aircraft"            # module name (identifier)
        title = "..."                   # optional
        [body]
        mass = "19800 kg"               # bare numbers are SI
        pitch_inertia = "4.1e5 kg*m^2"
        roll_inertia = "2.4e5 kg*m^2"   # omit for a pitch-plane model
        cg = { x = "1.08 m", y = "0 m" }
        [gears.nose]                    # one table per gear, in order
        x = "9.72 m"
        y = "0 m"
        unsprung_mass = "90 kg"
        strut = { type = "linear", k = "81.1 kN/m", c = "9352.75 N*s/m" }   # or "oleo", "active", "servo"
        tyre = { k = "5e5 N/m", c = "1446 N*s/m" }
        # servo jack + PID:  strut = { type = "servo", k = ..., c = ..., Aj = "2.05e-3 m^2", w_v = "2.5e-3 m" }
        #                    controller = { type = "pid", feedback = "body_displacement", Kp = 0, Ki = 0, Kd = 0 }
        [stations.cockpit]              # optional fuselage stations
        x = "11.5 m"

    Parameters
    ----------
    path : path-like

    Returns
    -------
    Aircraft

    Raises
    ------
    AircraftError
        Unreadable TOML, missing/unknown entries, inconsistent units, or a failed
        :func:`validate` (each message names the entry).
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise AircraftError(f"{path}: no such file") from None
    except tomllib.TOMLDecodeError as exc:
        raise AircraftError(f"{path}: not valid TOML ({exc})") from None
    aircraft = aircraft_from_dict(data, str(path))
    validate(aircraft)
    return aircraft


def bundled(name: str) -> Aircraft:
    """A bundled aircraft description, ``"pitch"``, ``"full"`` or ``"pitch_active"`` (``derive/models/aircraft/<name>.toml``)."""
    return load_aircraft(BUNDLED_DIR / f"{name}.toml")
