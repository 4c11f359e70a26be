"""Parameter identification from drop-test records (docs/guide/identification.md, docs/theory/identification.md).

Fits gear parameters (discharge coefficient, polytropic exponent, friction, ...) to recorded time
histories by weighted least squares, IPOPT with the Gauss–Newton Hessian and exact derivatives
through a fixed-step drop simulation, and reports standard errors, 95 % intervals, correlations
and identifiability: :func:`identify`, :class:`~sim.identification.records.Record` /
:func:`~sim.identification.records.read_record`, :class:`~sim.identification.result.FitResult`.  A study of
layer 3: it may import :mod:`sim.oleo` and the layers below it (simulation, numerics, core, io,
errors) and gearunits, never another study or the command line.
"""

from .fit import BoundActiveWarning, IdentifiabilityWarning, identify
from .records import CHANNELS, Record, RecordError, read_record
from .result import FitResult

__all__ = ["BoundActiveWarning", "CHANNELS", "FitResult", "IdentifiabilityWarning", "Record", "RecordError",
           "identify", "read_record"]

