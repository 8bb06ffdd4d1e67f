"""The 3D hub where the torque enters: key, keyseat and hub bore in contact, against the contact key load.

    python benchmarks/key_contact_3d.py [--fillet-h 0.2] [--key-h 0.5] [--far-h 3.0]

A local model of the CVT axle's disc hub (loadcases/cvt_rear_axle.yaml; lengths in mm): a 130 mm
piece of the 32/25 tube, clamped at its right end (x = 130, where the torque leaves for the wheel),
with the end-milled 4 × 2.5 × 45 keyseat (0.2 mm floor fillet) centred at x = 40; the 4 × 4 key of
the bearing length 41 mm (its bottom edges chamfered 0.2 mm, clearing the fillet), a hub of od 56
and length 50 mm with its 1.5 mm keyway; the hub's torque, 153.58 N·m, as tangential traction on its
outer cylinder. The three bodies are meshed together (gmsh, curved P2 tetrahedra) so that their
touching faces share nodes, then split; unilateral frictionless contact at the Gauss points of every
interface face pair (a penalty 1000·E/h on the gap, as fe.keycontact does in the section),
semi-smooth Newton from the bonded state, each step one PARDISO factorisation.

Against it, on the same shaft mesh: the shaft alone under shaftfem's contact key load (the section's
contact pattern, uniform along the key's bearing length, fe.flank), the same clamp. Printed: the
largest principal stress on the loaded floor fillet along x (the hub end nearer the clamp, where the
shaft's torque leaves, against the middle of the key), the flank force per unit length along the
key, and the two peaks. No timings (benchmarks/README.md).
"""

from __future__ import annotations

import argparse

import numpy as np
import scipy.sparse as sp

from shaftfem.fe.assembly import Faces, facet_quad, fe_mesh, full_from_upper, load_vector, stiffness
from shaftfem.fe.flank import Flank, flank_torque_vector
from shaftfem.fe.geometry import gmsh_session
from shaftfem.fe.keycontact import KeySection, contact_pattern, split_bodies, tri_p2
from shaftfem.fe.recovery import nodal_stress
from shaftfem.model import Keyseat

MM = 1e-3
R, RI, B, D, RF, H, RH, LH = 16 * MM, 12.5 * MM, 4 * MM, 2.5 * MM, 0.2 * MM, 4 * MM, 28 * MM, 50 * MM
XH, LS, LKS = 40 * MM, 130 * MM, 45 * MM  # hub centre, shaft piece, keyseat length
T = 153.58
E_STEEL, NU_STEEL, E_KEY, NU_KEY = 207e9, 0.292, 193e9, 0.29
SHAFT, KEY, HUB = 0, 1, 2
PENALTY = 1e3
TET10 = 11
GMSH_TO_SKFEM = [0, 1, 2, 3, 4, 5, 6, 7, 9, 8]  # gmsh's tet10 edge order (01 12 20 30 32 31) -> skfem's


