"""Chapter 6, method notes: the formulas and sources of every stage, and the stage times."""

from __future__ import annotations

import shaftfem.reporting.figures as plots
from shaftfem.output.fmt import f2, f_g, f_int
from shaftfem.output.results import Result, curve_json, fatigue_json
from shaftfem.reporting.chapters.common import mesh_of
from shaftfem.reporting.chapters.din743 import din743_method
from shaftfem.reporting.layout import Col, Doc


def _criterion_formula(name: str) -> str:
    return {
        "goodman": r"$\dfrac{1}{n} = \dfrac{\sigma'_a}{S_e} + \dfrac{\sigma'_m}{S_{ut}}$",
        "soderberg": r"$\dfrac{1}{n} = \dfrac{\sigma'_a}{S_e} + \dfrac{\sigma'_m}{S_y}$",
        "gerber": r"$\dfrac{n\,\sigma'_a}{S_e} + \left(\dfrac{n\,\sigma'_m}{S_{ut}}\right)^2 = 1$",
        "asme-elliptic": r"$\left(\dfrac{n\,\sigma'_a}{S_e}\right)^2 + \left(\dfrac{n\,\sigma'_m}{S_y}\right)^2 = 1$",
    }.get(name, name)


def method_chapter(doc: Doc, result: Result) -> None:
    """Chapter 6: the formulas and sources of the beam statics, section stresses, keys, fatigue, DIN
    743 and the FE model, and the stage times."""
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
        din743_method(doc, result)
    if plots.fe_ran(result):
        doc.heading("3D finite elements", 2)
        m = mesh_of(result)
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
