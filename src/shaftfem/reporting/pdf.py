"""report.pdf: a self-contained shaft report made from a check's :class:`~shaftfem.output.results.Result`.

Layout (A4 portrait, one matplotlib Figure per page, written with PdfPages, so matplotlib is
the only dependency): 1 summary and title block, 2 inputs, 3 results, 4 figures, 5 FE
cross-check, 6 method notes, 7 warnings. Every number printed is read from the result's typed
stage outputs (SI: m, Pa, N, N·m), turned into display units (mm, MPa) where it is formatted,
by the ``f_*`` functions of :mod:`shaftfem.output.fmt`; nothing is recomputed here. Blocks whose
numbers exist only in the results file's form (the S-N curve, the Marin factors, the critical
speeds in rpm) are taken from the small serialisers of :mod:`shaftfem.output.results`.
The figures are also written one by one to ``<out>/plots/`` as vector PDF and 300 dpi PNG.

Printed precision (what the report tests look for): safety factors 3 significant digits
(``f_fos``), stresses in MPa and forces in N with 2 decimals, moments and torques in N·m with
2 decimals, positions in mm with 1 decimal, life in whole cycles with thousands separators;
an infinite safety factor or life is printed 'infinite'.
"""

from __future__ import annotations

import datetime as _dt
import math
from functools import partial
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_pdf import PdfPages
from matplotlib.figure import Figure
from matplotlib.patches import FancyBboxPatch

import shaftfem.reporting.figures as plots
import shaftfem.reporting.first_page as first_page
from shaftfem._version import __version__
from shaftfem.model.hooks import checkpoint
from shaftfem.output.fmt import f2, f_fos, f_g, f_int, f_life, f_mm, mm, mpa, shown
from shaftfem.output.results import (
    Result,
    curve_json,
    din743_json,
    duty_json,
    dynamics_json,
    fatigue_json,
    file_sha256,
    local_strain_json,
    mesh_facts,
    support_json,
)
from shaftfem.reporting.background import Background, forking
from shaftfem.reporting.layout import (
    BOTTOM,
    FAIL_C,
    MARGIN,
    PAGE_H,
    PAGE_W,
    TEXT_W,
    TOP,
    Col,
    Doc,
    FigItem,
    Header,
    wrap_text,
)

SHAFT_CAPTION = "Shaft drawn to scale with its keyseats, bearings and loads."


# ---------------------------------------------------------------- SI -> display values

_n = shown  # a number as the report prints it: inf 'infinite', NaN None (printed '-'), -0.0 as 0.0


_mpa, _mm = mpa, mm  # Pa -> MPa, m -> mm as the outputs show them (output.fmt)


def _finish_text(fin) -> str:
    """Every surface's finish (model.Finish), with its Rz where the file gives one."""

    def one(where):
        rz = fin.rz(where)
        return fin.of(where) + ("" if rz is None else f" (Rz {f_g(rz * 1e6)} µm)")

    if fin.uniform:
        return f"{one('outer')} on every surface"
    return ", ".join(
        f"{label} {one(w)}" for w, label in (("outer", "outer"), ("bore", "bore"), ("keyseat", "keyseats"))
    )


def _header(result: Result) -> Header:
    src = Path(result.source or result.model.source)
    return Header(
        title=result.model.name,
        verdict=result.verdict,
        version=__version__,
        input_file=str(src),
        sha256=file_sha256(src) if src.is_file() else None,
        run_id=(result.run or {}).get("id"),
    )


def _case_extremes(result: Result, cname: str):
    """(max |M| N·m, its x m, max |T| N·m, max |deflection| m, its x m) of a case's beam statics."""
    cs = result.statics.cases[cname]
    Mmax, xM = cs.max_moment()
    defl = np.hypot(cs.deflection_y, cs.deflection_z)
    i = int(np.argmax(defl))
    return Mmax, xM, float(np.max(np.abs(cs.T))), float(defl[i]), float(cs.x[i])


def _fe_case(result: Result, cname: str):
    """The case's :class:`~shaftfem.fe.crosscheck.FECase`, or None without FE."""
    return (result.fe_cases or {}).get(cname)


def _mesh(result: Result) -> dict:
    """The FE mesh facts (results.json's ``mesh``), {} without FE."""
    return {} if result.fe_field is None else mesh_facts(result.fe_field)


def _fe_note(result: Result) -> str:
    return plots.fe_absent_text(result)


def _analyses(result: Result) -> str:
    parts = ["beam statics", "closed-form section stresses", "key checks"]
    if result.fatigue is not None:
        parts.append(f"fatigue ({result.fatigue.method or 'closed-form'})")
    if plots.fe_ran(result):
        m = _mesh(result)
        parts.append(
            f"3D FE ({f_int(m.get('elements'))} P{m.get('order', '?')} tetrahedra, "
            f"{f_int(m.get('dofs'))} DOFs" + (f", mesh '{m['preset']}'" if m.get("preset") else "") + ")"
        )
    else:
        parts.append(_fe_note(result))
    return ", ".join(parts)


def _summary(doc: Doc, result: Result, date: str) -> None:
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
            f"FOS {f_fos(_n(result.static_fos))}: {gov.method} ({where}case '{gov.case}', "
            f"x = {f_mm(_mm(gov.x))} mm); gross section Sy {f2(_mpa(result.model.material.Sy))} MPa / "
            f"von Mises {f2(_mpa(vm))} MPa = {f_fos(_n(result.closed.static_fos))}",
        )
    )
    f = result.fatigue
    if f is not None:
        life_note = curve_json(f.curve).get("end_rule", "")
        lines.append(
            (
                "fatigue",
                f"FOS {f_fos(_n(f.fos))} ({f.settings.criterion}, {f.method}), governed by "
                f"{f.governed_by} at x = {f_mm(_mm(f.at_x))} mm",
            )
        )
        lines.append(
            (
                "life",
                f"{f_life(_n(f.life_cycles))} cycles (design life {f_life(_n(f.settings.design_life))})"
                + (f"; {life_note}" if life_note and math.isinf(f.life_cycles) else ""),
            )
        )
        lines.append(("endurance limit", f"Se = {f2(_mpa(f.Se))} MPa"))
    dn = result.din743
    if dn is not None:
        fb = dn.fallback_fos
        lines.append(
            (
                "DIN 743",
                f"S_D {f_fos(_n(dn.S_D))}, S_F {f_fos(_n(dn.S_F))} (case {dn.settings.case}"
                + (", governs the verdict" if dn.governs else ", beside Shigley")
                + ")"
                + (f", governed by {dn.governed_by} at x = {f_mm(_mm(dn.at_x))} mm" if dn.S_D is not None else "")
                + (
                    f"; not valid at {', '.join(dict.fromkeys(r.governed_by for r in dn.invalid))}: "
                    f"rely on the Shigley check there" + (f" (FOS {f_fos(_n(fb))})" if fb is not None else "")
                    if dn.invalid
                    else ""
                ),
            )
        )
    for name, k in result.keys.items():
        lines.append(
            (
                f"key: {name}",
                f"FOS {f_fos(_n(k.fos))} (shear {f_fos(_n(k.fos_shear))}, crushing "
                f"{f_fos(_n(k.fos_crushing))}), {f2(_n(k.worst.torque))} N·m in case "
                f"'{k.governing_case}'",
            )
        )
    for cname in result.model.cases:
        crit = result.closed.cases[cname].critical()
        Mmax, xM, _, dmax, _ = _case_extremes(result, cname)
        fe = _fe_case(result, cname)
        txt = (
            f"critical x = {f_mm(_mm(crit.x))} mm, von Mises {f2(_mpa(crit.sigma_vm))}"
            f" MPa; max |M| {f2(_n(Mmax))} N·m at {f_mm(_mm(xM))} mm; max "
            f"deflection {f_mm(_mm(dmax), 3)} mm"
        )
        if fe is not None:
            txt += f"; FE max von Mises {f2(_mpa(fe.max_von_mises))} MPa"
        lines.append((f"case {cname}", txt))
    doc.heading("Key results", 2)
    doc.kv(lines, size=7.5, key_w=1.35)
    if not plots.fe_ran(result):
        doc.para(
            f"{_fe_note(result)}: the keyseat peaks rest on chart stress-concentration factors only; the 3D FE "
            "section of this report is empty.",
            size=7.5,
            color="0.3",
            style="italic",
        )
    first_page.remedy_details(doc, result)
    h = _shaft_h(result)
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


