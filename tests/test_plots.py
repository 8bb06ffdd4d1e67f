"""Plots of the three paper load cases (closed form, no FE): every figure renders, files are
300 dpi PNG + vector PDF, axes carry SI units, curves differ by dash pattern (greyscale
print), and the drawn data are the Result's numbers. Closed forms used for the criterion
lines and the S-N curve are derived in the tests from Shigley 9th ed. (eqs. 6-13 to 6-17,
6-45 to 6-48)."""

from __future__ import annotations

import dataclasses
import re

import numpy as np
import pytest
from conftest import LOADCASES
from matplotlib.figure import Figure
from PIL import Image

import shaftfem
from shaftfem.reporting import figures as plots
from shaftfem.strength.sn import TableCurve

CASES = ("manual_rear_axle", "jackshaft", "cvt_rear_axle")
UNIT = re.compile(r"\((mm|N|N·m|MPa|kg|cycles|°|-)\)")


@pytest.fixture(scope="module")
def paper_results() -> dict:
    return {c: shaftfem.check(LOADCASES / f"{c}.yaml", fe=False) for c in CASES}


def _all_figures(result) -> dict:
    first = next(iter(result.model.cases))
    figs = {
        "shaft": plots.fig_shaft(result),
        "haigh": plots.fig_haigh(result),
        "sn": plots.fig_sn(result),
        "fe3d": plots.fig_fe_3d(result, None, first),
        "fe_unrolled": plots.fig_fe_unrolled(result, None, first),
    }
    for c in result.model.cases:
        figs[f"diagrams_{c}"] = plots.fig_diagrams(result, c)
        figs[f"stress_{c}"] = plots.fig_stress(result, c)
    return figs


def _texts(fig) -> str:
    return " ".join(t.get_text() for t in fig.findobj(lambda a: hasattr(a, "get_text")))


# every figure at 300 dpi costs 4-7 CPU s a shaft: the jackshaft's in the fast run, all three with --runslow
@pytest.mark.parametrize("case", [c if c == "jackshaft" else pytest.param(c, marks=pytest.mark.slow) for c in CASES])
def test_every_plot_renders_as_300dpi_png_and_vector_pdf(paper_results, case, tmp_path):
    result = paper_results[case]
    with plots.style():
        figs = _all_figures(result)
    for stem, fig in figs.items():
        pdf, png = plots.save(fig, tmp_path, stem)
        w_in, h_in = fig.get_size_inches()
        with Image.open(png) as im:
            # 300 dpi: pixel size = inches x 300 (rounding by at most one pixel)
            assert abs(im.size[0] - w_in * 300) <= 1 and abs(im.size[1] - h_in * 300) <= 1, stem
            a = np.asarray(im.convert("L"))
            assert (a < 200).mean() > 0.002, f"{stem}: blank PNG"
        data = pdf.read_bytes()
        assert data.startswith(b"%PDF") and b"/Subtype /Image" not in data, f"{stem}: PDF not vector"


@pytest.mark.parametrize("case", CASES)
def test_fe_panels_say_what_was_not_run(paper_results, case):
    result = paper_results[case]
    assert not plots.fe_ran(result) and plots.surface_of(result) is None
    with plots.style():
        figs = _all_figures(result)
    for stem in ("fe3d", "fe_unrolled"):
        assert "3D FE not run (--no-fe)" in _texts(figs[stem])
    for c in result.model.cases:
        assert "3D FE not run (--no-fe)" in _texts(figs[f"stress_{c}"])


@pytest.mark.parametrize("case", CASES)
def test_axes_carry_si_units_and_greyscale_distinct_lines(paper_results, case):
    result = paper_results[case]
    with plots.style():
        figs = _all_figures(result)
    for stem, fig in figs.items():
        if stem in ("fe3d", "fe_unrolled"):
            continue  # "not run" panels have no axes to label
        for ax in fig.axes:
            if not ax.axison:
                continue
            if stem != "shaft":
                assert UNIT.search(ax.get_ylabel()), f"{stem}: y label {ax.get_ylabel()!r} has no unit"
            if ax.get_xlabel():
                assert UNIT.search(ax.get_xlabel()), f"{stem}: x label {ax.get_xlabel()!r} has no unit"
            # data curves (more than 2 points) must differ by dash pattern or width, not colour only
            styles = [
                (str(ln.get_linestyle()), ln.get_linewidth())
                for ln in ax.get_lines()
                if len(ln.get_xdata()) > 2 and ln.get_label() and not ln.get_label().startswith("_")
            ]
            assert len(styles) == len(set(styles)), f"{stem}: two curves share a dash pattern: {styles}"


