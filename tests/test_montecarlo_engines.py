"""The Monte Carlo engines behind one interface (sim/montecarlo/engine.py), and the option objects of monte_carlo().

Every engine is a :class:`SampleBatchEngine`; one seeded sample batch (4 samples, class C at 55 m/s, 2 s at
1 ms, RMS from 0.5 s, parameters drawn from seed 7) goes through each engine as a Monte Carlo chunk does
(``evaluate_samples(None, P, runways)``) and is checked against that engine's own reference, computed
sample by sample by another code path:

* exact discretisation, sub-grid path: ``simulate(method="exact")`` on the same runways (the same
  discretisation through the one-run code; measured 7e-15, tolerance 1e-12);
* exact discretisation, B-spline-runway path (what ``monte_carlo`` runs): the sub-grid path, exact for the
  cubic spline on its 22-point sub-grid (measured 3.6e-11 of a metric; tolerance 1e-9, as tests/test_discrete.py);
* RK4 batch: ``simulate(method="rk4")`` at the run's step count (the same RK4 steps; measured 2e-13,
  tolerance 1e-9; one step more per output interval gives 3.7e-5);
* oleo fixed-step batch: ``simulate("nonlinear", method="cvodes")`` from each sample's static equilibrium,
  metrics about it.  At the oleo step rule (h·max(|λ|max, ω_in) <= 0.25) the taxi metrics are within
  4.7e-8 of CVODES at rtol 1e-10 and CVODES at rtol 1e-8 is 2.2e-7 from that (docs/guide/montecarlo.md):
  measured 2.3e-7; tolerance 1e-5, which a step four times the rule's breaks (4.1e-5 on this batch);
* per-sample CVODES: the same ``simulate`` runs (CVODES restarted every 100 steps on the spline as data,
  against one run on the spline expression, both at rtol 1e-8: measured 3.0e-7; tolerance 1e-5, as
  tests/test_montecarlo_nonlinear.py).
"""

import dataclasses
import functools
import inspect

import numpy as np
import pytest

from sim.core.model import get_model
from sim.errors import InputError
from sim.montecarlo import Execution, SampleBatchEngine, TimeGrid, engine_for, engine_from_spec, monte_carlo
from sim.montecarlo.engine import ENGINES, engine_class
from sim.montecarlo.engines.cvodes import CvodesBatchSimulator
from sim.montecarlo.engines.exact import DiscreteBatch
from sim.montecarlo.engines.exact_spline import spline_plan
from sim.montecarlo.engines.oleo_rk4 import OleoBatchSimulator
from sim.montecarlo.engines.rk4 import BatchSimulator
from sim.montecarlo.plan import plan_run
from sim.montecarlo.signals import monitored_signals
from sim.oleo.equilibrium import static_equilibrium
from sim.simulation.simulate import simulate

SEED, N = 7, 4
GRID = TimeGrid(t_end=2.0, dt=1e-3, t_skip=0.5)
UNCERTAIN = {"passive": {"k1": "normal:10%", "c1": "uniform:10%"}, "nonlinear": {"Ao": "normal:5%"}}
#: engine case -> (model, integrator, engine class that monte_carlo chooses)
CASES = {"exact": ("passive", None, DiscreteBatch), "exact_spline": ("passive", None, DiscreteBatch),
         "rk4": ("passive", "rk4", BatchSimulator), "oleo_rk4": ("nonlinear", None, OleoBatchSimulator),
         "cvodes": ("nonlinear", "cvodes", CvodesBatchSimulator)}


@functools.lru_cache(maxsize=None)
def _plan(model: str, integrator):
    """The run plan of the seeded batch: its configuration, parameter draws and engine (as monte_carlo makes them)."""
    return plan_run(get_model(model), N, SEED, "C", 55.0, GRID, Execution(progress=False), UNCERTAIN[model], None,
                    None, None, integrator, {})


def _series_metrics(model, res, offsets=None) -> np.ndarray:
    """Peak |.| over the output points and trapezoidal RMS over [t_skip, t_end] of the monitored signals of a
    simulate() result, each minus its offset (the static-equilibrium value of the oleo gear's signals)."""
    sel = res.t >= GRID.t_skip - 1e-12
    peaks, rms = [], []
    for _, _, src, _ in monitored_signals(model):
        v = res[src] - (offsets or {}).get(src, 0.0)
        peaks.append(np.abs(v).max())
        rms.append(np.sqrt(np.trapezoid(v[sel] ** 2, res.t[sel]) / (GRID.t_end - GRID.t_skip)))
    return np.array(peaks + rms)


