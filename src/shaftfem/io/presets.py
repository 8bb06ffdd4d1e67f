"""The shipped S-N tables (``data/sn_presets.yaml``), for ``fatigue.sn: <preset name>``."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import yaml

from shaftfem.model import SNCurve

MPA = 1.0e6


@lru_cache(maxsize=1)
def _preset_data() -> dict:
    text = resources.files("shaftfem").joinpath("data/sn_presets.yaml").read_text(encoding="utf-8")
    return yaml.safe_load(text)["presets"]


def preset_names() -> tuple[str, ...]:
    """Names of the shipped S-N tables."""
    return tuple(_preset_data())


def preset(name: str) -> SNCurve:
    """A shipped S-N table by name: cycles and amplitudes (Pa), with its source.

    >>> preset("ansys-structural-steel").cycles[-1]
    1000000.0
    """
    data = _preset_data()
    if name not in data:
        raise ValueError(f"S-N preset {name!r} unknown; presets: {', '.join(data)}")
    p = data[name]
    pts = p["points"]
    return SNCurve(
        cycles=tuple(float(n) for n, _ in pts),
        amplitude=tuple(float(v) * MPA for _, v in pts),
        source=p.get("source", ""),
    )
