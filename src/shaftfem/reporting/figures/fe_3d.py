"""FE von Mises on the shaft surface in 3D: orthographic, to scale, the whole shaft and a close-up
of its maximum (a painter's-algorithm render into a 2D axes)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.patches import Rectangle

from shaftfem.output.fmt import fixed as fmt
from shaftfem.reporting.figures.common import fe_absent_text, fe_case, shaft_extent
from shaftfem.reporting.figures.style import CRIT_COLOR, INK, colormap, new_figure, not_run
from shaftfem.reporting.figures.surface import Surface, vm_field_name

if TYPE_CHECKING:
    from shaftfem.output.results import Result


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
    rgba = colormap()(norm(np.nanmax(values[T], axis=1)))  # a face shows its hottest node: peaks stay visible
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
    fe = fe_case(result, case)
    key = vm_field_name(surf, case) if surf is not None else None
    fig = new_figure(fig, h=5.2 if fe and key else 1.0)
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
    cb = fig.colorbar(ScalarMappable(norm=norm, cmap=colormap()), cax=fig.add_subplot(gs[:, 1]))
    cb.set_label("von Mises (MPa)")
    return fig
