"""report.pdf: a self-contained shaft report made from a check's :class:`~shaftfem.output.results.Result`.

Layout (A4 portrait, one matplotlib Figure per page, written with PdfPages, so matplotlib is
the only dependency): 1 summary and title block, 2 inputs, 3 results, 4 figures, 5 FE
cross-check, 6 method notes, 7 warnings, each written by its module of
:mod:`shaftfem.reporting.chapters`; this module lays them out, draws the figures and writes the
file. Every number printed is read from the result's typed stage outputs (SI: m, Pa, N, N·m),
turned into display units (mm, MPa) where it is formatted, by the ``f_*`` functions of
:mod:`shaftfem.output.fmt`; nothing is recomputed here. Blocks whose numbers exist only in the
results file's form (the S-N curve, the Marin factors, the critical speeds in rpm) are taken
from the small serialisers of :mod:`shaftfem.output.results`. The figures are also written one
by one to ``<out>/plots/`` as vector PDF and 300 dpi PNG.

Printed precision (what the report tests look for): safety factors 3 significant digits
(``f_fos``), stresses in MPa and forces in N with 2 decimals, moments and torques in N·m with
2 decimals, positions in mm with 1 decimal, life in whole cycles with thousands separators;
an infinite safety factor or life is printed 'infinite'.
"""

from __future__ import annotations

import datetime as _dt
from functools import partial
from pathlib import Path

from matplotlib.backends.backend_pdf import PdfPages
from matplotlib.figure import Figure

import shaftfem.reporting.figures as plots
from shaftfem._version import __version__
from shaftfem.model.hooks import checkpoint
from shaftfem.output.results import Result, file_sha256
from shaftfem.reporting.background import Background, forking
from shaftfem.reporting.chapters.duty import duty_section
from shaftfem.reporting.chapters.dynamics import dynamics_section
from shaftfem.reporting.chapters.fe import fe_chapter
from shaftfem.reporting.chapters.figure_list import figure_items
from shaftfem.reporting.chapters.inputs import inputs_chapter
from shaftfem.reporting.chapters.method import method_chapter
from shaftfem.reporting.chapters.notes import warnings_chapter
from shaftfem.reporting.chapters.results import results_chapter
from shaftfem.reporting.chapters.summary import summary_page
from shaftfem.reporting.layout import Doc, FigItem, Header


def _header(result: Result) -> Header:
    src = Path(result.source or result.model.source)
    return Header(
        title=result.model.name,
        verdict=result.verdict,
        version=__version__,
        input_file=str(src),
        sha256=file_sha256(src) if src.is_file() else None,
        run_id=(result.run or {}).get("id"),
    )


def build_pages(
    result: Result,
    surf=None,
    date: str | None = None,
    figures: list | None = None,
    notes: list | None = None,
    embed: bool = False,
) -> list[Figure]:
    """All report pages of ``result`` as Figures (not yet saved). ``surf``: the FE surface
    (``figures.surface_of(result)``), for the contours; ``figures``: the figure items (default
    built here); ``notes``: report-stage warnings. With ``embed`` the figure items are left out
    and their places kept (``pages.placements``: see :func:`write_report`)."""
    date = date or _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
    doc = Doc(_header(result))
    summary_page(doc, result, date)
    inputs_chapter(doc, result)
    results_chapter(doc, result)
    dynamics_section(doc, result)
    duty_section(doc, result)
    items = figures if figures is not None else figure_items(result, surf)
    doc.figure_pages([it for it in items if not (doc.shaft_done and it.stem == "shaft")], embed=embed)
    fe_chapter(doc, result)
    method_chapter(doc, result)
    warnings_chapter(doc, result, notes or [])
    doc.decorate(date)
    return _Pages(doc.pages, doc.placements)


class _Pages(list):
    """The report's pages, and where the figures drawn elsewhere go (layout.Placement)."""

    def __init__(self, pages, placements):
        super().__init__(pages)
        self.placements = list(placements)


def _draw_figures(folder: Path, items: list[FigItem], png: bool = False) -> list[Path]:
    """Every figure to ``folder`` as .pdf (vector) and, with ``png``, .png (300 dpi)."""
    paths = []
    with plots.style():
        for it in items:
            fig = Figure(figsize=(it.width, it.height), layout="constrained")
            it.draw(fig)
            paths += plots.save(fig, folder, it.stem, png=png)
    return paths


def draw_figures(result: Result, folder: Path, png: bool = False, select=None) -> list[Path]:
    """Draw into ``folder`` the report figures of ``result`` (those whose stem ``select(stem)``
    accepts, all by default) as :func:`write_report` draws them; their paths. What
    :class:`~shaftfem.reporting.early.EarlyFigures` runs in its child."""
    with plots.style():
        surf = plots.surface_of(result) if plots.fe_ran(result) else None
        return _draw_figures(
            folder, [it for it in figure_items(result, surf) if select is None or select(it.stem)], png
        )


def _run_jobs(jobs) -> None:
    checkpoint("report:jobs")  # tests: the report's worker child (and this process) hold here
    for job in jobs:
        job()


# seconds to draw and save a figure (the FE contours' rasterised meshes dominate), the text
# pages and a VTU: measured on the CVT axle at the default mesh
DRAW_S = {"fe_": 1.5, "other": 0.35, "text": 3.5, "side job": 2.0}