def _simulate_each(plan, runways, **kw) -> np.ndarray:
    m = plan.model
    return np.array([_series_metrics(m, simulate(m, m.params_class.from_vector(m.parameter_names, p), runway=rw,
                                                 t_end=GRID.t_end, dt=GRID.dt, **kw)) for p, rw in zip(plan.P, runways)])


@functools.lru_cache(maxsize=None)
def _cvodes_from_equilibrium() -> np.ndarray:
    """simulate("nonlinear", method="cvodes") of every sample from its static equilibrium, metrics about it."""
    plan = _plan("nonlinear", None)
    m, out = plan.model, []
    for p, rw in zip(plan.P, plan.config.runway_batch(0, N).runways()):
        prm = m.params_class.from_vector(m.parameter_names, p)
        eq = static_equilibrium(m, prm)
        res = simulate(m, prm, runway=rw, t_end=GRID.t_end, dt=GRID.dt, method="cvodes", x0=eq.x)
        offsets = {"z1": eq.x[m.state_names.index("z1")], "stroke": eq.stroke, "tyre_force": eq.tyre_force,
                   "tyre_deflection": eq.tyre_deflection}
        out.append(_series_metrics(m, res, offsets))
    return np.array(out)


def _case(name):
    """(engine under test, its runways, reference metrics (N, m), tolerance) of an engine case."""
    model, integrator, _ = CASES[name]
    plan = _plan(model, integrator)
    engine = plan.engine
    if name == "exact":  # the exact engine off the spline path: the NumPy recursion on the sub-grid
        engine = DiscreteBatch(plan.model, GRID.n_steps, GRID.dt, t_skip=GRID.t_skip, input_substeps=engine.substeps,
                               compiled=False)
    batch = plan.config.runway_batch(0, N, exact=engine.exact_runways)
    runways = batch.runways()
    if name == "exact":
        return engine, batch, _simulate_each(plan, runways, method="exact"), 1e-12
    if name == "exact_spline":
        if not engine.compiled:
            pytest.skip("the spline path is the compiled loop (no C compiler here)")
        assert spline_plan(engine, [{"y": rw} for rw in runways]) is not None, "the batch must take the spline path"
        sub = DiscreteBatch(plan.model, GRID.n_steps, GRID.dt, t_skip=GRID.t_skip, input_substeps=engine.substeps,
                            compiled=False)
        assert engine.substeps == 22  # class C at 55 m/s: every knot on the sub-grid, so the sub-grid path is exact
        return engine, batch, sub.evaluate_runways(np.zeros(4), plan.P, runways), 1e-9
    if name == "rk4":
        return engine, batch, _simulate_each(plan, runways, method="rk4", substeps=plan.config.substeps), 1e-9
    return engine, batch, _cvodes_from_equilibrium(), 1e-5


@pytest.mark.parametrize("name", list(CASES))
def test_every_engine_matches_its_own_reference_on_one_seeded_batch(name):
    engine, batch, ref, tol = _case(name)
    assert isinstance(engine, CASES[name][2])
    got = engine.evaluate_samples(None, _plan(*CASES[name][:2]).P, batch, n_threads=2)
    assert got.shape == ref.shape == (N, len(engine.metric_names))
    rel = np.abs(got - ref) / np.abs(ref)
    assert rel.max() < tol, f"{name}: worst {rel.max():.3g} at {engine.metric_names[int(rel.max(axis=0).argmax())]}"
    assert np.all(np.ptp(ref, axis=0) > 0), "the samples differ (a broadcast sample would not)"


