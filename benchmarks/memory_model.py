"""Peak memory of `shaftfem check` against the FE's size: the data of the memory guard (fe.memory).

    python benchmarks/memory_model.py [--runs NAME:MESH,...]

Runs ``python -m shaftfem check <case> --mesh <preset> --quiet`` (the memory guard off) as a
child of a small wrapper process per run and prints, per run: the mesh's tets and DOFs (from the
results file), the unit loads and bore ratio K the model uses, the peak resident memory of the
check's process (``ru_maxrss`` of the wrapper's children: the largest process of the tree) and
what fe.memory predicts from the DOFs, in GB of 10^9 bytes, with their ratio (fe.memory.BAND is
its range). NAME is a shipped load case (``cvt_rear_axle``) or one of :data:`EXTRA` (a solid
stepped shaft, a one-keyseat tube, a plain tube: shapes the paper's three tubes do not cover).
Memory only: the host is shared, so no timings are taken.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
RUNS = [
    "jackshaft:coarse",
    "jackshaft:default",
    "jackshaft:fine",
    "manual_rear_axle:default",
    "manual_rear_axle:fine",
    "cvt_rear_axle:coarse",
    "cvt_rear_axle:default",
    "cvt_rear_axle:fine",
    "solid:default",
    "solid:fine",
    "keyed_tube:fine",
    "plain_tube:fine",
]
_TWO_CASES = {  # the tests' small keyed tube (tests/helpers.base_case)
    "drive": {
        "loads": [
            {"name": "hub", "x": 300, "width": 40, "force": [-1000, 200], "torque": 100},
            {"name": "wheel", "x": 600, "width": 30, "torque": -100},
        ]
    },
    "coast": {
        "loads": [
            {"name": "hub", "x": 300, "width": 40, "force": [-500, 0], "torque": 20},
            {"name": "wheel", "x": 600, "width": 30, "torque": -20},
        ]
    },
}
EXTRA = {
    "solid": {
        "name": "solid stepped",
        "material": "AISI 1020 as rolled",
        "shaft": {
            "segments": [
                {"length": 100, "od": 40},
                {"length": 300, "od": 50, "fillet": 2},
                {"length": 100, "od": 40, "fillet": 2},
            ],
            "keyseats": [{"name": "k", "x": 250, "length": 50, "width": 14, "depth": 5.5, "fillet": 0.4}],
        },
        "supports": [{"name": "A", "x": 50}, {"name": "B", "x": 450, "axial": True}],
        "cases": {
            "c": {
                "loads": [
                    {"name": "h", "x": 250, "width": 50, "force": [-10000, 0], "torque": 500},
                    {"name": "w", "x": 500, "width": 20, "torque": -500},
                ]
            }
        },
        "keys": [{"name": "kk", "keyseats": ["k"], "height": 9, "material": "SS 304"}],
    },
    "keyed_tube": {
        "name": "test shaft",
        "material": "AISI 1020 as rolled",
        "shaft": {
            "segments": [{"length": 600, "od": 30, "id": 24}],
            "keyseats": [
                {
                    "name": "hub-a",
                    "x": 300,
                    "length": 40,
                    "width": 4,
                    "depth": 2,
                    "profile": "end-milled",
                    "fillet": 0.2,
                }
            ],
        },
        "supports": [{"name": "A", "x": 100, "width": 20}, {"name": "B", "x": 500, "width": 20, "axial": True}],
        "cases": _TWO_CASES,
        "keys": [{"name": "hub key", "keyseats": ["hub-a"], "height": 4, "material": "SS 304"}],
        "fatigue": {"cycle": ["drive", "coast"], "rotating": True, "criterion": "goodman"},
        "required_fos": {"static": 1.5, "fatigue": 1.5, "key": 1.5},
    },
    "plain_tube": {
        "name": "plain",
        "material": "AISI 1020 as rolled",
        "shaft": {"segments": [{"length": 600, "od": 30, "id": 24}]},
        "supports": [{"name": "A", "x": 100}, {"name": "B", "x": 500, "axial": True}],
        "cases": {
            "c": {
                "loads": [
                    {"name": "h", "x": 300, "force": [-1000, 0], "torque": 50},
                    {"name": "w", "x": 600, "torque": -50},
                ]
            }
        },
    },
}
WRAPPER = (
    "import resource, subprocess, sys; rc = subprocess.run(sys.argv[1:]).returncode; "
    "print(rc, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"
)


def case_path(name: str, tmp: Path) -> Path:
    if name in EXTRA:
        p = tmp / f"{name}.yaml"
        p.write_text(yaml.safe_dump(EXTRA[name], sort_keys=False))
        return p
    return ROOT / "loadcases" / f"{name}.yaml"


def measure(case: Path, mesh: str) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "SHAFTFEM_MEMORY_GUARD": "0"}
    with tempfile.TemporaryDirectory(prefix="shaftfem-mem-") as tmp:
        out = Path(tmp) / "out"
        proc = subprocess.run(
            [
                sys.executable,
                "-c",
                WRAPPER,
                sys.executable,
                "-m",
                "shaftfem",
                "check",
                str(case),
                "--mesh",
                mesh,
                "--out",
                str(out),
                "--quiet",
            ],
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
        )
        _, kb = proc.stdout.strip().splitlines()[-1].split()
        res = json.loads((out / "results.json").read_text())
    return {"elements": res["mesh"]["elements"], "dofs": res["mesh"]["dofs"], "peak_GB": int(kb) * 1024 / 1e9}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", default=",".join(RUNS), help="name:mesh,... (default: the twelve of the fit)")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "src"))
    import shaftfem
    from shaftfem.fe import memory

    print(
        f"{'case':18s} {'mesh':8s} {'tets':>8s} {'DOFs':>9s} {'loads':>5s} {'K':>5s} {'peak GB':>8s} "
        f"{'model GB':>8s} {'ratio':>6s}"
    )
    with tempfile.TemporaryDirectory(prefix="shaftfem-mem-cases-") as tmp:
        for spec in args.runs.split(","):
            name, mesh = spec.rsplit(":", 1)
            case = case_path(name, Path(tmp))
            model = shaftfem.load(case)
            k, K = memory.unit_loads(model), memory.bore_ratio(model)
            r = measure(case, mesh)
            pred = memory.peak_bytes(r["dofs"], k, K) / 1e9
            print(
                f"{name:18s} {mesh:8s} {r['elements']:8d} {r['dofs']:9d} {k:5d} {K:5.2f} {r['peak_GB']:8.2f} "
                f"{pred:8.2f} {r['peak_GB'] / pred:6.3f}",
                flush=True,
            )


if __name__ == "__main__":
    main()
