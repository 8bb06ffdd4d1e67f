"""shaftfem: verify rotating shafts and their keys against static failure and fatigue.

>>> import shaftfem
>>> shaftfem.check("loadcases/jackshaft.yaml", fe=False).verdict
'pass'
"""
from shaftfem.api import check, load, report, start_figures
from shaftfem.io.results import Result
from shaftfem.io.version import __version__
from shaftfem.model import InputError, InsufficientMemory, Model, OutputError, OutputLocked

__all__ = ["InputError", "InsufficientMemory", "Model", "OutputError", "OutputLocked", "Result", "__version__", "check",
           "load", "report", "start_figures"]
