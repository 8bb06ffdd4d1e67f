"""Figures of a check's :class:`~shaftfem.output.results.Result`, for the report and for files.

Every figure is drawn from the Result's typed stage outputs (SI units; converted to display
units, mm and MPa, only where a number is plotted or printed): no stage is re-run and no
reported number is recomputed here. The FE contours are drawn from the Result's FE field
(:func:`surface_of`). Curves that are definitions (a criterion line through Se and Sut, the
S-N curve) are drawn from the stage's parameters.

Each ``fig_*`` function draws into ``fig`` (a matplotlib Figure or SubFigure, so the report
can place it on an A4 page) or into a new Figure of the standard size, and returns it.
Nothing here touches pyplot or the global backend: figures are plain ``Figure`` objects,
which keeps the package usable from scripts, notebooks and the CLI alike.

Style: one rc set (``STYLE``), SI units on every axis, line styles and grey levels that
stay apart in greyscale print (colour is a bonus, never the only cue).
"""

from __future__ import annotations

import math
import textwrap
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from cycler import cycler
from matplotlib import rc_context
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrowPatch, Polygon, Rectangle

from shaftfem.fe.field import von_mises
from shaftfem.output.fmt import f_fos, shown
from shaftfem.output.fmt import fixed as fmt
from shaftfem.output.vtu import read_vtu
from shaftfem.strength.criteria import CRITERIA, mean_factor
from shaftfem.strength.strainlife import damage_parameter_at, notch_range

if TYPE_CHECKING:
    from shaftfem.assess.fatigue import SectionCheck
    from shaftfem.output.results import Result

# Okabe-Ito colours, ordered so that neighbours also differ in luminance; each has its own
# dash pattern, so a greyscale print keeps the curves apart.
INK = "#000000"
COLORS = ("#000000", "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")
DASHES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 1)), (0, (8, 2)))
CRIT_COLOR = "#D55E00"  # critical-section markers
CMAP = "viridis"  # monotonic in luminance: reads in greyscale
WIDTH = 7.0  # in: A4 text width (report margins 0.6 in)
RASTER_DPI = 200  # PDFs: resolution of the rasterized FE contour layers (the rest is vector)

STYLE = {
    "font.family": "DejaVu Sans",
    "font.size": 8,
    "axes.titlesize": 9,
    "axes.titleweight": "bold",
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "legend.framealpha": 0.9,
    "legend.edgecolor": "0.6",
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "axes.grid": True,
    "grid.color": "0.85",
    "grid.linewidth": 0.5,
    "axes.linewidth": 0.7,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.prop_cycle": cycler(color=COLORS[:6], linestyle=DASHES[:6]),
    "lines.linewidth": 1.2,
    # Type 3 fonts (matplotlib's default): text stays text with a Unicode map (pdftotext and
    # pypdf read it), and it is 2x faster to write than Type 42, whose subsetting dominates
    "pdf.fonttype": 3,
    "savefig.dpi": 300,
    "figure.dpi": 100,
    "image.cmap": CMAP,
    "mathtext.fontset": "dejavusans",
}


@contextmanager
def style():
    with rc_context(STYLE):
        yield


def _new(fig, h: float, w: float = WIDTH):
    return fig if fig is not None else Figure(figsize=(w, h), layout="constrained")


def save(fig, out_dir: Path, stem: str, png: bool = True) -> list[Path]:
    """Write ``stem``.pdf (vector) into out_dir and, with ``png``, ``stem``.png (300 dpi).

    The layout is solved once (for the first file) and then frozen for the second."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    pdf = out_dir / f"{stem}.pdf"
    with style():
        paths = [pdf]
        if png:
            paths.append(out_dir / f"{stem}.png")
            fig.savefig(paths[1], dpi=300, pil_kwargs={"compress_level": 1})  # zlib level 1: 5x faster, files +40 %
            fig.set_layout_engine("none")
        fig.savefig(pdf, dpi=RASTER_DPI)
    return paths


def not_run(ax, text: str) -> None:
    """An empty panel that says what was not run and why."""
    ax.set_axis_off()
    ax.text(
        0.5,
        0.5,
        text,
        ha="center",
        va="center",
        transform=ax.transAxes,
        fontsize=9,
        color="0.25",
        bbox=dict(boxstyle="round,pad=0.6", fc="0.96", ec="0.6", lw=0.6),
        wrap=True,
    )


def fe_ran(result: Result) -> bool:
    """The 3D FE stage ran (the Result carries its field)."""
    return result.fe_field is not None


def fe_absent_text(result: Result) -> str:
    return "3D FE not run (--no-fe)" if not fe_ran(result) else "no FE data for this item"


def _fe_case(result: Result, case: str):
    """The FE stage's :class:`~shaftfem.fe.crosscheck.FECase` of a case, or None."""
    return (result.fe_cases or {}).get(case)


def _fos_val(v):
    """A typed safety factor as the results file prints it to f_fos: inf -> 'infinite', NaN -> None."""
    return shown(v)


# ---------------------------------------------------------------- shaft drawing


def _load_table(result: Result) -> dict:
    """name -> {x, width (mm), cases: {case: Load}} from the model's cases (one seat per name)."""
    out: dict = {}
    for case in result.model.cases.values():
        for ld in case.loads:
            d = out.setdefault(ld.name, {"x": ld.x * 1e3, "width": ld.width * 1e3, "cases": {}})
            d["cases"][case.name] = ld
    return out


def shaft_extent(result: Result):
    """(length, largest outer diameter) of the shaft, mm."""
    sh = result.model.shaft
    return sh.length * 1e3, max(s.od for s in sh.segments) * 1e3


def _segment_at_mm(shaft, x_mm: float):
    """The first segment whose [x0, x1] holds x (mm), else the first segment (as drawn)."""
    return next((s for s in shaft.segments if s.x0 * 1e3 <= x_mm <= (s.x0 + s.length) * 1e3), shaft.segments[0])


def fig_shaft(result: Result, fig=None):
    """Shaft drawn to scale: upper half in section (hatched wall, bore), lower half in view with
    the bore as hidden lines; keyseats, bearings (triangles, axial bearing marked), hub seats and
    the loads (arrows for Fy, circled dot/cross for Fz, a curved arrow for torque) with names."""
    model = result.model
    sh = model.shaft
    L, D = shaft_extent(result)
    mass = sh.volume() * model.material.density
    u = max(D, L / 26.0)  # annotation unit (mm): scales with the drawing
    fig = _new(fig, h=min(4.2, max(2.4, WIDTH * 7.2 * u / (L + 2 * u))))
    ax = fig.add_subplot()
    ax.set_aspect("equal", adjustable="box")
    ax.grid(False)
    for sp in ("left", "top", "right"):
        ax.spines[sp].set_visible(False)
    ax.set_yticks([])
    ax.set_xlabel("x (mm)")
    ax.set_title(f"Shaft (to scale): {sh.name}, L = {fmt(L, 1)} mm, mass {fmt(mass, 3)} kg")

    for s in sh.segments:
        x0, ln, ro, ri = s.x0 * 1e3, s.length * 1e3, s.od * 1e3 / 2, s.id * 1e3 / 2
        ax.add_patch(Rectangle((x0, ri), ln, ro - ri, fc="0.88", ec=INK, lw=0.8, hatch="////"))  # wall, cut
        ax.add_patch(Rectangle((x0, -ro), ln, ro, fc="0.96", ec=INK, lw=0.8))  # lower half, view
        if ri > 0:
            ax.plot([x0, x0 + ln], [-ri, -ri], color=INK, lw=0.6, ls=(0, (4, 2)))  # bore, hidden
        lab = f"Ø{s.od * 1e3:g}" + (f" / Ø{s.id * 1e3:g}" if ri > 0 else "")
        ax.text(x0 + ln / 2, -ro - 0.35 * u, lab, ha="center", va="top", fontsize=7)
    ax.plot([-0.03 * L, 1.03 * L], [0, 0], color="0.3", lw=0.6, ls=(0, (10, 3, 2, 3)))  # centre line

    # keyseats: at the top/bottom edge when they face up/down, as an outline when they face the reader
    by_x: dict = {}
    for k in sh.keyseats:
        ro = _segment_at_mm(sh, k.x * 1e3).od * 1e3 / 2
        a = k.angle or 0.0
        kx, kl, kw, kd = k.x * 1e3, k.length * 1e3, k.width * 1e3, k.depth * 1e3
        x0 = kx - kl / 2
        if abs(math.cos(a)) >= 0.5:
            sgn = 1 if math.cos(a) > 0 else -1
            y = ro - kd if sgn > 0 else -ro
            ax.add_patch(Rectangle((x0, y), kl, kd, fc="white", ec=INK, lw=0.8, zorder=3))
        else:
            ax.add_patch(
                Rectangle(
                    (x0, -kw / 2), kl, kw, fc="white", ec=INK, lw=0.8, ls="--" if math.sin(a) < 0 else "-", zorder=3
                )
            )
        by_x.setdefault(round(kx, 3), []).append(k.name)
    for x, names in by_x.items():
        ax.annotate(
            _join_names(names),
            (x, 0),
            xytext=(x, 0),
            ha="center",
            va="center",
            fontsize=6,
            style="italic",
            zorder=4,
            bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8),
        )

    # bearings below, hub seats and loads above
    top = D / 2
    for sup in model.supports:
        x, w = sup.x * 1e3, sup.width * 1e3
        yb = -_segment_at_mm(sh, x).od * 1e3 / 2
        xa, xb = max(0.0, x - w / 2), min(L, x + w / 2)
        ax.add_patch(Rectangle((xa, yb - 0.12 * u), xb - xa, 0.12 * u, fc="0.5", ec=INK, lw=0.5))
        tri = [(x, yb - 0.12 * u), (x - 0.45 * u, yb - 0.9 * u), (x + 0.45 * u, yb - 0.9 * u)]
        ax.add_patch(Polygon(tri, closed=True, fc="white", ec=INK, lw=0.9))
        ax.plot([x - 0.6 * u, x + 0.6 * u], [yb - 0.95 * u] * 2, color=INK, lw=0.9)
        label = sup.name + ("\n(axial)" if sup.axial else "")
        ax.text(x, yb - 1.1 * u, label, ha="center", va="top", fontsize=7)
    loads = _load_table(result)
    for name, d in loads.items():
        x, w = d["x"], d["width"]
        ax.add_patch(
            Rectangle(
                (max(0, x - w / 2), top + 0.05 * u),
                min(L, x + w / 2) - max(0, x - w / 2),
                0.1 * u,
                fc="0.35",
                ec="none",
            )
        )
        fy = next((c.Fy for c in d["cases"].values() if c.Fy), 0.0)
        fz = next((c.Fz for c in d["cases"].values() if c.Fz), 0.0)
        tq = any(c.torque for c in d["cases"].values())
        y0 = top + 0.2 * u
        if fy:
            tail, head = (y0 + 1.6 * u, y0) if fy < 0 else (y0, y0 + 1.6 * u)
            ax.add_patch(
                FancyArrowPatch((x, tail), (x, head), arrowstyle="-|>", mutation_scale=9, color=INK, lw=1.1, zorder=5)
            )
        if fz:
            ax.add_patch(plt_circle(x + 0.55 * u, y0 + 0.8 * u, 0.22 * u))
            ax.text(x + 0.55 * u, y0 + 0.8 * u, "·" if fz > 0 else "×", ha="center", va="center", fontsize=7)
        if tq:
            ax.add_patch(
                FancyArrowPatch(
                    (x - 0.45 * u, y0 + 0.45 * u),
                    (x + 0.45 * u, y0 + 0.45 * u),
                    connectionstyle="arc3,rad=0.6",
                    arrowstyle="-|>",
                    mutation_scale=7,
                    color=COLORS[1],
                    lw=0.9,
                    zorder=5,
                )
            )
        tag = name + ("  (T)" if tq else "")
        ax.text(x, y0 + 1.75 * u, tag, ha="center", va="bottom", fontsize=7)
    # overall length dimension
    yd = -D / 2 - 2.6 * u
    ax.add_patch(FancyArrowPatch((0, yd), (L, yd), arrowstyle="<|-|>", mutation_scale=7, color=INK, lw=0.6))
    ax.text(
        L / 2,
        yd - 0.12 * u,
        f"{fmt(L, 1)} mm",
        ha="center",
        va="top",
        fontsize=7,
        bbox=dict(fc="white", ec="none", pad=1),
    )
    for xx in (0, L):
        ax.plot([xx, xx], [yd - 0.2 * u, -D / 2 - 0.1 * u], color="0.4", lw=0.4)
    ax.set_xlim(-0.05 * L - u, 1.05 * L + u)
    ax.set_ylim(yd - 0.9 * u, top + 2.9 * u)
    _legend_shaft(ax)
    return fig