def build(gmsh, args):
    occ = gmsh.model.occ
    tube = occ.cut([(3, occ.addCylinder(0, 0, 0, LS, 0, 0, R))], [(3, occ.addCylinder(0, 0, 0, LS, 0, 0, RI))])[0]
    yf = R - D
    x0, x1 = XH - LKS / 2, XH + LKS / 2
    # the end mill's pocket: a stadium prism from the floor up, its bottom loop rounded with the fillet
    p = [
        occ.addPoint(x0 + B / 2, yf, -B / 2),
        occ.addPoint(x1 - B / 2, yf, -B / 2),
        occ.addPoint(x1, yf, 0),
        occ.addPoint(x1 - B / 2, yf, B / 2),
        occ.addPoint(x0 + B / 2, yf, B / 2),
        occ.addPoint(x0, yf, 0),
    ]
    ca, cb = occ.addPoint(x0 + B / 2, yf, 0), occ.addPoint(x1 - B / 2, yf, 0)
    loop = [
        occ.addLine(p[0], p[1]),
        occ.addCircleArc(p[1], cb, p[2]),
        occ.addCircleArc(p[2], cb, p[3]),
        occ.addLine(p[3], p[4]),
        occ.addCircleArc(p[4], ca, p[5]),
        occ.addCircleArc(p[5], ca, p[0]),
    ]
    base = occ.addPlaneSurface([occ.addCurveLoop(loop)])
    prism = [t for d, t in occ.extrude([(2, base)], 0, D + 0.3 * R, 0) if d == 3][0]
    occ.synchronize()
    edges = [abs(e) for _, e in gmsh.model.getBoundary([(2, base)], oriented=False)]
    cutter = occ.fillet([prism], edges, [RF], removeVolume=True)[0][1]
    shaft = occ.cut(tube, [(3, cutter)])[0]
    k0, k1 = x0 + B / 2, x1 - B / 2
    key = occ.addBox(k0, yf, -B / 2, k1 - k0, H, B)
    occ.synchronize()
    kfaces_ = [abs(s) for _, s in gmsh.model.getBoundary([(3, key)], oriented=False)]
    floor = next(s for s in kfaces_ if abs(occ.getCenterOfMass(2, s)[1] - yf) < 1e-7)
    kedges = [abs(e) for _, e in gmsh.model.getBoundary([(2, floor)], oriented=False) if occ.getMass(1, abs(e)) > B]
    keyv = occ.chamfer([key], kedges, [floor] * len(kedges), [RF], removeVolume=True)[0][1]
    hub = occ.cut(
        [(3, occ.addCylinder(XH - LH / 2, 0, 0, LH, 0, 0, RH))], [(3, occ.addCylinder(XH - LH / 2, 0, 0, LH, 0, 0, R))]
    )[0]
    way = occ.addBox(XH - LH / 2, R - D / 2, -B / 2, LH, D / 2 + H - D, B)
    hub = occ.cut(hub, [(3, way)])[0]
    _, mapping = occ.fragment(shaft + [(3, keyv)] + hub, [])
    occ.synchronize()
    owner = {}
    for i, res in enumerate(mapping):
        body = SHAFT if i < len(shaft) else (KEY if i == len(shaft) else HUB)
        for d, t in res:
            if d == 3:
                owner[t] = body
    # mesh sizes: the fillets, the key and its contacts, the rest
    fil = []
    for v, bd in owner.items():
        if bd != SHAFT:
            continue
        for _, s in gmsh.model.getBoundary([(3, v)], oriented=False):
            if gmsh.model.getType(2, abs(s)) in ("Cylinder", "Torus", "BSplineSurface", "SurfaceOfRevolution"):
                cm = occ.getCenterOfMass(2, abs(s))
                if yf - 1e-7 < cm[1] < yf + RF and abs(cm[2]) < B / 2:
                    fil.append(abs(s))
    kfaces = [
        abs(s) for v, bd in owner.items() if bd == KEY for _, s in gmsh.model.getBoundary([(3, v)], oriented=False)
    ]
    f = gmsh.model.mesh.field
    d1 = f.add("Distance")
    f.setNumbers(d1, "SurfacesList", fil)
    f.setNumber(d1, "Sampling", 60)
    t1 = f.add("Threshold")
    f.setNumber(t1, "InField", d1)
    f.setNumber(t1, "SizeMin", args.fillet_h * MM)
    f.setNumber(t1, "SizeMax", args.far_h * MM)
    f.setNumber(t1, "DistMin", 0.1 * MM)
    f.setNumber(t1, "DistMax", 6 * MM)
    d2 = f.add("Distance")
    f.setNumbers(d2, "SurfacesList", kfaces)
    f.setNumber(d2, "Sampling", 30)
    t2 = f.add("Threshold")
    f.setNumber(t2, "InField", d2)
    f.setNumber(t2, "SizeMin", args.key_h * MM)
    f.setNumber(t2, "SizeMax", args.far_h * MM)
    f.setNumber(t2, "DistMin", 0.5 * MM)
    f.setNumber(t2, "DistMax", 10 * MM)
    mn = f.add("Min")
    f.setNumbers(mn, "FieldsList", [t1, t2])
    f.setAsBackgroundMesh(mn)
    for k in ("Mesh.MeshSizeExtendFromBoundary", "Mesh.MeshSizeFromPoints", "Mesh.MeshSizeFromCurvature"):
        gmsh.option.setNumber(k, 0)
    gmsh.option.setNumber("Mesh.Algorithm", 5)
    gmsh.option.setNumber("Mesh.Algorithm3D", 10)
    gmsh.model.mesh.generate(3)
    gmsh.option.setNumber("Mesh.SecondOrderLinear", 0)
    gmsh.model.mesh.setOrder(2)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    pos = np.zeros(int(tags.max()) + 1, dtype=np.int64)
    pos[tags.astype(np.int64)] = np.arange(len(tags))
    X = xyz.reshape(-1, 3)
    tets, body = [], []
    for v, bd in owner.items():
        _, _, conn = gmsh.model.mesh.getElements(3, v)
        t = pos[np.asarray(conn[0], dtype=np.int64)].reshape(-1, 10)[:, GMSH_TO_SKFEM]
        tets.append(t)
        body.append(np.full(len(t), bd))
    faces = []
    for _, s in gmsh.model.getEntities(2):
        up, _ = gmsh.model.getAdjacencies(2, s)
        bodies = sorted({owner[v] for v in up if v in owner})
        if len(bodies) == 2:
            _, _, conn = gmsh.model.mesh.getElements(2, s)
            faces.append((bodies, pos[np.asarray(conn[0], dtype=np.int64)].reshape(-1, 6)))
    return X, np.vstack(tets), np.concatenate(body), faces


