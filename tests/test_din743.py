"""DIN 743 (issue 24): the formulas against published worked examples, a hand derivation per notch
type through the stage, validity, the verdict when DIN 743 governs, results keys, report, compare,
sweep.

Sources of the expected numbers:

- DIN 743 Beiblatt 1:2012-12, examples 5.2 (shoulder, bending and torsion, case 1) and 5.3 (keyed
  shaft, rotating bending and steady torsion, case 1), as transcribed with their intermediate values
  in OttoElle/Shaft-Calculator src/core/calculate.test.ts. The Beiblatt rounds every intermediate
  value to 3 or 4 digits and carries the rounded value on (e.g. K_Fτ = 0.575·0.902 + 0.425 = 0.944
  from K_Fσ rounded, 0.9435 unrounded): tolerance 0.4 % relative on intermediate values, and on the
  final S to the printed digits (±0.005).
- Course exam solutions "MEL1" 2024W #1 (shoulder, tension + bending + torsion, case 1: S_D 2.373,
  S_F 1.464), #2 (keyway, case 2, hard surface layer: S_D 1.472, S_F 2.568) and #4 (S_F 0.2744), as
  the fixtures of hanslhansl/din743 tests/test_1.py give their inputs and results (published to the
  third/fourth digit: tolerance ±0.0005, as that file's own asserts). #4 is a V-notch of β < 1.5,
  so γ_F = 1 and its S_F is that of a plain section with the same d, d_eff and loads: reproduced as
  one (shaftfem has no V-notches). 2022W (a cross bore) is not reproduced: shaftfem has no cross bores.
- Hand derivations written out here (statics of a simply supported shaft and the standard's
  formulas evaluated step by step), to 1e-9 relative: they repeat the arithmetic, not the code.
"""

from __future__ import annotations

import copy
import json
import math

import pytest
import yaml
from conftest import LOADCASES
from helpers import run_cli, write_case

import shaftfem
import shaftfem.strength.din743 as din
from shaftfem.io.materials import from_library

MPA = 1e6
lg = math.log10


def near(a, b, rel):
    return abs(a - b) <= rel * abs(b)


def wb(d, di=0.0):
    """Bending section modulus (m³) of a round (hollow) section."""
    return math.pi * (d**4 - di**4) / (32 * d)


# ------------------------------------------------------------------ published worked examples


def test_beiblatt_5_2_shoulder_case_1():
    """DIN 743 Beiblatt 1 example 5.2: 34CrMo4, d 42 / D 50 mm, r 5 mm, Rz 5 µm, σ_bm 500, σ_ba 50,
    τ_tm 100, τ_ta 30 N/mm², d_eff = D = 50 mm, case 1: S_D 2.62, S_F 1.40."""
    mat = from_library("34CrMo4").din743
    d, D, r = 0.042, 0.050, 0.005
    sS = din.K1(D, mat.cls, "S") * mat.sigma_S
    n = din.shoulder_notch(D, d, r, sS)
    s = din.Stresses(
        {"zd": 0, "b": 500e6, "t": 100e6}, {"zd": 0, "b": 50e6, "t": 30e6}, {"zd": 0, "b": 550e6, "t": 130e6}
    )
    res = din.assess(mat, n, s, d, D, Rz=5e-6, case=1)
    tol = 0.004
    assert near(res.K1B, 0.871, tol) and near(res.K1S, 0.832, tol)
    assert near(n.alpha["b"], 1.557, tol) and near(n.alpha["t"], 1.283, tol)
    assert near(din.shoulder_gradient(D, d, r, "b") * 1e-3, 0.542, tol)
    assert near(din.shoulder_gradient(D, d, r, "t") * 1e-3, 0.23, tol)
    assert near(n.n["b"], 1.04, tol) and near(n.beta["b"], 1.497, tol) and near(n.beta["t"], 1.25, tol)
    assert near(res.K2["b"], 0.885, tol) and near(res.KF["b"], 0.902, tol) and near(res.KF["t"], 0.944, tol)
    assert near(res.K["b"], 1.8, tol) and near(res.K["t"], 1.472, tol)
    assert near(res.sigma_mv / MPA, 529.1, tol) and near(res.tau_mv / MPA, 305.5, tol)
    assert near(res.WK["b"] / MPA, 241.9, tol) and near(res.WK["t"] / MPA, 177.5, tol)
    assert near(res.psi["b"], 0.1613, tol) and near(res.psi["t"], 0.1135, tol)
    assert near(res.ADK["b"] / MPA, 156.6, tol) and near(res.ADK["t"] / MPA, 142.8, tol)
    assert near(res.FK["b"] / MPA, 838.7, tol) and near(res.FK["t"] / MPA, 461.1, tol)
    assert res.S_D == pytest.approx(2.62, abs=0.005) and res.S_F == pytest.approx(1.40, abs=0.005)


