"""Stresses of a round, possibly hollow, section (outer fibre), Pa from N·m, N and m.

Bending 32·M·Do/(π(Do⁴ − Di⁴)), torsion 16·T·Do/(π(Do⁴ − Di⁴)), axial F/A; the paper's
maximum-normal-stress equivalent and von Mises; the DE shaft equations of Shigley 9th ed. §7-4;
the net section of a keyseated tube (:func:`net_section`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np


def section_moduli(od: float, id_: float = 0.0) -> tuple[float, float, float]:
    """(32·Do/(π(Do⁴-Di⁴)), 16·Do/(π(Do⁴-Di⁴)), area): stress per N·m of M, of T, per N."""
    den = math.pi * (od**4 - id_**4)
    return 32.0 * od / den, 16.0 * od / den, math.pi / 4.0 * (od**2 - id_**2)


def de_stresses(od, id_, Ma, Mm, Ta, Tm, Kf=1.0, Kfs=1.0, Fa=0.0, Fm=0.0, moduli=None):
    """Von Mises alternating and mean stress (Pa) of a round (hollow) section, DE shaft form.

    σ'a = √((Kf·32Ma·Do/(π(Do⁴-Di⁴)) + Kf·Fa/(A·0.85))² + 3(Kfs·16Ta·Do/(π(Do⁴-Di⁴)))²),
    σ'm likewise with the means (no 0.85): the σ'a, σ'm that Shigley 9th ed. §7-4 combines in
    eqs. 7-7 to 7-14 (here in hollow form), with the axial extension of §6-14.
    Moments/torques N·m, forces N, diameters m. ``moduli`` = (σ per N·m of bending, τ per N·m of
    torque, area) replaces the round section's (e.g. a keyseat's net section).
    """
    cb, ct, A = moduli or section_moduli(od, id_)
    sxa = Kf * cb * abs(Ma) + Kf * abs(Fa) / A / 0.85
    sxm = Kf * cb * abs(Mm) + Kf * abs(Fm) / A
    ta, tm = Kfs * ct * abs(Ta), Kfs * ct * abs(Tm)
    return math.sqrt(sxa**2 + 3 * ta**2), math.sqrt(sxm**2 + 3 * tm**2)


def de_max_stress(od, id_, Ma, Mm, Ta, Tm, Kf=1.0, Kfs=1.0, Fa=0.0, Fm=0.0, moduli=None) -> float:
    """σ'max = √((σa + σm)² + 3(τa + τm)²) with Kf, Kfs (eq. 7-15), Pa; ``moduli`` as :func:`de_stresses`."""
    cb, ct, A = moduli or section_moduli(od, id_)
    sx = Kf * (cb * (abs(Ma) + abs(Mm)) + (abs(Fa) + abs(Fm)) / A)
    t = Kfs * ct * (abs(Ta) + abs(Tm))
    return math.sqrt(sx**2 + 3 * t**2)


@dataclass(frozen=True)
class SectionStress:
    """Nominal outer-fibre stresses of a section, Pa."""

    sigma_b: float
    tau: float
    sigma_axial: float
    sigma_mnst: float
    sigma_vm: float


def section_stresses(od: float, id: float, M: float, T: float, Fx: float = 0.0) -> SectionStress:
    """Stresses (Pa) at the outer fibre of a hollow section od/id (m) under |M|, T (N·m), N (N)."""
    cb, ct, A = section_moduli(od, id)
    sb = cb * abs(M)
    tau = ct * abs(T)
    sa = Fx / A
    s = sb + abs(sa)
    mnst = s / 2 + math.hypot(s / 2, tau)
    return SectionStress(sb, tau, sa, mnst, math.hypot(s, math.sqrt(3) * tau))


N_THETA, N_R = 720, 40  # polar grid of the net section (Z, Zp within 1e-3 of a 4x finer grid; tests)
N_PHI = 90  # bending directions tried over 180°


@dataclass(frozen=True)
class NetSection:
    """A keyseated section (m, m², m³): area, weakest elastic modulus and plastic modulus of bending
    over all directions, Bredt's A_m and the ligament t (tube) or the floor's core diameter (solid)."""

    area: float
    Z_min: float
    Zp_min: float
    A_m: float
    t: float
    d_core: float
    hollow: bool

    def torsion_stress(self, T: float) -> float:
        """Shear of the remaining wall under T (Pa): Bredt τ = T/(2·A_m·t), or 16T/(π d_f³) solid."""
        if self.hollow:
            return abs(T) / (2 * self.A_m * self.t)
        return 16 * abs(T) / (math.pi * self.d_core**3)

    def plastic_torque(self, tau_y: float) -> float:
        """Fully plastic torque (N·m): 2·A_m·t·τy, or π d_f³ τy / 12 solid."""
        if self.hollow:
            return 2 * self.A_m * self.t * tau_y
        return math.pi * self.d_core**3 * tau_y / 12


@lru_cache(maxsize=64)
def net_section(od: float, id: float, width: float, depth: float, n_theta: int = N_THETA, n_r: int = N_R) -> NetSection:
    """The tube od/id less a keyseat ``width`` × ``depth`` (from the outer surface), on a polar grid.

    >>> s = net_section(0.032, 0.025, 1e-6, 1e-6)   # a vanishing keyseat: the plain tube
    >>> round(s.Z_min / (math.pi * (0.032**4 - 0.025**4) / (32 * 0.032)), 3)
    1.0
    """
    Ro, Ri = od / 2, id / 2
    dr = (Ro - Ri) / n_r
    r = Ri + (np.arange(n_r) + 0.5) * dr
    th = (np.arange(n_theta) + 0.5) * 2 * np.pi / n_theta
    R, TH = np.meshgrid(r, th, indexing="ij")
    y, z = R * np.cos(TH), R * np.sin(TH)  # keyseat centred on +y
    cut = (np.abs(z) < width / 2) & (y > Ro - depth)
    keep = ~cut
    y, z, dA = y[keep], z[keep], (R * dr * 2 * np.pi / n_theta)[keep]
    # the extreme fibres lie on the outer circle or at the keyseat's corners, not at cell centres
    tb = np.linspace(0, 2 * np.pi, 4 * n_theta, endpoint=False)
    by, bz = Ro * np.cos(tb), Ro * np.sin(tb)
    on = ~((np.abs(bz) < width / 2) & (by > Ro - depth))
    edge = math.sqrt(max(Ro**2 - (width / 2) ** 2, 0.0))
    by = np.concatenate([by[on], [Ro - depth, Ro - depth, edge, edge]])
    bz = np.concatenate([bz[on], [width / 2, -width / 2, width / 2, -width / 2]])
    A = dA.sum()
    yc, zc = (y * dA).sum() / A, (z * dA).sum() / A
    Z, Zp = [], []
    for phi in np.arange(N_PHI) * np.pi / N_PHI:  # bending about the axis at φ: distance d
        d = (y - yc) * np.cos(phi) + (z - zc) * np.sin(phi)
        c = np.abs((by - yc) * np.cos(phi) + (bz - zc) * np.sin(phi)).max()
        Z.append((d**2 * dA).sum() / c)
        order = np.argsort(d)
        d0 = d[order][np.searchsorted(np.cumsum(dA[order]), A / 2)]  # the plastic neutral axis
        Zp.append((np.abs(d - d0) * dA).sum())
    t = (Ro - Ri) - depth
    rm = (Ro + Ri) / 2
    return NetSection(float(A), float(min(Z)), float(min(Zp)), math.pi * rm**2, t, od - 2 * depth, id > 0)
