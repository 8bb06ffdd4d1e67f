"""FE fatigue at a real keyseat against the closed-form keyseat check (issue 4).

Peterson's keyseat in a solid 40 mm shaft (tests/test_fe_keyseat.py's model) under steady
transverse loads on a rotating shaft: bending fully reversed, no mean. With q = 1
(`notch: full`) both checks are Goodman on σa = K·32M/(πd³): the closed form with the chart Kt
(notch.keyseat_factors), the FE with its own peak. They must agree within the Kt tolerance of
the FE issue (10 %, FE Kt vs Peterson's chart).
"""

import dataclasses

import numpy as np
import pytest

from shaftfem.assess import fatigue
from shaftfem.beam.statics import solve_statics
from shaftfem.model import FatigueSettings
from shaftfem.output.results import fatigue_json
from shaftfem.strength.support import fkm_support_factor


@pytest.fixture(scope="module")
def bending(peterson_default):
    """The bending case alone, on the suite's Peterson field (its unit loads are per load: the
    torsion case's seats are 75 mm from the keyseat and its loads do not enter)."""
    m, field = peterson_default
    m = dataclasses.replace(
        m,
        cases={"bending": m.cases["bending"]},
        fatigue=FatigueSettings(cycle=("bending",), rotating=True, notch="full"),
    )
    return m, field


@pytest.mark.slow
def test_fe_and_closed_form_fatigue_agree_at_a_keyseat(bending):
    m, field = bending
    res = fatigue.evaluate(m, solve_statics(m), field)
    js = fatigue_json(res, m)
    cf = min(s["fos"] for s in js["sections"] if s["feature"] == "keyseat k")
    fe_fos = js["fe"]["fos"]  # minimum over the surface nodes
    assert fe_fos == pytest.approx(cf, rel=0.10)
    # and the FE minimum sits at the keyseat, not in plain tube
    assert "keyseat" in str(js["fe"]["governed_by"])


@pytest.mark.slow
def test_gradient_support_divides_the_notch_stress_by_fkm_n(bending):
    """notch: gradient (issue 10). Rotating bending, no mean, Goodman: FOS = Sf/σa at every node,
    so dividing the keyseat's stress by n multiplies its FOS by n exactly (derived); n must be
    FKM's n_σ of the G recorded at that node, and the nodes off the notch keep their FOS."""
    m, field = bending
    st = solve_statics(m)
    full = fatigue.evaluate(m, st, field).fe
    grad = fatigue.evaluate(
        dataclasses.replace(m, fatigue=dataclasses.replace(m.fatigue, notch="gradient")), st, field
    ).fe
    rec = grad.support["bending"]
    on = np.isfinite(rec["n"])
    assert on.sum() > 100 and np.all(rec["n"][on] >= 1.0)
    assert rec["n"][on] == pytest.approx(fkm_support_factor(rec["G"][on], m.material.Sut, "steel"), rel=1e-12)
    assert grad.fos[on] == pytest.approx(full.fos[on] * rec["n"][on], rel=1e-9)
    assert grad.fos[~on] == pytest.approx(full.fos[~on], rel=1e-12)
    assert grad.min_fos > full.min_fos
    js = fatigue_json(
        fatigue.evaluate(dataclasses.replace(m, fatigue=dataclasses.replace(m.fatigue, notch="gradient")), st, field), m
    )
    assert js["notch"] == "gradient" and js["fe"]["support"]["n"]["bending"] >= 1.0
