"""Chapter 5, the FE cross-check: the mesh, FE against closed form on plain sections, the keyseat
peaks against the charts, the maxima per case and a converged check's levels."""

from __future__ import annotations

import numpy as np

import shaftfem.reporting.figures as plots
from shaftfem.output.fmt import f2, f_g, f_int, f_mm, mm, mpa, shown
from shaftfem.output.results import Result
from shaftfem.reporting.chapters.common import mesh_of
from shaftfem.reporting.layout import Col, Doc


def fe_chapter(doc: Doc, result: Result) -> None:
    """Chapter 5: the mesh, FE against the closed form on plain sections, the keyseat peaks against
    the charts, the maxima per case, and a converged check's levels."""
    doc.heading("5  FE cross-check")
    if not plots.fe_ran(result):
        doc.para(
            f"{plots.fe_absent_text(result)}. Run `shaftfem check` without --no-fe for the 3D model, its keyseat "
            "peaks and "
            "the cross-check of FE surface stresses against the closed form.",
            size=8.5,
            weight="bold",
            color="0.3",
        )
        return
    m = mesh_of(result)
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
    cases = [(cname, plots.fe_case(result, cname)) for cname in result.model.cases]
    cases = [(cname, c) for cname, c in cases if c is not None]
    rows = []
    for cname, c in cases:
        for p in c.cross_check:
            rows.append(
                [
                    cname,
                    f_mm(mm(p.x)),
                    f2(mpa(p.fe_von_mises)),
                    f2(mpa(p.closed_form_von_mises)),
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
                    f2(mpa(ft.max_von_mises)),
                    f2(mpa(ft.nominal_von_mises)),
                    f_g(shown(ft.k_fe), 3),
                    f_g(shown(ft.kt_reference), 3),
                    f"{f_g(shown(ft.kt_fe), 3)} / {f_g(shown(ft.kt), 3)}",
                    f"{f_g(shown(ft.kts_fe), 3)} / {f_g(shown(ft.kts), 3)}",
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
    rows = [[cname, f2(mpa(c.max_von_mises)), ", ".join(f_mm(mm(v)) for v in c.max_von_mises_at)] for cname, c in cases]
    doc.table(
        [Col("case"), Col("FE max σvM (MPa)", "right"), Col("at (x, y, z) mm")],
        rows,
        caption="FE maximum von Mises stress per case",
    )
    _convergence_table(doc, result)


def _submodel_rows(result: Result) -> list[tuple[str, str]]:
    """Each feature submodel's extent, zone and cuts, and the worst cut check (mesh.submodels)."""
    info = result.fe_field.info if result.fe_field is not None else {}
    rows = []
    for sub in info.get("submodels") or []:
        w = sub["window"]
        rows.append(
            (
                "submodel",
                f"{w.name}: shaft {w.x0 * 1e3:.4g}-{w.x1 * 1e3:.4g} mm, stresses used over "
                f"{w.zone[0] * 1e3:.4g}-{w.zone[1] * 1e3:.4g} mm, cuts at "
                + (", ".join(f"{x * 1e3:.4g}" for x in w.cuts) or "none")
                + " mm",
            )
        )
    checks = [c for c in info.get("cut_checks") or [] if c.error_of_nominal is not None]
    if checks:
        c = max(checks, key=lambda c: abs(c.error_of_nominal))
        rows.append(
            (
                "cut check",
                f"global FE against the closed form at the cuts: worst {c.error_of_nominal:+.2%} of the "
                f"window's stress ({c.x * 1e3:.4g} mm, {c.case}: {c.fe_von_mises / 1e6:.3g} against "
                f"{c.closed_form_von_mises / 1e6:.3g} MPa)",
            )
        )
    return rows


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
        ]
        + _submodel_rows(result),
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
                    " / ".join(f2(mpa(v)) for v in r.values),
                    f2(mpa(r.estimate)),
                    f"± {f2(mpa(r.error))} ({100 * r.rel_error:.1f} %)",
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