def test_beiblatt_5_3_keyway_case_1():
    """DIN 743 Beiblatt 1 example 5.3: 42CrMo4, d = d_eff = 50 mm, one key, Rz 12.5 µm, M_ba 1200,
    M_tm 3000, M_bmax 1800, M_tmax 4500 N·m, case 1: S_D 1.27, S_F 2.57; K_F = 1 (Table 1)."""
    mat = from_library("42CrMo4").din743
    d = 0.050
    sB = din.K1(d, mat.cls, "B") * mat.sigma_B
    n = din.keyway_notch(sB, d, 1)
    W = wb(d)
    s = din.Stresses(
        {"zd": 0, "b": 0, "t": 3000 / (2 * W)},
        {"zd": 0, "b": 1200 / W, "t": 0},
        {"zd": 0, "b": 1800 / W, "t": 4500 / (2 * W)},
    )
    res = din.assess(mat, n, s, d, d, Rz=12.5e-6, case=1)
    tol = 0.004
    b_BK = 3.0 * (sB / MPA / 1000) ** 0.38
    assert near(b_BK, 2.95, tol) and near(din.K3(0.040, b_BK), 0.947, tol) and near(din.K3(d, b_BK), 0.94, tol)
    assert near(n.beta["b"], 2.972, tol) and res.KF["b"] == 1.0 and near(res.K2["b"], 0.873, tol)
    assert near(res.K["b"], 3.404, tol)
    assert near(s.a["b"] / MPA, 97.8, tol) and near(s.m["t"] / MPA, 122.2, tol) and near(res.sigma_mv / MPA, 211.7, tol)
    assert (
        near(res.WK["b"] / MPA, 140.7, tol) and near(res.psi["b"], 0.0792, tol) and near(res.ADK["b"] / MPA, 123.9, tol)
    )
    assert near(res.FK["b"] / MPA, 898.6, tol) and near(res.FK["t"] / MPA, 518.8, tol)
    assert res.S_D == pytest.approx(1.27, abs=0.005) and res.S_F == pytest.approx(2.57, abs=0.005)


def test_exam_2024w_1_shoulder_axial_bending_torsion_case_1():
    """MEL1 2024W #1: 50CrMo4 shoulder d 84 mm, r 4 mm, t 8 mm (D 100), d_eff 100 mm, Rz 10 µm,
    F_zdm 443341.5553 N, M_bm 23275.43165, M_ba 2909.428956, M_bmax 26184.86061, M_tm = M_tmax
    13965.25899 N·m, case 1: S_D 2.373, S_F 1.464."""
    mat = from_library("50CrMo4").din743
    d, D = 0.084, 0.100
    n = din.shoulder_notch(D, d, 0.004, din.K1(D, mat.cls, "S") * mat.sigma_S)
    A, W = math.pi / 4 * d**2, wb(d)
    F, T = 443341.5553, 13965.25899
    s = din.Stresses(
        {"zd": F / A, "b": 23275.43165 / W, "t": T / (2 * W)},
        {"zd": 0, "b": 2909.428956 / W, "t": 0},
        {"zd": F / A, "b": 26184.86061 / W, "t": T / (2 * W)},
    )
    res = din.assess(mat, n, s, d, D, Rz=10e-6, case=1)
    assert res.S_D == pytest.approx(2.373, abs=5e-4) and res.S_F == pytest.approx(1.464, abs=5e-4)
    assert res.gamma_F["b"] == 1.1  # α_σb 2.003 lies in Table 2's 2-3 range


def test_exam_2024w_2_keyway_case_2_hard_surface():
    """MEL1 2024W #2: C50, keyway (one key) d 60 mm, d_eff 80 mm, Rz 25 µm, hard surface layer,
    M_ba 1402.294, M_tm 1336.902 N·m, maxima 1.8 times, case 2: S_D 1.472, S_F 2.568 (K_F = 1 as Table 1
    says; with K_F from Rz 25 S_D would be 1.395)."""
    mat = from_library("C50").din743
    d, d_eff = 0.060, 0.080
    n = din.keyway_notch(din.K1(d_eff, mat.cls, "B") * mat.sigma_B, d, 1)
    W = wb(d)
    s = din.Stresses(
        {"zd": 0, "b": 0, "t": 1336.902 / (2 * W)},
        {"zd": 0, "b": 1402.294 / W, "t": 0},
        {"zd": 0, "b": 1.8 * 1402.294 / W, "t": 1.8 * 1336.902 / (2 * W)},
    )
    res = din.assess(mat, n, s, d, d_eff, Rz=25e-6, case=2, hard=True)
    assert res.S_D == pytest.approx(1.472, abs=5e-4) and res.S_F == pytest.approx(2.568, abs=5e-4)
    assert res.K2F == {"zd": 1.0, "b": 1.0, "t": 1.0}  # hard surface layer: Table 3
    rough = din.assess(mat, din.Notch("keyway", n.beta), s, d, d_eff, Rz=25e-6, case=2, hard=True)
    assert rough.S_D == pytest.approx(1.395, abs=5e-4)  # what K_F(Rz) would wrongly give


