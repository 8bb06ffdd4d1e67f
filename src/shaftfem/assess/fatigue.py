"""Fatigue stage: closed-form notch checks (DE shaft equations) and the FE surface check.

Method (details and sources in docs/FATIGUE.md; equation numbers are Shigley's Mechanical
Engineering Design, 9th ed.):

Load cycle. ``fatigue.cycle`` names the load states (cases) the loads cycle between.
``rotating: true``: the shaft turns under loads fixed in space, so bending is fully
reversed every revolution while torque and axial force follow the cycle of states.
``rotating: false`` (as the paper): loads are fixed to the shaft, every stress follows the
cycle of states (bending held if the states share their transverse loads).

Closed form, per section (every keyseat at its ends and centre, every shoulder, the plain
sections of largest moment and the worst plain section): Ma, Mm, Ta, Tm, Fa, Fm from the
cycle, σ'a and σ'm by the DE (von Mises) shaft equations with Kf, Kfs (eqs. 7-7 to 7-14 in
their stress form, hollow: 32M·Do/(π(Do⁴-Di⁴)), 16T·Do/(π(Do⁴-Di⁴)); axial amplitude
divided by kc = 0.85 as in section 6-14), safety factor by the chosen criterion against the
fatigue strength at the design life, first-cycle yield by eq. 7-15/7-16.

FE, per surface node: the stress history is built by superposition of the unit fields: for
each state c and shaft angle θ, σ(c, θ) = σ_T,Fx(c) + cos θ·σ_F(c, 0) + sin θ·σ_F(c, π/2),
which is exact for a linear model (the transverse part is linear in the force direction).
Alternating and mean equivalent stresses come from that history, not from a proportional
formula: σ'a = half the longest von Mises chord of the history (max over pairs of points of
vM(σ_p - σ_q)/2, found on a 36-angle grid and polished by Newton on the two angles), σ'm =
von Mises of the mean tensor (σ_p + σ_q)/2 of that chord. This reproduces the DE
equations exactly on a plain shaft (rotating bending + cycling torque), so FE and closed
form are comparable. The mean is taken unsigned, like the DE equations (which square it):
signed or hydrostatic-signed variants would give torsional means no effect or credit, and
compressive means get no credit here (conservative).

Notch support on the FE field. FE peaks already contain the local Kt. notch = "gradient" (the
default): at the notch's own surface each load part of each state is divided by FKM's n(G, Rm),
G the relative stress gradient of that part along the inward normal from the field itself
(_GradientSupport; FKM Guideline 6th ed. section 4.3.1.3). notch = "neuber": Only the notch's own surface takes a notch sensitivity: a keyseat's floor,
flanks and fillets (its FE groups), a shoulder's outer surface; the bore and the outer surface
beside a keyseat are smooth and count in full (labelled "keyseat <name>, bore" / ", beside it").
There, for each part of each state (bending, torque, axial) the node's FE equivalent stress v_FE
is compared with the nominal stress of that part v_nom: at a keyseat the net section's (bending
on the net section modulus, Bredt's torsion of the ligament: the wall that is left carries it),
at a shoulder the smaller diameter's, the largest value over the notch zone; where K = v_FE/v_nom
> 1 the part's tensor is scaled by (1 + q(K - 1))/K, i.e. only the excess over the net section's
stress is reduced by q (qs for torsion): Neuber's Kf applied to the FE's own peak, never to the
ligament's membrane stress. With notch = "full" the FE stresses are used as they are (q = 1).

Closed form where the charts do not apply (a ligament thinner than the keyseat depth, r/d below
the fit): the thin-wall estimate, the charts' peak referred to the net section and never below the
net section's own stress, max(Kf·σ_full, σ_net) (ClosedFormCheck.thin_wall), the charts on the full
section kept beside it; with FE the FE governs.

Load cycle: every section and every FE surface node takes its worst cycle among the states
``fatigue.cycle`` lists (default every case): each state alone and every pair (candidate_cycles).

fatigue.fos is the smaller of the closed-form and FE minima; ``method`` says which.
Without a fatigue block every case is checked as steady loads on a rotating shaft
(Goodman, 1e6 cycles) and the worst case is reported, with ``assumed`` saying so.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

import shaftfem.assess.local_strain as ls
from shaftfem.fe.field import von_mises_coordinates
from shaftfem.fe.geometry import FILLET, FILLET_END, KEYSEAT
from shaftfem.fe.gradient import normal_gradient
from shaftfem.fe.threads import run_all, workers
from shaftfem.model import FatigueSettings
from shaftfem.strength.criteria import (
    check_criterion,
    criterion_fos,
    equivalent_reversed,
    langer_fos,
)
from shaftfem.strength.notch import (
    NotchFactors,
    fatigue_factor,
    keyseat_notch,
    neuber_q,
    shoulder_notch,
)
from shaftfem.strength.section import NetSection, de_max_stress, de_stresses, net_section, section_moduli
from shaftfem.strength.sn import (
    MPA,
    Marin,
    ShigleyCurve,
    TableCurve,
    fatigue_strength_fraction,
    marin_factors,
    sn_spec,
)
from shaftfem.strength.strainlife import component_curve
from shaftfem.strength.support import fkm_support_factor

FIELD_FOS_CAP = 100.0      # node field: safety factors above this are written as this
LIFE_LOG10_INFINITE = 20.0  # node field: log10(life) written for "infinite" life
N_THETA = 36               # shaft angles sampled per state before the Newton polish
GRID_CHUNK = 48            # nodes per grid product: their (48, 36, 36) squared chords stay in the
#                            core's cache (0.5 MB); much larger chunks spill it (benchmarks/bench_fe.py)
PRUNE_PAIRS = True         # skip a pair of states at nodes it provably cannot govern (exact; tests compare)


# ---------------------------------------------------------------- load cycle at a section

def cycle_states(model, settings: FatigueSettings) -> tuple[str, ...]:
    """The states the worst-cycle search may use: ``fatigue.cycle`` as listed, or every case."""
    return tuple(settings.cycle) if settings.cycle else tuple(model.cases)


def candidate_cycles(states) -> list[tuple[str, ...]]:
    """Every cycle the search tries: each state alone (steady loads; a rotating shaft still reverses
    its bending every revolution) and every pair of states, the loads going from one to the other.

    >>> candidate_cycles(("a", "b", "c"))
    [('a',), ('b',), ('c',), ('a', 'b'), ('a', 'c'), ('b', 'c')]
    """
    states = list(dict.fromkeys(states))
    return [(s,) for s in states] + [(a, b) for i, a in enumerate(states) for b in states[i + 1:]]


@dataclass(frozen=True)
class SectionCycle:
    """Alternating and mean section loads over the cycle (N·m, N; magnitudes, Tm/Fm signed)."""

    Ma: float
    Mm: float
    Ta: float
    Tm: float
    Fa: float
    Fm: float


def section_cycle(loads, rotating: bool) -> SectionCycle:
    """Reduce the section loads of the cycle's states (objects with My, Mz, T, Fx).

    Rotating: Ma = max |M| (fully reversed each revolution), Mm = 0. Non-rotating: the pair
    of states farthest apart in (My, Mz) gives Ma = |Mi - Mj|/2 and Mm = |Mi + Mj|/2 (raised
    to max|M| - Ma if another state's moment is larger). Torque and axial force always
    follow the cycle: amplitude (max - min)/2, mean (max + min)/2.
    """
    M = np.array([[s.My, s.Mz] for s in loads], dtype=float)
    T = np.array([s.T for s in loads], dtype=float)
    F = np.array([getattr(s, "Fx", 0.0) for s in loads], dtype=float)
    mag = np.hypot(M[:, 0], M[:, 1])
    if rotating:
        Ma, Mm = float(mag.max()), 0.0
    else:
        d = np.linalg.norm(M[:, None, :] - M[None, :, :], axis=-1)
        i, j = np.unravel_index(np.argmax(d), d.shape)
        Ma = float(d[i, j]) / 2
        Mm = max(float(np.linalg.norm(M[i] + M[j])) / 2, float(mag.max()) - Ma)
    return SectionCycle(Ma=Ma, Mm=Mm, Ta=float(T.max() - T.min()) / 2, Tm=float(T.max() + T.min()) / 2,
                        Fa=float(F.max() - F.min()) / 2, Fm=float(F.max() + F.min()) / 2)


def notch_points(loads, Kf, Kfs, seg, moduli=None, rotating=True) -> np.ndarray:
    """The elastic notch stress (Kf·S, Kfs·S: Topper, Wetzel & Morrow 1969) of the section loads
    ``loads`` at the section's surface as von Mises coordinates (σ, √3·τ), Pa, shape (k, 2): on a
    rotating shaft the two ends of each state's bending, on a non-rotating one the fibre of the
    largest moment. ``moduli`` (1/Z, 1/Zt, A) override the section's (thin-wall estimate).

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> q = NS(My=100.0, Mz=0.0, T=0.0, Fx=0.0)
    >>> P = notch_points([q], 2.0, 1.0, NS(od=0.02, id=0.0))
    >>> round(float(P[0, 0]) / 1e6, 2)        # 2 · 32 M / (π d³)
    254.65
    """
    cb, ct, A = moduli or section_moduli(seg.od, seg.id)
    M = np.array([[q.My, q.Mz] for q in loads])
    u = M[np.argmax(np.hypot(M[:, 0], M[:, 1]))]
    u = u / np.linalg.norm(u) if np.linalg.norm(u) > 0 else np.array([1.0, 0.0])
    out = []
    for q in loads:
        sax, tau = Kf * getattr(q, "Fx", 0.0) / A, math.sqrt(3.0) * Kfs * ct * q.T
        if rotating:
            sb = Kf * cb * math.hypot(q.My, q.Mz)
            out += [(sax + sb, tau), (sax - sb, tau)]
        else:
            out.append((sax + Kf * cb * float(np.dot([q.My, q.Mz], u)), tau))
    return np.asarray(out, float)


# ---------------------------------------------------------------- strength per section

class SectionStrength:
    """S-N curve and Marin factors per outer diameter (kb depends on it), cached."""

    def __init__(self, model, settings: FatigueSettings):
        self.model, self.settings = model, settings
        self.spec = sn_spec(settings.sn, model.material, settings.sn_curve)
        self._cache: dict = {}
        self.estimated = model.material.cyclic is None   # the cyclic curve comes from the uniform material law

    def finish(self, where: str = "outer") -> str:
        """The finish of a kind of surface (outer, bore, keyseat)."""
        return self.model.finish.of(where)

    def at(self, od: float, where: str = "outer"):
        """(curve, Marin factors, Sf at the design life) of a section of outer diameter od, on that surface."""
        surface = self.finish(where)
        key = (round(od, 9), surface)
        if key not in self._cache:
            m, st = self.model.material, self.settings
            marin = marin_factors(m.Sut, surface, od, self.model.reliability, kd=st.kd,
                                  temperature=st.temperature, kf_misc=st.kf_misc, rotating=True)
            if self.spec.kind == "shigley":
                curve = ShigleyCurve(Sut=m.Sut, Se=marin.Se, f=fatigue_strength_fraction(m.Sut))
            else:
                curve = self.spec.table
            self._cache[key] = (curve, marin, float(curve.strength(st.design_life)))
        return self._cache[key]

    def local_curve(self, od: float, where: str = "outer"):
        """The cyclic curve of the local strain approach at a section of outer diameter od, on that
        surface: the material's, its elastic line through the S-N line's endurance at the knee (the
        Marin-corrected Se at 10⁶ cycles, or a table's last point; strength.strainlife.component_curve)."""
        key = ("local", round(od, 9), self.finish(where))
        if key not in self._cache:
            base, self.estimated = ls.material_curve(self.model.material)
            sn = self.at(od, where)[0]
            self._cache[key] = component_curve(base, sn.endurance, sn.knee_cycles)
        return self._cache[key]


# ---------------------------------------------------------------- closed form

@dataclass
class SectionCheck:
    """One closed-form notch check. SI units (m, N·m, N, Pa)."""

    x: float
    side: int
    feature: str          # "keyseat <name>" | "shoulder" | "plain"
    where: str            # "centre" | "end" | "step" | "max moment" | "worst plain" ...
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
    Sf: float             # fatigue strength at the design life (used in the criterion)
    kb: float
    fos: float
    fos_yield: float
    life: float           # cycles, inf = infinite
    r: float = 0.0
    cases: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()
    out_of_range: str = ""   # why the charts behind Kt, Kts do not apply ("" = they do)
    nominal: str = "full section"  # the section whose nominal stresses Kf, Kfs multiply
    full_section: tuple | None = None  # thin-wall estimate: (FOS, life) the charts give on the full section
    moduli: tuple | None = None        # thin-wall estimate: (σ per N·m bending, τ per N·m torque, area) used
    life_method: str = "stress-life"   # "local-strain" where the elastic notch stress yields the root
    local: tuple | None = None         # local strain: (s_hi, s_lo, σ_max, σ_min Pa, ε_a) of the governing loop
    Kp: float | None = None            # extended Neuber: FKM-nonlinear's plastic notch factor used
    fos_stress_life: float | None = None  # the criterion's FOS on the S-N line (the Haigh diagram's), before local strain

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
        for states in self.cycles:       # the safety factor of each candidate; the rest for the worst only
            cyc = section_cycle([at[c] for c in states], self.st.rotating)
            sa, sm = de_stresses(seg.od, seg.id, cyc.Ma, cyc.Mm, cyc.Ta, cyc.Tm, Kf, Kfs, cyc.Fa, cyc.Fm, moduli)
            fos = float(criterion_fos(sa, sm, Sf, self.Sut, self.Sy, crit))
            if best is None or fos < best[0]:
                best = (fos, states, cyc, sa, sm)
            if moduli is not None:       # the charts as they read, on the full section (for comparison)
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
        return SectionCheck(x=x, side=side, feature=feature, where=where, od=seg.od, id=seg.id,
                            Kt=Kt, Kts=Kts, q=q, qs=qs, Kf=Kf, Kfs=Kfs, cycle=cyc, sigma_a=sa,
                            sigma_m=sm, sigma_max=smax, Se=curve.endurance, Sf=Sf, kb=marin.kb,
                            fos=fos, fos_yield=fy, life=life, r=r, cases=tuple(states),
                            notes=tuple(notes) + marin.notes, out_of_range=why, nominal=nominal,
                            full_section=chart, moduli=moduli, life_method=method, local=local, Kp=kp_used,
                            fos_stress_life=fos_sl)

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
            ends.append(ls.chord_ends(P[i:i + 1], P[j:j + 1]))
        hi, lo = np.concatenate([e[0] for e in ends]), np.concatenate([e[1] for e in ends])
        kp = self.plastic_notch_factor(at, seg, keyseat, Kf, Kfs, moduli) if st.notch_rule == "extended-neuber" else None
        f = ls.cycle_fos(hi, lo, curve, st.damage_parameter, st.notch_rule, st.design_life, kp)
        k = int(np.argmin(f))
        states, hi, lo, f = self.cycles[k], hi[k:k + 1], lo[k:k + 1], float(f[k])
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
        return ((max(cb, 1.0 / (ns.Z_min * Kf)), max(ct, ns.torsion_stress(1.0) / Kfs), ns.area),
                "net section (thin-wall estimate: max(K·σ_full, σ_net))")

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


# ---------------------------------------------------------------- FE surface check

def major_angle(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Shaft angle θ* of the largest |b·cosθ + c·sinθ| (rows of (n, 6)): the ellipse's major axis.

    >>> float(major_angle(np.array([[1.0, 0, 0, 0, 0, 0]]), np.array([[0, 2.0, 0, 0, 0, 0]]))[0]) == np.pi / 2
    True
    """
    return 0.5 * np.arctan2(2 * (b * c).sum(-1), (b * b).sum(-1) - (c * c).sum(-1))


def sections_at(shaft, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(od, id) (m) of the segment at each x (m), the right one at a step (Shaft.segment_at's
    rule, vectorised over the surface nodes)."""
    segs = shaft.segments
    k = np.clip(np.searchsorted([sg.x1 for sg in segs], x, side="right"), 0, len(segs) - 1)
    return np.array([sg.od for sg in segs])[k], np.array([sg.id for sg in segs])[k]


def _ellipse_semi_major(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Largest semi-axis of the ellipse b·cosθ + c·sinθ (rows of (n, 6))."""
    bb, cc, bc = (b * b).sum(-1), (c * c).sum(-1), (b * c).sum(-1)
    return np.sqrt(np.maximum(0.5 * (bb + cc) + np.sqrt(0.25 * (bb - cc) ** 2 + bc**2), 0.0))


def _chord_static(P: np.ndarray):
    """Longest chord among k points per node: P (n, k, 6) -> (p, q) endpoints (n, 6) each."""
    d2 = ((P[:, :, None, :] - P[:, None, :, :]) ** 2).sum(-1)
    n, k = P.shape[:2]
    flat = d2.reshape(n, -1).argmax(1)
    i, j = flat // k, flat % k
    idx = np.arange(n)
    return P[idx, i], P[idx, j]


def _ellipse_point(a, b, c, t):
    return a + b * np.cos(t)[:, None] + c * np.sin(t)[:, None]


def _polish_chord(a1, b1, c1, a2, b2, c2, t1, t2, dmax, iters=8):
    """Newton ascent of |P1(t1) - P2(t2)|² over the two angles, one step at most dmax,
    a step kept only if it lengthens the chord. Rows are nodes. A row whose step is refused
    would be offered the same step again: it leaves the iteration (the same answer, bit for
    bit; most rows converge in three or four steps)."""
    p, q = _ellipse_point(a1, b1, c1, t1), _ellipse_point(a2, b2, c2, t2)
    f = ((p - q) ** 2).sum(-1)
    t1, t2 = np.array(t1, dtype=float), np.array(t2, dtype=float)
    live = np.arange(len(f))
    for _ in range(iters):
        if not live.size:
            break
        A1, B1, C1, A2, B2, C2 = (v[live] for v in (a1, b1, c1, a2, b2, c2))
        u1, u2, P, Q = t1[live], t2[live], p[live], q[live]
        d1 = -B1 * np.sin(u1)[:, None] + C1 * np.cos(u1)[:, None]
        d2 = -B2 * np.sin(u2)[:, None] + C2 * np.cos(u2)[:, None]
        D = P - Q
        g1, g2 = 2 * (D * d1).sum(-1), -2 * (D * d2).sum(-1)
        h11 = 2 * ((d1 * d1).sum(-1) - (D * (P - A1)).sum(-1))
        h22 = 2 * ((d2 * d2).sum(-1) + (D * (Q - A2)).sum(-1))
        h12 = -2 * (d1 * d2).sum(-1)
        det = h11 * h22 - h12**2
        ok = (h11 < 0) & (det > 0)            # negative definite: a maximum nearby
        safe = np.where(ok, det, 1.0)
        s1 = np.clip(np.where(ok, -(h22 * g1 - h12 * g2) / safe, 0.0), -dmax, dmax)
        s2 = np.clip(np.where(ok, -(-h12 * g1 + h11 * g2) / safe, 0.0), -dmax, dmax)
        p_n, q_n = _ellipse_point(A1, B1, C1, u1 + s1), _ellipse_point(A2, B2, C2, u2 + s2)
        f_n = ((p_n - q_n) ** 2).sum(-1)
        acc = f_n > f[live]
        rows = live[acc]
        t1[rows], t2[rows] = u1[acc] + s1[acc], u2[acc] + s2[acc]
        p[rows], q[rows], f[rows] = p_n[acc], q_n[acc], f_n[acc]
        live = rows
    return p, q, f


def _chord_rotating(a, b, c, n_theta=N_THETA, chunk=GRID_CHUNK):
    """Longest chord of the union over states of the ellipses a + b·cosθ + c·sinθ.

    a, b, c: (n, k, 6). Within one state the longest chord is the major axis (closed form);
    between two states a grid search over (θ1, θ2) is polished by Newton. Returns the chord's
    endpoints p, q (n, 6) and the largest point norm of the history (n,; grid + endpoints).
    """
    n, k, _ = a.shape
    bb, cc, bc = (b * b).sum(-1), (c * c).sum(-1), (b * c).sum(-1)
    t_major = 0.5 * np.arctan2(2 * bc, bb - cc)                            # (n, k)
    E = b * np.cos(t_major)[..., None] + c * np.sin(t_major)[..., None]
    f_same = 4 * (E * E).sum(-1)
    best = f_same.argmax(1)
    rows = np.arange(n)
    p, q = a[rows, best] + E[rows, best], a[rows, best] - E[rows, best]
    f = f_same[rows, best]

    th = 2 * np.pi * np.arange(n_theta) / n_theta
    ct, st = np.cos(th), np.sin(th)
    aa, ab, ac = (a * a).sum(-1), (a * b).sum(-1), (a * c).sum(-1)
    # |P(θ)|² = α·U(θ) in the degree-2 trigonometric basis U = (1, cos, sin, cos 2θ, sin 2θ)
    alpha = np.stack([aa + 0.5 * (bb + cc), 2 * ab, 2 * ac, 0.5 * (bb - cc), bc], -1)   # (n, k, 5)
    U = np.column_stack([np.ones(n_theta), ct, st, np.cos(2 * th), np.sin(2 * th)])     # (N, 5)
    vmax = np.sqrt(np.maximum((alpha @ U.T).max(axis=(1, 2)), 0.0))                   # grid |P| max
    for c1 in range(k):
        B1 = np.stack([a[:, c1], b[:, c1], c[:, c1]], 1)                    # (n, 3, 6)
        for c2 in range(c1 + 1, k):
            B2 = np.stack([a[:, c2], b[:, c2], c[:, c2]], 1)
            # |P1(θi) - P2(θj)|² = U(θi)·Q·U(θj): |P1|² in the column of U(θj)'s constant,
            # |P2|² in the row of U(θi)'s, the cross term -2 P1·P2 in the first 3x3 block
            Q = np.zeros((n, 5, 5))
            Q[:, :3, :3] = -2.0 * np.einsum("npk,nqk->npq", B1, B2)
            Q[:, :, 0] += alpha[:, c1]
            Q[:, 0, :] += alpha[:, c2]
            i = np.empty(n, int)
            j = np.empty(n, int)
            parts = np.array_split(np.arange(n), workers())

            def grid(r, Q=Q, i=i, j=j):
                for s0 in range(r[0], r[-1] + 1, chunk) if r.size else ():
                    sl = slice(s0, min(r[-1] + 1, s0 + chunk))
                    flat = ((U @ Q[sl]) @ U.T).reshape(sl.stop - sl.start, -1).argmax(1)
                    i[sl], j[sl] = flat // n_theta, flat % n_theta

            # parts fill disjoint rows; numpy releases the GIL in the products: every core
            run_all(grid, parts)

            def polish(r, c1=c1, c2=c2, i=i, j=j):
                return _polish_chord(a[r, c1], b[r, c1], c[r, c1], a[r, c2], b[r, c2], c[r, c2],
                                     th[i[r]], th[j[r]], np.pi / n_theta)

            done = run_all(polish, parts)
            pc, qc, fc = (np.concatenate([d[m] for d in done]) for m in range(3))
            longer = fc > f
            p, q, f = np.where(longer[:, None], pc, p), np.where(longer[:, None], qc, q), np.where(longer, fc, f)
    vmax = np.maximum(vmax, np.maximum(np.linalg.norm(p, axis=1), np.linalg.norm(q, axis=1)))
    return p, q, vmax


@dataclass
class _Zone:
    label: str       # governed_by text
    x0: float
    x1: float
    q: float
    qs: float
    od: float        # nominal section
    id: float
    points: tuple = ()   # feature sections inside the zone (keyseat ends and centre, step)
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
    Kp: np.ndarray | None = None   # extended Neuber: FKM-nonlinear's plastic notch factor per node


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
    zone: list            # zone label per node ("plain section", "keyseat a", "shoulder")
    coords: np.ndarray    # (n, 3) m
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
        self._parts = {}    # state name -> (case, statics, its parts): the duty stage asks again

    def zones(self) -> list[_Zone]:
        shaft, Sut = self.model.shaft, self.model.material.Sut
        full = self.st.notch == "full"
        out = []
        for ks in shaft.keyseats:
            nf = keyseat_notch(ks, shaft)
            seg = shaft.segment_at(ks.x)
            m = ks.zone_margin
            q, qs = (1.0, 1.0) if full else (neuber_q(Sut, nf.r, "bending"), neuber_q(Sut, nf.r, "torsion"))
            out.append(_Zone(f"keyseat {ks.name}", ks.x0 - m, ks.x1 + m, q, qs, seg.od, seg.id,
                             (ks.x0, ks.x, ks.x1), (KEYSEAT + ks.name, FILLET + ks.name, FILLET_END + ks.name),
                             net_section(seg.od, seg.id, ks.width, ks.depth), ks.angle))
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
        self.gradient = _GradientSupport(fld, idx, notched, self.model.material, st.rotating) \
            if st.notch == "gradient" and notched.any() else None
        od = sections_at(shaft, X[:, 0])[0]
        self.Sf = np.empty(idx.size)
        self.curves = {}          # (od, surface kind) -> (S-N curve, node mask)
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
        uC = (von_mises_coordinates(fld.stress(case, np.pi / 2, parts=("Fy", "Fz"), nodes=idx)) if st.rotating
              else np.zeros_like(uB))
        if self.gradient is not None:
            eT, eX, eB = self.gradient.scales(case, uT, uX, uB, uC)
            uT, uX, uB, uC = uT * eT[:, None], uX * eX[:, None], uB * eB[:, None], uC * eB[:, None]
        elif self.notched.any():
            eT, eX, eB = self._neuber_scales(cname, self.zone_of, self.zone_list, self.notched, self.q, self.qs,
                                             uT, uX, uB, uC)
            uT, uX, uB, uC = uT * eT[:, None], uX * eX[:, None], uB * eB[:, None], uC * eB[:, None]
        return uT + uX, uB, uC

    def chords(self, parts: dict, cyc: tuple, sub: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The longest von Mises chord of a cycle's history at the nodes ``sub``: its endpoints p, q
        (n, 6) and the largest von Mises stress of the history (n,)."""
        a = np.stack([parts[s][0][sub] for s in cyc], 1)
        b = np.stack([parts[s][1][sub] for s in cyc], 1)
        c = np.stack([parts[s][2][sub] for s in cyc], 1)
        if self.st.rotating:
            return _chord_rotating(a, b, c)
        P = a + b
        p, q = _chord_static(P)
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
        R = {s: np.linalg.norm(parts[s][0], axis=1) + _ellipse_semi_major(parts[s][1], parts[s][2]) for s in states}
        best = None
        for k, cyc in enumerate(cycles):
            if best is None or len(cyc) == 1 or not PRUNE_PAIRS:   # states alone everywhere: cheap, the yield bound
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
            worse = fos < best["fos"][sub]   # (the single states come first in candidate_cycles)
            w = sub[worse]
            for key, val in (("sa", sa), ("sm", sm), ("fos", fos), ("life", life)):   # life: the governing cycle's
                best[key][w] = val[worse]
            best["k"][w] = k
            best["vmax"][sub] = np.maximum(best["vmax"][sub], vmax)
        with np.errstate(divide="ignore"):
            fy = Sy / best["vmax"]
        fos_sl = best["fos"].copy()
        local = self._local_strain(parts, cycles, best, R)
        sa, sm, vmax, fos, life = best["sa"], best["sm"], best["vmax"], best["fos"], best["life"]
        cycle_of = [cycles[k] for k in best["k"]]
        return FEFatigue(nodes=idx, sigma_a=sa, sigma_m=sm, sigma_max=vmax, fos=np.asarray(fos, float),
                         fos_yield=fy, life=life, Sf=Sf, zone=labels, coords=X, cycle=cycle_of,
                         surface=list(where), support=None if gradient is None else gradient.record,
                         local=local, fos_stress_life=fos_sl)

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
        out = NodeLocalStrain(mask=mask, s_hi=np.full(n, np.nan), s_lo=np.full(n, np.nan),
                              sigma_max=np.full(n, np.nan), sigma_min=np.full(n, np.nan),
                              eps_a=np.full(n, np.nan))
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
        for curve, m in groups:         # every (node, cycle) of a curve in one search
            r = np.flatnonzero(m & mask)
            if r.size == 0:
                continue
            k_r = None if st.notch_rule != "extended-neuber" else kp[r]
            f = ls.cycle_fos(hi[r].ravel(), lo[r].ravel(), curve, st.damage_parameter, st.notch_rule,
                             st.design_life, None if k_r is None else np.repeat(k_r, len(cycles))
                             ).reshape(r.size, len(cycles))
            k = np.argmin(f, axis=1)     # ties: the first candidate, like the stress-life search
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

        def gap(z):        # angle from a keyseat zone's keyseat (0 for a shoulder: it goes all round)
            return np.zeros_like(theta) if z.angle is None else np.abs(np.angle(np.exp(1j * (theta - z.angle))))

        for zi in sorted(range(len(zones)), key=lambda j: zones[j].q):
            z = zones[zi]
            near = (x >= z.x0) & (x <= z.x1)
            for o in zones:    # keyseats side by side at one x: a node belongs to the nearer one
                if o is not z and o.angle is not None and z.angle is not None and o.x0 < z.x1 and z.x0 < o.x1:
                    near &= ~((x >= o.x0) & (x <= o.x1) & (gap(o) < gap(z)))
            if z.surfaces:
                own = np.isin(idx, np.concatenate([np.asarray(regions.get(g, []), int) for g in z.surfaces]))
            else:
                own = r > (z.od + z.id) / 4          # a shoulder: its outer surface, not the bore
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
        xs = [z.x0, z.x1, *z.points] + [v for v in np.asarray(getattr(cs, "x", []), float).ravel()
                                        if z.x0 < v < z.x1]
        secs = [cs.at(float(v), side) for v in xs for side in (-1, +1)]
        M = max(math.hypot(s.My, s.Mz) for s in secs)
        T = max(abs(s.T) for s in secs)
        F = max(abs(getattr(s, "Fx", 0.0)) for s in secs)
        if z.net is not None:   # a keyseat: the wall that is left carries the nominal stress
            return M / z.net.Z_min, math.sqrt(3.0) * z.net.torsion_stress(T), F / z.net.area
        cb, ct, A = section_moduli(z.od, z.id)
        return cb * M, math.sqrt(3.0) * ct * T, F / A

    def _neuber_scales(self, cname, zone_of, zones, notched, q, qs, uT, uX, uB, uC):
        """Per-node scale (1 + q(K-1))/K of the torque, axial and bending parts (1 where K <= 1)."""
        nom = np.zeros((zone_of.size, 3))
        for zi, z in enumerate(zones):
            nom[zone_of == zi] = self._zone_nominal(z, cname)
        vT, vX = np.linalg.norm(uT, axis=1), np.linalg.norm(uX, axis=1)
        vB = _ellipse_semi_major(uB, uC) if self.st.rotating else np.linalg.norm(uB, axis=1)

        def scale(v_fe, v_nom, qq):
            with np.errstate(divide="ignore", invalid="ignore"):
                K = v_fe / v_nom
                s = np.where(K > 1.0, (1.0 + qq * (K - 1.0)) / K, 1.0)
            s = np.where(v_nom > 0, s, qq)      # FE stress where the nominal is zero: all of it is excess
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
        self.record = {p: {"G": np.full(n, np.nan), "n": np.full(n, np.nan), "v": np.zeros(n)}
                       for p, _ in self.PARTS}

    def _d(self, case, parts, rotate=0.0):
        return von_mises_coordinates(self.ng.of(case, rotate, parts, rows=self.rows))

    def scales(self, case, uT, uX, uB, uC):
        m = self.mask
        dB = self._d(case, ("Fy", "Fz"))
        dC = self._d(case, ("Fy", "Fz"), np.pi / 2) if self.rotating else np.zeros_like(dB)
        b, c = uB[m], uC[m]
        th = major_angle(b, c)                     # the shaft angle of the largest bending
        cs, sn = np.cos(th)[:, None], np.sin(th)[:, None]
        pairs = {"torsion": (uT[m], self._d(case, ("T",))), "axial": (uX[m], self._d(case, ("Fx",))),
                 "bending": (cs * b + sn * c, cs * dB + sn * dC)}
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


# ---------------------------------------------------------------- result

@dataclass
class FatigueResult:
    """The fatigue stage's output, SI (:func:`shaftfem.output.results.fatigue_json` is its results block).

    fos: min of the closed-form and FE safety factors; life_cycles: min life (inf = the
    equivalent amplitude is below the curve's endurance value everywhere). node_fields:
    name -> (n_nodes,) array for stress.vtu (NaN off the outer surface; fos capped at
    FIELD_FOS_CAP; log10 life LIFE_LOG10_INFINITE where infinite), or None without FE.
    """

    settings: FatigueSettings
    sections: list
    fe: FEFatigue | None
    fos: float
    fos_yield: float
    life_cycles: float
    at_x: float
    at_xyz: tuple | None
    governed_by: str
    method: str
    Se: float
    Sf: float
    marin: Marin         # at the governing diameter
    curve: ShigleyCurve | TableCurve  # at the governing diameter
    marin_applies: bool  # the Marin factors correct the curve (Shigley) or not (an S-N table)
    cycle: tuple = ()    # the governing cycle: one state (steady) or the pair of states it goes between
    states: tuple = ()   # the states the worst-cycle search used
    method_note: str = ""  # why that method governs (charts out of range)
    finish: str = ""       # the surface finish at the governing location (Marin ka)
    node_fields: dict | None = None
    notes: list = field(default_factory=list)
    assumed: str | None = None
    fe_check: FESurfaceCheck | None = field(default=None, repr=False, compare=False)  # set up (duty reuses it)
    local_strain: ls.LocalStrainSummary | None = None  # the local strain approach where it gives the shortest life
    life_method: str = "stress-life"    # how life_cycles was found: stress-life | local-strain

def _node_fields(fe: FEFatigue, n_nodes: int) -> dict:
    def full(vals):
        arr = np.full(n_nodes, np.nan)
        arr[fe.nodes] = vals
        return arr

    with np.errstate(divide="ignore"):
        life10 = np.where(np.isinf(fe.life), LIFE_LOG10_INFINITE, np.log10(np.maximum(fe.life, 1.0)))
    out = {"fatigue_fos": full(np.minimum(fe.fos, FIELD_FOS_CAP)),
           "fatigue_life_log10": full(life10),
           "fatigue_sigma_a_MPa": full(fe.sigma_a / MPA),
           "fatigue_sigma_m_MPa": full(fe.sigma_m / MPA)}
    if fe.local is not None and fe.local.mask.any():   # where local strain gave the life: its loop
        out["fatigue_life_local_strain"] = full(fe.local.mask.astype(float))
        out["local_sigma_max_MPa"] = full(fe.local.sigma_max / MPA)
        out["local_eps_a"] = full(fe.local.eps_a)
    for part, rec in (fe.support or {}).items():     # FKM support per load part (NaN off the notches)
        out[f"notch_support_{part}"] = full(rec["n"])
        out[f"stress_gradient_{part}_per_mm"] = full(rec["G"] * 1e-3)
    return out


def _validate(model, st: FatigueSettings) -> None:
    check_criterion(st.criterion)
    missing = [c for c in (st.cycle or ()) if c not in model.cases]
    if missing:
        raise ValueError(f"fatigue.cycle: unknown case(s) {', '.join(missing)}; cases: {', '.join(model.cases)}")
    if st.notch not in ("gradient", "neuber", "full"):
        raise ValueError(f"fatigue.notch {st.notch!r}: gradient | neuber | full")


def _evaluate(model, statics, fe_field, st: FatigueSettings) -> FatigueResult:
    _validate(model, st)
    strength = SectionStrength(model, st)
    sections = ClosedFormCheck(model, statics, st, strength).run()
    valid = [s for s in sections if not s.out_of_range]
    outside = [s for s in sections if s.out_of_range]
    fe, fields = None, None
    notes = sorted({n for s in sections for n in s.notes})
    chk = None
    if fe_field is not None:
        chk = FESurfaceCheck(model, statics, st, strength, fe_field)
        fe = chk.run()
        fields = _node_fields(fe, len(fe_field.nodes))
    # the closed form governs only where its charts apply; with FE, the FE governs the rest
    pool = (valid if (fe is not None and outside) else sections) or sections
    gov = min(pool, key=lambda s: s.fos)
    fos, method, at_x, at_xyz, governed, cycle = gov.fos, "closed-form", gov.x, None, gov.governed_by, gov.cases
    where_g = "keyseat" if gov.feature.startswith("keyseat") else "outer"
    curve_g, marin_g, Sf_g = strength.at(gov.od, where_g)
    life = min(s.life for s in pool)
    fos_y = min(s.fos_yield for s in sections)
    why = ("the closed-form checks of " + ", ".join(sorted({s.feature for s in outside}))
           + " lie outside their charts (" + "; ".join(sorted({s.out_of_range for s in outside})) + "): ") if outside else ""
    if fe is not None:
        life = min(life, float(np.min(fe.life)))
        fos_y = min(fos_y, float(np.min(fe.fos_yield)))
        if fe.min_fos < fos or not valid:
            i = fe.imin
            fos, method, governed, cycle = fe.min_fos, "fe", fe.zone[i], fe.cycle[i]
            at_xyz = tuple(fe.coords[i])
            at_x = float(fe.coords[i][0])
            where_g = fe.surface[i]
            curve_g, marin_g, Sf_g = strength.at(model.shaft.segment_at(at_x).od, where_g)
        why += "the FE check governs there" if outside else ""
    elif outside:
        thin = any(s.nominal != "full section" for s in outside)
        why += ("a thin-wall estimate governs there (the charts' peak referred to the net section, never below "
                "its own stress: max(Kf·σ_full, σ_net)); the 3D FE check is needed to confirm" if thin else
                "extrapolated charts govern; the 3D FE check is needed to confirm")
        method = f"closed-form ({'thin-wall estimate' if thin else 'charts extrapolated'}: confirm with FE)"
    local = _local_summary(model, st, strength, pool, fe)
    if local is not None and local.estimated:
        g = model.material.group
        notes.append("local strain: cyclic constants estimated from Sut by the uniform material law (Bäumel & Seeger "
                     "1990); give material.cyclic for the material's own" if g == "steel" else
                     f"local strain: the uniform material law is for unalloyed and low-alloy steels and does not apply "
                     f"to {g}; its estimate is used here: give material.cyclic")
    if st.rotating:
        notes.append("kb from the outer diameter by the rotating-bar formula (eq. 6-20)")
    else:
        notes.append("kb by the rotating-bar formula although the shaft is treated as non-rotating "
                     "(conservative: Shigley's equivalent diameter 0.370 d would give a larger kb)")
    return FatigueResult(settings=st, sections=sections, fe=fe, fos=float(fos), fos_yield=float(fos_y),
                         life_cycles=float(life), at_x=float(at_x), at_xyz=at_xyz, governed_by=governed,
                         method=method, Se=curve_g.endurance, Sf=Sf_g, marin=marin_g, curve=curve_g,
                         marin_applies=strength.spec.marin_applies, cycle=tuple(cycle),
                         states=cycle_states(model, st), node_fields=fields, notes=notes, method_note=why,
                         finish=strength.finish(where_g), fe_check=chk, local_strain=local,
                         life_method=local.life_method_of_life if local else "stress-life")


def _local_summary(model, st: FatigueSettings, strength: SectionStrength, pool, fe) -> ls.LocalStrainSummary | None:
    """The local strain approach at the location of the shortest local-strain life (closed-form
    sections of the governing pool and FE nodes), or None where no location needed it."""
    cands = []          # (life, fos, label, x, xyz, cycle, (s_hi, s_lo, σ_max, σ_min, ε_a), od, where)
    for s in pool:
        if s.life_method == "local-strain":
            w = "keyseat" if s.feature.startswith("keyseat") else "outer"
            cands.append((s.life, s.fos, s.governed_by, s.x, None, s.cases, s.local, s.od, w, "closed-form", s.Kp))
    if fe is not None and fe.local is not None and fe.local.mask.any():
        rows = np.flatnonzero(fe.local.mask)
        i = int(rows[np.argmin(fe.life[rows])])
        L = fe.local
        x = float(fe.coords[i][0])
        cands.append((float(fe.life[i]), float(fe.fos[i]), fe.zone[i], x, tuple(fe.coords[i]), fe.cycle[i],
                      (L.s_hi[i], L.s_lo[i], L.sigma_max[i], L.sigma_min[i], L.eps_a[i]),
                      model.shaft.segment_at(x).od, fe.surface[i], "fe",
                      None if L.Kp is None or not np.isfinite(L.Kp[i]) else float(L.Kp[i])))
    if not cands:
        return None
    life, fos, label, x, xyz, cycle, loop, od, where, method, kp = min(cands, key=lambda c: c[0])
    all_lives = [s.life for s in pool] + ([float(np.min(fe.life))] if fe is not None else [])
    curve = strength.local_curve(od, where)
    return ls.LocalStrainSummary(
        notch_rule=st.notch_rule, damage_parameter=st.damage_parameter, s_hi=float(loop[0]), s_lo=float(loop[1]),
        sigma_max=float(loop[2]), sigma_min=float(loop[3]), eps_a=float(loop[4]), life=float(life),
        fos=float(fos), at_x=float(x), at_xyz=xyz, governed_by=label, cycle=tuple(cycle), method=method,
        curve=curve, estimated=strength.estimated, surface=strength.finish(where),
        life_method_of_life="local-strain" if life <= min(all_lives) else "stress-life", Kp=kp)


def evaluate(model, statics, fe_field=None) -> FatigueResult:
    """Fatigue check of ``model`` (model.Model) with its beam statics and optional FE field.

    statics.cases[name].at(x, side) -> section loads (My, Mz, T, Fx); fe_field: FEField.
    Every section and every FE surface node takes its worst cycle among :func:`candidate_cycles`
    of the states ``fatigue.cycle`` lists (default: every case). Without a fatigue block: a
    rotating shaft, Goodman, 1e6 cycles, every case (``assumed`` says so).
    """
    if model.fatigue is not None:
        return _evaluate(model, statics, fe_field, model.fatigue)
    res = _evaluate(model, statics, fe_field, FatigueSettings())
    res.assumed = ("no fatigue block: a rotating shaft (bending fully reversed each revolution), Goodman, "
                   "1e6 cycles, the worst cycle over every case alone and every pair of cases")
    return res


# ---------------------------------------------------------------- keys

@dataclass(frozen=True)
class KeyFatigue:
    """Key shear fatigue check (Pa): torsional endurance Sse, Ssu = 0.67 Sut, Ssy = 0.577 Sy."""

    fos: float
    fos_yield: float
    Sse: float
    Ssf: float
    Ssu: float
    Ssy: float
    criterion: str
    marin: Marin


def key_fatigue(tau_a, tau_m, material, criterion: str = "goodman", *, surface: str = "cold-drawn",
                reliability: float = 0.5, kd: float = 1.0, temperature: float | None = None,
                kf_misc: float = 1.0, kb: float = 1.0, design_life: float = 1.0e6) -> KeyFatigue:
    """Fatigue check of a key whose shear stress alternates (τa, τm in Pa).

    Torsional endurance Sse = ka·kb·kc·kd·ke·kf·S'e with kc = 0.59 (eq. 6-26, torsion alone);
    Ssu = 0.67·Sut (section 6-13), Ssy = 0.577·Sy; criteria as :func:`criterion_fos` in
    shear terms. kb defaults to 1: a key is not a rotating round bar, and for keys below
    7.6 mm equivalent diameter eq. 6-20 would give kb > 1 (kb = 1 is conservative).
    Below 1e6 cycles the strength follows Shigley's line with Ssu in place of Sut (approximate).
    """
    marin = marin_factors(material.Sut, surface, 0.0, reliability, kd=kd, temperature=temperature,
                          kf_misc=kf_misc, load="torsion", kb=kb)
    Ssu, Ssy, Sse = 0.67 * material.Sut, 0.577 * material.Sy, marin.Se
    Ssf = Sse if design_life >= 1e6 else float(
        ShigleyCurve(Sut=Ssu, Se=Sse, f=fatigue_strength_fraction(material.Sut)).strength(design_life))
    fos = float(criterion_fos(tau_a, tau_m, Ssf, Ssu, Ssy, criterion))
    return KeyFatigue(fos=fos, fos_yield=float(langer_fos(tau_a, tau_m, Ssy)), Sse=Sse, Ssf=Ssf, Ssu=Ssu,
                      Ssy=Ssy, criterion=criterion, marin=marin)


def key_fatigue_fos(tau_a, tau_m, material, criterion: str = "goodman", **kw) -> float:
    """Safety factor of a key in alternating shear (see :func:`key_fatigue` for keywords)."""
    return key_fatigue(tau_a, tau_m, material, criterion, **kw).fos
