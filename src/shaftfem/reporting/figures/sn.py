"""The stress-life (S-N) curve with its endurance limit, the design life and the life point."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from shaftfem.output.fmt import fixed as fmt
from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, DASHES, INK, new_figure, not_run

if TYPE_CHECKING:
    from shaftfem.output.results import Result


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
    fig = new_figure(fig, h=3.8)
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