def test_exam_2024w_4_static_S235():
    """MEL1 2024W #4 (S_F only): S235, d 60 mm, d_eff 80 mm, F_zdmax 60 kN, M_bmax 19000 N·m: S_F 0.2744.
    Its V-notch has β < 1.5, so γ_F = 1: the same S_F as a plain section (K1,S by eq. (11) 0.8965)."""
    mat = from_library("S235").din743
    d = 0.060
    s = din.Stresses(
        {"zd": 40000 / (math.pi / 4 * d**2), "b": 12666.667 / wb(d), "t": 0},
        {"zd": 0, "b": 0, "t": 0},
        {"zd": 60000 / (math.pi / 4 * d**2), "b": 19000 / wb(d), "t": 0},
    )
    res = din.assess(mat, din.plain_notch(), s, d, 0.080)
    assert res.S_F == pytest.approx(0.2744, abs=5e-5)
    assert res.K1S == pytest.approx(1 - 0.26 * lg(80 / 32), rel=1e-12) and math.isinf(res.S_D)


# ------------------------------------------------------------------ formulas where the cross-check slips


def test_K3_above_150_mm_uses_the_decimal_log():
    """DIN 743-2 eq. (17) at d ≥ 150 mm: 1 − 0.2·lg α (hanslhansl/din743 takes ln: 0.861 for α = 2)."""
    assert din.K3(0.2, 2.0) == pytest.approx(1 - 0.2 * lg(2.0), rel=1e-12)
    assert din.K3(0.1499, 2.0) == pytest.approx(din.K3(0.15, 2.0), abs=1e-4)  # continuous at 150 mm


def test_K1_laws_per_class():
    """Each class's own eq. (10)-(14); the case-hardening σ_B law is 0.41 (the cross-check's always-true
    branch gives case-hardening steels the quenched-and-tempered 0.26); constants above the range."""
    d = 0.050
    assert din.K1(d, "case hardening", "B") == pytest.approx(1 - 0.41 * lg(50 / 16), rel=1e-12)
    assert din.K1(d, "case hardening CrNiMo", "S") == pytest.approx(1 - 0.26 * lg(50 / 16), rel=1e-12)
    assert din.K1(d, "structural", "B") == 1.0 and din.K1(0.2, "structural", "B") == pytest.approx(1 - 0.23 * lg(2))
    assert din.K1(0.2, "nitriding", "S") == pytest.approx(1 - 0.23 * lg(2))
    assert din.K1(0.4, "quenched and tempered", "S") == 0.57 and din.K1(0.2, "case hardening", "B") == 0.6
    assert din.K1(0.020, "structural", "S", d_B=0.010) == pytest.approx(1.0)  # 2·d_B = 20 mm
    assert din.K2(0.005, "b") == 1.0 and din.K3(0.005, 3.0) == 1.0


def test_two_keyways_multiply_both_betas_by_1_15():
    one, two = din.keyway_beta(700e6, 0.03, 1), din.keyway_beta(700e6, 0.03, 2)
    assert two[0] / one[0] == pytest.approx(1.15) and two[1] / one[1] == pytest.approx(1.15)


def test_case_2_yield_branch_and_zero_amplitude():
    """Case 2 (eqs. (15)-(19)): past the limit ratio the amplitude is FK/(1 + mv/a); an amplitude of 0
    adds nothing to S_D (eq. (2))."""
    WK, FK, psi = 100e6, 300e6, 0.1
    limit = (FK - WK) / (WK - FK * psi)  # 2.857
    v, how = din.amplitude_strength(2, WK, FK, psi, 4.0 * 10e6, 10e6)
    assert how == "yield limit" and v == pytest.approx(FK / 5) and 4.0 > limit
    v, how = din.amplitude_strength(2, WK, FK, psi, 2.0 * 10e6, 10e6)
    assert how == "mean line" and v == pytest.approx(WK / 1.2)
    s = din.Stresses({"zd": 0, "b": 0, "t": 50e6}, {"zd": 0, "b": 0, "t": 0}, {"zd": 0, "b": 0, "t": 50e6})
    assert math.isinf(din.assess(from_library("C45").din743, din.plain_notch(), s, 0.03, 0.03).S_D)


# ------------------------------------------------------------------ the stage, hand-derived per notch type

