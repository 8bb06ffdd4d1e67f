"""Static strength at the weakest section: the gross tube, the net section at every keyseat, and
(with FE) the local peak with a plastic support factor.

Gross section (Shigley 9th ed. §5-5, distortion energy): n = Sy / √(σ² + 3τ²) with the full-section
σ = 32M·Do/(π(Do⁴ − Di⁴)), τ = 16T·Do/(π(Do⁴ − Di⁴)).

Net section at a keyseat (the wall that is left): the section is the tube less the keyseat's cut,
integrated on a polar grid (``net_section``).
- first yield: bending on the net section modulus, the worst bending direction of a rotating
  shaft, σ = M / Z_net; torsion of the remaining wall: for a tube, Bredt's thin-walled closed
  section τ = T / (2·A_m·t), t the ligament under the keyseat floor and A_m the area inside the
  wall's mid-line (Timoshenko & Goodier, *Theory of Elasticity*, 3rd ed., §115; Roark 8th ed.
  Table 10.1 case 10); for a solid shaft the core inside the floor, τ = 16T/(π d_f³);
  combined by von Mises with the key's hoop membrane σθ in a tube's ligament:
  n = Sy / √(σ² + σ·σθ + σθ² + 3τ²) (the bending's worse sign against σθ: a rotating shaft meets
  both). σθ = f/(2·t): the key presses its loaded flank with f per unit length (F = 2·T·share/d over
  its bearing length, as the key checks take it, strength.keys.flank_force), and the wall carries
  that tangential force as hoop force on both sides of the flank: a closed ring under a point
  tangential load balanced by the torsion's distributed shear carries ±f/2 beside the load point
  (the antisymmetric part of the ring's hoop force), the ligament the tensile half. On the CVT
  axle the FE's linearized hoop membrane at the middle of the disc key is 0.64·f/t, but the full
  key force and the full torque meet at no section (the torque enters along the key), and the
  estimate lies 8 % above the FE's largest linearized membrane (tests/test_ligament.py).
- limit load (plastic collapse of a ductile shaft), reported beside it: fully plastic moment of
  the net section Mp = σy·Σ|d − d₀|·dA (d₀ halves the area) in its weakest direction, fully
  plastic torque of the wall Tp = 2·A_m·t·τy (the shear flow τy·t of the thinnest wall;
  solid: Tp = π d_f³ τy / 12), τy = Sy/√3, interaction (M/Mp)² + (T/Tp)² = 1/n² (the circular
  interaction of a thin tube under bending and torsion); with the key's hoop membrane the wall's
  shear yield is what von Mises leaves beside it, τy = √((Sy² − (n·σθ)²)/3) at the collapse load
  n (solved for n).

FE local (with FE): the elastic FE peak σ_peak near each keyseat with FKM's plastic support
factor n_pl = min(√(E·ε_ertr / Sy), K_p) (FKM guideline, 6th ed. 2012, §3.3.2, ε_ertr = 5 % for
steel), K_p bounded by the section's limit-load ratio: n = n_pl·Sy/σ_peak, never above the net
section's limit-load safety factor.

Linearized ligament (with FE, hollow shafts): the FE stress linearized through the wall under each
keyseat (fe.linearize: ASME BPVC VIII-2 Annex 5-A, stress classification lines at stations along the
keyseat's floor, from its centre and round both floor fillets to the bore), every case, every
orientation of a rotating shaft's bending. The elastic-analysis limits of ASME VIII-2 §5.2.2.4 with
the allowable S = Sy/n: general primary membrane Pm ≤ S and membrane + bending PL + Pb ≤ 1.5·S (1.5
the plastic shape factor of the wall's rectangular section), so the check's safety factor is
n = min(Sy/σm, 1.5·Sy/σ(m+b)), von Mises of the linearized tensors, against the static requirement.
The ligament's membrane counts as general (Pm), not local (PL ≤ 1.5·S): under a keyseat it runs the
key's whole length and carries the torque, no local discontinuity.

Shakedown (with FE): the range of the linearized membrane + bending stress over the load cycle (every
pair of the fatigue cycle's states and shaft orientations, the states alone included: a rotating
shaft reverses its bending every revolution), von Mises of the tensor difference at either end of
each line, against 2·Sy (ASME VIII-2 §5.5.6.1, S_PS = max(3·S, 2·Sy), 2·Sy for S = Sy/1.5; Melan's
theorem for an elastic-perfectly plastic wall): n = 2·Sy/ΔS, the load factor at which the ligament
stops shaking down, against the static requirement like every static check (ASME itself puts no
margin beyond S_PS: n ≥ 1 shakes down). These two replace the first-cycle yield (Langer) of an
elastic FE peak: at a 0.2 mm fillet local yield is expected and says nothing on its own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from shaftfem.fe.field import combine, von_mises_coordinates
from shaftfem.fe.linearize import (
    N_STATIONS,
    Line,
    equivalents,
    keyseat_lines,
    line_operator,
    straight_part,
)
from shaftfem.model import FatigueSettings
from shaftfem.strength.keys import flank_force
from shaftfem.strength.section import NetSection, net_section

EPS_ULTIMATE_STEEL = 0.05  # FKM ε_ertr, ductile steel
MEMBRANE_LIMIT = 1.0  # × Sy: Pm ≤ S, S = Sy/n (ASME VIII-2 §5.2.2.4)
BENDING_LIMIT = 1.5  # × Sy: PL + Pb ≤ 1.5·S (the rectangle's plastic shape factor)
SHAKEDOWN_LIMIT = 2.0  # × Sy: ΔS ≤ S_PS = max(3·S, 2·Sy) (ASME VIII-2 §5.5.6.1)
N_ANGLES = 36  # orientations of a rotating shaft's bending tried (10°)


@dataclass(frozen=True)
class LinearizedLine:
    """The governing stress classification line of a linearized check (Pa; fe.linearize.Line, m).

    membrane, bending: Voigt tensors in the line's frame (n along the line, t = n × x, x);
    sigma_m, sigma_mb: von Mises of the membrane and of membrane + bending at the line's worse end
    (``end`` 0 = s = 0 at the bore, 1 = s = t at the keyseat); s, total: fractions of t and the FE
    stress through the wall there (n, 6), in the line's frame, of the state ``case`` at shaft angle
    ``angle`` (rad). Shakedown: ``range`` (Pa) between the states ``states`` at ``angles``.
    """

    line: Line
    case: str
    angle: float
    membrane: tuple
    bending: tuple
    sigma_m: float
    sigma_mb: float
    end: int
    s: tuple = ()
    total: tuple = ()
    range: float | None = None
    states: tuple = ()
    angles: tuple = ()


@dataclass(frozen=True)
class StaticCheck:
    """One static check: its method, safety factor, where (m) and under which case; the stresses behind it."""

    method: str
    fos: float
    x: float
    case: str
    feature: str = ""
    sigma: float = 0.0  # Pa, bending (or the FE peak; linearized: membrane + bending; shakedown: the range)
    tau: float = 0.0  # Pa, torsion (linearized: the membrane)
    note: str = ""
    line: LinearizedLine | None = None  # the linearized checks' governing line


def _worst(fos_list):
    return min(fos_list, key=lambda c: c.fos)


def gross_checks(model, closed) -> list[StaticCheck]:
    """Sy over the full-section von Mises at each case's critical section; the worst case."""
    out = []
    for name, cs in closed.cases.items():
        c = cs.critical()
        fos = math.inf if c.sigma_vm == 0 else model.material.Sy / c.sigma_vm
        out.append(
            StaticCheck(
                "gross section",
                fos,
                c.x,
                name,
                "",
                c.sigma_b,
                c.tau,
                "Sy / von Mises of the full tube (32M·Do/(π(Do⁴−Di⁴)), 16T·Do/(π(Do⁴−Di⁴)))",
            )
        )
    return [_worst(out)]


