"""The Haigh (σm, σa) diagram: the mean-stress criteria, Langer's yield line, the worst section of
every feature with the governing load line, and the FE surface point."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from shaftfem.output.fmt import f_fos, shown
from shaftfem.output.fmt import fixed as fmt
from shaftfem.reporting.figures.common import join_names
from shaftfem.reporting.figures.style import COLORS, CRIT_COLOR, DASHES, INK, new_figure, not_run
from shaftfem.strength.criteria import CRITERIA, mean_factor

if TYPE_CHECKING:
    from shaftfem.assess.fatigue import SectionCheck
    from shaftfem.output.results import Result


def _strengths(result: Result):
    """(Sf at the design life, Sut, Sy), MPa: the Haigh diagram's intercepts."""
    mat = result.model.material
    f = result.fatigue
    Sf = f.Sf if f.Sf and math.isfinite(f.Sf) else f.Se
    return Sf / 1e6, mat.Sut / 1e6, mat.Sy / 1e6


def criterion_line(name: str, Se: float, Sut: float, Sy: float, sm: np.ndarray) -> np.ndarray:
    """σa on the criterion's failure line at mean σm (Shigley 9th ed. eqs. 6-45 to 6-48)."""
    return Se * mean_factor(sm, Sut, Sy, name)


@dataclass
class GoverningPoint:
    """The worst closed-form section of one feature (or of twin features whose worst sections
    coincide): ``section`` the fatigue stage's :class:`~shaftfem.assess.fatigue.SectionCheck`
    (SI), ``names`` the features it stands for, ``label`` their joined name."""

    section: SectionCheck
    names: list
    label: str

    @property
    def fos(self) -> float:
        return self.section.fos


def _point_key(s) -> tuple:
    """Where a section sits on the Haigh diagram, at the results file's printed precision
    (x to 0.001 mm, stresses to 0.001 MPa): twin features with one key are one point."""
    return (round(s.x * 1e3, 3), round(s.sigma_a / 1e6, 3), round(s.sigma_m / 1e6, 3))


def governing_points(result: Result) -> list[GoverningPoint]:
    """The worst section of every feature (min FOS per feature label), governing first; features
    whose worst points coincide (twin keyseats 180° apart) are merged, with a joined label."""
    best: dict = {}
    for s in (result.fatigue.sections if result.fatigue is not None else None) or []:
        k = s.feature
        if s.fos is None or not math.isfinite(s.fos):
            continue
        if k not in best or s.fos < best[k].fos:
            best[k] = s
    merged: dict = {}
    for s in sorted(best.values(), key=lambda s: s.fos):
        key = _point_key(s)
        if key in merged:
            merged[key].names.append(s.feature)
        else:
            merged[key] = GoverningPoint(section=s, names=[s.feature], label="")
    out = list(merged.values())
    for p in out:
        p.label = join_names(p.names)
    return out


def fig_haigh(result: Result, fig=None):
    """Haigh (σm, σa) diagram: the chosen criterion's line bold, the others faint, Langer's
    first-cycle yield line, and the operating point of each feature's worst section with its
    load line; the FE surface point when FE ran."""
    fig = new_figure(fig, h=4.6)
    ax = fig.add_subplot()
    f = result.fatigue
    if f is None:
        not_run(ax, "fatigue stage not run")
        return fig
    Sf, Sut, Sy = _strengths(result)
    crit = f.settings.criterion or "goodman"
    sm = np.linspace(0, Sut, 400)
    for i, name in enumerate(CRITERIA):
        y = criterion_line(name, Sf, Sut, Sy, sm)
        ok = y >= 0
        if name == crit:
            ax.plot(sm[ok], y[ok], color=INK, lw=2.0, ls="-", label=f"{name} (chosen)", zorder=4)
        else:
            ax.plot(sm[ok], y[ok], color="0.6", lw=0.9, ls=DASHES[i + 1], label=name, zorder=2)
    ax.plot([0, Sy], [Sy, 0], color=COLORS[1], lw=0.9, ls=(0, (1, 1.5)), label="Langer first-cycle yield")
    pts = governing_points(result)
    marks = "osD^vP"
    for i, p in enumerate(pts[:6]):
        s = p.section
        sig_m, sig_a = s.sigma_m / 1e6, s.sigma_a / 1e6
        gov = i == 0
        n = float(s.fos if s.fos_stress_life is None else s.fos_stress_life)  # this diagram's criterion
        extra = f"; local strain n = {f_fos(s.fos, none='n/a')}" if s.life_method == "local-strain" else ""
        ax.plot(
            [sig_m],
            [sig_a],
            marker=marks[i],
            ms=7 if gov else 5,
            mfc=CRIT_COLOR if gov else "white",
            mec=INK,
            ls="none",
            zorder=6,
            label=f"{p.label} @ {fmt(s.x * 1e3, 1)} mm: n = {f_fos(n, none='n/a')}{extra}",
        )
        if gov:
            ax.plot(
                [0, n * sig_m],
                [0, n * sig_a],
                color=CRIT_COLOR,
                lw=0.8,
                ls=(0, (4, 2)),
                zorder=5,
                label="load line of the governing point",
            )
    fe = f.fe
    if fe is not None and np.isfinite(fe.sigma_a[fe.imin]):
        i = fe.imin
        n_sl = fe.min_fos if fe.fos_stress_life is None else float(fe.fos_stress_life[i])
        extra = (
            f"; local strain n = {f_fos(shown(fe.min_fos), none='n/a')}"
            if fe.local is not None and fe.local.mask[i]
            else ""
        )
        ax.plot(
            [fe.sigma_m[i] / 1e6],
            [fe.sigma_a[i] / 1e6],
            marker="*",
            ms=10,
            mfc=COLORS[3],
            mec=INK,
            ls="none",
            zorder=7,
            label=f"FE surface node ({fe.zone[i]}): n = {f_fos(shown(n_sl), none='n/a')}{extra}",
        )
    # the axes hold every point drawn (a notch's FE point can lie far beyond Sy)
    shown_m = [s.section.sigma_m / 1e6 for s in pts[:6]]
    shown_a = [s.section.sigma_a / 1e6 for s in pts[:6]]
    if fe is not None and np.isfinite(fe.sigma_a[fe.imin]):
        shown_m.append(fe.sigma_m[fe.imin] / 1e6)
        shown_a.append(fe.sigma_a[fe.imin] / 1e6)
    ax.set_xlim(0, max([Sut * 1.02] + [v * 1.08 for v in shown_m]))
    ax.set_ylim(0, max([max(Sy, Sf) * 1.08] + [v * 1.08 for v in shown_a]))
    ax.set_xlabel("mean von Mises stress σ'm (MPa)")
    ax.set_ylabel("alternating von Mises stress σ'a (MPa)")
    ax.set_title(
        f"Haigh diagram: {crit}, Se = {fmt(Sf, 1)} MPa at the design life, Sut = {fmt(Sut, 1)}, Sy = {fmt(Sy, 1)} MPa"
    )
    ax.legend(loc="upper right", fontsize=6.2)
    for v, lab in ((Sut, "Sut"), (Sy, "Sy")):
        ax.annotate(lab, (v, 0), xytext=(0, 3), textcoords="offset points", ha="center", fontsize=6)
    ax.annotate("Se", (0, Sf), xytext=(3, 2), textcoords="offset points", fontsize=6)
    return fig
