"""Shared test set-up: the --runslow switch for the 3D FE tests, and repository paths."""
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LOADCASES = ROOT / "loadcases"
GEOMETRY = ROOT / "geometry"


def pytest_addoption(parser):
    parser.addoption("--runslow", action="store_true", default=False,
                     help="also run the tests marked slow (3D FE); CI and the README command do")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--runslow"):
        return
    skip = pytest.mark.skip(reason="slow FE test: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


# CI runs the property tests with a fixed seed so that a green run is reproducible; locally they
# explore new examples on every run.
import os  # noqa: E402

from hypothesis import settings  # noqa: E402

settings.register_profile("ci", derandomize=True)
if os.environ.get("CI"):
    settings.load_profile("ci")


# `check` and `compare` compute a failing design's remedies (some 40 closed-form checks of changed
# designs, and FE confirmations with FE): the suite runs without them, subprocesses included,
# except where tests/test_remedy.py turns them on
os.environ["SHAFTFEM_REMEDIES"] = "0"
