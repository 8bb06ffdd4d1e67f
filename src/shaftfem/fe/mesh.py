"""Second-order (curved P2) tetrahedral mesh of the shaft, refined where the features are.

Element size is driven by the geometry, not by a global number:

- keyseat floor-corner and shoulder fillets: a fraction of the fillet radius, on a
  distance field from the fillet's edges (1D sampling stays cheap along a 45 mm fillet
  of 0.2 mm radius), uniform out to 0.3 radii, then growing linearly;
- keyseat faces (floor, walls): ``keyseat`` × the smallest of depth, half width and the
  ligament left above the bore;
- plain tube: ``plain`` × the wall thickness (od/6 for a solid shaft).

The fraction and the growth rate come from a ladder of rungs; a preset starts at its
rung and steps down while the estimated fillet-zone elements exceed its budget. A fillet
whose length is hundreds of radii (a 0.2 mm floor radius along a 45 mm keyseat) thus
costs what the time budget allows, and ``info`` says which rung was used: peaks at
fillets are as accurate as that rung (LADDER's comment), torsion peaks of thin
ligaments far less sensitive than bending peaks.

Distance → Threshold fields combined with Min form the background mesh, with every other
size source switched off (FE-NOTES). Nodes, 10-node tets and the 6-node triangles of each
physical group are read straight from the gmsh API: scikit-fem's meshio reader drops the
tags of second-order meshes.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

import shaftfem.fe.geometry as G
import shaftfem.fe.memory as memory
from shaftfem.model import Model, Shaft, interrupts
from shaftfem.model.hooks import checkpoint


class FoldedMesh(RuntimeError):
    """The curved mesh keeps folded elements after their mid-edge nodes were straightened."""


@dataclass(frozen=True)
class Preset:
    """A mesh density.

    rung: the finest entry of :data:`LADDER` (fillet size / fillet radius, grading) it
    tries; budget: the fillet-zone elements it may spend (estimated by
    :func:`fillet_elements`); it steps down the ladder until the estimate fits. keyseat:
    size at keyseat faces / min(depth, width/2, ligament); plain: size in plain tube /
    wall thickness (od/6 solid); zone: uniform fillet size out to zone × radius;
    end_rung: the coarsest rung for the toroidal ends of keyseat fillets (the bending
    peak of an end-milled keyseat sits there, the torsion peak along the floor); fixed:
    a rung to use along the fillets regardless of the budget (convergence studies).
    """

    rung: int
    budget: float
    keyseat: float
    plain: float
    zone: float = 0.3
    end_rung: int = 2  # keyseat fillet ends (tori) at least this fine, not finer than ``rung``
    fixed: int | None = None  # use this rung along the fillets whatever the budget (studies)
    tolerance: float = 0.0  # stated: fillet peaks within this fraction of the fine preset's
    refine: float = 1.0  # fillet sizes (along and at the ends) divided by this, grading kept:
    #                         the geometric sequence of a convergence study (local refinement)


# (element size at a fillet / its radius, size growth per unit distance), finest first.
LADDER = ((0.35, 0.25), (0.5, 0.3), (0.6, 0.4), (0.8, 0.6), (1.0, 0.8), (1.3, 1.0))

# Stated tolerance of each preset: its fillet peaks against the fine preset's. Measured
# (benchmarks/README.md): Peterson's keyseat, default = rung 1/1 vs fine 0/0: Kt +1.6 %,
# Kts -0.6 %, von Mises -2 %; the CVT axle (0.2 mm floor radii along 45 mm keyseats),
# default = 4/2 vs fine 3/2: every keyseat peak of every case within 2.6 % with the hubs'
# torque on their seats, within 6.5 % with it entering through the keys' flanks (those
# peaks grow with refinement: --mesh converged), the torque passing a keyseat within
# 2.7 %; coarse 5/3 within 8.5 %. Plain sections are within 1 % (default: 0.51 % at worst).
PRESETS = {
    "coarse": Preset(rung=3, budget=25e3, keyseat=1.0, plain=2.0, tolerance=0.12),
    "default": Preset(rung=1, budget=90e3, keyseat=1.0, plain=2.0, tolerance=0.07),
    "fine": Preset(rung=0, budget=300e3, keyseat=0.6, plain=1.0, tolerance=0.0),
}

# elements ≈ FILLET_ELEMENTS · L / (g² · h) around a fillet edge of length L graded at g
# from size h (a line source; fitted to the meshes above within a factor 1.5)
FILLET_ELEMENTS = 15.0


def fillet_elements(length: float, h: float, grading: float) -> float:
    """Estimated tets around a fillet edge of ``length`` (m) meshed at h (m), grading g."""
    return FILLET_ELEMENTS * length / (grading**2 * h)


# gmsh element types
TET10, TRI6 = 11, 9
# gmsh's 10-node tet puts node 8 on edge 2-3 and node 9 on edge 1-3; scikit-fem (like VTK
# and CalculiX's C3D10) orders the edges 01, 12, 02, 03, 13, 23
GMSH_TO_SKFEM_TET10 = np.array([0, 1, 2, 3, 4, 5, 6, 7, 9, 8])


@dataclass
class ShaftMesh:
    """A P2 mesh: nodes (n, 3) m; tets (nel, 10) in scikit-fem node order; groups: physical
    surface name -> (nf, 6) node indices of its 6-node triangles; info: sizes, quality,
    timings (s)."""

    nodes: np.ndarray
    tets: np.ndarray
    groups: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)


def refinement_levels(info: dict, levels: int = 3, ratio: float = 2**0.5, base: Preset | None = None) -> list[Preset]:
    """The presets of a local convergence study around a mesh made with ``info``
    (:attr:`ShaftMesh.info`) from preset ``base`` (default: the named preset of ``info``): level k
    keeps its rungs (so its grading) and every size away from the fillets, and divides the fillet
    sizes by ratio^k."""
    base = base or PRESETS[info["preset"]]
    return [replace(base, fixed=info["rung"], refine=ratio**k, budget=math.inf) for k in range(levels)]


def plain_size(shaft: Shaft) -> float:
    """About the wall thickness (m): the smallest wall, or od/6 for solid segments."""
    return min((s.od - s.id) / 2 if s.id > 0 else s.od / 6 for s in shaft.segments)


def keyseat_size(shaft: Shaft, ks) -> float:
    """Smallest section dimension at a keyseat (m): depth, half width, ligament above the bore."""
    seg = shaft.segment_at(ks.x)
    dims = [ks.depth, ks.width / 2]
    if seg.id > 0:
        dims.append(seg.od / 2 - ks.depth - seg.id / 2)
    return min(dims)


def _curves_of(gmsh, faces) -> list[int]:
    return sorted({abs(c) for f in faces for _, c in gmsh.model.getBoundary([(2, f)], oriented=False)})


def _threshold(gmsh, size_min, size_max, dist_min, grading, curves, sampling):
    """Size size_min out to dist_min from the curves, then growing by ``grading`` per unit
    distance up to size_max (no effect beyond)."""
    fld = gmsh.model.mesh.field
    d = fld.add("Distance")
    fld.setNumbers(d, "CurvesList", curves)
    fld.setNumber(d, "Sampling", int(sampling))
    t = fld.add("Threshold")
    fld.setNumber(t, "InField", d)
    fld.setNumber(t, "SizeMin", size_min)
    fld.setNumber(t, "SizeMax", size_max)
    fld.setNumber(t, "DistMin", dist_min)
    fld.setNumber(t, "DistMax", dist_min + max(size_max - size_min, 0.0) / grading)
    fld.setNumber(t, "StopAtDistMax", 1)
    return t


def _curve_length(gmsh, c: int) -> float:
    return gmsh.model.occ.getMass(1, c)


def _fillets(gmsh, geo: G.Geometry) -> list[tuple[str, float, list[int], float, bool]]:
    """(group, radius, edge curves, path length, is an end) of every keyseat fillet, its
    toroidal ends, and every shoulder fillet."""
    out = []
    for name, rho in geo.fillet_radius.items():
        if rho <= 0 or not geo.groups.get(name):
            continue
        parts = [(name, False)]
        if name.startswith(G.FILLET):
            end = G.FILLET_END + name[len(G.FILLET) :]
            if geo.groups.get(end):
                parts.append((end, True))
        for group, is_end in parts:
            curves = _curves_of(gmsh, geo.groups[group])
            # a fillet strip is bounded by its two tangent edges (plus short end arcs)
            length = 0.5 * sum(_curve_length(gmsh, c) for c in curves)
            out.append((group, rho, curves, length, is_end))
    return out


def _rungs(preset: Preset, rung: int) -> tuple[int, int]:
    """(rung of fillets, rung of keyseat-fillet ends) when the preset uses ``rung``."""
    return rung, max(preset.rung, min(rung, preset.end_rung))


def choose_rung(preset: Preset, fillets) -> tuple[int, float]:
    """First rung from ``preset.rung`` down whose estimated fillet elements fit the budget."""
    ks = [preset.fixed] if preset.fixed is not None else range(preset.rung, len(LADDER))
    for k in ks:
        est = 0.0
        for _, rho, _, L, is_end in fillets:
            f, g = LADDER[_rungs(preset, k)[is_end]]
            est += fillet_elements(L, f * rho, g)
        if est <= preset.budget or preset.fixed is not None:
            return k, est
    return len(LADDER) - 1, est


def size_fields(gmsh, shaft: Shaft, geo: G.Geometry, preset: Preset) -> dict:
    """Install the background size field; returns the sizes chosen (m) and the ladder rung."""
    h_plain = preset.plain * plain_size(shaft)
    fillets = _fillets(gmsh, geo)
    rung, est = choose_rung(preset, fillets)
    frac, grading = LADDER[rung]
    specs: dict[tuple, list] = {}  # (size, dist_min, grading) -> [curves, sampling]

    def add(size, dist_min, g, curves):
        length = max(_curve_length(gmsh, c) for c in curves)
        entry = specs.setdefault((size, dist_min, g), [set(), 0])
        entry[0].update(curves)
        entry[1] = max(entry[1], math.ceil(length / (0.5 * size)) + 2)

    h_key = {}
    for ks in shaft.keyseats:
        h_k = min(preset.keyseat * keyseat_size(shaft, ks), h_plain)
        h_key[ks.name] = h_k
        add(h_k, 0.0, grading, _curves_of(gmsh, geo.groups[G.KEYSEAT + ks.name]))
    for name, rho, curves, _, is_end in fillets:
        f, g = LADDER[_rungs(preset, rung)[is_end]]
        ks_name = name.split(":", 1)[1]
        cap = h_key.get(ks_name, h_plain) if not name.startswith(G.SHOULDER) else h_plain
        add(min(f * rho / preset.refine, cap), preset.zone * rho, g, curves)
    # one Distance/Threshold pair per distinct size: identical keyseats share one, which
    # keeps the size-field evaluation (gmsh queries it for every point it inserts) cheap
    fields = [
        _threshold(gmsh, size, h_plain, d0, g, sorted(curves), samp) for (size, d0, g), (curves, samp) in specs.items()
    ]
    fld = gmsh.model.mesh.field
    if fields:
        m = fld.add("Min")
        fld.setNumbers(m, "FieldsList", fields)
        fld.setAsBackgroundMesh(m)
    gmsh.option.setNumber("Mesh.MeshSizeMax", h_plain)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.0)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    end = _rungs(preset, rung)[1]
    return {
        "h_plain": h_plain,
        "rung": rung,
        "fillet_h_over_r": frac,
        "grading": grading,
        "fillets": fillets,
        "budget_limited": bool(fillets) and preset.fixed is None and rung > preset.rung,
        "end_rung": end,
        "end_fillet_h_over_r": LADDER[end][0],
        "fillet_elements_estimate": est,
        "refine": preset.refine,
    }


def dof_estimates(shaft: Shaft, fillets, refines=(1.0,), custom: Preset | None = None) -> dict:
    """DOFs each preset would give this shaft, estimated from its budget before meshing
    (fe.memory: tets from the fillet-zone estimate of the rung the preset would choose and the
    surface at its plain size), by preset name; and for each refinement factor r != 1 of a
    convergence study ("refine <r>": the default preset's rung, fillet sizes divided by r).
    ``fillets``: :func:`size_fields`' list; ``custom``: also this preset's ("custom")."""
    area = memory.surface_area(shaft)

    def dofs(p: Preset) -> float:
        est = choose_rung(p, fillets)[1] * p.refine
        return 3 * memory.NODES_PER_TET * memory.tets_estimate(est, area, p.plain * plain_size(shaft))

    out = {name: dofs(p) for name, p in PRESETS.items()}
    base = PRESETS["default"]
    rung = choose_rung(base, fillets)[0]
    for r in refines:
        if r != 1.0:
            out[memory.refine_key(r)] = dofs(replace(base, fixed=rung, refine=r, budget=math.inf))
    if custom is not None:
        out["custom"] = dofs(custom)
    return out


def distinct_nodes(idx) -> np.ndarray:
    """The distinct values of an array of node indices (non-negative integers, any shape),
    sorted: ``np.unique``'s answer, from a mask over the index range instead of a sort (0.003 s
    against 0.24 s for the 980k tet nodes of the CVT axle).

    >>> distinct_nodes(np.array([[5, 2], [2, 0]]))
    array([0, 2, 5])
    """
    idx = np.asarray(idx).ravel()
    if not idx.size:
        return np.zeros(0, dtype=np.int64)
    seen = np.zeros(int(idx.max()) + 1, dtype=bool)
    seen[idx] = True
    return np.flatnonzero(seen)


def _read(gmsh, geo: G.Geometry) -> tuple[np.ndarray, np.ndarray, dict]:
    """Nodes (used by the tets only), tets in scikit-fem order, 6-node triangles per group."""
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    xyz = xyz.reshape(-1, 3)
    _, enodes = gmsh.model.mesh.getElementsByType(TET10)
    enodes = enodes.astype(np.int64).reshape(-1, 10)
    used = distinct_nodes(enodes)
    index = np.full(int(tags.max()) + 1, -1, dtype=np.int64)
    index[used] = np.arange(len(used))
    pos = np.zeros(int(tags.max()) + 1, dtype=np.int64)
    pos[tags.astype(np.int64)] = np.arange(len(tags))
    nodes = xyz[pos[used]]
    tets = index[enodes][:, GMSH_TO_SKFEM_TET10]
    groups = {}
    for name, faces in geo.groups.items():
        tri = [gmsh.model.mesh.getElementsByType(TRI6, f)[1] for f in faces]
        tri = np.concatenate(tri).astype(np.int64) if tri else np.zeros(0, dtype=np.int64)
        groups[name] = index[tri].reshape(-1, 6)
    return nodes, tets, groups


# gmsh's minSJ of a P2 tet is its curved Jacobian relative to the straight-sided one
# (1 for every straight tet): below this the curving folds the element so far that its
# nodal stresses blow up (a 0.007 one read 1479 MPa at a 4 mm keyseat), so it is
# straightened.
MIN_SCALED_JACOBIAN = 0.2
# mid-edge nodes of gmsh's 10-node tet and the vertices of their edges
_GMSH_EDGES = ((4, 0, 1), (5, 1, 2), (6, 2, 0), (7, 3, 0), (8, 2, 3), (9, 1, 3))


def _straighten(gmsh, elements) -> list[int]:
    """Move the mid-edge nodes of folded curved tets back to their edge midpoints.

    Curving a small tet onto a 0.2 mm fillet can fold it; gmsh's own high-order
    optimiser can abort the process (an uncaught C++ exception), so the few folded
    elements are made straight-sided instead: their boundary edges become chords, a
    sag of h²/(8r), 0.025 mm for 0.2 mm elements on a 0.2 mm fillet. Returns the tags of
    the nodes moved.
    """
    moved = []
    for e in elements:
        _, nodes, _, _ = gmsh.model.mesh.getElement(int(e))
        xyz = [np.asarray(gmsh.model.mesh.getNode(int(n))[0]) for n in nodes]
        for k, a, b in _GMSH_EDGES:
            mid = (xyz[a] + xyz[b]) / 2
            if np.linalg.norm(xyz[k] - mid) > 0:
                gmsh.model.mesh.setNode(int(nodes[k]), list(mid), [])
                moved.append(int(nodes[k]))
    return moved


def generate(model_or_shaft, preset: str | Preset = "default", progress=None, before_volume=None) -> ShaftMesh:
    """Mesh the shaft (with its seats when a Model is given) with curved P2 tets.

    ``preset``: a name of :data:`PRESETS` or a :class:`Preset`. ``before_volume(shaft,
    fillets)``: called once the sizes are chosen, before any mesh is made (the memory guard,
    fe.memory; it may raise). Raises ValueError on an unknown preset and RuntimeError when
    curved elements stay folded (minimum scaled Jacobian below MIN_SCALED_JACOBIAN) after
    straightening.
    """
    if isinstance(preset, Preset):
        p, preset = preset, "custom"
    elif preset in PRESETS:
        p = PRESETS[preset]
    else:
        raise ValueError(f"unknown mesh preset {preset!r} (coarse, default, fine)")
    if p.refine < 1.0:
        raise ValueError(f"mesh refine factor {p.refine} is below 1")
    say = progress or (lambda msg: None)
    shaft = model_or_shaft.shaft if isinstance(model_or_shaft, Model) else model_or_shaft
    seat_list = G.seats(model_or_shaft) if isinstance(model_or_shaft, Model) else ()
    timings = {}
    with G.gmsh_session("shaftfem-mesh") as gmsh:
        t0 = time.perf_counter()
        geo = G.build(gmsh, shaft, seat_list)
        for name, faces in geo.groups.items():
            gmsh.model.addPhysicalGroup(2, faces, name=name)
        gmsh.model.addPhysicalGroup(3, geo.volumes, name="shaft")
        sizes = size_fields(gmsh, shaft, geo, p)
        if before_volume is not None:
            before_volume(shaft, sizes["fillets"])
        h_plain = sizes["h_plain"]
        timings["geometry"] = time.perf_counter() - t0
        say(
            f"meshing ({preset}: {h_plain * 1e3:.2g} mm in plain tube, "
            f"{sizes['fillet_h_over_r']:g} x fillet radius at fillets)"
        )
        t0 = time.perf_counter()
        gmsh.option.setNumber("Mesh.Algorithm", 5)  # 2D Delaunay: fastest on long cylinders
        gmsh.option.setNumber("Mesh.Algorithm3D", 10)  # HXT
        gmsh.option.setNumber("Mesh.Optimize", 1)
        gmsh.option.setNumber("Mesh.OptimizeThreshold", 0.2)  # 3x faster than 0.3, same worst elements
        gmsh.option.setNumber("Mesh.ElementOrder", 1)
        # the size field is integrated along every curve to this precision: 1e-6 gives the same
        # 1D mesh as the default 1e-9 in a fraction of its time
        gmsh.option.setNumber("Mesh.LcIntegrationPrecision", 1e-6)
        checkpoint("fe:meshing")
        # seconds inside gmsh: run where a signal still stops the command (model.interrupts)
        interrupts.blocking(gmsh.model.mesh.generate, 3)
        timings["mesh_linear"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        gmsh.option.setNumber("Mesh.SecondOrderLinear", 0)  # curved: new nodes on the CAD surface
        interrupts.blocking(gmsh.model.mesh.setOrder, 2)
        etags, enodes = gmsh.model.mesh.getElementsByType(TET10)
        q = np.asarray(gmsh.model.mesh.getElementQualities(etags, "minSJ"))
        straightened = 0
        for _ in range(6):
            bad = etags[q < MIN_SCALED_JACOBIAN]
            if not len(bad):
                break
            moved = _straighten(gmsh, bad)
            straightened += len(moved)
            # only the tets with a moved node change: their qualities again, not all 98k
            hit = np.isin(enodes.reshape(len(etags), -1), moved).any(axis=1)
            q[hit] = gmsh.model.mesh.getElementQualities(etags[hit], "minSJ")
        if straightened:
            say(f"{straightened} mid-edge nodes of folded curved elements straightened")
        timings["mesh_order2"] = time.perf_counter() - t0
        if q.min() < MIN_SCALED_JACOBIAN:
            raise FoldedMesh(
                f"mesh has {int((q < MIN_SCALED_JACOBIAN).sum())} folded elements (min scaled Jacobian {q.min():.3g})"
            )
        gamma = float(np.min(gmsh.model.mesh.getElementQualities(etags, "gamma")))
        t0 = time.perf_counter()
        nodes, tets, groups = _read(gmsh, geo)
        timings["mesh_read"] = time.perf_counter() - t0
    info = {
        "preset": preset,
        "h_plain_mm": h_plain * 1e3,
        "rung": sizes["rung"],
        "fillet_h_over_r": sizes["fillet_h_over_r"],
        "grading": sizes["grading"],
        "end_rung": sizes["end_rung"],
        "end_fillet_h_over_r": sizes["end_fillet_h_over_r"],
        "budget_limited": sizes["budget_limited"],
        "peak_tolerance": p.tolerance,
        "fillet_elements_estimate": sizes["fillet_elements_estimate"],
        "refine": sizes["refine"],
        "nodes": int(len(nodes)),
        "elements": int(len(tets)),
        "order": 2,
        "min_scaled_jacobian": float(q.min()),
        "min_gamma": gamma,
        "scaled_jacobian_p01": float(np.quantile(q, 0.001)),
        "straightened_nodes": straightened,
        "fillet_radius": dict(geo.fillet_radius),
        "timings": timings,
    }
    say(f"mesh: {len(tets)} P2 tets, {len(nodes)} nodes, min scaled Jacobian {q.min():.2f}")
    return ShaftMesh(nodes=nodes, tets=tets, groups=groups, info=info)