def _keyseat_loads(statics, case: str, ks):
    """(M, T) pairs at the keyseat's ends and centre, both sides (N·m)."""
    cs = statics.cases[case]
    return [(cs.at(x, side).M, cs.at(x, side).T) for x in (ks.x0, ks.x, ks.x1) for side in (-1, +1)]


HOOP_SHARE = 0.5  # the ligament's part of the key's flank force as hoop membrane (module docstring)


def _limit_factor(M: float, T: float, sig_h: float, Mp: float, ns: NetSection, Sy: float) -> float:
    """n of (n·M/Mp)² + (n·T/Tp(n))² = 1, Tp(n) the wall's plastic torque with the shear yield
    √((Sy² − (n·σθ)²)/3) von Mises leaves beside the hoop membrane n·σθ."""
    if sig_h == 0.0:
        u = math.hypot(abs(M) / Mp, abs(T) / ns.plastic_torque(Sy / math.sqrt(3)))
        return math.inf if u == 0 else 1 / u

    def g(n):
        tau_y = math.sqrt(max(Sy**2 - (n * sig_h) ** 2, 0.0) / 3)
        Tp = ns.plastic_torque(tau_y)
        return (n * M / Mp) ** 2 + ((n * T / Tp) ** 2 if Tp > 0 else (math.inf if T else 0.0)) - 1.0

    top = Sy / sig_h
    return top if g(top * (1 - 1e-12)) < 0 else float(brentq(g, 0.0, top * (1 - 1e-12), xtol=1e-12))


