"""``remedies[]`` of the results file: each remedy of studies.remedy in file units (mm, kg).

One entry per remedy, in the order computed (every failing check's, then ``check: "all"``):

    check       a key of ``checks``, or "all" (the lightest change that passes every check)
    change      the change as a sentence
    values      the changed inputs, key path of the load-case file -> value (lengths mm, names)
    fos         the check's FOS after the change (for "all": the smallest ratio's check FOS)
    kind        tube od | tube bore | catalogue tube | ligament bore | ligament depth | key length |
                DIN 6885 key | key material | bearing type | material
    passes      the check (for "all": every check) passes after the change
    checks      every check's FOS after the change (closed form)
    mass_kg / mass_change_kg   the shaft's mass after the change, and its change
    method      "closed form" or "closed form, checked with FE (coarse mesh)"
    fe_checks / fe_passes      with the FE confirmation: every check's FOS with the 3D FE stage
    note        what else the change needs (a longer hub, a target raised by the FE ratio), or ""

``remedies_status``: "computed" | "not needed" (every check passes) | "skipped" (--no-remedy).
"""

from __future__ import annotations

import math


def remedy_json(r, base_mass: float, significant) -> dict:
    """One remedy (studies.remedy.Remedy, SI) in file units; ``significant`` rounds a number as
    the results file does (output.results.significant)."""

    def _value(v):
        return significant(v * 1e3) if isinstance(v, float) else v

    def _fos(v):
        return None if v is None or (isinstance(v, float) and math.isnan(v)) else significant(v)

    return {
        "check": r.check,
        "change": r.change,
        "values": {k: _value(v) for k, v in r.values.items()},
        "fos": _fos(r.fos),
        "kind": r.kind,
        "passes": r.passes,
        "checks": {k: _fos(v) for k, v in r.checks.items()},
        "mass_kg": significant(r.mass),
        "mass_change_kg": significant(r.mass - base_mass),
        "method": r.method,
        "fe_checks": None if r.fe_checks is None else {k: _fos(v) for k, v in r.fe_checks.items()},
        "fe_passes": r.fe_passes,
        "note": r.note,
    }


def remedies_json(result, significant) -> tuple[list, str]:
    """(``remedies``, ``remedies_status``) of a Result."""
    base = result.model.shaft.volume() * result.model.material.density
    return [remedy_json(r, base, significant) for r in result.remedies], result.remedies_status
