"""The worst-cycle search (issue 10, "Worst cycle by default"): `fatigue.cycle: all` tries every
case alone (steady loads, bending reversed by rotation) and every pair of cases, per section and
per FE node, and names the governing pair.

Reference: the issue's independent review of the CVT axle: the listed cycle [top-speed, braking]
leaves out acceleration, whose 128.8 N·m runs through the whole disc keyseat; acceleration <->
braking gives the closed-form FOS 0.710 and life 9.3e4 (against 0.876 and 3.4e5). The test
derives the same by evaluating every candidate cycle on its own.
"""

from dataclasses import replace

import pytest
from conftest import LOADCASES

from shaftfem.assess import fatigue
from shaftfem.beam.statics import solve_statics
from shaftfem.io.loadcase import load_model
from shaftfem.model import FatigueSettings


def _alone(model, st, states):
    """The FOS of one candidate cycle by itself: for a pair, the pair's own check (its two states'
    singles are candidates too, so take the pair's sections' FOS under exactly that cycle)."""
    res = fatigue.evaluate(replace(model, fatigue=replace(model.fatigue, cycle=states)), st)
    return min(s.fos for s in res.sections if s.cases == states) if len(states) == 2 else res.fos


def test_cvt_axle_search_names_acceleration_braking():
    model = load_model(LOADCASES / "cvt_rear_axle.yaml")  # cycle: all, the default
    assert model.fatigue.cycle is None
    st = solve_statics(model)
    res = fatigue.evaluate(model, st)
    assert set(res.cycle) == {"acceleration", "braking"}
    # the review's numbers are the charts read on the full section: the governing keyseat keeps them
    # beside the thin-wall estimate that governs (charts out of range, no FE), which is lower still
    gov = min(res.sections, key=lambda s: s.fos)
    assert gov.nominal.startswith("net section") and gov.full_section is not None
    fos_charts, life_charts = min(s.full_section for s in res.sections if s.full_section)
    assert fos_charts == pytest.approx(0.710, abs=0.0005)  # the review's 0.710
    assert life_charts == pytest.approx(9.3e4, rel=0.01)  # and its 9.3e4
    assert res.fos < fos_charts <= 0.876
    # the search is the minimum over the candidates evaluated one by one
    cands = fatigue.candidate_cycles(tuple(model.cases))
    assert len(cands) == 6
    each = {c: _alone(model, st, c) for c in cands}
    assert res.fos == pytest.approx(min(each.values()), rel=1e-12)
    assert min(each, key=each.get) == res.cycle


def test_listed_states_narrow_the_search():
    model = load_model(LOADCASES / "cvt_rear_axle.yaml")
    model = replace(model, fatigue=replace(model.fatigue, cycle=("top-speed", "braking")))  # the paper's
    res = fatigue.evaluate(model, solve_statics(model))
    assert res.states == ("top-speed", "braking") and set(res.cycle) <= {"top-speed", "braking"}
    charts = min(s.full_section for s in res.sections if s.full_section)[0]
    assert charts == pytest.approx(0.876, abs=0.0005)  # the README's value for this cycle (charts, full section)
    assert res.fos < charts  # the thin-wall estimate governs


def test_every_section_names_its_own_worst_cycle():
    model = load_model(LOADCASES / "cvt_rear_axle.yaml")
    model = replace(model, fatigue=FatigueSettings(cycle=None))
    res = fatigue.evaluate(model, solve_statics(model))
    assert {len(s.cases) for s in res.sections} <= {1, 2}
    assert all(set(s.cases) <= set(model.cases) for s in res.sections)
    gov = min(res.sections, key=lambda s: s.fos)
    assert gov.cases == res.cycle and gov.fos == res.fos


def test_fe_pair_pruning_is_exact(monkeypatch):
    """The FE search skips a pair of states at nodes where even the bound of its amplitude and mean
    (the mean of the two states' largest equivalent stresses) leaves the FOS above the node's best:
    the result equals the search over every pair at every node."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from test_fatigue_evaluate import STATIONS, FakeStatics, make_model, synthetic_field

    model = make_model(fatigue_settings=FatigueSettings(cycle=None), fy2=-300.0, t2=-40.0)
    field = synthetic_field(model, STATIONS, n_phi=24)
    fast = fatigue.evaluate(model, FakeStatics(model), field).fe
    monkeypatch.setattr(fatigue.surface, "PRUNE_PAIRS", False)
    full = fatigue.evaluate(model, FakeStatics(model), field).fe
    assert fast.fos == pytest.approx(full.fos, rel=1e-12) and fast.cycle == full.cycle
    assert fast.life == pytest.approx(full.life, rel=1e-12)
    assert fast.sigma_max == pytest.approx(full.sigma_max, rel=1e-3)  # yield bound: grid vs chord ends


def test_verdict_without_fe_is_provisional_where_the_charts_do_not_apply():
    """Issue 10: outside the charts the closed form does not govern silently: without FE the
    verdict says the 3D check is needed to confirm it (the CVT axle's 1 mm ligaments)."""
    import shaftfem

    r = shaftfem.check(LOADCASES / "cvt_rear_axle.yaml", fe=False)
    assert "the 3D FE check is needed to confirm" in r.provisional
    assert r.to_dict()["verdict_provisional"] == r.provisional
    assert all(not s.out_of_range for s in r.fatigue.sections if s.feature == "plain")
    assert {s.feature for s in r.fatigue.sections if s.out_of_range} == {
        f"keyseat {k.name}" for k in r.model.shaft.keyseats
    }
