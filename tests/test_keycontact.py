"""Key, keyseat and hub bore in contact: the plane-strain reference and the contact key load (issue 28).

The section is the CVT axle's disc keyseat (geometry/cvt_rear_axle.yaml, loadcases/cvt_rear_axle.yaml):
the 32/25 tube with its 4 × 2.5 keyseat and 0.2 mm floor fillet, the paper's 4 × 4 key (DIGEST shaft
1 keys; chamfered 0.2 mm so that it clears the fillet), a hub ring of od 56 mm with its keyway 1.5 mm
deep (the key's top touches its roof; the hub od is the load-case file's assumption), steels of E
207 GPa (Shigley Table A-5) and SS 304's 193 GPa for the key. Torque: the disc hub's braking torque
153.58 N·m (DIGEST) over the key's bearing length l − b = 41 mm, one key (the file's sharing: 1).

What is checked, and where the numbers come from:
1. The section's loads: each body force has no net force and a moment of exactly ±t (derived: the
   rigid-rotation pattern about the centroid); the contact solution is in equilibrium (the tractions
   on the shaft carry t and no force), has no tensile pressure, its penetration stays below 1e-3 of
   the displacement, and with friction |τ| ≤ μ·p at every point.
2. The reference converges (slow): the fillet's largest principal stress over four fillet
   refinements (h = r/5, r/10, r/20, r/40): every step smaller than the one before, the finest below
   0.3 % (measured 818.4, 813.4, 811.4, 810.4 MPa frictionless: steps 0.61, 0.25, 0.12 %).
3. Uniform flank pressure down to the fillet on the same mesh is about twice the contact peak
   (the issue's CalculiX section: 1748 against 852 MPa; here 1708 against 813 MPa at h = r/10).
4. The contact key load (the pattern of the runtime mesh, h = r/2, as the 3D model takes it)
   applied to the shaft alone on the reference mesh reproduces the reference's fillet peak within
   10 % (the issue's "Done when"; measured −2.6 % frictionless and −5.9 % with μ 0.15 against h =
   r/20... r/10 meshes).
"""

from __future__ import annotations

import numpy as np
import pytest

from shaftfem.fe import keycontact as KC

T_PER_M = 153.58 / 0.041  # N·m per m: the disc hub's braking torque over the bearing length
SEC = KC.KeySection(
    od=0.032,
    id=0.025,
    width=0.004,
    depth=0.0025,
    fillet=0.0002,
    height=0.004,
    hub_od=0.056,
    hub_depth=0.0015,
    E=207e9,
    nu=0.292,
    E_key=193e9,
    nu_key=0.29,
    E_hub=207e9,
    nu_hub=0.292,
)


def _setup(h_fillet):
    m = KC.section_mesh(SEC, h_fillet)
    f = KC.torque_body_force(m, KC.HUB, T_PER_M) + KC.torque_body_force(m, KC.SHAFT, -T_PER_M)
    return m, KC.stiffness(m), f


@pytest.fixture(scope="module")
def coarse():
    """The reference section at h = r/5 and its frictionless contact solution."""
    m, K, f = _setup(SEC.fillet / 5)
    return m, K, f, KC.solve(m, f, 0.0, K)


def _moment(m, f):
    X = m.nodes
    return float((X[:, 1] * f[0::2] - X[:, 0] * f[1::2]).sum()), f[0::2].sum(), f[1::2].sum()


def test_section_loads_and_contact_equilibrium(coarse):
    m, K, f, sol = coarse
    for body, sign in ((KC.HUB, 1), (KC.SHAFT, -1)):
        M, Fx, Fy = _moment(m, KC.torque_body_force(m, body, sign * T_PER_M))
        assert M == pytest.approx(sign * T_PER_M, rel=1e-9) and abs(Fx) + abs(Fy) < 1e-9 * T_PER_M / SEC.od
    names = {i.name.split()[0] for i in m.interfaces}
    assert names == {"shaft-key", "key-hub", "shaft-hub"}
    assert {"flank+", "flank-", "floor", "fillet+", "fillet-", "outer", "bore"} <= set(m.shaft_edges)
    cp = sol.cp
    fc = cp.G.T @ (cp.w * sol.p)  # the contact forces on every DOF
    d = KC.shaft_dofs(m)
    on = np.zeros(2 * m.n)
    on[d] = fc[d]
    M, Fx, Fy = _moment(m, on)
    assert M == pytest.approx(T_PER_M, rel=1e-6)  # the key and the hub put t into the shaft
    assert abs(Fx) + abs(Fy) < 1e-6 * T_PER_M / (SEC.od / 2)
    g = cp.G @ sol.u
    assert np.all(sol.p >= 0) and -g.min() < 1e-3 * np.abs(sol.u).max()
    assert np.all(sol.tau == 0)


