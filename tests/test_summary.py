"""The summary `shaftfem check` prints reads the typed Result; its text is that of the results
file's values formatted as reporting/summary.py documents it.

The expected lines are rebuilt here, independently, from ``result.to_dict()`` (contract keys, file
units). Those values are rounded (6 significant digits; the fatigue block to 4 decimals for the
FOS and 3 for Se), the summary formats the unrounded SI value: where the file's value sits on a
rounding tie of the printed precision (52.3625 N·m printed to 3 decimals) either neighbour is
accepted; nowhere else may a digit differ.
"""

from __future__ import annotations

import math
import re

import pytest
from conftest import LOADCASES
from helpers import run_cli

import shaftfem
from shaftfem.reporting.summary import summary_text

SHIPPED = sorted(LOADCASES.glob("*.yaml"))
ANSI = re.compile(r"\033\[\d+m")


@pytest.fixture(scope="module")
def checked():
    return {p.stem: shaftfem.check(p, fe=False) for p in SHIPPED}


def _e6(v: float) -> float:
    """Half a unit of the 6th significant digit: how far the file's value is from the computed one."""
    return 0.0 if v == 0 else 0.5 * 10 ** (math.floor(math.log10(abs(v))) - 5)


def _num(v, spec: str, e=_e6) -> str:
    """A regex for ``v`` (a file value) printed with ``spec``: '-' when missing, a string as it is
    (right-aligned to the spec's width), a number as the file's value or its neighbour on a tie."""
    width = re.match(r">?(\d*)", spec).group(1)
    if v is None or isinstance(v, str):
        return re.escape(format("-" if v is None else v, f">{width}s"))
    err = e(v) if callable(e) else e
    alts = dict.fromkeys(format(x, spec) for x in (v, v - err, v + err))
    return "(?:" + "|".join(re.escape(a) for a in alts) + ")"


def _lit(s: str) -> str:
    return re.escape(s)


def _linearized(c: dict) -> str:
    """The linearized checks' suffix: the membrane and membrane + bending, or the shakedown range (MPa, .3g),
    where along the line and its thickness (mm, .2f)."""
    if "line" not in c:
        return ""
    at = _lit(f" ({c['line']['where']}, t ") + _num(c["line"]["thickness_mm"], ".2f", 0.0) + _lit(" mm)")
    if "range_MPa" in c:
        return _lit(": range ") + _num(c["range_MPa"], ".3g") + _lit(" MPa") + at
    return (
        _lit(": membrane ")
        + _num(c["membrane_MPa"], ".3g")
        + _lit(", membrane + bending ")
        + _num(c["membrane_bending_MPa"], ".3g")
        + _lit(" MPa")
        + at
    )


