"""What every command shares: exit codes, reading a load-case file with its problems printed,
and what an interrupted command says about its outputs."""

from __future__ import annotations

import os
import re
import sys
import time
from pathlib import Path

import shaftfem.api as api
from shaftfem.model import InputError
from shaftfem.model.hooks import checkpoint

# 0 every check passes, 1 a check fails, 2 bad input or usage, 3 the command cannot run here (its
# output folder is in use by another run, or the 3D model does not fit in the free memory);
# 130 / 143 / 129: stopped by SIGINT (Ctrl-C) / SIGTERM / SIGHUP (model.interrupts.EXIT)
EXIT_OK, EXIT_FAIL, EXIT_INPUT, EXIT_CANNOT = 0, 1, 2, 3

_notes: list = []  # callables: what an interrupted command leaves (cli.commands prints them)


def remedies_wanted(no_remedy: bool) -> bool:
    """`check` and `compare` compute a failing design's remedies (studies.remedy) unless
    ``--no-remedy`` or SHAFTFEM_REMEDIES=0 in the environment (the test suite sets it)."""
    return not no_remedy and os.environ.get("SHAFTFEM_REMEDIES", "1").strip() != "0"


def interrupt_note(fn) -> None:
    """Register ``fn() -> str``: a sentence on what the command leaves if a signal stops it
    (the output set's state, a sweep's cache); the one line of an interrupt ends with it."""
    _notes.append(fn)


def interrupt_notes() -> list[str]:
    """The registered sentences, taken (each command run starts with none)."""
    out = []
    for fn in _notes:
        try:
            out.append(fn())
        except Exception:  # noqa: BLE001 - a note must not turn an interrupt into a traceback
            pass
    _notes.clear()
    return [n for n in out if n]


def outputs_note(outs) -> None:
    """Register what an :class:`~shaftfem.io.atomic.OutputSet` leaves if the command is stopped."""
    interrupt_note(
        lambda: (
            f"the results are in {outs.folder}"
            if outs.state == "committed"
            else f"nothing was written: {outs.folder} keeps its previous files"
        )
    )


def load_or_report(path: Path):
    """The validated model, or None after printing one line per problem to stderr."""
    try:
        model = api.load(path)
    except InputError as e:
        for p in e.problems:
            print(p, file=sys.stderr)
        return None
    checkpoint("loaded")
    return model


class Progress:
    """Stage messages on stderr with the time since the command started, one line per stage:

        [   4.1 s] assembling 532101 DOFs

    Shown only on a terminal (a pipe or a CI log gets none) and never under ``--quiet``. A message
    ``[k/n] ...`` (a sweep's designs) is drawn as a bar.
    """

    def __init__(self, quiet: bool = False, stream=None):
        self.stream = stream or sys.stderr
        self.on = not quiet and bool(getattr(self.stream, "isatty", lambda: False)())
        self.t0 = time.perf_counter()

    def __call__(self, msg: str) -> None:
        if not self.on:
            return
        m = re.match(r"\[(\d+)/(\d+)\]\s*(.*)", msg)
        if m:
            k, n = int(m.group(1)), int(m.group(2))
            fill = int(20 * k / max(n, 1))
            msg = f"[{'#' * fill}{'.' * (20 - fill)}] {k}/{n}  {m.group(3)}"
        print(f"  [{time.perf_counter() - self.t0:7.1f} s] {msg}", file=self.stream, flush=True)
