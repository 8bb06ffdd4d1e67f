"""Feature submodels (fe.submodel): where the cuts go, the section forces they carry, and the local
solve against the full model on the same mesh sizes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import shaftfem
from shaftfem import fe
from shaftfem.beam.statics import solve_statics
from shaftfem.fe import submodel as SM
from shaftfem.fe.crosscheck import fe_case_results
from shaftfem.fe.field import FEField
from shaftfem.model import Case, Finish, Keyseat, Load, Material, Model, Segment, Shaft, Support

ROOT = Path(__file__).resolve().parents[1]
CVT = ROOT / "loadcases" / "cvt_rear_axle.yaml"


def test_cvt_axle_windows_are_cut_clear_of_every_seat():
    """The CVT axle (32 mm tube, keyseats 45 mm long at 200 and 680 mm, bearings 20 mm wide at 125
    and 755 mm, wheels 40 mm wide at the ends): a cut 2 D = 64 mm out from each keyseat, then moved
    1 D = 32 mm clear of any seat. Sprocket: 177.5 - 64 = 113.5 mm falls within 32 mm of the bearing
    [115, 135] -> 115 - 32 = 83 mm (63 mm from the wheel seat [0, 20]); 222.5 + 64 = 286.5 mm is
    clear. Disc: 657.5 - 64 = 593.5 mm is clear; 702.5 + 64 = 766.5 mm is within 32 mm of the bearing
    [745, 765] -> 765 + 32 = 797 mm (63 mm from the wheel seat [860, 880]). The two keyseats at one x
    share a window; the zone is the keyseats plus 1 D."""
    m = shaftfem.load(CVT)
    ws = SM.windows(m)
    got = [(w.features, round(w.x0 * 1e3, 6), round(w.x1 * 1e3, 6)) for w in ws]
    assert got == [(("sprocket-a", "sprocket-b"), 83.0, 286.5), (("disc-a", "disc-b"), 593.5, 797.0)]
    assert ws[0].zone == pytest.approx((0.1455, 0.2545)) and ws[1].zone == pytest.approx((0.6255, 0.7345))
    assert ws[0].cuts == pytest.approx((0.083, 0.2865))


def _beam_reactions(m: Model, key) -> dict:
    """Reactions (Fx, Fy, Fz, T) of the two bearings under a unit load (simple supports, derived):
    a transverse unit force at a from bearings at a1 < a2: R1 = -(a2 - a)/(a2 - a1), R2 = -(a - a1)/(a2 - a1);
    the axial bearing takes the axial force and the torque."""
    name, comp = key
    x = next(ld.x for c in m.cases.values() for ld in c.loads if ld.name == name)
    s1, s2 = m.supports
    span = s2.x - s1.x
    out = {s1.name: np.zeros(4), s2.name: np.zeros(4)}
    axial = s2 if s2.axial else s1
    for i, c in enumerate(("Fx", "Fy", "Fz", "T")):
        v = SM.UNIT[comp][i]
        if c in ("Fy", "Fz"):
            out[s1.name][i] = -v * (s2.x - x) / span
            out[s2.name][i] = -v * (x - s1.x) / span
        else:
            out[axial.name][i] = -v
    return out


def test_cut_resultants_are_the_beam_section_forces_and_balance_the_window():
    """Under a unit transverse force at the sprocket (200 mm) the left cut (83 mm) has nothing beyond
    it; the right cut (286.5 mm) carries the right bearing's reaction R2 = -(200 - 125)/630 and its
    moment about the cut, (755 - 286.5)·R2 about z. With the sprocket's own unit force and the left
    bearing's reaction inside, the window is in equilibrium (forces and moments to 1e-12)."""
    m = shaftfem.load(CVT)
    w = SM.windows(m)[0]
    key = ("sprocket", "Fy")
    glob = FEField(np.zeros((0, 3)), np.zeros(0, int), unit_reaction={key: _beam_reactions(m, key)})
    left = SM.outside_resultant(m, glob, key, w.x0, -1)
    right = SM.outside_resultant(m, glob, key, w.x1, +1)
    R2 = -(0.200 - 0.125) / 0.630
    assert left == pytest.approx(np.zeros(6), abs=1e-15)
    assert right == pytest.approx([0, R2, 0, 0, 0, (0.755 - 0.2865) * R2], rel=1e-12)
    # inside: the unit force at 200 mm and the left bearing's reaction at 125 mm, about x0
    R1 = -(0.755 - 0.200) / 0.630
    total = right.copy()
    total[1] += 1.0 + R1
    total[5] += (0.200 - w.x0) * 1.0 + (0.125 - w.x0) * R1 + (w.x1 - w.x0) * right[1]
    assert total == pytest.approx(np.zeros(6), abs=1e-12)


