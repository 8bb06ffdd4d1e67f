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


RUNSLOW = False  # --runslow given (set before the test modules are imported)


def pytest_configure(config):
    global RUNSLOW
    RUNSLOW = bool(config.getoption("--runslow"))


def examples(full: int, fast: int) -> int:
    """Hypothesis's max_examples for a property: ``full`` in the full run (--runslow, CI), ``fast``
    in the fast one, for properties that the full run also covers by its seeded corpus."""
    return full if RUNSLOW else fast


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
def jackshaft_coarse_report(jackshaft_coarse, tmp_path_factory):
    """(files as ``shaftfem.report`` returned them, results.json dict, output folder) of
    :func:`jackshaft_coarse` written with its report, plots, VTU and STL: the real-FE report test,
    the paper shafts' FE files test and the killed-FE-check tests' previous set read it."""
    import json

    import shaftfem

    out = tmp_path_factory.mktemp("jackshaft_coarse") / "out"
    files = shaftfem.report(jackshaft_coarse, out)
    return files, json.loads((out / "results.json").read_text()), out


@pytest.fixture(scope="session")
def paper_report(tmp_path_factory):
    """``paper_report(stem)``: (Result, results.json dict, output folder) of the closed-form check
    (``fe=False``) of loadcases/<stem>.yaml with its report and plots as ``shaftfem.report`` writes
    them (report.pdf, plots/*.pdf, no PNG); each stem built once per run, on first use (the report
    tests of tests/test_report.py, test_duty.py and test_din743.py read the same build). Read-only:
    a test that changes the Result copies it first."""
    import json

    import shaftfem

    built: dict = {}

    def get(stem: str):
        if stem not in built:
            result = shaftfem.check(LOADCASES / f"{stem}.yaml", fe=False)
            out = tmp_path_factory.mktemp(f"report_{stem}")
            get.files[stem] = shaftfem.report(result, out)  # what report returned: kind -> path
            built[stem] = (result, json.loads((out / "results.json").read_text()), out)
        return built[stem]

    get.files = {}
    return get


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
