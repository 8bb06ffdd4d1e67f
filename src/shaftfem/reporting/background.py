"""Work in a forked child beside this process, redone here if the child fails.

The report's figures, its VTU and ``shaftfem check``'s STL are independent of each other, and
the machines this runs on have two cores or more. Linux only (fork without re-importing
__main__; macOS forbids fork under some GUI frameworks); off with SHAFTFEM_REPORT_PARALLEL=0.
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import os
import sys
import threading
import time
import weakref

TIMEOUT_S = 300.0  # the jobs take seconds; past this the child is presumed stuck


def forking() -> bool:
    """Whether :class:`Background` forks here (else it runs its work in :meth:`~Background.finish`)."""
    return (
        sys.platform == "linux"
        and os.environ.get("SHAFTFEM_REPORT_PARALLEL", "1") != "0"
        and (os.cpu_count() or 1) >= 2
    )


class Background:
    """``fn(*args)`` in a forked child, started now; :meth:`finish` waits for it and, if the
    child failed or stalled (or no fork: :func:`forking`), runs ``fn`` here, so its errors surface.
    ``started``: whether a child runs it; ``nice``: added to the child's niceness (``os.nice``),
    so that it yields the cores to this process."""

    def __init__(self, fn, *args, nice: int = 0):
        self.fn, self.args, self.proc = fn, args, None
        if forking():
            try:
                self.proc = multiprocessing.get_context("fork").Process(
                    target=_quietly, args=(fn, args, nice), daemon=True
                )
                self.proc.start()
                _LIVE.add(self)
            except (OSError, ValueError):
                self.proc = None

    @property
    def started(self) -> bool:
        return self.proc is not None

    def wait(self, timeout: float | None = TIMEOUT_S) -> bool:
        """Whether the child has exited, waiting for it at most ``timeout`` s (True at once
        without a child); :meth:`finish` still collects it: safe in another thread than the
        one that finishes it."""
        if self.proc is None:
            return True
        return bool(multiprocessing.connection.wait([self.proc.sentinel], timeout))

    def stop(self) -> None:
        """Kill the child now (its work is dropped; :meth:`finish` then redoes nothing: the
        caller is giving up, e.g. an output set being aborted)."""
        if self.proc is not None and self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        _LIVE.discard(self)

    def finish(self) -> None:
        _LIVE.discard(self)
        if self.proc is not None:
            self.proc.join(TIMEOUT_S)
            if self.proc.is_alive():
                self.proc.kill()
                self.proc.join()
            if self.proc.exitcode == 0:
                return
        self.fn(*self.args)


_LIVE: weakref.WeakSet = weakref.WeakSet()  # Backgrounds whose child may still run


def stop_all() -> None:
    """Kill every child still running (:meth:`Background.stop`): before the staging folder
    they write into is removed (io.atomic.OutputSet.on_abort)."""
    for b in list(_LIVE):
        b.stop()


def _quietly(fn, args, nice: int = 0) -> None:
    """The child's run: a failure only sets the exit code; the parent redoes the work and reports.
    The child ends itself within :data:`ORPHAN_POLL_S` once its parent is gone (killed, even by
    SIGKILL): its work is the parent's, which nobody will collect."""
    threading.Thread(target=_exit_with_parent, args=(os.getppid(),), name="shaftfem-orphan-watch", daemon=True).start()
    try:
        if nice:
            os.nice(nice)
        fn(*args)
    except BaseException:  # noqa: BLE001 - the parent reruns fn, where the error is raised and shown
        os._exit(1)


ORPHAN_POLL_S = 0.2


def _exit_with_parent(ppid: int) -> None:
    while os.getppid() == ppid:
        time.sleep(ORPHAN_POLL_S)
    os._exit(1)
