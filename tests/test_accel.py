"""The paper's acceleration model (shaftfem.loads.acceleration) and the duty cycle for fatigue hours.

Sources: DIGEST "Acceleration model" (0-90 km/h 18.66 s manual, 7.71 s CVT) and the paper's
Table 3 / §2.3.8 (printed per-gear values, Part B end speed 25.5 m/s). Tolerance 2 % on the run
times (the issue's requirement: the paper integrated in Simulink from a lost power curve, and its
first-gear time 2.18 s is not what its own equations give, see test_first_gear_time), 0.5 % on the
kart's per-gear accelerations (Table 3 prints 3 significant digits). Closed forms are checked
against a numerical integration derived here (solve_ivp, rtol 1e-10).
"""

import math

import numpy as np
import pytest
import yaml
from conftest import LOADCASES
from helpers import generate, vehicle_sections
from scipy.integrate import solve_ivp

from shaftfem.loads import acceleration as A


def sections(stem):
    d = yaml.safe_load((LOADCASES / f"{stem}_vehicle.yaml").read_text())
    v, dt, problems = vehicle_sections(d["vehicle"], d["drivetrain"], LOADCASES)
    assert problems == []
    return v, dt, d


def test_rolling_resistance_from_the_cr_formula():
    # paper eqs. 18-20: Cr = 0.05 + (1/b)[0.01 + 0.0095(0.01 v)²], b = 20 psi in bar, ar = Cr·g
    b = 20 * 0.0689476  # bar
    g = 9.8
    a0 = (0.05 + 0.01 / b) * g
    a2 = 0.0095 * 0.01**2 / b * g  # per (km/h)²: v in the Cr formula is in km/h
    rr = A.RollingResistance()
    assert rr.a0 == pytest.approx(a0, abs=1e-3)  # 0.5611: the paper prints 0.562 (its rounding)
    assert rr.a2 == pytest.approx(a2, rel=1e-3)  # and 6.75e-6
    assert rr(90 / 3.6) == pytest.approx(0.562 + 6.75e-6 * 90**2, rel=1e-12)


def test_kart_gear_accelerations_from_the_bike():
    v, d, _ = sections("manual_rear_axle")
    a0 = A.kart_gear_accelerations(
        d.bike_gear_accelerations,
        d.bike_sprocket_ratio,
        d.bike_wheel_radius,
        d.sprocket_ratio,
        v.wheel_radius,
        v.slip_ratio,
    )
    # paper Table 3, a01..a05
    assert a0 == pytest.approx([4.83, 3.06, 2.31, 1.87, 1.63], rel=5e-3)
    # kart gear speeds v_i = 90 km/h·G5/G_i: Table 3 prints 30.35, 48, 63.5, 78.45, 90 km/h
    vs = np.array(A.gear_end_speeds(d.gears, v.top_speed)) * 3.6
    assert vs == pytest.approx([30.35, 48, 63.5, 78.45, 90], rel=5e-3)


def test_manual_0_90_time():
    v, d, _ = sections("manual_rear_axle")
    run = A.run_for(v, d)
    # DIGEST: 0-90 km/h in 18.66 s with 1 s gear changes; within 2 %
    assert run.total_time == pytest.approx(18.66, rel=0.02)
    assert run.top_speed == pytest.approx(25.0, rel=1e-9)
    # paper Table 3 gear times t2..t5 = 2.2, 2.83, 3.72, 3.73 s: within 2 %
    t = [run.phase(f"gear {i}").duration for i in range(2, 6)]
    assert t == pytest.approx([2.2, 2.83, 3.72, 3.73], rel=0.02)
    assert sum(p.duration for p in run.phases if p.kind == "shift") == pytest.approx(4.0)