def _inputs(doc: Doc, result: Result) -> None:
    m = result.model
    sh, mat = m.shaft, m.material
    doc.new_page()
    doc.heading("2  Inputs")
    doc.heading("2.1 Geometry", 2)
    mass = sh.volume() * mat.density
    doc.para(
        f"Shaft '{sh.name}', overall length {f_mm(_mm(sh.length))} mm, mass {f_g(_n(mass), 4)} kg "
        f"(density {f_g(_n(mat.density))} kg/m³). x runs along the axis from the left end, y up."
    )
    doc.table(
        [
            Col("#", "right"),
            Col("x0 (mm)", "right"),
            Col("length (mm)", "right"),
            Col("OD (mm)", "right"),
            Col("ID (mm)", "right"),
            Col("fillet into it (mm)", "right"),
        ],
        [
            [
                str(i + 1),
                f_mm(_mm(s.x0)),
                f_mm(_mm(s.length)),
                f_mm(_mm(s.od), 2),
                f_mm(_mm(s.id), 2),
                f_mm(_mm(s.fillet), 2),
            ]
            for i, s in enumerate(sh.segments)
        ],
        caption="Segments",
    )
    if sh.keyseats:
        doc.table(
            [
                Col("keyseat"),
                Col("x centre (mm)", "right"),
                Col("length (mm)", "right"),
                Col("width (mm)", "right"),
                Col("depth (mm)", "right"),
                Col("angle (°)", "right"),
                Col("profile"),
                Col("floor fillet (mm)", "right"),
            ],
            [
                [
                    k.name,
                    f_mm(_mm(k.x)),
                    f_mm(_mm(k.length)),
                    f_mm(_mm(k.width), 2),
                    f_mm(_mm(k.depth), 2),
                    f_mm(_n(math.degrees(k.angle)), 0),
                    k.profile,
                    f_mm(_mm(k.fillet), 2),
                ]
                for k in sh.keyseats
            ],
            caption="Keyseats",
        )
    doc.table(
        [Col("support"), Col("x (mm)", "right"), Col("seat width (mm)", "right"), Col("axial location")],
        [[s.name, f_mm(_mm(s.x)), f_mm(_mm(s.width)), "yes" if s.axial else "no"] for s in m.supports],
        caption="Bearings (radial supports, no moment restraint)",
    )
    doc.heading("2.2 Material", 2)
    src = mat.sources or {}
    doc.table(
        [Col("property"), Col("value", "right"), Col("source", wrap=True)],
        [
            ["Sut, ultimate tensile strength", f"{f2(_mpa(mat.Sut))} MPa", src.get("Sut", "-")],
            ["Sy, yield strength", f"{f2(_mpa(mat.Sy))} MPa", src.get("Sy", "-")],
            ["E, Young's modulus", f"{f_g(_mpa(mat.E), 6)} MPa", src.get("E", "-")],
            ["ν, Poisson's ratio", f_g(mat.nu), src.get("nu", "-")],
            ["density", f"{f_g(_n(mat.density))} kg/m³", src.get("density", "-")],
            [
                "strength basis",
                mat.basis,
                "specified minimum Sut {}, Sy {} MPa ({})".format(
                    f2(_mpa(mat.minimum[0])), f2(_mpa(mat.minimum[1])), mat.minimum_source
                )
                if mat.minimum
                else (
                    "the values are a specified minimum"
                    if mat.basis == "minimum"
                    else "not stated: give basis: minimum | typical"
                    if mat.basis == "unstated"
                    else "typical values; no specified minimum known"
                ),
            ],
        ],
        caption=f"Material: {mat.name}",
    )
    doc.para(f"Surface finish: {_finish_text(m.finish)}; reliability {f_g(m.reliability, 6)}.")
    doc.heading("2.3 Loads", 2)
    doc.para(
        "Forces [Fy, Fz] in N and torques about +x in N·m, each acting at x (beam statics) and spread "
        "over its seat width in the 3D model.",
        size=7.5,
        color="0.3",
    )
    for cname, case in m.cases.items():
        desc = case.description
        doc.table(
            [
                Col("load"),
                Col("x (mm)", "right"),
                Col("seat (mm)", "right"),
                Col("Fy (N)", "right"),
                Col("Fz (N)", "right"),
                Col("Fx (N)", "right"),
                Col("torque (N·m)", "right"),
            ],
            [
                [
                    ld.name,
                    f_mm(_mm(ld.x)),
                    f_mm(_mm(ld.width)),
                    f2(_n(ld.Fy)),
                    f2(_n(ld.Fz)),
                    f2(_n(ld.Fx)),
                    f2(_n(ld.torque)),
                ]
                for ld in case.loads
            ],
            caption=f"Case '{cname}'" + (f": {desc}" if desc else ""),
        )
    doc.heading("2.4 Fatigue settings and requirements", 2)
    f = result.fatigue
    rows = []
    if f is not None:
        st = f.settings
        sn = curve_json(f.curve)
        cycle = list(f.cycle)  # the governing cycle (results.json's fatigue.cycle)
        rows += [
            ("load cycle", " → ".join(cycle) + (" (steady)" if len(cycle) == 1 else "")),
            (
                "rotation",
                "rotating: bending fully reversed once per revolution"
                if st.rotating
                else "non-rotating: every stress follows the load cycle",
            ),
            ("criterion", st.criterion),
            ("design life", f"{f_life(_n(st.design_life))} cycles"),
            ("notch method", str(st.notch)),
            ("S-N curve", f"{sn.get('kind', '-')}: {sn.get('source', '')}"),
        ]
        if f.assumed:
            rows.append(("assumed", f.assumed))
    else:
        rows.append(("fatigue", "not run"))
    rq = {c.name: c.required for c in result.checks}
    rows.append(("required FOS", ", ".join(f"{k} {f_g(v)}" for k, v in rq.items())))
    doc.kv(rows, size=7.5, key_w=1.3)


