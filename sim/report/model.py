"""Report sections: the derived model equations and the parameter table with sources."""

from __future__ import annotations

from ..core.loader import available_models
from ..core.model import Model
from ..core.params import parameter_table

#: generated models shown in the equations section: (alias, heading)
SHOWN = (("passive", "Linear passive quarter aircraft (seed Eq. 3.1-3.3)"),)


def _math(tex: str) -> str:
    return f"$$\n{tex}\n$$"


def equations(ctx) -> str:
    """Markdown with the derived equations (LaTeX from generated/, rendered by Markdown math)."""
    parts = ["The equations below are not typed in: `derive/` assembles them by free-body force balance "
             "from the element library, and the exporter records their LaTeX in the generated module "
             "beside the CasADi code (`generated/<model>.py`, `LATEX`).", ""]
    quoted = {}
    for alias, heading in SHOWN:
        m = Model(alias)
        tex = m.module.LATEX
        quoted[alias] = dict(tex)
        parts += [f"### {heading}", "", "Element forces (compression positive):", ""]
        parts += [f"- `{k.split(':', 1)[1]}`: ${v}$" for k, v in tex.items() if k.startswith("force:")]
        parts += ["", "Equations of motion (force balance on each body):", "", _math(tex["eom"]), ""]
        if "M" in tex:
            parts += ["Matrix form $M\\ddot q + C\\dot q + K q = F$, $q = [z_1, z_2]$:", "",
                      _math(f"M = {tex['M']},\\quad C = {tex['C']},\\quad K = {tex['K']},\\quad F = {tex['F']}"), ""]
        if "A" in tex:
            parts += ["State space $\\dot x = A x + B u$, $x = [z_1, z_2, \\dot z_1, \\dot z_2]$, "
                      "$u = [y, \\dot y]$:", "", _math(f"A = {tex['A']},\\quad B = {tex['B']}"), ""]
        modes = m.modes()
        quoted[alias]["body_mode_natural_frequency_rad_s"] = modes[0].natural_frequency
        quoted[alias]["body_mode_damping_ratio"] = modes[0].damping_ratio
        parts += [f"Body mode at the defaults: ωn = {modes[0].natural_frequency:.4f} rad/s, "
                  f"ζ = {modes[0].damping_ratio:.4f} (eigenvalues of A).", ""]
    parts += [f"Generated models in this build: {', '.join(f'`{n}`' for n in available_models())}."]
    ctx.values["model"] = quoted
    return "\n".join(parts)


def parameters(ctx) -> str:
    """Markdown table of every default parameter with unit and source."""
    from ..core.model import get_model, registry

    rows = parameter_table(*(get_model(n).params_class for n in registry()))
    ctx.values["parameters"] = {r["name"]: r["default"] for r in rows}
    lines = ["Sources: **seed** = the thesis chapter; **reconstructed** = recomputed from surviving seed figures; "
             "**assumed** = chosen here (docs/theory/gear-models.md). Every default is a fixed number: overriding one never "
             "recomputes another.", "",
             "| name | default | unit | meaning | source |", "|---|---:|---|---|---|"]
    for r in rows:
        d = r["default"]
        value = ", ".join(f"{v:.10g}" for v in d) if isinstance(d, tuple) else f"{d:.10g}"
        lines.append(f"| `{r['name']}` | {value} | {r['unit']} | {r['description']} | {r['source']} |")
    return "\n".join(lines)
