"""Endurance limit, Marin factors and S-N curves (shaftfem.strength.sn).

Sources: Shigley's Mechanical Engineering Design, 9th ed. (Budynas & Nisbett): eq. 6-8,
Table 6-2 with Ex. 6-3, eq. 6-20, eq. 6-27 with Table 6-4, Table 6-5, Fig. 6-18 with Ex. 6-2;
ANSYS default Structural Steel S-N table as listed in shared/notes/FATIGUE-NOTES.md.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shaftfem.io.presets import preset
from shaftfem.output.results import curve_json
from shaftfem.strength import sn

KPSI = sn.KPSI


def test_specimen_endurance_limit_half_sut_capped_at_700():
    # eq. 6-8: 0.5 Sut up to Sut = 1400 MPa, 700 MPa above
    assert sn.specimen_endurance_limit(520e6) == pytest.approx(260e6)
    assert sn.specimen_endurance_limit(1400e6) == pytest.approx(700e6)
    assert sn.specimen_endurance_limit(1800e6) == pytest.approx(700e6)


def test_surface_factor_machined_ex_6_3():
    # Ex. 6-3 (9th ed.): machined, Sut 520 MPa -> ka = 4.51·520^-0.265 = 0.860 (printed to 3 digits)
    assert round(sn.surface_factor(520e6, "machined"), 3) == 0.860
    assert sn.surface_factor(520e6, "cold-drawn") == sn.surface_factor(520e6, "machined")


def test_surface_factor_table_6_2_pairs():
    # Table 6-2 (9th ed.): a·Sut^b; at Sut = 1 MPa the factor equals a, which pins each pair
    for surface, a in (("ground", 1.58), ("machined", 4.51), ("hot-rolled", 57.7), ("as-forged", 272.0)):
        assert sn.surface_factor(1e6, surface) == pytest.approx(a)
    with pytest.raises(ValueError, match="polished"):
        sn.surface_factor(500e6, "polished")


def test_size_factor_eq_6_20():
    # eq. 6-20 (mm): 1.24 d^-0.107 for 2.79-51 mm, 1.51 d^-0.157 for 51-254 mm
    assert sn.size_factor(0.025)[0] == pytest.approx(1.24 * 25**-0.107, rel=1e-12)  # 0.879
    assert round(sn.size_factor(0.025)[0], 3) == 0.879
    assert sn.size_factor(0.050)[0] == pytest.approx(1.24 * 50**-0.107, rel=1e-12)  # 0.816
    assert sn.size_factor(0.100)[0] == pytest.approx(1.51 * 100**-0.157, rel=1e-12)
    # the two branches meet at 51 mm to within 0.5 % (the book's rounding)
    assert 1.24 * 51**-0.107 == pytest.approx(1.51 * 51**-0.157, rel=5e-3)
    # non-rotating: equivalent diameter 0.370 d (eq. 6-24)
    assert sn.size_factor(0.050, rotating=False)[0] == pytest.approx(1.24 * (0.37 * 50) ** -0.107)
    kb, note = sn.size_factor(0.001)
    assert "clamped" in note and kb == pytest.approx(1.24 * 2.79**-0.107)


def test_reliability_factor_table_6_5():
    # Table 6-5 (9th ed.), ke = 1 - 0.08 za, printed to 3 digits
    table = {
        0.5: 1.000,
        0.90: 0.897,
        0.95: 0.868,
        0.99: 0.814,
        0.999: 0.753,
        0.9999: 0.702,
        0.99999: 0.659,
        0.999999: 0.620,
    }
    for R, ke in table.items():
        assert round(sn.reliability_factor(R), 3) == ke
    with pytest.raises(ValueError):
        sn.reliability_factor(0.3)


def test_temperature_factor_eq_6_27_against_table_6_4():
    # Table 6-4 (9th ed.) ST/SRT: 20 °C 1.000, 100 °C 1.020, 200 °C 1.020, 300 °C 0.975,
    # 500 °C 0.768. eq. 6-27 is a fit to that table; tolerance 0.005 = its scatter there.
    for T, kd in ((20, 1.000), (100, 1.020), (200, 1.020), (300, 0.975), (500, 0.768)):
        assert sn.temperature_factor(T) == pytest.approx(kd, abs=5e-3)
    assert sn.temperature_factor(None) == 1.0
    with pytest.raises(ValueError):
        sn.temperature_factor(600)


def test_fatigue_strength_fraction_fig_6_18():
    # Fig. 6-18: f = 0.86 at 90 kpsi (used in Ex. 6-2), 0.9 at and below 70 kpsi, ~0.77 at 200 kpsi
    assert round(sn.fatigue_strength_fraction(90 * KPSI), 2) == 0.86
    assert sn.fatigue_strength_fraction(60 * KPSI) == 0.9
    assert sn.fatigue_strength_fraction(70 * KPSI) == pytest.approx(0.9, abs=2e-3)
    assert round(sn.fatigue_strength_fraction(200 * KPSI), 2) == 0.77


def test_shigley_ex_6_2_basquin_line():
    # Ex. 6-2 (9th ed.): Sut 90 kpsi, f 0.86, Se 45 kpsi -> a = 133.1 kpsi, b = -0.0785,
    # σrev 55 kpsi -> N = (55/133.1)^(1/-0.0785) = 77 500 cycles
    c = sn.ShigleyCurve(Sut=90 * KPSI, Se=45 * KPSI, f=0.86)
    assert round(c.a / KPSI, 1) == 133.1
    assert round(c.b, 4) == -0.0785
    assert (55 / 133.1) ** (1 / -0.0785) == pytest.approx(77_500, rel=1e-3)  # book's rounded a, b
    # unrounded a, b move N by 0.15 %: tolerance 0.5 % covers the book's rounding
    assert c.life(55 * KPSI) == pytest.approx(77_500, rel=5e-3)
    # the line's ends: f·Sut at 1e3 cycles, Se at 1e6, flat beyond
    assert c.strength(1e3) == pytest.approx(0.86 * 90 * KPSI)
    assert c.strength(1e6) == pytest.approx(45 * KPSI)
    assert c.strength(1e8) == pytest.approx(45 * KPSI)
    assert c.life(0.86 * 90 * KPSI) == pytest.approx(1e3, rel=1e-9)


def test_shigley_low_cycle_and_ends():
    # eq. 6-17: Sf = Sut·N^(log f / 3) for 1 <= N < 1e3: Sut at one cycle, f·Sut at 1e3
    c = sn.ShigleyCurve(Sut=90 * KPSI, Se=45 * KPSI, f=0.86)
    assert c.strength(1.0) == pytest.approx(90 * KPSI)
    S = 85 * KPSI
    assert c.life(S) == pytest.approx((S / (90 * KPSI)) ** (3 / math.log10(0.86)), rel=1e-12)
    assert c.life(95 * KPSI) == 1.0
    assert math.isinf(c.life(44.9 * KPSI))
    assert c.life(45 * KPSI) == pytest.approx(1e6, rel=1e-9)


def test_ansys_structural_steel_preset():
    # FATIGUE-NOTES: 11 points, 3999 MPa at 10 cycles ... 86.2 MPa at 1e6
    t = sn.table_from_material(preset("ansys-structural-steel"), "ansys-structural-steel")
    assert len(t.cycles) == 11 and t.cycles[0] == 10 and t.cycles[-1] == 1e6
    assert t.amplitude[0] == pytest.approx(3999e6) and t.endurance == pytest.approx(86.2e6)
    # table points are reproduced exactly, both ways
    for N, S in zip(t.cycles, t.amplitude):
        assert t.strength(N) == pytest.approx(S, rel=1e-12)
        assert t.life(S) == pytest.approx(N, rel=1e-9)
    # log-log interpolation between (2e5, 114) and (1e6, 86.2), derived here
    lnN = math.log10(2e5) + (math.log10(100) - math.log10(114)) / (math.log10(86.2) - math.log10(114)) * (
        math.log10(1e6) - math.log10(2e5)
    )
    assert t.life(100e6) == pytest.approx(10**lnN, rel=1e-9)
    # end-of-curve rule: below the last point -> infinite; beyond the last cycles -> flat
    assert math.isinf(t.life(86.1e6))
    assert t.strength(1e9) == pytest.approx(86.2e6)
    assert "infinite" in curve_json(t)["end_rule"]
    with pytest.raises(ValueError, match="presets"):
        preset("no-such-curve")


def test_table_validation():
    with pytest.raises(ValueError):
        sn.TableCurve(cycles=(1e3, 1e6), amplitude=(100e6, 200e6))
    with pytest.raises(ValueError):
        sn.TableCurve(cycles=(1e3,), amplitude=(100e6,))


def test_marin_product():
    # Se = ka kb kc kd ke kf S'e: machined, Sut 520 MPa, d 25 mm, 99 %: 0.860·0.879·0.814·260 MPa
    m = sn.marin_factors(520e6, "machined", 0.025, 0.99)
    assert m.Se == pytest.approx(
        sn.surface_factor(520e6, "machined") * sn.size_factor(0.025)[0] * sn.reliability_factor(0.99) * 260e6, rel=1e-12
    )
    assert m.Se / 1e6 == pytest.approx(0.860 * 0.879 * 0.814 * 260, rel=1e-3)
    assert sn.marin_factors(520e6, "machined", 0.025, 0.5, load="torsion").kc == 0.59


@settings(max_examples=60, deadline=None)
@given(S=st.floats(1e6, 2e9), Se=st.floats(50e6, 400e6))
def test_life_infinite_exactly_below_endurance(S, Se):
    # end-of-curve rule for both curve kinds: inf iff amplitude (zero mean) < endurance value
    c = sn.ShigleyCurve(Sut=2.5 * Se, Se=Se, f=0.9)
    assert math.isinf(c.life(S)) == (S < Se)
    t = sn.TableCurve(cycles=(1e3, 1e5, 1e6), amplitude=(4 * Se, 2 * Se, Se))
    assert math.isinf(t.life(S)) == (S < Se)
    if S >= Se:
        assert c.life(S) <= 1e6 * (1 + 1e-9) and t.life(S) <= 1e6 * (1 + 1e-9)


def test_life_vectorised():
    c = sn.ShigleyCurve(Sut=600e6, Se=200e6, f=0.9)
    out = c.life(np.array([100e6, 200e6, 300e6, 700e6]))
    assert np.isinf(out[0]) and out[1] == pytest.approx(1e6) and 1e3 < out[2] < 1e6 and out[3] == 1.0
