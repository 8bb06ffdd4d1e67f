"""The README says what the commands print: the quick start's numbers are the ones `shaftfem check
loadcases/cvt_rear_axle.yaml` gives, and its test command is the one CI runs.

The quick-start paragraph is parsed (its wording is part of what is checked: a rewrite that drops a
number fails here and must be followed by this test). Numbers are compared as the README prints
them: the results value formatted to the README's digits.
"""

from __future__ import annotations

import re

import pytest
from conftest import LOADCASES, ROOT
from helpers import check_json

README = (ROOT / "README.md").read_text(encoding="utf-8")


def quick_start() -> str:
    """The paragraph after the quick start's command, white space folded."""
    part = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    return re.sub(r"\s+", " ", part.split("```", 2)[2])


def said(pattern: str) -> str:
    m = re.search(pattern, quick_start())
    assert m, f"the quick start no longer says {pattern!r}: update it and this test together"
    return m.group(1)


def shown_as(value: float, text: str) -> bool:
    """Whether ``value`` prints as ``text`` at the digits ``text`` has."""
    digits = len(text.split(".")[1]) if "." in text else 0
    return f"{value:.{digits}f}" == text


def closed_form_numbers(res: dict) -> dict:
    """{README pattern: the results value it states} for the numbers a --no-fe run also gives."""
    slope = res["dynamics"]
    return {
        r"static FOS ([\d.]+) < 1\.5": res["static"]["fos"],
        r"([\d.]+) on the ASTM minimum": res["strength_basis"]["fos_on_minimum"]["static"],
        r"in the hub: FOS ([\d.]+)": res["keys"]["disc keys"]["fos_crushing_hub"],
        r"slope \(([\d.]+) rad": slope["max_bearing_slope_rad"],
        r"FOS ([\d.]+) against their": res["checks"]["bearing slope"]["fos"],
        r"against their ([\d.]+) rad": slope["bearing_slope_limit_rad"],
    }


def test_quick_start_closed_form_numbers_are_what_check_prints(tmp_path):
    rc, res = check_json(LOADCASES / "cvt_rear_axle.yaml", tmp_path)
    assert rc == 1 and res["verdict"] == "fail"
    assert said(r"ends with exit status (\d)") == "1"
    for pattern, value in closed_form_numbers(res).items():
        assert shown_as(value, said(pattern)), (pattern, value)
    k = res["keys"]["disc keys"]["dimensions_mm"]
    hub = said(r"\(([\d.]+) mm of a 4 × 4 key in the hub")
    assert k["b"] == k["h"] == 4 and shown_as(k["h"] - k["t1"], hub)


@pytest.mark.slow
def test_quick_start_fe_numbers_are_what_check_prints(cvt_default_results):
    """The FE run the quick start shows (default mesh; the session's CVT run, tests/conftest.py)."""
    rc, res, _ = cvt_default_results
    assert rc == 1
    for pattern, value in closed_form_numbers(res).items():
        assert shown_as(value, said(pattern)), (pattern, value)
    assert shown_as(res["fatigue"]["fos"], said(r"FE FOS ([\d.]+), "))
    assert res["fatigue"]["fe"] is not None
    a, b = re.search(r"FE FOS [\d.]+, ([\w-]+) ↔ ([\w-]+)\)", quick_start()).groups()
    assert res["fatigue"]["cycle"] == [a, b]


def test_the_readme_test_command_is_what_ci_runs():
    command = README.split("this is what CI runs):", 1)[1].split("```bash\n", 1)[1].split("\n", 1)[0]
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert command.startswith('pip install -e ".[test]"') and "pytest --runslow" in command
    assert command.replace("pip install -e", "pip install -q -e") in ci
