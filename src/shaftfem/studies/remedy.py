"""Remedies: for each failing check, the smallest change that passes it, and the lightest design
that passes every check (``shaftfem check`` computes them unless ``--no-remedy``).

Every candidate is a set of changed inputs (``values``: a key path of the load-case file ->
its new value, SI lengths) applied to the checked model with everything else held, and
re-assessed by the pipeline of ``shaftfem check --no-fe`` (:func:`shaftfem.assess.pipeline.run`):
no FOS below is estimated, each is the re-run check's. The kinds of change:

- tube od at the bore ratio K held, and tube bore at the od held (continuous: a bracketing
  root-find, Brent, on FOS/target − 1 over the section, as ``shaftfem size`` does); the lightest
  catalogue tube (data/tubes.yaml, EN 10305-1) that passes. A keyseat must keep
  ``studies.sizing.MIN_LIGAMENT`` under its floor (0.5 mm);
- the ligament under the keyseats: the bore that leaves a ligament of the keyseat depth t1
  (DIN 743-2's keyway factors are for solid shafts: ligament ≥ t1), or the keyseat (and key)
  depth that leaves a ligament equal to the depth (t1 = wall/2);
- a key group: the key length (its keyseats' length) that passes shear and crushing on both
  sides (shaft and hub), the DIN 6885-1 key of the shaft diameter where its keyseat fits the
  wall, or the weakest library key material that passes;
- the bearing type of Shigley's Table 7-2 (strength.bearings.BEARING_SLOPE_LIMITS) with the smallest
  slope limit that accepts the slope, on every support;
- the shaft material: the library grade of the lowest Sut that passes.

The checks' targets are their required FOS; where the check ran the 3D FE stage and the FE FOS
of a check is below its closed-form FOS, the closed-form target is raised by that ratio
(required × FOS_closed/FOS_FE of the checked design), as ``size --confirm-fe`` does. The
all-checks remedy (check "all") is the lightest (shaft mass) of: the tube od alone; the fixes
that do not change the mass (bearing type, key material) with the tube od, the catalogue tube or
the material grade. Where the check ran with FE it is confirmed with the 3D FE stage on the
``coarse`` mesh (at most :data:`FE_CONFIRMATIONS` solves: the second with the targets raised by
the first confirmation's closed-form/FE ratios); the per-check remedies are closed form only.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace

from scipy.optimize import brentq

import shaftfem.assess.pipeline as pipeline
from shaftfem.fe.mesh import FoldedMesh
from shaftfem.io.catalogue import load_catalogue
from shaftfem.io.materials import from_library, library_names
from shaftfem.model import InsufficientMemory, Model
from shaftfem.strength.bearings import BEARING_SLOPE_LIMITS
from shaftfem.strength.keys import din6885_key
from shaftfem.studies.sizing import (
    HUB_OD_RATIO,
    MIN_LIGAMENT,
    SizingError,
    grown_hubs,
    mass,
    min_ligament_of,
    uniform_section,
    with_section,
)

FE_MESH = "coarse"  # the FE confirmation's mesh preset
FE_CONFIRMATIONS = 2  # at most this many FE solves confirm the all-checks remedy
XTOL = 2e-5  # m: the continuous searches stop within 0.02 mm (then land on the passing side)
GRID = 1e-5  # m: a found dimension is a multiple of 0.01 mm
OD_MAX_FACTOR = 2.0  # the od search stops at twice the checked od (as `size`'s default range)
KEY_LENGTH_MAX_FACTOR = 4.0


@dataclass
class Remedy:
    """One change of the checked design and the re-run checks (SI; ``values`` lengths in m)."""

    check: str  # the check it remedies (a name of Assessment.checks) or "all"
    kind: str  # tube od | tube bore | catalogue tube | ligament bore | ligament depth |
    # key length | DIN 6885 key | key material | bearing type | material | combined
    change: str  # the change as a sentence
    values: dict  # key path -> new value (lengths m, names str)
    fos: float  # the remedied check's FOS after the change (the smallest over "all")
    passes: bool  # the remedied check (every check for "all") passes after it
    checks: dict  # every check's FOS after the change
    mass: float  # kg, the shaft after the change
    method: str = "closed form"
    fe_checks: dict | None = None  # with the FE confirmation: every check's FOS with the 3D FE stage
    fe_passes: bool | None = None
    note: str = ""
    design: Model | None = field(default=None, repr=False, compare=False)


@dataclass
class _Trial:
    checks: dict  # name -> FOS
    required: dict
    mass: float
    model: Model


def _key_index(model: Model, path: str) -> tuple[str, int, str] | None:
    m = re.fullmatch(r"(shaft\.keyseats|keys|supports)\[(\d+)\]\.(\w+)", path)
    return None if m is None else (m.group(1), int(m.group(2)), m.group(3))


def apply(model: Model, values: dict) -> Model:
    """The model with ``values`` (key path -> value) changed: ``od``, ``id`` (every segment, m),
    ``shaft.keyseats[i].<length|width|depth>`` (m), ``keys[i].<height|t1>`` (m),
    ``keys[i].material`` and ``material`` (library names), ``supports[i].type`` (Table 7-2 name).

    >>> import shaftfem
    >>> m = apply(shaftfem.load("loadcases/cvt_rear_axle.yaml"), {"od": 0.036, "supports[0].type": "spherical ball"})
    >>> m.shaft.segments[0].od, m.supports[0].type
    (0.036, 'spherical ball')
    """
    out = model
    if "od" in values or "id" in values:
        od0, id0 = uniform_section(out)
        out = with_section(out, values.get("od", od0), values.get("id", id0))
    seats, keys, sups = list(out.shaft.keyseats), list(out.keys), list(out.supports)
    cases = dict(out.cases)
    for path, v in values.items():
        hub = re.fullmatch(r"cases\.(.+)\.loads\[(\d+)\]\.hub\.od", path)
        if hub is not None:
            c, i = cases[hub.group(1)], int(hub.group(2))
            loads = list(c.loads)
            loads[i] = replace(loads[i], hub=replace(loads[i].hub, od=v))
            cases[hub.group(1)] = replace(c, loads=tuple(loads))
            continue
        if path == "material":
            out = replace(out, material=from_library(v))
            continue
        idx = _key_index(out, path)
        if idx is None:
            continue
        where, i, attr = idx
        if where == "shaft.keyseats":
            seats[i] = replace(seats[i], **{attr: v})
        elif where == "keys":
            keys[i] = replace(keys[i], **{attr: from_library(v) if attr == "material" else v})
        else:
            sups[i] = replace(sups[i], **{attr: v, "slope_limit": None})
    return replace(
        out, shaft=replace(out.shaft, keyseats=tuple(seats)), keys=tuple(keys), supports=tuple(sups), cases=cases
    )


def hubs_for(model: Model, od: float) -> dict:
    """The hub ods a tube of outer diameter ``od`` needs, as key paths of :func:`apply`
    (:func:`~shaftfem.studies.sizing.grown_hubs`; {} where the hubs are large enough or not given)."""
    return {f"cases.{name}.loads[{i}].hub.od": v for (name, i), v in grown_hubs(model, od).items()}


class _Evaluator:
    """Closed-form checks of the changed designs, cached by their ``values``."""

    def __init__(self, model: Model):
        self.model, self.cache, self.n = model, {}, 0

    def __call__(self, values: dict) -> _Trial:
        key = tuple(sorted((k, round(v, 9) if isinstance(v, float) else v) for k, v in values.items()))
        if key not in self.cache:
            m = apply(self.model, values)
            self.n += 1
            if min_ligament_of(m) < MIN_LIGAMENT - 1e-12:
                self.cache[key] = None
            else:
                a = pipeline.run(m, fe=False)
                self.cache[key] = _Trial(
                    {c.name: float(c.fos) for c in a.checks}, {c.name: c.required for c in a.checks}, mass(m), m
                )
        return self.cache[key]


def _ratio(t: _Trial | None, names, targets: dict) -> float:
    """min over ``names`` of FOS/target (−inf for a design that cannot be built)."""
    if t is None:
        return -math.inf
    return min((t.checks.get(n, math.inf) / targets[n] for n in names), default=math.inf)


def _root(ev, make, names, targets, lo: float, hi: float, increasing: bool):
    """The smallest change x in [lo, hi] (from the checked value at ``lo`` when ``increasing``,
    at ``hi`` otherwise) whose design passes ``names``; None where the far end fails too."""
    g = lambda x: _ratio(ev(make(x)), names, targets) - 1  # noqa: E731
    far = hi if increasing else lo
    if g(far) < 0:
        return None
    near = lo if increasing else hi
    if g(near) >= 0:
        return near
    x = brentq(lambda v: max(g(v), -1.0), lo, hi, xtol=XTOL)
    # on the 0.01 mm grid a drawing dimensions to, rounded towards passing: a root's last digits follow
    # the round-off of the FOS it was found from (an FE-raised target), and gmsh meshes two designs
    # 1e-14 apart differently (the FE confirmation of one design moved by 4-10 % between runs)
    k = x / GRID
    x = (math.ceil(k - 1e-9) if increasing else math.floor(k + 1e-9)) * GRID
    step = XTOL if increasing else -XTOL
    while g(x) < 0:  # land on the passing side of the boundary
        x += step
    return x


def _mm(x: float) -> str:
    return f"{x * 1e3:.4g} mm"


class _Remedies:
    def __init__(self, a, fe_ran: bool):
        self.a, self.model = a, a.model
        self.ev = _Evaluator(a.model)
        self.base = self.ev({})
        req = {c.name: c.required for c in a.checks}
        # with FE: a check whose FE FOS is below its closed-form one needs that much more in closed form
        self.scale = {}
        for c in a.checks:
            cf = self.base.checks.get(c.name)
            self.scale[c.name] = (
                cf / c.fos if fe_ran and cf is not None and math.isfinite(cf) and 0 < c.fos < cf else 1.0
            )
        self.targets = {n: req[n] * self.scale.get(n, 1.0) for n in req} | {
            n: r for n, r in self.base.required.items() if n not in req
        }
        self.no_material: set = set()  # the checks no library grade passes alone
        self.designation: dict = {}  # (od, id) -> catalogue designation of the tubes found
        try:
            self.od0, self.id0 = uniform_section(self.model)
        except SizingError:
            self.od0 = self.id0 = None

    # ------------------------------------------------------------ one remedy
    def remedy(self, check: str, kind: str, change: str, values: dict, names=None, note: str = "") -> Remedy | None:
        t = self.ev(values)
        if t is None:
            return None
        names = names or [check]
        # the FOS of the check of least margin (FOS/required) among those it must pass
        worst = min(names, key=lambda n: t.checks.get(n, math.inf) / (t.required.get(n) or 1.0))
        fos = t.checks.get(worst, math.inf)
        ok = all(t.checks.get(n, math.inf) >= t.required.get(n, 0) for n in names)
        if check != "all" and self.scale.get(check, 1.0) > 1:
            note = (note + "; " if note else "") + (
                f"closed-form target raised ×{self.scale[check]:.3g} "
                f"(the FE FOS of the checked design was that much lower)"
            )
        return Remedy(check, kind, change, dict(values), fos, ok, dict(t.checks), t.mass, note=note, design=t.model)

    # ------------------------------------------------------------ tube
    def tube_od(self, check, names=None, fixed=None):
        if self.od0 is None:
            return None
        fixed, names = fixed or {}, names or [check]
        K = self.id0 / self.od0
        od = _root(
            self.ev,
            lambda x: fixed | {"od": x, "id": K * x} | hubs_for(self.model, x),
            names,
            self.targets,
            self.od0,
            OD_MAX_FACTOR * self.od0,
            True,
        )
        if od is None:
            return None
        v = fixed | {"od": od, "id": K * od} | hubs_for(self.model, od)
        return self.remedy(
            check,
            "tube od",
            f"tube {_mm(od)} × {_mm(K * od)} (od at K = {K:.3g} held; "
            f"was {_mm(self.od0)} × {_mm(self.id0)})" + _hub_text(v),
            v,
            names,
        )

    def tube_bore(self, check):
        if self.od0 is None or self.id0 <= 0:
            return None
        idd = _root(self.ev, lambda x: {"id": x}, [check], self.targets, 0.0, self.id0, False)
        if idd is None:
            return None
        return self.remedy(
            check,
            "tube bore",
            f"bore {_mm(idd)} at od {_mm(self.od0)} held (was {_mm(self.id0)}; wall {_mm((self.od0 - idd) / 2)})",
            {"id": idd},
        )

    def catalogue(self, names, fixed=None, check=None):
        """The lightest catalogue tube that passes ``names``: per catalogue od, the thinnest passing
        wall by bisection over its walls (at a fixed od every check improves with the wall), walls
        heavier than the best so far skipped."""
        if self.od0 is None:
            return None
        fixed, best = fixed or {}, None
        by_od: dict = {}
        for tube in load_catalogue():
            by_od.setdefault(round(tube["od"], 9), []).append(tube)

        def values(tube):
            return fixed | {"od": tube["od"], "id": tube["id"]} | hubs_for(self.model, tube["od"])

        def passes(tube):
            return _ratio(self.ev(values(tube)), names, self.targets) >= 1

        for od in sorted(by_od):
            area = lambda t: t["od"] ** 2 - t["id"] ** 2  # noqa: E731
            walls = [t for t in sorted(by_od[od], key=lambda t: t["wall"]) if best is None or area(t) < area(best)]
            if not walls or not passes(walls[-1]):
                continue
            lo, hi = -1, len(walls) - 1  # walls[hi] passes; walls[lo] fails (or none)
            while hi - lo > 1:
                mid = (lo + hi) // 2
                lo, hi = (lo, mid) if passes(walls[mid]) else (mid, hi)
            best = walls[hi]
        if best is None:
            return None
        r = self.remedy(
            check or names[0],
            "catalogue tube",
            f"catalogue tube {best['designation']}" + _hub_text(values(best)),
            values(best),
            names,
        )
        self.designation[(round(best["od"], 9), round(best["id"], 9))] = best["designation"]
        return r

    def ligament(self, check):
        """The bore that leaves ligament t1 under every keyseat, and the keyseat depth = half the wall."""
        out = []
        seats = self.model.shaft.keyseats
        if self.od0 is None or not seats or self.id0 <= 0:
            return out
        t1 = max(k.depth for k in seats)
        wall = (self.od0 - self.id0) / 2
        if wall - t1 < t1:
            idd = max(self.od0 - 4 * t1, 0.0)
            out.append(
                self.remedy(
                    check,
                    "ligament bore",
                    f"bore {_mm(idd)} (wall {_mm((self.od0 - idd) / 2)}): ligament {_mm(t1)} = keyseat depth t1",
                    {"id": idd},
                )
            )
            depth = wall / 2
            v = {}
            for i, k in enumerate(seats):
                if k.depth > depth:
                    v[f"shaft.keyseats[{i}].depth"] = depth
            for j, key in enumerate(self.model.keys):
                if key.t1 is not None and key.t1 > depth:
                    v[f"keys[{j}].t1"] = depth
            out.append(
                self.remedy(
                    check,
                    "ligament depth",
                    f"keyseat depth (key t1) {_mm(depth)}: ligament {_mm(wall - depth)} = depth",
                    v,
                )
            )
        return [r for r in out if r is not None]

    # ------------------------------------------------------------ material
    def material(self, check, names=None, fixed=None):
        """The library grade of the lowest Sut that passes (the current one excluded; with DIN 743
        among the standards, the grades that carry its data)."""
        fixed, names = fixed or {}, names or [check]
        cur = self.model.material
        cands = sorted((from_library(n) for n in library_names()), key=lambda m: (m.Sut, m.Sy))
        for m in cands:
            if m.name == cur.name or (m.Sut <= cur.Sut and m.Sy <= cur.Sy):
                continue
            if "din743" in self.model.standards and m.din743 is None:
                continue
            v = fixed | {"material": m.name}
            if _ratio(self.ev(v), names, self.targets) >= 1:
                return self.remedy(
                    check,
                    "material",
                    f"shaft material {m.name} (Sut {m.Sut / 1e6:.4g}, Sy {m.Sy / 1e6:.4g} MPa; was {cur.name})",
                    v,
                    names,
                )
        if not fixed:
            self.no_material.add(check)
        return None

    # ------------------------------------------------------------ keys
    def _key_of(self, check):
        for j, key in enumerate(self.model.keys):
            if check in (f"key {key.name}", f"key {key.name} fatigue"):
                return j, key
        return None, None

    def _seat_indices(self, key):
        return [i for i, s in enumerate(self.model.shaft.keyseats) if s.name in key.keyseats]

    def key_length(self, check):
        j, key = self._key_of(check)
        if key is None:
            return None
        idx = self._seat_indices(key)
        L0 = self.model.shaft.keyseats[idx[0]].length
        L = _root(
            self.ev,
            lambda x: {f"shaft.keyseats[{i}].length": x for i in idx},
            [check],
            self.targets,
            L0,
            KEY_LENGTH_MAX_FACTOR * L0,
            True,
        )
        if L is None:
            return None
        L = math.ceil(L * 1e3 - 1e-9) / 1e3  # whole millimetres, as keys are cut
        note = ""
        hub = max(
            (
                ld.width
                for c in self.model.cases.values()
                for ld in c.loads
                if any(abs(ld.x - self.model.shaft.keyseats[i].x) < ld.width / 2 for i in idx)
            ),
            default=None,
        )
        if hub is not None and L > hub + 1e-12:
            note = f"longer than its hub seat ({_mm(hub)}): the hub must be lengthened too"
        return self.remedy(
            check,
            "key length",
            f"{key.name}: key and keyseats {_mm(L)} long (was {_mm(L0)})",
            {f"shaft.keyseats[{i}].length": L for i in idx},
            note=note,
        )

    def din_key(self, check):
        j, key = self._key_of(check)
        if key is None:
            return None
        idx = self._seat_indices(key)
        seat = self.model.shaft.keyseats[idx[0]]
        d = self.model.shaft.segment_at(seat.x).od
        try:
            din = din6885_key(d)
        except ValueError:
            return None
        if abs(din.b - seat.width) < 1e-9 and abs(din.h - key.height) < 1e-9:
            return None  # it is the DIN key already
        v = {f"shaft.keyseats[{i}].{a}": val for i in idx for a, val in (("width", din.b), ("depth", din.t1))}
        v |= {f"keys[{j}].height": din.h, f"keys[{j}].t1": din.t1}
        change = f"{key.name}: DIN 6885-1 key {din.b * 1e3:g} × {din.h * 1e3:g} (t1 {_mm(din.t1)}) for d {_mm(d)}"
        r = self.remedy(check, "DIN 6885 key", change, v)
        if r is None:  # the keyseat does not fit the wall: say so, with no FOS
            wall = (d - self.model.shaft.segment_at(seat.x).id) / 2
            return Remedy(
                check,
                "DIN 6885 key",
                change,
                v,
                math.nan,
                False,
                {},
                self.base.mass,
                note=f"does not fit: its keyseat depth {_mm(din.t1)} leaves less than "
                f"{_mm(MIN_LIGAMENT)} of the {_mm(wall)} wall",
            )
        return r

    def key_material(self, check, names=None):
        j, key = self._key_of(check)
        if key is None:
            return None
        names = names or [check]
        cands = sorted((from_library(n) for n in library_names()), key=lambda m: (m.Sy, m.Sut))
        for m in cands:
            if m.Sy <= key.material.Sy or m.name == key.material.name:
                continue
            v = {f"keys[{j}].material": m.name}
            if _ratio(self.ev(v), names, self.targets) >= 1:
                return self.remedy(
                    check,
                    "key material",
                    f"{key.name}: key material {m.name} (Sy {m.Sy / 1e6:.4g} MPa; was {key.material.name})",
                    v,
                    names,
                )
        return None

    # ------------------------------------------------------------ bearings
    def bearing(self, check, names=None, fixed=None):
        fixed, names = fixed or {}, names or [check]
        for btype, (_lo, hi) in sorted(BEARING_SLOPE_LIMITS.items(), key=lambda kv: kv[1][1]):
            v = fixed | {f"supports[{i}].type": btype for i in range(len(self.model.supports))}
            if all((s.type == btype) for s in self.model.supports):
                continue
            if _ratio(self.ev(v), names, self.targets) >= 1:
                return self.remedy(
                    check,
                    "bearing type",
                    f"{btype} bearings (Shigley Table 7-2 slope limit {hi:g} rad) at every support",
                    v,
                    names,
                )
        return None

    # ------------------------------------------------------------ per check
    def for_check(self, check: str) -> list[Remedy]:
        c = check
        if c.startswith("key "):
            found = [self.key_length(c), self.din_key(c), self.key_material(c)]
        elif c == "bearing slope":
            found = [self.bearing(c), self.tube_od(c)]
        elif c.startswith("static") or c.startswith("fatigue") or c.startswith("duty"):
            found = [self.tube_od(c), self.tube_bore(c), *self.ligament(c), self.material(c)]
        else:
            found = [self.tube_od(c)]
        return [r for r in found if r is not None]

    # ------------------------------------------------------------ every check
    def _pruned(self, r: Remedy, names) -> Remedy:
        """``r`` without the bearing and key-material fixes that its tube or material makes needless."""
        v = dict(r.values)
        for group in ("supports[", "keys["):
            trial = {k: x for k, x in v.items() if not k.startswith(group)}
            if trial != v and _ratio(self.ev(trial), names, self.targets) >= 1:
                v = trial
        return r if v == r.values else self.remedy("all", r.kind, r.change, v, names)

    def for_all(self, failing: list[str], per_check: list[Remedy]) -> Remedy | None:
        names = list(self.base.checks)
        fixed: dict = {}
        for c in failing:  # the fixes that leave the shaft's mass as it is
            if c == "bearing slope":
                r = next((r for r in per_check if r.check == c and r.kind == "bearing type" and r.passes), None)
                if r:
                    fixed |= r.values
            elif c.startswith("key "):
                r = next((r for r in per_check if r.check == c and r.kind == "key material" and r.passes), None)
                if r:
                    fixed |= r.values
        # the fixes only relax checks: the tube or material with them is never heavier than without
        # (the fixes its tube makes needless are dropped after); a grade that did not pass a failing
        # check alone cannot pass every check
        cands = [self.tube_od("all", names, fixed), self.catalogue(names, fixed, "all")]
        if not self.no_material & set(failing):
            cands.append(self.material("all", names, fixed))
        ok = [r for r in cands if r is not None and r.passes and _ratio(self.ev(r.values), names, self.targets) >= 1]
        if not ok:
            return None
        best = self._pruned(min(ok, key=lambda r: (round(r.mass, 4), len(r.values))), names)
        groups = {"tube" if k in ("od", "id") or k.endswith(".hub.od") else k.split("[")[0] for k in best.values}
        best.kind = "combined" if len(groups) > 1 else best.kind
        best.change = "; ".join(_describe(self, best.values))
        return best


def _hub_text(values: dict) -> str:
    hubs = {v for k, v in values.items() if k.endswith(".hub.od")}
    return f", keyed hubs {_mm(max(hubs))} od ({HUB_OD_RATIO:g} × d)" if hubs else ""


def _describe(rs: _Remedies, values: dict) -> list[str]:
    """Each changed input of a combined remedy as a phrase."""
    m, out = rs.model, []
    if "od" in values or "id" in values:
        od, idd = values.get("od", rs.od0), values.get("id", rs.id0)
        cat = rs.designation.get((round(od, 9), round(idd, 9)))
        out.append(
            (f"catalogue tube {cat}: " if cat else "tube ")
            + f"{_mm(od)} × {_mm(idd)} (was {_mm(rs.od0)} × {_mm(rs.id0)})"
            + _hub_text(values)
        )
    if "material" in values:
        out.append(f"shaft material {values['material']} (was {m.material.name})")
    types = {v for k, v in values.items() if k.startswith("supports[")}
    if types:
        out.append(f"{', '.join(sorted(types))} bearings at every support")
    for j, key in enumerate(m.keys):
        if f"keys[{j}].material" in values:
            out.append(f"{key.name}: key material {values[f'keys[{j}].material']} (was {key.material.name})")
    return out


def remedies(a, progress=None) -> list[Remedy]:
    """Every failing check's remedies, then the all-checks remedy ("all"); [] when every check passes.

    ``a`` is a check's :class:`~shaftfem.assess.pipeline.Assessment` (with or without FE).
    Where it ran the 3D FE stage, the all-checks remedy is confirmed on the ``coarse`` mesh
    (module doc). Each :class:`Remedy` keeps its changed model (``design``).

    Examples
    --------
    >>> import shaftfem
    >>> from shaftfem.assess.pipeline import run
    >>> rs = remedies(run(shaftfem.load("loadcases/jackshaft.yaml"), fe=False))
    >>> [r.check for r in rs]
    []
    """
    say = progress or (lambda msg: None)
    failing = [c.name for c in a.checks if not c.passed]
    if not failing:
        return []
    fe_ran = a.fe_field is not None
    rs = _Remedies(a, fe_ran)
    out: list[Remedy] = []
    for c in failing:
        say(f"remedies: {c}")
        out += rs.for_check(c)
    say("remedies: every check")
    best = rs.for_all(failing, out)
    if best is not None and fe_ran:
        best = _confirm(rs, best, failing, out, say)
    if best is not None:
        out.append(best)
    rs.evaluations = rs.ev.n
    return out


def _confirm(rs: _Remedies, best: Remedy, failing, per_check, say) -> Remedy:
    """The all-checks remedy with the 3D FE stage on the coarse mesh; where it fails, once more
    with the targets raised by the closed-form/FE ratios it found (FE_CONFIRMATIONS solves)."""
    for k in range(FE_CONFIRMATIONS):
        say(f"remedies: confirming with the 3D FE stage ({FE_MESH} mesh)")
        try:
            fa = pipeline.run(best.design, fe=True, mesh=FE_MESH)
        except (InsufficientMemory, FoldedMesh) as e:  # the check's own result stands; say why it is not confirmed
            best.note = (best.note + "; " if best.note else "") + f"not confirmed with FE: {e}"
            return best
        best.fe_checks = {c.name: float(c.fos) for c in fa.checks}
        best.fe_passes = fa.verdict == "pass"
        best.method = f"closed form, checked with FE ({FE_MESH} mesh)"
        if best.fe_passes or k == FE_CONFIRMATIONS - 1:
            if not best.fe_passes:
                best.note = (best.note + "; " if best.note else "") + "fails the FE confirmation: size it with FE"
            return best
        for c in fa.checks:  # raise the targets the FE found short, then solve again
            cf = best.checks.get(c.name)
            if cf is not None and 0 < c.fos < c.required and cf > c.fos:
                rs.targets[c.name] = max(rs.targets[c.name], c.required * cf / c.fos)
        again = rs.for_all(failing, per_check)
        if again is None:
            best.note = "fails the FE confirmation; no closed-form design meets the raised targets"
            return best
        best = again
    return best
