"""Reading the ``vehicle:`` and ``drivetrain:`` sections into typed :mod:`shaftfem.model.vehicle`.

Uses the load-case file's one :class:`~shaftfem.io.reader.Reader`, so every problem names the
key the user wrote (``vehicle.wheel_hubs.right: ...``). A section may be given as the path of
a YAML file, relative to the load-case file.
"""

from __future__ import annotations

import math
from pathlib import Path

from shaftfem.io.reader import Reader, describe, fmt_mm, join, named_file
from shaftfem.io.units import UnitProblem, shown, to_si
from shaftfem.io.yamlfile import read_yaml
from shaftfem.model import InputError
from shaftfem.model.vehicle import (
    AXLE_LOADS,
    DEFAULT_G,
    DEFAULT_HUB_WIDTH,
    DEFAULT_SEAT_WIDTH,
    KINDS,
    LOAD_PATH,
    ROLES,
    ROLLING_A0,
    ROLLING_A2,
    TORQUE_WHEELS,
    TYPES,
    WEIGHTS,
    CaseSpec,
    Component,
    Drivetrain,
    Engine,
    Vehicle,
)
from shaftfem.strength.bearings import BEARING_SLOPE_LIMITS, bearing_type

VEHICLE_KEYS = {
    "mass",
    "g",
    "rear_weight_fraction",
    "wheel_radius",
    "wheelbase",
    "cg_height",
    "tyre_mu",
    "slip_ratio",
    "top_speed",
    "acceleration",
    "braking",
    "wheel_hubs",
    "wheel_mass",
    "mounted_weights",
    "load_path",
    "cases",
    "rolling_resistance",
    "notes",
}
BRAKING_KEYS = {"deceleration", "deceleration_g", "torque"}
# keys no load or check reads (rejected with the reason rather than silently accepted)
BRAKING_RETIRED = {
    "from_speed": "no load or check uses the speed braking starts from (the lap's braking starts at its own peak speed)"
}
HUB_KEYS = {"left", "right", "width"}
ROLLING_KEYS = {"a0", "a2"}
CASE_KEYS = {
    "kind",
    "gear",
    "ratio",
    "torque",
    "axle_load",
    "acceleration",
    "torque_wheel",
    "inside",
    "lateral_g",
    "description",
}
DRIVETRAIN_KEYS = {
    "type",
    "shaft",
    "engine",
    "primary_reduction",
    "gears",
    "cvt_ratio",
    "sprocket_ratio",
    "chain",
    "sprocket",
    "disc",
    "cvt",
    "efficiency",
    "bike",
    "gear_accelerations",
    "shift_time",
    "bearings",
    "critical_speed_margin",
    "notes",
}
ENGINE_KEYS = {
    "max_torque",
    "max_torque_speed",
    "max_power",
    "max_power_speed",
    "max_speed",
    "idle_speed",
    "power_curve",
    "name",
}
CHAIN_KEYS = {"pitch", "driver_teeth", "driven_teeth"}
SPROCKET_KEYS = {"x", "width", "mass", "chain_angle"}
DISC_KEYS = {"x", "width", "mass", "caliper_radius", "caliper_angle"}
CVT_KEYS = {"x", "width", "mass", "carried"}
BIKE_KEYS = {"gear_accelerations", "sprocket_ratio", "wheel_radius"}
BEARING_KEYS = {"type", "slope_limit"}
CVT_RATIO_KEYS = {"max", "min"}


def read_bearing_type(m: dict, path: str, r) -> str | None:
    """``type`` of a bearing as Shigley's Table 7-2 names it (strength.bearings.bearing_type: case,
    hyphens and underscores free), or None (absent, or a problem recorded at ``path.type``)."""
    if "type" not in m:
        return None
    t = bearing_type(m["type"])
    if t is None:
        r.bad(
            join(path, "type"),
            f"unknown bearing type {m['type']!r}: one of {', '.join(BEARING_SLOPE_LIMITS)} (Shigley 9th ed. Table 7-2)",
        )
    return t


