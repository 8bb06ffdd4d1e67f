"""What several figures read from a :class:`~shaftfem.output.results.Result`: whether the FE stage
ran, a case's FE results, the shaft's extent and the segment at an x, twin features' joined names."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from shaftfem.output.results import Result


def fe_ran(result: Result) -> bool:
    """The 3D FE stage ran (the Result carries its field)."""
    return result.fe_field is not None


def fe_absent_text(result: Result) -> str:
    """Why a figure has no FE data: the stage was not run, or it has none for the item."""
    return "3D FE not run (--no-fe)" if not fe_ran(result) else "no FE data for this item"


def fe_case(result: Result, case: str):
    """The FE stage's :class:`~shaftfem.fe.crosscheck.FECase` of a case, or None."""
    return (result.fe_cases or {}).get(case)


def shaft_extent(result: Result):
    """(length, largest outer diameter) of the shaft, mm."""
    sh = result.model.shaft
    return sh.length * 1e3, max(s.od for s in sh.segments) * 1e3


def segment_at_mm(shaft, x_mm: float):
    """The first segment whose [x0, x1] holds x (mm), else the first segment (as drawn)."""
    return next((s for s in shaft.segments if s.x0 * 1e3 <= x_mm <= (s.x0 + s.length) * 1e3), shaft.segments[0])


def join_names(names: list[str]) -> str:
    """'disc-a', 'disc-b' -> 'disc-a/b' (shared prefix), else comma-joined."""
    if len(names) > 1:
        pre = names[0].rsplit("-", 1)[0]
        if all(n.rsplit("-", 1)[0] == pre and "-" in n for n in names):
            return pre + "-" + "/".join(n.rsplit("-", 1)[1] for n in names)
    return ", ".join(names)
