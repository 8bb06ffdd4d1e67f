"""Bearings as the shaft checks see them: the slope a bearing type tolerates (Shigley 9th ed.
Table 7-2) and the spellings of its types a user may write.
"""

from __future__ import annotations

# Shigley 9th ed. Table 7-2, typical maximum ranges for slopes at bearings (rad), by the table's names
BEARING_SLOPE_LIMITS = {
    "tapered roller": (0.0005, 0.0012),
    "cylindrical roller": (0.0008, 0.0012),
    "deep-groove ball": (0.001, 0.003),
    "spherical ball": (0.026, 0.052),
    "self-aligning ball": (0.026, 0.052),
}
DEFAULT_BEARING = "deep-groove ball"


def _spelling(name: str) -> str:
    return " ".join(str(name).lower().replace("-", " ").replace("_", " ").split())


_BEARING_NAMES = {_spelling(k): k for k in BEARING_SLOPE_LIMITS} | {"self align ball": "self-aligning ball"}


def bearing_type(name) -> str | None:
    """The Table 7-2 name of a bearing type as a user may spell it (case, hyphens and underscores
    free), or None for a type the table does not list.

    >>> bearing_type("Deep-Groove-Ball"), bearing_type("self_aligning ball"), bearing_type("skate")
    ('deep-groove ball', 'self-aligning ball', None)
    """
    return _BEARING_NAMES.get(_spelling(name)) if isinstance(name, str) else None