def expected(res: dict, color: bool = False) -> list[str]:
    """The summary's lines (as regexes) from a results dict, in the format summary.py documents."""

    def mark(text, ok):
        return _lit(f"\033[{'32' if ok else '31'}m{text}\033[0m" if color else text)

    L = [_lit(f"shaftfem check: {res['name']}"), ""]
    fe = any("fe" in c for c in res["cases"].values())
    L += [
        _lit("Critical sections (closed form, full section):"),
        _lit(
            f"  {'case':14s} {'x mm':>6s} {'M N·m':>8s} {'T N·m':>8s} {'σb MPa':>7s} {'τ MPa':>7s} "
            f"{'σmnst':>7s} {'σvm MPa':>8s}" + (f" {'FE σvm max':>11s}" if fe else "")
        ),
    ]
    for name, c in res["cases"].items():
        k = c["critical"]
        row = _lit(f"  {name:14s} ") + " ".join(
            _num(k[key], spec)
            for key, spec in (
                ("x_mm", "6.1f"),
                ("bending_moment_Nm", "8.3f"),
                ("torque_Nm", "8.3f"),
                ("sigma_bending_MPa", "7.2f"),
                ("tau_torsion_MPa", "7.2f"),
                ("sigma_mnst_MPa", "7.2f"),
                ("sigma_von_mises_MPa", "8.2f"),
            )
        )
        if "fe" in c:
            row += " " + _num(c["fe"]["max_von_mises_MPa"], "11.1f", 0.0)  # not rounded in the file
        L.append(row)
    L += ["", _lit("Bearing reactions [Fy, Fz] N:")]
    for name, c in res["cases"].items():
        L.append(
            _lit(f"  {name:14s} ")
            + _lit("  ").join(
                _lit(f"{s} [") + _num(v[0], ".2f") + _lit(", ") + _num(v[1], ".2f") + _lit("]")
                for s, v in c["reactions_N"].items()
            )
        )
    if res["keys"]:
        L += [
            "",
            _lit(
                f"Keys (worst case):  {'T N·m':>8s} {'τ MPa':>7s} {'σc hub':>7s} {'FOS τ':>6s} "
                f"{'FOS σc':>6s} {'DIN 6892 C':>10s}"
            ),
        ]
        for name, k in res["keys"].items():
            L.append(
                _lit(f"  {name:17s} ")
                + " ".join(
                    [
                        _num(k["torque_Nm"], "8.2f"),
                        _num(k["shear_MPa"], "7.2f"),
                        _num(k["crushing_hub_MPa"], "7.2f"),
                        _num(k["fos_shear"], ">6.3g"),
                        _num(k["fos_crushing"], ">6.3g"),
                        _num(k["din6892_method_c"]["fos"], ">10.3g"),
                    ]
                )
            )
    if fe:
        L += ["", _lit("Keyseat factors, FE (Peterson's: max principal over nominal) against the charts, worst case:")]
        for ks in res["model"]["shaft"]["keyseats"]:
            feats = [c["fe"]["features"][ks["name"]] for c in res["cases"].values() if "fe" in c]
            kt = max((f["kt_fe"] for f in feats if f["kt_fe"] is not None), default=None)
            kts = max((f["kts_fe"] for f in feats if f["kts_fe"] is not None), default=None)
            L.append(
                _lit(f"  {ks['name']:17s} Kt ")
                + _num(kt, ".3g", 0.0)
                + _lit(" (chart ")
                + _num(feats[0]["kt"], ".3g", 0.0)
                + _lit(")   Kts ")
                + _num(kts, ".3g", 0.0)
                + _lit(" (chart ")
                + _num(feats[0]["kts"], ".3g", 0.0)
                + _lit(")")
            )
    L += ["", _lit("Static checks (the smallest governs):")]
    for c in res["static"]["checks"]:
        where = f"{c['feature']}, " if c["feature"] else ""
        L.append(
            _lit(f"  {c['method']:26s} ")
            + _num(c["fos"], ">7.3g")
            + _lit(f"  {where}{c['case']} at {c['at_mm']} mm")
            + _linearized(c)
        )
    f = res["fatigue"]
    life = f["life_cycles"] if isinstance(f["life_cycles"], str) else format(f["life_cycles"], ".3g")
    if f["life_method"] == "local-strain":
        life += " cycles (local strain)"
    elif f.get("life_bound") == "upper":
        life = "< 1e3 cycles (below the S-N line's range; fatigue.life: auto gives the local-strain life)"
    else:
        life += " cycles"
    L += [
        "",
        _lit(f"Fatigue ({f['criterion']}): Se ")
        + _num(f["Se_MPa"], ".3g", 0.5e-3)
        + _lit(" MPa, FOS ")
        + _num(f["fos"], ".3g", 0.5e-4)
        + _lit(f", life {life}, governed by {f['governed_by']} at {f['at_mm']} mm, cycle {' <-> '.join(f['cycle'])}"),
    ]
    ls = f.get("local_strain")
    if ls:
        src = "estimated from Sut" if ls["estimated"] else "the material's cyclic constants"
        life_ls = ls["life_cycles"] if isinstance(ls["life_cycles"], str) else format(ls["life_cycles"], ".3g")
        L.append(
            _lit(
                f"  local strain ({ls['method']}, {ls['damage_parameter'].upper()}; {src}) at "
                f"{ls['governed_by']}, {ls['at_mm']} mm: elastic notch stress "
            )
            + _num(ls["elastic_notch_min_MPa"], ".3g", 0.5e-3)
            + _lit(" to ")
            + _num(ls["elastic_notch_max_MPa"], ".3g", 0.5e-3)
            + _lit(" MPa, local loop ")
            + _num(ls["sigma_min_MPa"], ".3g", 0.5e-3)
            + _lit(" to ")
            + _num(ls["sigma_max_MPa"], ".3g", 0.5e-3)
            + _lit(" MPa, strain amplitude ")
            + _num(ls["eps_a"], ".3g")
            + _lit(f", life {life_ls} cycles, FOS at the design life ")
            + _num(ls["fos"], ".3g", 0.5e-4)
        )
    L += _din743_expected(res)
    du = f.get("duty")
    if du:

        def life(v, unit):
            if v is None:
                return ""
            return _lit(f", infinite {unit}") if v == "infinite" else _lit(", ") + _num(v, ".3g") + _lit(f" {unit}")

        blocks = _lit("infinite") if du["life_blocks"] == "infinite" else _num(du["life_blocks"], ".3g")
        rule = "local-strain loops, Miner" if du["life_method"] == "local-strain" else f"{du['miner']} Miner"
        L += [
            "",
            _lit(f"Duty ({du['block']}, {rule}): damage ")
            + _num(du["damage_per_block"], ".3g")
            + _lit(f" per {du['block']}, life ")
            + blocks
            + _lit(f" {du['block']}s")
            + life(du["life_km"], "km")
            + life(du["life_hours"], "h")
            + _lit(
                f", governed by {du['governed_by']} at {du['at_mm']} mm ({du['method']}"
                + (", local strain" if du["life_method"] == "local-strain" else "")
                + ")"
            ),
        ]
    L += ["", _lit("Safety factors:")]
    for name, v in res["checks"].items():
        L.append(
            _lit(f"  {name:30s} ")
            + _num(v["fos"], ">7.3g")
            + _lit(f"  (required {v['required']:g})  ")
            + mark("pass" if v["pass"] else "FAIL", v["pass"])
        )
    if res["warnings"]:
        L += ["", _lit("Warnings:")] + [_lit(f"  - {w}") for w in res["warnings"]]
    L += [
        "",
        _lit("Verdict: ")
        + mark(res["verdict"].upper(), res["verdict"] == "pass")
        + (_lit(" (provisional: the 3D FE check is needed to confirm it)") if res["verdict_provisional"] else ""),
    ]
    return L


