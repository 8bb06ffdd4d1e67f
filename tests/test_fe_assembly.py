"""shaftfem's hand-vectorised P2 stiffness is scikit-fem's generic ``linear_elasticity`` form.

Source of the claim: benchmarks/HISTORY.md ("Stiffness: sorted element nodes ..., one batched
matmul for all gradient products, node-pair blocks summed by one key sort + bincounts ...
against 34-39 s for scikit-fem's generic `linear_elasticity` form (same matrix to
3.5e-16)"), and the module docstring of the FE stage ("the same matrix as scikit-fem's
generic form"). These tests hold that claim without gmsh: the meshes are built directly in
scikit-fem (a MeshTet2), shaftfem's FEMesh is made of its P2 nodes and elements (``fe_mesh``),
and the reference is
``asm(linear_elasticity(*lame_parameters(E, nu)), Basis(mesh, ElementVector(ElementTetP2()),
intorder=...))`` on the same mesh and quadrature.

DOF order: shaftfem numbers DOF = 3·node + component (node-major, u0x u0y u0z u1x ...).
scikit-fem's ElementVector has local DOF 3·i + c for scalar function i, component c; the
permutation from its global numbering to shaftfem's is built from the two bases'
element_dofs (and checked to be a bijection) rather than assumed; for these meshes it is
the identity.

E = 210 GPa, nu = 0.3 are arbitrary: both sides evaluate the same bilinear form with the
same quadrature, so they agree in exact arithmetic for any material, and only round-off
separates them.

Tolerance: 1e-12 relative to max|K| (entrywise) and to ||K||_F. Each global entry is a sum
over the elements sharing a node pair (at most a few dozen) of 4 quadrature points times a
handful of gradient products: a few hundred floating-point terms, which the two codes add in
different orders. The worst-case round-off bound is therefore a few hundred ulps of the
largest entry (~1e-13 relative; measured: 1.6e-16 to 2.1e-16, about one ulp, in line with
the README's 3.5e-16), and 1e-12 keeps an order of margin above that bound. A real discrepancy - a wrong
lambda/mu term, a transposed 3x3 block, a lost element or node pair, another quadrature -
is an O(1e-3 .. 1) relative error, far above it; the test is sharp enough that scaling E
by (1 + 1e-11) already fails it (measured 1.0e-11), nu + 1e-9 gives 2e-9.

Meshes: every P1 vertex is jittered (no two elements congruent), and one variant also moves
every mid-edge node by up to 3 % of its edge, so the elements are curved (isoparametric) as
on the shaft's surface - intorder 2 is then not exact, but the claim is about the same
quadrature on both sides. The helper asserts that no element is inverted (signed Jacobian).
"""

from __future__ import annotations

import inspect

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from skfem import Basis, ElementTetP2, ElementVector, MeshTet, MeshTet1, MeshTet2, asm
from skfem.models.elasticity import lame_parameters, linear_elasticity

from shaftfem.fe.assembly import INTORDER, FEMesh, fe_mesh, full_from_upper, lame, rigid_modes, stiffness
from shaftfem.fe.linsolve import blocks_of, pardiso_available, pinned, solve_constrained

E, NU = 210e9, 0.3  # arbitrary (steel-like); the comparison holds for any E, nu
RTOL = 1e-12  # relative to max|K| and ||K||_F; see the module docstring
assert INTORDER == inspect.signature(stiffness).parameters["intorder"].default == 2  # shaftfem's


