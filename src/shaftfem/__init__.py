"""shaftfem: verify rotating shafts and their keys against static failure and fatigue.

>>> import shaftfem
>>> shaftfem.check("loadcases/jackshaft.yaml", fe=False).verdict
'pass'
"""

from shaftfem._version import __version__
from shaftfem.api import check, compare, load, report, size, start_figures, sweep
from shaftfem.model import InputError, InsufficientMemory, Model, OutputError, OutputLocked
from shaftfem.output.results import Result

__all__ = [
    "InputError",
    "InsufficientMemory",
    "Model",
    "OutputError",
    "OutputLocked",
    "Result",
    "__version__",
    "check",
    "compare",
    "load",
    "report",
    "size",
    "start_figures",
    "sweep",
]
