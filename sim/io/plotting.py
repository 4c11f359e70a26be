"""Shared figure style: axis labels with units for the common series."""

from __future__ import annotations

LABELS = {
    "z1": "body displacement z1 [m]",
    "z2": "wheel displacement z2 [m]",
    "body_acceleration": "body acceleration z1'' [m/s²]",
    "wheel_acceleration": "wheel acceleration z2'' [m/s²]",
    "stroke": "stroke z1 − z2 [m]",
    "tyre_force": "dynamic tyre load [N]",
    "strut_force": "strut force [N]",
    "y": "runway elevation y [m]",
}
