"""Input stage: YAML load-case (and geometry) files -> a validated :class:`shaftfem.model.Model`.

Every problem is collected, not just the first, and reported as one line naming the file
and the key path (``cases.braking.loads[2].x: 950 mm lies outside the shaft (0-880 mm)``).
Values are converted to SI at this edge; nothing downstream sees file units.
"""

from __future__ import annotations

import difflib
import math
from pathlib import Path

import shaftfem.io.materials as materials
import shaftfem.loads.vehicle as vehicle_loads
from shaftfem.io.duty import read_duty
from shaftfem.io.presets import preset, preset_names
from shaftfem.io.reader import PLAUSIBLE, Reader, describe, fmt_mm, join, named_file, show
from shaftfem.io.units import UnitProblem, shown, to_si
from shaftfem.io.vehicle import read_bearing_type, read_sections
from shaftfem.io.yamlfile import read_yaml
from shaftfem.model import (
    Case,
    CyclicProperties,
    Din743Material,
    Din743Settings,
    FatigueSettings,
    Finish,
    Hub,
    InputError,
    Key,
    Keyseat,
    Load,
    Material,
    Model,
    Problem,
    RequiredFos,
    Segment,
    Shaft,
    SNCurve,
    Support,
)
from shaftfem.strength.criteria import CRITERIA
from shaftfem.strength.din743 import CASES as DIN743_CASES
from shaftfem.strength.din743 import CLASSES as DIN743_CLASSES
from shaftfem.strength.keys import FORMS, din6885_key
from shaftfem.strength.sn import specimen_endurance_limit
from shaftfem.strength.strainlife import DAMAGE_PARAMETERS, NOTCH_RULES, UML_MAX_RATIO
from shaftfem.strength.support import FKM_GROUPS

SURFACES = ("ground", "machined", "cold-drawn", "hot-rolled", "as-forged")
PROFILES = ("end-milled", "sled-runner")
NOTCH = ("gradient", "neuber", "full")
FE_TORQUE = ("auto", "contact", "flank", "seat")  # how a keyed hub's torque enters the 3D model (fe.flank)

TOP_KEYS = {
    "name",
    "description",
    "shaft",
    "material",
    "surface",
    "reliability",
    "supports",
    "cases",
    "keys",
    "fatigue",
    "required_fos",
    "notes",
    "vehicle",
    "drivetrain",
    "duty",
    "din743",
}
SHAFT_KEYS = {"name", "description", "segments", "keyseats", "notes"}
SEGMENT_KEYS = {"length", "od", "id", "fillet"}
KEYSEAT_KEYS = {"name", "x", "length", "width", "depth", "angle", "profile", "fillet", "kt", "kts"}
FINISH_KEYS = ("outer", "bore", "keyseat")
SUPPORT_KEYS = {"name", "x", "width", "axial", "type", "slope_limit"}
CASE_KEYS = {"loads", "description"}
LOAD_KEYS = {"name", "x", "width", "force", "torque", "axial", "hub"}
HUB_KEYS = {"od", "length", "friction"}
KEY_KEYS = {
    "name",
    "keyseats",
    "height",
    "material",
    "sharing",
    "hub_depth",
    "standard",
    "hub_material",
    "width",
    "t1",
    "form",
    "fe_torque",
}
KEY_STANDARDS = ("DIN 6885 A", "DIN 6885 B", "DIN 6885 C")
FATIGUE_KEYS = {
    "cycle",
    "rotating",
    "criterion",
    "design_life",
    "sn",
    "notch",
    "kd",
    "kf",
    "temperature",
    "life",
    "damage_parameter",
    "notch_rule",
    "standards",
}
LIFE_METHODS = ("auto", "stress-life", "local-strain")
FOS_KEYS = {"static", "fatigue", "key"}
MATERIAL_KEYS = {
    "name",
    "E",
    "nu",
    "Sut",
    "Sy",
    "density",
    "sn_curve",
    "sources",
    "group",
    "cyclic",
    "din743",
    "basis",
    "minimum",
}
DIN743_MATERIAL_KEYS = {"class", "sigma_B", "sigma_S", "d_B", "source"}
DIN743_KEYS = {"case", "d_eff", "K_V", "hard_surface", "press_fits"}
STANDARDS = ("shigley", "din743")
FINISH_SPEC_KEYS = {"finish", "Rz"}
BASES = ("minimum", "typical", "unstated")  # what a material's Sut and Sy are (model.Material.basis)

DEFAULT_SUPPORT_WIDTH = 0.020  # m
# a shaft's segments: the smallest od at least 1/50 of the largest (beyond, the beam's stiffness
# matrix loses every digit: od 0.05 mm beside 32 mm made the critical-speed quotient negative,
# found by the fuzz corpus); a fillet, where there is one, at least 0.01 mm (below, no mesh)
MAX_OD_RATIO = 50.0
MIN_RADIUS = 1e-5  # m
# floors below which a number is a slip of the units, not a shaft: the beam's slopes grow as
# 1/(E·I), so a fuzzed E of 1.3e-264 MPa gave bearing slopes of 3.3e266 rad (and the strain-life
# estimate a negative ductility), a solid od of 1e-60 mm overflowed; the wall at least MIN_RADIUS
MIN_OD = 1e-3  # m
MIN_E = 1e9  # Pa: below every metal and engineering polymer a shaft is made of (nylon 2-3 GPa)
DEFAULT_LOAD_WIDTH = 0.030  # m


