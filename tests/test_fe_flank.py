"""The hub torque enters through the key's flank (issue 11; fe/flank.py).

Model: a 32/25 tube, 300 mm, bearings at 20 and 280 mm. Hub "drive" at 100 mm (seat 30 mm) with a
4 × 2 mm end-milled keyseat (45 mm, fillet 0.4 mm) and its key: T = +60 N·m in case "fwd",
-60 N·m in case "rev". Hub "out" at 230 mm, no key: the opposite torque on its seat, and a
transverse force 500 N (bending too).

1. Each flank-loaded unit torque has the resultant (0, 0, 0, ±1 N·m, 0, 0) exactly: the key's
   lateral force is balanced on the hub seat, so the beam statics (pure torque) still holds
   (checked on the load vectors against the rigid-body modes, to 1e-9).
2. Load path: the torque the FE stress carries through sections between the hubs, beyond the
   key's bearing band, equals the statics' torque (derived: ±60 N·m between the hubs, 0 outside),
   and the FE reactions equal the statics'. Tolerance 1 %: the section integral interpolates the
   nodal stress linearly on a 12 × 96 polar grid (Saint-Venant torsion is linear in r, so the
   error is the P1 faceting of the curved surfaces and the recovery's scatter).
3. The sense of the torque picks the flank: the +60 N·m case loads the flank at +b/2, the
   -60 N·m case the one at -b/2 (the contact pressure is never tensile): the keyseat's peak under
   "rev" is the mirror image of "fwd": on the other flank, the same magnitude to the default
   preset's stated peak tolerance of 5 % (the mesh is not mirror-symmetric; measured 2.6 %).
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from shaftfem import fe
from shaftfem.beam.statics import solve_statics
from shaftfem.fe.assembly import rigid_modes
from shaftfem.fe.crosscheck import section_resultants
from shaftfem.fe.field import von_mises
from shaftfem.fe.flank import flank_loads, key_shares
from shaftfem.fe.geometry import seats
from shaftfem.model import Case, Finish, Hub, Key, Keyseat, Load, Material, Model, Segment, Shaft, Support

OD, ID, TQ = 0.032, 0.025, 60.0
STEEL = Material("steel", E=205e9, nu=0.29, Sut=400e6, Sy=300e6, density=7850)


def keyed_model(sharing: int = 1, keyseats=("k",)) -> Model:
    ks = tuple(
        Keyseat(n, 0.100, 0.045, 0.004, 0.002, a, "end-milled", 0.4e-3) for n, a in zip(keyseats, (0.0, math.pi))
    )
    shaft = Shaft("keyed tube", (Segment(0.0, 0.300, OD, ID),), ks)
    sup = (Support("A", 0.020, 0.020), Support("B", 0.280, 0.020, axial=True))
    key = Key("drive key", tuple(keyseats), 0.004, STEEL, sharing=sharing)
    cases = {
        n: Case(n, (Load("drive", 0.100, 0.030, torque=s * TQ), Load("out", 0.230, 0.030, Fy=-500.0, torque=-s * TQ)))
        for n, s in (("fwd", 1.0), ("rev", -1.0))
    }
    return Model(
        "keyed", Path("keyed.yaml"), shaft, STEEL, Finish.everywhere("machined"), 0.99, sup, cases, keys=(key,)
    )


def test_key_shares_follow_the_key_checks():
    assert key_shares(1) == [1.0]
    assert sum(key_shares(2)) == pytest.approx(1.0) and key_shares(2)[0] == pytest.approx(1 / 1.5)
    m = keyed_model(sharing=2, keyseats=("k", "k2"))
    fl = flank_loads(m, [s for s in seats(m) if s.kind == "hub"])
    assert [f.keyseat.name for f in fl["drive"]] == ["k", "k2"] and "out" not in fl
    # form A: the key bears on l - b, here inside the 30 mm seat: the seat's x range
    assert fl["drive"][0].x0 == pytest.approx(0.085) and fl["drive"][0].x1 == pytest.approx(0.115)


@pytest.fixture(scope="module")
def solved():
    m = keyed_model()
    system = fe.build_system(m, "default")
    return m, system, fe.solve_system(system)


@pytest.mark.slow
def test_flank_torque_patterns_are_pure_torques(solved):
    _, system, field = solved
    R = rigid_modes(system.fm.nodes)
    for key, want in ((("drive", "T"), 1.0), (("drive", "T-"), -1.0)):
        res = R.T @ system.F[:, system.keys.index(key)]
        assert res == pytest.approx([0, 0, 0, want, 0, 0], abs=1e-9)
    assert field.info["torque_input"]["drive"].startswith("uniform flank: keyseat k (drive key, 100% of the torque")
    assert field.info["torque_input"]["out"].startswith("seat: ") and "no key" in field.info["torque_input"]["out"]


@pytest.mark.slow
def test_fe_torque_through_every_section_equals_the_statics(solved):
    m, _, field = solved
    st = solve_statics(m)
    for cname, case in m.cases.items():
        S = field.stress(case)
        for x in (0.050, 0.130, 0.160, 0.190, 0.260):  # beyond the seats [85, 115] and [215, 245] mm
            T_fe = section_resultants(field, S, x, OD, ID)[3]
            T_st = st.cases[cname].at(x, +1).T
            assert abs(T_fe - T_st) <= 0.01 * TQ, (cname, x, T_fe, T_st)
        fr = field.reactions(case)
        for s in m.supports:
            assert fr[s.name][1:3] == pytest.approx(st.cases[cname].reactions[s.name][1:3], abs=1e-6)


@pytest.mark.slow
def test_the_sense_of_the_torque_picks_the_flank(solved):
    m, _, field = solved
    reg = field.regions["keyseat:k"]
    X = field.nodes[reg]
    peaks = {}
    for cname in m.cases:
        v = von_mises(field.stress(m.cases[cname], parts=("T",)))[reg]
        i = int(np.argmax(v))
        peaks[cname] = (v[i], X[i, 2])
    assert peaks["fwd"][0] == pytest.approx(peaks["rev"][0], rel=0.05)
    assert peaks["fwd"][1] * peaks["rev"][1] < 0  # on opposite flanks (z of the peak)


@pytest.mark.slow
def test_kts_fe_stays_petersons_when_the_torque_enters_through_the_flank(solved):
    """kts_fe is Peterson's (a torque passing the keyseat); with the hub's torque entering through
    the keyseat's own flank no hub's torque passes it here (the other hub's runs to the axial
    bearing beyond it), so kts_fe is None and kts_fe_case carries the flank-loaded ratio, far above
    the chart's 3-5 (the flank bends the keyseat wall)."""
    from shaftfem.fe.crosscheck import fe_case_results

    m, _, field = solved
    feats = fe_case_results(m, solve_statics(m), field)["fwd"].features["k"]
    assert feats.kts_fe is None and feats.kts_fe_case > 10


