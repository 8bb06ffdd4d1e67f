"""Normal derivatives of the nodal stress at surface nodes (fe/gradient.py).

1. Exactness: a stress that is linear in the physical coordinates is reproduced exactly by the
   isoparametric P2 interpolant (x(ξ) is quadratic, so is σ(x(ξ))), so its derivative along the
   computed inward normal must equal -∇σ·n to round-off. The computed normal of a tube must be
   radial to within the P2 surface's own error: the piecewise-quadratic surface has kinks between
   elements of order (h/R)² (h 7 mm here, R_i 14 mm), so every node is held to (h/R_i)²/2 =
   0.125 rad and the median to 1e-3 rad (measured: 0.10 and 1.7e-4).
2. Physics: torsion of a plain tube, τ ∝ r (Saint-Venant), so the von Mises stress has
   G = -(1/v)·dv/ds = 1/R_o at the outer surface and -1/R_i at the bore, exactly. The FE field
   with one to two P2 elements through the 3.5 mm wall scatters node to node (the recovered
   nodal stress is an average); the median over a band of nodes is held to 5 % at the outer
   surface and 10 % at the bore, whose curvature is twice as coarse in h/R (measured +3 %, -6 %).
"""

from __future__ import annotations

import numpy as np
import pytest
from test_fe_plain import ID, OD, plain_model

from shaftfem.fe import mesh as M
from shaftfem.fe.assembly import from_shaft_mesh
from shaftfem.fe.field import FEField, von_mises_coordinates
from shaftfem.fe.gradient import normal_gradient


@pytest.fixture(scope="module")
def tube_mesh():
    sm = M.generate(plain_model(), "coarse")
    fm = from_shaft_mesh(sm)
    return fm.nodes.copy(), fm.tets.copy(), fm.nodes_of(fm.boundary), sm.info["h_plain_mm"] * 1e-3


def _middle(nodes, surface):
    x = nodes[surface, 0]
    return surface[(x > 0.26) & (x < 0.34)]  # plain tube, 2 D from every seat


def test_linear_field_is_differentiated_exactly(tube_mesh):
    nodes, cells, surface, h = tube_mesh
    s = np.zeros((len(nodes), 6))
    s[:, 0] = nodes[:, 1]  # σxx = y (Pa, per unit load)
    s[:, 3] = 2.0 * nodes[:, 0] - nodes[:, 2]  # σxy = 2x - z
    field = FEField(nodes=nodes, surface=surface, unit_stress={("u", "T"): s}, cells=cells)
    ng = normal_gradient(field, surface)
    d, n = ng.unit[("u", "T")], ng.normal
    assert np.allclose(d[:, 0], -n[:, 1], atol=1e-9)
    assert np.allclose(d[:, 3], -(2.0 * n[:, 0] - n[:, 2]), atol=1e-9)
    mid = np.isin(ng.nodes, _middle(nodes, surface))
    X = nodes[ng.nodes[mid]]
    r = np.hypot(X[:, 1], X[:, 2])
    radial = np.column_stack([np.zeros(len(X)), X[:, 1] / r, X[:, 2] / r])
    sign = np.where(r > (OD + ID) / 4, 1.0, -1.0)  # outward: away from the axis at od, towards it at id
    angle = np.arccos(np.clip((n[mid] * radial).sum(1) * sign, -1.0, 1.0))
    assert angle.max() < (h / (ID / 2)) ** 2 / 2 and np.median(angle) < 1e-3


def test_interior_nodes_are_refused(tube_mesh):
    nodes, cells, surface, _ = tube_mesh
    inner = np.setdiff1d(np.unique(cells), surface)[:3]
    field = FEField(nodes=nodes, surface=surface, unit_stress={("u", "T"): np.zeros((len(nodes), 6))}, cells=cells)
    with pytest.raises(ValueError, match="no boundary face"):
        normal_gradient(field, inner)


@pytest.mark.slow
def test_torsion_of_a_tube_gives_G_one_over_radius(plain_tube_default):
    m, _, field = plain_tube_default
    sel = _middle(field.nodes, field.surface)
    ng = normal_gradient(field, sel)
    case = m.cases["c"]
    u = von_mises_coordinates(field.stress(case, parts=("T",))[ng.nodes])
    du = von_mises_coordinates(ng.of(case, parts=("T",)))
    G = -(u * du).sum(1) / (u * u).sum(1)
    r = np.hypot(field.nodes[ng.nodes, 1], field.nodes[ng.nodes, 2])
    outer = r > (OD + ID) / 4
    assert np.median(G[outer]) * OD / 2 == pytest.approx(1.0, abs=0.05)
    assert np.median(G[~outer]) * ID / 2 == pytest.approx(-1.0, abs=0.10)
