"""Print the ``duty:`` block of one lap of a kart track for a vehicle-described load case.

    python examples/kart_lap.py loadcases/cvt_rear_axle_vehicle.yaml acceleration top-speed braking

The lap is loads.lap.kart_lap's (1.2 km, 8 corners at 30 km/h, the paper's acceleration model and
the vehicle's braking deceleration); the shipped paper files carry its output (tests/test_lap.py
checks that they still do).
"""

from __future__ import annotations

import sys

import shaftfem
from shaftfem.loads.lap import kart_lap


def duty_block(path: str, states: tuple[str, str, str]) -> str:
    m = shaftfem.load(path)
    lap = kart_lap(m.vehicle, m.drivetrain, states)
    lines = [
        "duty:                          # one lap: " + lap.basis,
        "  block: lap",
        f"  distance_km: {lap.distance / 1e3:g}",
        f"  duration_h: {lap.duration / 3600:.5f}       # {lap.duration:.1f} s",
        "  miner: haibach",
        "  events:                       # (state, shaft revolutions) per corner, eight corners",
    ]
    per = len(lap.events) // 8
    for k in range(0, len(lap.events), per):
        row = ", ".join(f"{{case: {s}, revolutions: {n:.1f}}}" for s, n in lap.events[k : k + per])
        lines.append(f"    - {row}".replace("}, {", "}\n    - {"))
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(duty_block(sys.argv[1], tuple(sys.argv[2:5])), end="")
