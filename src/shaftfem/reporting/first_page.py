"""The report's first page, the parts a team acts on: the verdict banner (wrapped to the text
width), the checks with their margins, where each failing check sits on a small shaft sketch
(the governing one, of the smallest FOS/required, in red), and the remedy table.

Drawn on the page Figure of reporting.layout.Doc in inches from the page's lower left corner,
inside MARGIN … PAGE_W − MARGIN.
"""

from __future__ import annotations

import math

from matplotlib.patches import FancyBboxPatch, Polygon, Rectangle

from shaftfem.output.fmt import f_fos, f_g
from shaftfem.reporting.layout import FAIL_C, MARGIN, PAGE_H, PAGE_W, PASS_C, TEXT_W, Col, wrap_text
from shaftfem.reporting.remedies import rows as remedy_rows

BANNER_FONT = 8.5
BANNER_TEXT_X = 2.3  # in, from the banner's left edge: where the list of failing checks starts
SKETCH_H = 1.2  # in, the shaft sketch's height


def _n(v):
    return None if v is None else (float(v) if not isinstance(v, str) else v)


def banner(doc, result) -> None:
    """The verdict and the failing checks, the list wrapped inside the text width."""
    fig = doc.fig
    ok = result.verdict == "pass"
    failing = [c.name for c in result.checks if not c.passed]
    text = (
        "every safety factor meets its requirement" if ok else "below the required safety factor: " + ", ".join(failing)
    )
    width = (TEXT_W - BANNER_TEXT_X - 0.15) * 72
    lines = wrap_text(text, width, BANNER_FONT)
    lh = BANNER_FONT / 72 * 1.3
    h = max(0.45, lh * len(lines) + 0.2)
    fig.add_artist(
        FancyBboxPatch(
            (MARGIN / PAGE_W, (doc.y - h) / PAGE_H),
            TEXT_W / PAGE_W,
            h / PAGE_H,
            boxstyle="square,pad=0",
            transform=fig.transFigure,
            fc=PASS_C if ok else FAIL_C,
            ec="none",
            alpha=0.15,
        )
    )
    doc._t(
        MARGIN + 0.15,
        doc.y - h / 2,
        f"Verdict: {result.verdict.upper()}",
        fontsize=14,
        fontweight="bold",
        color=PASS_C if ok else FAIL_C,
        va="center",
    )
    y = doc.y - h / 2 + lh * (len(lines) - 1) / 2
    for ln in lines:
        doc._t(MARGIN + BANNER_TEXT_X, y, ln, fontsize=BANNER_FONT, va="center")
        y -= lh
    doc.y -= h + 0.2


def margin_text(fos, required) -> str:
    """FOS/required − 1 as a signed percentage ('-' where not finite).

    >>> margin_text(1.19, 1.5), margin_text(3.0, 1.5), margin_text(float("inf"), 1.5)
    ('-21 %', '+100 %', '-')
    """
    if fos is None or required in (None, 0) or not math.isfinite(fos):
        return "-"
    return f"{(fos / required - 1) * 100:+.0f} %"


def checks_table(doc, result) -> None:
    """Every check: FOS, required, margin, pass/FAIL, and where it sits."""
    where = locations(result)
    rows = [
        [
            c.name,
            f_fos(_n(c.fos)),
            f_g(c.required),
            margin_text(c.fos, c.required),
            "pass" if c.passed else "FAIL",
            where.get(c.name, ("", None))[0],
        ]
        for c in result.checks
    ]
    doc.table(
        [
            Col("check"),
            Col("safety factor", "right"),
            Col("required", "right"),
            Col("margin", "right"),
            Col("result", "center"),
            Col("where", wrap=True),
        ],
        rows,
        caption="Safety factors against the required values; margin = FOS / required − 1",
        highlight=lambda i: None if rows[i][4] == "pass" else FAIL_C,
        size=8,
    )


def locations(result) -> dict:
    """check name -> (where, x m or None) of its governing location."""
    out = {}
    m = result.model
    for c in result.checks:
        x, txt = None, ""
        if c.name.startswith("static"):
            g = result.static_governing
            x, txt = g.x, f"{g.method}" + (f", {g.feature}" if g.feature else "") + f", case {g.case}"
        elif c.name.startswith("fatigue") and result.fatigue is not None:
            x, txt = result.fatigue.at_x, result.fatigue.governed_by
        elif c.name.startswith("key "):
            key = next((k for k in m.keys if c.name in (f"key {k.name}", f"key {k.name} fatigue")), None)
            if key is not None:
                x, txt = m.shaft.keyseat(key.keyseats[0]).x, ", ".join(key.keyseats)
        elif c.name == "bearing slope" and result.dynamics is not None:
            _, case, sup = result.dynamics.slope_ratio
            s = next((s for s in m.supports if s.name == sup), None)
            if s is not None:
                x, txt = s.x, f"{sup}, case {case}"
        if x is not None and math.isfinite(x):
            txt += f", x = {x * 1e3:.1f} mm"
        out[c.name] = (txt, x)
    return out


def governing(result):
    """The check of the smallest FOS/required (the failing one that fails most)."""
    ok = [c for c in result.checks if c.required and math.isfinite(c.fos)]
    return min(ok, key=lambda c: c.fos / c.required, default=None)