# ------------------------------------------------------------------ geometry
def read_shaft(node, r: Reader, path: str, source: str) -> Shaft | None:
    m = r.mapping(node, path, SHAFT_KEYS, {"segments"})
    if m is None:
        return None
    segs_raw = r.seq(m.get("segments"), join(path, "segments"), min_len=1) if "segments" in m else None
    segments: list[Segment] = []
    ok = segs_raw is not None and len(segs_raw) > 0
    x0 = 0.0
    for i, s in enumerate(segs_raw or []):
        p = join(join(path, "segments"), i)
        sm = r.mapping(s, p, SEGMENT_KEYS, {"length", "od"})
        if sm is None:
            ok = False
            continue
        L = r.num(sm, "length", "length", p, positive=True)
        od = r.num(sm, "od", "length", p, positive=True)
        idd = r.num(sm, "id", "length", p, default=0.0, nonneg=True)
        fil = r.num(sm, "fillet", "length", p, default=0.0, nonneg=True)
        if None in (L, od, idd, fil) or "length" not in sm or "od" not in sm:
            ok = False
            continue
        if idd >= od:
            r.bad(join(p, "id"), f"bore {fmt_mm(idd)} must be smaller than od {fmt_mm(od)}")
            ok = False
            continue
        if idd > 0 and (od - idd) / 2 < MIN_RADIUS - 1e-12:
            r.bad(
                join(p, "id"),
                f"wall {fmt_mm((od - idd) / 2)} (bore {fmt_mm(idd)} in od {fmt_mm(od)}) is below "
                f"{fmt_mm(MIN_RADIUS)}: not a tube (check the units)",
            )
            ok = False
            continue
        segments.append(Segment(x0, L, od, idd, fil))
        x0 += L
    if not ok:
        return None
    big = max(s.od for s in segments)
    for i, b in enumerate(segments):
        if b.od < big / MAX_OD_RATIO:
            r.bad(
                join(join(join(path, "segments"), i), "od"),
                f"od {fmt_mm(b.od)} is less than 1/{MAX_OD_RATIO:g} of the largest ({fmt_mm(big)}): not a step of "
                f"one shaft (check the units)",
            )
            return None
        if b.od < MIN_OD:
            r.bad(
                join(join(join(path, "segments"), i), "od"),
                f"od {fmt_mm(b.od)} is below {fmt_mm(MIN_OD)}: not a shaft this tool checks (check the units)",
            )
            return None
        if 0 < b.fillet < MIN_RADIUS:
            r.bad(
                join(join(join(path, "segments"), i), "fillet"),
                f"fillet {fmt_mm(b.fillet)} is below {fmt_mm(MIN_RADIUS)}: give 0 for a sharp corner (check the units)",
            )
            return None
    for i, b in enumerate(segments):
        step = abs(segments[i - 1].od - b.od) / 2 if i else 0.0
        fp = join(join(join(path, "segments"), i), "fillet")
        if b.fillet > 0 and step == 0:
            r.bad(fp, "there is no step in od into this segment to fillet")
        elif b.fillet > step + 1e-12:
            r.bad(fp, f"shoulder fillet {fmt_mm(b.fillet)} does not fit the {fmt_mm(step)} step")
    shaft = Shaft(str(m.get("name") or Path(source).stem), tuple(segments), (), source)
    keyseats = _read_keyseats(m, r, path, shaft)
    return Shaft(shaft.name, shaft.segments, tuple(keyseats), source) if keyseats is not None else None


def _read_keyseats(m: dict, r: Reader, path: str, shaft: Shaft) -> list[Keyseat] | None:
    if "keyseats" not in m or m["keyseats"] is None:
        return []
    kp = join(path, "keyseats")
    raw = r.seq(m["keyseats"], kp)
    if raw is None:
        return None
    out, ok = [], True
    for i, k in enumerate(raw):
        p = join(kp, i)
        km = r.mapping(k, p, KEYSEAT_KEYS, {"name", "x", "length", "width", "depth"})
        if km is None:
            ok = False
            continue
        name = r.text(km, "name", p)
        vals = dict(
            x=r.num(km, "x", "length", p, nonneg=True),
            length=r.num(km, "length", "length", p, positive=True),
            width=r.num(km, "width", "length", p, positive=True),
            depth=r.num(km, "depth", "length", p, positive=True),
            angle=r.num(km, "angle", "angle", p, default=0.0),
            fillet=r.num(km, "fillet", "length", p, default=0.0, nonneg=True),
            kt=r.num(km, "kt", "dimensionless", p, lo=1.0, hi=10.0),
            kts=r.num(km, "kts", "dimensionless", p, lo=1.0, hi=10.0),
        )
        profile = r.text(km, "profile", p, default="end-milled", choices=PROFILES)
        required = ("x", "length", "width", "depth", "angle", "fillet")
        if (
            name is None
            or profile is None
            or any(vals[q] is None for q in required)
            or any(q in km and vals[q] is None for q in ("kt", "kts"))
        ):
            ok = False
            continue
        ks = Keyseat(name=name, profile=profile, **vals)
        if _check_keyseat(ks, r, p, shaft):
            out.append(ks)
        else:
            ok = False
    if not ok:
        return None
    _check_keyseat_overlaps(out, r, kp, shaft)
    names = [k.name for k in out]
    for i, n in enumerate(names):
        if n in names[:i]:
            r.bad(join(join(kp, i), "name"), f"keyseat name '{n}' is used twice")
    return out


def _check_keyseat(ks: Keyseat, r: Reader, p: str, shaft: Shaft) -> bool:
    L = shaft.length
    if 0 < ks.fillet < MIN_RADIUS:
        r.bad(
            join(p, "fillet"),
            f"fillet {fmt_mm(ks.fillet)} is below {fmt_mm(MIN_RADIUS)}: give 0 for a sharp corner (check the units)",
        )
        return False
    if ks.x0 < -1e-12 or ks.x1 > L + 1e-12:
        r.bad(join(p, "x"), f"keyseat spans {fmt_mm(ks.x0)} to {fmt_mm(ks.x1)}, outside the shaft (0-{L * 1e3:g} mm)")
        return False
    seg = shaft.segment_at(ks.x)
    if ks.x0 < seg.x0 - 1e-12 or ks.x1 > seg.x1 + 1e-12:
        r.bad(
            p,
            f"keyseat ({fmt_mm(ks.x0)} to {fmt_mm(ks.x1)}) overhangs the end of its segment "
            f"({fmt_mm(seg.x0)} to {fmt_mm(seg.x1)})",
        )
        return False
    wall = (seg.od - seg.id) / 2
    if ks.depth >= wall - 1e-12:
        r.bad(join(p, "depth"), f"depth {fmt_mm(ks.depth)} cuts through the {fmt_mm(wall)} wall")
        return False
    if ks.width >= seg.od:
        r.bad(join(p, "width"), f"width {fmt_mm(ks.width)} is not less than the od {fmt_mm(seg.od)}")
        return False
    if ks.profile == "end-milled" and ks.length < ks.width:
        r.bad(join(p, "length"), f"an end-milled keyseat is at least as long as it is wide ({fmt_mm(ks.width)})")
        return False
    if ks.fillet * 2 >= min(ks.width, ks.depth * 2):
        r.bad(
            join(p, "fillet"),
            f"floor fillet {fmt_mm(ks.fillet)} does not fit a {fmt_mm(ks.width)} x {fmt_mm(ks.depth)} keyseat",
        )
        return False
    return True