def _include(node, base_dir, path: str, r: Reader):
    """A section given as a path (relative to the load-case file) is read from that YAML file."""
    if not isinstance(node, str):
        return node
    p = named_file(base_dir if base_dir is not None else ".", node)
    if p is None:
        r.bad(path, f"cannot read {shown(node)} (no such file in {Path(base_dir or '.').resolve()})")
        return None
    try:
        return read_yaml(p, str(p))
    except InputError as e:
        r.bad(path, f"'{node}': " + "; ".join(q.message for q in e.problems))
        return None


def _check_engine_speeds(e: Engine, r: Reader, ep: str) -> None:
    """idle <= peak torque <= peak power <= maximum speed, where given (regression, fuzz corpus:
    an idle speed of 1.6e12 rpm above the maximum sent the acceleration model's integrals astray)."""
    order = [
        (k, v)
        for k, v in (
            ("idle_speed", e.idle_speed),
            ("max_torque_speed", e.max_torque_speed),
            ("max_power_speed", e.max_power_speed),
            ("max_speed", e.max_speed),
        )
        if v is not None
    ]
    for (ka, a), (kb, b) in zip(order, order[1:]):
        if a > b:
            r.bad(
                f"{ep}.{ka}",
                f"{a * 30 / math.pi:g} rpm exceeds {kb} ({b * 30 / math.pi:g} rpm): the engine's "
                f"speeds go idle <= max_torque_speed <= max_power_speed <= max_speed",
            )
            return


def read_vehicle(node, r: Reader, path: str = "vehicle") -> Vehicle | None:
    m = r.section(node, path, VEHICLE_KEYS)
    if m is None:
        return None
    kw: dict = {}
    kw["mass"] = r.num(m, "mass", "mass", path, positive=True)
    kw["g"] = r.num(m, "g", "acceleration", path, DEFAULT_G, positive=True)
    kw["rear_weight_fraction"] = r.num(m, "rear_weight_fraction", "dimensionless", path, lo=0.0, hi=1.0)
    kw["wheel_radius"] = r.num(m, "wheel_radius", "length", path, positive=True)
    kw["wheelbase"] = r.num(m, "wheelbase", "length", path, positive=True)
    kw["cg_height"] = r.num(m, "cg_height", "length", path, nonneg=True)
    kw["tyre_mu"] = r.num(m, "tyre_mu", "dimensionless", path, positive=True, hi=3.0)
    kw["slip_ratio"] = r.num(m, "slip_ratio", "dimensionless", path, 1.0, lo=1.0, hi=3.0)
    kw["top_speed"] = r.num(m, "top_speed", "speed", path, positive=True)
    kw["wheel_mass"] = r.num(m, "wheel_mass", "mass", path, 0.0, nonneg=True)
    kw["mounted_weights"] = r.choice(m, "mounted_weights", path, WEIGHTS, "physical")
    acc = m.get("acceleration")
    if acc is not None:
        ap = f"{path}.acceleration"
        if acc == "model":
            kw["acceleration"] = "model"
        elif isinstance(acc, dict):
            am = r.section(acc, ap, {"speed", "time"})
            if am is not None:
                vv = r.num(am, "speed", "speed", ap, positive=True)
                tt = r.num(am, "time", "time", ap, positive=True)
                if vv is None or tt is None:
                    if "speed" not in am or "time" not in am:
                        r.bad(ap, "give both speed and time (a = speed / time)")
                else:
                    kw["acceleration"] = vv / tt
                    kw["acceleration_note"] = f"a = {vv * 3.6:g} km/h / {tt:g} s"
        else:
            kw["acceleration"] = r.num(m, "acceleration", "acceleration", path, positive=True)
    br = r.section(m.get("braking"), f"{path}.braking", BRAKING_KEYS, retired=BRAKING_RETIRED)
    if br:
        bp = f"{path}.braking"
        if "deceleration" in br and "deceleration_g" in br:
            r.bad(bp, "give deceleration (m/s²) or deceleration_g (multiples of g), not both")
        d = r.num(br, "deceleration", "acceleration", bp, positive=True)
        dg = r.num(br, "deceleration_g", "dimensionless", bp, positive=True, hi=5.0)
        g = kw["g"] or DEFAULT_G
        kw["brake_deceleration"] = d if d is not None else (dg * g if dg is not None else None)
        kw["brake_torque"] = r.num(br, "torque", "torque", bp, positive=True)
    hubs = r.section(m.get("wheel_hubs"), f"{path}.wheel_hubs", HUB_KEYS) if "wheel_hubs" in m else None
    if hubs:
        hp = f"{path}.wheel_hubs"
        left = r.num(hubs, "left", "length", hp, nonneg=True)
        right = r.num(hubs, "right", "length", hp, nonneg=True)
        for k in ("left", "right"):
            if k not in hubs:
                r.bad(f"{hp}.{k}", "missing required key (x of the hub centre, mm)")
        if left is not None and right is not None:
            if not right > left:
                r.bad(f"{hp}.right", "the right hub must sit at a larger x than the left one")
            else:
                kw["hubs"] = {"left": left, "right": right}
        kw["hub_width"] = r.num(hubs, "width", "length", hp, DEFAULT_HUB_WIDTH, positive=True)
    rr = r.section(m.get("rolling_resistance"), f"{path}.rolling_resistance", ROLLING_KEYS)
    if rr:
        rp = f"{path}.rolling_resistance"
        kw["rolling_a0"] = r.num(rr, "a0", "acceleration", rp, ROLLING_A0, nonneg=True)
        kw["rolling_a2"] = r.num(rr, "a2", "dimensionless", rp, ROLLING_A2, nonneg=True)
    kw["load_path"] = _read_load_path(m.get("load_path"), r, f"{path}.load_path")
    kw["cases"] = _read_cases(m.get("cases"), r, f"{path}.cases")
    kw = {k: v for k, v in kw.items() if v is not None}
    return Vehicle(**kw)


