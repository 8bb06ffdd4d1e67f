"""shaftfem against CalculiX (ccx) on the same mesh and the same loads, in one run.

    python benchmarks/vs_calculix.py [loadcase.yaml] [--mesh coarse|default|fine] [--case NAME]

The P2 mesh goes to ccx as C3D10 (scikit-fem's node order is Abaqus'/ccx's), written by
meshio's Abaqus writer with a fixed float format (ccx rejects fields over 20 characters).
The load is scikit-fem's: the case's consistent nodal forces plus the bearings' reaction
tractions of the distributing supports (fe.py), i.e. a self-equilibrated load vector, as
*CLOAD; both solvers hold the same six pinned DOFs (3-2-1), which then carry nothing, so
displacements and stresses must agree to the solvers' round-off and ccx's print precision.
Prints each stage's wall time, ccx's, their ratio, and the stress differences.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import meshio
import numpy as np

from shaftfem import fe
from shaftfem.fe import linsolve
from shaftfem.fe.field import von_mises
from shaftfem.io.loadcase import load_model

ROOT = Path(__file__).resolve().parents[1]


def equilibrated_load(system: fe.FESystem, case) -> np.ndarray:
    """The case's nodal forces plus its statically determined support reactions (N)."""
    vals = {ld.name: {"Fx": ld.Fx, "Fy": ld.Fy, "Fz": ld.Fz, "T": ld.torque} for ld in case.loads}
    f = system.F @ np.array([vals.get(n, {}).get(c, 0.0) for n, c in system.keys])
    R = fe.rigid_modes(system.fm.nodes)
    G = system.C @ R
    rho = -np.linalg.lstsq(G.T, R.T @ f, rcond=None)[0]
    return f + system.C.T @ rho


def write_deck(path: Path, system: fe.FESystem, g: np.ndarray, pins: np.ndarray) -> None:
    nodes = system.fm.nodes
    cells = system.fm.tets
    mesh_file = path.with_suffix(".msh.inp")
    meshio.abaqus.write(str(mesh_file), meshio.Mesh(nodes, [("tetra10", cells)]), float_fmt=".12e")
    mat = system.model.material
    lines = [l for l in mesh_file.read_text().splitlines() if not l.startswith("*Heading")]
    # meshio names the element set after the cell block; give ccx one set for all elements
    out = []
    for l in lines:
        if l.upper().startswith("*ELEMENT"):
            l = "*ELEMENT, TYPE=C3D10, ELSET=EALL"
        out.append(l)
    out += [
        "*MATERIAL, NAME=STEEL",
        "*ELASTIC",
        f"{mat.E:.10e}, {mat.nu:.6f}",
        "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL",
        "*BOUNDARY",
    ]
    out += [f"{p // 3 + 1}, {p % 3 + 1}, {p % 3 + 1}, 0.0" for p in pins]
    out += ["*STEP", "*STATIC", "*CLOAD"]
    big = np.abs(g).max()
    for dof in np.nonzero(np.abs(g) > 1e-14 * big)[0]:
        out.append(f"{dof // 3 + 1}, {dof % 3 + 1}, {g[dof]:.12e}")
    out += ["*NODE FILE", "U", "*EL FILE", "S", "*END STEP"]
    path.write_text("\n".join(out) + "\n")
    mesh_file.unlink()


