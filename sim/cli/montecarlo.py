"""`landing-gear montecarlo`: random-runway Monte Carlo, local threads or Dask; summary on screen or JSON."""

from __future__ import annotations

from .common import (add_dir_option, add_json_option, add_set_option, help_models, vertical, parse_overrides, print_json,
                     print_table, resolve_model)
from .common import add_param_file_option


def _uncertainty(items) -> dict:
    from ..errors import InputError

    out = {}
    for item in items:
        name, sep, spec = item.partition("=")
        if not sep or not name.strip():
            raise InputError(f"--uncertain expects NAME=KIND:SPREAD (e.g. k1=normal:10%), got {item!r}")
        if name.strip() in out:
            raise InputError(f"--uncertain {name.strip()} is given twice ({out[name.strip()]} and {spec.strip()}); "
                             "give it once")
        out[name.strip()] = spec.strip()
    return out


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("montecarlo", help="Monte Carlo over random ISO 8608 runways and parameter uncertainty",
                       description="Run N simulations over independent random runways (ISO 8608 class, seeded "
                                   "per sample from --seed) with optional parameter uncertainty; print summary "
                                   "statistics with 95 % confidence intervals. With --out the run is chunked to "
                                   "disk and a rerun resumes the missing chunks.")
    p.add_argument("--model", default="passive", metavar="MODEL",
                   help=f"model: {help_models(vertical)}, or a model in --dir (default: %(default)s); 'nonlinear' runs "
                        "sample by sample through CVODES from its static equilibrium (lift ratio lam = 0 unless "
                        "--set lam=...), about 1 s of CPU per simulated second; the aircraft models 'pitch', "
                        "'full' (and 'pitch_active') put every gear on the sample's runway at its own position "
                        "(delay (x_front - x_g)/speed)")
    add_dir_option(p)
    p.add_argument("--tracks", choices=("same", "independent"),
                   help="aircraft models: left/right runway tracks, the same profile (default) or independent "
                        "seeded realisations per lateral gear position (seed + 0 nose/centreline, + 1 left, "
                        "+ 2 right; 'full' only)")
    p.add_argument("--runway-class", default="C", help="ISO 8608 roughness class A-H (default: %(default)s)")
    p.add_argument("--speed", type=float, default=55.0, help="ground speed [m/s] (default: %(default)s)")
    p.add_argument("--samples", type=int, default=100, help="number of samples N (default: %(default)s)")
    p.add_argument("--seed", type=int, default=0, help="run seed (default: %(default)s)")
    p.add_argument("--t-end", type=float, default=10.0, help="run length [s] (default: %(default)s)")
    p.add_argument("--dt", type=float, default=1e-3, help="output interval [s] (default: %(default)s)")
    p.add_argument("--t-skip", type=float, default=1.0, help="RMS window starts here [s] (default: %(default)s)")
    p.add_argument("--uncertain", action="append", default=[], metavar="NAME=KIND:SPREAD",
                   help="parameter uncertainty, repeatable, e.g. --uncertain k1=normal:10%% "
                        "(kinds: normal, uniform, lognormal; spread relative to nominal)")
    p.add_argument("--workers", type=int, help="local threads (default: CPU count) or Dask worker processes "
                   "(default 2)")
    p.add_argument("--dask", action="store_true", help="run on a Dask LocalCluster of --workers processes")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on an existing Dask scheduler")
    p.add_argument("--integrator", choices=("exact", "rk4", "cvodes"),
                   help="linear models: exact the exact discretisation (default) or rk4 the RK4 batch; nonlinear "
                        "gear: rk4 the fixed-step compiled batch (default) or cvodes the per-sample adaptive "
                        "reference (much slower)")
    p.add_argument("--chunk-size", type=int, help="samples per chunk file (default 64)")
    p.add_argument("--out", metavar="DIR", help="write chunks, samples.csv, summary.json, histograms.png here "
                   "(rerun to resume)")
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    add_set_option(p)
    add_json_option(p)
    p.set_defaults(func=run)
    add_param_file_option(p)  # after func: reads the file before run


def run(args) -> int:
    """Execute the subcommand."""
    from ..montecarlo import monte_carlo

    res = monte_carlo(resolve_model(args), samples=args.samples, seed=args.seed, runway_class=args.runway_class,
                      speed=args.speed, t_end=args.t_end, dt=args.dt, t_skip=args.t_skip,
                      uncertainty=_uncertainty(args.uncertain), chunk_size=args.chunk_size, out=args.out,
                      backend="dask" if (args.dask or args.scheduler) else "local", workers=args.workers,
                      scheduler=args.scheduler, progress=not args.no_progress, tracks=args.tracks,
                      integrator=args.integrator, **parse_overrides(args.overrides))
    if args.out:
        from ..io.figures import save

        save(res.plot_histograms(), f"{args.out}/histograms.png")
    summary = res.summary()
    if args.json:
        print_json({**summary, "info": res.info})
        return 0
    st = res.statistics()
    rows = [(m, st[m]["mean"], f"(95% CI {st[m]['ci95'][0]:.5g} .. {st[m]['ci95'][1]:.5g}, std {st[m]['std']:.4g})")
            for m in res.metric_names]
    if res.theory:
        rows += [(f"frequency-domain rms {k}", v, "") for k, v in res.theory.items()]
    tracks = f", {res.config.tracks} tracks" if res.config.tracks is not None else ""
    print_table(rows, title=f"Monte Carlo: {res.config.model}, class {res.config.roughness}, "
                            f"{res.config.speed:g} m/s, N = {summary['samples']}, seed {res.config.seed}{tracks}")
    return 0