def _check_keyseat_overlaps(kss: list[Keyseat], r: Reader, kp: str, shaft: Shaft) -> None:
    """Keyseats overlap when their x spans and their angular sectors both intersect."""
    for i, a in enumerate(kss):
        for j in range(i):
            b = kss[j]
            if a.x0 >= b.x1 or b.x0 >= a.x1:
                continue
            gap = abs(math.remainder(a.angle - b.angle, 2 * math.pi))
            od = shaft.segment_at(a.x).od
            half_a, half_b = (math.asin(min(1.0, k.width / od)) for k in (a, b))  # half-angles of the cuts
            if gap < half_a + half_b:
                r.bad(
                    join(kp, i),
                    f"keyseat '{a.name}' overlaps keyseat '{b.name}' "
                    f"(same angular position, {fmt_mm(max(a.x0, b.x0))} to {fmt_mm(min(a.x1, b.x1))})",
                )


# ------------------------------------------------------------------ material
def read_material(node, r: Reader, path: str) -> Material | None:
    if isinstance(node, str):
        try:
            return materials.from_library(node)
        except KeyError:
            hint = difflib.get_close_matches(node.lower(), materials.all_names_and_aliases(), n=1, cutoff=0.5)
            tip = f" (did you mean '{materials.lookup(hint[0])}'?)" if hint else ""
            r.bad(path, f"unknown material '{node}'{tip}; `shaftfem materials` lists the library")
            return None
    m = r.mapping(node, path, MATERIAL_KEYS, {"E", "nu", "Sut", "Sy", "density"})
    if m is None:
        return None
    E = r.num(m, "E", "stress", path, positive=True)
    if E is not None and E < MIN_E:
        r.bad(
            join(path, "E"),
            f"Young's modulus {show(m['E'], 'stress')} is implausibly small for a shaft material (below "
            f"{MIN_E / 1e6:g} MPa; steel is about 200000 MPa): check the units",
        )
        E = None
    nu = r.num(m, "nu", "dimensionless", path, lo=0.0, hi=0.4999)
    Sut = r.num(m, "Sut", "stress", path, positive=True)
    Sy = r.num(m, "Sy", "stress", path, positive=True)
    rho = r.num(m, "density", "density", path, positive=True)
    sn = _read_sn_curve(m.get("sn_curve"), r, join(path, "sn_curve")) if "sn_curve" in m else None
    cyc = (
        read_cyclic(m["cyclic"], r, join(path, "cyclic"), "given inline in the load-case file")
        if "cyclic" in m
        else None
    )
    if None in (E, nu, Sut, Sy, rho) or ("sn_curve" in m and sn is None) or ("cyclic" in m and cyc is None):
        return None
    if Sy > Sut:
        r.bad(join(path, "Sy"), f"yield strength {Sy / 1e6:g} MPa exceeds the ultimate {Sut / 1e6:g} MPa")
        return None
    if cyc is not None and cyc.sigma_f < (floor := float(specimen_endurance_limit(Sut))):
        # the strain-life curve's stress at one reversal below the S-N line's S'e: no curve through the knee
        r.bad(
            join(join(path, "cyclic"), "sigma_f"),
            f"fatigue strength coefficient {cyc.sigma_f / 1e6:.4g} MPa is below the endurance limit S'e "
            f"{floor / 1e6:.4g} MPa (Shigley eq. 6-8): sigma_f is the fatigue strength at one reversal",
        )
        return None
    if cyc is None and Sut / E >= UML_MAX_RATIO:
        # the local strain approach would estimate the cyclic constants from Sut: ψ ≤ 0, no ductility
        r.bad(
            join(path, "E"),
            f"Sut/E {Sut / E:.4g} ({Sut / 1e6:g} MPa / {E / 1e6:g} MPa) lies beyond the uniform material law "
            f"(Bäumel & Seeger 1990: ψ = 1.375 − 125·Sut/E ≤ 0 from {UML_MAX_RATIO:.4g}) that estimates the "
            "cyclic constants: give material.cyclic, or check E",
        )
        return None
    group = r.text(m, "group", path, default="steel", choices=tuple(FKM_GROUPS))
    din = read_din743_material(m["din743"], r, join(path, "din743")) if "din743" in m else None
    if group is None or ("din743" in m and din is None):
        return None
    srcs = m.get("sources") if isinstance(m.get("sources"), dict) else {"all": "given inline in the load-case file"}
    basis = r.text(m, "basis", path, default="unstated", choices=BASES)
    minimum, min_src = _read_minimum(m, r, path, Sut, Sy) if "minimum" in m else (None, "")
    if basis is None or ("minimum" in m and minimum is None):
        return None
    if minimum is not None and basis == "minimum":
        r.bad(
            join(path, "minimum"),
            "a material whose values are the specified minimum (basis: minimum) has no "
            "other minimum: give basis: typical",
        )
        return None
    return Material(
        str(m.get("name", "inline material")),
        E,
        nu,
        Sut,
        Sy,
        rho,
        srcs,
        sn,
        group=group,
        cyclic=cyc,
        din743=din,
        basis="typical" if minimum is not None and basis == "unstated" else basis,
        minimum=minimum,
        minimum_source=min_src,
    )


def _read_minimum(m: dict, r: Reader, path: str, Sut: float, Sy: float):
    """``minimum: {Sut, Sy, source}`` of an inline material: (Sut, Sy) Pa and the source, or (None, "")."""
    p = join(path, "minimum")
    mn = r.mapping(m["minimum"], p, {"Sut", "Sy", "source"}, {"Sut", "Sy"})
    if mn is None:
        return None, ""
    su, sy = r.num(mn, "Sut", "stress", p, positive=True), r.num(mn, "Sy", "stress", p, positive=True)
    if su is None or sy is None:
        return None, ""
    for q, v, typ in (("Sut", su, Sut), ("Sy", sy, Sy)):
        if v > typ + 1e-6:
            r.bad(join(p, q), f"the minimum {v / 1e6:g} MPa lies above the material's own {typ / 1e6:g} MPa")
            return None, ""
    if sy > su:
        r.bad(join(p, "Sy"), f"minimum yield {sy / 1e6:g} MPa exceeds the minimum ultimate {su / 1e6:g} MPa")
        return None, ""
    return (su, sy), str(mn.get("source", "given inline in the load-case file"))


