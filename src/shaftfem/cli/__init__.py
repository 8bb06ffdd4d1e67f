"""The command line (contract): `shaftfem check | compare | size | materials`. Thin by design."""
import gc

from shaftfem.cli.commands import main

__all__ = ["main", "run"]


def run() -> int:
    """The ``shaftfem`` command: :func:`main` on ``sys.argv``, for a process that ends with it.

    The heap is frozen before the interpreter exits, so that its last garbage collection does
    not walk the check's objects again (0.4 s of the CVT axle's check, benchmarks/README.md).

    Returns
    -------
    int
        The exit code (0 pass, 1 fail, 2 bad input), for ``sys.exit``.
    """
    rc = main()
    gc.freeze()
    return rc
