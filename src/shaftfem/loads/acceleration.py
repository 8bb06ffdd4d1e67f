"""The paper's acceleration model (Kumar, Mathur, Natu 2020, §2.2.6 (i) and §2.3.8). Pure functions, SI.

Rolling resistance (paper eqs. 18-20): Cr = 0.05 + (1/b)[0.01 + 0.0095(0.01·v)²] with the tyre
pressure b = 20 psi = 1.379 bar gives ar = Cr·g = 0.562 + 6.75e-6·v². The coefficient 6.75e-6 is
per (km/h)²: 0.0095·1e-4·9.8/1.379 = 6.75e-6 with v in km/h, as in the Cr formula it comes from
(the paper's text says m/s, but its own per-gear times t2..t5 = 2.2, 2.83, 3.72, 3.73 s are
reproduced only with km/h: 2.20, 2.80, 3.73, 3.71 s here, against 2.19, 2.76, 3.63, 3.53 s with m/s).

Manual gearbox (bike-scaled): the bike's per-gear maximum accelerations A_i (paper Table 3)
become the kart's a0_i = A_i·(Srb/rw)·rg/(Sr·S) (eqs. 16-17: the gearbox-output angular
acceleration α_i = A_i·Srb/rw scaled to the kart wheel through Sr and the slip ratio S). In gear i
dv/dt = a0_i − ar(v) until the gear's top speed v_i = v_top·G_last/G_i; a gear change coasts for
the shift time with dv/dt = −ar(v). Both have closed forms (tanh / tan).

CVT (eqs. 42-52): m·dv/dt = P(ωe)/v − m·ar(v) with v = ωe·rg/(C·Pr·Sr·S).
  Part A: C = Cmax, the engine runs up from ωex to ωey (peak power);
  Part B: ωe = ωey, P = P(ωey) constant, C falls Cmax -> Cmin;
  Part C: C = Cmin, the engine runs up to ωez (only if the target speed is not reached in B).
The paper's 7.71 s is ta + tb, the end of Part B (its 25.5 m/s lies past 90 km/h).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from shaftfem.model.vehicle import ROLLING_A0, ROLLING_A2


@dataclass(frozen=True)
class RollingResistance:
    """ar(v) = a0 + a2·(v in km/h)², m/s² (paper eq. 20)."""

    a0: float = ROLLING_A0
    a2: float = ROLLING_A2  # m/s² per (km/h)²

    @property
    def c(self) -> float:
        """The quadratic coefficient per (m/s)²."""
        return self.a2 * 3.6**2

    def __call__(self, v):
        return self.a0 + self.c * np.asarray(v) ** 2


@dataclass
class Phase:
    name: str
    kind: str  # gear | shift | cvt-A | cvt-B | cvt-C
    t: np.ndarray  # s, from the run's start
    v: np.ndarray  # m/s
    ratio: float | None = None  # gear ratio or CVT ratio at the start
    ratio_end: float | None = None

    @property
    def t0(self) -> float:
        return float(self.t[0])

    @property
    def t1(self) -> float:
        return float(self.t[-1])

    @property
    def duration(self) -> float:
        return self.t1 - self.t0

    @property
    def mean_acceleration(self) -> float:
        return (float(self.v[-1] - self.v[0]) / self.duration) if self.duration > 0 else 0.0

    @property
    def distance(self) -> float:
        return float(np.trapezoid(self.v, self.t))


@dataclass
class Run:
    """A 0-to-top-speed run: its phases in order (time and speed samples)."""

    phases: list
    target_speed: float | None = None
    info: dict = field(default_factory=dict)

    @property
    def t(self) -> np.ndarray:
        return np.concatenate([p.t for p in self.phases])

    @property
    def v(self) -> np.ndarray:
        return np.concatenate([p.v for p in self.phases])

    @property
    def total_time(self) -> float:
        return self.phases[-1].t1

    @property
    def top_speed(self) -> float:
        return float(self.phases[-1].v[-1])

    @property
    def distance(self) -> float:
        return sum(p.distance for p in self.phases)

    def time_to(self, speed: float) -> float:
        """First time the run reaches ``speed`` (m/s); inf if it never does."""
        for p in self.phases:
            if p.v.max() >= speed:
                i = int(np.argmax(p.v >= speed))
                if i == 0:
                    return float(p.t[0])
                return float(np.interp(speed, p.v[i - 1 : i + 1], p.t[i - 1 : i + 1]))
        return math.inf

    def phase(self, name: str) -> Phase:
        return next(p for p in self.phases if p.name == name)


# ============================================================ manual gearbox
def kart_gear_accelerations(
    bike_A,
    bike_sprocket_ratio: float,
    bike_wheel_radius: float,
    kart_sprocket_ratio: float,
    wheel_radius: float,
    slip: float = 1.0,
) -> tuple:
    """Kart per-gear maximum accelerations a0_i = A_i·(Srb/rw)·rg/(Sr·S), m/s² (paper eqs. 16-17)."""
    k = bike_sprocket_ratio / bike_wheel_radius * wheel_radius / (kart_sprocket_ratio * slip)
    return tuple(a * k for a in bike_A)


def bike_gear_accelerations(
    gears, top_speed: float, test_speed: float, test_time: float, shift_time: float = 0.5
) -> tuple:
    """The bike's per-gear maxima A_i = k·G_i from its 0-to-test_speed time (paper eqs. 10-15).

    The bike's gear speeds are V_i = top_speed·G_last/G_i; it runs gear 1, 2, ... up to test_speed
    with a shift of ``shift_time`` between gears: Σ (V_i − V_{i−1})/A_i = test_time − shifts·ts.
    As printed (60 km/h in 5.2 s, ts = 0.5 s, two shifts) this gives A1 = 5.20 m/s², not the 5.88
    of the paper's Table 3 (which needs 3.71 s in gear, not 4.2 s): use Table 3's values to
    reproduce the paper.
    """
    G = list(gears)
    V = [top_speed * G[-1] / g for g in G]
    s, v0, shifts = 0.0, 0.0, 0
    for g, vi in zip(G, V):
        vend = min(vi, test_speed)
        s += (vend - v0) / g
        v0 = vend
        if vend >= test_speed:
            break
        shifts += 1
    k = s / (test_time - shifts * shift_time)
    return tuple(k * g for g in G)


def gear_end_speeds(gears, top_speed: float) -> tuple:
    """Top speed of each gear, m/s: v_i = top_speed·G_last/G_i (the kart reaches ``top_speed`` in top gear)."""
    return tuple(top_speed * gears[-1] / g for g in gears)


def _gear_phase(name, a0, v0, v1, t0, rr: RollingResistance, ratio, n=200) -> Phase:
    A, c = a0 - rr.a0, rr.c
    if A <= 0 or (c > 0 and v1 >= math.sqrt(A / c)):
        raise ValueError(
            f"{name}: the acceleration {a0:.3g} m/s² cannot overcome the rolling resistance up to {v1 * 3.6:.4g} km/h"
        )
    v = np.linspace(v0, v1, n)
    if c == 0:
        t = (v - v0) / A
    else:
        q, w = math.sqrt(c / A), math.sqrt(A * c)
        t = (np.arctanh(v * q) - math.atanh(v0 * q)) / w
    return Phase(name, "gear", t0 + t, v, ratio, ratio)


def _shift_phase(name, v0, duration, t0, rr: RollingResistance, n=50) -> Phase:
    t = np.linspace(0.0, duration, n)
    a0, c = rr.a0, rr.c
    if c == 0:
        v = np.maximum(v0 - a0 * t, 0.0)
    else:
        q, w = math.sqrt(c / a0), math.sqrt(a0 * c)
        v = np.maximum(np.tan(np.arctan(v0 * q) - w * t) / q, 0.0)
    return Phase(name, "shift", t0 + t, v)


def manual_run(
    gear_accelerations,
    end_speeds,
    shift_time: float = 1.0,
    rolling: RollingResistance = RollingResistance(),
    gears=None,
) -> Run:
    """Gear by gear from rest: dv/dt = a0_i − ar(v) to v_i, then coast ``shift_time`` (paper eqs. 21-28)."""
    phases, v, t = [], 0.0, 0.0
    n = len(gear_accelerations)
    for i, (a0, vi) in enumerate(zip(gear_accelerations, end_speeds)):
        g = gears[i] if gears is not None else None
        ph = _gear_phase(f"gear {i + 1}", a0, v, vi, t, rolling, g)
        phases.append(ph)
        v, t = vi, ph.t1
        if i < n - 1 and shift_time > 0:
            sh = _shift_phase(f"shift {i + 1}-{i + 2}", v, shift_time, t, rolling)
            phases.append(sh)
            v, t = float(sh.v[-1]), sh.t1
    return Run(phases, float(end_speeds[-1]))


# ============================================================ CVT
def power_curve(engine) -> callable:
    """P(ωe) in W from an Engine: its table, or the printed points with flat torque below the torque peak.

    Without a table: P = Te·ω up to the peak-torque speed, linear from there to the peak power,
    held at the peak power up to the maximum speed (an assumption where the paper's Figure 21
    was lost; the paper uses only P(6500 rpm) in Part B, where the time is spent).
    """
    if engine.power_curve:
        w = np.array([p[0] for p in engine.power_curve])
        P = np.array([p[1] for p in engine.power_curve])
        return lambda om: float(np.interp(om, w, P))
    Te, wt, Pm, wp = engine.max_torque, engine.max_torque_speed, engine.max_power, engine.max_power_speed
    if None in (Te, wt, Pm, wp):
        raise ValueError(
            "the CVT model needs the engine's power_curve, or max_torque, max_torque_speed, "
            "max_power and max_power_speed"
        )
    pts_w = [0.0, wt, wp]
    pts_P = [0.0, Te * wt, Pm]
    return lambda om: float(np.interp(om, pts_w, pts_P))


def _cvt_phase(name, kind, v0, v1, t0, accel, ratio, ratio_end, n=200) -> Phase:
    """Integrate dt = dv / a(v) from v0 to v1 on n samples."""
    from scipy.integrate import quad  # here: 0.2 s of imports that a check without a CVT run skips

    v = np.linspace(v0, v1, n)
    a_v = [accel(s) for s in v]
    if not all(a > 0 and math.isfinite(a) for a in a_v):
        # the speed is not reached (1/a would not be integrable): before quad, which only warns
        vs = next(s for s, a in zip(v, a_v) if not (a > 0 and math.isfinite(a)))
        raise ValueError(f"{name}: the engine power cannot overcome the rolling resistance at {vs * 3.6:.4g} km/h")
    dt = [quad(lambda s: 1.0 / accel(s), a, b)[0] for a, b in zip(v[:-1], v[1:])]
    if any(x <= 0 or not math.isfinite(x) for x in dt):
        raise ValueError(f"{name}: the engine power cannot overcome the rolling resistance")
    return Phase(name, kind, t0 + np.concatenate([[0.0], np.cumsum(dt)]), v, ratio, ratio_end)


def cvt_run(
    mass: float,
    wheel_radius: float,
    engine,
    cvt_max: float,
    cvt_min: float,
    sprocket_ratio: float,
    primary: float = 1.0,
    slip: float = 1.0,
    rolling: RollingResistance = RollingResistance(),
    target_speed: float | None = None,
) -> Run:
    """Parts A, B (and C when needed) of the paper's CVT model, from rest at the engine's idle speed."""
    P = power_curve(engine)
    we, wy = engine.idle_speed, engine.max_power_speed
    if we is None or wy is None:
        raise ValueError("the CVT model needs the engine's idle_speed and max_power_speed")
    k = lambda C: wheel_radius / (C * primary * sprocket_ratio * slip)  # noqa: E731  v = ωe·k(C)
    vA0, vA1 = we * k(cvt_max), wy * k(cvt_max)
    vB1 = wy * k(cvt_min)
    acc_A = lambda v: P(v / k(cvt_max)) / (mass * v) - rolling(v)  # noqa: E731
    Py = P(wy)
    acc_B = lambda v: Py / (mass * v) - rolling(v)  # noqa: E731
    A = _cvt_phase("cvt-A", "cvt-A", vA0, vA1, 0.0, acc_A, cvt_max, cvt_max)
    B = _cvt_phase("cvt-B", "cvt-B", vA1, vB1, A.t1, acc_B, cvt_max, cvt_min)
    phases = [A, B]
    if target_speed is not None and target_speed > vB1:
        wz = engine.max_speed or wy
        vC1 = min(target_speed, wz * k(cvt_min))
        if vC1 > vB1:
            acc_C = lambda v: P(v / k(cvt_min)) / (mass * v) - rolling(v)  # noqa: E731
            phases.append(_cvt_phase("cvt-C", "cvt-C", vB1, vC1, B.t1, acc_C, cvt_min, cvt_min))
    return Run(phases, target_speed, {"P_peak_W": Py, "v_end_B": vB1})


def cvt_ratio_at(run: Run, t: float) -> float:
    """CVT ratio at time t of a cvt_run (Part B: C = ωey·k/v)."""
    B = run.phase("cvt-B")
    if t <= B.t0:
        return B.ratio
    if t >= B.t1:
        return B.ratio_end
    v = float(np.interp(t, B.t, B.v))
    return B.ratio * B.v[0] / v


# ============================================================ from the load-case sections
def run_for(v, d) -> Run:
    """The paper's model for a vehicle.Vehicle and vehicle.Drivetrain (SI dataclasses).

    Raises ValueError naming the first input the model needs and the sections do not give.
    """
    _require(v, d)
    rr = RollingResistance(v.rolling_a0, v.rolling_a2)
    if d.type == "cvt":
        return cvt_run(
            v.mass,
            v.wheel_radius,
            d.engine,
            d.cvt_max,
            d.cvt_min,
            d.sprocket_ratio,
            d.primary_reduction,
            v.slip_ratio,
            rr,
            v.top_speed,
        )
    a0 = d.gear_accelerations
    if a0 is None:
        if d.bike_gear_accelerations is None:
            raise ValueError(
                "the manual model needs drivetrain.gear_accelerations (the kart's) or "
                "drivetrain.bike {gear_accelerations, sprocket_ratio, wheel_radius}"
            )
        a0 = kart_gear_accelerations(
            d.bike_gear_accelerations,
            d.bike_sprocket_ratio,
            d.bike_wheel_radius,
            d.sprocket_ratio,
            v.wheel_radius,
            v.slip_ratio,
        )
    top = v.top_speed
    if top is None:
        w = d.engine.max_speed
        top = w * v.wheel_radius / (d.to_shaft(d.gears[-1]) * v.slip_ratio)
    return manual_run(a0, gear_end_speeds(d.gears, top), d.shift_time, rr, d.gears)


def _require(v, d) -> None:
    need = {"vehicle.mass": v.mass, "vehicle.wheel_radius": v.wheel_radius}
    if d.type == "cvt":
        need.update(
            {
                "drivetrain.cvt_ratio.max": d.cvt_max,
                "drivetrain.cvt_ratio.min": d.cvt_min,
                "drivetrain.sprocket_ratio": d.sprocket_ratio,
            }
        )
    else:
        need.update({"drivetrain.gears": d.gears or None, "drivetrain.sprocket_ratio": d.sprocket_ratio})
        if v.top_speed is None:
            need["vehicle.top_speed (or drivetrain.engine.max_speed)"] = d.engine.max_speed
    missing = [k for k, val in need.items() if val is None]
    if missing:
        raise ValueError(f"the acceleration model needs {', '.join(missing)}")


def model_acceleration(v, d, sel, gear: int | None = None) -> float:
    """The model's acceleration (m/s²) in a gear or at a CVT ratio; 0 at top speed (sel None).

    Manual: the mean acceleration over that gear (the paper's 3.867 m/s² is gear 1's, from its
    Table 3 time). CVT: at Cmax the mean over Part A, below it the instantaneous P/(m·v) − ar at
    the speed where the CVT holds that ratio.
    """
    if sel is None:
        return 0.0
    run = run_for(v, d)
    if d.type == "manual":
        i = gear if gear is not None else d.gears.index(sel) + 1
        return run.phase(f"gear {i}").mean_acceleration
    if sel >= d.cvt_max:
        return run.phase("cvt-A").mean_acceleration
    wy = d.engine.max_power_speed
    vv = wy * v.wheel_radius / (sel * d.primary_reduction * d.sprocket_ratio * v.slip_ratio)
    P = power_curve(d.engine)(wy)
    rr = RollingResistance(v.rolling_a0, v.rolling_a2)
    return float(P / (v.mass * vv) - rr(vv))


@dataclass
class DutyCycle:
    """One racing load cycle: the run to top speed, then a stop (SI: s, m, revolutions)."""

    accel_time: float
    brake_time: float
    top_speed: float
    distance: float
    shaft_revolutions: float

    @property
    def period(self) -> float:
        return self.accel_time + self.brake_time

    @property
    def revolutions_per_hour(self) -> float:
        return self.shaft_revolutions * 3600 / self.period


def duty_cycle(v, d, run: Run | None = None) -> DutyCycle:
    """Run 0 -> top speed (the model), brake to rest at the vehicle's deceleration.

    Shaft revolutions: the rear wheels turn S·(distance)/(2π·rg) while driving (slip ratio S,
    paper Table 1) and distance/(2π·rg) while braking; a jackshaft turns Sr times the axle.
    """
    run = run or run_for(v, d)
    vt = run.top_speed
    dec = v.brake_deceleration
    tb = vt / dec if dec else 0.0
    xb = vt**2 / (2 * dec) if dec else 0.0
    circ = 2 * math.pi * v.wheel_radius
    revs = (v.slip_ratio * run.distance + xb) / circ
    if d.shaft == "jackshaft":
        revs *= d.sprocket_ratio
    return DutyCycle(run.total_time, tb, vt, run.distance + xb, revs)


def racing_hours(life_cycles, duty: DutyCycle, basis: str = "load-cycles") -> float:
    """Fatigue life in hours of racing: ``life_cycles`` load cycles (one per duty cycle) or revolutions."""
    if life_cycles in (None, "infinite") or (isinstance(life_cycles, float) and math.isinf(life_cycles)):
        return math.inf
    if basis == "revolutions":
        return float(life_cycles) / duty.revolutions_per_hour
    return float(life_cycles) * duty.period / 3600


@dataclass(frozen=True)
class RacingLife:
    """A fatigue life in hours of racing, and the duty cycle behind it (s, revolutions)."""

    hours: float
    basis: str  # "revolutions" (rotating bending) or "load-cycles"
    cycle_period_s: float
    accel_time_s: float
    brake_time_s: float
    shaft_revolutions_per_cycle: float
    revolutions_per_hour: float


def life_hours(life_cycles, vehicle, drivetrain, rotating: bool = True) -> RacingLife | None:
    """The life in hours of racing, from the typed vehicle and drivetrain sections.

    rotating True: the fatigue cycle is one shaft revolution (bending reversed each turn);
    False: one load cycle per racing duty cycle (the paper's torque cycle). None if the
    sections cannot run the acceleration model (a speed, ratio or engine figure missing).
    """
    try:
        duty = duty_cycle(vehicle, drivetrain)
    except ValueError:  # the sections lack an input the model needs (named by run_for)
        return None
    basis = "revolutions" if rotating else "load-cycles"
    return RacingLife(
        racing_hours(life_cycles, duty, basis),
        basis,
        duty.period,
        duty.accel_time,
        duty.brake_time,
        duty.shaft_revolutions,
        duty.revolutions_per_hour,
    )
