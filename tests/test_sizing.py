"""`shaftfem size` and shaftfem.studies.sizing: the paper's sizing, impossible targets, catalogue, re-check.

Sources: DIGEST shaft 3, "Do for 48 MPa, accel. (K 0.8): 33 mm (check 33.66)" and "braking: 33.5 mm
(check 33.79)" — the paper printed rounded-down diameters; the DIGEST check column re-solves its
equation. Tolerance 0.5 % (the issue). The model-level sizing uses the vehicle-derived CVT axle with
the paper's free body (mounted_weights: as-paper), so the section of full bending is the bearing
section the hand calculation uses.
"""

import json
import math
from dataclasses import replace
from importlib import resources

import pytest
import yaml
from conftest import GEOMETRY, LOADCASES
from helpers import run_cli, write_case

from shaftfem.io.loadcase import load_model
from shaftfem.studies import sizing

REL = 5e-3


@pytest.fixture(scope="module")
def paper_cvt(tmp_path_factory):
    """The CVT axle from vehicle inputs alone, the paper's free body and load path, K = 0.8."""
    tmp = tmp_path_factory.mktemp("size")
    d = yaml.safe_load((LOADCASES / "cvt_rear_axle_vehicle.yaml").read_text())
    d["vehicle"] = dict(d["vehicle"], mounted_weights="as-paper", load_path="paper")
    d["vehicle"]["cases"] = {k: v for k, v in d["vehicle"]["cases"].items() if k in ("acceleration", "braking")}
    d["fatigue"] = {"cycle": ["acceleration", "braking"], "rotating": True}
    d.pop("duty", None)  # its lap names the top-speed case this variant leaves out
    d["shaft"] = str(GEOMETRY / "cvt_rear_axle.yaml")
    path = write_case(tmp, d, "cvt_paper.yaml")
    return path, load_model(path)


def only(model, *cases):
    return replace(model, cases={c: model.cases[c] for c in cases}, fatigue=replace(model.fatigue, cycle=(cases[0],)))


def test_required_od_closed_form():
    # DIGEST shaft 3: M = (W_rA/2)·0.125 = 67.03 N·m with MtA2 128.785; braking 52.36 with Tb 153.58
    assert sizing.required_od(536.25 * 0.125, 128.785, 0.8, 48e6) * 1e3 == pytest.approx(33.66, rel=REL)
    assert sizing.required_od(418.9 * 0.125, 153.58, 0.8, 48e6) * 1e3 == pytest.approx(33.79, rel=REL)


def test_size_reproduces_the_paper(paper_cvt):
    _, m = paper_cvt
    target = m.material.Sy / 48e6  # "sized for the same 48 MPa" (σmnst), DIGEST shaft 3
    kw = dict(target_fos=target, vary="od", k=0.8, criterion="mnst", checks=("static",))
    acc = sizing.size(only(m, "acceleration"), **kw)
    brk = sizing.size(only(m, "braking"), **kw)
    both = sizing.size(m, **kw)
    assert acc.od * 1e3 == pytest.approx(33.66, rel=REL)
    assert brk.od * 1e3 == pytest.approx(33.79, rel=REL)
    # the paper: "the diameter in the braking case comes out to be the largest"
    assert both.od == pytest.approx(brk.od, rel=1e-6)
    assert acc.id / acc.od == pytest.approx(0.8)
    # the root is the boundary: σmnst = 48 MPa there (to the xtol of 1 µm on od, ~1e-4 in stress)
    assert m.material.Sy / acc.fos["static"] == pytest.approx(48e6, rel=1e-4)


