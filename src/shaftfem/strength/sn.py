"""Endurance limit, Marin factors and S-N curves (stress-life), SI units throughout.

Default method: Shigley's Mechanical Engineering Design, 9th edition (Budynas & Nisbett),
chapter 6. Equation and table numbers below are that edition's.

Two kinds of curve share one interface (``strength(N)``, ``life(S)``, ``endurance``):

- :class:`ShigleyCurve`: the Basquin line from f·Sut at 10³ cycles to the Marin-corrected
  endurance limit Se at 10⁶ (eqs. 6-13 to 6-16), Sut N^(log f / 3) below 10³ (eq. 6-17).
- :class:`TableCurve`: a user S-N table (cycles, amplitude at zero mean), interpolated
  log-log, the way ANSYS users bring their curves; presets ship in ``data/sn_presets.yaml`` (read by
  :mod:`shaftfem.io.presets`).

End-of-curve rule (both kinds): an equivalent fully reversed amplitude *below* the curve's
endurance value (Se, or the table's last amplitude) has life ``inf``, reported as
"infinite". For a table this means "beyond the last tabulated cycle count": the curve is
taken to be flat after its last point, which is what ANSYS does when it reports the last
cycle count (1e6 for its default Structural Steel) as the life.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtri

KPSI = 6.894757293168361e6  # Pa per kpsi
MPA = 1.0e6

# Table 6-2 (9th ed.), ka = a·Sut^b with Sut in MPa. The 11th edition revised this table
# (e.g. as-forged 54.9, -0.758); shaftfem implements the 9th-edition pairs.
SURFACE_FACTORS = {
    "ground": (1.58, -0.085),
    "machined": (4.51, -0.265),
    "cold-drawn": (4.51, -0.265),
    "hot-rolled": (57.7, -0.718),
    "as-forged": (272.0, -0.995),
}

# kc (eq. 6-26): bending 1, axial 0.85, torsion alone 0.59. With von Mises combination of
# bending and torsion Shigley uses kc = 1 (section 6-14).
LOAD_FACTORS = {"bending": 1.0, "combined": 1.0, "axial": 0.85, "torsion": 0.59}


def specimen_endurance_limit(Sut):
    """S'e, rotating-beam endurance limit (Pa) of steel: 0.5·Sut, 700 MPa above 1400 MPa (eq. 6-8)."""
    Sut = np.asarray(Sut, dtype=float)
    return np.where(Sut <= 1400 * MPA, 0.5 * Sut, 700 * MPA)[()]


def surface_factor(Sut: float, surface: str) -> float:
    """Marin ka = a·Sut^b (eq. 6-19, Table 6-2 of the 9th ed.; Sut in Pa)."""
    try:
        a, b = SURFACE_FACTORS[surface]
    except KeyError:
        raise ValueError(f"surface {surface!r}: expected one of {', '.join(SURFACE_FACTORS)}") from None
    return float(a * (Sut / MPA) ** b)


def size_factor(d: float, rotating: bool = True) -> tuple[float, str]:
    """Marin kb for bending/torsion of a round section of diameter d (m) (eq. 6-20).

    kb = 1.24·d^-0.107 for 2.79 <= d <= 51 mm, 1.51·d^-0.157 for 51 < d <= 254 mm (d in mm).
    A non-rotating section uses the equivalent diameter de = 0.370·d (eq. 6-24).
    Outside 2.79-254 mm d is clamped to the range; the note says so. Returns (kb, note).
    """
    dmm = d * 1e3 * (1.0 if rotating else 0.370)
    note = ""
    if dmm < 2.79 or dmm > 254.0:
        note = f"kb: diameter {dmm:.1f} mm outside 2.79-254 mm, clamped"
        dmm = min(max(dmm, 2.79), 254.0)
    kb = 1.24 * dmm**-0.107 if dmm <= 51.0 else 1.51 * dmm**-0.157
    return float(kb), note


def load_factor(kind: str = "combined") -> float:
    """Marin kc (eq. 6-26)."""
    return LOAD_FACTORS[kind]


def temperature_factor(T_celsius: float | None) -> float:
    """Marin kd from the 4th-order fit of eq. 6-27 (T_F in °F, valid 70-1000 °F).

    None or below 70 °F (21 °C) gives 1 (Table 6-4 starts at 1.000 at 20 °C).
    """
    if T_celsius is None:
        return 1.0
    TF = T_celsius * 9.0 / 5.0 + 32.0
    if TF > 1000.0:
        raise ValueError(f"temperature {T_celsius} °C beyond the 1000 °F (538 °C) range of eq. 6-27")
    if TF < 70.0:
        return 1.0
    return float(0.975 + 0.432e-3 * TF - 0.115e-5 * TF**2 + 0.104e-8 * TF**3 - 0.595e-12 * TF**4)


