"""Compiled metric loop of the exact discretisation: x_{k+1} = Φ x_k + Σ_g E_g,ph(k) w_g,k in C, samples in SIMD lanes.

One C function (:data:`SOURCE`), specialised at compile time to the sizes of a problem (states,
signals, window length, phases, input streams) and cached like :mod:`sim.numerics.compiled`'s libraries
(by the sha256 of its source, flags and CPU features, as it is built with ``-march=native``;
the byte record is checked at load), runs for every sample of a
group of :data:`LANES` samples at once (structure of arrays: gcc vectorises the lane loop):

    r_k     = C x_k + Σ_g F_g,ph · w_g,k              (monitored signals at output point k)
    x_{k+1} = Φ x_k + Σ_g E_g,ph · w_g,k              ph = k mod P
    w_g,k   = input stream g at offsets o = off_g[ph] + (k div P)·adv_g, …, o + Q − 1

plus optional sparse corrections at a few steps (the start of a delayed runway, see
:mod:`sim.numerics.exact.spline`), and accumulates, for k = 0 … n, peak_i = max |r_i,k| and Σ c_k r_i,k², returning the peaks and
sqrt(Σ c_k r² / window).  No time series, no BLAS, no Python per step; the ctypes call
releases the GIL, so threads run groups in parallel.

Its two uses (:class:`sim.montecarlo.engines.exact.DiscreteBatch`):

* a parameter batch on one shared input: the standard form of
  :meth:`sim.numerics.exact.discretise.DiscreteModel.standard_form` (P = 1, Q = s·nu, E = Γ, F = [D_r, 0], one
  stream, the w_k of every step one after another, shared by all lanes);
* Monte Carlo on spline runways (:mod:`sim.numerics.exact.spline`): P phases of the knot/output
  pattern, one stream per tyre of B-spline coefficients (one sequence per lane, interleaved),
  E, F the exact per-phase matrices.

Why C and not a CasADi ``mapaccum``: the same in-loop recursion as an SX block of 10 steps in a
``mapaccum`` (compiled by :class:`sim.numerics.compiled.CompiledFunction`) cost 0.26 ms of CPU per 5-s
passive variant (scalar code through CasADi's work vector); this loop, 8 samples per AVX2 lane
group, about 0.03–0.04 ms (benchmarks/bench_discrete.py).
"""

from __future__ import annotations

import ctypes
import hashlib
import platform
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..compiled import cache_dir, compiler, library_intact, record_library
from ...errors import LandingGearError

#: samples per group (SIMD lanes; per-lane arrays are interleaved in groups of this many)
LANES = 8