# --------------------------------------------------------------------------- the contact key load (issue 28)

HUB = Hub(0.050, 0.030, 0.0)  # the hub on "drive": od 50 mm, the seat's 30 mm


def contact_model() -> Model:
    m = keyed_model()
    cases = {
        n: Case(c.name, tuple(replace(ld, hub=HUB) if ld.name == "drive" else ld for ld in c.loads))
        for n, c in m.cases.items()
    }
    return replace(m, cases=cases)


@pytest.fixture(scope="module")
def solved_contact():
    m = contact_model()
    system = fe.build_system(m, "default")
    return m, system, fe.solve_system(system)


@pytest.mark.slow
def test_contact_key_load_is_a_pure_torque_through_its_sections(solved_contact):
    """With the hub's geometry the key load is the section's contact (fe.keycontact): still a pure
    unit torque (1e-9), the FE torque through every section the statics' (1 %), as the uniform model."""
    m, system, field = solved_contact
    R = rigid_modes(system.fm.nodes)
    for key, want in ((("drive", "T"), 1.0), (("drive", "T-"), -1.0)):
        assert R.T @ system.F[:, system.keys.index(key)] == pytest.approx([0, 0, 0, want, 0, 0], abs=1e-9)
    assert field.info["torque_input"]["drive"].startswith("contact: keyseat k (drive key, 100% of the torque")
    st = solve_statics(m)
    for cname, case in m.cases.items():
        S = field.stress(case)
        for x in (0.050, 0.130, 0.160):
            assert abs(section_resultants(field, S, x, OD, ID)[3] - st.cases[cname].at(x, +1).T) <= 0.01 * TQ


@pytest.mark.slow
def test_contact_peak_below_the_uniform_flank_and_on_the_loaded_side(solved, solved_contact):
    """The uniform flank lies above the contact here (measured 382 against 244 MPa), and the
    contact's peak, too, sits on the flank the torque's sense picks."""
    _, _, uniform = solved
    m, _, field = solved_contact
    reg = field.regions["keyseat:k"]
    X = field.nodes[reg]
    peaks = {}
    for cname in m.cases:
        v = von_mises(field.stress(m.cases[cname], parts=("T",)))[reg]
        vu = von_mises(uniform.stress(m.cases[cname], parts=("T",)))[uniform.regions["keyseat:k"]]
        i = int(np.argmax(v))
        peaks[cname] = (v[i], X[i, 2])
        assert v[i] < 0.8 * vu.max()
    assert peaks["fwd"][0] == pytest.approx(peaks["rev"][0], rel=0.05)
    assert peaks["fwd"][1] * peaks["rev"][1] < 0
