"""The C sources of an FMU: CasADi's code of the dynamics and its Jacobian, and the wrapper's header.

:func:`casadi_sources` generates ``lg_dynamics.c``/``.h`` with two functions named after the model
identifier: ``<id>_f(t, x, u, p) -> (xdot, y)`` (the model's dynamics, its named outputs stacked in
``y``) and ``<id>_jac(x, u, p) -> J``, the dense Jacobian ``[[A, B], [C, D]]`` (rows: state
derivatives then outputs; columns: states then inputs): ``A``, ``B`` from the model's own symbolic
Jacobian (``build_jacobians``) where it has one, else from CasADi's AD of the dynamics; ``C``,
``D`` from CasADi's AD (:attr:`sim.core.model.Model.output_jacobians`).  :func:`model_header`
writes ``lg_model.h``, which the fixed wrapper ``fmi2_wrapper.c`` includes.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from ..numerics.integrate import MAX_RK4_STEPS_PER_S, RK4_H_LAMBDA
from .variables import Layout, parse_rule

#: the headers of the FMI 2.0 standard shipped beside this module (2-clause BSD, Modelica Association
#: Project "FMI"; the copies FMPy 0.3.32 ships in fmpy/c-code, which always export the functions and add no
#: prefix)
FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
#: the wrapper, the same file for every model
WRAPPER = "fmi2_wrapper.c"
#: the generated files (the CasADi code and the wrapper's model header)
DYNAMICS, HEADER = "lg_dynamics", "lg_model.h"


def _sx(fun: ca.Function) -> ca.Function:
    return fun if fun.is_a("SXFunction") else fun.expand()


def symbolic_parts(model):
    """SX symbols and expressions of the model: ``(t, x, u, p, xdot, y, J, own_jacobian)``.

    Parameters
    ----------
    model : sim.core.model.Model

    Returns
    -------
    tuple
        ``J`` dense, shape (nx + ny, nx + nu); ``own_jacobian`` True where A and B are the model's
        own Jacobian (``build_jacobians``), False where they are CasADi's AD of the dynamics.
    """
    f = _sx(model.dynamics)
    t = ca.SX.sym("t")
    x, u, p = (ca.SX.sym(n, f.size1_in(i)) for i, n in ((1, "x"), (2, "u"), (3, "p")))
    out = f(t, x, u, p)
    xdot = out[0]
    y = ca.vertcat(*out[1:]) if len(out) > 1 else ca.SX(0, 1)
    own = hasattr(model.module, "build_jacobians")
    if own:
        A, B = _sx(model.jacobians)(x, u, p)
    else:
        A, B = ca.jacobian(xdot, x), ca.jacobian(xdot, u)
    C, D = ca.jacobian(y, x), ca.jacobian(y, u)
    J = ca.densify(ca.blockcat([[A, B], [C, D]]))
    return t, x, u, p, xdot, y, J, own


def dependencies(parts) -> np.ndarray:
    """Structural dependence of every state derivative and output on every state and input.

    Parameters
    ----------
    parts : tuple
        :func:`symbolic_parts` of the model.

    Returns
    -------
    numpy.ndarray of bool, shape (nx + ny, nx + nu)
        From the sparsity of CasADi's Jacobian of the dynamics (a structural non-zero may be
        zero at some points; a structural zero is zero everywhere).
    """
    t, x, u, p, xdot, y, _, _ = parts
    sp = ca.jacobian(ca.vertcat(xdot, y), ca.vertcat(x, u)).sparsity()
    return np.array(ca.DM(sp, 1)).astype(bool)


def casadi_sources(parts, identifier: str) -> tuple[dict[str, bytes], dict[str, int]]:
    """``lg_dynamics.c`` and ``lg_dynamics.h``: the CasADi code of ``<id>_f`` and ``<id>_jac``.

    Parameters
    ----------
    parts : tuple
        :func:`symbolic_parts` of the model.
    identifier : str
        The FMU's model identifier (a C identifier).

    Returns
    -------
    (dict, dict)
        File name → contents; the largest work sizes of the two functions (``ARG``, ``RES``,
        ``IW``, ``W``, for :func:`model_header`).
    """
    t, x, u, p, xdot, y, J, _ = parts
    f = ca.Function(f"{identifier}_f", [t, x, u, p], [xdot, y], ["t", "x", "u", "p"], ["xdot", "y"])
    jac = ca.Function(f"{identifier}_jac", [x, u, p], [J], ["x", "u", "p"], ["J"])
    cg = ca.CodeGenerator(f"{DYNAMICS}.c", {"with_header": True, "with_export": False})
    cg.add(f)
    cg.add(jac)
    with tempfile.TemporaryDirectory() as tmp:
        cg.generate(tmp + "/")
        files = {name: (Path(tmp) / name).read_bytes() for name in (f"{DYNAMICS}.c", f"{DYNAMICS}.h")}
    sizes = {"ARG": max(f.sz_arg(), jac.sz_arg()), "RES": max(f.sz_res(), jac.sz_res()),
             "IW": max(f.sz_iw(), jac.sz_iw()), "W": max(f.sz_w(), jac.sz_w())}
    return files, sizes


def _c_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _c_doubles(values) -> str:
    return ", ".join(repr(float(v)) for v in values) or "0.0"


def model_header(layout: Layout, identifier: str, guid: str, cs: bool, sizes: dict) -> str:
    """The text of ``lg_model.h``: sizes, value references, names, start values and rules.

    Parameters
    ----------
    layout : Layout
        The FMU's variables (:class:`sim.export.variables.Layout`).
    identifier, guid : str
    cs : bool
        Co-Simulation (else Model Exchange).
    sizes : dict
        CasADi work sizes (``ARG``, ``RES``, ``IW``, ``W``) from :func:`casadi_sources`.

    Returns
    -------
    str
    """
    L = layout
    names = [v.name for v in L.variables]
    rules = [parse_rule(v.rule) for v in L.parameters]
    big = float(L.max_magnitude)
    nval = max([len(r.values) for r in rules] + [1])
    vals = ", ".join("{" + _c_doubles([*r.values, *[0.0] * (nval - len(r.values))]) + "}" for r in rules)
    units = ["" if v.unit in ("1", "-") else f"[{v.unit}]" for v in L.parameters]
    tables = L.table_x_ranges
    lines = [
        "/* generated by sim.export.csource for the FMI 2.0 wrapper fmi2_wrapper.c; do not edit */",
        "#ifndef LG_MODEL_H", "#define LG_MODEL_H", f'#include "{DYNAMICS}.h"',
        f"#define LG_MODEL_IDENTIFIER {_c_string(identifier)}", f"#define LG_GUID {_c_string(guid)}",
        f"#define LG_CS {int(cs)}",
        f"#define LG_NX {L.nx}", f"#define LG_NU {L.nu}", f"#define LG_NP {L.np}", f"#define LG_NY {L.ny}",
        "#define LG_VR_P 0u", f"#define LG_VR_U {L.vr_u}u", f"#define LG_VR_X {L.vr_x}u",
        f"#define LG_VR_DX {L.vr_dx}u", f"#define LG_VR_Y {L.vr_y}u", f"#define LG_VR_END {L.vr_end}u",
        f"#define LG_VR_LAMBDA {L.vr_end}u",
        f"#define LG_F {identifier}_f", f"#define LG_JAC {identifier}_jac",
        *(f"#define LG_SZ_{k} {v}" for k, v in sizes.items()),
        f"#define LG_RK4_H_LAMBDA {RK4_H_LAMBDA!r}", f"#define LG_MAX_RK4_STEPS_PER_S {float(MAX_RK4_STEPS_PER_S)!r}",
        f"#define LG_MAX_MAGNITUDE {float(L.max_magnitude)!r}",
        "/* parameter rules: lo <= p <= hi (open bounds: LG_P_OPEN bit 1 lo, bit 2 hi), or one of LG_P_VAL */",
        f"#define LG_NVAL {nval}",
        f"static const double LG_P_LO[LG_NP] = {{{_c_doubles(-big if r.lo is None else r.lo for r in rules)}}};",
        f"static const double LG_P_HI[LG_NP] = {{{_c_doubles(big if r.hi is None else r.hi for r in rules)}}};",
        f"static const int LG_P_OPEN[LG_NP] = {{{', '.join(str(int(r.lo_open) + 2 * int(r.hi_open)) for r in rules)}}};",
        f"static const int LG_P_NVAL[LG_NP] = {{{', '.join(str(len(r.values)) for r in rules)}}};",
        f"static const double LG_P_VAL[LG_NP][LG_NVAL] = {{{vals}}};",
        f"static const char *const LG_P_RULE[LG_NP] = {{{', '.join(_c_string(v.rule) for v in L.parameters)}}};",
        f"static const double LG_P_START[LG_NP] = {{{_c_doubles(v.start for v in L.parameters)}}};",
        f"static const double LG_X_START[LG_NX] = {{{_c_doubles(v.start for v in L.states)}}};",
        f"static const char *const LG_P_UNIT[LG_NP] = {{{', '.join(map(_c_string, units))}}};",
        f"static const char *const LG_NAME[] = {{{', '.join(map(_c_string, names))}}};",
        f"#define LG_NTABLES {len(tables)}",
        f"static const int LG_TABLE_X[][2] = {{{', '.join(f'{{{a}, {n}}}' for _, a, n in tables) or '{0, 0}'}}};",
        f"static const char *const LG_TABLE_NAME[] = {{{', '.join(_c_string(c) for c, _, _ in tables) or '0'}}};",
        "#endif", "",
    ]
    return "\n".join(lines)