def _p2_mesh(m1: MeshTet1, seed: int, jitter: float, curve: float = 0.0) -> MeshTet2:
    """MeshTet2 from a P1 mesh whose vertices are moved by up to ``jitter`` x the shortest
    edge (so no two elements are congruent); ``curve`` > 0 also moves every mid-edge node
    by up to that fraction of its own edge (curved, isoparametric elements)."""
    rng = np.random.default_rng(seed)
    h = np.linalg.norm(np.diff(m1.p[:, m1.edges], axis=1)[:, 0], axis=0).min()
    sign0 = np.sign(_det(MeshTet2.from_mesh(m1))[:, 0])
    m1 = MeshTet1(m1.p + rng.uniform(-jitter * h, jitter * h, m1.p.shape), m1.t)
    m2 = MeshTet2.from_mesh(m1)  # straight P2: vertices first, then edge midpoints by edge index
    if curve:
        nv = m1.nvertices
        le = np.linalg.norm(m1.p[:, m1.edges[1]] - m1.p[:, m1.edges[0]], axis=0)
        d = m2.doflocs.copy()
        d[:, nv:] += rng.uniform(-curve, curve, (3, m1.edges.shape[1])) * le
        m2 = MeshTet2(d, m2.t)
    det = _det(m2)
    assert np.all(det * sign0[:, None] > 0), "perturbation inverted an element"
    return m2


def _det(m2: MeshTet2) -> np.ndarray:
    """Signed Jacobian determinant (nel, nq) of the P2 map at shaftfem's quadrature points."""
    b = Basis(m2, ElementTetP2(), intorder=INTORDER)
    return m2._mapping().detDF(b.X)


def _shaftfem_mesh(m2: MeshTet2) -> FEMesh:
    """shaftfem's FEMesh of this mesh: its P2 nodes (scikit-fem's DOF locations) and elements
    (the scalar P2 basis's element DOFs: vertices, then edges 01, 12, 02, 03, 13, 23)."""
    sb = Basis(m2, ElementTetP2(), intorder=INTORDER)
    return fe_mesh(sb.doflocs.T, sb.element_dofs.T)


def _reference(m2: MeshTet2, fm: FEMesh) -> sp.csr_matrix:
    """scikit-fem's generic form, renumbered to shaftfem's DOF = 3·node + component."""
    vb = Basis(m2, ElementVector(ElementTetP2()), intorder=INTORDER)
    sb = Basis(m2, ElementTetP2(), intorder=INTORDER)
    assert np.array_equal(sb.element_dofs.T, fm.tets) and np.array_equal(sb.doflocs.T, fm.nodes)
    assert vb.N == 3 * sb.N == fm.ndofs
    perm = np.full(vb.N, -1, dtype=np.int64)  # scikit-fem DOF -> shaftfem DOF
    for i in range(10):
        for c in range(3):
            perm[vb.element_dofs[3 * i + c]] = 3 * sb.element_dofs[i] + c
    assert np.array_equal(np.sort(perm), np.arange(vb.N)), "DOF maps are not a bijection"
    K = asm(linear_elasticity(*lame_parameters(E, NU)), vb).tocsr()
    P = sp.csr_matrix((np.ones(vb.N), (perm, np.arange(vb.N))), shape=(vb.N, vb.N))
    return (P @ K @ P.T).tocsr()


def _compare(m2: MeshTet2) -> dict:
    assert np.allclose(lame(E, NU), lame_parameters(E, NU), rtol=1e-15, atol=0)
    fm = _shaftfem_mesh(m2)
    Ku = stiffness(fm, E, NU)
    Kref = _reference(m2, fm)
    K = full_from_upper(Ku)
    assert K.shape == Kref.shape == (fm.ndofs, fm.ndofs)
    kmax = abs(Kref).max()
    assert kmax > 0
    rel_max = abs(K - Kref).max() / kmax
    rel_fro = sp.linalg.norm(K - Kref) / sp.linalg.norm(Kref)
    # stiffness() returns the upper block triangle itself (what PARDISO is given): the 3x3
    # blocks of node pairs p <= q, diagonal blocks whole
    B = Kref.tobsr(blocksize=(3, 3))
    B.sort_indices()
    rows = np.repeat(np.arange(fm.N), np.diff(B.indptr))
    up = B.indices >= rows
    Bu = sp.bsr_matrix(
        (B.data[up], B.indices[up], np.concatenate([[0], np.cumsum(np.bincount(rows[up], minlength=fm.N))])),
        shape=B.shape,
    )
    assert Ku.blocksize == (3, 3)
    rel_upper = abs(Ku.tocsr() - Bu.tocsr()).max() / kmax
    return {"ndofs": fm.ndofs, "nel": m2.t.shape[1], "rel_max": rel_max, "rel_fro": rel_fro, "rel_upper": rel_upper}


