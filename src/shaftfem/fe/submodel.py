"""Feature submodels: a local 3D model around each keyed hub and shoulder, cut where the shaft is a beam.

A keyseat's or a shoulder's peak depends on the few diameters around it; the rest of the shaft only
passes it a beam's section forces. A submodel is the shaft between two cuts (:func:`windows`), each
at least ``CUT_FEATURE_D`` diameters from the features it holds (Saint-Venant: a self-equilibrated
difference between the real and the applied cut traction decays within about one diameter) and at
least ``CUT_SEAT_D`` diameters from any seat, step or bore change (the field at the cut is beam-like:
:func:`cut_checks` compares the global FE with the closed form there). It is loaded by

- the seats inside it, with the global model's patterns (hubs, their keys' flanks or contact),
- the bearings inside it, their pattern times the global FE's reaction (exact for any number of
  supports, the global FE having found the redundant ones),
- on each cut face, the section forces of the part left out: the resultant of that part's loads and
  reactions, at the cut, as the Saint-Venant tractions of a beam (uniform axial and shear stress,
  linear bending stress, torsion shear proportional to the radius), solved on the mesh's facets so
  that the resultant is exact (:func:`cut_tractions`).

Every unit load of the global model (load name, component) is one self-equilibrated right-hand side
of the submodel, solved free-free (fe.linsolve, no supports: the rigid-body part is removed). A
submodel thus has the global field's columns, and its nodes' stresses replace the global ones inside
its ``zone`` (the features plus ``ZONE_D`` diameters, :func:`patch`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

import shaftfem.fe.geometry as G
import shaftfem.fe.memory as memory
import shaftfem.fe.mesh as M
from shaftfem.fe.assembly import (
    Faces,
    FEMesh,
    facet_quad,
    from_shaft_mesh,
    load_vector,
    rigid_modes,
    solve_pattern,
    stiffness,
)
from shaftfem.fe.crosscheck import closed_form_with_shear, ring_von_mises
from shaftfem.fe.field import FEField
from shaftfem.fe.flank import start_contact
from shaftfem.fe.linsolve import solve_constrained, start_analysis
from shaftfem.fe.system import unit_fields, unit_load_columns
from shaftfem.model import Case, Model, Segment, Shaft

CUT_FEATURE_D = 2.0  # cut at least this many diameters from a feature of the submodel
CUT_SEAT_D = 1.0  # ... and this many from any seat, step or bore change (a beam-like section)
ZONE_D = 1.0  # a submodel's stresses count out to this many diameters beyond its features

UNIT = {"Fx": (1.0, 0.0, 0.0, 0.0), "Fy": (0.0, 1.0, 0.0, 0.0), "Fz": (0.0, 0.0, 1.0, 0.0), "T": (0.0, 0.0, 0.0, 1.0)}
UNIT["T-"] = (0.0, 0.0, 0.0, -1.0)  # a keyed hub's torque through its other flank (fe.flank)


@dataclass(frozen=True)
class Window:
    """One submodel: the shaft between x0 and x1 (m), its stresses used over ``zone`` (m, m); the
    ``features`` it holds (keyseat names, "shoulder <x mm>") and ``d`` the diameter its cuts are
    measured in. ``cuts``: the x of each cut face (a shaft end is not a cut)."""

    name: str
    x0: float
    x1: float
    zone: tuple[float, float]
    features: tuple[str, ...]
    d: float
    cuts: tuple[float, ...]


def _features(shaft: Shaft) -> list[tuple[str, float, float, float]]:
    """(name, x from, x to, od) of each keyseat (run-outs included) and each shoulder."""
    out = []
    for ks in shaft.keyseats:
        od = shaft.segment_at(ks.x).od
        a, b = G.keyseat_extent(ks, od)
        out.append((ks.name, a, b, od))
    for x, left, right in shaft.steps:
        r = right.fillet if right.od > left.od else left.fillet
        out.append((f"shoulder {x * 1e3:g} mm", x - r, x + r, max(left.od, right.od)))
    return out


def _disturbances(model: Model) -> list[tuple[float, float]]:
    """x bands (m) where the section is not a beam's: seats, segment ends (steps and bore changes)."""
    bands = [(s.x0, s.x1) for s in G.seats(model)]
    bands += [(s.x0, s.x0) for s in model.shaft.segments[1:]]
    return bands


