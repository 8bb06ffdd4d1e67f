"""DIN 743 beside Shigley: its results table (chapter 3) and its method note (chapter 6)."""

from __future__ import annotations

from shaftfem.output.fmt import f2, f_fos, f_g, f_mm, mm, shown
from shaftfem.output.results import Result, din743_json
from shaftfem.reporting.layout import FAIL_C, Col, Doc


def din743_table(doc: Doc, result: Result) -> None:
    """The DIN 743 table beside the Shigley one (when ``fatigue.standards`` lists din743)."""
    d = result.din743
    if d is None:
        return
    dj = din743_json(d, result.model)  # the numbers as results.json's din743 block gives them
    mat = dj["material"]
    doc.heading("DIN 743-1/-2/-3, beside Shigley" + (" (governs the verdict)" if d.governs else ""), 2)
    doc.para(
        f"S_D {f_fos(shown(d.S_D))}"
        + (f" at {d.governed_by}, x = {f_mm(mm(d.at_x))} mm, cycle {' ↔ '.join(d.cycle)}" if d.S_D is not None else "")
        + f"; S_F {f_fos(shown(d.S_F))}"
        + (f" at {d.S_F_governed_by}, x = {f_mm(mm(d.S_F_at_x))} mm, case '{d.S_F_case}'" if d.S_F is not None else "")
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
                f_mm(mm(s.x)),
                s.feature + (f" ({s.where})" if s.where else ""),
                notch,
                f"{f_g(j['K2'], 3)}",
                f"{f_g(j['KF_sigma'], 3)}/{f_g(j['KF_tau'], 3)}",
                f"{f_g(j['K_sigma'], 3)}/{f_g(j['K_tau'], 3)}",
                f"{f2(j['sigma_WK_MPa'])}/{f2(j['tau_WK_MPa'])}",
                f"{f2(j['sigma_a_MPa'])}/{f2(j['tau_a_MPa'])}",
                f2(j["sigma_mv_MPa"]),
                f"{f2(j['sigma_ADK_MPa'])}/{f2(j['tau_ADK_MPa'])}",
                f_fos(shown(s.S_D)),
                f_fos(shown(s.S_F)),
                f_fos(shown(shig.get((round(s.x, 9), s.side, s.feature)))),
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
                f"stresses (as the Shigley thin-wall estimate reads its charts) give S_D {f_fos(shown(w.S_D_net))} "
                f"at {w.governed_by}, x = {f_mm(mm(w.x))} mm, against {f_fos(shown(w.S_D))} on the full section.",
                size=7.2,
                color="0.3",
            )


def din743_method(doc: Doc, result: Result) -> None:
    """Chapter 6's DIN 743 note: the standard's equations, the mean-stress case and where shaftfem
    marks it not valid."""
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
