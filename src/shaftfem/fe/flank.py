"""Hub torque into the shaft through its keys: the key load models of a keyed hub.

A parallel key with a clearance or transition fit carries the hub's torque into the shaft on one
flank of its keyseat: the flank ahead of the key in the sense of the torque (for a positive torque
about +x the flank at +b/2 in the keyseat's frame, pushed along +e_w). Two models of that load,
each over the key's bearing length (l − b for form A, l for B, l − b/2 for C, the round end at the
keyseat's start) within the hub's seat (and its bore length, ``hub.length``), uniform along it
(DIN 6892 method C's assumption; method B's load distribution factor K_λ needs the standard's
diagrams, which shaftfem does not have, so no distribution along the key is modelled):

- "contact" (the default where the hub's geometry is given, ``hub: {od, length}`` on the load):
  the tractions that key, keyseat and hub bore in unilateral contact put on the shaft, from the
  plane-strain contact solution of the section (:func:`shaftfem.fe.keycontact.contact_pattern`,
  frictionless or Coulomb with ``hub.friction``): pressure on the loaded flank concentrated towards
  the surface as the key tilts, the key's corner bearing on the floor beside the loaded fillet,
  and the hub bore pressing on the shaft's surface beside the keyseat and round its back. Each 3D
  surface point takes the traction of the section's point at its (w, radial) position.
- "uniform flank" (``fe_torque: flank``, and where no hub geometry is given): uniform pressure over
  the key's engaged depth in the shaft, from the floor fillet (the key's chamfer clears it) to the
  outer surface, p = 2T/(d·(h − t1)·l_tr) as DIN 6892 method C takes it. It ends in a step at the
  fillet's edge, where the peak sits, and lacks where the key and hub push back: about 2x the
  contact peak on the CVT axle's section (tests/test_keycontact.py) and 1.4-1.6x in 3D on the
  paper's axles, but not a bound everywhere: on the jackshaft's 3/32 in key in its thick wall the
  contact peak is 11 % above it, the key's corner bearing on the floor beside the fillet
  (docs/KEYS.md).

A single key's flank force F = T/r also pushes the shaft sideways; the hub balances it through its
seat: a radial (cosine) pressure on the seat with exactly the opposite force and moment (for the
contact model only the discretisation's residue), so every unit torque pattern has the resultant
(0, 0, 0, ±1, 0, 0) of the beam statics. The hub's radial forces stay on the seat. With several
keys under one hub the torque splits over the first ``sharing`` keyseats of the key group (default:
all of them) by the key checks' rule (:func:`key_shares`): one key carries all with sharing 1 (the
paper's assumption); of two, the first carries 2/3 (DIN 6892's 2 × 0.75), the second the remaining
1/3. A key with ``fe_torque: seat`` leaves its hub's torque on the seat, as a hub without a key. A
loaded hub without a declared key keeps the seat's tangential traction (fe.assembly.seat_patterns),
and the FE info says so.

Torque of either sense needs its own flank, so a keyed hub has two unit torque fields, "T"
(+1 N·m, flank at +b/2) and "T-" (−1 N·m, flank at −b/2, the contact pattern mirrored);
fe.field.combine takes the one of the case's sign.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from shaftfem.fe.assembly import FacetQuad, load_vector, resultant, seat_basis, solve_pattern
from shaftfem.fe.keycontact import ContactPattern, KeySection, contact_pattern, start_patterns
from shaftfem.model import Hub, Keyseat, Model
from shaftfem.strength.keys import bearing_span, key_form, key_shares, keyseats_under

__all__ = ["Flank", "describe", "flank_loads", "flank_torque_vector", "key_shares", "start_contact"]

PLANAR = 0.999  # |n·e_w| of a quadrature point on a flank's plane


@dataclass(frozen=True)
class Flank:
    """One keyseat's share of a hub's torque and where its key bears (m); ``pattern``: the section's
    contact tractions for the "contact" model (None: uniform flank pressure)."""

    keyseat: Keyseat
    share: float
    x0: float  # bearing band along x
    x1: float
    r0: float  # lowest radius of contact in the keyseat's frame (floor + fillet)
    key: str
    R: float = 0.0  # the shaft's outer radius at the keyseat
    pattern: ContactPattern | None = None
    height: str = "uniform"  # uniform flank only: the pressure over the flank's height, "uniform",
    #                                     or rising linearly from zero at the floor ("surface") or at the surface
    #                                     ("floor"): the sensitivity study's variants (studies.keyload)

    @property
    def model(self) -> str:
        return "uniform flank" if self.pattern is None else "contact"


def key_section(model: Model, key, ks: Keyseat, hub: Hub) -> KeySection:
    """The plane-strain section of a key in its keyseat under its hub (fe.keycontact.KeySection): the
    key's chamfer as large as the keyseat's fillet (the key just clears it), the hub's keyway as deep
    as the key stands out of the shaft unless ``hub_depth`` says more, each part its own material."""
    seg = model.shaft.segment_at(ks.x)
    t1 = key.t1 if key.t1 is not None else ks.depth
    hub_mat = key.hub_material or model.material
    return KeySection(
        seg.od,
        seg.id,
        ks.width,
        ks.depth,
        ks.fillet,
        key.height,
        hub.od,
        key.hub_depth if key.hub_depth is not None else key.height - t1,
        model.material.E,
        model.material.nu,
        key.material.E,
        key.material.nu,
        hub_mat.E,
        hub_mat.nu,
    )


def hub_of(model: Model, name: str) -> Hub | None:
    """The hub geometry of the load ``name`` (the same in every case), or None."""
    return next((ld.hub for c in model.cases.values() for ld in c.loads if ld.name == name), None)


def _band(ks: Keyseat, form: str, x0: float, x1: float) -> tuple[float, float]:
    """The key's bearing part along x, within the seat [x0, x1]."""
    a, b = bearing_span(ks.x0, ks.x1, ks.width, form)
    return max(a, x0), min(b, x1)


