"""The FE stage's output: unit-load stress fields at the mesh nodes, combined by superposition.

The FE stage solves one right-hand side per (load, component) with a unit value
(1 N for Fx/Fy/Fz, 1 N·m for T) against one factorisation. Every case, and every
angle of a rotating shaft, is then a linear combination of these fields, which is what
the fatigue stage needs. Stress components are ordered xx, yy, zz, xy, yz, xz (Pa).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from shaftfem.model import Case

COMPONENTS = ("Fx", "Fy", "Fz", "T")


def _load_values(load) -> dict[str, float]:
    return {"Fx": load.Fx, "Fy": load.Fy, "Fz": load.Fz, "T": load.torque}


def von_mises(s: np.ndarray) -> np.ndarray:
    """Von Mises stress of (..., 6) tensors in Voigt order xx, yy, zz, xy, yz, xz."""
    xx, yy, zz, xy, yz, xz = np.moveaxis(s, -1, 0)
    return np.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2) + 3.0 * (xy**2 + yz**2 + xz**2))


def von_mises_coordinates(s: np.ndarray) -> np.ndarray:
    """Map (..., 6) Voigt stress to (..., 6) coordinates whose Euclidean norm is von Mises (a linear map).

    >>> s = np.array([100.0, 0, 0, 0, 0, 0])
    >>> round(float(np.linalg.norm(von_mises_coordinates(s))), 9)
    100.0
    """
    p = (s[..., 0] + s[..., 1] + s[..., 2]) / 3.0
    out = np.empty_like(s)
    k = np.sqrt(1.5)
    out[..., 0], out[..., 1], out[..., 2] = k * (s[..., 0] - p), k * (s[..., 1] - p), k * (s[..., 2] - p)
    out[..., 3:] = np.sqrt(3.0) * s[..., 3:]
    return out


def max_principal(s: np.ndarray) -> np.ndarray:
    """The largest principal stress (...,) of (..., 6) Voigt tensors, in closed form: with the
    mean q = tr σ / 3 and p = |dev σ| / √6, σ1 = q + 2p·cos(acos(det((σ - qI)/p)/2)/3) (the
    trigonometric solution of the characteristic cubic, Smith 1961, Commun. ACM 4(4) 168). The
    same as ``principal(s)[..., 0]`` to round-off where σ1 is a single root, and within 1e-8 of
    |σ| where it is repeated (the cubic's double root: tests/test_fe_assembly.py), at a fifth of
    its time; :func:`largest_principal` gives the exact maximum from it.

    >>> round(float(max_principal(np.array([0.0, 0, 0, 50.0, 0, 0]))), 9)   # pure shear
    50.0
    """
    q, p, phi = _cubic(s)
    return np.where(p > 0, q + 2.0 * p * np.cos(phi), q)


def _cubic(s: np.ndarray):
    """(q, p, φ) of the trigonometric solution of the characteristic cubic (see
    :func:`max_principal`): the principal stresses are q + 2p·cos(φ + 2πk/3), k = 0, 2, 1."""
    xx, yy, zz, xy, yz, xz = np.moveaxis(np.asarray(s, float), -1, 0)
    q = (xx + yy + zz) / 3.0
    a, b, c = xx - q, yy - q, zz - q
    p = np.sqrt((a * a + b * b + c * c + 2.0 * (xy * xy + yz * yz + xz * xz)) / 6.0)
    det = a * (b * c - yz * yz) - xy * (xy * c - yz * xz) + xz * (xy * yz - b * xz)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.clip(0.5 * det / p**3, -1.0, 1.0)
    return q, p, np.arccos(np.nan_to_num(r)) / 3.0


def principal_closed_form(s: np.ndarray) -> np.ndarray:
    """Principal stresses (..., 3), descending, of (..., 6) Voigt tensors by the trigonometric
    solution of :func:`max_principal` (σ1 = q + 2p·cos φ, σ3 = q + 2p·cos(φ + 2π/3), σ2 = 3q − σ1 − σ3):
    :func:`principal` to 1e-13 of |σ| at single roots and 1e-8 at repeated ones (the acos), below
    the float32 of the VTU, at a tenth of eigvalsh's time (tests/test_fe_assembly.py).

    >>> principal_closed_form(np.array([0.0, 0, 0, 50.0, 0, 0])).round(9) + 0.0   # pure shear
    array([ 50.,   0., -50.])
    """
    q, p, phi = _cubic(s)
    s1 = np.where(p > 0, q + 2.0 * p * np.cos(phi), q)
    s3 = np.where(p > 0, q + 2.0 * p * np.cos(phi + 2.0 * np.pi / 3.0), q)
    return np.stack([s1, 3.0 * q - s1 - s3, s3], -1)


def largest_principal(s: np.ndarray) -> tuple[int, float]:
    """(index, σ1) of the largest principal stress among the Voigt tensors ``s`` (..., 6),
    flattened: the first index of the maximum and its value, exactly as
    ``np.argmax(principal(s)[..., 0])`` gives them. The closed form (:func:`max_principal`,
    within 1e-8 of |σ| where the largest principal stress is repeated) picks the tensors within
    1e-6 of the maximum, and eigvalsh decides among them.

    >>> largest_principal(np.array([[10.0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 30.0]]))
    (1, 30.0)
    """
    s = np.asarray(s, float).reshape(-1, 6)
    est = max_principal(s)
    top = float(est.max())
    near = np.flatnonzero(est >= top - 1e-6 * max(abs(top), float(np.abs(s).max())))
    exact = principal(s[near])[:, 0]
    k = int(np.argmax(exact))
    return int(near[k]), float(exact[k])


def principal(s: np.ndarray) -> np.ndarray:
    """Principal stresses (..., 3), descending, of (..., 6) Voigt tensors."""
    xx, yy, zz, xy, yz, xz = np.moveaxis(s, -1, 0)
    t = np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1), np.stack([xz, yz, zz], -1)], -2)
    return np.linalg.eigvalsh(t)[..., ::-1]


def unit_column(store: dict, name: str, comp: str, value: float) -> tuple[tuple[str, str], float]:
    """The unit load (its key in ``store``) and the factor on it that make ``value`` of (name, comp):
    a negative torque of a keyed hub takes its own unit load (name, "T-"), −1 N·m through the other
    flank (fe.flank), with the factor −value; every other load (name, comp) × value.

    >>> unit_column({("hub", "T"): 0, ("hub", "T-"): 0}, "hub", "T", -20.0)
    (('hub', 'T-'), 20.0)
    >>> unit_column({("hub", "T"): 0}, "hub", "T", -20.0)
    (('hub', 'T'), -20.0)
    """
    if comp == "T" and value < 0 and (name, "T-") in store:
        return (name, "T-"), -value
    return (name, comp), value


def _unit(store: dict, name: str, comp: str, value: float, rows=None):
    """value × the unit field of (name, comp) (its ``rows`` only, if given; :func:`unit_column`)."""
    key, factor = unit_column(store, name, comp, value)
    u = store[key]
    return factor * (u if rows is None else u[rows])


def combine(store: dict, case: Case, rotate: float = 0.0, parts: tuple[str, ...] = COMPONENTS, rows=None) -> np.ndarray:
    """Σ value·unit field over the case's loads (``store``: (load name, component) -> array).

    ``rotate`` (rad) turns every transverse force about +x by that angle, which is
    the load as seen from a shaft that has turned by −rotate. ``parts`` selects which
    components enter (e.g. only "T" for the torque part). ``rows``: only these rows (node
    indices), the same numbers as the whole field's rows, at their cost only.
    """
    c, s = np.cos(rotate), np.sin(rotate)
    out = None
    for load in case.loads:
        v = _load_values(load)
        v["Fy"], v["Fz"] = c * load.Fy - s * load.Fz, s * load.Fy + c * load.Fz
        for comp in parts:
            if v[comp] == 0.0:
                continue
            term = _unit(store, load.name, comp, v[comp], rows)
            out = term if out is None else out + term
    if out is None:
        first = next(iter(store.values()))
        out = np.zeros(first.shape if rows is None else first[rows].shape)
    return out


@dataclass
class FEField:
    """Nodal fields of the 3D model under unit loads.

    nodes: (n, 3) coordinates, m. surface: indices of nodes on the outer boundary
    (where fatigue cracks start). unit_stress[(load name, component)]: (n, 6) Pa per unit
    load; unit_displacement likewise (n, 3) m per unit load. ``info`` carries mesh and
    solver facts (nodes, elements, dofs, order, solver, timings).
    unit_reaction[(load name, component)]: {support name: (Fx, Fy, Fz, T)} N, N·m, the
    force and torque the support exerts on the shaft per unit load. cells: (nel, 10) node
    indices of the P2 tets in VTK tetra10 order. regions: named node sets (physical
    groups of the mesh: "hub:<load>", "bearing:<support>", "keyseat:<name>",
    "fillet:<keyseat>", "outer", "bore", "ends").
    """

    nodes: np.ndarray
    surface: np.ndarray
    unit_stress: dict = field(default_factory=dict)
    unit_displacement: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)
    unit_reaction: dict = field(default_factory=dict)
    cells: np.ndarray | None = None
    regions: dict = field(default_factory=dict)

    def stress(self, case: Case, rotate: float = 0.0, parts: tuple[str, ...] = COMPONENTS, nodes=None) -> np.ndarray:
        """(n, 6) nodal stress of a case, Pa (at ``nodes`` only, if given: (len(nodes), 6))."""
        return combine(self.unit_stress, case, rotate, parts, rows=nodes)

    def displacement(self, case: Case, rotate: float = 0.0) -> np.ndarray:
        """(n, 3) nodal displacement of a case, m."""
        return combine(self.unit_displacement, case, rotate)

    def reactions(self, case: Case) -> dict[str, np.ndarray]:
        """{support: (Fx, Fy, Fz, T)} the supports exert on the shaft in a case, N and N·m."""
        out: dict[str, np.ndarray] = {}
        for load in case.loads:
            v = _load_values(load)
            for comp in COMPONENTS:
                if v[comp] == 0.0:
                    continue
                key, factor = unit_column(self.unit_reaction, load.name, comp, v[comp])
                for sup, r in self.unit_reaction[key].items():
                    out[sup] = out.get(sup, 0.0) + factor * np.asarray(r)
        return out