def test_diagrams_draw_the_results_arrays_and_mark_the_critical_sections(paper_results):
    result = paper_results["cvt_rear_axle"]
    res = result.to_dict()
    for case in result.model.cases:
        cs = result.statics.cases[case]
        crit = result.closed.cases[case].critical()
        with plots.style():
            fig = plots.fig_diagrams(result, case)
        ax_m = fig.axes[1]
        lines = {ln.get_label(): ln for ln in ax_m.get_lines()}
        np.testing.assert_array_equal(lines["|M| resultant"].get_ydata(), cs.M)  # N·m
        np.testing.assert_array_equal(lines["Mz (x-y plane)"].get_xdata(), cs.x * 1e3)  # m -> mm
        marks = [ln.get_xdata()[0] for ln in fig.axes[0].get_lines() if ln.get_label().startswith("A:")]
        assert marks == [crit.x * 1e3]
        # the printed stress is the results file's, at the printed precision
        legend = " ".join(t.get_text() for t in fig.legends[0].get_texts())
        assert f"{res['cases'][case]['critical']['sigma_von_mises_MPa']:.2f} MPa" in legend


def test_criterion_lines_are_shigleys():
    Se, Sut, Sy = 100.0, 400.0, 300.0
    f = plots.criterion_line
    # Goodman and Soderberg: straight from (0, Se) to (Sut, 0) and (Sy, 0)
    assert f("goodman", Se, Sut, Sy, np.array([0.0, 200.0, 400.0])) == pytest.approx([100, 50, 0])
    assert f("soderberg", Se, Sut, Sy, np.array([150.0])) == pytest.approx([50])
    # Gerber parabola: σa = Se (1 - (σm/Sut)²) -> 75 at Sut/2; ASME ellipse: 80 at 0.6 Sy
    assert f("gerber", Se, Sut, Sy, np.array([200.0])) == pytest.approx([75])
    assert f("asme-elliptic", Se, Sut, Sy, np.array([180.0])) == pytest.approx([80])


def test_sn_curve_follows_the_stage_parameters(paper_results):
    result = paper_results["cvt_rear_axle"]
    f = result.fatigue
    curve, Sut = f.curve, result.model.material.Sut / 1e6
    assert curve.kind == "shigley"
    S = plots.sn_curve(curve, np.array([1.0, 1e3 * (1 - 1e-12), 1e3, 1e6, 1e7]))
    assert S[0] == pytest.approx(Sut)  # eq. 6-17 at N = 1: Sut
    assert S[1] == pytest.approx(curve.f * Sut, rel=1e-9)  # eq. 6-17 just below 10³: f·Sut
    # from 10³ on, the Basquin line a·N^b meets f·Sut: the curve is continuous at 10³
    assert S[2] == pytest.approx(curve.f * Sut, rel=1e-9)
    assert S[3] == S[4] == curve.endurance / 1e6
    # ... and it is the line the results file prints (a, b rounded to 0.01 MPa and 1e-5: 2e-4)
    sn = result.to_dict()["fatigue"]["sn"]
    assert S[2] == pytest.approx(sn["a_MPa"] * 1e3 ** sn["b"], rel=2e-4)
    assert S[3] == pytest.approx(sn["endurance_MPa"], abs=0.005)
    # a local-strain life (issue 23) is not a point of the S-N line: it is marked as a line at that life
    # (notch: full: the closed form's root yields since issue 28's thin-wall estimate only with Kf = Kt)
    m = result.model
    ls = shaftfem.check(dataclasses.replace(m, fatigue=dataclasses.replace(m.fatigue, notch="full")), fe=False)
    assert ls.fatigue.life_method == "local-strain"
    with plots.style():
        fig = plots.fig_sn(ls)
    mark = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("local-strain life")][0]
    assert mark.get_xdata()[0] == ls.fatigue.life_cycles
    assert not [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("life point")]
    # a stress-life life lies on the curve: S(life) is the life's amplitude
    sl = shaftfem.check(dataclasses.replace(m, fatigue=dataclasses.replace(m.fatigue, life="stress-life")), fe=False)
    life = sl.fatigue.life_cycles
    assert isinstance(life, float) and np.isfinite(life)
    with plots.style():
        fig = plots.fig_sn(sl)
    pt = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("life point")][0]
    assert pt.get_xdata()[0] == life
    assert pt.get_ydata()[0] == pytest.approx(plots.sn_curve(curve, np.array([life]))[0], rel=1e-9)