CYCLIC_KEYS = ("K_prime", "n_prime", "sigma_f", "b", "eps_f", "c")


def read_cyclic(node, r: Reader, path: str, default_source: str) -> CyclicProperties | None:
    """``cyclic: {K_prime, n_prime, sigma_f, b, eps_f, c[, source]}``: all six constants (MPa for K′
    and σ′f), each in its physical range: K′, σ′f > 0, 0 < n′ < 1, −1 < b < 0, ε′f > 0, −2 < c < 0."""
    m = r.mapping(node, path, set(CYCLIC_KEYS) | {"source"}, set(CYCLIC_KEYS))
    if m is None or any(k not in m for k in CYCLIC_KEYS):
        return None
    K = r.num(m, "K_prime", "stress", path, positive=True)
    sf = r.num(m, "sigma_f", "stress", path, positive=True)
    n = _open(r, m, "n_prime", path, 0.0, 1.0, "the cyclic strain-hardening exponent n' lies between 0 and 1")
    b = _open(r, m, "b", path, -1.0, 0.0, "the fatigue strength exponent b is negative (above -1)")
    ef = r.num(m, "eps_f", "dimensionless", path, positive=True, hi=10.0)
    c = _open(r, m, "c", path, -2.0, 0.0, "the fatigue ductility exponent c is negative (above -2)")
    if None in (K, sf, n, b, ef, c):
        return None
    src = m.get("source", default_source)
    return CyclicProperties(K, n, sf, b, ef, c, str(src))


def _open(r: Reader, m: dict, key: str, path: str, lo: float, hi: float, why: str):
    """A dimensionless number strictly between lo and hi, or None (one line: ``why``)."""
    v = r.num(m, key, "dimensionless", path)
    if v is None:
        return None
    if not lo < v < hi:
        r.bad(join(path, key), f"{why}, got {v:g}")
        return None
    return v


def read_din743_material(node, r: Reader, path: str) -> Din743Material | None:
    """``material.din743: {class, sigma_B, sigma_S, d_B}``: DIN 743-3 data, every key required."""
    m = r.mapping(node, path, DIN743_MATERIAL_KEYS, {"class", "sigma_B", "sigma_S", "d_B"})
    if m is None:
        return None
    cls = r.text(m, "class", path, choices=DIN743_CLASSES)
    sB = r.num(m, "sigma_B", "stress", path, positive=True)
    sS = r.num(m, "sigma_S", "stress", path, positive=True)
    dB = r.num(m, "d_B", "length", path, positive=True)
    if None in (cls, sB, sS, dB) or not {"class", "sigma_B", "sigma_S", "d_B"} <= set(m):
        return None
    if sS > sB:
        r.bad(join(path, "sigma_S"), f"yield strength {sS / 1e6:g} MPa exceeds the tensile strength {sB / 1e6:g} MPa")
        return None
    if dB > 0.5:
        r.bad(join(path, "d_B"), f"{fmt_mm(dB)}: DIN 743-2's K1 is given up to 500 mm")
        return None
    return Din743Material(cls, sB, sS, dB, str(m.get("source", "given inline in the load-case file")))


def _read_sn_curve(node, r: Reader, path: str) -> SNCurve | None:
    m = r.mapping(node, path, {"cycles", "amplitude", "source"}, {"cycles", "amplitude"})
    if m is None or "cycles" not in m or "amplitude" not in m:
        return None
    N = r.seq(m["cycles"], join(path, "cycles"), 2)
    S = r.seq(m["amplitude"], join(path, "amplitude"), 2)
    if N is None or S is None:
        return None
    if len(N) != len(S):
        r.bad(path, f"cycles has {len(N)} entries, amplitude {len(S)}: they must pair up")
        return None
    try:
        Nv = [to_si(v, "dimensionless") for v in N]
        Sv = [to_si(v, "stress") for v in S]
    except UnitProblem as e:
        r.bad(path, str(e))
        return None
    if any(b <= a for a, b in zip(Nv, Nv[1:])) or min(Nv) <= 0:
        r.bad(join(path, "cycles"), "must be positive and strictly increasing")
        return None
    if any(b > a for a, b in zip(Sv, Sv[1:])) or min(Sv) <= 0:
        r.bad(join(path, "amplitude"), "must be positive and not increase with cycles")
        return None
    return SNCurve(tuple(Nv), tuple(Sv), str(m.get("source", "")))


# ------------------------------------------------------------------ supports, loads, cases
def _inside(x: float, L: float) -> bool:
    return -1e-12 <= x <= L + 1e-12


def read_supports(node, r: Reader, L: float | None) -> list[Support] | None:
    raw = r.seq(node, "supports")
    if raw is None:
        return None
    out, ok = [], True
    for i, s in enumerate(raw):
        p = join("supports", i)
        sm = r.mapping(s, p, SUPPORT_KEYS, {"name", "x"})
        if sm is None:
            ok = False
            continue
        name = r.text(sm, "name", p)
        x = r.num(sm, "x", "length", p)
        w = r.num(sm, "width", "length", p, default=DEFAULT_SUPPORT_WIDTH, positive=True)
        axial = r.flag(sm, "axial", p, False)
        btype = read_bearing_type(sm, p, r)
        slope = r.num(sm, "slope_limit", "angle", p, positive=True)
        if None in (name, x, w) or ("type" in sm and btype is None) or ("slope_limit" in sm and slope is None):
            ok = False
            continue
        if L is not None and not _inside(x, L):
            r.bad(join(p, "x"), f"{fmt_mm(x)} lies outside the shaft (0-{L * 1e3:g} mm)")
            ok = False
            continue
        out.append(Support(name, x, w, axial, btype, slope))
    if not ok:
        return None
    if len(out) < 2:
        r.bad("supports", f"a shaft needs at least two supports (bearings), got {len(out)}")
        return None
    for i, s in enumerate(out):
        for t in out[:i]:
            if s.name == t.name:
                r.bad(join(join("supports", i), "name"), f"support name '{s.name}' is used twice")
            elif abs(s.x - t.x) < 1e-9:
                r.bad(join(join("supports", i), "x"), f"support '{s.name}' sits at the same x as '{t.name}'")
    return out


