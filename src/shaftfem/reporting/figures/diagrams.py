"""Along the shaft: the beam diagrams (shear, moments, torque, deflection) of a case and its
closed-form stresses with the FE surface maxima overlaid, the critical sections marked."""

from __future__ import annotations

import textwrap
from typing import TYPE_CHECKING

import numpy as np

from shaftfem.output.fmt import fixed as fmt
from shaftfem.reporting.figures.common import fe_absent_text, fe_case, join_names
from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, DASHES, INK, new_figure

if TYPE_CHECKING:
    from shaftfem.output.results import Result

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
    fig = new_figure(fig, h=7.4)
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


def fig_stress(result: Result, case: str, fig=None):
    """Closed-form stresses along x with the FE surface maxima overlaid (the cross-check)."""
    st = result.closed.cases[case]
    x = np.asarray(result.statics.cases[case].x, float) * 1e3
    fig = new_figure(fig, h=3.6)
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
    fe = fe_case(result, case)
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
                    join_names([g[1] for g in group]) + (f"\nk_FE {fmt(k)}" if k is not None else ""),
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