SOURCE = r"""
#include <math.h>
/* sizes: NX states, NR signals, NG input streams, Q window (FQ of it read by the signals), P phases,
   SPAN entries of a stream read in one period, S lanes, SHARED inputs (else one array per lane) */
typedef struct { double v[S]; } lane_t;

int lg_exact_metrics(long long n1, long long ngroups, const double *phi, const double *E, const double *F,
                     const double *Cm, const double *x0, const double *const *inp, const long long *slen, const long long *off,
                     const long long *adv, const double *cw, double window, long long nk, const long long *kstep,
                     const double *kx, const double *kr, double *out)
{
  for (long long g = 0; g < ngroups; ++g) {
    const double *ph = phi + g * (NX * NX * S), *Cg = Cm + g * (NR * NX * S);
    const double *Eg = E + g * (NG * P * NX * Q * S), *Fg = F + g * (NG * P * NR * Q * S);
    const double *kxg = kx + g * (nk * NX * S), *krg = kr + g * (nk * NR * S);
    long long kn = 0;
    double x[NX][S], xn[NX][S], r[NR][S], pk[NR][S], ss[NR][S], buf[NG][SPAN][S];
    for (int i = 0; i < NX; ++i) for (int l = 0; l < S; ++l) x[i][l] = x0[(g * NX + i) * S + l];
    for (int i = 0; i < NR; ++i) for (int l = 0; l < S; ++l) { pk[i][l] = 0.0; ss[i][l] = 0.0; }
    for (long long k = 0; k < n1; ++k) {
      const long long p = k % P, per = k / P;
      const double c = cw[k];
      for (int i = 0; i < NR; ++i) for (int l = 0; l < S; ++l) {
        double a = 0.0;
        for (int j = 0; j < NX; ++j) a += Cg[(i * NX + j) * S + l] * x[j][l];
        r[i][l] = a;
      }
      for (int i = 0; i < NX; ++i) for (int l = 0; l < S; ++l) {
        double a = 0.0;
        for (int j = 0; j < NX; ++j) a += ph[(i * NX + j) * S + l] * x[j][l];
        xn[i][l] = a;
      }
      if (p == 0) for (int t = 0; t < NG; ++t) {   /* this period's coefficients, interleaved by lane */
        const long long base = off[t * P] + per * adv[t];
        for (int j = 0; j < SPAN; ++j) {
          const long long e = base + j;
          for (int l = 0; l < S; ++l)
            buf[t][j][l] = e < slen[t] ? (SHARED ? inp[t][e] : inp[(g * NG + t) * S + l][e]) : 0.0;
        }
      }
      for (int t = 0; t < NG; ++t) {
        const double *w = &buf[t][off[t * P + p] - off[t * P]][0];
        const double *Et = Eg + (t * P + p) * (NX * Q * S), *Ft = Fg + (t * P + p) * (NR * Q * S);
        for (int q = 0; q < FQ; ++q)             /* the signals read the first FQ entries of the window */
          for (int i = 0; i < NR; ++i) for (int l = 0; l < S; ++l) r[i][l] += Ft[(i * Q + q) * S + l] * w[q * S + l];
        if (k + 1 < n1) for (int q = 0; q < Q; ++q)   /* no step past the last point */
          for (int i = 0; i < NX; ++i) for (int l = 0; l < S; ++l) xn[i][l] += Et[(i * Q + q) * S + l] * w[q * S + l];
      }
      if (kn < nk && k == kstep[kn]) {   /* sparse corrections: r_k += kr, x_{k+1} += kx */
        for (int i = 0; i < NR; ++i) for (int l = 0; l < S; ++l) r[i][l] += krg[(kn * NR + i) * S + l];
        for (int i = 0; i < NX; ++i) for (int l = 0; l < S; ++l) xn[i][l] += kxg[(kn * NX + i) * S + l];
        ++kn;
      }
      for (int i = 0; i < NR; ++i) for (int l = 0; l < S; ++l) {
        const double a = fabs(r[i][l]);
        pk[i][l] = a > pk[i][l] ? a : pk[i][l];
        ss[i][l] += c * r[i][l] * r[i][l];
      }
      for (int i = 0; i < NX; ++i) for (int l = 0; l < S; ++l) x[i][l] = xn[i][l];
    }
    for (int l = 0; l < S; ++l) for (int i = 0; i < NR; ++i) {
      out[(g * S + l) * 2 * NR + i] = pk[i][l];
      out[(g * S + l) * 2 * NR + NR + i] = sqrt(ss[i][l] / window);
    }
  }
  return 0;
}
"""

_dp = ctypes.POINTER(ctypes.c_double)
_lp = ctypes.POINTER(ctypes.c_longlong)


