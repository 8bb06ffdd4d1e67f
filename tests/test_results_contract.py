"""results.json carries the contract keys (../shared/spec/CONTRACT.md) that the no-FE stages own."""

import math

import pytest
from conftest import LOADCASES
from helpers import check_json, run_cli

CRITICAL = [
    "x_mm",
    "bending_moment_Nm",
    "torque_Nm",
    "sigma_bending_MPa",
    "tau_torsion_MPa",
    "sigma_mnst_MPa",
    "sigma_von_mises_MPa",
]
KEY = ["torque_Nm", "shear_MPa", "crushing_MPa", "fos_shear", "fos_crushing"]


@pytest.mark.parametrize("stem", ["manual_rear_axle", "cvt_rear_axle", "jackshaft"])
def test_contract_keys(stem, tmp_path):
    rc, res = check_json(LOADCASES / f"{stem}.yaml", tmp_path)
    assert rc == (0 if res["verdict"] == "pass" else 1)
    assert res["schema"] == "shaftfem-results/1"
    assert res["name"] and res["verdict"] in ("pass", "fail")
    for name, c in res["cases"].items():
        assert set(c["reactions_N"]) == {"bearing-left", "bearing-right"}
        assert all(len(v) == 2 for v in c["reactions_N"].values())
        for k in CRITICAL:
            assert isinstance(c["critical"][k], float), (name, k)
        assert c["max_bending_moment_Nm"] >= c["critical"]["bending_moment_Nm"] - 1e-9
        assert "max_bending_moment_x_mm" in c
        assert "fe" not in c  # --no-fe
    for k in res["keys"].values():
        for f in KEY:
            assert isinstance(k[f], float)
    assert res["static"]["fos"] > 0
    assert "mesh" not in res
    assert all(isinstance(v, float) for v in res["timings_s"].values())


def test_critical_consistent_with_formulas(tmp_path):
    # The critical row must satisfy the contract formulas on its own numbers.
    rc, res = check_json(LOADCASES / "cvt_rear_axle.yaml", tmp_path)
    c = res["cases"]["braking"]["critical"]
    Do, Di = c["od_mm"] / 1e3, c["id_mm"] / 1e3
    M, T = c["bending_moment_Nm"], c["torque_Nm"]
    k = math.pi * (Do**4 - Di**4)
    assert c["sigma_bending_MPa"] == pytest.approx(32 * M * Do / k / 1e6, rel=1e-5)
    assert c["tau_torsion_MPa"] == pytest.approx(16 * T * Do / k / 1e6, rel=1e-5)
    assert c["sigma_mnst_MPa"] == pytest.approx(16 * Do * (M + math.hypot(M, T)) / k / 1e6, rel=1e-5)
    assert c["sigma_von_mises_MPa"] == pytest.approx(
        math.hypot(c["sigma_bending_MPa"], math.sqrt(3) * c["tau_torsion_MPa"]), rel=1e-5
    )


def test_verdict_and_exit_code_follow_required_fos(tmp_path):
    # Raising the static requirement above the computed FOS (4.93, manual axle) must fail with exit 1.
    import yaml
    from helpers import write_case

    data = yaml.safe_load((LOADCASES / "manual_rear_axle.yaml").read_text())
    data["shaft"] = str(LOADCASES.parent / "geometry" / "manual_rear_axle.yaml")
    data["required_fos"]["static"] = 5.0
    rc, res = check_json(write_case(tmp_path, data), tmp_path)
    assert rc == 1 and res["verdict"] == "fail" and res["checks"]["static"]["pass"] is False


def test_materials_command(capsys):
    assert run_cli(["materials"]) == 0
    out = capsys.readouterr().out
    assert "AISI 1020 as rolled" in out and "SS 304" in out and "Table A-20" in out
