"""Wall time and peak memory of the whole 3D FE stage, per stage.

    python benchmarks/bench_fe.py [loadcase.yaml] [--mesh default] [--repeat 1]

Runs shaftfem.fe.run (geometry, mesh, assembly, factor, solve of every unit load,
stresses) and the FE post-processing (crosscheck.fe_case_results), then writes the VTU
and the STL, and prints each stage's wall time and the process's peak resident memory.
Target for the CVT axle at the default mesh (issue 13): the whole check under 25 s and 2.5 GB.
"""

from __future__ import annotations

import argparse
import resource
import sys
import tempfile
import time
from pathlib import Path

from shaftfem import fe
from shaftfem.beam.statics import solve_statics
from shaftfem.fe import crosscheck
from shaftfem.io.loadcase import load_model
from shaftfem.output.stl import write_stl
from shaftfem.output.vtu import write_vtu

ROOT = Path(__file__).resolve().parents[1]


def peak_gb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2  # Linux: kB


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("loadcase", nargs="?", default=ROOT / "loadcases" / "cvt_rear_axle.yaml", type=Path)
    ap.add_argument("--mesh", default="default")
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args(argv)
    model = load_model(args.loadcase)
    st = solve_statics(model)
    for _rep in range(args.repeat):
        t0 = time.perf_counter()
        field = fe.run(model, args.mesh)
        t_fe = time.perf_counter() - t0
        t0 = time.perf_counter()
        res = crosscheck.fe_case_results(model, st, field)
        t_post = time.perf_counter() - t0
        with tempfile.TemporaryDirectory() as d:
            t0 = time.perf_counter()
            write_vtu(Path(d) / "stress.vtu", model, field)
            t_vtu = time.perf_counter() - t0
            t0 = time.perf_counter()
            write_stl(model, Path(d) / "shaft.stl")
            t_stl = time.perf_counter() - t0
        i = field.info
        print(
            f"{model.name}, mesh {args.mesh} (rung {i['rung']}: {i['fillet_h_over_r']} x fillet radius): "
            f"{i['elements']} P2 tets, {i['nodes']} nodes, {i['dofs']} DOFs, {len(field.unit_stress)} unit loads, "
            f"{i['solver']}"
        )
        for k, v in i["timings"].items():
            print(f"  {k:12s} {v:7.2f} s")
        print(
            f"  {'postprocess':12s} {t_post:7.2f} s\n  {'write_vtu':12s} {t_vtu:7.2f} s\n"
            f"  {'write_stl':12s} {t_stl:7.2f} s"
        )
        print(f"  FE stage {t_fe:.1f} s wall, peak RSS {peak_gb():.2f} GB")
        peak = max(res.values(), key=lambda r: r.max_von_mises)
        print(
            f"  peak von Mises {peak.max_von_mises / 1e6:.1f} MPa at "
            f"{[round(v * 1e3, 1) for v in peak.max_von_mises_at]} mm"
        )
        print(
            "  keyseat peaks, von Mises MPa:",
            "  ".join(
                f"{c}: " + ", ".join(f"{k} {v.max_von_mises / 1e6:.1f}" for k, v in r.features.items())
                for c, r in res.items()
            ),
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
