"""`landing-gear study`: the seed's parametric study (Tables 3.3–3.5, Figures 3.6–3.11)."""

from __future__ import annotations


def register(sub) -> None:
    """Add the subcommand."""
    p = sub.add_parser("study", help="run the seed's parametric study into a folder",
                       description="Vary m2, k1 and c1 to 50 %, 100 % and 200 % and write Tables 3.3-3.5 "
                                   "(CSV + Markdown) and Figures 3.6-3.11 (PNG).")
    p.add_argument("--out", default="study", help="output folder (default: %(default)s)")
    p.set_defaults(func=run)


def run(args) -> int:
    """Execute the subcommand."""
    from ..study import parametric_study

    study = parametric_study(out_dir=args.out, progress=True)
    print(f"wrote {len(study.files)} files into {args.out}")
    return 0