def _results(doc: Doc, result: Result) -> None:
    m = result.model
    doc.heading("3  Results")
    doc.heading("3.1 Bearing reactions", 2)
    sups = [s.name for s in m.supports]
    rows = []
    for cname in m.cases:
        react = result.statics.cases[cname].reactions  # support -> (Fx, Fy, Fz), N
        row = [cname]
        for s in sups:
            row += [f2(_n(react[s][1])), f2(_n(react[s][2]))]
        rows.append(row)
    cols = [Col("case")]
    for s in sups:
        cols += [Col(f"{s} Fy (N)", "right"), Col(f"{s} Fz (N)", "right")]
    doc.table(cols, rows, caption="Bearing reactions")
    doc.heading("3.2 Critical sections (closed form, full section)", 2)
    fe = plots.fe_ran(result)
    cols = [
        Col("case"),
        Col("x (mm)", "right"),
        Col("|M| (N·m)", "right"),
        Col("T (N·m)", "right"),
        Col("σb (MPa)", "right"),
        Col("τ (MPa)", "right"),
        Col("σmnst (MPa)", "right"),
        Col("σvM (MPa)", "right"),
    ] + ([Col("FE σvM max (MPa)", "right")] if fe else [])
    rows = []
    for cname in m.cases:
        k = result.closed.cases[cname].critical()
        r = [
            cname,
            f_mm(_mm(k.x)),
            f2(_n(k.M)),
            f2(_n(abs(k.T))),
            f2(_mpa(k.sigma_b)),
            f2(_mpa(k.tau)),
            f2(_mpa(k.sigma_mnst)),
            f2(_mpa(k.sigma_vm)),
        ]
        if fe:
            c = _fe_case(result, cname)
            r.append(f2(None if c is None else _mpa(c.max_von_mises)))
        rows.append(r)
    doc.table(
        cols,
        rows,
        caption="Section of the largest closed-form von Mises stress per case (σmnst: the "
        "paper's maximum-normal-stress equivalent)",
    )
    rows = []
    for cname in m.cases:
        Mmax, xM, Tmax, dmax, xd = _case_extremes(result, cname)
        slopes = result.statics.cases[cname].bearing_slopes(m.supports)
        rows.append(
            [
                cname,
                f2(_n(Mmax)),
                f_mm(_mm(xM)),
                f2(_n(Tmax)),
                f_mm(_mm(dmax), 3),
                f_mm(_mm(xd)),
                ", ".join(f"{s} {f_g(_n(v), 3)}" for s, v in slopes.items()),
            ]
        )
    doc.table(
        [
            Col("case"),
            Col("max |M| (N·m)", "right"),
            Col("at x (mm)", "right"),
            Col("max T (N·m)", "right"),
            Col("max deflection (mm)", "right"),
            Col("at x (mm)", "right"),
            Col("bearing slopes (rad)", wrap=True),
        ],
        rows,
        caption="Moments, torque and deflection",
    )
    if result.keys:
        doc.heading("3.3 Keys", 2)
        rows = []
        for name, k in result.keys.items():
            seats = next(kk.keyseats for kk in m.keys if kk.name == k.name)
            w = k.worst
            rows.append(
                [
                    name,
                    "/".join(seats),
                    f"{f_g(_mm(k.b))}×{f_g(_mm(k.h))}×{f_g(_mm(k.L))}",
                    k.governing_case,
                    f2(_n(w.torque)),
                    f"{f2(_mpa(w.shear))} / {f2(_mpa(k.shear_allow))}",
                    f"{f2(_mpa(w.crushing))} / {f2(_mpa(k.crush_allow))}",
                    f"{f2(_mpa(w.crushing_shaft))} / {f2(_mpa(w.crushing_hub))}",
                    f_fos(_n(k.fos_shear)),
                    f_fos(_n(k.fos_crushing)),
                    f_fos(_n(k.fos_din)),
                ]
            )
        doc.table(
            [
                Col("key"),
                Col("keyseats"),
                Col("b×h×L (mm)"),
                Col("case"),
                Col("T (N·m)", "right"),
                Col("τ / allow. (MPa)", "right"),
                Col("σc textbook / allow. (MPa)", "right"),
                Col("σc shaft / hub side (MPa)", "right"),
                Col("FOS τ", "right"),
                Col("FOS σc", "right"),
                Col("DIN 6892 C FOS", "right"),
            ],
            rows,
            caption="Keys, worst case: shear against 0.577·Sy; crushing on the shaft side F/(t1·l_b) and the "
            "hub side F/((h − t1)·l_b) on the bearing length l_b, each against the weaker part's Sy "
            "(FOS σc, the governing side); the textbook 4T/(d·h·L) beside them",
            size=6.2,
        )
    doc.heading("3.4 Static strength", 2)
    vm, _ = result.closed.max_von_mises
    gov = result.static_governing
    doc.para(
        f"Static FOS {f_fos(_n(result.static_fos))} (required {f_g(m.required_fos.static)}), the smallest of "
        f"the checks below: {gov.method}"
        + (f" at {gov.feature}" if gov.feature else "")
        + f", case '{gov.case}', x = {f_mm(_mm(gov.x))} mm. The gross section (Sy {f2(_mpa(m.material.Sy))} MPa "
        f"over the full tube's von Mises {f2(_mpa(vm))} MPa) is the paper's reading; the net section is the "
        "wall left under a keyseat (first yield: bending on the net section modulus and Bredt's torsion of the "
        "ligament and the key's hoop membrane f/(2t), combined by von Mises; limit load: plastic collapse of "
        "the net section); FE local: the FE peak with FKM's plastic support factor, bounded by the limit load; "
        "linearized ligament (with FE): the FE stress linearized through the wall under each keyseat (ASME "
        "VIII-2 Annex 5-A, lines along the floor and round its fillets), membrane against Sy and membrane + "
        "bending against 1.5·Sy (§5.2.2.4 with S = Sy/n); shakedown: the range of the linearized membrane + "
        "bending over the load cycle against 2·Sy (§5.5.6.1). No first-cycle yield check on elastic FE peaks: "
        "at a 0.2 mm fillet local yield is expected and says nothing on its own."
    )
    doc.table(
        [
            Col("check"),
            Col("where", wrap=True),
            Col("case"),
            Col("x (mm)", "right"),
            Col("σ (MPa)", "right"),
            Col("τ (MPa)", "right"),
            Col("FOS", "right"),
        ],
        [
            [
                c.method,
                (c.feature or "-") + (f", {c.line.line.where}" if c.line is not None else ""),
                c.case,
                f_mm(_mm(c.x)),
                f2(_mpa(c.sigma)),
                f2(_mpa(c.tau)),
                f_fos(_n(c.fos)),
            ]
            for c in result.static
        ],
        caption="Static checks (σ: bending or the FE peak, the linearized membrane + bending, the shakedown "
        "range; τ: torsion, the linearized membrane)",
        size=6.8,
        highlight=lambda i: FAIL_C if result.static[i].fos < m.required_fos.static else None,
    )
    f = result.fatigue
    doc.heading("3.5 Fatigue", 2)
    if f is None:
        doc.para("Fatigue stage not run.")
        return
    Sf, fy = _n(f.Sf), _n(f.fos_yield)
    doc.para(
        f"Fatigue FOS {f_fos(_n(f.fos))} ({f.settings.criterion}; {f.method}), governed by {f.governed_by} "
        f"at x = {f_mm(_mm(f.at_x))} mm under the cycle {' ↔ '.join(f.cycle)} (the worst of every case alone "
        f"and every pair of {', '.join(f.states)}); life {f_life(_n(f.life_cycles))} cycles; Se {f2(_mpa(f.Se))} MPa"
        + (f", fatigue strength at the design life {f2(_mpa(f.Sf))} MPa" if Sf is not None else "")
        + (f"; first-cycle yield FOS (Langer, for information: not a check) {f_fos(fy)}" if fy is not None else "")
        + "."
    )
    if f.local_strain is not None:
        _local_strain_text(doc, result)
    fe_f = f.fe
    if fe_f is not None:
        i = fe_f.imin
        at = "(" + ", ".join(f_mm(_mm(v)) for v in fe_f.coords[i]) + ")"
        doc.para(
            f"FE surface check: FOS {f_fos(_n(fe_f.min_fos))} at (x, y, z) = {at} mm ({fe_f.zone[i]}), "
            f"σ'a {f2(_mpa(fe_f.sigma_a[i]))} MPa, σ'm {f2(_mpa(fe_f.sigma_m[i]))} MPa, life "
            f"{f_life(_n(np.min(fe_f.life)))} cycles, over {f_int(int(fe_f.nodes.size))} surface nodes."
            + _support_text(fe_f, i)
        )
    secs = list(f.sections)
    gov_fos = min((s.fos for s in secs if math.isfinite(s.fos)), default=None)
    rows = [
        [
            f_mm(_mm(s.x)),
            s.feature + (f" ({s.where})" if s.where else ""),
            f_g(_n(s.Kt), 3),
            f_g(_n(s.Kts), 3),
            f_g(_n(s.q), 3),
            f_g(_n(s.qs), 3),
            f_g(_n(s.Kf), 3),
            f_g(_n(s.Kfs), 3),
            f2(_mpa(s.sigma_a)),
            f2(_mpa(s.sigma_m)),
            f_fos(_n(s.fos)),
            f_life(_n(s.life)),
            "local strain" if s.life_method == "local-strain" else "S-N",
        ]
        for s in secs
    ]
    doc.table(
        [
            Col("x (mm)", "right"),
            Col("feature", wrap=True),
            Col("Kt", "right"),
            Col("Kts", "right"),
            Col("q", "right"),
            Col("qs", "right"),
            Col("Kf", "right"),
            Col("Kfs", "right"),
            Col("σ'a (MPa)", "right"),
            Col("σ'm (MPa)", "right"),
            Col("FOS", "right"),
            Col("life (cycles)", "right"),
            Col("life by"),
        ],
        rows,
        caption="Closed-form fatigue check per section (von Mises amplitude and mean, Kf and Kfs applied; "
        "where the root yields, FOS and life by local strain); governing row shaded",
        size=6.6,
        highlight=lambda i: FAIL_C if secs[i].fos == gov_fos else None,
    )
    _din743(doc, result)