def plt_circle(x, y, r):
    from matplotlib.patches import Circle

    return Circle((x, y), r, fc="white", ec=INK, lw=0.7, zorder=5)


def _legend_shaft(ax):
    ax.figure.supxlabel(
        "arrows: force directions (not to scale); (T): torque acts there; "
        "grey bands: hub and bearing seats; upper half in section (hatched wall), "
        "lower half in view (bore dashed)",
        fontsize=6,
        color="0.35",
    )


def _join_names(names: list[str]) -> str:
    """'disc-a', 'disc-b' -> 'disc-a/b' (shared prefix), else comma-joined."""
    if len(names) > 1:
        pre = names[0].rsplit("-", 1)[0]
        if all(n.rsplit("-", 1)[0] == pre and "-" in n for n in names):
            return pre + "-" + "/".join(n.rsplit("-", 1)[1] for n in names)
    return ", ".join(names)


# ---------------------------------------------------------------- beam diagrams

SAME_X_MM = 1e-6  # sections closer than this (mm) are one section on the diagrams


def _markers(result: Result, case: str) -> list[tuple[float, str]]:
    """Critical sections to mark on a case's diagrams: (x mm, label)."""
    crit = result.closed.cases[case].critical()
    Mmax, xM = result.statics.cases[case].max_moment()
    out = [(crit.x * 1e3, f"max σvm {fmt(crit.sigma_vm / 1e6)} MPa")]
    if xM != crit.x:
        out.append((xM * 1e3, f"max |M| {fmt(Mmax)} N·m"))
    f = result.fatigue
    # the governing cycle's states (the fatigue stage's ``cycle``; the settings' where it has none)
    cycle = () if f is None else tuple(getattr(f, "cycle", f.settings.cycle) or ())
    if f is not None and case in cycle and f.at_x is not None:
        out.append((f.at_x * 1e3, f"fatigue: {f.governed_by}"))
    merged: list = []
    for x, t in out:  # one marker per section
        i = next((j for j, (xx, _) in enumerate(merged) if abs(xx - x) < SAME_X_MM), None)
        if i is None:
            merged.append((x, t))
        else:
            merged[i] = (merged[i][0], f"{merged[i][1]}; {t}")
    return merged


MARK_KEYS = tuple(f"{c}:" for c in "ABCDEF")


def _mark(ax, marks, label=False):
    """Dashed verticals at the critical sections; with ``label`` a letter above the axes and a
    key entry per section (so labels never sit on the curves)."""
    for i, (x, text) in enumerate(marks):
        ax.axvline(
            x,
            color=CRIT_COLOR,
            lw=0.9,
            ls=(0, (3, 2)),
            zorder=1,
            label=f"{'ABCDEF'[i]}: {text}, x = {fmt(x, 1)} mm" if label else None,
        )
        if label:
            ax.annotate(
                "ABCDEF"[i],
                (x, 1.0),
                xycoords=("data", "axes fraction"),
                xytext=(0, 2),
                textcoords="offset points",
                ha="center",
                va="bottom",
                fontsize=7,
                color=CRIT_COLOR,
                fontweight="bold",
            )


def _stations(ax, result: Result):
    for s in result.model.supports:
        ax.axvline(s.x * 1e3, color="0.55", lw=0.5, zorder=0)


def _deflection_mm(cs) -> np.ndarray:
    """Resultant deflection along x of a case's statics, mm."""
    return np.hypot(cs.deflection_y, cs.deflection_z) * 1e3


def fig_diagrams(result: Result, case: str, fig=None):
    """Shear force, bending moment (both planes and resultant), torque and deflection along x."""
    cs = result.statics.cases[case]
    defl = _deflection_mm(cs)
    d = {
        "Vy_N": cs.Vy,
        "Vz_N": cs.Vz,
        "Mz_Nm": cs.Mz,
        "My_Nm": cs.My,
        "M_Nm": cs.M,
        "T_Nm": cs.T,
        "deflection_mm": defl,
    }
    x = np.asarray(cs.x, float) * 1e3
    fig = _new(fig, h=7.4)
    axs = fig.subplots(4, 1, sharex=True)
    marks = _markers(result, case)
    desc = result.model.cases[case].description

    fig.suptitle(
        f"Beam diagrams, case '{case}'" + (("\n" + textwrap.fill(desc, 88)) if desc else ""),
        fontsize=8.5,
        fontweight="bold",
    )
    series = [
        (axs[0], "shear force (N)", [("Vy", "Vy_N"), ("Vz", "Vz_N")]),
        (
            axs[1],
            "bending moment (N·m)",
            [("Mz (x-y plane)", "Mz_Nm"), ("My (x-z plane)", "My_Nm"), ("|M| resultant", "M_Nm")],
        ),
        (axs[2], "torque (N·m)", [("T", "T_Nm")]),
        (axs[3], "deflection (mm)", [("|δ| resultant", "deflection_mm")]),
    ]
    for ax, ylab, items in series:
        for i, (lab, key) in enumerate(items):
            y = np.asarray(d[key], float)
            lw = 1.5 if key in ("M_Nm", "T_Nm", "deflection_mm") else 1.1
            ax.plot(
                x,
                y,
                color=COLORS[i if key != "M_Nm" else 0],
                ls=DASHES[[1, 2, 0][i] if len(items) == 3 else i],
                lw=lw,
                label=lab,
            )
        ax.set_ylabel(ylab)
        ax.axhline(0, color="0.3", lw=0.5)
        _stations(ax, result)
        if len(items) > 1:  # curve key beside its panel, never on the curves
            ax.legend(loc="center left", bbox_to_anchor=(1.005, 0.5), fontsize=6, frameon=False, handlelength=2.6)
        _mark(ax, marks, label=ax is axs[0])
    i_d = int(np.argmax(defl))
    xd, dmax = x[i_d], defl[i_d]
    axs[3].plot([xd], [dmax], "v", color=INK, ms=5)
    axs[3].annotate(
        f"max {fmt(dmax, 3)} mm",
        (xd, dmax),
        xytext=(6, -4),
        textcoords="offset points",
        fontsize=6,
        va="top",
        bbox=dict(fc="white", ec="none", alpha=0.85, pad=0.5),
    )
    # the critical-section key goes below the panels (its letters sit above the first panel); the
    # first panel's own key keeps only its curves
    h0, l0 = axs[0].get_legend_handles_labels()
    is_mark = [lab[:2] in MARK_KEYS for lab in l0]
    curves = [(h, lab) for h, lab, m in zip(h0, l0, is_mark) if not m]
    axs[0].legend(
        *zip(*curves), loc="center left", bbox_to_anchor=(1.005, 0.5), fontsize=6, frameon=False, handlelength=2.6
    )
    if any(is_mark):
        hm = [h for h, m in zip(h0, is_mark) if m]
        lm = [lab for lab, m in zip(l0, is_mark) if m]
        fig.legend(
            hm,
            lm,
            loc="outside lower center",
            ncol=1 if len(hm) < 2 else 2,
            fontsize=6.5,
            title="critical sections",
            title_fontsize=6.5,
            frameon=False,
        )
    axs[-1].set_xlabel("x along the shaft (mm)")
    axs[-1].set_xlim(x.min(), x.max())
    return fig


