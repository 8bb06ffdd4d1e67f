"""`shaftfem compare`: the table, compare.json, compare.pdf and the chart, built from the same
results as `shaftfem check`; the paper's question (which axle is safer, and by how much);
bad input exits 2 with one line per problem and writes nothing.

Paper values: DIGEST rows "ANSYS fatigue FOS / life" (manual axle 2.42, CVT axle 1.27) and
"static FOS" (manual axle 6.2)."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest
from conftest import LOADCASES
from helpers import base_case, run_cli, write_case
from pdftools import pdf_text
from PIL import Image
from pypdf import PdfReader

import shaftfem

MANUAL, CVT = LOADCASES / "manual_rear_axle.yaml", LOADCASES / "cvt_rear_axle.yaml"


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    out = tmp_path_factory.mktemp("cmp")
    proc = subprocess.run(
        [sys.executable, "-m", "shaftfem.cli", "compare", str(MANUAL), str(CVT), "--out", str(out), "--quiet"],
        capture_output=True,
        text=True,
    )
    return proc, out, json.loads((out / "compare.json").read_text())


@pytest.fixture(scope="module")
def checked_results():
    """The Result of each design as `shaftfem check --no-fe` computes it."""
    return {p: shaftfem.check(p, fe=False) for p in (MANUAL, CVT)}


@pytest.fixture(scope="module")
def checked(checked_results):
    """results.json of each design as `shaftfem check --no-fe` builds it."""
    return {p: r.to_dict() for p, r in checked_results.items()}


def test_compare_runs_and_writes_its_files(ran):
    proc, out, cmp = ran
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""  # --quiet: no progress, no warnings
    for f in ("compare.json", "compare.pdf", "compare.png", "compare_moments.png"):
        assert (out / f).is_file(), f
    with Image.open(out / "compare.png") as im:
        assert im.size == (2100, 1260)  # 7 x 4.2 in at 300 dpi
    assert len(PdfReader(out / "compare.pdf").pages) >= 2
    assert cmp["schema"] == "shaftfem-compare/1" and cmp["fe"] is False


def test_numbers_are_those_of_check(ran, checked):
    _, _, cmp = ran
    for d, p in zip(cmp["designs"], (MANUAL, CVT)):
        r = checked[p]
        assert d["static_fos"] == r["checks"]["static"]["fos"]
        assert d["fatigue_fos"] == r["checks"]["fatigue"]["fos"]
        assert d["key_fos"] == min(v["fos"] for k, v in r["checks"].items() if k.startswith("key "))
        assert d["life_cycles"] == r["fatigue"]["life_cycles"]
        assert d["mass_kg"] == r["model"]["shaft"]["mass_kg"]
        assert d["max_deflection_mm"] == max(c["max_deflection_mm"] for c in r["cases"].values())
        for case, c in r["cases"].items():
            assert d["moment_diagrams"][case]["M_Nm"] == c["diagram"]["M_Nm"]
            assert d["moment_diagrams"][case]["x_mm"] == c["diagram"]["x_mm"]
        # the record reads the typed Result: every number is still the one of its results.json
        assert d["label"] == r["name"] and d["verdict"] == r["verdict"]
        assert d["sha256"] == r["input"]["sha256"]
        assert d["max_von_mises_MPa"] == r["static"]["sigma_von_mises_MPa"]
        assert d["max_deflection_case"] in r["cases"]
        assert d["max_deflection_mm"] == r["cases"][d["max_deflection_case"]]["max_deflection_mm"]
        for k, rk in (
            ("design_life", "design_life"),
            ("fatigue_governed_by", "governed_by"),
            ("fatigue_at_mm", "at_mm"),
            ("fatigue_method", "method"),
            ("rotating", "rotating"),
            ("Se_MPa", "Se_MPa"),
        ):
            assert d[k] == r["fatigue"][rk], k
        assert d["sn_kind"] == r["fatigue"]["sn"]["kind"]
        assert d["required"] == {
            "static": r["checks"]["static"]["required"],
            "fatigue": r["checks"]["fatigue"]["required"],
            "key": next(v["required"] for k, v in r["checks"].items() if k.startswith("key ")),
        }
        ratio = {k: v["fos"] / v["required"] for k, v in r["checks"].items()}
        gov = min(ratio, key=ratio.get)
        assert (d["governing_check"], d["governing_fos"], d["governing_ratio"]) == (
            gov,
            r["checks"][gov]["fos"],
            ratio[gov],
        )
        assert d["fe"] is False and d["fe_max_von_mises_MPa"] is None


def test_compare_returns_the_results_it_summarizes(ran, checked_results):
    from shaftfem.output.results import Result
    from shaftfem.studies.compare import compare, summarize

    _, _, cmp_file = ran
    cmp, full = compare([MANUAL, CVT], [shaftfem.load(p) for p in (MANUAL, CVT)])
    assert all(isinstance(r, Result) for r in full) and [r.source for r in full] == [MANUAL, CVT]
    assert json.loads(json.dumps(cmp["designs"])) == cmp_file["designs"]
    assert [summarize(checked_results[p], str(p)) for p in (MANUAL, CVT)] == cmp["designs"]
    for r, p in zip(full, (MANUAL, CVT)):
        assert r.to_dict()["checks"] == checked_results[p].to_dict()["checks"]


def test_answers_the_papers_question(ran, checked):
    proc, _, cmp = ran
    fm = checked[MANUAL]["checks"]["fatigue"]["fos"]
    fc = checked[CVT]["checks"]["fatigue"]["fos"]
    ans = cmp["answer"]
    # both designs are governed by fatigue, so the safer one has the larger fatigue FOS
    assert ans["safest"] == (checked[MANUAL]["name"] if fm > fc else checked[CVT]["name"])
    assert ans["fatigue_fos_ratio"] == pytest.approx(max(fm, fc) / min(fm, fc))
    pap = ans["paper"]
    assert pap["paper_fatigue_fos_ratio"] == pytest.approx(2.42 / 1.27)
    assert pap["ranking_agrees"] == (fm > fc)  # the paper: manual 2.42 > CVT 1.27
    assert pap["shaftfem_fatigue_fos_ratio"] == pytest.approx(fm / fc)
    for s in ("2.42", "1.27", f"{fm:#.3g}", f"{fc:#.3g}"):
        assert s in pap["text"] and s in proc.stdout
    pdf = re.sub(r"\s+", " ", pdf_text(ran[1] / "compare.pdf"))
    assert "2.42" in pdf and "1.27" in pdf and f"{fm:#.3g}" in pdf and f"{fc:#.3g}" in pdf


def test_printed_table_has_every_quantity(ran, checked):
    proc, _, _ = ran
    lines = proc.stdout.splitlines()
    for label, key in (("static FOS", "static"), ("fatigue FOS", "fatigue")):
        row = next(ln for ln in lines if ln.strip().startswith(label))
        assert row.split()[-2:] == [f"{checked[p]['checks'][key]['fos']:#.3g}" for p in (MANUAL, CVT)]
    for label in ("fatigue life (cycles)", "key FOS", "shaft mass (kg)", "max deflection (mm)", "verdict"):
        assert any(ln.strip().startswith(label) for ln in lines), label


def test_chart_shows_the_required_and_paper_values(ran):
    _, _, cmp = ran
    from shaftfem.reporting import figures as plots

    with plots.style():
        fig = plots.fig_compare_bars(cmp)
    ax = fig.axes[0]
    heights = sorted(round(b.get_height(), 6) for b in ax.patches if b.get_height() > 0)
    want = sorted(round(d[k], 6) for d in cmp["designs"] for k in ("static_fos", "fatigue_fos", "key_fos"))
    assert heights == want
    diamonds = sorted(ln.get_ydata()[0] for ln in ax.get_lines() if ln.get_marker() == "D" and len(ln.get_ydata()))
    assert diamonds == [1.27, 2.42, 6.2]


def test_json_format(tmp_path, capsys):
    rc = run_cli(["compare", MANUAL, CVT, "--out", tmp_path, "--quiet", "--format", "json"])
    assert rc == 0
    assert json.loads(capsys.readouterr().out)["designs"][0]["label"].startswith("Manual")


def test_bad_input_exits_2_with_one_line_per_problem_and_writes_nothing(tmp_path, capsys):
    d = base_case()
    d["cases"]["drive"]["loads"][0]["x"] = 950
    d["supports"][0]["x"] = 990
    bad = write_case(tmp_path, d, "bad.yaml")
    out = tmp_path / "out"
    rc = run_cli(["compare", MANUAL, bad, "--out", out, "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) >= 2 and all(ln.startswith(str(bad)) for ln in lines)
    assert any("cases.drive.loads[0].x" in ln for ln in lines) and any("supports[0].x" in ln for ln in lines)
    assert "Traceback" not in err and not out.exists()


def test_one_file_or_a_missing_file_is_a_usage_error(tmp_path, capsys):
    assert run_cli(["compare", MANUAL, "--out", tmp_path / "o"]) == 2
    assert run_cli(["compare", MANUAL, tmp_path / "nope.yaml", "--out", tmp_path / "o"]) == 2
    assert "Traceback" not in capsys.readouterr().err


def test_paper_values_only_for_the_papers_own_load_cases(checked_results):
    from shaftfem.studies.compare import answer, paper_values, summarize

    assert paper_values("CVT rear axle (paper shaft 3)")["fatigue_fos"] == 1.27  # DIGEST shaft 3
    assert paper_values("Manual-gearbox rear axle (paper shaft 1)")["fatigue_fos"] == 2.42
    # a variant with other loads only starts from the paper's shaft: the paper's results do not apply
    assert paper_values("CVT jackshaft (paper shaft 2), vehicle-derived loads with chain pull") is None
    # two designs claiming the same paper shaft: no paper-against-paper ranking
    d = summarize(checked_results[MANUAL], str(MANUAL))
    assert "paper" not in answer([d, dict(d, label="copy")])
