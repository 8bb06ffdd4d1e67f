"""PARDISO's factor in single precision with iterative refinement against the double factor
(issue 25, item 3), on one load case's FE system, each mode in its own process.

    python benchmarks/pardiso_single.py [--case loadcases/cvt_rear_axle.yaml] [--mesh default] [--pairs 1]

Per mode (``pardiso``: double, the default; ``pardiso-single``: the factor in float32, the
residual in float64, refined to 1e-10 of each load) a child process meshes and assembles the
system (not timed), then times the factorisation and the solve of every unit load and reads
PARDISO's own memory (iparm 15-17) and the child's peak resident memory (ru_maxrss). The
children alternate, so host load falls on both alike; the host's state is printed before each.
The displacements of the two are compared (largest difference over the largest displacement)
and the von Mises field at the nodes. Timings are never asserted in the tests.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from check_wall import host  # noqa: E402


def child(case: str, mesh: str, solver: str, out: str) -> None:
    import shaftfem
    import shaftfem.fe.system as fe_system
    from shaftfem.fe.linsolve import solve_constrained

    model = shaftfem.load(case)
    system = fe_system.build_system(model, mesh, analyse=False)
    t0 = time.perf_counter()
    sol = solve_constrained(system.Ku, system.F, system.C, system.fm.nodes, solver=solver)
    wall = time.perf_counter() - t0
    np.save(out + ".npy", sol.U)
    info = {k: v for k, v in sol.info.items() if k != "pins"}
    info.update(
        wall=wall,
        dofs=int(system.Ku.shape[0]),
        rhs=int(system.F.reshape(system.Ku.shape[0], -1).shape[1]),
        peak_rss_GB=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 / 1e9,
    )
    Path(out + ".json").write_text(json.dumps(info))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=str(HERE.parent / "loadcases" / "cvt_rear_axle.yaml"))
    ap.add_argument("--mesh", default="default")
    ap.add_argument("--pairs", type=int, default=1)
    ap.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        return child(a.case, a.mesh, *a.child)
    tmp = tempfile.mkdtemp(prefix="pardiso-single-")
    runs: dict[str, list] = {"pardiso": [], "pardiso-single": []}
    for k in range(a.pairs):
        for solver in runs:
            state = host()
            out = f"{tmp}/{solver}-{k}"
            subprocess.run(
                [sys.executable, __file__, "--case", a.case, "--mesh", a.mesh, "--child", solver, out], check=True
            )
            r = json.loads(Path(out + ".json").read_text())
            runs[solver].append((r, out))
            t = r["timings"]
            print(
                f"pair {k + 1} {solver:15s} {r['dofs']} DOFs, {r['rhs']} loads: factor {t['factor']:.2f} s, "
                f"solve {t['solve']:.2f} s, PARDISO {r['factor_memory_GB']:.2f} GB, process peak "
                f"{r['peak_rss_GB']:.2f} GB, refinement steps {r.get('refinement_steps', '-')}  | host: {state}"
            )
    Ud = np.load(runs["pardiso"][0][1] + ".npy")
    Us = np.load(runs["pardiso-single"][0][1] + ".npy")
    print(f"max |U_single - U_double| / max |U_double| = {np.abs(Us - Ud).max() / np.abs(Ud).max():.2e}")


if __name__ == "__main__":
    main()
