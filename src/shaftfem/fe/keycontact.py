"""Key, keyseat and hub bore in unilateral contact: the plane-strain section of a keyed hub.

The cross-section of a keyed hub at the middle of the key's bearing length, in the keyseat's frame
(X across the keyseat, e_w; Y radial through its centre line; the torque +T about +x turns the
section along (Y, −X)): the shaft (tube od/id with the keyseat b × t1 and its floor fillets r), the
parallel key (b × h with chamfers c at its corners, c ≥ r so that it clears the fillets) and the hub
ring (bore = the shaft's od, outer diameter hub_od, keyway b wide and t2 deep above the shaft's
surface). The three bodies are meshed together (gmsh, curved P2 triangles) so that their touching
boundaries share nodes, then split: every interface carries a pair of coincident edges, one of each
body. Plane strain, linear elastic, each body its own material.

Load: a torque t per unit length enters the hub and leaves the shaft as the change along x of
their torsional shear flow does in 3D: a body force in each, t·(Y − Yc, −(X − Xc))/Jc about its
centroid (the rigid-rotation pattern: no net force, moment t), +t in the hub, −t in the shaft. The
key carries none: it only passes the force from the hub's keyway to the keyseat.

Contact (unilateral, the bodies touching without clearance or preload at t = 0): at the Gauss
points of every interface edge pair the gap g = (u_B − u_A)·n (n the outward normal of body A)
must stay ≥ 0; a penalty p = k·⟨−g⟩ with k = PENALTY·E/h (h the edge's length) enforces it
(penetration p/k, below 1e-3 of the displacements). Coulomb friction μ: stick while
|k·s| ≤ μ·p (s the tangential relative displacement), slip with τ = −μ·p·sign(s) otherwise.
The penalty function is piecewise linear, so a semi-smooth Newton is an active-set iteration:
every step solves the linear system of the current open/stick/slip sets exactly, and the solution
is exact once the sets stop changing. Loading from zero without clearance makes the problem
positively homogeneous: the solution for t scales with t, and a total (one-step) friction law is
the incremental one along that proportional path.

What the 3D model takes from it (:func:`contact_pattern`): the contact tractions on the shaft's
boundary per unit torque per unit length, as points (X, Y) with their traction vectors: on the
loaded flank, the keyseat floor (the tilting key bears there) and the shaft's surface beside the
keyseat (where the hub bore pushes back).
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from shaftfem.fe.geometry import gmsh_session

SHAFT, KEY, HUB = 0, 1, 2
BODY_NAMES = ("shaft", "key", "hub")
PENALTY = 1e3  # k = PENALTY·E/h at an interface edge of length h
MAX_ITERATIONS = 80  # active-set steps (the sets settle in 5-20)
SPRING = 1e-12  # grounding springs on the key and the hub (× the stiffness's mean diagonal): only an
#                          open state's rigid motion needs them; they take about 1e-7 of the torque


@dataclass(frozen=True)
class KeySection:
    """The section's dimensions (m) and materials (Pa): shaft od/id, keyseat width b, depth t1 and
    floor fillet r, key height h and corner chamfer c, hub od and keyway depth t2 above the shaft's
    surface (t2 = h − t1: the key's top touches the keyway's roof; more: a clearance there)."""

    od: float
    id: float
    width: float
    depth: float
    fillet: float
    height: float
    hub_od: float
    hub_depth: float
    E: float = 207e9
    nu: float = 0.29
    E_key: float = 207e9
    nu_key: float = 0.29
    E_hub: float = 207e9
    nu_hub: float = 0.29
    chamfer: float | None = None  # None: the fillet's radius (the key just clears the fillet)

    @property
    def c(self) -> float:
        return self.fillet if self.chamfer is None else self.chamfer

    @property
    def floor(self) -> float:
        """Y of the keyseat floor."""
        return self.od / 2 - self.depth


@dataclass
class Interface:
    """Coincident edges of two bodies (a, b): 3-node edges (v0, v1, mid) in each body's numbering."""

    name: str
    a: int
    b: int
    edges_a: np.ndarray
    edges_b: np.ndarray


@dataclass
class Section2D:
    """The split mesh: nodes (n, 2) m, curved P2 triangles (nt, 6) (v0, v1, v2, m01, m12, m20) and
    their body, the interfaces, and the shaft's boundary edges by name ("fillet+", "fillet-",
    "flank+", "flank-", "floor", "outer", "bore")."""

    sec: KeySection
    nodes: np.ndarray
    tris: np.ndarray
    body: np.ndarray
    interfaces: list
    shaft_edges: dict
    h_fillet: float

    @property
    def n(self) -> int:
        return len(self.nodes)


# --------------------------------------------------------------------------- geometry and mesh


def _pocket(occ, sec: KeySection):
    """The keyseat's cut: a rectangle b wide from the floor up past the surface, its floor corners
    rounded with the fillet."""
    b, r, yf, top = sec.width / 2, sec.fillet, sec.floor, sec.od / 2 + sec.height
    pts = [(-b, top), (-b, yf + r), (-b + r, yf), (b - r, yf), (b, yf + r), (b, top)]
    p = [occ.addPoint(x, y, 0) for x, y in pts]
    c1, c2 = occ.addPoint(-b + r, yf + r, 0), occ.addPoint(b - r, yf + r, 0)
    curves = [
        occ.addLine(p[0], p[1]),
        occ.addCircleArc(p[1], c1, p[2]),
        occ.addLine(p[2], p[3]),
        occ.addCircleArc(p[3], c2, p[4]),
        occ.addLine(p[4], p[5]),
        occ.addLine(p[5], p[0]),
    ]
    return occ.addPlaneSurface([occ.addCurveLoop(curves)])