def _din743(doc: Doc, result: Result) -> None:
    """The DIN 743 table beside the Shigley one (when ``fatigue.standards`` lists din743)."""
    d = result.din743
    if d is None:
        return
    dj = din743_json(d, result.model)  # the numbers as results.json's din743 block gives them
    mat = dj["material"]
    doc.heading("DIN 743-1/-2/-3, beside Shigley" + (" (governs the verdict)" if d.governs else ""), 2)
    doc.para(
        f"S_D {f_fos(_n(d.S_D))}"
        + (f" at {d.governed_by}, x = {f_mm(_mm(d.at_x))} mm, cycle {' ↔ '.join(d.cycle)}" if d.S_D is not None else "")
        + f"; S_F {f_fos(_n(d.S_F))}"
        + (f" at {d.S_F_governed_by}, x = {f_mm(_mm(d.S_F_at_x))} mm, case '{d.S_F_case}'" if d.S_F is not None else "")
        + (" (over the valid rows)" if d.invalid else "")
        + f"; required {f_g(dj['required']['S_D'])} / {f_g(dj['required']['S_F'])}. Mean-stress case "
        f"{d.settings.case} (DIN 743-1 4.3), {mat['class']} steel σ_B {f2(mat['sigma_B_MPa'])} / σ_S "
        f"{f2(mat['sigma_S_MPa'])} MPa at d_B {f_g(mat['d_B_mm'])} mm, d_eff {f_g(dj['d_eff_mm'])} mm: K1 "
        f"{f_g(mat['K1_B'], 4)} / {f_g(mat['K1_S'], 4)} ({mat['K1_equations']}); outer surface Rz "
        f"{f_g(dj['roughness_Rz_um'])} µm; K_V {f_g(d.settings.K_V)}"
        + (", hard surface layer" if d.settings.hard_surface else "")
        + ". Source of the material data: "
        f"{mat['source']}.",
        size=7.2,
    )
    rows, secs = [], list(d.sections)
    shig = {(round(s.x, 9), s.side, s.feature): s.fos for s in (result.fatigue.sections if result.fatigue else [])}
    for s, j in zip(secs, dj["sections"]):
        n = s.notch
        notch = (
            f"α {f_g(n.alpha['b'], 3)}/n {f_g(n.n['b'], 3)}; {f_g(n.alpha['t'], 3)}/{f_g(n.n['t'], 3)}"
            if n.alpha is not None
            else f"β {f_g(n.beta['b'], 3)}; {f_g(n.beta['t'], 3)}"
        )
        rows.append(
            [
                f_mm(_mm(s.x)),
                s.feature + (f" ({s.where})" if s.where else ""),
                notch,
                f"{f_g(j['K2'], 3)}",
                f"{f_g(j['KF_sigma'], 3)}/{f_g(j['KF_tau'], 3)}",
                f"{f_g(j['K_sigma'], 3)}/{f_g(j['K_tau'], 3)}",
                f"{f2(j['sigma_WK_MPa'])}/{f2(j['tau_WK_MPa'])}",
                f"{f2(j['sigma_a_MPa'])}/{f2(j['tau_a_MPa'])}",
                f2(j["sigma_mv_MPa"]),
                f"{f2(j['sigma_ADK_MPa'])}/{f2(j['tau_ADK_MPa'])}",
                f_fos(_n(s.S_D)),
                f_fos(_n(s.S_F)),
                f_fos(_n(shig.get((round(s.x, 9), s.side, s.feature)))),
                "yes" if s.valid else "NO",
            ]
        )
    gov = [i for i, s in enumerate(secs) if s.valid and s.S_D == d.S_D]
    doc.table(
        [
            Col("x (mm)", "right"),
            Col("feature", wrap=True),
            Col("β_σ; β_τ or α/n"),
            Col("K2", "right"),
            Col("K_F σ/τ", "right"),
            Col("K_σ/K_τ", "right"),
            Col("σ_WK/τ_WK (MPa)", "right"),
            Col("σ_a/τ_a (MPa)", "right"),
            Col("σ_mv (MPa)", "right"),
            Col("σ_ADK/τ_ADK (MPa)", "right"),
            Col("S_D", "right"),
            Col("S_F", "right"),
            Col("Shigley FOS", "right"),
            Col("valid", "center"),
        ],
        rows,
        caption="DIN 743 per section, bending / torsion (nominal stresses of the full section; S_D DIN 743-1 "
        "eq. (2), S_F eq. (25)) beside the Shigley closed-form FOS of the same section; governing "
        "valid row shaded, rows where DIN 743 does not apply grey",
        size=5.8,
        highlight=lambda i: FAIL_C if i in gov[:1] else ("#DDDDDD" if not secs[i].valid else None),
    )
    if d.invalid:
        doc.para(
            "Where DIN 743 does not apply (the rows marked NO never govern S_D or S_F): "
            + " ".join(f"{n}." for n in d.notes),
            size=7.2,
            color="#8B2500",
        )
        net = [s for s in d.invalid if s.S_D_net is not None]
        if net:
            w = min(net, key=lambda s: s.S_D_net)
            doc.para(
                f"For orientation only, outside the standard: the same factors on the net section's nominal "
                f"stresses (as the Shigley thin-wall estimate reads its charts) give S_D {f_fos(_n(w.S_D_net))} "
                f"at {w.governed_by}, x = {f_mm(_mm(w.x))} mm, against {f_fos(_n(w.S_D))} on the full section.",
                size=7.2,
                color="0.3",
            )


def _local_strain_text(doc: Doc, result: Result) -> None:
    """Life past yield: how the local strain approach ran, on what data, and what it gives."""
    f = result.fatigue
    L = f.local_strain
    lj = local_strain_json(L)
    c = lj["cyclic"]
    rule = {
        "neuber": "Neuber's rule",
        "glinka": "Glinka's strain energy density rule",
        "extended-neuber": "FKM-nonlinear's extended Neuber rule",
    }[L.notch_rule]
    dp = {"swt": "Smith-Watson-Topper", "morrow": "Morrow"}[L.damage_parameter]
    doc.para(
        f"Life past yield (fatigue.life: {f.settings.life}). Where the elastic notch stress exceeds the cyclic "
        f"yield strength ({f2(c['cyclic_yield_MPa'])} MPa) or the stress-life life is below 1e4 cycles, the "
        f"life is found by the local strain approach: {rule} on the stable cyclic curve with Masing branches, "
        f"{dp} per closed loop. At {L.governed_by}, x = {f_mm(_mm(L.at_x))} mm ({L.method}), the elastic "
        f"notch stress cycles between {f2(lj['elastic_notch_min_MPa'])} and {f2(lj['elastic_notch_max_MPa'])} "
        f"MPa; the root yields and cycles between {f2(lj['sigma_min_MPa'])} and {f2(lj['sigma_max_MPa'])} MPa, "
        f"strain amplitude {f_g(lj['eps_a'], 3)}: life {f_life(_n(L.life))} cycles of {' ↔ '.join(L.cycle)}; "
        f"the load factor at which it lasts the design life is {f_fos(_n(L.fos))}. Cyclic constants: "
        f"K′ {f_g(c['K_prime_MPa'], 4)} MPa, n′ {f_g(c['n_prime'], 3)}, σ′f {f_g(c['sigma_f_MPa'], 4)} MPa, "
        f"b {f_g(c['b'], 4)} (with the Marin factors at 1e6 cycles), ε′f {f_g(c['eps_f'], 3)}, "
        f"c {f_g(c['c'], 3)}; source: {L.curve.source}."
    )


def _duty(doc: Doc, result: Result) -> None:
    d = result.duty
    if d is None:
        return
    dj = duty_json(d)  # the numbers as results.json's fatigue.duty gives them
    doc.heading("3.7 Duty cycle", 2)

    def life(v, unit):
        return "-" if v is None else ("infinite" if v == "infinite" else f"{f_g(v, 4)} {unit}")

    doc.para(
        f"Block '{d.duty.block}' ({d.duty.source}), repeated: damage per block {f_g(dj['damage_per_block'], 4)} "
        f"({dj['miner_rule']}); life {life(dj['life_blocks'], 'blocks')}, {life(dj['life_km'], 'km')}, "
        f"{life(dj['life_hours'], 'h')}; governed by {d.governed_by} at x = {f_mm(_mm(d.at_x))} mm "
        f"({d.method}; {d.locations} locations). Counting: {dj['counting']}."
    )
    total = sum(e["damage"] for e in dj["events"]) or 1.0
    doc.table(
        [
            Col("#", "right"),
            Col("event (case)"),
            Col("revolutions", "right"),
            Col("damage", "right"),
            Col("share (%)", "right"),
        ],
        [
            [str(i + 1), e["case"], f_g(e["revolutions"], 6), f_g(e["damage"], 4), f2(100 * e["damage"] / total)]
            for i, e in enumerate(dj["events"])
        ],
        caption="Events of the block and their damage",
    )


def _support_text(fe_f, i: int) -> str:
    """The FKM gradient support at the governing node, as results.json's fatigue.fe.support gives it."""
    if not fe_f.support:
        return ""
    sj = support_json(fe_f.support, i)
    parts = [
        f"{p} G {f_g(sj['G_per_mm'][p], 3)} mm⁻¹, n {f_g(sj['n'][p], 4)}"
        for p in ("bending", "torsion", "axial")
        if sj["n"][p] is not None
    ]
    return (
        (" Notch support from the stress gradient (FKM Guideline 6th ed. 4.3.1.3) there: " + "; ".join(parts) + ".")
        if parts
        else ""
    )


def _dynamics(doc: Doc, result: Result) -> None:
    d = result.dynamics
    if d is None:
        return
    dj = dynamics_json(d)  # the speeds in rpm (at 0.1 rpm) and the method, as results.json gives them
    doc.heading("3.6 Stiffness and critical speed", 2)
    rows = [
        ("first critical speed", f"{f_g(dj['first_critical_speed_rpm'], 6)} rpm ({dj['method']})"),
        ("Rayleigh estimate", f"{f_g(dj['rayleigh_critical_speed_rpm'], 6)} rpm"),
    ]
    if dj["max_operating_speed_rpm"] is not None:
        ok = d.critical_ok
        rows.append(
            (
                "max operating speed",
                f"{f_g(dj['max_operating_speed_rpm'], 6)} rpm, margin "
                f"{f_g(_n(d.margin), 3)} (required {f_g(d.margin_required)})"
                + ("" if ok is None else ("  pass" if ok else "  FAIL")),
            )
        )
    else:
        rows.append(("max operating speed", "not given: critical-speed margin not checked"))
    ms, mcase, msup = d.max_slope
    rows.append(
        (
            "max bearing slope",
            f"{f_g(_n(ms), 4)} rad at {msup}, case '{mcase}'; limit "
            f"{f_g(d.slope_limit)} rad ({d.slope_limit_source})" + ("  pass" if d.slope_ok else "  EXCEEDED"),
        )
    )
    if d.masses:
        rows.append(
            ("mounted masses", ", ".join(f"{name} {f_g(kg)} kg at {f_mm(_mm(x))} mm" for name, x, kg in d.masses))
        )
    doc.kv(rows, size=7.5, key_w=1.45)


