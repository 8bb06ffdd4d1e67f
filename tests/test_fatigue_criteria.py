"""Mean-stress criteria, DE shaft equations and the key fatigue check (shaftfem.strength.criteria,
shaftfem.strength.keys).

Sources: Shigley 8th ed. Problem 7-1 (solutions manual: d = 1.016 / 1.012 / 1.090 / 1.073 in
for DE-Gerber / DE-elliptic / DE-Soderberg / DE-Goodman); Shigley Problem 6-13 figures
(σ'a 69, σ'm 239, Se 276, Sut 551, Sy 413 MPa -> Goodman 1.46, Gerber 1.73, ASME-elliptic 1.59).
"""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from shaftfem.model import Material
from shaftfem.strength import criteria, keys, section, sn

KPSI = sn.KPSI
IN = 0.0254
LBF_IN = 4.4482216152605 * IN  # N·m per lbf·in


@pytest.mark.parametrize(
    "criterion,d_in", [("gerber", 1.016), ("asme-elliptic", 1.012), ("soderberg", 1.090), ("goodman", 1.073)]
)
def test_shigley_problem_7_1_diameters(criterion, d_in):
    # Kf 2.2, Kfs 1.8, Ma 600, Ta 400, Mm 500, Tm 300 lbf·in, Se 30, Sut 100, Sy 80 kpsi, n = 2:
    # solve the DE equation for the solid diameter and compare to the printed digits
    Se, Sut, Sy = 30 * KPSI, 100 * KPSI, 80 * KPSI

    def n_of(d):
        sa, sm = section.de_stresses(d, 0.0, 600 * LBF_IN, 500 * LBF_IN, 400 * LBF_IN, 300 * LBF_IN, 2.2, 1.8)
        return criteria.criterion_fos(sa, sm, Se, Sut, Sy, criterion)

    d = brentq(lambda d: n_of(d) - 2.0, 0.2 * IN, 3 * IN, xtol=1e-12)
    assert round(d / IN, 3) == d_in


def test_shigley_problem_6_13_single_point():
    sa, sm, Se, Sut, Sy = 69e6, 239e6, 276e6, 551e6, 413e6
    assert round(criteria.criterion_fos(sa, sm, Se, Sut, Sy, "goodman"), 2) == 1.46
    assert round(criteria.criterion_fos(sa, sm, Se, Sut, Sy, "gerber"), 2) == 1.73
    assert round(criteria.criterion_fos(sa, sm, Se, Sut, Sy, "asme-elliptic"), 2) == 1.59
    # Soderberg: 1/n = 69/276 + 239/413, derived
    assert criteria.criterion_fos(sa, sm, Se, Sut, Sy, "soderberg") == pytest.approx(1 / (69 / 276 + 239 / 413))
    # Langer first-cycle yield Sy/(σa + σm) (eq. 6-49)
    assert criteria.langer_fos(sa, sm, Sy) == pytest.approx(413 / 308)


def test_gerber_matches_shigley_table_6_7_form():
    # n = ½(Sut/σm)²(σa/Se)[-1 + √(1 + (2σm·Se/(Sut·σa))²)] (Table 6-7) vs the rationalised root
    sa, sm, Se, Sut = 69e6, 239e6, 276e6, 551e6
    book = 0.5 * (Sut / sm) ** 2 * (sa / Se) * (-1 + math.sqrt(1 + (2 * sm * Se / (Sut * sa)) ** 2))
    assert criteria.criterion_fos(sa, sm, Se, Sut, 1.0, "gerber") == pytest.approx(book, rel=1e-12)


def test_criteria_limits_and_errors():
    # zero mean: every criterion gives Se/σa; zero amplitude: Sut or Sy over σm
    for c in criteria.CRITERIA:
        assert criteria.criterion_fos(100e6, 0.0, 200e6, 500e6, 300e6, c) == pytest.approx(2.0)
    assert criteria.criterion_fos(0.0, 100e6, 200e6, 500e6, 300e6, "goodman") == pytest.approx(5.0)
    assert criteria.criterion_fos(0.0, 100e6, 200e6, 500e6, 300e6, "gerber") == pytest.approx(5.0)
    assert criteria.criterion_fos(0.0, 100e6, 200e6, 500e6, 300e6, "soderberg") == pytest.approx(3.0)
    # negative (compressive) mean gets no credit
    assert criteria.criterion_fos(100e6, -50e6, 200e6, 500e6, 300e6, "goodman") == pytest.approx(2.0)
    assert math.isinf(criteria.criterion_fos(0.0, 0.0, 200e6, 500e6, 300e6, "goodman"))
    with pytest.raises(ValueError, match="criterion"):
        criteria.criterion_fos(1.0, 1.0, 1.0, 1.0, 1.0, "morrow")


