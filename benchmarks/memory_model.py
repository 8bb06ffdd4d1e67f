"""Peak memory of `shaftfem check` against the FE's size: the data of the memory guard (fe.memory).

    python benchmarks/memory_model.py [--runs loadcase:mesh,...]

Runs ``python -m shaftfem check <case> --mesh <preset> --quiet`` (the memory guard off) as a
child of a small wrapper process per run and prints, per run: the mesh's tets and DOFs (from
the results file), the peak resident memory of the check's process (``ru_maxrss`` of the
wrapper's children: the largest process of the tree) and what fe.memory predicts from the
DOFs, in GB of 10^9 bytes, with their ratio (the fit's BAND). Memory only: the host is
shared, so no timings are taken.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUNS = ["loadcases/jackshaft.yaml:coarse", "loadcases/jackshaft.yaml:default", "loadcases/jackshaft.yaml:fine",
        "loadcases/manual_rear_axle.yaml:default", "loadcases/manual_rear_axle.yaml:fine",
        "loadcases/cvt_rear_axle.yaml:coarse", "loadcases/cvt_rear_axle.yaml:default",
        "loadcases/cvt_rear_axle.yaml:fine"]
WRAPPER = ("import resource, subprocess, sys; rc = subprocess.run(sys.argv[1:]).returncode; "
           "print(rc, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")


def measure(case: str, mesh: str) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "SHAFTFEM_MEMORY_GUARD": "0"}
    with tempfile.TemporaryDirectory(prefix="shaftfem-mem-") as tmp:
        out = Path(tmp) / "out"
        proc = subprocess.run([sys.executable, "-c", WRAPPER, sys.executable, "-m", "shaftfem", "check", case,
                               "--mesh", mesh, "--out", str(out), "--quiet"],
                              cwd=ROOT, env=env, capture_output=True, text=True)
        rc, kb = proc.stdout.strip().splitlines()[-1].split()
        res = json.loads((out / "results.json").read_text())
    m = res["mesh"]
    return {"case": case, "mesh": mesh, "rc": int(rc), "elements": m["elements"], "dofs": m["dofs"],
            "peak_GB": int(kb) * 1024 / 1e9}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", default=",".join(RUNS), help="loadcase:mesh,... (default: the shipped shafts)")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "src"))
    import shaftfem
    from shaftfem.fe import memory

    print(f"{'case':34s} {'mesh':8s} {'tets':>8s} {'DOFs':>9s} {'peak GB':>8s} {'model GB':>8s} {'ratio':>6s}")
    for spec in args.runs.split(","):
        case, mesh = spec.rsplit(":", 1)
        model = shaftfem.load(ROOT / case)
        r = measure(case, mesh)
        pred = memory.peak_bytes(r["dofs"], memory.unit_loads(model), memory.bore_ratio(model)) / 1e9
        print(f"{case:34s} {mesh:8s} {r['elements']:8d} {r['dofs']:9d} {r['peak_GB']:8.2f} {pred:8.2f} "
              f"{r['peak_GB'] / pred:6.3f}", flush=True)


if __name__ == "__main__":
    main()
