"""Vehicle load generator: the explicit load cases of one drivetrain shaft, from the kart.

A load-case file may carry a ``vehicle:`` and a ``drivetrain:`` section (docs/VEHICLE.md)
instead of, or beside, hand-written ``cases``. :func:`generate` is one pure function from the
typed sections (:mod:`shaftfem.model.vehicle`, read by :mod:`shaftfem.io.vehicle`) to typed
:class:`~shaftfem.model.Case` objects in SI; a missing input is reported at the
``vehicle.``/``drivetrain.`` key that the case needed.

Hand-calculation formulas (Kumar, Mathur, Natu 2020; DIGEST):
  rear-axle load      W_r = m·g·wr + m·a·hcg/Lwb   (a > 0 accelerating, a = −d braking)
  drive torque        T = Te·Pr·G·Sr (manual axle), Te·Pr·C·Sr (CVT axle), Te·Pr·C (jackshaft)
  brake torque        Tb (given) or m·d·rg (all braking on the rear axle)
  start-up CVT ratio  C = m·g·wr·rg·μ / (Te·Pr·Sr)   (friction torque of the rear wheels)
The full load path (options, each stated in the case description and the notes):
  chain pull          F = T / r_p, r_p = p / (2 sin(180°/N)), along the chain line
  tyre force          F = τ_wheel / rg at the contact, horizontal (traction or braking)
  caliper reaction    F = Tb / r_c, tangential at the caliper
  cornering           the inside wheel lifted: the outside wheel takes the whole axle load and
                      torque; the lateral tyre force μ·W (or m·wr·a_y) at the contact patch is
                      an axial force plus a bending moment rg·F about the hub.

Axes and senses (contract: x along the shaft, y up, z = x × y): the shaft spins forward about
+x, so forward travel is +z (x points to the kart's left). Drive torque enters the sprocket as
+T and leaves at the wheels as −T; the brake puts −Tb on the disc and the wheels +Tb.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import shaftfem.loads.acceleration as accel
from shaftfem.model import Case, Load
from shaftfem.model.vehicle import DEFAULT_G, CaseSpec, Component, Drivetrain, Vehicle


def startup_cvt_ratio(v: Vehicle, d: Drivetrain) -> float:
    """CVT ratio that just spins the rear wheels from rest: m·g·wr·rg·μ / (Te·Pr·Sr)."""
    Tmax = v.mass * v.g * v.rear_weight_fraction * v.wheel_radius * v.tyre_mu
    return Tmax / (d.engine.max_torque * d.primary_reduction * d.sprocket_ratio)


# ====================================================================== derived numbers
@dataclass
class CaseLoads:
    """What a generated case is made of (SI), for notes, tests and reports."""

    name: str
    kind: str
    ratio: float | None  # gear ratio or CVT ratio
    drive_torque: float  # N·m entering at the sprocket / CVT
    brake_torque: float  # N·m at the disc
    acceleration: float  # m/s² used for the load transfer (negative: braking)
    axle_load: float  # N, both wheels
    wheel_shares: dict  # wheel -> fraction of the axle load
    wheel_torques: dict  # wheel -> torque on the shaft, N·m
    chain_pull: float = 0.0  # N
    tyre_forces: dict = field(default_factory=dict)  # wheel -> Fz, N
    caliper_force: float = 0.0  # N
    lateral_force: float = 0.0  # N (cornering)
    loads: list = field(default_factory=list)  # Load objects (SI)
    description: str = ""
    notes: list = field(default_factory=list)


class _Need(Exception):
    """A key the requested case needs is missing: (path, message)."""

    def __init__(self, path: str, msg: str):
        super().__init__(f"{path}: {msg}")
        self.path, self.msg = path, msg


def _need(value, path: str, msg: str = "missing: the generated cases need it"):
    if value is None:
        raise _Need(path, msg)
    return value


def _fmt(x: float, nd: int = 5) -> str:
    return f"{x:.{nd}g}"


def default_specs(d: Drivetrain) -> tuple:
    """The cases generated when the vehicle section lists none."""
    specs = [CaseSpec("acceleration", "acceleration", axle_load="accelerating"), CaseSpec("top-speed", "top-speed")]
    if d.shaft == "rear-axle":
        specs.append(CaseSpec("braking", "braking", axle_load="braking"))
    return tuple(specs)


def _selected_ratio(spec: CaseSpec, d: Drivetrain, vp: str, dp: str) -> float | None:
    if spec.kind == "braking":
        return None
    if spec.gear is not None:
        if d.type != "manual":
            raise _Need(f"{vp}.cases.{spec.name}.gear", "a CVT has no gears: give ratio")
        if spec.gear > len(d.gears):
            raise _Need(f"{vp}.cases.{spec.name}.gear", f"the gearbox has {len(d.gears)} gears")
        return d.gears[spec.gear - 1]
    if spec.ratio is not None:
        return spec.ratio
    rs = d.ratios()
    if not rs:
        key = "gears" if d.type == "manual" else "cvt_ratio"
        raise _Need(f"{dp}.{key}", "missing: needed for the drive torque")
    return rs[-1] if spec.kind == "top-speed" else rs[0]


def _case_acceleration(spec: CaseSpec, v: Vehicle, d: Drivetrain, sel, vp: str) -> float:
    """Longitudinal acceleration (m/s², − braking) behind the case's axle load."""
    if spec.axle_load == "static":
        return 0.0
    if spec.axle_load == "braking":
        return -_need(v.brake_deceleration, f"{vp}.braking.deceleration")
    a = spec.acceleration if spec.acceleration is not None else v.acceleration
    if a == "model":
        return accel.model_acceleration(v, d, sel if spec.kind != "top-speed" else None, gear=spec.gear)
    return _need(
        a,
        f"{vp}.acceleration",
        "missing: the design acceleration for the dynamic axle load (m/s², {speed, time}, or 'model')",
    )


