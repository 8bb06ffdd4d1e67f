"""Mesh convergence of a converged check: keyseat peaks and the FE fatigue FOS per level, with the
Richardson estimate and its band."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, INK, new_figure, not_run

if TYPE_CHECKING:
    from shaftfem.output.results import Result


def fig_convergence(result: Result, fig=None):
    """Mesh convergence of a converged check: each keyseat's FE peak (its largest case) and the FE
    fatigue FOS against the relative fillet element size, with the Richardson estimate at
    h = 0 and its error band."""
    fig = new_figure(fig, h=3.2)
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
