"""Parallel keys: DIN 6885-1 dimensions and the bearing length of each key form.

DIN 6885-1 (1968-08), "Drive type fastening without taper action; parallel keys, keyways, deep
pattern": key width b × height h, shaft keyway depth t1 and hub keyway depth t2 by shaft diameter
(the values as tabulated, for instance, in Siemens MD 31.1 (2016) p. 7/3 for d > 38 mm).
Forms: A round ends, B square ends, C one round and one square end; the length that bears load
is l − b (A), l (B), l − b/2 (C). A key's shear fatigue (:func:`key_fatigue`, Shigley 9th ed.).
"""

from __future__ import annotations

from dataclasses import dataclass

from shaftfem.strength.criteria import criterion_fos, langer_fos
from shaftfem.strength.sn import Marin, ShigleyCurve, fatigue_strength_fraction, marin_factors

# (d above mm, d up to mm, b, h, t1, t2), mm
DIN6885_1 = (
    (6, 8, 2, 2, 1.2, 1.0),
    (8, 10, 3, 3, 1.8, 1.4),
    (10, 12, 4, 4, 2.5, 1.8),
    (12, 17, 5, 5, 3.0, 2.3),
    (17, 22, 6, 6, 3.5, 2.8),
    (22, 30, 8, 7, 4.0, 3.3),
    (30, 38, 10, 8, 5.0, 3.3),
    (38, 44, 12, 8, 5.0, 3.3),
    (44, 50, 14, 9, 5.5, 3.8),
    (50, 58, 16, 10, 6.0, 4.3),
    (58, 65, 18, 11, 7.0, 4.4),
    (65, 75, 20, 12, 7.5, 4.9),
    (75, 85, 22, 14, 9.0, 5.4),
    (85, 95, 25, 14, 9.0, 5.4),
    (95, 110, 28, 16, 10.0, 6.4),
    (110, 130, 32, 18, 11.0, 7.4),
    (130, 150, 36, 20, 12.0, 8.4),
    (150, 170, 40, 22, 13.0, 9.4),
    (170, 200, 45, 25, 15.0, 10.4),
    (200, 230, 50, 28, 17.0, 11.4),
)
FORMS = ("A", "B", "C")
DIN_TWO_KEYS_SHARE = 0.75  # DIN 6892: several keys carry as n x 0.75 (FATIGUE-NOTES, method C)


def keys_carrying(n: int) -> float:
    """How many keys' worth of torque n keys of one hub carry, as DIN 6892 counts them: 1 for one
    key, n·φ with φ = 0.75 for more (the standard gives φ for two keys; shaftfem keeps it for
    more, where the fit's scatter only grows). The most loaded key carries T / keys_carrying(n).

    >>> keys_carrying(1), keys_carrying(2)
    (1.0, 1.5)
    """
    return 1.0 if n <= 1 else n * DIN_TWO_KEYS_SHARE


@dataclass(frozen=True)
class KeySize:
    """A DIN 6885-1 key size, m."""

    b: float
    h: float
    t1: float
    t2: float


def din6885_key(d: float) -> KeySize:
    """The DIN 6885-1 key for a shaft of diameter d (m).

    >>> din6885_key(0.032)
    KeySize(b=0.01, h=0.008, t1=0.005, t2=0.0033)
    """
    dmm = d * 1e3
    for lo, hi, b, h, t1, t2 in DIN6885_1:
        if lo < dmm <= hi + 1e-9:
            return KeySize(b / 1e3, h / 1e3, t1 / 1e3, t2 / 1e3)
    raise ValueError(f"DIN 6885-1 covers shaft diameters 6 to 230 mm, not {dmm:g} mm")


def round_ends(b: float, form: str) -> tuple[float, float]:
    """What the round ends take off a key of width b (m) at its start and at its end, DIN 6892:
    b/2 each (form A), none (B), b/2 at the start (C)."""
    return (b / 2 if form in ("A", "C") else 0.0), (b / 2 if form == "A" else 0.0)


def bearing_span(x0: float, x1: float, b: float, form: str) -> tuple[float, float]:
    """The part [a, c] of a key over [x0, x1] (m) that carries load, DIN 6892: the straight part
    between the round ends, l − b (form A, both ends round), l (B, none), l − b/2 (C, the round end
    at x0).

    >>> bearing_span(0.0, 0.040, 0.008, "C")
    (0.004, 0.04)
    """
    start, end = round_ends(b, form)
    return x0 + start, x1 - end


def bearing_length(length: float, b: float, form: str) -> float:
    """The key length that carries load (m): l − b (form A), l (B), l − b/2 (C) (:func:`round_ends`).

    >>> round(bearing_length(0.040, 0.008, "A"), 9), round(bearing_length(0.040, 0.008, "C"), 9)
    (0.032, 0.036)
    """
    start, end = round_ends(b, form)
    return length - (start + end)


