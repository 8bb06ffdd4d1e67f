"""The report figures a check fixes at its FE stage, drawn in a forked child while fatigue runs.

Apart from :mod:`shaftfem.reporting.pdf` so that starting them costs the check nothing: the child
imports the drawing (matplotlib and the report's modules, 0.5 s) itself, and this process imports
them in a thread meanwhile, beside the fatigue stage's array work.
"""

from __future__ import annotations

import importlib
import shutil
import tempfile
import threading
import weakref
from pathlib import Path

from shaftfem.reporting.background import Background

NICE = 10  # the child yields the cores to the check's own threads (benchmarks/HISTORY.md)


def early_figure(stem: str) -> bool:
    """Whether the report figure ``stem`` is final once the FE stage is done: the shaft, the
    closed-form stress plots with their FE maxima, the FE von Mises contours. The others show
    fatigue or duty results (the diagrams mark the fatigue-governing section).

    >>> [early_figure(s) for s in ("shaft", "stress_braking", "fe_surface_braking", "diagrams_braking",
    ...                             "fe_fatigue_keyseats", "haigh")]
    [True, True, True, False, False, False]
    """
    return stem == "shaft" or stem.startswith(("stress_", "fe_surface", "fe_keyseats_"))


class EarlyFigures:
    """The report figures that a result fixes once its FE stage is done (:func:`early_figure`),
    drawn in a forked child (:mod:`~shaftfem.reporting.background`, at nice :data:`NICE`) into
    a temporary folder while the check goes on (fatigue and duty leave a core partly idle);
    :func:`~shaftfem.reporting.pdf.write_report` ``early=`` takes them instead of drawing them.

    Parameters
    ----------
    result : Result
        The Result at the pipeline's "fe" stage (or any later one).
    png : bool
        Also the 300 dpi PNGs (as the report's ``png``).
    folder : path-like, optional
        Where the child draws (made; removed by :meth:`collect`); default a new temporary folder.
    """

    def __init__(self, result, png: bool = False, folder=None):
        self.png = png
        if folder is None:
            self.folder = Path(tempfile.mkdtemp(prefix="shaftfem-figures-"))
        else:
            self.folder = Path(folder)
            self.folder.mkdir(parents=True, exist_ok=True)
        self._remove = weakref.finalize(self, shutil.rmtree, self.folder, True)
        self.job = Background(_draw, result, self.folder, png, nice=NICE)
        # after the fork: a child must not inherit an import in progress
        threading.Thread(target=_warm, name="shaftfem-report-imports", daemon=True).start()

    @staticmethod
    def covers(stem: str) -> bool:
        """Whether the job draws the figure ``stem`` (:func:`early_figure`)."""
        return early_figure(stem)

    def collect(self, folder, stems) -> list[Path]:
        """Wait for the child (its figures are drawn here if it failed), move the files of
        ``stems`` into ``folder`` and remove the temporary folder. Returns the paths moved in."""
        self.job.finish()
        folder = Path(folder)
        if stems:
            folder.mkdir(parents=True, exist_ok=True)
        paths = []
        for stem in stems:
            for ext in ("pdf", "png") if self.png else ("pdf",):
                paths.append(Path(shutil.move(self.folder / f"{stem}.{ext}", folder / f"{stem}.{ext}")))
        self._remove()
        return paths


def _draw(result, folder: Path, png: bool) -> None:
    from shaftfem.reporting.pdf import draw_figures

    draw_figures(result, folder, png, select=early_figure)


def _warm() -> None:
    """Import the report's modules (the report imports them again, and raises what fails there)."""
    try:
        importlib.import_module("shaftfem.reporting.pdf")
    except Exception:  # noqa: BLE001 - the report's own import reports the error
        pass


class Warmup:
    """The report's modules imported and matplotlib's first-use work done (fonts loaded, the
    mathtext parser built, the PDF backend set up) in a thread, so that neither the fatigue
    stage nor the figure children (forked later: they inherit all of it) pay for it. A check
    starts it beside its meshing, which keeps one core busy once the STL's child (``after``, a
    :class:`~shaftfem.reporting.background.Background`) is done: the thread waits for that
    child first (benchmarks/HISTORY.md). Nothing is written; a failure is left to the report,
    which raises it.

    :meth:`join` before any fork (a child must not inherit an import in progress) and before
    the process draws itself: it waits for work under way, and cancels work not yet started
    (the check got there before the STL was done: the report imports what it needs itself).
    """

    def __init__(self, after=None):
        self._stop = threading.Event()
        self._thread = threading.Thread(
            target=_warm_up, args=(after, self._stop), name="shaftfem-report-warmup", daemon=True
        )
        self._thread.start()

    def join(self) -> None:
        self._stop.set()
        self._thread.join()


def _warm_up(after=None, stop=None) -> None:
    stop = stop or threading.Event()
    while after is not None and not stop.is_set() and not after.wait(0.05):
        pass
    if stop.is_set():
        return
    try:
        import io

        from matplotlib.figure import Figure

        import shaftfem.output.vtu  # noqa: F401 - meshio, for the report's VTU
        import shaftfem.reporting.figures as plots
        import shaftfem.reporting.pdf  # noqa: F401

        with plots.style():  # the report's fonts: regular, bold, mathtext
            fig = Figure(figsize=(2.0, 1.5), layout="constrained")
            ax = fig.add_subplot()
            ax.plot([0.0, 1.0], [0.0, 1.0])
            ax.set_title("warm-up")
            ax.set_xlabel(r"$\sigma_a$ (MPa)")
            fig.savefig(io.BytesIO(), format="pdf")
    except Exception:  # noqa: BLE001 - the report's own drawing reports the error
        pass