HAND = {
    "name": "DIN 743 hand case",
    "shaft": {
        "segments": [{"length": 200, "od": 50}, {"length": 200, "od": 40, "fillet": 2}],
        "keyseats": [{"name": "gear", "x": 300, "length": 40, "width": 12, "depth": 5, "fillet": 0.4}],
    },
    "material": "C45",
    "surface": "machined",
    "supports": [{"name": "A", "x": 20, "width": 20}, {"name": "B", "x": 380, "width": 20, "axial": True}],
    "cases": {
        "run": {
            "loads": [
                {"name": "gear", "x": 300, "width": 40, "force": [-4000, 0], "torque": 300},
                {"name": "pulley", "x": 100, "width": 40, "torque": -300},
            ]
        }
    },
    "fatigue": {"rotating": True, "standards": ["shigley", "din743"]},
    "din743": {"press_fits": ["pulley"]},
}


@pytest.fixture(scope="module")
def hand(tmp_path_factory):
    p = write_case(tmp_path_factory.mktemp("din"), HAND)
    return shaftfem.check(p, fe=False)


def _hand_case2(W, K, K1B, sB, FK, mv, a):
    """σ_WK, ψ, σ_ADK (case 2) written out: DIN 743-1 eqs. (5)-(7), (20)-(22), (15)-(19)."""
    WK = W * K1B / K
    psi = WK / (2 * sB - WK)
    q = mv / a
    ADK = WK / (1 + psi * q) if q <= (FK - WK) / (WK - FK * psi) else FK / (1 + q)
    return WK, psi, ADK


def test_hand_derived_rows_per_notch_type(hand):
    """Statics of the simply supported shaft (4 kN at x = 300 mm between bearings at 20 and 380 mm:
    R_A 888.9 N, R_B 3111.1 N; 300 N·m between the pulley at 100 and the gear at 300 mm), then each
    notch type's factors and S_D, S_F by hand. C45 (σ_B 700, σ_S 490 N/mm² at 16 mm), d_eff 50 mm."""
    d = hand.din743
    assert d.d_eff == pytest.approx(0.050)
    K1B, K1S = 1 - 0.26 * lg(50 / 16), 1 - 0.34 * lg(50 / 16)  # eqs. (12), (14)
    sB, sS = 700e6 * K1B, 490e6 * K1S
    RA = 4000 * (380 - 300) / 360
    KF = 1 - 0.22 * lg(25) * (lg(sB / 1e6 / 20) - 1)  # machined: Rz 25 µm
    KFt = 0.575 * KF + 0.425

    def K2(dmm):
        return 1 - 0.2 * lg(dmm / 7.5) / lg(20)

    def row(feature, x_mm):
        return next(r for r in d.sections if r.feature == feature and abs(r.x * 1e3 - x_mm) < 1e-6)

    # shoulder at x = 200 mm on the 40 mm side: D 50, r 2, t 5 mm (eq. (9), Table 2, eq. (5))
    r = row("shoulder", 200)
    a_b = 1 + 1 / math.sqrt(0.62 * 0.4 + 2 * 5.8 * 0.05 * 1.1**2 + 0.2 * 0.4**3 * 0.8)
    a_t = 1 + 1 / math.sqrt(3.4 * 0.4 + 2 * 19 * 0.05 * 1.1**2 + 1.0 * 0.4**2 * 0.8)
    phi = 1 / (4 * math.sqrt(5 / 2) + 2)
    n_b = 1 + math.sqrt(2.3 * (1 + phi) / 2) * 10 ** -(0.33 + sS / 1e6 / 712)
    n_t = 1 + math.sqrt(1.15 / 2) * 10 ** -(0.33 + sS / 1e6 / 712)
    b_b, b_t = a_b / n_b, a_t / n_t
    assert r.notch.beta["b"] == pytest.approx(b_b, rel=1e-9) and r.notch.beta["t"] == pytest.approx(b_t, rel=1e-9)
    M, T = RA * 0.180, 300.0
    sba, tm = M / wb(0.04), T / (2 * wb(0.04))
    Kb = b_b / K2(40) + 1 / KF - 1
    gF = 1.05 if a_b <= 2 else 1.1
    FKb = K1S * 1.2 * gF * 490e6
    WK, psi, ADK = _hand_case2(350e6, Kb, K1B, sB, FKb, math.sqrt(3) * tm, sba)
    assert r.S_D == pytest.approx(ADK / sba, rel=1e-9)
    assert r.S_F == pytest.approx(1 / math.hypot(sba / FKb, tm / (K1S * 1.2 * 490e6 / math.sqrt(3))), rel=1e-9)
    assert r.valid

    # keyway at its left end x = 280 mm (full torque, M = R_A·0.26): Table 1, eq. (3), K_F = 1
    r = row("keyseat gear", 280)
    bs0 = 3.0 * (sB / 1e9) ** 0.38
    bt0 = 0.56 * bs0 + 0.1

    def K3(dmm, al):
        return 1 - 0.2 * lg(al) * lg(dmm / 7.5) / lg(20)

    bs, bt = bs0 * K3(40, bs0) / K3(40, bs0), bt0 * K3(40, bt0) / K3(40, bt0)  # d = d_BK = 40 mm
    assert r.notch.beta["b"] == pytest.approx(bs, rel=1e-12) and r.notch.beta["t"] == pytest.approx(bt, rel=1e-12)
    M = RA * 0.260
    sba = M / wb(0.04)
    FKb = K1S * 1.2 * 1.0 * 490e6
    WK, psi, ADK = _hand_case2(350e6, bs / K2(40), K1B, sB, FKb, math.sqrt(3) * tm, sba)
    assert r.S_D == pytest.approx(ADK / sba, rel=1e-9) and r.valid
    assert "1.3 times lower" not in " ".join(r.notes)  # a mean torque passes this end

    # press fit: the pulley seat's right edge x = 120 mm on the 50 mm section (T passes it)
    r = row("press fit pulley", 120)
    bs0 = 2.7 * (sB / 1e9) ** 0.43
    bs = bs0 * K3(40, bs0) / K3(50, bs0)
    assert r.notch.beta["b"] == pytest.approx(bs, rel=1e-12)
    assert r.notch.beta["t"] == pytest.approx(0.65 * bs0 * K3(40, 0.65 * bs0) / K3(50, 0.65 * bs0), rel=1e-12)
    M = RA * 0.100
    sba, tm50 = M / wb(0.05), 300.0 / (2 * wb(0.05))
    WK, psi, ADK = _hand_case2(350e6, bs / K2(50), K1B, sB, K1S * 1.2 * 490e6, math.sqrt(3) * tm50, sba)
    assert r.S_D == pytest.approx(ADK / sba, rel=1e-9) and r.valid
    assert sorted(round(x.x * 1e3, 9) for x in d.sections if x.feature == "press fit pulley") == [80.0, 120.0]

    # a plain section: β = 1, K_F from Rz; and the torsion factor K_τ takes K_Fτ
    r = next(x for x in d.sections if x.feature == "plain")
    dmm = r.od * 1e3
    assert r.result.K["b"] == pytest.approx(1 / K2(dmm) + 1 / KF - 1, rel=1e-12)
    assert r.result.K["t"] == pytest.approx(1 / K2(dmm) + 1 / KFt - 1, rel=1e-12)
    # the stage's S_D and S_F: the smallest over the (all valid) rows
    assert d.S_D == min(x.S_D for x in d.sections) and d.S_F == min(x.S_F for x in d.sections)
    assert not d.invalid and not d.governs


