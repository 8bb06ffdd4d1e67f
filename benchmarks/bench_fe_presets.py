"""Peak stresses at keyseat fillets on every rung of the mesh ladder (mesh.LADDER).

    python benchmarks/bench_fe_presets.py [--meshes coarse default fine 1/1 5/2 ...] [--which peterson tube]

Two keyseats, each loaded in four-point bending (M uniform over the keyseat) and in pure
torsion, as in tests/test_fe_keyseat.py:
- peterson: solid shaft d = 40 mm, end-milled keyseat b = d/4, t = d/8, r = 0.021 d,
  30 mm long (Peterson's proportions; charts: Kt 2.15, Kts 3.0);
- tube: the CVT axle's 32/25 tube with its DIN 6885 4x2.5x45 mm keyseat, r = 0.2 mm, 1 mm
  ligament above the bore.
A mesh is a preset name or "k/e": rung k along the fillets, rung e at their toroidal
ends (what a preset picks for a given budget; the CVT axle's default is 4/2).
Printed per mesh: the rungs used, elements, DOFs, wall time, bending Kt (max |σx| /
nominal), torsion Kts (max principal / nominal shear), and the von Mises ratios of both,
so each preset's accuracy is the distance from the finest mesh.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

from shaftfem import fe
from shaftfem.fe import mesh as M
from shaftfem.fe.field import principal, von_mises
from shaftfem.model import Case, Finish, Keyseat, Load, Material, Model, Segment, Shaft, Support

STEEL = Material("steel", E=205e9, nu=0.29, Sut=400e6, Sy=300e6, density=7850)
F, ARM, T = 1000.0, 0.040, 100.0


def keyseat_model(kind: str) -> tuple[Model, float, float]:
    """(model, od, id) with the keyseat 'k' at x = 120 mm of a 240 mm shaft."""
    if kind == "peterson":
        od, idd = 0.040, 0.0
        ks = Keyseat("k", 0.120, 0.030, od / 4, od / 8, 0.0, "end-milled", 0.021 * od)
    else:
        od, idd = 0.032, 0.025
        ks = Keyseat("k", 0.120, 0.045, 0.004, 0.0025, 0.0, "end-milled", 0.0002)
    shaft = Shaft(kind, (Segment(0.0, 0.240, od, idd),), (ks,))
    sup = (Support("A", 0.010, 0.010), Support("B", 0.230, 0.010, axial=True))
    cases = {
        "bending": Case("bending", (Load("P1", 0.010 + ARM, 0.010, Fy=-F), Load("P2", 0.230 - ARM, 0.010, Fy=-F))),
        "torsion": Case("torsion", (Load("T1", 0.025, 0.010, torque=T), Load("T2", 0.215, 0.010, torque=-T))),
    }
    return Model(kind, Path(f"{kind}.yaml"), shaft, STEEL, Finish.everywhere("machined"), 0.99, sup, cases), od, idd


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--meshes", nargs="+", default=["coarse", "default", "fine"])
    ap.add_argument("--which", nargs="+", default=["peterson", "tube"])
    args = ap.parse_args(argv)
    for kind in args.which:
        m, od, idd = keyseat_model(kind)
        c = math.pi * (od**4 - idd**4)
        s_nom, t_nom = 32 * F * ARM * od / c, 16 * T * od / c
        print(f"{kind}: nominal σ {s_nom / 1e6:.2f} MPa, τ {t_nom / 1e6:.2f} MPa")
        print("  mesh      rungs  elements    DOFs   time s   Kt(σx)  Kts(σ1)  vm/σ   vm/√3τ")
        for mesh in args.meshes:
            if "/" in mesh:
                k, e = map(int, mesh.split("/"))
                mesh_arg = M.Preset(rung=e, budget=0, keyseat=1.0, plain=2.0, end_rung=e, fixed=k)
            else:
                mesh_arg = mesh
            t0 = time.perf_counter()
            field = fe.run(m, mesh_arg)
            dt = time.perf_counter() - t0
            reg = field.regions["keyseat:k"]
            sb, st = field.stress(m.cases["bending"])[reg], field.stress(m.cases["torsion"])[reg]
            rungs = f"{field.info['rung']}/{field.info['end_rung']}"
            print(
                f"  {mesh:8s} {rungs:>6s} {field.info['elements']:9d} {field.info['dofs']:8d} {dt:8.1f}"
                f"   {np.abs(sb[:, 0]).max() / s_nom:6.3f}   {principal(st)[:, 0].max() / t_nom:6.3f}"
                f"  {von_mises(sb).max() / s_nom:6.3f}  {von_mises(st).max() / (math.sqrt(3) * t_nom):6.3f}",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
