"""Remedies (issue 29): every proposed design, written back into the load-case file with the
remedy's ``values`` and checked again by `shaftfem check`, passes the check it remedies (the
all-checks remedy: every check); the first page of the CVT report keeps its text inside the
margins and the Haigh diagram holds the points it draws.

The CVT rear axle (paper shaft 3, DIGEST "Shaft 3") fails four checks closed form: static 1.19
(net section at keyseat disc-a), key disc keys 1.31 (crushing), bearing slope 0.982 and fatigue
0.608 — the numbers `shaftfem check --no-fe` prints (README). Each remedy's FOS is the re-run
check's, so the test's pass/fail is `check`'s own decision (FOS >= required), no tolerance.
"""

from __future__ import annotations

import contextlib
import io
import json
import math

import pytest
import yaml
from conftest import LOADCASES
from helpers import run_cli

import shaftfem
import shaftfem.studies.remedy as remedy
from shaftfem.io.sweepdoc import resolved
from shaftfem.reporting.layout import MARGIN, PAGE_H, PAGE_W

CVT = LOADCASES / "cvt_rear_axle.yaml"


def _run_check(args, computed=None) -> tuple[int, str]:
    """`shaftfem check` with remedies on; ``computed``: the remedies it finds (studies.remedy's,
    computed once for the module) instead of computing them again."""
    buf = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(buf):
        mp.setenv("SHAFTFEM_REMEDIES", "1")
        if computed is not None:
            mp.setattr(remedy, "remedies", lambda a, progress=None: list(computed))
        rc = run_cli(args)
    return rc, buf.getvalue()


@pytest.fixture(scope="module")
def computed():
    """The CVT axle checked closed form with its remedies (api.check(remedies=True))."""
    return shaftfem.check(CVT, fe=False, remedies=True)


@pytest.fixture(scope="module")
def cvt(tmp_path_factory, computed):
    """`shaftfem check cvt_rear_axle.yaml --no-fe` with remedies and the report: (rc, stdout, results, out)."""
    out = tmp_path_factory.mktemp("cvt") / "out"
    rc, text = _run_check(["check", CVT, "--no-fe", "--quiet", "--out", out], computed.remedies)
    return rc, text, json.loads((out / "results.json").read_text()), out


def _set(doc: dict, path: str, value) -> None:
    """Set a remedy's key path in a resolved load-case document (creating a missing last key)."""
    if path in ("od", "id"):
        for seg in doc["shaft"]["segments"]:
            seg[path] = value
        return
    node = doc
    toks = [int(t) if t.isdigit() else t for t in path.replace("]", "").replace("[", ".").split(".")]
    for t in toks[:-1]:
        node = node.setdefault(t, {}) if isinstance(node, dict) else node[t]
    node[toks[-1]] = value


def _recheck(tmp_path, values: dict, name: str) -> dict:
    doc = resolved(CVT)
    for path, v in values.items():
        _set(doc, path, v)
    f = tmp_path / f"{name}.yaml"
    f.write_text(yaml.safe_dump(doc, sort_keys=False, allow_unicode=True))
    js = tmp_path / f"{name}.json"
    rc = run_cli(
        ["check", f, "--no-fe", "--no-report", "--quiet", "--no-remedy", "--out", tmp_path / name, "--json", js]
    )
    assert rc in (0, 1)
    return json.loads(js.read_text())


def test_cvt_lists_a_passing_remedy_per_failing_check_and_an_all_checks_remedy(cvt):
    rc, text, res, _ = cvt
    assert rc == 1 and res["remedies_status"] == "computed"
    failing = [k for k, v in res["checks"].items() if not v["pass"]]
    assert failing == ["static", "key disc keys", "bearing slope", "fatigue"]
    rem = res["remedies"]
    for c in failing:
        assert any(r["check"] == c and r["passes"] and r["fos"] >= res["checks"][c]["required"] for r in rem), c
    every = [r for r in rem if r["check"] == "all"]
    assert len(every) == 1 and every[0]["passes"]
    assert all(f >= res["checks"][k]["required"] for k, f in every[0]["checks"].items())
    # the all-checks remedy is the lightest of the remedies that pass every check
    alls = [r for r in rem if r["checks"] and all(f >= res["checks"][k]["required"] for k, f in r["checks"].items())]
    assert every[0]["mass_kg"] <= min(r["mass_kg"] for r in alls) + 1e-9
    # the contract's keys (CONTRACT.md, third round: check, change, values, fos)
    for r in rem:
        assert {"check", "change", "values", "fos"} <= set(r) and r["change"]
    assert "Remedies (" in text and "every check" in text


