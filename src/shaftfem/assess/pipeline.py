"""Runs the stages in order and keeps their typed outputs together; no stage logic lives here."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import shaftfem.assess.din743 as din743_stage
import shaftfem.assess.duty as duty_stage
import shaftfem.assess.fatigue as fatigue_stage
import shaftfem.beam.dynamics as dynamics_stage
import shaftfem.fe.memory as fe_memory
import shaftfem.fe.submodel as fe_submodel
import shaftfem.fe.system as fe_system
from shaftfem.assess.basis import StrengthBasis, strength_basis
from shaftfem.assess.keys import check_keys
from shaftfem.assess.static import StaticCheck, static_checks
from shaftfem.assess.verdict import Check, checks, verdict
from shaftfem.beam.statics import Statics, solve_statics
from shaftfem.beam.stresses import ClosedForm, closed_form
from shaftfem.fe.convergence import ConvergenceStudy, Level, study
from shaftfem.fe.crosscheck import fe_case_results
from shaftfem.loads.acceleration import RacingLife, life_hours
from shaftfem.model import Model

if TYPE_CHECKING:
    from shaftfem.fe.field import FEField


@dataclass
class Assessment:
    """Everything one `check` computed, stage by stage (SI units), and its verdict."""

    model: Model
    statics: Statics
    closed: ClosedForm
    keys: dict
    fe_field: FEField | None = None
    fe_cases: dict | None = None
    fatigue: fatigue_stage.FatigueResult | None = None
    dynamics: dynamics_stage.DynamicsCheck | None = None
    static: tuple[StaticCheck, ...] = ()  # every static check; the smallest FOS governs
    checks: tuple[Check, ...] = ()
    racing_life: RacingLife | None = None  # the fatigue life in hours of racing (a vehicle section)
    duty: duty_stage.DutyResult | None = None  # damage and life of the duty block
    convergence: ConvergenceStudy | None = None  # with mesh "converged": the peaks per level, extrapolated
    din743: din743_stage.Din743Result | None = None  # DIN 743 beside Shigley (fatigue.standards)
    basis: StrengthBasis | None = None  # the materials' strength basis; the checks on the minimum
    timings: dict = field(default_factory=dict)
    warnings: list = field(default_factory=list)

    @property
    def static_fos(self) -> float:
        """The static safety factor: the smallest of :attr:`static` (gross, net section, FE local)."""
        return min(c.fos for c in self.static)

    @property
    def static_governing(self) -> StaticCheck:
        return min(self.static, key=lambda c: c.fos)

    @property
    def provisional(self) -> str:
        """Why the verdict needs the 3D check to confirm it ("" when it does not): closed-form
        charts extrapolated and no FE run."""
        f = self.fatigue
        return f.method_note if (self.fe_field is None and f is not None and "confirm" in f.method_note) else ""

    @property
    def verdict(self) -> str:
        """'pass' | 'fail': every check in :attr:`checks` against its requirement."""
        return verdict(self.checks)


def _timed(timings: dict, name: str, fn, *args, **kw):
    t = time.perf_counter()
    out = fn(*args, **kw)
    timings[name] = round(time.perf_counter() - t, 4)
    return out


def run(
    model: Model, fe: bool = True, mesh: str = "default", progress=None, on_stage=None, dynamics: bool = True
) -> Assessment:
    """Statics -> closed form -> keys -> dynamics -> (FE) -> fatigue -> verdict.

    ``progress`` takes a one-line message. ``on_stage(name, assessment)`` is called with the
    assessment so far once a stage is done (one: "fe", when the FE has run: statics,
    closed form, keys, dynamics, ``fe_field`` and ``fe_cases`` are final; fatigue has not run),
    so that work on them can start beside the rest (the CLI draws the FE figures there). A stage
    that fails raises; nothing is skipped silently. ``dynamics=False`` leaves out the critical
    speeds and bearing slopes (and their checks): :func:`closed_form_checks` needs neither.
    """
    say = progress or (lambda msg: None)
    hook = on_stage or (lambda name, a: None)
    tm: dict = {}
    st = _timed(tm, "statics", solve_statics, model)
    cf = _timed(tm, "closed_form", closed_form, model, st)
    keys = _timed(tm, "keys", check_keys, model)
    a = Assessment(model, st, cf, keys, timings=tm)
    if dynamics:
        a.dynamics = _timed(tm, "dynamics", dynamics_stage.check, model, st)
    fat = None
    if fe and mesh == "converged":
        a.fe_field, a.fe_cases, fat, a.convergence = _run_converged(model, st, say, tm)
    elif fe:
        a.fe_field = _run_fe(model, mesh, say, tm)
        a.fe_cases = _timed(tm, "fe_postprocess", fe_case_results, model, st, a.fe_field)
    if a.fe_field is not None:
        hook("fe", a)
        say("fatigue: evaluating every surface node")
    a.fatigue = fat or _timed(tm, "fatigue", fatigue_stage.evaluate, model, st, a.fe_field)
    if model.duty is not None:
        say("duty: counting the block's cycles")
        a.duty = _timed(tm, "duty", duty_stage.evaluate, model, st, a.fatigue, a.fe_field)
    a.static = _timed(tm, "static", static_checks, model, st, cf, a.fe_cases, a.fe_field)
    a.din743 = _timed(tm, "din743", din743_stage.evaluate, model, st, a.fatigue)
    a.checks = checks(model, a.static_fos, keys, a.fatigue, a.dynamics)
    a.checks = din743_stage.governing_checks(a.checks, a.din743, model.required_fos)
    a.basis = _timed(tm, "strength_basis", strength_basis, a)
    a.racing_life = _racing_life(model, a.fatigue)
    a.warnings += _warnings(a)
    return a


def _racing_life(model: Model, fatigue) -> RacingLife | None:
    """The fatigue life in hours of racing, where the file describes the vehicle (acceleration model)."""
    if model.vehicle is None or model.drivetrain is None or math.isinf(fatigue.life_cycles):
        return None
    rotating = model.fatigue.rotating if model.fatigue else True
    return life_hours(fatigue.life_cycles, model.vehicle, model.drivetrain, rotating=rotating)


CROSS_CHECK_WARN = 0.01  # FE against the closed form at a plain station: the target is 0.5 %
WARN_WORDS = (
    "do not apply",
    "not apply",
    "extrapolat",
    "outside",
    "not converged",
    "clamped",  # noqa: E501
    "strength basis",
    "instead of the direct solver",
)


def _warnings(a: Assessment) -> list[str]:
    """Notes of the stages that a reader must not miss (chart ranges, mesh, assumptions)."""
    notes = list(a.fatigue.notes) + ([a.fatigue.method_note] if a.fatigue.method_note else [])
    for sec in a.fatigue.sections:
        notes += list(sec.notes)
    if a.fe_field is not None:
        notes += list(a.fe_field.info.get("warnings") or [])
    for case, fc in (a.fe_cases or {}).items():
        for k in fc.cross_check:
            if k.rel_error_with_shear is not None and abs(k.rel_error_with_shear) > CROSS_CHECK_WARN:
                notes.append(
                    f"cross-check outside 1 %: case {case}, x = {k.x * 1e3:.1f} mm, FE "
                    f"{k.rel_error_with_shear:+.2%} against the closed form with shear "
                    f"({k.distance_d:.1f} diameters from the nearest disturbance)"
                )
    notes += _convergence_notes(a.convergence)
    if a.fe_field is not None:
        notes += _cut_notes(a.fe_field.info)
    if a.basis is not None and a.basis.warning:
        notes.append(a.basis.warning)
    out = []
    for n in notes:
        if any(w in n for w in WARN_WORDS) and n not in out:
            out.append(n)
    return out + (a.din743.notes if a.din743 is not None else [])


def _convergence_notes(c: ConvergenceStudy | None) -> list[str]:
    """A converged check's peaks that did not converge: they grow or swing with refinement."""
    if c is None:
        return []
    out = []
    for ks, per in c.peaks.items():
        bad = {case: r for case, r in per.items() if r.trend in ("oscillating", "diverging")}
        for case, r in bad.items():
            out.append(
                f"mesh convergence: keyseat {ks}, case {case}: peak not converged, "
                f"{r.trend} ({', '.join(f'{v / 1e6:.1f}' for v in r.values)} MPa over the levels; "
                f"band +/-{r.rel_error:.1%})"
            )
        case, r = max(per.items(), key=lambda kv: kv[1].values[-1])  # the keyseat's largest peak
        if case not in bad and r.rel_error > BAND_TARGET:
            out.append(
                f"mesh convergence: keyseat {ks}, case {case}: peak {r.estimate / 1e6:.1f} MPa with a band of "
                f"+/-{r.rel_error:.1%}, wider than the {BAND_TARGET:.0%} aimed at (not converged to that)"
            )
    r = c.fatigue_fos
    if r is not None and r.trend in ("oscillating", "diverging"):
        out.append(
            f"mesh convergence: FE fatigue FOS not converged, {r.trend} "
            f"({', '.join(f'{v:.3g}' for v in r.values)} over the levels)"
        )
    elif r is not None and r.rel_error > BAND_TARGET:
        out.append(
            f"mesh convergence: FE fatigue FOS {r.estimate:.3g} with a band of +/-{r.rel_error:.1%}, wider than "
            f"the {BAND_TARGET:.0%} aimed at (not converged to that)"
        )
    return out


