"""The typed vehicle and drivetrain sections of a load-case file (SI units), docs/VEHICLE.md.

Plain data with the derived quantities a designer writes by hand (axle load, overall ratio,
pitch radius); the loads they generate are :mod:`shaftfem.loads.vehicle`'s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

TYPES = ("manual", "cvt")
ROLES = ("rear-axle", "jackshaft")
KINDS = ("acceleration", "top-speed", "braking", "cornering")
TORQUE_WHEELS = ("far", "near", "left", "right", "split")
AXLE_LOADS = ("accelerating", "braking", "static")
WEIGHTS = ("physical", "as-paper")
LOAD_PATH = ("chain_pull", "tyre_forces", "caliper", "lateral")

# the paper's rolling resistance a_r = Cr·g = a0 + a2·v² (eqs. 18-20, b = 20 psi; v in km/h):
# shaftfem.loads.acceleration derives the numbers
ROLLING_A0 = 0.562  # m/s²
ROLLING_A2 = 6.75e-6  # m/s² per (km/h)²
DEFAULT_G = 9.80665  # m/s², standard gravity (the paper uses 9.8: say so in the file)
DEFAULT_HUB_WIDTH = 0.040  # m
DEFAULT_SEAT_WIDTH = 0.030  # m (the load-case default seat width)


def _given(value: float | None, key: str) -> float:
    """``value``, which the reader requires for the loads that use it (ValueError names ``key``)."""
    if value is None:
        raise ValueError(f"{key} is required for this load")
    return value


@dataclass(frozen=True)
class CaseSpec:
    """One case to generate. Ratios are the gearbox gear (1-based) or the CVT ratio."""

    name: str
    kind: str
    gear: int | None = None
    ratio: float | None = None
    torque: float | None = None  # N·m at this shaft, overrides the engine torque
    axle_load: str = "static"
    acceleration: float | str | None = None  # m/s², or "model"
    torque_wheel: str = "far"
    inside: str = "left"  # cornering: the lifted wheel
    lateral_g: float | None = None  # cornering: lateral acceleration / g (default μ)
    description: str = ""


@dataclass(frozen=True)
class Vehicle:
    """The kart, SI units. ``acceleration`` is the design acceleration for W_rA (m/s²)."""

    mass: float | None = None
    g: float = DEFAULT_G
    rear_weight_fraction: float | None = None
    wheel_radius: float | None = None
    wheelbase: float | None = None
    cg_height: float | None = None
    tyre_mu: float | None = None
    slip_ratio: float = 1.0
    top_speed: float | None = None
    acceleration: float | str | None = None  # m/s² or "model"
    acceleration_note: str = ""
    brake_deceleration: float | None = None  # m/s²
    brake_torque: float | None = None  # N·m (None: m·d·rg)
    hubs: dict | None = None  # {"left": x, "right": x}
    hub_width: float = DEFAULT_HUB_WIDTH
    wheel_mass: float = 0.0
    mounted_weights: str = "physical"
    load_path: dict = field(default_factory=lambda: dict.fromkeys(LOAD_PATH, False))
    cases: tuple = ()
    rolling_a0: float = ROLLING_A0
    rolling_a2: float = ROLLING_A2

    def rear_axle_load(self, a: float) -> float:
        """Dynamic rear-axle load (both wheels), N: m·g·wr + m·a·hcg/Lwb."""
        m = _given(self.mass, "vehicle.mass")
        wr = _given(self.rear_weight_fraction, "vehicle.rear_weight_fraction")
        hcg, lwb = _given(self.cg_height, "vehicle.cg_height"), _given(self.wheelbase, "vehicle.wheelbase")
        return m * self.g * wr + m * a * hcg / lwb

    @property
    def braking_torque(self) -> float:
        """Tb, N·m: given, or m·d·rg (all braking on the rear axle)."""
        if self.brake_torque is not None:
            return self.brake_torque
        return (
            _given(self.mass, "vehicle.mass")
            * _given(self.brake_deceleration, "vehicle.brake_deceleration")
            * _given(self.wheel_radius, "vehicle.wheel_radius")
        )


@dataclass(frozen=True)
class Engine:
    max_torque: float | None = None  # N·m
    max_torque_speed: float | None = None  # rad/s
    max_power: float | None = None  # W
    max_power_speed: float | None = None  # rad/s
    max_speed: float | None = None  # rad/s
    idle_speed: float | None = None  # rad/s
    power_curve: tuple | None = None  # ((rad/s, W), ...)
    name: str = ""


@dataclass(frozen=True)
class Component:
    """A hub on the shaft: sprocket, brake disc or CVT output (x, width m; mass kg)."""

    name: str
    x: float
    width: float
    mass: float = 0.0
    chain_angle: float | None = None  # rad, sprocket: chain line toward the other sprocket
    caliper_radius: float | None = None  # m, disc
    caliper_angle: float | None = None  # rad about +x from +y, disc
    carried: bool = True  # cvt: does the jackshaft carry its weight


@dataclass(frozen=True)
class Drivetrain:
    type: str = "manual"
    shaft: str = "rear-axle"
    engine: Engine = Engine()
    primary_reduction: float = 1.0
    gears: tuple = ()
    cvt_max: float | None = None
    cvt_min: float | None = None
    sprocket_ratio_given: float | None = None
    chain_pitch: float | None = None  # m
    driver_teeth: int | None = None
    driven_teeth: int | None = None
    efficiency: float = 1.0
    sprocket: Component | None = None
    disc: Component | None = None
    cvt: Component | None = None
    bike_gear_accelerations: tuple | None = None  # m/s², the bike's per-gear maxima
    bike_sprocket_ratio: float | None = None
    bike_wheel_radius: float | None = None  # m
    gear_accelerations: tuple | None = None  # m/s², the kart's per-gear maxima (a0i)
    shift_time: float = 1.0  # s
    bearing_type: str | None = None
    bearing_slope_limit: float | None = None  # rad
    critical_speed_margin: float = 2.0

    @property
    def sprocket_ratio(self) -> float | None:
        """Final drive Sr: given, or driven/driver teeth."""
        if self.sprocket_ratio_given is not None:
            return self.sprocket_ratio_given
        if self.driver_teeth and self.driven_teeth:
            return self.driven_teeth / self.driver_teeth
        return None

    def ratios(self) -> tuple:
        """The selectable ratios, low to high speed: the gears, or (Cmax, Cmin)."""
        if self.type == "manual":
            return tuple(self.gears)
        return tuple(r for r in (self.cvt_max, self.cvt_min) if r is not None)

    def to_shaft(self, sel: float) -> float:
        """Overall ratio engine -> this shaft for a gear or CVT ratio ``sel``."""
        r = self.primary_reduction * sel
        return r * _given(self.sprocket_ratio, "drivetrain.sprocket_ratio") if self.shaft == "rear-axle" else r

    def drive_torque(self, sel: float) -> float:
        """Engine maximum torque at this shaft, N·m: Te·Pr·sel(·Sr)·η."""
        return _given(self.engine.max_torque, "drivetrain.engine.max_torque") * self.to_shaft(sel) * self.efficiency

    def sprocket_teeth(self) -> int | None:
        """Teeth of the sprocket on this shaft (driven on the axle, driver on a jackshaft)."""
        return self.driven_teeth if self.shaft == "rear-axle" else self.driver_teeth

    def pitch_radius(self) -> float | None:
        """Pitch radius of this shaft's sprocket, m: p / (2 sin(180°/N))."""
        N = self.sprocket_teeth()
        if not N or not self.chain_pitch:
            return None
        return pitch_diameter(self.chain_pitch, N) / 2

    def max_shaft_speed(self) -> float | None:
        """Highest speed of this shaft, rad/s: engine maximum speed through the smallest ratio."""
        w = self.engine.max_speed or self.engine.max_power_speed
        rs = self.ratios()
        if not w or not rs or (self.shaft == "rear-axle" and not self.sprocket_ratio):
            return None
        return w / self.to_shaft(min(rs))


def pitch_diameter(pitch: float, teeth: int) -> float:
    """Chain sprocket pitch diameter p / sin(180°/N) (same unit as ``pitch``)."""
    return pitch / math.sin(math.pi / teeth)


def mounted_masses(v: Vehicle | None, d: Drivetrain) -> list:
    """[(name, x m, mass kg)] on the shaft: sprocket, disc, carried CVT, wheels (if given)."""
    out = []
    for c in (d.sprocket, d.disc, d.cvt):
        if c is not None and c.mass > 0 and c.carried:
            out.append((c.name, c.x, c.mass))
    if d.shaft == "rear-axle" and v is not None and v.hubs and v.wheel_mass > 0:
        out += [(f"wheel-{w}", x, v.wheel_mass) for w, x in v.hubs.items()]
    return out
