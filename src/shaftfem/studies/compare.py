"""Side-by-side comparison of designs (`shaftfem compare A.yaml B.yaml ...`).

Each design runs through the same pipeline as `shaftfem check`; this module gathers the
numbers of each design's result and compares them (the table, compare.json, compare.pdf and
the chart are :mod:`shaftfem.reporting.compare`'s).

Which design is safer is decided on the governing check: the smallest ratio of safety
factor to its required value over all checks (static, fatigue, keys). "By how much" is the
ratio of the two designs' governing safety factors (and of their fatigue safety factors,
the paper's yardstick).

Designs that are the paper's shafts (named "... (paper shaft N)", as the shipped load cases
are) carry the paper's printed values, so the comparison says where shaftfem's answer
differs from Kumar, Mathur & Natu (2020): see ``PAPER``.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

import shaftfem.assess.pipeline as pipeline
import shaftfem.studies.remedy as remedy
from shaftfem.output.fmt import f_fos
from shaftfem.output.remedies import remedies_json
from shaftfem.output.results import MPA, Result, decimals, file_sha256, significant, whole_cycles

SCHEMA = "shaftfem-compare/1"

# The paper's printed results (shared/paper/DIGEST.md, rows "static FOS" and "ANSYS fatigue
# FOS / life" of shafts 1-3). The paper gives no static FOS for shaft 3 (it was sized for the
# same 48 MPa as shaft 1). Its "life" of 1e6 is the end of ANSYS's default S-N table.
PAPER = {
    1: {"shaft": "manual-gearbox rear axle", "static_fos": 6.2, "fatigue_fos": 2.42, "life_cycles": 1.0e6},
    2: {"shaft": "CVT jackshaft", "static_fos": 8.2, "fatigue_fos": 1.89, "life_cycles": 1.0e6},
    3: {"shaft": "CVT rear axle", "fatigue_fos": 1.27, "life_cycles": 1.0e6},
}
PAPER_REF = (
    "H. Kumar, K. Mathur, A. Natu, 'Analytical and computational modelling of go-kart powertrains', "
    "IJMPERD 10(3), 2020, pp. 15343-15370"
)


def paper_values(name: str) -> dict | None:
    """The paper's values for a design named "... (paper shaft N)" (the shipped paper load cases).
    Variants that only start from a paper shaft ("(paper shaft 2), vehicle-derived loads") carry
    other loads, so the paper's results do not apply to them."""
    m = re.search(r"\(paper shaft\s*(\d)\)\s*$", name or "", re.I)
    if not m or int(m.group(1)) not in PAPER:
        return None
    return {"shaft_number": int(m.group(1)), **PAPER[int(m.group(1))]}


def _num(v):
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) else None


# The record's numbers are those of the design's results.json (schema shaftfem-results/1, file
# units), rounded as that file rounds them (output.results): 6 significant digits, the fatigue block's
# lives to whole cycles and its positions and strengths to 3 decimals; inf as 'infinite'.