def _check(r: dict) -> None:
    msg = (
        f"{r['ndofs']} DOFs: max|dK|/max|K| = {r['rel_max']:.3g}, ||dK||_F/||K||_F = "
        f"{r['rel_fro']:.3g}, upper triangle {r['rel_upper']:.3g}"
    )
    print(msg)
    assert r["rel_max"] <= RTOL, msg
    assert r["rel_fro"] <= RTOL, msg
    assert r["rel_upper"] <= RTOL, msg


def test_stiffness_equals_skfem_linear_elasticity_small():
    """40 jittered P2 tets of the unit cube (345 DOFs)."""
    m2 = _p2_mesh(MeshTet().refined(1), seed=1, jitter=0.15)
    r = _compare(m2)
    assert (r["nel"], r["ndofs"]) == (40, 345)
    _check(r)


@pytest.mark.parametrize("curve", [0.0, 0.03], ids=["straight", "curved"])
def test_stiffness_equals_skfem_linear_elasticity_graded_box(curve):
    """A graded, elongated box (shaft-like aspect), 1 152 P2 tets, 6 075 DOFs."""
    x = 0.1 * np.linspace(0, 1, 13) ** 1.3  # 100 mm long, graded along the axis
    y = z = 0.02 * np.array([-1.0, -0.25, 0.0, 0.25, 1.0])  # 40 mm square, 4:1 finer in the middle
    m1 = MeshTet1.init_tensor(x, y, z)
    m2 = _p2_mesh(m1, seed=2, jitter=0.1, curve=curve)
    r = _compare(m2)
    assert (r["nel"], r["ndofs"]) == (1152, 6075)
    _check(r)


def _box_system(seed: int, nrhs: int):
    """(FEMesh, upper stiffness, rigid-body modes, nrhs random self-equilibrated loads) of the
    curved graded box of test_stiffness_equals_skfem_linear_elasticity_graded_box."""
    x = 0.1 * np.linspace(0, 1, 13) ** 1.3
    y = z = 0.02 * np.array([-1.0, -0.25, 0.0, 0.25, 1.0])
    fm = _shaftfem_mesh(_p2_mesh(MeshTet1.init_tensor(x, y, z), seed=2, jitter=0.1, curve=0.03))
    R = rigid_modes(fm.nodes)
    F = np.random.default_rng(seed).normal(size=(fm.ndofs, nrhs))
    F -= R @ np.linalg.solve(R.T @ R, R.T @ F)  # self-equilibrated
    return fm, stiffness(fm, E, NU), R, F


@pytest.mark.skipif(not pardiso_available(), reason="MKL PARDISO not available on this machine")
def test_pardiso_on_node_blocks_solves_as_scipy_superlu():
    """shaftfem calls MKL PARDISO itself, on 3x3 node blocks (pypardiso takes CSR only): the
    graded box's displacements under three random self-equilibrated loads equal scipy's
    SuperLU on the same stiffness with the same six pins. Tolerance 1e-9 of max|u|: both are
    direct factorisations of a matrix of condition about 1e5 (box 100 x 40 mm), so their
    difference is round-off times the condition, 1e-11; a wrong block (an off-diagonal
    block transposed: measured to fail) is an O(1) error."""
    fm, Ku, R, F = _box_system(seed=3, nrhs=3)
    sol = solve_constrained(Ku, F, None, fm.nodes, solver="pardiso")
    assert "3x3 blocks" in sol.info["solver"]
    pins = np.asarray(sol.info["pins"])
    free = np.setdiff1d(np.arange(fm.ndofs), pins)
    K = full_from_upper(Ku).tocsc()
    U = np.zeros_like(F)
    U[free] = spla.splu(K[free][:, free].tocsc()).solve(F[free])
    U -= R @ np.linalg.lstsq(R.T @ R, R.T @ U, rcond=None)[0]  # the same rigid-body part removed
    assert np.abs(sol.U - U).max() <= 1e-9 * np.abs(U).max()
    Kb = blocks_of(Ku)
    assert Kb[0].shape[1:] == (3, 3) and np.all(Kb[2] >= np.repeat(np.arange(len(Kb[1]) - 1), np.diff(Kb[1])))
    assert Kb[1].dtype == Kb[2].dtype == np.int32


