"""3D linear elasticity of the shaft with curved P2 tetrahedra: unit-load fields by superposition.

Pipeline: :mod:`shaftfem.fe.mesh` (gmsh) → the P2 mesh and its faces (:mod:`~shaftfem.fe.assembly`)
→ a vectorised element-stiffness kernel (all shape-function gradient products from one batched
matmul, 3x3 node-pair blocks; the same matrix as scikit-fem's generic form, 20x faster) → one
factorisation → one solve per (load name, component) → nodal stresses (strain evaluated
at each element's ten nodes, averaged per node).

Loads and supports (the part that decides whether the stresses can be trusted)
------------------------------------------------------------------------------
Every load and every bearing acts on its seat, the band [x - width/2, x + width/2] of
the outer surface clipped to the shaft, through a traction pattern that is *statically
equivalent, on the discrete mesh, to the point force or torque that beam statics puts
at x*:

- a transverse force F: a radial pressure n̂(n̂·(a + b·(x - x_seat))) - the cosine
  distribution p0·cos θ by which a fitted hub's contact pressure changes under a radial
  load (the force over the seat's projected area), with a, b solved so the resultant
  is exactly F and the moment about the load's x exactly zero (a seat clipped by a
  shaft end therefore carries the force plus the moment of its offset, as a real
  overhung hub does);
- an axial force: a uniform axial shear, corrected linearly in y, z so it has no moment;
- a torque T: a tangential traction proportional to the radius, e_x × (r - r0 - s·b) with
  the small corrections r0, b solved so it has no net force and no transverse moment
  (a keyseat in the seat makes the plain ∫ e_x × r dA a net force otherwise).

Patterns are linear in the load, so the fields of Fy and Fz combine exactly for any
direction (FEField.stress(case, rotate=...)).

A bearing is a *distributing support*: the work-conjugate of its own transverse force
patterns is held at zero (the seat's weighted mean radial displacement, ∫ φ·u dA = 0),
and its reaction is that pattern times a multiplier. It therefore carries exactly a
point reaction at x_bearing and nothing else: no moment, so it does not restrain tilt
(a 20 mm radial spring band clamps the tilt and cut mid-span bending by 17 %, and any
band of springs is a compromise between that and a point support's singularity). The
bearing marked axial (else the first) also holds the mean axial displacement and the
mean spin of its seat, the last two rigid-body modes; with two bearings the supports
are exactly statically determinate, so the FE reactions are the beam statics of the
discrete load patterns, and nothing is over-constrained. More bearings make the shaft
indeterminate; the extra multipliers come from compatibility. Measured on the CVT axle:
reactions equal the beam statics to 1e-9, and the bending stress between the bearings
(x = 623 mm) is within 0.5 % of the closed form.

Solving: the constraints are Lagrange multipliers eliminated with the rigid-body modes.
The stiffness with six pinned DOFs (3-2-1) is factorised once (SPD); every right-hand
side is first equilibrated by its statically admissible reactions, so the pins carry
nothing, and the rigid-body motion and redundant reactions come from a small dense
system. PARDISO (SPD, upper triangle of 3x3 node blocks) when MKL loads and its analysis
predicts a factor that fits in the free memory, else pyamg smoothed aggregation with the
rigid-body modes as near-nullspace inside CG. PARDISO's ordering and symbolic analysis need
the pattern only: they run in a thread from the moment the stiffness's pattern is known,
beside the element kernel and the load patterns (CVT axle, A/B on a busy machine: 1-2.7 s
less for the check).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

import shaftfem.fe.geometry as G
import shaftfem.fe.memory as memory
import shaftfem.fe.mesh as M
from shaftfem.fe.assembly import (
    FEMesh,
    facet_quad,
    from_shaft_mesh,
    load_vector,
    seat_patterns,
    stiffness,
)
from shaftfem.fe.field import COMPONENTS, FEField
from shaftfem.fe.flank import describe, flank_loads, flank_torque_vector, start_contact
from shaftfem.fe.linsolve import Analysis, solve_constrained, start_analysis
from shaftfem.fe.recovery import nodal_stress
from shaftfem.model import Model

# --------------------------------------------------------------------------- the FE run


def _support_of(model: Model):
    sup = list(model.supports)
    axial = [s for s in sup if s.axial]
    return axial[0] if axial else sup[0]


def _load_names(model: Model) -> list:
    names = []
    for case in model.cases.values():
        for ld in case.loads:
            if ld.name not in names:
                names.append(ld.name)
    return names


@dataclass
class FESystem:
    """The assembled problem of a model: everything before the solve.

    Ku: the stiffness's upper block triangle (:func:`assembly.stiffness`); F (ndofs, nrhs): unit
    load vectors, columns ``keys`` (load name, component), column-major (None once
    ``solve_system(keep_loads=False)`` used it); C (m, ndofs): support functionals, rows ``rows``
    (support name, component); quads/patterns: facet quadrature and unit traction patterns of
    each seat group.
    """

    model: Model
    mesh: M.ShaftMesh
    fm: FEMesh
    Ku: sp.bsr_matrix
    F: np.ndarray
    keys: list
    C: np.ndarray
    rows: list
    quads: dict
    patterns: dict
    timings: dict = field(default_factory=dict)
    torque_input: dict = field(default_factory=dict)  # load name -> where its torque enters (text)
    analysis: Analysis | None = None  # PARDISO's analysis of Ku, run while the rest was assembled


def unit_load_columns(model: Model, fm: FEMesh, want=None) -> tuple[dict, dict, dict, dict]:
    """The unit load vectors of a model's loads on mesh ``fm``: {(load name, component): (ndofs,)}
    (a keyed hub's torque through its keys, "T" and "T-", fe.flank; only the keys in ``want`` if
    given), the facet quadrature and unit traction patterns of every seat group, and where each
    torque enters (text). The keyed hubs' contact solutions must have been started (fe.flank)."""
    seat_by = {s.group: s for s in G.seats(model)}
    quads = {g: facet_quad(fm, fm.groups[g]) for g in seat_by}
    pats = {g: seat_patterns(quads[g], seat_by[g].x) for g in seat_by}
    flanks = flank_loads(model, [s for s in seat_by.values() if s.kind == "hub"])
    kq = {
        fl.keyseat.name: facet_quad(fm, fm.groups[G.KEYSEAT + fl.keyseat.name]) for fls in flanks.values() for fl in fls
    }
    cols, torque_input = {}, {}
    for n in _load_names(model):
        g = G.HUB + n
        for c in COMPONENTS:
            if c == "T" and n in flanks:  # through its keys: a field for each sense of the torque
                for side, key in ((+1, "T"), (-1, "T-")):
                    if want is None or (n, key) in want:
                        cols[(n, key)] = flank_torque_vector(fm, flanks[n], kq, quads[g], seat_by[g].x, side)
            elif want is None or (n, c) in want:
                cols[(n, c)] = load_vector(fm, quads[g], pats[g][c])
        if any(ld.name == n and ld.torque != 0 for cs in model.cases.values() for ld in cs.loads):
            torque_input[n] = describe(flanks[n]) if n in flanks else _seat_text(model, seat_by[g])
    return cols, quads, pats, torque_input


