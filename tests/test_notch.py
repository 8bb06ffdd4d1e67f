"""Stress-concentration factors and notch sensitivity (shaftfem.strength.notch).

Sources: Shigley 9th ed. Ex. 6-6 (Sut 690 MPa, r 3 mm, D/d 38/32: Kt 1.65 from Fig. A-15-9,
√a 0.0622 √in, Kf 1.55) and Table 7-1; Peterson's keyseat curves as digitised in
shared/notes/FATIGUE-NOTES.md (±0.05); Gere, Mechanics of Materials, Prob. 3.11-3 solution
(readings of its Fig. 3-48, torsion of a stepped shaft with a full quarter-circular fillet;
edition not confirmed). Chart-read values get the ±0.05 reading tolerance.
"""

import math

import pytest

from shaftfem.model import Keyseat, Segment, Shaft
from shaftfem.strength import notch

MM = 1e-3
PETERSON_BENDING = [(0.0052, 3.98), (0.0094, 3.00), (0.0148, 2.44), (0.0210, 2.15), (0.0320, 1.93), (0.0450, 1.81)]
PETERSON_TORSION = [(0.0073, 3.98), (0.0117, 3.50), (0.0179, 3.12), (0.0210, 3.00), (0.0293, 2.79), (0.0506, 2.55)]


def shaft(od=32 * MM, id_=0.0, **ks):
    k = Keyseat(name="a", x=0.1, length=0.045, width=4 * MM, depth=2.5 * MM, **ks)
    return Shaft(name="t", segments=(Segment(0.0, 0.2, od, id_),), keyseats=(k,)), k


def test_neuber_q_shigley_ex_6_6():
    # Ex. 6-6: Sut 690 MPa (100 kpsi) -> √a = 0.0622 √in; r = 3 mm -> q = 0.85 (printed 0.84 from Fig. 6-20)
    assert notch.neuber_sqrt_a(690e6) / math.sqrt(0.0254) == pytest.approx(0.0622, abs=5e-5)
    q = notch.neuber_q(690e6, 3 * MM)
    assert round(q, 2) == 0.85
    # Kf = 1 + q(Kt - 1) with the example's Kt = 1.65 -> 1.55
    assert round(float(notch.fatigue_factor(1.65, q)), 2) == 1.55


def test_neuber_q_limits():
    assert notch.neuber_q(690e6, 0.0) == 0.0
    assert notch.neuber_q(690e6, 1.0) > 0.98  # large radius: fully sensitive
    # torsion fit gives a smaller √a than bending at the same Sut (Shigley Figs. 6-20/6-21: qs > q)
    assert notch.neuber_q(690e6, 1 * MM, "torsion") > notch.neuber_q(690e6, 1 * MM, "bending")
    with pytest.raises(ValueError):
        notch.neuber_q(690e6, 1 * MM, "shear")


def test_shoulder_bending_shigley_ex_6_6():
    # D 38, d 32, r 3 mm: Kt 1.65 read from Fig. A-15-9 in Ex. 6-6 (±0.05 chart reading)
    kt, kts = notch.shoulder_factors(3 * MM, 38 * MM, 32 * MM)
    assert kt == pytest.approx(1.65, abs=0.05)
    assert 1.0 < kts < kt


@pytest.mark.parametrize(
    "D,d,r,kts",
    [
        (1.0, 0.7, 0.15, 1.20),
        (1.0, 0.8, 0.10, 1.29),
        (1.0, 0.9, 0.05, 1.41),
        (1.5, 1.30, 0.100, 1.38),
        (1.5, 1.35, 0.075, 1.41),
        (1.5, 1.40, 0.050, 1.46),
    ],
)
def test_shoulder_torsion_gere_chart_readings(D, d, r, kts):
    # Gere Prob. 3.11-3/3.11-5 solutions, full quarter-circular fillet (D = d + 2r), inches
    assert notch.shoulder_factors(r, D, d)[1] == pytest.approx(kts, abs=0.05)