def _polygon(occ, pts):
    p = [occ.addPoint(x, y, 0) for x, y in pts]
    lines = [occ.addLine(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]
    return occ.addPlaneSurface([occ.addCurveLoop(lines)])


def _geometry(gmsh, sec: KeySection) -> dict:
    """Shaft, key and hub in the current gmsh model, fragmented so that their touching boundaries are
    shared curves. Returns {body: [surface tags]}."""
    occ = gmsh.model.occ
    R, Ri, Rh, b, c = sec.od / 2, sec.id / 2, sec.hub_od / 2, sec.width / 2, sec.c
    if c < sec.fillet - 1e-12:
        raise ValueError("the key's chamfer must clear the keyseat's fillet (chamfer >= fillet)")
    ring = [(2, occ.addDisk(0, 0, 0, R, R))]
    if Ri > 0:
        ring = occ.cut(ring, [(2, occ.addDisk(0, 0, 0, Ri, Ri))])[0]
    shaft = occ.cut(ring, [(2, _pocket(occ, sec))])[0]
    y0, y1 = sec.floor, sec.floor + sec.height
    key = [
        (
            2,
            _polygon(
                occ,
                [
                    (-b + c, y0),
                    (b - c, y0),
                    (b, y0 + c),
                    (b, y1 - c),
                    (b - c, y1),
                    (-b + c, y1),
                    (-b, y1 - c),
                    (-b, y0 + c),
                ],
            ),
        )
    ]
    way = _polygon(
        occ, [(-b, R - sec.depth / 2), (b, R - sec.depth / 2), (b, R + sec.hub_depth), (-b, R + sec.hub_depth)]
    )
    hub = occ.cut(occ.cut([(2, occ.addDisk(0, 0, 0, Rh, Rh))], [(2, occ.addDisk(0, 0, 0, R, R))])[0], [(2, way)])[0]
    _, mapping = occ.fragment(shaft + key + hub, [])
    occ.synchronize()
    n_s, n_k = len(shaft), len(key)
    out = {SHAFT: [], KEY: [], HUB: []}
    for i, res in enumerate(mapping):
        body = SHAFT if i < n_s else (KEY if i < n_s + n_k else HUB)
        out[body] += [t for d, t in res if d == 2]
    return out


def _sizes(gmsh, sec: KeySection, surfaces: dict, h_fillet: float) -> None:
    """Mesh sizes: h_fillet on the floor fillets, growing to a tenth of the key's width at the key
    and its contacts, and to a quarter of the thicker wall (shaft or hub) four key widths away."""
    f = gmsh.model.mesh.field
    fil, near = [], []
    for s in surfaces[SHAFT]:
        for _, c in gmsh.model.getBoundary([(2, s)], oriented=False):
            if gmsh.model.getType(1, abs(c)) == "Circle":
                lo, hi = gmsh.model.getParametrizationBounds(1, abs(c))
                k = gmsh.model.getCurvature(1, abs(c), [(lo[0] + hi[0]) / 2])[0]
                if abs(abs(k) * sec.fillet - 1) < 1e-3:
                    fil.append(abs(c))
    for s in surfaces[KEY]:
        near += [abs(c) for _, c in gmsh.model.getBoundary([(2, s)], oriented=False)]
    h_key = sec.width / 10
    h_far = max(sec.od - sec.id, sec.hub_od - sec.od) / 4
    d1 = f.add("Distance")
    f.setNumbers(d1, "CurvesList", sorted(set(fil)))
    f.setNumber(d1, "Sampling", 200)
    t1 = f.add("Threshold")
    f.setNumber(t1, "InField", d1)
    f.setNumber(t1, "SizeMin", h_fillet)
    f.setNumber(t1, "SizeMax", h_far)
    f.setNumber(t1, "DistMin", 0.5 * sec.fillet)
    f.setNumber(t1, "DistMax", 0.5 * sec.fillet + 8 * h_key)
    d2 = f.add("Distance")
    f.setNumbers(d2, "CurvesList", sorted(set(near)))
    f.setNumber(d2, "Sampling", 200)
    t2 = f.add("Threshold")
    f.setNumber(t2, "InField", d2)
    f.setNumber(t2, "SizeMin", h_key)
    f.setNumber(t2, "SizeMax", h_far)
    f.setNumber(t2, "DistMin", sec.width / 4)
    f.setNumber(t2, "DistMax", 4 * sec.width)
    mn = f.add("Min")
    f.setNumbers(mn, "FieldsList", [t1, t2])
    f.setAsBackgroundMesh(mn)
    for k in ("Mesh.MeshSizeExtendFromBoundary", "Mesh.MeshSizeFromPoints", "Mesh.MeshSizeFromCurvature"):
        gmsh.option.setNumber(k, 0)


def section_mesh(sec: KeySection, h_fillet: float | None = None) -> Section2D:
    """Mesh the section (curved P2 triangles, ``h_fillet`` on the floor fillets, default a fifth of
    the fillet's radius) and split it into its three bodies."""
    h_fillet = h_fillet or sec.fillet / 5
    with gmsh_session("shaftfem-key-section") as gmsh:
        surfaces = _geometry(gmsh, sec)
        _sizes(gmsh, sec, surfaces, h_fillet)
        gmsh.option.setNumber("Mesh.Algorithm", 6)
        gmsh.model.mesh.generate(2)
        gmsh.option.setNumber("Mesh.SecondOrderLinear", 0)
        gmsh.model.mesh.setOrder(2)
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        pos = np.zeros(int(tags.max()) + 1, dtype=np.int64)
        pos[tags.astype(np.int64)] = np.arange(len(tags))
        X = xyz.reshape(-1, 3)[:, :2]
        tri, body = [], []
        for bd, surfs in surfaces.items():
            for s in surfs:
                _, _, conn = gmsh.model.mesh.getElements(2, s)
                t = pos[np.asarray(conn[0], dtype=np.int64)].reshape(-1, 6)
                tri.append(t)
                body.append(np.full(len(t), bd))
        owner = {s: bd for bd, surfs in surfaces.items() for s in surfs}
        curves = []
        for _, c in gmsh.model.getEntities(1):
            up, _ = gmsh.model.getAdjacencies(1, c)
            bodies = sorted({owner[s] for s in up if s in owner})
            _, _, conn = gmsh.model.mesh.getElements(1, c)
            if conn:
                curves.append((c, bodies, pos[np.asarray(conn[0], dtype=np.int64)].reshape(-1, 3)))
    return _split(sec, X, np.vstack(tri), np.concatenate(body), curves, h_fillet)


def split_bodies(X: np.ndarray, cells: np.ndarray, body: np.ndarray):
    """Give each body (SHAFT, KEY, HUB: ``body`` per cell) its own copy of the nodes it shares with
    another, so that contact can open between them: (nodes in body order, the cells renumbered,
    new (3, len(X)): each body's number of an old node, -1 where the body does not use it).

    >>> X = np.arange(4.0)[:, None]
    >>> nodes, cells, new = split_bodies(X, np.array([[0, 1], [1, 2]]), np.array([SHAFT, KEY]))
    >>> nodes.ravel().tolist(), cells.tolist()
    ([0.0, 1.0, 1.0, 2.0], [[0, 1], [2, 3]])
    """
    new = np.full((3, len(X)), -1, dtype=np.int64)
    nodes, n = [], 0
    for bd in (SHAFT, KEY, HUB):
        used = np.unique(cells[body == bd])
        new[bd, used] = np.arange(n, n + len(used))
        nodes.append(X[used])
        n += len(used)
    out = np.empty_like(cells)
    for bd in (SHAFT, KEY, HUB):
        out[body == bd] = new[bd][cells[body == bd]]
    return np.vstack(nodes), out, new


def _split(sec: KeySection, X, tri, body, curves, h_fillet) -> Section2D:
    """Give every body its own copy of the nodes it shares with another; pair the shared edges."""
    nodes, tris, new = split_bodies(X, tri, body)
    interfaces, shaft_edges = [], {}
    for c, bodies, e in curves:
        if len(bodies) == 2:
            a, b = bodies
            interfaces.append(Interface(f"{BODY_NAMES[a]}-{BODY_NAMES[b]} {c}", a, b, new[a][e], new[b][e]))
        if SHAFT in bodies:
            name = _shaft_curve(sec, X[e[len(e) // 2, 2]])
            shaft_edges.setdefault(name, []).append(new[SHAFT][e])
    return Section2D(sec, nodes, tris, body, interfaces, {k: np.vstack(v) for k, v in shaft_edges.items()}, h_fillet)


def _shaft_curve(sec: KeySection, pt: np.ndarray) -> str:
    """Which of the shaft's boundaries the point ``pt`` (on one of its curves) lies on: straight
    edges are exact in P2, arcs within their interpolation (1e-4 of the od, 1e-3 of the fillet)."""
    x, y = pt
    tight = 1e-9 * sec.od
    b, rf, yf = sec.width / 2, sec.fillet, sec.floor
    if abs(y - yf) < tight and abs(x) <= b - rf + tight:
        return "floor"
    if abs(abs(x) - b) < tight and y >= yf + rf - tight:
        return "flank+" if x > 0 else "flank-"
    if y <= yf + rf and abs(math.hypot(abs(x) - (b - rf), y - (yf + rf)) - rf) < 1e-3 * rf:
        return "fillet+" if x > 0 else "fillet-"
    r = math.hypot(x, y)
    if sec.id > 0 and abs(r - sec.id / 2) < 1e-4 * sec.od:
        return "bore"
    if abs(r - sec.od / 2) < 1e-4 * sec.od:
        return "outer"
    raise RuntimeError(f"key section: a shaft boundary point ({x * 1e3:.4g}, {y * 1e3:.4g}) mm on no known curve")


# --------------------------------------------------------------------------- plane-strain P2


def tri_p2(xi: np.ndarray, eta: np.ndarray):
    """Shape functions (6, nq) and reference gradients (6, 2, nq) of the 6-node triangle at the
    reference points (xi, eta): scikit-fem's ElementTriP2, whose order (vertices, then the edges
    01, 12, 02) is gmsh's.

    Examples
    --------
    >>> N, dN = tri_p2(np.array([1 / 3]), np.array([1 / 3]))
    >>> round(float(N.sum()), 12), N.shape, dN.shape        # a partition of unity
    (1.0, (6, 1), (6, 2, 1))
    """
    from skfem import ElementTriP2

    X = np.vstack([xi, eta])
    basis = [ElementTriP2().lbasis(X, i) for i in range(6)]
    return np.array([phi for phi, _ in basis]), np.array([dphi for _, dphi in basis])


def _gauss_tri():
    from skfem.quadrature import get_quadrature
    from skfem.refdom import RefTri

    X, W = get_quadrature(RefTri, 4)
    return X[0], X[1], W


def _dmat(E, nu) -> np.ndarray:
    """(nt, 3, 3) plane-strain elasticity, engineering shear strain."""
    lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
    D = np.zeros((len(E), 3, 3))
    D[:, 0, 0] = D[:, 1, 1] = lam + 2 * mu
    D[:, 0, 1] = D[:, 1, 0] = lam
    D[:, 2, 2] = mu
    return D


def _materials(m: Section2D):
    s = m.sec
    E = np.array([s.E, s.E_key, s.E_hub])[m.body]
    nu = np.array([s.nu, s.nu_key, s.nu_hub])[m.body]
    return E, nu


def _B(m: Section2D, xi, eta):
    """Strain-displacement (nt, nq, 3, 12) and Jacobian determinants (nt, nq) at reference points."""
    N, dN = tri_p2(xi, eta)
    Xe = m.nodes[m.tris]  # (nt, 6, 2)
    J = np.einsum("tia,idq->tqad", Xe, dN)  # dx_a/dξ_d
    det = J[..., 0, 0] * J[..., 1, 1] - J[..., 0, 1] * J[..., 1, 0]
    inv = np.stack([np.stack([J[..., 1, 1], -J[..., 0, 1]], -1), np.stack([-J[..., 1, 0], J[..., 0, 0]], -1)], -2)
    inv /= det[..., None, None]  # dξ_d/dx_a: (nt, nq, d, a)
    G = np.einsum("idq,tqda->tqia", dN, inv)  # dN_i/dx_a (nt, nq, 6, 2)
    B = np.zeros(G.shape[:2] + (3, 12))
    B[..., 0, 0::2] = G[..., 0]
    B[..., 1, 1::2] = G[..., 1]
    B[..., 2, 0::2] = G[..., 1]
    B[..., 2, 1::2] = G[..., 0]
    return B, det, N


def _dofs(m: Section2D) -> np.ndarray:
    return (2 * m.tris[:, :, None] + np.arange(2)).reshape(len(m.tris), 12)


def stiffness(m: Section2D) -> sp.csr_matrix:
    """The plane-strain stiffness (2n × 2n, DOF 2·node + component)."""
    xi, eta, W = _gauss_tri()
    B, det, _ = _B(m, xi, eta)
    if np.any(det <= 0):
        raise RuntimeError("key section mesh: an element is inverted")
    E, nu = _materials(m)
    D = _dmat(E, nu)
    Ke = np.einsum("tqsi,tsr,tqrj,tq->tij", B, D, B, det * W)
    dofs = _dofs(m)
    rows = np.repeat(dofs, 12, axis=1).ravel()
    cols = np.tile(dofs, (1, 12)).ravel()
    return sp.csr_matrix((Ke.ravel(), (rows, cols)), shape=(2 * m.n, 2 * m.n))


def torque_body_force(m: Section2D, body: int, t: float) -> np.ndarray:
    """Nodal forces (2n,) of the rigid-rotation body force of moment t (N·m per m) about +x on one
    body: b = t·(Y − Yc, −(X − Xc))/Jc, no net force (module docstring)."""
    xi, eta, W = _gauss_tri()
    _, det, N = _B(m, xi, eta)
    sel = m.body == body
    Xq = np.einsum("iq,tia->tqa", N, m.nodes[m.tris[sel]])
    w = det[sel] * W
    A = w.sum()
    c = (Xq * w[..., None]).sum((0, 1)) / A
    d = Xq - c
    Jc = (w * (d**2).sum(-1)).sum()
    bx, by = t * d[..., 1] / Jc, -t * d[..., 0] / Jc
    f = np.zeros(2 * m.n)
    np.add.at(f, 2 * m.tris[sel], np.einsum("iq,tq->ti", N, bx * w))
    np.add.at(f, 2 * m.tris[sel] + 1, np.einsum("iq,tq->ti", N, by * w))
    return f


def nodal_stress(m: Section2D, u: np.ndarray) -> np.ndarray:
    """(n, 4) σxx, σyy, σxy, σzz at the nodes (plane strain), each element's value at its own nodes
    averaged over the elements of the node's body."""
    ref = np.array([[0, 0], [1, 0], [0, 1], [0.5, 0], [0.5, 0.5], [0, 0.5]], float)
    B, _, _ = _B(m, ref[:, 0], ref[:, 1])  # (nt, 6 nodes, 3, 12)
    E, nu = _materials(m)
    eps = np.einsum("tqsj,tj->tqs", B, u[_dofs(m)])
    sig = np.einsum("tsr,tqr->tqs", _dmat(E, nu), eps)
    szz = nu[:, None] * (sig[..., 0] + sig[..., 1])
    out = np.zeros((m.n, 4))
    cnt = np.zeros(m.n)
    vals = np.concatenate([sig[..., [0, 1, 2]], szz[..., None]], -1)
    np.add.at(out, m.tris, vals)
    np.add.at(cnt, m.tris, 1.0)
    return out / cnt[:, None]


def max_principal(s: np.ndarray) -> np.ndarray:
    """The largest principal stress of plane-strain (σxx, σyy, σxy, σzz) rows."""
    c, r = (s[:, 0] + s[:, 1]) / 2, np.hypot((s[:, 0] - s[:, 1]) / 2, s[:, 2])
    return np.maximum(c + r, s[:, 3])


# --------------------------------------------------------------------------- contact


@dataclass
class ContactPoints:
    """Gauss points of the interfaces: gap and slip operators (q, 2n), weights (q,) m, positions
    (q, 2), normals (q, 2) (out of body a), penalty k (q,) Pa/m, and the bodies (a, b) of each."""

    G: sp.csr_matrix
    T: sp.csr_matrix
    w: np.ndarray
    x: np.ndarray
    n: np.ndarray
    k: np.ndarray
    a: np.ndarray
    b: np.ndarray


def _edge_p2(s):
    return np.array([(1 - s) * (1 - 2 * s), s * (2 * s - 1), 4 * s * (1 - s)]), np.array(
        [4 * s - 3, 4 * s - 1, 4 - 8 * s]
    )


def contact_points(m: Section2D, n_gauss: int = 4) -> ContactPoints:
    """The interfaces' Gauss points and their gap and slip operators."""
    g, wg = np.polynomial.legendre.leggauss(n_gauss)
    s, wg = (g + 1) / 2, wg / 2
    N, dN = _edge_p2(s)  # (3, q)
    cen = {}
    for bd in (SHAFT, KEY, HUB):
        t = m.tris[m.body == bd]
        for tt in t:
            for i, j in ((0, 1), (1, 2), (2, 0)):
                cen[(min(tt[i], tt[j]), max(tt[i], tt[j]))] = m.nodes[tt[:3]].mean(0)
    rows_G, rows_T, W, Xs, Ns, K, A, Bd = [], [], [], [], [], [], [], []
    q0 = 0
    Ecol = {SHAFT: m.sec.E, KEY: m.sec.E_key, HUB: m.sec.E_hub}
    for itf in m.interfaces:
        ea, eb = itf.edges_a, itf.edges_b
        Xe = m.nodes[ea]  # (ne, 3, 2)
        x = np.einsum("iq,eia->eqa", N, Xe)
        tg = np.einsum("iq,eia->eqa", dN, Xe)
        L = np.linalg.norm(tg, axis=-1)
        nrm = np.stack([tg[..., 1], -tg[..., 0]], -1) / L[..., None]
        c = np.array([cen[(min(e[0], e[1]), max(e[0], e[1]))] for e in ea])
        flip = np.sign(np.einsum("eqa,ea->eq", nrm, x.mean(1) - c))[..., None]
        nrm = nrm * np.where(flip == 0, 1, flip)
        h = L.mean(1) * 1.0  # |dx/ds| over s in [0, 1]: the edge's length
        ne, nq = x.shape[:2]
        q = q0 + np.arange(ne * nq).reshape(ne, nq)
        q0 += ne * nq
        tau = np.stack([-nrm[..., 1], nrm[..., 0]], -1)
        for vec, rows in ((nrm, rows_G), (tau, rows_T)):
            for side, edges in ((+1.0, eb), (-1.0, ea)):
                for comp in (0, 1):
                    v = side * N[None, :, :] * vec[:, None, :, comp]  # (ne, 3, q)
                    rows.append(
                        (
                            np.broadcast_to(q[:, None, :], v.shape).ravel(),
                            np.broadcast_to(2 * edges[:, :, None] + comp, v.shape).ravel(),
                            v.ravel(),
                        )
                    )
        W.append((L * wg).ravel())
        Xs.append(x.reshape(-1, 2))
        Ns.append(nrm.reshape(-1, 2))
        K.append(np.repeat(PENALTY * min(Ecol[itf.a], Ecol[itf.b]) / h, nq))
        A.append(np.full(ne * nq, itf.a))
        Bd.append(np.full(ne * nq, itf.b))

    def build(rows):
        r, c_, v = (np.concatenate(z) for z in zip(*rows))
        return sp.csr_matrix((v, (r, c_)), shape=(q0, 2 * m.n))

    return ContactPoints(
        build(rows_G),
        build(rows_T),
        np.concatenate(W),
        np.vstack(Xs),
        np.vstack(Ns),
        np.concatenate(K),
        np.concatenate(A),
        np.concatenate(Bd),
    )


@dataclass
class ContactSolution:
    """The displacement (2n,), the contact pressure p and tangential traction τ on body b at every
    contact Gauss point (Pa, τ along (−n_y, n_x)), the final sets and the iterations."""

    u: np.ndarray
    p: np.ndarray
    tau: np.ndarray
    cp: ContactPoints
    iterations: int
    mu: float
    converged: bool = True
    history: list = field(default_factory=list)


def _pins(m: Section2D) -> np.ndarray:
    """Three DOFs that hold the shaft's rigid motion: two far-apart nodes of its bore (or surface)."""
    e = m.shaft_edges.get("bore", m.shaft_edges["outer"])
    idx = np.unique(e)
    X = m.nodes[idx]
    i = idx[int(np.argmin(X[:, 1]))]
    j = idx[int(np.argmax(np.hypot(*(X - m.nodes[i]).T)))]
    d = m.nodes[j] - m.nodes[i]
    return np.array([2 * i, 2 * i + 1, 2 * j + (0 if abs(d[1]) > abs(d[0]) else 1)])


def _law(cp: ContactPoints, g: np.ndarray, s: np.ndarray, mu: float):
    """The penalty contact law at the Gauss points: (p, τ, closed, stick): p = k·⟨−g⟩,
    τ = −k·s while k·|s| ≤ μ·p (stick), −μ·p·sign(s) beyond (slip)."""
    p = cp.k * np.maximum(-g, 0.0)
    closed = g < 0
    trial = -cp.k * s
    stick = closed & (np.abs(trial) <= mu * p)
    tau = np.where(stick, trial, -mu * p * np.sign(s)) * closed if mu > 0 else np.zeros_like(p)
    return p, tau, closed, stick & (mu > 0)


def solve(
    m: Section2D,
    f: np.ndarray,
    mu: float = 0.0,
    K: sp.csr_matrix | None = None,
    cp: ContactPoints | None = None,
    tol: float = 1e-10,
) -> ContactSolution:
    """Unilateral contact with Coulomb friction μ under the loads f (2n,): semi-smooth Newton on the
    piecewise-linear penalty law (:func:`_law`) from the bonded state, each step one sparse LU
    (SuperLU, symmetric minimum degree ordering). Full steps (an active-set iteration: exact once
    the sets are right) until a state of the sets repeats, which is a cycle at the stick-slip
    boundary; from then a backtracking line search on the residual's norm. Converged when the
    residual is below ``tol`` of the load and the sets hold; RuntimeError otherwise."""
    K = stiffness(m) if K is None else K
    cp = contact_points(m) if cp is None else cp
    eps = SPRING * K.diagonal().mean()
    ground = np.zeros(2 * m.n)
    for bd in (KEY, HUB):
        ground[2 * np.unique(m.tris[m.body == bd])[:, None] + np.arange(2)] = eps
    K = (K + sp.diags(ground)).tocsr()
    free = np.setdiff1d(np.arange(2 * m.n), _pins(m))
    Kf, ff = K[free][:, free], f[free]
    G, T = cp.G[:, free].tocsr(), cp.T[:, free].tocsr()
    wk = cp.w * cp.k
    scale = np.linalg.norm(ff)

    def residual(u):
        g, s = G @ u, T @ u
        p, tau, closed, stick = _law(cp, g, s, mu)
        return Kf @ u - ff - G.T @ (cp.w * p) - T.T @ (cp.w * tau), g, s, closed, stick

    u = np.zeros(len(free))
    closed = np.ones(len(cp.w), bool)
    stick = np.full(len(cp.w), mu > 0)
    sgn = np.zeros(len(cp.w))
    r = -ff
    hist, seen, search = [], set(), False
    for it in range(1, MAX_ITERATIONS + 1):
        J = Kf + G.T @ sp.diags(wk * closed) @ G
        slip = closed & ~stick
        if mu > 0:
            # τ = −μ·p·sign(s), p = −k·g on a slipping point: dτ/du = μ·k·sign(s)·G
            J = J + T.T @ sp.diags(wk * stick) @ T - mu * (T.T @ sp.diags(wk * slip * sgn) @ G)
        sym = not (mu > 0 and slip.any())
        lu = spla.splu(
            J.tocsc(), permc_spec="MMD_AT_PLUS_A", options=dict(DiagPivotThresh=0.0 if sym else 1.0, SymmetricMode=sym)
        )
        du = -lu.solve(r)
        n0 = np.linalg.norm(r)
        for alpha in (1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125) if search else (1.0,):
            r_new, g, s, new_closed, new_stick = residual(u + alpha * du)
            if np.linalg.norm(r_new) < n0:
                break
        u, r = u + alpha * du, r_new
        changed = int((new_closed != closed).sum() + (new_stick != stick).sum())
        hist.append(changed)
        closed, stick, sgn = new_closed, new_stick, np.sign(s)
        if np.linalg.norm(r) <= tol * scale and changed == 0:
            out = np.zeros(2 * m.n)
            out[free] = u
            p, tau, _, _ = _law(cp, g, s, mu)
            return ContactSolution(out, p, tau, cp, it, mu, True, hist)
        state = hash((closed.tobytes(), stick.tobytes(), (sgn * (closed & ~stick)).tobytes()))
        search = search or state in seen
        seen.add(state)
    raise RuntimeError(
        f"key contact: Newton did not converge in {MAX_ITERATIONS} steps "
        f"(set changes per step {hist[-5:]}, residual {np.linalg.norm(r) / scale:.2e} of the load)"
    )


def fillet_peak(m: Section2D, u: np.ndarray, side: int = +1) -> tuple[float, np.ndarray]:
    """(largest principal stress on the shaft's floor fillet at side·b/2, Pa; where (2,))."""
    idx = np.unique(m.shaft_edges["fillet+" if side > 0 else "fillet-"])
    s1 = max_principal(nodal_stress(m, u)[idx])
    k = int(np.argmax(s1))
    return float(s1[k]), m.nodes[idx[k]]


# --------------------------------------------------------------------------- the shaft alone


def shaft_dofs(m: Section2D) -> np.ndarray:
    """The shaft body's DOFs."""
    nodes = np.unique(m.tris[m.body == SHAFT])
    return (2 * nodes[:, None] + np.arange(2)).ravel()


def solve_shaft(m: Section2D, f: np.ndarray, K: sp.csr_matrix | None = None) -> np.ndarray:
    """The shaft alone (no key, no hub) under the loads f (2n,), which must balance: u (2n,)."""
    K = stiffness(m) if K is None else K
    d = np.setdiff1d(shaft_dofs(m), _pins(m))
    u = np.zeros(2 * m.n)
    u[d] = spla.splu(
        K[d][:, d].tocsc(), permc_spec="MMD_AT_PLUS_A", options=dict(DiagPivotThresh=0.0, SymmetricMode=True)
    ).solve(f[d])
    return u


def _edge_quad(m: Section2D, names, n_gauss: int = 4):
    """Gauss points of the shaft's boundary edges ``names``: (edges (ne, 3), N (3, q), x (ne, q, 2),
    outward normals (ne, q, 2), weights (ne, q))."""
    g, wg = np.polynomial.legendre.leggauss(n_gauss)
    s, wg = (g + 1) / 2, wg / 2
    N, dN = _edge_p2(s)
    e = np.vstack([m.shaft_edges[k] for k in names if k in m.shaft_edges])
    Xe = m.nodes[e]
    x = np.einsum("iq,eia->eqa", N, Xe)
    tg = np.einsum("iq,eia->eqa", dN, Xe)
    L = np.linalg.norm(tg, axis=-1)
    nrm = np.stack([tg[..., 1], -tg[..., 0]], -1) / L[..., None]
    # outward of the shaft: away from the centroid of the shaft's triangle on the edge
    tri = m.tris[m.body == SHAFT]
    cen = {}
    for tt in tri:
        for i, j in ((0, 1), (1, 2), (2, 0)):
            cen[(min(tt[i], tt[j]), max(tt[i], tt[j]))] = m.nodes[tt[:3]].mean(0)
    c = np.array([cen[(min(a, b), max(a, b))] for a, b, _ in e])
    sgn = np.sign(np.einsum("eqa,ea->eq", nrm, x.mean(1) - c))[..., None]
    return e, N, x, nrm * np.where(sgn == 0, 1, sgn), L * wg


def traction_load(m: Section2D, names, traction) -> np.ndarray:
    """Nodal forces (2n,) of a traction on the shaft's boundary edges ``names``: traction(x, n) with
    x, n (..., 2) the Gauss points and outward normals, returning (..., 2) Pa."""
    e, N, x, nrm, w = _edge_quad(m, names)
    t = traction(x, nrm)
    f = np.zeros(2 * m.n)
    for comp in (0, 1):
        np.add.at(f, 2 * e + comp, np.einsum("iq,eq->ei", N, t[..., comp] * w))
    return f


def _moment(m: Section2D, names, traction) -> tuple[float, np.ndarray]:
    """(moment about +x (the (Y, −X) sense), force (2,)) of a traction on the shaft's edges."""
    e, N, x, nrm, w = _edge_quad(m, names)
    t = traction(x, nrm)
    return float(((x[..., 1] * t[..., 0] - x[..., 0] * t[..., 1]) * w).sum()), (t * w[..., None]).sum((0, 1))


def balancing_load(m: Section2D, force: np.ndarray) -> np.ndarray:
    """Nodal forces of a radial pressure on the shaft's outer surface, n̂·(a·n̂_X + b·n̂_Y), with the
    resultant ``force`` (2,) and no moment: the 2D counterpart of the 3D seat's balancing cosine
    pressure (fe.flank)."""
    A = np.zeros((2, 2))
    for j, comp in enumerate((0, 1)):
        _, F = _moment(m, ["outer"], lambda x, n, c=comp: n * n[..., c : c + 1])
        A[:, j] = F
    a, b = np.linalg.solve(A, force)
    return traction_load(m, ["outer"], lambda x, n: n * (a * n[..., 0:1] + b * n[..., 1:2]))


def uniform_flank_load(m: Section2D, t: float = 1.0) -> np.ndarray:
    """The uniform-flank key load of torque t (N·m per m) on the shaft: uniform pressure on the flank at
    +b/2 from its fillet to the surface (fe.flank's model), its force balanced by a radial pressure
    on the outer surface (balancing_load), the torque by the shaft's body force."""

    def unit(x, n):
        return -n * np.ones_like(x[..., :1])  # pressure: traction −p·n, p = 1

    M, F = _moment(m, ["flank+"], unit)
    p0 = t / M
    f = p0 * traction_load(m, ["flank+"], unit)
    return f + balancing_load(m, -p0 * F) + torque_body_force(m, SHAFT, -t)


@dataclass(frozen=True)
class ContactPattern:
    """The contact key load on a shaft: tractions (Pa) per unit torque per unit length (1 N·m per m,
    the +T sense) at points (X, Y) (m) of the shaft's boundary in the keyseat's frame, each on one of
    its curves ("flank+", "flank-", "floor", "outer"; the key's chamfers clear the fillets), with
    the arc-length weight of the point (m). ``peak``: the shaft's largest principal stress on the
    loaded fillet under it, Pa per (N·m per m), on the section mesh it came from."""

    x: np.ndarray
    t: np.ndarray
    curve: np.ndarray
    w: np.ndarray
    mu: float
    section: KeySection
    peak: float
    iterations: int

    def traction(self, X: np.ndarray, Y: np.ndarray, curve: str, sense: int = +1) -> np.ndarray:
        """(n, 2) traction at points (X, Y) of the shaft's ``curve``, for a unit torque of sign
        ``sense`` (−1: the mirror image X → −X, the field of a torque of −1 N·m per m through the other
        flank), interpolated linearly along the curve (by Y on a flank, X on the floor, the angle on
        the surface); 0 on a curve the pattern does not touch (the fillets)."""
        X, Y = np.asarray(X, float), np.asarray(Y, float)
        src = {"flank+": "flank-", "flank-": "flank+"}.get(curve, curve) if sense < 0 else curve
        on = self.curve == src
        out = np.zeros((len(X), 2))
        if not on.any():
            return out
        P, Tq = self.x[on] * np.array([sense, 1.0]), self.t[on] * np.array([sense, 1.0])
        par = _along(curve)
        q, o = par(P[:, 0], P[:, 1]), np.argsort(par(P[:, 0], P[:, 1]))
        for c in (0, 1):
            out[:, c] = np.interp(par(X, Y), q[o], Tq[o, c])
        return out

    def resultant(self) -> tuple[float, np.ndarray]:
        """(moment about +x, force (2,)) of the pattern: 1 N·m per m and no force, to the mesh's accuracy."""
        M = float((self.w * (self.x[:, 1] * self.t[:, 0] - self.x[:, 0] * self.t[:, 1])).sum())
        return M, (self.t * self.w[:, None]).sum(0)


def _along(curve: str):
    """The coordinate along a shaft curve: Y on a flank, X on the floor, the angle on the surface."""
    if curve.startswith("flank"):
        return lambda X, Y: Y
    if curve == "floor":
        return lambda X, Y: X
    return lambda X, Y: np.arctan2(X, Y)


CONTACT_CURVES = ("flank+", "flank-", "floor", "outer")


PATTERN_H_FILLET = 0.5  # the pattern's mesh at the fillets, × the fillet's radius (tests/test_keycontact.py:
#                          the pattern of this mesh reproduces the converged contact peak within 3 %
#                          frictionless, 6 % μ 0.15)
_PATTERNS: dict = {}  # (section, μ, h_fillet) -> ContactPattern: a model's hubs of one section share it


def _key(sec: KeySection, mu: float, h_fillet: float | None):
    return sec, float(mu), float(h_fillet or PATTERN_H_FILLET * sec.fillet)


def contact_pattern(sec: KeySection, mu: float = 0.0, h_fillet: float | None = None) -> ContactPattern:
    """Solve the section's contact for a unit torque per unit length and return the tractions the key
    and the hub put on the shaft (:class:`ContactPattern`); the mesh at the fillets ``h_fillet``,
    default PATTERN_H_FILLET × the fillet's radius. Cached per section, μ and mesh."""
    key = _key(sec, mu, h_fillet)
    if key not in _PATTERNS:
        _remember(key, _pattern(section_mesh(sec, key[2]), mu))
    return _PATTERNS[key]


def _remember(key, pat: ContactPattern) -> None:
    if len(_PATTERNS) >= 16:
        _PATTERNS.pop(next(iter(_PATTERNS)))
    _PATTERNS[key] = pat


def start_patterns(specs):
    """Mesh the sections of ``specs`` [(KeySection, μ)] now (gmsh is one per process) and solve their
    contact in a thread: the 3D meshing that follows runs in gmsh's C++ and leaves the GIL, so the
    solve takes a core the meshing leaves idle. Returns a future whose ``result()`` re-raises a
    failure; :func:`contact_pattern` then finds the patterns cached."""
    todo = []
    for sec, mu in dict.fromkeys(specs):
        key = _key(sec, mu, None)
        if key not in _PATTERNS:
            todo.append((key, section_mesh(sec, key[2])))
    pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="shaftfem-key-contact")
    fut = pool.submit(lambda: [_remember(k, _pattern(m, k[1])) for k, m in todo])
    pool.shutdown(wait=False)
    return fut


def _pattern(m: Section2D, mu: float) -> ContactPattern:
    """The contact pattern of a meshed section (:func:`contact_pattern`)."""
    sec = m.sec
    f = torque_body_force(m, HUB, 1.0) + torque_body_force(m, SHAFT, -1.0)
    sol = solve(m, f, mu, stiffness(m))
    cp = sol.cp
    on = (cp.a == SHAFT) | (cp.b == SHAFT)
    tau_dir = np.stack([-cp.n[:, 1], cp.n[:, 0]], -1)
    t_b = sol.p[:, None] * cp.n + sol.tau[:, None] * tau_dir  # on body b
    t_shaft = np.where((cp.a == SHAFT)[:, None], -t_b, t_b)
    curve = np.array([_shaft_curve(sec, x) for x in cp.x[on]])
    peak, _ = fillet_peak(m, sol.u, +1)
    return ContactPattern(cp.x[on], t_shaft[on], curve, cp.w[on], mu, sec, peak, sol.iterations)


def pattern_load(m: Section2D, pat: ContactPattern, t: float = 1.0) -> np.ndarray:
    """The contact pattern's tractions (scaled to t N·m per m) on the shaft of mesh m (any mesh of the
    same section), plus the shaft's body force −t: the shaft alone loaded as the key and hub load it."""
    f = np.zeros(2 * m.n)
    for curve in CONTACT_CURVES:
        if curve in m.shaft_edges:
            f += t * traction_load(
                m, [curve], lambda x, n, c=curve: pat.traction(x[..., 0].ravel(), x[..., 1].ravel(), c).reshape(x.shape)
            )
    return f + torque_body_force(m, SHAFT, -t)