def _read_force(lm: dict, r: Reader, p: str):
    if "force" not in lm:
        return 0.0, 0.0
    f = lm["force"]
    if isinstance(f, (int, float, str)) and not isinstance(f, bool):
        f = [f, 0]
    if not isinstance(f, list) or len(f) != 2:
        r.bad(join(p, "force"), f"expected [Fy, Fz] in N, got {describe(f)}")
        return None
    try:
        F = to_si(f[0], "force"), to_si(f[1], "force")
    except UnitProblem as e:
        r.bad(join(p, "force"), str(e))
        return None
    if max(abs(F[0]), abs(F[1])) > PLAUSIBLE["force"]:
        r.bad(join(p, "force"), f"{f} N is implausibly large for a shaft")
        return None
    return F


def read_load(node, r: Reader, p: str, L: float | None) -> Load | None:
    lm = r.mapping(node, p, LOAD_KEYS, {"name", "x"})
    if lm is None:
        return None
    name = r.text(lm, "name", p)
    x = r.num(lm, "x", "length", p)
    w = r.num(lm, "width", "length", p, default=DEFAULT_LOAD_WIDTH, positive=True)
    T = r.num(lm, "torque", "torque", p, default=0.0)
    Fx = r.num(lm, "axial", "force", p, default=0.0)
    F = _read_force(lm, r, p)
    hub = _read_hub(lm["hub"], r, join(p, "hub"), w) if "hub" in lm else None
    if None in (name, x, w, T, Fx, F) or ("hub" in lm and hub is None):
        return None
    if L is not None and not _inside(x, L):
        r.bad(join(p, "x"), f"{fmt_mm(x)} lies outside the shaft (0-{L * 1e3:g} mm)")
        return None
    return Load(name, x, w, F[0], F[1], Fx, T, hub)


def _read_hub(node, r: Reader, p: str, width: float) -> Hub | None:
    """``hub: {od, length, friction}``: the hub's outer diameter, its bore length (default the load's
    seat width) and the friction coefficient between key, keyseat and bore (default 0)."""
    hm = r.mapping(node, p, HUB_KEYS, {"od"})
    if hm is None:
        return None
    od = r.num(hm, "od", "length", p, positive=True)
    length = r.num(hm, "length", "length", p, default=width, positive=True)
    mu = r.num(hm, "friction", "dimensionless", p, default=0.0, lo=0.0, hi=1.0)
    if None in (od, length, mu) or "od" not in hm:
        return None
    return Hub(od, length, mu)


def _check_torque_balance(case: Case, r: Reader, p: str) -> None:
    Ts = [ld.torque for ld in case.loads]
    total = sum(Ts)
    scale = max([abs(t) for t in Ts] + [0.0])
    if scale == 0 or abs(total) <= 1e-6 * scale:
        return
    given = ", ".join(f"{ld.name} {ld.torque:+g}" for ld in case.loads if ld.torque != 0)
    r.bad(
        join(p, "loads"),
        f"torques do not balance: they sum to {total:+g} N·m ({given}); "
        f"a torque of {-total:+g} N·m is missing: give the load that reacts it "
        f"(wheel, sprocket, disc) its torque",
    )


def read_cases(node, r: Reader, L: float | None, generated: dict | None = None) -> dict | None:
    """The explicit ``cases`` over the ``generated`` ones (a name given in both: the explicit case)."""
    generated = generated or {}
    cm = {} if node is None else r.mapping(node, "cases", set(node) if isinstance(node, dict) else set())
    if cm is None:
        return None
    if not cm and not generated:
        r.bad("cases", "no load cases given")
        return None
    out, ok = {n: c for n, c in generated.items() if n not in cm}, True
    seats: dict[str, tuple[float, float, str]] = {}
    for c in out.values():
        for ld in c.loads:
            seats.setdefault(ld.name, (ld.x, ld.width, f"the generated case {c.name}"))
    for cname, c in cm.items():
        p = join("cases", cname)
        cc = r.mapping(c, p, CASE_KEYS, {"loads"})
        if cc is None or "loads" not in cc:
            ok = False
            continue
        raw = r.seq(cc["loads"], join(p, "loads"), 1)
        if raw is None:
            ok = False
            continue
        loads = []
        for i, ld in enumerate(raw):
            lp = join(join(p, "loads"), i)
            load = read_load(ld, r, lp, L)
            if load is None:
                ok = False
                continue
            prev = seats.get(load.name)
            if prev and (abs(prev[0] - load.x) > 1e-9 or abs(prev[1] - load.width) > 1e-9):
                r.bad(
                    lp,
                    f"load '{load.name}' sits at x {fmt_mm(load.x)}, width {fmt_mm(load.width)}, but at "
                    f"{fmt_mm(prev[0])}, {fmt_mm(prev[1])} in {prev[2]}: a name means one hub seat",
                )
                ok = False
            elif prev and len(prev) > 3 and prev[3] != load.hub and load.hub is not None and prev[3] is not None:
                r.bad(join(lp, "hub"), f"load '{load.name}' has another hub in {prev[2]}: a name means one hub")
                ok = False
            seats.setdefault(load.name, (load.x, load.width, p, load.hub))
            if any(o.name == load.name for o in loads):
                r.bad(join(lp, "name"), f"load name '{load.name}' is used twice in this case")
                ok = False
            loads.append(load)
        case = Case(str(cname), tuple(loads), str(cc.get("description", "")))
        if len(loads) == len(raw):
            _check_torque_balance(case, r, p)
        out[str(cname)] = case
    if not ok:
        return None
    # a hub's geometry belongs to its seat: given in one case, it holds in every case
    hubs = {ld.name: ld.hub for c in out.values() for ld in c.loads if ld.hub is not None}
    return {
        n: Case(
            c.name,
            tuple(Load(ld.name, ld.x, ld.width, ld.Fy, ld.Fz, ld.Fx, ld.torque, hubs.get(ld.name)) for ld in c.loads),
            c.description,
        )
        for n, c in out.items()
    }


def _check_hubs(cases: dict, shaft: Shaft, keys, r: Reader) -> None:
    """A hub's bore is the shaft's diameter at its seat: its od must be larger; a key whose hub torque
    is to enter by contact (fe_torque: contact) needs its hub's geometry."""
    done = set()
    for cname, case in cases.items():
        for i, ld in enumerate(case.loads):
            if ld.hub is None or ld.name in done:
                continue
            done.add(ld.name)
            d = shaft.segment_at(ld.x).od
            if ld.hub.od <= d + 1e-9:
                r.bad(
                    join(join(join("cases", cname), "loads"), i) + ".hub.od",
                    f"hub od {fmt_mm(ld.hub.od)} is not larger than the shaft's {fmt_mm(d)} at its seat",
                )
    for i, k in enumerate(keys):
        if k.fe_torque != "contact":
            continue
        seats = [shaft.keyseat(n) for n in k.keyseats]
        x0, x1 = min(q.x0 for q in seats), max(q.x1 for q in seats)
        if not any(
            ld.hub is not None and ld.x - ld.width / 2 < x1 and ld.x + ld.width / 2 > x0
            for c in cases.values()
            for ld in c.loads
        ):
            r.bad(
                join(join("keys", i), "fe_torque"),
                "contact needs the hub's geometry: give the hub's load hub: {od, length}",
            )