def test_each_proposed_design_passes_its_check_when_checked_again(cvt, tmp_path):
    _, _, res, _ = cvt
    passing = [r for r in res["remedies"] if r["passes"]]
    assert len(passing) >= 5
    for i, r in enumerate(passing):
        again = _recheck(tmp_path, r["values"], f"r{i}")
        if r["check"] == "all":
            assert again["verdict"] == "pass", (r["change"], again["checks"])
        else:
            assert again["checks"][r["check"]]["pass"], (r["change"], again["checks"][r["check"]])
            # the FOS the remedy reports is the re-run check's (values rounded to 6 digits in the file)
            assert math.isclose(again["checks"][r["check"]]["fos"], r["fos"], rel_tol=1e-3)


def test_the_remedies_that_do_not_pass_say_why(cvt):
    _, _, res, _ = cvt
    din = next(r for r in res["remedies"] if r["kind"] == "DIN 6885 key")
    # DIN 6885-1 for d 32 mm: 10 x 8, t1 5 mm — deeper than the 3.5 mm wall of the 32/25 tube
    assert din["values"]["shaft.keyseats[2].width"] == 10 and din["values"]["keys[1].t1"] == 5
    assert not din["passes"] and din["fos"] is None and "does not fit" in din["note"]


def test_no_remedy_skips_them(tmp_path):
    rc, text = _run_check(["check", CVT, "--no-fe", "--no-report", "--quiet", "--no-remedy", "--out", tmp_path / "o"])
    res = json.loads((tmp_path / "o" / "results.json").read_text())
    assert rc == 1 and res["remedies"] == [] and res["remedies_status"] == "skipped"
    assert "Remedies" not in text


def test_a_passing_design_needs_none(tmp_path):
    rc, text = _run_check(
        ["check", LOADCASES / "jackshaft.yaml", "--no-fe", "--no-report", "--quiet", "--out", tmp_path / "o"]
    )
    res = json.loads((tmp_path / "o" / "results.json").read_text())
    assert res["verdict"] == "pass" and res["remedies"] == [] and res["remedies_status"] == "not needed"


def test_first_page_text_stays_inside_the_margins(cvt, tmp_path):
    """pypdfium2's text page: every text rectangle of page 1 lies inside the left and right
    margins (0.6 in, 43.2 pt; 0.5 pt for the glyph boxes' rounding) and on the page."""
    pdfium = pytest.importorskip("pypdfium2")
    _, _, _, out = cvt
    pdf = pdfium.PdfDocument(str(out / "report.pdf"))
    page = pdf[0]
    page.render(scale=1).to_pil().save(tmp_path / "page1.png")  # the page renders
    tp = page.get_textpage()
    n = tp.count_rects()
    assert n > 20
    lo, hi = MARGIN * 72 - 0.5, (PAGE_W - MARGIN) * 72 + 0.5
    words = tp.get_text_range()
    assert "Remedies" in words and "every check" in words and "margin" in words
    for i in range(n):
        left, bottom, right, top = tp.get_rect(i)
        assert lo <= left and right <= hi, (i, tp.get_text_bounded(left, bottom, right, top))
        assert 0 <= bottom and top <= PAGE_H * 72


def test_compare_has_a_remedy_row(computed):
    """`compare`: each design's all-checks remedy in a row of the table and in compare.json."""
    from shaftfem.reporting.compare import table_rows
    from shaftfem.studies.compare import summarize

    passing = shaftfem.check(LOADCASES / "jackshaft.yaml", fe=False, remedies=True)
    recs = [summarize(passing, "jackshaft.yaml"), summarize(computed, "cvt_rear_axle.yaml")]
    every = next(r for r in computed.remedies if r.check == "all")
    assert recs[1]["remedy"]["fos"] == pytest.approx(every.fos, rel=1e-5)
    assert recs[1]["remedies"] and recs[0]["remedies_status"] == "not needed"
    row = next(r for r in table_rows({"designs": recs}) if r[0] == "remedy, every check")
    assert row[1] == "none needed" and "kg)" in row[2] and "50 x 3.5" in row[2]


def test_haigh_axes_hold_every_point(computed):
    """The axes of the Haigh diagram contain every operating point it draws (closed form here;
    the FE node in the slow test below)."""
    from shaftfem.reporting.figures import fig_haigh

    fig = fig_haigh(computed)
    ax = fig.axes[0]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    pts = [(ln.get_xdata()[0], ln.get_ydata()[0]) for ln in ax.lines if len(ln.get_xdata()) == 1]
    assert pts
    for x, y in pts:
        assert x0 <= x <= x1 and y0 <= y <= y1


