"""What several chapters of the report read from a Result: a case's extremes, the FE mesh facts."""

from __future__ import annotations

import numpy as np

from shaftfem.output.results import Result, mesh_facts


def case_extremes(result: Result, cname: str):
    """(max |M| N·m, its x m, max |T| N·m, max |deflection| m, its x m) of a case's beam statics."""
    cs = result.statics.cases[cname]
    Mmax, xM = cs.max_moment()
    defl = np.hypot(cs.deflection_y, cs.deflection_z)
    i = int(np.argmax(defl))
    return Mmax, xM, float(np.max(np.abs(cs.T))), float(defl[i]), float(cs.x[i])


def mesh_of(result: Result) -> dict:
    """The FE mesh facts (results.json's ``mesh``), {} without FE."""
    return {} if result.fe_field is None else mesh_facts(result.fe_field)