# ---------------------------------------------------------------- stress along the shaft


def fig_stress(result: Result, case: str, fig=None):
    """Closed-form stresses along x with the FE surface maxima overlaid (the cross-check)."""
    st = result.closed.cases[case]
    x = np.asarray(result.statics.cases[case].x, float) * 1e3
    fig = _new(fig, h=3.6)
    ax = fig.add_subplot()
    ax.set_title(f"Stress along the shaft, case '{case}' (closed form, full section; FE overlaid)")
    curves = [
        ("σ_b bending", st.sigma_b, 1, 1),
        ("τ torsion", st.tau, 2, 2),
        ("σ_mnst (paper's max-normal-stress equiv.)", st.sigma_mnst, 3, 3),
        ("σ_vM von Mises", st.sigma_vm, 0, 0),
    ]
    for lab, vals, ci, di in curves:
        ax.plot(
            x, np.asarray(vals, float) / 1e6, color=COLORS[ci], ls=DASHES[di], lw=1.6 if ci == 0 else 1.1, label=lab
        )
    _stations(ax, result)
    _mark(ax, _markers(result, case)[:1])
    fe = _fe_case(result, case)
    if fe:
        cc = fe.cross_check or ()
        if cc:
            ax.plot(
                [p.x * 1e3 for p in cc],
                [p.fe_von_mises / 1e6 for p in cc],
                "o",
                mfc="white",
                mec=INK,
                mew=1.1,
                ms=5,
                ls="none",
                label="FE surface max on the ring at x (cross-check)",
            )
        feats = fe.features or {}
        ks = {k.name: k for k in result.model.shaft.keyseats}
        fx, fy, names = [], [], []
        for name, f in feats.items():
            if name in ks and f.max_von_mises is not None:
                at = f.at  # where the peak is, if the FE stage says; else the keyseat centre
                fx.append(at[0] * 1e3 if at is not None and len(at) else ks[name].x * 1e3)
                fy.append(f.max_von_mises / 1e6)
                names.append(name)
        if fx:
            ax.plot(
                fx, fy, "^", color=COLORS[2], mec=INK, mew=0.5, ms=6, ls="none", label="FE peak near keyseat (notch)"
            )
            by_x: dict = {}
            for xx, yy, n in zip(fx, fy, names):  # twin keyseats at one x: one label
                by_x.setdefault(xx, []).append((yy, n))
            for xx, group in by_x.items():
                yy, n = max(group)
                k = feats[n].k_fe
                ax.annotate(
                    _join_names([g[1] for g in group]) + (f"\nk_FE {fmt(k)}" if k is not None else ""),
                    (xx, yy),
                    xytext=(5, -2),
                    textcoords="offset points",
                    fontsize=6,
                    va="top",
                    bbox=dict(fc="white", ec="none", alpha=0.8, pad=0.5),
                )
        if fe.max_von_mises is not None and fe.max_von_mises_at is not None and len(fe.max_von_mises_at):
            xm = fe.max_von_mises_at[0] * 1e3
            vm = fe.max_von_mises / 1e6
            ax.plot(
                [xm], [vm], "*", color=CRIT_COLOR, mec=INK, mew=0.5, ms=9, ls="none", label=f"FE max {fmt(vm, 1)} MPa"
            )
    ax.set_xlabel("x along the shaft (mm)")
    ax.set_ylabel("stress (MPa)")
    ax.set_xlim(x.min(), x.max())
    ax.set_ylim(0, ax.get_ylim()[1] * 1.05)
    ax.legend(
        loc="upper center",
        bbox_to_anchor=(0.5, -0.16),
        ncol=3,
        fontsize=6.5,
        title=None if fe else fe_absent_text(result),
        title_fontproperties={"size": 7, "weight": "bold"},
    )
    return fig


# ---------------------------------------------------------------- FE surface field


@dataclass
class Surface:
    """Outer surface of the FE mesh (bore and end faces removed), in mm.

    tris: corner-node triangles (one per boundary face); fine: for 10-node tetrahedra each
    face split at its mid-side nodes into 4 triangles, so mid-side peaks (where a P2 mesh
    often has its maximum) are drawn; equal to tris for linear meshes."""

    points: np.ndarray  # (n, 3) mm
    tris: np.ndarray  # (m, 3)
    fine: np.ndarray  # (4m, 3) or (m, 3)
    data: dict  # point arrays (all nodes; NaN off the surface where built from a Result)
    radius: np.ndarray  # (n,) mm
    theta: np.ndarray  # (n,) rad, atan2(z, y): angle about x from +y


_TET_FACES = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
# VTK / meshio tetra10 mid-side nodes: 4 on edge 01, 5 on 12, 6 on 02, 7 on 03, 8 on 13, 9 on 23;
# per local face (i, j, k) above, the nodes on its edges ij, jk, ik
_TET10_FACE_MIDS = np.array([[4, 5, 6], [4, 8, 7], [6, 9, 7], [5, 9, 8]])


def _surface(pts: np.ndarray, cells: list, data: dict, shaft) -> Surface | None:
    """The outer surface of a tetrahedral mesh (points in mm; ``cells`` [(cell type,
    connectivity)], 'tetra' or 'tetra10', or surface 'triangle'/'triangle6' blocks): its
    boundary faces less the bore and the end faces of ``shaft`` (a model Shaft, m)."""
    blocks = [c for t, c in cells if t in ("tetra", "tetra10")]
    tris_given = [c[:, :3] for t, c in cells if t in ("triangle", "triangle6")]
    fine = None
    if blocks:
        quad = all(b.shape[1] == 10 for b in blocks)
        t = np.concatenate([b if quad else b[:, :4] for b in blocks])
        loc = t[:, _TET_FACES]  # (nt, 4, 3) corners, face order kept
        f = np.sort(loc.reshape(-1, 3), axis=1).astype(np.int64)
        n = np.int64(len(pts) + 1)
        key = (f[:, 0] * n + f[:, 1]) * n + f[:, 2]
        _, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
        once = np.nonzero(cnt[inv] == 1)[0]
        faces = loc.reshape(-1, 3)[once]
        if quad:
            mids = t[:, _TET10_FACE_MIDS].reshape(-1, 3)[once]
            a, b, c = faces.T
            mab, mbc, mac = mids.T
            fine = np.concatenate(
                [np.stack(v, 1) for v in ((a, mab, mac), (mab, b, mbc), (mac, mbc, c), (mab, mbc, mac))]
            )
    elif tris_given:
        faces = np.concatenate(tris_given)
    else:
        return None
    r = np.hypot(pts[:, 1], pts[:, 2])
    th = np.arctan2(pts[:, 2], pts[:, 1])
    segs = shaft.segments
    L = shaft.length * 1e3
    edges = np.array([s.x0 * 1e3 for s in segs] + [L])
    si = np.clip(np.searchsorted(edges, pts[:, 0], side="right") - 1, 0, len(segs) - 1)
    rid = np.array([s.id * 1e3 / 2 for s in segs])[si]
    tol = 2e-3 * max(s.od * 1e3 for s in segs)
    on_bore = (rid > 0) & (np.abs(r - rid) < tol)
    on_end = (np.abs(pts[:, 0]) < tol) | (np.abs(pts[:, 0] - L) < tol)
    keep = ~(on_bore[faces].all(1) | on_end[faces].all(1))
    faces = faces[keep]
    fine = faces if fine is None else fine[np.tile(keep, 4)]
    data = {k: np.asarray(v, float) for k, v in data.items()}
    return Surface(points=pts, tris=faces, fine=fine, data=data, radius=r, theta=th)


def surface_of(result: Result) -> Surface | None:
    """The outer surface of the Result's FE mesh (boundary faces of its tetrahedra, less the bore
    and the end faces), points in mm, with the point data the figures draw, named as in
    stress.vtu: "<case>/von_mises_MPa" of every case, evaluated at the surface's nodes only (NaN
    elsewhere), and the fatigue stage's node fields. None when the 3D stage did not run."""
    fld = result.fe_field
    if fld is None or fld.cells is None:
        return None
    cells = np.asarray(fld.cells)
    surf = _surface(
        np.asarray(fld.nodes, float) * 1e3,
        [("tetra10" if cells.shape[1] == 10 else "tetra", cells)],
        {},
        result.model.shaft,
    )
    on = np.unique(surf.fine)
    n = len(surf.points)
    for name, case in result.model.cases.items():
        vm = np.full(n, np.nan)
        vm[on] = von_mises(fld.stress(case, nodes=on)) / 1e6
        surf.data[f"{name}/von_mises_MPa"] = vm
    node_fields = getattr(result.fatigue, "node_fields", None) or {}
    surf.data.update({k: np.asarray(v, float) for k, v in node_fields.items()})
    return surf


def read_surface(vtu_path: Path, result: Result) -> Surface | None:
    """The outer surface of a stress.vtu file (as :func:`surface_of` builds it from the Result's
    field; the shaft's bore and ends from ``result.model``). Points are returned in mm whatever
    the file's unit (detected from the shaft length). None if the file is missing or has no
    tetrahedra."""
    p = Path(vtu_path)
    if not p.is_file():
        return None
    pts, cells, point_data = read_vtu(p)
    L = result.model.shaft.length * 1e3
    span = float(pts[:, 0].max() - pts[:, 0].min()) if len(pts) else 0.0
    if span and abs(span - L / 1e3) < abs(span - L):
        pts = pts * 1e3
    return _surface(pts, cells, point_data, result.model.shaft)


def vm_field_name(surf: Surface, case: str) -> str | None:
    for k in (f"{case}/von_mises_MPa", f"{case}/von_mises", f"{case}:von_mises_MPa"):
        if k in surf.data:
            return k
    return None