def _cpu_flags() -> str:
    """The CPU's feature flags (Linux), part of the cache key: the library is built with -march=native."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return line
    except OSError:
        pass
    return platform.processor()


@lru_cache(maxsize=32)
def kernel(nx: int, nr: int, ng: int, q: int, fq: int, p: int, span: int, shared: bool):
    """The compiled loop for these sizes (built once per size set and cached on disk).

    Parameters
    ----------
    nx, nr, ng, q, fq, p, span : int
        States, signals, input streams, window length, the part of it the signals read, phases,
        stream entries read in one period.
    shared : bool
        One input array per stream shared by every lane (else one interleaved per group).

    Returns
    -------
    ctypes function
        ``lg_exact_metrics`` with its argument types set.

    Raises
    ------
    LandingGearError
        No C compiler, or the compilation failed.
    """
    cc = compiler()
    if cc is None:
        raise LandingGearError("no C compiler found for the compiled exact recursion (expected gcc, cc or clang)")
    sizes = {"NX": nx, "NR": nr, "NG": ng, "Q": q, "FQ": fq, "P": p, "SPAN": span, "S": LANES, "SHARED": int(bool(shared))}
    defs = "".join(f"#define {k} {v}\n" for k, v in sizes.items())
    text = (defs + SOURCE).encode()
    flags = ["-O3", "-shared", "-fPIC", "-fno-math-errno", "-march=native"]
    digest = hashlib.sha256(text + " ".join(flags + [platform.machine(), _cpu_flags()]).encode()).hexdigest()[:24]
    lib = cache_dir() / f"lg_exact_{digest}.so"
    if not library_intact(lib):
        lib.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=lib.parent) as tmp:
            src, built = Path(tmp) / "k.c", Path(tmp) / "k.so"
            src.write_bytes(text)
            res = subprocess.run([cc, *flags, str(src), "-o", str(built), "-lm"], capture_output=True, text=True)
            if res.returncode != 0:
                raise LandingGearError(f"compiling the exact recursion failed: {res.stderr[-2000:]}")
            record_library(built, lib)
    f = ctypes.CDLL(str(lib)).lg_exact_metrics
    f.restype = ctypes.c_int
    f.argtypes = [ctypes.c_longlong, ctypes.c_longlong, _dp, _dp, _dp, _dp, _dp, ctypes.POINTER(_dp), _lp, _lp, _lp, _dp,
                  ctypes.c_double, ctypes.c_longlong, _lp, _dp, _dp, _dp]
    return f


def lanes(a: np.ndarray) -> np.ndarray:
    """Per-sample arrays (B, …) as groups of :data:`LANES` with the lane index last: (B/LANES, …, LANES).

    Parameters
    ----------
    a : numpy.ndarray, shape (B, ...)
        B a multiple of :data:`LANES`.

    Returns
    -------
    numpy.ndarray, C-contiguous
    """
    B = a.shape[0]
    g = a.reshape((B // LANES, LANES) + a.shape[1:])
    return np.ascontiguousarray(np.moveaxis(g, 1, -1))


def _ptr(a):
    return a.ctypes.data_as(_dp)


def metrics(x0, Phi, E, F, C, streams, off, adv, weights, window: float, shared: bool, kicks=None,
            fq: int | None = None) -> np.ndarray:
    """Peaks and RMS of the signals of B samples (B a multiple of :data:`LANES`) by the compiled loop.

    Parameters
    ----------
    x0 : numpy.ndarray, shape (B, nx)
    Phi : numpy.ndarray, shape (B, nx, nx)
    E : numpy.ndarray, shape (B, ng, P, nx, Q)
    F : numpy.ndarray, shape (B, ng, P, nr, Q)
    C : numpy.ndarray, shape (B, nr, nx)
    streams : list of numpy.ndarray
        ``shared``: ng 1-d arrays read by every lane; else one 1-d array per sample and stream,
        ordered [group][stream][lane] (B·ng arrays).  Read at the window of every step up to
        the last point, and at its first ``fq`` entries there; entries past the shortest array
        of a stream read as 0.
    off : numpy.ndarray of int, shape (ng, P)
        Window start of phase ph within a period.
    adv : numpy.ndarray of int, shape (ng,)
        Offset advance per period.
    weights : numpy.ndarray, shape (n+1,)
        Trapezoid weights c_k [s].
    window : float
        RMS window length [s].
    shared : bool
    fq : int, optional
        Leading window entries the signal matrices F use (default Q).
    kicks : tuple, optional
        Sparse corrections ``(steps, kx, kr)``: increasing step indices (nk,), state kicks
        (B, nk, nx) added to x_{k+1} and signal kicks (B, nk, nr) added to r_k.

    Returns
    -------
    numpy.ndarray, shape (B, 2 nr)
        Peaks of |r| then RMS, per sample.
    """
    B, nx = x0.shape
    _, ng, P, _, Q = E.shape
    nr = C.shape[1]
    off = np.ascontiguousarray(off, dtype=np.int64)
    span = int((off - off[:, :1]).max()) + Q
    f = kernel(nx, nr, ng, Q, Q if fq is None else int(fq), P, span, shared)
    arrs = [lanes(np.asarray(a, dtype=float)) for a in (Phi, E, F, C, x0)]
    streams = [np.ascontiguousarray(s, dtype=float) for s in streams]   # kept alive until the call returns
    sp = (_dp * len(streams))(*[_ptr(s) for s in streams])
    adv = np.ascontiguousarray(adv, dtype=np.int64)
    by_stream = [streams[t::ng] for t in range(ng)] if shared else \
        [[streams[(g * ng + t) * LANES + j] for g in range(B // LANES) for j in range(LANES)] for t in range(ng)]
    slen = np.array([min(a.size for a in arrays) for arrays in by_stream], dtype=np.int64)   # reads stay inside
    cw = np.ascontiguousarray(weights, dtype=float)
    out = np.empty((B, 2 * nr))
    if kicks is None:
        kicks = (np.zeros(0, dtype=np.int64), np.zeros((B, 0, nx)), np.zeros((B, 0, nr)))
    ks = np.ascontiguousarray(kicks[0], dtype=np.int64)
    kx, kr = lanes(np.asarray(kicks[1], dtype=float)), lanes(np.asarray(kicks[2], dtype=float))
    flag = f(cw.size, B // LANES, *[_ptr(a) for a in arrs[:5]], sp, slen.ctypes.data_as(_lp), off.ctypes.data_as(_lp),
             adv.ctypes.data_as(_lp), _ptr(cw), float(window), ks.size, ks.ctypes.data_as(_lp), _ptr(kx), _ptr(kr), _ptr(out))
    if flag != 0:
        raise LandingGearError(f"the compiled exact recursion returned error flag {flag}")
    return out
