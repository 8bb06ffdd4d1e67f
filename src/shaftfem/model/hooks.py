"""Named points of a run where a test can hold the process, to kill or interrupt it exactly there.

``SHAFTFEM_TEST_PAUSE=name[@k][,name2[@k2]...]`` and ``SHAFTFEM_TEST_PAUSE_FILE=PATH``: the k-th
time (default the first) the process passes :func:`checkpoint` ``name``, it appends the line
``name pid`` to PATH and sleeps until a signal stops it (its handlers run: SIGINT and SIGTERM
behave as anywhere else). ``name!`` only appends the line and goes on (a test that signals the
process a moment later, inside the long call that follows). The tests of interrupted and killed
runs use it (tests/test_reliability.py); without the variable (always, outside those tests) a
checkpoint is one environment lookup.

>>> checkpoint("anything")   # SHAFTFEM_TEST_PAUSE unset: returns at once
"""

from __future__ import annotations

import os
import time

_passed: dict[str, int] = {}


def checkpoint(name: str) -> None:
    """Hold here if ``SHAFTFEM_TEST_PAUSE`` names this point (module doc); else return at once."""
    spec = os.environ.get("SHAFTFEM_TEST_PAUSE")
    if not spec:
        return
    for item in spec.split(","):
        point, _, nth = item.strip().partition("@")
        hold = not point.endswith("!")
        if point.rstrip("!") != name:
            continue
        _passed[name] = _passed.get(name, 0) + 1
        if _passed[name] != int(nth or 1):
            return
        path = os.environ.get("SHAFTFEM_TEST_PAUSE_FILE")
        if path:
            with open(path, "a") as fh:
                fh.write(f"{name} {os.getpid()}\n")
        while hold:
            time.sleep(0.05)