def test_every_engine_implements_the_protocol():
    """isinstance (runtime_checkable) and the signatures of the protocol's methods, for every registered kind;
    monte_carlo's choice per model and integrator; a spec rebuilds the same engine (one without a kind the
    RK4 batch, one of an unknown kind is refused)."""
    assert set(ENGINES) == {"rk4", "exact", "oleo_rk4", "cvodes"}
    chosen = {}
    for name, (model, integrator, cls) in CASES.items():
        engine = _plan(model, integrator).engine
        chosen[engine.kind] = type(engine)
        assert type(engine) is cls and engine_class(engine.kind) is cls
        assert isinstance(engine, SampleBatchEngine), name
        spec = engine.spec()
        again = engine_from_spec(spec)
        assert type(again) is cls and again.metric_names == engine.metric_names
        # the same settings; a CVODES integrator's serialized text is not the same after a round trip
        assert {k: v for k, v in again.spec().items() if k != "function"} == {k: v for k, v in spec.items() if k != "function"}
        assert again.digest == engine.digest or engine.kind == "cvodes"
    assert set(chosen) == set(ENGINES)
    for cls in chosen.values():
        for method in ("evaluate_samples", "spec", "from_spec", "for_run", "run_substeps"):
            want = list(inspect.signature(getattr(SampleBatchEngine, method)).parameters)
            assert list(inspect.signature(getattr(cls, method)).parameters) == want, (cls.__name__, method)
    assert not isinstance(object(), SampleBatchEngine)
    rk4 = _plan("passive", "rk4").engine
    assert type(engine_from_spec({k: v for k, v in rk4.spec().items() if k != "kind"})) is BatchSimulator
    with pytest.raises(InputError, match="unknown Monte Carlo engine kind 'euler'; expected one of rk4, exact"):
        engine_from_spec({**rk4.spec(), "kind": "euler"})
    assert rk4.kind == "rk4" and _plan("passive", "rk4").config.integrator is None  # the RK4 batch's config entry
    assert type(engine_for(get_model("active"), _plan("passive", "rk4").config, GRID.n_steps)) is BatchSimulator


def test_option_objects_built_printed_reused_and_equal_to_the_flat_keywords():
    grid = TimeGrid(t_end=1, t_skip=0.25)
    run = Execution(workers=2, chunk_size=3, progress=False)
    assert repr(grid) == "TimeGrid(t_end=1.0, dt=0.001, t_skip=0.25)" and grid.n_steps == 1000
    assert repr(run) == "Execution(backend='local', workers=2, scheduler=None, chunk_size=3, progress=False)"
    with pytest.raises(dataclasses.FrozenInstanceError):
        grid.t_end = 2.0
    kw = dict(samples=5, seed=4, uncertainty={"k1": "normal:10%"})
    a = monte_carlo("passive", grid=grid, execution=run, **kw)
    b = monte_carlo("passive", t_end=1.0, t_skip=0.25, workers=2, chunk_size=3, progress=False, **kw)
    assert np.array_equal(a.table, b.table) and a.config == b.config and a.info["chunks"] == 2
    assert (a.config.t_end, a.config.t_skip, a.config.chunk_size) == (1.0, 0.25, 3)
    c = monte_carlo("active", grid=grid, execution=run, samples=2)  # reused with another model
    assert c.config.t_end == 1.0 and c.info["workers"] == 2
    assert Execution(scheduler="tcp://127.0.0.1:1").backend == "dask"


@pytest.mark.parametrize("kwargs, match", [
    (dict(grid=TimeGrid(), t_end=2.0), r"give the grid either as grid=TimeGrid\(.*\) or as its keywords \(t_end=2.0\)"),
    (dict(execution=Execution(), chunk_size=8, workers=1),
     r"give the execution either as execution=Execution\(.*\) or as its keywords \(workers=1, chunk_size=8\)"),
    (dict(grid=Execution()), "grid must be a TimeGrid, got Execution"),
])
def test_an_option_object_and_its_flat_keywords_together_are_refused(kwargs, match):
    with pytest.raises(InputError, match=match):
        monte_carlo("passive", samples=2, **kwargs)


@pytest.mark.parametrize("make, match", [
    (lambda: TimeGrid(t_end=1.0, t_skip=1.0), r"t_skip must satisfy 0 <= t_skip < t_end = 1 s, got 1.0"),
    (lambda: TimeGrid(t_end=1.0, t_skip=-0.1), r"t_skip must satisfy 0 <= t_skip < t_end"),
    (lambda: TimeGrid(dt=0.0), r"dt must be > 0 s and finite, got 0.0"),
    (lambda: TimeGrid(t_end=1.0, dt=0.3), r"t_end must be a whole number of output steps dt"),
    (lambda: Execution(backend="mpi"), r"backend must be 'local' or 'dask', got 'mpi'"),
    (lambda: Execution(chunk_size=0), r"chunk size must be an integer > 0, got 0"),
    (lambda: Execution(workers=1.5), r"workers must be an integer > 0, got 1.5"),
    (lambda: Execution(progress="yes"), r"progress must be True or False, got 'yes'"),
])
def test_option_objects_validate_their_fields(make, match):
    with pytest.raises(InputError, match=match):
        make()
