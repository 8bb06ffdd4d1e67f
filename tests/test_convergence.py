"""Mesh convergence: the Richardson estimate and its error band (fe.convergence), on sequences
derived here, on a Lamé cylinder whose answer is exact, and `check --mesh converged`.

Sources: Roache, Verification and Validation in Computational Science and Engineering (1998)
and Celik et al., J. Fluids Eng. 130 (2008) 078001 (observed order, GCI with Fs = 1.25);
Roache, J. Fluids Eng. 133 (2011) 115501 (no reasonable observed order: the formal order and
Fs = 3); the half-range rule for oscillating levels is the project's (fe.convergence); Lamé's
thick cylinder under internal pressure p with free ends (Timoshenko & Goodier, Theory of
Elasticity, 3rd ed., §33): σθ(a) = p(b² + a²)/(b² − a²), σr(a) = −p, σz = 0, exact in 3D for a
finite tube with free ends.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import LOADCASES
from pdftools import pdf_text

import shaftfem.fe.mesh as M
from shaftfem.cli import main
from shaftfem.fe.assembly import Faces, facet_quad, from_shaft_mesh, load_vector, rigid_modes, stiffness
from shaftfem.fe.convergence import FS_THREE, richardson
from shaftfem.fe.field import von_mises
from shaftfem.fe.linsolve import solve_constrained
from shaftfem.fe.recovery import nodal_stress
from shaftfem.model import Segment, Shaft

R2 = math.sqrt(2.0)


def test_a_power_law_is_extrapolated_exactly():
    """f(h) = 2 + 3·h^1.5 at h = 1, 1/√2, 1/2: Richardson's estimate is exact for a pure power
    law (to round-off, 1e-12), the observed order is 1.5, and the band is Roache's
    1.25·|f₂ − f₁|/(r^p − 1)."""
    h = np.array([1.0, 1 / R2, 0.5])
    f = 2 + 3 * h**1.5
    r = richardson(f, R2)
    assert r.observed and r.trend == "converging"
    assert r.order == pytest.approx(1.5, abs=1e-12)
    assert r.estimate == pytest.approx(2.0, abs=1e-12)
    assert r.error == pytest.approx(FS_THREE * abs(f[2] - f[1]) / (R2**1.5 - 1), rel=1e-12)
    assert r.low <= 2.0 <= r.high


def test_oscillating_or_two_levels_give_the_finest_level_and_a_wide_band():
    """Levels 2.30, 2.36, 2.33 swing: nothing is extrapolated (estimate 2.33), the band is
    3 × half the range = 0.09, and never below the two-level GCI with order 2 (3·0.03/1 = 0.09
    here, equal by construction of r = √2: r² − 1 = 1)."""
    r = richardson([2.30, 2.36, 2.33], R2)
    assert not r.observed and r.trend == "oscillating"
    assert r.estimate == 2.33
    assert r.error == pytest.approx(0.09, abs=1e-12)
    grow = richardson([100.0, 102.0, 106.0], R2)  # steps grow: diverging
    assert grow.trend == "diverging" and not grow.observed
    assert grow.estimate == 106.0 and grow.error == pytest.approx(3 * 4.0 / (R2**2 - 1), rel=1e-12)
    quiet = richardson([114.0, 114.3, 115.2], R2)  # steps under 1 %: mesh noise
    assert quiet.trend == "within noise" and quiet.estimate == 115.2
    two = richardson([1.0, 0.9], 2.0)
    assert not two.observed and two.order == 2.0
    assert two.error == pytest.approx(max(1.5 * 0.1, 3 * 0.1 / 3), abs=1e-12)  # 3 x half-range, >= GCI
    with pytest.raises(ValueError):
        richardson([1.0], 2.0)


def _lame_peak(plain: float) -> tuple[float, int]:
    """The largest nodal von Mises stress on the bore / p of a 40/20 mm tube, 20 mm long, under
    internal pressure, meshed uniformly at ``plain`` × the wall."""
    a, b, L, p = 0.010, 0.020, 0.020, 1e6
    sm = M.generate(
        Shaft("lame", (Segment(0.0, L, 2 * b, 2 * a),)), M.Preset(rung=0, budget=1e12, keyseat=1.0, plain=plain)
    )
    fm = from_shaft_mesh(sm)
    V = fm.nodes[fm.face_nodes(fm.boundary)[:, :3]]  # (nf, 3 vertices, xyz)
    on_bore = np.all(np.abs(np.hypot(V[..., 1], V[..., 2]) - a) < 1e-7, axis=1)
    q = facet_quad(fm, Faces(fm.boundary.tet[on_bore], fm.boundary.local[on_bore]))
    F = load_vector(fm, q, -p * q.normals)[:, None]  # pressure: traction −p·n (n outward)
    R = rigid_modes(fm.nodes)
    assert np.abs(R.T @ F).max() < 1e-9 * p * q.area  # a closed ring of pressure: balanced
    F -= R @ np.linalg.solve(R.T @ R, R.T @ F)  # remove the round-off resultant
    sol = solve_constrained(stiffness(fm, 210e9, 0.3), F, None, fm.nodes)
    S = nodal_stress(fm, sol.U, 210e9, 0.3)[:, :, 0]
    on = np.abs(np.hypot(fm.nodes[:, 1], fm.nodes[:, 2]) - a) < 1e-7
    return float(von_mises(S[on]).max() / p), fm.ndofs


def test_lame_cylinder_peak_is_bracketed():
    """The bore's von Mises stress is 7p/3 for b = 2a (k = (b²+a²)/(b²−a²) = 5/3, σvM =
    p·√(k² + k + 1)). Four uniform meshes (0.5 × wall, refined by √2, up to 76k DOFs): the
    estimate's band of both consecutive triples holds 7/3. The largest nodal value over an
    unstructured bore carries mesh noise of about 1 % (measured 2.380, 2.347, 2.357, 2.347),
    which is what the oscillation rule's wider band is for."""
    exact = 7.0 / 3.0
    vals, dofs = zip(*(_lame_peak(0.5 / R2**k) for k in range(4)))
    assert list(dofs) == sorted(dofs)
    assert all(abs(v / exact - 1) < 0.03 for v in vals)  # P2 at h <= a/2: within 3 %
    for k in range(2):
        r = richardson(vals[k : k + 3], R2)
        assert r.low <= exact <= r.high, (vals, r)
        assert r.rel_error < 0.03  # a band that says something


