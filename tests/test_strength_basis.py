"""The strength basis of every library material, and the verdict's margins on the specified minimum (issue 28).

Sources: Shigley 9th ed. Table A-20 ("deterministic ASTM minimum tensile and yield strengths":
1020 HR Sut 380, Sy 210 MPa); the paper's AISI 1020 as rolled (DIGEST shaft 1: Sut 394.72, Sy
294.74 MPa), above that minimum; ASTM A240 304 annealed minimum Sy 205 MPa (the paper's key).
"""

import pytest
from conftest import LOADCASES
from helpers import base_case, check_json, write_case

import shaftfem
from shaftfem.io.materials import from_library, library_names


def test_every_library_material_states_its_basis():
    for name in library_names():
        m = from_library(name)
        assert m.basis in ("minimum", "typical"), name
        if m.minimum is not None:
            assert m.basis == "typical" and m.minimum[0] <= m.Sut and m.minimum[1] <= m.Sy and m.minimum_source
    paper = from_library("AISI 1020 as rolled")
    assert paper.basis == "typical" and paper.minimum == (380e6, 210e6)
    assert from_library("AISI 1020 HR").basis == "minimum" and from_library("SS 304").basis == "minimum"


def test_cvt_axle_margin_on_the_minimum():
    """The governing net-section first yield is Sy/σ_vM: on the ASTM minimum it scales by 210/294.74
    exactly (the issue: the static FOS 1.40 would be 1.00 on the minimum, without the key's hoop
    membrane); the warning names the typical values and the FOS on the minimum beside them."""
    r = shaftfem.check(LOADCASES / "cvt_rear_axle.yaml", fe=False)
    b = r.basis
    assert [m.part for m in b.materials] == ["shaft", "key sprocket keys", "key disc keys"]
    assert b.fos["static"] == pytest.approx(r.static_fos)
    assert b.fos_minimum["static"] == pytest.approx(r.static_fos * 210 / 294.74, rel=1e-9)
    assert b.fos_minimum["fatigue"] is None  # fails already: not run again
    # the keys' SS 304 is a minimum and is the weaker part of the key's crushing: unchanged
    assert b.fos_minimum["key disc keys"] == pytest.approx(b.fos["key disc keys"], rel=1e-12)
    w = [n for n in r.warnings if n.startswith("strength basis")]
    assert len(w) == 1 and "AISI 1020 as rolled" in w[0] and "Sy 210 MPa" in w[0]
    assert f"static {b.fos['static']:.3g} -> {b.fos_minimum['static']:.3g}" in w[0]
    js = r.to_dict()
    assert js["model"]["material"]["basis"] == "typical" and js["model"]["material"]["minimum"]["Sy_MPa"] == 210
    assert js["strength_basis"]["fos_on_minimum"]["static"] == pytest.approx(b.fos_minimum["static"], rel=1e-5)


def test_a_passing_fatigue_check_is_run_again_on_the_minimum(tmp_path):
    """Where fatigue passes on the typical values its margin rests on them: the check runs again on
    the minimum (Se = 0.5·Sut·Marin follows Sut: a lower FOS)."""
    d = base_case()
    drive = d["cases"]["drive"]["loads"]
    drive[0].update(force=[-300, 0], torque=30)
    drive[1]["torque"] = -30
    r = shaftfem.check(write_case(tmp_path, d), fe=False)
    b = r.basis
    assert b.fos["fatigue"] >= r.model.required_fos.fatigue
    assert b.fos_minimum["fatigue"] < b.fos["fatigue"]


def test_a_minimum_material_has_no_warning(tmp_path):
    d = base_case(material="AISI 1020 HR")
    _, res = check_json(write_case(tmp_path, d), tmp_path)
    assert res["strength_basis"]["fos_on_minimum"] == {} and res["strength_basis"]["warning"] is None
    assert not [w for w in res["warnings"] if w.startswith("strength basis")]


def test_inline_material_basis_and_minimum(tmp_path):
    mat = {
        "name": "my tube",
        "E": 207000,
        "nu": 0.29,
        "Sut": 450,
        "Sy": 320,
        "density": 7850,
        "basis": "typical",
        "minimum": {"Sut": 400, "Sy": 250, "source": "the mill certificate's grade"},
    }
    m = shaftfem.load(write_case(tmp_path, base_case(material=mat)))
    assert m.material.basis == "typical" and m.material.minimum == (400e6, 250e6)
    assert m.material.on_minimum().Sy == 250e6 and m.material.on_minimum().basis == "minimum"
    plain = dict(mat)
    del plain["basis"], plain["minimum"]
    assert shaftfem.load(write_case(tmp_path, base_case(material=plain), "b.yaml")).material.basis == "unstated"


@pytest.mark.parametrize(
    "change, path, text",
    [
        ({"minimum": {"Sut": 500, "Sy": 250}}, "material.minimum.Sut", "lies above the material's own"),
        ({"basis": "minimum", "minimum": {"Sut": 400, "Sy": 250}}, "material.minimum", "give basis: typical"),
        ({"basis": "nominal"}, "material.basis", "is not one of"),
    ],
)
def test_inline_basis_errors(tmp_path, capsys, change, path, text):
    from helpers import run_cli

    mat = {"name": "my tube", "E": 207000, "nu": 0.29, "Sut": 450, "Sy": 320, "density": 7850, **change}
    f = write_case(tmp_path, base_case(material=mat))
    out = tmp_path / "out"
    assert run_cli(["check", f, "--no-fe", "--out", out]) == 2
    err = capsys.readouterr().err
    assert any(f": {path}" in ln and text in ln for ln in err.splitlines()), err
    assert not out.exists()
