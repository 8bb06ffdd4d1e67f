"""A converged FE study with feature submodels against the same study on the whole shaft (issue 25).

    python benchmarks/submodels.py [--case loadcases/cvt_rear_axle.yaml] [--levels 3]

Both in their own child process, one after the other, the host's state printed before each:

- ``whole``: the whole shaft on the default mesh, then on meshes whose fillet sizes are divided by
  √2 and 2 (fe.mesh.refinement_levels: the grading and every other size kept), what
  ``check --mesh converged`` solved before issue 25;
- ``submodels``: the whole shaft on the coarse mesh, then every window of fe.submodel.windows on
  its first level (fe.submodel.first_level) and the same refinements, what it solves now.

Per level: DOFs (the largest single solve in brackets), FE wall time; per child the peak resident
memory (ru_maxrss), and each keyseat's von Mises peak per case and level with its Richardson trend
and band (fe.convergence). The FE stage only: fatigue and the report are the same work on either.
Timings are never asserted in the tests.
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

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from check_wall import host  # noqa: E402

RATIO = 2**0.5


def _peaks(model, statics, field) -> dict:
    from shaftfem.fe.crosscheck import fe_case_results

    res = fe_case_results(model, statics, field)
    return {f"{ks}|{c}": fc.features[ks].max_von_mises for c, fc in res.items() for ks in fc.features}


def child(case: str, mode: str, levels: int, out: str) -> None:
    import shaftfem
    import shaftfem.fe.mesh as M
    import shaftfem.fe.submodel as SM
    import shaftfem.fe.system as S
    from shaftfem.beam.statics import solve_statics

    model = shaftfem.load(case)
    st = solve_statics(model)
    rows = []
    t0 = time.perf_counter()
    if mode == "whole":
        presets = None
        for k in range(levels):
            t = time.perf_counter()
            fld = S.run(model, mesh="default" if k == 0 else presets[k])
            presets = presets or M.refinement_levels(fld.info, levels, RATIO)
            rows.append({"dofs": fld.info["dofs"], "largest": fld.info["dofs"], "seconds": time.perf_counter() - t})
            rows[-1]["peaks"] = _peaks(model, st, fld)
            del fld
    else:
        t = time.perf_counter()
        glob = S.run(model, mesh="coarse")
        wins = SM.windows(model)
        rows.append({"global_dofs": glob.info["dofs"], "seconds": time.perf_counter() - t})
        presets = {}
        for k in range(levels):
            t = time.perf_counter()
            subs = []
            for w in wins:
                sm = SM.solve(model, glob, w, presets[w.name][k] if k else SM.first_level(w, wins))
                if k == 0:
                    presets[w.name] = SM.levels(sm, levels, RATIO)
                subs.append(sm)
            d = [s.info["dofs"] for s in subs]
            fld = SM.patch(glob, subs)
            del subs
            rows.append({"dofs": sum(d), "largest": max(d), "seconds": time.perf_counter() - t})
            rows[-1]["peaks"] = _peaks(model, st, fld)
            del fld
    info = {
        "rows": rows,
        "wall": time.perf_counter() - t0,
        "peak_rss_GB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 / 1e9,
    }
    Path(out).write_text(json.dumps(info))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=str(HERE.parent / "loadcases" / "cvt_rear_axle.yaml"))
    ap.add_argument("--levels", type=int, default=3)
    ap.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        return child(a.case, a.child[0], a.levels, a.child[1])
    from shaftfem.fe.convergence import richardson

    tmp = tempfile.mkdtemp(prefix="submodels-")
    got = {}
    for mode in ("whole", "submodels"):
        state = host()
        out = f"{tmp}/{mode}.json"
        subprocess.run(
            [sys.executable, __file__, "--case", a.case, "--levels", str(a.levels), "--child", mode, out], check=True
        )
        r = got[mode] = json.loads(Path(out).read_text())
        levels = [row for row in r["rows"] if "peaks" in row]
        first = "" if mode == "whole" else f"global coarse {r['rows'][0]['global_dofs']} DOFs; "
        lv = ", ".join(f"{row['dofs']} ({row['largest']}) DOFs {row['seconds']:.1f} s" for row in levels)
        print(f"{mode:9s} FE {r['wall']:.1f} s, peak {r['peak_rss_GB']:.2f} GB: {first}{lv}  | host: {state}")
    print("keyseat|case: whole levels -> trend band | submodel levels -> trend band (MPa)")
    for key in got["whole"]["rows"][0]["peaks"]:
        line = [key]
        for mode in ("whole", "submodels"):
            vals = [row["peaks"][key] / 1e6 for row in got[mode]["rows"] if "peaks" in row]
            rr = richardson(vals, RATIO)
            line.append(f"{' / '.join(f'{v:.1f}' for v in vals)} -> {rr.trend} ±{rr.rel_error:.1%}")
        print("  ".join(line))


if __name__ == "__main__":
    main()