def derive_case(spec: CaseSpec, v: Vehicle, d: Drivetrain, vp: str = "vehicle", dp: str = "drivetrain") -> CaseLoads:
    """The loads of one case (raises _Need for missing input)."""
    sel = _selected_ratio(spec, d, vp, dp)
    if d.shaft == "jackshaft":
        return _jackshaft_case(spec, v, d, sel, vp, dp)
    return _axle_case(spec, v, d, sel, vp, dp)


def _drive(spec, d: Drivetrain, sel, dp: str) -> float:
    if spec.kind == "braking":
        return 0.0
    if spec.torque is not None:
        return spec.torque
    _need(d.engine.max_torque, f"{dp}.engine.max_torque")
    if d.shaft == "rear-axle":
        _need(d.sprocket_ratio, f"{dp}.sprocket_ratio", "missing: give sprocket_ratio or chain teeth")
    return d.drive_torque(sel)


def _ratio_text(spec, d: Drivetrain, sel) -> str:
    if sel is None:
        return ""
    if d.type == "manual":
        g = spec.gear or (d.gears.index(sel) + 1 if sel in d.gears else None)
        return f"gear {g} ({_fmt(sel, 4)})" if g else f"ratio {_fmt(sel, 4)}"
    return f"CVT ratio {_fmt(sel, 4)}"


def _torque_formula(d: Drivetrain, sel) -> str:
    e = d.engine
    parts = [f"Te {_fmt(e.max_torque, 4)}"]
    if d.primary_reduction != 1:
        parts.append(f"Pr {_fmt(d.primary_reduction, 4)}")
    parts.append(("G " if d.type == "manual" else "C ") + _fmt(sel, 4))
    if d.shaft == "rear-axle":
        parts.append(f"Sr {_fmt(d.sprocket_ratio, 4)}")
    if d.efficiency != 1:
        parts.append(f"η {_fmt(d.efficiency, 3)}")
    return " · ".join(parts)