def build_system(
    model: Model, mesh: str | M.Preset = "default", progress=None, analyse: bool = True, plan: memory.Plan | None = None
) -> FESystem:
    """Mesh the model and assemble stiffness, unit loads and support functionals. With ``analyse``
    PARDISO orders and analyses the stiffness's pattern in a thread while its values, the load
    patterns and the loads are computed (used by the first :func:`solve_system`).

    The memory guard (fe.memory) runs before meshing and before assembly, for ``plan``: the
    meshes the check still solves, this one first (default: this mesh alone, a named preset);
    it raises :class:`~shaftfem.model.InsufficientMemory` when they cannot fit."""
    say = progress or (lambda msg: None)
    if plan is None:
        plan = memory.Plan.of(mesh if isinstance(mesh, str) else "custom")
    estimates: dict = {}

    def before_volume(shaft, fillets):
        estimates.update(
            M.dof_estimates(shaft, fillets, plan.refines(), custom=mesh if isinstance(mesh, M.Preset) else None)
        )
        memory.check_before_mesh(model, plan, estimates)

    t_c = time.perf_counter()
    contact = start_contact(model, [s for s in G.seats(model) if s.kind == "hub"])  # beside the meshing
    t_c = time.perf_counter() - t_c
    sm = M.generate(model, mesh, progress=say, before_volume=before_volume)
    memory.check_before_assembly(model, plan, 3 * len(sm.nodes), estimates)
    timings = {
        "geometry": sm.info["timings"]["geometry"],
        "mesh": sum(v for k, v in sm.info["timings"].items() if k != "geometry"),
    }
    mat = model.material
    t0 = time.perf_counter()
    fm = from_shaft_mesh(sm)
    say(f"assembling {fm.ndofs} DOFs")
    started = []
    Ku = stiffness(fm, mat.E, mat.nu, on_pattern=(lambda *b: started.append(start_analysis(*b))) if analyse else None)
    t_w = time.perf_counter()
    contact.result()
    timings["key_contact"] = t_c + time.perf_counter() - t_w  # the section meshes and the wait for the solve
    columns, quads, pats, torque_input = unit_load_columns(model, fm)
    keys = list(columns)
    F = np.empty((fm.ndofs, len(keys)), order="F")  # column-major: the solver's right-hand sides
    for j, key in enumerate(keys):
        F[:, j] = columns.pop(key)
    rows, row_names = [], []
    ax = _support_of(model)
    for s in model.supports:
        g = G.BEARING + s.name
        for c in ["Fy", "Fz"] + (["Fx", "T"] if s is ax else []):
            rows.append(load_vector(fm, quads[g], pats[g][c]))
            row_names.append((s.name, c))
    timings["assembly"] = time.perf_counter() - t0
    return FESystem(
        model,
        sm,
        fm,
        Ku,
        F,
        keys,
        np.vstack(rows),
        row_names,
        quads,
        pats,
        timings,
        torque_input,
        started[0] if started else None,
    )


