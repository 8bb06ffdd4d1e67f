"""Solid model and STL of the shaft against volumes derived here.

The test shaft has everything the geometry builds: a step up and a step down with
shoulder fillets, a hollow and a solid part, an end-milled and a sled-runner keyseat at
arbitrary angles, each with a floor-corner fillet, and seats clipped by the shaft ends.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy.integrate import quad

from shaftfem.fe import geometry as G
from shaftfem.model import Case, Finish, Keyseat, Load, Material, Model, Segment, Shaft, Support
from shaftfem.output.stl import write_stl

STEEL = Material("steel", E=205e9, nu=0.29, Sut=400e6, Sy=300e6, density=7850)
# segments: (x0, length, od, id, shoulder fillet into it)
SEGS = [(0.0, 0.060, 0.030, 0.016, 0.0), (0.060, 0.080, 0.040, 0.0, 0.002), (0.140, 0.060, 0.032, 0.0, 0.0015)]
END_MILL = Keyseat("em", 0.100, 0.040, 0.010, 0.005, math.radians(37.0), "end-milled", 0.0006)
SLED = Keyseat("sr", 0.030, 0.020, 0.005, 0.002, math.radians(200.0), "sled-runner", 0.0003)


def shaft() -> Shaft:
    return Shaft("test", tuple(Segment(*s) for s in SEGS), (END_MILL, SLED))


def model() -> Model:
    sup = (Support("A", 0.0, 0.016), Support("B", 0.170, 0.020, axial=True))
    loads = (
        Load("hub", 0.100, 0.050, Fy=-100.0),
        Load("end", 0.200, 0.030, torque=10.0),
        Load("drive", 0.030, 0.020, torque=-10.0),
    )
    return Model("t", Path("t.yaml"), shaft(), STEEL, Finish.everywhere("machined"), 0.99, sup, {"c": Case("c", loads)})


# ------------------------------------------------------------------ exact volume, derived here
def spandrel(r: float) -> tuple[float, float]:
    """Area of a fillet's spandrel (square r² minus the quarter disc) and its centroid's
    distance from either face: ∫x dA = r³/2 - (πr²/4)(r - 4r/(3π)) = r³(5/6 - π/4)."""
    area = (1 - math.pi / 4) * r**2
    return area, r**3 * (5 / 6 - math.pi / 4) / area


def shoulder_volume(R_small: float, r: float) -> float:
    """Pappus: the spandrel in the corner at radius R_small + d, revolved."""
    a, d = spandrel(r)
    return 2 * math.pi * (R_small + d) * a


def end_milled_removed(ks: Keyseat, R: float) -> float:
    """Flat floor at R - t: straight part (L - b) times the section between the floor and
    the circle, plus one disc of radius b/2 (the two rounded ends), minus the fillet
    material left in the corners (Pappus around the end arcs)."""
    b, t, r = ks.width, ks.depth, ks.fillet
    yf, a = R - t, b / 2
    section = a * math.sqrt(R**2 - a**2) + R**2 * math.asin(a / R) - b * yf
    disc = quad(lambda z: 2 * math.sqrt(a**2 - z**2) * (math.sqrt(R**2 - z**2) - yf), -a, a)[0]
    A, d = spandrel(r)
    fillet = 2 * (ks.length - b) * A + 2 * math.pi * (a - d) * A
    return (ks.length - b) * section + disc - fillet


def sled_runner_removed(ks: Keyseat, R: float) -> float:
    """Per slice z across the width: the full-depth floor length L times the depth to the
    surface, plus the two half caps of the cutter circle (radius Rc) below the surface.
    Fillets along the floor and both run-outs on each wall (Pappus on the arcs, whose
    centre lies on the air side: radius Rc + d)."""
    b, t, r = ks.width, ks.depth, ks.fillet
    Rc = G.sled_runner_cutter_radius(ks, 2 * R)
    yf = R - t

    def cap(h):  # area of a circle segment of height h
        return Rc**2 * math.acos((Rc - h) / Rc) - (Rc - h) * math.sqrt(2 * Rc * h - h * h)

    area = quad(lambda z: ks.length * (math.sqrt(R**2 - z**2) - yf) + cap(math.sqrt(R**2 - z**2) - yf), -b / 2, b / 2)[
        0
    ]
    A, d = spandrel(r)
    ys = math.sqrt(R**2 - (b / 2) ** 2)  # the surface along the walls
    phi = math.acos((yf + Rc - ys) / Rc)  # run-out arc angle from the floor to the surface
    fillet = 2 * (ks.length * A + 2 * phi * (Rc + d) * A)
    return area - fillet


def exact_volume() -> float:
    v = sum(math.pi / 4 * (od**2 - id_**2) * L for _, L, od, id_, _ in SEGS)
    v += shoulder_volume(0.015, 0.002) + shoulder_volume(0.016, 0.0015)  # small side of each step
    v -= end_milled_removed(END_MILL, 0.020) + sled_runner_removed(SLED, 0.015)
    return v


# ------------------------------------------------------------------ tests
def test_solid_volume_matches_exact_closed_form():
    # The OCC solid's volume is exact (no faceting): it must match the closed form to the
    # precision of the closed form's own quadratures, 1e-6 of the shaft; the keyseats
    # (1.2 % of it) are checked to 0.1 % of their removed volume.
    with G.gmsh_session() as gmsh:
        geo = G.build(gmsh, shaft())
        vol = gmsh.model.occ.getMass(3, geo.volumes[0])
    exact = exact_volume()
    removed = end_milled_removed(END_MILL, 0.020) + sled_runner_removed(SLED, 0.015)
    assert abs(vol - exact) < 1e-3 * removed
    # the end mill removes less than its prism L·b·t would suggest (rounded ends),
    # the sled runner more (its run-outs), so Shaft.volume() is only an approximation
    assert end_milled_removed(END_MILL, 0.020) < END_MILL.length * END_MILL.width * END_MILL.depth
    assert sled_runner_removed(SLED, 0.015) > SLED.length * SLED.width * SLED.depth


def test_stl_is_watertight_and_matches_volume(tmp_path):
    m = model()
    info = write_stl(m, tmp_path / "shaft.stl")
    assert info["watertight"]
    assert abs(info["rel_error"]) < 0.005  # against Shaft.volume(), as the STL export checks
    assert info["volume_m3"] == pytest.approx(exact_volume(), rel=0.0035)  # 48 chords: -0.29 %
    assert info["mass_kg"] == pytest.approx(info["volume_m3"] * STEEL.density)
    mesh = trimesh.load(tmp_path / "shaft.stl")  # written in mm
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume == pytest.approx(info["volume_m3"] * 1e9, rel=1e-9)


def test_groups_are_the_seats_and_keyseats():
    m = model()
    with G.gmsh_session() as gmsh:
        geo = G.build(gmsh, m.shaft, G.seats(m))
        area = {k: sum(gmsh.model.occ.getMass(2, f) for f in v) for k, v in geo.groups.items()}
        centre = {
            k: np.mean([gmsh.model.occ.getCenterOfMass(2, f) for f in v], axis=0) for k, v in geo.groups.items() if v
        }
    # the hub seat [75, 125] mm on the 40 mm segment minus the end-milled keyseat's opening
    ks_open = area["hub:hub"]
    assert ks_open < math.pi * 0.040 * 0.050 and ks_open > math.pi * 0.040 * 0.050 - 0.040 * 0.011
    # clipped seats: "end" [185, 200] mm on the 32 mm segment, bearing A [0, 8] mm on the 30 mm
    # tube (clear of the sled runner, whose run-out begins at 9.2 mm)
    assert area["hub:end"] == pytest.approx(math.pi * 0.032 * 0.015, rel=1e-9)
    assert area["bearing:A"] == pytest.approx(math.pi * 0.030 * 0.008, rel=1e-9)
    # keyseat faces sit at their angles; fillets are found and lie inside their keyseat
    for ks in (END_MILL, SLED):
        c = centre[f"keyseat:{ks.name}"]
        assert math.atan2(c[2], c[1]) == pytest.approx(math.atan2(math.sin(ks.angle), math.cos(ks.angle)), abs=1e-6)
        assert geo.groups[f"fillet:{ks.name}"]
        assert set(geo.groups[f"fillet:{ks.name}"]) <= set(geo.groups[f"keyseat:{ks.name}"])
    # both shoulder fillets: a torus of revolution each
    assert geo.groups["shoulder:0"] and geo.groups["shoulder:1"]