def _din743_expected(res: dict) -> list[str]:
    """The DIN 743 block (summary.py's module doc) from results.json's din743 block."""
    d = res.get("din743")
    if not d:
        return []
    e4, e3 = 0.5e-4, 0.5e-3  # the block's rounding: factors and S to 4 decimals, MPa to 3

    def fos(v):
        return _lit("-") if v is None else (_lit("infinite") if v == "infinite" else _num(v, ".3g", e4))

    role = "governs the verdict" if d["governs"] else "second standard, reported beside Shigley"
    head = _lit(f"DIN 743 (case {d['case']}, {role}): S_D ") + fos(d["S_D"])
    if d["S_D"] is not None:
        head += _lit(f" ({d['governed_by']} at {d['at_mm']} mm, cycle {' <-> '.join(d['cycle'])})")
    head += _lit(", S_F ") + fos(d["S_F"])
    if d["S_F"] is not None:
        head += _lit(f" ({d['S_F_governed_by']} at {d['S_F_at_mm']} mm, {d['S_F_case']})")
    head += _lit(", over the valid rows") if d["not_valid"] else ""
    L = [
        "",
        head,
        _lit(
            f"  {'feature':20s} {'x mm':>6s} {'β_σ':>5s} {'β_τ':>5s} {'K_σ':>5s} {'K_τ':>5s} "
            f"{'σ_ADK':>6s} {'τ_ADK':>6s} {'S_D':>6s} {'S_F':>6s} {'Shigley':>7s}  valid"
        ),
    ]
    shig = {(s["x_mm"], s["side"], s["feature"]): s["fos"] for s in res["fatigue"]["sections"]}
    rows: dict = {}
    for s in d["sections"]:
        if s["feature"] not in rows or s["S_D"] < rows[s["feature"]]["S_D"]:
            rows[s["feature"]] = s
    for s in rows.values():
        name = "plain section" if s["feature"] == "plain" else s["feature"]
        sh = shig.get((s["x_mm"], s["side"], s["feature"]))

        def g(v, w):
            return (
                _lit(format("-" if v is None else ("infinite" if v == "infinite" else ""), f">{w}s"))
                if v is None or v == "infinite"
                else _num(v, f">{w}.3g", e4)
            )

        L.append(
            _lit(f"  {name:20s} ")
            + _num(s["x_mm"], "6.1f", e3)
            + " "
            + " ".join(_num(s[k], "5.3g", e4) for k in ("beta_sigma", "beta_tau", "K_sigma", "K_tau"))
            + " "
            + _num(s["sigma_ADK_MPa"], "6.1f", e3)
            + " "
            + _num(s["tau_ADK_MPa"], "6.1f", e3)
            + " "
            + g(s["S_D"], 6)
            + " "
            + g(s["S_F"], 6)
            + " "
            + g(sh, 7)
            + _lit("  " + ("yes" if s["valid"] else "NO"))
        )
    seen = set()
    for s in d["sections"]:
        if s["valid"] or s["feature"] in seen:
            continue
        seen.add(s["feature"])
        name = "plain section" if s["feature"] == "plain" else s["feature"]
        fb = s["rely_on"]
        L.append(
            _lit(f"  not valid at {name}: {s['notes'][0]}; rely on {fb['method']}")
            + (_lit(" (FOS ") + _num(fb["fos"], ".3g", e4) + _lit(")") if fb["fos"] is not None else "")
        )
    return L


