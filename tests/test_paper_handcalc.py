"""The paper's hand calculations (Kumar, Mathur, Natu 2020), reproduced from the shipped load cases.

Every expected number is a DIGEST row ("check" column: the formula re-evaluated from the paper's
inputs). Tolerance 0.5 % (issue 2): the paper's own rounding (e.g. its 48 MPa for 47.10) is
reported beside ours, not matched.
"""

import pytest
from conftest import LOADCASES
from helpers import check_json

REL = 5e-3


@pytest.fixture(scope="module")
def manual(tmp_path_factory):
    rc, res = check_json(LOADCASES / "manual_rear_axle.yaml", tmp_path_factory.mktemp("manual"))
    assert rc in (0, 1)
    return res


@pytest.fixture(scope="module")
def jackshaft(tmp_path_factory):
    rc, res = check_json(LOADCASES / "jackshaft.yaml", tmp_path_factory.mktemp("jack"))
    assert rc in (0, 1)
    return res


@pytest.fixture(scope="module")
def cvt(tmp_path_factory):
    rc, res = check_json(LOADCASES / "cvt_rear_axle.yaml", tmp_path_factory.mktemp("cvt"))
    assert rc in (0, 1)
    return res


def test_manual_axle_bending_moments(manual):
    # DIGEST shaft 1: MbA1 = (W_rA/2)·a = 536.25·0.125 = 67.03 N·m; MbB1 = 418.9·0.125 = 52.36 N·m
    assert manual["cases"]["acceleration"]["max_bending_moment_Nm"] == pytest.approx(67.03, rel=REL)
    assert manual["cases"]["braking"]["max_bending_moment_Nm"] == pytest.approx(52.36, rel=REL)


def test_manual_axle_mnst_stress(manual):
    # DIGEST shaft 1: σbA1 = 16/(πD³(1−K⁴))·(M+√(M²+T²)) = 47.10 MPa (paper prints 48), σbB1 = 43.21 MPa
    acc = manual["cases"]["acceleration"]["critical"]
    brk = manual["cases"]["braking"]["critical"]
    assert acc["sigma_mnst_MPa"] == pytest.approx(47.10, rel=REL)
    assert brk["sigma_mnst_MPa"] == pytest.approx(43.21, rel=REL)
    # DIGEST: pure bending 32M/(πD³(1−K⁴)) = 26.97 MPa, torsion 16T/(πD³(1−K⁴)) = 30.79 MPa (accel.)
    assert acc["sigma_bending_MPa"] == pytest.approx(26.97, rel=REL)
    assert acc["tau_torsion_MPa"] == pytest.approx(30.79, rel=REL)
    assert manual["cases"]["braking"]["critical"]["sigma_bending_MPa"] == pytest.approx(21.11, rel=REL)


def test_manual_axle_reactions(manual):
    # DIGEST shaft 1: bearing reactions 569.23 / 572.124 N (accel.), 451.93 / 454.72 N (braking);
    # the hub positions were chosen to reproduce them (geometry/manual_rear_axle.yaml).
    acc = manual["cases"]["acceleration"]["reactions_N"]
    brk = manual["cases"]["braking"]["reactions_N"]
    assert acc["bearing-left"][0] == pytest.approx(569.23, rel=REL)
    assert acc["bearing-right"][0] == pytest.approx(572.124, rel=REL)
    assert brk["bearing-left"][0] == pytest.approx(451.93, rel=REL)
    assert brk["bearing-right"][0] == pytest.approx(454.72, rel=REL)


def test_manual_axle_keys(manual):
    # DIGEST shaft 1: τ = 2T/(d·b·L) = 48.76 MPa, σc = 4T/(d·h·L) = 97.51 MPa with T = Tb = 153.58 N·m
    k = manual["keys"]["disc keys"]
    assert k["torque_Nm"] == pytest.approx(153.58, rel=1e-9)
    assert k["shear_MPa"] == pytest.approx(48.76, rel=REL)
    assert k["crushing_MPa"] == pytest.approx(97.51, rel=REL)
    # DIGEST key limits for SS 304, Sy 205 MPa: 0.577·Sy = 118.3 MPa shear, 1.5·Sy = 307.5 MPa (paper)
    assert k["shear_allowable_MPa"] == pytest.approx(118.3, rel=REL)
    assert k["paper_crushing_allowable_MPa"] == pytest.approx(307.5, rel=REL)


