"""Shaft deflection and critical speed: bearing slopes against a limit, first bending critical speed.

Critical speed: the beam eigenproblem K·φ = ω²·M·φ of the stepped shaft (Euler-Bernoulli Hermite
elements, a node at every step, support and mounted mass; consistent mass ρA; the mounted
components as point masses; bearings as simple supports in one plane, which is the same in the
other for a round shaft). Gyroscopic stiffening, bearing compliance and keyseats are left out: the
first two raise the whirl speed of a shaft with overhung masses, the third barely moves it.
Rayleigh's estimate from the static deflection shape under gravity, ω² = Σ F·y / Σ m·y² (an
upper bound), is reported beside it.

Limits: Shigley's Mechanical Engineering Design (9th ed.) §7-6 — "designers seek first critical
speeds at least twice the operating speed" (default margin 2) — and Table 7-2, "typical maximum
ranges for slopes" at bearings per bearing type. The limit is the UPPER end of the type's range:
Table 7-2 lists the largest slopes a bearing of that type accepts, and the range spans the
designs of that type (a deep-groove ball bearing takes 0.001 to 0.003 rad with its internal
clearance); a bearing whose catalogue states less takes ``slope_limit``. A support without a
type is taken as a deep-groove ball bearing, the type of a kart axle's pillow blocks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

from shaftfem.model import Material, Shaft
from shaftfem.model.vehicle import mounted_masses
from shaftfem.strength.bearings import BEARING_SLOPE_LIMITS, DEFAULT_BEARING, bearing_type

TOL = 1e-9


@dataclass
class CriticalSpeeds:
    """Bending natural frequencies (rad/s, ascending) and mode shapes (deflection at ``x``)."""

    omega: np.ndarray
    x: np.ndarray
    modes: np.ndarray  # (n_modes, len(x)), deflection, each normalised to max |w| = 1

    @property
    def first(self) -> float:
        return float(self.omega[0])

    @property
    def rpm(self) -> np.ndarray:
        return self.omega * 30 / math.pi


def _nodes(shaft: Shaft, points, n_elements: int) -> np.ndarray:
    L = shaft.length
    xs = np.concatenate(
        [[0.0, L], [s.x0 for s in shaft.segments], np.asarray(points, float), np.linspace(0.0, L, n_elements + 1)]
    )
    xs = np.unique(np.round(xs, 12))
    return xs[np.concatenate([[True], np.diff(xs) > TOL])]


def beam_matrices(shaft: Shaft, material: Material, nodes: np.ndarray):
    """Global stiffness and consistent mass (dofs w, θ per node) of the stepped shaft, dense."""
    h = np.diff(nodes)
    mids = 0.5 * (nodes[:-1] + nodes[1:])
    segs = [shaft.segment_at(m) for m in mids]
    EI = material.E * np.array([s.I for s in segs])
    rA = material.density * np.array([s.area for s in segs])
    one = np.ones_like(h)
    ke = (EI / h**3)[:, None, None] * np.array(
        [
            [12 * one, 6 * h, -12 * one, 6 * h],
            [6 * h, 4 * h**2, -6 * h, 2 * h**2],
            [-12 * one, -6 * h, 12 * one, -6 * h],
            [6 * h, 2 * h**2, -6 * h, 4 * h**2],
        ]
    ).transpose(2, 0, 1)
    me = (rA * h / 420)[:, None, None] * np.array(
        [
            [156 * one, 22 * h, 54 * one, -13 * h],
            [22 * h, 4 * h**2, 13 * h, -3 * h**2],
            [54 * one, 13 * h, 156 * one, -22 * h],
            [-13 * h, -3 * h**2, -22 * h, 4 * h**2],
        ]
    ).transpose(2, 0, 1)
    n = 2 * len(nodes)
    K = np.zeros((n, n))
    M = np.zeros((n, n))
    for e in range(len(h)):
        d = slice(2 * e, 2 * e + 4)
        K[d, d] += ke[e]
        M[d, d] += me[e]
    return K, M


def _system(shaft, material, support_x, masses, n_elements):
    pts = list(support_x) + [m[1] for m in masses]
    nodes = _nodes(shaft, pts, n_elements)
    K, M = beam_matrices(shaft, material, nodes)
    idx = lambda x: int(np.argmin(np.abs(nodes - x)))  # noqa: E731
    for _, x, m in masses:
        M[2 * idx(x), 2 * idx(x)] += m
    fixed = {2 * idx(x) for x in support_x}
    free = np.array([i for i in range(K.shape[0]) if i not in fixed])
    return nodes, K, M, free


def critical_speeds(
    shaft: Shaft, material: Material, support_x, masses=(), n_modes: int = 3, n_elements: int = 120
) -> CriticalSpeeds:
    """Bending critical speeds (rad/s) of the shaft on simple supports at ``support_x`` (m).

    ``masses``: [(name, x m, mass kg)] mounted as point masses (their rotary inertia neglected).
    """
    nodes, K, M, free = _system(shaft, material, support_x, masses, n_elements)
    n = len(free)
    k = min(n_modes, n)
    # M·φ = μ·K·φ with μ = 1/ω²: K (supported) is well conditioned, M may have near-zero
    # (rotational, light-shaft) entries that would spoil a Cholesky of M
    mu, vec = sla.eigh(M[np.ix_(free, free)], K[np.ix_(free, free)], subset_by_index=[n - k, n - 1])
    mu, vec = mu[::-1], vec[:, ::-1]
    full = np.zeros((K.shape[0], k))
    full[free] = vec
    shapes = full[0::2].T
    shapes /= np.abs(shapes).max(axis=1, keepdims=True)
    return CriticalSpeeds(1.0 / np.sqrt(mu), nodes, shapes)


def rayleigh_speed(
    shaft: Shaft, material: Material, support_x, masses=(), g: float = 9.80665, n_elements: int = 120
) -> float:
    """Rayleigh's first critical speed (rad/s) from the static deflection under gravity.

    ω² = (Fᵀy)/(yᵀ·M·y) with F the weights (shaft and mounted masses, consistent) and y = K⁻¹F:
    the Rayleigh quotient of the gravity shape, so never below the eigenvalue.
    """
    nodes, K, M, free = _system(shaft, material, support_x, masses, n_elements)
    ones = np.zeros(K.shape[0])
    ones[0::2] = 1.0
    F = g * (M @ ones)
    y = np.zeros_like(F)
    y[free] = np.linalg.solve(K[np.ix_(free, free)], F[free])
    return float(math.sqrt(F[free] @ y[free] / (y @ M @ y)))


def slope_limit(btype: str | None, given: float | None) -> tuple[float, str]:
    """(limit rad, where it comes from): ``given``, else the upper end of the type's Table 7-2
    range (deep-groove ball when no type is given).

    >>> slope_limit(None, None)
    (0.003, 'Shigley 9th ed. Table 7-2, deep-groove ball 0.001-0.003 rad (the upper end)')
    """
    if given is not None:
        return given, "given"
    t = bearing_type(btype or DEFAULT_BEARING)
    if t is None:
        raise ValueError(f"bearing type {btype!r} is not in Shigley's Table 7-2 ({', '.join(BEARING_SLOPE_LIMITS)})")
    lo, hi = BEARING_SLOPE_LIMITS[t]
    return hi, f"Shigley 9th ed. Table 7-2, {t} {lo:g}-{hi:g} rad (the upper end)"


def support_limits(model) -> dict:
    """{support: (slope limit rad, its source)}: the support's own type or limit, else the
    drivetrain's bearings, else a deep-groove ball bearing (Table 7-2, the upper end of the range)."""
    d = model.drivetrain
    out = {}
    for s in model.supports:
        given = (
            s.slope_limit if s.slope_limit is not None else (d.bearing_slope_limit if d and s.type is None else None)
        )
        btype = s.type or (d.bearing_type if d else None)
        lim, src = slope_limit(btype, given)
        if s.type is None and (d is None or d.bearing_type is None) and given is None:
            src += "; no type given: a deep-groove ball bearing assumed"
        out[s.name] = (lim, src)
    return out


