"""Life past yield: the local strain approach at the fatigue stage's locations (SI units).

Where the elastic notch stress exceeds the cyclic yield strength, a stress-life line read with
elastic stresses describes a notch root that does not exist: the root yields on the first cycle
and then cycles on its stable hysteresis loop, with a relaxed mean. The local strain approach
(Dowling, *Mechanical Behavior of Materials*, 4th ed., ch. 14) follows that root instead:

- elastic notch stress s: closed form Kf·S (Topper, Wetzel & Morrow 1969), FE the node's stress
  with the notch support of the stress-life check applied (the same von Mises coordinates: a
  vector whose length is the von Mises stress);
- a scalar history: s projected on a direction of the history (for one cycle, the direction of
  its longest chord, so the range is the von Mises range exactly and the mean is its component
  along the cycle; for a duty block the worse of the longest chord's and the peak's direction).
  For proportional histories this is the signed von Mises stress; a mean perpendicular to the
  cycle, such as a steady torque under rotating bending, carries no mean-stress effect (Sines
  1959: static torsion does not lower bending fatigue strength);
- the notch rule (Neuber, Glinka or FKM-nonlinear's extended Neuber) on the stable cyclic curve
  with Masing branches, and the material memory of HCM (strength.hcm) for a duty block;
- the damage parameter (Smith-Watson-Topper or Morrow) per closed loop, Miner's sum over a block.

``fatigue.life: auto`` uses it wherever the elastic notch stress exceeds the cyclic yield strength
K′·0.002^n′ or the stress-life life is below 1e4 cycles; no S-N line is read below 1e3 cycles.
The safety factor at the design life is then the load factor at which the local-strain life
equals the design life (all loads scaled together, the elastic notch stresses with them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import elementwise

from shaftfem.strength.hcm import local_loops
from shaftfem.strength.section import net_section
from shaftfem.strength.strainlife import (
    CyclicCurve,
    loop_life,
    notch_range,
    two_point_loops,
    uniform_material_law,
)

LOW_CYCLE = 1.0e4  # auto: a stress-life life below this is taken by local strain
SN_FLOOR = 1.0e3  # no S-N line below this many cycles
FOS_RANGE = (1e-3, 1e3)  # the load factors searched for the local-strain safety factor


def material_curve(material) -> tuple[CyclicCurve, bool]:
    """The material's cyclic curve (its ``cyclic`` constants, or estimated from Sut by the uniform
    material law) and whether it was estimated."""
    c = material.cyclic
    if c is None:
        return uniform_material_law(material.Sut, material.E), True
    return CyclicCurve(
        E=material.E,
        K_prime=c.K_prime,
        n_prime=c.n_prime,
        sigma_f=c.sigma_f,
        b=c.b,
        eps_f=c.eps_f,
        c=c.c,
        source=c.source or "given with the material",
    ), False


def chord_ends(p: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A cycle between p and q (rows (n, d), von Mises coordinates) as signed elastic values along
    its own direction: (s_hi, s_lo) with s_hi − s_lo = |p − q| (the von Mises of the range) and
    (s_hi + s_lo)/2 the mean's component along the cycle. The direction's sense, which von Mises
    coordinates do not fix, is taken so that the mean is tensile: a compressive mean gets no
    credit, as in the stress-life check.

    >>> hi, lo = chord_ends(np.array([[-300.0, 0]]), np.array([[100.0, 0]]))
    >>> float(hi[0]), float(lo[0])
    (300.0, -100.0)
    """
    d = p - q
    n = np.linalg.norm(d, axis=1)
    u = d / np.where(n > 0, n, 1.0)[:, None]
    sp, sq = (p * u).sum(1), (q * u).sum(1)
    flip = sp + sq < 0
    hi, lo = np.where(flip, -sq, sp), np.where(flip, -sp, sq)
    return hi, lo


def tensile_sense(s: np.ndarray) -> np.ndarray:
    """Rows of projected values (n, m) with the sense that makes the largest |s| positive (see
    :func:`chord_ends`: a compressive peak gets no credit)."""
    k = np.argmax(np.abs(s), axis=1)
    sign = np.where(s[np.arange(s.shape[0]), k] < 0, -1.0, 1.0)
    return s * sign[:, None]


@dataclass
class CycleLoops:
    """The stabilised loop of one cycle per location (Pa, strain) and its life (cycles)."""

    s_hi: np.ndarray
    s_lo: np.ndarray
    sigma_max: np.ndarray
    sigma_min: np.ndarray
    eps_a: np.ndarray
    life: np.ndarray


def cycle_loops(s_hi, s_lo, curve: CyclicCurve, parameter: str, rule: str, Kp=None) -> CycleLoops:
    """Loop and life of an elastic notch stress cycling between s_hi and s_lo, repeated."""
    hi, lo, ea = two_point_loops(s_hi, s_lo, curve, rule, Kp)
    life = np.asarray(loop_life(hi, lo, ea, curve, parameter), float)
    return CycleLoops(
        np.asarray(s_hi, float),
        np.asarray(s_lo, float),
        np.atleast_1d(hi),
        np.atleast_1d(lo),
        np.atleast_1d(ea),
        np.atleast_1d(life),
    )


