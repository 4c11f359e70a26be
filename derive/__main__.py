"""`python -m derive [--check] [--out DIR]`: regenerate (or check) the generated model code."""

from __future__ import annotations

import argparse
import sys
import time

from .dimensions import DimensionError
from .export import GENERATED_DIR, regenerate
from .user import DescriptionError, check_out_dir


def main(argv=None) -> int:
    """Command-line entry point; returns the process exit status."""
    ap = argparse.ArgumentParser(prog="python -m derive", description="Derive every bundled model and "
                                 "write the CasADi modules and manifest into generated/.")
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 if generated/ is stale")
    ap.add_argument("--out", default=str(GENERATED_DIR), help="target folder (default: %(default)s)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        check_out_dir(args.out)
        names = regenerate(args.out, check=args.check)
    except (DescriptionError, DimensionError) as exc:
        print(f"landing-gear regenerate: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("landing-gear regenerate: interrupted", file=sys.stderr)
        return 130
    if args.check:
        if names:
            print(f"generated/ is stale: {', '.join(names)} differ from a fresh derivation; "
                  "run `landing-gear regenerate`", file=sys.stderr)
            return 1
        print(f"generated/ is up to date ({time.perf_counter() - t0:.1f} s)")
        return 0
    print(f"wrote {len(names)} files into {args.out} in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
