"""FE parts of the plots and the report, on a synthetic FE field: a structured tetrahedral tube
with the CVT axle's dimensions (880 mm, 32/25 mm) and its four keyseats cut half-way through
the wall, carrying a stress that is smooth plus one hot spot of known place and value, put into
the closed-form Result of the CVT axle with FE case results and an FE fatigue check made to match.
Everything the FE figures and tables show can then be checked against what was put in.
The real 3D stage's output is checked by the slow test at the end."""

from __future__ import annotations

import copy
import dataclasses
import math
import re

import numpy as np
import pytest
from conftest import LOADCASES
from pdftools import pdf_text

import shaftfem
from shaftfem.assess.fatigue import FEFatigue
from shaftfem.fe.crosscheck import CrossCheck, FECase, KeyseatPeak
from shaftfem.fe.field import COMPONENTS, FEField
from shaftfem.reporting import figures as plots
from shaftfem.reporting import pdf as report
from shaftfem.reporting.early import EarlyFigures, early_figure

OD, ID, L = 32.0, 25.0, 880.0
HOT = {"x": 700.0, "deg": 9.0}  # hot spot: disc-a keyseat (angle 0), near its end and floor edge
HOT_MPA = 250.0


def tube(nx=176, nt=72, keyseats=()):
    """Nodes (m) and 4-node tets of a 2-layer tube; keyseats (x, length, width, angle deg) cut
    the outer layer. Hexes are split into 6 tets along their 0-6 diagonal, which is consistent
    between neighbours, so shared faces match."""
    xs = np.linspace(0, L, nx + 1)
    th = np.linspace(0, 2 * np.pi, nt, endpoint=False)
    rs = np.array([ID / 2, (ID + OD) / 4, OD / 2])
    X, T, R = np.meshgrid(xs, th, rs, indexing="ij")
    pts = np.stack([X, R * np.cos(T), R * np.sin(T)], -1).reshape(-1, 3)

    def nid(i, j, k):
        return (i * nt + j % nt) * 3 + k

    i, j, k = np.meshgrid(np.arange(nx), np.arange(nt), np.arange(2), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()
    keep = np.ones(i.size, bool)
    xc, tc = (xs[i] + xs[i + 1]) / 2, th[j] + np.pi / nt
    for x0, ln, w, ang in keyseats:
        half = math.asin(w / OD)
        dth = np.angle(np.exp(1j * (tc - math.radians(ang))))
        keep &= ~((k == 1) & (np.abs(xc - x0) < ln / 2) & (np.abs(dth) < half + np.pi / nt))
    i, j, k = i[keep], j[keep], k[keep]
    v = np.stack(
        [
            nid(i, j, k),
            nid(i + 1, j, k),
            nid(i + 1, j + 1, k),
            nid(i, j + 1, k),
            nid(i, j, k + 1),
            nid(i + 1, j, k + 1),
            nid(i + 1, j + 1, k + 1),
            nid(i, j + 1, k + 1),
        ],
        1,
    )
    split = [[0, 1, 2, 6], [0, 2, 3, 6], [0, 3, 7, 6], [0, 7, 4, 6], [0, 4, 5, 6], [0, 5, 1, 6]]
    tets = np.concatenate([v[:, s] for s in split])
    return pts / 1e3, tets


@dataclasses.dataclass
class SyntheticField(FEField):
    """An FE field whose every case carries the given uniaxial stress σxx (Pa): von Mises = |σxx|."""

    sigma_xx: np.ndarray | None = None

    def stress(self, case, rotate: float = 0.0, parts: tuple[str, ...] = COMPONENTS, nodes=None) -> np.ndarray:
        s = np.zeros((len(self.nodes), 6))
        s[:, 0] = self.sigma_xx
        return s if nodes is None else s[nodes]


def fos_txt(v) -> str:
    return f"{v:.0f}" if abs(v) >= 100 else f"{v:#.3g}"


@pytest.fixture(scope="module")
def fe_made(tmp_path_factory):
    """(Result with a synthetic FE field, FE case results and FE fatigue check; output folder;
    the hot spot, mm) for the CVT axle."""
    result = shaftfem.check(LOADCASES / "cvt_rear_axle.yaml", fe=False)
    shaft = result.model.shaft
    ks = [(k.x * 1e3, k.length * 1e3, k.width * 1e3, math.degrees(k.angle)) for k in shaft.keyseats]
    pts, tets = tube(keyseats=ks)
    P = pts * 1e3
    used = np.unique(tets)
    r = np.hypot(P[:, 1], P[:, 2])
    th = np.degrees(np.arctan2(P[:, 2], P[:, 1]))
    d = np.hypot(P[:, 0] - HOT["x"], np.radians(th - HOT["deg"]) * r)
    base = 20.0 + 30.0 * P[:, 0] / L
    field = base + (HOT_MPA - base) * np.exp(-((d / 2.0) ** 2))  # von Mises, MPa
    hot = used[np.argmax(field[used])]
    outer = np.isclose(r, OD / 2) | (np.isclose(r, (ID + OD) / 4) & (np.abs(P[:, 0] - 440) > 200))
    surface = np.intersect1d(np.nonzero(outer)[0], used)
    info = {"nodes": len(P), "elements": len(tets), "dofs": 3 * len(P), "order": 1, "preset": "synthetic"}
    result.fe_field = SyntheticField(nodes=pts, surface=surface, info=info, cells=tets, sigma_xx=field * 1e6)
    fe_cases = {}
    for c in result.model.cases:
        st = result.closed.cases[c]
        x_mm, vm_mpa = st.x * 1e3, st.sigma_vm / 1e6
        feats = {}
        for k in shaft.keyseats:
            near = used[np.abs(P[used, 0] - k.x * 1e3) < k.length * 1e3 / 2 + 5]
            near = near[np.cos(np.radians(th[near]) - k.angle) > 0.5]
            j = near[np.argmax(field[near])]
            nom = float(np.interp(k.x * 1e3, x_mm, vm_mpa))
            feats[k.name] = KeyseatPeak(
                k.name,
                field[j] * 1e6,
                tuple(pts[j]),
                nom * 1e6,
                field[j] / nom if nom else None,
                3.615,
                2.14,
                3.0,
                "synthetic",
            )
        cc = []
        for x in (125.0, 440.0, 755.0):
            cf = float(np.interp(x, x_mm, vm_mpa))
            cc.append(CrossCheck(x / 1e3, cf * 1.012e6, cf * 1e6, 0.012, cf * 1.02e6, -0.008))
        fe_cases[c] = FECase(field[hot] * 1e6, tuple(pts[hot]), field[hot] * 1e6, {}, feats, tuple(cc))
    result.fe_cases = fe_cases
    # fatigue over the outer surface nodes, lowest at the hot spot; its node field NaN off them
    nodes = surface
    fos = 3.0 - 2.0 * np.exp(-((d[nodes] / 2.0) ** 2))
    zone = ["keyseat disc-a" if abs(P[i, 0] - HOT["x"]) < 30 else "plain section" for i in nodes]
    sa = 60e6 / fos
    fe = FEFatigue(
        nodes=nodes,
        sigma_a=sa,
        sigma_m=0.5 * sa,
        sigma_max=1.5 * sa,
        fos=fos,
        fos_yield=2 * fos,
        life=np.full(nodes.size, np.inf),
        Sf=np.full(nodes.size, 180e6),
        zone=zone,
        coords=pts[nodes],
    )
    fos_field = np.full(len(P), np.nan)
    fos_field[nodes] = fos
    result.fatigue = dataclasses.replace(result.fatigue, fe=fe, node_fields={plots.FOS_FIELD: fos_field})
    out = tmp_path_factory.mktemp("fe")
    return result, out, P[hot]


def test_surface_is_outer_and_keyseat_faces_in_mm(fe_made):
    result, out, hot = fe_made
    s = plots.surface_of(result)
    assert s.points[:, 0].max() == pytest.approx(L)  # field in m, surface in mm
    rc = s.radius[s.tris].mean(1)
    assert rc.min() > ID / 2 + 0.5  # no bore faces
    xs = s.points[s.tris, 0]
    assert not np.any(np.all(np.isclose(xs, 0.0), axis=1) | np.all(np.isclose(xs, L), axis=1))  # no end faces
    floor = np.isclose(s.radius[s.tris], (ID + OD) / 4).all(1)
    assert floor.any()  # the keyseat floors are part of the surface
    assert np.all(np.abs(s.points[s.tris[floor], 0].mean(1) - 440) > 200)  # ... and only at the keyseats


def test_unrolled_map_marks_the_hot_spot_where_it_is(fe_made):
    result, out, hot = fe_made
    s = plots.surface_of(result)
    with plots.style():
        fig = plots.fig_fe_unrolled(result, s, "braking")
    axes = [a for a in fig.axes if a.get_title(loc="left").startswith("keyseat disc-a")]
    assert len(axes) == 1
    star = [ln for ln in axes[0].get_lines() if ln.get_marker() == "*"][0]
    assert star.get_xdata()[0] == pytest.approx(hot[0])
    assert star.get_ydata()[0] == pytest.approx(math.degrees(math.atan2(hot[2], hot[1])))
    f = result.fe_cases["braking"].features["disc-a"]
    assert f"peak {f.max_von_mises / 1e6:.1f} / nominal {f.nominal_von_mises / 1e6:.1f} MPa" in axes[0].get_title(
        loc="left"
    )
    assert f"k_FE {f.k_fe:.2f}" in axes[0].get_title(loc="left")


def test_fatigue_fos_map_marks_the_lowest_node(fe_made):
    result, out, hot = fe_made
    s = plots.surface_of(result)
    with plots.style():
        fig = plots.fig_fe_unrolled(result, s, "braking", ["disc-a"], quantity="fatigue_fos")
    ax = fig.axes[0]
    star = [ln for ln in ax.get_lines() if ln.get_marker() == "*"][0]
    assert star.get_xdata()[0] == pytest.approx(hot[0])
    fos = result.fatigue.fe.min_fos
    assert f"minimum {fos:#.3g} at keyseat disc-a" in fig._suptitle.get_text()


def test_3d_view_and_stress_overlay_show_the_results_values(fe_made):
    result, out, hot = fe_made
    s = plots.surface_of(result)
    fe = result.fe_cases["braking"]
    with plots.style():
        fig3 = plots.fig_fe_3d(result, s, "braking")
        figs = plots.fig_stress(result, "braking")
        fig3.canvas.draw()
    texts = " ".join(t.get_text() for t in fig3.findobj(lambda a: hasattr(a, "get_text")))
    assert f"max {fe.max_von_mises / 1e6:.1f} MPa" in texts
    assert "not run" not in texts
    ax = figs.axes[0]
    cc = [ln for ln in ax.get_lines() if ln.get_label().startswith("FE surface max")][0]
    assert list(cc.get_xdata()) == pytest.approx([p.x * 1e3 for p in fe.cross_check])
    assert list(cc.get_ydata()) == pytest.approx([p.fe_von_mises / 1e6 for p in fe.cross_check])
    peaks = [ln for ln in ax.get_lines() if ln.get_label().startswith("FE peak near keyseat")][0]
    assert sorted(peaks.get_ydata()) == pytest.approx(sorted(v.max_von_mises / 1e6 for v in fe.features.values()))


@pytest.fixture(scope="module")
def fe_report(fe_made):
    """The report of the synthetic FE result, drawn once (its own figures, no early job): the
    folder, and the Result it was written from."""
    result, out, _ = fe_made
    result = dataclasses.replace(result, files={})
    report.write_report(result, out)
    return out, result


def test_report_with_fe_has_the_cross_check_and_contours(fe_report):
    out, result = fe_report
    text = re.sub(r"[ \t]+", " ", pdf_text(out / "report.pdf"))
    assert "3D FE not run" not in text
    for fe in result.fe_cases.values():
        assert f"{fe.max_von_mises / 1e6:.2f}" in text
        for p in fe.cross_check:
            assert f"{p.fe_von_mises / 1e6:.2f}" in text and f"{p.closed_form_von_mises / 1e6:.2f}" in text
        for f in fe.features.values():
            assert f"{f.max_von_mises / 1e6:.2f}" in text and f"{f.k_fe:.3g}" in text
    assert "+1.20 %" in text  # rel_error 0.012 printed in per cent
    assert f"{result.fe_field.info['elements']:,}" in text
    ffe = result.fatigue.fe
    assert f"FE surface check: FOS {fos_txt(ffe.min_fos)}" in text
    assert f"over {ffe.nodes.size:,} surface nodes" in text
    stems = {p.stem for p in (out / "plots").glob("*.pdf")}
    assert {"fe_surface_acceleration", "fe_keyseats_acceleration"} & stems or {
        "fe_surface_braking",
        "fe_keyseats_braking",
    } & stems
    assert "fe_fatigue_keyseats" in stems


@pytest.mark.slow
def test_report_of_a_real_fe_run(jackshaft_coarse, jackshaft_coarse_report):
    """`check` with the 3D stage (coarse mesh, the jackshaft: the smallest paper shaft) and
    `report` (the session's, tests/conftest.py): the report reads the real FE results and field."""
    files, res, out = jackshaft_coarse_report
    result = jackshaft_coarse
    assert files["report"] == out / "report.pdf"
    assert all("fe" in c for c in res["cases"].values())
    text = re.sub(r"[ \t]+", " ", pdf_text(out / "report.pdf"))
    assert "3D FE not run" not in text
    for cres in res["cases"].values():
        fe = cres["fe"]
        assert f"{fe['max_von_mises_MPa']:.2f}" in text
        for p in fe["cross_check"]:
            assert f"{p['fe_von_mises_MPa']:.2f}" in text
        for f in fe["features"].values():
            assert f"{f['max_von_mises_MPa']:.2f}" in text
    assert f"{res['mesh']['elements']:,}" in text
    case = max(res["cases"], key=lambda c: res["cases"][c]["fe"]["max_von_mises_MPa"])
    for stem in (f"fe_surface_{case}", f"fe_keyseats_{case}"):
        assert (out / "plots" / f"{stem}.pdf").is_file()
    s = plots.surface_of(result)
    v = s.data[f"{case}/von_mises_MPa"]
    # the surface drawn in the close-ups (mid-side nodes included) holds the FE maximum the results report
    assert float(np.nanmax(v[np.unique(s.fine)])) == pytest.approx(
        res["cases"][case]["fe"]["max_von_mises_MPa"], rel=1e-6
    )


def test_report_of_a_field_without_cells_still_builds_and_says_so(fe_made, tmp_path):
    """An FE field that carries no mesh cells has no surface to draw: the contours are left out
    (the report says so), the FE tables stay."""
    result = copy.copy(fe_made[0])
    result.fe_field = dataclasses.replace(result.fe_field, cells=None)
    result.files = {}
    assert plots.surface_of(result) is None
    report.write_report(result, tmp_path, plot_files=False)
    text = re.sub(r"\s+", " ", pdf_text(tmp_path / "report.pdf"))
    assert "the FE field carries no mesh cells: FE contours left out" in text
    assert "FE von Mises contour: the FE field has no surface to draw." in text
    assert f"{result.fe_cases['braking'].max_von_mises / 1e6:.2f}" in text  # the FE tables stay


def _figure_streams(pdf_path):
    """A figure PDF's drawing: its page's content stream and every XObject's data (the
    rasterised contours), without the file's metadata (creation date)."""
    from pypdf import PdfReader

    page = PdfReader(pdf_path).pages[0]
    xo = page["/Resources"].get("/XObject", {})
    return page.get_contents().get_data(), {k: xo[k].get_object().get_data() for k in xo}


def _at_fe_stage(result):
    """The Result as ``check``'s ``on_stage("fe")`` hands it over: FE field and FE case results
    final, fatigue, duty, static checks and the verdict's checks not yet computed."""
    return dataclasses.replace(
        result, fatigue=None, duty=None, static=(), checks=(), warnings=[], racing_life=None, files={}
    )


# the forked job (what `check` runs) in the fast run; the in-process one too with --runslow (11 CPU s)
@pytest.mark.parametrize("fork", [True, pytest.param(False, marks=pytest.mark.slow)], ids=["forked", "no-fork"])
def test_early_figures_are_the_figures_the_report_draws(fe_made, fe_report, tmp_path, monkeypatch, fork):
    """The figures EarlyFigures draws from the result at the FE stage (the shaft, the stress plots,
    the FE von Mises contours) are, drawing for drawing, the ones the report draws from the final
    result; the report takes them and draws the rest (the diagrams mark the fatigue section, the
    FOS map and the Haigh and S-N plots show fatigue). Without fork the job draws them here."""
    if not fork:
        monkeypatch.setenv("SHAFTFEM_REPORT_PARALLEL", "0")
    result = dataclasses.replace(fe_made[0], files={})
    job = EarlyFigures(_at_fe_stage(result))
    assert job.job.started is fork
    tmp = job.folder
    report.write_report(result, tmp_path / "early", early=job)
    plain = fe_report[0]  # the same result's report, drawn by itself
    assert not tmp.exists()  # the job's folder is cleaned up
    stems = sorted(p.stem for p in (plain / "plots").glob("*.pdf"))
    assert stems == sorted(p.stem for p in (tmp_path / "early" / "plots").glob("*.pdf"))
    early = [s for s in stems if early_figure(s)]
    peak = max(result.fe_cases, key=lambda c: result.fe_cases[c].max_von_mises)
    assert set(early) == {"shaft", f"fe_surface_{peak}", f"fe_keyseats_{peak}"} | {
        f"stress_{c}" for c in result.model.cases
    }
    assert "fe_fatigue_keyseats" in stems and not early_figure("fe_fatigue_keyseats")
    for s in stems:
        assert _figure_streams(tmp_path / "early" / "plots" / f"{s}.pdf") == _figure_streams(
            plain / "plots" / f"{s}.pdf"
        ), s


def test_early_figures_of_other_png_setting_are_not_used(fe_made, tmp_path):
    """A job started with PNGs given to a report without them (or the reverse) is waited for and
    dropped: the report draws its figures itself, as asked."""
    result = dataclasses.replace(fe_made[0], files={})
    job = EarlyFigures(_at_fe_stage(result), png=True)
    report.write_report(result, tmp_path, early=job)
    assert not job.folder.exists()
    assert (tmp_path / "plots" / "shaft.pdf").is_file() and not list((tmp_path / "plots").glob("*.png"))
