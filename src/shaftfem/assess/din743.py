"""DIN 743 stage: the standard's S_D and S_F at every notch of the model, beside Shigley's check.

Runs when ``fatigue.standards`` lists din743 (strength.din743 holds the formulas and their sources).
Sections: the closed-form Shigley check's (every keyseat at its ends and centre, every shoulder, the
plain sections it picks), so the two standards' rows stand side by side, and the edges of each
press-fitted hub seat (``din743.press_fits``), which Shigley's check does not have. Nominal stresses
of the full (hollow) section at x (DIN 743-1 Table 1), each section's worst cycle over the same
candidate cycles as the Shigley check (every state alone and every pair), S_F over every state.

Validity. DIN 743-2's keyway and press-fit notch factors come from tests of solid shafts with
keyed or press-fitted hubs transmitting torque, its shoulder formula from solid shafts. A row is
``valid: false`` (with the reason) where the standard does not describe the section:

- a keyseat whose ligament to the bore (wall - depth) is thinner than its depth t1 (the issue's
  criterion: there the bore, not the solid core the tests had, carries the keyway's stress field);
- a shoulder on a tube whose smaller section's wall is thinner than the step height t, and a
  shoulder outside eq. (9)'s range (r/t < 0.03, d/D > 0.98, α > 6);
- a press fit on a tube with d_i/d > 0.5 (a thin wall deforms under the joint pressure, which
  changes the pressure at the hub's edge, DIN 7190-1's hollow-shaft case, from the solid shafts
  tested);
- more than two keyways at one section (Table 1 gives one or two); d or d_eff above 500 mm.

These thresholds for tubes are shaftfem's, stated here, not the standard's text. An invalid row
never governs S_D or S_F; each names what to rely on instead: the Shigley check at that feature
(its FE check where the 3D stage ran, else its closed form, a thin-wall estimate where its charts
do not apply either). When din743 is the first standard it governs the verdict: its S_D and S_F
are checks, and where a row is invalid the Shigley check there is a check too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

import shaftfem.strength.din743 as din
from shaftfem.assess.fatigue import candidate_cycles, cycle_states, section_cycle
from shaftfem.assess.verdict import Check
from shaftfem.model import Din743Material, Din743Settings, FatigueSettings
from shaftfem.strength.notch import SHARP_SHOULDER_R_OVER_D
from shaftfem.strength.section import net_section, section_moduli

STANDARD = "DIN 743-1:2012-12, DIN 743-2:2012-12, DIN 743-3 (material data of the 2024-07 tables)"
PRESS_FIT_BORE_RATIO_MAX = 0.5  # d_i/d above which a press fit's tested β are not taken (module doc)


@dataclass
class DinSection:
    """One DIN 743 row (SI). ``result`` is the strength assessment of the governing cycle."""

    x: float
    side: int
    feature: str  # "keyseat <name>" | "shoulder" | "plain" | "press fit <hub>"
    where: str
    od: float
    id: float
    notch: din.Notch
    result: din.Result
    stresses: din.Stresses
    cycle: tuple[str, ...]
    S_D: float
    S_F: float
    case_F: str  # the state of the smallest S_F
    valid: bool
    reasons: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()
    fallback: tuple | None = None  # invalid rows: (what to rely on, its FOS or None)
    S_D_net: float | None = None  # a keyway outside the standard: its factors on the net section (orientation only)

    @property
    def governed_by(self) -> str:
        return "plain section" if self.feature == "plain" else self.feature


@dataclass
class Din743Result:
    """The DIN 743 stage's output (output.results.din743_json is its results block)."""

    settings: Din743Settings
    material: Din743Material
    d_eff: float
    sections: list
    governs: bool  # the first of fatigue.standards: it governs the verdict
    S_D: float | None = None  # smallest over the valid rows (None: no valid row)
    S_F: float | None = None
    governed_by: str = ""
    at_x: float | None = None
    cycle: tuple = ()
    S_F_governed_by: str = ""
    S_F_at_x: float | None = None
    S_F_case: str = ""
    notes: list = field(default_factory=list)

    @property
    def invalid(self) -> list:
        return [s for s in self.sections if not s.valid]

    @property
    def fallback_fos(self) -> float | None:
        """The smallest Shigley FOS over the features whose DIN rows are not valid (None: none)."""
        v = [s.fallback[1] for s in self.invalid if s.fallback and s.fallback[1] is not None]
        return min(v) if v else None


