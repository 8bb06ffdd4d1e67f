"""The CVT axle's keyseat ligament as a structural engineer checks it (issue 28), on one FE solve.

loadcases/cvt_rear_axle.yaml (the paper's shaft 3, one key carrying each hub's torque: the file's
sharing: 1) with every key load model as extra right-hand sides of one factorisation
(shaftfem.studies.keyload): contact (the file's default: its hubs' od is given), uniform flank
pressure (its pressure uniform, or rising to the surface or to the floor), uniform with two keys
sharing as DIN 6892 counts them, and the torque on the hub seat.

Sources of the numbers: the issue's review of this axle (uniform flank, one key: "about 190 MPa
membrane plus 550 MPa bending", "range 740 MPa > 2·Sy = 589 MPa, no shakedown", "515 MPa with two
keys": approximate numbers, held to 15 %), its flank-model sensitivities ("pressure distribution
over the flank height −3 % to +4 %, two-key split −27 %, torque on the hub seat −83 %": to 5
points of percentage), the FE's own torque-passing FOS (the seat model) for the thin-wall estimate
(within 15 %, the issue), and the closed forms of assess.static for the net section.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import LOADCASES

import shaftfem
from shaftfem.fe.linearize import equivalents, keyseat_lines, line_operator
from shaftfem.studies.keyload import Variant, key_load_study

pytestmark = pytest.mark.slow

VARIANTS = (
    Variant("contact", "contact"),
    Variant("uniform", "flank"),
    Variant("surface", "flank", "surface"),
    Variant("floor", "flank", "floor"),
    Variant("uniform, DIN", "flank", sharing=2),
    Variant("seat", "seat"),
)


@pytest.fixture(scope="module")
def study():
    model = shaftfem.load(LOADCASES / "cvt_rear_axle.yaml")
    return model, key_load_study(model, VARIANTS)


def _disc(r, method):
    return r.check(method, "keyseat disc-a")


def test_linearized_ligament_and_shakedown_in_the_reviews_range(study):
    model, res = study
    Sy = model.material.Sy
    u = res["uniform"]
    lin, sd = _disc(u, "linearized ligament"), _disc(u, "shakedown")
    assert lin.case == "braking"
    assert lin.line.sigma_m == pytest.approx(190e6, rel=0.15)  # measured 176 MPa
    assert lin.line.sigma_mb == pytest.approx(190e6 + 550e6, rel=0.15)  # measured 657 MPa
    assert lin.fos == pytest.approx(min(Sy / lin.line.sigma_m, 1.5 * Sy / lin.line.sigma_mb), rel=1e-12)
    assert sd.line.range == pytest.approx(740e6, rel=0.15) and sd.fos < 1  # 694 MPa > 2·Sy: no shakedown
    assert set(sd.line.states) == {"acceleration", "braking"}
    din = _disc(res["uniform, DIN"], "shakedown")
    assert din.line.range == pytest.approx(515e6, rel=0.15) and din.fos > 1  # 527 MPa < 2·Sy: shakes down
    # the contact model bears where the key and the hub push back: far less bending, shakedown holds
    c = res["contact"]
    assert _disc(c, "linearized ligament").line.sigma_mb < 0.5 * lin.line.sigma_mb
    assert _disc(c, "shakedown").fos > 1
    # every keyseat of a hollow segment has both checks, and static.fos takes the smallest
    assert {ch.feature for ch in c.static if ch.method == "shakedown"} == {
        f"keyseat {k.name}" for k in model.shaft.keyseats
    }


def test_flank_model_sensitivities(study):
    _, res = study
    base = res["uniform"].peak("disc-a", "braking")
    for label in ("surface", "floor"):  # the review: -3 % to +4 %
        assert abs(res[label].peak("disc-a", "braking") / base - 1) < 0.05
    assert res["uniform, DIN"].peak("disc-a", "braking") / base - 1 == pytest.approx(-0.27, abs=0.05)
    assert res["seat"].peak("disc-a", "braking") / base - 1 == pytest.approx(-0.83, abs=0.05)
    assert res["contact"].peak("disc-a", "braking") < base  # uniform flank above contact here
    assert res["contact"].torque_input["disc"].startswith("contact: keyseat disc-a (disc keys, 100% of the torque")
    assert res["uniform"].torque_input["disc"].startswith("uniform flank: keyseat disc-a")
    assert res["seat"].torque_input["disc"].startswith("seat: ")


def test_thin_wall_estimate_within_15_percent_of_the_fe_torque_passing_fos(study):
    model, res = study
    closed = shaftfem.check(model, fe=False).fatigue
    assert "thin-wall" in closed.method
    fe_seat = res["seat"].fatigue.fos  # the torque through the seat passes the keyseats
    assert closed.fos == pytest.approx(fe_seat, rel=0.15)  # measured 0.608 against 0.686
    assert closed.fos <= fe_seat  # and on the safe side


def test_net_section_with_the_key_hoop_membrane_bounds_the_fe_membrane(study):
    """The closed-form net section's von Mises with the key's hoop membrane f/(2t) against the FE's
    largest linearized membrane under the disc keyseat in braking (uniform flank, one key, every
    floor line along the key): above it, by less than 15 % (measured 5.5 %)."""
    model, res = study
    u = res["uniform"]
    ks = model.shaft.keyseat("disc-a")
    lines = [ln for ln in keyseat_lines(model.shaft, ks) if ln.where == "floor centre"]
    op = line_operator(u.field.nodes, u.field.cells, lines)
    fe_m = max(
        float(equivalents(op.apply(u.field.stress(model.cases["braking"], a)))[0].max())
        for a in np.linspace(0, 2 * math.pi, 36, endpoint=False)
    )
    net = next(c for c in u.static if c.method == "net section, first yield" and c.feature == "keyseat disc-a")
    estimate = model.material.Sy / net.fos
    assert fe_m < estimate < 1.15 * fe_m


def test_life_past_yield_on_the_reviews_model_and_the_contact_default(study):
    # issue 23's band is the review's, and the review loaded the disc keyseat through one key's uniform flank
    # (Neuber at its fillet, 1020 HR strain-life constants, SWT/Morrow/Glinka): 1.4-4.4e3 braking events and
    # 160-550 laps; the issue accepts 1e3-2e4 cycles and 100-3000 laps. Measured here: 3.95e3 cycles, 493 laps.
    _, res = study
    uni, con = res["uniform"], res["contact"]
    for r in (uni, con):
        assert r.fatigue.life_method == "local-strain" and r.duty.life_method == "local-strain"
        assert r.fatigue.governed_by.startswith("keyseat disc")
    assert 1.4e3 <= uni.fatigue.life_cycles <= 4.4e3  # inside the review's own band
    assert 160 <= uni.duty.life_blocks <= 550
    # the contact key load (the default where the hub is given) lowers the fillet peak (852.9 against 1204.7
    # MPa, benchmarks/README.md), so the life can only rise, staying within the band (7.18e3, 897 laps)
    assert uni.fatigue.life_cycles < con.fatigue.life_cycles <= 2e4
    assert uni.duty.life_blocks < con.duty.life_blocks <= 3000
