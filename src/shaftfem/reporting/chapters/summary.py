"""Chapter 1, the first page: the title block, verdict, checks, where they sit, remedies, the key
results and, where it fits, the shaft drawing."""

from __future__ import annotations

import math

from matplotlib.patches import FancyBboxPatch

import shaftfem.reporting.figures as plots
import shaftfem.reporting.first_page as first_page
from shaftfem.output.fmt import f2, f_fos, f_int, f_life, f_mm, mm, mpa, shown
from shaftfem.output.results import Result, curve_json
from shaftfem.reporting.chapters.common import case_extremes, mesh_of
from shaftfem.reporting.chapters.figure_list import SHAFT_CAPTION, shaft_height
from shaftfem.reporting.layout import BOTTOM, FAIL_C, MARGIN, PAGE_H, PAGE_W, TEXT_W, TOP, Doc, wrap_text


def _analyses(result: Result) -> str:
    parts = ["beam statics", "closed-form section stresses", "key checks"]
    if result.fatigue is not None:
        parts.append(f"fatigue ({result.fatigue.method or 'closed-form'})")
    if plots.fe_ran(result):
        m = mesh_of(result)
        parts.append(
            f"3D FE ({f_int(m.get('elements'))} P{m.get('order', '?')} tetrahedra, "
            f"{f_int(m.get('dofs'))} DOFs" + (f", mesh '{m['preset']}'" if m.get("preset") else "") + ")"
        )
    else:
        parts.append(plots.fe_absent_text(result))
    return ", ".join(parts)


