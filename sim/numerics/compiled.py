"""Ahead-of-time compiled CasADi Functions called through ctypes (zero-copy NumPy I/O).

CasADi's own Python call converts every output element to a Python object (~50 ns each), which
dominates a 5000-step simulation.  Here a Function's generated C code is compiled once with the
system C compiler into a shared library cached under ``~/.cache/landing-gear`` (or
``$LANDING_GEAR_CACHE``) by the sha256 of the C source, as opty/pydy cache generated code, and
evaluated with pointers straight into NumPy arrays.  Only dense inputs/outputs are supported.

What is read back is checked: every library is recorded at build with the sha256 of its bytes in
a sidecar ``<library>.sha256``, and a library whose bytes do not match (truncated, edited, or
without its record) is rebuilt.  A build holds ``<library>.lock`` (:func:`build_lock`), so
processes that need the same library at the same time (the report's worker jobs) compile it once.
A cache folder that cannot be used (not a directory, not writable) makes the runtime fall back to
CasADi's interpreter with a one-line :class:`CompileCacheWarning` (:func:`jit_available`).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
import time
import warnings
from contextlib import contextmanager
from pathlib import Path

import casadi as ca
import numpy as np

from ..errors import LandingGearError

_real_p = ctypes.POINTER(ctypes.c_double)
#: C compiler flags of the simulators (see :func:`run_compiler`)
SIMULATOR_FLAGS = ("-O3",)


def cache_dir() -> Path:
    """Folder of compiled libraries (``$LANDING_GEAR_CACHE`` or ``~/.cache/landing-gear``)."""
    return Path(os.environ.get("LANDING_GEAR_CACHE", Path.home() / ".cache" / "landing-gear"))


class CompileCacheWarning(UserWarning):
    """The compile cache cannot be used; runs fall back to CasADi's interpreter (slower)."""


_WARNED: set = set()


def cache_usable() -> tuple[bool, str]:
    """Whether the cache folder can hold libraries: (ok, reason when not)."""
    folder = cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".probe.")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        return False, f"{exc.strerror or exc}"
    return True, ""


def jit_available() -> bool:
    """True when runs can be compiled to C: a C compiler exists and the cache folder is usable.

    An unusable cache folder gives one :class:`CompileCacheWarning` per folder and process.

    Returns
    -------
    bool
    """
    if compiler() is None:
        return False
    ok, why = cache_usable()
    if not ok and str(cache_dir()) not in _WARNED:
        _WARNED.add(str(cache_dir()))
        warnings.warn(f"the compile cache {cache_dir()} is unusable ({why}); running CasADi's interpreter instead "
                      "(slower); set LANDING_GEAR_CACHE to a writable folder", CompileCacheWarning, stacklevel=3)
    return ok


def _digest_file(lib: Path) -> Path:
    return lib.with_name(lib.name + ".sha256")


def library_intact(lib: Path) -> bool:
    """True if ``lib`` exists and its bytes match the sha256 recorded when it was built.

    Parameters
    ----------
    lib : pathlib.Path

    Returns
    -------
    bool
    """
    try:
        recorded = _digest_file(lib).read_text().strip()
        return hashlib.sha256(lib.read_bytes()).hexdigest() == recorded
    except OSError:
        return False


def record_library(built: Path, lib: Path) -> None:
    """Move a freshly built library into place with its sha256 record (both atomically).

    Parameters
    ----------
    built : pathlib.Path
        The compiler's output, in the cache folder.
    lib : pathlib.Path
        Its cache path.
    """
    digest = hashlib.sha256(built.read_bytes()).hexdigest()
    tmp = built.with_name(built.name + ".sha256")
    tmp.write_text(digest + "\n")
    os.replace(built, lib)  # atomic: concurrent processes never load a partial library
    os.replace(tmp, _digest_file(lib))


@contextmanager
def build_lock(lib: Path):
    """Hold the exclusive build lock of ``lib`` (``<library>.lock`` beside it) for the block.

    A process that finds ``lib`` missing takes the lock, checks :func:`library_intact` again, and
    compiles only if the library is still missing: a second process needing the same library at
    the same time waits for the first one's build and loads it.  Where locks are unavailable (no
    ``fcntl``, the lock file cannot be opened; a link is never followed) the block runs unlocked,
    as before (builds are atomic either way, :func:`record_library`).

    Parameters
    ----------
    lib : pathlib.Path
        The library's cache path.
    """
    try:
        import fcntl
    except ImportError:  # not POSIX
        yield
        return
    try:
        lib.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(lib.with_name(lib.name + ".lock"), os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o600)
    except OSError:
        yield
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


#: every C compilation of this process (those of its worker jobs: :data:`sim.numerics.jobs.WORKER_COMPILATIONS`):
#: (library file name, wall seconds of the compiler)
COMPILATIONS: list[tuple[str, float]] = []


def run_compiler(cmd: list, lib: Path) -> subprocess.CompletedProcess:
    """Run the C compiler command ``cmd`` building ``lib``, recording its time in :data:`COMPILATIONS`.

    Parameters
    ----------
    cmd : list of str
        Compiler command line.
    lib : pathlib.Path
        The library being built (its name is recorded).

    Returns
    -------
    subprocess.CompletedProcess
    """
    t0 = time.perf_counter()
    res = subprocess.run(cmd, capture_output=True, text=True)
    COMPILATIONS.append((lib.name, time.perf_counter() - t0))
    return res


def compile_seconds() -> float:
    """Total compiler wall time recorded in :data:`COMPILATIONS` [s]."""
    return float(sum(s for _, s in COMPILATIONS))


def compiler() -> str | None:
    """Path of a usable C compiler (``$CC``, gcc, cc or clang), or None."""
    for cc in (os.environ.get("CC"), "gcc", "cc", "clang"):
        if cc and shutil.which(cc):
            return shutil.which(cc)
    return None


def _bind(lib: Path, name: str):
    """(library, function ``name`` in it); a library that does not export ``name`` is closed again.

    Raises
    ------
    OSError
        Not a loadable library.
    AttributeError
        It does not export ``name`` (another function's library under this name: its record can
        match its bytes, :func:`library_intact` checks the bytes, not what they are).
    """
    handle = ctypes.CDLL(str(lib))
    try:
        return handle, getattr(handle, name)
    except AttributeError:
        import _ctypes

        _ctypes.dlclose(handle._handle)  # or the rebuilt library at this path would not be loaded
        raise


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
        if not library_intact(lib):
            with build_lock(lib):
                if not library_intact(lib):  # not built by another process meanwhile
                    self._build(cc, name, text, lib)
        try:
            self._lib, self._f = _bind(lib, name)
        except (OSError, AttributeError):  # an intact record, but not this function's library
            with build_lock(lib):
                self._build(cc, name, text, lib)
            try:
                self._lib, self._f = _bind(lib, name)
            except (OSError, AttributeError) as exc:
                raise LandingGearError(f"the compiled library {lib} cannot be loaded after a rebuild: {exc}") from None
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

    @staticmethod
    def _build(cc: str, name: str, text: bytes, lib: Path) -> None:
        lib.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=lib.parent) as tmp:
            c = Path(tmp) / "f.c"
            c.write_bytes(text)
            out = Path(tmp) / "f.so"
            res = run_compiler([cc, *SIMULATOR_FLAGS, "-shared", "-fPIC", str(c), "-o", str(out), "-lm"], lib)
            if res.returncode != 0:
                raise LandingGearError(f"compiling {name} failed: {res.stderr[-2000:]}")
            record_library(out, lib)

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
