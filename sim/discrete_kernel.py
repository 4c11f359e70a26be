"""Compiled metric loop of the exact discretisation: x_{k+1} = Φ x_k + Σ_g E_g,ph(k) w_g,k in C, samples in SIMD lanes.

One C function (:data:`SOURCE`), specialised at compile time to the sizes of a problem (states,
signals, window length, phases, input streams) and cached like :mod:`sim.compiled`'s libraries
(by the sha256 of its source, flags and CPU features, as it is built with ``-march=native``;
the byte record is checked at load), runs for every sample of a
group of :data:`LANES` samples at once (structure of arrays: gcc vectorises the lane loop):

    r_k     = C x_k + Σ_g F_g,ph · w_g,k              (monitored signals at output point k)
    x_{k+1} = Φ x_k + Σ_g E_g,ph · w_g,k              ph = k mod P
    w_g,k   = input stream g at offsets o = off_g[ph] + (k div P)·adv_g, …, o + Q − 1

and accumulates, for k = 0 … n, peak_i = max |r_i,k| and Σ c_k r_i,k², returning the peaks and
sqrt(Σ c_k r² / window).  No time series, no BLAS, no Python per step; the ctypes call
releases the GIL, so threads run groups in parallel.

Its two uses (:class:`sim.montecarlo.discrete_batch.DiscreteBatch`):

* a parameter batch on one shared input: the standard form of
  :meth:`sim.discrete.DiscreteModel.standard_form` (P = 1, Q = s·nu, E = Γ, F = [D_r, 0], one
  stream, the w_k of every step one after another, shared by all lanes);
* Monte Carlo on spline runways (:mod:`sim.discrete_spline`): P phases of the knot/output
  pattern, one stream per tyre of B-spline coefficients (one sequence per lane, interleaved),
  E, F the exact per-phase matrices.

Why C and not a CasADi ``mapaccum``: the same in-loop recursion as an SX block of 10 steps in a
``mapaccum`` (compiled by :class:`sim.compiled.CompiledFunction`) cost 0.26 ms of CPU per 5-s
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

from .compiled import cache_dir, compiler, library_intact, record_library
from .errors import LandingGearError

#: samples per group (SIMD lanes; per-lane arrays are interleaved in groups of this many)
LANES = 8

SOURCE = r"""
#include <math.h>
/* sizes: NX states, NR signals, NG input streams, Q window, P phases, S lanes, SHARED inputs */
typedef struct { double v[S]; } lane_t;

int lg_exact_metrics(long n1, long ngroups, const double *phi, const double *E, const double *F,
                     const double *Cm, const double *x0, const double *const *inp, const long *off,
                     const long *adv, const double *cw, double window, double *out)
{
  for (long g = 0; g < ngroups; ++g) {
    const double *ph = phi + g * (NX * NX * S), *Cg = Cm + g * (NR * NX * S);
    const double *Eg = E + g * (NG * P * NX * Q * S), *Fg = F + g * (NG * P * NR * Q * S);
    double x[NX][S], xn[NX][S], r[NR][S], pk[NR][S], ss[NR][S];
    for (int i = 0; i < NX; ++i) for (int l = 0; l < S; ++l) x[i][l] = x0[(g * NX + i) * S + l];
    for (int i = 0; i < NR; ++i) for (int l = 0; l < S; ++l) { pk[i][l] = 0.0; ss[i][l] = 0.0; }
    for (long k = 0; k < n1; ++k) {
      const long p = k % P, per = k / P;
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
      for (int t = 0; t < NG; ++t) {
        const long o = off[t * P + p] + per * adv[t];
        const double *Et = Eg + (t * P + p) * (NX * Q * S), *Ft = Fg + (t * P + p) * (NR * Q * S);
#if SHARED
        const double *w = inp[t] + o;
#else
        const double *w = inp[g * NG + t] + o * S;
#endif
        for (int q = 0; q < Q; ++q) {
          double wv[S];
          for (int l = 0; l < S; ++l) wv[l] = SHARED ? w[q] : w[q * S + l];
          for (int i = 0; i < NX; ++i) for (int l = 0; l < S; ++l) xn[i][l] += Et[(i * Q + q) * S + l] * wv[l];
          for (int i = 0; i < NR; ++i) for (int l = 0; l < S; ++l) r[i][l] += Ft[(i * Q + q) * S + l] * wv[l];
        }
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
_lp = ctypes.POINTER(ctypes.c_long)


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
def kernel(nx: int, nr: int, ng: int, q: int, p: int, shared: bool):
    """The compiled loop for these sizes (built once per size set and cached on disk).

    Parameters
    ----------
    nx, nr, ng, q, p : int
        States, signals, input streams, window length, phases.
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
    defs = f"#define NX {nx}\n#define NR {nr}\n#define NG {ng}\n#define Q {q}\n#define P {p}\n" \
           f"#define S {LANES}\n#define SHARED {int(bool(shared))}\n"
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
    f.argtypes = [ctypes.c_long, ctypes.c_long, _dp, _dp, _dp, _dp, _dp, ctypes.POINTER(_dp), _lp, _lp, _dp,
                  ctypes.c_double, _dp]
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


def metrics(x0, Phi, E, F, C, streams, off, adv, weights, window: float, shared: bool) -> np.ndarray:
    """Peaks and RMS of the signals of B samples (B a multiple of :data:`LANES`) by the compiled loop.

    Parameters
    ----------
    x0 : numpy.ndarray, shape (B, nx)
    Phi : numpy.ndarray, shape (B, nx, nx)
    E : numpy.ndarray, shape (B, ng, P, nx, Q)
    F : numpy.ndarray, shape (B, ng, P, nr, Q)
    C : numpy.ndarray, shape (B, nr, nx)
    streams : list of numpy.ndarray
        ``shared``: ng arrays (length >= last offset + Q), read by every lane; else per group
        of lanes ng arrays of shape (length, LANES) (group-major list of B/LANES·ng arrays).
    off : numpy.ndarray of int, shape (ng, P)
        Window start of phase ph within a period.
    adv : numpy.ndarray of int, shape (ng,)
        Offset advance per period.
    weights : numpy.ndarray, shape (n+1,)
        Trapezoid weights c_k [s].
    window : float
        RMS window length [s].
    shared : bool

    Returns
    -------
    numpy.ndarray, shape (B, 2 nr)
        Peaks of |r| then RMS, per sample.
    """
    B, nx = x0.shape
    _, ng, P, _, Q = E.shape
    nr = C.shape[1]
    f = kernel(nx, nr, ng, Q, P, shared)
    arrs = [lanes(np.asarray(a, dtype=float)) for a in (Phi, E, F, C, x0)]
    streams = [np.ascontiguousarray(s, dtype=float) for s in streams]
    sp = (_dp * len(streams))(*[_ptr(s) for s in streams])
    off = np.ascontiguousarray(off, dtype=np.int64)
    adv = np.ascontiguousarray(adv, dtype=np.int64)
    cw = np.ascontiguousarray(weights, dtype=float)
    out = np.empty((B, 2 * nr))
    flag = f(cw.size, B // LANES, *[_ptr(a) for a in arrs[:5]], sp, off.ctypes.data_as(_lp), adv.ctypes.data_as(_lp),
             _ptr(cw), float(window), _ptr(out))
    if flag != 0:
        raise LandingGearError(f"the compiled exact recursion returned error flag {flag}")
    return out
