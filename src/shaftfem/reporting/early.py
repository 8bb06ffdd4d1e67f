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

NICE = 10   # the child yields the cores to the check's own threads (benchmarks/README.md)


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
    """

    def __init__(self, result, png: bool = False):
        self.png = png
        self.folder = Path(tempfile.mkdtemp(prefix="shaftfem-figures-"))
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
