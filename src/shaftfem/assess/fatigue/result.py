"""The fatigue stage's result and its entry point :func:`evaluate`: the closed form and the FE
surface check, the smaller governs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import shaftfem.assess.local_strain as ls
from shaftfem.assess.fatigue.closed_form import ClosedFormCheck
from shaftfem.assess.fatigue.curves import SectionStrength
from shaftfem.assess.fatigue.cycles import cycle_states
from shaftfem.assess.fatigue.surface import FEFatigue, FESurfaceCheck
from shaftfem.model import FatigueSettings
from shaftfem.strength.criteria import (
    check_criterion,
)
from shaftfem.strength.sn import (
    MPA,
    Marin,
    ShigleyCurve,
    TableCurve,
)

FIELD_FOS_CAP = 100.0  # node field: safety factors above this are written as this
LIFE_LOG10_INFINITE = 20.0  # node field: log10(life) written for "infinite" life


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
    marin: Marin  # at the governing diameter
    curve: ShigleyCurve | TableCurve  # at the governing diameter
    marin_applies: bool  # the Marin factors correct the curve (Shigley) or not (an S-N table)
    cycle: tuple = ()  # the governing cycle: one state (steady) or the pair of states it goes between
    states: tuple = ()  # the states the worst-cycle search used
    method_note: str = ""  # why that method governs (charts out of range)
    finish: str = ""  # the surface finish at the governing location (Marin ka)
    node_fields: dict | None = None
    notes: list = field(default_factory=list)
    assumed: str | None = None
    fe_check: FESurfaceCheck | None = field(default=None, repr=False, compare=False)  # set up (duty reuses it)
    local_strain: ls.LocalStrainSummary | None = None  # the local strain approach where it gives the shortest life
    life_method: str = "stress-life"  # how life_cycles was found: stress-life | local-strain


def _node_fields(fe: FEFatigue, n_nodes: int) -> dict:
    def full(vals):
        arr = np.full(n_nodes, np.nan)
        arr[fe.nodes] = vals
        return arr

    with np.errstate(divide="ignore"):
        life10 = np.where(np.isinf(fe.life), LIFE_LOG10_INFINITE, np.log10(np.maximum(fe.life, 1.0)))
    out = {
        "fatigue_fos": full(np.minimum(fe.fos, FIELD_FOS_CAP)),
        "fatigue_life_log10": full(life10),
        "fatigue_sigma_a_MPa": full(fe.sigma_a / MPA),
        "fatigue_sigma_m_MPa": full(fe.sigma_m / MPA),
    }
    if fe.local is not None and fe.local.mask.any():  # where local strain gave the life: its loop
        out["fatigue_life_local_strain"] = full(fe.local.mask.astype(float))
        out["local_sigma_max_MPa"] = full(fe.local.sigma_max / MPA)
        out["local_eps_a"] = full(fe.local.eps_a)
    for part, rec in (fe.support or {}).items():  # FKM support per load part (NaN off the notches)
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
    why = (
        (
            "the closed-form checks of "
            + ", ".join(sorted({s.feature for s in outside}))
            + " lie outside their charts ("
            + "; ".join(sorted({s.out_of_range for s in outside}))
            + "): "
        )
        if outside
        else ""
    )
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
        why += (
            "a thin-wall estimate governs there (the charts' peak referred to the net section, never below "
            "its own stress: max(Kf·σ_full, σ_net)); the 3D FE check is needed to confirm"
            if thin
            else "extrapolated charts govern; the 3D FE check is needed to confirm"
        )
        method = f"closed-form ({'thin-wall estimate' if thin else 'charts extrapolated'}: confirm with FE)"
    local = _local_summary(model, st, strength, pool, fe)
    if local is not None and local.estimated:
        g = model.material.group
        notes.append(
            "local strain: cyclic constants estimated from Sut by the uniform material law (Bäumel & Seeger "
            "1990); give material.cyclic for the material's own"
            if g == "steel"
            else f"local strain: the uniform material law is for unalloyed and low-alloy steels and does not apply "
            f"to {g}; its estimate is used here: give material.cyclic"
        )
    if st.rotating:
        notes.append("kb from the outer diameter by the rotating-bar formula (eq. 6-20)")
    else:
        notes.append(
            "kb by the rotating-bar formula although the shaft is treated as non-rotating "
            "(conservative: Shigley's equivalent diameter 0.370 d would give a larger kb)"
        )
    return FatigueResult(
        settings=st,
        sections=sections,
        fe=fe,
        fos=float(fos),
        fos_yield=float(fos_y),
        life_cycles=float(life),
        at_x=float(at_x),
        at_xyz=at_xyz,
        governed_by=governed,
        method=method,
        Se=curve_g.endurance,
        Sf=Sf_g,
        marin=marin_g,
        curve=curve_g,
        marin_applies=strength.spec.marin_applies,
        cycle=tuple(cycle),
        states=cycle_states(model, st),
        node_fields=fields,
        notes=notes,
        method_note=why,
        finish=strength.finish(where_g),
        fe_check=chk,
        local_strain=local,
        life_method=local.life_method_of_life if local else "stress-life",
    )


def _local_summary(model, st: FatigueSettings, strength: SectionStrength, pool, fe) -> ls.LocalStrainSummary | None:
    """The local strain approach at the location of the shortest local-strain life (closed-form
    sections of the governing pool and FE nodes), or None where no location needed it."""
    cands = []  # (life, fos, label, x, xyz, cycle, (s_hi, s_lo, σ_max, σ_min, ε_a), od, where)
    for s in pool:
        if s.life_method == "local-strain":
            w = "keyseat" if s.feature.startswith("keyseat") else "outer"
            cands.append((s.life, s.fos, s.governed_by, s.x, None, s.cases, s.local, s.od, w, "closed-form", s.Kp))
    if fe is not None and fe.local is not None and fe.local.mask.any():
        rows = np.flatnonzero(fe.local.mask)
        i = int(rows[np.argmin(fe.life[rows])])
        L = fe.local
        x = float(fe.coords[i][0])
        cands.append(
            (
                float(fe.life[i]),
                float(fe.fos[i]),
                fe.zone[i],
                x,
                tuple(fe.coords[i]),
                fe.cycle[i],
                (L.s_hi[i], L.s_lo[i], L.sigma_max[i], L.sigma_min[i], L.eps_a[i]),
                model.shaft.segment_at(x).od,
                fe.surface[i],
                "fe",
                None if L.Kp is None or not np.isfinite(L.Kp[i]) else float(L.Kp[i]),
            )
        )
    if not cands:
        return None
    life, fos, label, x, xyz, cycle, loop, od, where, method, kp = min(cands, key=lambda c: c[0])
    all_lives = [s.life for s in pool] + ([float(np.min(fe.life))] if fe is not None else [])
    curve = strength.local_curve(od, where)
    return ls.LocalStrainSummary(
        notch_rule=st.notch_rule,
        damage_parameter=st.damage_parameter,
        s_hi=float(loop[0]),
        s_lo=float(loop[1]),
        sigma_max=float(loop[2]),
        sigma_min=float(loop[3]),
        eps_a=float(loop[4]),
        life=float(life),
        fos=float(fos),
        at_x=float(x),
        at_xyz=xyz,
        governed_by=label,
        cycle=tuple(cycle),
        method=method,
        curve=curve,
        estimated=strength.estimated,
        surface=strength.finish(where),
        life_method_of_life="local-strain" if life <= min(all_lives) else "stress-life",
        Kp=kp,
    )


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
    res.assumed = (
        "no fatigue block: a rotating shaft (bending fully reversed each revolution), Goodman, "
        "1e6 cycles, the worst cycle over every case alone and every pair of cases"
    )
    return res