@pytest.mark.skipif(not pardiso_available(), reason="MKL PARDISO not available on this machine")
def test_a_factor_that_would_not_fit_goes_to_amg(monkeypatch):
    """solver "auto": PARDISO's analysis predicts its factor's memory; where that exceeds the
    allowed share of the free memory (made 1e-12 here), the solve goes to AMG-CG and gives the
    same displacements. Tolerance 1e-5 of max|u|: CG stops at a 1e-8 relative residual, and
    the box's condition (about 1e5) turns that into at most 1e-3 in the error norm; measured
    well below 1e-5."""
    import shaftfem.fe.linsolve as L

    fm, Ku, R, F = _box_system(seed=4, nrhs=2)
    direct = solve_constrained(Ku, F, None, fm.nodes)
    assert "pardiso" in direct.info["solver"] and direct.info["factor_memory_GB"] > 0
    monkeypatch.setattr(L, "PARDISO_MEMORY_SHARE", 1e-12)
    amg = solve_constrained(Ku, F, None, fm.nodes)
    assert "pyamg" in amg.info["solver"]
    assert "PARDISO's factor needs" in amg.info["fallback"] and "instead of the direct solver" in amg.info["fallback"]
    assert np.abs(amg.U - direct.U).max() <= 1e-5 * np.abs(direct.U).max()


def test_node_gradients_are_scikit_fems_isoparametric_ones():
    """shape_gradients (the stress recovery's kernel) equals scikit-fem's Basis with the ten
    nodes as quadrature points on curved, jittered P2 tets. Tolerance 1e-9 of the largest
    gradient: the same formula, J from the ten nodes and its inverse, in another order of
    operations (round-off times the Jacobians' condition, measured 1e-14)."""
    from skfem import Basis, ElementTetP2

    from shaftfem.fe.recovery import node_reference_gradients, shape_gradients

    m2 = _p2_mesh(MeshTet().refined(1), seed=5, jitter=0.15, curve=0.03)
    fm = _shaftfem_mesh(m2)
    nb = Basis(m2, ElementTetP2(), quadrature=(ElementTetP2.doflocs.T, np.full(10, 1 / 60)))
    ref = np.stack([nb.basis[i][0].grad for i in range(10)]).transpose(2, 3, 1, 0)  # (nel, q, d, a)
    ours = shape_gradients(fm.nodes[nb.element_dofs].transpose(1, 0, 2), node_reference_gradients())
    assert ours.shape == ref.shape
    assert np.abs(ours - ref).max() <= 1e-9 * np.abs(ref).max()


