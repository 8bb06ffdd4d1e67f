"""Key checks against Shigley's Example 7-6 (9th ed.) and DIN 6892 method C, derived here."""

import math

import pytest

from shaftfem.assess.keys import check_key
from shaftfem.model import Case, Finish, Key, Keyseat, Load, Material, Model, Segment, Shaft, Support

IN, LBF = 0.0254, 4.4482216152605


def model_with_key(d, b, h, L, T, Sy_key, n_keys=1, profile="end-milled", depth=None, form=None, sharing=1):
    depth = depth if depth is not None else h / 2
    seats = tuple(Keyseat(f"k{i}", 0.2, L, b, depth, angle=math.pi * i, profile=profile) for i in range(n_keys))
    shaft = Shaft("s", (Segment(0, 0.4, d, 0.0),), seats)
    kmat = Material("key", 207e9, 0.3, Sy_key * 1.2, Sy_key, 7800)
    smat = Material("shaft", 207e9, 0.3, 600e6, 500e6, 7800)
    case = Case("c", (Load("hub", 0.2, L, torque=T), Load("out", 0.4, 0.02, torque=-T)))
    key = Key("key", tuple(s.name for s in seats), h, kmat, sharing=sharing, form=form)
    return Model(
        "m",
        None,
        shaft,
        smat,
        Finish.everywhere("machined"),
        0.99,
        (Support("A", 0.05), Support("B", 0.35)),
        {"c": case},
        (key,),
    )


def test_shigley_example_7_6():
    # Shigley 9th ed. Ex. 7-6: T = 4200 lbf·in, d = 1 7/16 in, 3/8 in square 1020 CD key, Sy 65 kpsi,
    # n = 2.8 -> L = 1.16 in by shear, 1.34 in by crushing. Check: at those lengths FOS = 2.8 (book rounding 0.5 %).
    T = 4200 * LBF * IN
    d, b = 1.4375 * IN, 0.375 * IN
    Sy = 65e3 * LBF / IN**2
    # the book's key bears on its whole length with half its height in the hub: a square-ended (form B)
    # key in a keyseat h/2 deep, so the hub-side crushing F/((h − t1)·l) is the book's 4T/(d·h·L)
    m_shear, m_crush = (model_with_key(d, b, b, L * IN, T, Sy, form="B") for L in (1.16, 1.34))
    assert check_key(m_shear, m_shear.keys[0]).fos_shear == pytest.approx(2.8, rel=5e-3)
    assert check_key(m_crush, m_crush.keys[0]).fos_crushing == pytest.approx(2.8, rel=5e-3)


def test_torque_is_the_hub_torque_and_sharing_divides_it():
    T = 150.0
    m = model_with_key(0.035, 0.004, 0.004, 0.045, T, 205e6, n_keys=2)
    r = check_key(m, m.keys[0])
    assert r.worst.torque == pytest.approx(T)
    assert r.worst.shear == pytest.approx(2 * T / (0.035 * 0.004 * 0.045))  # one key carries all (sharing 1)
    from dataclasses import replace

    m2 = replace(m, keys=(replace(m.keys[0], sharing=2),))
    # two keys carry the torque as DIN 6892 counts them, 2 x 0.75, in every check alike
    assert check_key(m2, m2.keys[0]).worst.shear == pytest.approx(r.worst.shear / 1.5)


def test_din6892_method_c():
    # p = 2T/(d·(h − t1)·l_tr·i·φ); two form-A keys: l_tr = L − b, φ = 0.75; p_allow = 0.9·min(Re)
    T, d, b, h, L, t1 = 150.0, 0.035, 0.004, 0.004, 0.045, 0.0025
    m = model_with_key(d, b, h, L, T, 205e6, n_keys=2, depth=t1, sharing=2)
    r = check_key(m, m.keys[0])
    p = 2 * T / (d * (h - t1) * (L - b) * 2 * 0.75)
    assert r.worst.din_pressure == pytest.approx(p)
    assert r.fos_din == pytest.approx(0.9 * 205e6 / p)