def _fe_section(doc: Doc, result: Result) -> None:
    doc.heading("5  FE cross-check")
    if not plots.fe_ran(result):
        doc.para(
            f"{_fe_note(result)}. Run `shaftfem check` without --no-fe for the 3D model, its keyseat peaks and "
            "the cross-check of FE surface stresses against the closed form.",
            size=8.5,
            weight="bold",
            color="0.3",
        )
        return
    m = _mesh(result)
    doc.kv(
        [
            (
                "mesh",
                ", ".join(
                    f"{k} {f_int(v) if _is_int(v) else f_g(v, 3)}"
                    for k, v in m.items()
                    if not isinstance(v, (dict, list, tuple))
                ),
            )
        ],
        size=7.5,
        key_w=0.8,
    )
    cases = [(cname, _fe_case(result, cname)) for cname in result.model.cases]
    cases = [(cname, c) for cname, c in cases if c is not None]
    rows = []
    for cname, c in cases:
        for p in c.cross_check:
            rows.append(
                [
                    cname,
                    f_mm(_mm(p.x)),
                    f2(_mpa(p.fe_von_mises)),
                    f2(_mpa(p.closed_form_von_mises)),
                    f"{100 * p.rel_error:+.2f} %" if p.rel_error is not None else "-",
                ]
            )
    doc.table(
        [
            Col("case"),
            Col("x (mm)", "right"),
            Col("FE surface max (MPa)", "right"),
            Col("closed form σvM (MPa)", "right"),
            Col("rel. error", "right"),
        ],
        rows,
        caption="FE surface maximum on the ring at x against the closed-form von Mises stress (plain sections)",
    )
    rows = []
    for cname, c in cases:
        for kname, ft in c.features.items():
            rows.append(
                [
                    cname,
                    kname,
                    f2(_mpa(ft.max_von_mises)),
                    f2(_mpa(ft.nominal_von_mises)),
                    f_g(_n(ft.k_fe), 3),
                    f_g(_n(ft.kt_reference), 3),
                    f"{f_g(_n(ft.kt_fe), 3)} / {f_g(_n(ft.kt), 3)}",
                    f"{f_g(_n(ft.kts_fe), 3)} / {f_g(_n(ft.kts), 3)}",
                ]
            )
    if rows:
        doc.table(
            [
                Col("case"),
                Col("keyseat"),
                Col("FE peak σvM (MPa)", "right"),
                Col("nominal σvM (MPa)", "right"),
                Col("k_FE = peak / nominal", "right"),
                Col("von Mises factor of the charts", "right"),
                Col("Kt: FE / chart", "right"),
                Col("Kts: FE / chart", "right"),
            ],
            rows,
            size=6.4,
            caption="FE peak stress near each keyseat against the closed form of the full section there: "
            "k_FE (von Mises) against the von Mises factor the charts' Kt, Kts imply for the section's "
            "σ and τ; Kt, Kts from the FE in Peterson's definitions (max principal stress under the "
            "case's bending alone, resp. torque alone, over the nominal) against the charts",
        )
    rows = [
        [cname, f2(_mpa(c.max_von_mises)), ", ".join(f_mm(_mm(v)) for v in c.max_von_mises_at)] for cname, c in cases
    ]
    doc.table(
        [Col("case"), Col("FE max σvM (MPa)", "right"), Col("at (x, y, z) mm")],
        rows,
        caption="FE maximum von Mises stress per case",
    )
    _convergence_table(doc, result)


def _convergence_table(doc: Doc, result: Result) -> None:
    """The converged check's levels and each keyseat's peak per level, extrapolated with its band."""
    c = result.convergence
    if c is None:
        return
    lv = c.levels
    doc.kv(
        [
            (
                "levels",
                "; ".join(
                    f"{k + 1}: fillet h/r {f_g(v.fillet_h_over_r, 3)}, {f_int(v.elements)} tets, "
                    f"{f_int(v.dofs)} DOFs, {f_g(v.seconds, 3)} s"
                    for k, v in enumerate(lv)
                ),
            )
        ],
        size=7.0,
        key_w=0.8,
    )
    rows = []
    for ks, per in c.peaks.items():
        for case, r in per.items():
            rows.append(
                [
                    ks,
                    case,
                    " / ".join(f2(_mpa(v)) for v in r.values),
                    f2(_mpa(r.estimate)),
                    f"± {f2(_mpa(r.error))} ({100 * r.rel_error:.1f} %)",
                    f"{f_g(r.order, 3)}{'' if r.observed else ' (assumed)'}",
                    r.trend,
                ]
            )
    if c.fatigue_fos is not None:
        r = c.fatigue_fos
        rows.append(
            [
                "FE fatigue FOS",
                "governing node",
                " / ".join(f_g(v, 4) for v in r.values),
                f_g(r.estimate, 4),
                f"± {f_g(r.error, 3)} ({100 * r.rel_error:.1f} %)",
                f"{f_g(r.order, 3)}{'' if r.observed else ' (assumed)'}",
                r.trend,
            ]
        )
    doc.table(
        [
            Col("keyseat"),
            Col("case"),
            Col("peak σvM per level (MPa)", "right"),
            Col("estimate (MPa)", "right"),
            Col("error band", "right"),
            Col("order", "right"),
            Col("trend"),
        ],
        rows,
        size=6.4,
        caption=f"Mesh convergence: fillet sizes divided by {f_g(c.ratio, 3)} per level, all else kept; "
        "Richardson estimate with Roache's GCI band (Fs 1.25 with an observed order; else the "
        "finest level with Fs 3 on the half-range of the levels)",
    )


def _is_int(v) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, (bool, np.bool_))


def _criterion_formula(name: str) -> str:
    return {
        "goodman": r"$\dfrac{1}{n} = \dfrac{\sigma'_a}{S_e} + \dfrac{\sigma'_m}{S_{ut}}$",
        "soderberg": r"$\dfrac{1}{n} = \dfrac{\sigma'_a}{S_e} + \dfrac{\sigma'_m}{S_y}$",
        "gerber": r"$\dfrac{n\,\sigma'_a}{S_e} + \left(\dfrac{n\,\sigma'_m}{S_{ut}}\right)^2 = 1$",
        "asme-elliptic": r"$\left(\dfrac{n\,\sigma'_a}{S_e}\right)^2 + \left(\dfrac{n\,\sigma'_m}{S_y}\right)^2 = 1$",
    }.get(name, name)