def test_pins_are_applied_in_place_and_restored():
    """``pinned`` zeroes the rows and columns of the pinned DOFs but keeps their diagonal - the
    DOF-level rule, K_ij = 0 where i or j is pinned and i != j, checked on the whole matrix -
    and gives every entry back bit for bit afterwards. Pins chosen to hit a diagonal block
    twice (two components of one node) and a node whose block column holds many blocks."""
    fm, Ku, _, _ = _box_system(seed=6, nrhs=1)
    before = Ku.data.copy()
    pins = np.array([0, 1, 3 * 40 + 2, 3 * (fm.N - 1), 3 * 17 + 1, 3 * 100 + 2])
    K = full_from_upper(Ku).toarray()
    with pinned(Ku, pins) as Kp:
        got = full_from_upper(Kp).toarray()
    want = K.copy()
    held = np.zeros(fm.ndofs, dtype=bool)
    held[pins] = True
    want[held, :] = 0.0
    want[:, held] = 0.0
    want[pins, pins] = K[pins, pins]
    assert np.array_equal(got, want)
    assert np.array_equal(Ku.data, before)


@pytest.mark.skipif(not pardiso_available(), reason="MKL PARDISO not available on this machine")
def test_an_analysis_started_on_the_pattern_solves_as_a_fresh_one(monkeypatch):
    """build_system starts PARDISO's ordering and symbolic analysis on the stiffness's block pattern
    (``on_pattern``) before the values are computed; factoring after it gives the displacements of a
    fresh PARDISO run to 1e-12 of max|u| (the same pattern, so the same ordering: only the threads'
    order of additions differs). Where the analysis predicts too much memory the solve goes to
    AMG-CG (tolerance as in the AMG test), and an analysis of other arrays is not used."""
    import shaftfem.fe.linsolve as L

    fm, _, _, F = _box_system(seed=7, nrhs=2)
    started = []
    Ku = stiffness(fm, E, NU, on_pattern=lambda *b: started.append(L.start_analysis(*b)))
    assert len(started) == 1 and started[0].matches(Ku)
    a = solve_constrained(Ku, F, None, fm.nodes, analysis=started[0])
    b = solve_constrained(Ku, F, None, fm.nodes)
    assert "pardiso" in a.info["solver"] and a.info["analysis_s"] > 0
    assert np.abs(a.U - b.U).max() <= 1e-12 * np.abs(b.U).max()
    monkeypatch.setattr(L, "PARDISO_MEMORY_SHARE", 1e-12)
    started.clear()
    Ku = stiffness(fm, E, NU, on_pattern=lambda *b: started.append(L.start_analysis(*b)))
    c = solve_constrained(Ku, F, None, fm.nodes, analysis=started[0])
    assert "pyamg" in c.info["solver"]
    assert np.abs(c.U - b.U).max() <= 1e-5 * np.abs(b.U).max()
    other = stiffness(fm, E, NU)
    assert not started[0].matches(other)


def _stress_states(rng, n=20000):
    """Random Voigt tensors (Pa) and the states where the largest principal stress is repeated
    or the tensor degenerate: uniaxial compression (σ1 = σ2 = 0), equibiaxial tension, pure
    shear, hydrostatic, zero, rotated copies of them."""
    s = rng.normal(size=(n, 6)) * 100e6
    special = np.array(
        [
            [-100e6, 0, 0, 0, 0, 0],
            [0, 100e6, 100e6, 0, 0, 0],
            [0, 0, 0, 50e6, 0, 0],
            [80e6, 80e6, 80e6, 0, 0, 0],
            [0, 0, 0, 0, 0, 0],
            [100e6, 100e6, -50e6, 0, 0, 0],
        ]
    )
    rot = []
    for t in special:
        A = np.array([[t[0], t[3], t[5]], [t[3], t[1], t[4]], [t[5], t[4], t[2]]])
        Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        B = Q @ A @ Q.T
        rot.append([B[0, 0], B[1, 1], B[2, 2], B[0, 1], B[1, 2], B[0, 2]])
    return s, np.vstack([special, rot])