STEEL = Material("steel", E=205e9, nu=0.29, Sut=400e6, Sy=300e6, density=7850)
D, ID, L = 0.036, 0.024, 0.600


def long_keyseat_model() -> Model:
    """A 36 x 6 mm tube 600 mm long with an end-milled keyseat (8 x 3 mm, 30 mm long, 0.5 mm
    fillets) at mid-span, nothing at it: bending by two loads at 100 and 500 mm between bearings at
    20 and 580 mm (the moment is constant between the loads), a torque passing from 60 to 540 mm."""
    ks = Keyseat("k", 0.300, 0.030, 0.008, 0.003, 0.0, "end-milled", 0.0005)
    shaft = Shaft("long", (Segment(0.0, L, D, ID),), (ks,))
    sup = (Support("A", 0.020, 0.010), Support("B", 0.580, 0.010, axial=True))
    cases = {
        "bending": Case("bending", (Load("P1", 0.100, 0.010, Fy=-800.0), Load("P2", 0.500, 0.010, Fy=-800.0))),
        "torsion": Case("torsion", (Load("T1", 0.060, 0.010, torque=60.0), Load("T2", 0.540, 0.010, torque=-60.0))),
    }
    return Model("long keyseat", Path("long.yaml"), shaft, STEEL, Finish.everywhere("machined"), 0.99, sup, cases)


@pytest.fixture(scope="module")
def long_solved():
    m = long_keyseat_model()
    glob = fe.run(m, "default")
    (w,) = SM.windows(m)
    sub = SM.solve(m, glob, w, "default")
    return m, glob, w, sub


def _peaks(m, field):
    st = solve_statics(m)
    return {c: fc.features["k"].max_von_mises for c, fc in fe_case_results(m, st, field).items()}


@pytest.mark.slow
def test_submodel_peaks_equal_the_full_models_on_the_same_mesh_sizes(long_solved):
    """The window (keyseat 285-315 mm, cuts at 285 - 72 = 213 and 387 mm, both clear of the loads'
    seats) on the full model's mesh sizes gives the same keyseat peaks. Its cuts carry pure bending
    and pure torsion here, for which the Saint-Venant tractions are the exact solution, so the two
    differ by mesh noise only: two default meshes of a keyseat differ by up to the default preset's
    stated distance from the fine one, 2 % on von Mises at Peterson's keyseat (fe.mesh.PRESETS);
    3 % allowed (measured here: bending +2.1 %, torsion +0.1 %)."""
    m, glob, w, sub = long_solved
    assert (round(w.x0, 6), round(w.x1, 6)) == (0.213, 0.387)
    full, local = _peaks(m, glob), _peaks(m, SM.patch(glob, [sub]))
    for case in full:
        assert local[case] == pytest.approx(full[case], rel=0.03), (case, full, local)


@pytest.mark.slow
def test_the_shaft_is_a_beam_at_the_cuts_and_the_submodel_carries_it(long_solved):
    """At each cut the global FE's ring maximum is the closed form with shear, every case, and the
    submodel, loaded there by the cut tractions, gives the same closed form one diameter inside
    each cut. Tolerance 1 %, the cross-check's warning level (fe.crosscheck; tube walls meshed at
    twice their thickness, the default, measure within 0.5 % on the CVT axle). A solid shaft's
    default plain mesh (od/3) is coarser: 30 mm solid, 1.05 % in bending and 3.1 % in torsion at
    such a cut, measured, which the cut check in the results would show."""
    from shaftfem.fe.crosscheck import closed_form_with_shear, ring_von_mises

    m, glob, w, sub = long_solved
    st = solve_statics(m)
    checks = SM.cut_checks(m, st, glob, [w])
    assert len(checks) == 2 * len(m.cases)
    for c in checks:
        assert abs(c.rel_error) < 0.01, c
    for x in (w.x0 + D, w.x1 - D):
        for name, case in m.cases.items():
            fe_vm = ring_von_mises(sub.field, sub.field.stress(case), x, D / 2)["vm"]
            assert fe_vm == pytest.approx(closed_form_with_shear(m.shaft, st.cases[name], x), rel=0.01), (x, name)


