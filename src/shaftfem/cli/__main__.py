"""`python -m shaftfem.cli ...` = the `shaftfem` command."""

import sys

from shaftfem.cli import run

sys.exit(run())
