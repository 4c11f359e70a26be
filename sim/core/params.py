"""Parameter sets, built from what each model description records.

A generated module carries, for every parameter, its default [SI], unit, description,
validation rule and source (``PARAMETER_INFO``); :func:`params_class_for` turns that into a
frozen, validated dataclass, the same way for every model — bundled or derived by a user with
``landing-gear derive``.  ``sim`` holds no parameter numbers of its own.

Every default is a fixed number: overriding one parameter never recomputes another (a new k1
keeps c2 = 3711.6 N·s/m).  The source of a default is one of three classes — ``seed`` (the
thesis chapter), ``reconstructed`` (recomputed from surviving seed figures) or ``assumed``
(chosen here, with the reason) — and :func:`parameter_table` lists them.

A table parameter (the metering pin ``pin``: strokes ``pin_s``, areas ``pin_a``) is two fields,
its columns, each a tuple of any length N ≥ 2 (the same for both; x strictly increasing).  The
generated model takes the knot count at run time (:meth:`sim.core.model.Model.fit`); in the parameter
vector the entries are named ``pin_s0 … pin_s{N−1}``, ``pin_a0 …``.

Examples
--------
>>> from sim import Model
>>> P = Model("passive").params_class
>>> P().replace(k1=2 * 324578.6).c2
3711.6
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from functools import lru_cache

# MAX_MAGNITUDE: largest magnitude of any parameter [SI], one bound for derive's defaults and these values
from gearunits import MAX_MAGNITUDE

from ..errors import GeneratedCodeError, ParameterError, UnknownParameterError, check_finite
from .tables import check_table, split_entry, table_column


def spec(default, unit: str, description: str, source: str, rule: str = "> 0", table: bool = False):
    """A dataclass field with unit, description, source and validation rule metadata.

    Parameters
    ----------
    default : float or tuple of float
        Default value in SI units (a tuple for a table).
    unit : str
        SI unit.
    description : str
        Meaning.
    source : str
        ``"seed: ..."``, ``"reconstructed: ..."`` or ``"assumed: ..."``.
    rule : str
        ``"> 0"``, ``">= 0"``, ``"finite"``, ``"0 <= x < 1"``, ``"0 or 1"`` or ``"-1, 0 or 1"``.
    table : str or bool
        Name of the table this field is a column of (a tuple of floats), or False.

    Returns
    -------
    dataclasses.Field
    """
    return field(default=default, metadata={"unit": unit, "description": description, "source": source,
                                            "rule": rule, "table": table})


_RULES = {
    "> 0": lambda v: v > 0,
    ">= 0": lambda v: v >= 0,
    "finite": lambda v: True,
    "0 <= x < 1": lambda v: 0 <= v < 1,
    "0 or 1": lambda v: v in (0.0, 1.0),
    "-1, 0 or 1": lambda v: v in (-1.0, 0.0, 1.0),
}


def _check(name: str, value, unit: str, rule: str) -> float:
    v = check_finite(name, value, unit)
    if abs(v) > MAX_MAGNITUDE:
        raise ParameterError(f"{name} must be a physical magnitude, |{name}| <= {MAX_MAGNITUDE:g} {unit}, got {v!r}")
    if not _RULES[rule](v):
        if rule == "0 <= x < 1":
            raise ParameterError(f"{name} must satisfy 0 <= {name} < 1, got {v!r}")
        if rule in ("0 or 1", "-1, 0 or 1"):
            raise ParameterError(f"{name} must be {rule}, got {v!r}")
        raise ParameterError(f"{name} must be {rule} {unit}, got {v!r}")
    return v


@dataclass(frozen=True)
class ParameterGroup:
    """Base class: validation at construction, ``replace``, ``as_dict`` and field metadata.

    Subclasses are made by :func:`params_class_for`; cross-parameter checks are the
    ``validate`` methods of the trait mixins (:mod:`sim.core.traits`).
    """

    def __post_init__(self):
        for f in dataclasses.fields(self):
            unit, rule = f.metadata["unit"], f.metadata["rule"]
            value = getattr(self, f.name)
            if f.metadata.get("table"):
                v = table_column(f.name, value, unit, lambda n, e: _check(n, e, unit, rule))
            else:
                v = _check(f.name, value, unit, rule)
            object.__setattr__(self, f.name, v)
        for name, (x, y) in self.tables().items():
            check_table(name, x, getattr(self, x), y, getattr(self, y))
        self.validate()

    def validate(self) -> None:
        """Cross-parameter checks of the trait mixins (none by default)."""

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """Parameter names of this set, in declaration order (a table is one name)."""
        return tuple(f.name for f in dataclasses.fields(cls))

    def replace(self, **changes) -> "ParameterGroup":
        """A copy with some parameters changed (validated; unknown names are errors).

        Parameters
        ----------
        **changes : float or sequence of float
            New values in SI units (a sequence for a table).

        Returns
        -------
        ParameterGroup
            Same type, other values unchanged.

        Raises
        ------
        UnknownParameterError
            If a name is not a parameter of this set.
        """
        check_names(type(self), changes)
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        """Parameter name → value [SI] (a tuple for a table)."""
        return {n: getattr(self, n) for n in self.names()}

    @classmethod
    @lru_cache(maxsize=None)
    def tables(cls) -> dict[str, tuple[str, str]]:
        """Table name → (x column, y column) field names, e.g. ``{"pin": ("pin_s", "pin_a")}``."""
        out: dict[str, list[str]] = {}
        for f in dataclasses.fields(cls):
            if f.metadata.get("table"):
                out.setdefault(f.metadata["table"], []).append(f.name)
        return {k: tuple(v) for k, v in out.items()}

    def table_sizes(self) -> dict[str, int]:
        """Knot count of every table of this set, e.g. ``{"pin": 10}``."""
        return {name: len(getattr(self, x)) for name, (x, _) in self.tables().items()}

    def _entry(self, name: str):
        """(field, index or None) of scalar ``name`` or table entry ``<column><k>``, or None."""
        f = _field_kinds(type(self)).get(name)
        if f is not None and not f:
            return name, None
        col, k = split_entry(name, _columns(type(self)))
        if col is not None and k < len(getattr(self, col)):
            return col, k
        return None

    def scalar(self, name: str) -> float:
        """The value of scalar parameter ``name``, or of table entry ``<column><k>`` (e.g. ``pin_s3``)."""
        entry = self._entry(name)
        if entry is None:
            raise UnknownParameterError(f"{type(self).__name__} has no parameter {name!r}; valid names: "
                                        f"{', '.join(self.names())} (table entries <column><k> within the table)")
        field_name, k = entry
        v = getattr(self, field_name)
        return v if k is None else v[k]

    def vector(self, names) -> list[float]:
        """Values in the order ``names`` (a generated model's scalar parameter order).

        Parameters
        ----------
        names : sequence of str
            Scalar names; a table contributes its entries ``<table>0``, ``<table>1``, ...

        Returns
        -------
        list of float

        Raises
        ------
        UnknownParameterError
            If the set lacks one of ``names``.
        """
        missing = [n for n in names if self._entry(n) is None]
        if missing:
            raise UnknownParameterError(f"{type(self).__name__} lacks parameter(s) {', '.join(missing)} "
                                        "needed by the model")
        return [self.scalar(n) for n in names]

    @classmethod
    def from_vector(cls, names, values, base=None) -> "ParameterGroup":
        """A parameter set from scalar values in the order ``names`` (the inverse of :meth:`vector`).

        Parameters
        ----------
        names : sequence of str
            Scalar names; a table column given by its entries ``<column>0 … <column>{N−1}`` (all
            of them, any N) becomes that N-knot column.
        values : sequence of float
        base : ParameterGroup, optional
            Values of the names not given (default the class defaults).

        Returns
        -------
        ParameterGroup

        Raises
        ------
        UnknownParameterError
            A name that is neither a scalar nor a table entry.
        ParameterError
            A table column whose entries are not 0 … N−1.
        """
        kinds = _field_kinds(cls)
        out = (cls() if base is None else base).as_dict()
        columns: dict[str, dict[int, float]] = {}
        for n, v in zip(names, values):
            if kinds.get(n) is False:
                out[n] = float(v)
                continue
            col, k = split_entry(n, _columns(cls))
            if col is None:
                raise UnknownParameterError(f"{cls.__name__} has no parameter {n!r}")
            columns.setdefault(col, {})[k] = float(v)
        for col, entries in columns.items():
            if sorted(entries) != list(range(len(entries))):
                raise ParameterError(f"table column {col} needs its entries {col}0 … {col}{len(entries) - 1}, got "
                                     f"indices {sorted(entries)}")
            out[col] = tuple(entries[k] for k in range(len(entries)))
        return cls(**out)

    @classmethod
    def info(cls) -> list[dict]:
        """Metadata rows: name, default, unit, description, source, rule, table."""
        return [{"name": f.name, "default": f.default, **f.metadata} for f in dataclasses.fields(cls)]

    @classmethod
    def info_frame(cls):
        """:meth:`info` as a pandas table (the extra ``landing-gear[pandas]``; docs/guide/interop.md).

        Returns
        -------
        pandas.DataFrame
            Index ``name``; columns ``default`` (a tuple for a table column), ``unit``,
            ``description``, ``source``, ``rule``, ``table`` (the table's name, or False);
            ``attrs["units"]`` parameter → unit.
        """
        from ..io.frames import record_frame

        df = record_frame(cls.info(), index="name", units=dict.fromkeys(("unit", "description", "source", "rule"), ""),
                          sequences=True)
        df.attrs["units"] = {"name": "", **df["unit"].to_dict()}
        return df

    def to_pandas(self):
        """This parameter set as a pandas table: :meth:`info_frame` with the set's ``value`` first.

        Returns
        -------
        pandas.DataFrame
            Index ``name``; ``value`` [the row's ``unit``] (a tuple for a table column), then the
            columns of :meth:`info_frame`.
        """
        from ..io.frames import column

        df = self.info_frame()
        df.insert(0, "value", column([getattr(self, n) for n in df.index]))
        return df


def check_names(cls, values: dict) -> None:
    """Raise :class:`UnknownParameterError` naming every key of ``values`` that ``cls`` lacks.

    Parameters
    ----------
    cls : ParameterGroup subclass
    values : dict

    Raises
    ------
    UnknownParameterError
    """
    unknown = sorted(set(values) - set(cls.names()))
    if unknown:
        raise UnknownParameterError(f"unknown parameter {', '.join(map(repr, unknown))} for "
                                    f"{cls.__name__}; valid names: {', '.join(cls.names())}")


def _fields(module) -> list[tuple]:
    """Dataclass fields (scalars in model order, then two columns per table) from a module's metadata."""
    info = getattr(module, "PARAMETER_INFO", None)
    if info is None:
        raise GeneratedCodeError(f"model {module.NAME!r} records no parameter defaults (PARAMETER_INFO); "
                                 "regenerate it with this version (`landing-gear regenerate` / `landing-gear derive`)")
    fields = []
    for name, unit, description in module.PARAMETERS:
        default, rule, source = info[name]
        fields.append((name, float, spec(default, unit, description, source, rule)))
    for tname, t in getattr(module, "TABLES", {}).items():
        for i, (col, unit, description, rule) in enumerate((t["x"], t["y"])):
            default = tuple(float(k[i]) for k in t["defaults"])
            fields.append((col, tuple, spec(default, unit, description, t["source"], rule, table=tname)))
    return fields


@lru_cache(maxsize=None)
def _columns(cls) -> tuple[str, ...]:
    """Names of the table-column fields of ``cls``."""
    return tuple(n for n, table in _field_kinds(cls).items() if table)


@lru_cache(maxsize=None)
def _field_kinds(cls) -> dict[str, bool]:
    """Field name → True for a table column, False for a scalar."""
    return {f.name: bool(f.metadata.get("table")) for f in dataclasses.fields(cls)}


@lru_cache(maxsize=None)
def _class_for(name: str, digest: str, module) -> type[ParameterGroup]:
    from .traits import trait_bases

    bases = (*trait_bases(module), ParameterGroup)
    fields = _fields(module)
    for base in bases:
        for fname, default, unit, description, source, rule in getattr(base, "EXTRA_FIELDS", ()):
            fields.append((fname, float, spec(default, unit, description, source, rule)))
    cls = dataclasses.make_dataclass(f"{name}_params", fields, bases=bases, frozen=True)
    for base in bases:
        configure = getattr(base, "configure", None)
        if configure is not None:
            configure(cls, module)
    cls.MODULE = module
    cls.__doc__ = (f"Parameters of the model {module.NAME!r} ({module.TITLE}), built from the defaults, units, "
                   "rules and sources its description records; see ``info()``.")
    return cls


def params_class_for(module) -> type[ParameterGroup]:
    """The parameter class of a generated model module (cached per module content).

    Parameters
    ----------
    module : module
        Generated module with ``PARAMETERS``, ``PARAMETER_INFO`` and ``TRAITS``.

    Returns
    -------
    type
        A frozen :class:`ParameterGroup` subclass with one validated field per parameter (one per
        table), its defaults those of the description, plus the mixins of the model's traits.

    Raises
    ------
    GeneratedCodeError
        If the module predates parameter metadata.
    """
    return _class_for(module.NAME, getattr(module, "DERIVATION_SHA256", ""), module)


def parameter_table(*classes: type[ParameterGroup]) -> list[dict]:
    """Rows (name, default, unit, description, source, rule) of the given classes, unique by name.

    Parameters
    ----------
    *classes : ParameterGroup subclasses
        E.g. ``Model(name).params_class`` for every model of the registry.

    Returns
    -------
    list of dict
        The first class declaring a name gives its row.
    """
    rows: dict[str, dict] = {}
    for c in classes:
        for r in c.info():
            rows.setdefault(r["name"], r)
    return list(rows.values())