def _share(items: list[FigItem], side_jobs: int, local_jobs: int = 0) -> tuple[list, list]:
    """(the worker's figures, this process's): longest first to the less loaded side, the worker
    starting with its side jobs, this process with the text pages and its local jobs."""
    load = {"worker": DRAW_S["side job"] * side_jobs, "here": DRAW_S["text"] + DRAW_S["side job"] * local_jobs}
    share = {"worker": [], "here": []}
    cost = lambda it: DRAW_S["fe_"] if it.stem.startswith("fe_") else DRAW_S["other"]  # noqa: E731
    for it in sorted(items, key=cost, reverse=True):
        side = min(load, key=load.get)
        share[side].append(it)
        load[side] += cost(it)
    return share["worker"], share["here"]


def _merge_figures(text_pdf: Path, placements, folder: Path, path: Path, meta: dict) -> None:
    """report.pdf: the text pages with every figure's own PDF placed at its place as a form
    XObject (pypdf). The figure's content stream is copied as it is, still compressed: pypdf's
    ``merge_transformed_page`` parses and rewrites both content streams to rename clashing
    resources, 0.6 s for the CVT axle's 13 figures."""
    from pypdf import PdfReader, PdfWriter
    from pypdf.generic import ArrayObject, DictionaryObject, FloatObject, NameObject

    writer = PdfWriter(clone_from=PdfReader(text_pdf))
    ops: dict[int, list[bytes]] = {}  # page -> its figures' drawing operators
    for k, pl in enumerate(placements):
        fig = PdfReader(folder / f"{pl.stem}.pdf").pages[0]
        form = fig["/Contents"].get_object().clone(writer)
        form.update(
            {
                NameObject("/Type"): NameObject("/XObject"),
                NameObject("/Subtype"): NameObject("/Form"),
                NameObject("/BBox"): ArrayObject(FloatObject(v) for v in fig.mediabox),
                NameObject("/Resources"): fig["/Resources"].get_object().clone(writer),
            }
        )
        if pl.page not in ops:  # matplotlib's pages share one resource dictionary: this page's own
            page = writer.pages[pl.page]
            res = DictionaryObject(page["/Resources"].get_object())
            res[NameObject("/XObject")] = DictionaryObject(res.get("/XObject", DictionaryObject()).get_object())
            page[NameObject("/Resources")] = res
            ops[pl.page] = []
        name = f"/ShaftfemFigure{k}"
        writer.pages[pl.page]["/Resources"]["/XObject"][NameObject(name)] = form.indirect_reference
        ops[pl.page].append(f"q 1 0 0 1 {72 * pl.x:.4f} {72 * pl.y:.4f} cm {name} Do Q\n".encode())
    for i, extra in ops.items():
        cs = writer.pages[i]["/Contents"].get_object()
        cs.set_data(b"q\n" + cs.get_data() + b"\nQ\n" + b"".join(extra))  # the page's own state closed first
    writer.add_metadata({f"/{k}": v for k, v in meta.items()})
    with open(path, "wb") as fh:
        checkpoint("report:writing")  # tests: killed with the report's file open and empty
        writer.write(fh)


def write_report(
    result: Result,
    out_dir,
    *,
    plot_files: bool = True,
    png: bool = False,
    date: str | None = None,
    side_jobs=(),
    local_jobs=(),
    early=None,
) -> Path:
    """Write ``out_dir``/report.pdf of ``result`` and, with ``plot_files``, every figure to
    ``out_dir``/plots/ as .pdf (and .png at 300 dpi with ``png``). The FE contours are drawn
    from the result's FE field (no file is read). Returns the report's path (also kept in
    ``result.files``).

    Every figure is drawn once, to its own PDF (plots/, or a temporary folder without
    ``plot_files``), and merged into the report's page at its place: part of the figures and
    ``side_jobs`` (callables writing other files) in a forked worker, the rest here beside the
    text pages and ``local_jobs`` (callables that must run in this process), shared by their
    drawing time (see :func:`_share`). If the worker fails or stalls (reporting.background) its
    share runs here, so its errors surface. ``early``: the figures already drawn (or being
    drawn) from this result by :class:`~shaftfem.reporting.early.EarlyFigures`, taken instead
    of drawn again."""
    import tempfile

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    surf, notes = None, []
    if plots.fe_ran(result):
        surf = plots.surface_of(result)
        if surf is None:
            notes.append("the FE field carries no mesh cells: FE contours left out")
    hd = _header(result)
    tmp = tempfile.TemporaryDirectory(prefix="shaftfem-report-")
    folder = out / "plots" if plot_files else Path(tmp.name) / "plots"
    with tmp, plots.style():
        items = figure_items(result, surf)
        taken = [
            it.stem for it in items if early is not None and early.png == (png and plot_files) and early.covers(it.stem)
        ]
        mine = [it for it in items if it.stem not in taken]
        theirs, ours = _share(mine, len(side_jobs), len(local_jobs)) if forking() else ([], mine)
        # without a child (a failed fork) finish() draws its share here too
        worker = Background(_run_jobs, [*side_jobs, partial(_draw_figures, folder, theirs, png and plot_files)])
        _run_jobs(local_jobs)
        _draw_figures(folder, ours, png and plot_files)
        pages = build_pages(result, surf, date, items, notes, embed=True)
        text_pdf = Path(tmp.name) / "text.pdf"
        with PdfPages(text_pdf) as pdf:
            for p in pages:
                pdf.savefig(p, dpi=plots.RASTER_DPI)
        worker.finish()
        if early is not None:
            early.collect(folder, taken)
        path = out / "report.pdf"
        meta = {
            "Title": f"Shaft report: {hd.title}",
            "Author": "shaftfem",
            "Subject": f"input {hd.input_file}",
            "Creator": f"shaftfem {hd.version}",
            **({"ShaftfemRun": hd.run_id} if hd.run_id else {}),
        }
        _merge_figures(text_pdf, pages.placements, folder, path, meta)
    result.files["report"] = path
    return path
