"""Chapter 7, warnings and notes: every stage's warnings, the dynamics limits exceeded, what the FE
stage did or did not confirm, and the input notes."""

from __future__ import annotations

import shaftfem.reporting.figures as plots
from shaftfem.output.fmt import f_g, shown
from shaftfem.output.results import Result
from shaftfem.reporting.chapters.common import mesh_of
from shaftfem.reporting.layout import Doc


def warnings_chapter(doc: Doc, result: Result, extra: list) -> None:
    """Chapter 7: the stages' warnings and notes, ``extra`` (the report's own), the dynamics limits
    exceeded, what the FE stage did not confirm, and the input notes."""
    doc.need(1.0)
    doc.heading("7  Warnings and notes")
    items = list(result.warnings or []) + list(extra)
    f = result.fatigue
    for n in (f.notes if f is not None else []) or []:
        if n not in items:
            items.append(n)
    for s in (f.sections if f is not None else []) or []:
        for n in s.notes or []:
            t = f"{n} ({s.feature})"
            if n not in items and t not in items:
                items.append(n)
    for n in mesh_of(result).get("warnings") or []:
        items.append(f"mesh: {n}")
    d = result.dynamics
    if d is not None:
        ms, mcase, msup = d.max_slope
        if not d.slope_ok:
            items.append(
                f"bearing slope {f_g(shown(ms), 4)} rad at {msup} (case '{mcase}') exceeds the "
                f"{f_g(d.slope_limit)} rad limit ({d.slope_limit_source})"
            )
        if d.critical_ok is False:
            items.append(f"critical-speed margin {f_g(shown(d.margin), 3)} below the required {f_g(d.margin_required)}")
        for n in d.notes or []:
            items.append(f"dynamics: {n}")
    if plots.fe_ran(result) and result.convergence is None:
        items.append(
            "no mesh-convergence study in these results: FE peaks at notches carry the mesh preset's "
            "stated tolerance only (--mesh converged extrapolates them with an error bar)"
        )
    else:
        items.append(
            f"{plots.fe_absent_text(result)}: keyseat and shoulder peaks rely on chart Kt values; where a note "
            "above says "
            "a chart does not apply, run the FE check"
        )
    if f is not None and f.assumed:
        items.append(f.assumed)
    notes = list(result.model.notes or [])
    doc.bullets(items or ["none"], color="#8B2500" if items else "black")
    if notes:
        doc.heading("Input notes", 2)
        doc.bullets(notes)