def _contact_hubs(model: Model, hubs):
    """(key, hub seat, Hub, keyseats under it) of every hub whose torque enters by contact."""
    for key in model.keys:
        if key.fe_torque not in ("auto", "contact"):
            continue
        for hub in hubs:
            geo = hub_of(model, hub.name)
            under = keyseats_under(model, key, hub.x0, hub.x1)
            if geo is not None and under:
                yield key, hub, geo, under


def start_contact(model: Model, hubs):
    """Start the contact solutions of the model's keyed hubs' sections (fe.keycontact.start_patterns):
    a future to wait on before :func:`flank_loads`."""
    return start_patterns(
        [
            (key_section(model, key, ks, geo), geo.friction)
            for key, _, geo, under in _contact_hubs(model, hubs)
            for ks in under
        ]
    )


def flank_loads(model: Model, hubs, height: str = "uniform") -> dict[str, list[Flank]]:
    """Per hub seat (fe.geometry.Seat of kind "hub"), the flanks its torque enters through (``height``:
    the uniform flank's pressure over its height, :class:`Flank`)."""
    out: dict[str, list[Flank]] = {}
    for key in model.keys:
        if key.fe_torque == "seat":
            continue
        seats = [model.shaft.keyseat(n) for n in key.keyseats]
        form = key_form(key, seats[0])
        for hub in hubs:
            carry = keyseats_under(model, key, hub.x0, hub.x1)
            if not carry:
                continue
            geo = hub_of(model, hub.name)
            contact = geo is not None and key.fe_torque in ("auto", "contact")
            lo, hi = hub.x0, hub.x1
            if geo is not None:
                lo, hi = max(lo, hub.x - geo.length / 2), min(hi, hub.x + geo.length / 2)
            for ks, share in zip(carry, key_shares(len(carry))):
                x0, x1 = _band(ks, form, lo, hi)
                if x1 <= x0:
                    continue
                R = model.shaft.segment_at(ks.x).od / 2
                pat = contact_pattern(key_section(model, key, ks, geo), geo.friction) if contact else None
                out.setdefault(hub.name, []).append(
                    Flank(ks, share, x0, x1, R - ks.depth + ks.fillet, key.name, R, pat, height)
                )
    return out


def _local(q: FacetQuad, fl: Flank):
    """(w, radial, e_w, e_radial) of the quadrature points in the keyseat's frame."""
    c, s = math.cos(fl.keyseat.angle), math.sin(fl.keyseat.angle)
    _, y, z = q.x
    return -y * s + z * c, y * c + z * s, np.array([0.0, -s, c]), np.array([0.0, c, s])


def _flank_traction(q: FacetQuad, fl: Flank, side: int) -> np.ndarray:
    """Unit pressure on the flank at side·b/2 of the keyseat, within its band (3, nf, nq), Pa."""
    x = q.x[0]
    _, yl, ew, _ = _local(q, fl)
    along = np.einsum("c,cfq->fq", ew, q.normals)
    on = ((-side * along) > PLANAR) & (yl >= fl.r0 - 1e-9) & (x >= fl.x0) & (x <= fl.x1)
    h = np.clip((yl - fl.r0) / (fl.R - fl.r0), 0.0, 1.0) if fl.R > fl.r0 else np.ones_like(yl)
    shape = {"uniform": np.ones_like(yl), "surface": h, "floor": 1.0 - h}[fl.height]
    return side * ew[:, None, None] * (on * shape)[None]