@pytest.mark.slow
def test_patched_field_is_one_mesh_with_the_submodels_stresses_inside_its_zone(long_solved):
    """The patched field keeps every element once (global outside the zone, submodel inside), its
    cells index its own nodes, the keyseat's regions come from the submodel, and the submodel's
    free-free displacements are moved into the global frame: at the zone's middle, interpolated
    linearly between the patched nodes at the global's nodes, they equal the global's to within 2 %
    of the largest displacement there (a rigid-body fit to the global field, not an interpolation of
    it: what is left is the two meshes' difference and the linear interpolation's)."""
    m, glob, w, sub = long_solved
    p = SM.patch(glob, [sub])
    assert p.cells.max() < len(p.nodes) and len(np.unique(p.cells)) == len(p.nodes)
    xc = p.nodes[p.cells[:, :4], 0].mean(axis=1)
    inside = (xc >= w.zone[0]) & (xc <= w.zone[1])
    assert (
        inside.sum()
        == (
            (sub.field.nodes[sub.field.cells[:, :4], 0].mean(axis=1) >= w.zone[0])
            & (sub.field.nodes[sub.field.cells[:, :4], 0].mean(axis=1) <= w.zone[1])
        ).sum()
    )
    ks = p.nodes[p.regions["keyseat:k"]]
    assert ks[:, 0].min() >= w.zone[0] and ks[:, 0].max() <= w.zone[1]
    from scipy.interpolate import LinearNDInterpolator

    near = np.flatnonzero(np.abs(p.nodes[:, 0] - 0.3) < 0.015)
    mid = np.flatnonzero(np.abs(glob.nodes[:, 0] - 0.3) < 0.01)
    for case in m.cases.values():
        up = LinearNDInterpolator(p.nodes[near], p.displacement(case)[near])(glob.nodes[mid])
        ug = glob.displacement(case)[mid]
        ok = np.isfinite(up).all(axis=1)  # nodes on the curved surface may lie outside the hull
        assert ok.mean() > 0.5
        assert np.abs(up[ok] - ug[ok]).max() < 0.02 * np.abs(ug).max(), case.name


def test_jackshaft_window_reaches_the_shaft_end_and_keeps_its_bearing():
    """The jackshaft (19 mm tube, 200 mm, keyseats 5-35 and 85-115 mm under hubs at 20 and 100 mm,
    bearings at 0 and 200 mm): the cvt keyseat's left cut (5 - 38 mm) is past the end, its right
    one (35 + 38 = 73 mm) falls within 19 mm of the sprocket hub's seat [85, 115] and moves to
    115 + 19 = 134 mm, so both hubs share one window; the sprocket keyseat's right cut 115 + 38 =
    153 mm is clear of the bearing seat [195, 200]. The window starts at the shaft end: the bearing
    at x = 0 and the hub seat clipped by the end are in the submodel (a load or support at a window's
    end is kept), and its only cut is at 153 mm."""
    m = shaftfem.load(ROOT / "loadcases" / "jackshaft.yaml")
    (w,) = SM.windows(m)
    assert (w.x0, round(w.x1 * 1e3, 6), w.cuts) == (0.0, 153.0, (pytest.approx(0.153),))
    local = SM.clip(m, w)
    assert [s.name for s in local.supports] == ["bearing-left"]
    assert {ld.name for c in local.cases.values() for ld in c.loads} == {"cvt", "sprocket"}
    assert [k.name for k in local.shaft.keyseats] == ["cvt-a", "cvt-b", "sprocket-a", "sprocket-b"]
    assert local.shaft.length == pytest.approx(0.153)
