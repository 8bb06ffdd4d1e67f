"""The paper's three shafts through `shaftfem check` with the 3D stage, end to end.

The CVT axle runs at the default mesh (what users run); the manual axle and the
jackshaft at coarse to keep the suite short. The jackshaft's is the suite's shared coarse
check written by ``shaftfem.report`` (tests/conftest.py; the API's results JSON is the
command's, tests/test_api.py), not a third FE solve of it. Checked: the results carry the contract's
FE keys, the FE bearing reactions equal the beam statics (0.5 %), every plain-section
cross-check lies within 1 % (the plain-tube accuracy measured in test_fe_plain) of the
closed form, which is bracketed by leaving the transverse shear out and by adding
Jourawski's, the keyseats raise the stress (k_fe > 1), and the VTU and STL files are
complete.
"""

from __future__ import annotations

import json

import meshio
import pytest
import trimesh
from conftest import LOADCASES
from helpers import run_cli

SHAFTS = [("cvt_rear_axle", "default"), ("manual_rear_axle", "coarse"), ("jackshaft", "coarse")]


@pytest.fixture(scope="module", params=SHAFTS, ids=[s for s, _ in SHAFTS])
def checked(request, tmp_path_factory):
    stem, mesh = request.param
    if stem == "cvt_rear_axle":  # the suite's CVT run (tests/conftest.py)
        return request.getfixturevalue("cvt_default_results")
    if stem == "jackshaft":  # the suite's coarse jackshaft check and its files (api.check + api.report)
        files, res, out = request.getfixturevalue("jackshaft_coarse_report")
        assert {"vtu", "stl", "results"} <= set(files)
        return (0 if res["verdict"] == "pass" else 1), res, out
    out = tmp_path_factory.mktemp(stem)
    rc = run_cli(
        [
            "check",
            LOADCASES / f"{stem}.yaml",
            "--mesh",
            mesh,
            "--out",
            out,
            "--json",
            out / "r.json",
            "--no-report",
            "--quiet",
        ]
    )
    return rc, json.loads((out / "r.json").read_text()), out


@pytest.mark.slow
def test_fe_keys_and_reactions(checked):
    rc, res, _ = checked
    assert rc in (0, 1)  # ran to a verdict
    assert res["mesh"]["order"] == 2 and res["mesh"]["dofs"] == 3 * res["mesh"]["nodes"]
    for name, case in res["cases"].items():
        fe = case["fe"]
        assert len(fe["max_von_mises_at_mm"]) == 3
        assert fe["max_von_mises_MPa"] >= 0.99 * case["critical"]["sigma_von_mises_MPa"]
        for sup, (fy, fz) in case["reactions_N"].items():
            assert fe["reactions_N"][sup][0] == pytest.approx(fy, rel=0.005, abs=1e-6)
            assert fe["reactions_N"][sup][1] == pytest.approx(fz, rel=0.005, abs=1e-6)
        assert set(fe["features"]) == {k["name"] for k in res["model"]["shaft"]["keyseats"]}
        for feat in fe["features"].values():
            assert {"max_von_mises_MPa", "nominal_von_mises_MPa", "k_fe", "kt_reference"} <= set(feat)
            if feat["nominal_von_mises_MPa"] > 1.0:
                assert feat["k_fe"] > 1.0
        assert fe["cross_check"], name
        for cc in fe["cross_check"]:
            assert {"x_mm", "fe_von_mises_MPa", "closed_form_von_mises_MPa", "rel_error"} <= set(cc)
            # the closed form without the transverse shear and with Jourawski's (its wall
            # average, above the surface value of thick tubes) bracket the true surface value
            lo = min(cc["closed_form_von_mises_MPa"], cc["closed_form_with_shear_MPa"])
            hi = max(cc["closed_form_von_mises_MPa"], cc["closed_form_with_shear_MPa"])
            clear = cc["distance_diameters"] >= 2.0 - 1e-9
            assert not clear or 0.99 * lo <= cc["fe_von_mises_MPa"] <= 1.01 * hi, (name, cc)
            # issue 10: stations 2 diameters clear of every seat, keyseat and step (where the shaft has
            # no such stretch, the jackshaft's 200 mm, the one least disturbed section, its distance
            # stated), within 1 % of the closed form with the transverse shear (target 0.5 %)
            assert cc["distance_diameters"] >= 2.0 - 1e-9 or len(fe["cross_check"]) == 1, (name, cc)
            if clear:
                assert abs(cc["rel_error_with_shear"]) < 0.01, (name, cc)
            elif abs(cc["rel_error_with_shear"]) >= 0.01:
                # issue 11: the jackshaft's keyed hubs (a single key's lateral force, balanced on its seat)
                # leave no section 2 D clear; its one station is then flagged, with its distance
                assert [
                    w
                    for w in res["warnings"]
                    if w.startswith("cross-check outside") and f"x = {cc['x_mm']:.1f} mm" in w
                ], (name, cc)
    if all(
        cc["distance_diameters"] >= 2.0 - 1e-9 for case in res["cases"].values() for cc in case["fe"]["cross_check"]
    ):
        assert not [w for w in res["warnings"] if w.startswith("cross-check outside")]
    assert res["verdict_provisional"] is None  # the FE check ran: nothing left to confirm