def net_section_checks(model, statics) -> list[StaticCheck]:
    """First yield and limit load of the net section at every keyseat, each at its worst case, with
    the key's hoop membrane in a tube's ligament."""
    Sy = model.material.Sy
    out = []
    for ks in model.shaft.keyseats:
        seg = model.shaft.segment_at(ks.x)
        ns = net_section(seg.od, seg.id, ks.width, ks.depth)
        Mp = Sy * ns.Zp_min
        first, limit = [], []
        for case in model.cases:
            f = flank_force(model, ks, model.cases[case]) if ns.hollow else 0.0
            sig_h = HOOP_SHARE * f / ns.t
            hoop = f", the key's hoop membrane {sig_h / 1e6:.4g} MPa (f/(2t), f {f / 1e3:.4g} N/mm)" if f else ""
            for M, T in _keyseat_loads(statics, case, ks):
                s, t = abs(M) / ns.Z_min, ns.torsion_stress(T)
                vm = math.sqrt(s**2 + s * sig_h + sig_h**2 + 3 * t**2)
                first.append(
                    StaticCheck(
                        "net section, first yield",
                        math.inf if vm == 0 else Sy / vm,
                        ks.x,
                        case,
                        f"keyseat {ks.name}",
                        s,
                        t,
                        "bending M/Z_net (weakest direction) + torsion of the remaining wall "
                        + ("(Bredt, T/(2·A_m·t))" if ns.hollow else "(core inside the floor)")
                        + hoop
                        + f", von Mises; ligament {ns.t * 1e3:.2f} mm",
                    )
                )
                n = _limit_factor(M, T, sig_h, Mp, ns, Sy)
                limit.append(
                    StaticCheck(
                        "net section, limit load",
                        n,
                        ks.x,
                        case,
                        f"keyseat {ks.name}",
                        s,
                        t,
                        f"plastic collapse (M/Mp)² + (T/Tp)² = 1/n², Mp {Mp:.4g} N·m, "
                        f"Tp {ns.plastic_torque(Sy / math.sqrt(3)):.4g} N·m" + hoop,
                    )
                )
        out += [_worst(first), _worst(limit)]
    return out