def _read_load_path(node, r: Reader, path: str) -> dict:
    if node is None or node == "paper":
        return dict.fromkeys(LOAD_PATH, False)
    if node == "full":
        return dict.fromkeys(LOAD_PATH, True)
    if isinstance(node, str):
        r.bad(path, f"{node!r} is not 'paper', 'full' or a mapping of {', '.join(LOAD_PATH)}")
        return dict.fromkeys(LOAD_PATH, False)
    m = r.section(node, path, set(LOAD_PATH))
    return {k: r.flag(m or {}, k, path, False) for k in LOAD_PATH}


def _read_cases(node, r: Reader, path: str) -> tuple:
    if node is None:
        return ()
    if not isinstance(node, dict) or not node:
        r.bad(path, f"expected a mapping of case name -> settings, got {describe(node)}")
        return ()
    out = []
    for name, spec in node.items():
        p = f"{path}.{name}"
        m = r.section(spec if spec is not None else {}, p, CASE_KEYS)
        if m is None:
            continue
        guess = str(name) if str(name) in KINDS else None
        kind = r.choice(m, "kind", p, KINDS, guess)
        if kind is None:
            if "kind" not in m:
                r.bad(f"{p}.kind", f"missing: one of {', '.join(KINDS)} (or name the case after one)")
            continue
        default_load = {"acceleration": "accelerating", "braking": "braking"}.get(kind, "static")
        acc = m.get("acceleration")
        if acc is not None and acc != "model":
            acc = r.num(m, "acceleration", "acceleration", p)
        gear = r.count(m, "gear", p)
        ratio = r.num(m, "ratio", "dimensionless", p, positive=True)
        if gear is not None and ratio is not None:
            r.bad(p, "give gear (manual) or ratio (CVT), not both")
        desc = m.get("description", "")
        out.append(
            CaseSpec(
                name=str(name),
                kind=kind,
                gear=gear,
                ratio=ratio,
                torque=r.num(m, "torque", "torque", p, positive=True),
                axle_load=r.choice(m, "axle_load", p, AXLE_LOADS, default_load) or default_load,
                acceleration=acc,
                torque_wheel=r.choice(m, "torque_wheel", p, TORQUE_WHEELS, "far") or "far",
                inside=r.choice(m, "inside", p, ("left", "right"), "left") or "left",
                lateral_g=r.num(m, "lateral_g", "dimensionless", p, positive=True, hi=5.0),
                description=str(desc) if desc is not None else "",
            )
        )
    return tuple(out)