def test_rz_given_per_surface(tmp_path):
    """surface: {outer: {finish, Rz}}: the given Rz sets K_F of the plain and shoulder rows."""
    case = copy.deepcopy(HAND)
    case["surface"] = {"outer": {"finish": "machined", "Rz": 6.3}, "bore": "hot-rolled"}
    r = shaftfem.check(write_case(tmp_path, case), fe=False)
    sB = 700e6 * (1 - 0.26 * lg(50 / 16))
    row = next(x for x in r.din743.sections if x.feature == "shoulder")
    assert row.result.KF["b"] == pytest.approx(1 - 0.22 * lg(6.3) * (lg(sB / 1e6 / 20) - 1), rel=1e-12)
    js = r.to_dict()
    assert js["model"]["roughness_Rz_um"] == {"outer": 6.3, "bore": 100.0, "keyseat": 25.0}
    assert js["din743"]["roughness_Rz_um"] == 6.3


# ------------------------------------------------------------------ the paper's tubes: validity


@pytest.fixture(scope="module")
def shipped():
    """The paper's three shafts, closed form (one check each for every test here)."""
    return {
        s: shaftfem.check(LOADCASES / f"{s}.yaml", fe=False) for s in ("cvt_rear_axle", "manual_rear_axle", "jackshaft")
    }


@pytest.fixture(scope="module")
def cvt(shipped):
    return shipped["cvt_rear_axle"]


def test_cvt_axle_keyseats_not_valid_and_never_govern(cvt):
    d = cvt.din743
    keyseats = [r for r in d.sections if r.feature.startswith("keyseat")]
    assert keyseats and all(not r.valid for r in keyseats)
    assert all(
        "ligament under the keyseat (1 mm to the bore) is thinner than its depth t1 2.5 mm" in r.reasons[0]
        for r in keyseats
    )
    valid = [r for r in d.sections if r.valid]
    assert valid and all(r.feature == "plain" for r in valid)
    assert d.S_D == min(r.S_D for r in valid) > min(r.S_D for r in keyseats)  # the invalid rows would govern
    assert d.governed_by == "plain section"
    # what to rely on instead: the Shigley check at that keyseat (closed form here: its thin-wall estimate)
    disc = next(r for r in keyseats if r.feature == "keyseat disc-a")
    assert disc.fallback[1] == pytest.approx(min(s.fos for s in cvt.fatigue.sections if s.feature == "keyseat disc-a"))
    assert "thin-wall estimate" in disc.fallback[0]
    assert any("DIN 743 does not apply at keyseat disc-a" in w for w in cvt.warnings)
    # Shigley governs the shipped file: the verdict's checks carry no DIN check
    assert "fatigue" in [c.name for c in cvt.checks] and not any("DIN" in c.name for c in cvt.checks)