def _assert_matches(text: str, want: list[str]) -> None:
    got = text.split("\n")
    assert len(got) == len(want), "\n".join(got)
    for i, (g, w) in enumerate(zip(got, want)):
        assert re.fullmatch(w, g), f"line {i + 1}: {g!r} does not match {w!r}"


@pytest.mark.parametrize("stem", [p.stem for p in SHIPPED])
def test_summary_of_each_shipped_load_case(checked, stem):
    r = checked[stem]
    _assert_matches(summary_text(r), expected(r.to_dict()))


@pytest.mark.parametrize("stem", [p.stem for p in SHIPPED])
def test_colour_marks_pass_green_and_fail_red(checked, stem):
    r = checked[stem]
    plain, coloured = summary_text(r), summary_text(r, color=True)
    assert "\033[" not in plain and ANSI.sub("", coloured) == plain
    _assert_matches(coloured, expected(r.to_dict(), color=True))
    verdict = "\033[32mPASS\033[0m" if r.verdict == "pass" else "\033[31mFAIL\033[0m"
    note = " (provisional: the 3D FE check is needed to confirm it)" if r.provisional else ""
    assert coloured.endswith("Verdict: " + verdict + note)


def test_check_prints_the_summary_of_its_result(checked, tmp_path, capsys):
    p = LOADCASES / "manual_rear_axle.yaml"
    rc = run_cli(["check", p, "--no-fe", "--no-report", "--quiet", "--out", tmp_path])
    out = capsys.readouterr().out
    assert rc == (0 if checked[p.stem].verdict == "pass" else 1)
    assert out == summary_text(checked[p.stem]) + f"\nresults: {tmp_path / 'results.json'}\n"


def test_infinite_and_missing_safety_factors():
    from dataclasses import replace

    from shaftfem.assess.verdict import Check

    r = shaftfem.check(LOADCASES / "jackshaft.yaml", fe=False)
    r.checks = (Check("static", math.inf, 1.5),) + tuple(r.checks[1:])
    text = summary_text(r)
    assert re.search(r"^  static +infinite  \(required 1\.5\)  pass$", text, re.MULTILINE)
    r.fatigue = replace(r.fatigue, fos=math.nan, life_cycles=math.inf)
    line = next(ln for ln in summary_text(r).splitlines() if ln.startswith("Fatigue"))
    assert ", FOS -, life infinite cycles," in line


@pytest.mark.slow
def test_summary_with_the_fe_column(jackshaft_coarse):
    r = jackshaft_coarse
    text = summary_text(r)
    assert "FE σvm max" in text.splitlines()[3]
    _assert_matches(text, expected(r.to_dict()))
