"""Stress-concentration factors Kt, Kts and notch sensitivity q for the closed-form fatigue check.

SI inputs (m, Pa). Sources:

- End-milled keyseat, bending and torsion: Peterson's keyseat curves (b/d = 1/4, t/d = 1/8;
  Peterson's Stress Concentration Factors, keyseat charts), as digitised by a third party
  (±0.05, shared/notes/FATIGUE-NOTES.md). Fitted here as Kt = c0 + c1·(r/d)^c2 by least
  squares: bending max residual 0.037 over r/d 0.0052-0.045, torsion 0.022 over
  0.0073-0.0506. Cross-check: Shigley 9th ed. Table 7-1 (r/d = 0.02: Kt 2.14, Kts 3.0).
- Sled-runner keyseat: bending Kt = 1.7 (Shigley 9th ed. Table 7-1; the runout, not the
  floor radius, governs); torsion as the end-milled keyseat, because the torsional peak
  sits in the floor-corner fillets along the straight length, which both profiles share
  (Peterson's torsion data are for a long keyseat).
- Shoulder fillet, bending (0.1 <= t/r <= 20) and torsion (0.25 <= t/r <= 4): Peterson's
  Stress Concentration Factors (Pilkey), charts 3.10 and 3.12, curve fits
  Kt = C1 + C2(2t/D) + C3(2t/D)² + C4(2t/D)³, t = (D - d)/2.
- Neuber notch sensitivity q = 1/(1 + √a/√r), i.e. Shigley 9th ed. eq. 6-33
  (Kf = 1 + (Kt - 1)/(1 + √a/√r)), with the √a fits for steel of eq. 6-35 (bending and
  torsion; Sut in kpsi, √a in √in); Kf = 1 + q(Kt - 1) (eq. 6-32).

The charts are for solid shafts; on a hollow shaft with a thin ligament under a keyseat
they do not apply (the FE model must resolve that) and :func:`keyseat_notch` says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from shaftfem.strength.sn import KPSI

INCH = 0.0254

# Kt = c0 + c1·(r/d)^c2, least-squares fits to the digitised Peterson points (see module doc).
_KEYSEAT_BENDING = (1.35337, 0.0329667, -0.833153)
_KEYSEAT_BENDING_RANGE = (0.0052, 0.0450)
_KEYSEAT_TORSION = (1.81379, 0.133904, -0.566550)
_KEYSEAT_TORSION_RANGE = (0.0073, 0.0506)
SLED_RUNNER_KT = 1.7

# DIN 6885-1 keyseat floor radius, smallest value of the range, by key width (mm):
# b 2-6 -> 0.08-0.16, 8-12 -> 0.16-0.25, 14-20 -> 0.25-0.40 (FATIGUE-NOTES). Used when a
# keyseat gives no fillet; the smallest radius of the range is the conservative choice.
_DIN6885_FLOOR_RADIUS_MM = ((6.0, 0.08), (12.0, 0.16), (20.0, 0.25))

SHARP_SHOULDER_R_OVER_D = 0.02  # Shigley Table 7-1: "sharp" shoulder means r/d = 0.02


@dataclass(frozen=True)
class NotchFactors:
    """Kt (bending), Kts (torsion), the radius r (m) that sets q, and what was assumed."""

    Kt: float
    Kts: float
    r: float
    d: float
    source: str
    notes: tuple[str, ...] = ()
    out_of_range: str = ""  # why the charts do not apply here ("" = they do)


def _power_fit(coef, rng, r_over_d: float) -> tuple[float, str]:
    """Evaluate a keyseat fit. Below its range: Kt - 1 ∝ (r/d)^(-1/2), the sharp-notch
    (Neuber/Inglis) asymptote, continued from the end of the fit. Above: held at the end
    value (Kt still falls there, so holding is conservative)."""
    c0, c1, c2 = coef
    lo, hi = rng
    if r_over_d < lo:
        k_lo = c0 + c1 * lo**c2
        return 1.0 + (k_lo - 1.0) * math.sqrt(lo / max(r_over_d, 1e-12)), (
            f"r/d {r_over_d:.4f} below the chart range {lo}: extrapolated as (r/d)^-1/2"
        )
    if r_over_d > hi:
        return c0 + c1 * hi**c2, f"r/d {r_over_d:.4f} above the chart range {hi}: end value held"
    return c0 + c1 * r_over_d**c2, ""


def keyseat_kt_bending(r_over_d: float) -> float:
    """End-milled keyseat, bending Kt (Peterson fit; see module doc)."""
    return _power_fit(_KEYSEAT_BENDING, _KEYSEAT_BENDING_RANGE, r_over_d)[0]


def keyseat_kts_torsion(r_over_d: float) -> float:
    """Keyseat, torsion Kts (Peterson fit; see module doc)."""
    return _power_fit(_KEYSEAT_TORSION, _KEYSEAT_TORSION_RANGE, r_over_d)[0]


def din6885_floor_radius(width: float) -> float:
    """Smallest DIN 6885-1 floor radius (m) for a keyseat of this width (m)."""
    bmm = width * 1e3
    for bmax, r in _DIN6885_FLOOR_RADIUS_MM:
        if bmm <= bmax + 1e-9:
            return r * 1e-3
    return _DIN6885_FLOOR_RADIUS_MM[-1][1] * 1e-3


def keyseat_notch(keyseat, shaft) -> NotchFactors:
    """Kt, Kts of a keyseat on ``shaft`` (model.Keyseat, model.Shaft), respecting kt/kts overrides."""
    seg = shaft.segment_at(keyseat.x)
    d = seg.od
    notes = []
    r = keyseat.fillet
    if r <= 0.0:
        r = din6885_floor_radius(keyseat.width)
        notes.append(f"no keyseat fillet given: DIN 6885-1 minimum floor radius {r * 1e3:.2f} mm assumed")
    rd = r / d
    kts, note_t = _power_fit(_KEYSEAT_TORSION, _KEYSEAT_TORSION_RANGE, rd)
    if keyseat.profile == "sled-runner":
        kt, note_b = SLED_RUNNER_KT, ""
        source = "sled-runner: Kt Shigley 9th Table 7-1; Kts Peterson keyseat torsion fit"
    elif keyseat.profile == "end-milled":
        kt, note_b = _power_fit(_KEYSEAT_BENDING, _KEYSEAT_BENDING_RANGE, rd)
        source = "end-milled: Peterson keyseat fits (b/d 1/4, t/d 1/8)"
    else:
        raise ValueError(f"keyseat {keyseat.name}: profile {keyseat.profile!r} not end-milled | sled-runner")
    notes += [n for n in (note_b, note_t) if n]
    if keyseat.kt is not None:
        kt = keyseat.kt
        notes.append("Kt given by the user")
    if keyseat.kts is not None:
        kts = keyseat.kts
        notes.append("Kts given by the user")
    why = []
    if (
        keyseat.kt is None
        and note_b.startswith("r/d")
        and "below" in note_b
        or keyseat.kts is None
        and "below" in note_t
    ):
        why.append("r/d below the chart")
    if seg.id > 0:
        ligament = (seg.od - seg.id) / 2 - keyseat.depth
        if ligament < keyseat.depth:
            notes.append(
                f"ligament under the keyseat {ligament * 1e3:.2f} mm < keyseat depth: solid-shaft "
                "charts do not apply; rely on the FE check"
            )
            why.append(f"ligament {ligament * 1e3:.2f} mm thinner than the keyseat depth")
    return NotchFactors(
        Kt=float(kt), Kts=float(kts), r=r, d=d, source=source, notes=tuple(notes), out_of_range="; ".join(why)
    )


def keyseat_factors(keyseat, shaft) -> tuple[float, float]:
    """(Kt, Kts) of a keyseat, respecting Keyseat.kt / Keyseat.kts overrides."""
    nf = keyseat_notch(keyseat, shaft)
    return nf.Kt, nf.Kts


def _shoulder_poly(c, x: float) -> float:
    return c[0] + c[1] * x + c[2] * x**2 + c[3] * x**3


def _shoulder_bending(t_r: float, x: float) -> float:
    s = math.sqrt(t_r)
    if t_r <= 2.0:
        c = (
            0.947 + 1.206 * s - 0.131 * t_r,
            0.022 - 3.405 * s + 0.915 * t_r,
            0.869 + 1.777 * s - 0.555 * t_r,
            -0.810 + 0.422 * s - 0.260 * t_r,
        )
    else:
        c = (
            1.232 + 0.832 * s - 0.008 * t_r,
            -3.813 + 0.968 * s - 0.260 * t_r,
            7.423 - 4.868 * s + 0.869 * t_r,
            -3.839 + 3.070 * s - 0.600 * t_r,
        )
    return _shoulder_poly(c, x)


def _shoulder_torsion(t_r: float, x: float) -> float:
    s = math.sqrt(t_r)
    c = (
        0.905 + 0.783 * s - 0.075 * t_r,
        -0.437 - 1.969 * s + 0.553 * t_r,
        1.557 + 1.073 * s - 0.578 * t_r,
        -1.061 + 0.171 * s + 0.086 * t_r,
    )
    return _shoulder_poly(c, x)


def shoulder_notch(r: float, D: float, d: float) -> NotchFactors:
    """Kt, Kts of a shoulder fillet of radius r (m) between diameters D > d (m).

    r <= 0 is read as Shigley's "sharp" shoulder, r = 0.02·d. t/r is clamped into the fit
    ranges (bending 0.1-20, torsion 0.25-20; torsion is extrapolated from 4 to 20, beyond
    the chart), and the notes say so.
    """
    if D < d:
        D, d = d, D
    notes = []
    if r <= 0.0:
        r = SHARP_SHOULDER_R_OVER_D * d
        notes.append(f"no shoulder fillet given: sharp shoulder, r = 0.02 d = {r * 1e3:.2f} mm assumed")
    t = (D - d) / 2
    if t <= 0:
        return NotchFactors(1.0, 1.0, r, d, "no step", tuple(notes))
    t_r, x = t / r, 2 * t / D
    tb = min(max(t_r, 0.1), 20.0)
    tt = min(max(t_r, 0.25), 20.0)
    why = ""
    if t_r > 20.0:
        notes.append(f"t/r {t_r:.1f} beyond the chart (20): Kt held at t/r = 20, likely unconservative")
        why = f"t/r {t_r:.1f} beyond the chart"
    elif t_r > 4.0:
        notes.append(f"t/r {t_r:.1f} beyond the torsion chart (4): Kts extrapolated")
        why = f"t/r {t_r:.1f} beyond the torsion chart"
    kt, kts = _shoulder_bending(tb, x), _shoulder_torsion(tt, x)
    return NotchFactors(
        Kt=max(kt, 1.0),
        Kts=max(kts, 1.0),
        r=r,
        d=d,
        source="shoulder: Peterson charts 3.10 (bending), 3.12 (torsion) fits",
        notes=tuple(notes),
        out_of_range=why,
    )


def shoulder_factors(r: float, D: float, d: float) -> tuple[float, float]:
    """(Kt, Kts) of a shoulder fillet radius r between diameters D and d (all m)."""
    nf = shoulder_notch(r, D, d)
    return nf.Kt, nf.Kts


def neuber_sqrt_a(Sut: float, kind: str = "bending") -> float:
    """Neuber constant √a in √m for steel (Shigley 9th ed. eq. 6-35, bending and torsion fits).

    The fits take Sut in kpsi (valid about 50-250 kpsi); Sut is clamped into 50-250 kpsi,
    which at the low end gives a smaller √a, i.e. a larger (conservative) q.
    """
    S = min(max(Sut / KPSI, 50.0), 250.0)
    if kind == "bending":
        sa = 0.246 - 3.08e-3 * S + 1.51e-5 * S**2 - 2.67e-8 * S**3
    elif kind == "torsion":
        sa = 0.190 - 2.51e-3 * S + 1.35e-5 * S**2 - 2.67e-8 * S**3
    else:
        raise ValueError(f"kind {kind!r}: bending | torsion")
    return max(sa, 0.0) * math.sqrt(INCH)


def neuber_q(Sut: float, r: float, kind: str = "bending") -> float:
    """Notch sensitivity q = 1/(1 + √a/√r) (Neuber; Shigley 9th ed. eq. 6-33); Sut Pa, r m."""
    if r <= 0.0:
        return 0.0
    return 1.0 / (1.0 + neuber_sqrt_a(Sut, kind) / math.sqrt(r))


def fatigue_factor(Kt, q):
    """Kf = 1 + q(Kt - 1) (Shigley 9th ed. eq. 6-32); works on arrays."""
    return 1.0 + np.asarray(q) * (np.asarray(Kt) - 1.0)
