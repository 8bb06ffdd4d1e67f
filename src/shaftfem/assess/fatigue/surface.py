"""The FE surface check: every outer-surface node's worst cycle, with notch support (FKM's
gradient or Neuber's q against the net section) and the local strain approach where it governs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

import shaftfem.assess.local_strain as ls
from shaftfem.assess.fatigue.chords import chord_rotating, chord_static, ellipse_semi_major, major_angle, sections_at
from shaftfem.assess.fatigue.curves import SectionStrength
from shaftfem.assess.fatigue.cycles import candidate_cycles, cycle_states
from shaftfem.fe.field import von_mises_coordinates
from shaftfem.fe.geometry import FILLET, FILLET_END, KEYSEAT
from shaftfem.fe.gradient import normal_gradient
from shaftfem.strength.criteria import (
    criterion_fos,
    equivalent_reversed,
)
from shaftfem.strength.notch import (
    keyseat_notch,
    neuber_q,
    shoulder_notch,
)
from shaftfem.strength.section import NetSection, net_section, section_moduli
from shaftfem.strength.support import fkm_support_factor

PRUNE_PAIRS = True  # skip a pair of states at nodes it provably cannot govern (exact; tests compare)


@dataclass
class _Zone:
    label: str  # governed_by text
    x0: float
    x1: float
    q: float
    qs: float
    od: float  # nominal section
    id: float
    points: tuple = ()  # feature sections inside the zone (keyseat ends and centre, step)
    surfaces: tuple = ()  # FE groups of the notch's own surface (keyseat floor, flanks, fillets)
    net: NetSection | None = None  # the nominal is the net section's (keyseats)
    angle: float | None = None  # a keyseat's angle about x (rad): its bore and sides are the nearer half


@dataclass
class NodeLocalStrain:
    """Per FE surface node (NaN where stress-life gives the life): the local strain approach's elastic
    cycle (s_hi, s_lo along its direction, Pa) and its stabilised loop (σ_max, σ_min Pa, ε_a)."""

    mask: np.ndarray
    s_hi: np.ndarray
    s_lo: np.ndarray
    sigma_max: np.ndarray
    sigma_min: np.ndarray
    eps_a: np.ndarray
    Kp: np.ndarray | None = None  # extended Neuber: FKM-nonlinear's plastic notch factor per node


@dataclass
class FEFatigue:
    """FE surface-node fatigue check. Arrays are over ``nodes`` (indices into the FE nodes)."""

    nodes: np.ndarray
    sigma_a: np.ndarray
    sigma_m: np.ndarray
    sigma_max: np.ndarray
    fos: np.ndarray
    fos_yield: np.ndarray
    life: np.ndarray
    Sf: np.ndarray
    zone: list  # zone label per node ("plain section", "keyseat a", "shoulder")
    coords: np.ndarray  # (n, 3) m
    cycle: list = field(default_factory=list)  # per node, the states of its worst cycle
    surface: list = field(default_factory=list)  # per node, its kind of surface: outer, bore, keyseat
    support: dict | None = None  # notch: gradient: per part (bending, torsion, axial) G (1/m) and n per node
    local: NodeLocalStrain | None = None  # the local strain pass: where it gave the life, and its loops
    fos_stress_life: np.ndarray | None = None  # the criterion's FOS on the S-N line, before local strain

    @property
    def imin(self) -> int:
        return int(np.argmin(self.fos))

    @property
    def min_fos(self) -> float:
        return float(self.fos[self.imin])


class FESurfaceCheck:
    def __init__(self, model, statics, settings, strength: SectionStrength, fe_field):
        self.model, self.statics, self.st, self.strength, self.field = model, statics, settings, strength, fe_field
        self._parts = {}  # state name -> (case, statics, its parts): the duty stage asks again

    def zones(self) -> list[_Zone]:
        shaft, Sut = self.model.shaft, self.model.material.Sut
        full = self.st.notch == "full"
        out = []
        for ks in shaft.keyseats:
            nf = keyseat_notch(ks, shaft)
            seg = shaft.segment_at(ks.x)
            m = ks.zone_margin
            q, qs = (1.0, 1.0) if full else (neuber_q(Sut, nf.r, "bending"), neuber_q(Sut, nf.r, "torsion"))
            out.append(
                _Zone(
                    f"keyseat {ks.name}",
                    ks.x0 - m,
                    ks.x1 + m,
                    q,
                    qs,
                    seg.od,
                    seg.id,
                    (ks.x0, ks.x, ks.x1),
                    (KEYSEAT + ks.name, FILLET + ks.name, FILLET_END + ks.name),
                    net_section(seg.od, seg.id, ks.width, ks.depth),
                    ks.angle,
                )
            )
        for x, a, b in shaft.steps:
            small = a if a.od < b.od else b
            nf = shoulder_notch(b.fillet, max(a.od, b.od), small.od)
            m = 2 * nf.r + abs(a.od - b.od) / 2
            q, qs = (1.0, 1.0) if full else (neuber_q(Sut, nf.r, "bending"), neuber_q(Sut, nf.r, "torsion"))
            out.append(_Zone("shoulder", x - m, x + m, q, qs, small.od, small.id, (x,)))
        return out

    def setup(self) -> None:
        """Surface nodes, their notch zones, finishes, S-N curves and notch support (once)."""
        fld, st, shaft = self.field, self.st, self.model.shaft
        self.idx = idx = np.asarray(fld.surface, dtype=int)
        self.X = X = np.asarray(fld.nodes, dtype=float)[idx]
        self.zone_list = zones = self.zones()
        self.zone_of, self.labels, self.where = zone_of, labels, where = self._assign(idx, X, zones)
        self.q = np.array([zones[j].q if j >= 0 else 1.0 for j in zone_of])
        self.qs = np.array([zones[j].qs if j >= 0 else 1.0 for j in zone_of])
        self.notched = notched = (zone_of >= 0) & (st.notch != "full")
        self.gradient = (
            _GradientSupport(fld, idx, notched, self.model.material, st.rotating)
            if st.notch == "gradient" and notched.any()
            else None
        )
        od = sections_at(shaft, X[:, 0])[0]
        self.Sf = np.empty(idx.size)
        self.curves = {}  # (od, surface kind) -> (S-N curve, node mask)
        for d in np.unique(od):
            for w in np.unique(where):
                mask = (od == d) & (where == w)
                if mask.any():
                    curve, _, Sfd = self.strength.at(float(d), str(w))
                    self.Sf[mask] = Sfd
                    self.curves[(float(d), str(w))] = (curve, mask)

    def state_parts(self, cname: str, case) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(steady a, bending at 0° b, at 90° c) per surface node in von Mises coordinates, notch
        support applied: the history at shaft angle θ is a + cos θ·b + sin θ·c (c = 0 non-rotating).
        ``cname`` names the state in the statics (the Neuber nominal). Kept per state: asked again
        for the same case and statics (the duty block's events), the same arrays are returned."""
        hit = self._parts.get(cname)
        if hit is not None and hit[0] is case and hit[1] is self.statics:
            return hit[2]
        out = self._state_parts(cname, case)
        self._parts[cname] = (case, self.statics, out)
        return out

    def _state_parts(self, cname: str, case) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        fld, st, idx = self.field, self.st, self.idx
        uT = von_mises_coordinates(fld.stress(case, parts=("T",), nodes=idx))
        uX = von_mises_coordinates(fld.stress(case, parts=("Fx",), nodes=idx))
        uB = von_mises_coordinates(fld.stress(case, 0.0, parts=("Fy", "Fz"), nodes=idx))
        uC = (
            von_mises_coordinates(fld.stress(case, np.pi / 2, parts=("Fy", "Fz"), nodes=idx))
            if st.rotating
            else np.zeros_like(uB)
        )
        if self.gradient is not None:
            eT, eX, eB = self.gradient.scales(case, uT, uX, uB, uC)
            uT, uX, uB, uC = uT * eT[:, None], uX * eX[:, None], uB * eB[:, None], uC * eB[:, None]
        elif self.notched.any():
            eT, eX, eB = self._neuber_scales(
                cname, self.zone_of, self.zone_list, self.notched, self.q, self.qs, uT, uX, uB, uC
            )
            uT, uX, uB, uC = uT * eT[:, None], uX * eX[:, None], uB * eB[:, None], uC * eB[:, None]
        return uT + uX, uB, uC

    def chords(self, parts: dict, cyc: tuple, sub: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The longest von Mises chord of a cycle's history at the nodes ``sub``: its endpoints p, q
        (n, 6) and the largest von Mises stress of the history (n,)."""
        a = np.stack([parts[s][0][sub] for s in cyc], 1)
        b = np.stack([parts[s][1][sub] for s in cyc], 1)
        c = np.stack([parts[s][2][sub] for s in cyc], 1)
        if self.st.rotating:
            return chord_rotating(a, b, c)
        P = a + b
        p, q = chord_static(P)
        return p, q, np.linalg.norm(P, axis=-1).max(1)

    def run(self) -> FEFatigue:
        st = self.st
        self.setup()
        idx, X, labels, where, Sf, curves = self.idx, self.X, self.labels, self.where, self.Sf, self.curves
        gradient = self.gradient
        n = idx.size
        states = cycle_states(self.model, st)
        parts = {c: self.state_parts(c, self.model.cases[c]) for c in states}
        Sut, Sy = self.model.material.Sut, self.model.material.Sy
        cycles = candidate_cycles(states)
        # an upper bound of each state's equivalent stress per node: a pair's amplitude and mean never
        # exceed the mean of its two states' bounds, so nodes whose FOS at that bound is no lower than
        # their best so far cannot be governed by the pair, which is skipped there (exact)
        R = {s: np.linalg.norm(parts[s][0], axis=1) + ellipse_semi_major(parts[s][1], parts[s][2]) for s in states}
        best = None
        for k, cyc in enumerate(cycles):
            if best is None or len(cyc) == 1 or not PRUNE_PAIRS:  # states alone everywhere: cheap, the yield bound
                sub = np.arange(n)
            else:
                ub = sum(R[s] for s in cyc) / len(cyc)
                lb = np.asarray(criterion_fos(ub, ub, Sf, Sut, Sy, st.criterion), float)
                sub = np.nonzero(lb < best["fos"])[0]
                if sub.size == 0:
                    continue
            p, qq, vmax = self.chords(parts, cyc, sub)
            sa = np.linalg.norm(p - qq, axis=1) / 2
            sm = np.linalg.norm(p + qq, axis=1) / 2
            fos = np.asarray(criterion_fos(sa, sm, Sf[sub], Sut, Sy, st.criterion), float)
            srev = equivalent_reversed(sa, sm, Sut, Sy, st.criterion)
            life = np.empty(sub.size)
            for curve, m in curves.values():
                life[m[sub]] = curve.life(srev[m[sub]])
            if best is None:
                best = {"sa": sa, "sm": sm, "fos": fos, "life": life, "vmax": vmax, "k": np.zeros(n, int)}
                continue
            worse = fos < best["fos"][sub]  # (the single states come first in candidate_cycles)
            w = sub[worse]
            for key, val in (("sa", sa), ("sm", sm), ("fos", fos), ("life", life)):  # life: the governing cycle's
                best[key][w] = val[worse]
            best["k"][w] = k
            best["vmax"][sub] = np.maximum(best["vmax"][sub], vmax)
        with np.errstate(divide="ignore"):
            fy = Sy / best["vmax"]
        fos_sl = best["fos"].copy()
        local = self._local_strain(parts, cycles, best, R)
        sa, sm, vmax, fos, life = best["sa"], best["sm"], best["vmax"], best["fos"], best["life"]
        cycle_of = [cycles[k] for k in best["k"]]
        return FEFatigue(
            nodes=idx,
            sigma_a=sa,
            sigma_m=sm,
            sigma_max=vmax,
            fos=np.asarray(fos, float),
            fos_yield=fy,
            life=life,
            Sf=Sf,
            zone=labels,
            coords=X,
            cycle=cycle_of,
            surface=list(where),
            support=None if gradient is None else gradient.record,
            local=local,
            fos_stress_life=fos_sl,
        )

    def plastic_notch_factors(self, R: dict, rows: np.ndarray) -> np.ndarray:
        """FKM-nonlinear's K_p at the nodes ``rows`` (extended Neuber): per state the section's plastic
        limit-load factor (a keyseat zone's net section at its worst station, else the tube at the
        node's x) times the state's largest elastic notch stress (R, the chord bound), over Sy; the
        largest over the states (a larger K_p lets the root strain more: conservative)."""
        shaft, Sy = self.model.shaft, self.model.material.Sy
        kp = np.ones(rows.size)
        keyseats = {f"keyseat {k.name}": k for k in shaft.keyseats}
        zone = [self.labels[i].split(",")[0] for i in rows]
        x = self.X[rows, 0]
        for s in R:
            cs = self.statics.cases[s]
            lam = np.empty(rows.size)
            for label in set(zone):
                m = np.array([z == label for z in zone])
                ks = keyseats.get(label)
                if ks is not None:
                    seg = shaft.segment_at(ks.x)
                    loads = [cs.at(v, side) for v in (ks.x0, ks.x, ks.x1) for side in (-1, 1)]
                    lam[m] = min(float(ls.plastic_limit_factor(q.M, q.T, seg.od, seg.id, Sy, ks)) for q in loads)
                    continue
                for j in np.flatnonzero(m):
                    seg, q = shaft.segment_at(float(x[j])), cs.at(float(x[j]), 1)
                    lam[j] = float(ls.plastic_limit_factor(q.M, q.T, seg.od, seg.id, Sy))
            kp = np.maximum(kp, ls.plastic_notch_factor(lam, R[s][rows], Sy))
        return kp

    def _local_strain(self, parts: dict, cycles: list, best: dict, R: dict) -> NodeLocalStrain:
        """The local strain pass over the nodes where it applies (module doc of assess.local_strain):
        each candidate cycle's loop, life and load factor at the design life; the smallest load factor
        governs the node. Updates ``best`` (fos, life, k) in place; stress-life lives are floored at
        SN_FLOOR."""
        st, n = self.st, best["fos"].size
        groups = [(self.strength.local_curve(d, w), m) for (d, w), (_, m) in self.curves.items()]
        mask = np.zeros(n, bool)
        for curve, m in groups:
            mask[m] = ls.applies(st.life, best["vmax"][m], best["life"][m], curve)
        out = NodeLocalStrain(
            mask=mask,
            s_hi=np.full(n, np.nan),
            s_lo=np.full(n, np.nan),
            sigma_max=np.full(n, np.nan),
            sigma_min=np.full(n, np.nan),
            eps_a=np.full(n, np.nan),
        )
        best["life"][~mask] = ls.sn_floor(best["life"][~mask])
        sub_all = np.flatnonzero(mask)
        if sub_all.size == 0:
            return out
        hi = np.empty((n, len(cycles)))
        lo = np.empty((n, len(cycles)))
        for k, cyc in enumerate(cycles):
            p, q, _ = self.chords(parts, cyc, sub_all)
            hi[sub_all, k], lo[sub_all, k] = ls.chord_ends(p, q)
        fos = np.full(n, np.inf)
        kp = np.full(n, np.nan)
        if st.notch_rule == "extended-neuber":
            kp[sub_all] = self.plastic_notch_factors(R, sub_all)
        out.Kp = kp
        for curve, m in groups:  # every (node, cycle) of a curve in one search
            r = np.flatnonzero(m & mask)
            if r.size == 0:
                continue
            k_r = None if st.notch_rule != "extended-neuber" else kp[r]
            f = ls.cycle_fos(
                hi[r].ravel(),
                lo[r].ravel(),
                curve,
                st.damage_parameter,
                st.notch_rule,
                st.design_life,
                None if k_r is None else np.repeat(k_r, len(cycles)),
            ).reshape(r.size, len(cycles))
            k = np.argmin(f, axis=1)  # ties: the first candidate, like the stress-life search
            h, l_ = hi[r, k], lo[r, k]
            loops = ls.cycle_loops(h, l_, curve, st.damage_parameter, st.notch_rule, k_r)
            fos[r], best["k"][r], best["life"][r] = f[np.arange(r.size), k], k, loops.life
            out.s_hi[r], out.s_lo[r] = h, l_
            out.sigma_max[r], out.sigma_min[r], out.eps_a[r] = loops.sigma_max, loops.sigma_min, loops.eps_a
        best["fos"][sub_all] = fos[sub_all]
        return out

    def _assign(self, idx, X, zones) -> tuple[np.ndarray, list, np.ndarray]:
        """Each surface node's notch zone (-1: none), its label and its kind of surface (its finish).

        Only the notch's own surface takes its notch sensitivity: a keyseat's floor, flanks and
        fillets (its FE groups), a shoulder's outer surface. The bore and the outer surface beside a
        keyseat are smooth: their FE stress counts in full, labelled after the keyseat they sit by
        ("keyseat a, bore" is the ligament under it).
        """
        x = X[:, 0]
        r = np.hypot(X[:, 1], X[:, 2])
        zone_of = np.full(idx.size, -1)
        labels = np.array(["plain section"] * idx.size, dtype=object)
        where = np.array(["outer"] * idx.size, dtype=object)
        regions = self.field.regions
        # ascending q: a node in two zones ends up in the one with the larger q (conservative)
        theta = np.arctan2(X[:, 2], X[:, 1])

        def gap(z):  # angle from a keyseat zone's keyseat (0 for a shoulder: it goes all round)
            return np.zeros_like(theta) if z.angle is None else np.abs(np.angle(np.exp(1j * (theta - z.angle))))

        for zi in sorted(range(len(zones)), key=lambda j: zones[j].q):
            z = zones[zi]
            near = (x >= z.x0) & (x <= z.x1)
            for o in zones:  # keyseats side by side at one x: a node belongs to the nearer one
                if o is not z and o.angle is not None and z.angle is not None and o.x0 < z.x1 and z.x0 < o.x1:
                    near &= ~((x >= o.x0) & (x <= o.x1) & (gap(o) < gap(z)))
            if z.surfaces:
                own = np.isin(idx, np.concatenate([np.asarray(regions.get(g, []), int) for g in z.surfaces]))
            else:
                own = r > (z.od + z.id) / 4  # a shoulder: its outer surface, not the bore
            inner = r < (z.od + z.id) / 4
            labels[near & ~own] = np.where(inner[near & ~own], f"{z.label}, bore", f"{z.label}, beside it")
            labels[near & own] = z.label
            zone_of[near & own] = zi
            if z.surfaces:
                where[near & own] = "keyseat"
        seg_od, seg_id = sections_at(self.model.shaft, x)
        where[(seg_id > 0) & (r < (seg_od + seg_id) / 4) & (where != "keyseat")] = "bore"
        return zone_of, list(labels), where

    def _zone_nominal(self, z: _Zone, cname: str) -> tuple[float, float, float]:
        """Largest nominal (bending, torque, axial) equivalent stress over a notch zone.

        The largest value over the zone, not the value at each node's x: a hub's torque enters
        along its seat while the beam statics puts it at one point, and a larger nominal only
        lowers the reduction (conservative); at the governing section the two coincide.
        """
        cs = self.statics.cases[cname]
        xs = [z.x0, z.x1, *z.points] + [v for v in np.asarray(getattr(cs, "x", []), float).ravel() if z.x0 < v < z.x1]
        secs = [cs.at(float(v), side) for v in xs for side in (-1, +1)]
        M = max(math.hypot(s.My, s.Mz) for s in secs)
        T = max(abs(s.T) for s in secs)
        F = max(abs(getattr(s, "Fx", 0.0)) for s in secs)
        if z.net is not None:  # a keyseat: the wall that is left carries the nominal stress
            return M / z.net.Z_min, math.sqrt(3.0) * z.net.torsion_stress(T), F / z.net.area
        cb, ct, A = section_moduli(z.od, z.id)
        return cb * M, math.sqrt(3.0) * ct * T, F / A

    def _neuber_scales(self, cname, zone_of, zones, notched, q, qs, uT, uX, uB, uC):
        """Per-node scale (1 + q(K-1))/K of the torque, axial and bending parts (1 where K <= 1)."""
        nom = np.zeros((zone_of.size, 3))
        for zi, z in enumerate(zones):
            nom[zone_of == zi] = self._zone_nominal(z, cname)
        vT, vX = np.linalg.norm(uT, axis=1), np.linalg.norm(uX, axis=1)
        vB = ellipse_semi_major(uB, uC) if self.st.rotating else np.linalg.norm(uB, axis=1)

        def scale(v_fe, v_nom, qq):
            with np.errstate(divide="ignore", invalid="ignore"):
                K = v_fe / v_nom
                s = np.where(K > 1.0, (1.0 + qq * (K - 1.0)) / K, 1.0)
            s = np.where(v_nom > 0, s, qq)  # FE stress where the nominal is zero: all of it is excess
            return np.where(notched & (v_fe > 0), s, 1.0)

        return scale(vT, nom[:, 1], qs), scale(vX, nom[:, 2], q), scale(vB, nom[:, 0], q)


class _GradientSupport:
    """FKM support factors from the FE field's relative stress gradient at the notched nodes.

    Per state and load part (bending, torsion, axial) the part's von Mises stress v and its
    derivative along the inward normal give G = -(dv/ds)/v (for rotating bending at the shaft
    angle of the largest stress); the part's tensor is divided by n_σ(G, Rm) (n_τ for torsion),
    FKM Guideline 6th ed. section 4.3.1.3 (strength.support). ``record`` keeps, per node and part,
    G and n of the state where that part is largest.
    """

    PARTS = (("torsion", "shear"), ("axial", "normal"), ("bending", "normal"))

    def __init__(self, fe_field, idx, notched, material, rotating: bool):
        self.mask, self.rotating = notched, rotating
        self.ng = normal_gradient(fe_field, idx[notched])
        self.rows = np.searchsorted(self.ng.nodes, idx[notched])
        self.Rm, self.group = material.Sut, material.group
        n = idx.size
        self.record = {p: {"G": np.full(n, np.nan), "n": np.full(n, np.nan), "v": np.zeros(n)} for p, _ in self.PARTS}

    def _d(self, case, parts, rotate=0.0):
        return von_mises_coordinates(self.ng.of(case, rotate, parts, rows=self.rows))

    def scales(self, case, uT, uX, uB, uC):
        m = self.mask
        dB = self._d(case, ("Fy", "Fz"))
        dC = self._d(case, ("Fy", "Fz"), np.pi / 2) if self.rotating else np.zeros_like(dB)
        b, c = uB[m], uC[m]
        th = major_angle(b, c)  # the shaft angle of the largest bending
        cs, sn = np.cos(th)[:, None], np.sin(th)[:, None]
        pairs = {
            "torsion": (uT[m], self._d(case, ("T",))),
            "axial": (uX[m], self._d(case, ("Fx",))),
            "bending": (cs * b + sn * c, cs * dB + sn * dC),
        }
        out = []
        for part, load in self.PARTS:
            u, du = pairs[part]
            v2 = (u * u).sum(1)
            G = np.where(v2 > 0, -(u * du).sum(1) / np.where(v2 > 0, v2, 1.0), 0.0)
            nf = np.asarray(fkm_support_factor(G, self.Rm, self.group, load), float)
            rec, v = self.record[part], np.sqrt(v2)
            big = np.zeros(m.size, bool)
            big[m] = v > rec["v"][m]
            rec["G"][big], rec["n"][big], rec["v"][big] = G[big[m]], nf[big[m]], v[big[m]]
            sc = np.ones(m.size)
            sc[m] = 1.0 / nf
            out.append(sc)
        return tuple(out)
