"""Stress recovery: strain at each element's ten nodes, averaged per node."""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from shaftfem.fe.assembly import FEMesh, lame, node_reference_gradients, shape_gradients
from shaftfem.fe.threads import in_order

# --------------------------------------------------------------------------- stress recovery


def nodal_stress(fm: FEMesh, U: np.ndarray, E: float, nu: float, chunk: int = 4000) -> np.ndarray:
    """(N, 6, nrhs) nodal stress (Pa, Voigt xx yy zz xy yz xz) at every P2 node.

    The strain is evaluated at each element's ten nodes (a 'quadrature' whose points are
    the nodes; on straight tets the P2 strain is linear, so this is exact) and averaged
    over the elements sharing a node. Mid-edge nodes are evaluated, not interpolated
    from the vertices (CalculiX's C3D10 convention): on curved elements the peak sits
    there - at Peterson's keyseat fillet the interpolated values put the default mesh
    12 % below the fine one, the evaluated ones 0.1 % - and averaging the Cartesian
    tensors of two vertices across a curved bore biases the hoop stress by -3 %.
    """
    lam, mu = lame(E, nu)
    dofs = fm.tets.T                                              # (10, nel): the P2 nodes of each tet
    N = fm.N
    nrhs = U.reshape(U.shape[0], -1).shape[1]
    Un = U.reshape(N, 3 * nrhs)  # row: node; columns (component, rhs)
    nel = dofs.shape[1]
    cnt = np.bincount(dofs.ravel(), minlength=N).astype(float)
    X = fm.nodes
    dNq = node_reference_gradients()                               # (q, a, j)
    acc = np.zeros((N, 6 * nrhs))

    def run(s0):
        e = np.arange(s0, min(s0 + chunk, nel))
        ne = len(e)
        g = shape_gradients(X[dofs[:, e]].transpose(1, 0, 2), dNq)  # (ne, point, d, i)
        ue = Un[dofs[:, e]].transpose(1, 0, 2)                      # (ne, i, (c, r))
        H = np.matmul(g.reshape(ne, 30, 10), ue).reshape(ne, 10, 3, 3, nrhs)  # [e, q, d, c, r] = ∂u_c/∂x_d
        tr = H[:, :, 0, 0] + H[:, :, 1, 1] + H[:, :, 2, 2]
        sig = np.empty((ne, 10, 6, nrhs))
        for k in range(3):
            sig[:, :, k] = 2 * mu * H[:, :, k, k] + lam * tr
        for k, (a, b) in enumerate(((0, 1), (1, 2), (0, 2))):
            sig[:, :, 3 + k] = mu * (H[:, :, a, b] + H[:, :, b, a])
        node = dofs[:, e].T.ravel()  # point q of element e is its node q
        un, inv = np.unique(node, return_inverse=True)
        P = sp.csr_matrix((np.ones(node.size), (inv.ravel(), np.arange(node.size))), shape=(un.size, node.size))
        return un, P @ sig.reshape(node.size, 6 * nrhs)

    # numpy's batched matmul releases the GIL: chunks on every core, summed here in chunk order
    # (the same sum whatever the threads' timing)
    for nodes_, part in in_order(run, range(0, nel, chunk)):
        acc[nodes_] += part
    return (acc / cnt[:, None]).reshape(N, 6, nrhs)
