"""Section 3.6, stiffness and critical speed: the critical speeds, the margin and the bearing slopes."""

from __future__ import annotations

from shaftfem.output.fmt import f_g, f_mm, mm, shown
from shaftfem.output.results import Result, dynamics_json
from shaftfem.reporting.layout import Doc


def dynamics_section(doc: Doc, result: Result) -> None:
    """3.6: the critical speeds, the operating margin and the largest bearing slope against its
    limit."""
    d = result.dynamics
    if d is None:
        return
    dj = dynamics_json(d)  # the speeds in rpm (at 0.1 rpm) and the method, as results.json gives them
    doc.heading("3.6 Stiffness and critical speed", 2)
    rows = [
        ("first critical speed", f"{f_g(dj['first_critical_speed_rpm'], 6)} rpm ({dj['method']})"),
        ("Rayleigh estimate", f"{f_g(dj['rayleigh_critical_speed_rpm'], 6)} rpm"),
    ]
    if dj["max_operating_speed_rpm"] is not None:
        ok = d.critical_ok
        rows.append(
            (
                "max operating speed",
                f"{f_g(dj['max_operating_speed_rpm'], 6)} rpm, margin "
                f"{f_g(shown(d.margin), 3)} (required {f_g(d.margin_required)})"
                + ("" if ok is None else ("  pass" if ok else "  FAIL")),
            )
        )
    else:
        rows.append(("max operating speed", "not given: critical-speed margin not checked"))
    ms, mcase, msup = d.max_slope
    rows.append(
        (
            "max bearing slope",
            f"{f_g(shown(ms), 4)} rad at {msup}, case '{mcase}'; limit "
            f"{f_g(d.slope_limit)} rad ({d.slope_limit_source})" + ("  pass" if d.slope_ok else "  EXCEEDED"),
        )
    )
    if d.masses:
        rows.append(
            ("mounted masses", ", ".join(f"{name} {f_g(kg)} kg at {f_mm(mm(x))} mm" for name, x, kg in d.masses))
        )
    doc.kv(rows, size=7.5, key_w=1.45)
