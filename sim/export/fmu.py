"""`export_fmu`: a generated model as an FMI 2.0 FMU (Model Exchange or Co-Simulation).

The FMU (a zip file) holds ``modelDescription.xml``, ``binaries/<platform>/<model>.so`` compiled
here with the C compiler found (:mod:`sim.export.build`), and ``sources/`` (the wrapper, the
CasADi code, the model header and the FMI 2.0 headers) from which another platform builds it.
It is assembled in memory and written atomically (:mod:`sim.io.atomic`): a target that is a link,
a device, a FIFO or a folder is refused before any work, and a failure leaves nothing behind.
"""

from __future__ import annotations

import hashlib
import io
import math
import re
import tempfile
import zipfile
from importlib import resources
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import casadi as ca
import numpy as np

from ..core.model import as_model
from ..errors import InputError
from ..io.atomic import check_target, stream_name, write_bytes
from ..numerics.integrate import MAX_RK4_STEPS_PER_S, RK4_H_LAMBDA
from ..simulation.simulate import initial_state
from .build import compile_binary, find_compiler, platform_folder
from .csource import DYNAMICS, FMI_HEADERS, HEADER, WRAPPER, casadi_sources, dependencies, model_header, symbolic_parts
from .model_description import DEFAULT_EXPERIMENT, model_description
from .variables import Layout

#: FMU kinds: ``--kind`` → (Co-Simulation?, the interface's name)
KINDS = {"me": (False, "Model Exchange"), "cs": (True, "Co-Simulation")}
#: the communication step the description quotes the RK4 step count for [s] (simulate's default dt)
QUOTED_STEP = float(DEFAULT_EXPERIMENT["stepSize"])


def tool_version() -> str:
    """This tool's version (the installed ``landing-gear`` distribution), for ``generationTool``."""
    try:
        return version("landing-gear")
    except PackageNotFoundError:
        return "unknown"


def lambda_max(model, p, x0) -> float:
    """|λ|max of the linearisation at ``x0`` (inputs 0): the runtime's RK4 accuracy rule (NumPy).

    Parameters
    ----------
    model : sim.core.model.Model
    p : array_like, shape (np,)
    x0 : array_like, shape (nx,)

    Returns
    -------
    float
        [1/s]; the RK4 takes ``ceil(H·λ/0.05)`` steps per interval H
        (:func:`sim.numerics.integrate.rk4_substeps`).
    """
    A = np.array(model.jacobians(x0, np.zeros(len(model.input_names)), p)[0])
    if not np.all(np.isfinite(A)):
        raise InputError(f"the linearisation of {model.alias!r} at the initial state is not finite; check the "
                         "parameters (a zero mass or area?)")
    return float(np.abs(np.linalg.eigvals(A)).max(initial=0.0))


def _describe(m, cs: bool, lam: float | None) -> str:
    tables = "; ".join(f"table {n} ({t['x'][0]}[1..{m.table_sizes[n]}] -> {t['y'][0]}[1..{m.table_sizes[n]}], "
                       f"{t['extrapolation']} beyond the last knot)" for n, t in getattr(m.module, "TABLES", {}).items())
    text = f"{m.title}. Derivation {m.module.DERIVATION_SHA256}."
    if tables:
        text += f" Tables as scalar knots: {tables}."
    if cs:
        steps = max(1, math.ceil(QUOTED_STEP * lam / RK4_H_LAMBDA))
        text += (f" Co-Simulation: the runtime's classical RK4 (sim.numerics.integrate), ceil(H |lambda|max / "
                 f"{RK4_H_LAMBDA:g}) fixed steps per communication step H, |lambda|max of the Jacobian at the "
                 f"initial state recomputed at initialisation (at the start values {lam:.6g} 1/s: {steps} steps "
                 f"per {QUOTED_STEP:g} s); inputs held over a step, or linear in time where the master sets their "
                 "first derivatives (fmi2SetRealInputDerivatives).")
    else:
        text += " Model Exchange: derivatives and the Jacobian (fmi2GetDirectionalDerivative) from CasADi's C code."
    return text


def _identifier(m) -> str:
    if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", m.name):
        raise InputError(f"model name {m.name!r} is not a C identifier; it cannot name the FMU's binary")
    return m.name


