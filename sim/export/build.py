"""The FMU's binary: the C compiler found, the platform folder, one compilation of the sources.

The compiler is ``$CC`` when it is set (and then only it: a ``CC`` that names no program is an
error, not a silent fall-back), else the first of ``cc``, ``gcc`` and ``clang`` on ``PATH``.
"""

from __future__ import annotations

import os
import platform
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from ..errors import CompilerError  # noqa: F401  (raised here; defined with the other errors)

#: compiler flags of the FMU binary: optimised, position independent, only the fmi2* functions exported
CFLAGS = ("-O2", "-fPIC", "-fvisibility=hidden")
#: longest compilation of one FMU [s] (the largest bundled model compiles in a few seconds)
COMPILE_TIMEOUT_S = 900


def find_compiler() -> list[str]:
    """The C compiler command: ``$CC`` (split like a shell word list), else cc, gcc or clang.

    Returns
    -------
    list of str
        The program's path, then the arguments ``CC`` carried.

    Raises
    ------
    CompilerError
        ``CC`` names no program on ``PATH``, or none of cc, gcc and clang is there.
    """
    cc = os.environ.get("CC", "").strip()
    if cc:
        words = shlex.split(cc)
        found = shutil.which(words[0])
        if found is None:
            raise CompilerError(f"the C compiler CC={cc!r} was not found; an FMU's binary is compiled at export: set "
                                "CC to an installed C compiler (or unset it to use cc, gcc or clang from PATH)")
        return [found, *words[1:]]
    for name in ("cc", "gcc", "clang"):
        found = shutil.which(name)
        if found:
            return [found]
    raise CompilerError("no C compiler found (cc, gcc or clang on PATH, or CC): an FMU's binary is compiled at "
                        "export; install one (e.g. `apt-get install gcc`) or set CC")


def platform_folder() -> tuple[str, str]:
    """The FMI 2.0 platform folder (``binaries/<folder>``) and shared-library suffix of this machine.

    Returns
    -------
    (str, str)
        ``("linux64", ".so")``, ``("darwin64", ".dylib")``, …

    Raises
    ------
    CompilerError
        A platform whose binaries this exporter does not build (Windows: build from ``sources/``).
    """
    bits = "64" if sys.maxsize > 2 ** 32 else "32"
    system = platform.system()
    if system == "Linux":
        return f"linux{bits}", ".so"
    if system == "Darwin":
        return f"darwin{bits}", ".dylib"
    raise CompilerError(f"binaries for {system} are not built by this exporter; the FMU's sources/ build them "
                        "(e.g. FMPy's fmpy.build.build_platform_binary)")


def compile_binary(cc: list[str], sources: Path, c_files, out: Path) -> None:
    """Compile ``c_files`` (in ``sources``) into the shared library ``out``.

    Parameters
    ----------
    cc : list of str
        :func:`find_compiler`.
    sources : pathlib.Path
        Folder of the C files and headers.
    c_files : sequence of str
    out : pathlib.Path

    Raises
    ------
    CompilerError
        The compiler failed (its last output in the message) or ran out of time.
    """
    shared = ["-dynamiclib"] if platform.system() == "Darwin" else ["-shared"]
    cmd = [*cc, *CFLAGS, *shared, "-I", str(sources), *(str(sources / f) for f in c_files), "-o", str(out), "-lm"]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=COMPILE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise CompilerError(f"compiling the FMU with {cc[0]} took more than {COMPILE_TIMEOUT_S} s") from None
    except OSError as exc:
        raise CompilerError(f"the C compiler {cc[0]} cannot be run: {exc.strerror or exc}") from None
    if res.returncode != 0 or not out.is_file():
        raise CompilerError(f"compiling the FMU with {cc[0]} failed (exit {res.returncode}): "
                            f"{(res.stderr or res.stdout)[-2000:]}")
