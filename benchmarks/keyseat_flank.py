"""Peterson's keyseat with the torque entering through the key's flank, against the torque passing.

Peterson's proportions (Shigley 9th ed. Table 7-1): solid d = 40 mm, end-milled keyseat b = d/4,
t = d/8, floor radius r = 0.021·d, 30 mm long at x = 120 mm; bearings at 10 and 230 mm.
  - "passing": T = 100 N·m enters at a hub at 25 mm and leaves at 215 mm (seat tractions): the
    keyseat sees the full torque, as in Peterson's chart (Kts 3.0);
  - "through the flank": the hub sits over the keyseat (seat 30 mm) with a key (form A, bearing
    length l - b = 20 mm); its torque enters as pressure on the loaded flank and leaves at 215 mm.
Prints a Markdown table of the keyseat's peak max principal stress over 16T/(πd³) (Peterson's Kts)
and its von Mises peak, per mesh preset.

    python benchmarks/keyseat_flank.py [--mesh default fine]
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

from shaftfem import fe
from shaftfem.fe.field import principal, von_mises
from shaftfem.model import Case, Finish, Key, Keyseat, Load, Material, Model, Segment, Shaft, Support

D, T = 0.040, 100.0
STEEL = Material("steel", E=205e9, nu=0.29, Sut=400e6, Sy=300e6, density=7850)


def model(through_flank: bool) -> Model:
    ks = Keyseat("k", 0.120, 0.030, D / 4, D / 8, 0.0, "end-milled", 0.021 * D)
    shaft = Shaft("peterson", (Segment(0.0, 0.240, D, 0.0),), (ks,))
    sup = (Support("A", 0.010, 0.010), Support("B", 0.230, 0.010, axial=True))
    x_in = 0.120 if through_flank else 0.025
    loads = (Load("in", x_in, 0.030 if through_flank else 0.010, torque=T), Load("out", 0.215, 0.010, torque=-T))
    keys = (Key("key", ("k",), D / 8 * 1.6, STEEL),) if through_flank else ()
    return Model(
        "peterson",
        Path("peterson.yaml"),
        shaft,
        STEEL,
        Finish.everywhere("machined"),
        0.99,
        sup,
        {"torsion": Case("torsion", loads)},
        keys=keys,
    )


def peaks(m: Model, mesh: str) -> tuple[float, float, float, float]:
    t0 = time.perf_counter()
    field = fe.run(m, mesh)
    S = field.stress(m.cases["torsion"])
    reg = np.unique(np.concatenate([field.regions[g] for g in ("keyseat:k", "fillet:k")]))
    nominal = 16 * T / (math.pi * D**3)
    s1 = principal(S[reg])[:, 0]
    i = int(np.argmax(s1))
    return (
        float(s1[i] / nominal),
        float(von_mises(S[reg]).max() / 1e6),
        float(field.nodes[reg[i], 0] * 1e3),
        time.perf_counter() - t0,
    )


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", nargs="+", default=["default", "fine"])
    args = ap.parse_args(argv)
    print("| mesh | torque | Kts (σ1 peak / 16T/πd³) | σvM peak (MPa) | peak at x (mm) | run (s) |")
    print("|---|---|---|---|---|---|")
    for mesh in args.mesh:
        for label, flank in (("passing the keyseat", False), ("entering through the flank", True)):
            k, vm, x, dt = peaks(model(flank), mesh)
            print(f"| {mesh} | {label} | {k:.3f} | {vm:.1f} | {x:.1f} | {dt:.1f} |")


if __name__ == "__main__":
    main()
