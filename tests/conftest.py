"""Shared test set-up: the --runslow switch for the 3D FE tests, repository paths, and the FE solves
several test modules use (session fixtures: each solved once per run, and only when a test that
needs it runs; the tests treat them as read-only)."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LOADCASES = ROOT / "loadcases"
GEOMETRY = ROOT / "geometry"


def pytest_addoption(parser):
    parser.addoption(
        "--runslow",
        action="store_true",
        default=False,
        help="also run the tests marked slow (3D FE); CI and the README command do",
    )


def pytest_collection_modifyitems(config, items):
    if config.getoption("--runslow"):
        return
    skip = pytest.mark.skip(reason="slow FE test: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def jackshaft_coarse():
    """``shaftfem.check`` of loadcases/jackshaft.yaml on the coarse mesh (the smallest paper shaft
    with the 3D stage): the plots, report and summary tests read it."""
    import shaftfem

    return shaftfem.check(LOADCASES / "jackshaft.yaml", mesh="coarse")


@pytest.fixture(scope="session")
def cvt_default_results(tmp_path_factory):
    """(exit status, results dict, output folder) of `shaftfem check loadcases/cvt_rear_axle.yaml`
    on the default mesh (what users run: the README's quick start), without the report."""
    import json

    from helpers import run_cli

    out = tmp_path_factory.mktemp("cvt_rear_axle")
    rc = run_cli(
        [
            "check",
            LOADCASES / "cvt_rear_axle.yaml",
            "--mesh",
            "default",
            "--out",
            out,
            "--json",
            out / "r.json",
            "--no-report",
            "--quiet",
        ]
    )
    return rc, json.loads((out / "r.json").read_text()), out


@pytest.fixture(scope="session")
def peterson_default():
    """(model, FE field) of Peterson's keyseat in a solid shaft (tests/test_fe_keyseat.py), default mesh."""
    from test_fe_keyseat import peterson_model

    from shaftfem import fe

    m = peterson_model()
    return m, fe.run(m, "default")


@pytest.fixture(scope="session")
def plain_tube_default():
    """(model, FE system, FE field) of the plain tube (tests/test_fe_plain.py), default mesh."""
    from test_fe_plain import plain_model

    from shaftfem import fe

    m = plain_model()
    system = fe.build_system(m, "default")
    return m, system, fe.solve_system(system)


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
