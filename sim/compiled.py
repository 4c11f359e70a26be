"""Ahead-of-time compiled CasADi Functions called through ctypes (zero-copy NumPy I/O).

CasADi's own Python call converts every output element to a Python object (~50 ns each), which
dominates a 5000-step simulation.  Here a Function's generated C code is compiled once with the
system C compiler into a shared library cached under ``~/.cache/landing-gear`` (or
``$LANDING_GEAR_CACHE``) by the sha256 of the C source, as opty/pydy cache generated code, and
evaluated with pointers straight into NumPy arrays.  Only dense inputs/outputs are supported.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from .errors import LandingGearError

_real_p = ctypes.POINTER(ctypes.c_double)


def cache_dir() -> Path:
    """Folder of compiled libraries (``$LANDING_GEAR_CACHE`` or ``~/.cache/landing-gear``)."""
    return Path(os.environ.get("LANDING_GEAR_CACHE", Path.home() / ".cache" / "landing-gear"))


def compiler() -> str | None:
    """Path of a usable C compiler (``$CC``, gcc, cc or clang), or None."""
    for cc in (os.environ.get("CC"), "gcc", "cc", "clang"):
        if cc and shutil.which(cc):
            return shutil.which(cc)
    return None


class CompiledFunction:
    """A dense CasADi Function compiled to C; call with NumPy arrays, get NumPy arrays.

    Parameters
    ----------
    f : casadi.Function
        Function with dense inputs and outputs.

    Raises
    ------
    LandingGearError
        If no C compiler is available or compilation fails.
    """

    def __init__(self, f: ca.Function):
        cc = compiler()
        if cc is None:
            raise LandingGearError("no C compiler found for compiled simulation")
        name = "lg_" + hashlib.sha256(f.serialize().encode()).hexdigest()[:16]
        with tempfile.TemporaryDirectory() as tmp:
            cg = ca.CodeGenerator(f"{name}.c", {"with_header": False, "casadi_int": "long long int"})
            cg.add(ca.Function(name, f.mx_in() if f.is_a("MXFunction") else f.sx_in(),
                               f.call(f.mx_in() if f.is_a("MXFunction") else f.sx_in())))
            src = Path(tmp) / cg.generate(tmp + os.sep)
            text = src.read_bytes()
        digest = hashlib.sha256(text).hexdigest()[:24]
        lib = cache_dir() / f"{name}_{digest}.so"
        if not lib.is_file():
            lib.parent.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryDirectory(dir=lib.parent) as tmp:
                c = Path(tmp) / "f.c"
                c.write_bytes(text)
                out = Path(tmp) / "f.so"
                res = subprocess.run([cc, "-O3", "-shared", "-fPIC", str(c), "-o", str(out), "-lm"],
                                     capture_output=True, text=True)
                if res.returncode != 0:
                    raise LandingGearError(f"compiling {name} failed: {res.stderr[-2000:]}")
                os.replace(out, lib)  # atomic: concurrent processes never load a partial library
        self._lib = ctypes.CDLL(str(lib))
        self._f = getattr(self._lib, name)
        self._f.restype = ctypes.c_int
        work = getattr(self._lib, f"{name}_work")
        sz = [ctypes.c_longlong() for _ in range(4)]
        work(*[ctypes.byref(s) for s in sz])
        self._sz_arg, self._sz_res, self._sz_iw, self._sz_w = (int(s.value) for s in sz)
        self.in_shapes = [f.size_in(i) for i in range(f.n_in())]
        self.out_shapes = [f.size_out(i) for i in range(f.n_out())]
        self.name_out = [f.name_out(i) for i in range(f.n_out())]
        self._iw = np.zeros(max(self._sz_iw, 1), dtype=np.int64)
        self._w = np.zeros(max(self._sz_w, 1))

    def __call__(self, *args) -> list[np.ndarray]:
        """Evaluate; ``args`` are array-likes of the input shapes. Returns new output arrays."""
        ins = []
        for a, shape in zip(args, self.in_shapes):
            a = np.asarray(a, dtype=float)
            if a.size != shape[0] * shape[1]:
                raise ValueError(f"input of {a.size} values, expected shape {shape}")
            ins.append(np.asfortranarray(a.reshape(shape, order="F") if a.ndim != 2 else a))
        outs = [np.zeros(shape, order="F") for shape in self.out_shapes]
        argv = (_real_p * max(self._sz_arg, 1))(*[x.ctypes.data_as(_real_p) for x in ins])
        resv = (_real_p * max(self._sz_res, 1))(*[x.ctypes.data_as(_real_p) for x in outs])
        flag = self._f(argv, resv, self._iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
                       self._w.ctypes.data_as(_real_p), 0)
        if flag != 0:
            raise LandingGearError(f"compiled function returned error flag {flag}")
        return outs
