"""`shaftfem compare` outputs: the text table, compare.json, compare.pdf and the charts."""

from __future__ import annotations

import json
import re
import textwrap

from matplotlib.backends.backend_pdf import PdfPages

import shaftfem.reporting.figures as plots
from shaftfem._version import __version__
from shaftfem.io.atomic import OutputSet
from shaftfem.output.fmt import f2, f_fos, f_life
from shaftfem.reporting.layout import MARGIN, PAGE_H, PAGE_W, Col, Doc, FigItem, Header

# ---------------------------------------------------------------- outputs

ROWS = [  # (label, key, formatter name)
    ("static FOS", "static_fos", "fos"),
    ("fatigue FOS", "fatigue_fos", "fos"),
    ("fatigue life (cycles)", "life_cycles", "life"),
    ("life found by", "life_method", "str"),
    ("key FOS (weakest key)", "key_fos", "fos"),
    ("shaft mass (kg)", "mass_kg", "kg"),
    ("max deflection (mm)", "max_deflection_mm", "mm3"),
    ("max von Mises, closed form (MPa)", "max_von_mises_MPa", "mpa"),
    ("governing check", "governing_check", "str"),
    ("fatigue governed by", "fatigue_governed_by", "str"),
    ("verdict", "verdict", "verdict"),
]


def _f(kind: str, v) -> str:
    if v is None:
        return "-"
    if kind == "fos":
        return f_fos(v)
    if kind == "life":
        return f_life(v)
    if kind == "blocks":  # a duty life: small numbers keep three significant digits
        return f_life(v) if isinstance(v, str) or v >= 1000 else f"{v:.3g}"
    if kind == "kg":
        return f"{v:.3f}"
    if kind == "mm3":
        return f"{v:.3f}"
    if kind == "mpa":
        return f2(v)
    if kind == "verdict":
        return str(v).upper()
    return str(v)


def table_rows(cmp: dict) -> list[list[str]]:
    ds = cmp["designs"]
    rows = [[lab] + [_f(kind, d.get(key)) for d in ds] for lab, key, kind in ROWS]
    if any(d.get("fe_max_von_mises_MPa") is not None for d in ds):
        rows.insert(7, ["max von Mises, 3D FE (MPa)"] + [_f("mpa", d.get("fe_max_von_mises_MPa")) for d in ds])
    if all(d.get("duty") for d in ds):  # every design has a duty block: its life in blocks and km
        blocks = {d["duty"]["block"] for d in ds}
        unit = blocks.pop() if len(blocks) == 1 else "blocks"
        rows.insert(3, [f"duty life ({unit}s)"] + [_f("blocks", d["duty"]["life_blocks"]) for d in ds])
        if all(d["duty"]["life_km"] is not None for d in ds):
            rows.insert(4, ["duty life (km)"] + [_f("blocks", d["duty"]["life_km"]) for d in ds])
    if any(d.get("din743") for d in ds):  # DIN 743 beside Shigley: S_D and S_F (valid rows), what governs
        din = [d.get("din743") or {} for d in ds]
        rows[2:2] = [
            ["DIN 743 S_D"] + [_f("fos", x.get("S_D")) for x in din],
            ["DIN 743 S_F"] + [_f("fos", x.get("S_F")) for x in din],
            ["DIN 743 not valid at"] + [_features(x.get("not_valid")) if x else "-" for x in din],
        ]
    if any(d.get("remedies_status") == "computed" for d in ds):  # what passes every check (studies.remedy)
        rows.append(["remedy, every check"] + [_remedy(d) for d in ds])
    if any(d.get("paper") for d in ds):
        rows.append(["paper: static FOS"] + [_f("fos", (d.get("paper") or {}).get("static_fos")) for d in ds])
        rows.append(["paper: fatigue FOS (ANSYS)"] + [_f("fos", (d.get("paper") or {}).get("fatigue_fos")) for d in ds])
    return rows


def _remedy(d: dict) -> str:
    """The all-checks remedy in a cell: its change without the parentheses, and the mass change."""
    if d.get("remedies_status") == "not needed":
        return "none needed"
    r = d.get("remedy")
    if r is None:
        return "-" if d.get("remedies_status") != "computed" else "none found"
    short = re.sub(r"\s*\([^()]*\)", "", r["change"])
    return f"{short} ({r['mass_change_kg']:+.3f} kg)"


def _features(names) -> str:
    """'4 keyseats', '1 shoulder, 2 press fits' or 'none': how many features of each kind."""
    kinds: dict = {}
    for n in names or []:
        k = "press fit" if n.startswith("press fit") else n.split()[0]
        kinds[k] = kinds.get(k, 0) + 1
    return ", ".join(f"{v} {k}{'s' if v > 1 else ''}" for k, v in kinds.items()) or "none"