def reliability_factor(reliability: float) -> float:
    """Marin ke = 1 - 0.08·za, za the standard normal variate of the reliability (eq. 6-29).

    Reproduces Table 6-5 (0.90 -> 0.897, 0.99 -> 0.814, 0.9999 -> 0.702 ...).
    """
    if not 0.5 <= reliability < 1.0:
        raise ValueError(f"reliability {reliability}: expected 0.5 <= R < 1")
    return float(1.0 - 0.08 * ndtri(reliability))


def fatigue_strength_fraction(Sut: float) -> float:
    """f, the fraction of Sut reached at 10³ cycles (Fig. 6-18; eqs. 6-10, 6-11 of the 9th ed.).

    f = (σ'F/Sut)·(2·10³)^b with σ'F = Sut + 50 kpsi and b = -log(σ'F/S'e)/log(2·10⁶).
    Fig. 6-18 covers 70-200 kpsi; below 70 kpsi Shigley takes f = 0.9, above 200 kpsi the
    200-kpsi value is held. Gives 0.86 at 90 kpsi (Ex. 6-2).
    """
    s = Sut / KPSI
    if s < 70.0:
        return 0.9
    s = min(s, 200.0)
    sigF = s + 50.0
    Se1 = float(specimen_endurance_limit(s * KPSI)) / KPSI
    b = -math.log10(sigF / Se1) / math.log10(2.0e6)
    return float(sigF / s * 2.0e3**b)


@dataclass(frozen=True)
class Marin:
    """Marin factors (eq. 6-18): Se = ka·kb·kc·kd·ke·kf·S'e."""

    ka: float
    kb: float
    kc: float
    kd: float
    ke: float
    kf: float
    Se_prime: float  # Pa
    notes: tuple[str, ...] = ()

    @property
    def product(self) -> float:
        return self.ka * self.kb * self.kc * self.kd * self.ke * self.kf

    @property
    def Se(self) -> float:
        """Marin-corrected endurance limit, Pa."""
        return self.product * self.Se_prime


def marin_factors(
    Sut: float,
    surface: str,
    d: float,
    reliability: float = 0.5,
    *,
    kd: float = 1.0,
    temperature: float | None = None,
    kf_misc: float = 1.0,
    rotating: bool = True,
    load: str = "combined",
    kb: float | None = None,
) -> Marin:
    """Marin factors for a round section of outer diameter d (m) of a material with Sut (Pa).

    ``temperature`` (°C), when given, sets kd by eq. 6-27 and overrides ``kd``.
    ``kb`` given explicitly replaces the size factor (e.g. 1 for a key).
    """
    notes = []
    if kb is None:
        kb, note = size_factor(d, rotating)
        if note:
            notes.append(note)
    if temperature is not None:
        kd = temperature_factor(temperature)
    return Marin(
        ka=surface_factor(Sut, surface),
        kb=kb,
        kc=load_factor(load),
        kd=kd,
        ke=reliability_factor(reliability),
        kf=kf_misc,
        Se_prime=float(specimen_endurance_limit(Sut)),
        notes=tuple(notes),
    )


# ---------------------------------------------------------------- S-N curves


@dataclass(frozen=True)
class ShigleyCurve:
    """Shigley's stress-life line for steel (Pa, cycles).

    Sf = a·N^b between 10³ and 10⁶ cycles with a = (f·Sut)²/Se, b = -log10(f·Sut/Se)/3
    (eqs. 6-13 to 6-15); Sf = Sut·N^(log10 f / 3) for 1 <= N < 10³ (eq. 6-17); Se beyond 10⁶.
    """

    Sut: float
    Se: float
    f: float
    kind: str = "shigley"

    @property
    def a(self) -> float:
        return (self.f * self.Sut) ** 2 / self.Se

    @property
    def b(self) -> float:
        return -math.log10(self.f * self.Sut / self.Se) / 3.0

    @property
    def endurance(self) -> float:
        return self.Se

    @property
    def knee_cycles(self) -> float:
        return 1.0e6

    def strength(self, N):
        """Fully reversed fatigue strength (Pa) at N cycles."""
        N = np.maximum(np.asarray(N, dtype=float), 1.0)
        low = self.Sut * N ** (math.log10(self.f) / 3.0)
        mid = self.a * N**self.b
        return np.where(N >= 1e6, self.Se, np.where(N >= 1e3, mid, low))[()]

    def life(self, S):
        """Cycles to failure at fully reversed amplitude S (Pa); inf below Se (eq. 6-16 inverted)."""
        S = np.asarray(S, dtype=float)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            mid = (S / self.a) ** (1.0 / self.b)
            low = (S / self.Sut) ** (3.0 / math.log10(self.f))
        N = np.where(S > self.f * self.Sut, low, mid)
        N = np.where(S >= self.Sut, 1.0, np.maximum(N, 1.0))
        return np.where(S < self.Se, np.inf, N)[()]


