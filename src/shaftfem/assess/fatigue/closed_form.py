"""The closed-form fatigue check per section: DE shaft equations with Kf, Kfs (Shigley 9th ed.
§7-4), the thin-wall estimate where the charts do not apply, first-cycle yield (eq. 7-15/7-16).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import shaftfem.assess.local_strain as ls
from shaftfem.assess.fatigue.curves import SectionStrength
from shaftfem.assess.fatigue.cycles import SectionCycle, candidate_cycles, cycle_states, notch_points, section_cycle
from shaftfem.model import FatigueSettings
from shaftfem.strength.criteria import (
    criterion_fos,
    equivalent_reversed,
)
from shaftfem.strength.notch import (
    NotchFactors,
    fatigue_factor,
    keyseat_notch,
    neuber_q,
    shoulder_notch,
)
from shaftfem.strength.section import de_max_stress, de_stresses, net_section, section_moduli


@dataclass
class SectionCheck:
    """One closed-form notch check. SI units (m, N·m, N, Pa)."""

    x: float
    side: int
    feature: str  # "keyseat <name>" | "shoulder" | "plain"
    where: str  # "centre" | "end" | "step" | "max moment" | "worst plain" ...
    od: float
    id: float
    Kt: float
    Kts: float
    q: float
    qs: float
    Kf: float
    Kfs: float
    cycle: SectionCycle
    sigma_a: float
    sigma_m: float
    sigma_max: float
    Se: float
    Sf: float  # fatigue strength at the design life (used in the criterion)
    kb: float
    fos: float
    fos_yield: float
    life: float  # cycles, inf = infinite
    r: float = 0.0
    cases: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()
    out_of_range: str = ""  # why the charts behind Kt, Kts do not apply ("" = they do)
    nominal: str = "full section"  # the section whose nominal stresses Kf, Kfs multiply
    full_section: tuple | None = None  # thin-wall estimate: (FOS, life) the charts give on the full section
    moduli: tuple | None = None  # thin-wall estimate: (σ per N·m bending, τ per N·m torque, area) used
    life_method: str = "stress-life"  # "local-strain" where the elastic notch stress yields the root
    local: tuple | None = None  # local strain: (s_hi, s_lo, σ_max, σ_min Pa, ε_a) of the governing loop
    Kp: float | None = None  # extended Neuber: FKM-nonlinear's plastic notch factor used
    fos_stress_life: float | None = (
        None  # the criterion's FOS on the S-N line (the Haigh diagram's), before local strain
    )

    @property
    def governed_by(self) -> str:
        return "plain section" if self.feature == "plain" else self.feature


class ClosedFormCheck:
    def __init__(self, model, statics, settings: FatigueSettings, strength: SectionStrength):
        self.model, self.statics, self.st, self.strength = model, statics, settings, strength
        self.Sut, self.Sy = model.material.Sut, model.material.Sy
        self.states = cycle_states(model, settings)
        self.cycles = candidate_cycles(self.states)

    def q_pair(self, r: float) -> tuple[float, float]:
        if self.st.notch == "full":
            return 1.0, 1.0
        return neuber_q(self.Sut, r, "bending"), neuber_q(self.Sut, r, "torsion")

    def check(self, x, side, feature, where, nf: NotchFactors | None, seg=None, keyseat=None) -> SectionCheck:
        """The worst of the candidate cycles at this section (smallest safety factor)."""
        seg = seg or self.model.shaft.segment_at(x, side)
        finish = "keyseat" if feature.startswith("keyseat") else "outer"
        if nf is None:
            Kt = Kts = q = qs = 1.0
            r, notes, why = 0.0, (), ""
        else:
            Kt, Kts, r, notes, why = nf.Kt, nf.Kts, nf.r, nf.notes, nf.out_of_range
            q, qs = self.q_pair(r)
        Kf, Kfs = float(fatigue_factor(Kt, q)), float(fatigue_factor(Kts, qs))
        moduli, nominal = self.thin_wall(keyseat, seg, why, Kf, Kfs)
        curve, marin, Sf = self.strength.at(seg.od, finish)
        crit = self.st.criterion
        at = {c: self.statics.cases[c].at(x, side) for c in self.states}
        best = chart = None
        for states in self.cycles:  # the safety factor of each candidate; the rest for the worst only
            cyc = section_cycle([at[c] for c in states], self.st.rotating)
            sa, sm = de_stresses(seg.od, seg.id, cyc.Ma, cyc.Mm, cyc.Ta, cyc.Tm, Kf, Kfs, cyc.Fa, cyc.Fm, moduli)
            fos = float(criterion_fos(sa, sm, Sf, self.Sut, self.Sy, crit))
            if best is None or fos < best[0]:
                best = (fos, states, cyc, sa, sm)
            if moduli is not None:  # the charts as they read, on the full section (for comparison)
                s0 = de_stresses(seg.od, seg.id, cyc.Ma, cyc.Mm, cyc.Ta, cyc.Tm, Kf, Kfs, cyc.Fa, cyc.Fm)
                f0 = float(criterion_fos(*s0, Sf, self.Sut, self.Sy, crit))
                if chart is None or f0 < chart[0]:
                    chart = (f0, float(curve.life(equivalent_reversed(*s0, self.Sut, self.Sy, crit))))
        fos, states, cyc, sa, sm = best
        smax = de_max_stress(seg.od, seg.id, cyc.Ma, cyc.Mm, cyc.Ta, cyc.Tm, Kf, Kfs, cyc.Fa, cyc.Fm, moduli)
        life = float(curve.life(equivalent_reversed(sa, sm, self.Sut, self.Sy, crit)))
        fy = self.Sy / smax if smax > 0 else math.inf
        method, local, kp_used, fos_sl = "stress-life", None, None, fos
        lcurve = self.strength.local_curve(seg.od, finish)
        if ls.applies(self.st.life, smax, life, lcurve)[0]:
            method = "local-strain"
            fos, states, local, life = self.local(at, Kf, Kfs, seg, moduli, lcurve, keyseat)
            kp_used = self.last_kp
            cyc = section_cycle([at[c] for c in states], self.st.rotating)
            sa, sm = de_stresses(seg.od, seg.id, cyc.Ma, cyc.Mm, cyc.Ta, cyc.Tm, Kf, Kfs, cyc.Fa, cyc.Fm, moduli)
        else:
            life = float(ls.sn_floor(life))
        if chart is not None:
            chart = (chart[0], float(ls.sn_floor(chart[1])))
        return SectionCheck(
            x=x,
            side=side,
            feature=feature,
            where=where,
            od=seg.od,
            id=seg.id,
            Kt=Kt,
            Kts=Kts,
            q=q,
            qs=qs,
            Kf=Kf,
            Kfs=Kfs,
            cycle=cyc,
            sigma_a=sa,
            sigma_m=sm,
            sigma_max=smax,
            Se=curve.endurance,
            Sf=Sf,
            kb=marin.kb,
            fos=fos,
            fos_yield=fy,
            life=life,
            r=r,
            cases=tuple(states),
            notes=tuple(notes) + marin.notes,
            out_of_range=why,
            nominal=nominal,
            full_section=chart,
            moduli=moduli,
            life_method=method,
            local=local,
            Kp=kp_used,
            fos_stress_life=fos_sl,
        )

    def points(self, loads, Kf, Kfs, seg, moduli) -> np.ndarray:
        """:func:`notch_points` of the cycle's states on this shaft."""
        return notch_points(loads, Kf, Kfs, seg, moduli, self.st.rotating)

    def plastic_notch_factor(self, at, seg, keyseat, Kf, Kfs, moduli) -> float:
        """FKM-nonlinear's K_p of the section (extended Neuber): per state its plastic limit-load factor
        times its elastic notch stress over Sy, the largest."""
        Sy, out = self.Sy, 1.0
        for q in at.values():
            P = self.points([q], Kf, Kfs, seg, moduli)
            s = float(np.linalg.norm(P, axis=1).max())
            lam = ls.plastic_limit_factor(q.M, q.T, seg.od, seg.id, Sy, keyseat)
            out = max(out, float(ls.plastic_notch_factor(lam, s, Sy)))
        return out

    def local(self, at, Kf, Kfs, seg, moduli, curve, keyseat=None):
        """Local strain at a section: each candidate cycle's longest chord of elastic notch stress, its
        loop and the load factor at the design life; the smallest governs.
        Returns (fos, states, (s_hi, s_lo, σ_max, σ_min, ε_a), life)."""
        st = self.st
        ends = []
        for states in self.cycles:
            P = self.points([at[c] for c in states], Kf, Kfs, seg, moduli)
            d = np.linalg.norm(P[:, None, :] - P[None, :, :], axis=-1)
            i, j = np.unravel_index(np.argmax(d), d.shape)
            ends.append(ls.chord_ends(P[i : i + 1], P[j : j + 1]))
        hi, lo = np.concatenate([e[0] for e in ends]), np.concatenate([e[1] for e in ends])
        kp = (
            self.plastic_notch_factor(at, seg, keyseat, Kf, Kfs, moduli) if st.notch_rule == "extended-neuber" else None
        )
        f = ls.cycle_fos(hi, lo, curve, st.damage_parameter, st.notch_rule, st.design_life, kp)
        k = int(np.argmin(f))
        states, hi, lo, f = self.cycles[k], hi[k : k + 1], lo[k : k + 1], float(f[k])
        loops = ls.cycle_loops(hi, lo, curve, st.damage_parameter, st.notch_rule, kp)
        local = tuple(float(v[0]) for v in (loops.s_hi, loops.s_lo, loops.sigma_max, loops.sigma_min, loops.eps_a))
        self.last_kp = kp
        return f, states, local, float(loops.life[0])

    def thin_wall(self, keyseat, seg, why: str, Kf: float = 1.0, Kfs: float = 1.0):
        """Where a keyseat's charts do not apply: the thin-wall estimate, without the double count.

        Peterson's K is referred to the full section (σ_peak = K·σ_full); the same peak referred to
        the net section (bending on its weakest modulus, Bredt's torsion of the ligament) is
        K·σ_full/σ_net, and never below the net section's own stress (K_net ≥ 1). So the estimate
        takes max(Kf·σ_full, σ_net) for bending and max(Kfs·τ_full, τ_net) for torsion. The chart's
        K already holds the loss of section its solid shaft's keyseat makes; K on the net section's
        stress would count the cut twice: on the CVT axle's 1 mm
        ligament τ_net = 3.2·τ_full, so Kfs·τ_net would be 2.6× the stress a torque passing the keyseat
        gives in the FE. Here torsion takes τ_net (3.2 τ_full > Kfs·τ_full = 2.6 τ_full), bending
        Kf·σ_full, and the FOS lies 11 % below the FE's torque-passing one (0.608 against 0.686,
        tests/test_ligament.py). Returns (moduli for de_stresses with Kf, Kfs folded in, label), or
        (None, "full section").
        """
        if not why or keyseat is None:
            return None, "full section"
        ns = net_section(seg.od, seg.id, keyseat.width, keyseat.depth)
        cb, ct, _ = section_moduli(seg.od, seg.id)
        return (
            (max(cb, 1.0 / (ns.Z_min * Kf)), max(ct, ns.torsion_stress(1.0) / Kfs), ns.area),
            "net section (thin-wall estimate: max(K·σ_full, σ_net))",
        )

    def keyseats(self) -> list[SectionCheck]:
        out = []
        for ks in self.model.shaft.keyseats:
            nf = keyseat_notch(ks, self.model.shaft)
            feat = f"keyseat {ks.name}"
            seg = self.model.shaft.segment_at(ks.x)
            ends = [self.check(ks.x0, +1, feat, "end", nf, seg, ks), self.check(ks.x1, -1, feat, "end", nf, seg, ks)]
            centre = min((self.check(ks.x, s, feat, "centre", nf, seg, ks) for s in (-1, +1)), key=lambda c: c.fos)
            out += [ends[0], centre, ends[1]]
        return out

    def shoulders(self) -> list[SectionCheck]:
        out = []
        for x, a, b in self.model.shaft.steps:
            small, side = (a, -1) if a.od < b.od else (b, +1)
            nf = shoulder_notch(b.fillet, max(a.od, b.od), small.od)
            out.append(self.check(x, side, "shoulder", "step", nf, small))
        return out

    def plain(self) -> list[SectionCheck]:
        shaft = self.model.shaft
        xs = [s.x0 for s in shaft.segments] + [shaft.length]
        xs += [v for k in shaft.keyseats for v in (k.x0, k.x, k.x1)]
        for c in self.states:
            xs += list(np.asarray(getattr(self.statics.cases[c], "x", []), dtype=float).ravel())
        xs = np.unique(np.round(np.clip(xs, 0.0, shaft.length), 9))
        stations = [(float(x), s) for x in xs for s in (-1, +1)]
        fos, M = self._scan(stations)
        i = int(np.argmin(fos))
        worst = self.check(*stations[i], "plain", "worst plain", None)
        picked = {stations[i]: worst}
        for j, c in enumerate(self.states):
            k = int(np.argmax(M[j]))
            if stations[k] not in picked:
                picked[stations[k]] = self.check(*stations[k], "plain", f"max moment ({c})", None)
        return list(picked.values())

    def _scan(self, stations) -> tuple[np.ndarray, np.ndarray]:
        """Plain-section FOS at every station, worst candidate cycle, vectorised (the same DE-Goodman
        arithmetic as :meth:`check` with Kf = 1); and |M| per state and station."""
        shaft = self.model.shaft
        secs = [[self.statics.cases[c].at(x, s) for x, s in stations] for c in self.states]
        My = np.array([[q.My for q in row] for row in secs])
        Mz = np.array([[q.Mz for q in row] for row in secs])
        T = np.array([[q.T for q in row] for row in secs])
        F = np.array([[getattr(q, "Fx", 0.0) for q in row] for row in secs])
        M = np.hypot(My, Mz)
        segs = [shaft.segment_at(x, s) for x, s in stations]
        od, idd = np.array([g.od for g in segs]), np.array([g.id for g in segs])
        den = np.pi * (od**4 - idd**4)
        cb, ct, A = 32 * od / den, 16 * od / den, np.pi / 4 * (od**2 - idd**2)
        Sf = np.array([self.strength.at(float(d))[2] for d in od])
        pos = {c: j for j, c in enumerate(self.states)}
        worst = np.full(len(stations), np.inf)
        for states in self.cycles:
            j = [pos[c] for c in states]
            if self.st.rotating:
                Ma, Mm = M[j].max(0), np.zeros(len(stations))
            elif len(j) == 1:
                Ma, Mm = np.zeros(len(stations)), M[j[0]]
            else:
                d = np.hypot(My[j[0]] - My[j[1]], Mz[j[0]] - Mz[j[1]]) / 2
                Ma = d
                Mm = np.maximum(np.hypot(My[j[0]] + My[j[1]], Mz[j[0]] + Mz[j[1]]) / 2, M[j].max(0) - d)
            Ta, Tm = (T[j].max(0) - T[j].min(0)) / 2, (T[j].max(0) + T[j].min(0)) / 2
            Fa, Fm = (F[j].max(0) - F[j].min(0)) / 2, (F[j].max(0) + F[j].min(0)) / 2
            sa = np.hypot(cb * Ma + np.abs(Fa) / A / 0.85, np.sqrt(3) * ct * np.abs(Ta))
            sm = np.hypot(cb * Mm + np.abs(Fm) / A, np.sqrt(3) * ct * np.abs(Tm))
            worst = np.minimum(worst, criterion_fos(sa, sm, Sf, self.Sut, self.Sy, self.st.criterion))
        return worst, M

    def run(self) -> list[SectionCheck]:
        return self.keyseats() + self.shoulders() + self.plain()
