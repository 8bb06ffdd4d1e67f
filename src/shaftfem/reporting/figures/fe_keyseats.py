"""The FE surface around each keyseat unrolled into (x, θ) maps: von Mises of a case, or the
fatigue stage's safety factor per surface node."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.patches import Rectangle

from shaftfem.output.fmt import f_fos, shown
from shaftfem.output.fmt import fixed as fmt
from shaftfem.reporting.figures.common import fe_absent_text, fe_case, fe_ran, segment_at_mm, shaft_extent
from shaftfem.reporting.figures.style import INK, colormap, new_figure, not_run
from shaftfem.reporting.figures.surface import FOS_FIELD, Surface, vm_field_name

if TYPE_CHECKING:
    from shaftfem.output.results import Result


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
    fe = fe_case(result, case) if not fos_map else (result.fatigue.fe if result.fatigue is not None else None)
    if surf is None:
        key = None
    else:
        key = (FOS_FIELD if FOS_FIELD in surf.data else None) if fos_map else vm_field_name(surf, case)
    fig = new_figure(fig, h=unrolled_height(n) if fe and key and ks_list else 1.0)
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
    cmap = colormap().reversed() if fos_map else colormap()
    if fos_map:
        req = _required_fatigue_fos(result)
        fig.suptitle(
            f"FE fatigue safety factor around the keyseats (surface nodes; minimum "
            f"{f_fos(shown(fe.min_fos), none='n/a')} at {fe.zone[fe.imin]})\nsurface unrolled: θ from the "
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
        seg_od = segment_at_mm(shaft, kx).od * 1e3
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