@dataclass(frozen=True)
class TableCurve:
    """S-N table: cycles (ascending) and alternating amplitude (Pa, descending) at zero mean.

    Log-log interpolation between points. Beyond the last point the curve is flat: the last
    amplitude acts as the endurance value (life "infinite" below it). Above the first
    amplitude the first segment is extrapolated log-log (floored at one cycle).
    """

    cycles: tuple[float, ...]
    amplitude: tuple[float, ...]
    name: str = "material"
    source: str = ""
    kind: str = "table"

    def __post_init__(self):
        N, S = np.asarray(self.cycles, float), np.asarray(self.amplitude, float)
        if N.size < 2 or N.shape != S.shape:
            raise ValueError(f"S-N table {self.name}: need two or more (cycles, amplitude) pairs")
        if np.any(np.diff(N) <= 0) or np.any(np.diff(S) >= 0) or np.any(N <= 0) or np.any(S <= 0):
            raise ValueError(f"S-N table {self.name}: cycles must increase and amplitudes decrease, all > 0")

    @property
    def _logs(self):
        return np.log10(np.asarray(self.cycles, float)), np.log10(np.asarray(self.amplitude, float))

    @property
    def endurance(self) -> float:
        return float(self.amplitude[-1])

    @property
    def knee_cycles(self) -> float:
        return float(self.cycles[-1])

    def strength(self, N):
        lN, lS = self._logs
        x = np.log10(np.maximum(np.asarray(N, dtype=float), 1.0))
        return (10.0 ** np.interp(x, lN, lS))[()]

    def life(self, S):
        lN, lS = self._logs
        S = np.asarray(S, dtype=float)
        with np.errstate(divide="ignore"):
            x = np.log10(S)
        inside = np.interp(x, lS[::-1], lN[::-1])
        slope = (lN[1] - lN[0]) / (lS[1] - lS[0])  # first segment, for amplitudes above the table
        above = np.maximum(lN[0] + slope * (x - lS[0]), 0.0)
        N = 10.0 ** np.where(x > lS[0], above, inside)
        return np.where(S < self.endurance, np.inf, N)[()]


MINER_RULES = ("haibach", "elementary")


def knee_slope(curve) -> float:
    """The curve's slope k = -Δlog N / Δlog S just above its knee (Shigley: -1/b; a table: its
    last segment).

    >>> round(knee_slope(TableCurve((1e3, 1e6), (400e6, 100e6))), 4)
    4.9829
    """
    if curve.kind == "shigley":
        return -1.0 / curve.b
    lN, lS = curve._logs
    return float(-(lN[-1] - lN[-2]) / (lS[-1] - lS[-2]))


def miner_life(curve, S, rule: str = "haibach"):
    """Cycles to failure at fully reversed amplitude S (Pa) for a Miner damage sum.

    ``elementary``: the curve as it is, no damage below its knee (S < endurance: inf).
    ``haibach`` (modified Miner, Haibach 1970; FKM Guideline 6th ed. §2.4.3): below the knee the
    line continues with slope 2k − 1, N = N_k·(S/S_k)^-(2k−1), k the slope above the knee.

    >>> c = TableCurve((1e3, 1e6), (400e6, 100e6))
    >>> float(miner_life(c, 50e6, "elementary")), round(float(miner_life(c, 50e6)) / 1e6, 3)
    (inf, 500.0)
    """
    if rule not in MINER_RULES:
        raise ValueError(f"miner {rule!r}: {' | '.join(MINER_RULES)}")
    S = np.asarray(S, dtype=float)
    N = curve.life(S)
    if rule == "elementary":
        return N
    k, Nk, Sk = knee_slope(curve), curve.knee_cycles, curve.endurance
    with np.errstate(divide="ignore"):
        below = Nk * (np.maximum(S, 0.0) / Sk) ** -(2 * k - 1)
    return np.where(S < Sk, below, N)[()]


def table_from_material(sn_curve, name: str = "material") -> TableCurve:
    """TableCurve from a :class:`shaftfem.model.SNCurve` (Pa)."""
    return TableCurve(
        cycles=tuple(sn_curve.cycles),
        amplitude=tuple(sn_curve.amplitude),
        name=name,
        source=getattr(sn_curve, "source", ""),
    )


@dataclass(frozen=True)
class SNSpec:
    """What the fatigue stage needs from the S-N choice: a curve per section diameter.

    ``marin_applies``: the Marin factors correct this curve (Shigley) or not (tables are
    taken as the component's curve, as ANSYS does with its default fatigue strength factor 1).
    """

    kind: str
    table: TableCurve | None = None
    marin_applies: bool = True


def sn_spec(sn: str, material, preset_curve=None) -> SNSpec:
    """Resolve FatigueSettings.sn ('shigley', 'material' or a preset name, whose table the input
    stage has put in ``preset_curve``, a :class:`shaftfem.model.SNCurve`)."""
    if sn == "shigley":
        return SNSpec("shigley")
    if sn == "material":
        if material.sn_curve is None:
            raise ValueError(f"fatigue.sn: material: {material.name} has no S-N table")
        return SNSpec("table", table_from_material(material.sn_curve, material.name), marin_applies=False)
    if preset_curve is None:
        raise ValueError(f"fatigue.sn: {sn}: no S-N table given for this preset")
    return SNSpec("table", table_from_material(preset_curve, sn), marin_applies=False)