def test_key_fatigue_where_the_torque_alternates(tmp_path):
    # CVT axle disc keys over the cycle [top-speed, braking]: hub torque 0 -> -153.58 N·m, so
    # τ swings between 0 and τmax = 2T/(d·b·L): τa = τm = τmax/2 (d 32, b 4, L 45 mm; DIGEST shaft 3).
    from conftest import LOADCASES
    from helpers import check_json

    from shaftfem.io.materials import from_library
    from shaftfem.strength.keys import key_fatigue_fos

    rc, res = check_json(LOADCASES / "cvt_rear_axle.yaml", tmp_path)
    kf = res["keys"]["disc keys"]["fatigue"]
    tau_max = 2 * 153.58 / (0.032 * 0.004 * 0.045)
    assert kf["tau_a_MPa"] == pytest.approx(tau_max / 2e6, rel=1e-5)
    assert kf["tau_m_MPa"] == pytest.approx(tau_max / 2e6, rel=1e-5)
    expect = key_fatigue_fos(tau_max / 2, tau_max / 2, from_library("SS 304"), "goodman", reliability=0.99)
    assert kf["fos"] == pytest.approx(expect, rel=1e-5)
    assert "key disc keys fatigue" in res["checks"]
    # the jackshaft's keys see 41.106 -> 10.013 N·m: τa = (41.106 − 10.013)/2 per the same formula
    rc, res = check_json(LOADCASES / "jackshaft.yaml", tmp_path / "j")
    d, b, L = 0.019, 0.0254 * 3 / 32, 0.030
    assert res["keys"]["cvt keys"]["fatigue"]["tau_a_MPa"] == pytest.approx(
        (41.106 - 10.013) / (d * b * L) / 1e6, rel=1e-5
    )


def test_crushing_on_the_hub_side_of_the_cvt_disc_keys():
    """Issue 11: a 4 x 4 key sits t1 = 2.5 mm in the shaft, h - t1 = 1.5 mm in the hub. At the CVT
    axle's disc keys (153.58 N·m, d 32, l 45 mm, DIGEST shaft 3) the hub side carries
    2T/(d·1.5·l) = 142 MPa on the full length and 156 MPa on a form-A key's l - b = 41 mm."""
    T, d, b, h, L, t1 = 153.58, 0.032, 0.004, 0.004, 0.045, 0.0025
    full = model_with_key(d, b, h, L, T, 205e6, depth=t1, form="B")
    a = model_with_key(d, b, h, L, T, 205e6, depth=t1)  # end-milled keyseat: form A
    rb, ra = check_key(full, full.keys[0]), check_key(a, a.keys[0])
    assert rb.worst.crushing_hub == pytest.approx(2 * T / (d * 0.0015 * L), rel=1e-12)
    assert rb.worst.crushing_hub / 1e6 == pytest.approx(142.2, abs=0.05)
    assert ra.worst.crushing_hub / 1e6 == pytest.approx(156.1, abs=0.05) and ra.bearing_length == pytest.approx(L - b)
    assert ra.worst.crushing_shaft == pytest.approx(2 * T / (d * t1 * (L - b)), rel=1e-12)
    # against the weaker of key (205 MPa) and hub (the shaft's 500 MPa here): the hub side governs
    assert ra.fos_crushing == pytest.approx(205e6 / ra.worst.crushing_hub, rel=1e-12)
    assert ra.fos == min(ra.fos_shear, ra.fos_crushing)
    # the textbook value (half the key in the hub) stays beside it: 4T/(d·h·L)
    assert ra.worst.crushing == pytest.approx(4 * T / (d * h * L), rel=1e-12)


def test_din6885_standard_fills_the_key_and_checks_the_keyseat(tmp_path):
    """DIN 6885-1: a 30 mm shaft takes an 8 x 7 key, t1 4.0 mm; its keyseat must be 8 wide, 4 deep."""
    from helpers import base_case, write_case

    import shaftfem

    d = base_case()  # 600 mm 30/24 tube with a 4 x 2 keyseat
    d["shaft"]["segments"] = [{"length": 600, "od": 30, "id": 0}]
    d["shaft"]["keyseats"][0].update(width=8, depth=4)
    d["keys"][0] = {"name": "hub key", "keyseats": ["hub-a"], "standard": "DIN 6885 A", "material": "SS 304"}
    k = shaftfem.load(write_case(tmp_path, d)).keys[0]
    assert (k.height, k.t1, k.form) == (0.007, 0.004, "A")
    d["shaft"]["keyseats"][0].update(width=6)
    with pytest.raises(
        shaftfem.InputError,
        match=r"keys\[0\]\.standard: keyseat 'hub-a' is 6 mm wide, the key 8 mm "
        r"\(DIN 6885-1 for d 30 mm: 8 × 7, t1 4 mm\)",
    ):
        shaftfem.load(write_case(tmp_path, d, "b.yaml"))
    d["keys"][0]["width"] = 6  # a non-standard width, declared
    assert shaftfem.load(write_case(tmp_path, d, "c.yaml")).keys[0].height == 0.007


def test_a_non_standard_key_is_noted():
    from conftest import LOADCASES

    import shaftfem

    m = shaftfem.load(LOADCASES / "cvt_rear_axle.yaml")
    assert any("not the DIN 6885-1 key for that diameter (10 × 8, t1 5 mm)" in n for n in m.notes)
