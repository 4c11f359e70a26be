"""Input and output at the edge of the runtime: atomic file writes, bounded text reading, resource
bounds, figure saving and pandas tables.

Holds :mod:`~sim.io.atomic` (outputs that never destroy what is not ours), :mod:`~sim.io.textfile`
(bounded, checked reads of small inputs, FIFOs with a bounded wait), :mod:`~sim.io.resources`
(memory bounds before allocation), :mod:`~sim.io.figures` (figures in the format their suffix names),
:mod:`~sim.io.plotting` (the figure style) and :mod:`~sim.io.frames` (the results as pandas tables).
It changes when the file system or the output formats do.  May import only :mod:`sim.errors`, the
standard library, NumPy, matplotlib and (lazily, the optional extra) pandas: every other layer may
use it.
"""