def fe_local_checks(model, fe_cases, limit_checks) -> list[StaticCheck]:
    """The FE peak near each keyseat with FKM's plastic support factor, bounded by its limit load."""
    if not fe_cases:
        return []
    mat = model.material
    n_strain = math.sqrt(mat.E * EPS_ULTIMATE_STEEL / mat.Sy)
    limit = {c.feature: c.fos for c in limit_checks if c.method == "net section, limit load"}
    out = []
    for ks in model.shaft.keyseats:
        feat = f"keyseat {ks.name}"
        peaks = [(case, fc.features[ks.name].max_von_mises) for case, fc in fe_cases.items()]
        case, peak = max(peaks, key=lambda p: p[1])
        elastic = math.inf if peak == 0 else mat.Sy / peak
        cap = limit.get(feat, math.inf)
        fos = min(n_strain * elastic, cap)
        out.append(
            StaticCheck(
                "FE local",
                fos,
                ks.x,
                case,
                feat,
                peak,
                0.0,
                f"Sy/σ_peak {elastic:.3g} × n_pl (FKM: min(√(E·ε/Sy) = {n_strain:.3g}, K_p)), "
                f"bounded by the net section's limit load {cap:.3g}",
            )
        )
    return out


def _floats(v) -> tuple:
    return tuple(float(x) for x in v)


def _stations(ks, seg, fe_cases) -> np.ndarray:
    """x of the linearization stations: evenly along the straight floor, and the FE peaks on it."""
    a, b = straight_part(ks, seg.od)
    xs = list(np.linspace(a, b, N_STATIONS))
    for fc in (fe_cases or {}).values():
        pk = fc.features.get(ks.name) if hasattr(fc, "features") else None
        if pk is not None and a <= pk.at[0] <= b:
            xs.append(float(pk.at[0]))
    return np.unique(np.round(xs, 9))


def _lin_states(model):
    """(states of the cycle, angles rad): the fatigue cycle's states, every 10° of a rotating shaft."""
    fs = model.fatigue or FatigueSettings()
    states = tuple(fs.cycle) if fs.cycle else tuple(model.cases)
    angles = np.arange(N_ANGLES) * 2 * math.pi / N_ANGLES if fs.rotating else np.zeros(1)
    return states, angles


def ligament_checks(model, fe_field, fe_cases=None) -> list[StaticCheck]:
    """ "linearized ligament" and "shakedown" at every keyseat of a hollow segment (module docstring)."""
    if getattr(fe_field, "cells", None) is None or not getattr(fe_field, "unit_stress", None):
        return []
    Sy = model.material.Sy
    states, angles = _lin_states(model)
    keys = list(fe_field.unit_stress)
    out = []
    for ks in model.shaft.keyseats:
        seg = model.shaft.segment_at(ks.x)
        if seg.id <= 0:
            continue
        op = line_operator(fe_field.nodes, fe_field.cells, keyseat_lines(model.shaft, ks, _stations(ks, seg, fe_cases)))
        store = {}
        for k in keys:
            lin = op.apply(fe_field.unit_stress[k])
            store[k] = np.stack([lin["membrane"], lin["bending"]], 1)  # (lines, 2, 6)
        at = {(c, a): combine(store, model.cases[c], a) for c in model.cases for a in angles}
        out.append(_linearized(model, fe_field, ks, op, at, Sy))
        out.append(_shakedown(ks, op, at, states, angles, Sy))
    return out


