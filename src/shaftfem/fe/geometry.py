"""Solid model of the shaft with gmsh's OpenCASCADE kernel, and its STL export.

The stepped, possibly hollow shaft is one revolved profile (shoulder fillets are arcs
of the profile, so OCC never has to fillet a seam). Keyseats are cut with a cutter
body whose bottom edges already carry the floor-corner radius (a bull-nose cutter):
filleting a convex loop on a simple prism is robust in OCC, filleting the concave
pocket of the cut shaft is not.

- end-milled: the cutter is a stadium prism (length = overall keyseat length, rounded
  ends of radius width/2, the end mill's radius), floor at depth ``depth``.
- sled-runner: a disc cutter of radius :func:`sled_runner_cutter_radius` swept over the
  full-depth floor of length ``length``; the floor runs out to the surface on the
  cutter's radius at both ends.

The outer profile is split at every seat boundary, so each hub and bearing seat is a
set of whole faces: the mesh has exact seat bands, and physical groups carry them.

Geometry lengths are SI (m) like the model.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from shaftfem.model import Keyseat, Model, Shaft, interrupts

# gmsh physical-group name prefixes (also used for scikit-fem boundary tags)
HUB, BEARING, KEYSEAT, FILLET, SHOULDER = "hub:", "bearing:", "keyseat:", "fillet:", "shoulder:"
FILLET_END = "fillet-end:"  # the toroidal part of a keyseat fillet: round its ends / run-outs


@dataclass(frozen=True)
class Seat:
    """A band [x0, x1] (m) of the outer surface where a load or a bearing acts.

    kind is "hub" (a load's seat) or "bearing"; ``x`` is where beam statics puts the
    load or support (the seat may be clipped by the shaft ends, so x need not be the
    band's centre).
    """

    name: str
    kind: str
    x: float
    x0: float
    x1: float

    @property
    def group(self) -> str:
        return (HUB if self.kind == "hub" else BEARING) + self.name


def seats(model: Model) -> tuple[Seat, ...]:
    """Hub seats (one per load name, over all cases) and bearing seats, clipped to the shaft."""
    L = model.shaft.length
    out: dict[str, Seat] = {}
    for case in model.cases.values():
        for ld in case.loads:
            if ld.name not in out:
                out[ld.name] = Seat(ld.name, "hub", ld.x, max(0.0, ld.x - ld.width / 2), min(L, ld.x + ld.width / 2))
    hubs = list(out.values())
    bearings = [
        Seat(s.name, "bearing", s.x, max(0.0, s.x - s.width / 2), min(L, s.x + s.width / 2)) for s in model.supports
    ]
    for s in hubs + bearings:
        if not s.x1 > s.x0:
            raise ValueError(f"seat {s.name!r} [{s.x0 * 1e3:g}, {s.x1 * 1e3:g}] mm has no length on the shaft")
    return tuple(hubs + bearings)


def sled_runner_cutter_radius(keyseat: Keyseat, od: float) -> float:
    """Radius (m) of the disc cutter of a sled-runner keyseat.

    The model gives no cutter size; a side-and-face cutter of diameter 2·od (63 mm for a
    32 mm shaft, a DIN 885 size) is assumed, and at least 4·depth so the run-out is a
    run-out.
    """
    return max(od, 4 * keyseat.depth)


def keyseat_extent(keyseat: Keyseat, od: float) -> tuple[float, float]:
    """x range (m) the keyseat occupies at the shaft surface (run-outs included)."""
    if keyseat.profile == "sled-runner":
        rc = sled_runner_cutter_radius(keyseat, od)
        run = math.sqrt(rc**2 - (rc - keyseat.depth) ** 2)
        return keyseat.x0 - run, keyseat.x1 + run
    return keyseat.x0, keyseat.x1


# --------------------------------------------------------------------------- gmsh session
@contextmanager
def gmsh_session(name: str = "shaftfem"):
    """A private gmsh model; initialises (no signal handlers, 1 thread) and finalises gmsh
    unless the caller already holds it, in which case only the model is added and removed."""
    import gmsh
    from threadpoolctl import threadpool_limits

    own = not gmsh.isInitialized()
    if own:
        gmsh.initialize([], readConfigFiles=False, interruptible=False)
        interrupts.reassert()  # gmsh resets SIGTERM, SIGHUP and the crash signals to their defaults
    # gmsh's HXT sets OpenMP's process-wide thread count to its own (1); MKL, loaded
    # later, then inherits it and PARDISO factors on one core (CVT axle: 14.8 s instead
    # of 8.4 s). The limits context gives the count back on exit.
    omp = threadpool_limits(limits=1, user_api="openmp")
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.Verbosity", 1)
        gmsh.option.setNumber("General.NumThreads", 1)  # >1 makes meshes differ between runs
        gmsh.model.add(name)
        yield gmsh
    finally:
        if interrupts.abandoned():
            # a signal left the mesher running in a helper thread (model.interrupts.blocking): it
            # reads OpenMP's process-wide thread count as it goes (restoring it here segfaulted
            # it) and its model must stay; the process exits without them
            pass
        elif own:
            omp.restore_original_limits()
            gmsh.finalize()
        else:
            omp.restore_original_limits()
            try:
                gmsh.model.remove()
            except Exception:  # noqa: BLE001 - never mask the caller's exception
                pass


# --------------------------------------------------------------------------- the solid
@dataclass
class Geometry:
    """What :func:`build` made in the current gmsh model.

    groups: physical-surface name -> surface tags ("hub:<load>", "bearing:<support>",
    "keyseat:<name>", "fillet:<keyseat name>" with its toroidal part also in
    "fillet-end:<keyseat name>", "shoulder:<i>" for shoulder fillets, "outer", "bore",
    "ends"). fillet_radius: group name of each fillet -> its radius (m).
    """

    volumes: list[int]
    groups: dict[str, list[int]] = field(default_factory=dict)
    fillet_radius: dict[str, float] = field(default_factory=dict)


def _outer_radius(shaft: Shaft, x: float) -> float:
    return shaft.segment_at(x).od / 2


def _seam_angle(shaft: Shaft) -> float:
    """Angle (rad) for the revolve seam, as far as possible from every keyseat."""
    if not shaft.keyseats:
        return math.pi / 2
    cands = np.linspace(0, 2 * math.pi, 72, endpoint=False)
    ang = np.array([k.angle for k in shaft.keyseats])
    d = np.abs((cands[:, None] - ang[None, :] + math.pi) % (2 * math.pi) - math.pi).min(axis=1)
    return float(cands[np.argmax(d)])


def _profile(shaft: Shaft, splits) -> list[tuple]:
    """Closed profile in the (x, r) half-plane as curve specs ("line", p, q) / ("arc", p, c, q).

    Outer path left to right (shoulder fillets as quarter arcs, split at ``splits``),
    right end, bore right to left (r = 0 on the axis of solid segments), left end.
    """
    segs = shaft.segments
    L = shaft.length
    tol = 1e-9 * L
    curves = []

    def hline(xa, xb, r):
        pts = [xa] + sorted(s for s in splits if xa + tol < s < xb - tol) + [xb]
        for a, b in zip(pts, pts[1:]):
            curves.append(("line", (a, r), (b, r)))

    # outer path
    start = [s.x0 for s in segs]
    end = [s.x1 for s in segs]
    pending = None  # arc+vertical to append after the current segment's line
    for i, s in enumerate(segs):
        R = s.od / 2
        xa, xb = start[i], end[i]
        head = []
        if i > 0:
            a = segs[i - 1]
            Ra = a.od / 2
            rho = s.fillet
            if R < Ra and not math.isclose(R, Ra):  # step down: fillet on this (smaller) side
                if rho > 0:
                    head = [
                        ("line", (s.x0, Ra), (s.x0, R + rho)),
                        ("arc", (s.x0, R + rho), (s.x0 + rho, R + rho), (s.x0 + rho, R)),
                    ]
                    xa = s.x0 + rho
                else:
                    head = [("line", (s.x0, Ra), (s.x0, R))]
        if i + 1 < len(segs):
            b = segs[i + 1]
            Rb = b.od / 2
            rho = b.fillet
            if Rb > R and not math.isclose(R, Rb):  # step up: fillet on this (smaller) side
                if rho > 0:
                    pending = [
                        ("arc", (s.x1 - rho, R), (s.x1 - rho, R + rho), (s.x1, R + rho)),
                        ("line", (s.x1, R + rho), (s.x1, Rb)),
                    ]
                    xb = s.x1 - rho
                else:
                    pending = [("line", (s.x1, R), (s.x1, Rb))]
            else:
                pending = None
        else:
            pending = None
        curves.extend(head)
        if xb - xa <= tol:
            raise ValueError(f"segment at {s.x0 * 1e3:g} mm is shorter than its shoulder fillets")
        hline(xa, xb, R)
        if pending:
            curves.extend(pending)
    # right end down to the bore (or the axis)
    last = segs[-1]
    curves.append(("line", (L, last.od / 2), (L, last.id / 2)))
    # bore, right to left
    for i in range(len(segs) - 1, -1, -1):
        s = segs[i]
        curves.append(("line", (s.x1, s.id / 2), (s.x0, s.id / 2)))
        if i > 0 and not math.isclose(segs[i - 1].id, s.id):
            curves.append(("line", (s.x0, s.id / 2), (s.x0, segs[i - 1].id / 2)))
    curves.append(("line", (0.0, segs[0].id / 2), (0.0, segs[0].od / 2)))
    # merge consecutive collinear pieces on the axis (r = 0): one edge per solid run
    out = []
    for c in curves:
        if (
            c[0] == "line"
            and out
            and out[-1][0] == "line"
            and c[1][1] == 0.0 == c[2][1] == out[-1][1][1] == out[-1][2][1]
        ):
            out[-1] = ("line", out[-1][1], c[2])
        elif c[0] == "line" and math.dist(c[1], c[2]) <= tol:
            continue
        else:
            out.append(c)
    return out


def _revolve(occ, shaft: Shaft, splits, seam: float) -> int:
    pts: dict[tuple, int] = {}

    def pt(p):
        key = (round(p[0], 12), round(p[1], 12))
        if key not in pts:
            pts[key] = occ.addPoint(p[0], p[1], 0.0)
        return pts[key]

    tags = []
    for c in _profile(shaft, splits):
        if c[0] == "line":
            tags.append(occ.addLine(pt(c[1]), pt(c[2])))
        else:
            tags.append(occ.addCircleArc(pt(c[1]), pt(c[2]), pt(c[3])))
    loop = occ.addCurveLoop(tags)
    surf = occ.addPlaneSurface([loop])
    if seam:
        occ.rotate([(2, surf)], 0, 0, 0, 1, 0, 0, seam)
    out = occ.revolve([(2, surf)], 0, 0, 0, 1, 0, 0, 2 * math.pi)
    return [t for d, t in out if d == 3][0]


def _stadium_prism(occ, x_a, x_b, half, y0, height, plane: str) -> tuple[int, int]:
    """Prism on a stadium (centres x_a, x_b, radius ``half``), returns (volume, base face).

    plane "xz": stadium in the plane y = y0, extruded +y by ``height`` (end-mill pocket).
    plane "xy": stadium in z = -height/2 (around y0 centre line), extruded +z (disc cutter).
    Each semicircle is two quarter arcs (OCC rejects 180° arcs).
    """
    if plane == "xz":
        P = lambda x, w: occ.addPoint(x, y0, w)  # noqa: E731
    else:
        P = lambda x, w: occ.addPoint(x, y0 + w, -height / 2)  # noqa: E731
    p = [P(x_a, -half), P(x_b, -half), P(x_b + half, 0), P(x_b, half), P(x_a, half), P(x_a - half, 0)]
    ca, cb = P(x_a, 0), P(x_b, 0)
    c = [
        occ.addLine(p[0], p[1]),
        occ.addCircleArc(p[1], cb, p[2]),
        occ.addCircleArc(p[2], cb, p[3]),
        occ.addLine(p[3], p[4]),
        occ.addCircleArc(p[4], ca, p[5]),
        occ.addCircleArc(p[5], ca, p[0]),
    ]
    face = occ.addPlaneSurface([occ.addCurveLoop(c)])
    d = (0, height, 0) if plane == "xz" else (0, 0, height)
    ex = occ.extrude([(2, face)], *d)
    vol = [t for dim, t in ex if dim == 3][0]
    return vol, face


def _cutter(gmsh, shaft: Shaft, ks: Keyseat) -> int:
    """The keyseat's cutter body (floor-corner fillet included), placed at its angle."""
    occ = gmsh.model.occ
    od = shaft.segment_at(ks.x).od
    R = od / 2
    yf = R - ks.depth
    b = ks.width
    if ks.fillet >= min(b / 2, ks.depth):
        raise ValueError(
            f"keyseat {ks.name!r}: fillet {ks.fillet * 1e3:g} mm must be below half the width and the depth"
        )
    if ks.profile == "sled-runner":
        rc = sled_runner_cutter_radius(ks, od)
        vol, _ = _stadium_prism(occ, ks.x0, ks.x1, rc, yf + rc, b, "xy")
        occ.synchronize()
        if ks.fillet > 0:  # both side loops of the disc are the pocket's floor corners
            faces = gmsh.model.getBoundary([(3, vol)], oriented=False)
            loops = [
                t
                for d, t in faces
                if gmsh.model.getType(2, t) == "Plane"
                and abs(abs(occ.getCenterOfMass(2, t)[2]) - b / 2) < 1e-9 + 1e-6 * b
            ]
            edges = {abs(e) for f in loops for _, e in gmsh.model.getBoundary([(2, f)], oriented=False)}
            vol = occ.fillet([vol], sorted(edges), [ks.fillet], removeVolume=True)[0][1]
    elif ks.profile == "end-milled":
        if ks.length <= b:
            raise ValueError(f"keyseat {ks.name!r}: an end-milled keyseat must be longer than wide")
        vol, base = _stadium_prism(occ, ks.x0 + b / 2, ks.x1 - b / 2, b / 2, yf, ks.depth + 0.25 * R, "xz")
        occ.synchronize()
        if ks.fillet > 0:  # the bottom loop is the floor corner
            edges = [abs(e) for _, e in gmsh.model.getBoundary([(2, base)], oriented=False)]
            vol = occ.fillet([vol], edges, [ks.fillet], removeVolume=True)[0][1]
    else:
        raise ValueError(f"keyseat {ks.name!r}: unknown profile {ks.profile!r}")
    if ks.angle:
        occ.rotate([(3, vol)], 0, 0, 0, 1, 0, 0, ks.angle)
    return vol


def _face_samples(gmsh, tag: int, n: int = 5) -> np.ndarray:
    lo, hi = gmsh.model.getParametrizationBounds(2, tag)
    u, v = np.meshgrid(np.linspace(lo[0], hi[0], n), np.linspace(lo[1], hi[1], n))
    uv = np.column_stack([u.ravel(), v.ravel()]).ravel()
    return np.asarray(gmsh.model.getValue(2, tag, uv)).reshape(-1, 3)


def _max_curvature(gmsh, tag: int) -> float:
    lo, hi = gmsh.model.getParametrizationBounds(2, tag)
    kmax, kmin, _, _ = gmsh.model.getPrincipalCurvatures(tag, [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2])
    return max([abs(k) for k in list(kmax) + list(kmin)] or [0.0])


def build(gmsh, shaft: Shaft, seat_list=()) -> Geometry:
    """Build the solid in the current gmsh model and classify its faces into groups."""
    occ = gmsh.model.occ
    splits = sorted({v for s in seat_list for v in (s.x0, s.x1)})
    vol = _revolve(occ, shaft, splits, _seam_angle(shaft))
    tools = [_cutter(gmsh, shaft, ks) for ks in shaft.keyseats]
    if tools:
        res, _ = occ.cut([(3, vol)], [(3, t) for t in tools])
        vols = [t for d, t in res if d == 3]
    else:
        vols = [vol]
    occ.synchronize()
    if len(vols) != 1:
        raise RuntimeError(f"the keyseat cuts split the shaft into {len(vols)} bodies")
    # the revolve leaves its profile face behind: drop every face that bounds no volume
    bounding = {t for _, t in gmsh.model.getBoundary([(3, v) for v in vols], oriented=False)}
    stray = [(2, t) for _, t in gmsh.model.getEntities(2) if t not in bounding]
    if stray:
        occ.remove(stray)
        occ.synchronize()
    geo = Geometry(volumes=vols)
    _classify(gmsh, shaft, seat_list, geo)
    return geo


def _classify(gmsh, shaft: Shaft, seat_list, geo: Geometry) -> None:
    L = shaft.length
    tol = 1e-6 * max(s.od for s in shaft.segments)
    seg_x = np.array([s.x0 for s in shaft.segments] + [L])
    od = np.array([s.od for s in shaft.segments])
    idd = np.array([s.id for s in shaft.segments])
    faces = [t for _, t in gmsh.model.getBoundary([(3, v) for v in geo.volumes], oriented=False)]
    groups: dict[str, list[int]] = {"outer": [], "bore": [], "ends": []}
    for s in seat_list:
        groups[s.group] = []
    for ks in shaft.keyseats:
        groups[KEYSEAT + ks.name] = []
        groups[FILLET + ks.name] = []
        groups[FILLET_END + ks.name] = []
        geo.fillet_radius[FILLET + ks.name] = ks.fillet
    steps = [(x, b.fillet) for x, a, b in shaft.steps if b.fillet > 0]
    for i, (_, rho) in enumerate(steps):
        groups[f"{SHOULDER}{i}"] = []
        geo.fillet_radius[f"{SHOULDER}{i}"] = rho

    for f in faces:
        P = _face_samples(gmsh, f)
        x, r = P[:, 0], np.hypot(P[:, 1], P[:, 2])
        k = np.clip(np.searchsorted(seg_x, x, side="right") - 1, 0, len(od) - 1)
        typ = gmsh.model.getType(2, f)
        is_end = typ == "Plane" and (np.all(np.abs(x) < tol) or np.all(np.abs(x - L) < tol))
        if is_end:
            groups["ends"].append(f)
            continue
        on_bore = typ == "Cylinder" and np.all(np.abs(r - idd[k] / 2) < tol) and np.all(idd[k] > 0)
        if on_bore:
            groups["bore"].append(f)
            continue
        groups["outer"].append(f)
        on_od = typ == "Cylinder" and np.all(np.abs(r - od[k] / 2) < tol)
        if on_od:
            for s in seat_list:
                if x.min() >= s.x0 - tol and x.max() <= s.x1 + tol:
                    groups[s.group].append(f)
            continue
        placed = False
        for ks in shaft.keyseats:
            Rk = _outer_radius(shaft, ks.x)
            c, sn = math.cos(ks.angle), math.sin(ks.angle)
            yl, zl = P[:, 1] * c + P[:, 2] * sn, -P[:, 1] * sn + P[:, 2] * c
            xa, xb = keyseat_extent(ks, 2 * Rk)
            m = 1e-3 * ks.width + tol
            if (
                x.min() >= xa - m
                and x.max() <= xb + m
                and np.all(np.abs(zl) <= ks.width / 2 + m)
                and np.all(yl >= Rk - ks.depth - m)
            ):
                groups[KEYSEAT + ks.name].append(f)
                if ks.fillet > 0 and 0.6 / ks.fillet < _max_curvature(gmsh, f) < 1.6 / ks.fillet:
                    groups[FILLET + ks.name].append(f)
                    if typ == "Torus":
                        groups[FILLET_END + ks.name].append(f)
                placed = True
                break
        if placed:
            continue
        for i, (xs, rho) in enumerate(steps):
            if typ != "Plane" and x.min() >= xs - rho - tol and x.max() <= xs + rho + tol:
                groups[f"{SHOULDER}{i}"].append(f)
    for name, tags in groups.items():
        optional = (
            name in ("bore", "ends")
            or name.startswith(FILLET_END)
            or (name.startswith(FILLET) and geo.fillet_radius.get(name, 0) == 0)
        )
        if not tags and not optional:
            raise RuntimeError(f"geometry: no face found for group {name!r}")
    geo.groups = groups


# --------------------------------------------------------------------------- STL
def shaft_and_seats(model_or_shaft):
    if isinstance(model_or_shaft, Model):
        return model_or_shaft.shaft, seats(model_or_shaft), model_or_shaft.material.density
    return model_or_shaft, (), None


def surface_triangles(model_or_shaft, size: float | None = None):
    """Triangulated surface (vertices (n, 3) m, faces (m, 3)) of the solid, from gmsh."""
    shaft, seat_list, _ = shaft_and_seats(model_or_shaft)
    dmin = min(s.od for s in shaft.segments)
    with gmsh_session("shaftfem-stl") as gmsh:
        build(gmsh, shaft, seat_list)
        # 48 chords per circle of the smallest diameter: faceting shrinks the volume by
        # (2π/48)²/6 = 0.29 % of the outer and the bore alike; fillets keep their own edges
        gmsh.option.setNumber("Mesh.MeshSizeMax", size or math.pi * dmin / 48)
        gmsh.option.setNumber("Mesh.Algorithm", 5)  # Delaunay: 2-30x faster than the others here
        gmsh.model.mesh.generate(2)
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        index = np.zeros(int(tags.max()) + 1, dtype=np.int64)
        index[tags.astype(np.int64)] = np.arange(len(tags))
        tris = []
        for _, f in gmsh.model.getBoundary(gmsh.model.getEntities(3), oriented=False):
            _, _, conn = gmsh.model.mesh.getElements(2, abs(f))
            tris.append(index[np.concatenate(conn).astype(np.int64)].reshape(-1, 3))
    tri = np.vstack(_orient_faces(tris))
    return xyz.reshape(-1, 3), tri


def _orient_faces(tris: list[np.ndarray]) -> list[np.ndarray]:
    """Wind every face's triangles consistently with its neighbours.

    gmsh winds each CAD face by its own parametrisation, which OCC does not relate to
    the solid's outside. Two faces sharing a mesh edge are consistent when they run
    through it in opposite directions; a breadth-first walk over the faces flips the
    ones that are not. (The caller then fixes the global sign by the volume's sign.)
    """
    nf = len(tris)
    e_face, e_key, e_dir = [], [], []
    for f, t in enumerate(tris):
        u = t.ravel()
        v = t[:, [1, 2, 0]].ravel()
        e_face.append(np.full(len(u), f))
        e_key.append(np.minimum(u, v) * (1 << 32) + np.maximum(u, v))
        e_dir.append(u < v)
    face, key, fwd = map(np.concatenate, (e_face, e_key, e_dir))
    order = np.argsort(key, kind="stable")
    key, face, fwd = key[order], face[order], fwd[order]
    same = key[1:] == key[:-1]
    a, b = np.nonzero(same)[0], np.nonzero(same)[0] + 1
    cross = face[a] != face[b]
    a, b = a[cross], b[cross]
    adj = [[] for _ in range(nf)]
    for fa, fb, flip in zip(face[a], face[b], fwd[a] == fwd[b]):
        adj[fa].append((fb, flip))
        adj[fb].append((fa, flip))
    flipped = [None] * nf
    for seed in range(nf):
        if flipped[seed] is not None:
            continue
        flipped[seed] = False
        stack = [seed]
        while stack:
            f = stack.pop()
            for g, flip in adj[f]:
                if flipped[g] is None:
                    flipped[g] = flipped[f] ^ flip
                    stack.append(g)
    return [t[:, ::-1] if fl else t for t, fl in zip(tris, flipped)]