def bearing_slopes(model, statics) -> dict:
    """{case: {support: resultant slope (rad)}} from the beam statics."""
    return {c: cs.bearing_slopes(model.supports) for c, cs in statics.cases.items()}


@dataclass
class DynamicsCheck:
    """Critical speed and bearing slopes of one model (SI; speeds rad/s)."""

    first_critical: float
    rayleigh: float
    max_operating: float | None
    margin_required: float
    masses: list
    slopes: dict
    slope_limit: float  # of the support that governs the slope check
    slope_limit_source: str
    modes: CriticalSpeeds | None = None
    notes: list = field(default_factory=list)
    limits: dict = field(default_factory=dict)  # support -> (limit rad, source)

    @property
    def margin(self) -> float | None:
        return None if not self.max_operating else self.first_critical / self.max_operating

    @property
    def critical_ok(self) -> bool | None:
        m = self.margin
        return None if m is None else m >= self.margin_required

    @property
    def max_slope(self) -> tuple[float, str, str]:
        best = (0.0, "", "")
        for c, d in self.slopes.items():
            for s, v in d.items():
                if v > best[0]:
                    best = (v, c, s)
        return best

    @property
    def slope_ratio(self) -> tuple[float, str, str]:
        """(smallest limit/slope over every support and case, case, support): the slope check's FOS."""
        best = (math.inf, "", "")
        for c, d in self.slopes.items():
            for s, v in d.items():
                lim = self.limits[s][0] if s in self.limits else self.slope_limit
                r = math.inf if v == 0 else lim / v
                if r < best[0]:
                    best = (r, c, s)
        return best

    @property
    def slope_ok(self) -> bool:
        return self.slope_ratio[0] >= 1.0


