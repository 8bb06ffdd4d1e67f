"""The load cycle a section or a surface node sees: the states ``fatigue.cycle`` names, the
candidate cycles among them, the section's cycle of internal loads and its elastic notch stress points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from shaftfem.model import FatigueSettings
from shaftfem.strength.section import section_moduli


def cycle_states(model, settings: FatigueSettings) -> tuple[str, ...]:
    """The states the worst-cycle search may use: ``fatigue.cycle`` as listed, or every case."""
    return tuple(settings.cycle) if settings.cycle else tuple(model.cases)


def candidate_cycles(states) -> list[tuple[str, ...]]:
    """Every cycle the search tries: each state alone (steady loads; a rotating shaft still reverses
    its bending every revolution) and every pair of states, the loads going from one to the other.

    >>> candidate_cycles(("a", "b", "c"))
    [('a',), ('b',), ('c',), ('a', 'b'), ('a', 'c'), ('b', 'c')]
    """
    states = list(dict.fromkeys(states))
    return [(s,) for s in states] + [(a, b) for i, a in enumerate(states) for b in states[i + 1 :]]


@dataclass(frozen=True)
class SectionCycle:
    """Alternating and mean section loads over the cycle (N·m, N; magnitudes, Tm/Fm signed)."""

    Ma: float
    Mm: float
    Ta: float
    Tm: float
    Fa: float
    Fm: float


def section_cycle(loads, rotating: bool) -> SectionCycle:
    """Reduce the section loads of the cycle's states (objects with My, Mz, T, Fx).

    Rotating: Ma = max |M| (fully reversed each revolution), Mm = 0. Non-rotating: the pair
    of states farthest apart in (My, Mz) gives Ma = |Mi - Mj|/2 and Mm = |Mi + Mj|/2 (raised
    to max|M| - Ma if another state's moment is larger). Torque and axial force always
    follow the cycle: amplitude (max - min)/2, mean (max + min)/2.
    """
    M = np.array([[s.My, s.Mz] for s in loads], dtype=float)
    T = np.array([s.T for s in loads], dtype=float)
    F = np.array([getattr(s, "Fx", 0.0) for s in loads], dtype=float)
    mag = np.hypot(M[:, 0], M[:, 1])
    if rotating:
        Ma, Mm = float(mag.max()), 0.0
    else:
        d = np.linalg.norm(M[:, None, :] - M[None, :, :], axis=-1)
        i, j = np.unravel_index(np.argmax(d), d.shape)
        Ma = float(d[i, j]) / 2
        Mm = max(float(np.linalg.norm(M[i] + M[j])) / 2, float(mag.max()) - Ma)
    return SectionCycle(
        Ma=Ma,
        Mm=Mm,
        Ta=float(T.max() - T.min()) / 2,
        Tm=float(T.max() + T.min()) / 2,
        Fa=float(F.max() - F.min()) / 2,
        Fm=float(F.max() + F.min()) / 2,
    )


def notch_points(loads, Kf, Kfs, seg, moduli=None, rotating=True) -> np.ndarray:
    """The elastic notch stress (Kf·S, Kfs·S: Topper, Wetzel & Morrow 1969) of the section loads
    ``loads`` at the section's surface as von Mises coordinates (σ, √3·τ), Pa, shape (k, 2): on a
    rotating shaft the two ends of each state's bending, on a non-rotating one the fibre of the
    largest moment. ``moduli`` (1/Z, 1/Zt, A) override the section's (thin-wall estimate).

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> q = NS(My=100.0, Mz=0.0, T=0.0, Fx=0.0)
    >>> P = notch_points([q], 2.0, 1.0, NS(od=0.02, id=0.0))
    >>> round(float(P[0, 0]) / 1e6, 2)        # 2 · 32 M / (π d³)
    254.65
    """
    cb, ct, A = moduli or section_moduli(seg.od, seg.id)
    M = np.array([[q.My, q.Mz] for q in loads])
    u = M[np.argmax(np.hypot(M[:, 0], M[:, 1]))]
    u = u / np.linalg.norm(u) if np.linalg.norm(u) > 0 else np.array([1.0, 0.0])
    out = []
    for q in loads:
        sax, tau = Kf * getattr(q, "Fx", 0.0) / A, math.sqrt(3.0) * Kfs * ct * q.T
        if rotating:
            sb = Kf * cb * math.hypot(q.My, q.Mz)
            out += [(sax + sb, tau), (sax - sb, tau)]
        else:
            out.append((sax + Kf * cb * float(np.dot([q.My, q.Mz], u)), tau))
    return np.asarray(out, float)