def surface_rz(model, where: str = "outer") -> float:
    """The Rz (m) of a kind of surface (outer, bore, keyseat): as given (``{finish, Rz}``), else the
    finish's stated default (strength.din743.DEFAULT_RZ)."""
    given = model.finish.rz(where)
    return given if given is not None else din.DEFAULT_RZ[model.finish.of(where)]


def _keys_at(shaft, ks) -> int:
    """Keyseats whose axial span overlaps this one's (itself included): one or two keys."""
    return sum(1 for k in shaft.keyseats if k.x0 < ks.x1 and ks.x0 < k.x1)


class _Stage:
    def __init__(self, model, statics, settings: Din743Settings, fat_settings: FatigueSettings):
        self.model, self.statics, self.st = model, statics, settings
        self.rotating = fat_settings.rotating
        self.states = cycle_states(model, fat_settings)
        self.cycles = candidate_cycles(self.states)
        self.mat = model.material.din743
        self.d_eff = settings.d_eff or max(s.od for s in model.shaft.segments)
        K1B = din.K1(self.d_eff, self.mat.cls, "B", self.mat.d_B)
        K1S = din.K1(self.d_eff, self.mat.cls, "S", self.mat.d_B)
        self.sigma_B, self.sigma_S = K1B * self.mat.sigma_B, K1S * self.mat.sigma_S

    def notch(self, feature: str, x: float, seg):
        """(Notch, reasons it is not valid, notes) of a Shigley section's feature at x."""
        shaft, reasons, notes = self.model.shaft, [], []
        wall = (seg.od - seg.id) / 2
        if feature.startswith("keyseat "):
            ks = shaft.keyseat(feature[len("keyseat ") :])
            n = _keys_at(shaft, ks)
            if n > 2:
                reasons.append(f"{n} keyways at one section: DIN 743-2 Table 1 gives one or two")
            if seg.id > 0 and wall - ks.depth < ks.depth:
                reasons.append(
                    f"the ligament under the keyseat ({(wall - ks.depth) * 1e3:.3g} mm to the bore) is "
                    f"thinner than its depth t1 {ks.depth * 1e3:.3g} mm: DIN 743-2 Table 1's keyway factors "
                    "come from tests of solid shafts"
                )
            if n >= 2:
                notes.append("two keyways at this section: β × 1.15 (DIN 743-2 Table 1)")
            return din.keyway_notch(self.sigma_B, seg.od, min(n, 2)), reasons, notes
        if feature == "shoulder":
            x0, a, b = min(shaft.steps, key=lambda s: abs(s[0] - x))
            D, small = max(a.od, b.od), (a if a.od < b.od else b)
            r = b.fillet
            if r <= 0:
                r = SHARP_SHOULDER_R_OVER_D * small.od
                notes.append(
                    f"no shoulder fillet given: r = {SHARP_SHOULDER_R_OVER_D:g}·d = {r * 1e3:.3g} mm "
                    "assumed, as the Shigley check does"
                )
            t = (D - small.od) / 2
            out = din.shoulder_validity(D, small.od, r)
            if out:
                reasons.append("outside DIN 743-2 eq. (9)'s range: " + ", ".join(out))
            s_wall = (small.od - small.id) / 2
            if small.id > 0 and s_wall < t:
                reasons.append(
                    f"the tube wall under the shoulder ({s_wall * 1e3:.3g} mm) is thinner than the step "
                    f"t {t * 1e3:.3g} mm: DIN 743-2's shoulder formula is for solid shafts"
                )
            return din.shoulder_notch(D, small.od, r, self.sigma_S, self.st.hard_surface), reasons, notes
        if feature.startswith("press fit "):
            if seg.id > 0 and seg.id / seg.od > PRESS_FIT_BORE_RATIO_MAX:
                reasons.append(
                    f"a press fit on a tube of d_i/d {seg.id / seg.od:.3g} > {PRESS_FIT_BORE_RATIO_MAX:g}: "
                    "DIN 743-2 Table 1's press-fit factors come from tests of solid shafts"
                )
            return din.press_fit_notch(self.sigma_B, seg.od), reasons, notes
        return din.plain_notch(), reasons, notes

    def row(self, x: float, side: int, feature: str, where: str, seg) -> DinSection:
        notch, reasons, notes = self.notch(feature, x, seg)
        if seg.od > din.D_MAX or self.d_eff > din.D_MAX:
            reasons.append("d or d_eff above 500 mm: DIN 743-2's K1 is given up to 500 mm")
        S_D, S_F, case_F, res, s, cycle = self.worst(x, side, seg, notch, section_moduli(seg.od, seg.id))
        if notch.kind == "keyway" and s.m["t"] == 0 and s.a["b"] > 0:
            notes.append(
                "DIN 743-2 Table 1, footnote a: under rotating bending without a mean torque the "
                "keyway's capacity may be up to 1.3 times lower than its β give"
            )
        row = DinSection(
            x,
            side,
            feature,
            where,
            seg.od,
            seg.id,
            notch,
            res,
            s,
            cycle,
            S_D,
            S_F,
            case_F,
            not reasons,
            tuple(reasons),
            tuple(notes) + tuple(res.notes),
        )
        if notch.kind == "keyway" and seg.id > 0 and reasons:
            # for orientation only (outside the standard): its factors on the net section's nominal
            # stresses, as the Shigley thin-wall estimate reads its charts there
            ks = self.model.shaft.keyseat(feature[len("keyseat ") :])
            ns = net_section(seg.od, seg.id, ks.width, ks.depth)
            row.S_D_net = self.worst(x, side, seg, notch, (1.0 / ns.Z_min, ns.torsion_stress(1.0), ns.area))[0]
        return row

    def worst(self, x: float, side: int, seg, notch: din.Notch, moduli) -> tuple:
        """(S_D, S_F, the state of S_F, the strength result, stresses and cycle of S_D) at a section:
        its worst candidate cycle for S_D, its worst state for S_F; ``moduli`` = (σ per N·m of
        bending, τ per N·m of torque, area) of the nominal section."""
        cb, ct, A = moduli
        at = {c: self.statics.cases[c].at(x, side) for c in self.model.cases}
        kw = dict(
            hollow=seg.id > 0, Rz=surface_rz(self.model), case=self.st.case, K_V=self.st.K_V, hard=self.st.hard_surface
        )

        def stresses(states):
            cyc = section_cycle([at[c] for c in states], self.rotating)
            m = {"zd": abs(cyc.Fm) / A, "b": cb * cyc.Mm, "t": ct * abs(cyc.Tm)}
            a = {"zd": abs(cyc.Fa) / A, "b": cb * cyc.Ma, "t": ct * cyc.Ta}
            if len(states) == 1:  # one state: its own maxima (DIN 743-1 Table 4)
                q = at[states[0]]
                mx = {"zd": abs(q.Fx) / A, "b": cb * math.hypot(q.My, q.Mz), "t": ct * abs(q.T)}
            else:
                mx = {k: m[k] + a[k] for k in din.KINDS}
            return din.Stresses(m, a, mx)

        best = None
        for states in self.cycles:  # S_D: the worst candidate cycle
            s = stresses(states)
            res = din.assess(self.mat, notch, s, seg.od, self.d_eff, **kw)
            if best is None or res.S_D < best[0]:
                best = (res.S_D, res, s, tuple(states))
        S_F, case_F = math.inf, ""
        for c in self.model.cases:  # S_F: the worst state of every case, listed in the cycle or not
            f = din.assess(self.mat, notch, stresses((c,)), seg.od, self.d_eff, **kw).S_F
            if f < S_F:
                S_F, case_F = f, c
        S_D, res, s, cycle = best
        return S_D, S_F, case_F, res, s, cycle

    def press_fit_rows(self) -> list[DinSection]:
        out = []
        for hub in self.st.press_fits:
            ld = next(ld for c in self.model.cases.values() for ld in c.loads if ld.name == hub)
            seg = self.model.shaft.segment_at(ld.x)
            lo, hi = max(ld.x - ld.width / 2, 0.0), min(ld.x + ld.width / 2, self.model.shaft.length)
            out += [
                self.row(lo, -1, f"press fit {hub}", "seat edge", seg),
                self.row(hi, +1, f"press fit {hub}", "seat edge", seg),
            ]
        return out


