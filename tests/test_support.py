"""FKM support factor n_σ(G, Rm) (strength/support.py).

Source: FKM Guideline, 6th ed. (2012), section 4.3.1.3: n = 1 + G·10^-(a_G - 0.5 + Rm/b_G) for
G ≤ 0.1 mm⁻¹, 1 + √G·10^-(a_G + Rm/b_G) up to 1 mm⁻¹, 1 + G^(1/4)·10^-(a_G + Rm/b_G) up to
100 mm⁻¹; steel a_G 0.5, b_G 2700 MPa; stainless 0.4, 2400 MPa; shear with f_W,τ·Rm (0.577 Rm).
The guideline's own worked example (its chapter 6.1, a shaft shoulder) is not in the reachable
library, so the values below are evaluated by hand from the equations (arithmetic in the
comments); the structural checks (continuity of the branches, monotony) can fail independently
of that arithmetic.
"""

import math

import numpy as np
import pytest

from shaftfem.strength.support import FKM_GROUPS, fkm_support_factor

MPA = 1e6


@pytest.mark.parametrize(
    "G_mm, expected",
    [
        # Rm 400 MPa steel: 10^-(0.5 + 400/2700) = 10^-0.648148 = 0.224847
        (0.05, 1 + 0.05 * 10 ** -(0.0 + 400 / 2700)),  # 1 + 0.05·0.711 = 1.03556
        (0.5, 1 + math.sqrt(0.5) * 10 ** -(0.5 + 400 / 2700)),  # 1 + 0.7071·0.22485 = 1.15899
        (16.0, 1 + 2.0 * 10 ** -(0.5 + 400 / 2700)),  # 16^(1/4) = 2: 1.44969
    ],
)
def test_the_three_branches_by_hand(G_mm, expected):
    assert fkm_support_factor(G_mm * 1e3, 400 * MPA) == pytest.approx(expected, rel=1e-12)


def test_branches_meet_at_their_limits():
    # the -0.5 in the first exponent is what makes G = 0.1 continuous: 0.1·10^0.5 = √0.1
    for Rm in (300, 600, 1200):
        for g in (0.1, 1.0):
            lo, hi = (
                fkm_support_factor(g * (1 - 1e-9) * 1e3, Rm * MPA),
                fkm_support_factor(g * (1 + 1e-9) * 1e3, Rm * MPA),
            )
            assert lo == pytest.approx(hi, rel=1e-7)


def test_no_support_without_a_falling_stress_and_held_above_the_range():
    assert fkm_support_factor(0.0, 400 * MPA) == 1.0
    assert fkm_support_factor(-2e3, 400 * MPA) == 1.0  # the stress rises into the material
    assert fkm_support_factor(500e3, 400 * MPA) == fkm_support_factor(100e3, 400 * MPA)


def test_monotone_in_G_and_falling_with_strength():
    G = np.geomspace(1e-3, 100, 200) * 1e3
    n = fkm_support_factor(G, 400 * MPA)
    assert np.all(np.diff(n) > 0)
    assert np.all(fkm_support_factor(G, 1000 * MPA) < n)  # stronger steels are more notch sensitive


def test_shear_uses_the_shear_fraction_of_Rm_and_groups_differ():
    # n_τ(G, Rm) = n_σ(G, 0.577·Rm)
    assert fkm_support_factor(5e3, 500 * MPA, load="shear") == pytest.approx(
        fkm_support_factor(5e3, 0.577 * 500 * MPA), rel=1e-12
    )
    # stainless: 1 + 5^(1/4)·10^-(0.4 + 515/2400) for SS 304 (Rm 515 MPa)
    assert fkm_support_factor(5e3, 515 * MPA, "stainless steel") == pytest.approx(
        1 + 5**0.25 * 10 ** -(0.4 + 515 / 2400), rel=1e-12
    )
    assert set(FKM_GROUPS) >= {"steel", "stainless steel", "cast steel", "wrought aluminium"}
    with pytest.raises(ValueError, match="group"):
        fkm_support_factor(1e3, 400 * MPA, "unobtainium")