def cut_position(x: float, side: int, d: float, bands, L: float) -> float:
    """A cut at x (m) moved outward (side -1: to smaller x) until it is CUT_SEAT_D·d clear of every
    band (x from, x to) of ``bands``, within the shaft [0, L].

    A cut 2 D = 64 mm left of the CVT axle's sprocket keyseat (177.5 mm) lands in the bearing seat
    [115, 135] mm: it moves to 115 - 32 = 83 mm, which is 63 mm from the wheel seat [0, 20] mm.

    >>> round(cut_position(0.1135, -1, 0.032, [(0.0, 0.02), (0.115, 0.135)], 0.88), 6)
    0.083
    """
    gap = CUT_SEAT_D * d
    for _ in range(len(bands) + 1):
        hit = [b for b in bands if b[0] - gap < x < b[1] + gap]
        if not hit:
            break
        x = min(b[0] for b in hit) - gap if side < 0 else max(b[1] for b in hit) + gap
    return min(max(x, 0.0), L)


def windows(model: Model) -> list[Window]:
    """The submodels of a model: each feature (keyseat, shoulder) with cuts CUT_FEATURE_D diameters
    out, moved clear of seats (:func:`cut_position`); features whose windows overlap share one."""
    L = model.shaft.length
    bands = _disturbances(model)
    spans = []
    for name, a, b, od in sorted(_features(model.shaft), key=lambda f: f[1]):
        x0 = cut_position(a - CUT_FEATURE_D * od, -1, od, bands, L)
        x1 = cut_position(b + CUT_FEATURE_D * od, +1, od, bands, L)
        if spans and x0 < spans[-1][2]:  # overlapping windows: one submodel
            n, s0, s1, fa, fb, d = spans[-1]
            spans[-1] = (n + [name], s0, max(s1, x1), min(fa, a), max(fb, b), max(d, od))
        else:
            spans.append(([name], x0, x1, a, b, od))
    out = []
    for names, x0, x1, a, b, d in spans:
        z0 = 0.0 if x0 <= 0.0 else max(x0, a - ZONE_D * d)
        z1 = L if x1 >= L else min(x1, b + ZONE_D * d)
        cuts = tuple(x for x in (x0, x1) if 0.0 < x < L)
        out.append(Window(", ".join(names), x0, x1, (z0, z1), tuple(names), d, cuts))
    return out


# --------------------------------------------------------------------------- the clipped model


def clip(model: Model, w: Window) -> Model:
    """The model of the shaft between w.x0 and w.x1, shifted to start at x = 0: its segments,
    keyseats, loads (every case) and supports inside the window, ends included (a window that
    reaches a shaft end keeps a bearing or load put there; a cut is never at one); keys of its
    keyseats."""
    x0, x1 = w.x0, w.x1
    segs = []
    for s in model.shaft.segments:
        a, b = max(s.x0, x0), min(s.x1, x1)
        if b > a:
            segs.append(Segment(a - x0, b - a, s.od, s.id, s.fillet if s.x0 > x0 else 0.0))
    kss = tuple(replace(k, x=k.x - x0) for k in model.shaft.keyseats if x0 <= k.x <= x1)
    shaft = Shaft(model.shaft.name, tuple(segs), kss, model.shaft.source)
    inside = {k.name for k in kss}
    cases = {
        n: Case(c.name, tuple(replace(ld, x=ld.x - x0) for ld in c.loads if x0 <= ld.x <= x1), c.description)
        for n, c in model.cases.items()
    }
    sups = tuple(replace(s, x=s.x - x0) for s in model.supports if x0 <= s.x <= x1)
    keys = tuple(k for k in model.keys if set(k.keyseats) <= inside)
    return replace(model, shaft=shaft, cases=cases, supports=sups, keys=keys)


# --------------------------------------------------------------------------- cut loads