def test_size_cli_paper(paper_cvt, tmp_path):
    path, _ = paper_cvt
    js = tmp_path / "s.json"
    rc = run_cli(
        ["size", path, "--allowable-stress", "48", "--k", "0.8", "--cases", "braking", "--no-fe", "--json", js]
    )
    assert rc == 0
    out = json.loads(js.read_text())
    assert out["od_mm"] == pytest.approx(33.79, rel=REL)
    assert out["criterion"] == "mnst" and out["K"] == pytest.approx(0.8)
    # the mass saving is stated against the file's 32/25 tube: ρ·π/4·(D² − d²)·L minus the keyseats
    ref = 7800 * (math.pi / 4 * (0.032**2 - 0.025**2) * 0.88 - 4 * 0.045 * 0.004 * 0.0025)
    assert out["reference"]["mass_kg"] == pytest.approx(ref, rel=1e-4)
    assert out["mass_saving_kg"] == pytest.approx(ref - out["mass_kg"], abs=2e-4)


def test_impossible_target_is_refused(capsys):
    rc = run_cli(["size", LOADCASES / "cvt_rear_axle.yaml", "--target-fos", "50", "--no-fe"])
    err = capsys.readouterr().err
    assert rc == 1
    assert "impossible target: no od up to 64 mm" in err and "need 50" in err
    assert "Traceback" not in err
    rc = run_cli(["size", LOADCASES / "cvt_rear_axle.yaml", "--target-fos", "1.5", "--vary", "id", "--no-fe"])
    err = capsys.readouterr().err
    assert rc == 1 and "even a solid 32 mm shaft fails" in err


def test_bad_usage_exit_2(capsys):
    assert run_cli(["size", LOADCASES / "cvt_rear_axle.yaml", "--checks", "static,wobble"]) == 2
    assert run_cli(["size", LOADCASES / "cvt_rear_axle.yaml", "--k", "1.2"]) == 2
    assert run_cli(["size", LOADCASES / "cvt_rear_axle.yaml", "--cases", "nope"]) == 2
    assert run_cli(["size", LOADCASES / "does_not_exist.yaml"]) == 2
    capsys.readouterr()


def test_chosen_section_passes_check(tmp_path):
    """size -> write the section into the load case -> `shaftfem check --no-fe` passes every check."""
    src = LOADCASES / "cvt_rear_axle_vehicle.yaml"
    m = load_model(src)
    res = sizing.size(m, target_fos=1.5, vary="od", k=0.8)
    for c in ("static", "fatigue", "key"):
        assert res.fos[c] >= 1.5
    assert min(res.fos[c] / 1.5 for c in ("static", "fatigue", "key")) == pytest.approx(1.0, abs=1e-3)
    d = yaml.safe_load(src.read_text())
    geo = yaml.safe_load((GEOMETRY / "cvt_rear_axle.yaml").read_text())
    geo["segments"] = [{"length": 880, "od": res.od * 1e3, "id": res.id * 1e3}]
    d["shaft"] = geo
    rc = run_cli(
        [
            "check",
            write_case(tmp_path, d),
            "--no-fe",
            "--no-report",
            "--quiet",
            "--out",
            tmp_path / "o",
            "--json",
            tmp_path / "r.json",
        ]
    )
    assert rc == 0
    r = json.loads((tmp_path / "r.json").read_text())
    assert r["verdict"] == "pass"
    # the same fatigue FOS as the sizing saw (results JSON rounds to 5 significant digits)
    assert r["fatigue"]["fos"] == pytest.approx(res.fos["fatigue"], rel=1e-4)


def _assert_lightest_passing(tubes):
    """The sizer's pick from ``tubes`` passes, and brute force: every lighter tube of the list fails
    a check or its keyseat ligament."""
    m = load_model(LOADCASES / "cvt_rear_axle.yaml")
    res = sizing.size(m, target_fos=1.5, catalogue=tubes)
    chosen = res.chosen_tube
    assert chosen is not None and res.fos["fatigue"] >= 1.5
    # brute force: every lighter tube in the list fails a check or its keyseat ligament
    check = sizing.default_checks()
    for t in tubes:
        trial = sizing.with_section(m, t["od"], t["id"])
        if sizing.mass(trial) < res.mass - 1e-9:
            lig = sizing.min_ligament_of(trial)
            fos = check(trial) if lig >= sizing.MIN_LIGAMENT - 1e-12 else None
            assert fos is None or min(fos[c] for c in ("static", "fatigue", "key")) < 1.5, t["designation"]
    return res


