"""Stress recovery: strain at each element's ten nodes, averaged per node."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from shaftfem.fe.assembly import FEMesh, lame, node_reference_gradients, shape_gradients
from shaftfem.fe.threads import in_order

# --------------------------------------------------------------------------- stress recovery


def nodal_stress(fm: FEMesh, U: np.ndarray, E: float, nu: float, chunk: int = 4000, block: int = 250) -> np.ndarray:
    """(N, 6, nrhs) nodal stress (Pa, Voigt xx yy zz xy yz xz) at every P2 node (a view whose
    ``transpose(2, 0, 1)`` is C-contiguous: one load's field is one block of memory).

    The strain is evaluated at each element's ten nodes (a 'quadrature' whose points are
    the nodes; on straight tets the P2 strain is linear, so this is exact) and averaged
    over the elements sharing a node. Mid-edge nodes are evaluated, not interpolated
    from the vertices (CalculiX's C3D10 convention): on curved elements the peak sits
    there - at Peterson's keyseat fillet the interpolated values put the default mesh
    12 % below the fine one, the evaluated ones 0.1 % - and averaging the Cartesian
    tensors of two vertices across a curved bore biases the hoop stress by -3 %.
    """
    lam, mu = lame(E, nu)
    dofs = fm.tets.T  # (10, nel): the P2 nodes of each tet
    N = fm.N
    nrhs = U.reshape(U.shape[0], -1).shape[1]
    Un = U.reshape(N, 3 * nrhs)  # row: node; columns (component, rhs)
    nel = dofs.shape[1]
    cnt = np.bincount(dofs.ravel(), minlength=N).astype(float)
    X = fm.nodes
    dNq = node_reference_gradients()  # (q, a, j)
    acc = np.zeros((N, 6 * nrhs))

    def stresses(e, out):
        """Hooke's law at the ten nodes of the elements e into out (ne, 10, 6, nrhs)."""
        ne = len(e)
        g = shape_gradients(X[dofs[:, e]].transpose(1, 0, 2), dNq)  # (ne, point, d, i)
        ue = Un[dofs[:, e]].transpose(1, 0, 2)  # (ne, i, (c, r))
        H = np.matmul(g.reshape(ne, 30, 10), ue).reshape(ne, 10, 3, 3, nrhs)  # [e, q, d, c, r] = ∂u_c/∂x_d
        ltr = lam * (H[:, :, 0, 0] + H[:, :, 1, 1] + H[:, :, 2, 2])
        for k in range(3):  # 2μ ε_kk + λ tr ε, written in place (the same operations, no temporaries)
            np.multiply(H[:, :, k, k], 2 * mu, out=out[:, :, k])
            out[:, :, k] += ltr
        for k, (a, b) in enumerate(((0, 1), (1, 2), (0, 2))):  # μ (∂_a u_b + ∂_b u_a)
            np.add(H[:, :, a, b], H[:, :, b, a], out=out[:, :, 3 + k])
            out[:, :, 3 + k] *= mu

    def run(s0):
        e = np.arange(s0, min(s0 + chunk, nel))
        sig = np.empty((len(e), 10, 6, nrhs))
        # the arithmetic in blocks whose temporaries stay in the core's cache; the sum below over
        # the whole chunk (its order, hence every bit, does not depend on the blocks)
        for b0 in range(0, len(e), block):
            stresses(e[b0 : b0 + block], sig[b0 : b0 + block])
        node = dofs[:, e].T.ravel()  # point q of element e is its node q
        un, inv = np.unique(node, return_inverse=True)
        P = sp.csr_matrix((np.ones(node.size), (inv.ravel(), np.arange(node.size))), shape=(un.size, node.size))
        return un, P @ sig.reshape(node.size, 6 * nrhs)

    # numpy's batched matmul releases the GIL: chunks on every core, summed here in chunk order
    # (the same sum whatever the threads' timing)
    for nodes_, part in in_order(run, range(0, nel, chunk)):
        acc[nodes_] += part
    # each load's field contiguous (out[r] is load r's (N, 6)): the FE field keeps them as views
    out = np.empty((nrhs, N, 6))
    np.divide(acc.reshape(N, 6, nrhs), cnt[:, None, None], out=out.transpose(1, 2, 0))
    return out.transpose(1, 2, 0)
