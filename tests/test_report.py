"""report.pdf of the three paper load cases (closed form, --no-fe): page count, the key
figures of the check in the text at the printed precision, non-blank pages, the plot files,
and that the numbers are read from the Result (not recomputed).

Printed precision (pdf.py docstring): safety factors 3 significant digits with trailing
zeros, stresses, forces, moments 2 decimals, positions 1 decimal, life in whole cycles.
The expected strings are formatted here independently with those rules, from the Result's
typed outputs (SI, converted here) and, for names and file facts, from results.json.
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import io
import json
import math
import re

import numpy as np
import pytest
from conftest import LOADCASES
from helpers import run_cli
from pdftools import pdf_text as _pdf_text
from pdftools import render_pages
from PIL import Image
from pypdf import PdfReader

from shaftfem.assess.verdict import Check
from shaftfem.reporting import pdf as report
from shaftfem.reporting.layout import Doc, Header

CASES = ("manual_rear_axle", "jackshaft", "cvt_rear_axle")


def _num(v):
    return "infinite" if isinstance(v, float) and math.isinf(v) else v


def fos(v) -> str:
    v = _num(v)
    return v if isinstance(v, str) else (f"{v:.0f}" if abs(v) >= 100 else f"{v:#.3g}")


def d2(v) -> str:
    return f"{v:.2f}"


def mpa(v) -> str:
    """Pa, printed in MPa with 2 decimals."""
    return d2(v / 1e6)


def mm1(v) -> str:
    """m, printed in mm with 1 decimal."""
    return f"{v * 1e3:.1f}"


def life(v) -> str:
    v = _num(v)
    return v if isinstance(v, str) else f"{v:,.0f}"


def pdf_text(path) -> str:
    """Text of the PDF (pdftools.pdf_text), runs of blanks collapsed."""
    return re.sub(r"[ \t]+", " ", _pdf_text(path))


@pytest.fixture(scope="module", params=CASES)
def made(request, paper_report):
    """(Result, results.json dict, output folder) of one paper case, written as `check` does (the
    session's build, tests/conftest.py)."""
    return paper_report(request.param)


def test_page_count_matches_the_footer_and_the_sections(made):
    _, res, out = made
    reader = PdfReader(out / "report.pdf")
    n = len(reader.pages)
    text = pdf_text(out / "report.pdf")
    # every page carries "page i of N" with the real page count N
    assert sorted(int(i) for i in re.findall(rf"page (\d+) of {n}\b", text)) == list(range(1, n + 1))
    # summary, inputs, results, at least two figure pages, FE, method, warnings: 6 pages at the least;
    # more than 20 would mean the layout broke (one row per page)
    assert 6 <= n <= 20
    for head in ("1 Summary", "2 Inputs", "3 Results", "5 FE cross-check", "6 Method notes", "7 Warnings and notes"):
        assert head in text, head
    duty = "duty" in res["fatigue"]  # the duty block's figure
    local = "local_strain" in res["fatigue"]  # life past yield: the loops' figure
    assert (
        len(re.findall(r"Figure \d+\.", text)) == len(res["cases"]) * 2 + 4 + duty + local
    )  # shaft, FE note, Haigh, S-N
    if local:
        assert "Life past yield" in text and res["fatigue"]["local_strain"]["material_source"][:20] in text


def test_text_holds_the_key_figures_at_the_printed_precision(made):
    result, res, out = made
    text = pdf_text(out / "report.pdf")
    want = [
        res["name"],
        res["verdict"].upper(),
        res["input"]["sha256"],
        str(res["input"]["file"]),
        f"shaftfem {res['shaftfem_version']}",
        "3D FE not run (--no-fe)",
    ]
    for c in result.checks:
        want += [c.name, fos(c.fos)]
    for cname in result.model.cases:
        k = result.closed.cases[cname].critical()
        cs = result.statics.cases[cname]
        Mmax, _ = cs.max_moment()
        defl = np.hypot(cs.deflection_y, cs.deflection_z)
        want += [
            cname,
            mpa(k.sigma_vm),
            mpa(k.sigma_b),
            mpa(k.tau),
            mpa(k.sigma_mnst),
            d2(k.M),
            d2(abs(k.T)),
            mm1(k.x),
            d2(Mmax),
            f"{defl.max() * 1e3:.3f}",
        ]
        for _, fy, fz in cs.reactions.values():
            want += [d2(fy), d2(fz)]
    for name, k in result.keys.items():
        want += [name, mpa(k.worst.shear), mpa(k.worst.crushing), fos(k.fos_shear), fos(k.fos_crushing), fos(k.fos_din)]
    f = result.fatigue
    want += [fos(f.fos), life(f.life_cycles), mpa(f.Se), f.governed_by, mm1(f.at_x), f.settings.criterion]
    for s in f.sections:
        want += [mpa(s.sigma_a), mpa(s.sigma_m), fos(s.fos)]
    m = result.model.material
    want += [m.name, mpa(m.Sut), mpa(m.Sy), m.sources["Sy"][:40]]
    for k in ("ka", "kb", "ke"):
        want.append(f"{res['fatigue']['marin'][k]:.4g}")  # the Marin factors as results.json gives them
    missing = [w for w in want if w not in text]
    assert not missing, f"not in the report text: {missing}"


def test_every_page_is_non_blank(made):
    _, _, out = made
    pages = render_pages(out / "report.pdf", dpi=40)
    assert len(pages) == len(PdfReader(out / "report.pdf").pages)
    for i, a in enumerate(pages, 1):
        name = f"page {i}"
        # the body between the running header and footer rules (0.5 in from the top and the
        # bottom edge, report.py) must carry ink: at 40 dpi one line of 7 pt text inks a few
        # hundred pixels darker than 200, an empty body none
        h = a.shape[0]
        body = a[int(0.56 / 11.69 * h) : int((1 - 0.56 / 11.69) * h)]
        assert (body < 200).sum() > 100, f"{name} has an empty body"
        assert (a < 160).mean() < 0.6, f"{name} is mostly black"


def test_plot_files_are_written_beside_the_report(made):
    _, res, out = made
    stems = {p.stem for p in (out / "plots").glob("*.pdf")}
    assert not list((out / "plots").glob("*.png"))  # PNGs only on demand
    want = (
        {"shaft", "haigh", "sn", "fe_surface"}
        | {f"diagrams_{c}" for c in res["cases"]}
        | {f"stress_{c}" for c in res["cases"]}
    )
    assert want <= stems


@pytest.fixture(scope="module")
def cli_png_open(tmp_path_factory):
    """(exit status, stdout, output folder) of `shaftfem check jackshaft.yaml --no-fe --quiet --png
    --open`: one report build for the PNG test and the open-hint test."""
    out = tmp_path_factory.mktemp("cli") / "out"
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = run_cli(["check", LOADCASES / "jackshaft.yaml", "--no-fe", "--quiet", "--png", "--out", out, "--open"])
    return rc, buf.getvalue(), out


def test_png_plots_on_demand(cli_png_open):
    """`--png`: every plot also as a 300 dpi PNG, the same figures as the PDFs."""
    rc, _, out = cli_png_open
    assert rc in (0, 1)
    pngs = sorted((out / "plots").glob("*.png"))
    assert {p.stem for p in pngs} == {p.stem for p in (out / "plots").glob("*.pdf")}
    with Image.open(pngs[0]) as im:
        assert im.info["dpi"][0] == pytest.approx(300, abs=1)


def test_numbers_are_read_from_the_results_not_recomputed(paper_report, tmp_path):
    """Change numbers in the Result and the report prints the changed numbers. On the CVT axle only
    (its report has every section the other two have, and the duty, DIN 743 and life-past-yield
    ones): the property is the report code's, and each case costs a report build."""
    result, _, _ = paper_report("cvt_rear_axle")
    result = copy.deepcopy(result)
    result.checks = tuple(Check(c.name, 9.87654, c.required) if c.name == "static" else c for c in result.checks)
    first = next(iter(result.model.cases))
    st = result.closed.cases[first]
    st.sigma_vm = st.sigma_vm * (123.456e6 / st.sigma_vm[st.critical_index])  # the same section stays critical
    result.fatigue = dataclasses.replace(result.fatigue, life_cycles=4321987.0)
    path = report.write_report(result, tmp_path, plot_files=False)
    assert path == tmp_path / "report.pdf" and result.files["report"] == path
    text = pdf_text(tmp_path / "report.pdf")
    assert "9.88" in text and "123.46" in text and "4,321,987" in text


def test_doc_header_takes_explicit_fields_or_the_old_dict():
    h = Header("shaft x", "pass", "1.2.3", "in.yaml", "ab" * 32)
    assert Doc(h).header == h
    old = {
        "name": "shaft x",
        "verdict": "pass",
        "shaftfem_version": "1.2.3",
        "input": {"file": "in.yaml", "sha256": "ab" * 32},
    }
    assert Doc(old).header == h
    assert Doc(
        {"name": "design comparison", "verdict": "-", "shaftfem_version": "1.2.3", "input": {}}
    ).header == Header("design comparison", "-", "1.2.3", "-", None)


def test_check_writes_the_report_and_prints_the_open_hint(cli_png_open):
    rc, stdout, out = cli_png_open
    assert rc == 0  # the jackshaft passes every check (summary in README)
    assert (out / "report.pdf").is_file() and (out / "results.json").is_file()
    line = [ln for ln in stdout.splitlines() if ln.startswith("open: ")]
    assert len(line) == 1 and line[0].endswith(str((out / "report.pdf").resolve()))


def test_json_format_keeps_stdout_pure_json_with_open(tmp_path, capsys):
    out = tmp_path / "out"
    run_cli(
        [
            "check",
            LOADCASES / "jackshaft.yaml",
            "--no-fe",
            "--no-report",
            "--quiet",
            "--out",
            out,
            "--format",
            "json",
            "--open",
        ]
    )
    cap = capsys.readouterr()
    assert json.loads(cap.out)["schema"] == "shaftfem-results/1"
    assert "open: " in cap.err


def test_method_notes_give_the_stage_times(made):
    """The method section lists every stage's wall time as results.json's timings_s has it."""
    result, res, out = made
    text = pdf_text(out / "report.pdf")
    assert "Stage times" in text
    for stage, v in res["timings_s"].items():
        assert f"{v:.2f}" in text, stage
    assert "beam statics" in text and "fatigue (every section and surface node)" in text


def _blocks(a: np.ndarray, k: int = 8) -> np.ndarray:
    h, w = (a.shape[0] // k) * k, (a.shape[1] // k) * k
    return a[:h, :w].reshape(h // k, k, w // k, k).mean(axis=(1, 3))


def test_each_figure_is_drawn_at_its_place_on_its_page(paper_report):
    """Every figure's own PDF (plots/) appears in report.pdf at its placement: the page rendered
    at 72 dpi, cut at the placement, equals the figure rendered alone, in 8x8-pixel block means,
    within 20 grey levels (of 255). Measured 1-16: the figure lands on a fractional pixel, so its
    anti-aliased edges differ; the same cut 6 px (2 mm) lower differs by 24-121, and a missing
    figure by its own darkest block (checked here to be at least twice the tolerance)."""
    r, _, folder = paper_report("jackshaft")
    placements = report.build_pages(r, None, "date", None, [], embed=True).placements
    assert {p.stem for p in placements} == {p.stem for p in (folder / "plots").glob("*.pdf")}
    pages = render_pages(folder / "report.pdf", dpi=72)
    for pl in placements:
        fig = render_pages(folder / "plots" / f"{pl.stem}.pdf", dpi=72)[0].astype(float)
        page = pages[pl.page].astype(float)
        h, w = fig.shape
        x0, y0 = round(72 * pl.x), page.shape[0] - round(72 * pl.y) - h
        assert 0 <= x0 and x0 + w <= page.shape[1] and 0 <= y0, f"{pl.stem} runs off page {pl.page + 1}"
        # a block of the figure darker than white by more than the tolerance: its absence would show
        assert _blocks(fig).min() < 255 - 2 * 20, f"{pl.stem}: too faint for this test"
        d = np.abs(_blocks(page[y0 : y0 + h, x0 : x0 + w]) - _blocks(fig)).max()
        assert d <= 20, f"{pl.stem} on page {pl.page + 1}: {d:.1f} grey levels from the figure alone"
