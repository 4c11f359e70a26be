"""A generated model as the runtime sees it: metadata, CasADi Functions, parameters, modes."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np

from . import params as P
from .active import params as _active_params
from .aircraft import params as _aircraft_params
from .errors import InputError, ParameterError
from .loader import load_module
from .oleo.params import OleoParams

#: user-facing alias -> (generated model name, parameter class)
MODELS: dict[str, tuple[str, type[P.ParameterGroup]]] = {
    "passive": ("quarter_passive", P.QuarterParams),
    "active_force_open_loop": ("quarter_active_force", P.ForceActuatorParams),
    "nonlinear": ("quarter_nonlinear", OleoParams),
    "active_servo_pid": ("quarter_active_servo_pid", _active_params.ServoPIDParams),
    "active_force_pid": ("quarter_active_force_pid", _active_params.ForcePIDParams),
    "pitch": ("aircraft_pitch", _aircraft_params.PitchParams),
    "full": ("aircraft_full", _aircraft_params.FullParams),
    "pitch_active": ("aircraft_pitch_active", _aircraft_params.PitchActiveParams),
}
#: "active" is the closed-loop servo-hydraulic PID gear (SPEC §3.2-3.4, issue 3)
ALIASES = {"active": "active_servo_pid"}


@dataclass(frozen=True)
class Mode:
    """One vibration mode from a complex-conjugate eigenvalue pair (SPEC §5).

    Attributes
    ----------
    eigenvalue : complex
        λ with Im λ > 0 [rad/s].
    natural_frequency : float
        ωn = |λ| [rad/s].
    damped_frequency : float
        Im λ [rad/s].
    damping_ratio : float
        ζ = −Re λ / |λ| [-].
    """

    eigenvalue: complex

    @property
    def natural_frequency(self) -> float:
        return float(abs(self.eigenvalue))

    @property
    def damped_frequency(self) -> float:
        return float(self.eigenvalue.imag)

    @property
    def damping_ratio(self) -> float:
        return float(-self.eigenvalue.real / abs(self.eigenvalue))


class Model:
    """A generated model: ``f(t, x, u, p)`` plus metadata (state, input, parameter order, units).

    Parameters
    ----------
    name : str
        Alias (``"passive"``, ...) or generated model name (``"quarter_passive"``).
    directory : path-like, optional
        Load model ``name`` from this folder (written by ``landing-gear derive``, with its own
        manifest) instead of ``generated/``.
    params_class : type, optional
        Parameter set of a model loaded from ``directory`` (default: built from the defaults the
        description records, :func:`sim.aircraft.params.params_class_for`).

    Examples
    --------
    >>> m = Model("passive")
    >>> m.state_names
    ('z1', 'z2', 'z1_dot', 'z2_dot')
    """

    def __init__(self, name: str, directory=None, params_class=None):
        if directory is not None:
            from .aircraft.params import params_class_for
            from .loader import load_module_from

            self.alias = self.name = name
            self.module = load_module_from(name, directory)
            self.params_class = params_class or params_class_for(self.module)
            return
        alias = ALIASES.get(name, name)
        by_generated = {g: (a, cls) for a, (g, cls) in MODELS.items()}
        if alias in MODELS:
            self.alias, (self.name, self.params_class) = alias, MODELS[alias]
        elif alias in by_generated:
            self.name = alias
            self.alias, self.params_class = by_generated[alias]
        else:
            raise InputError(f"unknown model {name!r}; expected one of {', '.join([*MODELS, *ALIASES])}")
        self.module = load_module(self.name)

    def __repr__(self) -> str:
        return f"Model({self.alias!r})"

    # metadata ---------------------------------------------------------------------------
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
        """Parameter order of p."""
        return tuple(s[0] for s in self.module.PARAMETERS)

    @property
    def output_names(self) -> tuple[str, ...]:
        """Named outputs of the dynamics function besides ``xdot``."""
        return tuple(s[0] for s in self.module.OUTPUTS)

    @property
    def units(self) -> dict[str, str]:
        """Unit of every state, input, parameter and output by name."""
        return {n: u for table in (self.module.STATES, self.module.INPUTS, self.module.PARAMETERS,
                                   self.module.OUTPUTS) for n, u, _ in table}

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
        return self.module.build_dynamics()

    @cached_property
    def jacobians(self) -> ca.Function:
        """CasADi Function ``(x, u, p) -> (A, B)`` from the symbolic derivation."""
        return self.module.build_jacobians()

    @cached_property
    def mck(self) -> ca.Function | None:
        """CasADi Function ``(x, u, p) -> (M, C, K, F)``, or None for a nonlinear mechanism."""
        return self.module.build_mck() if hasattr(self.module, "build_mck") else None

    # parameters -------------------------------------------------------------------------
    def params(self, params: P.ParameterGroup | None = None, **overrides) -> P.ParameterGroup:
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
        base = self.params_class() if params is None else params
        if not isinstance(base, P.ParameterGroup):
            raise ParameterError(f"params must be a {self.params_class.__name__}, got {type(base).__name__}")
        return base.replace(**overrides) if overrides else base

    def parameter_vector(self, params: P.ParameterGroup) -> np.ndarray:
        """Values of ``params`` in the model's parameter order, shape (np,)."""
        return np.asarray(params.vector(self.parameter_names), dtype=float)

    def rests_at_zero(self, params: P.ParameterGroup | None = None) -> bool:
        """True when x = 0, u = 0 is a rest point (xdot = 0), as for the small-motion models.

        Parameters
        ----------
        params : ParameterGroup, optional

        Returns
        -------
        bool
        """
        p = self.parameter_vector(self.params(params))
        xdot = np.array(self.dynamics(0.0, np.zeros(len(self.state_names)), np.zeros(len(self.input_names)), p)[0])
        return bool(np.all(np.abs(xdot) <= 1e-12))

    def initial_state(self, params: P.ParameterGroup | None = None, ground: dict | None = None) -> np.ndarray:
        """Default initial state of :func:`sim.simulate.simulate`.

        x = 0 for every model (the rest point of the small-motion models, the touchdown
        configuration of the nonlinear quarter gear), except an aircraft on oleo gears, which
        starts from its solved static equilibrium at ``params.lam``
        (:func:`sim.aircraft.equilibrium.aircraft_equilibrium`).

        Parameters
        ----------
        params : ParameterGroup, optional
        ground : dict, optional
            Runway under each gear by ground input name (``y_<gear>``): an elevation [m] or a
            :class:`~sim.runway.RunwayInput` (its elevation at t = 0 is used); default 0.

        Returns
        -------
        numpy.ndarray, shape (nx,)
        """
        info = getattr(self.module, "EXTRA", {}).get("aircraft")
        if info is not None and info.get("oleo"):
            from .aircraft.equilibrium import aircraft_equilibrium

            def elevation(v):
                return float(v.sample(np.zeros(1))[0][0]) if hasattr(v, "sample") else float(v)

            y0 = {g["name"]: elevation((ground or {}).get(f"y_{g['name']}", 0.0)) for g in info["gears"]}
            return aircraft_equilibrium(self, self.params(params), ground=y0).x.copy()
        return np.zeros(len(self.state_names))

    # linear analysis --------------------------------------------------------------------
    def linearise(self, params: P.ParameterGroup | None = None, x=None, u=None):
        """State-space matrices A = ∂f/∂x, B = ∂f/∂u at (x, u), default the rest state.

        Parameters
        ----------
        params : ParameterGroup, optional
        x : array_like, shape (nx,), optional
            Operating state (default zeros).
        u : array_like, shape (nu,), optional
            Operating input (default zeros).

        Returns
        -------
        A : numpy.ndarray, shape (nx, nx)
        B : numpy.ndarray, shape (nx, nu)
        """
        p = self.parameter_vector(self.params(params))
        x = np.zeros(len(self.state_names)) if x is None else np.asarray(x, float)
        u = np.zeros(len(self.input_names)) if u is None else np.asarray(u, float)
        A, B = self.jacobians(x, u, p)
        return np.array(A), np.array(B)

    def modes(self, params: P.ParameterGroup | None = None, x=None, u=None) -> list[Mode]:
        """Oscillatory modes of the linearisation at a rest state, sorted by natural frequency.

        Parameters
        ----------
        params : ParameterGroup, optional
        x, u : array_like, optional
            Rest state and input (default zeros, the equilibrium of the small-motion models; a
            nonlinear model is linearised at its solved static equilibrium).

        Returns
        -------
        list of Mode
            First is the body mode, last the wheel mode (SPEC §5).
        """
        A, _ = self.linearise(params, x, u)
        lam = np.linalg.eigvals(A)
        pairs = [Mode(complex(v)) for v in lam if v.imag > 1e-9 * max(1.0, abs(v))]
        return sorted(pairs, key=lambda m: m.natural_frequency)