def read_frd(path: Path, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodal displacements (n, 3) and stresses (n, 6: xx yy zz xy yz zx) from a .frd file."""
    U = np.zeros((n, 3))
    S = np.zeros((n, 6))
    block = None
    with open(path) as fh:
        for line in fh:
            if line.startswith(" -4"):
                name = line.split()[1]
                block = {"DISP": U, "STRESS": S}.get(name)
            elif line.startswith(" -1") and block is not None:
                node = int(line[3:13])
                vals = [float(line[13 + 12 * k : 25 + 12 * k]) for k in range(block.shape[1])]
                block[node - 1] = vals
            elif line.startswith(" -3"):
                block = None
    return U, S


def ccx_style_stress(fm, U: np.ndarray, E: float, nu: float) -> np.ndarray:
    """Node stresses (N, 6) the way ccx recovers them for C3D10, set at the vertices (other rows
    zero): strain at the 4 Gauss points, extrapolated linearly to the corners, averaged over
    the elements at a vertex."""
    from shaftfem.fe.assembly import quadrature, reference_gradients, shape_gradients

    lam, mu = fe.lame(E, nu)
    Xg, _ = quadrature(2)  # the 4-point rule ccx uses for C3D10, (3, 4) reference points
    N1 = np.column_stack([1 - Xg.sum(axis=0), Xg[0], Xg[1], Xg[2]])  # P1 values (gp, vertex)
    extra = np.linalg.inv(N1)  # gauss values -> corner values
    u = U.reshape(-1, 3)
    g = shape_gradients(fm.nodes[fm.tets], reference_gradients(Xg))  # (nel, gp, d, i)
    H = np.einsum("eic,eqdi->eqcd", u[fm.tets], g)
    tr = H[..., 0, 0] + H[..., 1, 1] + H[..., 2, 2]
    sg = np.stack(
        [
            2 * mu * H[..., 0, 0] + lam * tr,
            2 * mu * H[..., 1, 1] + lam * tr,
            2 * mu * H[..., 2, 2] + lam * tr,
            mu * (H[..., 0, 1] + H[..., 1, 0]),
            mu * (H[..., 1, 2] + H[..., 2, 1]),
            mu * (H[..., 0, 2] + H[..., 2, 0]),
        ],
        -1,
    )  # (nel, gp, 6)
    corner = np.einsum("vq,eqk->evk", extra, sg)
    acc = np.zeros((fm.N, 6))
    np.add.at(acc, fm.tets[:, :4].ravel(), corner.reshape(-1, 6))
    return acc / np.maximum(np.bincount(fm.tets[:, :4].ravel(), minlength=fm.N), 1)[:, None]


def vertices(fm) -> np.ndarray:
    """The nodes that are element vertices (ccx interpolates its mid-edge stresses from them)."""
    return np.unique(fm.tets[:, :4])


def curved_vertices(fm) -> np.ndarray:
    """(N,) mask: vertices of elements with a mid-edge node off its chord's midpoint."""
    X, d = fm.nodes, fm.tets.T
    edges = ((0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3))
    off = np.zeros(d.shape[1], bool)
    for k, (a, b) in enumerate(edges):
        mid = (X[d[a]] + X[d[b]]) / 2
        off |= np.linalg.norm(X[d[4 + k]] - mid, axis=1) > 1e-9 * np.linalg.norm(X[d[a]] - X[d[b]], axis=1)
    out = np.zeros(fm.N, bool)
    out[np.unique(d[:4, off])] = True
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("loadcase", nargs="?", default=ROOT / "loadcases" / "cvt_rear_axle.yaml", type=Path)
    ap.add_argument("--mesh", default="coarse")
    ap.add_argument("--case", default=None)
    args = ap.parse_args(argv)
    ccx = shutil.which("ccx")
    if ccx is None:
        print("ccx not found (apt-get install calculix-ccx)")
        return 2
    model = load_model(args.loadcase)
    case = model.cases[args.case or next(iter(model.cases))]

    t = {}
    t0 = time.perf_counter()
    system = fe.build_system(model, args.mesh)
    t.update(system.timings)
    t["build_total"] = time.perf_counter() - t0
    g = equilibrated_load(system, case)
    nodes = system.fm.nodes
    pins = linsolve.default_pins(nodes)
    t0 = time.perf_counter()
    # the analysis build_system started on the stiffness's pattern (as `check` uses it)
    analysis, system.analysis = system.analysis, None
    sol = fe.solve_constrained(system.Ku, g[:, None], None, nodes, pins=pins, analysis=analysis)
    t["shaftfem_factor"] = sol.info["timings"]["factor"]
    t["shaftfem_solve_1rhs"] = sol.info["timings"]["solve"]
    t0 = time.perf_counter()
    S_sf = fe.nodal_stress(system.fm, sol.U, model.material.E, model.material.nu)[:, :, 0]
    t["shaftfem_stress"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    field = fe.solve_system(system)
    t["shaftfem_all_unit_loads"] = time.perf_counter() - t0

    work = Path(tempfile.mkdtemp(prefix="shaftfem-ccx-"))
    deck = work / "shaft.inp"
    t0 = time.perf_counter()
    write_deck(deck, system, g, pins)
    t["deck_write"] = time.perf_counter() - t0
    env = dict(os.environ, OMP_NUM_THREADS=str(os.cpu_count() or 1))
    t0 = time.perf_counter()
    run = subprocess.run([ccx, "-i", "shaft"], cwd=work, env=env, capture_output=True, text=True)
    t["ccx"] = time.perf_counter() - t0
    if run.returncode != 0 or not (work / "shaft.frd").exists():
        print(run.stdout[-2000:], run.stderr[-2000:])
        return 1
    U_cx, S_cx = read_frd(work / "shaft.frd", len(nodes))

    # ccx's mid-edge stresses are interpolated from the corners: compare at the vertices
    vx = vertices(system.fm)
    S_cx_v, S_sf_v = S_cx[vx], S_sf[vx]
    vm_cx, vm_sf = von_mises(S_cx_v), von_mises(S_sf_v)
    # shaftfem returns the solution without its rigid-body part, ccx the pinned one
    Usf = sol.U.reshape(-1, 3)
    R = fe.rigid_modes(nodes)
    diff = (U_cx - Usf).ravel()
    alpha = np.linalg.lstsq(R, diff, rcond=None)[0]
    du = np.abs(diff - R @ alpha).max() / np.abs(Usf).max()
    i = int(vx[np.argmax(vm_sf)])
    print(
        f"model {model.name}, case {case.name}, mesh {args.mesh}: {len(nodes)} nodes, "
        f"{len(system.fm.tets)} C3D10, {3 * len(nodes)} DOFs"
    )
    print("wall times (s):")
    for k in (
        "geometry",
        "mesh",
        "assembly",
        "shaftfem_factor",
        "shaftfem_solve_1rhs",
        "shaftfem_stress",
        "shaftfem_all_unit_loads",
        "deck_write",
        "ccx",
    ):
        print(f"  {k:26s} {t[k]:8.2f}")
    ours = t["assembly"] + t["shaftfem_factor"] + t["shaftfem_solve_1rhs"] + t["shaftfem_stress"]
    print(
        f"  shaftfem assemble+solve+stress (1 load) {ours:.2f} s vs ccx {t['ccx']:.2f} s: ratio ccx/shaftfem "
        f"{t['ccx'] / ours:.2f}"
    )
    print(f"displacement: max |ccx - shaftfem| / max |u| = {du:.2e} after removing a rigid-body motion")
    print(
        f"von Mises at vertices: peak shaftfem {vm_sf.max() / 1e6:.4f} MPa at {np.round(nodes[i] * 1e3, 2)} mm, "
        f"ccx {vm_cx.max() / 1e6:.4f} MPa (diff {(vm_cx.max() - vm_sf.max()) / 1e6:+.4f} MPa, "
        f"{vm_cx.max() / vm_sf.max() - 1:+.2e})"
    )
    curved = curved_vertices(system.fm)[vx]
    dS = np.abs(S_cx_v - S_sf_v).max(axis=1)
    print(
        f"  max |Δσ| at vertices of straight elements {dS[~curved].max() / 1e6:.4f} MPa, touching curved "
        f"ones {dS[curved].max() / 1e6:.4f} MPa (of {np.abs(S_sf_v).max() / 1e6:.1f} MPa): recovery, not solution:"
    )
    S_like = ccx_style_stress(system.fm, sol.U, model.material.E, model.material.nu)[vx]
    print(
        f"  shaftfem's solution recovered as ccx does (Gauss points extrapolated to corners): max |Δσ| "
        f"{np.abs(S_cx_v - S_like).max() / 1e6:.4f} MPa, peak {von_mises(S_like).max() / 1e6:.4f} MPa"
    )
    print(f"  the same case from the unit-load superposition: peak {von_mises(field.stress(case)).max() / 1e6:.4f} MPa")
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