def _linearized(model, fe_field, ks, op, at, Sy) -> StaticCheck:
    """The worst line, case and orientation of n = min(Sy/σm, 1.5·Sy/σ(m+b))."""
    best = None
    for (c, a), L in at.items():
        pm, pmb, end = equivalents({"membrane": L[:, 0], "bending": L[:, 1]})
        with np.errstate(divide="ignore"):
            fos = np.minimum(MEMBRANE_LIMIT * Sy / pm, BENDING_LIMIT * Sy / pmb)
        i = int(np.argmin(fos))
        if best is None or fos[i] < best[0]:
            best = (float(fos[i]), c, a, i, float(pm[i]), float(pmb[i]), int(end[i]), L[i])
    fos, c, a, i, pm, pmb, end, L = best
    ln = op.lines[i]
    S = fe_field.stress(model.cases[c], a)
    total = op.through(S)[i]
    info = LinearizedLine(
        ln, c, float(a), _floats(L[0]), _floats(L[1]), pm, pmb, end, _floats(op.s), tuple(_floats(row) for row in total)
    )
    return StaticCheck(
        "linearized ligament",
        fos,
        ln.x,
        c,
        f"keyseat {ks.name}",
        pmb,
        pm,
        f"ASME VIII-2 Annex 5-A linearization through the {ln.t * 1e3:.2f} mm wall ({ln.where}): "
        f"membrane {pm / 1e6:.4g} MPa against Sy, membrane + bending {pmb / 1e6:.4g} MPa against "
        f"1.5·Sy (§5.2.2.4 with S = Sy/n), shaft at {math.degrees(a):.0f}°",
        info,
    )


def _shakedown(ks, op, at, states, angles, Sy) -> StaticCheck:
    """The largest range of the linearized membrane + bending over the cycle's states and angles."""
    pts = [(c, a) for c in states for a in angles]
    T = np.stack([at[p] for p in pts], 1)  # (lines, points, 2, 6)
    best = None
    for sgn, end in ((1.0, 0), (-1.0, 1)):
        # von Mises is a Euclidean norm in linear coordinates: the range is the point set's diameter
        X = von_mises_coordinates(T[:, :, 0] + sgn * T[:, :, 1])  # (lines, points, 6) at one end
        sq = np.einsum("lpc,lpc->lp", X, X)
        D2 = sq[:, :, None] + sq[:, None, :] - 2 * np.einsum("lpc,lqc->lpq", X, X)
        i, p, q = np.unravel_index(int(np.argmax(D2)), D2.shape)
        rng = float(np.linalg.norm(X[i, p] - X[i, q]))
        if best is None or rng > best[0]:
            best = (rng, int(i), pts[p], pts[q], end)
    rng, i, p, q, end = best
    fos = math.inf if rng == 0 else SHAKEDOWN_LIMIT * Sy / rng
    ln = op.lines[i]
    pair = (p[0], q[0])
    Lp = at[p][i]
    pm, pmb, _ = equivalents({"membrane": Lp[None, 0], "bending": Lp[None, 1]})
    info = LinearizedLine(
        ln,
        p[0],
        float(p[1]),
        _floats(Lp[0]),
        _floats(Lp[1]),
        float(pm[0]),
        float(pmb[0]),
        end,
        range=rng,
        states=pair,
        angles=(float(p[1]), float(q[1])),
    )
    case = pair[0] if pair[0] == pair[1] else f"{pair[0]} <-> {pair[1]}"
    return StaticCheck(
        "shakedown",
        fos,
        ln.x,
        case,
        f"keyseat {ks.name}",
        rng,
        0.0,
        f"range of the linearized membrane + bending over the cycle {rng / 1e6:.4g} MPa "
        f"({ln.where}, {'bore' if end == 0 else 'keyseat'} end; {p[0]} at {math.degrees(p[1]):.0f}° "
        f"to {q[0]} at {math.degrees(q[1]):.0f}°) against 2·Sy = {2 * Sy / 1e6:.4g} MPa "
        f"(ASME VIII-2 §5.5.6.1; n ≥ 1 shakes down)",
        info,
    )


def static_checks(model, statics, closed, fe_cases=None, fe_field=None) -> tuple[StaticCheck, ...]:
    """Every static check; ``min(c.fos for c in ...)`` is the static safety factor."""
    net = net_section_checks(model, statics)
    return tuple(
        gross_checks(model, closed)
        + net
        + fe_local_checks(model, fe_cases, net)
        + ligament_checks(model, fe_field, fe_cases)
    )
