"""Input and output at the edge of the runtime: atomic file writes, bounded text reading, resource
bounds and figure saving.

Holds :mod:`~sim.io.atomic` (outputs that never destroy what is not ours), :mod:`~sim.io.textfile`
(bounded, checked reads of small inputs, FIFOs with a bounded wait), :mod:`~sim.io.resources`
(memory bounds before allocation), :mod:`~sim.io.figures` (figures in the format their suffix names)
and :mod:`~sim.io.plotting` (the figure style).  It changes when the file system or the output
formats do.  May import only :mod:`sim.errors`, the standard library, NumPy and matplotlib: every
other layer may use it.
"""