def _zip(files: dict[str, bytes]) -> bytes:
    """A zip of ``files`` (name → bytes) with fixed dates: the same export gives the same bytes."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in files.items():
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = (0o755 if name.startswith("binaries/") else 0o644) << 16
            zf.writestr(info, data)
    return buf.getvalue()


def export_fmu(model, path=None, kind: str = "me", params=None, **overrides) -> Path:
    """Write ``model`` as an FMI 2.0 FMU to ``path``.

    Parameters
    ----------
    model : str or Model
        A bundled model name or alias, or a :class:`~sim.core.model.Model` (a user-derived one:
        ``Model(name, directory=...)``).
    path : path-like, optional
        The ``.fmu`` file to write (atomically; an existing regular file is replaced); default
        ``<model name>.fmu`` in the current folder.
    kind : {"me", "cs"}
        Model Exchange (the environment's solver integrates the states; the Jacobian gives
        ``fmi2GetDirectionalDerivative``) or Co-Simulation (the runtime's fixed-step RK4 inside).
    params : ParameterGroup, optional
        The parameters' start values (default the model's defaults); a table's knot count is
        the exported count of its ``pin_s[1]`` … scalars.
    **overrides : float
        Start-value overrides by name (``k1=4e5``).

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    InputError
        Unknown model or kind, invalid parameters, a name that is no C identifier, a standard
        stream as the target, or (Co-Simulation) start values too stiff for the fixed-step RK4.
    OutputError
        The target is a link, a device, a FIFO or a folder, or lies below a file (nothing written).
    CompilerError
        No C compiler, or its compilation failed (nothing written).

    Examples
    --------
    >>> export_fmu("passive", "passive.fmu", kind="cs", k1=4e5)  # doctest: +SKIP
    PosixPath('passive.fmu')
    """
    if kind not in KINDS:
        raise InputError(f"kind must be one of {', '.join(KINDS)} (Model Exchange, Co-Simulation), got {kind!r}")
    cs, _ = KINDS[kind]
    m = as_model(model)
    prm = m.params(params, **overrides)
    m = m.fit(prm)
    path = f"{m.name}.fmu" if path is None else path
    if stream_name(path) is not None:
        raise InputError(f"an FMU is a zip file: give a file path, not {path!r}")
    target = check_target(path)
    cc = find_compiler()  # before the work: no compiler, no FMU
    folder, suffix = platform_folder()
    identifier = _identifier(m)
    p, x0 = m.parameter_vector(prm), initial_state(m, prm)
    lam = lambda_max(m, p, x0) if cs else None
    if cs and lam / RK4_H_LAMBDA > MAX_RK4_STEPS_PER_S:
        raise InputError(f"these start values make {m.alias!r} too stiff for the Co-Simulation FMU's fixed-step RK4 "
                         f"(|λ|max = {lam:.4g} 1/s, more than {MAX_RK4_STEPS_PER_S:.0e} steps per second); export "
                         "it for Model Exchange (kind='me') and use a stiff solver")
    parts = symbolic_parts(m)
    layout = Layout(m, p, x0, cs)
    dyn, sizes = casadi_sources(parts, identifier)
    fingerprint = hashlib.sha256(b"".join([dyn[f"{DYNAMICS}.c"], kind.encode(), repr(
        [(v.name, v.start) for v in layout.variables]).encode()])).hexdigest()
    guid = f"{m.module.DERIVATION_SHA256}-{identifier}-{kind}-{fingerprint[:16]}"
    package = resources.files(__package__)
    sources = {WRAPPER: package.joinpath(WRAPPER).read_bytes(),
               **{h: package.joinpath(h).read_bytes() for h in FMI_HEADERS},
               HEADER: model_header(layout, identifier, guid, cs, sizes).encode(), **dyn}
    xml = model_description(m, layout, identifier=identifier, guid=guid, cs=cs, deps=dependencies(parts),
                            directional=parts[-1] and not cs, description=_describe(m, cs, lam),
                            tool=f"landing-gear {tool_version()} (sim.export, CasADi {ca.__version__})")
    with tempfile.TemporaryDirectory(prefix="lg-fmu-") as tmp:
        src = Path(tmp) / "sources"
        src.mkdir()
        for name, data in sources.items():
            (src / name).write_bytes(data)
        lib = Path(tmp) / f"{identifier}{suffix}"
        compile_binary(cc, src, (WRAPPER, f"{DYNAMICS}.c"), lib)
        binary = lib.read_bytes()
    files = {"modelDescription.xml": xml, f"binaries/{folder}/{identifier}{suffix}": binary,
             **{f"sources/{name}": data for name, data in sorted(sources.items())}}
    return write_bytes(target, _zip(files))
