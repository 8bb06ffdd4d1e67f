"""The paper's three ANSYS fatigue runs, re-run by shaftfem under several readings of the loading.

One 3D solve per shaft (unit-load superposition), then the fatigue stage under:
  - the paper's loading (rotating: false: bending held, torque cycled), Shigley S-N;
  - the same with ANSYS's default Structural Steel S-N table (the paper's likely setting);
  - the physical loading of a rotating shaft (rotating: true), Shigley S-N, the paper's cycle;
  - the same with the worst cycle over every case and pair of cases (`cycle: all`, the default).
Prints a Markdown table (the charts on the full section as a hand calculation reads them, the
closed form that governs without FE, and FE) beside the paper's 2.42 / 1.89 / 1.27, with the life
and how it was found (stress-life, or local strain past yield: ``fatigue.life: auto``).

    python benchmarks/paper_fatigue.py [--mesh coarse|default|fine] [--no-fe]
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path

from shaftfem.assess import fatigue, pipeline
from shaftfem.io.loadcase import load_model
from shaftfem.io.presets import preset
from shaftfem.output.results import fatigue_json

ROOT = Path(__file__).resolve().parents[1]
# (file, label, the paper's ANSYS FOS, the two states its runs cycled between)
SHAFTS = [
    ("manual_rear_axle", "manual rear axle", 2.42, ("acceleration", "fifth-gear")),
    ("jackshaft", "CVT jackshaft", 1.89, ("acceleration", "top-speed")),
    ("cvt_rear_axle", "CVT rear axle", 1.27, ("top-speed", "braking")),
]
ANSYS = preset("ansys-structural-steel")
VARIANTS = [
    ("paper loading, Shigley S-N", dict(rotating=False), True),
    (
        "paper loading, ANSYS Structural Steel S-N",
        dict(rotating=False, sn="ansys-structural-steel", sn_curve=ANSYS),
        True,
    ),
    ("rotating shaft, Shigley S-N", dict(rotating=True), True),
    ("rotating shaft, Shigley S-N, worst cycle", dict(rotating=True, cycle=None), False),
]


def _life(v) -> str:
    return "infinite" if v == float("inf") else f"{v:.3g}"


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", default="default")
    ap.add_argument("--no-fe", action="store_true")
    args = ap.parse_args(argv)
    print(
        "| shaft | paper (ANSYS) | loading, S-N | FOS charts, full section | FOS closed form | FOS FE | "
        "life (cycles, found by) | governed by, cycle |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for stem, label, paper, paper_cycle in SHAFTS:
        model = load_model(ROOT / "loadcases" / f"{stem}.yaml")
        t = time.perf_counter()
        a = pipeline.run(model, fe=not args.no_fe, mesh=args.mesh)
        for name, over, papers in VARIANTS:
            over = dict(over, cycle=paper_cycle) if papers else over
            m = dataclasses.replace(model, fatigue=dataclasses.replace(model.fatigue, **over))
            cf = fatigue.evaluate(m, a.statics, None)
            fe = fatigue.evaluate(m, a.statics, a.fe_field) if a.fe_field is not None else None
            fe_js = fatigue_json(fe, model).get("fe") if fe is not None else None
            fe_fos = f"{fe_js['fos']:.3g}" if fe_js else "-"
            best = fe or cf
            cyc = " ↔ ".join(best.cycle)
            # the charts as they read on the full section (what a hand calculation gives), beside the closed
            # form that governs without FE (the thin-wall estimate where the charts do not apply)
            charts = min(
                s.full_section[0] if s.full_section else (s.fos if s.fos_stress_life is None else s.fos_stress_life)
                for s in cf.sections
            )
            print(
                f"| {label} | {paper} | {name} | {charts:.3g} | {cf.fos:.3g} | {fe_fos} | "
                f"{_life(best.life_cycles)} ({best.life_method}) | {best.governed_by}, {cyc} |"
            )
        print(f"<!-- {label}: {time.perf_counter() - t:.1f} s -->")


if __name__ == "__main__":
    main()
