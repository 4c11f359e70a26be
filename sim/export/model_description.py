"""``modelDescription.xml`` of an FMI 2.0 FMU (Model Exchange or Co-Simulation) of a generated model.

The elements in the order of the FMI 2.0 schema: the interface (``ModelExchange`` or
``CoSimulation``, with its ``SourceFiles``), ``UnitDefinitions`` (each unit's SI base-unit
exponents from :mod:`gearunits`), ``LogCategories``, ``DefaultExperiment`` (the defaults of
:func:`sim.simulate`), ``ModelVariables`` (:class:`sim.export.variables.Layout`) and
``ModelStructure`` (outputs and derivatives with their structural dependencies on states and
inputs, and the initial unknowns).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import gearunits

from .csource import DYNAMICS, WRAPPER
from .variables import parse_rule

#: unit names that stand for a signal's own unit, not an SI unit: the actuator command ``u`` and the
#: PID's measured signal ``ym`` (derive.controllers); their units are declared without a BaseUnit
PLACEHOLDER_UNITS = ("u", "ym")
#: FMI 2.0 BaseUnit exponent attributes of the dimensions gearunits reports
_BASE = {"[mass]": "kg", "[length]": "m", "[time]": "s", "[current]": "A", "[temperature]": "K",
         "[substance]": "mol", "[luminosity]": "cd", "[rad]": "rad"}
#: the defaults of sim.simulate: run length [s], output interval [s], CVODES relative tolerance
DEFAULT_EXPERIMENT = {"startTime": "0", "stopTime": "5", "stepSize": "0.001", "tolerance": "1e-08"}


def _num(v: float) -> str:
    return repr(float(v))


def base_unit(unit: str) -> dict[str, str] | None:
    """The ``BaseUnit`` attributes of ``unit`` (``"N"`` → ``{"kg": "1", "m": "1", "s": "-2"}``), or None.

    None for a unit that FMI 2.0 cannot state in base units: a placeholder (:data:`PLACEHOLDER_UNITS`),
    a fractional exponent (``m/s^1.5`` of a runway PSD), or one pint does not know.

    Parameters
    ----------
    unit : str

    Returns
    -------
    dict or None
    """
    try:
        dims = gearunits.dimension(unit, abstract=("rad", *PLACEHOLDER_UNITS))
        factor, _ = gearunits.parse_unit(unit)
    except gearunits.UnitError:
        return None
    if any(d not in _BASE or e.denominator != 1 for d, e in dims.items()):
        return None
    attrs = {_BASE[d]: str(int(e)) for d, e in dims.items()}
    if factor != 1.0:
        attrs["factor"] = _num(factor)
    return attrs


def _unit_definitions(root, layout) -> None:
    units = ET.SubElement(root, "UnitDefinitions")
    for name in sorted({v.unit for v in layout.variables}):
        el = ET.SubElement(units, "Unit", name=name)
        attrs = base_unit(name)
        if attrs is not None:
            ET.SubElement(el, "BaseUnit", attrs)


def _variable(parent, v) -> None:
    attrs = {"name": v.name, "valueReference": str(v.vr), "description": v.description, "causality": v.causality,
             "variability": v.variability}
    if v.initial is not None:
        attrs["initial"] = v.initial
    sv = ET.SubElement(parent, "ScalarVariable", attrs)
    real = {"unit": v.unit}
    if v.start is not None:
        real["start"] = _num(v.start)
    if v.derivative is not None:
        real["derivative"] = str(v.derivative)
    if v.rule:
        rule = parse_rule(v.rule)
        lo, hi = (min(rule.values), max(rule.values)) if rule.values else (rule.lo, rule.hi)
        if lo is not None:
            real["min"] = _num(lo)  # an open bound is checked at initialisation (fmi2ExitInitializationMode)
        if hi is not None:
            real["max"] = _num(hi)
    ET.SubElement(sv, "Real", real)


def _model_structure(root, layout, deps) -> None:
    """Outputs and derivatives with the states and inputs they depend on; the initial unknowns."""
    known = [*layout.states, *layout.inputs]  # the columns of ``deps``
    ms = ET.SubElement(root, "ModelStructure")

    def unknowns(tag, variables, rows):
        el = ET.SubElement(ms, tag)
        for v, row in zip(variables, rows):
            on = sorted(k.index for k, d in zip(known, row) if d)
            ET.SubElement(el, "Unknown", index=str(v.index), dependencies=" ".join(map(str, on)))

    if layout.outputs:
        unknowns("Outputs", layout.outputs, deps[layout.nx:])
    unknowns("Derivatives", layout.derivatives, deps[:layout.nx])
    initial = ET.SubElement(ms, "InitialUnknowns")
    for v in sorted([*layout.derivatives, *layout.outputs, *layout.calculated], key=lambda v: v.index):
        ET.SubElement(initial, "Unknown", index=str(v.index))


def model_description(model, layout, *, identifier: str, guid: str, cs: bool, deps, directional: bool,
                      description: str, tool: str) -> bytes:
    """The ``modelDescription.xml`` of the FMU, UTF-8.

    Parameters
    ----------
    model : sim.core.model.Model
    layout : sim.export.variables.Layout
    identifier, guid : str
        Model identifier (the binary's name) and GUID.
    cs : bool
        Co-Simulation (else Model Exchange).
    deps : numpy.ndarray of bool, shape (nx + ny, nx + nu)
        :func:`sim.export.csource.dependencies`.
    directional : bool
        ``providesDirectionalDerivative`` (Model Exchange).
    description : str
        The model's description attribute.
    tool : str
        ``generationTool``.

    Returns
    -------
    bytes
    """
    root = ET.Element("fmiModelDescription", {
        "fmiVersion": "2.0", "modelName": model.name, "guid": guid, "description": description,
        "generationTool": tool, "variableNamingConvention": "structured", "numberOfEventIndicators": "0"})
    common = {"modelIdentifier": identifier, "needsExecutionTool": "false",
              "canBeInstantiatedOnlyOncePerProcess": "false", "canNotUseMemoryManagementFunctions": "true",
              "canGetAndSetFMUstate": "false", "canSerializeFMUstate": "false"}
    if cs:
        iface = ET.SubElement(root, "CoSimulation", {
            **common, "canHandleVariableCommunicationStepSize": "true", "canInterpolateInputs": "true",
            "maxOutputDerivativeOrder": "0", "canRunAsynchronuously": "false",
            "providesDirectionalDerivative": "false"})
    else:
        iface = ET.SubElement(root, "ModelExchange", {
            **common, "completedIntegratorStepNotNeeded": "true",
            "providesDirectionalDerivative": "true" if directional else "false"})
    files = ET.SubElement(iface, "SourceFiles")
    for name in (WRAPPER, f"{DYNAMICS}.c"):
        ET.SubElement(files, "File", name=name)
    _unit_definitions(root, layout)
    logs = ET.SubElement(root, "LogCategories")
    ET.SubElement(logs, "Category", name="logStatusError", description="errors: what was refused and why")
    ET.SubElement(logs, "Category", name="logAll", description="information (the RK4 rule's |lambda|max)")
    ET.SubElement(root, "DefaultExperiment", DEFAULT_EXPERIMENT)
    variables = ET.SubElement(root, "ModelVariables")
    for v in layout.variables:
        _variable(variables, v)
    _model_structure(root, layout, deps)
    ET.indent(root, space="  ")
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"