def keyseats_under(model, key, x0: float, x1: float) -> list:
    """The keyseats of a key group under a hub seat [x0, x1] (m) that carry its torque: those the
    seat overlaps, the first ``key.n_sharing`` of them in the group's order."""
    seats = [model.shaft.keyseat(n) for n in key.keyseats]
    return [ks for ks in seats if ks.x1 > x0 and ks.x0 < x1][: key.n_sharing]


def key_shares(n: int) -> list[float]:
    """Torque fractions of n keys that share a hub's torque, by the key checks' rule: one key
    carries all (n = 1); of several, the most loaded carries 1/keys_carrying(n) (DIN 6892's φ = 0.75),
    the others the rest equally. Sums to 1.

    >>> [round(s, 4) for s in key_shares(2)]
    [0.6667, 0.3333]
    """
    if n <= 1:
        return [1.0]
    first = 1.0 / keys_carrying(n)
    return [first] + [(1.0 - first) / (n - 1)] * (n - 1)


def key_form(key, keyseat) -> str:
    """The key's form (A, B, C): as given, else A in an end-milled keyseat, B in a sled-runner one."""
    return key.form or ("A" if keyseat.profile == "end-milled" else "B")


def signed_key_torque(model, key, case) -> float:
    """Σ torque (N·m) of the case's loads whose hub seat overlaps the key group's keyseats: the
    torque that crosses those keys into the hub."""
    seats = [model.shaft.keyseat(n) for n in key.keyseats]
    x0, x1 = min(s.x0 for s in seats), max(s.x1 for s in seats)
    return sum(ld.torque for ld in case.loads if ld.x - ld.width / 2 < x1 and ld.x + ld.width / 2 > x0)


def flank_force(model, keyseat, case) -> float:
    """The force per unit bearing length (N/m) the key in ``keyseat`` presses its loaded flank with
    in a case: its share (:func:`key_shares` of the group's carrying keys, in the group's order) of
    the hub's torque as the key checks take it, F = 2·T·share/d, over the key's bearing length
    (:func:`bearing_length`). 0 for a keyseat without a key or one that carries none.
    """
    for key in model.keys:
        if keyseat.name not in key.keyseats:
            continue
        carrying = list(key.keyseats)[: key.n_sharing]
        if keyseat.name not in carrying:
            return 0.0
        share = key_shares(len(carrying))[carrying.index(keyseat.name)]
        d = model.shaft.segment_at(keyseat.x).od
        l_b = bearing_length(keyseat.length, keyseat.width, key_form(key, keyseat))
        return 2 * abs(signed_key_torque(model, key, case)) * share / (d * l_b)
    return 0.0


# ---------------------------------------------------------------- key fatigue


@dataclass(frozen=True)
class KeyFatigue:
    """Key shear fatigue check (Pa): torsional endurance Sse, Ssu = 0.67 Sut, Ssy = 0.577 Sy."""

    fos: float
    fos_yield: float
    Sse: float
    Ssf: float
    Ssu: float
    Ssy: float
    criterion: str
    marin: Marin


def key_fatigue(
    tau_a,
    tau_m,
    material,
    criterion: str = "goodman",
    *,
    surface: str = "cold-drawn",
    reliability: float = 0.5,
    kd: float = 1.0,
    temperature: float | None = None,
    kf_misc: float = 1.0,
    kb: float = 1.0,
    design_life: float = 1.0e6,
) -> KeyFatigue:
    """Fatigue check of a key whose shear stress alternates (τa, τm in Pa).

    Torsional endurance Sse = ka·kb·kc·kd·ke·kf·S'e with kc = 0.59 (eq. 6-26, torsion alone);
    Ssu = 0.67·Sut (section 6-13), Ssy = 0.577·Sy; criteria as :func:`criterion_fos` in
    shear terms. kb defaults to 1: a key is not a rotating round bar, and for keys below
    7.6 mm equivalent diameter eq. 6-20 would give kb > 1 (kb = 1 is conservative).
    Below 1e6 cycles the strength follows Shigley's line with Ssu in place of Sut (approximate).
    """
    marin = marin_factors(
        material.Sut, surface, 0.0, reliability, kd=kd, temperature=temperature, kf_misc=kf_misc, load="torsion", kb=kb
    )
    Ssu, Ssy, Sse = 0.67 * material.Sut, 0.577 * material.Sy, marin.Se
    Ssf = (
        Sse
        if design_life >= 1e6
        else float(ShigleyCurve(Sut=Ssu, Se=Sse, f=fatigue_strength_fraction(material.Sut)).strength(design_life))
    )
    fos = float(criterion_fos(tau_a, tau_m, Ssf, Ssu, Ssy, criterion))
    return KeyFatigue(
        fos=fos,
        fos_yield=float(langer_fos(tau_a, tau_m, Ssy)),
        Sse=Sse,
        Ssf=Ssf,
        Ssu=Ssu,
        Ssy=Ssy,
        criterion=criterion,
        marin=marin,
    )


def key_fatigue_fos(tau_a, tau_m, material, criterion: str = "goodman", **kw) -> float:
    """Safety factor of a key in alternating shear (see :func:`key_fatigue` for keywords)."""
    return key_fatigue(tau_a, tau_m, material, criterion, **kw).fos
