"""3D FE of plain tubes against elasticity solutions derived here.

Model: the paper's 35/28 mm tube (shaft 1), 500 mm long, on two bearings at 20 and
200 mm; an overhung hub at 490 mm carries Fy = -600 N, Fz = +300 N (bending in two
planes) and T = 80 N·m, balanced by -80 N·m at a hub at 110 mm.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from shaftfem import fe
from shaftfem.beam.statics import solve_statics
from shaftfem.fe import crosscheck
from shaftfem.fe import mesh as M
from shaftfem.model import Case, Finish, Load, Material, Model, Segment, Shaft, Support

OD, ID, L = 0.035, 0.028, 0.500
XA, XB, XP, XT = 0.020, 0.200, 0.490, 0.110
FY, FZ, TQ = -600.0, 300.0, 80.0
STEEL = Material("steel", E=205e9, nu=0.29, Sut=400e6, Sy=300e6, density=7850)
C4 = math.pi * (OD**4 - ID**4)


def plain_model() -> Model:
    shaft = Shaft("plain tube", (Segment(0.0, L, OD, ID),))
    sup = (Support("A", XA, 0.020), Support("B", XB, 0.020, axial=True))
    loads = (Load("tip", XP, 0.020, Fy=FY, Fz=FZ, torque=TQ), Load("drive", XT, 0.020, torque=-TQ))
    return Model(
        "plain", Path("plain.yaml"), shaft, STEEL, Finish.everywhere("machined"), 0.99, sup, {"c": Case("c", loads)}
    )


@pytest.fixture(scope="module")
def solved(plain_tube_default):
    return plain_tube_default


@pytest.mark.slow
def test_surface_von_mises_matches_saint_venant(solved):
    # x = 300 mm: 90 mm (2.6 d) from bearing B's seat, 180 mm from the tip hub.
    # M = |F|·(XP - x), σ = 32·M·Do/(π(Do⁴-Di⁴)) = 51 MPa, τ = 16·T·Do/(π(Do⁴-Di⁴)) = 16 MPa.
    # With σ = 3.2 τ the ring maximum sits at the extreme fibre, where the flexural shear
    # of the Saint-Venant solution vanishes, so √(σ² + 3τ²) is the exact elasticity value.
    m, _, field = solved
    x = 0.300
    M_ = math.hypot(FY, FZ) * (XP - x)
    sigma, tau = 32 * M_ * OD / C4, 16 * TQ * OD / C4
    exact = math.hypot(sigma, math.sqrt(3) * tau)
    ring = crosscheck.ring_von_mises(field, field.stress(m.cases["c"]), x, OD / 2)
    assert ring["vm"] == pytest.approx(exact, rel=0.01)


@pytest.mark.slow
def test_tip_deflection_matches_timoshenko(solved):
    # Overhang beyond B (span l = XB - XA), point load P at c = XP - XB, tip at e = L - XB.
    # Euler-Bernoulli: rotation at B from the end moment P·c on the span, θB = P·c·l/(3EI);
    # the overhang as a cantilever from B, beyond the load: P·c²(3e - c)/(6EI).
    # Timoshenko adds the shear strains γ = V/(κGA): the overhang's (V = P) moves the load
    # point by P·c/(κGA); the span's (V = P·c/l, opposite sense) must be cancelled by a
    # rigid rotation to keep both bearings in place, which tilts the overhang by
    # (c/l)·P/(κGA): the tip moves P·c·(1 + e/l)/(κGA) more (3.4 % of the total here).
    # κ of a hollow circle, Cowper (1966): 6(1+ν)(1+m²)² / ((7+6ν)(1+m²)² + (20+12ν)m²).
    m, _, field = solved
    E, nu = STEEL.E, STEEL.nu
    G = E / (2 * (1 + nu))
    I = math.pi / 64 * (OD**4 - ID**4)
    A = math.pi / 4 * (OD**2 - ID**2)
    k = ID / OD
    kappa = 6 * (1 + nu) * (1 + k**2) ** 2 / ((7 + 6 * nu) * (1 + k**2) ** 2 + (20 + 12 * nu) * k**2)
    P = math.hypot(FY, FZ)
    l, c, e = XB - XA, XP - XB, L - XB
    bend = P * c * l * e / (3 * E * I) + P * c**2 * (3 * e - c) / (6 * E * I)
    shear = P * c * (1 + e / l) / (kappa * G * A)
    # FE: mean displacement of the end face's nodes along the load direction
    end = field.regions["ends"]
    end = end[np.abs(field.nodes[end, 0] - L) < 1e-9]
    u = field.displacement(m.cases["c"])[end].mean(axis=0)
    direction = np.array([0.0, FY, FZ]) / P
    assert float(u @ direction) == pytest.approx(bend + shear, rel=0.02)
    # and Euler-Bernoulli alone is measurably off (the test can tell the two apart)
    assert abs(float(u @ direction) / bend - 1) > 0.02


@pytest.mark.slow
def test_reactions_equal_beam_statics(solved):
    m, system, field = solved
    st = solve_statics(m).cases["c"]
    fe_r = field.reactions(m.cases["c"])
    for s in m.supports:
        for k in (1, 2):  # Fy, Fz
            assert fe_r[s.name][k] == pytest.approx(st.reactions[s.name][k], rel=0.005, abs=1e-6)


@pytest.mark.slow
def test_reactions_are_the_support_forces_of_the_solution(solved):
    # Independent of the multipliers: the residual K u - f of the solved field is the force
    # the supports exert; it must vanish away from the bearing seats and sum, over each
    # seat's nodes, to that bearing's reaction.
    m, system, field = solved
    case = m.cases["c"]
    vals = {ld.name: {"Fx": ld.Fx, "Fy": ld.Fy, "Fz": ld.Fz, "T": ld.torque} for ld in case.loads}
    f = system.F @ np.array([vals[n][c] for n, c in system.keys])
    u = field.displacement(case).ravel()
    r = (fe.full_from_upper(system.Ku) @ u - f).reshape(-1, 3)
    on_seat = np.zeros(len(r), bool)
    expect = field.reactions(case)
    for s in m.supports:
        nodes = field.regions[f"bearing:{s.name}"]
        on_seat[nodes] = True
        assert r[nodes].sum(axis=0)[1:] == pytest.approx(expect[s.name][1:3], rel=1e-6, abs=1e-6)
    assert np.abs(r[~on_seat]).max() < 1e-6 * np.abs(r[on_seat]).max()


@pytest.mark.slow
def test_applied_loads_equal_the_input(solved):
    # The nodal forces of each unit load have exactly the unit resultant about the load's x,
    # so a case's total is the input's: forces (N) and torque about x (N·m).
    m, system, _ = solved
    R = fe.rigid_modes(system.fm.nodes)
    centroid = system.fm.nodes.mean(axis=0)
    total = np.zeros(6)
    for ld in m.cases["c"].loads:
        for comp, val in (("Fx", ld.Fx), ("Fy", ld.Fy), ("Fz", ld.Fz), ("T", ld.torque)):
            res = R.T @ system.F[:, system.keys.index((ld.name, comp))]
            # moments from rigid_modes are about the centroid; move them to (x_load, 0, 0)
            arm = np.array([ld.x, 0.0, 0.0]) - centroid
            res[3:] -= np.cross(arm, res[:3])
            unit = np.zeros(6)
            unit[{"Fx": 0, "Fy": 1, "Fz": 2, "T": 3}[comp]] = 1.0
            assert res == pytest.approx(unit, abs=1e-9)
            total[:3] += val * res[:3]
            total[3] += val * res[3]
    assert total[:4] == pytest.approx([0.0, FY, FZ, 0.0], abs=1e-9)  # torques balance


@pytest.mark.slow
def test_no_rigid_body_mode_and_no_overconstraint(solved):
    # The support functionals C remove exactly the six rigid-body modes (C·R has full rank
    # 6 and is well conditioned), there are no more of them than that (2 bearings: exactly
    # 6, statically determinate), and the answer does not depend on the DOFs pinned to
    # factor the matrix.
    m, system, field = solved
    R = fe.rigid_modes(system.fm.nodes)
    sv = np.linalg.svd(system.C @ R, compute_uv=False)
    assert len(system.C) == 6 and sv[-1] / sv[0] > 1e-4
    n = len(system.fm.nodes)
    a, b, c = n // 10, n // 2, 9 * n // 10  # three nodes unlike the default 3-2-1 choice
    other = np.array([3 * a, 3 * a + 1, 3 * a + 2, 3 * b + 1, 3 * b + 2, 3 * c])
    assert np.linalg.cond(R[other]) < 1e8
    k = system.keys.index(("tip", "Fy"))
    a = fe.solve_constrained(system.Ku, system.F[:, [k]], system.C, system.fm.nodes)
    b = fe.solve_constrained(system.Ku, system.F[:, [k]], system.C, system.fm.nodes, pins=other)
    assert np.abs(a.U - b.U).max() < 1e-8 * np.abs(a.U).max()


@pytest.mark.slow
def test_lame_thick_cylinder_hoop_stress():
    # Open-ended thick cylinder a = 15, b = 30 mm under internal pressure p (free ends,
    # no supports: the pressure is self-equilibrated). Lamé: σθ(a) = p(b² + a²)/(b² - a²)
    # = 5/3 p, exact in 3D for open ends (σx = 0). Mesh: 3.75 mm, four P2 elements
    # through the wall. The bore's hoop stress (all bore nodes in the middle 30 mm) within
    # 1 %; single nodes scatter more (linear stress per element on a 1/r² field, averaged
    # over an unstructured neighbourhood): 90 % of them within 3 %, measured ±2.5 %.
    a, b, p = 0.015, 0.030, 100e6
    shaft = Shaft("lame", (Segment(0.0, 0.080, 2 * b, 2 * a),))
    sm = M.generate(shaft, M.Preset(rung=1, budget=1e9, keyseat=1.0, plain=0.25))
    fm = fe.from_shaft_mesh(sm)
    Ku = fe.stiffness(fm, STEEL.E, STEEL.nu)
    q = fe.facet_quad(fm, fm.groups["bore"])
    f = fe.load_vector(fm, q, -p * q.normals)
    sol = fe.solve_constrained(Ku, f[:, None], None, fm.nodes)
    S = fe.nodal_stress(fm, sol.U, STEEL.E, STEEL.nu)[:, :, 0]
    X = fm.nodes
    bore = fm.nodes_of(fm.groups["bore"])
    bore = bore[np.abs(X[bore, 0] - 0.040) < 0.015]
    y, z = X[bore, 1], X[bore, 2]
    r = np.hypot(y, z)
    sxx, syy, szz, sxy, syz, sxz = S[bore].T
    hoop = (syy * z**2 + szz * y**2 - 2 * syz * y * z) / r**2
    exact = p * (b**2 + a**2) / (b**2 - a**2)
    assert hoop.mean() == pytest.approx(exact, rel=0.01)
    lo, hi = np.percentile(hoop / exact, [5, 95])
    assert 0.97 < lo and hi < 1.03
    assert abs(sxx.mean()) < 0.01 * p  # open ends: no axial stress


@pytest.mark.parametrize("name", ["cvt_rear_axle", "cvt_rear_axle_vehicle", "jackshaft", "manual_rear_axle"])
def test_cross_check_sections_are_the_largest_closed_form_sections(name):
    """The cross-check's stations (a search over hundreds of sections at once) are, bit for bit,
    the sections a one-by-one search with strength.section.section_stresses finds: in each plain
    stretch the grid point of the largest von Mises of the two sides (first of equals)."""
    from shaftfem import api
    from shaftfem.strength.section import section_stresses

    r = api.check(Path(__file__).parents[1] / "loadcases" / f"{name}.yaml", fe=False)
    sh = r.model.shaft

    def vm(cs, x):
        seg = sh.segment_at(x)
        return max(
            section_stresses(seg.od, seg.id, s.M, s.T, getattr(s, "Fx", 0.0)).sigma_vm
            for s in (cs.at(x, -1), cs.at(x, +1))
        )

    for cs in r.statics.cases.values():
        peak = max(vm(cs, float(x)) for x in np.unique(cs.x))
        want = []
        for a, b in crosscheck.plain_intervals(r.model, crosscheck.STATION_MARGIN_D):
            grid = np.linspace(a, b, 21)
            v = [vm(cs, float(x)) for x in grid]
            if max(v) > crosscheck.MIN_SECTION_FRACTION * peak:
                want.append(float(grid[int(np.argmax(v))]))
        if want:
            assert crosscheck.cross_check_sections(r.model, cs) == want
