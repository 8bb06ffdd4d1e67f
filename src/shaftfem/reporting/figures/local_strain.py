"""Life past yield: the stabilised loop on the cyclic curve, its point on the damage parameter's
life curve, and a local-strain duty block's path."""

from __future__ import annotations

import math
import textwrap
from typing import TYPE_CHECKING

import numpy as np

from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, DASHES, INK, new_figure, not_run
from shaftfem.strength.strainlife import damage_parameter_at, notch_range

if TYPE_CHECKING:
    from shaftfem.output.results import Result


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
    fig = new_figure(fig, h=3.5)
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