def outside_resultant(model: Model, glob: FEField, key: tuple, x_cut: float, side: int) -> np.ndarray:
    """(Fx, Fy, Fz, Mx, My, Mz) about (x_cut, 0, 0) of the loads and reactions of unit load ``key``
    beyond the cut (side -1: at x < x_cut, +1: at x > x_cut): what that part puts on the cut face."""
    name, comp = key
    load_x = next(ld.x for c in model.cases.values() for ld in c.loads if ld.name == name)
    forces = [(load_x, np.asarray(UNIT[comp]))]
    forces += [(s.x, np.asarray(glob.unit_reaction[key][s.name])) for s in model.supports]
    out = np.zeros(6)
    for x, (fx, fy, fz, t) in forces:
        if (x - x_cut) * side <= 0:
            continue
        arm = x - x_cut
        out += (fx, fy, fz, t, -arm * fz, arm * fy)  # moment of a force on the axis: (x - x_cut) e_x × F
    return out


def cut_basis(q) -> list[np.ndarray]:
    """Saint-Venant tractions on a cut face (3, nf, nq): uniform axial, linear bending about z and
    y, uniform shear in y and z, torsion proportional to the radius."""
    _, y, z = q.x
    one, zero = np.ones_like(y), np.zeros_like(y)
    vec = np.stack
    return [
        vec([one, zero, zero]),
        vec([y, zero, zero]),
        vec([z, zero, zero]),
        vec([zero, one, zero]),
        vec([zero, zero, one]),
        vec([zero, -z, y]),
    ]


def end_faces(fm: FEMesh, x: float, tol: float) -> Faces:
    """The facets of the mesh's "ends" group at x (m, within tol)."""
    elem, local = fm.groups["ends"]
    xs = fm.nodes[fm.face_nodes(fm.groups["ends"])][:, :, 0].mean(axis=1)
    sel = np.abs(xs - x) <= tol
    return Faces(elem[sel], local[sel])


def cut_loads(fm: FEMesh, x_cut: float) -> np.ndarray:
    """(ndofs, 6) nodal forces of the Saint-Venant tractions (:func:`cut_basis`) on the end face at
    x_cut whose resultant about (x_cut, 0, 0) is exactly a unit Fx, Fy, Fz, Mx, My, Mz: a section
    force's load on the face is this times it (the tractions are linear in the resultant)."""
    q = facet_quad(fm, end_faces(fm, x_cut, 1e-9 + 1e-6 * max(1.0, abs(x_cut))))
    basis = cut_basis(q)
    return np.column_stack([load_vector(fm, q, solve_pattern(q, basis, e, x_cut)) for e in np.eye(6)])


# --------------------------------------------------------------------------- the local solve


@dataclass
class Submodel:
    """A window's local field (global x), the mesh preset it was solved on and its facts."""

    window: Window
    field: FEField
    preset: M.Preset
    info: dict


def first_level(w: Window, wins: list[Window]) -> M.Preset:
    """The default preset for window ``w`` with the default budget of fillet elements shared by the
    windows in proportion to their features: the rung the whole shaft's default mesh would take, so
    that a submodel's first level is the default mesh around its features, not finer."""
    share = len(w.features) / sum(len(v.features) for v in wins)
    return replace(M.PRESETS["default"], budget=M.PRESETS["default"].budget * share)


def levels(first: Submodel, n: int, ratio: float) -> list[M.Preset]:
    """The presets of a window's convergence study from its first level (fe.mesh.refinement_levels)."""
    return M.refinement_levels(first.field.info, n, ratio, base=first.preset)


