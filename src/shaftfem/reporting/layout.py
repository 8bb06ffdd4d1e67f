"""The report's layout engine: headings, paragraphs, tables and figure pages flowed down A4
pages of matplotlib Figures (matplotlib is the only dependency; PdfPages writes them)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

from matplotlib.backends.backend_agg import RendererAgg
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties
from matplotlib.patches import Rectangle

PAGE_W, PAGE_H = 8.27, 11.69  # A4, inches
MARGIN = 0.6
TOP = PAGE_H - 0.85  # below the running header
BOTTOM = 0.7  # above the footer
TEXT_W = PAGE_W - 2 * MARGIN
PASS_C, FAIL_C = "#009E73", "#D55E00"


# ---------------------------------------------------------------- text measurement

_RENDERER = None


@lru_cache(maxsize=20000)
def _width_pt(text: str, size: float, weight: str = "normal", family: str = "DejaVu Sans") -> float:
    """Rendered width of one line of text, points (2 % margin for kerning and hinting)."""
    global _RENDERER
    if _RENDERER is None:
        _RENDERER = RendererAgg(10, 10, 720)  # high dpi: hinting at 72 dpi under-measures by 5 %
    prop = FontProperties(family=family, size=size, weight=weight)
    w, _, _ = _RENDERER.get_text_width_height_descent(text, prop, ismath=False)
    return w / 10.0 * 1.02


def wrap_text(
    text: str, width_pt: float, size: float, weight: str = "normal", family: str = "DejaVu Sans"
) -> list[str]:
    """Greedy word wrap; word widths measured once each (cached) and summed with spaces."""
    out = []
    sp = _width_pt("a a", size, weight, family) - _width_pt("aa", size, weight, family)
    for para in str(text).split("\n"):
        line, w_line = "", 0.0
        for w in para.split(" "):
            ww = _width_pt(w, size, weight, family) if w else 0.0
            if not line:
                line, w_line = w, ww
            elif w_line + sp + ww <= width_pt + 1.0:  # 1 pt slack: word sums vs whole-line widths
                line, w_line = f"{line} {w}", w_line + sp + ww
            else:
                out.append(line)
                line, w_line = w, ww
        out.append(line)
    return out


# ---------------------------------------------------------------- page builder


@dataclass
class Col:
    title: str
    align: str = "left"  # left | right | center
    wrap: bool = False


@dataclass(frozen=True)
class Header:
    """What the running header and footer of every page show: the document's title, the
    verdict, the shaftfem version, the input file and its sha256 (None: not known), and the id
    of the run whose output set the document belongs to (io.atomic; None: not part of one)."""

    title: str
    verdict: str = "-"
    version: str = ""
    input_file: str = "-"
    sha256: str | None = None
    run_id: str | None = None

    @classmethod
    def of_dict(cls, d: dict) -> "Header":
        """The header of a results-shaped dict {"name", "verdict", "shaftfem_version", "input": {"file",
        "sha256"}} (the form Doc took before; kept while callers move to :class:`Header`)."""
        inp = d.get("input") or {}
        return cls(
            title=str(d.get("name", "")),
            verdict=str(d.get("verdict", "-")),
            version=str(d.get("shaftfem_version", "")),
            input_file=str(inp.get("file", "-")),
            sha256=inp.get("sha256"),
        )


class Doc:
    """Flows headings, paragraphs and tables down A4 pages (coordinates in inches from the
    bottom-left corner); figure pages are added whole. ``header`` (a :class:`Header`; a dict of
    the old results form is still taken) is what :meth:`decorate` prints on every page."""

    def __init__(self, header: Header | dict | None = None):
        if isinstance(header, dict):
            header = Header.of_dict(header)
        self.header = header if header is not None else Header("")
        self.pages: list[Figure] = []
        self.fig: Figure | None = None
        self.y = TOP
        self.fig_no = 0
        self.tab_no = 0
        self.shaft_done = False
        self.sub_used = False  # the current page already holds subfigures
        self.placements: list[Placement] = []  # figures to merge in from their own PDFs (embed)

    # pages
    def decorate(self, date: str) -> None:
        """The running header (version, title; verdict, date) and footer (input file and its
        sha256, the run id; page i of n) on every page."""
        h, n = self.header, len(self.pages)
        sha = (h.sha256 or "")[:12]
        for i, fig in enumerate(self.pages, 1):
            fig.text(
                MARGIN / PAGE_W,
                (PAGE_H - 0.45) / PAGE_H,
                f"shaftfem {h.version} · {h.title}",
                fontsize=7,
                color="0.35",
                va="bottom",
            )
            fig.text(
                1 - MARGIN / PAGE_W,
                (PAGE_H - 0.45) / PAGE_H,
                f"verdict {h.verdict.upper()} · {date}",
                fontsize=7,
                color="0.35",
                ha="right",
                va="bottom",
            )
            fig.add_artist(hline(PAGE_H - 0.5, lw=0.4, color="0.5"))
            fig.add_artist(hline(0.5, lw=0.4, color="0.5"))
            fig.text(
                MARGIN / PAGE_W,
                0.42 / PAGE_H,
                f"input {h.input_file}"
                + (f" · sha256 {sha}…" if sha else "")
                + (f" · run {h.run_id}" if h.run_id else ""),
                fontsize=6.5,
                color="0.35",
                va="top",
            )
            fig.text(
                1 - MARGIN / PAGE_W, 0.42 / PAGE_H, f"page {i} of {n}", fontsize=7, color="0.35", ha="right", va="top"
            )

    def new_page(self) -> Figure:
        self.fig = Figure(figsize=(PAGE_W, PAGE_H))
        self.pages.append(self.fig)
        self.y = TOP
        self.sub_used = False
        return self.fig

    def need(self, h: float) -> None:
        if self.fig is None or self.y - h < BOTTOM:
            self.new_page()

    def _t(self, x, y, s, **kw):
        kw.setdefault("fontsize", 8)
        kw.setdefault("va", "top")
        self.fig.text(x / PAGE_W, y / PAGE_H, s, **kw)

    # blocks
    def heading(self, text: str, level: int = 1) -> None:
        size = {1: 12, 2: 9.5}[level]
        self.need(0.75 if level == 1 else 0.6)  # keep a heading with what follows
        if level == 1 and self.y < TOP:
            self.y -= 0.12
        self._t(MARGIN, self.y, text, fontsize=size, fontweight="bold")
        self.y -= size / 72 * 1.25
        if level == 1:
            self.fig.add_artist(hline(self.y + 0.04, lw=0.8, color="0.2"))
            self.y -= 0.1
        else:
            self.y -= 0.04

    def para(
        self,
        text: str,
        size: float = 8,
        indent: float = 0.0,
        color: str = "black",
        style: str = "normal",
        weight: str = "normal",
        gap: float = 0.06,
    ) -> None:
        lines = wrap_text(text, (TEXT_W - indent) * 72, size, weight)
        lh = size / 72 * 1.35
        if len(lines) <= 6:
            self.need(lh * len(lines))  # short paragraphs are not split across pages
        for ln in lines:
            self.need(lh)
            self._t(MARGIN + indent, self.y, ln, fontsize=size, color=color, style=style, fontweight=weight)
            self.y -= lh
        self.y -= gap

    def bullets(self, items: list[str], size: float = 7.5, color: str = "black") -> None:
        for it in items:
            lines = wrap_text(it, (TEXT_W - 0.2) * 72, size)
            lh = size / 72 * 1.35
            self.need(lh * min(len(lines), 6))  # an item is not split (up to 6 lines)
            for i, ln in enumerate(lines):
                self.need(lh)
                if i == 0:
                    self._t(MARGIN + 0.05, self.y, "•", fontsize=size, color=color)
                self._t(MARGIN + 0.2, self.y, ln, fontsize=size, color=color)
                self.y -= lh
            self.y -= 0.03
        self.y -= 0.04

    def math(self, lines: list[tuple[str, str]], size: float = 8.5) -> None:
        """(mathtext formula, plain-text source note) rows."""
        for formula, note in lines:
            h = size / 72 * (4.8 if "frac" in formula else 2.8)
            self.need(h)
            self._t(MARGIN + 0.15, self.y - 0.02, formula, fontsize=size)
            if note:
                for i, ln in enumerate(wrap_text(note, 3.3 * 72, 6.5)):
                    self._t(MARGIN + 4.0, self.y - i * 0.12, ln, fontsize=6.5, color="0.3")
            self.y -= h

    def kv(self, rows: list[tuple[str, str]], size: float = 8, key_w: float = 1.9) -> None:
        lh = size / 72 * 1.45
        widest = max((_width_pt(k, size, "bold") for k, _ in rows), default=0) / 72 + 0.15
        key_w = min(max(key_w, widest), 2.6)
        for k, v in rows:
            lines = wrap_text(v, (TEXT_W - key_w) * 72, size)
            self.need(lh * len(lines))
            self._t(MARGIN, self.y, k, fontsize=size, fontweight="bold", color="0.25")
            for ln in lines:
                self._t(MARGIN + key_w, self.y, ln, fontsize=size)
                self.y -= lh
        self.y -= 0.06

    def table(
        self,
        cols: list[Col],
        rows: list[list[str]],
        caption: str | None = None,
        size: float = 7.0,
        highlight: Callable[[int], str | None] | None = None,
        full_width: bool = False,
    ) -> None:
        """A ruled table; columns sized to their content, wrapping columns share what is left;
        continues on the next page with the header repeated."""
        pad = 0.07
        nat = []
        for j, c in enumerate(cols):
            w = _width_pt(c.title, size, "bold")
            for r in rows:
                w = max(w, max(_width_pt(s, size) for s in str(r[j]).split("\n")))
            nat.append(w / 72 + 2 * pad)
        fixed = sum(w for w, c in zip(nat, cols) if not c.wrap)
        wrap_nat = sum(w for w, c in zip(nat, cols) if c.wrap)
        room = TEXT_W - fixed
        widths = list(nat)
        if wrap_nat > room and wrap_nat > 0:
            for j, c in enumerate(cols):
                if c.wrap:
                    widths[j] = max(0.6, room * nat[j] / wrap_nat)
        total = sum(widths)
        if total > TEXT_W:  # still too wide: shrink all evenly
            widths = [w * TEXT_W / total for w in widths]
        elif full_width and total < TEXT_W:
            widths = [w * TEXT_W / total for w in widths]
        lh = size / 72 * 1.32

        def cell_lines(j, s, bold=False):
            return wrap_text(str(s), (widths[j] - 2 * pad) * 72, size, "bold" if bold else "normal")

        head = [cell_lines(j, c.title, True) for j, c in enumerate(cols)]
        head_h = max(len(h) for h in head) * lh + 0.06
        row_h = [max(len(cell_lines(j, c)) for j, c in enumerate(r)) * lh + 0.04 for r in rows]
        total = 0.2 + 0.14 * (len(caption) // 100 + 1 if caption else 0) + head_h + sum(row_h) + 0.05
        if total <= TOP - BOTTOM - 0.3 and self.fig is not None and self.y - total < BOTTOM:
            self.new_page()  # a table that fits on one page is not split
        if caption:
            self.tab_no += 1
            cap = wrap_text(f"Table {self.tab_no}. {caption}", TEXT_W * 72, 7.5)
            self.need(0.2 + 0.14 * len(cap) + head_h + lh * 2)
            for ln in cap:
                self._t(MARGIN, self.y, ln, fontsize=7.5, style="italic", color="0.2")
                self.y -= 0.14
            self.y -= 0.06

        def draw_head():
            x = MARGIN
            self.fig.add_artist(
                Rectangle(
                    (MARGIN / PAGE_W, (self.y - head_h) / PAGE_H),
                    sum(widths) / PAGE_W,
                    head_h / PAGE_H,
                    transform=self.fig.transFigure,
                    fc="0.9",
                    ec="none",
                )
            )
            for j, c in enumerate(cols):
                for i, ln in enumerate(head[j]):
                    self._cell(x, widths[j], self.y - 0.03 - i * lh, ln, c.align, size, bold=True)
                x += widths[j]
            self.y -= head_h
            self.fig.add_artist(hline(self.y, x0=MARGIN, x1=MARGIN + sum(widths), lw=0.6))

        self.need(head_h + lh + 0.05)
        self.fig.add_artist(hline(self.y, x0=MARGIN, x1=MARGIN + sum(widths), lw=0.9))
        draw_head()
        for ri, r in enumerate(rows):
            cl = [cell_lines(j, s) for j, s in enumerate(r)]
            h = max(len(c) for c in cl) * lh + 0.04
            if self.y - h < BOTTOM:
                self.new_page()
                self._t(MARGIN, self.y, "(continued)", fontsize=6.5, style="italic", color="0.4")
                self.y -= 0.16
                self.fig.add_artist(hline(self.y, x0=MARGIN, x1=MARGIN + sum(widths), lw=0.9))
                draw_head()
            color = highlight(ri) if highlight else None
            if color:
                self.fig.add_artist(
                    Rectangle(
                        (MARGIN / PAGE_W, (self.y - h) / PAGE_H),
                        sum(widths) / PAGE_W,
                        h / PAGE_H,
                        transform=self.fig.transFigure,
                        fc=color,
                        ec="none",
                        alpha=0.18,
                    )
                )
            x = MARGIN
            for j, c in enumerate(cols):
                for i, ln in enumerate(cl[j]):
                    self._cell(x, widths[j], self.y - 0.025 - i * lh, ln, c.align, size)
                x += widths[j]
            self.y -= h
            self.fig.add_artist(hline(self.y, x0=MARGIN, x1=MARGIN + sum(widths), lw=0.3, color="0.7"))
        self.fig.add_artist(hline(self.y, x0=MARGIN, x1=MARGIN + sum(widths), lw=0.9))
        self.y -= 0.18

    def _cell(self, x, w, y, s, align, size, bold=False):
        pad = 0.07
        xx = {"left": x + pad, "right": x + w - pad, "center": x + w / 2}[align]
        self._t(xx, y, s, fontsize=size, ha=align, fontweight="bold" if bold else "normal")

    def figure_pages(self, items: list["FigItem"], embed: bool = False) -> None:
        """Pack figures onto pages (natural heights, in order), each with its caption; the first
        ones go into the free space of the current text page if they fit. With ``embed`` the
        figures are not drawn: their places are kept in :attr:`placements`, for each figure's
        own PDF (drawn once, for plots/) to be merged in (see reporting.pdf)."""
        avail = TOP - BOTTOM
        reuse = self.fig is not None and not self.sub_used and self.y - BOTTOM > 1.0
        room = (self.y - 0.1 - BOTTOM) if reuse else avail
        pages, page, used = [], [], 0.0
        for it in items:
            h = it.height + 0.3
            if used + h > room and (page or reuse):
                if page:
                    pages.append((reuse, page, room - used))
                page, used, room, reuse = [], 0.0, avail, False
            page.append(it)
            used += h
        if page:
            pages.append((reuse, page, room - used))
        for on_text, pg, spare in pages:
            if embed:
                self._place_figs(pg, on_text)
            else:
                self._emit_figs(pg, spare, on_text)
        self.fig = None  # text continues on a fresh page

    def _place_figs(self, page: list, on_text: bool) -> None:
        if on_text:
            fig, y = self.fig, self.y - 0.1
        else:
            fig, y = Figure(figsize=(PAGE_W, PAGE_H)), TOP
            self.pages.append(fig)
        index = self.pages.index(fig)
        for it in page:
            self.fig_no += 1
            y -= it.height
            self.placements.append(Placement(index, it.stem, (PAGE_W - it.width) / 2, y))
            fig.text(
                0.5,
                (y - 0.075) / PAGE_H,
                f"Figure {self.fig_no}. {it.caption}",
                ha="center",
                va="top",
                fontsize=7.5,
                style="italic",
                color="0.2",
                wrap=True,
            )
            y -= 0.3

    def _emit_figs(self, page: list, spare: float, on_text: bool) -> None:
        if on_text:
            fig = self.fig
            fig.set_layout_engine("constrained")
            top = PAGE_H - self.y + 0.1
        else:
            fig = Figure(figsize=(PAGE_W, PAGE_H), layout="constrained")
            self.pages.append(fig)
            top = PAGE_H - TOP
        fig.get_layout_engine().set(w_pad=0.02, h_pad=0.02, hspace=0.0, wspace=0.0)
        ratios = [top]
        for it in page:
            ratios += [it.height, 0.3]
        ratios += [max(spare, 0.01) + BOTTOM]
        subs = fig.subfigures(len(ratios), 1, height_ratios=ratios)
        for k, it in enumerate(page):
            self.fig_no += 1
            it.draw(subs[1 + 2 * k])
            cap = subs[2 + 2 * k]
            cap.text(
                0.5,
                0.75,
                f"Figure {self.fig_no}. {it.caption}",
                ha="center",
                va="top",
                fontsize=7.5,
                style="italic",
                color="0.2",
                wrap=True,
            )


@dataclass
class FigItem:
    stem: str
    caption: str
    height: float
    draw: Callable
    width: float = 7.0  # in: figures.WIDTH, the A4 text width


@dataclass(frozen=True)
class Placement:
    """Where a figure's own PDF goes: page index, its stem, lower-left corner (in from the page's)."""

    page: int
    stem: str
    x: float
    y: float


def hline(y, x0=MARGIN, x1=PAGE_W - MARGIN, lw=0.5, color="black"):
    from matplotlib.lines import Line2D

    return Line2D([x0 / PAGE_W, x1 / PAGE_W], [y / PAGE_H, y / PAGE_H], lw=lw, color=color)


# ---------------------------------------------------------------- content