def test_cvt_disc_keyseat_hand_derived(cvt):
    """The disc keyseat's inboard end x = 702.5 mm (acceleration ↔ braking), derived by hand on the full
    32/25 tube with the two-keyway factor (S_D 1.518; one key 1.742): the review's 1.70 / 1.59 took
    K_F from Rz 25 µm, which DIN 743-2 Table 1 sets to 1 for keyways (the C50 exam above)."""
    r = next(x for x in cvt.din743.sections if x.feature == "keyseat disc-a" and abs(x.x - 0.7025) < 1e-9)
    assert r.cycle == ("acceleration", "braking")
    sB = 394.72e6  # structural, d_eff 32 mm: K1 = 1 (eqs. (10), (11))
    b0 = 3.0 * (sB / 1e9) ** 0.38
    bt0 = 0.56 * b0 + 0.1

    def K3(dmm, al):
        return 1 - 0.2 * lg(al) * lg(dmm / 7.5) / lg(20)

    bs, bt = 1.15 * b0 * K3(40, b0) / K3(32, b0), 1.15 * bt0 * K3(40, bt0) / K3(32, bt0)
    K2 = 1 - 0.2 * lg(32 / 7.5) / lg(20)
    W = wb(0.032, 0.025)
    st = {c: cvt.statics.cases[c].at(0.7025, -1) for c in ("acceleration", "braking")}
    Ma = max(math.hypot(q.My, q.Mz) for q in st.values())
    Ts = [q.T for q in st.values()]
    ta, tm = (max(Ts) - min(Ts)) / 2 / (2 * W), abs(max(Ts) + min(Ts)) / 2 / (2 * W)
    sba = Ma / W
    mv = math.sqrt(3) * tm
    WKb, psib, ADKb = _hand_case2(0.5 * sB, bs / K2, 1.0, sB, 1.1 * 294.74e6, mv, sba)
    WKt, psit, ADKt = _hand_case2(0.3 * sB, bt / K2, 1.0, sB, 294.74e6 / math.sqrt(3), mv / math.sqrt(3), ta)
    SD = 1 / math.hypot(sba / ADKb, ta / ADKt)
    assert r.S_D == pytest.approx(SD, rel=1e-9) and SD == pytest.approx(1.518, abs=5e-4)


def test_jackshaft_keyseats_valid(shipped):
    """19/11.4 tube, 3/64 in keyseats: ligament 2.61 mm ≥ depth 1.19 mm: valid."""
    r = shipped["jackshaft"]
    assert all(x.valid for x in r.din743.sections) and r.din743.governed_by.startswith("keyseat")


def _variant(tmp_path, **edit):
    case = copy.deepcopy(HAND)
    for k, v in edit.items():
        case[k] = v
    return shaftfem.check(write_case(tmp_path, case), fe=False).din743


def test_validity_rules_shoulder_press_fit_keyways(tmp_path):
    # a tube whose wall under the shoulder (1.5 mm) is thinner than the 5 mm step, and a sharp fillet
    d = _variant(
        tmp_path,
        shaft={"segments": [{"length": 200, "od": 50, "id": 37}, {"length": 200, "od": 40, "id": 37, "fillet": 0.1}]},
        din743={"press_fits": ["pulley"]},
    )
    sh = next(r for r in d.sections if r.feature == "shoulder")
    assert not sh.valid and any("r/t = 0.02 < 0.03" in q for q in sh.reasons)
    assert any("wall under the shoulder (1.5 mm) is thinner than the step t 5 mm" in q for q in sh.reasons)
    pf = [r for r in d.sections if r.feature == "press fit pulley"]
    assert pf and all(not r.valid and "d_i/d 0.74 > 0.5" in r.reasons[0] for r in pf)
    assert pf[0].fallback == (
        "nothing else checks a press fit: treat this seat as unverified (a solid shaft, or a test)",
        None,
    )
    # three keyways at one section: Table 1 gives one or two
    ks = [{"name": f"k{i}", "x": 300, "length": 40, "width": 8, "depth": 4, "angle": 120 * i} for i in range(3)]
    d = _variant(tmp_path, shaft={"segments": HAND["shaft"]["segments"], "keyseats": ks})
    assert all(not r.valid and "3 keyways" in r.reasons[0] for r in d.sections if r.feature.startswith("keyseat"))