CUT_WARN = 0.01  # a submodel's cut: the global FE off the closed form by this much of the window's stress


def _cut_notes(info: dict) -> list[str]:
    """Submodel cuts where the global FE is not the beam the cut tractions assume."""
    out = []
    for c in info.get("cut_checks") or []:
        e = c.error_of_nominal
        if e is not None and abs(e) > CUT_WARN:
            out.append(
                f"submodel cut at {c.x * 1e3:.1f} mm, case {c.case}: the global FE is {e:+.1%} of the window's "
                f"stress off the closed form there: the cut's section forces are not beam-like, the submodel's "
                f"peaks are not converged to better than that"
            )
    return out


def _run_fe(model: Model, mesh: str, say, tm: dict):
    t = time.perf_counter()
    field_ = fe_system.run(model, mesh=mesh, progress=say)
    tm["fe_total"] = round(time.perf_counter() - t, 4)
    for k, v in (field_.info.get("timings") or {}).items():
        tm[f"fe_{k}"] = v
    return field_


CONVERGENCE_LEVELS = 3  # meshes of each submodel in a converged check: the default one, then refined twice
CONVERGENCE_RATIO = 2**0.5  # fillet sizes shrink by this per level (the fillet elements double)
BAND_TARGET = 0.02  # a converged check's peaks and FE fatigue FOS: the error band aimed at