def summary_page(doc: Doc, result: Result, date: str) -> None:
    """Page 1: the title block, the verdict banner, the checks, the sketch, the remedies, the key
    results and the shaft drawing where it fits below them."""
    fig = doc.new_page()
    hd = doc.header
    # title block
    y0 = TOP + 0.2
    doc._t(MARGIN + 0.15, y0 - 0.12, "SHAFT VERIFICATION REPORT", fontsize=8, color="0.35", fontweight="bold")
    size = 15
    title = wrap_text(hd.title, (TEXT_W - 0.3) * 72, size, "bold")
    if len(title) > 1:
        size = 12
        title = wrap_text(hd.title, (TEXT_W - 0.3) * 72, size, "bold")
    yy = y0 - 0.34
    for ln in title:
        doc._t(MARGIN + 0.15, yy, ln, fontsize=size, fontweight="bold")
        yy -= size / 72 * 1.3
    rows = [
        ("date", date),
        ("shaftfem version", hd.version or "-"),
        ("input file", hd.input_file),
        ("input sha256", hd.sha256 or "-"),
        ("analyses", _analyses(result)),
    ]
    yy -= 0.12
    for k, v in rows:
        fam = "DejaVu Sans Mono" if k == "input sha256" else "DejaVu Sans"
        doc._t(MARGIN + 0.15, yy, k, fontsize=7, color="0.35", fontweight="bold")
        lines = wrap_text(v, (TEXT_W - 1.6) * 72, 7, family=fam)
        for i, ln in enumerate(lines):
            doc._t(MARGIN + 1.35, yy - i * 0.13, ln, fontsize=7, family=fam)
        yy -= 0.13 * len(lines) + 0.04
    box_h = y0 - yy + 0.08
    fig.add_artist(
        FancyBboxPatch(
            (MARGIN / PAGE_W, (y0 - box_h) / PAGE_H),
            TEXT_W / PAGE_W,
            box_h / PAGE_H,
            boxstyle="square,pad=0",
            transform=fig.transFigure,
            fc="0.97",
            ec="0.2",
            lw=0.9,
            zorder=-1,
        )
    )
    doc.y = y0 - box_h - 0.2
    # verdict, checks with margins, where they sit, remedies (reporting.first_page)
    first_page.banner(doc, result)
    if result.provisional:
        doc.para("Provisional: " + result.provisional + ".", size=8, color=FAIL_C, weight="bold")
    doc.heading("1  Summary")
    first_page.checks_table(doc, result)
    first_page.sketch(doc, result)
    first_page.remedy_table(doc, result)
    lines = []
    vm, _ = result.closed.max_von_mises  # the largest von Mises stress of the full section
    gov = result.static_governing  # the static check of the smallest safety factor
    where = f"{gov.feature}, " if gov.feature else ""
    lines.append(
        (
            "static",
            f"FOS {f_fos(shown(result.static_fos))}: {gov.method} ({where}case '{gov.case}', "
            f"x = {f_mm(mm(gov.x))} mm); gross section Sy {f2(mpa(result.model.material.Sy))} MPa / "
            f"von Mises {f2(mpa(vm))} MPa = {f_fos(shown(result.closed.static_fos))}",
        )
    )
    f = result.fatigue
    if f is not None:
        life_note = curve_json(f.curve).get("end_rule", "")
        lines.append(
            (
                "fatigue",
                f"FOS {f_fos(shown(f.fos))} ({f.settings.criterion}, {f.method}), governed by "
                f"{f.governed_by} at x = {f_mm(mm(f.at_x))} mm",
            )
        )
        lines.append(
            (
                "life",
                f"{f_life(shown(f.life_cycles))} cycles (design life {f_life(shown(f.settings.design_life))})"
                + (f"; {life_note}" if life_note and math.isinf(f.life_cycles) else ""),
            )
        )
        lines.append(("endurance limit", f"Se = {f2(mpa(f.Se))} MPa"))
    dn = result.din743
    if dn is not None:
        fb = dn.fallback_fos
        lines.append(
            (
                "DIN 743",
                f"S_D {f_fos(shown(dn.S_D))}, S_F {f_fos(shown(dn.S_F))} (case {dn.settings.case}"
                + (", governs the verdict" if dn.governs else ", beside Shigley")
                + ")"
                + (f", governed by {dn.governed_by} at x = {f_mm(mm(dn.at_x))} mm" if dn.S_D is not None else "")
                + (
                    f"; not valid at {', '.join(dict.fromkeys(r.governed_by for r in dn.invalid))}: "
                    f"rely on the Shigley check there" + (f" (FOS {f_fos(shown(fb))})" if fb is not None else "")
                    if dn.invalid
                    else ""
                ),
            )
        )
    for name, k in result.keys.items():
        lines.append(
            (
                f"key: {name}",
                f"FOS {f_fos(shown(k.fos))} (shear {f_fos(shown(k.fos_shear))}, crushing "
                f"{f_fos(shown(k.fos_crushing))}), {f2(shown(k.worst.torque))} N·m in case "
                f"'{k.governing_case}'",
            )
        )
    for cname in result.model.cases:
        crit = result.closed.cases[cname].critical()
        Mmax, xM, _, dmax, _ = case_extremes(result, cname)
        fe = plots.fe_case(result, cname)
        txt = (
            f"critical x = {f_mm(mm(crit.x))} mm, von Mises {f2(mpa(crit.sigma_vm))}"
            f" MPa; max |M| {f2(shown(Mmax))} N·m at {f_mm(mm(xM))} mm; max "
            f"deflection {f_mm(mm(dmax), 3)} mm"
        )
        if fe is not None:
            txt += f"; FE max von Mises {f2(mpa(fe.max_von_mises))} MPa"
        lines.append((f"case {cname}", txt))
    doc.heading("Key results", 2)
    doc.kv(lines, size=7.5, key_w=1.35)
    if not plots.fe_ran(result):
        doc.para(
            f"{plots.fe_absent_text(result)}: the keyseat peaks rest on chart stress-concentration factors only; "
            "the 3D FE "
            "section of this report is empty.",
            size=7.5,
            color="0.3",
            style="italic",
        )
    first_page.remedy_details(doc, result)
    h = shaft_height(result)
    # the shaft drawing fills the rest of page 1 where it fits below the sketch
    if doc.fig is fig and doc.y - BOTTOM >= h + 0.45:
        fig.set_layout_engine("constrained")
        fig.get_layout_engine().set(w_pad=0.02, h_pad=0.02, hspace=0.0, wspace=0.0)
        subs = fig.subfigures(4, 1, height_ratios=[PAGE_H - doc.y + 0.1, h, 0.3, doc.y - h - 0.4])
        doc.fig_no += 1
        plots.fig_shaft(result, subs[1])
        subs[2].text(
            0.5,
            0.75,
            f"Figure {doc.fig_no}. {SHAFT_CAPTION}",
            ha="center",
            va="top",
            fontsize=7.5,
            style="italic",
            color="0.2",
        )
        doc.shaft_done = True
        doc.sub_used = True