def test_first_gear_time():
    """Paper eq. 21 from rest to 30.35 km/h: t1 = ∫dv/(a01 − ar) ≈ 1.98 s; Table 3 prints 2.18 s.

    Derived: with ar ≈ a0 (the v² term adds < 0.2 % below 31 km/h), t1 ≈ v1/(a01 − 0.562).
    The paper's 3.867 m/s² (30.35 km/h / 2.18 s) is an input of the W_rA case, not this model's.
    """
    v, d, _ = sections("manual_rear_axle")
    run = A.run_for(v, d)
    g1 = run.phase("gear 1")
    a01 = A.kart_gear_accelerations(
        d.bike_gear_accelerations,
        d.bike_sprocket_ratio,
        d.bike_wheel_radius,
        d.sprocket_ratio,
        v.wheel_radius,
        v.slip_ratio,
    )[0]
    assert g1.duration == pytest.approx(g1.v[-1] / (a01 - 0.562), rel=2e-3)


def test_gear_and_shift_closed_forms_against_integration():
    rr = A.RollingResistance()
    ph = A._gear_phase("g", 3.06, 8.0, 13.3, 0.0, rr, None)
    sol = solve_ivp(lambda t, y: [3.06 - rr(y[0])], (0, ph.t1), [8.0], rtol=1e-10, atol=1e-12)
    assert sol.y[0, -1] == pytest.approx(13.3, rel=1e-7)
    sh = A._shift_phase("s", 20.0, 1.0, 0.0, rr)
    sol = solve_ivp(lambda t, y: [-rr(y[0])], (0, 1.0), [20.0], rtol=1e-10, atol=1e-12)
    assert sh.v[-1] == pytest.approx(sol.y[0, -1], rel=1e-8)


def test_cvt_0_90_time():
    v, d, _ = sections("cvt_rear_axle")
    run = A.run_for(v, d)
    part_a, B = run.phase("cvt-A"), run.phase("cvt-B")
    # Part A: the engine runs up to 6500 rpm at the largest ratio, 3.9, and Part B starts where it
    # ends (derived: 680.68·0.1397/(3.9·3.133·1.25) = 6.226 m/s). The paper reads its end, ta, off
    # its Simulink plot as 0.66 s; this model gives 0.68 s (not asserted: its power curve between
    # the paper's points is linear, and ta only enters through the total below)
    va = 6500 * math.pi / 30 * 0.1397 / (3.9 * 3.133 * 1.25)
    assert part_a.v[-1] == pytest.approx(va, rel=1e-9)
    assert (part_a.t1, part_a.v[-1]) == (B.t0, B.v[0])
    # DIGEST: 7.71 s = ta + tb (the paper's 0-90 km/h: the end of Part B, engine at 6500 rpm while
    # the ratio falls 3.9 -> 0.95); within 2 %
    assert B.t1 == pytest.approx(7.71, rel=0.02)
    # the paper: Part B ends at 25.5 m/s (= ωey·rg/(Cmin·Sr2·S), derived: 680.68·0.1397/(0.95·3.133·1.25))
    vb = 6500 * math.pi / 30 * 0.1397 / (0.95 * 3.133 * 1.25)
    assert B.v[-1] == pytest.approx(vb, rel=1e-9)
    assert vb == pytest.approx(25.5, rel=5e-3)
    # Part B alone: the paper's tb = 7.05 s, within 2 %
    assert B.duration == pytest.approx(7.05, rel=0.02)
    # the ratio sweeps 3.9 -> 0.95 during Part B
    assert A.cvt_ratio_at(run, B.t0) == pytest.approx(3.9)
    assert A.cvt_ratio_at(run, B.t1) == pytest.approx(0.95)
    assert A.cvt_ratio_at(run, 0.5 * (B.t0 + B.t1)) < 3.9
    # and 90 km/h itself is reached before the end of Part B
    assert run.time_to(25.0) < B.t1


