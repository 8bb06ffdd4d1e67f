"""Chapter 3, results (3.1 to 3.5): bearing reactions, critical sections, moments and slopes, keys,
static strength and fatigue."""

from __future__ import annotations

import shaftfem.reporting.figures as plots
from shaftfem.output.fmt import f2, f_fos, f_g, f_mm, mm, mpa, shown
from shaftfem.output.results import Result
from shaftfem.reporting.chapters.common import case_extremes
from shaftfem.reporting.chapters.fatigue import fatigue_section
from shaftfem.reporting.layout import FAIL_C, Col, Doc


def results_chapter(doc: Doc, result: Result) -> None:
    """Chapter 3: every stage's results, 3.1 to 3.5 (3.6 and 3.7 follow from their own modules)."""
    doc.heading("3  Results")
    reactions_and_sections(doc, result)
    keys_section(doc, result)
    static_section(doc, result)
    fatigue_section(doc, result)


def reactions_and_sections(doc: Doc, result: Result) -> None:
    """3.1 bearing reactions, 3.2 the critical sections, moments, torque, deflection and bearing slopes."""
    m = result.model
    doc.heading("3.1 Bearing reactions", 2)
    sups = [s.name for s in m.supports]
    rows = []
    for cname in m.cases:
        react = result.statics.cases[cname].reactions  # support -> (Fx, Fy, Fz), N
        row = [cname]
        for s in sups:
            row += [f2(shown(react[s][1])), f2(shown(react[s][2]))]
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
            f_mm(mm(k.x)),
            f2(shown(k.M)),
            f2(shown(abs(k.T))),
            f2(mpa(k.sigma_b)),
            f2(mpa(k.tau)),
            f2(mpa(k.sigma_mnst)),
            f2(mpa(k.sigma_vm)),
        ]
        if fe:
            c = plots.fe_case(result, cname)
            r.append(f2(None if c is None else mpa(c.max_von_mises)))
        rows.append(r)
    doc.table(
        cols,
        rows,
        caption="Section of the largest closed-form von Mises stress per case (σmnst: the "
        "paper's maximum-normal-stress equivalent)",
    )
    rows = []
    for cname in m.cases:
        Mmax, xM, Tmax, dmax, xd = case_extremes(result, cname)
        slopes = result.statics.cases[cname].bearing_slopes(m.supports)
        rows.append(
            [
                cname,
                f2(shown(Mmax)),
                f_mm(mm(xM)),
                f2(shown(Tmax)),
                f_mm(mm(dmax), 3),
                f_mm(mm(xd)),
                ", ".join(f"{s} {f_g(shown(v), 3)}" for s, v in slopes.items()),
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


def keys_section(doc: Doc, result: Result) -> None:
    """3.3 the keys, worst case of each group (when the shaft has keys)."""
    m = result.model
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
                    f"{f_g(mm(k.b))}×{f_g(mm(k.h))}×{f_g(mm(k.L))}",
                    k.governing_case,
                    f2(shown(w.torque)),
                    f"{f2(mpa(w.shear))} / {f2(mpa(k.shear_allow))}",
                    f"{f2(mpa(w.crushing))} / {f2(mpa(k.crush_allow))}",
                    f"{f2(mpa(w.crushing_shaft))} / {f2(mpa(w.crushing_hub))}",
                    f_fos(shown(k.fos_shear)),
                    f_fos(shown(k.fos_crushing)),
                    f_fos(shown(k.fos_din)),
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


def static_section(doc: Doc, result: Result) -> None:
    """3.4 the static checks, the smallest governing."""
    m = result.model
    doc.heading("3.4 Static strength", 2)
    vm, _ = result.closed.max_von_mises
    gov = result.static_governing
    doc.para(
        f"Static FOS {f_fos(shown(result.static_fos))} (required {f_g(m.required_fos.static)}), the smallest of "
        f"the checks below: {gov.method}"
        + (f" at {gov.feature}" if gov.feature else "")
        + f", case '{gov.case}', x = {f_mm(mm(gov.x))} mm. The gross section (Sy {f2(mpa(m.material.Sy))} MPa "
        f"over the full tube's von Mises {f2(mpa(vm))} MPa) is the paper's reading; the net section is the "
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
                f_mm(mm(c.x)),
                f2(mpa(c.sigma)),
                f2(mpa(c.tau)),
                f_fos(shown(c.fos)),
            ]
            for c in result.static
        ],
        caption="Static checks (σ: bending or the FE peak, the linearized membrane + bending, the shakedown "
        "range; τ: torsion, the linearized membrane)",
        size=6.8,
        highlight=lambda i: FAIL_C if result.static[i].fos < m.required_fos.static else None,
    )