def summarize(result: Result, source: str) -> dict:
    """The comparison record of one design, from its :class:`~shaftfem.output.results.Result`."""
    m, a = result.model, result
    chk = {c.name: {"fos": significant(c.fos), "required": c.required} for c in a.checks}
    keys = [c.fos for c in a.checks if c.name.startswith("key ")]
    key_req = next((c.required for c in a.checks if c.name.startswith("key ")), None)
    f = a.fatigue
    st = f.settings if f is not None else None
    defl = {
        c: significant(float(np.max(np.hypot(cs.deflection_y, cs.deflection_z))) * 1e3)
        for c, cs in ((c, a.statics.cases[c]) for c in m.cases)
    }
    dmax_case = max(defl, key=lambda c: defl[c] or 0.0)
    ratios = {
        k: (v["fos"] / v["required"] if _num(v["fos"]) is not None and v["required"] else float("inf"))
        for k, v in chk.items()
    }
    gov = min(ratios, key=ratios.get)
    fe_cases = [a.fe_cases[c] for c in m.cases if a.fe_cases and c in a.fe_cases]
    src = Path(a.source or m.source)
    vm = a.closed.max_von_mises[0]
    return {
        "label": m.name,
        "file": source,
        "sha256": file_sha256(src) if src.is_file() else None,
        "verdict": a.verdict,
        "static_fos": chk["static"]["fos"],
        "fatigue_fos": (chk.get("fatigue") or {}).get("fos", None if f is None else significant(f.fos)),
        "din743": din743_summary(a),
        "key_fos": significant(min(keys)) if keys else None,
        "life_cycles": None if f is None else whole_cycles(f.life_cycles),
        "life_method": None if f is None else f.life_method,
        "design_life": None if st is None else st.design_life,
        "fatigue_governed_by": None if f is None else f.governed_by,
        "fatigue_at_mm": None if f is None else decimals(f.at_x * 1e3, 3),
        "fatigue_method": None if f is None else f.method,
        "duty": None
        if a.duty is None
        else {
            "block": a.duty.duty.block,
            "damage_per_block": significant(a.duty.damage_per_block),
            "life_blocks": "infinite" if a.duty.life_blocks == float("inf") else significant(a.duty.life_blocks),
            "life_km": None
            if a.duty.life_km is None
            else ("infinite" if a.duty.life_km == float("inf") else significant(a.duty.life_km)),
            "governed_by": a.duty.governed_by,
            "life_method": a.duty.life_method,
        },
        "mass_kg": significant(m.shaft.volume() * m.material.density),
        "max_deflection_mm": defl[dmax_case],
        "max_deflection_case": dmax_case,
        "max_von_mises_MPa": significant(vm / MPA),
        "fe_max_von_mises_MPa": max(
            (v for v in (c.max_von_mises / MPA for c in fe_cases) if _num(v) is not None), default=None
        ),
        "governing_check": gov,
        "governing_fos": chk[gov]["fos"],
        "governing_ratio": ratios[gov],
        "governing_required": chk[gov]["required"],
        "required": {"static": chk["static"]["required"], "fatigue": m.required_fos.fatigue, "key": key_req},
        "fe": bool(fe_cases),
        "rotating": None if st is None else st.rotating,
        "sn_kind": None if f is None else ("shigley" if f.curve.kind == "shigley" else "table"),
        "Se_MPa": None if f is None else decimals(f.Se / MPA, 3),
        "paper": paper_values(m.name),
        **remedy_summary(result),
        "moment_diagrams": {
            c: {"x_mm": [significant(v * 1e3) for v in cs.x], "M_Nm": [significant(v) for v in cs.M]}
            for c, cs in ((c, a.statics.cases[c]) for c in m.cases)
        },
    }


def remedy_summary(result: Result) -> dict:
    """``remedies`` (the results file's remedies[], output.remedies) and ``remedy``: the all-checks
    remedy's change, FOS, mass and mass change (None where there is none); ``remedies_status``."""
    rs, status = remedies_json(result, significant)
    every = next((r for r in rs if r["check"] == "all"), None)
    return {
        "remedies_status": status,
        "remedies": rs,
        "remedy": None
        if every is None
        else {k: every[k] for k in ("change", "fos", "mass_kg", "mass_change_kg", "method", "fe_passes")},
    }


def din743_summary(a) -> dict | None:
    """A design's DIN 743 numbers (None unless its ``fatigue.standards`` lists din743): S_D and S_F
    over the valid rows, what governs, whether DIN 743 governs the verdict, and the features where
    it does not apply with the Shigley FOS to rely on there."""
    d = a.din743
    if d is None:
        return None
    return {
        "S_D": significant(d.S_D),
        "S_F": significant(d.S_F),
        "governed_by": d.governed_by or None,
        "governs": d.governs,
        "not_valid": list(dict.fromkeys(r.feature for r in d.invalid)),
        "fallback_fos": significant(d.fallback_fos),
    }


def _fos(v) -> str:
    return f_fos(v)


def _pct(a: float, b: float) -> str:
    return f"{(a / b - 1) * 100:+.0f} %"


