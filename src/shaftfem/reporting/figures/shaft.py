"""The shaft drawn to scale: section and view, keyseats, bearings, hub seats and loads."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from matplotlib.patches import FancyArrowPatch, Polygon, Rectangle

from shaftfem.output.fmt import fixed as fmt
from shaftfem.reporting.figures.common import join_names, segment_at_mm, shaft_extent
from shaftfem.reporting.figures.style import COLORS, INK, WIDTH, new_figure

if TYPE_CHECKING:
    from shaftfem.output.results import Result


def _load_table(result: Result) -> dict:
    """name -> {x, width (mm), cases: {case: Load}} from the model's cases (one seat per name)."""
    out: dict = {}
    for case in result.model.cases.values():
        for ld in case.loads:
            d = out.setdefault(ld.name, {"x": ld.x * 1e3, "width": ld.width * 1e3, "cases": {}})
            d["cases"][case.name] = ld
    return out


def fig_shaft(result: Result, fig=None):
    """Shaft drawn to scale: upper half in section (hatched wall, bore), lower half in view with
    the bore as hidden lines; keyseats, bearings (triangles, axial bearing marked), hub seats and
    the loads (arrows for Fy, circled dot/cross for Fz, a curved arrow for torque) with names."""
    model = result.model
    sh = model.shaft
    L, D = shaft_extent(result)
    mass = sh.volume() * model.material.density
    u = max(D, L / 26.0)  # annotation unit (mm): scales with the drawing
    fig = new_figure(fig, h=min(4.2, max(2.4, WIDTH * 7.2 * u / (L + 2 * u))))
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
        ro = segment_at_mm(sh, k.x * 1e3).od * 1e3 / 2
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
            join_names(names),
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
        yb = -segment_at_mm(sh, x).od * 1e3 / 2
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