def _method(doc: Doc, result: Result) -> None:
    doc.heading("6  Method notes")
    doc.heading("Beam statics and section stresses", 2)
    doc.para(
        "Loads and bearing reactions act at their x (as hand calculations do); bearings are radial supports "
        "without moment restraint; shear, moment (both planes) and torque come from equilibrium of the "
        "free body; deflection by integration of M/EI. Section stresses of the full (hollow) section:"
    )
    doc.math(
        [
            (
                r"$\sigma_b = \dfrac{32\,M\,D_o}{\pi\,(D_o^4 - D_i^4)}$",
                "bending, M = |M| resultant of both planes (Shigley 9th ed. §3-10, hollow section)",
            ),
            (r"$\tau = \dfrac{16\,T\,D_o}{\pi\,(D_o^4 - D_i^4)}$", "torsion (Shigley 9th ed. §3-12, hollow section)"),
            (
                r"$\sigma_{mnst} = \dfrac{16\,D_o\,(M + \sqrt{M^2 + T^2})}{\pi\,(D_o^4 - D_i^4)}$",
                "maximum-normal-stress equivalent: what the paper calls its 'bending stress' "
                "(Kumar, Mathur, Natu 2020)",
            ),
            (
                r"$\sigma_{vM} = \sqrt{\sigma_b^2 + 3\,\tau^2}$",
                "von Mises (distortion energy, Shigley 9th ed. §5-5); static FOS = Sy / σvM",
            ),
        ]
    )
    doc.heading("Keys", 2)
    doc.math(
        [
            (r"$\tau = \dfrac{2\,T}{d\,b\,L} \leq 0.577\,S_y$", "shear of the key (Shigley 9th ed. §7-7)"),
            (
                r"$\sigma_c = \dfrac{4\,T}{d\,h\,L} \leq S_y$",
                "textbook crushing on half the key height (Shigley 9th ed. "
                "§7-7; the paper's 1.5·Sy allowable is listed for reference)",
            ),
            (
                r"$\sigma_{c,hub} = \dfrac{2\,T}{d\,n\,(h - t_1)\,l_b} \leq \min(S_{y,key}, S_{y,hub})$",
                "crushing on the part of the key in the hub (t1 in the shaft; "
                "l_b = l − b form A, l form B, l − b/2 form C); "
                "the shaft side likewise with t1; n = 1, or 2·0.75 for two keys (DIN 6892)",
            ),
        ]
    )
    doc.para(
        "DIN 6892 method C (surface pressure against 0.9·Re of the weakest part, load-bearing length l − b) "
        "is given as a second opinion.",
        size=7.5,
    )
    f = result.fatigue
    if f is not None:
        doc.heading("Fatigue", 2)
        mar = fatigue_json(f, result.model)["marin"]  # the Marin factors as results.json gives them
        doc.para(
            f"Marin factors (Shigley 9th ed. eq. 6-18), at the governing section, surface '{mar.get('surface')}', "
            f"reliability {f_g(mar.get('reliability'), 6)}; applied to {mar.get('applied_to', '-')}:"
        )
        doc.table(
            [
                Col(c, "right")
                for c in (
                    "ka surface",
                    "kb size",
                    "kc load",
                    "kd temperature",
                    "ke reliability",
                    "kf misc.",
                    "S'e (MPa)",
                    "Se (MPa)",
                )
            ],
            [
                [
                    f_g(mar.get("ka")),
                    f_g(mar.get("kb")),
                    f_g(mar.get("kc")),
                    f_g(mar.get("kd")),
                    f_g(mar.get("ke")),
                    f_g(mar.get("kf")),
                    f2(mar.get("Se_prime_MPa")),
                    f2(mar.get("Se_MPa")),
                ]
            ],
            caption="Marin factors used: Se = ka·kb·kc·kd·ke·kf·S'e",
        )
        sn = curve_json(f.curve)
        if sn.get("kind") == "shigley":
            doc.math(
                [
                    (
                        r"$S_f = a\,N^{\,b}$,  $10^3 \leq N \leq 10^6$",
                        f"S-N line: a = {f_g(sn.get('a_MPa'))} MPa, b = {f_g(sn.get('b'))}, f = {f_g(sn.get('f'))}; "
                        f"{sn.get('source', '')}",
                    )
                ]
            )
        else:
            doc.para(f"S-N curve: {sn.get('kind', '-')} '{sn.get('name', '')}', {sn.get('source', '')}", size=7.5)
        st = f.settings
        doc.math(
            [
                (
                    _criterion_formula(st.criterion),
                    f"{st.criterion} criterion with von Mises amplitude σ'a and "
                    "mean σ'm (Shigley 9th ed. eqs. 6-45 to 6-48)",
                ),
                (
                    r"$K_f = 1 + q\,(K_t - 1)$,  $q = \dfrac{1}{1 + \sqrt{a}/\sqrt{r}}$",
                    "fatigue notch factor with Neuber's notch sensitivity (Shigley 9th ed. §6-10)",
                ),
            ]
        )
        doc.para(
            "Load cycle: "
            + (" → ".join(f.cycle))
            + ". "
            + (
                "The shaft rotates under loads fixed in space: bending is fully reversed once per revolution while "
                "torque and axial force follow the cycle of load states."
                if st.rotating
                else "Loads are fixed to the shaft: every stress follows the cycle of load states."
            ),
            size=7.5,
        )
        note = sn.get("end_rule")
        note = (note or "the equivalent fully reversed amplitude is below the endurance limit").rstrip(".") + "."
        doc.para(
            "What 'infinite life' means here: "
            + note
            + " It is the end of the stress-life curve, not a computed number of cycles.",
            size=7.5,
        )
    if result.din743 is not None:
        _din743_method(doc, result)
    if plots.fe_ran(result):
        doc.heading("3D finite elements", 2)
        m = _mesh(result)
        doc.para(
            f"Tetrahedra of order {m.get('order', 2)}, {f_int(m.get('elements'))} elements, "
            f"{f_int(m.get('nodes'))} nodes, {f_int(m.get('dofs'))} DOFs"
            + (f", mesh preset '{m['preset']}'" if m.get("preset") else "")
            + (f", solver {m['solver']}" if m.get("solver") else "")
            + ". Stresses are nodal values on the outer "
            "surface; the cross-check compares the FE surface maximum around a plain section with the closed "
            "form.",
            size=7.5,
        )
    _stage_times(doc, result)


def _din743_method(doc: Doc, result: Result) -> None:
    d = result.din743
    doc.heading("DIN 743", 2)
    doc.para(
        "DIN 743-1/-2:2012-12 with DIN 743-3 material data (strength.din743; equation numbers as two public "
        "implementations cite them, the formulas checked against DIN 743 Beiblatt 1 examples 5.2 and 5.3 and "
        "four course exam solutions). Nominal stresses of the full (hollow) section at x, the worst cycle over "
        "every state and pair of states as in the Shigley check, S_F over every state; compressive means get "
        f"no credit. Mean-stress case {d.settings.case}.",
        size=7.5,
    )
    case = (
        r"$\sigma_{ADK} = \dfrac{\sigma_{WK}}{1 + \psi_{\sigma K}\,\sigma_{mv}/\sigma_a}$ or "
        r"$\dfrac{\sigma_{FK}}{1 + \sigma_{mv}/\sigma_a}$"
        if d.settings.case == 2
        else r"$\sigma_{ADK} = \sigma_{WK} - \psi_{\sigma K}\,\sigma_{mv}$ or $\sigma_{FK} - \sigma_{mv}$"
    )
    doc.math(
        [
            (
                r"$K_\sigma = \left(\dfrac{\beta_\sigma}{K_2(d)} + \dfrac{1}{K_{F\sigma}} - 1\right)\dfrac{1}{K_V}$",
                "total influence factor, DIN 743-1 eqs. (8), (9); "
                "β from DIN 743-2 Table 1 (keyways, press fits; K_F = 1) "
                "or α/n (shoulders, eqs. (4), (5), (9)), K2 eqs. (15), (16), K_F eqs. (18), (19)",
            ),
            (
                r"$\sigma_{WK} = \dfrac{\sigma_W(d_B)\,K_1(d_{eff})}{K_\sigma}$,  "
                r"$\psi_{\sigma K} = \dfrac{\sigma_{WK}}{2K_1(d_{eff})\,\sigma_B(d_B) - \sigma_{WK}}$",
                "component fatigue limit and mean-stress sensitivity, DIN 743-1 eqs. (5) to (7), (20) to (22); "
                "σ_W = 0.5, 0.4, 0.3 σ_B for bending, tension, torsion (DIN 743-3 eqs. (1) to (3))",
            ),
            (
                case,
                f"permissible amplitude, case {d.settings.case} (DIN 743-1 eqs. "
                + ("(15) to (19))" if d.settings.case == 2 else "(10) to (14))")
                + "; σ_mv = √((σ_zdm + σ_bm)² + 3τ_tm²), eq. (23)",
            ),
            (
                r"$S_D = \left[\left(\dfrac{\sigma_{zda}}{\sigma_{zdADK}} + "
                r"\dfrac{\sigma_{ba}}{\sigma_{bADK}}\right)^2 + "
                r"\left(\dfrac{\tau_{ta}}{\tau_{tADK}}\right)^2\right]^{-1/2}$",
                "fatigue safety, DIN 743-1 eq. (2); S_F likewise with the maxima and σ_FK = K1·K_2F·γ_F·σ_S(d_B) "
                "(eqs. (25), (31), (32); K_2F Table 3, γ_F Table 2)",
            ),
        ]
    )
    doc.para(
        "Validity: DIN 743-2's keyway and press-fit factors come from tests of solid shafts with keyed or "
        "press-fitted hubs transmitting torque, its shoulder formula from solid shafts. shaftfem marks a row not "
        "valid where a keyseat's ligament to the bore is thinner than its depth, a tube's wall under a shoulder "
        "thinner than the step, a press fit sits on a tube with d_i/d > 0.5, a shoulder lies outside eq. (9)'s "
        "range (r/t < 0.03, d/D > 0.98, α > 6), more than two keyways share a section, or d, d_eff exceed "
        "500 mm. Such a row never governs; the Shigley check there (its FE check where the 3D stage ran) is "
        "what to rely on" + (", and a check of the verdict since DIN 743 governs it." if d.governs else "."),
        size=7.5,
    )