def cycle_fos(s_hi, s_lo, curve: CyclicCurve, parameter: str, rule: str, design_life: float, Kp=None):
    """The load factor λ at which the cycle λ·(s_hi, s_lo) lasts ``design_life`` cycles (inf where the
    cycle has no range). Found in ln λ by scipy's bracketing ``find_root`` (the life falls with λ).

    Kp (extended Neuber) is a load-independent geometry factor: kept as it is."""
    s_hi, s_lo = np.atleast_1d(np.asarray(s_hi, float)), np.atleast_1d(np.asarray(s_lo, float))
    out = np.full(s_hi.shape, np.inf)
    live = (s_hi - s_lo) > 0
    if not np.any(live):
        return out
    hi, lo = s_hi[live], s_lo[live]
    kp = None if Kp is None else np.broadcast_to(np.asarray(Kp, float), s_hi.shape)[live]
    target = math.log(design_life)

    def f(x, hi, lo, *kp_):
        lam = np.exp(x)
        k = kp_[0] if kp_ else None
        a, b, ea = two_point_loops(lam * hi, lam * lo, curve, rule, k)
        return np.log(np.asarray(loop_life(a, b, ea, curve, parameter), float)) - target

    lo_x, hi_x = math.log(FOS_RANGE[0]), math.log(FOS_RANGE[1])
    args = (hi, lo) + (() if kp is None else (kp,))
    f_lo, f_hi = f(np.full(hi.shape, lo_x), *args), f(np.full(hi.shape, hi_x), *args)
    fos = np.where(f_hi > 0, np.inf, FOS_RANGE[0])  # beyond the searched range
    ok = (f_lo > 0) & (f_hi < 0)
    if np.any(ok):
        sub = tuple(a[ok] for a in args)
        res = elementwise.find_root(
            f, (np.full(ok.sum(), lo_x), np.full(ok.sum(), hi_x)), args=sub, tolerances={"xatol": 1e-10, "xrtol": 1e-10}
        )
        fos[ok] = np.exp(res.x)
    out[live] = fos
    return out


def plastic_limit_factor(M, T, od: float, id_: float, Sy: float, keyseat=None):
    """The load factor λ of plastic collapse of a section under bending M and torque T (N·m, arrays
    allowed): (M/Mp)² + (T/Tp)² = 1/λ² (assess.static's limit load). The net section under a keyseat
    (its plastic modulus and the wall's plastic torque), else the tube: Mp = Sy·(Do³ − Di³)/6,
    Tp = (2π/3)·(Sy/√3)·(Ro³ − Ri³). inf where the section carries nothing.

    >>> round(float(plastic_limit_factor(1000.0, 0.0, 0.04, 0.0, 300e6)), 4)   # Mp = 300e6·0.04³/6 = 3200 N·m
    3.2
    """
    tau_y = Sy / math.sqrt(3.0)
    if keyseat is not None:
        ns = net_section(od, id_, keyseat.width, keyseat.depth)
        Mp, Tp = Sy * ns.Zp_min, ns.plastic_torque(tau_y)
    else:
        Mp = Sy * (od**3 - id_**3) / 6.0
        Tp = 2.0 * math.pi / 3.0 * tau_y * ((od / 2) ** 3 - (id_ / 2) ** 3)
    u = np.hypot(np.asarray(M, float) / Mp, np.asarray(T, float) / Tp)
    with np.errstate(divide="ignore"):
        return np.where(u > 0, 1.0 / np.where(u > 0, u, 1.0), np.inf)[()]


def plastic_notch_factor(lam, s_peak, Sy: float):
    """FKM-nonlinear's K_p = L_pl/L_e in elastic notch stress: the limit load over the load at which the
    root's elastic stress reaches Sy, λ·s/Sy (at least 1; a section that cannot collapse: 1e6)."""
    kp = np.asarray(lam, float) * np.asarray(s_peak, float) / Sy
    return np.clip(np.where(np.isfinite(kp), kp, 1e6), 1.0, 1e6)[()]


def applies(mode: str, s_peak, life_sl, curve: CyclicCurve) -> np.ndarray:
    """Where local strain gives the life: ``auto`` where the elastic notch stress exceeds the cyclic
    yield strength or the stress-life life is below LOW_CYCLE; everywhere / nowhere when forced."""
    s_peak = np.atleast_1d(np.asarray(s_peak, float))
    if mode == "local-strain":
        return np.ones(s_peak.shape, bool)
    if mode == "stress-life":
        return np.zeros(s_peak.shape, bool)
    return (s_peak > curve.cyclic_yield) | (np.atleast_1d(np.asarray(life_sl, float)) < LOW_CYCLE)


def sn_floor(life):
    """A stress-life life never below SN_FLOOR (the line is not read there: the life is at most that)."""
    return np.maximum(np.asarray(life, float), SN_FLOOR)[()]