def read_drivetrain(node, r: Reader, path: str = "drivetrain") -> Drivetrain | None:
    m = r.section(node, path, DRIVETRAIN_KEYS)
    if m is None:
        return None
    kw: dict = {}
    kw["type"] = r.choice(m, "type", path, TYPES, "manual")
    kw["shaft"] = r.choice(m, "shaft", path, ROLES, "rear-axle")
    em = r.section(m.get("engine"), f"{path}.engine", ENGINE_KEYS)
    if em is not None:
        ep = f"{path}.engine"
        curve = None
        if "power_curve" in em:
            curve = _read_curve(em["power_curve"], r, f"{ep}.power_curve")
        kw["engine"] = Engine(
            max_torque=r.num(em, "max_torque", "torque", ep, positive=True),
            max_torque_speed=r.num(em, "max_torque_speed", "angular_speed", ep, positive=True),
            max_power=r.num(em, "max_power", "power", ep, positive=True),
            max_power_speed=r.num(em, "max_power_speed", "angular_speed", ep, positive=True),
            max_speed=r.num(em, "max_speed", "angular_speed", ep, positive=True),
            idle_speed=r.num(em, "idle_speed", "angular_speed", ep, positive=True),
            power_curve=curve,
            name=str(em.get("name", "")),
        )
        _check_engine_speeds(kw["engine"], r, ep)
    kw["primary_reduction"] = r.num(m, "primary_reduction", "dimensionless", path, 1.0, positive=True)
    kw["gears"] = r.numlist(m, "gears", "dimensionless", path) or ()
    if "cvt_ratio" in m:
        cm = r.section(m["cvt_ratio"], f"{path}.cvt_ratio", CVT_RATIO_KEYS)
        if cm is not None:
            kw["cvt_max"] = r.num(cm, "max", "dimensionless", f"{path}.cvt_ratio", positive=True)
            kw["cvt_min"] = r.num(cm, "min", "dimensionless", f"{path}.cvt_ratio", positive=True)
            if kw["cvt_max"] and kw["cvt_min"] and kw["cvt_min"] > kw["cvt_max"]:
                r.bad(f"{path}.cvt_ratio", "min must not exceed max")
    kw["sprocket_ratio_given"] = r.num(m, "sprocket_ratio", "dimensionless", path, positive=True)
    ch = r.section(m.get("chain"), f"{path}.chain", CHAIN_KEYS)
    if ch:
        cp = f"{path}.chain"
        kw["chain_pitch"] = r.num(ch, "pitch", "length", cp, positive=True)
        kw["driver_teeth"] = r.count(ch, "driver_teeth", cp, 3)
        kw["driven_teeth"] = r.count(ch, "driven_teeth", cp, 3)
    kw["efficiency"] = r.num(m, "efficiency", "dimensionless", path, 1.0, positive=True, hi=1.0)
    kw["sprocket"] = _read_component(m, "sprocket", SPROCKET_KEYS, r, path)
    kw["disc"] = _read_component(m, "disc", DISC_KEYS, r, path)
    kw["cvt"] = _read_component(m, "cvt", CVT_KEYS, r, path)
    if "bike" in m:
        bm = r.section(m["bike"], f"{path}.bike", BIKE_KEYS)
        if bm is not None:
            bp = f"{path}.bike"
            kw["bike_gear_accelerations"] = r.numlist(bm, "gear_accelerations", "acceleration", bp)
            kw["bike_sprocket_ratio"] = r.num(bm, "sprocket_ratio", "dimensionless", bp, positive=True)
            kw["bike_wheel_radius"] = r.num(bm, "wheel_radius", "length", bp, positive=True)
    kw["gear_accelerations"] = r.numlist(m, "gear_accelerations", "acceleration", path)
    kw["shift_time"] = r.num(m, "shift_time", "time", path, 1.0, nonneg=True)
    if "bearings" in m:
        bm = r.section(m["bearings"], f"{path}.bearings", BEARING_KEYS)
        if bm is not None:
            kw["bearing_type"] = read_bearing_type(bm, f"{path}.bearings", r)
            kw["bearing_slope_limit"] = r.num(bm, "slope_limit", "angle", f"{path}.bearings", positive=True)
    kw["critical_speed_margin"] = r.num(m, "critical_speed_margin", "dimensionless", path, 2.0, lo=1.0, hi=10.0)
    kw = {k: v for k, v in kw.items() if v is not None}
    d = Drivetrain(**kw)
    if d.type == "manual" and d.shaft == "jackshaft":
        r.bad(f"{path}.shaft", "a jackshaft sits behind a CVT: use type: cvt")
    return d