def _camera(phi: float, az_deg: float, el_deg: float):
    """Orthographic camera: the model turned about x so that angle ``phi`` (rad, from +y) faces
    up, then seen from the front (+z) raised by ``el_deg`` and swung along x by ``az_deg``.
    Returns (right, up, toward-viewer) unit vectors in the turned frame and the turn matrix."""
    c, s_ = math.cos(-phi), math.sin(-phi)
    turn = np.array([[1, 0, 0], [0, c, -s_], [0, s_, c]])  # rotation about x by -phi
    az, el = math.radians(az_deg), math.radians(el_deg)
    D = np.array([-math.sin(az) * math.cos(el), math.sin(el), math.cos(az) * math.cos(el)])
    right = np.cross([0.0, 1.0, 0.0], D)
    right /= np.linalg.norm(right)
    up = np.cross(D, right)
    return right, up, D, turn


def _render(ax, surf: Surface, values, norm, x0, x1, phi, az, el, shade=0.3, fine=False):
    """Painter's-algorithm render of the surface triangles with x in [x0, x1] into a 2D axes:
    orthographic projection, far faces first, colour by value, mild Lambert shading so the
    shape reads. Returns the projection function (3D mm -> screen)."""
    from matplotlib.collections import PolyCollection

    right, up, D, turn = _camera(phi, az, el)
    P = surf.points @ turn.T
    T = surf.fine if fine else surf.tris
    xs = surf.points[T, 0]
    T = T[(xs.min(1) >= x0 - 1e-9) & (xs.max(1) <= x1 + 1e-9)]
    tri = P[T]  # (m, 3, 3)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True) + 1e-30
    # back faces: orient each normal outward by its radial part (mesh faces carry no consistent
    # winding), drop the ones facing away; wall faces (no radial part) are kept
    c = tri.mean(1)
    rad = c.copy()
    rad[:, 0] = 0.0
    rad /= np.linalg.norm(rad, axis=1, keepdims=True) + 1e-30
    nr = (n * rad).sum(1)
    front = (np.abs(nr) < 0.3) | (np.sign(nr)[:, None] * n @ D > -0.05)
    T, tri, n = T[front], tri[front], n[front]
    depth = tri.mean(1) @ D
    order = np.argsort(depth)
    light = D + 0.35 * up
    light /= np.linalg.norm(light)
    inten = (1 - shade) + shade * np.abs(n @ light)
    rgba = _cmap()(norm(np.nanmax(values[T], axis=1)))  # a face shows its hottest node: peaks stay visible
    rgba[:, :3] *= inten[:, None]
    xy = np.stack([tri @ right, tri @ up], -1)
    pc = PolyCollection(xy[order], facecolors=rgba[order], edgecolors=rgba[order], linewidths=0.15, rasterized=True)
    # limits from the vertices, and the collection out of the layout: matplotlib would otherwise
    # build a Path per face to find both (0.4 s for the 75k faces of a close-up)
    pc.set_in_layout(False)
    ax.add_collection(pc, autolim=False)
    ax.update_datalim(xy.reshape(-1, 2))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    return lambda q: (np.asarray(q) @ turn.T @ right, np.asarray(q) @ turn.T @ up)


def _scale_bar(ax, length_mm: float, loc: str = "lower right"):
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

    ax.add_artist(
        AnchoredSizeBar(
            ax.transData,
            length_mm,
            f"{length_mm:g} mm",
            loc,
            pad=0.3,
            frameon=False,
            size_vertical=length_mm / 25,
            fontproperties={"size": 6},
        )
    )


def fig_fe_3d(result: Result, surf: Surface | None, case: str, fig=None):
    """Von Mises on the shaft surface in 3D (orthographic, to scale): the whole shaft, and a
    close-up of the region of the FE maximum seen from the hot spot's side."""
    fe = _fe_case(result, case)
    key = vm_field_name(surf, case) if surf is not None else None
    fig = _new(fig, h=5.2 if fe and key else 1.0)
    if not fe or key is None:
        not_run(
            fig.add_subplot(),
            fe_absent_text(result)
            if not fe
            else (
                "stress.vtu not available: no FE contours"
                if surf is None
                else f"FE stress field of case '{case}' not found in stress.vtu"
            ),
        )
        return fig
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    v = surf.data[key]
    vmax = (fe.max_von_mises / 1e6 if fe.max_von_mises is not None else None) or float(np.nanmax(v))
    norm = Normalize(0.0, vmax)
    L, D = shaft_extent(result)
    xm, ym, zm = (c * 1e3 for c in fe.max_von_mises_at)
    phi = math.atan2(zm, ym)
    half = max(2.0 * D, 0.7 * max((k.length * 1e3 for k in result.model.shaft.keyseats), default=0))
    x0, x1 = max(0.0, xm - half), min(L, xm + half)
    fig.suptitle(
        f"FE von Mises stress on the surface, case '{case}': max {fmt(vmax, 1)} MPa", fontsize=9, fontweight="bold"
    )
    gs = fig.add_gridspec(2, 2, width_ratios=[40, 1], height_ratios=[1, 3.2])
    ax0 = fig.add_subplot(gs[0, 0])
    proj0 = _render(ax0, surf, v, norm, 0.0, L, phi, az=-8, el=25)
    ax0.set_title("whole shaft, seen from the side of the maximum", fontsize=7.5)
    _scale_bar(ax0, 10 ** math.floor(math.log10(L / 4)), "lower left")
    R = D / 2
    box = np.array([[xx, yy, zz] for xx in (x0, x1) for yy in (-R, R) for zz in (-R, R)])
    bu, bw = proj0(box)
    ax0.add_patch(Rectangle((bu.min(), bw.min()), np.ptp(bu), np.ptp(bw), fill=False, ec=CRIT_COLOR, lw=0.9, ls="--"))
    ax1 = fig.add_subplot(gs[1, 0])
    proj = _render(ax1, surf, v, norm, x0, x1, phi, az=-25, el=75, fine=True)  # near top-down: both floor corners show
    u, w = proj([xm, ym, zm])
    ax1.plot([u], [w], marker="*", color="white", mec=INK, ms=11, ls="none", zorder=10)
    ax1.annotate(
        f"max {fmt(vmax, 1)} MPa",
        (u, w),
        xytext=(12, 14),
        textcoords="offset points",
        fontsize=7,
        arrowprops=dict(arrowstyle="-", color=INK, lw=0.6),
        bbox=dict(fc="white", ec="0.6", lw=0.5, pad=1.5),
    )
    ax1.set_title(
        f"close-up, x = {fmt(x0, 0)} to {fmt(x1, 0)} mm (dashed box above); maximum at "
        f"(x, y, z) = ({fmt(xm, 1)}, {fmt(ym, 1)}, {fmt(zm, 1)}) mm",
        fontsize=7.5,
    )
    _scale_bar(ax1, 10 ** math.floor(math.log10(max(x1 - x0, 1) / 3)))
    cb = fig.colorbar(ScalarMappable(norm=norm, cmap=_cmap()), cax=fig.add_subplot(gs[:, 1]))
    cb.set_label("von Mises (MPa)")
    return fig


def _cmap():
    import matplotlib

    return matplotlib.colormaps[CMAP]


def _keyseat_window(result: Result, ks):
    """x range (mm) of the unrolled map around a keyseat (model Keyseat, m)."""
    L, _ = shaft_extent(result)
    kx, kl, kw, kd = ks.x * 1e3, ks.length * 1e3, ks.width * 1e3, ks.depth * 1e3
    m = max(kw * 2, kl * 0.25, 4 * kd)
    return max(0.0, kx - kl / 2 - m), min(L, kx + kl / 2 + m)


def unrolled_height(n_keyseats: int) -> float:
    """Figure height (in) of the unrolled keyseat maps: two panels a row; two such figures of
    four keyseats fit one report page."""
    return min(9.3, 0.8 + 1.9 * math.ceil(max(n_keyseats, 1) / 2))


FOS_FIELD = "fatigue_fos"  # node field of the fatigue stage in stress.vtu (NaN off the outer surface)


def _required_fatigue_fos(result: Result) -> float:
    """The required fatigue safety factor of the checks (1.5 when there is none)."""
    return next((c.required for c in result.checks if c.name == "fatigue"), None) or 1.5