def test_cvt_part_b_against_integration():
    v, d, _ = sections("cvt_rear_axle")
    run = A.run_for(v, d)
    B = run.phase("cvt-B")
    rr = A.RollingResistance()
    P = 8650.0
    sol = solve_ivp(lambda t, y: [P / (160 * y[0]) - rr(y[0])], (0, B.duration), [B.v[0]], rtol=1e-10, atol=1e-12)
    assert sol.y[0, -1] == pytest.approx(B.v[-1], rel=1e-6)


def test_bike_gear_accelerations_as_printed():
    """Paper eqs. 10-15 as printed: A_i = k·G_i, Σ (V_i − V_{i−1})/A_i = 5.2 − 2·0.5 s to 60 km/h.

    Derived: k = [V1/G1 + (V2 − V1)/G2 + (60 − V2)/G3] / 4.2 with V_i = 100 km/h·G5/G_i.
    """
    G = [3.076, 1.944, 1.473, 1.19, 1.038]
    V_ = [100 / 3.6 * G[-1] / g for g in G]
    k = (V_[0] / G[0] + (V_[1] - V_[0]) / G[1] + (60 / 3.6 - V_[1]) / G[2]) / 4.2
    Ai = A.bike_gear_accelerations(G, 100 / 3.6, 60 / 3.6, 5.2, 0.5)
    assert Ai == pytest.approx([k * g for g in G], rel=1e-12)
    assert Ai[0] == pytest.approx(5.20, abs=0.005)  # not Table 3's 5.88 (module docstring)


def test_model_as_load_source():
    """vehicle.acceleration: model -> the first-gear mean acceleration of the model sets W_rA."""
    _, _, d = sections("manual_rear_axle")
    veh = dict(d["vehicle"], acceleration="model")
    v, dt, cases, _, problems = generate(veh, d["drivetrain"], LOADCASES)
    assert problems == []
    run = A.run_for(v, dt)
    a1 = run.phase("gear 1").mean_acceleration
    assert a1 == pytest.approx(30.35 / 3.6 / run.phase("gear 1").duration, rel=5e-3)
    acc = cases["acceleration"]
    assert acc.acceleration == pytest.approx(a1, rel=1e-12)
    assert acc.axle_load == pytest.approx(160 * 9.8 * 0.63 + 160 * a1 * 0.1504 / 1.1, rel=1e-12)


def test_duty_cycle_and_hours():
    v, d, _ = sections("cvt_rear_axle")
    run = A.run_for(v, d)
    duty = A.duty_cycle(v, d, run)
    # derived: stop from the run's top speed at 0.7 g: t = v/d, x = v²/(2d)
    dec = 0.7 * 9.8
    vt = run.top_speed
    assert duty.brake_time == pytest.approx(vt / dec, rel=1e-12)
    assert duty.period == pytest.approx(run.total_time + vt / dec, rel=1e-12)
    dist = np.trapezoid(run.v, run.t)
    revs = (1.25 * dist + vt**2 / (2 * dec)) / (2 * math.pi * 0.1397)
    assert duty.shaft_revolutions == pytest.approx(revs, rel=1e-9)
    # 1e6 load cycles (the paper's life) in hours of racing: N·period/3600
    assert A.racing_hours(1e6, duty) == pytest.approx(1e6 * duty.period / 3600, rel=1e-12)
    # ... and 1e6 revolutions (rotating bending) in hours: N / (revolutions per hour)
    assert A.racing_hours(1e6, duty, "revolutions") == pytest.approx(1e6 * duty.period / revs / 3600, rel=1e-12)
    assert A.racing_hours("infinite", duty) == math.inf
    # the results helper from the typed sections
    h = A.life_hours(1e6, v, d, rotating=True)
    assert h.basis == "revolutions" and h.hours == pytest.approx(A.racing_hours(1e6, duty, "revolutions"))
    # the jackshaft turns Sr2 = 3.133 times the axle
    vj, dj, _ = sections("jackshaft")
    assert A.duty_cycle(vj, dj).shaft_revolutions == pytest.approx(3.133 * revs, rel=1e-9)
