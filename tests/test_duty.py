"""Duty cycles: rainflow counting, Miner damage, life per block (issue 12; assess/duty.py).

Sources: ASTM E1049-85 (reapproved 2017), §5.4.4 and its Fig. 6 example history; Shigley 9th ed.
eqs. 6-13 to 6-16 (the S-N line); Miner's rule and Haibach's modification (slope 2k - 1 below
the knee, FKM Guideline 6th ed. §2.4.3). Every expected number is derived in the test.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import rainflow
import yaml
from conftest import LOADCASES
from helpers import run_cli

from shaftfem.assess import duty as D
from shaftfem.assess import pipeline
from shaftfem.io.loadcase import load_model
from shaftfem.model import (
    Case,
    Duty,
    DutyEvent,
    FatigueSettings,
    Finish,
    Load,
    Material,
    Model,
    Segment,
    Shaft,
    Support,
)
from shaftfem.output.results import Result

ASTM = [-2, 1, -3, 5, -1, 3, -4, 4, -2]


def test_astm_e1049_example_counts_as_the_standard_says():
    # ASTM E1049-85 Fig. 6 (rainflow counting of the example history): ranges 3 (0.5), 4 (1.5),
    # 6 (0.5), 8 (1.0), 9 (0.5)
    assert rainflow.count_cycles(ASTM) == [(3, 0.5), (4, 1.5), (6, 0.5), (8, 1.0), (9, 0.5)]


def test_repeated_block_closes_every_cycle():
    # the example as a repeated block, started at its maximum (§5.4.4 for repeated histories):
    # reversals 5 -1 3 -4 4 -2 1 -3 5; by hand (three-point rule): (-1, 3) range 4 closes when -4
    # comes, (-2, 1) range 3 when -3 comes, (4, -3) range 7 and (5, -4) range 9 when 5 closes the block
    s = np.array(ASTM[:-1], float)  # the block; its last -2 meets the next block's first
    counted: dict = {}
    for i, j, c in D.block_cycles(s):
        counted[abs(s[i] - s[j])] = counted.get(abs(s[i] - s[j]), 0.0) + c
    assert counted == {4.0: 1.0, 3.0: 1.0, 7.0: 1.0, 9.0: 1.0}


@pytest.mark.parametrize("seed", range(5))
def test_in_event_shortcut_equals_counting_the_expanded_history(seed):
    """n revolutions of one event = n - 1 cycles P+ <-> P- plus its two reversals in the block: the
    damage-relevant cycles of rainflow over the whole expanded history, revolution by revolution."""
    rng = np.random.default_rng(seed)
    k = int(rng.integers(2, 5))
    amp, mean = rng.uniform(1, 10, k), rng.uniform(-5, 5, k)
    revs = rng.integers(1, 6, k)
    full = []
    for a, m, n in zip(amp, mean, revs):
        full += [m + a, m - a] * int(n)
    top = int(np.argmax(full))
    full = full[top:] + full[:top] + [full[top]]  # repeated: start and close at the maximum
    ref: dict = {}
    for rng_, c in rainflow.count_cycles(full):
        ref[round(rng_, 9)] = ref.get(round(rng_, 9), 0.0) + c
    got: dict = {}
    for a, n in zip(amp, revs):
        if n > 1:
            got[round(2 * a, 9)] = got.get(round(2 * a, 9), 0.0) + (n - 1)
    pts = np.array([v for a, m in zip(amp, mean) for v in (m + a, m - a)])
    for i, j, c in D.block_cycles(pts):
        r = round(abs(pts[i] - pts[j]), 9)
        got[r] = got.get(r, 0.0) + c
    assert got == pytest.approx(ref)


# ---------------------------------------------------------------- two-level rotating bending

OD, ID = 0.032, 0.025
STEEL = Material("steel", E=207e9, nu=0.29, Sut=500e6, Sy=350e6, density=7850)


def two_level(miner: str, F1=4000.0, F2=1200.0, n1=200, n2=800) -> Model:
    shaft = Shaft("plain", (Segment(0.0, 0.600, OD, ID),))
    sup = (Support("A", 0.050, 0.020), Support("B", 0.550, 0.020, axial=True))
    cases = {name: Case(name, (Load("hub", 0.300, 0.030, Fy=-F),)) for name, F in (("high", F1), ("low", F2))}
    duty = Duty("block", (DutyEvent("high", n1), DutyEvent("low", n2)), miner=miner, distance=1000.0, duration=60.0)
    return Model(
        "two-level",
        Path("two.yaml"),
        shaft,
        STEEL,
        Finish.everywhere("ground"),
        0.5,
        sup,
        cases,
        fatigue=FatigueSettings(rotating=True),
        duty=duty,
    )


@pytest.mark.parametrize("miner", ["elementary", "haibach"])
def test_two_level_rotating_bending_damage_by_hand(miner):
    """Simply supported 500 mm span, load at midspan: M = F·L/4 at x = 300 mm, σ = 32·M·Do/(π(Do⁴-Di⁴)),
    no mean. Each revolution is one cycle: n1 at σ1, n2 at σ2 (the in-event n - 1 plus one each from
    the block, derived in assess.duty's doc); N from Shigley's line a·N^b with the curve's Se, below Se
    infinite (elementary) or 1e6·(σ/Se)^-(2k-1), k = -1/b (Haibach)."""
    m = two_level(miner)
    a = pipeline.run(m, fe=False)
    Se = a.fatigue.curve.Se
    f = a.fatigue.curve.f
    A, b = (f * STEEL.Sut) ** 2 / Se, -math.log10(f * STEEL.Sut / Se) / 3
    sig = [32 * F * 0.5 / 4 * OD / (math.pi * (OD**4 - ID**4)) for F in (4000.0, 1200.0)]
    assert sig[0] > Se > sig[1]  # one level above the knee, one below

    def N(s):
        if s >= Se:
            return (s / A) ** (1 / b)
        return math.inf if miner == "elementary" else 1e6 * (s / Se) ** -(2 * (-1 / b) - 1)

    expect = 200 / N(sig[0]) + 800 / N(sig[1])
    assert a.duty.damage_per_block == pytest.approx(expect, rel=1e-9)
    assert a.duty.life_blocks == pytest.approx(1 / expect, rel=1e-9)
    assert a.duty.life_km == pytest.approx(1 / expect, rel=1e-9)  # 1 km per block
    assert a.duty.life_hours == pytest.approx(1 / expect / 60, rel=1e-9)  # 1 min per block
    assert a.duty.at_x == pytest.approx(0.300)
    dmg = {c: d for c, _, d in a.duty.events}
    assert sum(dmg.values()) == pytest.approx(expect, rel=1e-9)
    if miner == "elementary":
        assert dmg["low"] == 0.0


# ---------------------------------------------------------------- properties on the CVT axle


def _cvt(events, **kw) -> Model:
    m = load_model(LOADCASES / "cvt_rear_axle.yaml")
    return replace(m, duty=Duty("lap", tuple(DutyEvent(c, n) for c, n in events), **kw))


@pytest.mark.parametrize("seed", range(4))
def test_splitting_a_steady_event_does_not_change_the_damage(seed):
    base = [("acceleration", 120.0), ("top-speed", 400.0), ("braking", 30.0)]
    rng = np.random.default_rng(seed)
    split = []
    for c, n in base:
        cuts = np.sort(rng.uniform(0, n, int(rng.integers(0, 4))))
        parts = np.diff(np.concatenate([[0.0], cuts, [n]]))
        split += [(c, float(p)) for p in parts if p > 0]
    a = pipeline.run(_cvt(base), fe=False).duty
    b = pipeline.run(_cvt(split), fe=False).duty
    assert b.damage_per_block == pytest.approx(a.damage_per_block, rel=1e-12)
    assert sum(d for *_, d in b.events) == pytest.approx(a.damage_per_block, rel=1e-9)


def test_a_time_series_of_the_same_events_gives_the_same_damage(tmp_path):
    """CSV rows with weight 1 on one case, rpm·Δt/60 = the events' revolutions."""
    events = [("acceleration", 120.0), ("top-speed", 400.0), ("braking", 30.0)]
    rows, t = ["time_s,rpm,w:acceleration,w:top-speed,w:braking"], 0.0
    for c, n in events:
        rpm = 600.0
        w = [1.0 if c == k else 0.0 for k, _ in events]
        rows.append(f"{t},{rpm},{w[0]},{w[1]},{w[2]}")
        t += n * 60.0 / rpm
    rows.append(f"{t},0,0,0,0")
    src = LOADCASES / "cvt_rear_axle.yaml"
    d = yaml.safe_load(src.read_text())
    d["shaft"] = str((src.parent / d["shaft"]).resolve())
    d["duty"] = {"block": "lap", "series": "lap.csv"}
    (tmp_path / "lap.csv").write_text("\n".join(rows) + "\n")
    (tmp_path / "lc.yaml").write_text(yaml.safe_dump(d, sort_keys=False))
    a = pipeline.run(load_model(tmp_path / "lc.yaml"), fe=False).duty
    ref = pipeline.run(_cvt(events), fe=False).duty
    assert a.duty.source.startswith("time series")
    assert a.damage_per_block == pytest.approx(ref.damage_per_block, rel=1e-9)


def test_contract_keys(tmp_path):
    a = pipeline.run(_cvt([("acceleration", 120), ("braking", 30)], distance=1200.0, duration=90.0), fe=False)
    js = Result.of(a).to_dict()["fatigue"]["duty"]
    for k in ("damage_per_block", "life_blocks", "life_km", "life_hours", "miner", "at_mm", "governed_by", "events"):
        assert k in js
    assert [e["case"] for e in js["events"]] == ["acceleration", "braking"]
    assert set(js["events"][0]) >= {"case", "revolutions", "damage"}
    assert js["miner"] == "haibach"


@pytest.mark.parametrize(
    "duty, where",
    [
        (
            {
                "block": "lap",
                "events": [{"case": "acceleration", "revolutions": 10}, {"case": "brakes", "revolutions": 5}],
            },
            "duty.events[1].case",
        ),
        ({"block": "lap", "events": [{"case": "acceleration", "revolutions": -3}]}, "duty.events[0].revolutions"),
        ({"block": "lap", "events": [{"case": "acceleration", "revolutions": 3}], "miner": "palmgren"}, "duty.miner"),
        ({"block": "lap", "series": "missing.csv"}, "duty.series"),
    ],
)
def test_bad_duty_input_is_one_line_with_its_key_path(tmp_path, capsys, duty, where):
    src = LOADCASES / "cvt_rear_axle.yaml"
    d = yaml.safe_load(src.read_text())
    d["shaft"] = str((src.parent / d["shaft"]).resolve())
    d["duty"] = duty
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    rc = run_cli(["check", str(p), "--no-fe", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert rc == 2 and where in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_report_has_the_duty_page_and_figure(paper_report):
    """Section 3.7 prints the block's damage and life as results.json gives them, one row per event,
    and the duty figure is written beside the report (the session's CVT report, tests/conftest.py)."""
    import re

    from pdftools import pdf_text

    r, _, out = paper_report("cvt_rear_axle")
    text = re.sub(r"\s+", " ", pdf_text(out / "report.pdf"))
    js = r.to_dict()["fatigue"]["duty"]
    assert "3.7 Duty cycle" in text and "Events of the block and their damage" in text
    assert f"damage per block {js['damage_per_block']:.4g}" in text
    assert text.count("braking") >= 8 and (out / "plots" / "duty.pdf").is_file()


def test_fe_history_reproduces_the_closed_form_on_a_plain_shaft():
    """The FE path (surface nodes, the ellipse of each state, the same counting) on tests/
    test_fatigue_evaluate.py's synthetic field (exact Saint-Venant unit fields of a plain tube): at
    each station the largest node damage equals the closed-form section's damage there. Derived:
    the node on the extreme fibre sees σ = ±32M·Do/(π(Do⁴-Di⁴)) with τ = 16T·Do/(π(Do⁴-Di⁴)), which
    is the section's (σ, √3τ) point; tolerance 1 % for the 5° spacing of the nodes (cos 2.5° ≈ 0.999
    in stress, to the power of the S-N slope)."""
    from test_fatigue_evaluate import FakeStatics, make_model, synthetic_field

    from shaftfem.assess import fatigue

    m = make_model(fatigue_settings=FatigueSettings(cycle=None))
    m = replace(m, duty=Duty("b", (DutyEvent("s1", 50), DutyEvent("s2", 20)), miner="haibach"))
    st = FakeStatics(m)
    stations = np.array([0.2001, 0.3, 0.5])
    field = synthetic_field(m, stations)
    fat = fatigue.evaluate(m, st, field)
    got = D.location_damage(m, st, fat, field)
    D_fe, loc_fe = got["fe"]
    D_cf, loc_cf = got["closed-form"]
    x_cf = np.array([p[0] for p in loc_cf.xyz])
    x_fe = np.array([p[0] for p in loc_fe.xyz])
    compared = 0
    for x in stations:
        fe_max = D_fe[np.isclose(x_fe, x)].max()
        near = np.abs(x_cf - x) < 2e-4
        if near.any():
            assert D_cf[near].max() > 0 and fe_max == pytest.approx(D_cf[near].max(), rel=0.01), x
            compared += 1
    assert compared >= 1  # the hub's section (x = 0.2) is a closed-form location


def test_unique_rows_is_numpys_row_unique():
    """duty.unique_rows (rows of ranks read as base-m numbers) gives exactly what
    np.unique(axis=0, return_inverse=True) gives: the patterns in the same (lexicographic)
    order and the same inverse, on rank rows with many repeated patterns, on a single row and
    column, and past the 63-bit limit (m = 17, numpy's own path)."""
    rng = np.random.default_rng(4)
    for n, m in ((20000, 12), (1, 5), (300, 1), (500, 17), (4000, 3)):
        v = np.round(rng.standard_normal((n, m)) * 2) + np.arange(m)  # few distinct orders
        ranks = np.argsort(np.argsort(v, axis=1, kind="stable"), axis=1)
        p_ref, inv_ref = np.unique(ranks, axis=0, return_inverse=True)
        p, inv = D.unique_rows(ranks)
        assert np.array_equal(p, p_ref) and np.array_equal(inv, inv_ref.ravel())