def fig_fe_unrolled(
    result: Result,
    surf: Surface | None,
    case: str,
    keyseats: list[str] | None = None,
    fig=None,
    quantity: str = "von_mises",
):
    """Unrolled (x, θ) maps around each keyseat: θ measured from the keyseat's own angle, so the
    keyseat sits on θ = 0; keyseat floor faces are drawn over the outer surface (the hot spot
    sits at the floor corners). ``quantity``: "von_mises" (case ``case``) or "fatigue_fos" (the
    fatigue stage's node field; reversed colours: low safety factor bright)."""
    shaft = result.model.shaft
    ks_all = shaft.keyseats
    names = keyseats if keyseats is not None else [k.name for k in ks_all]
    ks_list = [k for k in ks_all if k.name in names]
    n = max(1, len(ks_list))
    fos_map = quantity == "fatigue_fos"
    fe = _fe_case(result, case) if not fos_map else (result.fatigue.fe if result.fatigue is not None else None)
    if surf is None:
        key = None
    else:
        key = (FOS_FIELD if FOS_FIELD in surf.data else None) if fos_map else vm_field_name(surf, case)
    fig = _new(fig, h=unrolled_height(n) if fe and key and ks_list else 1.0)
    if not fe or key is None or not ks_list:
        not_run(
            fig.add_subplot(),
            fe_absent_text(result)
            if not fe_ran(result)
            else ("no keyseats on this shaft" if not ks_list else f"FE field '{key or quantity}' not in stress.vtu"),
        )
        return fig
    from matplotlib.colors import Normalize
    from matplotlib.tri import Triangulation

    v = surf.data[key]
    feats = {} if fos_map else (fe.features or {})
    cmap = _cmap().reversed() if fos_map else _cmap()
    if fos_map:
        req = _required_fatigue_fos(result)
        fig.suptitle(
            f"FE fatigue safety factor around the keyseats (surface nodes; minimum "
            f"{f_fos(_fos_val(fe.min_fos), none='n/a')} at {fe.zone[fe.imin]})\nsurface unrolled: θ from the "
            "keyseat's centre line; ★ lowest node",
            fontsize=8.5,
            fontweight="bold",
        )
    else:
        fig.suptitle(
            f"FE von Mises around the keyseats, case '{case}'\nsurface unrolled: θ from the keyseat's "
            "centre line; own scale per panel; ★ hottest node",
            fontsize=8.5,
            fontweight="bold",
        )
    ncol = 2 if n > 1 else 1
    axs = np.atleast_1d(fig.subplots(math.ceil(n / ncol), ncol, squeeze=False).ravel())
    P, T = surf.points, surf.fine
    for ax, ks in zip(axs, ks_list):
        x0, x1 = _keyseat_window(result, ks)
        kx, kl, kw = ks.x * 1e3, ks.length * 1e3, ks.width * 1e3
        a = ks.angle or 0.0
        th = np.degrees(np.angle(np.exp(1j * (surf.theta - a))))
        xs = P[T, 0]
        span = np.ptp(th[T], axis=1)
        sel = (xs.max(1) >= x0) & (xs.min(1) <= x1) & (np.abs(th[T]).min(1) < 90) & (span < 90)
        tri = T[sel]
        # keyseat walls are seen edge-on from the axis: leave out faces whose normal is nearly
        # tangential (they would smear the floor-corner values into a speckled band)
        q = P[tri]
        nrm = np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0])
        c = q.mean(1)
        radial = np.stack([np.zeros(len(c)), c[:, 1], c[:, 2]], 1)
        cosr = np.abs((nrm * radial).sum(1)) / (np.linalg.norm(nrm, axis=1) * np.linalg.norm(radial, axis=1) + 1e-30)
        tri = tri[cosr > 0.35]
        seg_od = _segment_at_mm(shaft, kx).od * 1e3
        outer = surf.radius[tri].min(1) > seg_od / 2 - 0.02 * seg_od
        if fos_map:  # the field is defined on the outer surface nodes only
            tri = tri[np.isfinite(v[tri]).all(1)]
            outer = outer[:0] if not len(tri) else surf.radius[tri].min(1) > seg_od / 2 - 0.02 * seg_od
        win = np.unique(tri)
        f = feats.get(ks.name)
        peak = f.max_von_mises / 1e6 if f is not None and f.max_von_mises is not None else None
        if fos_map:
            norm = Normalize(0.0, 2.0 * req)  # one scale for all: 0 to twice the required FOS
        else:
            top = peak or (float(np.nanmax(v[win])) if len(win) else 1.0)
            norm = Normalize(0.0, top)  # each keyseat on its own scale: every hot spot shows
        for part in (tri[outer], tri[~outer]):  # keyseat faces drawn last, on top
            if len(part):
                tr = Triangulation(P[:, 0], th, part)
                tc = ax.tripcolor(
                    tr,
                    np.minimum(v, norm.vmax) if fos_map else v,
                    shading="gouraud",
                    cmap=cmap,
                    norm=norm,
                    rasterized=True,
                )
                tc.set_in_layout(False)  # the limits are set below; else a Path per triangle for the layout
        half_w = math.degrees(math.asin(min(1.0, kw / seg_od)))
        ax.add_patch(Rectangle((kx - kl / 2, -half_w), kl, 2 * half_w, fill=False, ec="white", lw=0.6, ls=(0, (2, 2))))
        title = f"keyseat {ks.name}"
        if peak is not None:
            nominal = None if f.nominal_von_mises is None else f.nominal_von_mises / 1e6
            title += (
                f"\npeak {fmt(peak, 1)} / nominal {fmt(nominal, 1)} MPa"
                + (f": k_FE {fmt(f.k_fe)}" if f.k_fe is not None else "")
                + (f" (chart {fmt(f.kt_reference)})" if f.kt_reference is not None else "")
            )
        if len(win):
            i = win[np.nanargmin(v[win])] if fos_map else win[np.nanargmax(v[win])]
            ax.plot([P[i, 0]], [th[i]], marker="*", color="white", mec=INK, ms=9, ls="none")
        ax.set_title(title, fontsize=6.5, fontweight="normal", loc="left")
        ax.set_xlim(x0, x1)
        lim = max(25.0, 3.5 * half_w)
        ax.set_ylim(-lim, lim)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("θ (°)")
        ax.grid(False)
        from matplotlib.cm import ScalarMappable

        cb = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=ax, pad=0.01, fraction=0.06)
        cb.set_label("fatigue FOS (-)" if fos_map else "von Mises (MPa)", fontsize=6.5)
        cb.ax.tick_params(labelsize=6)
    for ax in axs[len(ks_list) :]:
        ax.set_axis_off()
    return fig


# ---------------------------------------------------------------- fatigue


def _strengths(result: Result):
    """(Sf at the design life, Sut, Sy), MPa: the Haigh diagram's intercepts."""
    mat = result.model.material
    f = result.fatigue
    Sf = f.Sf if f.Sf and math.isfinite(f.Sf) else f.Se
    return Sf / 1e6, mat.Sut / 1e6, mat.Sy / 1e6


def criterion_line(name: str, Se: float, Sut: float, Sy: float, sm: np.ndarray) -> np.ndarray:
    """σa on the criterion's failure line at mean σm (Shigley 9th ed. eqs. 6-45 to 6-48)."""
    return Se * mean_factor(sm, Sut, Sy, name)


@dataclass
class GoverningPoint:
    """The worst closed-form section of one feature (or of twin features whose worst sections
    coincide): ``section`` the fatigue stage's :class:`~shaftfem.assess.fatigue.SectionCheck`
    (SI), ``names`` the features it stands for, ``label`` their joined name."""

    section: SectionCheck
    names: list
    label: str

    @property
    def fos(self) -> float:
        return self.section.fos


def _point_key(s) -> tuple:
    """Where a section sits on the Haigh diagram, at the results file's printed precision
    (x to 0.001 mm, stresses to 0.001 MPa): twin features with one key are one point."""
    return (round(s.x * 1e3, 3), round(s.sigma_a / 1e6, 3), round(s.sigma_m / 1e6, 3))


def governing_points(result: Result) -> list[GoverningPoint]:
    """The worst section of every feature (min FOS per feature label), governing first; features
    whose worst points coincide (twin keyseats 180° apart) are merged, with a joined label."""
    best: dict = {}
    for s in (result.fatigue.sections if result.fatigue is not None else None) or []:
        k = s.feature
        if s.fos is None or not math.isfinite(s.fos):
            continue
        if k not in best or s.fos < best[k].fos:
            best[k] = s
    merged: dict = {}
    for s in sorted(best.values(), key=lambda s: s.fos):
        key = _point_key(s)
        if key in merged:
            merged[key].names.append(s.feature)
        else:
            merged[key] = GoverningPoint(section=s, names=[s.feature], label="")
    out = list(merged.values())
    for p in out:
        p.label = _join_names(p.names)
    return out


def fig_haigh(result: Result, fig=None):
    """Haigh (σm, σa) diagram: the chosen criterion's line bold, the others faint, Langer's
    first-cycle yield line, and the operating point of each feature's worst section with its
    load line; the FE surface point when FE ran."""
    fig = _new(fig, h=4.6)
    ax = fig.add_subplot()
    f = result.fatigue
    if f is None:
        not_run(ax, "fatigue stage not run")
        return fig
    Sf, Sut, Sy = _strengths(result)
    crit = f.settings.criterion or "goodman"
    sm = np.linspace(0, Sut, 400)
    for i, name in enumerate(CRITERIA):
        y = criterion_line(name, Sf, Sut, Sy, sm)
        ok = y >= 0
        if name == crit:
            ax.plot(sm[ok], y[ok], color=INK, lw=2.0, ls="-", label=f"{name} (chosen)", zorder=4)
        else:
            ax.plot(sm[ok], y[ok], color="0.6", lw=0.9, ls=DASHES[i + 1], label=name, zorder=2)
    ax.plot([0, Sy], [Sy, 0], color=COLORS[1], lw=0.9, ls=(0, (1, 1.5)), label="Langer first-cycle yield")
    pts = governing_points(result)
    marks = "osD^vP"
    for i, p in enumerate(pts[:6]):
        s = p.section
        sig_m, sig_a = s.sigma_m / 1e6, s.sigma_a / 1e6
        gov = i == 0
        n = float(s.fos if s.fos_stress_life is None else s.fos_stress_life)  # this diagram's criterion
        extra = f"; local strain n = {f_fos(s.fos, none='n/a')}" if s.life_method == "local-strain" else ""
        ax.plot(
            [sig_m],
            [sig_a],
            marker=marks[i],
            ms=7 if gov else 5,
            mfc=CRIT_COLOR if gov else "white",
            mec=INK,
            ls="none",
            zorder=6,
            label=f"{p.label} @ {fmt(s.x * 1e3, 1)} mm: n = {f_fos(n, none='n/a')}{extra}",
        )
        if gov:
            ax.plot(
                [0, n * sig_m],
                [0, n * sig_a],
                color=CRIT_COLOR,
                lw=0.8,
                ls=(0, (4, 2)),
                zorder=5,
                label="load line of the governing point",
            )
    fe = f.fe
    if fe is not None and np.isfinite(fe.sigma_a[fe.imin]):
        i = fe.imin
        n_sl = fe.min_fos if fe.fos_stress_life is None else float(fe.fos_stress_life[i])
        extra = (
            f"; local strain n = {f_fos(_fos_val(fe.min_fos), none='n/a')}"
            if fe.local is not None and fe.local.mask[i]
            else ""
        )
        ax.plot(
            [fe.sigma_m[i] / 1e6],
            [fe.sigma_a[i] / 1e6],
            marker="*",
            ms=10,
            mfc=COLORS[3],
            mec=INK,
            ls="none",
            zorder=7,
            label=f"FE surface node ({fe.zone[i]}): n = {f_fos(_fos_val(n_sl), none='n/a')}{extra}",
        )
    # the axes hold every point drawn (a notch's FE point can lie far beyond Sy)
    shown_m = [s.section.sigma_m / 1e6 for s in pts[:6]]
    shown_a = [s.section.sigma_a / 1e6 for s in pts[:6]]
    if fe is not None and np.isfinite(fe.sigma_a[fe.imin]):
        shown_m.append(fe.sigma_m[fe.imin] / 1e6)
        shown_a.append(fe.sigma_a[fe.imin] / 1e6)
    ax.set_xlim(0, max([Sut * 1.02] + [v * 1.08 for v in shown_m]))
    ax.set_ylim(0, max([max(Sy, Sf) * 1.08] + [v * 1.08 for v in shown_a]))
    ax.set_xlabel("mean von Mises stress σ'm (MPa)")
    ax.set_ylabel("alternating von Mises stress σ'a (MPa)")
    ax.set_title(
        f"Haigh diagram: {crit}, Se = {fmt(Sf, 1)} MPa at the design life, Sut = {fmt(Sut, 1)}, Sy = {fmt(Sy, 1)} MPa"
    )
    ax.legend(loc="upper right", fontsize=6.2)
    for v, lab in ((Sut, "Sut"), (Sy, "Sy")):
        ax.annotate(lab, (v, 0), xytext=(0, 3), textcoords="offset points", ha="center", fontsize=6)
    ax.annotate("Se", (0, Sf), xytext=(3, 2), textcoords="offset points", fontsize=6)
    return fig