def test_catalogue_picks_the_lightest_passing_tube_of_two_sizes():
    """The fast twin of the next test: the shipped list's 48 and 50 mm tubes (16 walls)."""
    tubes = [t for t in sizing.load_catalogue() if round(t["od"] * 1e3) in (48, 50)]
    assert len(tubes) == 16
    _assert_lightest_passing(tubes)
    # the shipped list names its source
    text = (resources.files("shaftfem") / "data" / "tubes.yaml").read_text()
    assert "source:" in text and "EN 10305-1" in text


@pytest.mark.slow
def test_catalogue_picks_the_lightest_passing_tube():
    """The whole shipped list (113 tubes, each a closed-form check, and again by brute force)."""
    _assert_lightest_passing(sizing.load_catalogue())


def test_vary_id_finds_the_largest_bore():
    # 35/28 with 2.5 mm keyseats: the static FOS is the net section's (1.0 mm ligament), 1.38 with the
    # key's hoop membrane in the ligament (issue 28; 1.71 without); it falls as the bore grows (the
    # ligament thins), so 1.5 is reached at a bore a little below 28 mm (measured 27.85 mm)
    m = load_model(LOADCASES / "manual_rear_axle.yaml")
    res = sizing.size(m, target_fos=1.5, vary="id", checks=("static",))
    assert res.od == pytest.approx(0.035) and res.limited_by == ""
    assert 0.0275 < res.id < 0.028
    assert res.fos["static"] >= 1.5
    bigger = sizing.with_section(m, res.od, res.id + 1e-5)
    assert sizing.default_checks()(bigger)["static"] < 1.5
    assert res.saving_kg < 0  # a smaller bore than the file's 28 mm: the file's tube fails the target
    # a low target: the bore limit from the keyseats, wall = 2.5 mm depth + 0.5 mm ligament
    res2 = sizing.size(m, target_fos=0.5, vary="id", checks=("static",))
    assert res2.id == pytest.approx(0.035 - 2 * (0.0025 + 0.0005), rel=1e-9)
    assert "ligament" in res2.limited_by


@pytest.mark.slow
def test_size_confirmed_by_fe(tmp_path):
    """The 3D FE re-check of the sized CVT axle (coarse mesh) passes, or re-sizes until it does.

    With the hubs' torque on their seats (``fe_torque: seat``) the FE follows the tube's section and
    the re-sizing converges. With the files' default, the keys' torque by contact (issue 28), the FE
    fatigue FOS at a keyseat is governed by the key's flank at the 0.2 mm fillet and hardly grows with
    the od, so no tube up to 120 mm passes: size says so, with the FE and closed-form FOS that
    raised the targets (a grown tube's hubs are 1.5 × its od: sizing.with_hubs)."""
    m = load_model(LOADCASES / "cvt_rear_axle.yaml")
    seat = replace(m, keys=tuple(replace(k, fe_torque="seat") for k in m.keys))
    res = sizing.size(seat, target_fos=1.5, vary="od", k=0.8, confirm_fe=True, mesh="coarse", od_range=(0.016, 0.12))
    assert res.confirm["fe"] is True  # the 3D re-check ran (a failure of it raises)
    assert res.confirm["pass"]
    with pytest.raises(
        sizing.SizingError,
        match=r"the 3D FE check failed the closed-form optimum at [\d.]+/[\d.]+ mm "
        r"fatigue [\d.]+ \(closed form [\d.]+\).*no od up to 120 mm",
    ) as e:
        sizing.size(m, target_fos=1.5, vary="od", k=0.8, confirm_fe=True, mesh="coarse", od_range=(0.016, 0.12))
    assert str(e.value).count("no od up to") == 1  # said once, however many FE re-checks led there