def test_max_principal_is_the_largest_eigenvalue():
    """field.max_principal (closed form) against numpy's eigvalsh: to round-off (1e-13 of the
    tensor's size) where σ1 is a single root; within 1e-8 where it is a double root (the
    trigonometric solution's acos near ±1 turns round-off ε into √ε), which is what
    largest_principal's 1e-6 window allows for."""
    from shaftfem.fe.field import max_principal, principal

    s, special = _stress_states(np.random.default_rng(7))
    size = np.abs(s).max(1)
    assert np.all(np.abs(max_principal(s) - principal(s)[:, 0]) <= 1e-13 * size)
    err = np.abs(max_principal(special) - principal(special)[:, 0])
    assert np.all(err <= 1e-8 * np.maximum(np.abs(special).max(1), 1.0))


def test_largest_principal_is_argmax_of_eigvalsh():
    """field.largest_principal gives exactly (index, value) of np.argmax over eigvalsh's σ1 (the
    first index on ties), on random tensors, on repeated-root states, and on arrays whose
    maximum is shared by several tensors (twin keyseats) or sits at a repeated root."""
    from shaftfem.fe.field import largest_principal, principal

    rng = np.random.default_rng(11)
    s, special = _stress_states(rng, 5000)
    for arr in (
        s,
        special,
        np.vstack([s[:100], s[:100]]),
        np.vstack([special, -np.abs(s[:50])]),
        s[:300].reshape(10, 30, 6),
    ):
        ref = principal(arr)[..., 0].ravel()
        k = int(np.argmax(ref))
        assert largest_principal(arr) == (k, float(ref[k]))


def test_inverse_3x3_is_lapacks_inverse_and_determinant():
    """assembly.inverse_3x3 (cofactors) against numpy's LAPACK inv and det on the Jacobians of
    curved, jittered P2 tets at their ten nodes and on random matrices of condition up to 1e4:
    within 1e-15 x condition x 20 of the largest entry (both are backward stable; the factor 20
    covers the cofactors' few operations, measured 2.5e-15 on the tets). A singular matrix
    raises LinAlgError, as numpy's does."""
    from shaftfem.fe.assembly import inverse_3x3, node_reference_gradients

    m2 = _p2_mesh(MeshTet().refined(1), seed=5, jitter=0.15, curve=0.03)
    fm = _shaftfem_mesh(m2)
    Xe = fm.nodes[fm.tets]  # (nel, 10, 3)
    J_tets = np.matmul(Xe.transpose(0, 2, 1)[:, None], node_reference_gradients()[None])
    rng = np.random.default_rng(3)
    Q1, _ = np.linalg.qr(rng.standard_normal((2000, 3, 3)))
    Q2, _ = np.linalg.qr(rng.standard_normal((2000, 3, 3)))
    sv = 10.0 ** rng.uniform(-2, 2, (2000, 3))
    J_rand = (Q1 * sv[:, None, :]) @ Q2  # condition <= 1e4
    for J in (J_tets, J_rand):
        inv, det = inverse_3x3(J)
        cond = np.linalg.cond(J).max()
        assert np.abs(inv - np.linalg.inv(J)).max() <= 20e-15 * cond * np.abs(np.linalg.inv(J)).max()
        assert np.abs(det - np.linalg.det(J)).max() <= 20e-15 * cond * np.abs(np.linalg.det(J)).max()
    with pytest.raises(np.linalg.LinAlgError):
        inverse_3x3(np.array([[[1.0, 2, 3], [2, 4, 6], [0, 0, 1]]]))


