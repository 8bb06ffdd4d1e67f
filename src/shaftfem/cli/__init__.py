"""The command line (contract): `shaftfem check | compare | size | materials`. Thin by design."""

import gc
import os
import sys

from shaftfem.cli.commands import main
from shaftfem.model import interrupts

__all__ = ["main", "run"]


def run() -> int:
    """The ``shaftfem`` command: :func:`main` on ``sys.argv``, for a process that ends with it.

    The heap is frozen before the interpreter exits, so that its last garbage collection does
    not walk the check's objects again (0.4 s of the CVT axle's check, benchmarks/HISTORY.md).

    A command a signal stopped inside a call into gmsh or MKL (left running in a helper thread,
    model.interrupts.blocking) ends at once with ``os._exit`` once its message is out: that call
    must not meet the interpreter's finalisation.

    Returns
    -------
    int
        The exit code (0 pass, 1 fail, 2 bad input, 3 cannot run here; cli.common), for ``sys.exit``.
    """
    rc = main()
    if interrupts.abandoned():
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(rc)
    gc.freeze()
    return rc
