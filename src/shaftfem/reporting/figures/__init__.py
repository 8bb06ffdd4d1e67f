"""Figures of a check's :class:`~shaftfem.output.results.Result`, for the report and for files.

Every figure is drawn from the Result's typed stage outputs (SI units; converted to display
units, mm and MPa, only where a number is plotted or printed): no stage is re-run and no
reported number is recomputed here. The FE contours are drawn from the Result's FE field
(:func:`surface_of`). Curves that are definitions (a criterion line through Se and Sut, the
S-N curve) are drawn from the stage's parameters.

Each ``fig_*`` function draws into ``fig`` (a matplotlib Figure or SubFigure, so the report
can place it on an A4 page) or into a new Figure of the standard size, and returns it.
Nothing here touches pyplot or the global backend: figures are plain ``Figure`` objects,
which keeps the package usable from scripts, notebooks and the CLI alike.

Style: one rc set (``STYLE``), SI units on every axis, line styles and grey levels that
stay apart in greyscale print (colour is a bonus, never the only cue).

One module a topic: :mod:`~.style` (rc set, palette, saving), :mod:`~.common` (what several
figures read from a Result), :mod:`~.shaft`, :mod:`~.diagrams` (beam diagrams, stress along the
shaft), :mod:`~.surface` (the FE mesh's outer surface), :mod:`~.fe_3d`, :mod:`~.fe_keyseats`
(unrolled keyseat maps), :mod:`~.haigh`, :mod:`~.sn`, :mod:`~.local_strain`, :mod:`~.duty`,
:mod:`~.convergence`, :mod:`~.linearized` and :mod:`~.designs` (compare and sweep). Every
public name is importable from this package.
"""

from shaftfem.reporting.figures.common import fe_absent_text, fe_case, fe_ran, join_names, segment_at_mm, shaft_extent
from shaftfem.reporting.figures.convergence import fig_convergence
from shaftfem.reporting.figures.designs import fig_compare_bars, fig_compare_moments, fig_pareto
from shaftfem.reporting.figures.diagrams import MARK_KEYS, SAME_X_MM, fig_diagrams, fig_stress
from shaftfem.reporting.figures.duty import fig_duty
from shaftfem.reporting.figures.fe_3d import fig_fe_3d
from shaftfem.reporting.figures.fe_keyseats import fig_fe_unrolled, unrolled_height
from shaftfem.reporting.figures.haigh import GoverningPoint, criterion_line, fig_haigh, governing_points
from shaftfem.reporting.figures.linearized import fig_linearized, linearized_governing
from shaftfem.reporting.figures.local_strain import fig_local_strain
from shaftfem.reporting.figures.shaft import fig_shaft, plt_circle
from shaftfem.reporting.figures.sn import fig_sn, sn_curve
from shaftfem.reporting.figures.style import (
    CMAP,
    COLORS,
    CRIT_COLOR,
    DASHES,
    INK,
    RASTER_DPI,
    STYLE,
    WIDTH,
    colormap,
    new_figure,
    not_run,
    save,
    style,
)
from shaftfem.reporting.figures.surface import FOS_FIELD, Surface, read_surface, surface_of, vm_field_name

__all__ = [
    "CMAP",
    "COLORS",
    "CRIT_COLOR",
    "DASHES",
    "FOS_FIELD",
    "INK",
    "MARK_KEYS",
    "RASTER_DPI",
    "SAME_X_MM",
    "STYLE",
    "WIDTH",
    "GoverningPoint",
    "Surface",
    "colormap",
    "criterion_line",
    "fe_absent_text",
    "fe_case",
    "fe_ran",
    "fig_compare_bars",
    "fig_compare_moments",
    "fig_convergence",
    "fig_diagrams",
    "fig_duty",
    "fig_fe_3d",
    "fig_fe_unrolled",
    "fig_haigh",
    "fig_linearized",
    "fig_local_strain",
    "fig_pareto",
    "fig_shaft",
    "fig_sn",
    "fig_stress",
    "governing_points",
    "join_names",
    "linearized_governing",
    "new_figure",
    "not_run",
    "plt_circle",
    "read_surface",
    "save",
    "segment_at_mm",
    "shaft_extent",
    "sn_curve",
    "style",
    "surface_of",
    "unrolled_height",
    "vm_field_name",
]
