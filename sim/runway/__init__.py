"""Runway inputs (docs/theory/runway.md): each is a frozen value object exposing CasADi expressions of time.

It changes when the excitations do.  May import :mod:`sim.io` and :mod:`sim.errors` only: the models
and engines take runway inputs, the inputs know no model.

========================  ==========================================================
:class:`Bump`             single 1-cosine bump (seed Eq. 3.21)
:class:`RepeatedBumps`    ``count`` 1-cosine bumps at a fixed pitch
:class:`Step`             step of given rise length (1-cosine or linear rise)
:class:`Ramp`             linear ramp of given length, then level
:class:`RandomRunway`     ISO 8608 random runway (classes A–H or Gd(n0), exponent w)
:class:`MeasuredProfile`  measured (distance, elevation) profile, e.g. from CSV
:class:`Superposition`    sum of inputs
:class:`Delayed`          an input reaching a later gear
========================  ==========================================================
"""

from .base import Delayed, RunwayInput
from .bump import Bump
from .combined import Superposition
from .iso8608 import RandomRunway
from .profile import MeasuredProfile, read_profile_csv
from .psd import ISO8608_CLASSES, PsdCheck, iso8608_psd, iso8608_variance, roughness_gd_n0, welch_psd
from .repeated import RepeatedBumps
from .step import Ramp, Step

__all__ = [
    "RunwayInput",
    "Bump",
    "Delayed",
    "RepeatedBumps",
    "Step",
    "Ramp",
    "RandomRunway",
    "MeasuredProfile",
    "read_profile_csv",
    "Superposition",
    "ISO8608_CLASSES",
    "PsdCheck",
    "iso8608_psd",
    "iso8608_variance",
    "roughness_gd_n0",
    "welch_psd",
]
