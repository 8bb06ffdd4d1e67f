"""The verdict: every safety factor against its requirement, decided once, here."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Check:
    """One safety factor against its requirement (``fos`` may be inf)."""

    name: str
    fos: float
    required: float

    @property
    def passed(self) -> bool:
        return bool(self.fos >= self.required)


def checks(model, static_fos: float, keys: dict, fatigue, dynamics) -> tuple[Check, ...]:
    """Every check of a run, in report order.

    Static (the smallest static check: gross and net section, FE local, and with FE the linearized
    ligament and its shakedown), each key group (and its fatigue), the critical-speed margin (when
    a drivetrain gives the operating speed), the bearing slopes against each bearing's limit, and
    fatigue. No first-cycle yield (Langer) check: on an elastic FE peak at a notch local yield is
    expected and says nothing on its own; the static checks judge yield (the linearized ligament,
    shakedown of its range) and the fatigue stage keeps Langer's number as information.
    """
    req = model.required_fos
    out = [Check("static", static_fos, req.static)]
    for name, k in keys.items():
        out.append(Check(f"key {name}", k.fos, req.key))
        if k.fatigue is not None:
            out.append(Check(f"key {name} fatigue", k.fatigue.fos, req.key))
    if dynamics is not None and dynamics.critical_ok is not None:
        out.append(Check("critical speed margin", dynamics.margin, dynamics.margin_required))
    if dynamics is not None:
        # every bearing's slope against its type's limit (Shigley Table 7-2; deep-groove ball if not given)
        out.append(Check("bearing slope", dynamics.slope_ratio[0], 1.0))
    if fatigue is not None:
        out.append(Check("fatigue", fatigue.fos, req.fatigue))
    return tuple(out)


def verdict(all_checks) -> str:
    """'pass' when every check passes, else 'fail'.

    >>> verdict([Check("static", 2.0, 1.5), Check("fatigue", float("inf"), 1.5)])
    'pass'
    """
    return "pass" if all(c.passed for c in all_checks) else "fail"