def check(model, statics, masses=None, max_operating: float | None = None) -> DynamicsCheck:
    """Critical speed against the drivetrain's highest shaft speed, bearing slopes against the limit.

    The mounted masses, the highest speed and the bearing type come from ``model.vehicle`` and
    ``model.drivetrain`` when the file has them; ``masses`` [(name, x m, kg)] and ``max_operating``
    (rad/s) override them. Without either: the bare shaft and the default (deep-groove ball)
    slope limit.
    """
    v, d = model.vehicle, model.drivetrain
    notes = []
    if masses is None:
        masses = mounted_masses(v, d) if d is not None else []
    if max_operating is None and d is not None:
        max_operating = d.max_shaft_speed()
        if v is not None and v.top_speed and d.shaft == "rear-axle" and v.wheel_radius:
            w_v = v.slip_ratio * v.top_speed / v.wheel_radius
            notes.append(f"axle speed at the design top speed (slip {v.slip_ratio:g}): {w_v * 30 / math.pi:.0f} rpm")
            max_operating = max(max_operating or 0.0, w_v)
    sx = [s.x for s in model.supports]
    cs = critical_speeds(model.shaft, model.material, sx, masses)
    ray = rayleigh_speed(model.shaft, model.material, sx, masses)
    limits = support_limits(model)
    slopes = bearing_slopes(model, statics)
    if not masses:
        notes.append("no mounted masses: the shaft alone")
    out = DynamicsCheck(
        cs.first,
        ray,
        max_operating,
        d.critical_speed_margin if d else 2.0,
        list(masses),
        slopes,
        0.0,
        "",
        cs,
        notes,
        limits,
    )
    gov = out.slope_ratio[2] or model.supports[0].name
    out.slope_limit, out.slope_limit_source = limits[gov]
    return out
