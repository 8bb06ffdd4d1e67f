"""Ctrl-C, SIGTERM and SIGHUP: a run stops within a second or two, never half-way through
publishing its files.

The command line :func:`install` s :func:`handle` for the three signals. A signal then

1. calls the stop hooks registered with :func:`on_stop` (the report's child processes are
   killed at once, before the unwinding removes the staging folder they write into),
2. ignores any further signal (one message, no traceback from a second Ctrl-C during the
   clean-up), and
3. raises :class:`KeyboardInterrupt` (SIGINT) or :class:`Terminated` (SIGTERM, SIGHUP) in the
   main thread; the command line turns it into exit status :data:`EXIT` (128 + the signal).

Inside :func:`critical` (the few renames that make a run's files visible together,
io.atomic) a signal is held and raised when the block ends. Long calls into C libraries
(gmsh's mesher, PARDISO's factorisation) go through :func:`blocking`: they run in a helper
thread while the main thread waits where a signal reaches it; a call left running that way is
:func:`abandoned`, and its library must then not be torn down (the process is about to exit).
Without :func:`install` (the Python API, the tests) nothing of this is active: a signal does
what Python does by default and :func:`blocking` is a plain call.

>>> with critical():
...     pass
>>> blocking(sum, [1, 2, 3])
6
"""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager
from dataclasses import dataclass, field

SIGNALS = tuple(s for s in (getattr(signal, n, None) for n in ("SIGINT", "SIGTERM", "SIGHUP")) if s is not None)
EXIT = {int(s): 128 + int(s) for s in SIGNALS}  # SIGINT 130, SIGTERM 143, SIGHUP 129 (as a shell reports them)


class Terminated(BaseException):
    """SIGTERM or SIGHUP stopped the run. A BaseException, as KeyboardInterrupt is: no
    ``except Exception`` on the way up swallows it."""

    def __init__(self, signum: int):
        self.signum = int(signum)
        super().__init__(signal.Signals(signum).name)


@dataclass
class _State:
    installed: dict = field(default_factory=dict)  # {signal: the handler before install()}
    depth: int = 0  # nesting of critical() sections
    pending: int | None = None  # a signal held by critical()
    fired: int | None = None  # the signal that stopped the run
    abandoned: bool = False  # a blocking() call was left running in C


_state = _State()
_stops: list = []
_left_running: list = []  # (fn, args, kw) of the calls a signal left running (blocking)


def on_stop(fn) -> None:
    """Call ``fn()`` first thing when a signal stops the run (errors in it are ignored)."""
    if fn not in _stops:
        _stops.append(fn)


def install() -> bool:
    """Handle SIGINT, SIGTERM and SIGHUP as the module doc says (main thread only; False
    elsewhere, nothing installed). :func:`restore` puts the previous handlers back."""
    if threading.current_thread() is not threading.main_thread():
        return False
    _state.pending, _state.fired, _state.abandoned, _state.depth = None, None, False, 0
    for s in SIGNALS:
        _state.installed[s] = signal.signal(s, handle)
    return True


def restore() -> None:
    """The handlers from before :func:`install` (a command run inside a Python process, as
    the tests do, leaves it as it found it)."""
    for s, old in _state.installed.items():
        signal.signal(s, old if old is not None else signal.SIG_DFL)
    _state.installed = {}


def reassert() -> None:
    """Install the handlers again at the C level after a library reset them behind Python's back
    (gmsh's initialisation sets SIGTERM, SIGHUP, SIGSEGV, SIGFPE and SIGILL to their defaults:
    a SIGTERM then ended the check at once, without its message or clean-up; faulthandler's
    dump on a crash went too). Main thread only; nothing without :func:`install`."""
    if threading.current_thread() is not threading.main_thread():
        return
    for s in _state.installed:
        signal.signal(s, handle)
    import faulthandler

    if faulthandler.is_enabled():
        try:
            faulthandler.enable(all_threads=True)
        except (AttributeError, OSError, ValueError):  # stderr is not a file (a test's capture)
            pass


def installed() -> bool:
    return bool(_state.installed)


def fired() -> int | None:
    """The signal that stopped the run, or None."""
    return _state.fired


def handle(signum, frame=None) -> None:
    """The signal handler: held inside :func:`critical`, else :func:`stop`."""
    if _state.depth:
        _state.pending = signum
        return
    stop(signum)


def stop(signum: int) -> None:
    """Stop hooks, further signals ignored, then KeyboardInterrupt or :class:`Terminated`."""
    for s in _state.installed or SIGNALS:
        try:
            signal.signal(s, signal.SIG_IGN)
        except (ValueError, OSError):  # not the main thread: the hooks still run
            pass
    _state.fired = int(signum)
    for fn in list(_stops):
        try:
            fn()
        except Exception:  # noqa: BLE001 - stopping must go on whatever one hook meets
            pass
    if signum == signal.SIGINT:
        raise KeyboardInterrupt
    raise Terminated(signum)


@contextmanager
def critical():
    """A block a signal does not interrupt: one arriving inside is raised when it ends."""
    _state.depth += 1
    try:
        yield
    finally:
        _state.depth -= 1
        pending = _state.pending
        if not _state.depth and pending is not None:
            _state.pending = None
            stop(pending)


@contextmanager
def children_ignore_sigint():
    """Processes started inside the block ignore SIGINT (an ignored signal stays ignored across
    fork and exec, and Python keeps it so): a terminal's Ctrl-C reaches the whole foreground
    process group, and worker processes would print their own tracebacks; the command stops
    them itself. A Ctrl-C inside the block is lost (it lasts while the processes start). Only
    in the main thread and while :func:`install` ed; else nothing changes."""
    if not installed() or threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def blocking(fn, *args, **kw):
    """``fn(*args, **kw)``; while :func:`install` ed and in the main thread, in a helper thread
    that this one waits for in 0.1 s steps, so that a signal stops the run while ``fn`` is
    inside a long C call (which Python cannot interrupt). If a signal does, the call is left
    running (it and its arguments are kept alive) and :func:`abandoned` turns True; the caller
    must then free nothing that the call reads by address (a ``fn`` that holds its arrays in a
    closure keeps them)."""
    if not installed() or threading.current_thread() is not threading.main_thread():
        return fn(*args, **kw)
    box: dict = {}

    def run():
        try:
            box["out"] = fn(*args, **kw)
        except BaseException as e:  # noqa: BLE001 - re-raised in the caller's thread
            box["err"] = e

    t = threading.Thread(target=run, name=f"shaftfem-{getattr(fn, '__name__', 'call')}", daemon=True)
    t.start()
    try:
        while t.is_alive():
            t.join(0.1)
    except BaseException:
        _state.abandoned = True
        # the call goes on reading what it was given (arrays by address): keep it from being freed
        # while the stack unwinds, until the process exits
        _left_running.append((fn, args, kw))
        raise
    if "err" in box:
        raise box["err"]
    return box.get("out")


def abandoned() -> bool:
    """Whether a :func:`blocking` call was left running in C by a signal: its library (gmsh,
    MKL) must not be finalised or freed under it; the process exits instead."""
    return _state.abandoned
