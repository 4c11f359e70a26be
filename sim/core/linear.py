"""Linear state-space models: the linearisation of a generated model, with names and units.

:meth:`sim.Model.linearise` returns a :class:`LinearModel` (A, B, C, D with state, input and
output names); :meth:`LinearModel.to_control` hands it to python-control as a named
``StateSpace``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError

@dataclass(frozen=True)
class Mode:
    """One vibration mode from a complex-conjugate eigenvalue pair.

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


@dataclass(frozen=True)
class LinearModel:
    """x' = A x + B u, y = C x + D u about an operating point (x0, u0), with names and units.

    Attributes
    ----------
    A : numpy.ndarray, shape (nx, nx)
    B : numpy.ndarray, shape (nx, nu)
    C : numpy.ndarray, shape (ny, nx)
    D : numpy.ndarray, shape (ny, nu)
    state_names, input_names, output_names : tuple of str
    units : dict of str to str
        Unit of every state, input and output.
    name : str
        Model alias.
    x0, u0 : numpy.ndarray
        Operating point the model was linearised at (deviations are about it).

    Examples
    --------
    >>> from sim import Model
    >>> lin = Model("passive").linearise(outputs=["z1"])
    >>> [round(m.natural_frequency, 3) for m in lin.modes()][:1]
    [5.462]
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple
    input_names: tuple
    output_names: tuple
    units: dict = field(default_factory=dict)
    name: str = ""
    x0: np.ndarray | None = None
    u0: np.ndarray | None = None

    def __post_init__(self):
        nx, nu, ny = len(self.state_names), len(self.input_names), len(self.output_names)
        for m, shape in (("A", (nx, nx)), ("B", (nx, nu)), ("C", (ny, nx)), ("D", (ny, nu))):
            v = np.asarray(getattr(self, m), float).reshape(shape) if np.size(getattr(self, m)) == shape[0] * shape[1] \
                else None
            if v is None:
                raise InputError(f"{m} must have shape {shape}, got {np.shape(getattr(self, m))}")
            object.__setattr__(self, m, v)

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of A [1/s], shape (nx,)."""
        return np.linalg.eigvals(self.A)

    def modes(self) -> list[Mode]:
        """Oscillatory modes (one per complex pair), sorted by natural frequency."""
        lam = self.eigenvalues()
        pairs = [Mode(complex(v)) for v in lam if v.imag > 1e-9 * max(1.0, abs(v))]
        return sorted(pairs, key=lambda m: m.natural_frequency)

    def select(self, outputs=None, inputs=None) -> "LinearModel":
        """The same system restricted to some outputs and/or inputs (by name, in the order given).

        Raises
        ------
        InputError
            An unknown name.
        """
        def index(names, pool, what):
            missing = [n for n in names if n not in pool]
            if missing:
                raise InputError(f"unknown {what} {missing} of {self.name!r}; available: {', '.join(pool)}")
            return [pool.index(n) for n in names]

        yo = index(self.output_names if outputs is None else list(outputs), list(self.output_names), "output")
        ui = index(self.input_names if inputs is None else list(inputs), list(self.input_names), "input")
        ins = tuple(self.input_names[i] for i in ui)
        outs = tuple(self.output_names[i] for i in yo)
        return LinearModel(self.A, self.B[:, ui], self.C[yo], self.D[np.ix_(yo, ui)], self.state_names, ins, outs,
                           {n: self.units.get(n, "") for n in (*self.state_names, *ins, *outs)}, self.name,
                           self.x0, None if self.u0 is None else self.u0[ui])

    def to_control(self):
        """A python-control ``StateSpace`` with the state, input and output names.

        Returns
        -------
        control.StateSpace
        """
        import control

        return control.ss(self.A, self.B, self.C, self.D, states=list(self.state_names),
                          inputs=list(self.input_names), outputs=list(self.output_names), name=self.name or None)
