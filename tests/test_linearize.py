"""Stress linearization through a wall (fe/linearize.py, ASME VIII-2 Annex 5-A) on closed-form cases.

1. Lamé: an open-ended 30/20 mm tube under internal pressure p (free ends: σx = 0, exact in 3D).
   σθ = A + B/r², σr = A − B/r², A = p·a²/(b² − a²), B = p·a²·b²/(b² − a²). Along a radial line
   from the bore (s = 0) to the outside (s = t) the exact integrals, evaluated here by a 200 001
   point trapezoid rule of those closed forms, are the reference: hoop membrane (1/t)∫σθ dr = p·a/t
   (the ring's equilibrium), hoop bending (6/t²)∫σθ·(t/2 − s) dr, radial membrane (1/t)∫σr dr =
   −p·a/(a + b). The FE (P2, 0.18 × the wall: 5-6 elements through it) within 1 % of each, at twelve
   lines round the tube (measured 0.11 %, 0.72 %, 0.28 %: the bending converges as h², 1.7 % at
   0.25 × the wall); no axial membrane (< 0.5 % of p).
2. Plate strip in four-point bending with an axial pull (120 × 20 × 10 mm; end shears P/2 up, two
   4 mm patches P/2 down at 40 and 80 mm, axial force N on the ends): at mid-span, 20 mm = 2 t
   from the patches (Saint-Venant), σxx = N/(w·t) + M·(t/2 − s)·12/(w·t³) with the sagging moment
   M = P/2 · 40 mm: membrane N/(w·t), bending 6M/(w·t²) at the bottom (s = 0). P2 represents the
   linear field exactly, so what is left is the patches' decayed disturbance: within 1 %, measured
   0.17 % of the membrane (0.04 MPa of 25) and 0.006 % of the bending. Shear and the
   through-thickness normal stress have no bending (ASME 5-A.4.1.2(c)).
"""

from __future__ import annotations

import numpy as np
import pytest

import shaftfem.fe.mesh as M
from shaftfem import fe
from shaftfem.fe.assembly import Faces
from shaftfem.fe.linearize import Line, equivalents, line_operator, von_mises_voigt
from shaftfem.model import Segment, Shaft

E, NU = 210e9, 0.3


def _solve(fm, F):
    """Nodal stress (N, 6) of a self-equilibrated load (its round-off resultant removed)."""
    R = fe.rigid_modes(fm.nodes)
    F = F[:, None] - R @ np.linalg.solve(R.T @ R, R.T @ F[:, None])
    sol = fe.solve_constrained(fe.stiffness(fm, E, NU), F, None, fm.nodes)
    return fe.nodal_stress(fm, sol.U, E, NU)[:, :, 0]


def test_lame_tube_membrane_and_bending():
    a, b, L, p = 0.010, 0.015, 0.005, 100e6
    sm = M.generate(
        Shaft("lame", (Segment(0.0, L, 2 * b, 2 * a),)), M.Preset(rung=1, budget=1e9, keyseat=1.0, plain=0.18)
    )
    fm = fe.from_shaft_mesh(sm)
    q = fe.facet_quad(fm, fm.groups["bore"])
    S = _solve(fm, fe.load_vector(fm, q, -p * q.normals))
    th = np.linspace(0, 2 * np.pi, 12, endpoint=False) + 0.1
    lines = [Line((L / 2, a * np.cos(t), a * np.sin(t)), (L / 2, b * np.cos(t), b * np.sin(t))) for t in th]
    lin = line_operator(fm.nodes, fm.tets, lines).apply(S)
    A, B = p * a**2 / (b**2 - a**2), p * a**2 * b**2 / (b**2 - a**2)
    r = np.linspace(a, b, 200_001)
    t, s = b - a, r - a
    hoop_m = np.trapezoid(A + B / r**2, r) / t
    hoop_b = 6 / t**2 * np.trapezoid((A + B / r**2) * (t / 2 - s), r)
    radial_m = np.trapezoid(A - B / r**2, r) / t
    assert hoop_m == pytest.approx(p * a / t, rel=1e-9) and radial_m == pytest.approx(-p * a / (a + b), rel=1e-9)
    m, bend = lin["membrane"], lin["bending"]  # frame (n = radial, t = hoop, x)
    assert np.abs(m[:, 1] / hoop_m - 1).max() < 0.01
    assert np.abs(bend[:, 1] / hoop_b - 1).max() < 0.01
    assert np.abs(m[:, 0] / radial_m - 1).max() < 0.01
    assert np.abs(m[:, 2]).max() < 0.005 * p  # open ends: no axial membrane
    assert np.all(bend[:, [0, 3, 4, 5]] == 0.0)  # ASME: no bending of σnn and the shears
    pm, pmb, end = equivalents(lin)
    # von Mises of the membrane tensor, and of membrane + bending at the bore (the larger end)
    assert pm == pytest.approx(von_mises_voigt(m))
    assert np.all(end == 0) and pmb == pytest.approx(von_mises_voigt(m + bend))


