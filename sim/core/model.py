"""A generated model as the runtime sees it: registry, metadata, CasADi Functions, parameters, modes.

The model registry is the generated manifest: every model's name, aliases, title, kind and
default integrator come from its description (``generated/manifest.json``, or the manifest of a
folder written by ``landing-gear derive``).  Its parameter class is built from the defaults the
description records (:func:`sim.core.params.params_class_for`).
"""

from __future__ import annotations

from functools import cached_property, lru_cache
from pathlib import Path

import casadi as ca
import numpy as np

from ..errors import InputError, ParameterError
from .tables import TableSizes
from .linear import LinearModel, Mode  # noqa: F401  (Mode is part of this module's API)
from .loader import folder_manifest, load_module, load_module_from, manifest
from .params import ParameterGroup, params_class_for


def registry(directory=None) -> dict[str, dict]:
    """Model name → registry entry (title, aliases, kind, traits, integrator, linear).

    Parameters
    ----------
    directory : path-like, optional
        A folder written by ``landing-gear derive`` (default: the bundled ``generated/``).

    Returns
    -------
    dict
    """
    man = manifest() if directory is None else folder_manifest(directory)
    models = man["models"]
    return {n: models[n] for n in sorted(models, key=lambda n: (models[n].get("order", 0), n))}


def model_aliases(directory=None, select=None) -> list[str]:
    """The aliases of the registry's models, in registry order (what ``--model`` accepts besides module names).

    Parameters
    ----------
    directory : path-like, optional
        A folder written by ``landing-gear derive`` (default: the bundled models).
    select : callable, optional
        ``select(entry) -> bool`` on registry entries (default: every model).

    Returns
    -------
    list of str
    """
    return [a for g, e in registry(directory).items() if select is None or select(e)
            for a in (e.get("aliases") or [g])]


def resolve(name: str, directory=None) -> str:
    """The generated model name of ``name`` (a model name or one of its aliases).

    Parameters
    ----------
    name : str
    directory : path-like, optional

    Returns
    -------
    str

    Raises
    ------
    InputError
        No model of that name or alias; the message lists the valid names.
    """
    models = registry(directory)
    if name in models:
        return name
    for generated, entry in models.items():
        if name in entry.get("aliases", ()):
            return generated
    valid = model_aliases(directory)
    where = "" if directory is None else f" in {directory}"
    raise InputError(f"unknown model {name!r}{where}; expected one of {', '.join(valid)}")


@lru_cache(maxsize=None)
def get_model(name: str) -> "Model":
    """The (cached) bundled :class:`Model` for a name or alias.

    Parameters
    ----------
    name : str

    Returns
    -------
    Model
    """
    return Model(name)


def _rebuild(name: str, directory, sizes: dict) -> "Model":
    """The model a pickled :class:`Model` names (see ``Model.__reduce__``)."""
    return (get_model(name) if directory is None else Model(name, directory=directory)).with_tables(sizes)


def as_model(model) -> "Model":
    """``model`` itself if it is a :class:`Model`, else the cached bundled model of that name.

    Parameters
    ----------
    model : str or Model

    Returns
    -------
    Model

    Raises
    ------
    InputError
        Neither a Model nor a known name.
    """
    if isinstance(model, Model):
        return model
    if not isinstance(model, str):
        raise InputError(f"model must be a model name or a sim.Model, got {type(model).__name__}")
    return get_model(model)


def require_model(model, accepts, what: str, hint: str = "") -> "Model":
    """``model`` as a :class:`Model`, refused unless ``accepts(kind, traits)`` holds for it.

    Parameters
    ----------
    model : str or Model
    accepts : callable
        ``accepts(kind: str, traits: tuple) -> bool``.
    what : str
        What the caller needs, for the message (``"an oleo-pneumatic quarter gear"``).
    hint : str, optional
        Appended to the message.

    Returns
    -------
    Model

    Raises
    ------
    InputError
        The model is of another kind; the message lists the bundled models that would do.
    """
    return check_kind(as_model(model), accepts, what, hint)