# ------------------------------------------------------------------ keys, fatigue, fos
def read_keys(node, r: Reader, shaft: Shaft | None, notes: list | None = None) -> list[Key] | None:
    """Key groups; ``standard: DIN 6885 A|B|C`` fills b, h, t1 from DIN 6885-1 for the keyseats'
    diameter (explicit height/width/t1 override), and the keyseats must fit the key."""
    raw = r.seq(node, "keys")
    if raw is None:
        return None
    out, ok = [], True
    names = {k.name: k for k in shaft.keyseats} if shaft else {}
    for i, k in enumerate(raw):
        p = join("keys", i)
        km = r.mapping(k, p, KEY_KEYS, {"name", "keyseats", "material"})
        if km is None:
            ok = False
            continue
        name = r.text(km, "name", p)
        std = r.text(km, "standard", p, choices=KEY_STANDARDS)
        h = r.num(km, "height", "length", p, positive=True)
        b = r.num(km, "width", "length", p, positive=True)
        t1 = r.num(km, "t1", "length", p, positive=True)
        t2 = r.num(km, "hub_depth", "length", p, positive=True)
        form = r.text(km, "form", p, choices=FORMS)
        fe_torque = r.text(km, "fe_torque", p, default="auto", choices=FE_TORQUE)
        sharing = km.get("sharing")  # None: every key of the group, as DIN 6892 counts them
        mat = read_material(km["material"], r, join(p, "material")) if "material" in km else None
        hub = read_material(km["hub_material"], r, join(p, "hub_material")) if "hub_material" in km else None
        kss = r.seq(km.get("keyseats"), join(p, "keyseats"), 1) if "keyseats" in km else None
        if "height" not in km and "standard" not in km:
            r.bad(join(p, "height"), "missing required key (or a standard: DIN 6885 A|B|C to take it from)")
        given = [
            q
            for q in ("standard", "height", "width", "t1", "hub_depth", "form", "hub_material", "fe_torque")
            if q in km
        ]
        if (
            None in (name, mat, kss)
            or not kss
            or any(
                {
                    "standard": std,
                    "height": h,
                    "width": b,
                    "t1": t1,
                    "hub_depth": t2,
                    "form": form,
                    "hub_material": hub,
                    "fe_torque": fe_torque,
                }[q]
                is None
                for q in given
            )
            or ("height" not in km and std is None)
        ):
            ok = False
            continue
        if not all(isinstance(n, str) for n in kss):
            r.bad(join(p, "keyseats"), "expected a list of keyseat names")
            ok = False
            continue
        if shaft is None:
            continue
        for j, n in enumerate(kss):
            if n not in names:
                hint = difflib.get_close_matches(str(n), list(names), n=1, cutoff=0.5)
                tip = f" (did you mean '{hint[0]}'?)" if hint else f" (the shaft has: {', '.join(names) or 'none'})"
                r.bad(join(join(p, "keyseats"), j), f"no keyseat named '{n}'{tip}")
                ok = False
        if not ok:
            continue
        seats = [names[n] for n in kss]
        if len({(s.width, s.length, s.depth) for s in seats}) > 1:
            r.bad(join(p, "keyseats"), "the keyseats of one key group must have the same width, length and depth")
            ok = False
            continue
        seat = seats[0]
        d = shaft.segment_at(seat.x).od
        try:
            din = din6885_key(d)
        except ValueError:
            din = None
        if std is not None and din is None:
            r.bad(join(p, "standard"), f"DIN 6885-1 covers shaft diameters 6 to 230 mm, not {fmt_mm(d)}")
            ok = False
            continue
        if std is not None:
            h = h if h is not None else din.h
            b = b if b is not None else din.b
            t1 = t1 if t1 is not None else din.t1
            form = form or std[-1]
        for q, v, have, what in (("width", b, seat.width, "wide"), ("t1", t1, seat.depth, "deep")):
            if v is not None and abs(v - have) > 1e-9:
                src = (
                    ""
                    if q in km
                    else f" (DIN 6885-1 for d {fmt_mm(d)}: {din.b * 1e3:g} × {din.h * 1e3:g}, t1 {din.t1 * 1e3:g} mm)"
                )
                r.bad(
                    join(p, q if q in km else "standard"),
                    f"keyseat '{seat.name}' is {fmt_mm(have)} {what}, "
                    f"the key {fmt_mm(v)}{src}: the key must fit its keyseat",
                )
                ok = False
        if not ok:
            continue
        if h <= seat.depth:
            r.bad(join(p, "height"), f"key height {fmt_mm(h)} does not stand out of its {fmt_mm(seat.depth)} keyseat")
            ok = False
            continue
        if din is not None and notes is not None and (abs(seat.width - din.b) > 1e-9 or abs(h - din.h) > 1e-9):
            what = (
                f"a {std} {seat.width * 1e3:g} × {h * 1e3:g} key"
                if std
                else f"a {seat.width * 1e3:g} × {h * 1e3:g} key"
            )
            notes.append(
                f"keys[{i}] ({name}): {what} in a {d * 1e3:g} mm shaft is not the DIN 6885-1 key for "
                f"that diameter ({din.b * 1e3:g} × {din.h * 1e3:g}, t1 {din.t1 * 1e3:g} mm)"
            )
        if sharing is not None and (
            not isinstance(sharing, int) or isinstance(sharing, bool) or not 1 <= sharing <= len(kss)
        ):
            what = (
                f"{sharing} keys cannot share the torque of a group of {len(kss)}"
                if isinstance(sharing, int) and not isinstance(sharing, bool) and sharing > len(kss)
                else f"got {describe(sharing)}"
            )
            r.bad(
                join(p, "sharing"),
                f"{what}: how many of the group's keys share the torque, a whole number "
                f"from 1 to {len(kss)} (default all of them, as DIN 6892 counts them)",
            )
            ok = False
            continue
        out.append(Key(name, tuple(kss), h, mat, sharing, t2, std, form, hub, t1, fe_torque))
    return out if ok else None


