"""The strength basis of a verdict: does a margin rest on typical strengths rather than minimum ones?

A library material says whether its Sut and Sy are a specified minimum (ASTM: Shigley's Table A-20
lists "deterministic ASTM minimum" strengths) or typical values (a handbook's or a supplier's,
not guaranteed; ``model.Material.basis``), and a typical material carries its specified minimum
where one is known (``Material.minimum``). The paper's AISI 1020 as rolled is typical: Sy 294.74 MPa
against the ASTM minimum of 210 MPa for 1020 HR (Shigley 9th ed. Table A-20).

Where any material of a check (the shaft's, a key's, a hub's) is typical, the checks that use
strength are run again on the specified minimum of every material that has one: the static
checks (FE local and the linearized ones on the same FE field), the keys and fatigue (FE surface
check included: Se and the support factors follow Sut). Each verdict check's FOS on the minimum
stands beside its FOS on the values in use, and a warning says the margin rests on typical values.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import shaftfem.assess.fatigue as fatigue_stage
from shaftfem.assess.keys import check_keys
from shaftfem.assess.static import static_checks
from shaftfem.assess.verdict import checks
from shaftfem.beam.stresses import closed_form


@dataclass(frozen=True)
class MaterialBasis:
    """One material of the model, where it is used, and what its strengths are (Pa)."""

    part: str  # "shaft", "key <name>", "hub of key <name>"
    material: str
    basis: str  # minimum | typical | unstated
    Sut: float
    Sy: float
    minimum: tuple | None  # (Sut, Sy) specified minimum of a typical material
    source: str


@dataclass(frozen=True)
class StrengthBasis:
    """The materials of a check and, where one is typical, every verdict check's FOS on the minimum."""

    materials: tuple
    fos: dict  # verdict check name -> FOS on the strengths in use
    fos_minimum: dict  # the same checks on the specified minimum ({} when no minimum is known; None: not run)
    warning: str = ""


def _materials(model) -> list[MaterialBasis]:
    out = [("shaft", model.material)]
    for k in model.keys:
        out.append((f"key {k.name}", k.material))
        if k.hub_material is not None:
            out.append((f"hub of key {k.name}", k.hub_material))
    return [MaterialBasis(part, m.name, m.basis, m.Sut, m.Sy, m.minimum, m.minimum_source) for part, m in out]


def on_minimum(model):
    """The model with every material that has a specified minimum on it (the shaft, keys, hubs)."""
    keys = tuple(
        replace(
            k,
            material=k.material.on_minimum(),
            hub_material=None if k.hub_material is None else k.hub_material.on_minimum(),
        )
        for k in model.keys
    )
    return replace(model, material=model.material.on_minimum(), keys=keys)


LINEARIZED = ("linearized ligament", "shakedown")  # static checks exactly proportional to Sy


def strength_basis(a) -> StrengthBasis:
    """The strength basis of an assessment (assess.pipeline.Assessment) after its checks ran.

    On the minimum: the static checks again (the linearized ones scaled by Sy_min/Sy, which they are
    exactly proportional to: no second linearization), the keys, and fatigue where it passes on the
    strengths in use (the margin that rests on them; a fatigue check that fails already is not run
    again, its FOS on the minimum is None).
    """
    mats = _materials(a.model)
    fos = {c.name: c.fos for c in a.checks}
    typical = [m for m in mats if m.basis == "typical"]
    if not typical:
        return StrengthBasis(tuple(mats), fos, {})
    fos_min = {}
    if any(m.minimum is not None for m in typical):
        mm = on_minimum(a.model)
        ratio = mm.material.Sy / a.model.material.Sy
        static = list(static_checks(mm, a.statics, closed_form(mm, a.statics), a.fe_cases))
        static += [replace(c, fos=c.fos * ratio) for c in a.static if c.method in LINEARIZED]
        fat = a.fatigue
        again = fat is not None and fat.fos >= a.model.required_fos.fatigue
        if again:
            fat = fatigue_stage.evaluate(mm, a.statics, a.fe_field)
        fos_min = {c.name: c.fos for c in checks(mm, min(c.fos for c in static), check_keys(mm), fat, a.dynamics)}
        if fat is not None and not again:
            fos_min["fatigue"] = None
    return StrengthBasis(tuple(mats), fos, fos_min, _warning(typical, fos, fos_min))


def _warning(typical, fos: dict, fos_min: dict) -> str:
    """One warning: which values are typical and what the margins are on the minimum."""
    what = "; ".join(
        f"{m.material} ({m.part}): Sut {m.Sut / 1e6:.4g}, Sy {m.Sy / 1e6:.4g} MPa"
        + (
            f", specified minimum Sut {m.minimum[0] / 1e6:.4g}, Sy {m.minimum[1] / 1e6:.4g} MPa ({m.source})"
            if m.minimum
            else ", no specified minimum known"
        )
        for m in typical
    )
    changed = [
        (n, v, fos_min[n]) for n, v in fos.items() if fos_min.get(n) is not None and abs(fos_min[n] - v) > 1e-9 * abs(v)
    ]
    on = ("; on the minimum: " + ", ".join(f"{n} {_g(v)} -> {_g(w)}" for n, v, w in changed)) if changed else ""
    if "fatigue" in fos_min and fos_min["fatigue"] is None:
        on += "; fatigue fails on the strengths in use already (not run again on the minimum)"
    return f"strength basis: the margins rest on typical, not minimum, strengths ({what}){on}" + (
        "" if fos_min else "; the margins on a minimum may be lower"
    )


def _g(v: float) -> str:
    return f"{v:.3g}"