@pytest.mark.slow
def test_fe_all_checks_remedy_is_confirmed_and_haigh_holds_the_fe_point(tmp_path):
    """With FE: the governing FE point (local strain n 0.258 at keyseat disc-a, the README's
    number) lies inside the Haigh axes; the all-checks remedy is confirmed with the FE stage on
    the coarse mesh and its FE checks are reported."""
    from shaftfem.reporting.figures import fig_haigh

    r = shaftfem.check(CVT, fe=True, remedies=True)
    fe = r.fatigue.fe
    ax = fig_haigh(r).axes[0]
    x, y = fe.sigma_m[fe.imin] / 1e6, fe.sigma_a[fe.imin] / 1e6
    assert ax.get_xlim()[0] <= x <= ax.get_xlim()[1] and ax.get_ylim()[0] <= y <= ax.get_ylim()[1]
    every = [m for m in r.remedies if m.check == "all"]
    assert len(every) == 1
    assert every[0].fe_checks and "FE" in every[0].method
    assert every[0].fe_passes == all(
        every[0].fe_checks[c.name] >= c.required for c in r.checks if c.name in every[0].fe_checks
    )


def test_a_long_verdict_banner_wraps_inside_the_margins(tmp_path):
    """Twelve failing checks with long names: the banner's list wraps, no text beyond the margins."""
    import dataclasses

    pdfium = pytest.importorskip("pypdfium2")
    from shaftfem.assess.verdict import Check
    from shaftfem.reporting.pdf import build_pages

    r = shaftfem.check(LOADCASES / "jackshaft.yaml", fe=False)
    many = tuple(Check(f"key hub group number {i} fatigue (DIN 743)", 0.5, 1.5) for i in range(12))
    r = dataclasses.replace(r, checks=r.checks + many)
    page = build_pages(r)[0]
    page.savefig(tmp_path / "p1.pdf")
    tp = pdfium.PdfDocument(str(tmp_path / "p1.pdf"))[0].get_textpage()
    rects = [tp.get_rect(i) for i in range(tp.count_rects())]
    assert min(x[0] for x in rects) >= MARGIN * 72 - 0.5
    assert max(x[2] for x in rects) <= (PAGE_W - MARGIN) * 72 + 0.5
    assert "number 11 fatigue" in tp.get_text_range()


def test_an_fe_confirmation_that_cannot_mesh_leaves_the_remedy_unconfirmed(computed, monkeypatch):
    # the coarse mesh of a grown design may keep a folded curved element (seen on the CVT axle's 60 mm
    # all-checks tube, rounded to the results' digits); the check's own result stands and the remedy says why.
    # The all-checks remedy is the module's (a copy: its note is written here), not searched again.
    import dataclasses

    import shaftfem.studies.remedy as remedy
    from shaftfem.assess.pipeline import run
    from shaftfem.fe.mesh import FoldedMesh

    a = run(shaftfem.load(CVT), fe=False)
    failing = [c.name for c in a.checks if not c.passed]
    rs = remedy._Remedies(a, False)
    best = dataclasses.replace(next(r for r in computed.remedies if r.check == "all"))
    assert best.design is not None and best.fe_checks is None

    def folded(*args, **kw):
        raise FoldedMesh("mesh has 1 folded elements (min scaled Jacobian -18.1)")

    monkeypatch.setattr(remedy.pipeline, "run", folded)
    out = remedy._confirm(rs, best, failing, [], lambda msg: None)
    assert out.fe_checks is None and out.fe_passes is None  # nothing claimed of the FE
    assert "not confirmed with FE: mesh has 1 folded elements" in out.note


def test_found_dimensions_are_on_the_drawing_grid(computed):
    """Every tube od, bore and key length a root-find found is a multiple of 0.01 mm (studies.remedy.GRID),
    so the remedy is one design, not its round-off: a root 1e-14 m off meshes differently, and the FE
    confirmation of the same design moved by 4-10 % between two runs before (README, Remedies). The
    continuous remedies of the CVT axle: tube od (static, bearing slope, fatigue), bore, key length."""
    from shaftfem.studies.remedy import GRID

    found = {"tube od": "od", "tube bore": "id", "key length": ".length"}  # the searched value (a tube od's
    # bore is K·od, derived)
    checked = 0
    for r in computed.remedies:
        for path, v in r.values.items():
            if r.kind in found and (path == found[r.kind] or path.endswith(found[r.kind])):
                assert abs(v / GRID - round(v / GRID)) < 1e-6, (r.kind, path, v)
                checked += 1
    assert checked >= 6  # three tube ods, a bore, two keyseat lengths