def test_de_stresses_hollow_and_axial():
    # hollow forms 32M·Do/(π(Do⁴-Di⁴)), 16T·Do/(π(Do⁴-Di⁴)); axial amplitude over kc = 0.85
    Do, Di = 0.032, 0.025
    den = math.pi * (Do**4 - Di**4)
    sa, sm = section.de_stresses(Do, Di, 50.0, 20.0, 30.0, 40.0, 2.0, 1.5, Fa=1000.0, Fm=500.0)
    A = math.pi / 4 * (Do**2 - Di**2)
    assert sa == pytest.approx(
        math.hypot(2 * 32 * 50 * Do / den + 2 * 1000 / A / 0.85, math.sqrt(3) * 1.5 * 16 * 30 * Do / den)
    )
    assert sm == pytest.approx(
        math.hypot(2 * 32 * 20 * Do / den + 2 * 500 / A, math.sqrt(3) * 1.5 * 16 * 40 * Do / den)
    )
    smax = section.de_max_stress(Do, Di, 50.0, 20.0, 30.0, 40.0, 2.0, 1.5)
    assert smax == pytest.approx(math.hypot(2 * 32 * 70 * Do / den, math.sqrt(3) * 1.5 * 16 * 70 * Do / den))


positive = st.floats(1e5, 1e9)


@settings(max_examples=150, deadline=None)
@given(
    sa=positive,
    sm=positive,
    Se=st.floats(50e6, 500e6),
    k=st.floats(1.001, 10.0),
    crit=st.sampled_from(criteria.CRITERIA),
)
def test_fos_monotone_in_load(sa, sm, Se, k, crit):
    Sut, Sy = 2.5 * Se, 1.8 * Se
    n0 = criteria.criterion_fos(sa, sm, Se, Sut, Sy, crit)
    # scaling the load, or either stress alone, never raises the safety factor
    assert criteria.criterion_fos(k * sa, k * sm, Se, Sut, Sy, crit) < n0
    assert criteria.criterion_fos(k * sa, sm, Se, Sut, Sy, crit) <= n0
    assert criteria.criterion_fos(sa, k * sm, Se, Sut, Sy, crit) <= n0
    assert criteria.langer_fos(k * sa, k * sm, Sy) < criteria.langer_fos(sa, sm, Sy)
    # on a proportional load line the safety factor scales as 1/k for the linear criteria
    if crit in ("goodman", "soderberg", "asme-elliptic"):
        assert criteria.criterion_fos(k * sa, k * sm, Se, Sut, Sy, crit) == pytest.approx(n0 / k, rel=1e-9)


@settings(max_examples=150, deadline=None)
@given(sa=positive, sm=st.floats(0.0, 0.95), Se=st.floats(50e6, 500e6), crit=st.sampled_from(criteria.CRITERIA))
def test_equivalent_reversed_lies_on_the_same_line(sa, sm, Se, crit):
    # (σa, σm) must lie on the criterion's line drawn from (σrev, 0): with Se := σrev, n = 1
    Sut, Sy = 2.5 * Se, 1.8 * Se
    sm = sm * Sy
    srev = criteria.equivalent_reversed(sa, sm, Sut, Sy, crit)
    assert srev >= sa
    assert criteria.criterion_fos(sa, sm, srev, Sut, Sy, crit) == pytest.approx(1.0, rel=1e-9)


@settings(max_examples=100, deadline=None)
@given(S=st.floats(1e6, 1e9))
def test_life_infinite_iff_below_se_at_zero_mean(S):
    Se, Sut, Sy = 200e6, 600e6, 400e6
    c = sn.ShigleyCurve(Sut=Sut, Se=Se, f=sn.fatigue_strength_fraction(Sut))
    for crit in criteria.CRITERIA:
        life = c.life(criteria.equivalent_reversed(S, 0.0, Sut, Sy, crit))
        assert math.isinf(life) == (S < Se)


def test_key_fatigue_torsional_endurance():
    # SS 304-like key: Sut 515, Sy 205 MPa, cold-drawn, 50 % reliability, kb = 1 (see docstring)
    m = Material(name="k", E=193e9, nu=0.29, Sut=515e6, Sy=205e6, density=8000.0)
    Sse = sn.surface_factor(515e6, "cold-drawn") * 0.59 * 0.5 * 515e6  # kc 0.59 torsion (eq. 6-26)
    kf = keys.key_fatigue(20e6, 0.0, m)
    assert kf.Sse == pytest.approx(Sse, rel=1e-12)
    assert kf.fos == pytest.approx(Sse / 20e6, rel=1e-12)
    # Goodman in shear with Ssu = 0.67 Sut; Soderberg with Ssy = 0.577 Sy
    assert keys.key_fatigue_fos(20e6, 30e6, m) == pytest.approx(1 / (20e6 / Sse + 30e6 / (0.67 * 515e6)))
    assert keys.key_fatigue_fos(20e6, 30e6, m, "soderberg") == pytest.approx(1 / (20e6 / Sse + 30e6 / (0.577 * 205e6)))
    assert kf.fos_yield == pytest.approx(0.577 * 205e6 / 20e6)
    # reliability lowers the endurance by ke (Table 6-5: 99 % -> 0.814)
    assert keys.key_fatigue(20e6, 0.0, m, reliability=0.99).Sse == pytest.approx(0.814 * Sse, rel=1e-3)
