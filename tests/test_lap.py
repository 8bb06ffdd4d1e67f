"""The shipped axles' duty block is the lap of loads/lap.py (issue 12), and the lap's arithmetic.

Sources: the paper's vehicle data in loadcases/*_vehicle.yaml (DIGEST "Vehicle"); the lap's length,
corner count and corner speed are the assumptions docs/DUTY.md states.
"""

from __future__ import annotations

import math

import pytest
from conftest import LOADCASES

from shaftfem.io.loadcase import load_model
from shaftfem.loads.lap import kart_lap

FILES = {
    "cvt_rear_axle": ("acceleration", "top-speed", "braking"),
    "manual_rear_axle": ("acceleration", "fifth-gear", "braking"),
}


@pytest.mark.parametrize("stem", FILES)
def test_shipped_duty_blocks_are_the_lap(stem):
    veh = load_model(LOADCASES / f"{stem}_vehicle.yaml")
    lap = kart_lap(veh.vehicle, veh.drivetrain, FILES[stem])
    for f in (f"{stem}.yaml", f"{stem}_vehicle.yaml"):
        duty = load_model(LOADCASES / f).duty
        assert [e.state for e in duty.events] == [s for s, _ in lap.events]
        assert [e.revolutions for e in duty.events] == pytest.approx([n for _, n in lap.events], abs=0.051)
        assert duty.distance == pytest.approx(lap.distance)
        assert duty.duration == pytest.approx(lap.duration, abs=0.02)  # 5 decimals of an hour


def test_braking_revolutions_follow_from_the_kinematics():
    """Braking from the peak speed v to the corner speed vc at deceleration a covers (v² − vc²)/(2a);
    the axle turns that distance over 2π·r (no slip under braking), per corner."""
    veh = load_model(LOADCASES / "cvt_rear_axle_vehicle.yaml")
    v, d = veh.vehicle, veh.drivetrain
    lap = kart_lap(v, d, FILES["cvt_rear_axle"])
    peak = float(lap.basis.split("peak ")[1].split(" km/h")[0]) / 3.6
    vc = 30 / 3.6
    x = (peak**2 - vc**2) / (2 * v.brake_deceleration)
    brake = [n for s, n in lap.events if s == "braking"]
    assert len(brake) == 8
    assert brake[0] == pytest.approx(x / (2 * math.pi * v.wheel_radius), rel=2e-3)  # peak printed to 4 digits
    # the lap's driving distance: what the braking leaves of each 150 m corner-to-corner segment
    drive = sum(n for s, n in lap.events if s != "braking") * 2 * math.pi * v.wheel_radius / v.slip_ratio
    assert drive + 8 * x == pytest.approx(1200.0, rel=0.01)  # the run's sample spacing: 1 %