def solve(model: Model, glob: FEField, w: Window, preset: M.Preset | str = "default", progress=None) -> Submodel:
    """Mesh and solve one window for every unit load of the global field ``glob`` (free-free)."""
    say = progress or (lambda msg: None)
    t_all = time.perf_counter()
    local = clip(model, w)
    contact = start_contact(local, [s for s in G.seats(local) if s.kind == "hub"])  # beside the meshing
    p = preset if isinstance(preset, M.Preset) else M.PRESETS[preset]
    plan, estimates = memory.Plan("submodel " + w.name, ("custom",)), {}

    def before_volume(shaft, fillets):  # the memory guard (fe.memory), as for the global mesh
        estimates.update(M.dof_estimates(shaft, fillets, custom=p))
        memory.check_before_mesh(model, plan, estimates)

    sm = M.generate(local, p, progress=say, before_volume=before_volume)
    memory.check_before_assembly(model, plan, 3 * len(sm.nodes), estimates)
    fm = from_shaft_mesh(sm)
    mat = model.material
    started = []
    Ku = stiffness(fm, mat.E, mat.nu, on_pattern=lambda *b: started.append(start_analysis(*b)))
    keys = list(glob.unit_stress)
    contact.result()
    inner, quads, pats, _ = unit_load_columns(local, fm, want=set(keys))
    F = np.zeros((fm.ndofs, len(keys)), order="F")
    # the bearings' unit patterns and the cuts' unit section forces, once; each load column combines them
    bearing = {
        (s.name, c): load_vector(fm, quads[G.BEARING + s.name], pats[G.BEARING + s.name][c])
        for s in local.supports
        for c in ("Fx", "Fy", "Fz", "T")
    }
    cuts = [(x, -1 if x == w.x0 else +1, cut_loads(fm, x - w.x0)) for x in w.cuts]
    for j, key in enumerate(keys):
        if key in inner:
            F[:, j] += inner[key]
        for sname, r in glob.unit_reaction[key].items():  # the reactions of the bearings inside
            for c, v in zip(("Fx", "Fy", "Fz", "T"), r):
                if v != 0.0 and (sname, c) in bearing:
                    F[:, j] += v * bearing[(sname, c)]
        for x_cut, side, V in cuts:
            F[:, j] += V @ outside_resultant(model, glob, key, x_cut, side)
    t_asm = time.perf_counter() - t_all
    sol = solve_constrained(Ku, F, None, fm.nodes, analysis=started[0] if started else None, overwrite_F=True)
    del F
    unit_stress, unit_displacement = unit_fields(fm, sol.U, mat.E, mat.nu, keys)
    nodes = fm.nodes.copy()
    nodes[:, 0] += w.x0
    fld = FEField(
        nodes=nodes,
        surface=fm.nodes_of(fm.boundary),
        unit_stress=unit_stress,
        unit_displacement=unit_displacement,
        info={k: sm.info[k] for k in ("preset", "rung", "fillet_h_over_r", "end_fillet_h_over_r", "refine")},
        cells=fm.tets.copy(),
        regions={g: fm.nodes_of(f) for g, f in fm.groups.items()},
    )
    info = {
        "elements": int(len(fm.tets)),
        "dofs": int(fm.ndofs),
        "solver": sol.info["solver"],
        "seconds": time.perf_counter() - t_all,
        "timings": {"mesh_and_assembly": t_asm, **sol.info["timings"]},
    }
    fld.info.update(info)
    return Submodel(w, fld, p, info)


# --------------------------------------------------------------------------- one field


def rigid_fit(d: np.ndarray, modes: np.ndarray) -> np.ndarray:
    """The rigid-body motion (its coefficients on ``modes``, (n, 3, 6): fe.assembly.rigid_modes at
    the points) that fits the displacements ``d`` (n, 3) best (least squares): what a free-free
    submodel's field is moved by to sit in the global model's frame.

    >>> from shaftfem.fe.assembly import rigid_modes
    >>> p = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> d = np.array([1e-3, 0, 0]) + np.cross([0, 0, 1e-4], p - p.mean(axis=0))
    >>> [float(v) + 0.0 for v in rigid_fit(d, rigid_modes(p).reshape(-1, 3, 6)).round(6)]
    [0.001, 0.0, 0.0, 0.0, 0.0, 0.0001]
    """
    coef, *_ = np.linalg.lstsq(modes.reshape(-1, 6), d.ravel(), rcond=None)
    return coef


def _framed(glob: FEField, sub: FEField, zone) -> dict:
    """The submodel's unit displacements moved by the rigid-body motion that best fits the global
    model's at the global nodes inside ``zone`` (compared with their nearest submodel nodes)."""
    from scipy.spatial import cKDTree

    g = np.flatnonzero(_inside(glob.nodes[:, 0], zone))
    _, near = cKDTree(sub.nodes).query(glob.nodes[g])
    R = rigid_modes(sub.nodes).reshape(-1, 3, 6)
    out = {}
    for key, u in sub.unit_displacement.items():
        coef = rigid_fit(glob.unit_displacement[key][g] - u[near], R[near])
        out[key] = u + (R @ coef)
    return out