STAGE_NAMES = {
    "statics": "beam statics",
    "closed_form": "closed-form stresses",
    "keys": "key checks",
    "dynamics": "critical speed and slopes",
    "fe_total": "3D FE, all (every level when converged)",
    "fe_geometry": "  geometry (OCC)",
    "fe_mesh": "  mesh (gmsh, P2)",
    "fe_assembly": "  assembly (stiffness, loads)",
    "fe_factor": "  factorisation",
    "fe_solve": "  solves (every unit load)",
    "fe_stress": "  stress recovery",
    "fe_postprocess": "FE peaks and cross-check",
    "fatigue": "fatigue (every section and surface node)",
    "duty": "duty block (rainflow, Miner)",
    "static": "static checks",
    "din743": "DIN 743 (every section)",
}


def _stage_times(doc: Doc, result: Result) -> None:
    """The stage times of this check (timings_s in results.json), seconds of wall time."""
    t = result.timings or {}
    rows = [[STAGE_NAMES.get(k, k), f"{v:.2f}"] for k, v in t.items() if isinstance(v, (int, float))]
    if rows:
        doc.heading("Stage times", 2)
        doc.table(
            [Col("stage"), Col("wall time (s)", "right")],
            rows,
            size=7.0,
            caption="Wall time of each stage of this check (timings_s in results.json); the report and "
            "its files come after",
        )


def _warnings(doc: Doc, result: Result, extra: list) -> None:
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
    for n in _mesh(result).get("warnings") or []:
        items.append(f"mesh: {n}")
    d = result.dynamics
    if d is not None:
        ms, mcase, msup = d.max_slope
        if not d.slope_ok:
            items.append(
                f"bearing slope {f_g(_n(ms), 4)} rad at {msup} (case '{mcase}') exceeds the "
                f"{f_g(d.slope_limit)} rad limit ({d.slope_limit_source})"
            )
        if d.critical_ok is False:
            items.append(f"critical-speed margin {f_g(_n(d.margin), 3)} below the required {f_g(d.margin_required)}")
        for n in d.notes or []:
            items.append(f"dynamics: {n}")
    if plots.fe_ran(result) and result.convergence is None:
        items.append(
            "no mesh-convergence study in these results: FE peaks at notches carry the mesh preset's "
            "stated tolerance only (--mesh converged extrapolates them with an error bar)"
        )
    else:
        items.append(
            f"{_fe_note(result)}: keyseat and shoulder peaks rely on chart Kt values; where a note above says "
            "a chart does not apply, run the FE check"
        )
    if f is not None and f.assumed:
        items.append(f.assumed)
    notes = list(result.model.notes or [])
    doc.bullets(items or ["none"], color="#8B2500" if items else "black")
    if notes:
        doc.heading("Input notes", 2)
        doc.bullets(notes)


def _figures(result: Result, surf) -> list[FigItem]:
    slugs = case_slugs(result.model.cases)  # the file-name part of each case's figures
    items = [FigItem("shaft", SHAFT_CAPTION, _shaft_h(result), lambda fig: plots.fig_shaft(result, fig))]
    fe = plots.fe_ran(result)
    for cname in result.model.cases:
        items.append(
            FigItem(
                f"diagrams_{slugs[cname]}",
                f"Shear force, bending moment (both planes and resultant), "
                f"torque and deflection, case '{cname}'; dashed lines: critical sections.",
                6.2,
                lambda fig, c=cname: plots.fig_diagrams(result, c, fig),
            )
        )
        items.append(
            FigItem(
                f"stress_{slugs[cname]}",
                f"Closed-form stresses along the shaft, case '{cname}'"
                + ("; markers: FE surface maxima." if fe else f" ({_fe_note(result)})."),
                3.3,
                lambda fig, c=cname: plots.fig_stress(result, c, fig),
            )
        )
    fe_case = _peak_case(result)
    if fe_case is not None and surf is None:
        items.append(
            FigItem(
                "fe_surface",
                "FE von Mises contour: the FE field has no surface to draw.",
                0.9,
                lambda fig: plots.fig_fe_3d(result, None, fe_case, fig),
            )
        )
    elif fe_case is not None:
        items.append(
            FigItem(
                f"fe_surface_{slugs[fe_case]}",
                f"FE von Mises stress on the shaft surface, case '{fe_case}' (the case of the largest FE stress).",
                5.2,
                lambda fig: plots.fig_fe_3d(result, surf, fe_case, fig),
            )
        )
        nk = len(result.model.shaft.keyseats)
        if nk:
            items.append(
                FigItem(
                    f"fe_keyseats_{slugs[fe_case]}",
                    f"FE von Mises around each keyseat, unrolled, case '{fe_case}'.",
                    plots.unrolled_height(nk),
                    lambda fig: plots.fig_fe_unrolled(result, surf, fe_case, None, fig),
                )
            )
        if nk and plots.FOS_FIELD in surf.data and result.fatigue is not None and result.fatigue.fe is not None:
            items.append(
                FigItem(
                    "fe_fatigue_keyseats",
                    "FE fatigue safety factor on the surface around each keyseat, "
                    "unrolled (the fatigue stage's node field).",
                    plots.unrolled_height(nk),
                    lambda fig: plots.fig_fe_unrolled(result, surf, fe_case, None, fig, quantity="fatigue_fos"),
                )
            )
    else:
        items.append(
            FigItem(
                "fe_surface",
                f"FE von Mises contour: {_fe_note(result)}.",
                0.9,
                lambda fig: plots.fig_fe_3d(result, surf, next(iter(result.model.cases)), fig),
            )
        )
    if plots.linearized_governing(result) is not None:
        items.append(
            FigItem(
                "linearized",
                "Stress linearization through the ligament (ASME VIII-2 Annex 5-A): the "
                "governing stress classification line on the keyseat's section, and the FE stress "
                "through the wall along it, total, membrane and membrane + bending (the 'linearized "
                "ligament' check's line, case and shaft angle).",
                3.0,
                lambda fig: plots.fig_linearized(result, fig),
            )
        )
    if result.convergence is not None:
        items.append(
            FigItem(
                "convergence",
                "Mesh convergence (--mesh converged): each keyseat's FE peak in its "
                "largest case and the FE fatigue FOS per level of fillet refinement; at zero size the "
                "Richardson estimate with its error band (mesh.convergence in results.json).",
                3.2,
                lambda fig: plots.fig_convergence(result, fig),
            )
        )
    if result.duty is not None:
        items.append(
            FigItem(
                "duty",
                "Duty block: each event's share of the damage per block, and the cycles counted "
                "per block at the governing location.",
                3.4,
                lambda fig: plots.fig_duty(result, fig),
            )
        )
    if result.fatigue is not None:
        items.append(
            FigItem(
                "haigh",
                "Haigh diagram: the chosen criterion, the others faint, and the worst point of every feature.",
                4.4,
                lambda fig: plots.fig_haigh(result, fig),
            )
        )
        items.append(
            FigItem(
                "sn",
                "Stress-life curve with the endurance limit, the design life and the life point.",
                3.6,
                lambda fig: plots.fig_sn(result, fig),
            )
        )
        if result.fatigue.local_strain is not None:
            items.append(
                FigItem(
                    "local_strain",
                    "Life past yield (local strain): the stabilised loop at the location "
                    "of the shortest life on the stable cyclic curve, the elastic notch stress it "
                    "replaces, the loop's point on the life curve"
                    + (
                        ", and the duty block's local path (HCM)"
                        if result.duty is not None and result.duty.local_path is not None
                        else ""
                    )
                    + ".",
                    3.5,
                    lambda fig: plots.fig_local_strain(result, fig),
                )
            )
    return items


def _peak_case(result: Result):
    """The case of the largest FE von Mises stress (the first of equals), None without FE."""
    best, val = None, -1.0
    for cname in result.model.cases:
        c = _fe_case(result, cname)
        if c is not None and c.max_von_mises / 1e6 > val:
            best, val = cname, c.max_von_mises / 1e6
    return best


def _shaft_h(result: Result) -> float:
    L, D = plots.shaft_extent(result)
    u = max(D, L / 26.0)
    return min(4.2, max(2.4, plots.WIDTH * 7.2 * u / (L + 2 * u)))


SLUG_MAX = 40  # characters of a case name in a figure's file name (file systems allow 255 bytes)


def case_slugs(names) -> dict:
    """The file-name part of each case's figures: its name with every character but letters and
    digits made "-", unless that is empty, longer than SLUG_MAX or the same as another case's
    ("a/b" and "a b"): then cut and followed by 8 hex digits of the name's SHA-1, so that every
    case has figures of its own.

    >>> case_slugs(["top-speed", "a/b", "a b", "", "x" * 50])["top-speed"]
    'top-speed'
    >>> len(set(case_slugs(["a/b", "a b", ""]).values()))
    3
    """
    import hashlib

    names = [str(n) for n in names]
    base = {n: "".join(ch if ch.isalnum() else "-" for ch in n).strip("-") for n in names}
    count: dict = {}
    for b in base.values():
        count[b] = count.get(b, 0) + 1
    out = {}
    for n, b in base.items():
        if not b or len(b) > SLUG_MAX or count[b] > 1:
            b = (b[:SLUG_MAX] + "-" if b else "") + hashlib.sha1(n.encode("utf-8", "surrogatepass")).hexdigest()[:8]
        out[n] = b
    return out


