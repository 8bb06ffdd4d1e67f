"""Stress linearization through a keyseat's ligament (ASME VIII-2 Annex 5-A): the governing stress
classification line on the section and the FE stress along it."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from shaftfem.fe.field import von_mises
from shaftfem.reporting.figures.common import fe_absent_text, fe_ran
from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, DASHES, INK, new_figure, not_run

if TYPE_CHECKING:
    from shaftfem.output.results import Result


def linearized_governing(result: Result):
    """The "linearized ligament" static check of the smallest safety factor, or None."""
    lin = [c for c in result.static if c.method == "linearized ligament" and c.line is not None]
    return min(lin, key=lambda c: c.fos) if lin else None


def fig_linearized(result: Result, fig=None):
    """The governing stress classification line on the keyseat's cross-section, and the FE stress
    through the wall along it: total, membrane and membrane + bending (von Mises, and the hoop
    component σtt), ASME VIII-2 Annex 5-A."""
    fig = new_figure(fig, h=3.0)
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
