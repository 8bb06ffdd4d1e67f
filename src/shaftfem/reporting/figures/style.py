"""The report figures' look: one rc set, a palette that reads in greyscale, the standard Figure and
how a figure is saved, and the panel that says what was not run."""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

from cycler import cycler
from matplotlib import rc_context
from matplotlib.figure import Figure

# Okabe-Ito colours, ordered so that neighbours also differ in luminance; each has its own
# dash pattern, so a greyscale print keeps the curves apart.
INK = "#000000"
COLORS = ("#000000", "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")
DASHES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 1)), (0, (8, 2)))
CRIT_COLOR = "#D55E00"  # critical-section markers
CMAP = "viridis"  # monotonic in luminance: reads in greyscale
WIDTH = 7.0  # in: A4 text width (report margins 0.6 in)
RASTER_DPI = 200  # PDFs: resolution of the rasterized FE contour layers (the rest is vector)

STYLE = {
    "font.family": "DejaVu Sans",
    "font.size": 8,
    "axes.titlesize": 9,
    "axes.titleweight": "bold",
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "legend.framealpha": 0.9,
    "legend.edgecolor": "0.6",
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "axes.grid": True,
    "grid.color": "0.85",
    "grid.linewidth": 0.5,
    "axes.linewidth": 0.7,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.prop_cycle": cycler(color=COLORS[:6], linestyle=DASHES[:6]),
    "lines.linewidth": 1.2,
    # Type 3 fonts (matplotlib's default): text stays text with a Unicode map (pdftotext and
    # pypdf read it), and it is 2x faster to write than Type 42, whose subsetting dominates
    "pdf.fonttype": 3,
    "savefig.dpi": 300,
    "figure.dpi": 100,
    "image.cmap": CMAP,
    "mathtext.fontset": "dejavusans",
}


@contextmanager
def style():
    """The report's rc set (:data:`STYLE`) for the figures drawn inside it."""
    with rc_context(STYLE):
        yield


def new_figure(fig, h: float, w: float = WIDTH):
    """``fig`` (a Figure or SubFigure the report gives), else a new Figure of ``w`` × ``h`` inches."""
    return fig if fig is not None else Figure(figsize=(w, h), layout="constrained")


def colormap():
    """The contours' colour map (:data:`CMAP`)."""
    import matplotlib

    return matplotlib.colormaps[CMAP]


def save(fig, out_dir: Path, stem: str, png: bool = True) -> list[Path]:
    """Write ``stem``.pdf (vector) into out_dir and, with ``png``, ``stem``.png (300 dpi).

    The layout is solved once (for the first file) and then frozen for the second."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    pdf = out_dir / f"{stem}.pdf"
    with style():
        paths = [pdf]
        if png:
            paths.append(out_dir / f"{stem}.png")
            fig.savefig(paths[1], dpi=300, pil_kwargs={"compress_level": 1})  # zlib level 1: 5x faster, files +40 %
            fig.set_layout_engine("none")
        fig.savefig(pdf, dpi=RASTER_DPI)
    return paths


def not_run(ax, text: str) -> None:
    """An empty panel that says what was not run and why."""
    ax.set_axis_off()
    ax.text(
        0.5,
        0.5,
        text,
        ha="center",
        va="center",
        transform=ax.transAxes,
        fontsize=9,
        color="0.25",
        bbox=dict(boxstyle="round,pad=0.6", fc="0.96", ec="0.6", lw=0.6),
        wrap=True,
    )
