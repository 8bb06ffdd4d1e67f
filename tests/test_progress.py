"""CLI progress (issue 13, "Progress"): one line per stage with the elapsed time on a terminal, a bar
for a sweep's designs, nothing under --quiet or when stderr is not a terminal."""

import io
import re

import pytest

from shaftfem.cli.common import Progress


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_stage_lines_with_elapsed_time_on_a_terminal():
    s = _Tty()
    p = Progress(stream=s)
    p("meshing (default)")
    p("[3/12] od=32, id=24: fail")
    lines = s.getvalue().splitlines()
    assert re.fullmatch(r"  \[ +\d+\.\d s\] meshing \(default\)", lines[0])
    assert re.fullmatch(r"  \[ +\d+\.\d s\] \[#{5}\.{15}\] 3/12  od=32, id=24: fail", lines[1])  # 3/12 of 20


def test_silent_when_quiet_or_not_a_terminal():
    for stream, quiet in ((_Tty(), True), (io.StringIO(), False)):
        Progress(quiet, stream=stream)("solving 16 unit loads")
        assert stream.getvalue() == ""


def _write(path, text):
    path.write_text(text)


def _fail(path):
    raise RuntimeError(f"cannot write {path.name}")


def test_background_work_is_done_or_redone_here(tmp_path, monkeypatch):
    """reporting.background.Background: the child writes the file; without fork (SHAFTFEM_REPORT_PARALLEL=0)
    finish() writes it here; a child that fails is redone here, so its error surfaces."""
    from shaftfem.reporting.background import Background

    job = Background(_write, tmp_path / "a.txt", "child")
    job.finish()
    assert (tmp_path / "a.txt").read_text() == "child"
    monkeypatch.setenv("SHAFTFEM_REPORT_PARALLEL", "0")
    job = Background(_write, tmp_path / "b.txt", "here")
    assert job.proc is None and not (tmp_path / "b.txt").exists()
    job.finish()
    assert (tmp_path / "b.txt").read_text() == "here"
    monkeypatch.delenv("SHAFTFEM_REPORT_PARALLEL")
    job = Background(_fail, tmp_path / "c.txt")
    with pytest.raises(RuntimeError, match="cannot write c.txt"):
        job.finish()


def _write_late(path, text, delay):
    import time

    time.sleep(delay)
    path.write_text(text)


def test_background_wait_leaves_the_child_to_finish(tmp_path):
    """Background.wait() returns once the child has exited (its file is there), from another
    thread than the one that finishes it, and leaves the exit status to finish(): the child's
    success is still seen (finish does not redo the work, which would write "here")."""
    import threading

    from shaftfem.reporting.background import Background, forking

    if not forking():
        pytest.skip("no fork on this platform")
    job = Background(_write_late, tmp_path / "a.txt", "child", 0.3)
    got = []
    waiter = threading.Thread(target=lambda: got.append(job.wait()))
    waiter.start()
    waiter.join(10)
    assert got == [True] and (tmp_path / "a.txt").read_text() == "child"
    job.args = (tmp_path / "a.txt", "here", 0.0)  # what a rerun here would write
    job.finish()
    assert (tmp_path / "a.txt").read_text() == "child" and job.proc.exitcode == 0


def test_warmup_waits_for_the_child_it_follows(tmp_path, monkeypatch):
    """reporting.early.Warmup(after=job) starts matplotlib's first drawing only once the job's
    child has exited (the STL's, in ``shaftfem check``), on its own (no join needed), writes no
    file, and its join() leaves the report's modules imported."""
    import contextlib
    import os
    import sys
    import time

    import shaftfem.reporting.figures as plots
    from shaftfem.reporting.background import Background, forking
    from shaftfem.reporting.early import Warmup

    if not forking():
        pytest.skip("no fork on this platform")
    monkeypatch.chdir(tmp_path)
    seen = []
    style = plots.style

    @contextlib.contextmanager
    def spy():  # the drawing starts here: is the child's file there yet?
        seen.append((tmp_path / "stl.txt").exists())
        with style():
            yield

    monkeypatch.setattr(plots, "style", spy)
    job = Background(_write_late, tmp_path / "stl.txt", "done", 0.5)
    w = Warmup(after=job)
    assert job.wait()
    for _ in range(200):  # the thread sees the child's end within its 50 ms poll
        if seen:
            break
        time.sleep(0.05)
    w.join()
    job.finish()
    assert seen == [True]
    assert os.listdir(tmp_path) == ["stl.txt"]
    assert "shaftfem.reporting.pdf" in sys.modules and "shaftfem.output.vtu" in sys.modules


def test_warmup_joined_before_its_child_ends_is_skipped(tmp_path, monkeypatch):
    """A Warmup whose child (the STL's) is still running when the check needs the warm-up
    (join() at the FE stage of a quick FE) does not start its drawing: join() returns with
    the child still running instead of waiting for it."""
    import contextlib

    import shaftfem.reporting.figures as plots
    from shaftfem.reporting.background import Background, forking
    from shaftfem.reporting.early import Warmup

    if not forking():
        pytest.skip("no fork on this platform")
    seen = []

    @contextlib.contextmanager
    def spy():
        seen.append(True)
        yield

    monkeypatch.setattr(plots, "style", spy)
    job = Background(_write_late, tmp_path / "stl.txt", "done", 3.0)
    Warmup(after=job).join()
    assert seen == [] and job.proc.is_alive()
    job.finish()
    assert (tmp_path / "stl.txt").read_text() == "done"