def text_table(cmp: dict, color: bool = False) -> str:
    ds = cmp["designs"]
    L = [
        f"shaftfem compare: {len(ds)} designs ("
        + ("closed form + 3D FE" if cmp["fe"] else "closed form only, 3D FE not run")
        + ")",
        "",
    ]
    wl = max(len(d["label"]) for d in ds)
    for i, d in enumerate(ds, 1):
        L.append(f"  {i}  {d['label']:{wl}s}  {d['file']}")
    L.append("")
    rows = table_rows(cmp)
    w0 = max(len(r[0]) for r in rows)
    wc = [max(len(str(i + 1)), *(len(r[i + 1]) for r in rows)) for i in range(len(ds))]
    L.append("  " + " " * w0 + "".join(f"  {str(i + 1):>{w}s}" for i, w in enumerate(wc)))
    for r in rows:
        cells = []
        for c, w in zip(r[1:], wc):
            s = f"{c:>{w}s}"
            if color and r[0] == "verdict":
                s = f"\033[{'32' if c == 'PASS' else '31'}m{s}\033[0m"
            cells.append("  " + s)
        L.append(f"  {r[0]:{w0}s}" + "".join(cells))
    req = ds[0]["required"]
    L.append(f"  (required: static {req.get('static')}, fatigue {req.get('fatigue')}, key {req.get('key')})")
    ans = cmp.get("answer") or {}
    for k in ("text",):
        if ans.get(k):
            L += ["", *_wrap(ans[k])]
    if ans.get("paper"):
        L += ["", *_wrap(ans["paper"]["text"])]
    return "\n".join(L)


def _wrap(s: str, width: int = 100) -> list[str]:
    return textwrap.wrap(s, width)


COMPARE_FILES = ("compare.pdf", "compare.png", "compare_moments.png")  # beside compare.json (io.atomic's legacy)


def write_outputs(cmp: dict, outputs: OutputSet) -> dict:
    """compare.pdf (table, answer, chart, moment diagrams), compare.png and compare_moments.png
    staged in ``outputs`` and published with compare.json, the set's record (it lists them and
    the run's id under ``run``), last (io.atomic). Returns the comparison as compare.json holds it."""
    final = {"json": "compare.json", "pdf": "compare.pdf", "png": "compare.png", "moments_png": "compare_moments.png"}
    files = {k: outputs.path(v) for k, v in final.items() if k != "json"}
    cmp = dict(cmp, files={k: str(outputs.final(v)) for k, v in final.items()})
    with plots.style():
        bars = plots.fig_compare_bars(cmp)
        bars.savefig(files["png"], dpi=300)
        mom = plots.fig_compare_moments(cmp)
        mom.savefig(files["moments_png"], dpi=300)
        doc = Doc(Header("design comparison", verdict="-", version=_version()))
        doc.new_page()
        doc.heading("Design comparison")
        doc.para(
            "Each design was run through the same pipeline as `shaftfem check` ("
            + ("closed form + 3D FE" if cmp["fe"] else "closed form only; 3D FE not run, add --fe for it")
            + ")."
        )
        doc.table(
            [Col("#", "right"), Col("design", wrap=True), Col("input file", wrap=True), Col("sha256")],
            [[str(i + 1), d["label"], d["file"], (d.get("sha256") or "-")[:12]] for i, d in enumerate(cmp["designs"])],
            caption="Designs",
        )
        nd = len(cmp["designs"])
        doc.table(
            [Col("quantity")] + [Col(str(i + 1), "right") for i in range(nd)],
            table_rows(cmp),
            caption="Side by side (required FOS: "
            + ", ".join(f"{k} {v}" for k, v in cmp["designs"][0]["required"].items())
            + ")",
            size=7.5,
        )
        ans = cmp.get("answer") or {}
        if ans.get("text"):
            doc.heading("Answer", 2)
            doc.para(ans["text"])
        if ans.get("paper"):
            doc.heading("Against the paper", 2)
            doc.para(ans["paper"]["text"])
            doc.para(f"Reference: {ans['paper']['reference']}.", size=7, color="0.35")
        doc.figure_pages(
            [
                FigItem(
                    "bars",
                    "Safety factors against the required ones, life, mass and deflection.",
                    4.2,
                    lambda fig: plots.fig_compare_bars(cmp, fig),
                ),
                FigItem(
                    "moments",
                    "Resultant bending moment along the shaft, every design and case.",
                    3.6,
                    lambda fig: plots.fig_compare_moments(cmp, fig),
                ),
            ]
        )
        for i, p in enumerate(doc.pages, 1):
            p.text(
                1 - MARGIN / PAGE_W,
                0.42 / PAGE_H,
                f"page {i} of {len(doc.pages)}",
                fontsize=7,
                color="0.35",
                ha="right",
                va="top",
            )
            p.text(MARGIN / PAGE_W, 0.42 / PAGE_H, f"shaftfem {_version()} compare", fontsize=7, color="0.35", va="top")
        with PdfPages(
            files["pdf"],
            metadata={"Title": "shaftfem design comparison", "Creator": "shaftfem", "Subject": f"run {outputs.run_id}"},
        ) as pdf:
            for p in doc.pages:
                pdf.savefig(p)
    cmp["run"] = {"id": outputs.run_id, "files": outputs.manifest()}
    outputs.commit(json.dumps(cmp, indent=1) + "\n")
    return cmp


def _version() -> str:
    return __version__
