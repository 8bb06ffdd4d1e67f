"""The AMG path (pyamg smoothed aggregation + CG) on a large mesh, against PARDISO where it fits.

    python benchmarks/bench_fe_amg.py [loadcase.yaml] [--rung 2] [--plain 1.0] [--rhs 2] [--pardiso]

Builds the system with a custom preset (rung of mesh.LADDER, plain size / wall), then
solves the first ``--rhs`` unit loads with AMG-CG (and with PARDISO when --pardiso),
printing setup and per-solve times, CG iterations, peak memory and the difference of
the two solutions. fe.run takes AMG only where PARDISO's analysis predicts a factor larger
than 80 % of the free memory (fe.linsolve.PARDISO_MEMORY_SHARE).
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path

import numpy as np

from shaftfem import fe
from shaftfem.fe import mesh as M
from shaftfem.io.loadcase import load_model

ROOT = Path(__file__).resolve().parents[1]


def peak_gb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("loadcase", nargs="?", default=ROOT / "loadcases" / "cvt_rear_axle.yaml", type=Path)
    ap.add_argument("--rung", type=int, default=2)
    ap.add_argument("--plain", type=float, default=1.0)
    ap.add_argument("--rhs", type=int, default=2)
    ap.add_argument("--pardiso", action="store_true")
    args = ap.parse_args(argv)
    model = load_model(args.loadcase)
    t0 = time.perf_counter()
    system = fe.build_system(
        model, M.Preset(rung=args.rung, budget=1e12, keyseat=1.0, plain=args.plain), analyse=False
    )  # each solver below starts from the assembled matrix
    print(
        f"{model.name}: rung {args.rung}, {len(system.fm.tets)} P2 tets, {system.fm.ndofs} DOFs, "
        f"built in {time.perf_counter() - t0:.1f} s {system.timings}, peak {peak_gb():.2f} GB",
        flush=True,
    )
    out = {}
    for solver in ["amg"] + (["pardiso"] if args.pardiso else []):
        # AMG: one CG per load, so a few; PARDISO: one factor, then every unit load
        F = system.F[:, : args.rhs] if solver == "amg" else system.F
        t0 = time.perf_counter()
        sol = fe.solve_constrained(system.Ku, F, system.C, system.fm.nodes, solver=solver)
        out[solver] = sol.U[:, : args.rhs]
        print(
            f"  {sol.info['solver']}: factor/setup {sol.info['timings']['factor']:.1f} s, {F.shape[1]} solves "
            f"{sol.info['timings']['solve']:.1f} s, iterations {sol.info.get('cg_iterations')}, "
            f"factor memory (PARDISO's analysis) {sol.info.get('factor_memory_GB', '-')} GB, "
            f"total {time.perf_counter() - t0:.1f} s, peak {peak_gb():.2f} GB",
            flush=True,
        )
    if len(out) == 2:
        d = np.abs(out["amg"] - out["pardiso"]).max() / np.abs(out["pardiso"]).max()
        print(f"  max |u_amg - u_pardiso| / max |u| = {d:.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
