"""A lap of a kart track as a duty block: events of the acceleration model.

The lap (assumed, stated in the results): ``length`` m with ``corners`` evenly spaced corners,
each taken at ``corner_speed``. Out of a corner the kart accelerates as the paper's acceleration
model runs it (its 0-to-top-speed run from the corner speed on) until it must brake, at the
vehicle's braking deceleration, to make the next corner; if it reaches top speed first it cruises
there. Every moment of the run takes the load state whose drive ratio is nearer
the model's ratio then: the acceleration state is the run's first ratio (CVT at Cmax, first gear),
the top-speed state its last (Cmin, top gear); a gear shift stays with the gear before it.
Shaft revolutions: the rear wheels turn S·distance/(2π·r) while driving (slip ratio S, as
loads.acceleration.duty_cycle) and distance/(2π·r) while braking; a jackshaft turns Sr times.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from shaftfem.loads.acceleration import cvt_ratio_at, run_for


@dataclass(frozen=True)
class Lap:
    """Events (state, shaft revolutions) of one lap, its distance (m) and duration (s)."""

    events: tuple[tuple[str, float], ...]
    distance: float
    duration: float
    basis: str


def _ratio(run, d, t: float) -> float:
    if d.type == "cvt":
        return cvt_ratio_at(run, t)
    last = None
    for p in run.phases:
        if p.ratio is not None:
            last = p.ratio
        if p.t0 <= t <= p.t1:
            return p.ratio if p.ratio is not None else last
    return last


def kart_lap(
    v, d, states: tuple[str, str, str], length: float = 1200.0, corners: int = 8, corner_speed: float = 30 / 3.6
) -> Lap:
    """One lap of ``length`` m with ``corners`` corners taken at ``corner_speed`` m/s (module doc).

    states: (acceleration, top speed, braking) state names of the load-case file.
    Raises ValueError if the model lacks an input.
    """
    run = run_for(v, d)
    t, vel = run.t, run.v
    x = np.concatenate([[0.0], np.cumsum(np.diff(t) * (vel[1:] + vel[:-1]) / 2)])
    top = float(vel[-1])
    if not 0 < corner_speed < top:
        raise ValueError(
            f"corner speed {corner_speed * 3.6:.4g} km/h must lie below the top speed {top * 3.6:.4g} km/h"
        )
    dec = v.brake_deceleration
    if not dec:
        raise ValueError("the lap needs vehicle.braking (its deceleration)")
    r_first, r_last = _ratio(run, d, float(t[0])), _ratio(run, d, float(t[-1]))
    seg = length / corners  # one corner to the next
    i0 = int(np.searchsorted(vel, corner_speed))
    acc = {states[0]: 0.0, states[1]: 0.0}  # driving distance per state, one corner
    tt, peak = 0.0, corner_speed
    for k in range(i0, len(t) - 1):
        dx = x[k + 1] - x[k]
        if (x[k + 1] - x[i0]) + (vel[k + 1] ** 2 - corner_speed**2) / (2 * dec) > seg:
            break  # brake now: the next corner comes
        r = _ratio(run, d, float((t[k] + t[k + 1]) / 2))
        acc[states[0] if abs(r - r_first) <= abs(r - r_last) else states[1]] += dx
        tt += t[k + 1] - t[k]
        peak = float(vel[k + 1])
    x_brake = (peak**2 - corner_speed**2) / (2 * dec)
    cruise = max(seg - x_brake - sum(acc.values()), 0.0) * corners  # at top speed, if it is reached
    circ = 2 * math.pi * v.wheel_radius
    scale = d.sprocket_ratio if d.shaft == "jackshaft" else 1.0
    drive = v.slip_ratio * scale / circ
    one = [
        (states[2], x_brake * scale / circ),
        (states[0], acc[states[0]] * drive),
        (states[1], (acc[states[1]] + cruise / corners) * drive),
    ]
    events = tuple((s, n) for s, n in one if n > 0) * corners
    duration = corners * ((peak - corner_speed) / dec + tt) + cruise / top
    return Lap(
        events,
        length,
        duration,
        f"{length:.0f} m lap, {corners} corners at {corner_speed * 3.6:.4g} km/h, peak {peak * 3.6:.4g} km/h "
        f"(top {top * 3.6:.4g} km/h), braking {dec:.3g} m/s²; the paper's acceleration model (loads.lap)",
    )
