"""IPOPT on NLP functions compiled to C once and cached on disk by content hash.

``nlpsol``'s own ``"jit"`` option recompiles in every process.  :func:`compiled_nlpsol` instead
keys a shared library on the sha256 of the serialised NLP Function (with the CasADi version, the
compiler flags and the AD batch width), generates the C code of the NLP oracle and of every
derivative function IPOPT calls (``nlp_f``, ``nlp_g``, ``nlp_grad_f``, ``nlp_jac_g``,
``nlp_grad``) with :class:`casadi.CodeGenerator`, compiles it into
``<cache>/nlp_<name>_<hash>.so`` (the cache folder of :mod:`sim.numerics.compiled`:
``$LANDING_GEAR_CACHE`` or ``~/.cache/landing-gear``) and builds the solver on that library
(``nlpsol(name, "ipopt", "lib.so")``).  A later call, in any process, with the same graph loads the
library without compiling.  The functions IPOPT calls themselves are compiled unoptimised
(:func:`mark_cold`; their loops keep ``FLAGS``); with ``hot=`` only the named loop functions and
their derivatives keep ``FLAGS`` and everything else is unoptimised (:func:`cold_names`).  Values
that change between calls (parameters, scales, limits) must be NLP parameters ``p`` so that they
do not change the hash.

``max_num_dir`` is the number of AD directions CasADi evaluates together: 1 makes the C code of
a long shooting chain several times shorter (it compiles in ~6 s instead of ~25 s at -O1 for the
metering-pin problem) at a modest cost in evaluation speed; None keeps CasADi's default (used by
the PID optimisation, whose solve is faster that way).  Used by :func:`sim.active.optimise_pid`,
:func:`sim.active.optimise_damping` and :func:`sim.oleo.optimise_pin`.
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
import time
from pathlib import Path

import casadi as ca

from .compiled import build_lock, cache_dir, compiler, jit_available, library_intact, record_library, run_compiler
from ..errors import LandingGearError

#: C compiler flags of the NLP libraries (-O1 on the default PID design: 16 s of gcc, 12 s with
#: :func:`mark_cold`, 5.5 s with only its time loop optimised (``hot=``); -O0 compiles in 6 s but
#: solves 4x slower; -O2 on the loop alone solves 3-7 % faster for 2.2 s more of gcc)
FLAGS = ("-O1",)
#: the functions IPOPT calls are compiled unoptimised (:func:`mark_cold`): each is one long
#: straight-line MX sequence run once per call (their loops are functions of their own, at
#: ``FLAGS``), and gcc's cost grows faster than their length.  Measured on the robust PID design
#: (7 conditions, 11.5 MB of C): gcc 84 s -> 30 s, the same iterations, no slower per iteration.
COLD_ATTRIBUTE = """#if defined(__clang__)
#define LG_COLD __attribute__((optnone))
#elif defined(__GNUC__)
#define LG_COLD __attribute__((optimize("O0")))
#else
#define LG_COLD
#endif
"""
_DEFINITION = re.compile(r"^/\* ([A-Za-z_][A-Za-z0-9_]*):\(.*\*/\n(static int casadi_f\d+\()", re.M)


def cold_names(source: str, hot) -> set:
    """Names of the functions in ``source`` that are neither in ``hot`` nor derivatives of them.

    A derivative of ``f`` is CasADi's ``fwd<n>_f`` or ``adj<n>_f``; ``f_acc<n>`` are the levels of
    a ``mapaccum`` of ``f``.

    Parameters
    ----------
    source : str
        C code of :class:`casadi.CodeGenerator`.
    hot : set of str
        The functions that keep :data:`FLAGS` (the steps of the time loops).

    Returns
    -------
    set of str
    """
    keep = re.compile(r"^(?:(?:fwd|adj)\d+_)?(?:" + "|".join(map(re.escape, sorted(hot))) + r")(?:_acc\d+)*$")
    return {m.group(1) for m in _DEFINITION.finditer(source) if not keep.match(m.group(1))}


def mark_cold(source: str, names) -> str:
    """The generated C ``source`` with the functions ``names`` marked ``LG_COLD`` (:data:`COLD_ATTRIBUTE`).

    Parameters
    ----------
    source : str
        C code of :class:`casadi.CodeGenerator` (each function defined after a ``/* name:(...) */``
        comment).
    names : set of str
        CasADi Function names to mark.

    Returns
    -------
    str
    """
    return COLD_ATTRIBUTE + _DEFINITION.sub(
        lambda m: m.group(0).replace(m.group(2), "LG_COLD " + m.group(2)) if m.group(1) in names else m.group(0),
        source)


def library_path(oracle: ca.Function, name: str, flags=FLAGS, max_num_dir: int | None = None, hot=None,
                 no_nlp_grad: bool = False) -> Path:
    """Cache path of the compiled library of ``oracle`` (content hash of the serialised graph).

    Parameters
    ----------
    oracle : casadi.Function
        The NLP oracle to compile.
    name : str
        Library name prefix.
    flags : sequence of str
        Compiler flags (part of the key).
    max_num_dir : int or None
        CasADi derivative directions (part of the key; None: CasADi's default).
    hot : set of str, optional
        The functions compiled with ``flags`` (part of the key; see :func:`compiled_nlpsol`).
    no_nlp_grad : bool
        The library has no ``nlp_grad`` (``nlpsol`` option ``no_nlp_grad``; part of the key: a
        solver built without the option needs that function).

    Returns
    -------
    pathlib.Path
    """
    key = hashlib.sha256()
    for part in (ca.__version__, " ".join(flags), COLD_ATTRIBUTE, str(max_num_dir), str(sorted(hot or ())),
                 "no_nlp_grad" if no_nlp_grad else "", oracle.serialize()):
        key.update(part.encode())
    return cache_dir() / f"nlp_{name}_{key.hexdigest()[:24]}.so"


#: C function every NLP library exports: its cache key (file stem), read back before the library is used
KEY_FUNCTION = '\nconst char *lg_library_key(void) {{ return "{key}"; }}\n'


def library_has_key(lib: Path) -> bool:
    """True if the library at ``lib`` names itself ``lib.stem`` (:data:`KEY_FUNCTION`).

    The sha256 record checks a library's bytes, not whose they are: another problem's library
    copied in with its record would load, and IPOPT would solve the wrong problem.

    Parameters
    ----------
    lib : pathlib.Path

    Returns
    -------
    bool
    """
    import _ctypes
    import ctypes

    try:
        handle = ctypes.CDLL(str(lib))
    except OSError:
        return False
    try:
        key = handle.lg_library_key
        key.restype = ctypes.c_char_p
        return key() == lib.stem.encode()
    except AttributeError:
        return False
    finally:
        _ctypes.dlclose(handle._handle)  # loaded again by nlpsol (a rebuilt library at this path, too)


def _compile(oracle: ca.Function, opts: dict, lib: Path, cc: str, flags, hot) -> None:
    probe = ca.nlpsol("probe", "ipopt", oracle, opts)  # creates exactly the functions IPOPT will call
    lib.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=lib.parent) as tmp:
        cg = ca.CodeGenerator("nlp_src.c", {"with_header": False})
        cg.add(oracle)
        for fname in probe.get_function():
            cg.add(probe.get_function(fname))
        src = Path(cg.generate(tmp + os.sep))
        text = src.read_text()
        src.write_text(mark_cold(text, {oracle.name(), *probe.get_function()} if hot is None else cold_names(text, hot)))
        src.write_text(src.read_text() + KEY_FUNCTION.format(key=lib.stem))
        out = Path(tmp) / "nlp.so"
        res = run_compiler([cc, *flags, "-shared", "-fPIC", str(src), "-o", str(out), "-lm"], lib)
        if res.returncode != 0:
            raise LandingGearError(f"compiling the NLP library {lib.name} failed: {res.stderr[-2000:]}")
        record_library(out, lib)


def compiled_nlpsol(name: str, nlp: dict, opts: dict, *, compile: bool = True, flags=FLAGS,
                    max_num_dir: int | None = None, hot=None):
    """An IPOPT ``nlpsol`` on compiled, disk-cached NLP functions.

    Parameters
    ----------
    name : str
        Solver name (a C identifier; part of the cache file name).
    nlp : dict
        ``{"x": MX (nx, 1), "p": MX (np, 1), "f": MX (1, 1), "g": MX (ng, 1)}``.
    opts : dict
        ``nlpsol`` options (``ipopt.*`` and CasADi options).
    compile : bool
        False, or no C compiler found: CasADi's virtual machine (same results, much slower).
    flags : sequence of str
        C compiler flags.
    max_num_dir : int or None
        AD directions evaluated together (see the module docstring; None: CasADi's default).
    hot : set of str, optional
        The functions compiled with ``flags``, with their derivatives (``fwd<n>_f``,
        ``adj<n>_f``): the steps of the time loops.  Every other function is compiled unoptimised
        (:func:`cold_names`).  Default: only the functions IPOPT calls are unoptimised.

    Returns
    -------
    solver : casadi.Function
        The IPOPT solver (inputs x0, p, lbx, ubx, lbg, ubg).
    info : dict
        ``{"cache": "hit" | "miss" | "off", "compile_s": float, "library": str}``; ``"miss"``
        means this call compiled the library (taking ``compile_s`` seconds).

    Raises
    ------
    LandingGearError
        If the C compiler fails.
    """
    oracle = ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]], ["x", "p"], ["f", "g"],
                         {} if max_num_dir is None else {"max_num_dir": max_num_dir})
    cc = compiler()
    if not compile or cc is None or not jit_available():
        return ca.nlpsol(name, "ipopt", oracle, opts), {"cache": "off", "compile_s": 0.0, "library": ""}
    lib = library_path(oracle, name, flags, max_num_dir, hot, bool(opts.get("no_nlp_grad", False)))
    t0 = time.perf_counter()
    state = "hit"
    if not library_intact(lib):
        with build_lock(lib):
            if not library_intact(lib):  # not built by another process meanwhile
                _compile(oracle, opts, lib, cc, flags, hot)
                state = "miss"
    if not library_has_key(lib):  # an intact record, but another problem's library (copied in with its record)
        with build_lock(lib):
            _compile(oracle, opts, lib, cc, flags, hot)
        state = "miss"
        if not library_has_key(lib):
            raise LandingGearError(f"the compiled NLP library {lib} does not identify itself after a rebuild")
    return (ca.nlpsol(name, "ipopt", str(lib), opts),
            {"cache": state, "compile_s": time.perf_counter() - t0, "library": str(lib)})