def check_kind(m: "Model", accepts, what: str, hint: str = "") -> "Model":
    """``m`` itself, refused unless ``accepts(kind, traits)`` holds for it (no name is resolved).

    Parameters
    ----------
    m : Model
    accepts, what, hint
        As for :func:`require_model`.

    Returns
    -------
    Model

    Raises
    ------
    InputError
        The model is of another kind; the message lists the bundled models that would do.
    """
    if not accepts(m.kind, m.traits):
        ok = [e["aliases"][0] for e in registry().values() if accepts(e["kind"], tuple(e.get("traits", ())))]
        raise InputError(f"model {m.alias!r} (kind {m.kind!r}) is not {what}; expected one of {', '.join(ok)}"
                         + (f" {hint}" if hint else ""))
    return m


def bundled_models(accepts=lambda kind, traits: True) -> list["Model"]:
    """The bundled models whose ``accepts(kind, traits)`` holds, in registry order.

    For look-ups among the bundled models (the reference model of an actuator, the models a
    message lists), never for the caller's own model argument.

    Parameters
    ----------
    accepts : callable, optional
        ``accepts(kind: str, traits: tuple) -> bool`` on the registry entry.

    Returns
    -------
    list of Model
    """
    return [get_model(name) for name, e in registry().items() if accepts(e["kind"], tuple(e.get("traits", ())))]


