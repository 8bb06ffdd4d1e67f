"""Plain-text summary of a :class:`~shaftfem.output.results.Result` (what `shaftfem check` prints).

It reads the typed outputs (SI) and converts to display units only where it formats:

- critical sections (closed form, full section), one row per load case in file order:
  x mm ``6.1f``, bending moment M and torque |T| N·m ``8.3f``, σb, τ, σmnst ``7.2f`` and
  σvm ``8.2f`` MPa; with the 3D FE stage a last column, the case's FE σvm max MPa ``11.1f``;
- bearing reactions [Fy, Fz] N ``.2f`` per support;
- keys (worst case of each group): torque N·m, shear τ and hub-side crushing σc MPa ``.2f``; safety
  factors in shear, crushing and DIN 6892 method C ``.3g``;
- fatigue: criterion, Se MPa and FOS ``.3g``, life in whole cycles ``.3g``, what governs and
  where (mm, rounded to 3 decimals);
- DIN 743 (when ``fatigue.standards`` lists it): S_D and S_F ``.3g`` and what governs them, then one
  row per feature (its row of smallest S_D): x mm ``.1f``, β_σ, β_τ, K_σ, K_τ ``.3g``, σ_ADK and
  τ_ADK MPa ``.1f``, S_D, S_F and the Shigley closed-form FOS of the same section ``.3g``, valid;
  and for each feature where DIN 743 does not apply, why and what to rely on instead;
- every check: its FOS ``.3g`` against the required value ``g``, pass or FAIL; the warnings;
  the verdict.

A safety factor that is infinite prints as 'infinite', one that is missing as '-'.
"""

from __future__ import annotations

import math

from shaftfem.output.results import Result
from shaftfem.reporting.remedies import remedy_lines

MPA = 1.0e6


def _c(text: str, ok: bool, color: bool) -> str:
    if not color:
        return text
    return f"\033[{'32' if ok else '31'}m{text}\033[0m"


