"""Nothing lost, nothing half-written (issue 27): output sets, the lock, signals, the memory guard.

A check's files are published together (io.atomic.OutputSet): these tests kill a check with
SIGKILL at named points of its run (model.hooks.checkpoint, SHAFTFEM_TEST_PAUSE: the process
holds there until it is killed) and check that the output folder holds the previous complete
set, or no results.json at all, never a results.json that disagrees with the files beside it;
that SIGINT and SIGTERM end check, compare, size and sweep with 130 / 143 and one line; and
that the memory guard stops a mesh that will not fit (SHAFTFEM_MAX_MEMORY_GB makes the memory
small). Closed-form checks (--no-fe) keep them fast; the FE ones are marked slow.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest
import yaml
from conftest import GEOMETRY, LOADCASES, ROOT
from helpers import run_cli

from shaftfem.io.atomic import STAGING, OutputSet, atomic_write, verify
from shaftfem.model import OutputLocked

JACK = LOADCASES / "jackshaft.yaml"


# ------------------------------------------------------------------------------ helpers
def case_file(tmp_path: Path, name: str) -> Path:
    """The jackshaft's load case under another name (so its results and report differ from the
    shipped one's), with its geometry by absolute path."""
    d = yaml.safe_load(JACK.read_text())
    d["name"] = name
    d["shaft"] = str(GEOMETRY / "jackshaft.yaml")
    p = tmp_path / f"{name.replace(' ', '_')}.yaml"
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    return p