def _sn_choices() -> tuple[str, ...]:
    return ("shigley", "material", *preset_names())


def read_fatigue(node, r: Reader, cases: dict | None) -> FatigueSettings | None:
    m = r.mapping(node, "fatigue", FATIGUE_KEYS)
    if m is None:
        return None
    cyc = m.get("cycle", "all")  # the default: search every case
    if cyc == "all":
        cyc, ok = None, True
    else:
        cyc = r.seq([cyc] if isinstance(cyc, str) else cyc, "fatigue.cycle", 1)
        ok = cyc is not None
    if cyc is not None and cases is not None:
        for i, c in enumerate(cyc):
            if str(c) not in cases:
                hint = difflib.get_close_matches(str(c), list(cases), n=1, cutoff=0.5)
                tip = f"did you mean '{hint[0]}'? " if hint else ""
                r.bad(f"fatigue.cycle[{i}]", f"no case named '{c}' ({tip}cases: {', '.join(cases)})")
                ok = False
    crit = r.text(m, "criterion", "fatigue", default="goodman", choices=CRITERIA)
    notch = r.text(m, "notch", "fatigue", default="gradient", choices=NOTCH)
    sn = r.text(m, "sn", "fatigue", default="shigley", choices=_sn_choices())
    life = r.num(m, "design_life", "dimensionless", "fatigue", default=1e6, lo=1.0, hi=1e12)
    kd = r.num(m, "kd", "dimensionless", "fatigue", default=1.0, lo=0.01, hi=1.5)
    kf = r.num(m, "kf", "dimensionless", "fatigue", default=1.0, lo=0.01, hi=1.0)
    temp = r.num(m, "temperature", "temperature", "fatigue", lo=-100, hi=600)
    rot = r.flag(m, "rotating", "fatigue", True)
    method = r.text(m, "life", "fatigue", default="auto", choices=LIFE_METHODS)
    dp = r.text(m, "damage_parameter", "fatigue", default="swt", choices=DAMAGE_PARAMETERS)
    rule = r.text(m, "notch_rule", "fatigue", default="neuber", choices=NOTCH_RULES)
    if not ok or None in (crit, notch, sn, life, kd, kf, method, dp, rule) or ("temperature" in m and temp is None):
        return None
    table = preset(sn) if sn not in ("shigley", "material") else None
    states = None if cyc is None else tuple(str(c) for c in cyc)
    return FatigueSettings(
        states, rot, crit, life, sn, notch, kd, kf, temp, table, life=method, damage_parameter=dp, notch_rule=rule
    )


def _finish_spec(parent: dict, key: str, r: Reader, parent_path: str):
    """One surface's finish ``parent[key]``: a name, or ``{finish, Rz}`` (Rz in µm; absent: the
    finish's stated default). Returns (finish, Rz in m or None), or None (problem recorded)."""
    node = parent[key]
    if not isinstance(node, dict):
        v = r.text(parent, key, parent_path, choices=SURFACES)
        return None if v is None else (v, None)
    path = join(parent_path, key)
    sm = r.mapping(node, path, FINISH_SPEC_KEYS, {"finish"})
    if sm is None or "finish" not in sm:
        return None
    fin = r.text(sm, "finish", path, choices=SURFACES)
    rz = r.num(sm, "Rz", "roughness", path, positive=True)
    if fin is None or ("Rz" in sm and rz is None):
        return None
    return fin, rz


def read_surface(m: dict, r: Reader):
    """``surface:`` one finish for every surface (a name or ``{finish, Rz}``), or {outer, bore,
    keyseat}, each a name or ``{finish, Rz}`` (each defaults to machined).

    Returns the Finish (None: a problem recorded).
    """
    node = m.get("surface", "machined")
    if not isinstance(node, dict) or "finish" in node or "Rz" in node:
        spec = _finish_spec({"surface": node}, "surface", r, "")
        return None if spec is None else Finish.everywhere(*spec)
    sm = r.mapping(node, "surface", set(FINISH_KEYS))
    if sm is None:
        return None
    specs = {k: _finish_spec(sm, k, r, "surface") if k in sm else ("machined", None) for k in FINISH_KEYS}
    if None in specs.values():
        return None
    return Finish(*(specs[k][0] for k in FINISH_KEYS), *(specs[k][1] for k in FINISH_KEYS))


def read_standards(node, r: Reader) -> tuple[str, ...] | None:
    """``fatigue.standards``: the assessments reported, the first governs the verdict (default [shigley])."""
    if not isinstance(node, dict) or "standards" not in node:
        return ("shigley",)
    raw = node["standards"]
    raw = [raw] if isinstance(raw, str) else raw
    seq = r.seq(raw, "fatigue.standards", 1)
    if seq is None or not seq:
        return None
    out = []
    for i in range(len(seq)):
        val = r.choice(dict(enumerate(seq)), i, "fatigue.standards", STANDARDS, None)
        if val is None:
            return None
        if val in out:
            r.bad(f"fatigue.standards[{i}]", f"'{val}' is listed twice")
            return None
        out.append(val)
    return tuple(out)


def read_din743(node, r: Reader, cases: dict | None) -> Din743Settings | None:
    """``din743: {case, d_eff, K_V, hard_surface, press_fits}`` (DIN 743 settings; see model.Din743Settings)."""
    m = r.section(node, "din743", DIN743_KEYS)
    if m is None:
        return None
    case = m.get("case", 2)
    if isinstance(case, bool) or case not in DIN743_CASES:
        r.bad(
            "din743.case",
            f"{case!r}: DIN 743-1 section 4.3 has the mean-stress cases 1 (the mean stays as the "
            "load grows) and 2 (mean and amplitude grow together)",
        )
        case = None
    d_eff = r.num(m, "d_eff", "length", "din743", positive=True)
    K_V = r.num(m, "K_V", "dimensionless", "din743", default=1.0, lo=1.0, hi=3.0)
    hard = r.flag(m, "hard_surface", "din743", False)
    fits = r.seq(m["press_fits"], "din743.press_fits") if "press_fits" in m else []
    ok = None not in (case, K_V, fits) and not ("d_eff" in m and d_eff is None)
    if d_eff is not None and d_eff > 0.5:
        r.bad("din743.d_eff", f"{fmt_mm(d_eff)}: DIN 743-2's K1 is given up to 500 mm")
        ok = False
    hubs = {ld.name for c in (cases or {}).values() for ld in c.loads}
    for i, n in enumerate(fits or []):
        if not isinstance(n, str) or (cases is not None and n not in hubs):
            hint = difflib.get_close_matches(str(n), sorted(hubs), n=1, cutoff=0.5)
            tip = f" (did you mean '{hint[0]}'?)" if hint else f" (loads: {', '.join(sorted(hubs)) or 'none'})"
            r.bad(f"din743.press_fits[{i}]", f"no load named {n!r}: a press fit is the seat of a load (hub){tip}")
            ok = False
    if not ok:
        return None
    return Din743Settings(case=case, d_eff=d_eff, K_V=K_V, hard_surface=hard, press_fits=tuple(fits or ()))