def answer(designs: list[dict]) -> dict:
    """Which design is safer and by how much; where that differs from the paper."""
    out: dict = {}
    if len(designs) < 2:
        return out
    ranked = sorted(designs, key=lambda d: -d["governing_ratio"])
    best, worst = ranked[0], ranked[-1]
    out["safest"] = best["label"]
    out["least_safe"] = worst["label"]
    r = best["governing_fos"] / worst["governing_fos"] if worst["governing_fos"] else None
    out["governing_fos_ratio"] = r
    txt = (
        f"Safer: {best['label']}. Its governing check ({best['governing_check']}) has FOS "
        f"{_fos(best['governing_fos'])} against {_fos(worst['governing_fos'])} "
        f"({worst['governing_check']}) for {worst['label']}"
    )
    txt += f", {r:.2f} times as much." if r else "."
    fat = [d for d in designs if _num(d["fatigue_fos"]) is not None]
    if len(fat) >= 2:
        fb = max(fat, key=lambda d: d["fatigue_fos"])
        fw = min(fat, key=lambda d: d["fatigue_fos"])
        out["fatigue_fos_ratio"] = fb["fatigue_fos"] / fw["fatigue_fos"]
        if fb is not best or fw is not worst:
            txt += (
                f" On fatigue alone: {fb['label']} {_fos(fb['fatigue_fos'])} against "
                f"{fw['label']} {_fos(fw['fatigue_fos'])} ({out['fatigue_fos_ratio']:.2f} times)."
            )
    failing = [d["label"] for d in designs if d["verdict"] != "pass"]
    if failing:
        txt += (
            " Below a required safety factor: "
            + "; ".join(
                f"{d['label']} ({d['governing_check']} FOS {_fos(d['governing_fos'])} < {d['governing_required']:g})"
                for d in designs
                if d["verdict"] != "pass"
            )
            + "."
        )
    out["text"] = txt
    pap = [d for d in fat if d.get("paper") and d["paper"].get("fatigue_fos")]
    if len({d["paper"]["shaft_number"] for d in pap}) < len(pap):
        pap = []  # two designs claim the same paper shaft: no paper-vs-paper ranking
    if len(pap) >= 2:
        pb = max(pap, key=lambda d: d["paper"]["fatigue_fos"])
        pw = min(pap, key=lambda d: d["paper"]["fatigue_fos"])
        pr = pb["paper"]["fatigue_fos"] / pw["paper"]["fatigue_fos"]
        ours = pb["fatigue_fos"] / pw["fatigue_fos"]
        same = ours > 1.0  # shaftfem also puts the paper's safer design ahead
        ptxt = (
            f"The paper (ANSYS fatigue runs): {pb['label']} {pb['paper']['fatigue_fos']:.2f} against "
            f"{pw['label']} {pw['paper']['fatigue_fos']:.2f}, {pr:.2f} times. shaftfem "
            + ("agrees on the ranking" if same else "REVERSES the ranking")
            + f" but finds {ours:.2f} times, with lower margins: "
            + "; ".join(
                f"{d['label']} {_fos(d['fatigue_fos'])} vs {d['paper']['fatigue_fos']:.2f} "
                f"({_pct(d['fatigue_fos'], d['paper']['fatigue_fos'])})"
                for d in pap
            )
            + "."
        )
        below = [d for d in pap if d["fatigue_fos"] < 1.0 <= d["paper"]["fatigue_fos"]]
        if below:
            ptxt += (
                " The paper's safety factors are all above 1; shaftfem's "
                + ", ".join(f"{_fos(d['fatigue_fos'])} for {d['label']}" for d in below)
                + " predicts fatigue failure before the design life ("
                + ", ".join(f"{_life(d['life_cycles'])} of {_life(d['design_life'])} cycles" for d in below)
                + ")."
            )
        why = []
        if any(d.get("rotating") for d in pap):
            why.append(
                "the axle rotates, so its bending is fully reversed once per revolution (the paper's runs "
                "held bending constant and cycled only the torque)"
            )
        why.append("the keyseats' fatigue notch factors Kf are applied (the paper's hand calculation has none)")
        if any(d.get("sn_kind") == "shigley" for d in pap):
            why.append(
                "the endurance limit is Shigley's Marin-corrected Se ("
                + ", ".join(f"{d['Se_MPa']:.1f} MPa" for d in pap if d.get("Se_MPa"))
                + ") where the paper "
                "used ANSYS's S-N data, which it does not give"
            )
        ptxt += " Why they differ: " + "; ".join(why) + "."
        out["paper"] = {
            "text": ptxt,
            "ranking_agrees": same,
            "paper_fatigue_fos_ratio": pr,
            "shaftfem_fatigue_fos_ratio": ours,
            "reference": PAPER_REF,
        }
    return out


def _life(v) -> str:
    return v if isinstance(v, str) else f"{v:,.0f}"


def compare(
    paths: list[Path], models: list, fe: bool = False, mesh: str = "default", progress=None, remedies: bool = False
):
    """Run every design (models: validated Model per path) through the pipeline of `shaftfem check`;
    returns (the comparison record, the designs' :class:`~shaftfem.output.results.Result`). With
    ``remedies`` each failing design's remedies too (studies.remedy; ``remedies`` and ``remedy``
    of its record)."""
    designs, full = [], []
    for p, m in zip(paths, models):
        if progress:
            progress(f"{p}: {'closed form + 3D FE' if fe else 'closed form'}")
        result = Result.of(pipeline.run(m, fe=fe, mesh=mesh, progress=progress), p)
        if remedies:
            result.remedies = remedy.remedies(result, progress=progress)
            result.remedies_status = "computed" if result.verdict == "fail" else "not needed"
        full.append(result)
        designs.append(summarize(result, str(p)))
    return {
        "schema": SCHEMA,
        "fe": fe,
        "mesh": mesh if fe else None,
        "designs": designs,
        "answer": answer(designs),
        "paper_reference": PAPER_REF if any(d["paper"] for d in designs) else None,
    }, full