def _axle_case(spec: CaseSpec, v: Vehicle, d: Drivetrain, sel, vp: str, dp: str) -> CaseLoads:
    for k in ("mass", "rear_weight_fraction", "wheel_radius", "wheelbase", "cg_height"):
        _need(getattr(v, k), f"{vp}.{k}")
    hubs = _need(v.hubs, f"{vp}.wheel_hubs", "missing: {left: x, right: x, width} of the wheel hubs (mm)")
    T = _drive(spec, d, sel, dp)
    Tb = 0.0
    if spec.kind == "braking":
        _need(d.disc, f"{dp}.disc", "missing: the brake disc hub {x, width, mass}")
        if v.brake_torque is None:
            _need(v.brake_deceleration, f"{vp}.braking", "missing: give the brake torque or the deceleration")
        Tb = v.braking_torque
    elif T != 0:
        _need(d.sprocket, f"{dp}.sprocket", "missing: the sprocket hub {x, width, mass}")
    a = _case_acceleration(spec, v, d, sel, vp)
    W = v.rear_axle_load(a)
    lp = v.load_path
    cornering = spec.kind == "cornering"
    outer = ("right" if spec.inside == "left" else "left") if cornering else None
    shares = {outer: 1.0, spec.inside: 0.0} if cornering else {"left": 0.5, "right": 0.5}
    # which component puts the torque in, and which wheel(s) take it out
    comp = d.disc if spec.kind == "braking" else d.sprocket
    tau_in = -Tb if spec.kind == "braking" else T
    wheel_tau = _split_torque(-tau_in, spec.torque_wheel if not cornering else outer, comp, hubs)
    sgn = -1.0 if v.mounted_weights == "as-paper" else 1.0  # the paper's free body: wheel loads mirrored
    out = CaseLoads(spec.name, spec.kind, sel, T, Tb, a, W, shares, wheel_tau)
    couple, axial = [], {}
    if cornering and lp["lateral"]:
        couple, axial = _lateral_couple(out, v, spec, hubs, outer, W, sgn)
    loads = []
    rg = v.wheel_radius
    for w in ("left", "right"):
        Fy = sgn * shares[w] * W - v.wheel_mass * v.g
        Fz = 0.0
        if lp["tyre_forces"] and wheel_tau[w] != 0:
            Fz = -wheel_tau[w] / rg  # contact force F at y = −rg: torque −rg·F about +x
            out.tyre_forces[w] = Fz
        loads.append(_load(f"wheel-{w}", hubs[w], v.hub_width, Fy, Fz, wheel_tau[w], axial.get(w, 0.0)))
    loads += couple
    for c in (d.sprocket, d.disc):
        if c is None:
            continue
        Fy, Fz, tq = -c.mass * v.g, 0.0, 0.0
        if c is d.sprocket and T != 0:
            tq = T
            if lp["chain_pull"]:
                dy, dz = _chain_pull(out, d, T, 0.0, dp)
                Fy, Fz = Fy + dy, Fz + dz
        if c is d.disc and Tb != 0:
            tq = -Tb
            if lp["caliper"]:
                dy, dz = _caliper(out, d, -Tb, dp)
                Fy, Fz = Fy + dy, Fz + dz
        loads.append(_load(c.name, c.x, c.width, Fy, Fz, tq))
    out.loads = loads
    out.description = _describe(out, spec, v, d, sel)
    return out


def _split_torque(tau_out: float, how: str, comp: Component | None, hubs: dict) -> dict:
    """Torque on the shaft at each wheel hub (sum = tau_out)."""
    if tau_out == 0:
        return {"left": 0.0, "right": 0.0}
    if how == "split":
        return {"left": tau_out / 2, "right": tau_out / 2}
    if how in ("near", "far"):
        xc = comp.x if comp is not None else 0.5 * (hubs["left"] + hubs["right"])
        near = "left" if abs(xc - hubs["left"]) <= abs(xc - hubs["right"]) else "right"
        how = near if how == "near" else ("right" if near == "left" else "left")
    other = "right" if how == "left" else "left"
    return {how: tau_out, other: 0.0}


