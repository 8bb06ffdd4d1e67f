"""The FE results of each case set against the closed form: contract keys ``cases.<case>.fe``.

- max_von_mises_MPa / max_von_mises_at_mm: the largest nodal von Mises stress and where;
  reactions_N.<support>: the FE bearing reactions [Fy, Fz] (to set beside the statics').
- features.<keyseat>: the FE peak on and around the keyseat against the closed-form
  nominal von Mises stress of the full section at the keyseat's x (the larger of the two
  sides of a load point), k_fe = peak / nominal, and kt_reference, the built-in factor
  it compares with: Kt for bending, Kts for torsion, and for combined loading the factor
  the closed form implies for von Mises, √((Kt·σ)² + 3(Kts·τ)²) / √(σ² + 3τ²).
- cross_check[]: at plain sections (at least one diameter away from every seat,
  keyseat and step; in each plain stretch the section with the largest closed-form von
  Mises stress), the FE maximum on the outer ring against the closed form. The contract's
  closed form √(σ² + 3τ²) leaves out the transverse shear V, which near an overhung wheel
  adds a few MPa to the torsional shear at the neutral axis (3 % of the von Mises stress
  at the CVT axle's x = 797 mm); closed_form_with_shear_MPa adds Jourawski's shear
  τ_V = V·Q/(I·b), Q = (2/3)(Ro³ − Ri³), b = 2(Ro − Ri), on the side where it adds to
  the torsion, and rel_error_with_shear compares with that.

The FE ring maximum is not read off the nearest node: the outer-surface nodes within
one plain-tube element length of x are fitted, per stress component, with a Fourier
series to second order in θ times a linear function of x, and the fit is evaluated on
the ring at x. In a plain section the exact field is of that form, so the fit removes
the unstructured mesh's scatter in x and θ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import shaftfem.fe.geometry as G
from shaftfem.fe.field import FEField, largest_principal, von_mises
from shaftfem.fe.flank import flank_loads
from shaftfem.model import Keyseat, Model, Shaft
from shaftfem.strength.notch import keyseat_factors
from shaftfem.strength.section import section_moduli, section_stresses

MPA = 1e6


def keyseat_reference(ks: Keyseat, shaft: Shaft) -> tuple[float, float, str]:
    """(Kt, Kts, source) the FE keyseat peak is compared with."""
    kt, kts = keyseat_factors(ks, shaft)
    return kt, kts, "shaftfem.strength.notch.keyseat_factors"


def _closed(shaft: Shaft, cs, x: float):
    """Closed-form SectionStress at x, the larger von Mises of the two sides."""
    return _worse_side(shaft.segment_at(x), cs.at(x, -1), cs.at(x, +1))


def _worse_side(seg, *sides):
    best = None
    for sec in sides:
        s = section_stresses(seg.od, seg.id, sec.M, sec.T, sec.Fx)
        if best is None or s.sigma_vm > best.sigma_vm:
            best = s
    return best


def _closed_vm(shaft: Shaft, cs, xs) -> np.ndarray:
    """``_closed(shaft, cs, x).sigma_vm`` at every x of ``xs``: the section loads of all of them
    at once (the cross-check's section search asks it of hundreds of sections)."""
    xs = np.asarray(xs, float)
    left, right = cs.at(xs, -1), cs.at(xs, +1)
    return np.array(
        [_worse_side(shaft.segment_at(x), left.row(i), right.row(i)).sigma_vm for i, x in enumerate(xs.tolist())]
    )


# --------------------------------------------------------------------------- ring fit


def ring_von_mises(field: FEField, stress: np.ndarray, x0: float, R: float, band: float | None = None) -> dict:
    """FE von Mises maximum (Pa) on the outer ring of radius R at x0, from a local fit.

    Returns {"vm", "theta", "nodes", "fit_rms"} (theta in rad from +y about +x, fit_rms
    the fit residual relative to the maximum).
    """
    X = field.nodes
    outer = field.regions.get("outer", field.surface)
    band = band or 1e-3 * field.info.get("h_plain_mm", 5.0)
    Xo = X[outer]
    r = np.hypot(Xo[:, 1], Xo[:, 2])
    on = np.abs(r - R) < 1e-5 * R
    for grow in (1.0, 1.5, 2.0, 3.0):
        sel = on & (np.abs(Xo[:, 0] - x0) <= grow * band)
        if sel.sum() >= 40:
            break
    idx = np.asarray(outer)[sel]
    th = np.arctan2(X[idx, 2], X[idx, 1])
    s = (X[idx, 0] - x0) / band
    four = [np.ones_like(th), np.cos(th), np.sin(th), np.cos(2 * th), np.sin(2 * th)]
    B = np.column_stack(four + [f * s for f in four])
    coef, *_ = np.linalg.lstsq(B, stress[idx], rcond=None)
    tg = np.linspace(-math.pi, math.pi, 721)
    Bg = np.column_stack(
        [np.ones_like(tg), np.cos(tg), np.sin(tg), np.cos(2 * tg), np.sin(2 * tg)] + [np.zeros_like(tg)] * 5
    )
    vm = von_mises(Bg @ coef)
    k = int(np.argmax(vm))
    resid = np.sqrt(np.mean((B @ coef - stress[idx]) ** 2))
    return {
        "vm": float(vm[k]),
        "theta": float(tg[k]),
        "nodes": int(len(idx)),
        "fit_rms": float(resid / max(vm[k], 1e-30)),
    }


# --------------------------------------------------------------------------- sections


def plain_intervals(model: Model, margin: float = 1.0) -> list[tuple[float, float]]:
    """Stretches of the shaft at least ``margin`` diameters from every seat, keyseat and step."""
    shaft = model.shaft
    L = shaft.length
    blocked = []

    def od_near(a, b):
        return max(shaft.segment_at(a).od, shaft.segment_at(b, -1).od)

    keyed = _keyed_hubs(model)
    for s in G.seats(model):
        grow = FLANK_EXTRA_D * shaft.segment_at(s.x).od if s.name in keyed else 0.0
        blocked.append((s.x0 - grow, s.x1 + grow))
    for ks in shaft.keyseats:
        blocked.append(G.keyseat_extent(ks, shaft.segment_at(ks.x).od))
    for x, _, _ in shaft.steps:
        blocked.append((x, x))
    blocked += [(0.0, 0.0), (L, L)]
    blocked = [(a - margin * od_near(a, b), b + margin * od_near(a, b)) for a, b in blocked]
    blocked.sort()
    free, cur = [], 0.0
    for a, b in blocked:
        if a > cur:
            free.append((cur, min(a, L)))
        cur = max(cur, b)
    if cur < L:
        free.append((cur, L))
    return [(a, b) for a, b in free if b - a > 1e-9]


# sections below this fraction of the case's largest closed-form stress are skipped: what
# the FE shows there is mostly what is left of the seats' local fields, not beam stress
MIN_SECTION_FRACTION = 0.1


# stations at least this many diameters from every seat, keyseat, step and end (Saint-Venant: at
# 1 D the FE and the beam still differ by 4-7 % on plain shafts; at 2 D by < 0.5 %)
STATION_MARGIN_D = 2.0


# a hub whose torque enters through one key's flank also pushes the shaft sideways, balanced on its
# seat: a self-equilibrated load whose field reaches further (CVT axle, braking: +1.0 % at 2 D from
# the disc seat, +0.1 % at 3 D), so its seat counts this many diameters wider
FLANK_EXTRA_D = 1.0


def _keyed_hubs(model: Model) -> set:
    hubs = [s for s in G.seats(model) if s.kind == "hub"]
    return set(flank_loads(model, hubs))


def disturbance_distance(model: Model, x: float) -> float:
    """Distance from x to the nearest seat, keyseat, step or end, in diameters of the shaft there
    (a flank-loaded hub's seat counted FLANK_EXTRA_D diameters wider on each side)."""
    shaft = model.shaft
    keyed = _keyed_hubs(model)
    spans = [
        (
            s.x0 - (FLANK_EXTRA_D * shaft.segment_at(s.x).od if s.name in keyed else 0.0),
            s.x1 + (FLANK_EXTRA_D * shaft.segment_at(s.x).od if s.name in keyed else 0.0),
        )
        for s in G.seats(model)
    ]
    spans += [G.keyseat_extent(ks, shaft.segment_at(ks.x).od) for ks in shaft.keyseats]
    spans += [(x0, x0) for x0, _, _ in shaft.steps] + [(0.0, 0.0), (shaft.length, shaft.length)]
    d = min(max(a - x, x - b, 0.0) for a, b in spans)
    return d / shaft.segment_at(x).od


def cross_check_sections(model: Model, cs, n: int = 21) -> list[float]:
    """In each plain stretch STATION_MARGIN_D diameters clear of every disturbance, the section with
    the largest closed-form von Mises stress (stretches whose stress stays below
    MIN_SECTION_FRACTION of the case's maximum are left out); where no stretch is that clear, the
    least disturbed section (its distance is reported with the station)."""
    peak = float(_closed_vm(model.shaft, cs, np.unique(cs.x)).max())
    xs = []
    for a, b in plain_intervals(model, STATION_MARGIN_D):
        grid = np.linspace(a, b, n)
        vm = _closed_vm(model.shaft, cs, grid)
        if vm.max() > MIN_SECTION_FRACTION * peak:
            xs.append(float(grid[int(np.argmax(vm))]))
    if not xs:  # no stretch that clear (a short shaft): the least disturbed stressed section
        grid = np.linspace(0.0, model.shaft.length, 401)
        stressed = [float(x) for x in grid[_closed_vm(model.shaft, cs, grid) > MIN_SECTION_FRACTION * peak]]
        if stressed:
            xs.append(max(stressed, key=lambda v: disturbance_distance(model, v)))
    return xs


def closed_form_with_shear(shaft: Shaft, cs, x: float) -> float:
    """Largest ring von Mises (Pa) of bending, torsion and transverse shear (both sides of x)."""
    seg = shaft.segment_at(x)
    Ro, Ri = seg.od / 2, seg.id / 2
    I = seg.I
    Q = 2.0 / 3.0 * (Ro**3 - Ri**3)
    phi = np.linspace(-math.pi, math.pi, 721)
    best = 0.0
    for side in (-1, +1):
        sec = cs.at(x, side)
        s = section_stresses(seg.od, seg.id, sec.M, sec.T, getattr(sec, "Fx", 0.0))
        tau_v = math.hypot(sec.Vy, sec.Vz) * Q / (I * 2 * (Ro - Ri))
        sig = (s.sigma_b * np.cos(phi)) + abs(s.sigma_axial)
        vm = np.sqrt(sig**2 + 3 * (s.tau + tau_v * np.abs(np.sin(phi))) ** 2)
        best = max(best, float(vm.max()))
    return best


def _keyseat_nodes(field: FEField, ks: Keyseat, shaft: Shaft) -> np.ndarray:
    """Surface nodes on the keyseat and around it (its ``zone_margin``)."""
    X = field.nodes[field.surface]
    od = shaft.segment_at(ks.x).od
    xa, xb = G.keyseat_extent(ks, od)
    m = ks.zone_margin
    c, s = math.cos(ks.angle), math.sin(ks.angle)
    yl = X[:, 1] * c + X[:, 2] * s
    zl = -X[:, 1] * s + X[:, 2] * c
    sel = (X[:, 0] >= xa - m) & (X[:, 0] <= xb + m) & (np.abs(zl) <= ks.width / 2 + m) & (yl > 0)
    own = field.regions.get(G.KEYSEAT + ks.name, np.zeros(0, dtype=int))
    return np.union1d(np.asarray(field.surface)[sel], own).astype(int)


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class KeyseatPeak:
    """The FE von Mises peak near a keyseat against the closed form there (Pa; ``at`` m).

    k_fe = max_von_mises / nominal_von_mises (the full section's closed form at the keyseat's x);
    kt_reference is the von Mises factor the chart's Kt, Kts imply for that section's σ and τ.
    kt_fe, kts_fe are Peterson's factors from the case's own unit fields: the largest principal
    stress on and around the keyseat under the case's bending alone (its transverse loads, at
    every orientation of the rotating shaft) over the nominal 32M·Do/(π(Do⁴−Di⁴)) at that node's
    x, and under its torque alone over 16T·Do/(π(Do⁴−Di⁴)); None where that nominal is zero.
    kts_fe takes the torque of a hub that passes the keyseat (:func:`passing_kts`), Peterson's
    situation; kts_fe_case the case's own torque, which enters through a keyed hub's flank.
    """

    name: str
    max_von_mises: float
    at: tuple
    nominal_von_mises: float
    k_fe: float | None
    kt_reference: float
    kt: float
    kts: float
    kt_source: str
    kt_fe: float | None = None
    kts_fe: float | None = None  # Peterson's: from a torque passing the keyseat (passing_kts)
    kts_fe_case: float | None = None  # the case's own torque over the nominal (a flank-loaded keyseat: far above)


N_ORIENT = 72  # orientations of the bending load tried for kt_fe (5°)


def _max_principal_over_orientations(S0: np.ndarray, S90: np.ndarray) -> tuple[int, float]:
    """(node, σ1) of the largest principal stress of cos φ·S0 + sin φ·S90 over N_ORIENT angles.

    σ1 never exceeds the Frobenius norm, whose maximum over φ is an ellipse's semi-major axis: the
    angles are tried only at the nodes whose bound reaches the best σ1 found (exact, and fast).
    """
    w = np.array([1, 1, 1, np.sqrt(2), np.sqrt(2), np.sqrt(2)])  # Voigt -> Frobenius weights
    a, b = S0 * w, S90 * w
    aa, bb, ab = (a * a).sum(1), (b * b).sum(1), (a * b).sum(1)
    bound = np.sqrt(np.maximum(0.5 * (aa + bb) + np.sqrt(0.25 * (aa - bb) ** 2 + ab**2), 0.0))
    order = np.argsort(-bound)
    phi = 2 * np.pi * np.arange(N_ORIENT) / N_ORIENT

    def peak(nodes):
        S = np.cos(phi)[None, :, None] * S0[nodes, None] + np.sin(phi)[None, :, None] * S90[nodes, None]
        k, s1 = largest_principal(S)  # S (node, angle, 6): the first node of the maximum
        return int(nodes[k // N_ORIENT]), s1

    j, best = peak(order[:64])
    rest = order[64:][bound[order[64:]] > best]
    if rest.size:
        j2, b2 = peak(rest)
        if b2 > best:
            j, best = j2, b2
    return j, best


def peterson_factors(field: FEField, shaft: Shaft, cs, case, ks: Keyseat, idx: np.ndarray):
    """(kt_fe, kts_fe) of a keyseat in one case: max principal over the nominal, bending and torsion."""
    X = field.nodes[idx]
    seg = shaft.segment_at(ks.x)
    cb, ct, _ = section_moduli(seg.od, seg.id)
    left, right = cs.at(X[:, 0], -1), cs.at(X[:, 0], +1)
    M = np.maximum(left.M, right.M)
    T = np.maximum(np.abs(left.T), np.abs(right.T))
    S0 = field.stress(case, 0.0, parts=("Fy", "Fz"), nodes=idx)
    S90 = field.stress(case, np.pi / 2, parts=("Fy", "Fz"), nodes=idx)
    kt = None
    if M.max() > 0:
        j, s1 = _max_principal_over_orientations(S0, S90)
        kt = s1 / (cb * M[j]) if M[j] > 0 else None
    kts = None
    if T.max() > 0:
        j, s1 = largest_principal(field.stress(case, parts=("T",), nodes=idx))
        kts = float(s1 / (ct * T[j])) if T[j] > 0 else None
    return kt, kts


def passing_kts(model: Model, field: FEField, ks: Keyseat, idx: np.ndarray) -> float | None:
    """Peterson's Kts of a keyseat from a torque that passes it: the largest principal stress on
    and around the keyseat under the unit torque of the hub farthest from it whose torque runs
    past the keyseat to the axial support (and does not enter through its flank), over
    16·Do/(π(Do⁴−Di⁴)). None where no hub's torque passes the keyseat. (A torque entering through
    the keyseat's own flank bends its wall: that is the case's kts_fe_case, not Peterson's.)"""
    axial = next((s for s in model.supports if s.axial), model.supports[0])
    hubs = [s for s in G.seats(model) if s.kind == "hub"]
    through = {h: {fl.keyseat.name for fl in fls} for h, fls in flank_loads(model, hubs).items()}
    best = None
    for h in hubs:
        lo, hi = sorted((h.x, axial.x))
        clear = ks.x1 < h.x0 or ks.x0 > h.x1
        if (
            not (lo < ks.x0 and ks.x1 < hi and clear)
            or ks.name in through.get(h.name, ())
            or (h.name, "T") not in field.unit_stress
        ):
            continue
        gap = min(abs(ks.x0 - h.x1), abs(h.x0 - ks.x1))
        if best is None or gap > best[0]:
            best = (gap, h.name)
    if best is None:
        return None
    _, ct, _ = section_moduli(model.shaft.segment_at(ks.x).od, model.shaft.segment_at(ks.x).id)
    return largest_principal(field.unit_stress[(best[1], "T")][idx])[1] / ct


@dataclass(frozen=True)
class CrossCheck:
    """FE surface maximum on the ring at x against the closed form (Pa), with and without shear."""

    x: float
    fe_von_mises: float
    closed_form_von_mises: float
    rel_error: float | None
    closed_form_with_shear: float
    rel_error_with_shear: float | None
    distance_d: float = math.inf  # from the nearest seat, keyseat, step or end, in diameters


@dataclass(frozen=True)
class FECase:
    """What the FE field says of one load case (Pa, m, N)."""

    max_von_mises: float
    max_von_mises_at: tuple
    max_principal: float
    reactions: dict  # support -> (Fy, Fz), N
    features: dict  # keyseat name -> KeyseatPeak
    cross_check: tuple  # CrossCheck per plain station


def fe_case_results(model: Model, statics, field: FEField) -> dict:
    """{case name: FECase}: peaks, keyseat factors, reactions and the cross-check stations."""
    shaft = model.shaft
    out, passing = {}, {}
    for name, case in model.cases.items():
        cs = statics.cases[name]
        S = field.stress(case)
        vm = von_mises(S)
        i = int(np.argmax(vm))
        features = {}
        for ks in shaft.keyseats:
            idx = _keyseat_nodes(field, ks, shaft)
            if ks.name not in passing:
                passing[ks.name] = passing_kts(model, field, ks, idx)
            j = idx[int(np.argmax(vm[idx]))]
            nom = _closed(shaft, cs, ks.x)
            kt, kts, src = keyseat_reference(ks, shaft)
            den = math.hypot(nom.sigma_b, math.sqrt(3) * nom.tau)
            ref = math.hypot(kt * nom.sigma_b, math.sqrt(3) * kts * nom.tau) / den if den > 0 else kt
            kt_fe, kts_case = peterson_factors(field, shaft, cs, case, ks, idx)
            kts_fe = None if kts_case is None else passing[ks.name]
            features[ks.name] = KeyseatPeak(
                ks.name,
                float(vm[j]),
                tuple(float(v) for v in field.nodes[j]),
                float(nom.sigma_vm),
                float(vm[j] / nom.sigma_vm) if nom.sigma_vm > 0 else None,
                float(ref),
                float(kt),
                float(kts),
                src,
                kt_fe,
                kts_fe,
                kts_case,
            )
        checks = []
        for x in cross_check_sections(model, cs):
            R = shaft.segment_at(x).od / 2
            fe_ring = float(ring_von_mises(field, S, x, R)["vm"])
            cf = _closed(shaft, cs, x).sigma_vm
            cfv = closed_form_with_shear(shaft, cs, x)
            checks.append(
                CrossCheck(
                    float(x),
                    fe_ring,
                    float(cf),
                    float(fe_ring / cf - 1) if cf > 0 else None,
                    float(cfv),
                    float(fe_ring / cfv - 1) if cfv > 0 else None,
                    disturbance_distance(model, x),
                )
            )
        out[name] = FECase(
            float(vm[i]),
            tuple(float(v) for v in field.nodes[i]),
            largest_principal(S[field.surface])[1],
            {k: (float(r[1]), float(r[2])) for k, r in field.reactions(case).items()},
            features,
            tuple(checks),
        )
    return out


def section_resultants(
    field: FEField, stress: np.ndarray, x: float, od: float, id: float, n_r: int = 12, n_theta: int = 96
) -> np.ndarray:
    """(N, Vy, Vz, T, My, Mz) the stress carries through the cross-section at x (N, N·m).

    The nodal stress is interpolated linearly in the vertex tetrahedra at the points of a polar
    midpoint grid over the annulus od/id (scikit-fem's element finder locates them) and
    integrated: N = ∫σxx, V = ∫τxy, ∫τxz, T = ∫(y·τxz − z·τxy), My = ∫z·σxx, Mz = −∫y·σxx, the
    force and moment the part beyond x exerts on the part before it. Grid points the straight-
    sided vertex mesh leaves outside the curved surfaces take the nearest radius inside. For a
    plain section; the load path check compares T with the beam statics (tests/test_fe_flank.py).
    """
    from skfem import MeshTet1

    cells = np.asarray(field.cells)
    vert = np.unique(cells[:, :4])
    mesh = MeshTet1(np.ascontiguousarray(field.nodes[vert].T), np.searchsorted(vert, cells[:, :4]).T)
    find = mesh.element_finder()
    Ro, Ri = od / 2, id / 2
    dr = (Ro - Ri) / n_r
    r = Ri + (np.arange(n_r) + 0.5) * dr
    th = (np.arange(n_theta) + 0.5) * 2 * np.pi / n_theta
    R, TH = np.meshgrid(r, th, indexing="ij")
    y, z = (R * np.cos(TH)).ravel(), (R * np.sin(TH)).ravel()
    w = (R * dr * 2 * np.pi / n_theta).ravel()
    sig = np.empty((y.size, 6))
    for shrink in (1.0, 1 - 1e-3, 1 - 1e-2, 1 - 3e-2):  # pull points the faceting leaves outside inwards
        rr = np.hypot(y, z)
        yy, zz = (
            y * np.where(rr > (Ro + Ri) / 2, shrink, 1 / shrink),
            z * np.where(rr > (Ro + Ri) / 2, shrink, 1 / shrink),
        )
        try:
            e = find(np.full(y.size, x), yy, zz)
            break
        except ValueError:
            continue
    else:
        raise RuntimeError(f"section at x = {x * 1e3:.4g} mm: points outside the mesh")
    P = mesh.p[:, mesh.t[:, e]]  # (3, 4, n)
    A = np.stack([P[:, 1] - P[:, 0], P[:, 2] - P[:, 0], P[:, 3] - P[:, 0]], axis=-1).transpose(1, 0, 2)
    lam = np.linalg.solve(A, (np.stack([np.full(y.size, x), yy, zz]) - P[:, 0]).T[..., None])[..., 0]
    bary = np.column_stack([1 - lam.sum(1), lam])
    sig = np.einsum("nk,nkc->nc", bary, stress[vert[mesh.t[:, e].T]])
    sxx, txy, txz = sig[:, 0], sig[:, 3], sig[:, 5]
    return np.array(
        [
            (w * sxx).sum(),
            (w * txy).sum(),
            (w * txz).sum(),
            (w * (y * txz - z * txy)).sum(),
            (w * z * sxx).sum(),
            -(w * y * sxx).sum(),
        ]
    )
