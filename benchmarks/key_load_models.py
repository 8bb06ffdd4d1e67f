"""The key load models side by side on one factorisation (shaftfem.studies.keyload).

    python benchmarks/key_load_models.py [loadcases/cvt_rear_axle.yaml] [--mesh default]

Prints, per variant (contact frictionless and μ 0.15, uniform flank with its pressure uniform,
rising to the surface or to the floor, each with one key carrying the torque and with two keys
sharing as DIN 6892 counts them, and the torque on the hub seat): the FE von Mises peak at each
keyseat in its worst case, the FE fatigue FOS and life, the duty life, and the linearized ligament
and shakedown checks at the keyseat where the torque enters; and the sensitivities against the
uniform flank with one key (docs/KEYS.md, README). No timings (benchmarks/README.md).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import shaftfem
from shaftfem.studies.keyload import Variant, key_load_study

VARIANTS = (
    Variant("contact", "contact", sharing=1),
    Variant("contact, mu 0.15", "contact", sharing=1, friction=0.15),
    Variant("contact, two keys (DIN 6892)", "contact", sharing=2),
    Variant("uniform flank", "flank", sharing=1),
    Variant("uniform flank, rising to the surface", "flank", "surface", sharing=1),
    Variant("uniform flank, rising to the floor", "flank", "floor", sharing=1),
    Variant("uniform flank, two keys (DIN 6892)", "flank", sharing=2),
    Variant("seat", "seat", sharing=1),
)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("loadcase", nargs="?", default=str(Path(__file__).parents[1] / "loadcases" / "cvt_rear_axle.yaml"))
    ap.add_argument("--mesh", default="default")
    args = ap.parse_args()
    model = shaftfem.load(args.loadcase)
    res = key_load_study(model, VARIANTS, args.mesh)
    closed = shaftfem.check(model, fe=False)
    print(f"{model.name}: {args.mesh} mesh; closed-form thin-wall fatigue FOS {closed.fatigue.fos:.3g}")
    ref = res["uniform flank"]
    print(
        "\n| variant | keyseat peaks, MPa (case) | FE fatigue FOS (fatigue FOS) | life (cycles) "
        "| duty life: blocks, km, h, "
        "at | linearized: membrane / m+b MPa, FOS | shakedown: range MPa, FOS |"
    )
    print("|---|---|---|---|---|---|---|")
    for v in VARIANTS:
        r = res[v.label]
        peaks = []
        for ks in model.shaft.keyseats:
            case = max(model.cases, key=lambda c: r.peak(ks.name, c))
            peaks.append(f"{ks.name} {r.peak(ks.name, case) / 1e6:.1f} ({case})")
        lin = min((c for c in r.static if c.method == "linearized ligament"), key=lambda c: c.fos)
        sd = next(c for c in r.static if c.method == "shakedown" and c.feature == lin.feature)
        life = r.fatigue.life_cycles
        du = r.duty
        duty = (
            "-"
            if du is None
            else (
                f"{du.life_blocks:.3g}, {du.life_km if du.life_km is not None else float('nan'):.3g}, "
                f"{du.life_hours if du.life_hours is not None else float('nan'):.3g}, {du.governed_by}"
            )
        )
        fe_fos = r.fatigue.fe.min_fos if r.fatigue.fe is not None else float("nan")
        print(
            f"| {v.label} | {'; '.join(peaks)} | {fe_fos:.3g} ({r.fatigue.fos:.3g}) "
            f"| {'infinite' if math.isinf(life) else f'{life:.3g}'} "
            f"| {duty} | {lin.feature}: {lin.line.sigma_m / 1e6:.0f} / {lin.line.sigma_mb / 1e6:.0f}, {lin.fos:.3g} "
            f"| {sd.line.range / 1e6:.0f}, {sd.fos:.3g} |"
        )
    print("\nSensitivity of the keyed keyseats' peaks against the uniform flank with one key:")
    keyed = [(k.keyseats[0], max(model.cases, key=lambda c, n=k.keyseats[0]: ref.peak(n, c))) for k in model.keys]
    for top in keyed:
        for v in VARIANTS:
            r = res[v.label]
            print(
                f"  {v.label:40s} {top[0]} {top[1]}: {r.peak(*top) / 1e6:8.1f} MPa  "
                f"{r.peak(*top) / ref.peak(*top) - 1:+.1%}"
            )
    for v in VARIANTS:
        print(f"\n{v.label}: " + "; ".join(f"{n}: {t}" for n, t in res[v.label].torque_input.items()))


if __name__ == "__main__":
    main()
