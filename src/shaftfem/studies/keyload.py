"""Key load models side by side: one 3D factorisation, every model of a keyed hub's torque.

The hub torques of the keyed hubs are the only loads the key load model changes, and each is a
unit right-hand side of the one stiffness factorisation (fe.system). So the study meshes and
assembles the model once, adds for every variant the unit torque fields of every keyed hub as
extra columns, ("<load>@<variant>", "T" and "T-"), solves them all against one factorisation, and
assesses each variant on a view of the field where the keyed hubs' torque fields are the variant's:
FE peaks at the keyseats, the FE fatigue FOS and life, the duty life, the static checks (the
linearized ligament and its shakedown among them).

A variant: the key load model ("contact", "flank" for uniform flank pressure, "seat"), the flank
pressure's profile over the flank's height (uniform flank only), the keys' sharing, the friction
of the contact (``hub.friction``). Used by benchmarks/key_load_models.py (the README's and
docs/KEYS.md's tables) and tests/test_ligament.py.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

import shaftfem.assess.duty as duty_stage
import shaftfem.assess.fatigue as fatigue_stage
import shaftfem.fe.geometry as G
from shaftfem.assess.static import static_checks
from shaftfem.beam.statics import solve_statics
from shaftfem.beam.stresses import closed_form
from shaftfem.fe.assembly import facet_quad, load_vector
from shaftfem.fe.crosscheck import fe_case_results
from shaftfem.fe.field import FEField
from shaftfem.fe.flank import describe, flank_loads, flank_torque_vector
from shaftfem.fe.system import build_system, solve_system
from shaftfem.model import Hub, Model


@dataclass(frozen=True)
class Variant:
    """One key load model: ``model`` contact | flank | seat; ``height`` the uniform flank's profile
    (uniform | surface | floor); ``sharing`` the keys' (None: the model's); ``friction`` the
    contact's (None: the hubs')."""

    label: str
    model: str = "contact"
    height: str = "uniform"
    sharing: int | None = None
    friction: float | None = None

    def apply(self, model: Model) -> Model:
        """The model with this variant's keys (fe_torque, sharing) and hubs (friction)."""
        keys = tuple(
            replace(k, fe_torque=self.model, sharing=self.sharing if self.sharing is not None else k.sharing)
            for k in model.keys
        )
        cases = model.cases
        if self.friction is not None:
            cases = {
                n: replace(
                    c,
                    loads=tuple(
                        replace(ld, hub=Hub(ld.hub.od, ld.hub.length, self.friction)) if ld.hub is not None else ld
                        for ld in c.loads
                    ),
                )
                for n, c in model.cases.items()
            }
        return replace(model, keys=keys, cases=cases)


@dataclass
class VariantResult:
    """What one variant gives: its model and FE view, the FE results per case, fatigue, duty and
    static checks, and how each keyed hub's torque enters (fe_loads.torque_input)."""

    variant: Variant
    model: Model
    field: FEField
    fe_cases: dict
    fatigue: fatigue_stage.FatigueResult
    duty: duty_stage.DutyResult | None
    static: tuple
    torque_input: dict = field(default_factory=dict)

    def peak(self, keyseat: str, case: str) -> float:
        """The FE von Mises peak at a keyseat in a case, Pa."""
        return self.fe_cases[case].features[keyseat].max_von_mises

    def check(self, method: str, feature: str):
        return next(c for c in self.static if c.method == method and c.feature == feature)


def _view(fld: FEField, names, tag: str, seat: bool) -> FEField:
    """The field with the keyed hubs' torque fields of variant ``tag``."""
    out = {}
    for store in ("unit_stress", "unit_displacement", "unit_reaction"):
        d = {k: v for k, v in getattr(fld, store).items() if "@" not in k[0]}
        for n in names:
            d.pop((n, "T-"), None)
            d[(n, "T")] = getattr(fld, store)[(f"{n}@{tag}", "T")]
            if not seat:
                d[(n, "T-")] = getattr(fld, store)[(f"{n}@{tag}", "T-")]
        out[store] = d
    return FEField(nodes=fld.nodes, surface=fld.surface, info=fld.info, cells=fld.cells, regions=fld.regions, **out)


def key_load_study(model: Model, variants, mesh: str = "default", progress=None) -> dict[str, VariantResult]:
    """Every variant of ``variants`` (:class:`Variant`) assessed on one factorisation of ``model``."""
    base = replace(model, keys=tuple(replace(k, fe_torque="seat") for k in model.keys))
    system = build_system(base, mesh, progress=progress)
    fm, quads = system.fm, system.quads
    seat_by = {s.group: s for s in G.seats(base)}
    hubs = [s for s in seat_by.values() if s.kind == "hub"]
    cols, keys, names, texts = [], [], {}, {}
    for v in variants:
        vm = v.apply(model)
        texts[v.label] = {}
        if v.model == "seat":
            keyed = flank_loads(replace(vm, keys=tuple(replace(k, fe_torque="flank") for k in vm.keys)), hubs)
            names[v.label] = list(keyed)
            for n in keyed:
                g = G.HUB + n
                cols.append(load_vector(fm, quads[g], system.patterns[g]["T"]))
                keys.append((f"{n}@{v.label}", "T"))
                texts[v.label][n] = "seat: tangential traction on the hub seat (fe_torque: seat)"
            continue
        flanks = flank_loads(vm, hubs, height=v.height)
        names[v.label] = list(flanks)
        kq = {
            fl.keyseat.name: facet_quad(fm, fm.groups[G.KEYSEAT + fl.keyseat.name])
            for fls in flanks.values()
            for fl in fls
        }
        for n, fls in flanks.items():
            g = G.HUB + n
            for side, comp in ((+1, "T"), (-1, "T-")):
                cols.append(flank_torque_vector(fm, fls, kq, quads[g], seat_by[g].x, side))
                keys.append((f"{n}@{v.label}", comp))
            texts[v.label][n] = describe(fls)
    system.F = np.asfortranarray(np.column_stack([system.F] + cols))
    system.keys = list(system.keys) + keys
    fld = solve_system(system, progress=progress, keep_loads=False)
    st = solve_statics(model)
    cf = closed_form(model, st)
    out = {}
    for v in variants:
        vm = v.apply(model)
        view = _view(fld, names[v.label], v.label, v.model == "seat")
        fc = fe_case_results(vm, st, view)
        fat = fatigue_stage.evaluate(vm, st, view)
        du = duty_stage.evaluate(vm, st, fat, view) if vm.duty is not None else None
        static = static_checks(vm, st, cf, fc, view)
        out[v.label] = VariantResult(v, vm, view, fc, fat, du, static, texts[v.label])
    return out
