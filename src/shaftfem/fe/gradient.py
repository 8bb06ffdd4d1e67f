"""Stress gradients at surface nodes, along the inward normal, from the P2 nodal fields.

The relative stress gradient of the FKM guideline (G = -(1/σ)·dσ/ds along the inward normal
s at the surface) needs the derivative of the nodal stress field normal to the surface. At a
surface node it is taken from the quadratic interpolant of the recovered nodal stresses in
every tetrahedron sharing the node, with the isoparametric (curved) geometry of each: the
shape functions' reference gradients come from scikit-fem's ElementTetP2, the Jacobian from
the ten nodes' coordinates, and the results of the elements sharing the node are averaged.
The outward normal at the node is exact for the curved element: the reference normal of each
boundary face through the node mapped by J^-T, averaged over those faces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from shaftfem.fe.assembly import face_keys, inverse_3x3, node_reference_gradients
from shaftfem.fe.field import COMPONENTS, FEField, combine
from shaftfem.model import Case

# reference outward normals of the faces opposite vertex 0..3 of the unit tetrahedron
_REF_NORMAL = np.array([[1.0, 1.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
_EDGES = ((0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3))  # local nodes 4..9 (VTK tetra10)
# on_face[f, k]: local node k lies on the face opposite vertex f
_ON_FACE = np.array([[k != f for k in range(4)] + [f not in e for e in _EDGES] for f in range(4)])


@dataclass
class NormalGradient:
    """dσ/ds along the inward normal at surface ``nodes`` (indices into the FE nodes).

    normal: (n, 3) outward unit normals. unit[(load name, component)]: (n, 6) Pa/m per unit load,
    Voigt order as the stresses. :meth:`of` combines a case like ``FEField.stress``.
    """

    nodes: np.ndarray
    normal: np.ndarray
    unit: dict

    def of(self, case: Case, rotate: float = 0.0, parts: tuple[str, ...] = COMPONENTS, rows=None) -> np.ndarray:
        """(n, 6) inward-normal derivative of a case's stress, Pa/m (at ``rows`` of :attr:`nodes` only,
        if given)."""
        return combine(self.unit, case, rotate, parts, rows=rows)


def _patch(cells: np.ndarray, targets: np.ndarray):
    """(cell, local node) pairs whose node is a target, and each target's faces on the boundary."""
    is_t = np.zeros(cells.max() + 1, bool)
    is_t[targets] = True
    patch = np.nonzero(is_t[cells].any(1))[0]
    pc = cells[patch]
    # a face holding a target node has both its cells in the patch: counting there is exact
    faces = np.sort(np.stack([np.delete(pc[:, :4], f, axis=1) for f in range(4)], 1), axis=2)
    f3 = faces.reshape(-1, 3).astype(np.int64)
    _, inv, cnt = np.unique(face_keys(f3, cells.max() + 1), return_inverse=True, return_counts=True)
    boundary = (cnt[inv] == 1).reshape(-1, 4)  # [cell in patch, face]
    ci, k = np.nonzero(is_t[pc])
    return patch[ci], k, boundary[ci]


def normal_gradient(field: FEField, nodes) -> NormalGradient:
    """Inward-normal derivatives of every unit stress field at the surface ``nodes``.

    Parameters
    ----------
    field : FEField
        The FE stage's fields (needs ``cells``).
    nodes : array of int
        Surface node indices.

    Returns
    -------
    NormalGradient

    Raises
    ------
    ValueError
        A node that lies on no boundary face.

    Examples
    --------
    See tests/test_fe_gradient.py: on a tube in torsion τ ∝ r, so G = 1/R at the outer
    surface and -1/R at the bore.
    """
    nodes = np.unique(np.asarray(nodes, dtype=int))
    X = np.asarray(field.nodes, float)
    cells = np.asarray(field.cells)
    cell, k, bnd = _patch(cells, nodes)
    row = np.searchsorted(nodes, cells[cell, k])
    # averaging over the (element, node) pairs of each node: a sparse sum
    avg = sp.csr_matrix((np.ones(row.size), (row, np.arange(row.size))), shape=(nodes.size, row.size))
    avg = sp.diags(1.0 / np.asarray(avg.sum(1)).ravel()) @ avg
    dNk = node_reference_gradients()[k]  # (p, a, j)
    Jinv = inverse_3x3(np.matmul(X[cells[cell]].transpose(0, 2, 1), dNk))[0]  # J_ij = ∂x_i/∂ξ_j
    on = (bnd & _ON_FACE[:, k].T).astype(float)  # boundary faces through the node
    n = np.einsum("pj,pji->pi", on @ _REF_NORMAL, Jinv)  # Σ J^-T n_ref
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    nsum = avg @ n
    norm = np.linalg.norm(nsum, axis=1)
    if np.any(norm == 0):
        bad = nodes[norm == 0][:5]
        raise ValueError(f"nodes {bad.tolist()} lie on no boundary face: not surface nodes")
    normal = nsum / norm[:, None]
    # derivative of each shape function along the node's inward normal, then of every field
    dn = -np.matmul(dNk, np.matmul(Jinv, normal[row][:, :, None]))[:, :, 0]
    # one sparse operator (node, field node): the pairs' normal derivatives, averaged per node;
    # each unit field is then one sparse product (no gathered (pair, 10, fields) block)
    D = sp.csr_matrix(
        (dn.ravel(), (np.repeat(np.arange(row.size), 10), cells[cell].ravel())), shape=(row.size, X.shape[0])
    )
    avgD = (avg @ D).tocsr()
    unit = {key: avgD @ u for key, u in field.unit_stress.items()}
    return NormalGradient(nodes=nodes, normal=normal, unit=unit)