def visible(folder: Path) -> dict:
    """{relative path: sha256} of the files a user sees (no hidden entry on the way)."""
    out = {}
    for p in folder.rglob("*"):
        rel = p.relative_to(folder)
        if p.is_file() and not any(part.startswith(".") for part in rel.parts):
            out[rel.as_posix()] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def start(args, tmp_path: Path, pause: str | None = None, **env) -> subprocess.Popen:
    """``python -m shaftfem ARGS`` in its own session (a process group of its own), holding at
    ``pause`` (model.hooks)."""
    e = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "SHAFTFEM_TEST_PAUSE_FILE": str(tmp_path / "pause.txt"), **env}
    if pause:
        e["SHAFTFEM_TEST_PAUSE"] = pause
    return subprocess.Popen(
        [sys.executable, "-m", "shaftfem", *map(str, args)],
        cwd=ROOT,
        env=e,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def wait_for(proc: subprocess.Popen, tmp_path: Path, name: str, count: int = 1, timeout: float = 180.0) -> list:
    """The (name, pid) lines of the pause file once ``count`` of them name ``name``."""
    f = tmp_path / "pause.txt"
    t0 = time.time()
    while time.time() - t0 < timeout:
        lines = [ln.split() for ln in (f.read_text().splitlines() if f.exists() else [])]
        if sum(1 for n, _ in lines if n == name) >= count:
            return [(n, int(p)) for n, p in lines]
        if proc.poll() is not None:
            out, err = proc.communicate()
            raise AssertionError(f"ended ({proc.returncode}) before {name}:\n{out}\n{err}")
        time.sleep(0.05)
    proc.kill()
    raise AssertionError(f"{name} not reached in {timeout} s")


def finish(proc: subprocess.Popen, timeout: float = 60.0):
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def one_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert "Traceback" not in err and len(lines) == 1, err
    return lines[0]


def gone(pids, timeout: float = 5.0) -> bool:
    t0 = time.time()
    while time.time() - t0 < timeout:
        if not any(psutil.pid_exists(p) and psutil.Process(p).status() != psutil.STATUS_ZOMBIE for p in pids):
            return True
        time.sleep(0.05)
    return False


@pytest.fixture(scope="module")
def set_a(tmp_path_factory):
    """A complete previous run (closed form, with its report) of the jackshaft as "variant A"."""
    tmp = tmp_path_factory.mktemp("set_a")
    out = tmp / "out"
    assert run_cli(["check", case_file(tmp, "variant A"), "--no-fe", "--quiet", "--out", out]) in (0, 1)
    return out


def fresh(set_a: Path, tmp_path: Path) -> tuple[Path, dict]:
    out = tmp_path / "out"
    shutil.copytree(set_a, out)
    return out, visible(out)


# ------------------------------------------------------------------------------ the set
def test_a_check_publishes_one_consistent_set(set_a):
    """results.json lists every file beside it with its size and SHA-256, and the report carries
    the same run id (PDF metadata and every page's footer)."""
    from pypdf import PdfReader

    res = json.loads((set_a / "results.json").read_text())
    files = res["run"]["files"]
    assert verify(set_a) == [] and "report.pdf" in files and any(f.startswith("plots/") for f in files)
    assert set(files) | {"results.json"} == set(visible(set_a))
    pdf = PdfReader(set_a / "report.pdf")
    assert pdf.metadata["/ShaftfemRun"] == res["run"]["id"]
    assert f"run {res['run']['id']}" in pdf.pages[0].extract_text()
    assert not list(set_a.glob(f"{STAGING}*"))


def test_a_run_without_report_removes_the_previous_report(set_a, tmp_path):
    """A --no-report results.json beside the previous run's report would disagree with it: the
    files the previous record listed and this run does not write are removed."""
    out, _ = fresh(set_a, tmp_path)
    assert run_cli(["check", case_file(tmp_path, "variant B"), "--no-fe", "--no-report", "--quiet", "--out", out]) in (
        0,
        1,
    )
    assert set(visible(out)) == {"results.json"} and not (out / "plots").exists()
    assert verify(out) == []


def test_a_record_cannot_make_the_next_run_remove_files_outside_its_folder(tmp_path):
    """The previous record's file list is data: paths outside the folder are never removed."""
    out = tmp_path / "out"
    outside = tmp_path / "keep.txt"
    outside.write_text("mine")
    out.mkdir()
    (out / "r.json").write_text(json.dumps({"run": {"files": {"../keep.txt": {}, "/etc/hostname": {}}}}))
    with OutputSet(out, "r.json") as run:
        run.path("a.txt").write_text("new")
        run.commit(json.dumps({"run": {"id": run.run_id, "files": run.manifest()}}))
    assert outside.read_text() == "mine" and verify(out, "r.json") == []


def test_a_failing_report_leaves_the_previous_set(set_a, tmp_path, monkeypatch):
    """A stage that raises while the files are written: the folder keeps its previous set, no
    staging folder is left, the error is raised (never swallowed)."""
    import shaftfem.reporting.pdf as pdf

    out, before = fresh(set_a, tmp_path)

    def broken(*a, **k):
        raise RuntimeError("figure failed")

    monkeypatch.setattr(pdf, "build_pages", broken)
    with pytest.raises(RuntimeError, match="figure failed"):
        run_cli(["check", case_file(tmp_path, "variant B"), "--no-fe", "--quiet", "--out", out])
    assert visible(out) == before and not list(out.glob(f"{STAGING}*"))


def test_an_out_that_is_a_file_is_a_usage_error(tmp_path, capsys):
    """--out naming a file (or a folder this user cannot write): exit 2, one line, nothing written."""
    f = tmp_path / "report.txt"
    f.write_text("mine")
    assert run_cli(["check", JACK, "--no-fe", "--quiet", "--out", f]) == 2
    assert "cannot write the output folder" in one_line(capsys.readouterr().err) and f.read_text() == "mine"


def test_atomic_write_leaves_the_old_file_when_the_writer_fails(tmp_path):
    p = tmp_path / "r.json"
    atomic_write(p, "old")
    from shaftfem.io.atomic import atomic_path

    with pytest.raises(ZeroDivisionError):
        with atomic_path(p) as tmp:
            tmp.write_text("half")
            _ = 1 / 0
    assert p.read_text() == "old" and [q.name for q in tmp_path.iterdir()] == ["r.json"]


def test_a_second_run_on_a_locked_folder_is_refused(set_a, tmp_path, capsys):
    """While a check writes a folder (held before its report is written), a second check on
    the same --out is refused at once: exit 3, one line naming the folder and the first run's
    pid, nothing changed; the first run then completes."""
    out, before = fresh(set_a, tmp_path)
    first = start(
        ["check", case_file(tmp_path, "variant B"), "--no-fe", "--quiet", "--out", out], tmp_path, pause="report:jobs"
    )
    try:
        wait_for(first, tmp_path, "report:jobs")
        rc = run_cli(["check", case_file(tmp_path, "variant C"), "--no-fe", "--quiet", "--out", out])
        line = one_line(capsys.readouterr().err)
        assert rc == 3 and "another shaftfem run is writing this folder" in line and f"pid {first.pid}" in line
        assert visible(out) == before
        with pytest.raises(OutputLocked):
            OutputSet(out).open()
    finally:
        os.killpg(first.pid, signal.SIGKILL)
        first.wait()
    # the lock went with the killed process: the folder is writable again, the leftovers removed
    assert run_cli(["check", case_file(tmp_path, "variant C"), "--no-fe", "--no-report", "--quiet", "--out", out]) in (
        0,
        1,
    )
    assert verify(out) == [] and not list(out.glob(f"{STAGING}*"))
    assert json.loads((out / "results.json").read_text())["name"] == "variant C"


# ------------------------------------------------------------------------------ SIGKILL
def _commit(out: Path, tag: str) -> None:
    """An output set of a report and figures, committed (run A also writes a figure run B does not)."""
    with OutputSet(out, "results.json") as run:
        run.path("report.pdf").write_text("report " + tag)
        run.path("plots/a.pdf").write_text("a " + tag)
        if tag == "A":
            run.path("plots/only-a.pdf").write_text("a figure run B does not draw")
        run.commit(json.dumps({"run": {"id": run.run_id, "files": run.manifest()}, "tag": tag}))


class Forked:
    """:func:`_commit` in a child forked from this process (its imports already made: no interpreter to
    start), in a session of its own, holding at ``pause`` (model.hooks); what ``wait_for`` needs of a
    Popen."""

    def __init__(self, tmp_path: Path, out: Path, tag: str, pause: str | None = None):
        self.returncode = None
        self.pid = os.fork()
        if self.pid == 0:  # the child: never back into pytest
            code = 1
            try:
                os.setsid()
                os.environ["SHAFTFEM_TEST_PAUSE_FILE"] = str(tmp_path / "pause.txt")
                if pause:
                    os.environ["SHAFTFEM_TEST_PAUSE"] = pause
                else:
                    os.environ.pop("SHAFTFEM_TEST_PAUSE", None)
                _commit(out, tag)
                code = 0
            finally:
                os._exit(code)

    def poll(self):
        if self.returncode is None:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid:
                self.returncode = os.waitstatus_to_exitcode(status)
        return self.returncode

    def wait(self) -> int:
        if self.returncode is None:
            self.returncode = os.waitstatus_to_exitcode(os.waitpid(self.pid, 0)[1])
        return self.returncode

    def communicate(self):
        self.wait()
        return "", ""

    def kill(self):
        os.kill(self.pid, signal.SIGKILL)


def _commit_run(tmp_path, out, tag, pause=None):
    return Forked(tmp_path, out, tag, pause)


@pytest.mark.parametrize("point", ["commit:begin", "commit:record-removed", "commit:before-record"])
def test_a_set_killed_inside_its_commit_never_has_a_disagreeing_record(point, tmp_path):
    """The commit's own steps, each killed (SIGKILL) in turn, on a set of a report, a figure the
    new run redraws and one it does not: before the renames the folder is the previous set; once
    the old record is removed there is no record until the new one lands (last), so never one
    that disagrees with the files beside it; the next run completes the folder."""
    out = tmp_path / "out"
    assert _commit_run(tmp_path, out, "A").wait() == 0
    before = visible(out)
    proc = _commit_run(tmp_path, out, "B", pause=point)
    wait_for(proc, tmp_path, point)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert verify(out) == []
    now = {k: (out / k).read_text() for k in visible(out)}
    if point == "commit:begin":
        assert visible(out) == before
    elif point == "commit:record-removed":
        assert "results.json" not in now and now == {
            "report.pdf": "report A",
            "plots/a.pdf": "a A",
            "plots/only-a.pdf": "a figure run B does not draw",
        }
    else:
        assert now == {"report.pdf": "report B", "plots/a.pdf": "a B"}
    assert _commit_run(tmp_path, out, "B").wait() == 0
    assert verify(out) == [] and json.loads((out / "results.json").read_text())["tag"] == "B"
    assert set(visible(out)) == {"results.json", "report.pdf", "plots/a.pdf"} and not list(out.glob(".shaftfem-s*"))


@pytest.mark.parametrize(
    "point", ["loaded", "report:writing", pytest.param("commit:before-record", marks=pytest.mark.slow)]
)
def test_a_killed_check_leaves_the_previous_set_or_no_record(point, set_a, tmp_path):
    """SIGKILL (no clean-up at all: the out-of-memory killer, a closed laptop) of a closed-form
    check with its report, the folder holding a previous complete run: after loading, with the
    new report.pdf open and empty in the staging folder, and inside the commit: the folder is
    the previous set, or (inside the commit) has no results.json and the new report."""
    out, before = fresh(set_a, tmp_path)
    proc = start(["check", case_file(tmp_path, "variant B"), "--no-fe", "--quiet", "--out", out], tmp_path, pause=point)
    wait_for(proc, tmp_path, point)
    if point == "report:writing":  # the half-written file exists, in the staging folder only
        assert [p.stat().st_size for p in out.glob(f"{STAGING}*/report.pdf")] == [0]
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert verify(out) == []
    if point == "commit:before-record":
        assert not (out / "results.json").exists() and visible(out)["report.pdf"] != before["report.pdf"]
    else:
        assert visible(out) == before


def test_a_killed_first_run_leaves_nothing_visible(tmp_path):
    """With no previous set, a killed run leaves no visible file (only the hidden lock and
    staging folder, which the next run removes)."""
    out = tmp_path / "out"
    proc = start(
        ["check", case_file(tmp_path, "variant B"), "--no-fe", "--quiet", "--out", out], tmp_path, pause="report:jobs"
    )
    wait_for(proc, tmp_path, "report:jobs")
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert visible(out) == {} and list(out.glob(f"{STAGING}*"))
    assert run_cli(["check", case_file(tmp_path, "variant B"), "--no-fe", "--no-report", "--quiet", "--out", out]) in (
        0,
        1,
    )
    assert verify(out) == [] and not list(out.glob(f"{STAGING}*")) and set(visible(out)) == {"results.json"}


def test_children_end_when_their_parent_is_killed(tmp_path):
    """SIGKILL of the check alone (not its process group): the report's worker child, holding
    at the same point, notices and ends within a second (reporting.background)."""
    out = tmp_path / "out"
    proc = start(
        ["check", case_file(tmp_path, "variant B"), "--no-fe", "--quiet", "--out", out], tmp_path, pause="report:jobs"
    )
    lines = wait_for(proc, tmp_path, "report:jobs", count=2)
    kids = [p for n, p in lines if n == "report:jobs" and p != proc.pid]
    assert kids, lines
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert gone(kids, timeout=3.0)


# ------------------------------------------------------------------------------ SIGINT / SIGTERM
@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signalled_check_ends_with_one_line_and_the_previous_set(sig, code, set_a, tmp_path):
    """Ctrl-C or SIGTERM (to the check alone) while its report is being drawn, in this process
    and in its worker child: exit 130 / 143 within two seconds, one line that says the folder
    keeps its previous files, no traceback, the child gone, no staging folder left."""
    out, before = fresh(set_a, tmp_path)
    proc = start(
        ["check", case_file(tmp_path, "variant B"), "--no-fe", "--quiet", "--out", out], tmp_path, pause="report:jobs"
    )
    lines = wait_for(proc, tmp_path, "report:jobs", count=2)
    kids = [p for _, p in lines if p != proc.pid]
    t0 = time.time()
    proc.send_signal(sig)
    rc, _, err = finish(proc)
    assert time.time() - t0 < 2.0
    line = one_line(err)
    assert rc == code and f"stopped by {signal.Signals(sig).name}" in line and "keeps its previous files" in line
    assert visible(out) == before and not list(out.glob(f"{STAGING}*"))
    assert gone(kids)


def test_ctrl_c_to_the_process_group_stops_the_children_too(set_a, tmp_path):
    """A terminal's Ctrl-C reaches the whole process group: the worker child holding in the
    report's jobs ends without a word, the check says one line."""
    out, before = fresh(set_a, tmp_path)
    proc = start(
        ["check", case_file(tmp_path, "variant B"), "--no-fe", "--quiet", "--out", out], tmp_path, pause="report:jobs"
    )
    lines = wait_for(proc, tmp_path, "report:jobs", count=2)
    os.killpg(proc.pid, signal.SIGINT)
    rc, _, err = finish(proc)
    assert rc == 130 and "stopped by SIGINT" in one_line(err)
    assert visible(out) == before and gone([p for _, p in lines])


@pytest.mark.parametrize("command, sig, code", [("compare", signal.SIGINT, 130), ("size", signal.SIGHUP, 129)])
def test_compare_and_size_end_on_a_signal(command, sig, code, tmp_path):
    """compare on Ctrl-C, size on SIGHUP (a terminal closed): 130 / 129, one line, nothing written."""
    args = {
        "compare": ["compare", JACK, LOADCASES / "manual_rear_axle.yaml", "--out", tmp_path / "cmp"],
        "size": ["size", JACK, "--no-fe", "--json", tmp_path / "size.json"],
    }[command]
    proc = start(args, tmp_path, pause="loaded")
    wait_for(proc, tmp_path, "loaded")
    proc.send_signal(sig)
    rc, _, err = finish(proc)
    assert rc == code and f"shaftfem {command}: stopped by {signal.Signals(sig).name}" in one_line(err)
    assert not (tmp_path / "size.json").exists() and not (tmp_path / "cmp" / "compare.json").exists()


def test_an_interrupted_sweep_resumes_from_its_cache(tmp_path, capsys):
    """SIGINT once the sweep (in this process, closed form) has cached two of its four designs:
    exit 130, one line saying what is cached, no sweep.json; the same command then takes the two
    from the cache (their rows unchanged) and runs the other two."""
    out = tmp_path / "sw"
    args = ["sweep", JACK, "--vary", "id=10:13:1", "--workers", "1", "--out", out, "--quiet"]
    proc = start(args, tmp_path, pause="sweep:row@2")
    wait_for(proc, tmp_path, "sweep:row")
    proc.send_signal(signal.SIGINT)
    rc, _, err = finish(proc)
    line = one_line(err)
    assert rc == 130 and "2 finished designs cached" in line and "resumes" in line
    assert not (out / "sweep.json").exists()
    cached = {p.stem: json.loads(p.read_text()) for p in (out / "cache").glob("*.json")}
    assert len(cached) == 2
    assert run_cli(args) == 0
    assert "(2 reused, 2 run;" in capsys.readouterr().out
    rows = json.loads((out / "sweep.json").read_text())["rows"]
    for r in rows:
        if r["hash"] in cached:
            assert {k: v for k, v in r.items() if k != "values"} == {
                k: v for k, v in cached[r["hash"]].items() if k != "values"
            }
    assert verify(out, "sweep.json") == []


@pytest.mark.slow
def test_a_terminated_sweep_stops_its_dask_workers(tmp_path):
    """SIGTERM to a sweep on a LocalCluster (two worker processes, each with its nanny): exit
    143, one line, every process of the tree gone within seconds."""
    out = tmp_path / "sw"
    proc = start(
        ["sweep", JACK, "--vary", "id=10:13:1", "--workers", "2", "--out", out, "--quiet"], tmp_path, pause="sweep:row"
    )
    wait_for(proc, tmp_path, "sweep:row")
    tree = [c.pid for c in psutil.Process(proc.pid).children(recursive=True)]
    assert len(tree) >= 2
    proc.send_signal(signal.SIGTERM)
    rc, _, err = finish(proc)
    assert rc == 143 and "stopped by SIGTERM" in one_line(err)
    assert gone(tree)


# ------------------------------------------------------------------------------ with FE (slow)
@pytest.fixture(scope="module")
def fe_set_a(jackshaft_coarse_report):
    """A complete previous FE run: the session's coarse jackshaft with its report, VTU and STL
    (tests/conftest.py; the killed runs are "variant B", so their results and report differ)."""
    _, res, out = jackshaft_coarse_report
    assert verify(out) == [] and res["name"] != "variant B"
    return out


@pytest.mark.slow
@pytest.mark.parametrize("point", ["fe:meshing", "vtu:written"])
def test_a_killed_fe_check_leaves_the_previous_set(point, fe_set_a, tmp_path):
    """As the closed-form test, with the 3D stage, its VTU (written in the report's worker child)
    and its STL (in a child forked before the FE): killed while meshing (the STL's child may be
    writing), and with the new VTU complete in the staging folder only. (The report and the
    commit are the closed-form tests' and the commit script's: the same code.)"""
    out, before = fresh(fe_set_a, tmp_path)
    assert {"stress.vtu", "shaft.stl"} <= set(before)
    proc = start(
        ["check", case_file(tmp_path, "variant B"), "--mesh", "coarse", "--quiet", "--out", out], tmp_path, pause=point
    )
    wait_for(proc, tmp_path, point)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert verify(out) == [] and visible(out) == before


@pytest.mark.slow
def test_a_check_killed_while_its_vtu_is_half_written_keeps_the_old_one(fe_set_a, tmp_path):
    """Killed the moment the new VTU appears in the staging folder (meshio writing it, 1-2 s):
    the visible stress.vtu is the previous run's, whole."""
    out, before = fresh(fe_set_a, tmp_path)
    proc = start(["check", case_file(tmp_path, "variant B"), "--mesh", "coarse", "--quiet", "--out", out], tmp_path)
    t0 = time.time()
    while not list(out.glob(f"{STAGING}*/stress.vtu")) and time.time() - t0 < 300:
        assert proc.poll() is None
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert visible(out) == before and verify(out) == []


@pytest.mark.slow
@pytest.mark.parametrize("point, sig", [("fe:meshing", signal.SIGINT), ("fe:factor", signal.SIGTERM)])
def test_a_signal_inside_the_mesher_or_the_factorisation_stops_within_two_seconds(point, sig, tmp_path):
    """SIGINT a moment into gmsh's volume mesh, SIGTERM into PARDISO's factorisation, of the fine
    jackshaft (seconds in C, run in a helper thread, model.interrupts.blocking): exit 130 / 143
    within two seconds, one line. Regressions: restoring OpenMP's thread count under the mesher
    left running segfaulted it (exit -11 in 4 runs of 6, fe.geometry.gmsh_session); the unwinding
    freed the arrays the factorisation was reading (-11); gmsh's initialisation had reset SIGTERM to
    its default, so a SIGTERM after meshing killed the check without a word (-15, interrupts.reassert)."""
    out = tmp_path / "out"
    proc = start(["check", JACK, "--mesh", "fine", "--quiet", "--out", out], tmp_path, pause=point + "!")
    wait_for(proc, tmp_path, point)
    time.sleep(0.5 if point == "fe:meshing" else 0.2)
    t0 = time.time()
    proc.send_signal(sig)
    rc, _, err = finish(proc)
    assert time.time() - t0 < 2.0, time.time() - t0
    assert rc == 128 + sig and f"stopped by {signal.Signals(sig).name}" in one_line(err) and visible(out) == {}


# ------------------------------------------------------------------------------ memory guard
def test_the_memory_guard_refuses_before_meshing(tmp_path, capsys, monkeypatch):
    """0.2 GB allowed (SHAFTFEM_MAX_MEMORY_GB): even the coarse jackshaft (0.72 GB measured,
    benchmarks/README.md) cannot fit at the favourable end of its estimate, so the check stops
    before any mesh is made: exit 3, one line saying what is needed, what may be used and that
    no preset fits, nothing written."""
    monkeypatch.setenv("SHAFTFEM_MAX_MEMORY_GB", "0.2")
    out = tmp_path / "out"
    rc = run_cli(["check", JACK, "--mesh", "coarse", "--quiet", "--out", out])
    line = one_line(capsys.readouterr().err)
    assert rc == 3 and "estimated before meshing" in line and "0.2 GB (SHAFTFEM_MAX_MEMORY_GB)" in line
    assert "no mesh preset fits: run --no-fe" in line
    assert visible(out) == {} and not list(out.glob(f"{STAGING}*"))


def test_the_memory_guard_names_a_preset_that_fits(monkeypatch):
    """The refusal names the finest preset whose prediction fits at the high end of the fit's
    band. Predictions from the module's formula (fe.memory: peak = A (n/1e6)^P exp(S (1-K)))."""
    from shaftfem import load
    from shaftfem.fe import memory
    from shaftfem.model import InsufficientMemory

    model = load(JACK)
    est = {"coarse": 160e3, "default": 300e3, "fine": 800e3}
    k, K = memory.unit_loads(model), memory.bore_ratio(model)
    peak = {
        n: memory.GB * memory.PEAK_A * (d / 1e6) ** memory.PEAK_P * __import__("math").exp(memory.PEAK_S * (1 - K))
        for n, d in est.items()
    }
    assert k <= memory.MEASURED_UNIT_LOADS
    room = memory.Ceiling(peak["default"] * memory.BAND[1] * 1.01, "free memory")
    with pytest.raises(InsufficientMemory) as e:
        memory.check_before_assembly(model, memory.Plan.of("fine"), 800_000, est, room)
    assert f"needs about {peak['fine'] / 1e9:.1f} GB" in str(e.value)
    assert f"--mesh default fits (about {peak['default'] / 1e9:.1f} GB)" in str(e.value)
    memory.check_before_assembly(model, memory.Plan.of("default"), 300_000, est, room)  # fits: no error


def test_the_memory_guard_refuses_after_meshing_with_the_exact_dofs(tmp_path, capsys, monkeypatch):
    """0.5 GB allowed: the coarse jackshaft passes the check before meshing (its estimate's low
    end fits) but not the one with the mesh's exact DOFs (about 0.70 GB predicted, 0.72 GB
    measured): stopped before assembly, exit 3, nothing written."""
    monkeypatch.setenv("SHAFTFEM_MAX_MEMORY_GB", "0.5")
    out = tmp_path / "out"
    rc = run_cli(["check", JACK, "--mesh", "coarse", "--quiet", "--out", out])
    line = one_line(capsys.readouterr().err)
    assert rc == 3 and "the coarse mesh (" in line and "estimated" not in line and "k DOFs) needs about 0.7 GB" in line
    assert visible(out) == {}


def test_the_ceiling_takes_the_users_cap_and_a_containers_limit(monkeypatch, tmp_path):
    from shaftfem.fe import memory

    monkeypatch.setenv("SHAFTFEM_MAX_MEMORY_GB", "1.5")
    c = memory.ceiling()
    assert c.bytes == 1.5e9 and c.why == "SHAFTFEM_MAX_MEMORY_GB"
    # cgroup v1, a limit on a parent group: the tightest over the group and its parents counts
    root = tmp_path / "cg"
    (root / "memory" / "job" / "step").mkdir(parents=True)
    (root / "memory" / "job" / "memory.limit_in_bytes").write_text("3000000000\n")
    (root / "memory" / "job" / "memory.usage_in_bytes").write_text("1000000000\n")
    (root / "memory" / "job" / "step" / "memory.limit_in_bytes").write_text("9223372036854771712\n")
    (root / "memory" / "job" / "step" / "memory.usage_in_bytes").write_text("500000000\n")
    proc = tmp_path / "cgroup"
    proc.write_text("4:memory:/job/step\n0::/\n")
    assert memory.cgroup_headroom(root, proc) == 2_000_000_000


@pytest.mark.slow
def test_the_memory_guard_honours_an_address_space_limit(tmp_path):
    """A real limit in a subprocess (``ulimit -v``, RLIMIT_AS) 2 GB above the process's virtual
    size at start-up: the fine jackshaft (4.5 GB measured) is refused with exit 3 naming the
    address-space limit, instead of dying of a MemoryError inside the solver."""
    import resource

    probe = subprocess.run(
        [
            sys.executable,
            "-c",
            "import psutil, shaftfem.cli, gmsh, numpy, scipy.sparse; print(psutil.Process().memory_info().vms)",
        ],
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
        capture_output=True,
        text=True,
    )
    limit = int(probe.stdout.strip()) + 2 * 10**9

    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "shaftfem",
            "check",
            str(JACK),
            "--mesh",
            "fine",
            "--quiet",
            "--out",
            str(tmp_path / "out"),
        ],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
        capture_output=True,
        text=True,
        preexec_fn=cap,
        timeout=600,
    )
    assert proc.returncode == 3, proc.stderr
    assert "address-space limit" in one_line(proc.stderr)
