"""Print the NumPy SIMD features to disable for a lower dispatch level, read from NumPy itself.

``python .ci/simd_levels.py avx512`` prints (space-separated, on stdout) the dispatched features of
this CPU at the AVX-512 level; ``baseline`` prints every dispatched feature this CPU has above
NumPy's build baseline (AVX-512 and AVX2 on x86-64).  Put the line into ``NPY_DISABLE_CPU_FEATURES``.
The names come from ``numpy.show_config(mode="dicts")`` at run time, since they change between
NumPy versions (``AVX2``, ``AVX512_SKX`` in NumPy 1.x/2.0; ``X86_V3``, ``X86_V4``, ``AVX512_ICL``
later).  With ``--check FEATURES`` it exits non-zero unless NumPy, started with those features
disabled, reports none of them found.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys


def found() -> list[str]:
    """The dispatched SIMD features this CPU supports, as this NumPy names them."""
    import numpy as np

    return list(np.show_config(mode="dicts")["SIMD Extensions"].get("found", []))


def is_avx512(name: str) -> bool:
    """Whether a NumPy feature name is of the AVX-512 level (x86-64-v4 and its extensions)."""
    return "AVX512" in name.upper() or name.upper() == "X86_V4"


def level(name: str) -> list[str]:
    """The features to disable for dispatch level ``name`` ("avx512" off, or down to "baseline")."""
    have = found()
    return [f for f in have if is_avx512(f)] if name == "avx512" else have


def check(features: list[str]) -> list[str]:
    """Features that a NumPy started with ``features`` disabled still reports found (empty: all off)."""
    env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": " ".join(features)}
    code = "import numpy as np; print(' '.join(np.show_config(mode='dicts')['SIMD Extensions'].get('found', [])))"
    left = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout.split()
    return [f for f in features if f in left]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("level", choices=["avx512", "baseline"])
    ap.add_argument("--check", action="store_true", help="verify that NumPy honours the disabled list")
    args = ap.parse_args(argv)
    features = level(args.level)
    if args.check:
        left = check(features)
        if left:
            print(f"NumPy still dispatches {left} with them disabled", file=sys.stderr)
            return 1
    print(" ".join(features))
    return 0


if __name__ == "__main__":
    sys.exit(main())