def test_rotating_bending_without_mean_torque_note(hand):
    r = next(x for x in hand.din743.sections if x.feature == "keyseat gear" and abs(x.x - 0.320) < 1e-9)
    assert r.stresses.m["t"] == 0 and any("1.3 times lower" in n for n in r.notes)


# ------------------------------------------------------------------ DIN 743 first: it governs the verdict


def test_din743_first_governs_the_verdict(tmp_path):
    doc = yaml.safe_load((LOADCASES / "cvt_rear_axle.yaml").read_text())
    doc["shaft"] = str((LOADCASES / doc["shaft"]).resolve())
    doc["fatigue"]["standards"] = ["din743", "shigley"]
    doc.pop("duty")
    r = shaftfem.check(write_case(tmp_path, doc), fe=False)
    chk = {c.name: c for c in r.checks}
    assert "fatigue" not in chk
    assert chk["fatigue (DIN 743 S_D)"].fos == r.din743.S_D and chk["fatigue (DIN 743 S_D)"].passed
    assert chk["static (DIN 743 S_F)"].fos == r.din743.S_F
    # the invalid keyseats still count: the Shigley check there is a check of the verdict
    fb = chk["fatigue where DIN 743 does not apply (Shigley)"]
    assert fb.fos == pytest.approx(r.fatigue.fos) and not fb.passed and r.verdict == "fail"
    js = r.to_dict()
    assert js["din743"]["governs"] is True and js["checks"]["fatigue (DIN 743 S_D)"]["pass"] is True


# ------------------------------------------------------------------ results, report, compare, sweep

CONTRACT_ROW = {
    "x_mm",
    "feature",
    "beta_sigma",
    "beta_tau",
    "K1",
    "K2",
    "KF_sigma",
    "KF_tau",
    "K_sigma",
    "K_tau",
    "sigma_WK_MPa",
    "tau_WK_MPa",
    "psi_sigma",
    "psi_tau",
    "sigma_a_MPa",
    "tau_a_MPa",
    "sigma_mv_MPa",
    "S_D",
    "S_F",
    "valid",
    "notes",
}


def test_results_keys(cvt, tmp_path):
    js = cvt.to_dict()
    d = js["din743"]
    assert {"S_D", "S_F", "governed_by", "case"} <= set(d) and d["case"] == 2
    assert d["S_D"] == pytest.approx(cvt.din743.S_D, abs=5e-5)
    for s in d["sections"]:
        assert CONTRACT_ROW <= set(s)
    assert all(not s["valid"] and s["rely_on"]["fos"] is not None for s in d["sections"] if s["feature"] != "plain")
    assert d["material"]["class"] == "structural" and d["material"]["sigma_S_MPa"] == 294.74
    assert js["model"]["material"]["din743"]["d_B_mm"] == 16.0
    json.dumps(js)  # serialisable
    # a file without din743 in its standards has no din743 block
    case = copy.deepcopy(HAND)
    case["fatigue"] = {"rotating": True}
    case.pop("din743")
    assert "din743" not in shaftfem.check(write_case(tmp_path, case), fe=False).to_dict()


def test_report_has_the_din743_table(paper_report):
    """The session's closed-form CVT report (tests/conftest.py): the CVT axle's file lists din743."""
    from pdftools import pdf_text

    r, _, out = paper_report("cvt_rear_axle")
    assert r.din743 is not None
    text = " ".join(pdf_text(out / "report.pdf").split())  # table cells wrap
    assert "DIN 743-1/-2/-3, beside Shigley" in text and "Shigley FOS" in text
    assert "Where DIN 743 does not apply" in text and "DIN 743 does not apply at keyseat disc-a" in text


def test_compare_and_sweep_rows_carry_S_D_S_F(tmp_path, capsys, shipped):
    cvt, man = LOADCASES / "cvt_rear_axle.yaml", LOADCASES / "manual_rear_axle.yaml"
    rc = run_cli(["compare", cvt, man, "--out", tmp_path / "cmp", "--quiet"])
    assert rc == 0
    out = capsys.readouterr().out
    assert any(ln.split()[:3] == ["DIN", "743", "S_D"] for ln in out.splitlines())
    assert any("DIN 743 not valid at" in ln and ln.count("4 keyseats") == 2 for ln in out.splitlines())
    cmp = json.loads((tmp_path / "cmp" / "compare.json").read_text())
    for dsg, f in zip(cmp["designs"], ("cvt_rear_axle", "manual_rear_axle")):
        res = shipped[f].to_dict()["din743"]
        assert dsg["din743"]["S_D"] == pytest.approx(res["S_D"], abs=5e-5)  # 6 digits against 4 decimals
        assert dsg["din743"]["S_F"] == pytest.approx(res["S_F"], abs=5e-5)
        assert sorted(dsg["din743"]["not_valid"]) == sorted(
            "keyseat " + k for k in ("sprocket-a", "sprocket-b", "disc-a", "disc-b")
        )
    from shaftfem.io.sweepdoc import design_hash, resolved
    from shaftfem.studies.sweep import run_design

    doc = resolved(cvt)
    row = run_design(doc, str(cvt), {}, False, "default", design_hash(doc, False, "default"))
    want = shipped["cvt_rear_axle"].to_dict()["din743"]
    assert row["din743"]["S_D"] == want["S_D"] and row["din743"]["S_F"] == want["S_F"]