def sketch(doc, result) -> None:
    """A small shaft outline with a marker at each failing check's location (the governing one in
    red); for a passing design, at the check of least margin (green)."""
    fig = doc.fig
    h = SKETCH_H
    ax = fig.add_axes((MARGIN / PAGE_W, (doc.y - h) / PAGE_H, TEXT_W / PAGE_W, h / PAGE_H))
    ax.set_axis_off()
    sh, m = result.model.shaft, result.model
    L = sh.length * 1e3
    R = max(s.od for s in sh.segments) * 1e3 / 2
    for s in sh.segments:
        x0, ln, ro, ri = s.x0 * 1e3, s.length * 1e3, s.od * 1e3 / 2, s.id * 1e3 / 2
        ax.add_patch(Rectangle((x0, -ro), ln, 2 * ro, fc="0.92", ec="0.2", lw=0.7))
        if ri > 0:
            for yy in (ri, -ri):
                ax.plot([x0, x0 + ln], [yy, yy], color="0.4", lw=0.5, ls=(0, (4, 2)))
    for k in sh.keyseats:
        ro = sh.segment_at(k.x).od * 1e3 / 2
        ax.add_patch(
            Rectangle(
                (k.x * 1e3 - k.length * 1e3 / 2, ro - k.depth * 1e3),
                k.length * 1e3,
                k.depth * 1e3,
                fc="white",
                ec="0.2",
                lw=0.6,
            )
        )
    for s in m.supports:
        x, yb = s.x * 1e3, -sh.segment_at(s.x).od * 1e3 / 2
        ax.add_patch(
            Polygon([(x, yb), (x - 0.35 * R, yb - 0.8 * R), (x + 0.35 * R, yb - 0.8 * R)], fc="white", ec="0.2", lw=0.7)
        )
    where = locations(result)
    gov = governing(result)
    failing = [c for c in result.checks if not c.passed and where.get(c.name, ("", None))[1] is not None]
    if not failing and gov is not None and where.get(gov.name, ("", None))[1] is not None:
        failing = [gov]  # a passing design: where its least margin is
    mark_c = FAIL_C if result.verdict == "fail" else PASS_C
    level, last = 0, None
    for c in sorted(failing, key=lambda c: where[c.name][1]):  # neighbours' labels stacked
        x = where[c.name][1] * 1e3
        is_gov = gov is not None and c.name == gov.name
        level = level + 1 if last is not None and x - last < 0.12 * L else 0
        last = x
        ax.plot([x], [R * 1.25], marker="v", ms=8 if is_gov else 6, color=mark_c if is_gov else "0.35", zorder=5)
        ax.annotate(
            f"{c.name} {f_fos(_n(c.fos))}",
            (x, R * 1.25),
            xytext=(0, 5 + 8.5 * level),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=6.5,
            color=mark_c if is_gov else "0.2",
            fontweight="bold" if is_gov else "normal",
        )
    ax.set_xlim(-0.06 * L, 1.06 * L)
    ax.set_ylim(-2.0 * R, 6.0 * R)
    if gov is not None:
        txt, x = where.get(gov.name, ("", None))
        doc._t(
            MARGIN,
            doc.y - h - 0.02,
            ("Governing" if not gov.passed else "Least margin")
            + f": {gov.name}, FOS {f_fos(_n(gov.fos))} against {f_g(gov.required)}"
            + (f" ({txt})" if txt else ""),
            fontsize=7.5,
            color=mark_c,
            style="italic",
        )
        doc.y -= 0.16
    doc.y -= h + 0.12


def first_choice(result) -> list:
    """Per failing check its lightest passing remedy (one that needs nothing else first), then the
    all-checks remedy: the rows of the first page's table."""
    out, rs = [], remedy_rows(result)
    for c in result.checks:
        if c.passed:
            continue
        ok = [r for r in rs if r["check"] == c.name and r["ok"] == "pass"]
        if ok:
            out.append(min(ok, key=lambda r: (bool(r["note"]), float(r["mass"]))))
    return out + [r for r in rs if r["check"] == "every check"]


def _table(doc, rs, caption, size) -> None:
    rows = [
        [
            r["check"],
            r["kind"],
            r["change"] + (f" ({r['note']})" if r["note"] else "") + (f"; {r['fe']}" if r["fe"] else ""),
            r["fos"],
            r["mass"],
            r["dmass"],
            r["ok"],
        ]
        for r in rs
    ]
    doc.table(
        [
            Col("check"),
            Col("kind"),
            Col("change", wrap=True),
            Col("FOS after", "right"),
            Col("mass kg", "right"),
            Col("Δ kg", "right"),
            Col("result", "center"),
        ],
        rows,
        caption=caption,
        highlight=lambda i: None if rows[i][6] == "pass" else "0.45",
        size=size,
    )


def remedy_table(doc, result) -> None:
    """The first page's remedies: per failing check its lightest passing change, and the change
    that passes every check; or a line saying why there is none."""
    if result.remedies_status == "skipped":
        if result.verdict == "fail":
            doc.para("Remedies not computed (--no-remedy).", size=7.5, color="0.3", style="italic")
        return
    if result.remedies_status == "not needed":
        return
    doc.heading("Remedies: what would pass", 2)
    rs = first_choice(result)
    if not rs:
        doc.para(
            "No change within the search ranges (od up to twice, the catalogue, the material library) passes.", size=7.5
        )
        return
    every = next((r for r in rs if r["check"] == "every check"), None)
    _table(
        doc,
        rs,
        "Per failing check the lightest change that passes it, the other inputs held, and the lightest "
        "that passes every check (" + (every["method"] if every else "closed form") + "); each FOS is "
        "the check re-run on the changed design. Every remedy computed: section 'Remedies'.",
        6.8,
    )


def remedy_details(doc, result) -> None:
    """Every remedy computed (studies.remedy), one row each."""
    rs = remedy_rows(result)
    if not rs:
        return
    doc.heading("Remedies", 2)
    _table(
        doc,
        rs,
        "Every remedy computed: for each failing check the smallest change of each kind that passes "
        "it with the other inputs held (closed-form checks re-run on the changed design; grey: it does "
        "not pass), and the lightest change that passes every check",
        6.5,
    )