@dataclass(frozen=True)
class LocalStrainSummary:
    """The local strain approach at one location (the one of the shortest local-strain life).

    s_hi, s_lo: the elastic notch stress cycle along its direction (Pa); sigma_max, sigma_min: the
    stabilised loop's tips (Pa); eps_a its strain amplitude; life (cycles) and fos (the load factor
    at the design life) of that location; curve: the cyclic curve used (component_curve).
    """

    notch_rule: str
    damage_parameter: str
    s_hi: float
    s_lo: float
    sigma_max: float
    sigma_min: float
    eps_a: float
    life: float
    fos: float
    at_x: float
    at_xyz: tuple | None
    governed_by: str
    cycle: tuple
    method: str  # closed-form | fe
    curve: CyclicCurve
    estimated: bool  # the curve comes from the uniform material law
    surface: str = ""
    life_method_of_life: str = "local-strain"
    Kp: float | None = None  # extended Neuber: FKM-nonlinear's plastic notch factor there

    @property
    def s_a(self) -> float:
        """The elastic notch stress amplitude, Pa."""
        return 0.5 * (self.s_hi - self.s_lo)

    @property
    def sigma_a(self) -> float:
        return 0.5 * (self.sigma_max - self.sigma_min)

    @property
    def sigma_m(self) -> float:
        return 0.5 * (self.sigma_max + self.sigma_min)


# ---------------------------------------------------------------- a repeated block (duty)


@dataclass
class BlockDamage:
    """Damage per block of every location by local strain, and the loops of each (HCM)."""

    damage: np.ndarray  # (n,) per block (one period)
    direction: np.ndarray  # (n,) 0: the longest chord's direction governs, 1: the peak's
    loops: list  # per direction: strength.hcm.LocalLoops of the reversal points
    inner: list  # per direction: (sigma_max, sigma_min, eps_a, life) of the events' inner loops
    s: list  # per direction: the projected elastic values (n, m)


def _directions(P: np.ndarray) -> list[np.ndarray]:
    """Unit directions per location (rows of P (n, m, d)): the block's longest chord, its peak."""
    n = P.shape[0]
    d2 = ((P[:, :, None, :] - P[:, None, :, :]) ** 2).sum(-1)
    flat = d2.reshape(n, -1).argmax(1)
    m = P.shape[1]
    rows = np.arange(n)
    chord = P[rows, flat // m] - P[rows, flat % m]
    peak = P[rows, np.argmax(np.linalg.norm(P, axis=2), axis=1)]
    out = []
    for v in (chord, peak):
        nv = np.linalg.norm(v, axis=1)
        out.append(v / np.where(nv > 0, nv, 1.0)[:, None])
    return out


def block_damage(
    P: np.ndarray, inner_counts: np.ndarray, curve: CyclicCurve, parameter: str, rule: str, Kp=None
) -> BlockDamage:
    """Local-strain damage of a repeated block of elastic notch stress points P (n, m, d) (von Mises
    coordinates, in the block's order), each event's inner cycles given as counts (m//2,) of loops
    between its two points 2e, 2e+1 (rotating shafts: n − 1 per event; empty otherwise).

    Each inner loop hangs from the event's last point, 2e + 1, on the branch the path has there
    (HCM memory 2: after it closes, the path resumes as if it had not happened).
    """
    n = P.shape[0]
    results = []
    for u in _directions(P):
        s = tensile_sense(np.einsum("nmd,nd->nm", P, u))
        loops = local_loops(s, curve, rule, Kp)
        D = np.zeros(n)
        ok = loops.eps_a > 0
        if ok.any():
            life = np.asarray(loop_life(loops.sigma_max[ok], loops.sigma_min[ok], loops.eps_a[ok], curve, parameter))
            dl = np.zeros(loops.eps_a.shape)
            dl[ok] = 1.0 / life
            D += dl.sum(1)
        inner = []
        for e, cnt in enumerate(inner_counts):
            a, b = 2 * e, 2 * e + 1
            ds = s[:, a] - s[:, b]
            dsig, deps = notch_range(np.abs(ds), curve, rule, Kp)
            tip = loops.sigma[:, b]
            other = tip + np.sign(ds) * dsig
            smax, smin, ea = np.maximum(tip, other), np.minimum(tip, other), 0.5 * deps
            life = np.asarray(loop_life(smax, smin, ea, curve, parameter), float)
            if cnt > 0:
                D += cnt / life
            inner.append((smax, smin, ea, life))
        results.append((D, loops, inner, s))
    D = np.stack([r[0] for r in results], 1)
    k = np.argmax(D, axis=1)
    return BlockDamage(
        damage=D[np.arange(n), k],
        direction=k,
        loops=[r[1] for r in results],
        inner=[r[2] for r in results],
        s=[r[3] for r in results],
    )


__all__ = [
    "BlockDamage",
    "CycleLoops",
    "LocalStrainSummary",
    "LOW_CYCLE",
    "SN_FLOOR",
    "applies",
    "block_damage",
    "chord_ends",
    "cycle_fos",
    "cycle_loops",
    "material_curve",
    "plastic_limit_factor",
    "plastic_notch_factor",
    "sn_floor",
    "tensile_sense",
]