def unit_fields(fm: FEMesh, U: np.ndarray, E: float, nu: float, keys: list) -> tuple[dict, dict]:
    """{key: (N, 6) nodal stress} and {key: (N, 3) displacement} of the solved unit loads U (ndofs,
    len(keys)): one contiguous block per load, views of one array each (fe.recovery.nodal_stress)."""
    St = np.ascontiguousarray(nodal_stress(fm, U, E, nu).transpose(2, 0, 1))
    Ut = np.ascontiguousarray(U.T).reshape(len(keys), fm.N, 3)
    return {k: St[i] for i, k in enumerate(keys)}, {k: Ut[i] for i, k in enumerate(keys)}


def solve_system(system: FESystem, solver: str = "auto", progress=None, keep_loads: bool = True) -> FEField:
    """Factor once, solve every unit load, recover nodal stresses and reactions. ``keep_loads``
    False: the unit loads ``system.F`` become the solver's right-hand sides (overwritten; None
    afterwards), one copy of them less at the factor's peak of memory (:func:`run` does this)."""
    say = progress or (lambda msg: None)
    model, fm, sm, keys = system.model, system.fm, system.mesh, system.keys
    mat = model.material
    timings = dict(system.timings)
    say(f"solving {len(keys)} unit loads")
    analysis, system.analysis = system.analysis, None  # one factorisation per analysis
    F = system.F
    if not keep_loads:
        system.F = None
    sol = solve_constrained(
        system.Ku, F, system.C, fm.nodes, solver=solver, analysis=analysis, overwrite_F=not keep_loads
    )
    del F
    timings["factor"] = sol.info["timings"]["factor"]
    timings["solve"] = sol.info["timings"]["solve"]
    t0 = time.perf_counter()
    say("recovering stresses")
    unit_stress, unit_displacement = unit_fields(fm, sol.U, mat.E, mat.nu, keys)
    timings["stress"] = time.perf_counter() - t0
    N = fm.N
    unit_reaction = {}
    for k, key in enumerate(keys):
        reac = {s.name: np.zeros(4) for s in model.supports}
        for j, (sname, c) in enumerate(system.rows):
            reac[sname][COMPONENTS.index(c)] = sol.rho[j, k]
        unit_reaction[key] = reac
    surface = fm.nodes_of(fm.boundary)
    regions = {g: fm.nodes_of(f) for g, f in fm.groups.items()}
    info = {
        "nodes": int(N),
        "elements": int(len(fm.tets)),
        "dofs": int(fm.ndofs),
        "order": 2,
        "preset": sm.info["preset"],
        "solver": sol.info["solver"],
        "min_scaled_jacobian": sm.info["min_scaled_jacobian"],
        "constraints": sol.info["constraints"],
        "timings": timings,
        "torque_input": dict(system.torque_input),
    }
    info.update(
        {
            k: sm.info[k]
            for k in (
                "h_plain_mm",
                "rung",
                "fillet_h_over_r",
                "grading",
                "straightened_nodes",
                "scaled_jacobian_p01",
                "min_gamma",
                "end_rung",
                "end_fillet_h_over_r",
                "budget_limited",
                "peak_tolerance",
            )
        }
    )
    if "cg_iterations" in sol.info:
        info["cg_iterations"] = sol.info["cg_iterations"]
    info["warnings"] = mesh_warnings(model, sm) + ([sol.info["fallback"]] if "fallback" in sol.info else [])
    if "fallback" in sol.info:
        say(sol.info["fallback"])
    return FEField(
        nodes=fm.nodes.copy(),
        surface=surface,
        unit_stress=unit_stress,
        unit_displacement=unit_displacement,
        info=info,
        unit_reaction=unit_reaction,
        cells=_vtk_cells(fm),
        regions=regions,
    )