# ------------------------------------------------------------------ the README's DIN 743 numbers


@pytest.mark.parametrize(
    "stem, S_D, S_F, rows",
    [
        (
            "cvt_rear_axle",
            2.46,
            4.21,
            {
                "keyseat sprocket-a": (222.5, 1.90, 4.73),
                "keyseat disc-a": (702.5, 1.52, 4.23),
                "plain": (755.0, 2.46, 4.21),
            },
        ),
        (
            "manual_rear_axle",
            3.47,
            4.97,
            {
                "keyseat disc-a": (222.5, 2.14, 5.00),
                "keyseat sprocket-a": (622.5, 2.18, 5.02),
                "plain": (125.0, 3.47, 4.97),
            },
        ),
        ("jackshaft", 4.18, 4.85, {"keyseat cvt-a": (35.0, 4.21, 4.85), "keyseat sprocket-a": (100.0, 4.18, 4.85)}),
    ],
)
def test_readme_table(shipped, stem, S_D, S_F, rows):
    """README "DIN 743 beside Shigley": S_D, S_F and each feature's row of smallest S_D (3 digits as printed)."""
    d = shipped[stem].din743
    assert d.S_D == pytest.approx(S_D, abs=5e-3) and d.S_F == pytest.approx(S_F, abs=5e-3)
    for feature, (x, sd, sf) in rows.items():
        r = min((s for s in d.sections if s.feature == feature), key=lambda s: s.S_D)
        assert (
            r.x * 1e3 == pytest.approx(x)
            and r.S_D == pytest.approx(sd, abs=5e-3)
            and r.S_F == pytest.approx(sf, abs=5e-3)
        )


def test_readme_jackshaft_yield_line_and_case_1(tmp_path, shipped):
    """Case 2: every jackshaft row sits on the yield line (S_D the same at the keyseat and the plain
    section); case 1: 5.50 at the keyseats, 7.68 plain (README)."""
    d = shipped["jackshaft"].din743
    r = next(s for s in d.sections if s.feature == "keyseat sprocket-a" and abs(s.x - 0.1) < 1e-9)
    assert r.result.ADK_branch["b"] == r.result.ADK_branch["t"] == "yield limit"
    doc = yaml.safe_load((LOADCASES / "jackshaft.yaml").read_text())
    doc["shaft"] = str((LOADCASES / doc["shaft"]).resolve())
    doc["din743"] = {"case": 1}
    d1 = shaftfem.check(write_case(tmp_path, doc), fe=False).din743
    assert d1.S_D == pytest.approx(5.50, abs=5e-3) and d1.settings.case == 1
    assert min(s.S_D for s in d1.sections if s.feature == "plain") == pytest.approx(7.68, abs=5e-3)


def test_net_section_reading_is_orientation_only(cvt):
    """Invalid tube keyways carry the DIN factors on the net section (README: 0.62 at the disc keyseat),
    never a governing number."""
    r = min((s for s in cvt.din743.sections if s.feature == "keyseat disc-a"), key=lambda s: s.S_D)
    assert r.S_D_net == pytest.approx(0.62, abs=5e-3) and r.S_D_net < r.S_D
    assert cvt.din743.S_D > 2 and all(s.S_D_net is None for s in cvt.din743.sections if s.valid)


def test_S_F_over_every_case_even_outside_the_cycle(tmp_path):
    """fatigue.cycle narrows S_D's cycles, not S_F: a doubled-load case outside the cycle sets S_F
    (half the run case's at every row: the stresses are linear in the loads)."""
    case = copy.deepcopy(HAND)
    run = case["cases"]["run"]["loads"]
    case["cases"]["overload"] = {
        "loads": [{**ld, "force": [2 * f for f in ld.get("force", [0, 0])], "torque": 2 * ld["torque"]} for ld in run]
    }
    case["fatigue"]["cycle"] = ["run"]
    d = shaftfem.check(write_case(tmp_path, case), fe=False).din743
    base = shaftfem.check(write_case(tmp_path, HAND, "base.yaml"), fe=False).din743
    for r, b in zip(d.sections, base.sections):
        assert r.case_F == "overload" and r.S_F == pytest.approx(b.S_F / 2, rel=1e-9)
        assert r.cycle == ("run",) and r.S_D == pytest.approx(b.S_D, rel=1e-12)