def sn_curve(curve, N: np.ndarray) -> np.ndarray:
    """Amplitude (MPa) of the fatigue stage's S-N curve (:class:`~shaftfem.strength.sn.ShigleyCurve`
    or :class:`~shaftfem.strength.sn.TableCurve`, Pa) at N cycles: flat beyond its knee; a table
    is interpolated log-log and, below its first point, extended along its first segment."""
    N = np.asarray(N, float)
    if curve.kind == "table":
        lN = np.log10(np.asarray(curve.cycles, float))
        lS = np.log10(np.asarray(curve.amplitude, float) / 1e6)
        out = np.interp(np.log10(N), lN, lS)
        lo = np.log10(N) < lN[0]
        slope = (lS[1] - lS[0]) / (lN[1] - lN[0])
        out[lo] = lS[0] + slope * (np.log10(N[lo]) - lN[0])
        return 10**out
    return np.asarray(curve.strength(N), float) / 1e6


def fig_sn(result: Result, fig=None):
    """S-N curve (log-log) with the endurance limit, the design life and the life point."""
    fig = _new(fig, h=3.8)
    ax = fig.add_subplot()
    f = result.fatigue
    if f is None or f.curve is None:
        not_run(ax, "fatigue stage not run")
        return fig
    curve = f.curve
    knee = curve.knee_cycles
    life = f.life_cycles
    finite = life is not None and math.isfinite(life)
    dl = f.settings.design_life or 1e6
    top = max(knee, dl, life if finite else 0) * 100
    N = np.logspace(0, math.log10(top), 400)
    S = sn_curve(curve, N)
    src = getattr(curve, "name", None) or curve.kind
    ax.loglog(N, S, color=INK, lw=1.6, label=f"S-N curve ({src})")
    if curve.kind == "table":
        ax.loglog(
            np.asarray(curve.cycles, float),
            np.asarray(curve.amplitude, float) / 1e6,
            "o",
            ms=3,
            color=INK,
            label="table points",
        )
    Se = curve.endurance / 1e6
    ax.axhline(Se, color=COLORS[1], ls=DASHES[1], lw=0.9, label=f"endurance Se = {fmt(Se, 1)} MPa")
    ax.axvline(dl, color="0.4", ls=DASHES[2], lw=0.9, label=f"design life {dl:.3g} cycles")
    if finite and f.life_method == "local-strain":
        # the life comes from the local strain approach: no point of the S-N line belongs to it
        ax.axvline(
            life,
            color=CRIT_COLOR,
            ls=DASHES[3],
            lw=1.2,
            label=f"local-strain life: {life:,.0f} cycles ({f.governed_by}; the S-N line does not apply)",
        )
    elif finite:
        # the equivalent fully reversed amplitude of the governing location lies on the curve at its life
        y = float(sn_curve(curve, np.array([float(life)]))[0])
        ax.plot(
            [life],
            [y],
            marker="o",
            ms=7,
            mfc=CRIT_COLOR,
            mec=INK,
            ls="none",
            zorder=6,
            label=f"life point: {life:,.0f} cycles ({f.governed_by})",
        )
    else:
        # infinite: the equivalent amplitude lies below Se; drawn just under the endurance line,
        # with an arrow to the right (no end of life)
        yy = Se * 0.92
        ax.annotate("", (top * 0.9, yy), xytext=(dl, yy), arrowprops=dict(arrowstyle="-|>", color=CRIT_COLOR, lw=1.2))
        ax.plot(
            [dl],
            [yy],
            marker="v",
            ms=6,
            mfc=CRIT_COLOR,
            mec=INK,
            ls="none",
            zorder=6,
            label="life point: infinite"
            + (f" ({f.governed_by})" if f.governed_by else "")
            + ", equivalent amplitude below Se",
        )
    ax.set_xlabel("cycles to failure N (cycles)")
    ax.set_ylabel("fully reversed amplitude S (MPa)")
    ax.set_title(
        "Stress-life (S-N) curve at zero mean stress, Marin-corrected"
        if curve.kind != "table"
        else "Stress-life (S-N) table at zero mean stress"
    )
    ax.set_xlim(1, top)
    from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter

    ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 7.0)))
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.legend(loc="lower left", fontsize=6.5)
    ax.grid(True, which="major", lw=0.4)
    return fig


# ---------------------------------------------------------------- compare


def fig_compare_bars(cmp: dict, fig=None):
    """Grouped bars: static, fatigue and key FOS (with the required values and the paper's) per
    design, and life, shaft mass and max deflection in their own panels; designs told apart by
    grey level and hatching (the legend of the first panel holds for all)."""
    designs = cmp["designs"]
    names = [f"{j + 1}: {d['label']}" for j, d in enumerate(designs)]
    fig = _new(fig, h=4.2)
    gs = fig.add_gridspec(1, 4, width_ratios=[2.8, 1, 1, 1])
    ax = fig.add_subplot(gs[0, 0])
    metrics = [("static", "static_fos"), ("fatigue", "fatigue_fos"), ("key", "key_fos")]
    nd = len(designs)
    w = 0.8 / nd
    hatches = ("", "////", "xx", "..", "\\\\", "oo")
    greys = ("0.25", "0.65", "0.9", "0.45", "0.8", "0.55")
    top = 0.0
    for j, d in enumerate(designs):
        xs = np.arange(len(metrics)) + (j - (nd - 1) / 2) * w
        vals = [d.get(k) for _, k in metrics]
        bars = ax.bar(
            xs,
            [v or 0 for v in vals],
            w * 0.95,
            color=greys[j % 6],
            edgecolor=INK,
            lw=0.6,
            hatch=hatches[j % 6],
            label=names[j],
        )
        for b, v in zip(bars, vals):
            ax.annotate(
                f_fos(v, none="n/a"),
                (b.get_x() + b.get_width() / 2, b.get_height()),
                xytext=(0, 2),
                textcoords="offset points",
                ha="center",
                fontsize=6.5,
            )
        for i, (_, k) in enumerate(metrics):
            req = (d.get("required") or {}).get(k.replace("_fos", ""))
            if req:
                ax.plot([xs[i] - w / 2, xs[i] + w / 2], [req, req], color=CRIT_COLOR, lw=1.8, ls="-")
            pap = (d.get("paper") or {}).get(k)
            if pap is not None:
                ax.plot([xs[i]], [pap], marker="D", ms=5, mfc="white", mec=COLORS[1], mew=1.2, ls="none")
                ax.annotate(
                    f"paper {pap:.2f}",
                    (xs[i], pap),
                    xytext=(0, 6),
                    textcoords="offset points",
                    ha="center",
                    va="bottom",
                    fontsize=6,
                    color=COLORS[1],
                    bbox=dict(fc="white", ec="none", pad=0.5, alpha=0.85),
                )
                top = max(top, pap)
            top = max(top, d.get(k) or 0)
    ax.plot([], [], color=CRIT_COLOR, lw=1.8, ls="-", label="required")
    if any(d.get("paper") for d in designs):
        ax.plot(
            [], [], marker="D", ms=5, mfc="white", mec=COLORS[1], mew=1.2, ls="none", label="paper (Kumar et al. 2020)"
        )
    ax.set_xticks(range(len(metrics)), [f"{m} FOS" for m, _ in metrics])
    ax.set_ylabel("safety factor (-)")
    ax.set_title("Safety factors", fontsize=8.5)
    ax.set_ylim(0, top * 1.45)
    ax.legend(fontsize=6, loc="upper right")
    ax.grid(axis="x", visible=False)
    side = [
        ("fatigue life\n(cycles)", "life_cycles", True),
        ("shaft mass\n(kg)", "mass_kg", False),
        ("max deflection\n(mm)", "max_deflection_mm", False),
    ]
    for i, (lab, k, log) in enumerate(side):
        a = fig.add_subplot(gs[0, i + 1])
        vals = [d.get(k) for d in designs]
        if log:
            finite = [v for v in vals if isinstance(v, (int, float))]
            dl = max([d.get("design_life") or 1e6 for d in designs])
            cap = max(finite + [dl]) * 30
            hv = [v if isinstance(v, (int, float)) else cap for v in vals]
        else:
            hv = [v or 0 for v in vals]
        bars = a.bar(
            range(nd),
            hv,
            0.7,
            color=[greys[j % 6] for j in range(nd)],
            edgecolor=INK,
            lw=0.6,
            hatch=[hatches[j % 6] for j in range(nd)],
        )
        for b, v in zip(bars, vals):
            if v is None:
                t = "n/a"
            elif v == "infinite":
                t = "infinite"
            elif log:
                t = f"{v:.3g}".replace("e+0", "e").replace("e+", "e")
            else:
                t = f"{v:.3f}"
            a.annotate(
                t,
                (b.get_x() + b.get_width() / 2, b.get_height()),
                xytext=(0, 2),
                textcoords="offset points",
                ha="center",
                fontsize=6.5,
            )
        if log:
            a.set_yscale("log")
            a.axhline(dl, color=CRIT_COLOR, lw=1.5, ls="-", label="design life")
            a.set_ylim(min(finite + [dl]) / 10, cap * 4)
            a.legend(fontsize=5.5, loc="lower right")
        else:
            a.set_ylim(0, max(hv + [1e-9]) * 1.2)
        a.set_xticks(range(nd), [f"{j + 1}" for j in range(nd)])
        a.set_xlabel("design")
        a.set_title(lab, fontsize=7.5)
        a.grid(axis="x", visible=False)
    fig.suptitle("Design comparison", fontsize=9, fontweight="bold")
    return fig