def _chain_pull(out: CaseLoads, d: Drivetrain, T: float, default_angle: float, dp: str):
    rp = _need(d.pitch_radius(), f"{dp}.chain", "chain pull needs the chain pitch and this shaft's sprocket teeth")
    F = abs(T) / rp
    th = d.sprocket.chain_angle if d.sprocket.chain_angle is not None else default_angle
    out.chain_pull = F
    out.notes.append(
        f"chain pull {_fmt(F)} N = {_fmt(abs(T))} N·m / pitch radius {_fmt(rp * 1e3)} mm "
        f"(p {_fmt(d.chain_pitch * 1e3, 4)} mm, N {d.sprocket_teeth()}), along the chain line at "
        f"{_fmt(math.degrees(th), 4)}° from +z (forward) toward +y"
    )
    return F * math.sin(th), F * math.cos(th)


def _caliper(out: CaseLoads, d: Drivetrain, tau_disc: float, dp: str):
    disc = d.disc
    r = _need(disc.caliper_radius, f"{dp}.disc.caliper_radius", "the caliper reaction needs the pad radius")
    phi = disc.caliper_angle if disc.caliper_angle is not None else 0.0
    Ft = tau_disc / r  # tangential force along x̂ × p̂ gives the torque tau_disc
    out.caliper_force = abs(Ft)
    out.notes.append(
        f"caliper reaction {_fmt(abs(Ft))} N = {_fmt(abs(tau_disc))} N·m / pad radius "
        f"{_fmt(r * 1e3)} mm, tangential at the caliper ({_fmt(math.degrees(phi), 4)}° about +x from +y)"
    )
    return -Ft * math.sin(phi), Ft * math.cos(phi)


def _lateral_couple(out: CaseLoads, v: Vehicle, spec: CaseSpec, hubs: dict, outer: str, W: float, sgn: float) -> list:
    """The outer tyre's lateral force: axial force on the hub plus the moment rg·F about it.

    Returns (couple loads, {wheel: axial force on the shaft, N}).

    The moment is applied as two opposite vertical forces on the inboard half of the hub seat
    (the load form has no moment key); their arm is a quarter of the hub width.
    """
    _need(v.tyre_mu, "vehicle.tyre_mu", "cornering needs the tyre friction coefficient")
    ay = (spec.lateral_g if spec.lateral_g is not None else v.tyre_mu) * v.g
    F = min(v.mass * v.rear_weight_fraction * ay, v.tyre_mu * W)
    out.lateral_force = F
    xo, xi = hubs[outer], hubs[spec.inside]
    s = 1.0 if xi > xo else -1.0  # toward the lifted wheel
    Mz = sgn * s * v.wheel_radius * F  # (−rg ŷ) × (s F x̂) = s·rg·F ẑ
    w = v.hub_width
    xa, xb = xo + s * w / 8, xo + s * 3 * w / 8
    Fb = Mz / (xb - xa)
    out.notes.append(
        f"cornering: inside wheel ({spec.inside}) lifted; lateral tyre force {_fmt(F)} N = "
        f"min(m·wr·a_y, μ·W) with a_y {_fmt(ay, 4)} m/s²: axial {_fmt(s * F)} N and moment "
        f"rg·F = {_fmt(abs(Mz))} N·m about the {outer} hub (a couple of ±{_fmt(abs(Fb))} N "
        f"{_fmt(abs(xb - xa) * 1e3, 4)} mm apart on its inboard half)"
    )
    loads = [
        _load(f"wheel-{outer}-lateral-a", xa, w / 4, -Fb, 0.0, 0.0),
        _load(f"wheel-{outer}-lateral-b", xb, w / 4, Fb, 0.0, 0.0),
    ]
    return loads, {outer: s * F}


def _load(name: str, x: float, width: float, Fy: float, Fz: float, torque: float, axial: float = 0.0) -> Load:
    c = _clean
    return Load(name, c(x), c(width), Fy=c(Fy), Fz=c(Fz), Fx=c(axial), torque=c(torque))


def _clean(x: float) -> float:
    """12 significant digits, float noise below 1e-12 (m, N, N·m) to zero: a generated case then
    holds the same numbers as the same case written by hand (equal maxima stay equal)."""
    return 0.0 if abs(x) < 1e-12 else float(f"{x:.12g}")


