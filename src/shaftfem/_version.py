"""The installed version of shaftfem (package metadata), for results files and reports."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("shaftfem")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0+unknown"