def test_shoulder_sharp_and_notes():
    nf = notch.shoulder_notch(0.0, 40 * MM, 32 * MM)
    assert nf.r == pytest.approx(0.02 * 32 * MM)  # Table 7-1 "sharp": r/d = 0.02
    assert any("sharp" in n for n in nf.notes)
    assert nf.Kt > notch.shoulder_factors(3 * MM, 40 * MM, 32 * MM)[0]
    # argument order of D, d does not matter; no step -> 1
    assert notch.shoulder_factors(3 * MM, 32 * MM, 38 * MM) == notch.shoulder_factors(3 * MM, 38 * MM, 32 * MM)
    assert notch.shoulder_factors(1 * MM, 32 * MM, 32 * MM) == (1.0, 1.0)


def test_keyseat_fit_reproduces_peterson_points():
    # the fits must pass within the ±0.05 reading accuracy of the digitised curves
    for rd, kt in PETERSON_BENDING:
        assert notch.keyseat_kt_bending(rd) == pytest.approx(kt, abs=0.05)
    for rd, kts in PETERSON_TORSION:
        assert notch.keyseat_kts_torsion(rd) == pytest.approx(kts, abs=0.05)


def test_keyseat_fit_against_shigley_table_7_1():
    # Table 7-1: end-mill keyseat, r/d = 0.02: Kt 2.14 (9th ed.; 2.2 in the 8th), Kts 3.0.
    # Tolerance 0.1: the two editions themselves differ by 0.06.
    assert notch.keyseat_kt_bending(0.02) == pytest.approx(2.14, abs=0.1)
    assert notch.keyseat_kts_torsion(0.02) == pytest.approx(3.0, abs=0.1)


def test_keyseat_fit_monotone_and_extrapolation():
    rds = [0.001, 0.003, 0.0052, 0.01, 0.02, 0.045, 0.0506, 0.08]
    kb = [notch.keyseat_kt_bending(r) for r in rds]
    kt = [notch.keyseat_kts_torsion(r) for r in rds]
    assert all(a >= b for a, b in zip(kb, kb[1:])) and all(a >= b for a, b in zip(kt, kt[1:]))
    # below the chart: Kt - 1 grows as (r/d)^-1/2 from the chart's end (sharp-notch asymptote)
    lo = 0.0052
    assert notch.keyseat_kt_bending(lo / 4) - 1 == pytest.approx(2 * (notch.keyseat_kt_bending(lo) - 1))


def test_keyseat_factors_profiles_and_overrides():
    s, k = shaft(fillet=0.2 * MM)
    kt, kts = notch.keyseat_factors(k, s)
    assert kt == pytest.approx(notch.keyseat_kt_bending(0.2 / 32))
    assert kts == pytest.approx(notch.keyseat_kts_torsion(0.2 / 32))
    s2, k2 = shaft(fillet=0.2 * MM, profile="sled-runner")
    assert notch.keyseat_factors(k2, s2) == (pytest.approx(1.7), pytest.approx(kts))  # Table 7-1 Kt 1.7
    s3, k3 = shaft(fillet=0.2 * MM, kt=2.5, kts=2.9)
    assert notch.keyseat_factors(k3, s3) == (2.5, 2.9)
    with pytest.raises(ValueError):
        notch.keyseat_factors(*reversed(shaft(profile="woodruff")))


def test_keyseat_without_fillet_uses_din6885_minimum():
    # DIN 6885-1 floor radius for b 2-6 mm: 0.08-0.16 mm -> 0.08 mm (FATIGUE-NOTES)
    s, k = shaft()
    nf = notch.keyseat_notch(k, s)
    assert nf.r == pytest.approx(0.08 * MM)
    assert any("DIN 6885" in n for n in nf.notes)
    assert notch.din6885_floor_radius(10 * MM) == pytest.approx(0.16 * MM)
    assert notch.din6885_floor_radius(16 * MM) == pytest.approx(0.25 * MM)


def test_thin_ligament_flagged():
    # DIGEST item 7: 4x4 key 2.5 mm deep in a 32/25 tube leaves a 1.0 mm ligament
    s, k = shaft(od=32 * MM, id_=25 * MM, fillet=0.2 * MM)
    assert any("ligament" in n for n in notch.keyseat_notch(k, s).notes)
    s, k = shaft(od=32 * MM, id_=0.0, fillet=0.2 * MM)
    assert not any("ligament" in n for n in notch.keyseat_notch(k, s).notes)
