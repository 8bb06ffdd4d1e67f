"""Chapter 2, inputs: geometry, material, loads, fatigue settings and requirements."""

from __future__ import annotations

import math

from shaftfem.output.fmt import f2, f_g, f_life, f_mm, mm, mpa, shown
from shaftfem.output.results import Result, curve_json
from shaftfem.reporting.layout import Col, Doc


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


def inputs_chapter(doc: Doc, result: Result) -> None:
    """Chapter 2: segments, keyseats, bearings, the material and its sources, the finishes, every
    case's loads, the fatigue settings and the required FOS."""
    m = result.model
    sh, mat = m.shaft, m.material
    doc.new_page()
    doc.heading("2  Inputs")
    doc.heading("2.1 Geometry", 2)
    mass = sh.volume() * mat.density
    doc.para(
        f"Shaft '{sh.name}', overall length {f_mm(mm(sh.length))} mm, mass {f_g(shown(mass), 4)} kg "
        f"(density {f_g(shown(mat.density))} kg/m³). x runs along the axis from the left end, y up."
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
                f_mm(mm(s.x0)),
                f_mm(mm(s.length)),
                f_mm(mm(s.od), 2),
                f_mm(mm(s.id), 2),
                f_mm(mm(s.fillet), 2),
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
                    f_mm(mm(k.x)),
                    f_mm(mm(k.length)),
                    f_mm(mm(k.width), 2),
                    f_mm(mm(k.depth), 2),
                    f_mm(shown(math.degrees(k.angle)), 0),
                    k.profile,
                    f_mm(mm(k.fillet), 2),
                ]
                for k in sh.keyseats
            ],
            caption="Keyseats",
        )
    doc.table(
        [Col("support"), Col("x (mm)", "right"), Col("seat width (mm)", "right"), Col("axial location")],
        [[s.name, f_mm(mm(s.x)), f_mm(mm(s.width)), "yes" if s.axial else "no"] for s in m.supports],
        caption="Bearings (radial supports, no moment restraint)",
    )
    doc.heading("2.2 Material", 2)
    src = mat.sources or {}
    doc.table(
        [Col("property"), Col("value", "right"), Col("source", wrap=True)],
        [
            ["Sut, ultimate tensile strength", f"{f2(mpa(mat.Sut))} MPa", src.get("Sut", "-")],
            ["Sy, yield strength", f"{f2(mpa(mat.Sy))} MPa", src.get("Sy", "-")],
            ["E, Young's modulus", f"{f_g(mpa(mat.E), 6)} MPa", src.get("E", "-")],
            ["ν, Poisson's ratio", f_g(mat.nu), src.get("nu", "-")],
            ["density", f"{f_g(shown(mat.density))} kg/m³", src.get("density", "-")],
            [
                "strength basis",
                mat.basis,
                "specified minimum Sut {}, Sy {} MPa ({})".format(
                    f2(mpa(mat.minimum[0])), f2(mpa(mat.minimum[1])), mat.minimum_source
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
                    f_mm(mm(ld.x)),
                    f_mm(mm(ld.width)),
                    f2(shown(ld.Fy)),
                    f2(shown(ld.Fz)),
                    f2(shown(ld.Fx)),
                    f2(shown(ld.torque)),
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
            ("design life", f"{f_life(shown(st.design_life))} cycles"),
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
