"""Life past yield (issue 23): notch rules, strain-life damage, HCM memory, and the local strain
approach on the paper's CVT axle. Every fixture names its source; the tolerances say why."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import rainflow
from conftest import LOADCASES
from helpers import base_case, check_json, write_case
from scipy.optimize import elementwise

import shaftfem
from shaftfem.assess import local_strain as ls
from shaftfem.strength.hcm import hcm_path, local_loops, local_path, rotate_to_peak
from shaftfem.strength.strainlife import (
    CyclicCurve,
    component_curve,
    log_sum_exp_root,
    morrow_life,
    notch_range,
    notch_stress,
    reversed_strength,
    swt_life,
    uniform_material_law,
)

MPA = 1e6

# SAE 1005, Lee, Pan, Hathaway & Barkey, Fatigue Testing and Analysis (2005), ch. 5, the notched-plate
# example, as github dfieser/lcf-strain-life tests/test_notch.py (a6a8d40) encodes it: E 207000, K' 1240,
# n' 0.27, sigma_f' 886, b -0.14, eps_f' 0.28, c -0.5; Kt 2.53, S_a 100 MPa, R = -1.
SAE1005 = CyclicCurve(E=207e9, K_prime=1240e6, n_prime=0.27, sigma_f=886e6, b=-0.14, eps_f=0.28, c=-0.5)
# FKM-nonlinear (2019), example 2.7.1 ("akademisches Beispiel"), as pyLife's tests give it
# (tests/materiallaws/test_notch_approximation_law.py; tests/stress/rainflow/test_fkm_nonlinear.py):
# E 206000, K' 1184, n' 0.187 (the guideline's estimate for Rm 600), K_p 3.5. Strain-life constants are not
# used by these fixtures (the notch rule and memory only); any negative b, c will do.
FKM = CyclicCurve(E=206e9, K_prime=1184e6, n_prime=0.187, sigma_f=900e6, b=-0.1, eps_f=0.5, c=-0.6)
KP = 3.5
# SAE J1099 1020 hot-rolled (the library's AISI 1020 cyclic block; the contract's example)
HR1020 = CyclicCurve(E=203e9, K_prime=772e6, n_prime=0.18, sigma_f=896e6, b=-0.12, eps_f=0.41, c=-0.51)


# ---------------------------------------------------------------- notch rules


def test_neuber_sae1005_notched_plate():
    # Lee et al. 2005 ch. 5: local stress 182 MPa, eps_a 0.00170, 2N_f 1.08e5 reversals (the book's rounding;
    # the repository's tolerances: 1 MPa, 2e-5, 5 %). Fully reversed: the loop's amplitude is the first
    # loading's at S_a (Masing), and Morrow at zero mean is Coffin-Manson-Basquin.
    s = 2.53 * 100e6
    sig = float(notch_stress(s, SAE1005))
    assert sig / MPA == pytest.approx(182.0, abs=1.0)
    assert float(SAE1005.strain(sig)) == pytest.approx(0.00170, abs=2e-5)
    hi, lo, ea = (float(v) for v in ls.two_point_loops(s, -s, SAE1005))
    assert hi == pytest.approx(sig, rel=1e-12) and lo == pytest.approx(-sig, rel=1e-12)
    assert ea == pytest.approx(float(SAE1005.strain(sig)), rel=1e-12)
    assert 2 * float(morrow_life(ea, 0.0, SAE1005)) == pytest.approx(1.08e5, rel=0.05)


def test_extended_neuber_fkm_example():
    # FKM-nonlinear 2.7.1 (p. 74) primary branch: L 359.3 -> sigma 299.78 MPa, eps 0.0021; the guideline's
    # value sits 0.02 % above the exact root (pyLife's tolerance 1e-3 on the stress); strain to its 2 digits.
    sig = float(notch_stress(359.3e6, FKM, "extended-neuber", KP))
    assert sig / MPA == pytest.approx(299.78, rel=1e-3)
    assert float(FKM.strain(sig)) == pytest.approx(0.0021, rel=0.01)
    # secondary branch (pyLife: "matrix AST p. 162"): dL 700.518 -> dsigma 590.289 MPa, deps 0.4051e-2
    dsig, deps = notch_range(700.518e6, FKM, "extended-neuber", KP)
    assert float(dsig) / MPA == pytest.approx(590.289, rel=1e-3)
    assert float(deps) == pytest.approx(0.4051e-2, rel=2e-3)
    # with L/K_p elastic the rule is Neuber's (the limit-load curve's strain is then L/E)
    assert float(notch_stress(100e6, FKM, "extended-neuber", KP)) == pytest.approx(
        float(notch_stress(100e6, FKM, "neuber")), rel=1e-3
    )


def test_glinka_satisfies_the_energy_balance_and_lies_below_neuber():
    # ESED (Molski & Glinka 1981): sigma^2/(2E) + sigma/(1+n')(sigma/K')^(1/n') = s^2/(2E), derived in the
    # module doc; the plastic work term is smaller than Neuber's, so the strain is smaller.
    c = SAE1005
    for s in (150e6, 253e6, 600e6):
        sig = float(notch_stress(s, c, "glinka"))
        energy = sig**2 / (2 * c.E) + sig / (1 + c.n_prime) * (sig / c.K_prime) ** (1 / c.n_prime)
        assert energy == pytest.approx(s**2 / (2 * c.E), rel=1e-10)
        assert c.strain(sig) < c.strain(float(notch_stress(s, c, "neuber")))


def test_masing_branch_is_twice_the_first_loading_at_half_the_range():
    # the doubled curve: delta-eps(delta-sigma) = 2 eps(delta-sigma / 2) and Neuber's d-sigma*d-eps = ds^2/E
    dsig, deps = notch_range(900e6, HR1020)
    assert float(dsig * deps) == pytest.approx((900e6) ** 2 / HR1020.E, rel=1e-10)
    half = float(dsig) / 2
    assert float(deps) == pytest.approx(2 * float(HR1020.strain(half)), rel=1e-12)


def test_newton_kernel_matches_scipy_find_root():
    # the hand-written solver (log-sum-exp Newton) against scipy's bracketing root finder
    rng = np.random.default_rng(5)
    s = rng.uniform(1e6, 2500e6, 2000)
    mine = notch_stress(s, HR1020)

    def f(x, s):
        return x * HR1020.strain(x) - s**2 / HR1020.E

    ref = elementwise.find_root(f, (np.zeros_like(s), s), args=(s,), tolerances={"xrtol": 1e-14}).x
    assert np.max(np.abs(mine / ref - 1)) < 1e-9
    assert float(log_sum_exp_root(2.0, 1.0, 3.0, 2.0, 2 * np.e + 3 * np.e**2, 4.0)) == pytest.approx(1.0, abs=1e-12)


# ---------------------------------------------------------------- damage parameters and material law


def test_swt_and_morrow_invert_their_curves():
    # at a chosen life the strain-life equations give (eps_a, sigma_max); inverting must return that life
    c = HR1020
    for N in (2e2, 5e3, 3e5, 1e7):
        r = 2 * N
        ea = c.sigma_f / c.E * r**c.b + c.eps_f * r**c.c
        assert float(morrow_life(ea, 0.0, c)) == pytest.approx(N, rel=1e-9)
        smax = c.sigma_f * r**c.b
        assert float(swt_life(smax, ea, c)) == pytest.approx(N, rel=1e-9)
    # Morrow: a tensile mean shortens, a compressive one lengthens the life
    ea = 0.002
    assert morrow_life(ea, 100e6, c) < morrow_life(ea, 0.0, c) < morrow_life(ea, -100e6, c)
    assert float(swt_life(-10e6, ea, c)) == math.inf  # no tensile peak: no SWT damage


def test_uniform_material_law_constants():
    # Baeumel & Seeger 1990 as dfieser/lcf-strain-life tests/test_estimate.py checks it: Su 500, E 200000 ->
    # sigma_f' 750, b -0.087, eps_f' 0.59, c -0.58, K' 825, n' 0.15; Su 1000: psi = 1.375 - 125*0.005 = 0.75
    c = uniform_material_law(500e6, 200e9)
    assert (c.sigma_f / MPA, c.b, c.eps_f, c.c, c.K_prime / MPA, c.n_prime) == pytest.approx(
        (750, -0.087, 0.59, -0.58, 825, 0.15)
    )
    assert uniform_material_law(1000e6, 200e9).eps_f == pytest.approx(0.59 * 0.75)


def test_component_curve_passes_through_the_sn_knee():
    # the component curve's fully reversed strength at the knee is the S-N line's endurance; at the first
    # reversal the elastic line is the specimen's (sigma_f' kept), as Shigley's line keeps f*Sut at 1e3
    Se = 127.16e6
    c = component_curve(HR1020, Se, 1e6)
    assert reversed_strength(c, 1e6) == pytest.approx(Se, rel=1e-10)
    assert c.sigma_f == HR1020.sigma_f and c.b < HR1020.b
    # and so Neuber + SWT's load factor at 1e6 on a fully reversed cycle is Se/s_a, Goodman's at zero mean
    sa = 600e6
    assert float(ls.cycle_fos(sa, -sa, c, "swt", "neuber", 1e6)[0]) == pytest.approx(Se / sa, rel=1e-8)
    # a component stronger than the specimen turns the line the other way
    assert component_curve(HR1020, 1.1 * reversed_strength(HR1020, 1e6), 1e6).b > HR1020.b


# ---------------------------------------------------------------- memory (HCM)


def test_hcm_cycles_are_rainflows():
    # the closed loops of the stabilised path are the rainflow cycles of the block rotated to its largest
    # |s| and closed there (ASTM E1049-85 for repeated histories), as the rainflow package counts them
    rng = np.random.default_rng(1)
    for _ in range(500):
        s = rng.normal(size=rng.integers(2, 14))
        r = rotate_to_peak(s[None, :])[0][0]
        mine = sorted(round(abs(r[i] - r[j]), 9) for i, j in hcm_path(r).cycles)
        lib = []
        for rng_, _, cnt, _, _ in rainflow.extract_cycles(np.r_[r, r[0]]):
            lib += [round(rng_, 9)] * int(round(2 * cnt))
        assert sorted(mine * 2) == sorted(lib)


def test_hcm_reproduces_fkm_nonlinear_example_2_7_1():
    # FKM-nonlinear 2019 example 2.7.1, table 2.24 (pyLife tests/stress/rainflow/test_fkm_nonlinear.py,
    # TestHCMExample1): the loads c*gamma_L*[100, -200, 100, -250, 200, 0, 200, -200], factor 1.43696, repeated;
    # the second run's (stabilised) loops: -287.392/143.696 twice with S -256.454/156.913, -359.24/287.392 with
    # S -299.686/261.297, 0/287.392 with S -23.629/261.297 (MPa). pyLife bins the loads (rounds them up to
    # 1/100 of the maximum): 0.1 % covers that.
    L = np.array([100, -200, 100, -250, 200, 0, 200, -200]) * 1.43696e6
    lp = local_loops(L[None, :], FKM, "extended-neuber", KP)
    got = sorted(
        (round(L[i] / MPA, 2), round(L[j] / MPA, 2), smin / MPA, smax / MPA)
        for (i, j), smin, smax in zip(lp.points[0], lp.sigma_min[0], lp.sigma_max[0])
    )
    want = [
        (-287.39, 143.7, -256.454, 156.913),
        (-287.39, 143.7, -256.454, 156.913),
        (-359.24, 287.39, -299.686, 261.297),
        (0.0, 287.39, -23.629, 261.297),
    ]
    got_n = sorted((min(a, b), max(a, b), lo, hi) for a, b, lo, hi in got)
    for g, w in zip(got_n, sorted(want)):
        assert g[:2] == pytest.approx(w[:2], abs=0.01)
        assert g[2:] == pytest.approx(w[2:], rel=1e-3, abs=0.05)
    sig, eps, parent, loops = local_path(L, FKM, "extended-neuber", KP)
    assert eps[3] == pytest.approx(-0.002099, rel=2e-3)  # table 2.24: eps_min of the -359.24 loop


def test_two_step_history_relaxed_mean_by_hand():
    # One big cycle 0 -> s1 -> 0 and n small cycles about s1 between s1 and s1 - ds, repeated. Built from
    # chosen local values so the expected path is exact: the root yields at s1 to sigma1 = 300 MPa
    # (s1 = sqrt(E sigma1 eps(sigma1)), Neuber's inverse), the small cycles have a local range of 40 MPa
    # (ds = 2 sqrt(E 20 eps(20)), Masing), and hang from the big loop's tip: sigma_max = 300, sigma_min = 260 MPa.
    c = HR1020

    def s_of(sig):
        return math.sqrt(c.E * sig * float(c.strain(sig)))

    s1, ds = s_of(300e6), 2 * s_of(20e6)
    block = np.array([s1, s1 - ds, s1, 0.0])  # the small cycle once, then unload
    lp = local_loops(block[None, :], c)
    small = [k for k, (i, j) in enumerate(lp.points[0]) if i >= 0 and abs(abs(block[i] - block[j]) - ds) < 1e-3]
    assert len(small) == 1
    k = small[0]
    assert lp.sigma_max[0, k] == pytest.approx(300e6, rel=1e-9)
    assert lp.sigma_min[0, k] == pytest.approx(260e6, rel=1e-9)
    ea = float(c.strain(20e6))
    assert lp.eps_a[0, k] == pytest.approx(ea, rel=1e-9)
    relaxed = float(swt_life(300e6, ea, c))
    elastic_mean = float(swt_life(s1, ds / 2 / c.E, c))  # the elastic reading: tip at s1, elastic amplitude
    assert float(swt_life(lp.sigma_max[0, k], lp.eps_a[0, k], c)) == pytest.approx(relaxed, rel=1e-9)
    # the elastic mean overstates sigma_max by s1/300 MPa (2.3x here) and shortens the life
    assert s1 / 300e6 > 2.0 and elastic_mean < relaxed / 10


# ---------------------------------------------------------------- safety factor and switching


def test_fos_is_the_load_factor_at_the_design_life():
    # Neuber + SWT on a fully reversed cycle: sigma_max*eps_a*E = s_a^2 exactly (both branches conserve
    # sigma*eps = s^2/E and the loop is symmetric), so the load factor at N is P_SWT(N)/s_a in closed form.
    c = HR1020
    sa = np.array([150e6, 400e6, 900e6])
    fos = ls.cycle_fos(sa, -sa, c, "swt", "neuber", 1e6)
    r = 2e6
    P = math.sqrt(c.E * (c.sigma_f**2 / c.E * r ** (2 * c.b) + c.sigma_f * c.eps_f * r ** (c.b + c.c)))
    assert fos == pytest.approx(P / sa, rel=1e-8)
    loops = ls.cycle_loops(fos * sa, -fos * sa, c, "swt", "neuber")
    assert loops.life == pytest.approx(1e6, rel=1e-6)


def test_switching_rule():
    c = HR1020
    sy = c.cyclic_yield  # K' 0.002^n' = 252.2 MPa
    assert sy / MPA == pytest.approx(772 * 0.002**0.18, rel=1e-12)
    assert list(ls.applies("auto", [0.9 * sy, 1.1 * sy, 0.5 * sy], [1e6, 1e6, 5e3], c)) == [False, True, True]
    assert list(ls.applies("stress-life", [2 * sy], [10.0], c)) == [False]
    assert list(ls.applies("local-strain", [1.0], [1e9], c)) == [True]
    assert float(ls.sn_floor(12.0)) == 1e3


# ---------------------------------------------------------------- the paper's CVT axle (closed form)


def test_cvt_axle_life_past_yield_closed_form(tmp_path):
    # The review's band (issue 23) for the FE run is in test_fe_paper. Here the closed form's thin-wall
    # estimate at the disc keyseat; since issue 28 it no longer counts the keyseat twice and its root
    # stays elastic with Neuber's q (a stress life of 3.1e4 cycles), so the check takes notch: full
    # (Kf = Kt, the chart's peak on the full section): the root yields, local strain 3.5e4 cycles, 3600 laps.
    import yaml

    d = yaml.safe_load((LOADCASES / "cvt_rear_axle.yaml").read_text())
    d["shaft"] = str(LOADCASES.parent / "geometry" / "cvt_rear_axle.yaml")
    d["fatigue"]["notch"] = "full"
    rc, res = check_json(write_case(tmp_path, d), tmp_path)
    f = res["fatigue"]
    assert f["life_method"] == "local-strain"
    assert 1e4 <= f["life_cycles"] <= 1e5
    lsj = f["local_strain"]
    assert lsj["method"] == "neuber" and lsj["damage_parameter"] == "swt"
    assert lsj["elastic_notch_max_MPa"] > lsj["cyclic"]["cyclic_yield_MPa"]
    assert lsj["sigma_max_MPa"] < lsj["elastic_notch_max_MPa"]  # the root yielded
    assert "SAE J1099" in lsj["material_source"] and lsj["estimated"] is False
    du = f["duty"]
    assert du["life_method"] == "local-strain" and 1000 <= du["life_blocks"] <= 10000
    keys = {s["feature"]: s["life_method"] for s in f["sections"]}
    assert keys["keyseat disc-a"] == "local-strain" and keys["plain"] == "stress-life"


def test_stress_life_mode_never_reads_the_line_below_1e3(tmp_path):
    d = base_case()
    d["fatigue"]["life"] = "stress-life"
    d["cases"]["drive"]["loads"][0]["torque"] = 1000  # a hub torque that yields the keyseat root (the local
    d["cases"]["drive"]["loads"][1]["torque"] = -1000  # strain life below 1e3: 755 cycles since issue 28's thin wall)
    rc, res = check_json(write_case(tmp_path, d), tmp_path)
    f = res["fatigue"]
    assert f["life_method"] == "stress-life" and f["life_cycles"] == 1000
    assert f["life_bound"] == "upper"
    assert min(s["life_cycles"] for s in f["sections"] if s["life_cycles"] != "infinite") >= 1000
    d["fatigue"]["life"] = "auto"
    rc, res2 = check_json(write_case(tmp_path, d, "auto.yaml"), tmp_path)
    assert res2["fatigue"]["life_method"] == "local-strain" and res2["fatigue"]["life_cycles"] < 1000


def test_material_without_cyclic_constants_is_estimated_and_says_so(tmp_path):
    d = base_case(material="AISI 1030 HR")
    d["cases"]["drive"]["loads"][0]["torque"] = 600
    d["cases"]["drive"]["loads"][1]["torque"] = -600
    rc, res = check_json(write_case(tmp_path, d), tmp_path)
    lsj = res["fatigue"]["local_strain"]
    assert lsj["estimated"] is True and "uniform material law" in lsj["material_source"]
    assert lsj["cyclic"]["sigma_f_MPa"] == pytest.approx(1.5 * 470, rel=1e-9)


def test_inline_cyclic_block_is_used(tmp_path):
    inline = {
        "name": "1020 HR",
        "E": 203000,
        "nu": 0.29,
        "Sut": 441,
        "Sy": 262,
        "density": 7850,
        "cyclic": {"K_prime": 772, "n_prime": 0.18, "sigma_f": 896, "b": -0.12, "eps_f": 0.41, "c": -0.51},
    }
    m = shaftfem.load(write_case(tmp_path, base_case(material=inline)))
    assert m.material.cyclic.K_prime == 772e6 and m.material.cyclic.source == "given inline in the load-case file"
    curve, est = ls.material_curve(m.material)
    assert not est and curve.sigma_f == 896e6 and curve.E == 203e9


def test_library_cyclic_blocks_are_physical():
    from shaftfem.io import materials

    seen = 0
    for name in materials.library_names():
        c = materials.from_library(name).cyclic
        if c is None:
            continue
        seen += 1
        assert 0 < c.n_prime < 1 and -1 < c.b < 0 and -2 < c.c < 0 and c.eps_f > 0 and c.K_prime > 0
        assert c.source
    assert seen >= 4


def test_duty_counts_local_loops_with_memory(tmp_path):
    # the CVT axle's lap: 8 braking events of 44 revolutions; the big loop (acceleration <-> braking) is
    # counted once per braking event and the revolutions' inner loops hang from the yielded root (notch:
    # full: the closed form's root yields since issue 28's thin-wall estimate only with Kf = Kt)
    m = shaftfem.load(LOADCASES / "cvt_rear_axle.yaml")
    m = dataclasses.replace(m, fatigue=dataclasses.replace(m.fatigue, notch="full"))
    res = shaftfem.check(m, fe=False)
    d = res.duty
    assert d.life_method == "local-strain" and d.local_path is not None
    big = max(d.cycles, key=lambda c: c.damage)
    assert big.count == pytest.approx(8.0)
    inner = [c for c in d.cycles if c.events[0] == c.events[1] and c.count > 1]
    assert inner and all(c.sigma_max_local < big.sigma_max_local * 1.0001 for c in inner)
    assert sum(c.damage for c in inner) < 0.25 * big.damage  # relaxed: the small cycles count less (0.21)
    forced = shaftfem.check(
        dataclasses.replace(m, fatigue=dataclasses.replace(m.fatigue, life="stress-life")), fe=False
    )
    assert forced.duty.life_method == "stress-life"
    assert forced.duty.life_blocks < d.life_blocks / 10


def test_extended_neuber_option_takes_kp_from_the_limit_load(tmp_path):
    # FKM-nonlinear's extended Neuber: K_p = the section's plastic limit-load factor times the elastic notch
    # stress over Sy; near the limit load the root strains more than plain Neuber says, so the life is shorter
    import yaml

    d = yaml.safe_load((LOADCASES / "cvt_rear_axle.yaml").read_text())
    d["shaft"] = str(LOADCASES.parent / "geometry" / "cvt_rear_axle.yaml")
    d["fatigue"]["notch"] = "full"  # the closed form's root yields (issue 28's thin-wall estimate)
    lives = {}
    for rule in ("neuber", "extended-neuber"):
        d["fatigue"]["notch_rule"] = rule
        rc, res = check_json(write_case(tmp_path, d, f"{rule}.yaml"), tmp_path)
        lives[rule] = res["fatigue"]["life_cycles"]
        lsj = res["fatigue"]["local_strain"]
        assert lsj["method"] == rule
        if rule == "extended-neuber":
            assert lsj["Kp"] > 1.0 and "limit-load" in lsj["Kp_source"]
    assert lives["extended-neuber"] < lives["neuber"]
    # Kp by hand at the governing section: lambda_pl * s / Sy, each factor from the public functions
    from shaftfem.assess.local_strain import plastic_limit_factor, plastic_notch_factor

    lam = float(plastic_limit_factor(100.0, 50.0, 0.032, 0.025, 294.74e6))
    assert lam == pytest.approx(
        1
        / math.hypot(
            100 / (294.74e6 * (0.032**3 - 0.025**3) / 6),
            50 / (2 * math.pi / 3 * 294.74e6 / math.sqrt(3) * (0.016**3 - 0.0125**3)),
        ),
        rel=1e-12,
    )
    assert float(plastic_notch_factor(lam, 294.74e6 / lam * 2.0, 294.74e6)) == pytest.approx(2.0)
