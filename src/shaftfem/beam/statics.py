"""Beam statics of the shaft: bearing reactions, internal forces and deflection, per case.

Each load and support acts at its x (as hand calculations do). Bearings are simple radial
supports (no moment restraint); the supports marked ``axial`` (or the first) take the thrust.

Reactions come from an Euler-Bernoulli beam model with the stepped EI (Hermite cubic
elements, a node at every step, load and support), which is exact for point loads and
piecewise-constant EI. With two supports the reactions are statically determinate and the
EI drops out; with three or more the same solve handles the indeterminate beam.
Internal forces are then summed exactly from all point forces (piecewise linear moment).

Sign conventions (internal forces act on the part left of the cut, from the part right of it):
  Vy = Σ_left Fy, Vz = Σ_left Fz                      (N)
  Mz = Σ_left Fy·(x − xi),  My = −Σ_left Fz·(x − xi)  (N·m; moment vector of the right part)
  T  = −Σ_left Ti,  N = −Σ_left Fxi (tension > 0)
so that σx(y, z) = −Mz·y/I + My·z/I + N/A.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from shaftfem.model import Case, Model, Shaft

TOL = 1e-9  # m: points closer than this are the same point
N_STATIONS = 200  # uniform intervals of the output diagrams (plus every load, support and step)


@dataclass(frozen=True)
class SectionLoads:
    """Internal forces at a section, SI units (N, N·m); arrays for many sections at once."""

    x: float | np.ndarray
    Vy: float | np.ndarray
    Vz: float | np.ndarray
    Mz: float | np.ndarray
    My: float | np.ndarray
    T: float | np.ndarray
    Fx: float | np.ndarray

    def row(self, i: int) -> "SectionLoads":
        """The loads of section ``i`` of an array result, as floats (as ``at`` gives one section).

        >>> SectionLoads(np.array([0.1, 0.2]), *np.ones((6, 2))).row(1).x
        0.2
        """
        return SectionLoads(*(float(np.asarray(getattr(self, f.name))[i]) for f in fields(self)))

    @property
    def M(self) -> float:
        """Resultant bending moment |M|, N·m (an array when the section loads are)."""
        if isinstance(self.My, np.ndarray):
            return np.hypot(self.My, self.Mz)
        return math.hypot(self.My, self.Mz)


@dataclass
class PointForce:
    x: float
    Fx: float
    Fy: float
    Fz: float
    T: float
    name: str


@dataclass
class CaseStatics:
    """Statics of one load case.

    reactions: support name -> (Fx, Fy, Fz) N acting on the shaft.
    Arrays along the shaft (stations sorted by x; every load and support point appears
    twice, just left then just right of it, ``side`` −1/+1, so jumps are resolved):
    x (m), side, Vy, Vz (N), Mz, My, M, T (N·m), N (N), deflection_y/z (m), slope_y/z (rad).
    """

    name: str
    reactions: dict
    forces: list
    x: np.ndarray
    side: np.ndarray
    Vy: np.ndarray
    Vz: np.ndarray
    Mz: np.ndarray
    My: np.ndarray
    T: np.ndarray
    N: np.ndarray
    deflection_y: np.ndarray
    deflection_z: np.ndarray
    slope_y: np.ndarray
    slope_z: np.ndarray

    @property
    def M(self) -> np.ndarray:
        return np.hypot(self.My, self.Mz)

    def at(self, x, side: int = +1) -> SectionLoads:
        """Internal forces at x (m, a number or an array); at a load point side=−1 is just
        left, +1 just right."""
        return section_loads(self.forces, x, side)

    def max_moment(self) -> tuple[float, float]:
        """(|M| max, x) over the shaft, N·m and m."""
        i = int(np.argmax(self.M))
        return float(self.M[i]), float(self.x[i])

    def bearing_slopes(self, supports) -> dict:
        """support name -> resultant slope (rad) at its x."""
        out = {}
        for s in supports:
            sy = np.interp(s.x, self.x, self.slope_y)
            sz = np.interp(s.x, self.x, self.slope_z)
            out[s.name] = float(math.hypot(sy, sz))
        return out


@dataclass
class Statics:
    cases: dict  # name -> CaseStatics


def section_loads(forces: list, x, side: int = +1) -> SectionLoads:
    """Sum the point forces left of x (including those at x when side = +1).

    ``x`` (m) may be an array: the fields of the result are then arrays of its shape. A single
    x is summed in Python floats (the closed form asks for hundreds of single stations; numpy's
    per-call cost was 0.2 ms each): the same double-precision sums in the same order, so the
    same numbers bit for bit (tests/test_statics.py).
    """
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return _section_loads_at(forces, float(x), side)
    xa = np.asarray(x, dtype=float)
    acc = np.zeros((6,) + xa.shape)  # Vy, Vz, Mz, My, T, N
    for f in forces:
        left = (f.x < xa - TOL) | ((side > 0) & (np.abs(f.x - xa) <= TOL))
        a = xa - f.x
        acc += left * np.array([f.Fy, f.Fz, 0.0, 0.0, -f.T, -f.Fx]).reshape((6,) + (1,) * xa.ndim)
        acc[2] += left * f.Fy * a
        acc[3] -= left * f.Fz * a
    if xa.ndim == 0:
        return SectionLoads(float(xa), *(float(v) for v in acc))
    return SectionLoads(xa, *acc)


def _section_loads_at(forces: list, x: float, side: int) -> SectionLoads:
    vy = vz = mz = my = t = n = 0.0
    for f in forces:
        if f.x < x - TOL or (side > 0 and abs(f.x - x) <= TOL):
            a = x - f.x
            vy += f.Fy
            vz += f.Fz
            t += -f.T
            n += -f.Fx
            mz += f.Fy * a
            my -= f.Fz * a
    return SectionLoads(x, vy, vz, mz, my, t, n)


# ---------------------------------------------------------------- beam model
def _beam_nodes(shaft: Shaft, points: list[float], n_grid: int = 0) -> np.ndarray:
    """Nodes at the ends, every step, load and support (and an optional uniform grid).

    Between these nodes the exact deflection is a cubic, which the Hermite shape functions
    reproduce, so no further nodes are needed (and fewer keep the beam matrix well conditioned).
    """
    L = shaft.length
    given = [0.0, L, *[s.x0 for s in shaft.segments], *points, *np.linspace(0, L, n_grid + 1)]
    xs = np.unique(np.round(np.asarray(given, float), 12))
    keep = np.concatenate([[True], np.diff(xs) > TOL])
    return xs[keep]


def _element_EI(shaft: Shaft, nodes: np.ndarray, E: float) -> np.ndarray:
    mids = 0.5 * (nodes[:-1] + nodes[1:])
    return np.array([E * shaft.segment_at(m).I for m in mids])


def _hermite_stiffness(nodes: np.ndarray, EI: np.ndarray):
    """Global Euler-Bernoulli stiffness (dofs: w, θ per node) as a dense matrix."""
    n = len(nodes)
    K = np.zeros((2 * n, 2 * n))
    for e, (h, ei) in enumerate(zip(np.diff(nodes), EI)):
        k = (
            ei
            / h**3
            * np.array(
                [
                    [12, 6 * h, -12, 6 * h],
                    [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                    [-12, -6 * h, 12, -6 * h],
                    [6 * h, 2 * h * h, -6 * h, 4 * h * h],
                ]
            )
        )
        d = slice(2 * e, 2 * e + 4)
        K[d, d] += k
    return K


class BeamSolver:
    """Factor the stepped beam once per model; solve each case and plane against it."""

    def __init__(self, model: Model):
        self.model = model
        shaft = model.shaft
        pts = [s.x for s in model.supports]
        for c in model.cases.values():
            pts += [ld.x for ld in c.loads]
        self.nodes = _beam_nodes(shaft, pts)
        EI = _element_EI(shaft, self.nodes, model.material.E)
        self.K = _hermite_stiffness(self.nodes, EI)
        self.sup_idx = [self.node_index(s.x) for s in model.supports]
        self.sup_x = np.array([s.x for s in model.supports])
        fixed = {2 * i for i in self.sup_idx}
        self.free = np.array([d for d in range(self.K.shape[0]) if d not in fixed])
        import scipy.linalg as sla

        # Jacobi scaling: w and θ rows differ by h² in magnitude; scaling keeps round-off ~1e-13.
        Kff = self.K[np.ix_(self.free, self.free)]
        self._D = 1.0 / np.sqrt(np.diag(Kff))
        self._lu = sla.lu_factor(Kff * np.outer(self._D, self._D))

    def node_index(self, x: float) -> int:
        return int(np.argmin(np.abs(self.nodes - x)))

    def solve_plane(self, point_loads: list[tuple[float, float]]):
        """Transverse loads [(x, F)] -> (nodal w, θ, support reactions)."""
        import scipy.linalg as sla

        f = np.zeros(self.K.shape[0])
        for x, F in point_loads:
            f[2 * self.node_index(x)] += F
        u = np.zeros_like(f)
        u[self.free] = self._D * sla.lu_solve(self._lu, self._D * f[self.free])
        # The stiffness gives the redundant reactions (supports 3..n); the first two then follow
        # from equilibrium, so forces and moments balance to round-off even when indeterminate.
        r = self.K @ u - f
        xs = self.sup_x
        redundant = [(x, r[2 * i]) for x, i in zip(xs[2:], self.sup_idx[2:])]
        reactions = _two_support_reactions(point_loads + redundant, xs[0], xs[1])
        return u[0::2], u[1::2], reactions + [f for _, f in redundant]


def _two_support_reactions(point_loads, xa: float, xb: float) -> list[float]:
    """Force and moment balance of a beam on two simple supports."""
    F = sum(f for _, f in point_loads)
    Ma = sum(f * (x - xa) for x, f in point_loads)  # moment of the loads about A
    Rb = -Ma / (xb - xa)
    return [-F - Rb, Rb]


def _hermite_interp(nodes, w, th, x):
    """Deflection and slope at x from nodal values with cubic Hermite shape functions."""
    e = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, len(nodes) - 2)
    h = nodes[e + 1] - nodes[e]
    s = (x - nodes[e]) / h
    N1, N2 = 1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3)
    N3, N4 = 3 * s**2 - 2 * s**3, h * (-(s**2) + s**3)
    d = N1 * w[e] + N2 * th[e] + N3 * w[e + 1] + N4 * th[e + 1]
    dN1, dN2 = (-6 * s + 6 * s**2) / h, 1 - 4 * s + 3 * s**2
    dN3, dN4 = (6 * s - 6 * s**2) / h, -2 * s + 3 * s**2
    sl = dN1 * w[e] + dN2 * th[e] + dN3 * w[e + 1] + dN4 * th[e + 1]
    return d, sl


def _stations(nodes: np.ndarray, points: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """Beam nodes, with each load/support point doubled (left, right)."""
    pts = np.unique(np.round(points, 12))
    xs, sides = [], []
    for x in nodes:
        if np.any(np.abs(pts - x) <= TOL):
            xs += [x, x]
            sides += [-1, +1]
        else:
            xs.append(x)
            sides.append(+1)
    return np.array(xs), np.array(sides)


def _axial_reactions(model: Model, case: Case) -> dict:
    """All thrust goes to the axial support(s), shared equally."""
    axial = [s for s in model.supports if s.axial] or [model.supports[0]]
    Fx = sum(ld.Fx for ld in case.loads)
    return {s.name: -Fx / len(axial) for s in axial}


def solve_case(model: Model, case: Case, beam: BeamSolver) -> CaseStatics:
    wy, thy, Ry = beam.solve_plane([(ld.x, ld.Fy) for ld in case.loads])
    wz, thz, Rz = beam.solve_plane([(ld.x, ld.Fz) for ld in case.loads])
    Rx = _axial_reactions(model, case)
    reactions = {s.name: (Rx.get(s.name, 0.0), ry, rz) for s, ry, rz in zip(model.supports, Ry, Rz)}
    forces = [PointForce(ld.x, ld.Fx, ld.Fy, ld.Fz, ld.torque, ld.name) for ld in case.loads]
    forces += [PointForce(s.x, *reactions[s.name], 0.0, s.name) for s in model.supports]
    grid = _beam_nodes(model.shaft, list(beam.nodes), n_grid=N_STATIONS)
    xs, sides = _stations(grid, [f.x for f in forces])
    secs = [section_loads(forces, x, sd) for x, sd in zip(xs, sides)]
    dy, sy = _hermite_interp(beam.nodes, wy, thy, xs)
    dz, sz = _hermite_interp(beam.nodes, wz, thz, xs)

    def arr(attr):
        return np.array([getattr(s, attr) for s in secs])

    return CaseStatics(
        case.name,
        reactions,
        forces,
        xs,
        sides,
        arr("Vy"),
        arr("Vz"),
        arr("Mz"),
        arr("My"),
        arr("T"),
        arr("Fx"),
        dy,
        dz,
        sy,
        sz,
    )


def solve_statics(model: Model) -> Statics:
    beam = BeamSolver(model)
    return Statics({name: solve_case(model, c, beam) for name, c in model.cases.items()})
