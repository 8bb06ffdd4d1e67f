"""Hub torque into the shaft through its keys: pressure on the loaded flank of each keyseat.

A parallel key with a clearance or transition fit carries the hub's torque as pressure on one
flank of the shaft's keyseat: the flank ahead of the key in the sense of the torque (for a
positive torque about +x the flank at +b/2 in the keyseat's frame, pushed along +e_w). The
pressure acts over the key's engaged depth in the shaft, from the floor fillet (the key's chamfer
clears it) to the outer surface, and over the key's bearing length (l − b for form A, l for B,
l − b/2 for C, the round end at the keyseat's start) within the hub's seat, uniform along the
length. That is DIN 6892 method C's assumption (p = 2T/(d·(h − t1)·l_tr)); the standard's
load-distribution factor of method B needs data this model does not carry, so uniform is the
only distribution.

A single key's flank force F = T/r also pushes the shaft sideways; the hub balances it through
its seat: a radial (cosine) pressure on the seat with exactly the opposite force and moment, so
every unit torque pattern has the resultant (0, 0, 0, ±1, 0, 0) of the beam statics. The hub's
radial forces stay on the seat. With several keys under one hub the torque splits over the first
``sharing`` keyseats of the key group (default: all of them) by the key checks' rule
(:func:`key_shares`): one key carries all with sharing 1 (the paper's assumption); of two, the
first carries 2/3 (DIN 6892's 2 × 0.75), the second the remaining 1/3. A key with
``fe_torque: seat`` leaves its hub's torque on the seat, as a hub without a key. A loaded hub without a declared key keeps the seat's
tangential traction (fe.assembly.seat_patterns), and the FE info says so.

Torque of either sign needs its own flank, so a keyed hub has two unit torque fields, "T"
(+1 N·m, flank at +b/2) and "T-" (−1 N·m, flank at −b/2); fe.field.combine takes the one of the
case's sign.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from shaftfem.fe.assembly import FacetQuad, load_vector, resultant, seat_basis, solve_pattern
from shaftfem.model import Keyseat, Model
from shaftfem.strength.keys import key_form, key_shares

__all__ = ["Flank", "describe", "flank_loads", "flank_torque_vector", "key_shares"]

PLANAR = 0.999   # |n·e_w| of a quadrature point on a flank's plane


@dataclass(frozen=True)
class Flank:
    """One keyseat's share of a hub's torque and where its key bears (m)."""

    keyseat: Keyseat
    share: float
    x0: float      # bearing band along x
    x1: float
    r0: float      # lowest radius of contact in the keyseat's frame (floor + fillet)
    key: str


def _band(ks: Keyseat, form: str, x0: float, x1: float) -> tuple[float, float]:
    """The key's bearing part along x, within the seat [x0, x1]."""
    a, b = ks.x0, ks.x1
    if form in ("A", "C"):
        a += ks.width / 2
    if form == "A":
        b -= ks.width / 2
    return max(a, x0), min(b, x1)


def flank_loads(model: Model, hubs) -> dict[str, list[Flank]]:
    """Per hub seat (fe.geometry.Seat of kind "hub"), the flanks its torque enters through."""
    out: dict[str, list[Flank]] = {}
    for key in model.keys:
        if key.fe_torque != "flank":
            continue
        seats = [model.shaft.keyseat(n) for n in key.keyseats]
        form = key_form(key, seats[0])
        for hub in hubs:
            under = [ks for ks in seats if ks.x1 > hub.x0 and ks.x0 < hub.x1]
            if not under:
                continue
            carry = under[:key.n_sharing]
            for ks, share in zip(carry, key_shares(len(carry))):
                x0, x1 = _band(ks, form, hub.x0, hub.x1)
                if x1 <= x0:
                    continue
                R = model.shaft.segment_at(ks.x).od / 2
                out.setdefault(hub.name, []).append(Flank(ks, share, x0, x1, R - ks.depth + ks.fillet, key.name))
    return out


def _flank_traction(q: FacetQuad, fl: Flank, side: int) -> np.ndarray:
    """Unit pressure on the flank at side·b/2 of the keyseat, within its band (3, nf, nq), Pa."""
    c, s = math.cos(fl.keyseat.angle), math.sin(fl.keyseat.angle)
    x, y, z = q.x
    yl = y * c + z * s
    ew = np.array([0.0, -s, c])
    along = np.einsum("c,cfq->fq", ew, q.normals)
    on = ((-side * along) > PLANAR) & (yl >= fl.r0 - 1e-9) & (x >= fl.x0) & (x <= fl.x1)
    return side * ew[:, None, None] * on[None]


def flank_torque_vector(fm, flanks: list[Flank], quads: dict, seat_quad: FacetQuad, x_ref: float,
                        side: int) -> np.ndarray:
    """Nodal forces of a torque of side·1 N·m entering through ``flanks``, balanced on the seat.

    quads: keyseat name -> FacetQuad of its keyseat group. Raises RuntimeError if a flank has no
    quadrature point in its band (a mesh that misses the key's contact).
    """
    f = np.zeros(fm.ndofs)
    total = np.zeros(6)
    for fl in flanks:
        q = quads[fl.keyseat.name]
        t = _flank_traction(q, fl, side)
        R = resultant(q, t, x_ref)
        if abs(R[3]) == 0.0:
            raise RuntimeError(f"keyseat {fl.keyseat.name!r}: no flank surface in the key's bearing band")
        t *= fl.share / abs(R[3])
        total += R * fl.share / abs(R[3])
        f += load_vector(fm, q, t)
    basis = seat_basis(seat_quad, x_ref)
    target = -total
    target[3] = 0.0
    f += load_vector(fm, seat_quad, solve_pattern(seat_quad, basis["radial"] + basis["axial"], target, x_ref))
    return f


def describe(flanks: list[Flank]) -> str:
    """One line for the results: where a hub's torque enters."""
    return "; ".join(f"flank of keyseat {fl.keyseat.name} ({fl.key}, {fl.share:.0%}, uniform over "
                     f"x {fl.x0 * 1e3:.4g}-{fl.x1 * 1e3:.4g} mm)" for fl in flanks)
