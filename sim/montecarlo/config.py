"""The configuration of a Monte Carlo run (:class:`MonteCarloConfig`): everything that determines its
numbers, saved in ``montecarlo.json``, and the random runway of every sample (see
:mod:`sim.montecarlo.runner` for the per-gear runways of aircraft models and ``tracks``)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..runway import RandomRunway
from ..runway.psd import BAND
from . import sampling

DEFAULT_CHUNK = 64
FORMAT = 1


@dataclass(frozen=True)
class MonteCarloConfig:
    """Everything that determines a Monte Carlo run's numbers (saved in ``montecarlo.json``).

    Attributes
    ----------
    model : str
        Generated model name.
    samples : int
        N, > 0.
    seed : int
        Run seed, >= 0.
    roughness : str or float
        ISO 8608 class letter or Gd(n0) [m³].
    speed : float
        Ground speed [m/s], > 0.
    t_end, dt : float
        Run length and output interval [s].
    t_skip : float
        Start of the RMS window [s].
    substeps : int
        RK4 steps per output interval.
    chunk_size : int
        Samples per chunk.
    overrides : dict
        Nominal parameter overrides [SI].
    uncertainty : dict
        Parameter name → ``"kind:spread"`` label.
    constants : dict
        Constant non-runway inputs.
    tracks : {"same", "independent"} or None
        Aircraft models: left/right runway tracks (see the module docstring); None for
        single-tyre models (and then not written to the configuration).
    integrator : {"exact", "rk4", "cvodes"} or None
        Linear models: ``"exact"`` the exact discretisation; stiff (oleo) models: their fixed-step
        batch or the per-sample CVODES path; None for the RK4 batch of the non-stiff models (and
        then not written to the configuration).
    """

    model: str
    samples: int
    seed: int
    roughness: object
    speed: float
    t_end: float
    dt: float
    t_skip: float
    substeps: int
    chunk_size: int
    overrides: dict = field(default_factory=dict)
    uncertainty: dict = field(default_factory=dict)
    constants: dict = field(default_factory=dict)
    tracks: str | None = None
    integrator: str | None = None

    def to_dict(self) -> dict:
        """JSON-ready dict (no ``tracks`` entry for single-tyre models, no ``integrator`` entry for
        models with the RK4 batch only)."""
        return {"format": FORMAT, **{k: getattr(self, k) for k in self.__dataclass_fields__
                                     if not (k in ("tracks", "integrator") and getattr(self, k) is None)}}

    def chunks(self) -> list[tuple[int, int, int]]:
        """``(chunk index, first sample, stop)`` of every chunk."""
        return [(c, s, min(s + self.chunk_size, self.samples))
                for c, s in enumerate(range(0, self.samples, self.chunk_size))]

    def runway(self, i: int) -> RandomRunway:
        """The random runway of sample ``i`` (seeded from ``(seed, i)``)."""
        return RandomRunway(self.roughness, self.speed, duration=self.t_end, seed=sampling.runway_seed(self.seed, i),
                            n_min=BAND[0], n_max=BAND[1])

    def runway_batch(self, start: int, stop: int, exact: bool = True):
        """The random runways of samples ``start .. stop-1`` as one (lazily synthesised) batch.

        Parameters
        ----------
        start, stop : int
            Sample range.
        exact : bool
            Bit-identical synthesis (default), or the one-FFT form (round-off apart; see
            :class:`~sim.runway.random_batch.RandomRunwayBatch`).

        Returns
        -------
        RandomRunwayBatch
            Row r is :meth:`runway` ``(start + r)`` (bit for bit when ``exact``).
        """
        from ..runway.random_batch import RandomRunwayBatch

        seeds = [sampling.runway_seed(self.seed, i) for i in range(start, stop)]
        return RandomRunwayBatch(self.runway(start), seeds, exact)

    def sample_runway(self, i: int, params=None, runway=None):
        """The runway argument of sample ``i``: :meth:`runway` for a single-tyre model, or for an
        aircraft model (``tracks`` set) the per-gear profiles of
        :func:`sim.aircraft.runway.gear_runways` (delays from ``params``' gear positions).

        Parameters
        ----------
        i : int
            Sample index.
        params : AircraftParams, optional
            The sample's parameters (needed when ``tracks`` is set).
        runway : RandomRunway, optional
            Sample ``i``'s :meth:`runway` if already made (e.g. by :meth:`RandomRunwayBatch.runways
            <sim.runway.random_batch.RandomRunwayBatch.runways>`).

        Returns
        -------
        RandomRunway or GearRunways
        """
        runway = self.runway(i) if runway is None else runway
        if self.tracks is None:
            return runway
        from ..aircraft.runway import gear_runways

        return gear_runways(params, runway, speed=self.speed, tracks=self.tracks)