def read_required_fos(node, r: Reader) -> RequiredFos | None:
    m = r.mapping(node, "required_fos", FOS_KEYS)
    if m is None:
        return None
    vals = {k: r.num(m, k, "dimensionless", "required_fos", default=1.5, lo=0.5, hi=100) for k in FOS_KEYS}
    return None if None in vals.values() else RequiredFos(**vals)


# ------------------------------------------------------------------ the whole file
def _load_shaft(node, base: Path, label: str, r: Reader):
    """Inline mapping, or a path relative to the load-case file. Returns (Shaft|None, problems)."""
    if isinstance(node, str):
        gpath = named_file(base, node)
        if gpath is None:
            r.bad("shaft", f"geometry file {shown(node)} not found (looked in {base.resolve()})")
            return None
        glabel = _label(gpath)
        try:
            data = read_yaml(gpath, glabel)
        except InputError as e:
            r.problems += e.problems
            return None
        gr = Reader(glabel)
        shaft = read_shaft(data, gr, "", str(gpath))
        r.problems += gr.problems
        return shaft
    return read_shaft(node, r, "shaft", r.label)


def _label(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _generated_cases(m: dict, r: Reader, base: Path, L: float | None):
    """Cases from the vehicle/drivetrain sections (shaftfem.loads.vehicle), problems at their keys.

    Returns (cases {name: Case}, notes, Vehicle, Drivetrain); the typed sections also feed the
    critical-speed check and the life in hours of racing.
    """
    if "vehicle" not in m and "drivetrain" not in m:
        return {}, [], None, None
    n0 = len(r.problems)
    v, d = read_sections(m.get("vehicle"), m.get("drivetrain"), r, base, L)
    if len(r.problems) > n0 or v is None or d is None:
        return {}, [], None, None
    generated, notes, problems = vehicle_loads.generate(v, d)
    for path, msg in problems:
        r.bad(path, msg)
    return vehicle_loads.cases(generated), list(notes), v, d


def parse_model(data, path: Path, label: str | None = None) -> Model:
    """Validate parsed YAML of a load-case file; raise InputError listing every problem."""
    label = label or _label(path)
    r = Reader(label)
    m = r.mapping(data, "", TOP_KEYS, {"shaft", "material", "supports"})
    if m is None:
        raise InputError(r.problems)
    base = path.parent
    shaft = _load_shaft(m["shaft"], base, label, r) if "shaft" in m else None
    L = shaft.length if shaft else None
    gen_cases, notes, veh, drv = _generated_cases(m, r, base, L)
    has_vehicle = "vehicle" in m or "drivetrain" in m
    if "cases" not in m and not has_vehicle:
        r.bad("cases", "missing required key (or a vehicle: section to generate them)")
    material = read_material(m["material"], r, "material") if "material" in m else None
    supports = read_supports(m["supports"], r, L) if "supports" in m else None
    cases = read_cases(m.get("cases"), r, L, gen_cases) if ("cases" in m or gen_cases) else None
    keys = read_keys(m["keys"], r, shaft, notes) if m.get("keys") is not None else []
    raw = m.get("cases")
    case_names = (
        cases if cases is not None else ({**gen_cases, **raw} if isinstance(raw, dict) else (gen_cases or None))
    )
    fatigue = read_fatigue(m["fatigue"], r, case_names) if "fatigue" in m else None
    fos = read_required_fos(m["required_fos"], r) if "required_fos" in m else RequiredFos()
    duty = read_duty(m["duty"], r, cases, base) if "duty" in m else None
    if fatigue is not None and fatigue.sn == "material" and material is not None and material.sn_curve is None:
        r.bad(
            "fatigue.sn",
            f"'material' takes the material's S-N table, and {material.name} has none "
            f"(give material.sn_curve, or sn: {', '.join(c for c in _sn_choices() if c != 'material')})",
        )
    finish = read_surface(m, r)
    reliability = r.num(m, "reliability", "dimensionless", "", default=0.99, lo=0.5, hi=0.999999)
    standards = read_standards(m.get("fatigue"), r)
    din743 = read_din743(m["din743"], r, cases) if "din743" in m else None
    if standards and "din743" in standards and material is not None and material.din743 is None:
        r.bad(
            "material",
            f"fatigue.standards lists din743, but {material.name!r} has no DIN 743-3 data: give "
            "material.din743: {class, sigma_B, sigma_S, d_B} inline, or a library steel that has "
            "them (`shaftfem materials`)",
        )
    if shaft is not None and cases is not None and keys is not None:
        _check_hubs(cases, shaft, keys, r)
    if r.problems:
        raise InputError(r.problems)
    if "din743" in m and "din743" not in standards:
        notes.append("din743: given, but fatigue.standards does not list din743: DIN 743 is not assessed")
    notes += [
        f"{k} not given: assumed {v}" for k, v in (("surface", "machined"), ("reliability", "0.99")) if k not in m
    ]
    return Model(
        name=str(m.get("name") or path.stem),
        source=path,
        shaft=shaft,
        material=material,
        finish=finish,
        reliability=reliability,
        supports=tuple(supports),
        cases=cases,
        keys=tuple(keys or ()),
        fatigue=fatigue,
        required_fos=fos,
        notes=tuple(notes),
        vehicle=veh,
        drivetrain=drv,
        duty=duty,
        standards=standards,
        din743=din743,
    )


def load_model(path) -> Model:
    """Read and validate a load-case file. Raises InputError with one Problem per issue."""
    path = Path(path)
    label = _label(path)
    if not path.is_file():
        raise InputError([Problem(label, "", "file not found")])
    return parse_model(read_yaml(path, label), path, label)