def _box_mesh(L, w, t, nx, ny, nz):
    """A structured P2 tetrahedral mesh of [0, L] × [0, w] × [−t/2, t/2] (scikit-fem's node order)."""
    from skfem import Basis, ElementTetP2, MeshTet

    mesh = MeshTet.init_tensor(np.linspace(0, L, nx + 1), np.linspace(0, w, ny + 1), np.linspace(-t / 2, t / 2, nz + 1))
    basis = Basis(mesh, ElementTetP2())
    return fe.fe_mesh(basis.doflocs.T.copy(), basis.element_dofs.T.copy())


def _faces(fm, keep):
    """The boundary faces whose vertex centroid satisfies keep(x, y, z)."""
    c = fm.nodes[fm.face_nodes(fm.boundary)[:, :3]].mean(axis=1)
    sel = keep(*c.T)
    return Faces(fm.boundary.tet[sel], fm.boundary.local[sel])


def test_plate_strip_in_bending_with_an_axial_pull():
    L, w, t = 0.120, 0.020, 0.010
    P, N = 2000.0, 5000.0
    fm = _box_mesh(L, w, t, 30, 4, 6)
    F = np.zeros(fm.ndofs)
    tol = 1e-9
    for x_end, sense in ((0.0, -1.0), (L, 1.0)):
        q = fe.facet_quad(fm, _faces(fm, lambda x, y, z, xe=x_end: np.abs(x - xe) < tol))
        tr = np.zeros_like(q.x)
        tr[2] = P / 2 / (w * t)  # end shear up
        tr[0] = sense * N / (w * t)  # the pull
        F += fe.load_vector(fm, q, tr)
    for xp in (0.040, 0.080):
        q = fe.facet_quad(fm, _faces(fm, lambda x, y, z, xp=xp: (np.abs(z - t / 2) < tol) & (np.abs(x - xp) < 0.002)))
        assert q.area == pytest.approx(0.004 * w, rel=1e-9)
        tr = np.zeros_like(q.x)
        tr[2] = -P / 2 / q.area
        F += fe.load_vector(fm, q, tr)
    S = _solve(fm, F)
    lines = [Line((0.060, y, -t / 2), (0.060, y, t / 2)) for y in (0.003, 0.010, 0.017)]
    lin = line_operator(fm.nodes, fm.tets, lines).apply(S)
    M_sag = P / 2 * 0.040
    m, bend = lin["membrane"], lin["bending"]  # frame (n = z, t = y, x)
    assert m[:, 2] == pytest.approx(N / (w * t), rel=0.01)
    assert bend[:, 2] == pytest.approx(6 * M_sag / (w * t**2), rel=0.01)
    assert np.abs(m[:, [0, 1, 3, 4, 5]]).max() < 0.01 * 6 * M_sag / (w * t**2)
    pm, pmb, end = equivalents(lin)
    assert np.all(end == 0)  # tension + bending: the bottom
    assert pmb == pytest.approx(N / (w * t) + 6 * M_sag / (w * t**2), rel=0.01)