def _fallback(row: DinSection, fatigue) -> tuple:
    """What to rely on where a DIN row is not valid: the Shigley check at that feature."""
    if row.feature.startswith("press fit"):
        return ("nothing else checks a press fit: treat this seat as unverified (a solid shaft, or a test)", None)
    if fatigue.fe is not None:
        fe = fatigue.fe
        mask = np.array([z == row.feature or z.startswith(row.feature + ",") for z in fe.zone])
        if mask.any():
            return ("the 3D FE check (Shigley) at this feature", float(np.min(fe.fos[mask])))
    secs = [s for s in fatigue.sections if s.feature == row.feature]
    if not secs:
        return ("the Shigley check", None)
    worst = min(secs, key=lambda s: s.fos)
    what = (
        "the Shigley closed form's thin-wall estimate (confirm with the 3D FE check)"
        if worst.nominal != "full section"
        else "the Shigley closed-form check"
    )
    return (what + " at this feature", float(worst.fos))


def evaluate(model, statics, fatigue) -> Din743Result | None:
    """DIN 743 at every section of the Shigley check and at every press fit; None unless
    ``fatigue.standards`` lists din743. ``fatigue``: the fatigue stage's FatigueResult."""
    if "din743" not in model.standards:
        return None
    settings = model.din743 or Din743Settings()
    stage = _Stage(model, statics, settings, fatigue.settings)
    rows = [
        stage.row(s.x, s.side, s.feature, s.where, model.shaft.segment_at(s.x, s.side)) for s in fatigue.sections
    ] + stage.press_fit_rows()
    for r in rows:
        if not r.valid:
            r.fallback = _fallback(r, fatigue)
    res = Din743Result(settings, stage.mat, stage.d_eff, rows, governs=model.standards[0] == "din743")
    valid = [r for r in rows if r.valid]
    if valid:
        g = min(valid, key=lambda r: r.S_D)
        res.S_D, res.governed_by, res.at_x, res.cycle = g.S_D, g.governed_by, g.x, g.cycle
        f = min(valid, key=lambda r: r.S_F)
        res.S_F, res.S_F_governed_by, res.S_F_at_x, res.S_F_case = f.S_F, f.governed_by, f.x, f.case_F
    for feature in dict.fromkeys(r.feature for r in res.invalid):  # one note per feature
        rs = [r for r in res.invalid if r.feature == feature]
        what, fos = rs[0].fallback
        xs = ", ".join(f"{r.x * 1e3:.1f}" for r in rs)
        res.notes.append(
            f"DIN 743 does not apply at {rs[0].governed_by} (x = {xs} mm): "
            + "; ".join(dict.fromkeys(q for r in rs for q in r.reasons))
            + f"; rely on {what}"
            + (f" (FOS {fos:.3g})" if fos is not None else "")
        )
    return res


def governing_checks(checks: tuple, d: Din743Result | None, required) -> tuple:
    """The verdict's checks when DIN 743 governs (the first of ``fatigue.standards``): its S_D in
    place of Shigley's fatigue FOS, its S_F beside the static checks, and where a DIN row is not
    valid, the Shigley check there (invalid rows never govern; something must). Otherwise ``checks``.

    >>> governing_checks((Check("fatigue", 2.0, 1.5),), None, None)
    (Check(name='fatigue', fos=2.0, required=1.5),)
    """
    if d is None or not d.governs:
        return checks
    out = [c for c in checks if c.name != "fatigue"]
    out.append(Check("fatigue (DIN 743 S_D)", math.nan if d.S_D is None else d.S_D, required.fatigue))
    out.append(Check("static (DIN 743 S_F)", math.nan if d.S_F is None else d.S_F, required.static))
    fb = d.fallback_fos
    if fb is not None:
        out.append(Check("fatigue where DIN 743 does not apply (Shigley)", fb, required.fatigue))
    return tuple(out)
