"""Report section: the seed's parametric study (Tables 3.3–3.5, Figures 3.6–3.11)."""

from __future__ import annotations

from ..numerics.integrate import RK4_H_LAMBDA
from ..study import STUDIES, parametric_study


def section(ctx) -> str:
    """Run the study into ``ctx.out`` and return its Markdown."""
    study = parametric_study(out_dir=ctx.out)
    ctx.values["parametric"] = {name: t.values for name, t in study.tables.items()}
    r = study.tables["m2"].results[1]
    parts = [
        "Each of m2, k1 and c1 is set to 50 %, 100 % and 200 % of its default, the others held at their "
        "defaults, and the passive quarter model is run over the 0.06 m x 44 m 1-cosine bump at 55 m/s "
        "(from t0 = 0.5 s, 5 s, 1 ms output grid).", ""]
    for name, (number, fig_a, fig_d, description) in STUDIES.items():
        t = study.tables[name]
        parts += [t.markdown(), f"CSV: [`table_{number.replace('.', '_')}.csv`](table_{number.replace('.', '_')}.csv)", "",
                  f"![Figure {fig_a}](figure_{fig_a.replace('.', '_')}.png)", "",
                  f"![Figure {fig_d}](figure_{fig_d.replace('.', '_')}.png)", ""]
    parts += [
        "**How this was computed.** Equations of motion derived symbolically (free-body force balance, "
        "`derive/`), exported to CasADi (`generated/quarter_passive.py`); integration by classical RK4 "
        f"with {r.info['substeps']} step(s) per 1 ms output interval (chosen so h·|λ|max ≤ {RK4_H_LAMBDA:g}, "
        f"accuracy verified against matrix-exponential and CVODES references at rtol 1e-8), "
        f"{'compiled to C' if r.info.get('compiled') else 'CasADi virtual machine'}. Body-mode frequency from "
        "the eigenvalues of the linear state matrix; settling time = last time |z1| exceeds 2 % of max|z1|, "
        "minus t0 (docs/theory/metrics.md).",
    ]
    return "\n".join(parts)