def test_sn_table_is_log_log_flat_beyond_its_end_and_extended_below_its_start():
    curve = TableCurve(cycles=(1e3, 1e6), amplitude=(400e6, 100e6))
    S = plots.sn_curve(curve, np.array([10.0, 1e3, 10**4.5, 1e6, 1e8]))
    assert S[1] == pytest.approx(400) and S[3] == pytest.approx(100) and S[4] == pytest.approx(100)
    assert S[2] == pytest.approx(200)  # log-log midpoint of 400 and 100
    assert S[0] == pytest.approx(400 * 4 ** (2 / 3))  # the first segment, two decades on


def test_haigh_points_are_the_results_sections_with_twins_merged(paper_results):
    result = paper_results["cvt_rear_axle"]
    pts = plots.governing_points(result)
    assert pts[0].fos == result.fatigue.fos
    assert pts[0].label == "keyseat disc-a/b"  # disc-a and disc-b (180° apart) coincide
    assert pts[0].names == ["keyseat disc-a", "keyseat disc-b"]
    with plots.style():
        fig = plots.fig_haigh(result)
    gov = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("keyseat disc-a/b")][0]
    s = pts[0].section
    assert gov.get_xdata()[0] == s.sigma_m / 1e6 and gov.get_ydata()[0] == s.sigma_a / 1e6
    # the load line of the governing point ends on the chosen (Goodman) line: n·(σm, σa) on it
    ll = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("load line")][0]
    xe, ye = ll.get_xdata()[1], ll.get_ydata()[1]
    Se = result.fatigue.Sf / 1e6
    Sut = result.model.material.Sut / 1e6
    assert ye == pytest.approx(Se * (1 - xe / Sut), rel=1e-9)


def test_subfigure_drawing(paper_results):
    """The report places figures in SubFigures of an A4 page: every plot accepts one."""
    result = paper_results["jackshaft"]
    page = Figure(figsize=(8.27, 11.69), layout="constrained")
    subs = page.subfigures(3, 1)
    with plots.style():
        plots.fig_shaft(result, subs[0])
        plots.fig_haigh(result, subs[1])
        plots.fig_sn(result, subs[2])
        page.canvas.draw()
    assert len(page.axes) >= 3


@pytest.mark.slow
def test_surface_of_the_result_is_the_stress_vtu_surface(tmp_path, jackshaft_coarse):
    """The surface built from the Result's FE field (no file) is the one stress.vtu gives: same
    faces, points in mm, and the file's von Mises and fatigue fields under the file's names at
    the surface's nodes (the von Mises only there: NaN at the nodes inside)."""
    from shaftfem.output.vtu import write_vtu

    result = jackshaft_coarse
    write_vtu(tmp_path / "stress.vtu", result.model, result.fe_field, extra_point_data=result.fatigue.node_fields)
    s, f = plots.surface_of(result), plots.read_surface(tmp_path / "stress.vtu", result)
    np.testing.assert_array_equal(s.tris, f.tris)
    np.testing.assert_array_equal(s.fine, f.fine)
    np.testing.assert_allclose(s.points, result.fe_field.nodes * 1e3)
    np.testing.assert_allclose(s.points, f.points)
    names = {f"{c}/von_mises_MPa" for c in result.model.cases}
    assert names | set(result.fatigue.node_fields) == set(s.data)
    on = np.unique(s.fine)
    for k, v in s.data.items():  # the file holds float32
        finite = np.isfinite(v[on])
        assert np.array_equal(finite, np.isfinite(f.data[k][on]))  # NaN (no value) at the same nodes
        scale = np.abs(v[on][finite]).max() if finite.any() else 0.0
        np.testing.assert_allclose(v[on], f.data[k][on], rtol=1e-6, atol=1e-5 * scale)
    for k in names:
        assert np.isnan(np.delete(s.data[k], on)).all() and np.isfinite(s.data[k][on]).all()
    fe = result.fe_cases
    case = max(fe, key=lambda c: fe[c].max_von_mises)
    assert np.nanmax(s.data[f"{case}/von_mises_MPa"][np.unique(s.fine)]) == pytest.approx(
        fe[case].max_von_mises / 1e6, rel=1e-9
    )
    xs, L = s.points[s.tris, 0], result.model.shaft.length * 1e3
    assert not np.any(np.isclose(xs, 0.0).all(1) | np.isclose(xs, L).all(1))  # no end faces