def split(X, tets, body, faces):
    nodes, out, new = split_bodies(X, tets, body)
    pairs = [(a, b, new[a][f], new[b][f]) for (a, b), f in faces]
    return nodes, out, pairs


def contact_operator(nodes, tets, body, pairs):
    from skfem.quadrature import get_quadrature
    from skfem.refdom import RefTri

    Xq, Wq = get_quadrature(RefTri, 4)
    N, dN = tri_p2(Xq[0], Xq[1])
    cen = {}
    for t in tets:
        c = nodes[t[:4]].mean(0)
        for f in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
            cen[tuple(sorted(t[list(f)]))] = c
    rows, cols, vals, W, K, XX = [], [], [], [], [], []
    q0 = 0
    for _a, _b, fa, fb in pairs:
        Xe = nodes[fa]  # (nf, 6, 3)
        x = np.einsum("iq,fia->fqa", N, Xe)
        tu = np.einsum("iq,fia->fqa", dN[:, 0], Xe)
        tv = np.einsum("iq,fia->fqa", dN[:, 1], Xe)
        nrm = np.cross(tu, tv)
        J = np.linalg.norm(nrm, axis=-1)
        nrm /= J[..., None]
        c = np.array([cen[tuple(sorted(f[:3]))] for f in fa])
        sg = np.sign(np.einsum("fqa,fa->fq", nrm, x.mean(1) - c))[..., None]
        nrm *= np.where(sg == 0, 1, sg)
        nf, nq = x.shape[:2]
        q = q0 + np.arange(nf * nq).reshape(nf, nq)
        q0 += nf * nq
        for side, fe_ in ((1.0, fb), (-1.0, fa)):
            for comp in range(3):
                v = side * N[None] * nrm[:, None, :, comp]  # (nf, 6, q)
                rows.append(np.broadcast_to(q[:, None, :], v.shape).ravel())
                cols.append(np.broadcast_to(3 * fe_[:, :, None] + comp, v.shape).ravel())
                vals.append(v.ravel())
        W.append((J * Wq).ravel())
        h = np.sqrt(2 * J.mean(1) * 0.5)  # an edge length of the face
        K.append(np.repeat(PENALTY * E_KEY / h, nq))
        XX.append(x.reshape(-1, 3))
    G = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(q0, 3 * len(nodes)))
    return G, np.concatenate(W), np.concatenate(K), np.vstack(XX)


def assemble(nodes, tets, body):
    Ks = []
    for bd, (E, nu) in ((SHAFT, (E_STEEL, NU_STEEL)), (KEY, (E_KEY, NU_KEY)), (HUB, (E_STEEL, NU_STEEL))):
        Ks.append(full_from_upper(stiffness(fe_mesh(nodes, tets[body == bd]), E, nu)))
    return (Ks[0] + Ks[1] + Ks[2]).tocsr()


def boundary_faces(fm, keep):
    c = fm.nodes[fm.face_nodes(fm.boundary)[:, :3]]  # (nf, 3, 3)
    sel = keep(c)
    return Faces(fm.boundary.tet[sel], fm.boundary.local[sel])


