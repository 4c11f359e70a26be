"""Result records of the stationary-RMS methods: one method (:class:`CovarianceResult`) and the
three-method comparison (:class:`MethodComparison`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass(frozen=True)
class CovarianceResult:
    """Stationary RMS responses of one method.

    Attributes
    ----------
    method : str
        ``"iso_band"``, ``"tf_filter"`` or ``"lyapunov"``.
    rms : dict of str to float
        RMS per output name [output unit]; ``inf`` where the variance is unbounded.
    variance : dict of str to float
        Variance per output [output unit²].
    speed : float
        Ground speed [m/s].
    gd_n0 : float
        Roughness Gd(n0) [m³].
    description : str
        What PSD was used.
    infinite : tuple of str
        Outputs whose variance is infinite (white-noise feedthrough), if any.
    """

    method: str
    rms: dict
    variance: dict
    speed: float
    gd_n0: float
    description: str
    infinite: tuple = field(default=())

    def __getitem__(self, name: str) -> float:
        return self.rms[name]

    def to_dict(self) -> dict:
        """Plain-dict form (JSON-friendly; keys of ``rms`` as given by the caller)."""
        return {
            "method": self.method,
            "speed_m_s": self.speed,
            "gd_n0_m3": self.gd_n0,
            "rms": dict(self.rms),
            "variance": dict(self.variance),
            "infinite": list(self.infinite),
            "description": self.description,
        }


@dataclass(frozen=True)
class MethodComparison:
    """The three RMS results and their differences (see :func:`compare_methods`).

    Attributes
    ----------
    lyapunov, tf_filter, iso_band : CovarianceResult
    relative_difference : dict of str to float
        ``|tf_filter / lyapunov − 1|`` per output [-].
    iso_vs_filter : dict of str to float
        ``iso_band / lyapunov − 1`` per output [-]: the effect of the filter's PSD shape.
    """

    lyapunov: CovarianceResult
    tf_filter: CovarianceResult
    iso_band: CovarianceResult
    relative_difference: dict
    iso_vs_filter: dict

    def max_relative_difference(self) -> float:
        """Largest ``|tf_filter / lyapunov − 1|`` over finite outputs [-]."""
        vals = [v for v in self.relative_difference.values() if math.isfinite(v)]
        return max(vals) if vals else 0.0

    def summary(self) -> str:
        """A small text table of the three methods."""
        lines = [f"{'output':24s} {'lyapunov':>12s} {'tf_filter':>12s} {'diff %':>8s} {'iso_band':>12s}"]
        for k in self.lyapunov.rms:
            lines.append(
                f"{k:24s} {self.lyapunov.rms[k]:12.5g} {self.tf_filter.rms[k]:12.5g} "
                f"{100 * self.relative_difference[k]:8.4f} {self.iso_band.rms[k]:12.5g}"
            )
        return "\n".join(lines)
