"""LaTeX of derived expressions with readable symbol names (``z1_dot`` → ``\\dot{z}_{1}``)."""

from __future__ import annotations

import sympy as sp


def tex(expr) -> str:
    """LaTeX of ``expr``; a symbol ``<name>_dot`` is shown as the time derivative of ``<name>``.

    Parameters
    ----------
    expr : sympy.Basic

    Returns
    -------
    str

    Examples
    --------
    >>> tex(sp.Symbol("c1") * sp.Symbol("z1_dot"))
    'c_{1} \\\\dot{z_{1}}'
    """
    names = {}
    for v in sp.sympify(expr).free_symbols:
        if v.name.endswith("_dot"):
            names[v] = f"\\dot{{{sp.latex(sp.Symbol(v.name[:-4]))}}}"
    return sp.latex(expr, symbol_names=names)
