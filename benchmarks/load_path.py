"""How much the load path the paper leaves out matters: the CVT axle's closed-form check under
each load-path variant of its vehicle section (docs/VEHICLE.md and the README's table).

    python benchmarks/load_path.py [loadcases/cvt_rear_axle_vehicle.yaml]

Each variant rewrites the file's ``vehicle:`` section (weights and load_path) and runs
``shaftfem.check(..., fe=False)``; one row per case, at its critical section (full section, no notch).
"""

import sys
import tempfile
from pathlib import Path

import yaml

import shaftfem

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = (
    ("paper", {"mounted_weights": "as-paper", "load_path": "paper"}),
    ("physical weights", {"mounted_weights": "physical", "load_path": "paper"}),
    ("+ chain pull", {"mounted_weights": "physical", "load_path": {"chain_pull": True}}),
    ("+ tyre forces", {"mounted_weights": "physical", "load_path": {"tyre_forces": True}}),
    ("+ caliper", {"mounted_weights": "physical", "load_path": {"caliper": True}}),
    ("full", {"mounted_weights": "physical", "load_path": "full"}),
)


def rows(loadcase: Path):
    data = yaml.safe_load(loadcase.read_text())
    if isinstance(data.get("shaft"), str):
        data["shaft"] = str((loadcase.parent / data["shaft"]).resolve())
    for name, over in VARIANTS:
        d = dict(data, vehicle=dict(data["vehicle"], **over))
        with tempfile.TemporaryDirectory() as tmp:
            p = Path(tmp) / loadcase.name
            p.write_text(yaml.safe_dump(d, sort_keys=False))
            r = shaftfem.check(p, fe=False)
        for cname, cs in r.closed.cases.items():
            c = cs.critical()
            yield (
                name,
                cname,
                c.x * 1e3,
                c.M,
                abs(c.T),
                c.sigma_mnst / 1e6,
                c.sigma_vm / 1e6,
                r.model.material.Sy / c.sigma_vm,
                r.fatigue.fos,
            )


def main(loadcase: Path) -> None:
    print("| load path | case | x mm | M N·m | T N·m | σmnst MPa | σvm MPa | static FOS | fatigue FOS |")
    print("|---|---|---|---|---|---|---|---|---|")
    for v, c, x, M, T, smn, svm, st, fat in rows(loadcase):
        print(f"| {v} | {c} | {x:.0f} | {M:.1f} | {T:.1f} | {smn:.1f} | {svm:.1f} | {st:.2f} | {fat:.2f} |")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "loadcases" / "cvt_rear_axle_vehicle.yaml")