def _seat_text(model: Model, seat: G.Seat) -> str:
    """fe_loads.torque_input of a hub whose torque stays on its seat: why."""
    keyed = [
        k.name
        for k in model.keys
        if k.fe_torque == "seat"
        and any(model.shaft.keyseat(n).x1 > seat.x0 and model.shaft.keyseat(n).x0 < seat.x1 for n in k.keyseats)
    ]
    why = f"{', '.join(keyed)}: fe_torque: seat" if keyed else "no key declared under this hub"
    return f"seat: tangential traction on the hub seat ({why})"


BUDGET_WARNING = "keyseat fillets meshed at"  # the start of the note of a budget-limited mesh


def mesh_warnings(model: Model, sm: M.ShaftMesh) -> list[str]:
    """What a reader of the FE peaks must know about the mesh."""
    out = []
    i = sm.info
    if i.get("budget_limited"):
        out.append(
            f"{BUDGET_WARNING} {i['fillet_h_over_r']:g} x their radius along their length "
            f"and {i['end_fillet_h_over_r']:g} x at their ends (mesh ladder rung {i['rung']}/"
            f"{i['end_rung']}, the '{i['preset']}' budget's limit): fillet peaks not converged "
            f"to better than a few % (benchmarks/README.md)"
        )
    for x, _a, b in model.shaft.steps:
        if b.fillet <= 0:
            out.append(
                f"shoulder at {x * 1e3:g} mm has no fillet radius: the FE stress at its re-entrant "
                f"corner is not converged (it grows with refinement)"
            )
    return out


def run(model: Model, mesh: str = "default", progress=None, plan: memory.Plan | None = None) -> FEField:
    """Mesh, assemble, factor once, solve every unit load, recover nodal stresses.

    Returns an FEField whose unit_stress / unit_displacement / unit_reaction are keyed
    (load name, component) for components Fx, Fy, Fz (1 N) and T (1 N·m). ``progress``
    is called with short messages (meshing, assembly, solving ...). PARDISO solves when
    MKL loads and its analysis predicts a factor that fits in the free memory (linsolve); pyamg
    smoothed aggregation otherwise.
    """
    say = progress or (lambda msg: None)
    t_all = time.perf_counter()
    system = build_system(model, mesh, progress=say, plan=plan)
    fld = solve_system(system, solver="auto", progress=say, keep_loads=False)
    fld.info["timings"]["total"] = time.perf_counter() - t_all
    say(f"FE done in {fld.info['timings']['total']:.1f} s ({fld.info['solver']})")
    return fld


def _vtk_cells(fm: FEMesh) -> np.ndarray:
    """(nel, 10) node indices in VTK tetra10 order (= scikit-fem's)."""
    return fm.tets.copy()
