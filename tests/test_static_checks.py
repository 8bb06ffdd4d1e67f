"""Static strength at the weakest section (issue 10): gross, net section at each keyseat (first
yield and limit load), FE local; and the bearing slopes in the verdict.

Sources: the plain tube's section moduli (Z = π(Do⁴−Di⁴)/(32·Do), plastic Zp = (Do³−Di³)/6,
Roark 8th ed. Table A.1); Bredt's thin-walled torsion τ = T/(2·A_m·t) (Timoshenko & Goodier §115);
the issue's independent review of the CVT axle ("Bredt on the remaining wall ... puts the margin
near 1.4 (153.6 N·m braking torque at the wheel-side end of the disc keyseat)"); the simply
supported beam's end slope θ = P·L²/(16·E·I).
"""

import math
from types import SimpleNamespace

import pytest
from conftest import LOADCASES
from helpers import base_case, check_json, write_case

import shaftfem
from shaftfem.assess import static as S


def test_net_section_of_a_vanishing_keyseat_is_the_tube():
    Do, Di = 0.032, 0.025
    s = S.net_section(Do, Di, 1e-7, 1e-7)
    assert s.Z_min == pytest.approx(math.pi * (Do**4 - Di**4) / (32 * Do), rel=1e-4)  # grid: 40 radial cells
    assert s.Zp_min == pytest.approx((Do**3 - Di**3) / 6, rel=1e-6)
    assert s.area == pytest.approx(math.pi / 4 * (Do**2 - Di**2), rel=1e-12)


def test_net_section_grid_is_converged():
    """The default polar grid against one 4x finer in both directions: Z and Zp within 1e-3."""
    a = S.net_section(0.032, 0.025, 0.004, 0.0025)
    b = S.net_section(0.032, 0.025, 0.004, 0.0025, n_theta=2880, n_r=160)
    assert a.Z_min == pytest.approx(b.Z_min, rel=1e-3) and a.Zp_min == pytest.approx(b.Zp_min, rel=1e-3)
    # the cut removes material: both moduli fall below the plain tube's
    plain = S.net_section(0.032, 0.025, 1e-7, 1e-7)
    assert a.Z_min < plain.Z_min and a.Zp_min < plain.Zp_min
    assert a.t == pytest.approx(0.001) and a.A_m == pytest.approx(math.pi * 0.01425**2)


def test_cvt_axle_static_is_the_net_section():
    """The review: the 1.0 mm ligament under the disc keyseats yields first, below the required 1.5:
    near 1.4 on bending and Bredt's torsion alone, less with the key's hoop membrane (issue 28)."""
    r = shaftfem.check(LOADCASES / "cvt_rear_axle.yaml", fe=False)
    methods = {c.method for c in r.static}
    assert {"gross section", "net section, first yield", "net section, limit load"} <= methods
    gov = r.static_governing
    assert gov.method == "net section, first yield" and gov.feature.startswith("keyseat disc")
    assert gov.case == "braking"
    assert r.static_fos == min(c.fos for c in r.static)
    # derived here: Bredt on the ligament under the braking torque, the moment at the disc keyseat end
    T = 153.58
    tau = T / (2 * math.pi * 0.01425**2 * 0.001)
    cs = r.statics.cases["braking"]
    ks = r.model.shaft.keyseat("disc-a")
    M = max(cs.at(x, s).M for x in (ks.x0, ks.x, ks.x1) for s in (-1, 1))
    sigma = M / S.net_section(0.032, 0.025, 0.004, 0.0025).Z_min
    assert gov.tau == pytest.approx(tau, rel=1e-9)
    without_hoop = r.model.material.Sy / math.hypot(sigma, math.sqrt(3) * tau)
    assert without_hoop == pytest.approx(1.4, abs=0.03)  # the review's "near 1.4"
    # the key's hoop membrane: one key (the paper file's sharing: 1) presses F = 2T/d on its flank over
    # the bearing length l - b = 41 mm; the ligament carries f/2 as hoop tension, f = F/l_b, t = 1 mm
    hoop = 0.5 * (2 * T / 0.032 / 0.041) / 0.001
    vm = math.sqrt(sigma**2 + sigma * hoop + hoop**2 + 3 * tau**2)
    assert gov.feature == "keyseat disc-a"  # disc-b carries no key force (sharing 1)
    assert r.static_fos == pytest.approx(r.model.material.Sy / vm, rel=1e-9)
    assert r.static_fos == pytest.approx(1.19, abs=0.005)
    assert {c.name: c.passed for c in r.checks}["static"] is False
    # the gross section, the paper's reading, stays 4.16 (README)
    assert next(c.fos for c in r.static if c.method == "gross section") == pytest.approx(4.16, abs=0.005)


