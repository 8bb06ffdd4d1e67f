"""Assembly: the P2 mesh, vectorised element stiffness, seat traction patterns.

scikit-fem supplies the element (ElementTetP2's shape functions) and the quadrature rules; the
mesh keeps gmsh's node numbering, and faces are found by one sort of vertex-triple keys. A
MeshTet2 and its Basis (edges and facets sorted twice, basis values kept for every element)
had cost 2.2 s and 128 MB on the CVT axle's 98k tets, the FEMesh here 0.07 s. The stiffness
kernel computes all shape-function gradient products from one batched matmul in node-pair
blocks and returns them as 3x3 blocks, PARDISO's input: the same matrix as scikit-fem's
generic ``linear_elasticity`` form (tests/test_fe_assembly.py), about 20x faster. Seat
patterns: see :mod:`shaftfem.fe.system`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp

import shaftfem.fe.mesh as M
from shaftfem.fe.threads import run_all

# --------------------------------------------------------------------------- the FE mesh

# scikit-fem's reference tet (its ElementTetP2 = VTK tetra10): faces by their vertices, and the
# P2 node of each edge 01, 12, 02, 03, 13, 23
TET_FACES = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
_EDGE_NODE = {(0, 1): 4, (1, 2): 5, (0, 2): 6, (0, 3): 7, (1, 3): 8, (2, 3): 9}
# the six P2 nodes of each face: its vertices, then its edges' nodes
FACE_NODES = np.array(
    [[*f, _EDGE_NODE[f[0], f[1]], _EDGE_NODE[f[1], f[2]], _EDGE_NODE[f[0], f[2]]] for f in TET_FACES.tolist()]
)


class Faces(NamedTuple):
    """Boundary faces, each as (tet, local face k of :data:`TET_FACES`)."""

    tet: np.ndarray
    local: np.ndarray


@dataclass
class FEMesh:
    """The FE stage's P2 mesh (SI).

    nodes (N, 3) m; tets (nel, 10) node indices in scikit-fem's ElementTetP2 order (= VTK
    tetra10's: vertices, then the nodes of edges 01, 12, 02, 03, 13, 23); groups: physical
    surface name -> its :class:`Faces`; boundary: every boundary face; source: the
    :class:`mesh.ShaftMesh` it came from (None when built otherwise). DOF = 3·node + component.
    """

    nodes: np.ndarray
    tets: np.ndarray
    groups: dict
    boundary: Faces
    source: M.ShaftMesh | None = None

    @property
    def N(self) -> int:
        return len(self.nodes)

    @property
    def ndofs(self) -> int:
        return 3 * len(self.nodes)

    def face_nodes(self, faces: Faces) -> np.ndarray:
        """(nf, 6) node indices of ``faces`` (vertices, then mid-edge nodes)."""
        return self.tets[faces.tet[:, None], FACE_NODES[faces.local]]

    def nodes_of(self, faces: Faces) -> np.ndarray:
        """The sorted nodes on ``faces``."""
        return M.distinct_nodes(self.face_nodes(faces))


def face_keys(tri: np.ndarray, n: int) -> np.ndarray:
    """One int64 key per vertex triple (rows of ``tri``), whatever the vertices' order."""
    f = np.sort(tri, axis=1).astype(np.int64)
    return (f[:, 0] * n + f[:, 1]) * n + f[:, 2]


def fe_mesh(nodes: np.ndarray, tets: np.ndarray, groups: dict | None = None, source=None) -> FEMesh:
    """The FEMesh of P2 ``nodes`` (N, 3) and ``tets`` (nel, 10, scikit-fem node order), with
    ``groups``: name -> (nf, 3 or 6) node indices of triangles that are faces of the tets.

    Faces are matched by one sort of the tets' vertex-triple keys; a face met once is on the
    boundary. Raises RuntimeError for a group triangle that is no boundary face.
    """
    n = len(nodes)
    keys = face_keys(tets[:, TET_FACES].reshape(-1, 3), n)  # tet-major: 4·e + k
    order = np.argsort(keys, kind="stable")
    sk = keys[order]
    once = np.ones(len(sk), dtype=bool)
    same = sk[1:] == sk[:-1]
    once[1:] &= ~same
    once[:-1] &= ~same
    b = order[once]
    boundary = Faces(b // 4, b % 4)
    bkeys = sk[once]
    out = {}
    for name, tri in (groups or {}).items():
        if not len(tri):
            out[name] = Faces(np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64))
            continue
        key = face_keys(np.asarray(tri)[:, :3], n)
        pos = np.clip(np.searchsorted(bkeys, key), 0, len(bkeys) - 1)
        if not np.all(bkeys[pos] == key):
            raise RuntimeError(f"group {name!r}: triangles that are not boundary faces of the mesh")
        out[name] = Faces(boundary.tet[pos], boundary.local[pos])
    return FEMesh(
        nodes=np.ascontiguousarray(nodes, dtype=np.float64),
        tets=np.asarray(tets, dtype=np.int64),
        groups=out,
        boundary=boundary,
        source=source,
    )


