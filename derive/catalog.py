"""The bundled model descriptions, by name: what `landing-gear regenerate` derives and exports."""

from __future__ import annotations

from .models import quarter

#: name -> zero-argument builder of a ModelDescription; the order is the manifest order.
MODELS = {
    "quarter_passive": quarter.passive,
    "quarter_active_force": quarter.active_force,
}
