"""End-milled keyseat in a solid shaft against Peterson's stress-concentration factors.

Peterson's proportions (Shigley 9th ed., Table 7-1 and FATIGUE-NOTES): width b = d/4,
depth t = d/8, floor-corner radius r = 0.021·d, for which the charts give Kt = 2.15
(Shigley's first estimate 2.14) in bending and Kts = 3.0 in torsion.

Definitions (as Peterson's): bending Kt = max |σx| on the keyseat over 32M/(πd³);
torsion Kts = max principal stress on the keyseat over 16T/(πd³). The shaft is loaded
in four-point bending (M uniform, no shear, over the keyseat) and in pure torsion by
hubs at least 1.25 d from the keyseat.

Tolerances: 10 % against the charts (the chart values are read to ±0.05 and Peterson's
keyseat length and end-mill geometry are not the model's); the mesh convergence step
default → fine must move each peak by less than 2 %. (For Peterson's proportions the
default preset reaches the ladder's rung 1; the preset's stated 5 % covers fillets
hundreds of radii long, which its budget meshes coarser - mesh.PRESETS.)
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from shaftfem import fe
from shaftfem.beam.statics import solve_statics
from shaftfem.fe import crosscheck
from shaftfem.fe.field import principal, von_mises_coordinates
from shaftfem.fe.gradient import normal_gradient
from shaftfem.model import Case, Finish, Keyseat, Load, Material, Model, Segment, Shaft, Support

D = 0.040
F, ARM, T = 1000.0, 0.040, 100.0  # N, m (load seat to support), N·m
STEEL = Material("steel", E=205e9, nu=0.29, Sut=400e6, Sy=300e6, density=7850)


def peterson_model() -> Model:
    ks = Keyseat("k", 0.120, 0.030, D / 4, D / 8, 0.0, "end-milled", 0.021 * D)
    shaft = Shaft("peterson", (Segment(0.0, 0.240, D, 0.0),), (ks,))
    sup = (Support("A", 0.010, 0.010), Support("B", 0.230, 0.010, axial=True))
    cases = {
        # supports at 10/230 mm, loads at 50/190 mm: M = F·ARM between the loads, V = 0
        "bending": Case("bending", (Load("P1", 0.010 + ARM, 0.010, Fy=-F), Load("P2", 0.230 - ARM, 0.010, Fy=-F))),
        "torsion": Case("torsion", (Load("T1", 0.025, 0.010, torque=T), Load("T2", 0.215, 0.010, torque=-T))),
    }
    return Model("peterson", Path("peterson.yaml"), shaft, STEEL, Finish.everywhere("machined"), 0.99, sup, cases)


def factors(field, model) -> tuple[float, float]:
    reg = field.regions["keyseat:k"]
    sb = field.stress(model.cases["bending"])[reg]
    st = field.stress(model.cases["torsion"])[reg]
    kt = np.abs(sb[:, 0]).max() / (32 * F * ARM / (math.pi * D**3))
    kts = principal(st)[:, 0].max() / (16 * T / (math.pi * D**3))
    return float(kt), float(kts)


@pytest.fixture(scope="module")
def fields(peterson_default):
    m, default = peterson_default
    return m, {"default": default, "fine": fe.run(m, "fine")}


@pytest.fixture(scope="module")
def peaks(fields):
    m, f = fields
    return {mesh: factors(f[mesh], m) for mesh in f}


@pytest.mark.slow
def test_bending_kt_matches_peterson(peaks):
    kt, _ = peaks["fine"]
    assert kt == pytest.approx(2.14, rel=0.10)


@pytest.mark.slow
def test_torsion_kts_matches_peterson(peaks):
    _, kts = peaks["fine"]
    assert kts == pytest.approx(3.0, rel=0.10)


@pytest.mark.slow
def test_default_mesh_is_converged_to_fine(peaks):
    for d, f in zip(peaks["default"], peaks["fine"]):
        assert abs(d / f - 1) < 0.02, (peaks["default"], peaks["fine"])


@pytest.mark.slow
def test_kt_fe_and_kts_fe_are_petersons_definitions(fields):
    """The results' kt_fe / kts_fe (max principal stress over the nominal, from the case's bending
    alone at every orientation and its torque alone) against the same definitions computed here on
    the keyseat's own nodes: bending sagging puts the +y keyseat in compression, so the tension side
    is the loads turned by 180°."""
    m, f = fields
    field = f["fine"]
    feats = {c: fc.features["k"] for c, fc in crosscheck.fe_case_results(m, solve_statics(m), field).items()}
    reg = field.regions["keyseat:k"]
    s1 = max(
        principal(field.stress(m.cases["bending"], rot, parts=("Fy", "Fz"))[reg])[:, 0].max() for rot in (0.0, math.pi)
    )
    kt_s1 = s1 / (32 * F * ARM / (math.pi * D**3))
    kts_s1 = principal(field.stress(m.cases["torsion"])[reg])[:, 0].max() / (16 * T / (math.pi * D**3))
    # the results' search covers the keyseat's surroundings and 72 orientations: never below,
    # and within 2 % of, the peak on the keyseat itself at the two principal orientations
    assert kt_s1 <= feats["bending"].kt_fe * (1 + 1e-9) and feats["bending"].kt_fe == pytest.approx(kt_s1, rel=0.02)
    assert feats["torsion"].kts_fe == pytest.approx(kts_s1, rel=0.02)
    assert feats["bending"].kts_fe is None and feats["torsion"].kt_fe is None  # no torque / no bending there
    # where it sits (issue 10): in bending above Shigley's Table 7-1 first estimate 2.14 (the review's
    # converged FE: about 2.33 on σx and 2.5 on σ1); in torsion near the chart's 3.0
    assert feats["bending"].kt_fe > 2.14
    assert feats["torsion"].kts_fe == pytest.approx(3.0, rel=0.10)
    print(
        f"Peterson keyseat, fine mesh: kt_fe (σ1) {feats['bending'].kt_fe:.3f}, |σx| {factors(field, m)[0]:.3f}, "
        f"kts_fe {feats['torsion'].kts_fe:.3f}"
    )


def _gradient_at_peak(field, model, case, parts, rotate=0.0):
    """G = -(1/v)·dv/ds at the keyseat's von Mises peak node (1/m), from fe.gradient."""
    reg = np.unique(np.concatenate([field.regions[g] for g in ("keyseat:k", "fillet:k")]))
    ng = normal_gradient(field, reg)
    u = von_mises_coordinates(field.stress(model.cases[case], rotate, parts)[ng.nodes])
    du = von_mises_coordinates(ng.of(model.cases[case], rotate, parts))
    i = int(np.argmax(np.linalg.norm(u, axis=1)))
    return float(-(u[i] @ du[i]) / (u[i] @ u[i]))