def from_shaft_mesh(sm: M.ShaftMesh) -> FEMesh:
    """The FEMesh of gmsh's mesh (its node numbering kept)."""
    return fe_mesh(sm.nodes, sm.tets, sm.groups, source=sm)


# --------------------------------------------------------------------------- P2 kinematics


def reference_gradients(points: np.ndarray) -> np.ndarray:
    """dN[q, a, j]: derivative of P2 shape function a along reference axis j at the reference
    ``points`` (3, nq) (scikit-fem's ElementTetP2)."""
    from skfem import ElementTetP2

    el = ElementTetP2()
    return np.stack([el.lbasis(points, a)[1] for a in range(10)]).transpose(2, 0, 1)


def node_reference_gradients() -> np.ndarray:
    """dN[q, a, j] of :func:`reference_gradients` at the ten node points q (scikit-fem's
    ElementTetP2, its node order = VTK tetra10's)."""
    from skfem import ElementTetP2

    return reference_gradients(ElementTetP2().doflocs.T)


def quadrature(intorder: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """scikit-fem's rule on the reference tet: points (3, nq), weights (nq,)."""
    from skfem.quadrature import get_quadrature
    from skfem.refdom import RefTet

    return get_quadrature(RefTet, intorder)


def inverse_3x3(J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(J⁻¹, det J) of a stack of 3x3 matrices J (..., 3, 3), by cofactors: J⁻¹ = adj(J)/det J,
    det J expanded along the first row.

    numpy's ``linalg.inv`` and ``det`` call LAPACK once per matrix, whose setup dominates at 3x3:
    4-11x slower on the stacks of element Jacobians here (benchmarks/HISTORY.md). Agrees with them
    to a few ulps times the condition number (tests/test_fe_assembly.py); raises LinAlgError, as
    they do, if a matrix is singular.

    >>> Ji, d = inverse_3x3(np.array([[2.0, 0, 0], [0, 4, 0], [1, 0, 1]]))
    >>> Ji.tolist(), float(d)
    ([[0.5, 0.0, 0.0], [0.0, 0.25, 0.0], [-0.5, 0.0, 1.0]], 8.0)
    """
    a, b, c = J[..., 0, 0], J[..., 0, 1], J[..., 0, 2]
    d, e, f = J[..., 1, 0], J[..., 1, 1], J[..., 1, 2]
    g, h, i = J[..., 2, 0], J[..., 2, 1], J[..., 2, 2]
    inv = np.empty(J.shape)
    inv[..., 0, 0] = e * i - f * h
    inv[..., 1, 0] = f * g - d * i
    inv[..., 2, 0] = d * h - e * g
    det = a * inv[..., 0, 0] + b * inv[..., 1, 0] + c * inv[..., 2, 0]
    inv[..., 0, 1] = c * h - b * i
    inv[..., 1, 1] = a * i - c * g
    inv[..., 2, 1] = b * g - a * h
    inv[..., 0, 2] = b * f - c * e
    inv[..., 1, 2] = c * d - a * f
    inv[..., 2, 2] = a * e - b * d
    if not np.all(det):
        raise np.linalg.LinAlgError("singular 3x3 matrix (a degenerate element?)")
    inv /= det[..., None, None]
    return inv, det


def shape_gradients(Xe: np.ndarray, dNq: np.ndarray, det: bool = False):
    """(ne, q, d, a): ∂N_a/∂x_d at the reference points q of isoparametric P2 tets with nodes Xe
    (ne, 10, 3), dNq = :func:`reference_gradients` (q, a, j): J = Σ_a x_a ⊗ ∇_ξ N_a at each
    point, ∇_x N_a = J^-T ∇_ξ N_a; scikit-fem's isoparametric mapping (tests/test_fe_assembly.py
    compares them), without its Newton inversion and bookkeeping. With ``det`` also (ne, q)
    det J."""
    J = np.matmul(Xe.transpose(0, 2, 1)[:, None], dNq[None])  # (ne, q, i, j) = ∂x_i/∂ξ_j
    Jinv, detJ = inverse_3x3(J)
    G = np.matmul(dNq[None], Jinv).transpose(0, 1, 3, 2)
    return (G, detJ) if det else G


# --------------------------------------------------------------------------- stiffness


def lame(E: float, nu: float) -> tuple[float, float]:
    return E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))


# scikit-fem's order for P2 elasticity: exact on straight tets (FE-NOTES)
INTORDER = 2


def stiffness(
    fm: FEMesh, E: float, nu: float, chunk: int = 500, intorder: int = INTORDER, on_pattern=None
) -> sp.bsr_matrix:
    """The P2 elasticity stiffness (N/m) as its upper block triangle: 3x3 node blocks (DOF =
    3·node + component) K_pq for p <= q, diagonal blocks full; what PARDISO is given
    (:func:`full_from_upper` makes the whole matrix).

    Each element's nodes are sorted first, so its node pairs p <= q are upper blocks of
    the global matrix. One batched matmul per chunk gives every gradient product
    A[(p,a),(q,b)] = Σ_w ∂_a φ_p ∂_b φ_q |J| w at scikit-fem's quadrature of ``intorder``,
    and isotropic elasticity is the 3x3 block
    K_pq[a,b] = λ·A[(p,a),(q,b)] + μ·A[(p,b),(q,a)] + μ·δ_ab·Σ_c A[(p,c),(q,c)].
    Blocks (55 per element) are summed by one stable sort of their node-pair keys and one
    sparse 0/1 product over all nine components (each block's terms in element order): 9x
    fewer keys than DOF-level COO, whose conversion dominated.

    ``on_pattern(data, indptr, indices)``, if given, is called with the block arrays as soon as
    the pattern is known and before ``data`` (nb, 3, 3) is filled in place: a solver's symbolic
    analysis can run meanwhile (:class:`linsolve.Analysis`).
    """
    lam, mu = lame(E, nu)
    dofs = fm.tets.T  # (10, nel)
    nel, N = dofs.shape[1], fm.N
    order = np.argsort(dofs, axis=0)
    sdofs = np.take_along_axis(dofs, order, axis=0)
    P_, Q_ = np.triu_indices(10)
    a_, b_ = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    a_, b_ = a_.ravel(), b_.ravel()
    # flat indices into A (30x30) and tr (10x10) for each (pair, a, b)
    idx1 = ((3 * P_[:, None] + a_) * 30 + 3 * Q_[:, None] + b_).ravel()
    idx2 = ((3 * P_[:, None] + b_) * 30 + 3 * Q_[:, None] + a_).ravel()
    idx3 = np.repeat(P_ * 10 + Q_, 9)
    same = np.tile((a_ == b_).astype(float), len(P_))
    Xq, Wq = quadrature(intorder)
    dNq = reference_gradients(Xq)
    # the pattern first: node-pair keys (element-major); one stable sort finds each block's
    # terms, in element order, so each block sums them in that order (as a bincount would)
    keys = sdofs[P_].T.ravel().astype(np.int64) * N + sdofs[Q_].T.ravel()
    perm = np.argsort(keys, kind="stable")
    keys = keys[perm]
    starts = np.flatnonzero(np.concatenate([[True], keys[1:] != keys[:-1]]))
    uniq, keys = keys[starts], None
    # block sums = a 0/1 matrix (block x term) times the terms: one pass over all nine components
    gather = sp.csr_matrix(
        (np.ones(len(perm)), perm.astype(np.int32), np.append(starts, len(perm)).astype(np.int32)),
        shape=(len(uniq), len(perm)),
    )
    perm = starts = None
    I, J = uniq // N, uniq % N
    indptr = np.concatenate([[0], np.cumsum(np.bincount(I, minlength=N))]).astype(np.int32)
    indices = J.astype(np.int32)
    data9 = np.empty((len(uniq), 9))
    data = data9.reshape(-1, 3, 3)  # a view: filled below, in place
    if on_pattern is not None:
        on_pattern(data, indptr, indices)
    vals = np.empty((nel, len(P_) * 9))

    def run(s0):
        e = slice(s0, min(s0 + chunk, nel))
        loc = order[:, e].T  # local node of each sorted slot
        g, det = shape_gradients(fm.nodes[dofs[:, e].T], dNq, det=True)  # (ne, q, d, a)
        g = np.take_along_axis(g, loc[:, None, None, :], axis=3)  # functions in sorted order
        ne = g.shape[0]
        g = g.transpose(0, 1, 3, 2).reshape(ne, -1, 30)  # (ne, nq, (function, derivative))
        dx = np.abs(det) * Wq
        A = np.matmul(g.transpose(0, 2, 1) * dx[:, None, :], g)  # (ne, 30, 30)
        tr = np.einsum("eicjc->eij", A.reshape(ne, 10, 3, 10, 3)).reshape(ne, 100)
        A = A.reshape(ne, 900)
        vals[e] = lam * A[:, idx1] + mu * A[:, idx2] + mu * same * tr[:, idx3]

    # chunks write disjoint rows, and numpy's batched matmul releases the GIL: every core
    run_all(run, range(0, nel, chunk))
    data9[:] = gather @ vals.reshape(-1, 9)
    vals = gather = None
    diag = np.nonzero(I == J)[0]
    D = data[diag]  # exactly symmetric: the upper triangle mirrored (its round-off is not)
    data[diag] = np.triu(D) + np.transpose(np.triu(D, 1), (0, 2, 1))
    K = sp.bsr_matrix((data, indices, indptr), shape=(3 * N, 3 * N))
    if not all(np.shares_memory(a, b) for a, b in ((K.data, data), (K.indices, indices), (K.indptr, indptr))):
        raise RuntimeError("scipy copied the stiffness blocks: an analysis of them would be stale")
    return K


def full_from_upper(Ku: sp.bsr_matrix) -> sp.csr_matrix:
    """The whole symmetric matrix (CSR) of an upper block triangle (:func:`stiffness`)."""
    U = Ku.tocsr()
    rows = np.repeat(np.arange(Ku.shape[0] // 3), np.diff(Ku.indptr))
    off = Ku.data.copy()
    off[rows == Ku.indices] = 0.0  # the diagonal blocks once
    L = sp.bsr_matrix((off, Ku.indices, Ku.indptr), shape=Ku.shape).T
    return (U + L).tocsr()


# --------------------------------------------------------------------------- seat patterns


@dataclass
class FacetQuad:
    """Quadrature over a set of boundary facets: points x (3, nf, nq) m, weights dx (nf, nq),
    shape-function values phi (10, nf, nq) and scalar DOFs (10, nf)."""

    x: np.ndarray
    dx: np.ndarray
    phi: np.ndarray
    dofs: np.ndarray
    normals: np.ndarray

    @property
    def area(self) -> float:
        return float(self.dx.sum())


def facet_quad(fm: FEMesh, faces: Faces, intorder: int = 4) -> FacetQuad:
    """Quadrature over boundary ``faces`` (:attr:`FEMesh.groups`), mapped from each face's
    reference tet face.

    scikit-fem's FacetBasis finds the points by inverting the curved element map with
    Newton, which fails on strongly curved boundary tets; going from the reference face
    needs no inversion. Normals point out of the solid.
    """
    from skfem import ElementTetP2
    from skfem.quadrature import get_quadrature
    from skfem.refdom import RefTet, RefTri

    el = ElementTetP2()
    elem, local = faces
    Xt, Wt = get_quadrature(RefTri, intorder)
    nq = Xt.shape[1]
    V = RefTet.p.T  # (4, 3) reference vertices
    nf = len(elem)
    x = np.zeros((3, nf, nq))
    dx = np.zeros((nf, nq))
    nrm = np.zeros((3, nf, nq))
    phi = np.zeros((10, nf, nq))
    dofs = fm.tets[elem].T  # (10, nf)
    P = fm.nodes.T[:, dofs]  # (3, 10, nf)
    for k, (a, b, c) in enumerate(RefTet.facets):
        sel = np.nonzero(local == k)[0]
        if not len(sel):
            continue
        ea, eb = V[b] - V[a], V[c] - V[a]
        xi = V[a][:, None] + ea[:, None] * Xt[0] + eb[:, None] * Xt[1]  # (3, nq)
        ph = np.array([el.lbasis(xi, i)[0] for i in range(10)])  # (10, nq)
        dph = np.array([el.lbasis(xi, i)[1] for i in range(10)])  # (10, 3, nq)
        Pk = P[:, :, sel]  # (3, 10, ns)
        x[:, sel] = np.einsum("cis,iq->csq", Pk, ph)
        tu = np.einsum("cis,idq,d->csq", Pk, dph, ea)
        tv = np.einsum("cis,idq,d->csq", Pk, dph, eb)
        n = np.cross(tu, tv, axis=0)
        J = np.linalg.norm(n, axis=0)
        # outward: away from the element's centroid
        cen = P[:, :4, sel].mean(axis=1)[:, :, None]
        sgn = np.sign(np.einsum("csq,csq->sq", n, x[:, sel] - cen))
        nrm[:, sel] = n / J * sgn
        dx[sel] = J * Wt
        phi[:, sel] = ph[:, None, :]
    return FacetQuad(x=x, dx=dx, phi=phi, dofs=dofs, normals=nrm)


def load_vector(fm: FEMesh, q: FacetQuad, t: np.ndarray) -> np.ndarray:
    """Consistent nodal forces (ndofs,) of a traction field t (3, nf, nq) N/m²."""
    f = np.zeros(fm.ndofs)
    for c in range(3):
        vals = np.einsum("ifq,fq->if", q.phi, t[c] * q.dx)
        f += np.bincount((3 * q.dofs + c).ravel(), vals.ravel(), minlength=fm.ndofs)
    return f


def resultant(q: FacetQuad, t: np.ndarray, x_ref: float) -> np.ndarray:
    """(Fx, Fy, Fz, Mx, My, Mz) of a traction field about the point (x_ref, 0, 0)."""
    F = np.einsum("cfq,fq->c", t, q.dx)
    arm = q.x.copy()
    arm[0] -= x_ref
    Mo = np.einsum("cfq,fq->c", np.cross(arm, t, axis=0), q.dx)
    return np.concatenate([F, Mo])


def solve_pattern(q: FacetQuad, fields: list[np.ndarray], target: np.ndarray, x_ref: float) -> np.ndarray:
    """Combination of basis traction fields with exactly the target resultant."""
    Gm = np.column_stack([resultant(q, f, x_ref) for f in fields])
    coef, *_ = np.linalg.lstsq(Gm, target, rcond=None)
    t = sum(c * f for c, f in zip(coef, fields))
    err = np.abs(resultant(q, t, x_ref) - target).max()
    if err > 1e-9 * max(1.0, np.abs(target).max()):
        raise RuntimeError(f"load pattern misses its resultant by {err:.3g}")
    return t


def seat_basis(q: FacetQuad, x_ref: float) -> dict[str, list[np.ndarray]]:
    """Basis traction fields (3, nf, nq) on a seat: "radial" (a cosine pressure in y and in z and
    its linear variation along x: forces Fy, Fz and moments My, Mz, no torque), "axial" (Fx and
    its moments) and "tangential" (the torque, with forces and moments that can cancel)."""
    x, y, z = q.x
    s = x - x_ref
    r = np.hypot(y, z)
    ny, nz = y / r, z / r
    zero = np.zeros_like(x)

    def vec(a, b, c):
        return np.stack([a, b, c])

    radial = []
    for e in ((1.0, 0.0), (0.0, 1.0)):
        proj = ny * e[0] + nz * e[1]
        radial += [vec(zero, ny * proj, nz * proj), vec(zero, s * ny * proj, s * nz * proj)]
    axial = [vec(np.ones_like(x), zero, zero), vec(y, zero, zero), vec(z, zero, zero)]
    one = np.ones_like(x)
    tang = [vec(zero, -z, y), vec(zero, one, zero), vec(zero, zero, one), vec(zero, s, zero), vec(zero, zero, s)]
    return {"radial": radial, "axial": axial, "tangential": tang}


def seat_patterns(q: FacetQuad, x_ref: float) -> dict[str, np.ndarray]:
    """Traction fields (3, nf, nq) of a unit Fx, Fy, Fz (N) and T (N·m) at x_ref on a seat."""
    b = seat_basis(q, x_ref)
    unit = np.eye(6)
    return {
        "Fx": solve_pattern(q, b["axial"], unit[0], x_ref),
        "Fy": solve_pattern(q, b["radial"], unit[1], x_ref),
        "Fz": solve_pattern(q, b["radial"], unit[2], x_ref),
        "T": solve_pattern(q, b["tangential"], unit[3], x_ref),
    }


def rigid_modes(nodes: np.ndarray) -> np.ndarray:
    """(3N, 6) rigid-body modes: translations x, y, z and rotations about x, y, z (about the centroid)."""
    p = nodes - nodes.mean(axis=0)
    N = len(p)
    R = np.zeros((N, 3, 6))
    R[:, 0, 0] = R[:, 1, 1] = R[:, 2, 2] = 1.0
    x, y, z = p.T
    R[:, 1, 3], R[:, 2, 3] = -z, y
    R[:, 0, 4], R[:, 2, 4] = z, -x
    R[:, 0, 5], R[:, 1, 5] = -y, x
    return R.reshape(3 * N, 6)