def fig_compare_moments(cmp: dict, fig=None):
    """Resultant bending moment of every case of every design on one axis: design by colour and
    marker, case by line style."""
    fig = _new(fig, h=3.6)
    ax = fig.add_subplot()
    for j, d in enumerate(cmp["designs"]):
        for i, (case, dg) in enumerate((d.get("moment_diagrams") or {}).items()):
            ax.plot(
                dg["x_mm"],
                dg["M_Nm"],
                color=COLORS[(j + 1) % 6 if j else 0],
                ls=DASHES[i % 6],
                lw=1.3 if j == 0 else 1.1,
                label=f"{j + 1}: {d['label']}, {case}",
            )
    ax.set_xlabel("x along the shaft (mm)")
    ax.set_ylabel("resultant bending moment |M| (N·m)")
    ax.set_title("Bending moment diagrams, all designs and cases")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=6, ncol=2, loc="upper center")
    return fig


def fig_duty(result: Result, fig=None):
    """The duty block at its governing location: damage per event, and the counted cycles
    (amplitude against mean, marker area ∝ count, colour = damage share)."""
    fig = _new(fig, h=3.4)
    d = result.duty
    ax1, ax2 = fig.subplots(1, 2, width_ratios=[1, 1.4])
    if d is None:
        not_run(ax1, "no duty block")
        not_run(ax2, "no duty block")
        return fig
    names = [f"{i + 1}. {c}" for i, (c, _, _) in enumerate(d.events)]
    dmg = np.array([x for *_, x in d.events])
    total = dmg.sum() or 1.0
    ax1.barh(names[::-1], (dmg / total * 100)[::-1], color=CRIT_COLOR, edgecolor=INK, linewidth=0.5, zorder=3)
    ax1.set_xlabel("share of the block's damage (%)")
    ax1.set_title("Damage per event", fontsize=8)
    cyc = [c for c in d.cycles if c.count > 0]
    if cyc:
        sa = np.array([c.sigma_a for c in cyc]) / 1e6
        sm = np.array([c.sigma_m for c in cyc]) / 1e6
        cnt = np.array([c.count for c in cyc])
        share = np.array([c.damage for c in cyc]) / (sum(c.damage for c in cyc) or 1.0)
        sc = ax2.scatter(
            sm,
            sa,
            s=12 + 60 * np.sqrt(cnt / cnt.max()),
            c=share * 100,
            cmap="viridis",
            edgecolors=INK,
            linewidths=0.4,
            zorder=3,
        )
        fig.colorbar(sc, ax=ax2, label="damage share (%)")
        for x, y, n in zip(sm, sa, cnt):
            ax2.annotate(f"{n:g}", (x, y), xytext=(3, 3), textcoords="offset points", fontsize=6)
    ax2.axhline(
        result.fatigue.curve.endurance / 1e6, color=COLORS[1], ls=DASHES[1], lw=0.9, label="endurance at zero mean"
    )
    ax2.set_xlabel("mean σ'm (MPa)")
    ax2.set_ylabel("amplitude σ'a (MPa)")
    ax2.set_title(f"Counted cycles per block at {d.governed_by} (count beside each)", fontsize=8)
    ax2.legend(fontsize=6, loc="upper right")
    return fig


def _branch(curve, rule, s0, sig0, eps0, s1, n=40, Kp=None):
    """Points (ε, σ) of the Masing branch from (σ0, ε0) at elastic s0 to elastic s1 (Pa -> MPa)."""
    ds = np.linspace(0.0, abs(s1 - s0), n)
    dsig, deps = notch_range(ds, curve, rule, Kp)
    sg = np.sign(s1 - s0)
    return eps0 + sg * np.asarray(deps), (sig0 + sg * np.asarray(dsig)) / 1e6


