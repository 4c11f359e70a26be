"""`landing-gear report`: the main job, every study on the embedded defaults into a folder."""

from __future__ import annotations


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("report", help="run the studies on the embedded defaults and write a report folder",
                       description="The main job: run every available study on the embedded defaults and "
                                   "write README.md, PNG figures and CSV tables into a folder.")
    p.add_argument("--out", default="report", help="report folder (default: %(default)s)")
    p.add_argument("--quick", action="store_true", help="reduced sample counts for a fast look")
    p.add_argument("--only", action="append", metavar="SECTION", help="run only this section (repeatable)")
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    import time

    from ..report import build_report

    t0 = time.perf_counter()
    build_report(args.out, quick=args.quick, only=args.only)
    print(f"report written to {args.out}/README.md in {time.perf_counter() - t0:.1f} s")
    return 0
