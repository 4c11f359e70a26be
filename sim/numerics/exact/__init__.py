"""The exact discretisation of linear models, x_{k+1} = Φ x_k + Σ_i G_i u(t_k + i·dt/s): one algorithm.

:mod:`~sim.numerics.exact.discretise` builds Φ and G from the model (Van Loan's augmented
exponential over a cubic Hermite input) and runs one simulation (``simulate(method="exact")``);
:mod:`~sim.numerics.exact.expm` is the batched matrix exponential it uses,
:mod:`~sim.numerics.exact.inputs` the sub-grid of the runway inputs, :mod:`~sim.numerics.exact.response`
the blocked recursion of one run, :mod:`~sim.numerics.exact.kernel` the compiled many-sample loop and
:mod:`~sim.numerics.exact.spline` the per-phase matrices of B-spline runways.  May import
:mod:`sim.core`, :mod:`sim.runway`, :mod:`sim.numerics.compiled` and :mod:`sim.errors`.
"""
