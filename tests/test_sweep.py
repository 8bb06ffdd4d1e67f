"""`shaftfem sweep` (issue 14): design documents, rows equal to `shaftfem check`, Dask, errors, resume."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest
import yaml
from conftest import LOADCASES
from helpers import run_cli

from shaftfem.io.sweepdoc import design_hash, designs, parse_vary, resolved, set_path
from shaftfem.studies.sweep import sweep

CVT = LOADCASES / "cvt_rear_axle.yaml"
JACK = LOADCASES / "jackshaft.yaml"


def test_vary_specs_and_key_paths():
    assert parse_vary("od=30:36:2") == ("od", [30.0, 32.0, 34.0, 36.0])
    assert parse_vary("keys[0].height=4,5") == ("keys[0].height", [4.0, 5.0])
    for bad in ("od", "od=36:30:2", "od=1:2:0", "od=a,b", "=1,2", "x y=1"):
        with pytest.raises(ValueError):
            parse_vary(bad)
    doc = resolved(CVT)
    assert isinstance(doc["shaft"], dict)  # the shaft file inlined
    set_path(doc, "od", 33.0)
    assert all(s["od"] == 33.0 for s in doc["shaft"]["segments"])
    set_path(doc, "cases.braking.loads[1].torque", 120.0)
    assert doc["cases"]["braking"]["loads"][1]["torque"] == 120.0
    for bad in ("shaft.segments[5].od", "cases.nope.loads[0].x", "material"):
        with pytest.raises(KeyError):
            set_path(doc, bad, 1.0)
    # the hash follows the design, not its order of construction
    a, b = resolved(CVT), resolved(CVT)
    assert design_hash(a, False, "default") == design_hash(b, False, "default")
    set_path(b, "id", 24.0)
    assert design_hash(a, False, "default") != design_hash(b, False, "default")


def _check_row(doc, tmp_path, name):
    """`shaftfem check --no-fe --json` of one design document, written as its own file."""
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    js = tmp_path / f"{name}.json"
    rc = run_cli(["check", p, "--no-fe", "--no-report", "--quiet", "--out", tmp_path / name, "--json", js])
    return rc, json.loads(js.read_text())


def test_every_row_equals_check_of_its_design(tmp_path):
    varies = [parse_vary("od=32:34:2"), parse_vary("id=24,25")]
    res = sweep(CVT, varies, workers=1, out=tmp_path / "sw")
    assert res.computed == 4 and res.reused == 0
    for (values, doc), row in zip(designs(CVT, varies), res.rows):
        assert row["values"] == values and row["error"] is None
        rc, js = _check_row(doc, tmp_path, f"d{row['hash'][:8]}")
        checks = js["checks"]
        keys = [v["fos"] for k, v in checks.items() if k.startswith("key ") and not k.endswith("fatigue")]
        assert row["verdict"] == js["verdict"] and rc == (0 if js["verdict"] == "pass" else 1)
        assert row["fos"] == {"static": js["static"]["fos"], "fatigue": js["fatigue"]["fos"], "key": min(keys)}
        assert row["life_cycles"] == js["fatigue"]["life_cycles"]
        assert row["governed_by"] == js["fatigue"]["governed_by"]


def test_local_cluster_with_two_workers_gives_the_serial_rows(tmp_path):
    varies = [parse_vary("od=32,34"), parse_vary("id=24,25")]
    serial = sweep(CVT, varies, workers=1, out=tmp_path / "a").rows
    dask = sweep(CVT, varies, workers=2, out=tmp_path / "b")
    assert dask.workers == "LocalCluster, 2 workers"
    strip = [{k: v for k, v in r.items() if k != "timings_s"} for r in serial]
    assert [{k: v for k, v in r.items() if k != "timings_s"} for r in dask.rows] == strip


def test_an_invalid_design_is_an_error_row_and_the_sweep_exits_0(tmp_path):
    out = tmp_path / "sw"
    rc = run_cli(["sweep", CVT, "--vary", "id=25,31", "--workers", "1", "--out", out, "--quiet"])
    assert rc == 0
    rows = json.loads((out / "sweep.json").read_text())["rows"]
    good, bad = rows
    assert good["error"] is None and good["verdict"] in ("pass", "fail")
    assert bad["verdict"] is None and bad["error"].startswith("input:") and "wall" in bad["error"]
    assert (out / "sweep.csv").read_text().count("\n") == 3 and (out / "pareto.png").is_file()


def test_bad_vary_is_exit_2_and_nothing_written(tmp_path, capsys):
    out = tmp_path / "sw"
    assert run_cli(["sweep", CVT, "--vary", "shaft.segments[3].od=30,32", "--out", out]) == 2
    assert "shaft.segments[3].od" in capsys.readouterr().err and not out.exists()
    assert run_cli(["sweep", CVT, "--vary", "od=32:30:1", "--out", out]) == 2
    assert not out.exists()


@pytest.mark.slow
def test_a_killed_sweep_resumes_with_its_finished_designs(tmp_path):
    """Kill the sweep (SIGKILL, no clean-up) once its first design is cached; the restart takes the
    finished design from the cache (its row unchanged) and runs only the other (two designs: the
    fewest that show both, each a coarse FE solve of the jackshaft, the smallest paper shaft: the
    cache and the resume do not depend on the shaft)."""
    out = tmp_path / "sw"
    args = [
        "sweep",
        str(JACK),
        "--vary",
        "od=19:20:1",
        "--fe",
        "--mesh",
        "coarse",
        "--workers",
        "1",
        "--out",
        str(out),
        "--quiet",
    ]
    proc = subprocess.Popen(
        [sys.executable, "-m", "shaftfem.cli", *args],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    cache = out / "cache"
    t0 = time.time()
    while time.time() - t0 < 300 and not (cache.is_dir() and list(cache.glob("*.json"))):
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done = {p.stem: json.loads(p.read_text()) for p in cache.glob("*.json")}
    assert len(done) == 1 and not (out / "sweep.json").exists()
    res = sweep(JACK, [parse_vary("od=19:20:1")], fe=True, mesh="coarse", workers=1, out=out)
    assert res.reused == 1 and res.computed == 1
    for r in res.rows:
        if r["hash"] in done:
            assert r == done[r["hash"]]