def _centroid_x(fld: FEField) -> np.ndarray:
    return fld.nodes[np.asarray(fld.cells)[:, :4], 0].mean(axis=1)


def _inside(x: np.ndarray, zone: tuple[float, float]) -> np.ndarray:
    return (x >= zone[0]) & (x <= zone[1])


def patch(glob: FEField, subs: list[Submodel]) -> FEField:
    """One field: the global model's elements outside every submodel's zone and each submodel's
    inside its own (by element centroid), nodes renumbered, regions and surface merged, the
    submodels' displacements in the global frame (:func:`_framed`). Reactions, info: the global's.
    The pieces do not share nodes (the seam at a zone's end is not conforming): the field is for
    the surface's stresses and for drawing, not for another solve."""
    parts = []
    keep_g = np.ones(len(glob.cells), dtype=bool)
    xg = _centroid_x(glob)
    for sm in subs:
        keep_g &= ~_inside(xg, sm.window.zone)
    parts.append((glob, keep_g, glob.unit_displacement))
    for sm in subs:
        parts.append(
            (sm.field, _inside(_centroid_x(sm.field), sm.window.zone), _framed(glob, sm.field, sm.window.zone))
        )
    nodes, cells, surface, regions = [], [], [], {}
    stress = {k: [] for k in glob.unit_stress}
    disp = {k: [] for k in glob.unit_stress}
    offset = 0
    for fld, keep, u in parts:
        c = np.asarray(fld.cells)[keep]
        used = M.distinct_nodes(c)
        new = np.full(len(fld.nodes), -1, dtype=np.int64)
        new[used] = offset + np.arange(len(used))
        nodes.append(fld.nodes[used])
        cells.append(new[c])
        surface.append(new[np.intersect1d(fld.surface, used)])
        for g, idx in fld.regions.items():
            regions.setdefault(g, []).append(new[np.intersect1d(idx, used)])
        for k in stress:
            stress[k].append(fld.unit_stress[k][used])
            disp[k].append(u[k][used])
        offset += len(used)
    info = dict(glob.info)
    return FEField(
        nodes=np.concatenate(nodes),
        surface=np.concatenate(surface),
        unit_stress={k: np.concatenate(v) for k, v in stress.items()},
        unit_displacement={k: np.concatenate(v) for k, v in disp.items()},
        info=info,
        unit_reaction=dict(glob.unit_reaction),
        cells=np.concatenate(cells),
        regions={g: np.concatenate(v) for g, v in regions.items()},
    )


# --------------------------------------------------------------------------- the cut check


@dataclass(frozen=True)
class CutCheck:
    """The global FE's ring von Mises maximum at a cut against the closed form with shear (Pa), and
    ``nominal``: the closed form at the features of the window cut there (its largest), the stress
    an error at the cut is to be judged against (a cut where the shaft carries almost nothing has a
    large relative error of no consequence)."""

    x: float
    case: str
    fe_von_mises: float
    closed_form_von_mises: float
    nominal: float

    @property
    def rel_error(self) -> float | None:
        c = self.closed_form_von_mises
        return self.fe_von_mises / c - 1 if c > 0 else None

    @property
    def error_of_nominal(self) -> float | None:
        """(FE - closed form) at the cut over the window's nominal stress."""
        return (self.fe_von_mises - self.closed_form_von_mises) / self.nominal if self.nominal > 0 else None


def cut_checks(model: Model, statics, glob: FEField, wins: list[Window]) -> list[CutCheck]:
    """Is the shaft a beam where the submodels are cut? The global FE against the closed form
    (fe.crosscheck.closed_form_with_shear) on the outer ring at every cut, every case."""
    feats = {f[0]: 0.5 * (f[1] + f[2]) for f in _features(model.shaft)}
    out = []
    for w in wins:
        for x in w.cuts:
            R = model.shaft.segment_at(x).od / 2
            for name, case in model.cases.items():
                cs = statics.cases[name]
                nominal = max(closed_form_with_shear(model.shaft, cs, feats[f]) for f in w.features)
                fe = ring_von_mises(glob, glob.stress(case), x, R)["vm"]
                out.append(CutCheck(x, name, fe, closed_form_with_shear(model.shaft, cs, x), nominal))
    return out
