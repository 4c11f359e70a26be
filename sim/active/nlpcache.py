"""IPOPT solvers whose NLP functions are compiled to C once and cached on disk by content hash.

``casadi.nlpsol(..., {"jit": True})`` recompiles the objective, constraint and derivative
functions at every construction (≈ 15 s for the 10 s shooting graph of :mod:`.optimise`).
:func:`cached_nlpsol` instead hashes the serialised NLP Function (with the CasADi version and the
compiler flags), generates the C code of the NLP oracle and of every derivative function IPOPT
uses (``nlp_f``, ``nlp_g``, ``nlp_grad_f``, ``nlp_jac_g``, ``nlp_grad``) with
:class:`casadi.CodeGenerator`, compiles it into ``<cache>/nlp_<name>_<hash>.so`` (the cache folder
of :mod:`sim.compiled`, ``$LANDING_GEAR_CACHE`` or ``~/.cache/landing-gear``) and loads IPOPT on
that library (``nlpsol(name, "ipopt", "lib.so")``).  A later call with the same graph loads the
library without compiling.  Numerical values that change between calls (base parameters, gain
scales, limits) are NLP parameters ``p``, so they do not change the hash.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import tempfile
import time
from pathlib import Path

import casadi as ca

from ..compiled import cache_dir, compiler
from ..errors import LandingGearError

#: optimisation flags of the compiled NLP (-O1: 15 s to compile the default problem, 4 s to solve;
#: -O0 compiles in 7 s but solves in 12 s)
FLAGS = ("-O1",)


def _library(nlp_fun: ca.Function, name: str, flags) -> Path:
    key = hashlib.sha256()
    for part in (ca.__version__, " ".join(flags), nlp_fun.serialize()):
        key.update(part.encode())
    return cache_dir() / f"nlp_{name}_{key.hexdigest()[:24]}.so"


def _compile(nlp: dict, opts: dict, lib: Path, cc: str, flags) -> None:
    probe = ca.nlpsol("probe", "ipopt", nlp, opts)  # creates exactly the derivative functions IPOPT will call
    oracle = ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]], ["x", "p"], ["f", "g"])
    lib.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=lib.parent) as tmp:
        cg = ca.CodeGenerator("nlp_src.c", {"with_header": False})
        cg.add(oracle)
        for fname in probe.get_function():
            cg.add(probe.get_function(fname))
        src = cg.generate(tmp + os.sep)
        out = Path(tmp) / "nlp.so"
        res = subprocess.run([cc, *flags, "-shared", "-fPIC", src, "-o", str(out), "-lm"],
                             capture_output=True, text=True)
        if res.returncode != 0:
            raise LandingGearError(f"compiling the NLP {lib.name} failed: {res.stderr[-2000:]}")
        os.replace(out, lib)  # atomic: a concurrent process never loads a partial library


def cached_nlpsol(name: str, nlp: dict, opts: dict, *, compile: bool = True, flags=FLAGS):
    """An IPOPT ``nlpsol`` on compiled, disk-cached NLP functions.

    Parameters
    ----------
    name : str
        Solver name (a C identifier; also part of the cache file name).
    nlp : dict
        ``{"x": MX (nx, 1), "p": MX (np, 1), "f": MX scalar, "g": MX (ng, 1)}``.
    opts : dict
        ``nlpsol`` options (``ipopt.*`` and CasADi options).
    compile : bool
        False: the interpreted CasADi virtual machine (no compiler needed, slower).
    flags : sequence of str
        C compiler flags.

    Returns
    -------
    solver : casadi.Function
        The IPOPT solver (inputs x0, p, lbx, ubx, lbg, ubg).
    info : dict
        ``{"cache": "hit" | "miss" | "off", "compile_s": float, "library": str}`` — ``"miss"``
        means the library was compiled by this call (taking ``compile_s`` seconds).

    Raises
    ------
    LandingGearError
        If the C compiler fails.
    """
    cc = compiler()
    if not compile or cc is None:
        return ca.nlpsol(name, "ipopt", nlp, opts), {"cache": "off", "compile_s": 0.0, "library": ""}
    oracle = ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]], ["x", "p"], ["f", "g"])
    lib = _library(oracle, name, flags)
    t0 = time.perf_counter()
    state = "hit"
    if not lib.is_file():
        _compile(nlp, opts, lib, cc, flags)
        state = "miss"
    compile_s = time.perf_counter() - t0
    return ca.nlpsol(name, "ipopt", str(lib), opts), {"cache": state, "compile_s": compile_s, "library": str(lib)}