def test_limit_load_under_pure_torsion_is_the_plastic_wall():
    """No bending: n = Tp/T with Tp = 2·A_m·t·Sy/√3 (the wall's shear flow at yield)."""
    d = base_case()
    d["cases"] = {
        "drive": {
            "loads": [
                {"name": "hub-a", "x": 300, "width": 40, "torque": 100},
                {"name": "end", "x": 590, "width": 20, "torque": -100},
            ]
        }
    }
    d["fatigue"] = {"cycle": ["drive"]}
    d["keys"] = []  # the torque through the seat: no key force on the wall
    m = shaftfem.load(write_case_tmp(d))
    r = shaftfem.check(m, fe=False)
    lim = next(c for c in r.static if c.method == "net section, limit load")
    ks = m.shaft.keyseats[0]
    seg = m.shaft.segment_at(ks.x)
    t = (seg.od - seg.id) / 2 - ks.depth
    Tp = 2 * math.pi * ((seg.od + seg.id) / 4) ** 2 * t * m.material.Sy / math.sqrt(3)
    assert lim.fos == pytest.approx(Tp / 100, rel=1e-9)
    first = next(c for c in r.static if c.method == "net section, first yield")
    assert first.fos == pytest.approx(lim.fos, rel=1e-9)  # thin wall in torsion: first yield = collapse


def test_key_hoop_membrane_in_the_net_section():
    """A key in the ligament's keyseat adds its hoop membrane σθ = f/(2t) (f = 2T/(d·l_b)): first yield
    Sy/√(σθ² + 3τ²) under pure torsion, and the limit load n solves (n·T/Tp(n))² = 1 with the shear
    yield √((Sy² − (n·σθ)²)/3) left beside it, i.e. n²(σθ² + 3τ²) = Sy² for a thin wall: the
    limit load equals first yield here (derived: Tp = 2·A_m·t·τy, τ = T/(2·A_m·t))."""
    d = base_case()
    d["cases"] = {
        "drive": {
            "loads": [
                {"name": "hub-a", "x": 300, "width": 40, "torque": 100},
                {"name": "end", "x": 590, "width": 20, "torque": -100},
            ]
        }
    }
    d["fatigue"] = {"cycle": ["drive"]}
    m = shaftfem.load(write_case_tmp(d))
    r = shaftfem.check(m, fe=False)
    first = next(c for c in r.static if c.method == "net section, first yield")
    lim = next(c for c in r.static if c.method == "net section, limit load")
    ks = m.shaft.keyseats[0]
    seg = m.shaft.segment_at(ks.x)
    t = (seg.od - seg.id) / 2 - ks.depth
    tau = 100 / (2 * math.pi * ((seg.od + seg.id) / 4) ** 2 * t)
    hoop = 0.5 * (2 * 100 / seg.od / (ks.length - ks.width)) / t  # form A: l_b = l - b
    assert first.fos == pytest.approx(m.material.Sy / math.sqrt(hoop**2 + 3 * tau**2), rel=1e-9)
    assert lim.fos == pytest.approx(first.fos, rel=1e-9)
    assert "hoop membrane" in first.note


def write_case_tmp(d):
    import tempfile
    from pathlib import Path

    return write_case(Path(tempfile.mkdtemp()), d)


def test_fe_local_is_bounded_by_the_limit_load():
    m = shaftfem.load(LOADCASES / "cvt_rear_axle.yaml")
    r = shaftfem.check(m, fe=False)
    net = [c for c in r.static if c.method.startswith("net section")]
    peak = SimpleNamespace(max_von_mises=300e6)
    fe_cases = {"braking": SimpleNamespace(features={k.name: peak for k in m.shaft.keyseats})}
    local = S.fe_local_checks(m, fe_cases, net)
    n_pl = math.sqrt(m.material.E * 0.05 / m.material.Sy)  # FKM √(E·ε_ertr/Sy), ε 5 %
    limit = {c.feature: c.fos for c in net if c.method == "net section, limit load"}
    for c in local:
        assert c.fos == pytest.approx(min(n_pl * m.material.Sy / 300e6, limit[c.feature]), rel=1e-12)
    assert all(c.fos <= limit[c.feature] for c in local)


