"""Section 3.5, fatigue: the closed-form check per section, the FE surface check, life past yield
(local strain) and DIN 743 beside Shigley."""

from __future__ import annotations

import math

import numpy as np

from shaftfem.output.fmt import f2, f_fos, f_g, f_int, f_life, f_mm, mm, mpa, shown
from shaftfem.output.results import Result, local_strain_json, support_json
from shaftfem.reporting.chapters.din743 import din743_table
from shaftfem.reporting.layout import FAIL_C, Col, Doc


def fatigue_section(doc: Doc, result: Result) -> None:
    """3.5: the governing result, the FE surface check, every section's row, then DIN 743."""
    f = result.fatigue
    doc.heading("3.5 Fatigue", 2)
    if f is None:
        doc.para("Fatigue stage not run.")
        return
    Sf, fy = shown(f.Sf), shown(f.fos_yield)
    doc.para(
        f"Fatigue FOS {f_fos(shown(f.fos))} ({f.settings.criterion}; {f.method}), governed by {f.governed_by} "
        f"at x = {f_mm(mm(f.at_x))} mm under the cycle {' ↔ '.join(f.cycle)} (the worst of every case alone "
        f"and every pair of {', '.join(f.states)}); life {f_life(shown(f.life_cycles))} cycles; Se {f2(mpa(f.Se))} MPa"
        + (f", fatigue strength at the design life {f2(mpa(f.Sf))} MPa" if Sf is not None else "")
        + (f"; first-cycle yield FOS (Langer, for information: not a check) {f_fos(fy)}" if fy is not None else "")
        + "."
    )
    if f.local_strain is not None:
        local_strain_text(doc, result)
    fe_f = f.fe
    if fe_f is not None:
        i = fe_f.imin
        at = "(" + ", ".join(f_mm(mm(v)) for v in fe_f.coords[i]) + ")"
        doc.para(
            f"FE surface check: FOS {f_fos(shown(fe_f.min_fos))} at (x, y, z) = {at} mm ({fe_f.zone[i]}), "
            f"σ'a {f2(mpa(fe_f.sigma_a[i]))} MPa, σ'm {f2(mpa(fe_f.sigma_m[i]))} MPa, life "
            f"{f_life(shown(np.min(fe_f.life)))} cycles, over {f_int(int(fe_f.nodes.size))} surface nodes."
            + support_text(fe_f, i)
        )
    secs = list(f.sections)
    gov_fos = min((s.fos for s in secs if math.isfinite(s.fos)), default=None)
    rows = [
        [
            f_mm(mm(s.x)),
            s.feature + (f" ({s.where})" if s.where else ""),
            f_g(shown(s.Kt), 3),
            f_g(shown(s.Kts), 3),
            f_g(shown(s.q), 3),
            f_g(shown(s.qs), 3),
            f_g(shown(s.Kf), 3),
            f_g(shown(s.Kfs), 3),
            f2(mpa(s.sigma_a)),
            f2(mpa(s.sigma_m)),
            f_fos(shown(s.fos)),
            f_life(shown(s.life)),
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
    din743_table(doc, result)


def local_strain_text(doc: Doc, result: Result) -> None:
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
        f"{dp} per closed loop. At {L.governed_by}, x = {f_mm(mm(L.at_x))} mm ({L.method}), the elastic "
        f"notch stress cycles between {f2(lj['elastic_notch_min_MPa'])} and {f2(lj['elastic_notch_max_MPa'])} "
        f"MPa; the root yields and cycles between {f2(lj['sigma_min_MPa'])} and {f2(lj['sigma_max_MPa'])} MPa, "
        f"strain amplitude {f_g(lj['eps_a'], 3)}: life {f_life(shown(L.life))} cycles of {' ↔ '.join(L.cycle)}; "
        f"the load factor at which it lasts the design life is {f_fos(shown(L.fos))}. Cyclic constants: "
        f"K′ {f_g(c['K_prime_MPa'], 4)} MPa, n′ {f_g(c['n_prime'], 3)}, σ′f {f_g(c['sigma_f_MPa'], 4)} MPa, "
        f"b {f_g(c['b'], 4)} (with the Marin factors at 1e6 cycles), ε′f {f_g(c['eps_f'], 3)}, "
        f"c {f_g(c['c'], 3)}; source: {L.curve.source}."
    )


def support_text(fe_f, i: int) -> str:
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
