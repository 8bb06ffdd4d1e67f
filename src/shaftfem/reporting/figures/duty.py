"""The duty block at its governing location: damage per event and the counted cycles."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, DASHES, INK, new_figure, not_run

if TYPE_CHECKING:
    from shaftfem.output.results import Result


def fig_duty(result: Result, fig=None):
    """The duty block at its governing location: damage per event, and the counted cycles
    (amplitude against mean, marker area ∝ count, colour = damage share)."""
    fig = new_figure(fig, h=3.4)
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