@pytest.mark.parametrize("solver", ["pardiso", "amg"])
@pytest.mark.parametrize("supported", [False, True])
def test_loads_overwritten_as_the_right_hand_sides_solve_the_same(solver, supported):
    """``overwrite_F`` (what ``fe.run`` asks for, to hold one copy of the loads less at the
    factor's peak of memory) gives the very displacements and support forces of a solve that
    keeps F: the same right-hand sides built in F's memory instead of a new array, so equal
    bit for bit. A column-major float64 F is then used in place (its values change: no copy
    was made); any other F is copied and left as it was. With supports (C, here the six
    rigid-body functionals: m = 6, no redundant reaction sets) and without."""
    if solver == "pardiso" and not pardiso_available():
        pytest.skip("MKL PARDISO not available on this machine")
    fm, Ku, R, F = _box_system(seed=8, nrhs=3)
    C = R.T.copy() if supported else None
    keep = solve_constrained(Ku, F, C, fm.nodes, solver=solver)
    F_col = np.asfortranarray(F)
    used = solve_constrained(Ku, F_col, C, fm.nodes, solver=solver, overwrite_F=True)
    assert np.array_equal(used.U, keep.U) and np.array_equal(used.rho, keep.rho)
    assert not np.array_equal(F_col, F)
    F_row = np.ascontiguousarray(F)
    copied = solve_constrained(Ku, F_row, C, fm.nodes, solver=solver, overwrite_F=True)
    assert np.array_equal(copied.U, keep.U) and np.array_equal(F_row, F)


def test_distinct_nodes_is_numpys_unique():
    """mesh.distinct_nodes (a mask over the index range) returns np.unique's sorted distinct
    values, dtype included, on index arrays of several shapes and densities, and on none."""
    from shaftfem.fe.mesh import distinct_nodes

    rng = np.random.default_rng(11)
    for shape, top in (((980, 10), 1800), ((5, 6), 10**6), ((1,), 1), ((400,), 3)):
        idx = rng.integers(0, top, size=shape)
        got = distinct_nodes(idx)
        assert np.array_equal(got, np.unique(idx)) and got.dtype == np.unique(idx).dtype
    assert distinct_nodes(np.zeros((0, 6), dtype=np.int64)).size == 0


def test_principal_closed_form_is_eigvalsh():
    """field.principal_closed_form (the VTU's principal stresses) against numpy's eigvalsh on the
    states of the max_principal test: all three, descending, to 1e-13 of the tensor's size at
    single roots, within 1e-8 at the double and triple roots (the acos near ±1 turns ε into √ε;
    the VTU stores float32, 6e-8 relative). A swapped σ2/σ3 or a wrong 2π/3 branch is O(1)."""
    from shaftfem.fe.field import principal, principal_closed_form

    s, special = _stress_states(np.random.default_rng(13))
    size = np.abs(s).max(1, keepdims=True)
    assert np.all(np.abs(principal_closed_form(s) - principal(s)) <= 1e-13 * size)
    err = np.abs(principal_closed_form(special) - principal(special))
    assert np.all(err <= 1e-8 * np.maximum(np.abs(special).max(1, keepdims=True), 1.0))
    assert principal_closed_form(s.reshape(-1, 2, 6)).shape == principal(s.reshape(-1, 2, 6)).shape


@pytest.mark.skipif(not pardiso_available(), reason="MKL PARDISO not available on this machine")
def test_single_precision_factor_refined_gives_the_double_factors_solution():
    """solver "pardiso-single" (issue 25): PARDISO factors in float32 (iparm 28) and the solution is
    refined with float64 residuals on the blocks' double values until each load's relative residual
    is 1e-10. Tolerance 1e-6 of max|u|: the error is at most the condition (about 1e5, the box)
    times that residual, 1e-5, and the double factor's own is 1e-11; measured 3.6e-13. The
    refinement's residual K = U + Uᵀ − D (diagonal blocks once) taken as U + Uᵀ − diag diverged
    (measured): a wrong residual fails here. PARDISO's memory for the factor halves."""
    fm, Ku, R, F = _box_system(seed=3, nrhs=3)
    double = solve_constrained(Ku, F, None, fm.nodes, solver="pardiso")
    single = solve_constrained(Ku, F, None, fm.nodes, solver="pardiso-single")
    assert "single precision" in single.info["solver"] and single.info["refinement_steps"][0] >= 1
    assert np.abs(single.U - double.U).max() <= 1e-6 * np.abs(double.U).max()
    assert single.info["factor_memory_GB"] < double.info["factor_memory_GB"]