def test_manual_axle_static_fos(manual):
    # DIGEST shaft 1: Syt/σbA1 = 294.74/47.10 = 6.26 on the paper's stress; shaftfem's static FOS uses
    # von Mises √(σb² + 3τ²) = √(26.97² + 3·30.79²) = 59.76 MPa -> 294.74/59.76 = 4.93 on the gross
    # section (the paper's); static.fos is now the smallest static check (the net section's, issue 10).
    assert manual["static"]["gross"]["fos"] == pytest.approx(294.74 / (26.97**2 + 3 * 30.79**2) ** 0.5, rel=REL)


def test_jackshaft(jackshaft):
    # DIGEST shaft 2: Mb2 = W·L/4 = 19.6·0.2/4 = 0.98 N·m; σb2 = 35.91 MPa; keys 60.57 / 121.14 MPa
    c = jackshaft["cases"]["acceleration"]
    assert c["max_bending_moment_Nm"] == pytest.approx(0.98, rel=REL)
    assert c["critical"]["sigma_mnst_MPa"] == pytest.approx(35.91, rel=REL)
    for k in jackshaft["keys"].values():
        assert k["torque_Nm"] == pytest.approx(41.106, rel=1e-9)  # DIGEST Mt2 = Te2·Cmax
        assert k["shear_MPa"] == pytest.approx(60.57, rel=REL)
        assert k["crushing_MPa"] == pytest.approx(121.14, rel=REL)


def test_cvt_axle_tube(cvt):
    # DIGEST shaft 3 on the chosen 32/25 tube: M = (W_rA/2)·a = 67.03 N·m with MtA2 = 128.785 N·m;
    # derived here: σmnst = 16·Do(M + √(M² + T²))/(π(Do⁴ − Di⁴)).
    import math

    Do, Di, M, T = 0.032, 0.025, 536.25 * 0.125, 128.785
    expect = 16 * Do * (M + math.hypot(M, T)) / (math.pi * (Do**4 - Di**4)) / 1e6
    c = cvt["cases"]["acceleration"]
    assert c["max_bending_moment_Nm"] == pytest.approx(67.03, rel=REL)
    assert c["critical"]["sigma_mnst_MPa"] == pytest.approx(expect, rel=REL)
    assert c["critical"]["torque_Nm"] == pytest.approx(128.785, rel=1e-9)
    # braking: Tb through the disc keys, M = 418.9·0.125 = 52.36 N·m at bearing-right
    b = cvt["cases"]["braking"]["critical"]
    assert b["bending_moment_Nm"] == pytest.approx(52.36, rel=REL)
    assert b["torque_Nm"] == pytest.approx(153.58, rel=1e-9)
    # keys: same 4x4x45 keys on a 32 mm shaft: τ = 2·153.58/(0.032·0.004·0.045)
    assert cvt["keys"]["disc keys"]["shear_MPa"] == pytest.approx(2 * 153.58 / (0.032 * 0.004 * 0.045) / 1e6, rel=REL)


def test_physical_weight_direction_raises_the_moment(tmp_path):
    """DIGEST 'reactions sum = W_rA + 7 kg·g': the paper's weights act with the wheel loads. With the
    physical directions (wheels pushed up, weights down) the weights' sagging adds to the overhang
    moment. Derived: at the sprocket (x = 645 mm) the weights add 39.2·0.52·0.11/0.63 + 29.4·0.075·0.11/0.63 N·m."""
    import yaml
    from helpers import write_case

    data = yaml.safe_load((LOADCASES / "manual_rear_axle.yaml").read_text())
    data["shaft"] = str(LOADCASES.parent / "geometry" / "manual_rear_axle.yaml")
    for c in data["cases"].values():
        for ld in c["loads"]:
            if ld["name"].startswith("wheel"):
                ld["force"][0] = -ld["force"][0]
    rc, res = check_json(write_case(tmp_path, data), tmp_path)
    extra = 39.2 * 0.520 * 0.110 / 0.630 + 29.4 * 0.075 * 0.110 / 0.630  # N·m, lengths in m
    assert res["cases"]["acceleration"]["max_bending_moment_Nm"] == pytest.approx(536.25 * 0.125 + extra, rel=1e-6)
    assert res["cases"]["acceleration"]["max_bending_moment_x_mm"] == pytest.approx(645)
