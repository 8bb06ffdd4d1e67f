"""The shipped material library (data/materials.yaml) and inline material mappings."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import yaml

from shaftfem.io.presets import preset
from shaftfem.io.units import to_si
from shaftfem.model import CyclicProperties, Din743Material, Material

LIBRARY_FILE = "materials.yaml"


@lru_cache(maxsize=1)
def _raw_library() -> dict:
    text = resources.files("shaftfem").joinpath("data", LIBRARY_FILE).read_text()
    return {k: v for k, v in yaml.safe_load(text).items() if not k.startswith("_")}


def library_names() -> list[str]:
    return list(_raw_library())


def _index() -> dict[str, str]:
    """Lower-cased name and alias -> library name."""
    idx = {}
    for name, raw in _raw_library().items():
        idx[name.lower()] = name
        for a in raw.get("aliases", []):
            idx[str(a).lower()] = name
    return idx


def lookup(name: str) -> str | None:
    """Library name for a user's name or alias (case-insensitive), or None."""
    return _index().get(str(name).strip().lower())


def all_names_and_aliases() -> list[str]:
    return list(_index())


def from_library(name: str) -> Material:
    key = lookup(name)
    if key is None:
        raise KeyError(name)
    raw = _raw_library()[key]
    return Material(
        name=key,
        E=to_si(raw["E"], "stress"),
        nu=float(raw["nu"]),
        Sut=to_si(raw["Sut"], "stress"),
        Sy=to_si(raw["Sy"], "stress"),
        density=float(raw["density"]),
        sources=dict(raw.get("sources", {})),
        sn_curve=preset(raw["sn_preset"]) if "sn_preset" in raw else None,  # `fatigue.sn: material` uses it
        group=raw.get("group", "steel"),
        basis=raw.get("basis", "unstated"),
        minimum=minimum_of(raw),
        minimum_source=str((raw.get("minimum") or {}).get("source", "")),
        cyclic=_cyclic(raw.get("cyclic")),
        din743=din743_data(raw.get("din743")),
    )


def _cyclic(raw: dict | None) -> CyclicProperties | None:
    """A library ``cyclic:`` block (K′ and σ′f in MPa) in SI."""
    if raw is None:
        return None
    return CyclicProperties(
        K_prime=to_si(raw["K_prime"], "stress"),
        n_prime=float(raw["n_prime"]),
        sigma_f=to_si(raw["sigma_f"], "stress"),
        b=float(raw["b"]),
        eps_f=float(raw["eps_f"]),
        c=float(raw["c"]),
        source=str(raw.get("source", "")),
    )


def din743_data(raw: dict | None) -> Din743Material | None:
    """A library entry's ``din743:`` block (file units: MPa, mm) as :class:`Din743Material`."""
    if raw is None:
        return None
    return Din743Material(
        cls=raw["class"],
        sigma_B=to_si(raw["sigma_B"], "stress"),
        sigma_S=to_si(raw["sigma_S"], "stress"),
        d_B=to_si(raw.get("d_B", 16), "length"),
        source=str(raw.get("source", "")),
    )


def minimum_of(raw: dict) -> tuple[float, float] | None:
    """(Sut, Sy) in Pa of a library entry's ``minimum:`` block, or None."""
    mn = raw.get("minimum")
    if not mn:
        return None
    return to_si(mn["Sut"], "stress"), to_si(mn["Sy"], "stress")