def test_bearing_slope_is_a_check_with_the_bearing_type(tmp_path):
    """Central load P on a 400 mm span: θ = P·L²/(16·E·I); the check is limit/θ, the limit the
    bearing type's (Shigley 9th ed. Table 7-2, the upper end of its range), deep-groove ball
    (0.001-0.003 rad) when not given."""
    d = base_case()
    d["cases"] = {"drive": {"loads": [{"name": "hub", "x": 300, "width": 40, "force": [-1000, 0]}]}}
    d["keys"] = []
    d["shaft"]["keyseats"] = []
    d["fatigue"] = {"cycle": ["drive"]}
    I = math.pi / 64 * (0.030**4 - 0.024**4)
    _, res = check_json(write_case(tmp_path, d), tmp_path / "a")
    theta = 1000 * 0.4**2 / (16 * res["model"]["material"]["E_MPa"] * 1e6 * I)
    assert res["checks"]["bearing slope"]["fos"] == pytest.approx(0.003 / theta, rel=1e-5)
    assert "deep-groove ball bearing assumed" in res["dynamics"]["bearing_slope_limits_rad"]["A"]["source"]
    d["supports"][0]["type"] = "self-aligning ball"
    d["supports"][1]["slope_limit"] = "0.1 deg"
    _, res2 = check_json(write_case(tmp_path, d, "b.yaml"), tmp_path / "b")
    lims = res2["dynamics"]["bearing_slope_limits_rad"]
    assert lims["A"]["limit"] == 0.052 and lims["B"]["limit"] == pytest.approx(math.radians(0.1))
    assert res2["checks"]["bearing slope"]["fos"] == pytest.approx(math.radians(0.1) / theta, rel=1e-5)


def test_bad_bearing_type_is_an_input_error(tmp_path):
    d = base_case()
    d["supports"][0]["type"] = "roller-skate"
    with pytest.raises(
        shaftfem.InputError,
        match=r"supports\[0\]\.type: unknown bearing type 'roller-skate': "
        r"one of tapered roller, .*deep-groove ball",
    ):
        shaftfem.load(write_case(tmp_path, d))


# ------------------------------------------------------------------ surface finish per surface (issue 10)
def test_surface_per_kind_of_surface(tmp_path):
    """`surface: {outer, bore, keyseat}`: the keyseat sections take the keyseat's finish (Marin ka,
    Shigley 9th ed. eq. 6-19, Table 6-2: ka = a·Sut^b), the plain sections the outer one."""
    from shaftfem.strength.sn import surface_factor

    d = base_case()
    d["surface"] = {"outer": "ground", "bore": "hot-rolled", "keyseat": "machined"}
    r = shaftfem.check(write_case(tmp_path, d), fe=False)
    Sut = r.model.material.Sut
    ks = [s for s in r.fatigue.sections if s.feature.startswith("keyseat")]
    plain = [s for s in r.fatigue.sections if s.feature == "plain"]
    d["surface"] = "ground"
    r1 = shaftfem.check(write_case(tmp_path, d, "g.yaml"), fe=False)
    ks1 = [s for s in r1.fatigue.sections if s.feature.startswith("keyseat")]
    ratio = surface_factor(Sut, "machined") / surface_factor(Sut, "ground")
    assert [s.Se for s in ks] == pytest.approx([s.Se * ratio for s in ks1], rel=1e-12)
    assert [s.Se for s in plain] == pytest.approx([s.Se for s in r1.fatigue.sections if s.feature == "plain"])
    assert r.to_dict()["model"]["surfaces"] == {"outer": "ground", "bore": "hot-rolled", "keyseat": "machined"}


def test_surface_mapping_errors_name_the_key(tmp_path):
    d = base_case()
    d["surface"] = {"outer": "ground", "bor": "hot-rolled"}
    with pytest.raises(shaftfem.InputError, match=r"surface\.bor: unknown key \(did you mean 'bore'\?\)"):
        shaftfem.load(write_case(tmp_path, d))
    d["surface"] = {"keyseat": "polished"}
    with pytest.raises(shaftfem.InputError, match=r"surface\.keyseat: 'polished' is not one of"):
        shaftfem.load(write_case(tmp_path, d, "b.yaml"))
