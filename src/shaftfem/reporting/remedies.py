"""The remedies as the terminal summary and the report print them (studies.remedy, SI in).

One line per remedy: the check, the kind of change, the change, the check's FOS after it
(``.3g``), the shaft mass after it in kg (``.3f``) and its change, ``pass``/``FAIL`` of the
remedied check (``FAIL (FE)``: it passes closed form, fails the FE confirmation), and the note;
the all-checks remedy last, with its FE confirmation.
"""

from __future__ import annotations

import math


def _g(v) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return "infinite" if math.isinf(v) else format(v, ".3g")


def base_mass(result) -> float:
    return result.model.shaft.volume() * result.model.material.density


def rows(result) -> list[dict]:
    """The remedies as display rows: check, kind, change, fos, mass, dmass, ok, note, fe."""
    m0 = base_mass(result)
    out = []
    for r in result.remedies:
        fe = ""
        if r.fe_checks is not None:
            fe = f"FE ({'passes' if r.fe_passes else 'FAILS'}): " + ", ".join(
                f"{k} {_g(v)}"
                for k, v in r.fe_checks.items()
                if k in ("static", "fatigue")
                or k.startswith("key ")
                and not k.endswith("fatigue")
                or k == "bearing slope"
            )
        out.append(
            {
                "check": "every check" if r.check == "all" else r.check,
                "kind": r.kind,
                "change": r.change,
                "fos": _g(r.fos),
                "mass": f"{r.mass:.3f}",
                "dmass": f"{r.mass - m0:+.3f}",
                "ok": ("FAIL (FE)" if r.fe_passes is False else "pass") if r.passes else "FAIL",
                "note": r.note,
                "fe": fe,
                "method": r.method,
            }
        )
    return out


def remedy_lines(result) -> list[str]:
    """The summary's remedies block ([] when skipped)."""
    if result.remedies_status == "skipped":
        return []
    if result.remedies_status == "not needed":
        return ["", "Remedies: none needed (every check passes)"]
    L = [
        "",
        "Remedies (the smallest change that passes each failing check, the other inputs held; "
        "closed-form checks re-run on each changed design):",
    ]
    rs = rows(result)
    if not rs:
        L.append("  none found within the search ranges (od up to 2x, the catalogue, the library)")
    for r in rs:
        tail = f"  [{r['note']}]" if r["note"] else ""
        L.append(
            f"  {r['check']:22s} {r['kind']:15s} FOS {r['fos']:>6s} {r['ok']:4s} {r['mass']} kg "
            f"({r['dmass']})  {r['change']}{tail}"
        )
        if r["fe"]:
            L.append(f"  {'':22s} {'':15s} {r['fe']} ({r['method']})")
    if not any(r.check == "all" for r in result.remedies):
        L.append("  every check: no single or combined change found that passes every check")
    return L