@pytest.mark.slow
def test_stress_gradient_at_the_fillet_matches_the_notch_root_estimate(fields):
    """Relative stress gradient at the keyseat's peak (issue 10, notch: gradient) against Siebel and
    Stieler's notch-root values (VDI-Z. 97, 1955; the basis of the FKM guideline's G formulas):
    2/r + 2/d in bending and 1/r + 2/d in torsion of a notched round bar (r = 0.84 mm, d = 40 mm:
    2.43 and 1.24 mm⁻¹). Those are for circumferential notches, a keyseat fillet is a longitudinal
    one: 10 % on the fine mesh. The default mesh resolves the gradient less well than the peak
    (measured 2.13 / 0.70 mm⁻¹ against fine 2.37 / 1.17): its G is lower, so its support factor is
    lower (conservative; n_τ 1.22 against 1.27 for this steel), which the test also holds."""
    m, f = fields
    r = 0.021 * D
    Gb = {mesh: _gradient_at_peak(f[mesh], m, "bending", ("Fy", "Fz")) for mesh in f}
    Gt = {mesh: _gradient_at_peak(f[mesh], m, "torsion", ("T",)) for mesh in f}
    assert Gb["fine"] == pytest.approx(2 / r + 2 / D, rel=0.10)
    assert Gt["fine"] == pytest.approx(1 / r + 2 / D, rel=0.10)
    assert Gb["default"] < Gb["fine"] and Gt["default"] < Gt["fine"]