def _g(v, fmt: str = ".3g") -> str:
    """A safety factor or strength: '-' when missing, 'infinite' when infinite."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, str):
        return v
    if math.isinf(v):
        return "infinite"
    return format(v, fmt)


def _z(v) -> float:
    """A float with -0.0 as 0.0 (so that a zero prints without a sign)."""
    return float(v) + 0.0


def _cycles(v) -> str:
    """A life: whole cycles, 3 significant digits; 'infinite' beyond the end of the curve."""
    v = float(v)
    if math.isnan(v):
        return "-"
    return "infinite" if math.isinf(v) else format(round(v, 0), ".3g")


def _life(f) -> str:
    """The fatigue life with how it was found: 'infinite', 'N cycles (local strain)', '< 1e3 cycles (...)'."""
    if f.life_method == "local-strain":
        return f"{_cycles(f.life_cycles)} cycles (local strain)"
    if not math.isinf(f.life_cycles) and f.life_cycles <= 1e3:
        return "< 1e3 cycles (below the S-N line's range; fatigue.life: auto gives the local-strain life)"
    return f"{_cycles(f.life_cycles)} cycles"


def _mm3(x) -> str:
    """A position (m) in mm rounded to 3 decimals, shortest form (177.5, 100.0)."""
    v = float(x) * 1e3
    if math.isnan(v):
        return "-"
    return "infinite" if math.isinf(v) else str(round(v, 3) + 0.0)


def summary_text(result: Result, color: bool = False) -> str:
    """The summary of one check (``color``: ANSI green pass, red FAIL)."""
    m = result.model
    fe_cases = result.fe_cases or {}
    names = list(m.cases)
    fe = any(n in fe_cases for n in names)
    L = [f"shaftfem check: {m.name}", ""]
    hdr = (
        f"  {'case':14s} {'x mm':>6s} {'M N·m':>8s} {'T N·m':>8s} {'σb MPa':>7s} {'τ MPa':>7s} "
        f"{'σmnst':>7s} {'σvm MPa':>8s}" + (f" {'FE σvm max':>11s}" if fe else "")
    )
    L += ["Critical sections (closed form, full section):", hdr]
    for name in names:
        k = result.closed.cases[name].critical()
        row = (
            f"  {name:14s} {_z(k.x * 1e3):6.1f} {_z(k.M):8.3f} {_z(abs(k.T)):8.3f} "
            f"{_z(k.sigma_b / MPA):7.2f} {_z(k.tau / MPA):7.2f} {_z(k.sigma_mnst / MPA):7.2f} "
            f"{_z(k.sigma_vm / MPA):8.2f}"
        )
        if name in fe_cases:
            row += f" {fe_cases[name].max_von_mises / MPA:11.1f}"
        L.append(row)
    L += ["", "Bearing reactions [Fy, Fz] N:"]
    for name in names:
        reac = result.statics.cases[name].reactions
        r = "  ".join(f"{s} [{_z(v[1]):.2f}, {_z(v[2]):.2f}]" for s, v in reac.items())
        L.append(f"  {name:14s} {r}")
    if result.keys:
        L += [
            "",
            (
                f"Keys (worst case):  {'T N·m':>8s} {'τ MPa':>7s} {'σc hub':>7s} {'FOS τ':>6s} {'FOS σc':>6s} "
                f"{'DIN 6892 C':>10s}"
            ),
        ]
        for name, k in result.keys.items():
            w = k.worst
            L.append(
                f"  {name:17s} {_z(w.torque):8.2f} {_z(w.shear / MPA):7.2f} {_z(w.crushing_hub / MPA):7.2f} "
                f"{_g(k.fos_shear):>6s} {_g(k.fos_crushing):>6s} {_g(k.fos_din):>10s}"
            )
    if fe_cases:
        L += ["", "Keyseat factors, FE (Peterson's: max principal over nominal) against the charts, worst case:"]
        for ks in result.model.shaft.keyseats:
            feats = [fc.features[ks.name] for fc in fe_cases.values()]
            kt = max((f.kt_fe for f in feats if f.kt_fe is not None), default=None)
            kts = max((f.kts_fe for f in feats if f.kts_fe is not None), default=None)
            L.append(
                f"  {ks.name:17s} Kt {_g(kt)} (chart {_g(feats[0].kt)})   Kts {_g(kts)} (chart {_g(feats[0].kts)})"
            )
    L += ["", "Static checks (the smallest governs):"]
    for c in result.static:
        where = f"{c.feature}, " if c.feature else ""
        L.append(f"  {c.method:26s} {_g(c.fos):>7s}  {where}{c.case} at {_mm3(c.x)} mm" + _linearized_text(c))
    f = result.fatigue
    if f is not None:
        L += [
            "",
            (
                f"Fatigue ({f.settings.criterion}): Se {_g(f.Se / MPA)} MPa, FOS {_g(f.fos)}, "
                f"life {_life(f)}, governed by {f.governed_by} "
                f"at {_mm3(f.at_x)} mm, cycle {' <-> '.join(f.cycle)}"
            ),
        ]
        ls = f.local_strain
        if ls is not None:
            src = "estimated from Sut" if ls.estimated else "the material's cyclic constants"
            L.append(
                f"  local strain ({ls.notch_rule}, {ls.damage_parameter.upper()}; {src}) at {ls.governed_by}, "
                f"{_mm3(ls.at_x)} mm: elastic notch stress {_g(ls.s_lo / MPA)} to {_g(ls.s_hi / MPA)} MPa, "
                f"local loop {_g(ls.sigma_min / MPA)} to {_g(ls.sigma_max / MPA)} MPa, strain amplitude "
                f"{ls.eps_a:.3g}, life {_cycles(ls.life)} cycles, FOS at the design life {_g(ls.fos)}"
            )
    L += din743_lines(result)
    du = result.duty
    if du is not None:

        def lf(v, unit):
            return "" if v is None else (f", infinite {unit}" if math.isinf(v) else f", {_g(v)} {unit}")

        rule = "local-strain loops, Miner" if du.life_method == "local-strain" else f"{du.duty.miner} Miner"
        L += [
            "",
            (
                f"Duty ({du.duty.block}, {rule}): damage {_g(du.damage_per_block)} per "
                f"{du.duty.block}, life {'infinite' if math.isinf(du.life_blocks) else _g(du.life_blocks)} "
                f"{du.duty.block}s"
                + lf(du.life_km, "km")
                + lf(du.life_hours, "h")
                + f", governed by {du.governed_by} at {_mm3(du.at_x)} mm ({du.method}"
                + (", local strain" if du.life_method == "local-strain" else "")
                + ")"
            ),
        ]
    L += ["", "Safety factors:"]
    for c in result.checks:
        mark = _c("pass" if c.passed else "FAIL", c.passed, color)
        L.append(f"  {c.name:30s} {_g(c.fos):>7s}  (required {c.required:g})  {mark}")
    L += remedy_lines(result)
    if result.warnings:
        L += ["", "Warnings:"] + [f"  - {w}" for w in result.warnings]
    L += [
        "",
        "Verdict: "
        + _c(result.verdict.upper(), result.verdict == "pass", color)
        + (" (provisional: the 3D FE check is needed to confirm it)" if result.provisional else ""),
    ]
    return "\n".join(L)


def din743_lines(result: Result) -> list[str]:
    """The DIN 743 block of the summary (module doc); [] unless ``fatigue.standards`` lists din743."""
    d = result.din743
    if d is None:
        return []
    role = "governs the verdict" if d.governs else "second standard, reported beside Shigley"
    head = (
        f"DIN 743 (case {d.settings.case}, {role}): S_D {_g(d.S_D)}"
        + (f" ({d.governed_by} at {_mm3(d.at_x)} mm, cycle {' <-> '.join(d.cycle)})" if d.S_D is not None else "")
        + f", S_F {_g(d.S_F)}"
        + (f" ({d.S_F_governed_by} at {_mm3(d.S_F_at_x)} mm, {d.S_F_case})" if d.S_F is not None else "")
        + (", over the valid rows" if d.invalid else "")
    )
    L = [
        "",
        head,
        f"  {'feature':20s} {'x mm':>6s} {'β_σ':>5s} {'β_τ':>5s} {'K_σ':>5s} {'K_τ':>5s} {'σ_ADK':>6s} "
        f"{'τ_ADK':>6s} {'S_D':>6s} {'S_F':>6s} {'Shigley':>7s}  valid",
    ]
    shig = {(round(s.x, 9), s.side, s.feature): s.fos for s in (result.fatigue.sections if result.fatigue else [])}
    rows: dict = {}
    for s in d.sections:  # one row per feature: its smallest S_D
        if s.feature not in rows or s.S_D < rows[s.feature].S_D:
            rows[s.feature] = s
    for s in rows.values():
        r, n = s.result, s.notch
        sh = shig.get((round(s.x, 9), s.side, s.feature))
        L.append(
            f"  {s.governed_by:20s} {s.x * 1e3:6.1f} {n.beta['b']:5.3g} {n.beta['t']:5.3g} {r.K['b']:5.3g} "
            f"{r.K['t']:5.3g} {r.ADK['b'] / MPA:6.1f} {r.ADK['t'] / MPA:6.1f} {_g(s.S_D):>6s} {_g(s.S_F):>6s} "
            f"{_g(sh):>7s}  {'yes' if s.valid else 'NO'}"
        )
    seen = set()
    for s in d.invalid:
        if s.feature in seen:
            continue
        seen.add(s.feature)
        what, fos = s.fallback
        L.append(
            f"  not valid at {s.governed_by}: {s.reasons[0]}; rely on {what}"
            + (f" (FOS {_g(fos)})" if fos is not None else "")
        )
    return L


def _linearized_text(c) -> str:
    """The linearized checks' stresses: membrane and membrane + bending, or the shakedown range."""
    ln = c.line
    if ln is None:
        return ""
    at = f"{ln.line.where}, t {ln.line.t * 1e3:.2f} mm"
    if ln.range is not None:
        return f": range {_g(ln.range / MPA)} MPa ({at})"
    return f": membrane {_g(ln.sigma_m / MPA)}, membrane + bending {_g(ln.sigma_mb / MPA)} MPa ({at})"