def _read_curve(node, r: Reader, path: str):
    if not isinstance(node, list) or len(node) < 2:
        r.bad(path, "expected a list of [speed (rpm), power (W)] pairs, at least two")
        return None
    pts = []
    for i, pr in enumerate(node):
        if not isinstance(pr, list) or len(pr) != 2:
            r.bad(f"{path}[{i}]", f"expected [speed, power], got {describe(pr)}")
            return None
        try:
            pts.append((to_si(pr[0], "angular_speed"), to_si(pr[1], "power")))
        except UnitProblem as e:
            r.bad(f"{path}[{i}]", str(e))
            return None
    if any(b[0] <= a[0] for a, b in zip(pts, pts[1:])):
        r.bad(path, "speeds must increase")
        return None
    return tuple(pts)


def _read_component(m: dict, key: str, allowed: set, r: Reader, path: str) -> Component | None:
    if key not in m:
        return None
    p = f"{path}.{key}"
    cm = r.section(m[key], p, allowed)
    if cm is None:
        return None
    x = r.num(cm, "x", "length", p, nonneg=True)
    if "x" not in cm:
        r.bad(f"{p}.x", "missing required key (hub centre on the shaft, mm)")
    if x is None:
        return None
    return Component(
        name=key,
        x=x,
        width=r.num(cm, "width", "length", p, DEFAULT_SEAT_WIDTH, positive=True) or DEFAULT_SEAT_WIDTH,
        mass=r.num(cm, "mass", "mass", p, 0.0, nonneg=True) or 0.0,
        chain_angle=r.num(cm, "chain_angle", "angle", p),
        caliper_radius=r.num(cm, "caliper_radius", "length", p, positive=True),
        caliper_angle=r.num(cm, "caliper_angle", "angle", p),
        carried=r.flag(cm, "carried", p, True),
    )


def read_sections(vehicle, drivetrain, r: Reader, base_dir=None, shaft_length: float | None = None):
    """The typed sections, problems recorded in ``r`` at their key paths.

    Parameters
    ----------
    vehicle, drivetrain : mapping, str or None
        The raw sections (or paths of YAML files, relative to ``base_dir``).
    r : Reader
        The load-case file's reader.
    base_dir : path, optional
        Folder of the load-case file.
    shaft_length : float, optional
        m; hub positions outside [0, shaft_length] are problems at their own keys.

    Returns
    -------
    (Vehicle | None, Drivetrain | None)
    """
    vehicle = _include(vehicle or {}, base_dir, "vehicle", r)
    drivetrain = _include(drivetrain or {}, base_dir, "drivetrain", r)
    v = read_vehicle(vehicle, r, "vehicle")
    d = read_drivetrain(drivetrain, r, "drivetrain")
    if shaft_length is not None:
        _check_positions(v, d, r, shaft_length)
    return v, d


def _check_positions(v: Vehicle | None, d: Drivetrain | None, r: Reader, L: float) -> None:
    """Every hub the sections place must sit on the shaft: named at the key that placed it."""
    where = []
    if v is not None and v.hubs:
        where += [(f"vehicle.wheel_hubs.{w}", x) for w, x in v.hubs.items()]
    if d is not None:
        where += [(f"drivetrain.{c.name}.x", c.x) for c in (d.sprocket, d.disc, d.cvt) if c is not None]
    for path, x in where:
        if not -1e-12 <= x <= L + 1e-12:
            r.bad(path, f"{fmt_mm(x)} lies outside the shaft (0-{L * 1e3:g} mm)")
