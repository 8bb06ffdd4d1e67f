"""Critical speed and bearing slopes (shaftfem.beam.dynamics) against closed forms derived here.

Closed forms: the uniform simply supported beam's first mode ωn = (π/L)²·√(EI/(ρA)) (Euler-
Bernoulli); a massless span with a central point mass ω = √(48EI/(m L³)); the slope at the support
of a simply supported beam under a central load θ = P·L²/(16EI). Tolerance 1 % (the issue) on the
first mode; the FE is far tighter (Hermite cubics converge as h⁴), so 1e-4 is asserted too.
"""

import math

import pytest
from conftest import LOADCASES
from helpers import base_case, write_case

from shaftfem.beam import dynamics as D
from shaftfem.beam.statics import solve_statics
from shaftfem.io.loadcase import load_model
from shaftfem.model import Material, Segment, Shaft
from shaftfem.output.results import dynamics_json

STEEL = Material("steel", E=207e9, nu=0.292, Sut=400e6, Sy=300e6, density=7800.0)


def tube(L, od, id=0.0) -> Shaft:
    return Shaft("tube", (Segment(0.0, L, od, id),))


@pytest.mark.parametrize("od,id", [(0.032, 0.025), (0.019, 0.0), (0.035, 0.028)])
def test_uniform_simply_supported_first_mode(od, id):
    L = 0.88
    s = tube(L, od, id)
    seg = s.segments[0]
    omega = (math.pi / L) ** 2 * math.sqrt(STEEL.E * seg.I / (STEEL.density * seg.area))
    cs = D.critical_speeds(s, STEEL, [0.0, L])
    assert cs.first == pytest.approx(omega, rel=0.01)
    assert cs.first == pytest.approx(omega, rel=1e-4)
    # second mode (2π/L)²·√(EI/ρA): 4 ω1
    assert cs.omega[1] == pytest.approx(4 * omega, rel=1e-3)
    # the mode shape is sin(πx/L): symmetric, one half-wave
    import numpy as np

    w = cs.modes[0]
    assert np.allclose(np.abs(w), np.abs(np.sin(np.pi * cs.x / L)), atol=1e-3)


def test_rayleigh_bounds_the_eigenvalue():
    """The Rayleigh quotient of any admissible shape is ≥ ω1²; the gravity shape is close to the mode."""
    L = 0.63
    s = tube(L, 0.032, 0.025)
    masses = [("m", 0.2, 4.0)]
    w_eig = D.critical_speeds(s, STEEL, [0.0, L], masses).first
    w_ray = D.rayleigh_speed(s, STEEL, [0.0, L], masses)
    assert w_eig <= w_ray <= 1.01 * w_eig


def test_central_point_mass_on_a_light_span():
    """Derived: a span whose own mass is negligible carrying m at mid-span: ω = √(k/m), k = 48EI/L³.

    Density 1 kg/m³: the 200 mm tube weighs 3.6e-5 kg, 2e-5 of the 2 kg mass, so its effect on ω
    is below 1e-5 (tolerance 1e-4)."""
    light = Material("light", E=207e9, nu=0.3, Sut=4e8, Sy=3e8, density=1.0)
    L, m = 0.2, 2.0
    s = tube(L, 0.019, 0.0114)
    k = 48 * light.E * s.segments[0].I / L**3
    cs = D.critical_speeds(s, light, [0.0, L], [("sprocket", L / 2, m)])
    assert cs.first == pytest.approx(math.sqrt(k / m), rel=1e-4)
    assert D.rayleigh_speed(s, light, [0.0, L], [("sprocket", L / 2, m)]) == pytest.approx(math.sqrt(k / m), rel=1e-4)


def test_stepped_shaft_lies_between_its_uniform_bounds():
    """A shaft stepped from d1 to d2 has its first mode between the all-d1 and all-d2 shafts'
    (both E·I and ρ·A scale, so ω ∝ d for a solid shaft: a bracket, not a closed form)."""
    L = 0.6
    stepped = Shaft("stepped", (Segment(0.0, 0.3, 0.030), Segment(0.3, 0.3, 0.040)))
    lo = D.critical_speeds(tube(L, 0.030), STEEL, [0.0, L]).first
    hi = D.critical_speeds(tube(L, 0.040), STEEL, [0.0, L]).first
    mid = D.critical_speeds(stepped, STEEL, [0.0, L]).first
    assert lo < mid < hi
    assert hi / lo == pytest.approx(40 / 30, rel=1e-6)


def test_bearing_slope_against_closed_form(tmp_path):
    """Simply supported span 400 mm (bearings at 100, 500 of a 600 mm 30/24 tube), central load P:
    θ = P·L²/(16EI) at each bearing (the unloaded overhangs stay straight)."""
    data = base_case()
    data["cases"] = {"drive": {"loads": [{"name": "hub", "x": 300, "width": 40, "force": [-1000, 0]}]}}
    data["fatigue"] = {"cycle": ["drive"]}
    m = load_model(write_case(tmp_path, data))
    st = solve_statics(m)
    I = math.pi / 64 * (0.030**4 - 0.024**4)
    theta = 1000 * 0.4**2 / (16 * m.material.E * I)
    slopes = D.bearing_slopes(m, st)["drive"]
    assert slopes["A"] == pytest.approx(theta, rel=1e-6)
    assert slopes["B"] == pytest.approx(theta, rel=1e-6)


def test_dynamics_check_of_the_cvt_axle():
    path = LOADCASES / "cvt_rear_axle_vehicle.yaml"
    m = load_model(path)
    res = D.check(m, solve_statics(m))
    # highest axle speed: engine maximum 8125 rpm through Cmin·Sr2 (paper Table 11, Gaged GX9, 47/15)
    assert res.max_operating * 30 / math.pi == pytest.approx(8125 / (0.95 * 3.133), rel=1e-9)
    # the mounted masses of the drivetrain section: sprocket 4 kg at 200 mm, disc 3 kg at 680 mm (paper)
    assert [(n, x, mm) for n, x, mm in res.masses] == [("sprocket", 0.2, 4.0), ("disc", 0.68, 3.0)]
    # masses lower the bare 630 mm span's critical speed; and the critical speed beats the margin
    bare = D.critical_speeds(m.shaft, m.material, [s.x for s in m.supports]).first
    assert res.first_critical < bare
    assert res.critical_ok and res.margin == pytest.approx(res.first_critical / res.max_operating)
    # the self-aligning bearings' limit (Shigley 9th ed. Table 7-2, 0.026-0.052 rad: the upper end) and
    # the statics' slopes
    assert res.slope_limit == 0.052
    st = solve_statics(m)
    assert res.slopes["braking"]["bearing-right"] == pytest.approx(
        st.cases["braking"].bearing_slopes(m.supports)["bearing-right"], rel=1e-12
    )
    out = dynamics_json(res)
    assert out["bearing_slope_ok"] is True and out["critical_speed_ok"] is True


def test_slope_limit_sources():
    # Shigley 9th ed. Table 7-2: the upper end of each type's range
    assert D.slope_limit(None, None) == (
        0.003,
        "Shigley 9th ed. Table 7-2, deep-groove ball 0.001-0.003 rad (the upper end)",
    )
    assert D.slope_limit("tapered roller", None)[0] == 0.0012
    assert D.slope_limit("Tapered-Roller", None)[0] == 0.0012  # the user's spelling
    assert D.slope_limit("cylindrical roller", None)[0] == 0.0012
    assert D.slope_limit("spherical ball", None)[0] == 0.052
    assert D.slope_limit("tapered roller", 0.002) == (0.002, "given")