def fig_local_strain(result: Result, fig=None):
    """Life past yield: the stabilised loop of the governing cycle on the stable cyclic curve (and
    the elastic notch stress it replaces), the damage parameter's life curve with that loop's point,
    and with a local-strain duty block the block's path at its governing location."""
    fig = _new(fig, h=3.5)
    f = result.fatigue
    L = None if f is None else f.local_strain
    d = result.duty
    path = None if d is None else d.local_path
    axes = fig.subplots(1, 3 if path is not None else 2)
    if L is None:
        for ax in axes:
            not_run(ax, "no location needed the local strain approach")
        return fig
    c, rule = L.curve, L.notch_rule
    ax = axes[0]
    smax = max(abs(L.sigma_max), abs(L.sigma_min)) * 1.15
    sg = np.linspace(-smax, smax, 200)
    ax.plot(c.strain(sg), sg / 1e6, color="0.6", lw=0.8, ls=DASHES[1], label="stable cyclic curve")
    sig0 = L.sigma_max
    eps0 = float(c.strain(sig0))
    up = np.linspace(0, sig0, 60)
    ax.plot(c.strain(up), up / 1e6, color=INK, lw=0.8, ls=DASHES[3], label="first loading")
    e1, s1 = _branch(c, rule, L.s_hi, sig0, eps0, L.s_lo, Kp=L.Kp)
    e2, s2 = _branch(c, rule, L.s_lo, L.sigma_min, e1[-1], L.s_hi, Kp=L.Kp)
    ax.plot(np.r_[e1, e2], np.r_[s1, s2], color=CRIT_COLOR, lw=1.6, label="stabilised loop")
    ax.plot(
        [L.s_hi / c.E], [L.s_hi / 1e6], "x", color=COLORS[1], ms=6, label=f"elastic notch stress {L.s_hi / 1e6:.0f} MPa"
    )
    ax.set_xlabel("local strain ε")
    ax.set_ylabel("local stress σ (MPa)")
    ax.set_title(textwrap.fill(f"{L.governed_by}: {' ↔ '.join(L.cycle)}", 34), fontsize=7)
    ax.legend(fontsize=5.8, loc="lower right")
    ax.grid(True, lw=0.3)
    ax = axes[1]
    N = np.logspace(0, 8, 200)
    if L.damage_parameter == "swt":
        P = np.sqrt(np.asarray(damage_parameter_at(N, c, "swt")) * c.E) / 1e6
        ax.loglog(N, P, color=INK, lw=1.4, label="SWT curve √(σmax·εa·E)")
        y = math.sqrt(max(L.sigma_max, 0.0) * L.eps_a * c.E) / 1e6
        ax.set_ylabel("damage parameter P_SWT (MPa)")
    else:
        ax.loglog(N, np.asarray(damage_parameter_at(N, c, "morrow")), color=INK, lw=1.4, label="strain-life curve")
        y = L.eps_a
        ax.set_ylabel("strain amplitude εa")
    if math.isfinite(L.life) and y > 0:
        ax.plot([L.life], [y], "o", mfc=CRIT_COLOR, mec=INK, ms=7, label=f"loop: {L.life:,.0f} cycles")
    dl = f.settings.design_life
    ax.axvline(dl, color="0.4", ls=DASHES[2], lw=0.9, label=f"design life {dl:.3g}")
    ax.set_xlabel("cycles N")
    ax.set_title(
        "Life of the loop\n(" + ("curve estimated from Sut" if L.estimated else "material constants") + ")", fontsize=7
    )
    ax.legend(fontsize=5.8, loc="upper right")
    ax.grid(True, which="major", lw=0.3)
    if path is not None:
        ax = axes[2]
        pc = path.curve
        k0 = next(k for k, p in enumerate(path.parent) if p < 0)
        first = np.linspace(0, path.sigma[k0], 60)
        ax.plot(pc.strain(first), first / 1e6, color=INK, lw=0.8, ls=DASHES[3])
        for i, j in path.loops:  # each closed loop: its two branches
            e1, s1 = _branch(pc, path.notch_rule, path.s[i], path.sigma[i], path.eps[i], path.s[j], Kp=path.Kp)
            e2, s2 = _branch(pc, path.notch_rule, path.s[j], path.sigma[j], path.eps[j], path.s[i], Kp=path.Kp)
            ax.plot(np.r_[e1, e2], np.r_[s1, s2], color=COLORS[1 + path.owner[j] % 5], lw=1.0)
        for e in range(len(path.s) // 2 if result.fatigue.settings.rotating else 0):
            a, b = 2 * e, 2 * e + 1  # an event's inner loops hang from its last point
            e1, s1 = _branch(pc, path.notch_rule, path.s[b], path.sigma[b], path.eps[b], path.s[a], Kp=path.Kp)
            e2, s2 = _branch(pc, path.notch_rule, path.s[a], s1[-1] * 1e6, e1[-1], path.s[b], Kp=path.Kp)
            ax.plot(np.r_[e1, e2], np.r_[s1, s2], color=COLORS[1 + path.owner[b] % 5], lw=0.6, ls=DASHES[3])
        ax.plot(path.eps, path.sigma / 1e6, "o", color=INK, ms=2.5)
        ax.set_xlabel("local strain ε")
        ax.set_title(textwrap.fill(f"Duty block at {d.governed_by}: loops of one period", 34), fontsize=7)
        ax.grid(True, lw=0.3)
    return fig


def fig_pareto(rows: list, front: list, fig=None):
    """A sweep's designs: shaft mass against the governing check's FOS over its requirement;
    passing designs filled, failing hollow, the Pareto front (no design lighter and safer) joined."""
    fig = _new(fig, h=3.6)
    ax = fig.add_subplot()
    ok = [
        r
        for r in rows
        if isinstance(r.get("mass_kg"), (int, float)) and isinstance(r.get("governing_ratio"), (int, float))
    ]
    if not ok:
        not_run(ax, "no design ran to a result")
        return fig
    for passed, style in (
        (True, dict(color=COLORS[3], label="passes every check")),
        (False, dict(facecolors="none", edgecolors=CRIT_COLOR, label="fails a check")),
    ):
        pts = [r for r in ok if (r["verdict"] == "pass") == passed]
        if pts:
            ax.scatter([r["mass_kg"] for r in pts], [r["governing_ratio"] for r in pts], s=28, zorder=3, **style)
    fr = sorted((rows[i] for i in front), key=lambda r: r["mass_kg"])
    if len(fr) > 1:
        ax.plot(
            [r["mass_kg"] for r in fr],
            [r["governing_ratio"] for r in fr],
            color=INK,
            lw=0.8,
            ls=DASHES[1],
            zorder=2,
            label="Pareto front",
        )
    for r in ok:
        ax.annotate(
            ", ".join(f"{v:g}" for v in r["values"].values()),
            (r["mass_kg"], r["governing_ratio"]),
            xytext=(3, 3),
            textcoords="offset points",
            fontsize=5.5,
        )
    ax.axhline(1.0, color="0.4", lw=0.9, ls=DASHES[2], label="required")
    ax.set_xlabel("shaft mass (kg)")
    ax.set_ylabel("governing FOS / required")
    ax.set_title("Design sweep: " + " × ".join(rows[0]["values"]) + " (labels: the varied values)")
    ax.legend(fontsize=6.5)
    return fig


def fig_convergence(result: Result, fig=None):
    """Mesh convergence of a converged check: each keyseat's FE peak (its largest case) and the FE
    fatigue FOS against the relative fillet element size, with the Richardson estimate at
    h = 0 and its error band."""
    fig = _new(fig, h=3.2)
    c = result.convergence
    ax1, ax2 = fig.subplots(1, 2)
    if c is None:
        not_run(ax1, "no convergence study (run with --mesh converged)")
        not_run(ax2, "no convergence study")
        return fig
    h = np.array([1.0 / lv.refine for lv in c.levels])
    for k, (ks, per) in enumerate(c.peaks.items()):
        case = max(per, key=lambda cs: per[cs].values[-1])
        r = per[case]
        col = COLORS[k % len(COLORS)]
        ax1.plot(h, np.array(r.values) / 1e6, "o-", color=col, lw=0.9, ms=3.5, label=f"{ks} ({case}): {r.trend}")
        ax1.errorbar([0.0], [r.estimate / 1e6], yerr=[[r.error / 1e6]], fmt="s", color=col, ms=3.5, capsize=3, lw=0.9)
    ax1.set_xlabel("fillet element size / default's")
    ax1.set_ylabel("FE peak σvM (MPa)")
    ax1.set_xlim(-0.08, 1.08)
    ax1.set_title("Keyseat peaks per level; square: extrapolated ± band", fontsize=8)
    ax1.legend(fontsize=5.5, loc="best")
    r = c.fatigue_fos
    if r is None:
        not_run(ax2, "no FE fatigue FOS")
    else:
        ax2.plot(h, r.values, "o-", color=CRIT_COLOR, lw=0.9, ms=3.5, label=f"levels ({r.trend})")
        ax2.errorbar(
            [0.0],
            [r.estimate],
            yerr=[[r.error]],
            fmt="s",
            color=INK,
            ms=3.5,
            capsize=3,
            lw=0.9,
            label=f"estimate {r.estimate:.3g} ± {r.error:.2g}",
        )
        ax2.set_xlabel("fillet element size / default's")
        ax2.set_ylabel("FE fatigue FOS, governing node")
        ax2.set_xlim(-0.08, 1.08)
        ax2.set_title("Fatigue FOS per level", fontsize=8)
        ax2.legend(fontsize=6, loc="best")
    return fig


def linearized_governing(result: Result):
    """The "linearized ligament" static check of the smallest safety factor, or None."""
    lin = [c for c in result.static if c.method == "linearized ligament" and c.line is not None]
    return min(lin, key=lambda c: c.fos) if lin else None


def fig_linearized(result: Result, fig=None):
    """The governing stress classification line on the keyseat's cross-section, and the FE stress
    through the wall along it: total, membrane and membrane + bending (von Mises, and the hoop
    component σtt), ASME VIII-2 Annex 5-A."""
    fig = _new(fig, h=3.0)
    ax0, ax1, ax2 = fig.subplots(1, 3, width_ratios=[1.0, 1.25, 1.25])
    c = linearized_governing(result)
    if c is None:
        for ax in (ax0, ax1, ax2):
            not_run(ax, fe_absent_text(result) if not fe_ran(result) else "no keyseat in a hollow segment")
        return fig
    ln = c.line
    ks = result.model.shaft.keyseat(c.feature.removeprefix("keyseat "))
    seg = result.model.shaft.segment_at(ks.x)
    R, Ri, b, d, r = seg.od / 2e-3, seg.id / 2e-3, ks.width * 1e3, ks.depth * 1e3, ks.fillet * 1e3
    ca, sa = math.cos(ks.angle), math.sin(ks.angle)

    def local(p):  # (w, radial) in mm in the keyseat's frame
        return (-p[1] * sa + p[2] * ca) * 1e3, (p[1] * ca + p[2] * sa) * 1e3

    th = np.linspace(-0.6, 0.6, 200) * (b / R + 0.5)
    for rad in (R, Ri):
        keep = np.abs(rad * np.sin(th)) > b / 2 if rad == R else np.ones_like(th, bool)
        w, y = rad * np.sin(th), rad * np.cos(th)
        ax0.plot(np.where(keep, w, np.nan), np.where(keep, y, np.nan), color=INK, lw=0.9, ls="-")
    yf, top = R - d, math.sqrt(R**2 - (b / 2) ** 2)
    arc = np.linspace(0, math.pi / 2, 20)
    for s_ in (-1, 1):
        fw, fy = s_ * (b / 2 - r + r * np.sin(arc)), yf + r - r * np.cos(arc)
        ax0.plot([s_ * b / 2, s_ * b / 2], [yf + r, top], color=INK, lw=0.9, ls="-")
        ax0.plot(fw, fy, color=INK, lw=0.9, ls="-")
    ax0.plot([-(b / 2 - r), b / 2 - r], [yf, yf], color=INK, lw=0.9, ls="-")
    (w0, y0), (w1, y1) = local(ln.line.start), local(ln.line.end)
    ax0.plot([w0, w1], [y0, y1], color=CRIT_COLOR, lw=2.0, ls="-", solid_capstyle="butt", label="SCL")
    ax0.annotate("s = 0", (w0, y0), xytext=(4, -8), textcoords="offset points", fontsize=6, color=CRIT_COLOR)
    ax0.set_aspect("equal")
    ax0.set_xlim(-1.3 * b, 1.3 * b)
    ax0.set_ylim(Ri - 0.5, R + 0.5)
    ax0.set_xlabel("across the keyseat (mm)")
    ax0.set_ylabel("radius (mm)")
    ax0.set_title(f"{ks.name} at x = {ln.line.x * 1e3:.1f} mm", fontsize=8)
    ax0.legend(fontsize=6, loc="upper right")
    s = np.asarray(ln.s)
    tot = np.asarray(ln.total)
    m, bnd = np.asarray(ln.membrane), np.asarray(ln.bending)
    mb = m[None] + bnd[None] * (1 - 2 * s)[:, None]
    t_mm = ln.line.t * 1e3
    x = s * t_mm
    ax1.plot(x, von_mises(tot) / 1e6, color=COLORS[0], ls=DASHES[0], label="total (FE)")
    ax1.plot(x, np.full_like(x, ln.sigma_m / 1e6), color=COLORS[1], ls=DASHES[1], label="membrane")
    ax1.plot(x, von_mises(mb) / 1e6, color=COLORS[2], ls=DASHES[2], label="membrane + bending")
    Sy = result.model.material.Sy / 1e6
    for lim, lab in ((Sy, "Sy"), (1.5 * Sy, "1.5·Sy")):
        ax1.axhline(lim, color="0.5", lw=0.6, ls=(0, (2, 2)))
        ax1.annotate(
            lab, (x[-1], lim), xytext=(-2, 2), textcoords="offset points", ha="right", fontsize=6, color="0.35"
        )
    ax1.set_xlabel(f"s from the bore (mm), t {t_mm:.2f} mm")
    ax1.set_ylabel("von Mises (MPa)")
    ax1.set_title(f"{c.case}: σm {ln.sigma_m / 1e6:.0f}, σm+b {ln.sigma_mb / 1e6:.0f} MPa", fontsize=8)
    ax1.legend(fontsize=6)
    ax2.plot(x, tot[:, 1] / 1e6, color=COLORS[0], ls=DASHES[0], label="total σtt (FE)")
    ax2.plot(x, np.full_like(x, m[1] / 1e6), color=COLORS[1], ls=DASHES[1], label="membrane")
    ax2.plot(x, mb[:, 1] / 1e6, color=COLORS[2], ls=DASHES[2], label="membrane + bending")
    ax2.plot(x, tot[:, 2] / 1e6, color=COLORS[3], ls=DASHES[3], lw=0.9, label="total σxx (FE)")
    ax2.set_xlabel(f"s (mm), {ln.line.where}")
    ax2.set_ylabel("stress (MPa)")
    ax2.set_title("hoop σtt and axial σxx", fontsize=8)
    ax2.legend(fontsize=6)
    return fig