class Model(TableSizes):
    """A generated model: ``f(t, x, u, p)`` plus metadata (state, input, parameter order, units).

    Parameters
    ----------
    name : str
        Model name (``"quarter_passive"``) or alias (``"passive"``), as the registry lists.
    directory : path-like, optional
        Load model ``name`` from this folder (written by ``landing-gear derive``, with its own
        manifest) instead of ``generated/``.

    Examples
    --------
    >>> m = Model("passive")
    >>> m.state_names
    ('z1', 'z2', 'z1_dot', 'z2_dot')
    >>> m.params().k1
    324578.6
    """

    def __init__(self, name: str, directory=None):
        if not isinstance(name, str):
            raise InputError(f"model name must be a string, got {type(name).__name__}")
        self.directory = None if directory is None else Path(directory).resolve()
        self.name = resolve(name, directory)
        entry = registry(directory)[self.name]
        self.alias = (entry.get("aliases") or [self.name])[0]
        self.module = load_module(self.name) if directory is None else load_module_from(self.name, directory)
        self.params_class = params_class_for(self.module)
        #: knot count per table the functions are built for (the description's defaults; :meth:`fit`)
        self.table_sizes = dict(getattr(self.module, "TABLE_SIZES", {}))
        self._family = {tuple(sorted(self.table_sizes.items())): self}

    def __reduce__(self):
        """Pickle as (name, directory, knot counts): worker processes rebuild the same model (:mod:`sim.numerics.jobs`)."""
        return (_rebuild, (self.alias if self.directory is None else self.name,
                           None if self.directory is None else str(self.directory), dict(self.table_sizes)))

    def __repr__(self) -> str:
        where = "" if self.directory is None else f", directory={str(self.directory)!r}"
        tables = "" if self.table_sizes == dict(getattr(self.module, "TABLE_SIZES", {})) else \
            f", tables={self.table_sizes!r}"
        return f"Model({self.alias!r}{where}{tables})"

    # metadata ---------------------------------------------------------------------------
    @property
    def title(self) -> str:
        """One-line description of the model."""
        return self.module.TITLE

    @property
    def kind(self) -> str:
        """``"quarter"`` (small-motion quarter gear), ``"oleo"`` (nonlinear quarter gear) or ``"aircraft"``."""
        return self.module.KIND

    @property
    def traits(self) -> tuple[str, ...]:
        """Parameter-set traits (``"pid"``, ``"servo"``, ``"oleo"``, ``"aircraft"``)."""
        return tuple(self.module.TRAITS)

    @property
    def oleo_aircraft(self) -> bool:
        """True for a multi-gear aircraft on oleo-pneumatic gears."""
        return self.kind == "aircraft" and bool(self.module.EXTRA["aircraft"].get("oleo"))

    @property
    def state_names(self) -> tuple[str, ...]:
        """State order of x."""
        return tuple(s[0] for s in self.module.STATES)

    @property
    def input_names(self) -> tuple[str, ...]:
        """Input order of u."""
        return tuple(s[0] for s in self.module.INPUTS)

    @property
    def parameter_names(self) -> tuple[str, ...]:
        """Scalar parameter order of p: the scalars, then per table its x and y entries ``<column><k>``."""
        names = [s[0] for s in self.module.PARAMETERS]
        for t, info in getattr(self.module, "TABLES", {}).items():
            for col in (info["x"][0], info["y"][0]):
                names += [f"{col}{k}" for k in range(self.table_sizes[t])]
        return tuple(names)

    @property
    def output_names(self) -> tuple[str, ...]:
        """Named outputs of the dynamics function besides ``xdot``."""
        return tuple(s[0] for s in self.module.OUTPUTS)

    @property
    def units(self) -> dict[str, str]:
        """Unit of every state, input, parameter and output by name."""
        out = {n: u for table in (self.module.STATES, self.module.INPUTS, self.module.PARAMETERS,
                                  self.module.OUTPUTS) for n, u, _ in table}
        for t, info in getattr(self.module, "TABLES", {}).items():
            out.update({info["x"][0]: info["x"][1], info["y"][0]: info["y"][1]})
        return out

    @property
    def linear(self) -> bool:
        """True when the generated dynamics are exactly linear in (x, u)."""
        return bool(self.module.LINEAR)

    @property
    def default_integrator(self) -> str:
        """``"rk4"`` or ``"cvodes"``, as declared by the model description."""
        return self.module.INTEGRATOR

    # functions --------------------------------------------------------------------------
    @cached_property
    def dynamics(self) -> ca.Function:
        """CasADi Function ``f(t, x, u, p) -> (xdot, <outputs>)``."""
        return self.module.build_dynamics(self.table_sizes)

    @cached_property
    def jacobians(self) -> ca.Function:
        """CasADi Function ``(x, u, p) -> (A, B)`` from the symbolic derivation."""
        return self.module.build_jacobians(self.table_sizes)

    @cached_property
    def output_jacobians(self) -> ca.Function:
        """CasADi Function ``(x, u, p) -> (C, D)``: every output differentiated by CasADi AD (exact)."""
        f = self.dynamics
        x, u, p = ca.SX.sym("x", f.size1_in(1)), ca.SX.sym("u", f.size1_in(2)), ca.SX.sym("p", f.size1_in(3))
        y = ca.vertcat(*f(0, x, u, p)[1:]) if self.output_names else ca.SX(0, 1)
        return ca.Function(f"{self.name}_output_jacobians", [x, u, p], [ca.jacobian(y, x), ca.jacobian(y, u)],
                           ["x", "u", "p"], ["C", "D"])

    @cached_property
    def mck(self) -> ca.Function | None:
        """CasADi Function ``(x, u, p) -> (M, C, K, F)``, or None for a nonlinear mechanism."""
        return self.module.build_mck(self.table_sizes) if hasattr(self.module, "build_mck") else None

    # parameters -------------------------------------------------------------------------
    def params(self, params: ParameterGroup | None = None, **overrides) -> ParameterGroup:
        """The model's parameter set: defaults, or ``params``, with ``overrides`` applied.

        Parameters
        ----------
        params : ParameterGroup, optional
            Base set (default: the model's defaults).
        **overrides : float
            Parameter values [SI] by name; unknown names raise UnknownParameterError.

        Returns
        -------
        ParameterGroup
        """
        if params is None:
            from .params import check_names

            check_names(self.params_class, overrides)
            return self.params_class(**overrides)
        if not isinstance(params, self.params_class):
            raise ParameterError(f"params must be a parameter set of model {self.alias!r} "
                                 f"({self.params_class.__name__}), got {type(params).__name__}")
        return params.replace(**overrides) if overrides else params

    def parameter_vector(self, params: ParameterGroup) -> np.ndarray:
        """Values of ``params`` in the model's scalar parameter order, shape (np,).

        Parameters
        ----------
        params : ParameterGroup

        Returns
        -------
        numpy.ndarray

        Raises
        ------
        ParameterError
            The tables of ``params`` have other knot counts than this model is built for (use
            ``model.fit(params)``).
        """
        if params.table_sizes() != self.table_sizes:
            raise ParameterError(f"the parameter set's tables have {params.table_sizes()} knots, the model "
                                 f"{self!r} is built for {self.table_sizes}; use model.fit(params)")
        return np.asarray(params.vector(self.parameter_names), dtype=float)

    def rests_at_zero(self, params: ParameterGroup | None = None) -> bool:
        """True when x = 0, u = 0 is a rest point (xdot = 0), as for the small-motion models.

        Parameters
        ----------
        params : ParameterGroup, optional

        Returns
        -------
        bool
        """
        prm = self.params(params)
        m = self.fit(prm)
        xdot = np.array(m.dynamics(0.0, np.zeros(len(m.state_names)), np.zeros(len(m.input_names)),
                                   m.parameter_vector(prm))[0])
        return bool(np.all(np.abs(xdot) <= 1e-12))

    # linear analysis --------------------------------------------------------------------
    def linearise(self, params: ParameterGroup | None = None, x=None, u=None, outputs=None) -> LinearModel:
        """The linearisation at (x, u), default the rest state x = 0, u = 0.

        Parameters
        ----------
        params : ParameterGroup, optional
        x : array_like, shape (nx,), optional
            Operating state (default zeros).
        u : array_like, shape (nu,), optional
            Operating input (default zeros).
        outputs : sequence of str, optional
            Output rows of C and D: model outputs or state names (default: every model output).

        Returns
        -------
        LinearModel
            ``A = ∂f/∂x`` (nx, nx), ``B = ∂f/∂u`` (nx, nu), ``C`` (ny, nx), ``D`` (ny, nu) with
            state, input and output names and units.

        Examples
        --------
        >>> lin = Model("passive").linearise(outputs=["z1", "body_acceleration"])
        >>> lin.C.shape, lin.D.shape
        ((2, 4), (2, 2))
        """
        prm = self.params(params)
        m = self.fit(prm)
        p = m.parameter_vector(prm)
        nx, nu = len(self.state_names), len(self.input_names)
        x = np.zeros(nx) if x is None else np.asarray(x, float).ravel()
        u = np.zeros(nu) if u is None else np.asarray(u, float).ravel()
        if x.shape != (nx,) or u.shape != (nu,):
            raise InputError(f"x must have {nx} and u {nu} entries, got {x.size} and {u.size}")
        A, B = (np.array(v) for v in m.jacobians(x, u, p))
        Cy, Dy = (np.array(v) for v in m.output_jacobians(x, u, p))
        names = list(self.output_names) if outputs is None else list(outputs)
        rows_c, rows_d = [], []
        for n in names:
            if n in self.output_names:
                k = self.output_names.index(n)
                rows_c.append(Cy[k]), rows_d.append(Dy[k])
            elif n in self.state_names:
                rows_c.append(np.eye(nx)[self.state_names.index(n)]), rows_d.append(np.zeros(nu))
            else:
                raise InputError(f"unknown output {n!r} of model {self.alias!r}; outputs: "
                                 f"{', '.join(self.output_names)}; states: {', '.join(self.state_names)}")
        units = self.units
        return LinearModel(A=A, B=B, C=np.array(rows_c).reshape(len(names), nx),
                           D=np.array(rows_d).reshape(len(names), nu), state_names=self.state_names,
                           input_names=self.input_names, output_names=tuple(names),
                           units={n: units[n] for n in (*self.state_names, *self.input_names, *names)},
                           name=self.alias, x0=x, u0=u)

    def modes(self, params: ParameterGroup | None = None, x=None, u=None) -> list[Mode]:
        """Oscillatory modes of the linearisation at a rest state, sorted by natural frequency.

        Parameters
        ----------
        params : ParameterGroup, optional
        x, u : array_like, optional
            Rest state and input (default zeros, the equilibrium of the small-motion models).

        Returns
        -------
        list of Mode
            First is the body mode, last the wheel mode.
        """
        return self.linearise(params, x, u, outputs=()).modes()