def hub_torque(fm_all, T):
    """Tangential traction on the hub's outer cylinder with the moment T about +x."""
    q = facet_quad(
        fm_all, boundary_faces(fm_all, lambda c: np.all(np.abs(np.hypot(c[..., 1], c[..., 2]) - RH) < 1e-6, 1))
    )
    _, y, z = q.x
    t = np.stack([np.zeros_like(y), -z, y]) / RH
    M = np.einsum("fq,fq->", (q.x[1] * t[2] - q.x[2] * t[1]), q.dx)
    return load_vector(fm_all, q, t * T / M)


def clamped(nodes, on_shaft):
    """DOFs of the shaft's right end face (x = LS)."""
    idx = np.nonzero(on_shaft & (np.abs(nodes[:, 0] - LS) < 1e-9))[0]
    return (3 * idx[:, None] + np.arange(3)).ravel()


def solve_linear(A, b):
    import pypardiso

    return pypardiso.spsolve(A.tocsr(), b)


def fillet_profile(nodes, S, shaft_nodes, side=+1):
    """(x, σ1) of the shaft's nodes on the loaded floor fillet (side·b/2), σ1 the largest principal."""
    from shaftfem.fe.field import max_principal

    X = nodes[shaft_nodes]
    w, y = X[:, 2], X[:, 1]
    cz, cy = side * (B / 2 - RF), R - D + RF
    on = (
        (np.abs(np.hypot(w - cz, y - cy) - RF) < 0.02 * RF)
        & (y < cy)
        & (side * w > B / 2 - RF)
        & (X[:, 0] > XH - LKS / 2 + B / 2)
        & (X[:, 0] < XH + LKS / 2 - B / 2)
    )
    return X[on, 0], max_principal(S[shaft_nodes][on])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--fillet-h", type=float, default=0.2)
    ap.add_argument("--key-h", type=float, default=0.5)
    ap.add_argument("--far-h", type=float, default=3.0)
    args = ap.parse_args()
    with gmsh_session("key-contact-3d") as gmsh:
        X, tets, body, faces = build(gmsh, args)
    nodes, tets, pairs = split(X, tets, body, faces)
    n = len(nodes)
    print(f"mesh: {len(tets)} P2 tets, {n} nodes, {3 * n} DOFs; {sum(len(p[2]) for p in pairs)} interface faces")
    K = assemble(nodes, tets, body)
    G, W, kq, xq = contact_operator(nodes, tets, body, pairs)
    fm_all = fe_mesh(nodes, tets)
    f = hub_torque(fm_all, T)
    on_shaft = np.zeros(n, bool)
    on_shaft[np.unique(tets[body == SHAFT])] = True
    fixed = clamped(nodes, on_shaft)
    free = np.setdiff1d(np.arange(3 * n), fixed)
    eps = 1e-12 * K.diagonal().mean()
    ground = np.zeros(3 * n)
    for bd in (KEY, HUB):
        ground[(3 * np.unique(tets[body == bd])[:, None] + np.arange(3)).ravel()] = eps
    Kf = (K + sp.diags(ground))[free][:, free].tocsr()
    Gf = G[:, free].tocsr()
    wk = W * kq
    closed = np.ones(len(W), bool)
    for it in range(1, 60):
        u = solve_linear(Kf + Gf.T @ sp.diags(wk * closed) @ Gf, f[free])
        g = Gf @ u
        new = g < 0
        changed = int((new != closed).sum())
        print(f"  Newton step {it}: {changed} contact points changed, {int(new.sum())} closed")
        closed = new
        if changed == 0:
            break
    U = np.zeros(3 * n)
    U[free] = u
    S3 = nodal_stress(fm_all, U[:, None], E_STEEL, NU_STEEL)[:, :, 0]
    shaft_nodes = np.nonzero(on_shaft)[0]
    xs, s1 = fillet_profile(nodes, S3, shaft_nodes)
    # the flank force along the key: the pressure on the shaft's loaded flank, per 2 mm of x
    p = kq * np.maximum(-(G @ U), 0.0)
    fc = G.T @ (W * p)  # contact forces on every DOF
    sd = (3 * np.nonzero(on_shaft)[0][:, None] + np.arange(3)).ravel()
    Fs = np.zeros(3 * n)
    Fs[sd] = fc[sd]
    Fs = Fs.reshape(-1, 3)
    print(
        f"torque the contacts put into the shaft: {(nodes[:, 1] * Fs[:, 2] - nodes[:, 2] * Fs[:, 1]).sum():.2f} N·m "
        f"of {T}; by the flank alone "
        f"{(nodes[:, 1] * Fs[:, 2] - nodes[:, 2] * Fs[:, 1])[np.abs(nodes[:, 2] - B / 2) < 1e-7].sum():.2f}"
    )
    flank = (np.abs(xq[:, 2] - B / 2) < 1e-7) & (xq[:, 1] < R) & (xq[:, 1] > R - D)
    bins = np.arange(XH - LKS / 2, XH + LKS / 2 + 1e-9, 2 * MM)
    force = np.histogram(xq[flank, 0], bins, weights=(p * W)[flank])[0] / (2 * MM)
    # the shaft alone under the contact key load (the section's pattern, uniform along the bearing length)
    sec = KeySection(2 * R, 2 * RI, B, D, RF, H, 2 * RH, H - D, E_STEEL, NU_STEEL, E_KEY, NU_KEY, E_STEEL, NU_STEEL)
    pat = contact_pattern(sec, 0.0)
    ts = tets[body == SHAFT]
    fm_s = fe_mesh(nodes, ts)
    ks = Keyseat("k", XH, LKS, B, D, 0.0, "end-milled", RF)
    fl = Flank(ks, 1.0, XH - LKS / 2 + B / 2, XH + LKS / 2 - B / 2, R - D + RF, "key", R, pat)
    keyq = facet_quad(
        fm_s,
        boundary_faces(
            fm_s, lambda c: np.all(np.hypot(c[..., 1], c[..., 2]) < R - 1e-7, 1) & np.all(c[..., 1] > R - D - 1e-7, 1)
        ),
    )
    seatq = facet_quad(
        fm_s,
        boundary_faces(
            fm_s,
            lambda c: (
                np.all(np.abs(np.hypot(c[..., 1], c[..., 2]) - R) < 1e-6, 1)
                & np.all(np.abs(c[..., 0] - XH) <= LH / 2 + 1e-9, 1)
            ),
        ),
    )
    fp = T * flank_torque_vector(fm_s, [fl], {"k": keyq}, seatq, XH, +1)
    sfree = np.setdiff1d((3 * shaft_nodes[:, None] + np.arange(3)).ravel(), fixed)
    us = np.zeros(3 * n)
    us[sfree] = solve_linear(K[sfree][:, sfree], fp[sfree])
    S2 = nodal_stress(fm_all, us[:, None], E_STEEL, NU_STEEL)[:, :, 0]
    xs2, s12 = fillet_profile(nodes, S2, shaft_nodes)
    mid = lambda xv, sv: sv[np.abs(xv - XH) < 4 * MM].max()  # noqa: E731
    end = lambda xv, sv: sv[xv > XH + LKS / 2 - B / 2 - 8 * MM].max()  # noqa: E731
    print(
        "\nloaded fillet, largest principal stress (MPa): | 3D contact | contact key load (section, uniform along x) |"
    )
    print(
        f"  peak along the key     | {s1.max() / 1e6:.1f} at x {xs[np.argmax(s1)] / MM:.1f} mm | "
        f"{s12.max() / 1e6:.1f} at x {xs2[np.argmax(s12)] / MM:.1f} mm |"
    )
    print(f"  middle of the key (x 36-44) | {mid(xs, s1) / 1e6:.1f} | {mid(xs2, s12) / 1e6:.1f} |")
    print(f"  the hub end (last 8 mm of the key) | {end(xs, s1) / 1e6:.1f} | {end(xs2, s12) / 1e6:.1f} |")
    print(
        f"\nflank force along the key, N/mm per 2 mm (x from {bins[0] / MM:.1f} mm), uniform would be "
        f"{T / (R - D / 2) / (LKS - B) / 1e3:.1f}:"
    )
    print("  " + " ".join(f"{v / 1e3:.0f}" for v in force))


if __name__ == "__main__":
    main()