SURFACE_TOL = 1e-4  # × the od: a quadrature point on the shaft's surface (its facets' sag is below)


def _contact_traction(q: FacetQuad, fl: Flank, side: int, outer: bool) -> np.ndarray:
    """The contact pattern's traction (3, nf, nq), Pa per (N·m per m), on the keyseat's faces (its
    flanks and floor; nothing on the fillets, which the key's chamfers clear) or, ``outer``, on the
    seat's cylinder, within the band; for the torque's sense ``side`` (−1: mirrored)."""
    x = q.x[0]
    w, yl, ew, er = _local(q, fl)
    ks, band = fl.keyseat, (x >= fl.x0) & (x <= fl.x1)
    t = np.zeros(w.shape + (2,))
    if outer:
        on = band & (np.abs(np.hypot(w, yl) - fl.R) < SURFACE_TOL * 2 * fl.R)
        t[on] = fl.pattern.traction(w[on], yl[on], "outer", side)
    else:
        b, yf = ks.width / 2, fl.R - ks.depth
        nw = np.einsum("c,cfq->fq", ew, q.normals)
        nr = np.einsum("c,cfq->fq", er, q.normals)
        for name, sel in (("flank+", nw < -PLANAR), ("flank-", nw > PLANAR), ("floor", nr > PLANAR)):
            on = (
                band
                & sel
                & (
                    (np.abs(np.abs(w) - b) < 1e-9 + 1e-6 * b)
                    if name != "floor"
                    else (np.abs(yl - yf) < 1e-9 + 1e-6 * b)
                )
            )
            t[on] = fl.pattern.traction(w[on], yl[on], name, side)
    return t[..., 0][None] * ew[:, None, None] + t[..., 1][None] * er[:, None, None]


def flank_torque_vector(
    fm, flanks: list[Flank], quads: dict, seat_quad: FacetQuad, x_ref: float, side: int
) -> np.ndarray:
    """Nodal forces of a torque of side·1 N·m entering through ``flanks``, balanced on the seat.

    quads: keyseat name -> FacetQuad of its keyseat group. Raises RuntimeError if a flank has no
    quadrature point in its band (a mesh that misses the key's contact).
    """
    f = np.zeros(fm.ndofs)
    total = np.zeros(6)
    for fl in flanks:
        q = quads[fl.keyseat.name]
        if fl.pattern is None:
            parts = [(q, _flank_traction(q, fl, side))]
        else:
            parts = [
                (q, _contact_traction(q, fl, side, False)),
                (seat_quad, _contact_traction(seat_quad, fl, side, True)),
            ]
        R = sum(resultant(qq, t, x_ref) for qq, t in parts)
        if abs(R[3]) == 0.0:
            raise RuntimeError(f"keyseat {fl.keyseat.name!r}: no flank surface in the key's bearing band")
        for qq, t in parts:
            f += load_vector(fm, qq, t * (fl.share / abs(R[3])))
        total += R * fl.share / abs(R[3])
    basis = seat_basis(seat_quad, x_ref)
    target = -total
    target[3] = 0.0
    f += load_vector(fm, seat_quad, solve_pattern(seat_quad, basis["radial"] + basis["axial"], target, x_ref))
    return f


def describe(flanks: list[Flank]) -> str:
    """One sentence for the results (``fe_loads.torque_input.<load>``): the key load model in use and
    the key, share and length of each keyseat the hub's torque enters through."""
    parts = []
    for fl in flanks:
        where = (
            f"keyseat {fl.keyseat.name} ({fl.key}, {fl.share:.0%} of the torque, over x "
            f"{fl.x0 * 1e3:.4g}-{fl.x1 * 1e3:.4g} mm, {(fl.x1 - fl.x0) * 1e3:.4g} mm"
        )
        if fl.pattern is None:
            parts.append(f"uniform flank: {where}; uniform pressure on the loaded flank, DIN 6892 method C)")
        else:
            sec = fl.pattern.section
            mu = "frictionless" if fl.pattern.mu == 0 else f"Coulomb friction {fl.pattern.mu:g}"
            parts.append(
                f"contact: {where}; key, keyseat and hub bore in plane-strain contact, hub od "
                f"{sec.hub_od * 1e3:.4g} mm, {mu})"
            )
    return "; ".join(parts)
