"""Symbolic derivation of landing-gear models (SymPy only).

Descriptions (:mod:`derive.models`) are assembled into equations of motion by free-body force
balance (:mod:`derive.assemble`) and exported as CasADi code into ``generated/``
(:mod:`derive.export`).  Nothing here is imported by the runtime ``sim`` package.
"""
