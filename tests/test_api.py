"""The Python API (../shared/spec/CONTRACT.md, "Python API"): shaftfem.load / check / report,
Result.verdict and Result.to_dict(), InputError, and its agreement with the command line."""

import json

import pytest
from conftest import LOADCASES
from helpers import base_case, run_cli, write_case

import shaftfem
from shaftfem.output.results import Result

SHIPPED = sorted(LOADCASES.glob("*.yaml"))
WALL_CLOCK = ("timings_s", "files", "run")  # how long each stage took, where this run wrote its files, its id


def _without(d: dict, keys=WALL_CLOCK) -> dict:
    return {k: v for k, v in d.items() if k not in keys}


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_to_dict_equals_the_cli_json(path, tmp_path):
    js = tmp_path / "cli.json"
    rc = run_cli(["check", path, "--no-fe", "--no-report", "--quiet", "--out", tmp_path / "out", "--json", js])
    cli = json.loads(js.read_text())
    result = shaftfem.check(shaftfem.load(path), fe=False)
    api = json.loads(json.dumps(result.to_dict()))  # the same JSON round trip as the file
    assert _without(api) == _without(cli)
    assert set(cli["timings_s"]) == set(api["timings_s"])  # the same stages ran
    assert rc == (0 if result.verdict == "pass" else 1)
    assert result.verdict == cli["verdict"]


def test_check_accepts_a_path_and_returns_a_result():
    r = shaftfem.check(LOADCASES / "jackshaft.yaml", fe=False)
    assert isinstance(r, Result) and r.verdict in ("pass", "fail")
    assert r.verdict == ("pass" if all(c.passed for c in r.checks) else "fail")
    assert r.fe_field is None and r.fatigue is not None


def test_input_error_carries_the_cli_lines(tmp_path, capsys):
    bad = write_case(tmp_path, base_case(supports=[{"name": "A", "x": 100}, {"name": "B", "x": 900}]))
    with pytest.raises(shaftfem.InputError) as e:
        shaftfem.load(bad)
    lines = [str(p) for p in e.value.problems]
    assert any("supports[1].x: 900 mm lies outside the shaft (0-600 mm)" in ln for ln in lines)
    assert run_cli(["check", bad, "--no-fe", "--quiet", "--out", tmp_path / "out"]) == 2
    assert capsys.readouterr().err.strip().splitlines() == lines
    assert not (tmp_path / "out").exists()


def test_report_writes_the_files_it_lists(paper_report):
    """shaftfem.report of the closed-form manual axle (the session's build, tests/conftest.py, which
    keeps what report returned)."""
    r, _, out = paper_report("manual_rear_axle")
    files = paper_report.files["manual_rear_axle"]
    assert files == r.files and files["report"] == out / "report.pdf"
    assert set(files) == {"results", "report"}
    assert all(p.is_file() for p in files.values())
    on_disk = json.loads(files["results"].read_text())
    assert on_disk["files"]["report"] == str(files["report"])
    assert _without(on_disk) == _without(json.loads(json.dumps(r.to_dict())))


def test_public_names():
    assert set(shaftfem.__all__) >= {"load", "check", "report", "InputError", "Result", "Model", "__version__"}
    with pytest.raises(ValueError, match="mesh"):
        shaftfem.check(LOADCASES / "jackshaft.yaml", fe=False, mesh="medium")


def test_on_stage_fe_comes_after_the_fe_stage_and_before_fatigue(monkeypatch):
    """check(on_stage=...): called once, with "fe", when the FE field and its case results are
    final and the fatigue stage has not run (the FE stage stubbed: the order is what is tested);
    not called without the FE stage."""
    import types

    import shaftfem.assess.pipeline as pipeline

    seen, order = [], []
    field_ = types.SimpleNamespace(info={})
    monkeypatch.setattr(pipeline, "_run_fe", lambda model, mesh, say, tm: order.append("fe") or field_)
    monkeypatch.setattr(pipeline, "fe_case_results", lambda model, st, f: order.append("post") or None)
    real = pipeline.fatigue_stage.evaluate
    monkeypatch.setattr(
        pipeline.fatigue_stage, "evaluate", lambda model, st, f: order.append("fatigue") or real(model, st, None)
    )

    def hook(name, result):
        order.append(name)
        seen.append((name, isinstance(result, Result), result.fe_field is field_, result.fatigue))

    shaftfem.check(LOADCASES / "jackshaft.yaml", on_stage=hook)
    # the second "fatigue": the strength basis runs the passing fatigue check again on the material's
    # specified minimum (assess.basis, issue 28), after the stage itself
    assert order == ["fe", "post", "fe", "fatigue", "fatigue"]
    assert seen == [("fe", True, True, None)]
    seen.clear()
    shaftfem.check(LOADCASES / "jackshaft.yaml", fe=False, on_stage=hook)
    assert seen == []