def _jackshaft_case(spec: CaseSpec, v: Vehicle, d: Drivetrain, sel, vp: str, dp: str) -> CaseLoads:
    if spec.kind in ("braking", "cornering"):
        raise _Need(
            f"{vp}.cases.{spec.name}.kind",
            f"a jackshaft has no {spec.kind} case (the CVT freewheels when braking; no wheels)",
        )
    cvt = _need(d.cvt, f"{dp}.cvt", "missing: the CVT output hub {x, width, mass, carried}")
    spr = _need(d.sprocket, f"{dp}.sprocket", "missing: the driver sprocket hub {x, width, mass}")
    T = _drive(spec, d, sel, dp)
    g = v.g if v is not None else DEFAULT_G
    out = CaseLoads(spec.name, spec.kind, sel, T, 0.0, 0.0, 0.0, {}, {})
    Fy, Fz = -spr.mass * g, 0.0
    if v.load_path["chain_pull"] and T != 0:
        dy, dz = _chain_pull(out, d, T, math.pi, dp)  # the chain runs back to the axle
        Fy, Fz = Fy + dy, Fz + dz
    out.loads = [
        _load(cvt.name, cvt.x, cvt.width, -cvt.mass * g if cvt.carried else 0.0, 0.0, T),
        _load(spr.name, spr.x, spr.width, Fy, Fz, -T),
    ]
    out.description = _describe(out, spec, v, d, sel)
    return out


def _describe(c: CaseLoads, spec: CaseSpec, v: Vehicle, d: Drivetrain, sel) -> str:
    if spec.description:
        head = spec.description + " — generated: "
    else:
        head = f"{c.kind} (generated from the vehicle): "
    bits = []
    rt = _ratio_text(spec, d, sel)
    if c.drive_torque:
        how = "given" if spec.torque is not None else _torque_formula(d, sel)
        bits.append(f"{rt + ', ' if rt else ''}drive torque {_fmt(c.drive_torque)} N·m ({how})")
    if c.brake_torque:
        src = "given" if v.brake_torque is not None else "m·d·rg"
        bits.append(f"brake torque {_fmt(c.brake_torque)} N·m at the disc ({src})")
    if d.shaft == "rear-axle":
        if c.kind == "cornering":
            bits.append(
                f"inside ({spec.inside}) wheel lifted: the other wheel carries the whole axle load "
                f"{_fmt(c.axle_load)} N and torque"
            )
        else:
            tw = [w for w, t in c.wheel_torques.items() if t]
            if tw:
                bits.append("torque reacted by " + (" and ".join(f"wheel-{w}" for w in tw)))
            bits.append(
                f"rear-axle load {_fmt(c.axle_load)} N = m·g·wr + m·a·hcg/Lwb, a = {_fmt(c.acceleration, 4)} m/s²"
            )
        if v.mounted_weights == "as-paper":
            bits.append("wheel loads in the sense of the mounted weights (the paper's free body)")
    on = [k.replace("_", " ") for k, f in v.load_path.items() if f]
    bits.append(
        "load path: " + (", ".join(on) if on else "the paper's (no chain pull, tyre, caliper or lateral forces)")
    )
    return head + "; ".join(bits)


# ====================================================================== the entry point
def generate(v: Vehicle, d: Drivetrain, vp: str = "vehicle", dp: str = "drivetrain"):
    """Every case the sections ask for (their ``cases``, else :func:`default_specs`).

    Parameters
    ----------
    v, d : Vehicle, Drivetrain
        The typed sections (SI).
    vp, dp : str
        Key paths of the two sections, for the problems.

    Returns
    -------
    cases : dict
        {name: CaseLoads}, the loads (``CaseLoads.loads``, SI) and the numbers behind them.
    notes : list of str
        One line per derived number and the load path.
    problems : list of (str, str)
        (key path, message) for every input a requested case is missing; no cases then.
    """
    specs = v.cases or default_specs(d)
    out: dict = {}
    problems: list = []
    for spec in specs:
        try:
            out[spec.name] = derive_case(spec, v, d, vp, dp)
        except _Need as e:
            if (e.path, e.msg) not in problems:
                problems.append((e.path, e.msg))
    if problems:
        return {}, [], problems
    return out, _notes(v, d, out, vp), []


