"""Designs side by side (``shaftfem compare``: safety factors, life, mass, moment diagrams) and a
sweep's designs with their Pareto front (``shaftfem sweep``). Drawn from the commands' records."""

from __future__ import annotations

import numpy as np

from shaftfem.output.fmt import f_fos
from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, DASHES, INK, new_figure, not_run


def fig_compare_bars(cmp: dict, fig=None):
    """Grouped bars: static, fatigue and key FOS (with the required values and the paper's) per
    design, and life, shaft mass and max deflection in their own panels; designs told apart by
    grey level and hatching (the legend of the first panel holds for all)."""
    designs = cmp["designs"]
    names = [f"{j + 1}: {d['label']}" for j, d in enumerate(designs)]
    fig = new_figure(fig, h=4.2)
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
    fig = new_figure(fig, h=3.6)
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


def fig_pareto(rows: list, front: list, fig=None):
    """A sweep's designs: shaft mass against the governing check's FOS over its requirement;
    passing designs filled, failing hollow, the Pareto front (no design lighter and safer) joined."""
    fig = new_figure(fig, h=3.6)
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
