"""Duty cycles: the damage of a repeated block of operation and the life in blocks, km and hours.

A block (one lap, say) is an ordered list of events, each a load state held for a number of
shaft revolutions (``duty:`` in the load-case file, or a measured time series; docs/DUTY.md).

History at a location (every closed-form section the fatigue stage checks and, with FE, every
surface node with its notch support). On a rotating shaft each revolution of an event sweeps the
bending once around: in von Mises coordinates (a vector whose length is the von Mises stress)
the state's stress runs round an ellipse a + cos θ·b + sin θ·c, whose extremes are the ends of
its major axis, P± = a ± m. The revolution-by-revolution history is therefore P+, P−, P+, P−, ...
within an event, and the next event's ends after it. (Non-rotating: one point per event, a + b.)

Counting. Rainflow (ASTM E1049-85, the ``rainflow`` package) needs a scalar: the points are
projected on the history's dominant direction (the longest excursion from the block's mean
point), which orders the reversals; the counted cycle's amplitude and mean are then taken from
the full tensors: σa = ½·|P_i − P_j| (half the von Mises of the difference) and σm = |(P_i +
P_j)/2| (von Mises of the mean, unsigned: no credit for compression), as the fatigue stage's
chord method and Shigley's DE shaft equations do. So a steady event on a rotating shaft counts
cycles of amplitude = the bending and mean = the steady part (torque), exactly the DE values; a
signed von Mises would count the steady torque as alternating. Within an event the n
revolutions give n − 1 cycles P+ ↔ P− (what rainflow extracts from n identical reversals;
tested against counting the expanded history); the block's remaining reversals, two per event,
are counted by rainflow over the block, repeated (the sequence starts and ends at its maximum,
so every cycle closes). Consecutive events in the same state are merged first (cyclically), so
splitting a steady event into parts cannot change the damage.

Damage: each cycle's equivalent fully reversed amplitude by the fatigue criterion
(strength.criteria.equivalent_reversed), cycles to failure by Miner's rule on the S-N curve in
use (strength.sn.miner_life: elementary, or Haibach's modified Miner with slope 2k − 1 below the
knee, the default), D = Σ n/N per block; life = 1/D blocks, × distance and duration per block.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
import rainflow

import shaftfem.assess.local_strain as ls
from shaftfem.assess.fatigue import FESurfaceCheck, SectionStrength, major_angle, notch_points
from shaftfem.assess.local_strain import SN_FLOOR
from shaftfem.beam.statics import solve_statics
from shaftfem.model import Duty, FatigueSettings
from shaftfem.strength.criteria import equivalent_reversed
from shaftfem.strength.hcm import local_path, unique_rows
from shaftfem.strength.sn import miner_life
from shaftfem.strength.strainlife import CyclicCurve


@dataclass
class DutyCycle:
    """One counted cycle class at a location: amplitude, mean (Pa), count per block, the events it joins."""

    sigma_a: float
    sigma_m: float
    count: float
    events: tuple[int, int]  # indices of the merged events its two reversals belong to
    damage: float
    sigma_max_local: float | None = None  # local strain: the loop's tips (Pa) and strain amplitude
    sigma_min_local: float | None = None
    eps_a: float | None = None


@dataclass
class DutyResult:
    """Damage per block at the governing location and the life (SI: m, s)."""

    duty: Duty
    damage_per_block: float
    life_blocks: float
    life_km: float | None
    life_hours: float | None
    at_x: float
    at_xyz: tuple | None
    governed_by: str
    method: str  # closed-form | fe
    events: list  # per event of the block: (state, revolutions, damage)
    cycles: list = field(default_factory=list)  # DutyCycle at the governing location
    locations: int = 0
    life_method: str = "stress-life"  # how the governing location's damage was counted
    local_path: LocalPath | None = None  # local strain: the governing location's stabilised path


@dataclass(frozen=True)
class LocalPath:
    """The stabilised local stress-strain path of one period of the block at a location (local
    strain): per point (two per event on a rotating shaft) its elastic notch stress s along the
    counting direction, local stress σ and strain ε, and the point its branch starts from."""

    s: np.ndarray
    sigma: np.ndarray
    eps: np.ndarray
    parent: tuple
    loops: tuple  # the closed loops (i, j), i the point the loop's branch starts from
    curve: CyclicCurve
    notch_rule: str
    owner: tuple  # per point, the index of its merged event
    Kp: float | None = None  # extended Neuber: the plastic notch factor


def merged_events(duty: Duty) -> tuple[list[tuple[str, float]], list[int]]:
    """Consecutive events in one state merged, cyclically (the block repeats); and, per original
    event, the index of its merged event.

    >>> from shaftfem.model import DutyEvent
    >>> d = Duty("lap", (DutyEvent("a", 1), DutyEvent("b", 2), DutyEvent("b", 3), DutyEvent("a", 4)))
    >>> merged_events(d)
    ([('b', 5.0), ('a', 5.0)], [1, 0, 0, 1])
    """
    ev = [(e.state, float(e.revolutions)) for e in duty.events]
    k = 0
    while k < len(ev) and len(ev) > 1 and ev[k][0] == ev[-1][0]:  # rotate: no merge across the block end
        k += 1
    if k == len(ev):  # a single state
        return [(ev[0][0], sum(r for _, r in ev))], [0] * len(ev)
    order = list(range(k, len(ev))) + list(range(k))
    merged, of = [], [0] * len(ev)
    for i in order:
        if merged and merged[-1][0] == ev[i][0]:
            merged[-1] = (merged[-1][0], merged[-1][1] + ev[i][1])
        else:
            merged.append(ev[i])
        of[i] = len(merged) - 1
    return merged, of


def period(merged: list) -> int:
    """The shortest repeat of the merged events (a lap of identical corners repeats per corner):
    rainflow of k repetitions of a closed block is k times that of one (every cycle closes in it).

    >>> period([("a", 1.0), ("b", 2.0), ("a", 1.0), ("b", 2.0)])
    2
    """
    n = len(merged)
    for p in range(1, n + 1):
        if n % p == 0 and merged == merged[:p] * (n // p):
            return p
    return n


def block_cycles(s: np.ndarray) -> list[tuple[int, int, float]]:
    """Rainflow of a repeated block of reversal points (scalar values s): (i, j, count) pairs of
    point indices. The block is rotated to start at its maximum and closed there, so every cycle
    closes (ASTM E1049-85 for repeated histories)."""
    n = len(s)
    if n < 2:
        return []
    k = int(np.argmax(s))
    order = [(k + i) % n for i in range(n)] + [k]
    return [(order[i], order[j], c) for _, _, c, i, j in rainflow.extract_cycles(np.asarray(s, float)[order])]


class _Locations:
    """Reversal points per location: (n_loc, n_points, d) in von Mises coordinates; per location its
    S-N curve, its local strain curve and whether the fatigue stage gave it a local-strain life."""

    def __init__(
        self, points: np.ndarray, owner: list[int], curves, labels, xyz, local_curves=None, local=None, Kp=None
    ):
        self.P, self.owner, self.curves, self.labels, self.xyz = points, owner, curves, labels, xyz
        n = points.shape[0]
        self.local_curves = local_curves if local_curves is not None else [None] * n
        self.local = np.zeros(n, bool) if local is None else np.asarray(local, bool)
        # extended Neuber: the fatigue stage's K_p per location (1, plain Neuber, where it has none)
        kp = np.ones(n) if Kp is None else np.asarray(Kp, float)
        self.Kp = np.where(np.isfinite(kp), kp, 1.0)

    def take(self, rows) -> _Locations:
        """The locations ``rows`` (indices) alone."""
        rows = list(rows)
        return _Locations(
            self.P[rows],
            self.owner,
            [self.curves[i] for i in rows],
            [self.labels[i] for i in rows],
            [self.xyz[i] for i in rows],
            [self.local_curves[i] for i in rows],
            self.local[rows],
            self.Kp[rows],
        )


def _section_points(model, st_all, fat, merged, settings) -> _Locations:
    """Closed-form sections: (σ, √3τ) at the surface with Kf, Kfs (and the thin-wall moduli)."""
    strength = SectionStrength(model, settings)
    pts, labels, curves, xyz, lcurves, local, kps = [], [], [], [], [], [], []
    for s in fat.sections:
        if s.out_of_range and fat.fe is not None:
            continue  # the FE governs where the charts do not apply
        seg = model.shaft.segment_at(s.x, s.side)
        loads = [st_all.cases[name].at(s.x, s.side) for name, _ in merged]
        P = notch_points(loads, s.Kf, s.Kfs, seg, s.moduli, settings.rotating)
        pts.append(P)
        where = "keyseat" if s.feature.startswith("keyseat") else "outer"
        curves.append(strength.at(s.od, where)[0])
        lcurves.append(strength.local_curve(s.od, where))
        local.append(s.life_method == "local-strain")
        kps.append(np.nan if s.Kp is None else s.Kp)
        labels.append(s.governed_by)
        xyz.append((s.x, None))
    per = 2 if settings.rotating else 1
    owner = [i // per for i in range(per * len(merged))]
    return _Locations(
        np.asarray(pts, float).reshape(len(pts), per * len(merged), 2), owner, curves, labels, xyz, lcurves, local, kps
    )


def _fe_points(model, st_all, fe_field, merged, states, settings, chk=None, fatigue=None) -> _Locations:
    """FE surface nodes: the ends of each state's rotating ellipse (notch support applied).
    ``chk``: the fatigue stage's FESurfaceCheck, set up (its zones, curves and notch support);
    ``fatigue``: its result (which nodes took a local-strain life)."""
    if chk is None:
        chk = FESurfaceCheck(model, st_all, settings, SectionStrength(model, settings), fe_field)
        chk.setup()
    chk.statics = st_all  # the block's own states have their statics here
    parts = {name: chk.state_parts(name, states[name]) for name in dict(merged)}
    pts = []
    for name, _ in merged:
        a, b, c = parts[name]
        if settings.rotating:
            th = major_angle(b, c)
            m = np.cos(th)[:, None] * b + np.sin(th)[:, None] * c
            pts += [a + m, a - m]
        else:
            pts.append(a + b)
    P = np.stack(pts, 1)
    which = np.full(len(chk.idx), -1)
    own = [curve for curve, _ in chk.curves.values()]
    lown = [chk.strength.local_curve(d, w) for d, w in chk.curves]
    for j, (_, mask) in enumerate(chk.curves.values()):
        which[mask] = j
    curves = [own[j] if j >= 0 else None for j in which]
    lcurves = [lown[j] if j >= 0 else None for j in which]
    per = 2 if settings.rotating else 1
    owner = [i // per for i in range(per * len(merged))]
    fe = getattr(fatigue, "fe", None)
    ok = fe is not None and fe.local is not None and fe.local.mask.size == len(chk.idx)
    return _Locations(
        P, owner, curves, chk.labels, chk.X, lcurves, fe.local.mask if ok else None, fe.local.Kp if ok else None
    )  # rows (x, y, z): no tuple per node


def _groups(curves) -> list:
    """(curve, mask) per distinct curve object of a per-location list."""
    ids = np.array([id(c) for c in curves])
    return [(c, ids == i) for i, c in {id(c): c for c in curves}.items()]


def _damage(loc: _Locations, merged, settings, material, rule) -> tuple[np.ndarray, list, np.ndarray]:
    """Stress-life damage per block at every location, the cycles at each (up to 1000 locations) and
    the shortest S-N life of a counted cycle per location (never read below SN_FLOOR: the S-N line
    does not reach there; local strain takes over)."""
    P, n_loc = loc.P, loc.P.shape[0]
    Sut, Sy, crit = material.Sut, material.Sy, settings.criterion
    groups = _groups(loc.curves)
    nmin = np.full(n_loc, np.inf)

    def dmg(sa, sm, count, rows):
        srev = np.asarray(equivalent_reversed(sa, sm, Sut, Sy, crit), float)
        out = np.zeros(len(rows))
        for curve, mask in groups:
            sel = mask[rows]
            if sel.any():
                N = np.maximum(np.asarray(miner_life(curve, srev[sel], rule), float), SN_FLOOR)
                out[sel] = count / N
                if count > 0:
                    r = rows[sel]
                    nmin[r] = np.minimum(nmin[r], N)
        return out

    D = np.zeros(n_loc)
    cyc_of = [[] for _ in range(n_loc)] if n_loc <= 1000 else None
    everything = np.arange(n_loc)
    if settings.rotating:  # within each event: n - 1 cycles P+ <-> P-
        for e, (_, revs) in enumerate(merged):
            p, q = P[:, 2 * e], P[:, 2 * e + 1]
            sa, sm = np.linalg.norm(p - q, axis=1) / 2, np.linalg.norm(p + q, axis=1) / 2
            cnt = max(revs - 1.0, 0.0)
            d = dmg(sa, sm, cnt, everything) if cnt > 0 else np.zeros(n_loc)
            D += d
            if cyc_of is not None:
                for i in range(n_loc):
                    cyc_of[i].append(DutyCycle(float(sa[i]), float(sm[i]), cnt, (e, e), float(d[i])))
    # the block's reversals: project on the dominant direction, rainflow per pattern of order
    mean = P.mean(1, keepdims=True)
    dev = P - mean
    far = np.argmax(np.linalg.norm(dev, axis=2), axis=1)
    u = dev[np.arange(n_loc), far]
    u /= np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-300)
    s = np.einsum("npd,nd->np", P, u)
    ranks = np.argsort(np.argsort(s, axis=1, kind="stable"), axis=1)
    patterns, inverse = unique_rows(ranks)
    for g, pat in enumerate(patterns):
        rows = np.nonzero(inverse.ravel() == g)[0]
        for i, j, c in block_cycles(pat.astype(float)):
            p, q = P[rows, i], P[rows, j]
            sa, sm = np.linalg.norm(p - q, axis=1) / 2, np.linalg.norm(p + q, axis=1) / 2
            d = dmg(sa, sm, c, rows)
            D[rows] += d
            if cyc_of is not None:
                for k, r in enumerate(rows):
                    cyc_of[r].append(
                        DutyCycle(float(sa[k]), float(sm[k]), c, (loc.owner[i], loc.owner[j]), float(d[k]))
                    )
    return D, cyc_of, nmin


def _local_rows(loc: _Locations, nmin: np.ndarray, settings) -> np.ndarray:
    """Locations whose duty damage the local strain approach gives: those the fatigue stage gave a
    local-strain life, and (auto) those whose block holds a cycle of S-N life below LOW_CYCLE or whose
    elastic notch stress exceeds the cyclic yield strength."""
    mask = loc.local.copy()
    if settings.life == "stress-life":
        return np.zeros(mask.shape, bool)
    peak = np.linalg.norm(loc.P, axis=2).max(1)
    for curve, m in _groups(loc.local_curves):
        if curve is not None:
            mask[m] |= ls.applies(settings.life, peak[m], nmin[m], curve)
    return mask


def _inner_counts(merged, settings) -> np.ndarray:
    """Inner loops per event: a rotating shaft's n − 1 revolutions between the event's two points."""
    return np.array([max(r - 1.0, 0.0) for _, r in merged]) if settings.rotating else np.zeros(0)


def _local_damage(loc: _Locations, rows: np.ndarray, merged, settings) -> tuple[np.ndarray, list]:
    """Local-strain damage per block (one period) at the locations ``rows``, and per local curve the
    :class:`~shaftfem.assess.local_strain.BlockDamage` with the rows it covers."""
    D = np.zeros(rows.size)
    detail = []
    curves = [loc.local_curves[i] for i in rows]
    inner = _inner_counts(merged, settings)
    kp = loc.Kp[rows] if settings.notch_rule == "extended-neuber" else None
    for curve, m in _groups(curves):
        bd = ls.block_damage(
            loc.P[rows[m]], inner, curve, settings.damage_parameter, settings.notch_rule, None if kp is None else kp[m]
        )
        D[m] = bd.damage
        detail.append((rows[m], bd))
    return D, detail


def _local_cycles(loc: _Locations, bd: ls.BlockDamage, merged, settings) -> list:
    """The counted loops (one location's BlockDamage, row 0) as DutyCycle, one period."""
    k = int(bd.direction[0])
    lp, s = bd.loops[k], bd.s[k][0]
    curve = loc.local_curves[0]
    out = []
    for c in range(lp.eps_a.shape[1]):
        i, j = lp.points[0, c]
        if i < 0 or lp.eps_a[0, c] <= 0:
            continue
        N = float(
            ls.loop_life(lp.sigma_max[0, c], lp.sigma_min[0, c], lp.eps_a[0, c], curve, settings.damage_parameter)
        )
        out.append(
            DutyCycle(
                0.5 * abs(s[i] - s[j]),
                0.5 * (s[i] + s[j]),
                1.0,
                (loc.owner[i], loc.owner[j]),
                1.0 / N,
                float(lp.sigma_max[0, c]),
                float(lp.sigma_min[0, c]),
                float(lp.eps_a[0, c]),
            )
        )
    for e, cnt in enumerate(_inner_counts(merged, settings)):
        smax, smin, ea, life = (float(np.asarray(v)[0]) for v in bd.inner[k][e])
        if cnt > 0:
            a, b = s[2 * e], s[2 * e + 1]
            out.append(DutyCycle(0.5 * abs(a - b), 0.5 * (a + b), float(cnt), (e, e), cnt / life, smax, smin, ea))
    return out


def location_damage(model, statics, fatigue_result, fe_field=None) -> dict:
    """Damage per block at every location: {"closed-form": (D, locations), "fe": (D, locations)}
    (the FE entry only with a field); locations carry .labels and .xyz (x, or the node's x, y, z; m)."""
    duty = model.duty
    settings = model.fatigue or FatigueSettings()
    merged, _ = merged_events(duty)
    p = period(merged)
    reps, merged = len(merged) // p, merged[:p]
    states = {name: (duty.states.get(name) or model.cases[name]) for name, _ in merged}
    st_all = statics
    if duty.states:
        extra = solve_statics(replace(model, cases=dict(duty.states)))
        st_all = _Merged({**statics.cases, **extra.cases})
    out = {}
    locs = {"closed-form": _section_points(model, st_all, fatigue_result, merged, settings)}
    if fe_field is not None:
        locs["fe"] = _fe_points(
            model, st_all, fe_field, merged, states, settings, getattr(fatigue_result, "fe_check", None), fatigue_result
        )
    for method, loc in locs.items():
        if loc.P.shape[0]:
            D, _, nmin = _damage(loc, merged, settings, model.material, duty.miner)
            loc.local = _local_rows(loc, nmin, settings)
            rows = np.flatnonzero(loc.local)
            if rows.size:
                D[rows] = _local_damage(loc, rows, merged, settings)[0]
            out[method] = (reps * D, loc)
    return out


def evaluate(model, statics, fatigue_result, fe_field=None) -> DutyResult | None:
    """The duty block's damage and life (None without a ``duty:`` block); see the module doc."""
    duty = model.duty
    if duty is None:
        return None
    settings = model.fatigue or FatigueSettings()
    merged, of = merged_events(duty)
    best = None
    for method, (Dm, loc) in location_damage(model, statics, fatigue_result, fe_field).items():
        i = int(np.argmax(Dm))
        if best is None or Dm[i] > best[0]:
            best = (float(Dm[i]), method, loc, i)
    D, method, loc, i = best
    p = period(merged)
    reps = len(merged) // p
    one = loc.take([i])
    path = None
    if one.local[0]:
        _, detail = _local_damage(one, np.array([0]), merged[:p], settings)
        bd = detail[0][1]
        cyc = [_local_cycles(one, bd, merged[:p], settings)]
        s_row = bd.s[int(bd.direction[0])][0]
        curve = one.local_curves[0]
        kp1 = float(one.Kp[0]) if settings.notch_rule == "extended-neuber" else None
        sig, eps, parent, loops = local_path(s_row, curve, settings.notch_rule, kp1)
        path = LocalPath(
            s=s_row,
            sigma=sig,
            eps=eps,
            parent=parent,
            loops=loops,
            curve=curve,
            notch_rule=settings.notch_rule,
            owner=tuple(one.owner),
            Kp=kp1,
        )
    else:
        _, cyc, _ = _damage(one, merged[:p], settings, model.material, duty.miner)
    for c in cyc[0]:  # one period counted: the block holds reps of it
        c.count, c.damage = c.count * reps, c.damage * reps
    merged_cycles: dict = {}
    for c in cyc[0]:  # one class per (amplitude, mean, events): the halves rainflow reports joined
        key = (round(c.sigma_a, 3), round(c.sigma_m, 3), c.events)
        if key in merged_cycles:
            m_ = merged_cycles[key]
            m_.count, m_.damage = m_.count + c.count, m_.damage + c.damage
        else:
            merged_cycles[key] = replace(c)
    cycles = list(merged_cycles.values())
    per_period = np.zeros(p)
    for c in cycles:
        per_period[c.events[0]] += c.damage / 2 / reps
        per_period[c.events[1]] += c.damage / 2 / reps
    per_merged = np.tile(per_period, reps)
    revs_merged = np.array([r for _, r in merged])
    events = [
        (e.state, float(e.revolutions), float(per_merged[of[k]] * e.revolutions / revs_merged[of[k]]))
        for k, e in enumerate(duty.events)
    ]
    life = math.inf if D <= 0 else 1.0 / D
    x, xyz = (loc.xyz[i][0], None) if method == "closed-form" else (loc.xyz[i][0], tuple(loc.xyz[i]))
    return DutyResult(
        duty=duty,
        damage_per_block=D,
        life_blocks=life,
        life_method=("local-strain" if one.local[0] else "stress-life"),
        life_km=None if duty.distance is None else life * duty.distance / 1e3,
        life_hours=None if duty.duration is None else life * duty.duration / 3600.0,
        at_x=float(x),
        at_xyz=xyz,
        governed_by=loc.labels[i],
        method=method,
        events=events,
        cycles=cycles,
        locations=int(loc.P.shape[0]),
        local_path=path,
    )


class _Merged:
    """Statics lookup over the model's cases and the duty block's own states."""

    def __init__(self, cases: dict):
        self.cases = cases