def cases(generated: dict) -> dict:
    """{name: Case} of :func:`generate`'s CaseLoads (the form every later stage reads)."""
    return {n: Case(n, tuple(c.loads), c.description) for n, c in generated.items()}


def _notes(v: Vehicle, d: Drivetrain, cases: dict, vp: str) -> list:
    n = []
    g = v.g
    if d.shaft == "rear-axle" and v.mass and v.rear_weight_fraction:
        n.append(
            f"{vp}: static rear-axle load m·g·wr = {_fmt(v.mass)}·{_fmt(g, 4)}·{_fmt(v.rear_weight_fraction, 4)} "
            f"= {_fmt(v.mass * g * v.rear_weight_fraction)} N"
        )
        if isinstance(v.acceleration, float) and v.cg_height is not None and v.wheelbase:
            src = f" ({v.acceleration_note})" if v.acceleration_note else ""
            n.append(
                f"{vp}: accelerating W_rA = m·g·wr + m·a·hcg/Lwb = {_fmt(v.rear_axle_load(v.acceleration))} N "
                f"(a = {_fmt(v.acceleration, 4)} m/s²{src})"
            )
        if v.brake_deceleration and v.cg_height is not None and v.wheelbase:
            n.append(
                f"{vp}: braking W_rB = m·g·wr − m·d·hcg/Lwb = {_fmt(v.rear_axle_load(-v.brake_deceleration))} N "
                f"(d = {_fmt(v.brake_deceleration, 4)} m/s²; "
                f"per wheel {_fmt(v.rear_axle_load(-v.brake_deceleration) / 2)} N)"
            )
            mdr = v.mass * v.brake_deceleration * v.wheel_radius
            if v.brake_torque is not None:
                n.append(f"{vp}: brake torque {_fmt(v.brake_torque)} N·m given (m·d·rg = {_fmt(mdr)} N·m)")
    if (
        d.type == "cvt"
        and v.mass
        and v.tyre_mu
        and d.engine.max_torque
        and d.sprocket_ratio
        and v.rear_weight_fraction
        and v.wheel_radius
    ):
        n.append(
            f"drivetrain: start-up CVT ratio needed m·g·wr·rg·μ/(Te·Pr·Sr) = {_fmt(startup_cvt_ratio(v, d), 4)} "
            f"(friction torque {_fmt(v.mass * g * v.rear_weight_fraction * v.wheel_radius * v.tyre_mu)} N·m; "
            f"the CVT gives {_fmt(d.cvt_max, 4) if d.cvt_max else '?'})"
        )
    on = [k.replace("_", " ") for k, f in v.load_path.items() if f]
    wts = ""
    if d.shaft == "rear-axle":
        wts = (
            "; mounted weights as the paper's free body (in the sense of the wheel loads)"
            if v.mounted_weights == "as-paper"
            else "; mounted weights physical (down, wheel loads up)"
        )
    n.append(
        "load path: "
        + (
            ", ".join(on) + " included"
            if on
            else "the paper's hand calculation (no chain pull, tyre forces, caliper reaction or lateral tyre force)"
        )
        + wts
    )
    ws = d.max_shaft_speed()
    if ws:
        n.append(
            f"drivetrain: highest shaft speed {_fmt(ws * 30 / math.pi, 4)} rpm "
            "(engine maximum through the smallest ratio)"
        )
    for c in cases.values():
        n += [f"case {c.name}: {t}" for t in c.notes]
        if c.kind in ("acceleration", "cornering") and c.tyre_forces and v.tyre_mu:
            grip = v.tyre_mu * c.axle_load
            F = sum(abs(f) for f in c.tyre_forces.values())
            if F > grip:
                n.append(
                    f"case {c.name}: tractive force {_fmt(F)} N exceeds the grip μ·W = {_fmt(grip)} N: "
                    f"the tyres would spin; the torque is kept as the engine delivers it (conservative)"
                )
    return n
