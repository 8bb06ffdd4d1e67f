"""Sizing: the lightest hollow section that meets the required safety factors.

The closed-form checks of a trial model (``shaftfem.assess.pipeline.closed_form_checks``: static Sy/σvm,
fatigue, keys) are monotone in the section, so a bracketing root-find (Brent) on

    g(section) = min over the checks of FOS_i / required_i − 1

finds the boundary: the smallest od at a fixed bore ratio K (``vary='od'``), the largest bore at a
fixed od (``vary='id'``), or, over od, the lightest of those (``vary='both'``). A catalogue of
stock tubes (data/tubes.yaml) can replace the continuous section. The chosen section is then
re-checked, with the 3D FE stage when it is available.

Geometric limit: every keyseat must leave at least ``min_ligament`` of wall under its floor
(wall − depth; default 0.5 mm, a choice: the paper's 4×4 keys leave 1.0 mm in a 3.5 mm wall,
DIGEST "left out" 7, and the closed-form Kt of a keyseat over so thin a ligament is a guess that
the 3D check must confirm).

The paper's own sizing ("Do for 48 MPa at K 0.8") solves σmnst(Do) = 48 MPa at the section of
the hand calculation: :func:`required_od` in closed form, or ``criterion='mnst'`` on a model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.optimize import brentq, minimize_scalar

import shaftfem.assess.pipeline as pipeline
from shaftfem.assess.pipeline import closed_form_checks
from shaftfem.beam.statics import solve_statics
from shaftfem.beam.stresses import closed_form
from shaftfem.io.catalogue import load_catalogue
from shaftfem.model import Model

CHECKS = ("static", "fatigue", "key")
STRESS_MEASURES = ("von-mises", "mnst")
VARY = ("od", "id", "both")
MIN_LIGAMENT = 0.5e-3  # m: shaftfem's default wall under a keyseat floor (a choice; the paper's tubes leave 1.0 mm)


class SizingError(ValueError):
    """No section in the search range meets the targets (or the model cannot be sized).
    ``fe_steps``: the FE re-checks that raised the targets before it, as text, first first."""

    def __init__(self, message: str, fe_steps: tuple = (), reason: str = ""):
        super().__init__(message)
        self.fe_steps, self.reason = fe_steps, reason or message


# ---------------------------------------------------------------- the paper's closed form
def required_od(M: float, T: float, K: float, allowable: float, criterion: str = "mnst") -> float:
    """Outer diameter (m) of a tube with bore ratio K whose stress under M, T (N·m) is ``allowable`` (Pa).

    mnst:      σ = 16(M + √(M² + T²)) / (π·Do³·(1 − K⁴))   (the paper's equation)
    von-mises: σ = 16·√(4M² + 3T²) / (π·Do³·(1 − K⁴))
    """
    num = M + math.hypot(M, T) if criterion == "mnst" else math.sqrt(4 * M * M + 3 * T * T)
    return (16 * num / (math.pi * (1 - K**4) * allowable)) ** (1 / 3)


# ---------------------------------------------------------------- trial models
def uniform_section(model: Model) -> tuple[float, float]:
    """(od, id) of a uniform tube; SizingError for a stepped shaft."""
    secs = {(round(s.od, 9), round(s.id, 9)) for s in model.shaft.segments}
    if len(secs) != 1:
        raise SizingError(f"size handles a uniform tube; this shaft has {len(secs)} different sections")
    s = model.shaft.segments[0]
    return s.od, s.id


def with_section(model: Model, od: float, id: float) -> Model:
    """The model with every segment given the section od/id (m)."""
    segs = tuple(replace(s, od=od, id=id) for s in model.shaft.segments)
    return replace(model, shaft=replace(model.shaft, segments=segs))


HUB_OD_RATIO = 1.5  # a grown tube's keyed hubs keep at least this od/d (a choice: a keyed steel hub's
# body is commonly 1.5-2 d; the 3D key contact needs a hub around the shaft)


def grown_hubs(model: Model, od: float) -> dict[tuple[str, int], float]:
    """The keyed hubs a tube of outer diameter ``od`` (m) grows: (case name, load index) -> the hub's
    new od, HUB_OD_RATIO × od, for every given hub (``loads[].hub``) smaller than that (m).

    >>> from shaftfem.io.loadcase import load_model
    >>> m = load_model("loadcases/cvt_rear_axle.yaml")
    >>> sorted({round(v * 1e3, 1) for v in grown_hubs(m, 0.040).values()})
    [60.0]
    >>> grown_hubs(m, 0.001)
    {}
    """
    return {
        (name, i): HUB_OD_RATIO * od
        for name, case in model.cases.items()
        for i, ld in enumerate(case.loads)
        if ld.hub is not None and ld.hub.od < HUB_OD_RATIO * od - 1e-12  # 1e-12 m: a hub at the ratio stays
    }


def with_hubs(model: Model, od: float) -> Model:
    """The model with the hubs :func:`grown_hubs` grows: a tube grown past its hubs' bore is checked
    with hubs around it (m)."""
    grown = grown_hubs(model, od)
    cases = {
        name: replace(
            case,
            loads=tuple(
                replace(ld, hub=replace(ld.hub, od=grown[name, i])) if (name, i) in grown else ld
                for i, ld in enumerate(case.loads)
            ),
        )
        for name, case in model.cases.items()
    }
    return replace(model, cases=cases)


def mass(model: Model) -> float:
    """Shaft mass in kg (segments minus keyseats)."""
    return model.shaft.volume() * model.material.density


def min_ligament_of(model: Model) -> float:
    """Smallest wall left under a keyseat floor, m (inf without keyseats)."""
    out = math.inf
    for k in model.shaft.keyseats:
        s = model.shaft.segment_at(k.x)
        out = min(out, (s.od - s.id) / 2 - k.depth)
    return out


def default_checks():
    """The closed-form safety factors of a trial (:func:`shaftfem.assess.pipeline.closed_form_checks`)."""
    return closed_form_checks


def mnst_fos(model: Model) -> float:
    """Sy over the largest σmnst of every case (the paper's criterion)."""
    cf = closed_form(model, solve_statics(model))
    peak = max(float(np.max(c.sigma_mnst)) for c in cf.cases.values())
    return math.inf if peak == 0 else model.material.Sy / peak


# ---------------------------------------------------------------- results
@dataclass
class Trial:
    od: float
    id: float
    fos: dict
    ratio: float  # min FOS_i / required_i
    governing: str
    mass: float
    ligament: float


@dataclass
class SizingResult:
    """The sized section (m, kg) and how it compares with the model's own section."""

    od: float
    id: float
    mass: float
    fos: dict
    governing: str
    required: dict
    vary: str
    criterion: str
    reference_od: float
    reference_id: float
    reference_mass: float
    reference_fos: dict
    limited_by: str = ""  # "" (the targets) or the bound that stopped the search
    catalogue: list = field(default_factory=list)  # [(tube dict, Trial)] that pass, lightest first
    chosen_tube: dict | None = None
    evaluations: int = 0
    notes: list = field(default_factory=list)
    confirm: dict | None = None

    @property
    def saving_kg(self) -> float:
        return self.reference_mass - self.mass

    @property
    def saving_percent(self) -> float:
        return 100 * self.saving_kg / self.reference_mass if self.reference_mass else 0.0


class _Evaluator:
    def __init__(self, model, required, checks, criterion, check_fn, min_ligament):
        self.model, self.required, self.checks = model, required, checks
        self.criterion, self.fn, self.min_ligament = criterion, check_fn, min_ligament
        self.n = 0
        self.cache: dict = {}

    def __call__(self, od: float, id: float) -> Trial:
        key = (round(od, 12), round(id, 12))
        if key in self.cache:
            return self.cache[key]
        m = with_section(self.model, od, id)
        lig = min_ligament_of(m)
        self.n += 1
        thin = lig <= 0 or lig < self.min_ligament - 1e-12
        if thin or id < 0 or id >= od:
            t = Trial(od, id, {}, -math.inf, "keyseat ligament" if thin else "geometry", mass(m), lig)
        else:
            fos = dict(self.fn(m)) if self.checks != ("static",) or self.criterion != "mnst" else {}
            if self.criterion == "mnst":
                fos["static"] = mnst_fos(m)
            ratios = {c: fos[c] / self.required[c] for c in self.checks if fos.get(c) is not None}
            if not ratios:
                raise SizingError("none of the requested checks is available")
            gov = min(ratios, key=ratios.get)
            t = Trial(od, id, {c: fos.get(c) for c in CHECKS}, ratios[gov], gov, mass(m), lig)
        self.cache[key] = t
        return t


def _targets(model: Model, target_fos, checks) -> dict:
    req = model.required_fos
    base = {"static": req.static, "fatigue": req.fatigue, "key": req.key}
    if target_fos is not None:
        if isinstance(target_fos, dict):
            base.update(target_fos)
        else:
            base = dict.fromkeys(CHECKS, float(target_fos))
    return {c: base[c] for c in checks}


def _ligament_od_min(model: Model, K: float, min_ligament: float) -> float:
    """Smallest od whose wall od(1−K)/2 leaves min_ligament under every keyseat."""
    depths = [k.depth for k in model.shaft.keyseats]
    if not depths or K >= 1:
        return 0.0
    return 2 * (max(depths) + min_ligament) / (1 - K)


def _ligament_id_max(model: Model, od: float, min_ligament: float) -> float:
    depths = [k.depth for k in model.shaft.keyseats]
    return od - 2 * (max(depths, default=0.0) + min_ligament)


def _solve_od(ev: _Evaluator, K: float, lo: float, hi: float, xtol: float) -> tuple[Trial, str]:
    g = lambda od: ev(od, K * od).ratio - 1  # noqa: E731
    if g(hi) < 0:
        t = ev(hi, K * hi)
        raise SizingError(
            f"no od up to {hi * 1e3:.4g} mm (K = {K:.4g}) meets the targets: there {_fos_text(t, ev.required)}; "
            f"raise --od-max, lower the target or change the design"
        )
    if g(lo) >= 0:
        return ev(lo, K * lo), f"od lower bound {lo * 1e3:.4g} mm"
    od = brentq(g, lo, hi, xtol=xtol)
    t = ev(od, K * od)
    if t.ratio < 1:  # land on the passing side of the boundary
        od = od + xtol
        t = ev(od, K * od)
    return t, ""


def _solve_id(ev: _Evaluator, od: float, id_max: float, xtol: float) -> tuple[Trial, str]:
    h = lambda idd: ev(od, idd).ratio - 1  # noqa: E731
    if id_max <= 0 or h(0.0) < 0:
        t = ev(od, 0.0)
        why = (
            f"even a solid {od * 1e3:.4g} mm shaft fails: {_fos_text(t, ev.required)}"
            if t.fos
            else f"the keyseats do not fit a {od * 1e3:.4g} mm shaft"
        )
        raise SizingError(f"no bore works at od {od * 1e3:.4g} mm: {why}; increase od (--vary od|both)")
    if h(id_max) >= 0:
        return ev(od, id_max), f"keyseat ligament (bore ≤ {id_max * 1e3:.4g} mm)"
    idd = brentq(h, 0.0, id_max, xtol=xtol)
    t = ev(od, idd)
    if t.ratio < 1:
        idd = max(idd - xtol, 0.0)
        t = ev(od, idd)
    return t, ""


def _fos_text(t: Trial, required: dict) -> str:
    if not t.fos:
        return t.governing
    parts = [f"{c} FOS {t.fos[c]:.3g} (need {required[c]:g})" for c in required if t.fos.get(c) is not None]
    return ", ".join(parts)


def size(
    model: Model,
    target_fos=None,
    vary: str = "od",
    k: float | None = None,
    criterion: str = "von-mises",
    checks=CHECKS,
    od_range=None,
    min_ligament: float = MIN_LIGAMENT,
    catalogue=None,
    check_fn=None,
    xtol: float = 1e-6,
    confirm_fe: bool = False,
    mesh: str = "coarse",
    fe_iterations: int = 2,
) -> SizingResult:
    """Lightest section of a uniform tube meeting the targets (SI in, SI out).

    target_fos: one number for every check, a {check: fos} mapping, or None (model.required_fos).
    vary: 'od' (K = id/od held at ``k`` or the model's), 'id' (od held), 'both' (od and bore).
    criterion: 'von-mises' (the check's static FOS) or 'mnst' (Sy/σmnst, the paper's).
    checks: which of static, fatigue, key must be met. od_range: (min, max) m, default
    (od/2, 2·od). catalogue: a list from :func:`load_catalogue`, True for the shipped one, or None.
    confirm_fe: re-check the result with the full pipeline (3D FE when available); if the FE
    check fails, size again with the failing targets raised by the closed-form/FE ratio, at most
    ``fe_iterations`` times.
    """
    if vary not in VARY:
        raise SizingError(f"vary must be one of {', '.join(VARY)}")
    if criterion not in STRESS_MEASURES:
        raise SizingError(f"criterion must be one of {', '.join(STRESS_MEASURES)}")
    checks = tuple(checks)
    if criterion == "mnst" and "static" not in checks:
        checks = ("static", *checks)
    od0, id0 = uniform_section(model)
    required = _targets(model, target_fos, checks)
    ev = _Evaluator(model, required, checks, criterion, check_fn or default_checks(), min_ligament)
    ref = ev(od0, id0)
    lo, hi = od_range or (od0 / 2, od0 * 2)
    notes = []
    if catalogue is True:
        catalogue = load_catalogue()  # the shipped list
    if vary == "od":
        K = k if k is not None else id0 / od0
        lo = max(lo, _ligament_od_min(model, K, min_ligament) * (1 + 1e-9))
        if lo >= hi:
            raise SizingError(f"the keyseats need od > {lo * 1e3:.4g} mm at K = {K:.4g}, above --od-max")
        best, limited = _solve_od(ev, K, lo, hi, xtol)
    elif vary == "id":
        best, limited = _solve_id(ev, od0, _ligament_id_max(model, od0, min_ligament), xtol)
    else:
        best, limited = _solve_both(ev, model, lo, hi, min_ligament, xtol)
    res = SizingResult(
        best.od,
        best.id,
        best.mass,
        best.fos,
        best.governing,
        required,
        vary,
        criterion,
        od0,
        id0,
        ref.mass,
        ref.fos,
        limited,
        notes=notes,
    )
    if catalogue:
        passing = []
        for tube in catalogue:
            t = ev(tube["od"], tube["id"])
            if t.ratio >= 1:
                passing.append((tube, t))
        passing.sort(key=lambda p: p[1].mass)
        res.catalogue = passing
        if not passing:
            raise SizingError(
                f"no catalogue tube meets the targets ({len(catalogue)} tried); the continuous "
                f"optimum is {best.od * 1e3:.4g}/{best.id * 1e3:.4g} mm"
            )
        tube, t = passing[0]
        res.chosen_tube = tube
        res.od, res.id, res.mass, res.fos, res.governing = t.od, t.id, t.mass, t.fos, t.governing
        notes.append(
            f"catalogue: {len(passing)} of {len(catalogue)} tubes pass; lightest {tube['designation']} "
            f"({t.mass:.3g} kg); continuous optimum {best.od * 1e3:.4g}/{best.id * 1e3:.4g} mm "
            f"({best.mass:.3g} kg)"
        )
    res.evaluations = ev.n
    final = ev(res.od, res.id)
    if final.ratio < 1 - 1e-9:  # pragma: no cover - guarded by the root-find
        raise SizingError("internal: the chosen section does not pass")
    if confirm_fe:
        sized = with_section(model, res.od, res.id)
        res.confirm = confirm(with_hubs(sized, res.od), mesh=mesh)
        if with_hubs(sized, res.od) != sized:
            notes.append(
                f"the FE re-check put the keyed hubs at {HUB_OD_RATIO:g} × od = "
                f"{HUB_OD_RATIO * res.od * 1e3:.4g} mm (the load case's are smaller): give them in the file"
            )
        if res.confirm["fe"] and not res.confirm["pass"] and fe_iterations > 0:
            # the 3D check is stricter than the closed form: raise the failing targets by the
            # closed-form/FE ratio it found and size again
            new = dict(required)
            for c, fe_fos in _fe_fos_by_check(res.confirm).items():
                if c in new and fe_fos < new[c] and res.fos.get(c):
                    new[c] = new[c] * res.fos[c] / fe_fos
            try:
                again = size(
                    model,
                    new,
                    vary,
                    k,
                    criterion,
                    checks,
                    od_range,
                    min_ligament,
                    catalogue,
                    check_fn,
                    xtol,
                    True,
                    mesh,
                    fe_iterations - 1,
                )
            except SizingError as e:
                fe_txt = ", ".join(
                    f"{c} {v:.3g} (closed form {res.fos[c]:.3g})"
                    for c, v in _fe_fos_by_check(res.confirm).items()
                    if c in new and res.fos.get(c) and v < required.get(c, 0)
                )
                steps = (f"at {res.od * 1e3:.4g}/{res.id * 1e3:.4g} mm {fe_txt}", *e.fe_steps)
                raise SizingError(
                    f"the 3D FE check failed the closed-form optimum {'; then '.join(steps)}; "
                    f"sized again to the targets raised by those ratios: {e.reason}",
                    steps,
                    e.reason,
                ) from e
            again.required = required
            again.notes.insert(
                0,
                f"the 3D FE check failed the closed-form optimum {res.od * 1e3:.4g}/"
                f"{res.id * 1e3:.4g} mm; re-sized to closed-form targets "
                + ", ".join(f"{c} {v:.3g}" for c, v in new.items()),
            )
            return again
    return res


def _fe_fos_by_check(confirm_result: dict) -> dict:
    out: dict = {}
    for name, v in confirm_result["checks"].items():
        c = "key" if name.startswith("key") else name
        out[c] = min(out.get(c, math.inf), v["fos"])
    return out


def _solve_both(ev: _Evaluator, model: Model, lo: float, hi: float, min_ligament: float, xtol: float):
    """Over od: the largest passing bore at each od, and the od of the lightest such tube."""
    memo: dict = {}

    def best_at(od):
        if od not in memo:
            try:
                memo[od] = _solve_id(ev, od, _ligament_id_max(model, od, min_ligament), xtol)[0]
            except SizingError:
                memo[od] = None
        return memo[od]

    grid = np.linspace(lo, hi, 9)
    trials = [(od, best_at(od)) for od in grid]
    ok = [(od, t) for od, t in trials if t is not None]
    if not ok:
        t = ev(hi, 0.0)
        raise SizingError(
            f"no section with od {lo * 1e3:.4g}-{hi * 1e3:.4g} mm meets the targets "
            f"(solid {hi * 1e3:.4g} mm: {_fos_text(t, ev.required)})"
        )
    i = min(range(len(ok)), key=lambda j: ok[j][1].mass)
    a = ok[max(i - 1, 0)][0]
    b = ok[min(i + 1, len(ok) - 1)][0]
    limited = ""
    if b > a:
        r = minimize_scalar(
            lambda od: best_at(od).mass if best_at(od) else math.inf,
            bounds=(a, b),
            method="bounded",
            options={"xatol": 2e-5},
        )
        t = best_at(r.x)
        best = t if t is not None and t.mass < ok[i][1].mass else ok[i][1]
    else:
        best = ok[i][1]
    if abs(best.od - hi) < 1e-4 * hi:
        limited = f"od upper bound {hi * 1e3:.4g} mm (a thinner, wider tube would be lighter)"
    elif best.ligament <= min_ligament + 2 * xtol:
        limited = "keyseat ligament"
    return best, limited


def confirm(model: Model, mesh: str = "coarse") -> dict:
    """Re-check a sized model with the full pipeline, 3D FE included (a failure raises)."""
    a = pipeline.run(model, fe=True, mesh=mesh)
    return {
        "fe": True,
        "note": "",
        "pass": a.verdict == "pass",
        "checks": {c.name: {"fos": float(c.fos), "required": c.required, "pass": c.passed} for c in a.checks},
    }


def to_json(res: SizingResult) -> dict:
    """File units (mm, kg)."""

    def f(x):
        return None if x is None else (x if not isinstance(x, float) or math.isfinite(x) else "infinite")

    out = {
        "vary": res.vary,
        "criterion": res.criterion,
        "required": res.required,
        "od_mm": round(res.od * 1e3, 4),
        "id_mm": round(res.id * 1e3, 4),
        "K": round(res.id / res.od, 5),
        "mass_kg": round(res.mass, 4),
        "fos": {k: f(v) for k, v in res.fos.items()},
        "governed_by": res.governing,
        "limited_by": res.limited_by or "the targets",
        "reference": {
            "od_mm": round(res.reference_od * 1e3, 4),
            "id_mm": round(res.reference_id * 1e3, 4),
            "mass_kg": round(res.reference_mass, 4),
            "fos": {k: f(v) for k, v in res.reference_fos.items()},
        },
        "mass_saving_kg": round(res.saving_kg, 4),
        "mass_saving_percent": round(res.saving_percent, 2),
        "evaluations": res.evaluations,
        "notes": res.notes,
    }
    if res.chosen_tube is not None:
        out["catalogue_tube"] = {
            "designation": res.chosen_tube["designation"],
            "od_mm": round(res.chosen_tube["od"] * 1e3, 4),
            "wall_mm": round(res.chosen_tube["wall"] * 1e3, 4),
            "source": res.chosen_tube["source"],
        }
        out["catalogue_passing"] = [t["designation"] for t, _ in res.catalogue]
    if res.confirm is not None:
        out["confirm"] = res.confirm
    return out


def allowable_stress_targets(model: Model, allowable: float, checks) -> dict:
    """Targets for sizing to an allowable stress (Pa, the paper's way): static FOS Sy/allowable,
    the other ``checks`` at the file's required FOS."""
    return {
        "static": model.material.Sy / allowable,
        **{c: getattr(model.required_fos, c) for c in checks if c != "static"},
    }


def only_cases(model: Model, names) -> Model:
    """The model with only the cases ``names``; a fatigue cycle naming another case becomes the first
    of them held steady."""
    f = model.fatigue
    if f is not None and not all(c in names for c in f.cycle):
        f = replace(f, cycle=(names[0],))
    return replace(model, cases={c: model.cases[c] for c in names}, fatigue=f)


def partial(checks, criterion: str) -> bool:
    """Whether a sizing is partial (a subset of the checks, or the paper's mnst): the full re-check
    does not judge it."""
    return tuple(checks) != CHECKS or criterion != "von-mises"


def closed_form_confirm(model: Model, res: SizingResult) -> dict:
    """The re-check of a sized section by the closed form alone (``size --no-fe``): each check's FOS
    against the file's required FOS."""
    chk = default_checks()(with_section(model, res.od, res.id))
    out = {}
    for c in CHECKS:
        if chk.get(c) is not None:
            r = getattr(model.required_fos, c)
            out[c] = {"fos": float(chk[c]), "required": r, "pass": bool(chk[c] >= r)}
    return {
        "fe": False,
        "note": "closed form only (--no-fe)",
        "pass": all(v["pass"] for v in out.values()),
        "checks": out,
    }
