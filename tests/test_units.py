"""Unit handling at the edges (contract: bare numbers in file units, strings with units converted)."""

import math

import pytest
from helpers import base_case, write_case

from shaftfem.io.loadcase import load_model
from shaftfem.io.units import UnitProblem, to_si

LBF, IN = 4.4482216152605, 0.0254  # exact definitions (NIST SP 811)


@pytest.mark.parametrize(
    "value,dim,si",
    [
        (35, "length", 0.035),  # bare mm
        ("1.625 in", "length", 1.625 * IN),
        ("3750 lbf*in", "torque", 3750 * LBF * IN),
        ("68 ksi", "stress", 68e3 * LBF / IN**2),
        (294.74, "stress", 294.74e6),  # bare MPa
        (90, "angle", math.pi / 2),  # bare degrees
        ("0.5 rad", "angle", 0.5),
        ("2 kN", "force", 2000.0),
    ],
)
def test_to_si(value, dim, si):
    assert to_si(value, dim) == pytest.approx(si, rel=1e-12)


@pytest.mark.parametrize(
    "value,dim",
    [("3 N", "length"), ("5 mm", "stress"), ("x", "force"), (None, "length"), ([1], "length"), ("nan", "length")],
)
def test_rejects(value, dim):
    with pytest.raises(UnitProblem):
        to_si(value, dim)


def test_inline_material_with_units_and_sn_table(tmp_path):
    # Shigley 9th ed. Table A-20, AISI 1050 CD: Sut 100 kpsi (690 MPa), Sy 84 kpsi (580 MPa)
    d = base_case(
        material={
            "name": "1050 CD",
            "E": "30e6 psi",
            "nu": 0.292,
            "Sut": "100 ksi",
            "Sy": "84 ksi",
            "density": 7800,
            "sn_curve": {"cycles": [1e3, 1e6], "amplitude": [620, 300], "source": "test"},
        }
    )
    m = load_model(write_case(tmp_path, d))
    assert m.material.Sut == pytest.approx(100e3 * LBF / IN**2, rel=1e-12)
    assert m.material.E == pytest.approx(30e6 * LBF / IN**2, rel=1e-12)
    assert m.material.sn_curve.amplitude == (620e6, 300e6)