def build_pages(
    result: Result,
    surf=None,
    date: str | None = None,
    figures: list | None = None,
    notes: list | None = None,
    embed: bool = False,
) -> list[Figure]:
    """All report pages of ``result`` as Figures (not yet saved). ``surf``: the FE surface
    (``figures.surface_of(result)``), for the contours; ``figures``: the figure items (default
    built here); ``notes``: report-stage warnings. With ``embed`` the figure items are left out
    and their places kept (``pages.placements``: see :func:`write_report`)."""
    date = date or _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
    doc = Doc(_header(result))
    _summary(doc, result, date)
    _inputs(doc, result)
    _results(doc, result)
    _dynamics(doc, result)
    _duty(doc, result)
    items = figures if figures is not None else _figures(result, surf)
    doc.figure_pages([it for it in items if not (doc.shaft_done and it.stem == "shaft")], embed=embed)
    _fe_section(doc, result)
    _method(doc, result)
    _warnings(doc, result, notes or [])
    doc.decorate(date)
    return _Pages(doc.pages, doc.placements)


class _Pages(list):
    """The report's pages, and where the figures drawn elsewhere go (layout.Placement)."""

    def __init__(self, pages, placements):
        super().__init__(pages)
        self.placements = list(placements)


def _draw_figures(folder: Path, items: list[FigItem], png: bool = False) -> list[Path]:
    """Every figure to ``folder`` as .pdf (vector) and, with ``png``, .png (300 dpi)."""
    paths = []
    with plots.style():
        for it in items:
            fig = Figure(figsize=(it.width, it.height), layout="constrained")
            it.draw(fig)
            paths += plots.save(fig, folder, it.stem, png=png)
    return paths


def draw_figures(result: Result, folder: Path, png: bool = False, select=None) -> list[Path]:
    """Draw into ``folder`` the report figures of ``result`` (those whose stem ``select(stem)``
    accepts, all by default) as :func:`write_report` draws them; their paths. What
    :class:`~shaftfem.reporting.early.EarlyFigures` runs in its child."""
    with plots.style():
        surf = plots.surface_of(result) if plots.fe_ran(result) else None
        return _draw_figures(folder, [it for it in _figures(result, surf) if select is None or select(it.stem)], png)


def _run_jobs(jobs) -> None:
    checkpoint("report:jobs")  # tests: the report's worker child (and this process) hold here
    for job in jobs:
        job()


# seconds to draw and save a figure (the FE contours' rasterised meshes dominate), the text
# pages and a VTU: measured on the CVT axle at the default mesh
DRAW_S = {"fe_": 1.5, "other": 0.35, "text": 3.5, "side job": 2.0}


def _share(items: list[FigItem], side_jobs: int, local_jobs: int = 0) -> tuple[list, list]:
    """(the worker's figures, this process's): longest first to the less loaded side, the worker
    starting with its side jobs, this process with the text pages and its local jobs."""
    load = {"worker": DRAW_S["side job"] * side_jobs, "here": DRAW_S["text"] + DRAW_S["side job"] * local_jobs}
    share = {"worker": [], "here": []}
    cost = lambda it: DRAW_S["fe_"] if it.stem.startswith("fe_") else DRAW_S["other"]  # noqa: E731
    for it in sorted(items, key=cost, reverse=True):
        side = min(load, key=load.get)
        share[side].append(it)
        load[side] += cost(it)
    return share["worker"], share["here"]


def _merge_figures(text_pdf: Path, placements, folder: Path, path: Path, meta: dict) -> None:
    """report.pdf: the text pages with every figure's own PDF placed at its place as a form
    XObject (pypdf). The figure's content stream is copied as it is, still compressed: pypdf's
    ``merge_transformed_page`` parses and rewrites both content streams to rename clashing
    resources, 0.6 s for the CVT axle's 13 figures."""
    from pypdf import PdfReader, PdfWriter
    from pypdf.generic import ArrayObject, DictionaryObject, FloatObject, NameObject

    writer = PdfWriter(clone_from=PdfReader(text_pdf))
    ops: dict[int, list[bytes]] = {}  # page -> its figures' drawing operators
    for k, pl in enumerate(placements):
        fig = PdfReader(folder / f"{pl.stem}.pdf").pages[0]
        form = fig["/Contents"].get_object().clone(writer)
        form.update(
            {
                NameObject("/Type"): NameObject("/XObject"),
                NameObject("/Subtype"): NameObject("/Form"),
                NameObject("/BBox"): ArrayObject(FloatObject(v) for v in fig.mediabox),
                NameObject("/Resources"): fig["/Resources"].get_object().clone(writer),
            }
        )
        if pl.page not in ops:  # matplotlib's pages share one resource dictionary: this page's own
            page = writer.pages[pl.page]
            res = DictionaryObject(page["/Resources"].get_object())
            res[NameObject("/XObject")] = DictionaryObject(res.get("/XObject", DictionaryObject()).get_object())
            page[NameObject("/Resources")] = res
            ops[pl.page] = []
        name = f"/ShaftfemFigure{k}"
        writer.pages[pl.page]["/Resources"]["/XObject"][NameObject(name)] = form.indirect_reference
        ops[pl.page].append(f"q 1 0 0 1 {72 * pl.x:.4f} {72 * pl.y:.4f} cm {name} Do Q\n".encode())
    for i, extra in ops.items():
        cs = writer.pages[i]["/Contents"].get_object()
        cs.set_data(b"q\n" + cs.get_data() + b"\nQ\n" + b"".join(extra))  # the page's own state closed first
    writer.add_metadata({f"/{k}": v for k, v in meta.items()})
    with open(path, "wb") as fh:
        checkpoint("report:writing")  # tests: killed with the report's file open and empty
        writer.write(fh)


def write_report(
    result: Result,
    out_dir,
    *,
    plot_files: bool = True,
    png: bool = False,
    date: str | None = None,
    side_jobs=(),
    local_jobs=(),
    early=None,
) -> Path:
    """Write ``out_dir``/report.pdf of ``result`` and, with ``plot_files``, every figure to
    ``out_dir``/plots/ as .pdf (and .png at 300 dpi with ``png``). The FE contours are drawn
    from the result's FE field (no file is read). Returns the report's path (also kept in
    ``result.files``).

    Every figure is drawn once, to its own PDF (plots/, or a temporary folder without
    ``plot_files``), and merged into the report's page at its place: part of the figures and
    ``side_jobs`` (callables writing other files) in a forked worker, the rest here beside the
    text pages and ``local_jobs`` (callables that must run in this process), shared by their
    drawing time (see :func:`_share`). If the worker fails or stalls (reporting.background) its
    share runs here, so its errors surface. ``early``: the figures already drawn (or being
    drawn) from this result by :class:`~shaftfem.reporting.early.EarlyFigures`, taken instead
    of drawn again."""
    import tempfile

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    surf, notes = None, []
    if plots.fe_ran(result):
        surf = plots.surface_of(result)
        if surf is None:
            notes.append("the FE field carries no mesh cells: FE contours left out")
    hd = _header(result)
    tmp = tempfile.TemporaryDirectory(prefix="shaftfem-report-")
    folder = out / "plots" if plot_files else Path(tmp.name) / "plots"
    with tmp, plots.style():
        items = _figures(result, surf)
        taken = [
            it.stem for it in items if early is not None and early.png == (png and plot_files) and early.covers(it.stem)
        ]
        mine = [it for it in items if it.stem not in taken]
        theirs, ours = _share(mine, len(side_jobs), len(local_jobs)) if forking() else ([], mine)
        # without a child (a failed fork) finish() draws its share here too
        worker = Background(_run_jobs, [*side_jobs, partial(_draw_figures, folder, theirs, png and plot_files)])
        _run_jobs(local_jobs)
        _draw_figures(folder, ours, png and plot_files)
        pages = build_pages(result, surf, date, items, notes, embed=True)
        text_pdf = Path(tmp.name) / "text.pdf"
        with PdfPages(text_pdf) as pdf:
            for p in pages:
                pdf.savefig(p, dpi=plots.RASTER_DPI)
        worker.finish()
        if early is not None:
            early.collect(folder, taken)
        path = out / "report.pdf"
        meta = {
            "Title": f"Shaft report: {hd.title}",
            "Author": "shaftfem",
            "Subject": f"input {hd.input_file}",
            "Creator": f"shaftfem {hd.version}",
            **({"ShaftfemRun": hd.run_id} if hd.run_id else {}),
        }
        _merge_figures(text_pdf, pages.placements, folder, path, meta)
    result.files["report"] = path
    return path
