"""The local-strain stage's cost on the CVT axle (issue 23): the fatigue and duty stages with
``fatigue.life: stress-life`` (the baseline: no local strain) and ``auto`` (the default), side by
side on one FE field, interleaved, in one process.

    python benchmarks/local_strain.py [--mesh default] [--repeats 3] [--case loadcases/cvt_rear_axle.yaml]

Solves the FE once (not timed), then times ``assess.fatigue.evaluate`` and ``assess.duty.evaluate``
per mode, alternating the modes, and prints each run, the median difference (the local-strain
stage's own time), how many nodes took the local strain approach and the host's state before each
run (the cores the rest of the machine kept busy, the load average and a fixed 3M-step loop, as
``check_wall.py``). Timings are never asserted in the tests.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from check_wall import host  # noqa: E402

import shaftfem  # noqa: E402
import shaftfem.assess.duty as duty_stage  # noqa: E402
import shaftfem.assess.fatigue as fatigue_stage  # noqa: E402
import shaftfem.fe.system as fe_system  # noqa: E402
from shaftfem.beam.statics import solve_statics  # noqa: E402


def timed(model, statics, field):
    t0 = time.perf_counter()
    fat = fatigue_stage.evaluate(model, statics, field)
    t1 = time.perf_counter()
    du = duty_stage.evaluate(model, statics, fat, field) if model.duty is not None else None
    return t1 - t0, time.perf_counter() - t1, fat, du


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default=str(HERE.parent / "loadcases" / "cvt_rear_axle.yaml"))
    ap.add_argument("--mesh", default="default")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args(argv)
    model = shaftfem.load(a.case)
    statics = solve_statics(model)
    t = time.perf_counter()
    field = fe_system.run(model, mesh=a.mesh)
    print(f"FE ({a.mesh}): {field.info['dofs']} DOFs, {time.perf_counter() - t:.1f} s (not timed below)")
    modes = {
        m: dataclasses.replace(model, fatigue=dataclasses.replace(model.fatigue, life=m))
        for m in ("stress-life", "auto")
    }
    runs = {m: [] for m in modes}
    for r in range(a.repeats):
        for mode, mm in modes.items():
            h = host()
            tf, td, fat, du = timed(mm, statics, field)
            runs[mode].append((tf, td))
            nodes = int(fat.fe.local.mask.sum()) if fat.fe is not None and fat.fe.local is not None else 0
            print(
                f"run {r + 1} {mode:12s} fatigue {tf:6.2f} s  duty {td:5.2f} s  | fos {fat.fos:.4g}, life "
                f"{fat.life_cycles:.4g} ({fat.life_method}), local-strain nodes {nodes}"
                + (f", duty {du.life_blocks:.4g} {du.duty.block}s ({du.life_method})" if du else "")
                + f"  | host: {h['other_cores_busy']:.2f} cores busy, loadavg {h['loadavg_1min']}, "
                f"loop {h['loop_s']} s"
            )
    med = {m: (statistics.median(v[0] for v in runs[m]), statistics.median(v[1] for v in runs[m])) for m in runs}
    print(
        f"median fatigue: stress-life {med['stress-life'][0]:.2f} s, auto {med['auto'][0]:.2f} s "
        f"-> local strain {med['auto'][0] - med['stress-life'][0]:.2f} s"
    )
    print(
        f"median duty:    stress-life {med['stress-life'][1]:.2f} s, auto {med['auto'][1]:.2f} s "
        f"-> local strain {med['auto'][1] - med['stress-life'][1]:.2f} s"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