@pytest.mark.slow
def test_converged_check_reports_every_keyseat_per_level(tmp_path):
    """`shaftfem check --mesh converged` on the jackshaft: three levels (fillet sizes / 1, √2, 2;
    the plain tube untouched), each keyseat's peak per case and level with its estimate and band,
    the FE fatigue FOS likewise; the check's own results are the finest level's; the report
    has the convergence table and figure; peaks that do not converge are warned about."""
    out = tmp_path / "out"
    code = main(["check", str(LOADCASES / "jackshaft.yaml"), "--mesh", "converged", "--quiet", "--out", str(out)])
    assert code in (0, 1)
    res = json.loads((out / "results.json").read_text())
    c = res["mesh"]["convergence"]
    assert [lv["refine"] for lv in c["levels"]] == pytest.approx([1.0, R2, 2.0])
    els = [lv["elements"] for lv in c["levels"]]
    assert els == sorted(els) and els[-1] > 1.8 * els[0]
    assert res["mesh"]["preset"] == "converged"
    # the levels are the submodels' (one per keyed hub or shoulder), each at its own three meshes
    sub = res["mesh"]["submodels"]
    assert sub["windows"] and all(len(w["levels"]) == 3 for w in sub["windows"])
    for k, lv in enumerate(c["levels"]):
        assert lv["elements"] == sum(w["levels"][k]["elements"] for w in sub["windows"])
    # beams at the cuts: within 1 % of the stress at the features (the cut at 153 mm carries 0.79 MPa,
    # where the thin-wall shear term of the closed form is 3 % off in itself)
    assert all(abs(cc["error_of_nominal"]) < 0.01 for cc in sub["cut_checks"])
    for ks, per in c["features"].items():
        for case, r in per.items():
            assert len(r["values_MPa"]) == 3 and r["error_MPa"] > 0
            assert r["values_MPa"][-1] == pytest.approx(
                res["cases"][case]["fe"]["features"][ks]["max_von_mises_MPa"], rel=1e-9
            )
            if not r["order_observed"]:
                assert r["estimate_MPa"] == r["values_MPa"][-1]
            if r["trend"] in ("oscillating", "diverging"):
                assert any(f"keyseat {ks}, case {case}: peak not converged" in w for w in res["warnings"])
    ffos = c["fatigue_fos"]
    assert ffos["values"][-1] == pytest.approx(res["fatigue"]["fe"]["fos"], abs=5e-5)  # JSON: 4 decimals
    t = res["timings_s"]  # every level's time, summed
    assert t["fe_total"] >= 0.95 * sum(lv["seconds"] for lv in c["levels"]) - t["fatigue"] - t["fe_postprocess"]
    text = pdf_text(out / "report.pdf")
    assert "Mesh convergence" in text and (out / "plots" / "convergence.pdf").is_file()