@pytest.mark.slow
def test_friction_bounds_the_tangential_traction(coarse):
    m, K, f, _ = coarse
    sol = KC.solve(m, f, 0.15, K)
    assert np.all(np.abs(sol.tau) <= 0.15 * sol.p * (1 + 1e-9) + 1e-6 * sol.p.max())
    assert (np.abs(sol.tau) > 0).any()
    # friction lets the hub bore carry part of the torque: a lower fillet peak
    assert KC.fillet_peak(m, sol.u)[0] < KC.fillet_peak(m, coarse[3].u)[0]


def test_uniform_flank_is_about_twice_the_contact_peak(coarse):
    m, K, f, sol = coarse
    contact = KC.fillet_peak(m, sol.u, +1)[0]
    uniform = KC.fillet_peak(m, KC.solve_shaft(m, KC.uniform_flank_load(m, T_PER_M), K), +1)[0]
    assert 1.8 < uniform / contact < 2.4  # the 1748/852 = 2.05
    # the unloaded flank's fillet carries nothing of either
    assert KC.fillet_peak(m, sol.u, -1)[0] < 0.01 * contact


def test_contact_key_load_reproduces_the_contact_peak(coarse):
    """The runtime pattern (h = r/2) on the reference mesh, shaft alone, frictionless: within 10 %."""
    m, K, f, sol = coarse
    ref = KC.fillet_peak(m, sol.u, +1)[0]
    pat = KC.contact_pattern(SEC, 0.0)
    M, F = pat.resultant()
    assert M == pytest.approx(1.0, rel=1e-3) and np.abs(F).max() < 1e-2
    got = KC.fillet_peak(m, KC.solve_shaft(m, KC.pattern_load(m, pat, T_PER_M), K), +1)[0]
    assert got == pytest.approx(ref, rel=0.10)
    # the mirrored pattern loads the other flank: the same peak on the other fillet
    assert pat.traction(np.array([-SEC.width / 2]), np.array([0.0155]), "flank-", -1)[0, 0] == pytest.approx(
        -pat.traction(np.array([SEC.width / 2]), np.array([0.0155]), "flank+", +1)[0, 0]
    )


LEVELS = (5, 10, 20, 40)  # h = r / level at the fillets


@pytest.fixture(scope="module")
def study():
    """The reference over four fillet refinements, frictionless and with μ 0.15 (the three coarser)."""
    out = {}
    for lv in LEVELS:
        m, K, f = _setup(SEC.fillet / lv)
        out[lv] = {"mesh": (m, K, f), 0.0: KC.fillet_peak(m, KC.solve(m, f, 0.0, K).u)[0]}
        if lv <= 20:
            out[lv][0.15] = KC.fillet_peak(m, KC.solve(m, f, 0.15, K).u)[0]
    return out


@pytest.mark.slow
def test_reference_converges_over_four_fillet_refinements(study):
    v = np.array([study[lv][0.0] for lv in LEVELS])
    steps = np.abs(np.diff(v)) / v[1:]
    assert np.all(np.diff(steps) < 0) and steps[-1] < 0.003, (v, steps)
    w = np.array([study[lv][0.15] for lv in LEVELS[:3]])
    assert abs(w[2] / w[1] - 1) < 0.005


@pytest.mark.slow
@pytest.mark.parametrize("mu", [0.0, 0.15])
def test_contact_key_load_against_the_converged_reference(study, mu):
    """The "Done when" check: the runtime pattern on the finest friction-solved mesh (r/20), shaft
    alone, within 10 % of the reference's peak there."""
    m, K, f = study[20]["mesh"]
    pat = KC.contact_pattern(SEC, mu)
    got = KC.fillet_peak(m, KC.solve_shaft(m, KC.pattern_load(m, pat, T_PER_M), K), +1)[0]
    assert got == pytest.approx(study[20][mu], rel=0.10)
