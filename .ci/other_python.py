"""Print the path of the newest CPython >= 3.12 on this machine other than the running minor version.

Looked for under pyenv (``$PYENV_ROOT`` or ``~/.pyenv``: ``versions/X.Y.Z/bin/python``) and as
``python3.N`` on ``PATH``.  Prints nothing (exit 0) when there is none.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path


def candidates():
    root = Path(os.environ.get("PYENV_ROOT", Path.home() / ".pyenv"))
    for d in sorted((root / "versions").glob("3.*")):
        if re.fullmatch(r"3\.\d+\.\d+", d.name) and (d / "bin" / "python").is_file():
            yield d / "bin" / "python"
    for minor in range(12, 30):
        found = shutil.which(f"python3.{minor}")
        if found:
            yield Path(found)


def version(python: Path):
    try:
        out = subprocess.run([str(python), "-c", "import sys; print(*sys.version_info[:3]); print(sys.implementation.name)"],
                             capture_output=True, text=True, timeout=30, check=True).stdout.split()
    except (OSError, subprocess.SubprocessError):
        return None
    return tuple(int(v) for v in out[:3]) if out[3:] == ["cpython"] else None


def main() -> int:
    own = sys.version_info[:2]
    best = max(((v, p) for p in candidates() if (v := version(p)) and v >= (3, 12) and v[:2] != own), default=None)
    if best:
        print(best[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