def _run_converged(model: Model, st, say, tm: dict):
    """The FE and fatigue stages with feature submodels (fe.submodel): the whole shaft on the coarse
    mesh, then each window (keyed hubs, shoulders) on the default mesh's sizes (its budget shared by the
    windows, fe.submodel.first_level) and CONVERGENCE_LEVELS - 1
    meshes refined at its fillets only (same rung and grading, same sizes elsewhere), loaded by the
    global model's reactions and the beam's section forces at its cuts. Each keyseat's peak per case
    and the FE fatigue FOS of every level's patched field are extrapolated (fe.convergence); the
    finest level's field, FE results and fatigue are the check's. Returns (field, fe_cases,
    fatigue, study)."""
    t0 = time.perf_counter()
    glob = fe_system.run(model, mesh="coarse", progress=say, plan=fe_memory.Plan("converged", ("coarse",)))
    wins = fe_submodel.windows(model)
    tm["fe_global"] = round(time.perf_counter() - t0, 4)
    levels, peaks, fos, per_window = [], [], [], {w.name: [] for w in wins}
    presets: dict = {}
    spent = {"fe_total": time.perf_counter() - t0, "fe_postprocess": 0.0, "fatigue": 0.0}
    field_ = fe_cases = fat = None
    for k in range(CONVERGENCE_LEVELS):
        say(f"mesh convergence: level {k + 1} of {CONVERGENCE_LEVELS} ({len(wins)} submodels)")
        field_ = fe_cases = fat = None  # the last level's are the check's: free the others' first
        t = time.perf_counter()
        subs = []
        for w in wins:
            sm = fe_submodel.solve(
                model, glob, w, presets[w.name][k] if k else fe_submodel.first_level(w, wins), progress=say
            )
            if k == 0:  # its first mesh's rung, kept on the finer levels
                presets[w.name] = fe_submodel.levels(sm, CONVERGENCE_LEVELS, CONVERGENCE_RATIO)
            per_window[w.name].append(sm.field.info)
            subs.append(sm)
        field_ = fe_submodel.patch(glob, subs)
        del subs
        t1 = time.perf_counter()
        fe_cases = fe_case_results(model, st, field_)
        t2 = time.perf_counter()
        fat = fatigue_stage.evaluate(model, st, field_)
        for key, v in (("fe_total", t1 - t), ("fe_postprocess", t2 - t1), ("fatigue", time.perf_counter() - t2)):
            spent[key] += v
        infos = [per_window[w.name][k] for w in wins]
        levels.append(
            Level(
                CONVERGENCE_RATIO**k,
                min(i["fillet_h_over_r"] / i["refine"] for i in infos),
                min(i["end_fillet_h_over_r"] / i["refine"] for i in infos),
                sum(i["elements"] for i in infos),
                sum(i["dofs"] for i in infos),
                round(time.perf_counter() - t, 3),
            )
        )
        peaks.append(
            {
                ks: {c: fc.features[ks].max_von_mises for c, fc in fe_cases.items()}
                for ks in next(iter(fe_cases.values())).features
            }
        )
        fos.append(fat.fe.min_fos if fat.fe is not None else None)
    for key, v in (glob.info.get("timings") or {}).items():
        tm[f"fe_global_{key}"] = v
    tm.update({key: round(v, 4) for key, v in spent.items()})
    at = tuple(float(c) for c in fat.fe.coords[fat.fe.imin]) if fat.fe is not None else None
    field_.info.update(
        {
            "nodes": int(len(field_.nodes)),
            "elements": int(len(field_.cells)),
            "dofs": int(3 * len(field_.nodes)),
            "preset": "converged",
            "budget_limited": False,
            "warnings": [w for w in field_.info.get("warnings", []) if not w.startswith(fe_system.BUDGET_WARNING)],
            "submodels": [{"window": w, "levels": per_window[w.name]} for w in wins],
            "cut_checks": fe_submodel.cut_checks(model, st, glob, wins),
        }
    )
    return field_, fe_cases, fat, study(CONVERGENCE_RATIO, levels, peaks, fos, at)


def closed_form_checks(model: Model) -> dict:
    """Closed-form safety factors of a model (no FE): static, fatigue, key (min over groups). Static
    and fatigue are the verdict's: with DIN 743 first in ``fatigue.standards``, its S_F and S_D (and
    the Shigley FOS where a DIN row is not valid) count too."""
    a = run(model, fe=False, dynamics=False)
    key = min((k.fos for k in a.keys.values()), default=float("inf"))
    fat = min((c.fos for c in a.checks if c.name.startswith("fatigue")), default=a.fatigue.fos)
    static = min([a.static_fos] + [c.fos for c in a.checks if c.name.startswith("static (")])
    return {"static": static, "fatigue": fat, "key": key}