@pytest.mark.slow
def test_vtu_and_stl_written(checked):
    _, res, out = checked
    vtu = meshio.read(out / "stress.vtu")
    assert vtu.cells[0].type == "tetra10" and len(vtu.points) == res["mesh"]["nodes"]
    for name in res["cases"]:
        assert vtu.point_data[f"{name}/von_mises_MPa"].max() == pytest.approx(
            res["cases"][name]["fe"]["max_von_mises_MPa"], rel=1e-5
        )
    stl = trimesh.load(out / "shaft.stl")
    assert stl.is_watertight and stl.is_winding_consistent


@pytest.mark.slow
def test_applied_loads_equal_the_yaml():
    # Every unit load's nodal forces have exactly the unit resultant about its load's x,
    # so each case's FE load totals are the YAML's: forces (N) and torques (N·m, balanced).
    import numpy as np

    from shaftfem import fe
    from shaftfem.io.loadcase import load_model

    m = load_model(LOADCASES / "jackshaft.yaml")
    system = fe.build_system(m, "coarse")
    R = fe.rigid_modes(system.fm.nodes)
    c = system.fm.nodes.mean(axis=0)
    for case in m.cases.values():
        total = np.zeros(6)
        for ld in case.loads:
            for comp, val in (("Fx", ld.Fx), ("Fy", ld.Fy), ("Fz", ld.Fz), ("T", ld.torque)):
                res = R.T @ system.F[:, system.keys.index((ld.name, comp))]
                res[3:] -= np.cross(np.array([ld.x, 0.0, 0.0]) - c, res[:3])  # about (x_load, 0, 0)
                unit = np.eye(6)[{"Fx": 0, "Fy": 1, "Fz": 2, "T": 3}[comp]]
                assert res == pytest.approx(unit, abs=1e-9)
                total += val * res
        yaml_total = [sum(getattr(ld, k) for ld in case.loads) for k in ("Fx", "Fy", "Fz", "torque")]
        assert total[:4] == pytest.approx(yaml_total, abs=1e-9)
        assert yaml_total[3] == pytest.approx(0.0, abs=1e-9)  # the input's torques balance


@pytest.mark.slow
def test_life_past_yield_on_the_paper_axles(checked):
    # issue 23: with one key carrying each hub's torque the elastic fillet peaks are far above yield; the local
    # strain approach counts the governing pair's life where the stress-life line gave "1 cycle". The review's
    # band for the CVT axle (Neuber at the disc keyseat fillet, 1020 HR strain-life constants, SWT/Morrow/
    # Glinka): 1.4-4.4e3 braking events, duty 160-550 laps; the issue accepts 1e3-2e4 cycles and 100-3000 laps.
    # With the keys' torque by contact (the files' default since issue 28) the manual axle's shortest life is
    # 1.9e4 cycles at a node whose root stays elastic, so stress-life counts it there (fatigue.life: auto).
    _, res, _ = checked
    f = res["fatigue"]
    lsj = f["local_strain"]
    assert lsj["from"] == "fe" and f["fe"]["local_strain_nodes"] > 0  # some fillet roots yield on every axle
    assert lsj["elastic_notch_max_MPa"] > lsj["cyclic"]["cyclic_yield_MPa"]
    assert lsj["sigma_max_MPa"] < lsj["elastic_notch_max_MPa"]  # the root yielded
    assert f["life_cycles"] >= 1e3  # never a stress-life line below 1e3 cycles
    assert f["life_method"] == f["fe"]["life_method"] or f["method"] != "fe"  # one node's life, one method
    if f["life_method"] == "stress-life":
        assert f["life_cycles"] >= 1e4 and lsj["life_cycles"] >= f["life_cycles"]  # auto's switching rule
    else:
        assert lsj["life_cycles"] == f["life_cycles"]
    if res["name"].startswith("CVT rear axle"):
        assert f["life_method"] == "local-strain" and 1e3 <= f["life_cycles"] <= 2e4
        assert lsj["governed_by"].startswith("keyseat disc")
        du = f["duty"]
        assert du["life_method"] == "local-strain" and 100 <= du["life_blocks"] <= 3000
