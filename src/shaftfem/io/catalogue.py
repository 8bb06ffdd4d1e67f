"""Stock tube lists for ``shaftfem size --catalogue`` (``data/tubes.yaml``, or a user's file)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import yaml


def load_catalogue(path=None) -> list:
    """Stock tubes [{od, id, wall, designation, source}] in m, from data/tubes.yaml or ``path``.

    >>> tubes = load_catalogue()
    >>> all(t["id"] > 0 for t in tubes)
    True
    """
    if path is None:
        text = resources.files("shaftfem").joinpath("data", "tubes.yaml").read_text()
    else:
        text = Path(path).read_text()
    data = yaml.safe_load(text)
    out = []
    for t in data["tubes"]:
        od = float(t["od"]) / 1e3
        wall = float(t["wall"]) / 1e3
        out.append(
            {
                "od": od,
                "wall": wall,
                "id": od - 2 * wall,
                "designation": t.get("designation", f"{t['od']} x {t['wall']}"),
                "source": t.get("source", data.get("source", "")),
            }
        )
    return out
