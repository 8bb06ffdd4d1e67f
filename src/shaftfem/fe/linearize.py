"""Stress linearization through a wall, as ASME BPVC VIII-2 Annex 5-A does it (ANSYS's SCL/PRSECT).

A stress classification line (SCL) runs straight through the wall from s = 0 to s = t. Along it
the FE stress tensor σ(s) is split into (ASME VIII-2 2019, Annex 5-A, eqs. 5-A.1 to 5-A.4):

- membrane   σm = (1/t) ∫₀ᵗ σ ds                       (every component)
- bending    σb = (6/t²) ∫₀ᵗ σ (t/2 − s) ds            the linear part's value at s = 0, −σb at s = t;
  only for the normal components across the line (σtt, σxx in the line's frame): ASME 5-A.4.1.2(c)
  takes no bending of the component along the SCL (σnn) nor of the shear components
- peak       total − (σm ± σb) at the ends.

The equivalent stresses are von Mises of the linearized tensors: Pm (or PL) of σm, and
membrane + bending the larger of vM(σm + σb) at s = 0 and vM(σm − σb) at s = t.

The line's frame: e_n along the line, e_x the shaft axis made normal to it, e_t = e_n × e_x (the
hoop direction for a line in a cross-section). The integrals are composite 3-point Gauss-Legendre
rules over ``N_SEGMENTS`` equal parts of the line, of the recovered nodal stress (the field every
FE peak of shaftfem reads) interpolated by the P2 shape functions of the element each point lies in
(located on the curved element by Newton, :func:`locate`). On a Lamé tube the averaged nodal
field's integrals beat the elements' own stresses C·sym(∇u) at every mesh tried (bending 0.5 %
against 1.0 % at eight elements through the wall), as nodal averaging recovers the curvature the
linear element stress lacks. Everything is linear in the field, so a line set is a pair of sparse
operators (:class:`LineOperator`) applied to any nodal stress field at the cost of a product.

Keyseat lines (:func:`keyseat_lines`): at stations along the keyseat's straight part, from the
keyseat floor's centre and from points around each floor fillet (every 22.5° from the floor to
the flank) straight to the nearest point of the bore (radially), the shortest line through the
wall there; the line's t is the local ligament.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree

N_SEGMENTS = 16  # composite Gauss-Legendre: 16 parts x 3 points through the wall
FILLET_ANGLES_DEG = (0.0, 22.5, 45.0, 67.5, 90.0)  # around each floor fillet, from the floor to the flank
N_STATIONS = 9  # axial stations along a keyseat's straight part
_EDGES = ((0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3))  # P2 nodes 4..9 (VTK tetra10 = scikit-fem)
_VOIGT = ((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2))  # xx, yy, zz, xy, yz, xz


@dataclass(frozen=True)
class Line:
    """A stress classification line (m): from ``start`` (s = 0, the bore for a keyseat line) to
    ``end`` (s = t, the keyseat's surface). ``keyseat`` and ``where`` say what it cuts."""

    start: tuple
    end: tuple
    keyseat: str = ""
    where: str = ""

    @property
    def t(self) -> float:
        return float(np.linalg.norm(np.subtract(self.end, self.start)))

    @property
    def x(self) -> float:
        return float(0.5 * (self.start[0] + self.end[0]))

    def frame(self) -> np.ndarray:
        """(3, 3) rows e_n (along the line), e_t = e_n × e_x, e_x (the axis made normal to e_n)."""
        n = np.subtract(self.end, self.start) / self.t
        ex = np.array([1.0, 0.0, 0.0]) - n[0] * n
        if np.linalg.norm(ex) < 1e-9:  # a line along the axis: any normal will do
            ex = np.array([0.0, 1.0, 0.0]) - n[1] * n
        ex /= np.linalg.norm(ex)
        return np.array([n, np.cross(n, ex), ex])


def keyseat_lines(shaft, ks, xs=None) -> list[Line]:
    """SCLs through the ligament under keyseat ``ks`` (model.Keyseat) at the stations ``xs`` (m;
    default N_STATIONS evenly over the keyseat's straight floor, a quarter width inside its ends):
    the floor's centre and FILLET_ANGLES_DEG around each floor fillet, each to the bore radially
    (to the axis for a solid shaft, where the "wall" is the core)."""
    seg = shaft.segment_at(ks.x)
    R, Ri, r = seg.od / 2, seg.id / 2, ks.fillet
    yf, half = R - ks.depth, ks.width / 2
    if xs is None:
        a, b = straight_part(ks, seg.od)
        xs = np.linspace(a, b, N_STATIONS)
    pts = [(0.0, yf, "floor centre")]
    for side in (+1, -1):
        cz, cy = side * (half - r), yf + r  # the fillet's centre (w, radial) in the keyseat's frame
        for phi in FILLET_ANGLES_DEG:
            p = math.radians(phi)
            pts.append(
                (cz + side * r * math.sin(p), cy - r * math.cos(p), f"fillet {'+' if side > 0 else '-'}b/2 {phi:g}°")
            )
    c, s = math.cos(ks.angle), math.sin(ks.angle)
    out = []
    for x in xs:
        for w, yl, where in pts:
            rho = math.hypot(w, yl)
            ui = (Ri / rho) if rho > 0 else 0.0
            a = _to_global(x, w * ui, yl * ui, c, s)
            e = _to_global(x, w, yl, c, s)
            out.append(Line(a, e, ks.name, where))
    return out


def straight_part(ks, od: float) -> tuple[float, float]:
    """x range (m) of the keyseat's full-width floor, a quarter width inside it."""
    if ks.profile == "end-milled":
        a, b = ks.x0 + ks.width / 2, ks.x1 - ks.width / 2
    else:
        a, b = ks.x0, ks.x1
    m = 0.25 * ks.width
    return (a + m, b - m) if b - a > 2 * m else (0.5 * (a + b),) * 2


def _to_global(x, w, yl, c, s) -> tuple:
    """(x, y, z) of a point at (w, yl) in the frame of a keyseat at angle atan2(s, c) from +y."""
    return (float(x), float(yl * c - w * s), float(yl * s + w * c))


# --------------------------------------------------------------------------- point location


def locate(nodes: np.ndarray, cells: np.ndarray, points: np.ndarray, k: int = 12, newton: int = 4):
    """(cell index, reference coordinates ξ (n, 3)) of each point in the P2 ``cells`` (n, 10):
    candidates are the k cells of nearest centroid (4k for a point none of them holds), ranked by
    the point's barycentric coordinates in their straight vertex tetrahedra; the three best are
    refined by Newton on the curved (isoparametric) map X(ξ) = Σ N_i(ξ)·X_i, and the one the point
    lies deepest in is kept (a point the curved surface's faceting leaves just outside keeps its
    slightly outside ξ).

    >>> nodes = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> nodes = np.vstack([nodes, [(nodes[a] + nodes[b]) / 2 for a, b in _EDGES]])
    >>> e, xi = locate(nodes, np.arange(10)[None], np.array([[0.25, 0.25, 0.25]]))
    >>> int(e[0]), xi.round(6).tolist()
    (0, [[0.25, 0.25, 0.25]])
    """
    V = nodes[cells[:, :4]]  # (nel, 4, 3)
    lo, hi = points.min(0) - 1e-3, points.max(0) + 1e-3
    near = np.nonzero(np.all((V.max(1) >= lo) & (V.min(1) <= hi), axis=1))[0]
    Vn = V[near]
    tree = cKDTree(Vn.mean(1))
    top, xi = _candidates(Vn, tree, points, min(k, len(near)))
    outside = np.minimum(1.0 - xi[:, 0].sum(-1), xi[:, 0].min(-1)) < -1e-9
    if outside.any() and len(near) > k:
        top[outside], xi[outside] = _candidates(Vn, tree, points[outside], min(4 * k, len(near)))
    cells_top = near[top]  # (n, 3)
    X = nodes[cells[cells_top]]  # (n, 3, 10, 3)
    Xt = np.swapaxes(X, -1, -2)  # (n, 3, 3, 10)
    for _ in range(newton):
        N, dN = _p2(xi.reshape(-1, 3))
        N, dN = N.reshape(xi.shape[:2] + (10, 1)), dN.reshape(xi.shape[:2] + (10, 3))
        r = (Xt @ N)[..., 0] - points[:, None]  # X(ξ) − p
        xi = xi - np.linalg.solve(Xt @ dN, r[..., None])[..., 0]
    depth = np.minimum(1.0 - xi.sum(-1), xi.min(-1))
    best = np.argmax(depth, axis=1)
    j = np.arange(len(points))
    return cells_top[j, best], xi[j, best]


def _candidates(Vn, tree, points, k):
    """The three cells (indices into Vn) of the k nearest centroids the points lie deepest in
    (straight vertex tetrahedra), and the points' reference coordinates in them (n, 3, 3)."""
    _, cand = tree.query(points, k)
    cand = np.asarray(cand).reshape(len(points), k)
    A = Vn[cand]  # (n, k, 4, 3)
    T = np.stack([A[:, :, 1] - A[:, :, 0], A[:, :, 2] - A[:, :, 0], A[:, :, 3] - A[:, :, 0]], axis=-1)
    lam = np.linalg.solve(T, (points[:, None, :] - A[:, :, 0])[..., None])[..., 0]  # (n, k, 3)
    depth = np.minimum(1.0 - lam.sum(-1), lam.min(-1))
    top = np.argsort(-depth, axis=1)[:, :3]
    i = np.arange(len(points))[:, None]
    return cand[i, top], lam[i, top]


def _p2(xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tetra10 shape functions (n, 10) and their reference gradients (n, 10, 3) at ξ (n, 3)."""
    lam = np.column_stack([1.0 - xi.sum(1), xi])
    dlam = np.array([[-1.0, -1, -1], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    N = np.empty((len(xi), 10))
    dN = np.empty((len(xi), 10, 3))
    N[:, :4] = lam * (2 * lam - 1)
    dN[:, :4] = (4 * lam - 1)[:, :, None] * dlam[None]
    for j, (a, b) in enumerate(_EDGES):
        N[:, 4 + j] = 4 * lam[:, a] * lam[:, b]
        dN[:, 4 + j] = 4 * (lam[:, a, None] * dlam[b] + lam[:, b, None] * dlam[a])
    return N, dN


def interpolation(nodes: np.ndarray, cells: np.ndarray, points: np.ndarray) -> sp.csr_matrix:
    """(n points, N nodes) sparse matrix that interpolates a nodal field at ``points`` by the P2
    shape functions of the cell each lies in (:func:`locate`)."""
    e, xi = locate(nodes, cells, points)
    N, _ = _p2(xi)
    rows = np.repeat(np.arange(len(points)), 10)
    return sp.csr_matrix((N.ravel(), (rows, cells[e].ravel())), shape=(len(points), len(nodes)))


# --------------------------------------------------------------------------- linearization


def _rule(n_seg: int = N_SEGMENTS) -> tuple[np.ndarray, np.ndarray]:
    """Composite 3-point Gauss-Legendre points and weights on [0, 1]."""
    g, w = np.polynomial.legendre.leggauss(3)
    a = np.arange(n_seg) / n_seg
    s = (a[:, None] + (g[None, :] + 1) / (2 * n_seg)).ravel()
    return s, np.tile(w / (2 * n_seg), n_seg)


def to_tensor(v: np.ndarray) -> np.ndarray:
    """(..., 6) Voigt xx, yy, zz, xy, yz, xz -> (..., 3, 3)."""
    t = np.empty(v.shape[:-1] + (3, 3))
    for k, (i, j) in enumerate(_VOIGT):
        t[..., i, j] = t[..., j, i] = v[..., k]
    return t


def to_voigt(t: np.ndarray) -> np.ndarray:
    """(..., 3, 3) -> (..., 6) Voigt."""
    return np.stack([t[..., i, j] for i, j in _VOIGT], -1)


def rotate(v: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """Voigt tensors (..., 6) in the frame whose rows are Q (..., 3, 3): Q·σ·Qᵀ."""
    return to_voigt(np.einsum("...ia,...ab,...jb->...ij", Q, to_tensor(v), Q))


# bending kept for the normal components across the line only: σtt (1), σxx (2) in (n, t, x)
BENDING_MASK = np.array([0.0, 1.0, 1.0, 0.0, 0.0, 0.0])


@dataclass
class LineOperator:
    """Sparse operators that linearize nodal stress fields on a set of lines, in each line's frame.

    membrane, bending, inner, outer: (n lines, N nodes) sparse matrices (global Voigt components
    out); :meth:`apply` rotates them into the lines' frames and keeps the bending of σtt, σxx
    only. ``samples`` (n lines · n points, N) interpolates at the rule's points ``s`` (fractions of t).
    """

    lines: list
    membrane: sp.csr_matrix
    bending: sp.csr_matrix
    inner: sp.csr_matrix  # total at s = 0
    outer: sp.csr_matrix  # total at s = t
    samples: sp.csr_matrix
    s: np.ndarray
    frames: np.ndarray  # (n lines, 3, 3)

    def _of(self, Op: sp.csr_matrix, S: np.ndarray, n_pts: int = 1) -> np.ndarray:
        """(n lines, n_pts, [k,] 6) in the lines' frames of Op applied to S (N, 6) or (N, k, 6)."""
        v = (Op @ S.reshape(S.shape[0], -1)).reshape((len(self.lines), n_pts) + S.shape[1:])
        Q = self.frames.reshape((len(self.lines), 1) + (1,) * (S.ndim - 2) + (3, 3))
        return rotate(v, Q)

    def apply(self, S: np.ndarray) -> dict:
        """{membrane, bending, inner, outer}: (n lines, [k,] 6) in the lines' frames, of a nodal
        stress field S (N, 6) or a stack of them (N, k, 6)."""
        out = {name: self._of(getattr(self, name), S)[:, 0] for name in ("membrane", "bending", "inner", "outer")}
        out["bending"] = out["bending"] * BENDING_MASK
        return out

    def through(self, S: np.ndarray) -> np.ndarray:
        """(n lines, n points, [k,] 6) the total stress at the rule's points, in the lines' frames."""
        return self._of(self.samples, S, len(self.s))


def line_operator(nodes: np.ndarray, cells: np.ndarray, lines: list, n_seg: int = N_SEGMENTS) -> LineOperator:
    """The :class:`LineOperator` of ``lines`` on the P2 mesh (nodes (N, 3), cells (nel, 10))."""
    s, w = _rule(n_seg)
    P0 = np.array([ln.start for ln in lines], float)
    P1 = np.array([ln.end for ln in lines], float)
    ends = np.array([0.0, 1.0])
    pts = P0[:, None] + (P1 - P0)[:, None] * np.concatenate([s, ends])[None, :, None]
    n_l, n_p, ns = len(lines), len(s) + 2, len(s)
    interp = interpolation(nodes, cells, pts.reshape(-1, 3))
    at = lambda k: interp[np.arange(n_l) * n_p + k]  # noqa: E731 - the k-th point of every line
    samp = interp[(np.arange(n_l)[:, None] * n_p + np.arange(ns)[None, :]).ravel()]
    # membrane = Σ w_g σ(s_g) ; bending = 6 Σ w_g (1/2 − s_g) σ(s_g)   (s a fraction of t)
    wm = sp.kron(sp.eye(n_l), sp.csr_matrix(w[None, :]))
    wb = sp.kron(sp.eye(n_l), sp.csr_matrix((6.0 * w * (0.5 - s))[None, :]))
    return LineOperator(
        list(lines),
        (wm @ samp).tocsr(),
        (wb @ samp).tocsr(),
        at(ns).tocsr(),
        at(ns + 1).tocsr(),
        samp.tocsr(),
        s,
        np.array([ln.frame() for ln in lines]),
    )


def von_mises_voigt(v: np.ndarray) -> np.ndarray:
    """Von Mises of (..., 6) Voigt tensors."""
    xx, yy, zz, xy, yz, xz = np.moveaxis(v, -1, 0)
    return np.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2) + 3.0 * (xy**2 + yz**2 + xz**2))


def equivalents(lin: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(membrane, membrane + bending, which end: 0 = s = 0, 1 = s = t) von Mises of linearized tensors."""
    m, b = lin["membrane"], lin["bending"]
    e0, e1 = von_mises_voigt(m + b), von_mises_voigt(m - b)
    return von_mises_voigt(m), np.maximum(e0, e1), (e1 > e0).astype(int)
