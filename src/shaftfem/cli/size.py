"""`shaftfem size LOADCASE.yaml`: the lightest hollow section meeting the safety factors.

Exit status as `check`: 0 a section was found and its re-check passes; 1 no section meets the
targets in the search range (one line says why), or the re-check fails; 2 bad input or usage.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import shaftfem.studies.sizing as sizing
from shaftfem.cli.common import EXIT_FAIL, EXIT_INPUT, EXIT_OK, load_or_report
from shaftfem.io.atomic import atomic_write
from shaftfem.io.catalogue import load_catalogue


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("size", help="size the lightest hollow section that meets the safety factors")
    p.add_argument("file", type=Path, help="load-case YAML")
    p.add_argument("--target-fos", type=float, help="required FOS of every check (default: the file's required_fos)")
    p.add_argument(
        "--vary",
        choices=("od", "id", "both"),
        default="od",
        help="od at a fixed bore ratio K, the bore at a fixed od, or both (default od)",
    )
    p.add_argument("--k", type=float, help="bore ratio id/od held while od varies (default: the file's)")
    p.add_argument(
        "--criterion",
        choices=("von-mises", "mnst"),
        default=None,
        help="static stress: von Mises (default) or the paper's maximum-normal-stress equivalent",
    )
    p.add_argument(
        "--allowable-stress",
        type=float,
        metavar="MPA",
        help="size to this stress (the paper's '48 MPa'): static FOS Sy/stress, criterion mnst "
        "unless given, static check only unless --checks is given",
    )
    p.add_argument("--checks", help="comma-separated subset of static,fatigue,key (default all)")
    p.add_argument("--cases", help="comma-separated load cases to size for (default all)")
    p.add_argument("--od-min", type=float, metavar="MM", help="search range (default od/2)")
    p.add_argument("--od-max", type=float, metavar="MM", help="search range (default 2·od)")
    p.add_argument(
        "--min-ligament",
        type=float,
        default=0.5,
        metavar="MM",
        help="wall to leave under every keyseat floor (default 0.5 mm)",
    )
    p.add_argument(
        "--catalogue",
        nargs="?",
        const="",
        metavar="FILE",
        help="choose from stock tubes (default list: shaftfem/data/tubes.yaml)",
    )
    p.add_argument("--no-fe", action="store_true", help="re-check the result in closed form only")
    p.add_argument("--mesh", choices=("coarse", "default", "fine"), default="coarse", help="mesh of the FE re-check")
    p.add_argument("--json", type=Path, help="write the sizing result as JSON here")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(run=run)


def _fail(msg: str, code: int) -> int:
    print(f"shaftfem size: {msg}", file=sys.stderr)
    return code


def run(args) -> int:

    model = load_or_report(args.file)
    if model is None:
        return EXIT_INPUT
    checks = sizing.CHECKS
    if args.checks:
        checks = tuple(c.strip() for c in args.checks.split(",") if c.strip())
        bad = [c for c in checks if c not in sizing.CHECKS]
        if bad or not checks:
            return _fail(f"--checks: {', '.join(bad) or 'empty'} not among static, fatigue, key", EXIT_INPUT)
    criterion = args.criterion or "von-mises"
    target = args.target_fos
    if args.allowable_stress is not None:
        if args.allowable_stress <= 0:
            return _fail("--allowable-stress must be positive (MPa)", EXIT_INPUT)
        if args.target_fos is not None:
            return _fail("give --target-fos or --allowable-stress, not both", EXIT_INPUT)
        criterion = args.criterion or "mnst"
        checks = checks if args.checks else ("static",)
        target = sizing.allowable_stress_targets(model, args.allowable_stress * 1e6, checks)
    if target is not None and not isinstance(target, dict) and not target > 0:
        return _fail("--target-fos must be positive", EXIT_INPUT)
    if args.k is not None and not 0 <= args.k < 1:
        return _fail("--k must lie in [0, 1)", EXIT_INPUT)
    if args.cases:
        names = [c.strip() for c in args.cases.split(",") if c.strip()]
        missing = [c for c in names if c not in model.cases]
        if missing:
            return _fail(f"--cases: no case {', '.join(missing)} (cases: {', '.join(model.cases)})", EXIT_INPUT)
        model = sizing.only_cases(model, names)
    try:
        od0, _ = sizing.uniform_section(model)
    except sizing.SizingError as e:
        return _fail(str(e), EXIT_INPUT)
    rng = ((args.od_min or od0 * 1e3 / 2) / 1e3, (args.od_max or od0 * 1e3 * 2) / 1e3)
    if not 0 < rng[0] < rng[1]:
        return _fail("--od-min must be positive and below --od-max", EXIT_INPUT)
    catalogue = None
    if args.catalogue is not None:
        try:
            catalogue = load_catalogue(args.catalogue or None)
        except (OSError, KeyError, TypeError, ValueError) as e:
            return _fail(f"--catalogue: cannot read the tube list ({e})", EXIT_INPUT)
    try:
        res = sizing.size(
            model,
            target,
            args.vary,
            args.k,
            criterion,
            checks,
            rng,
            args.min_ligament / 1e3,
            catalogue,
            confirm_fe=not args.no_fe,
            mesh=args.mesh,
        )
    except sizing.SizingError as e:
        return _fail(f"impossible target: {e}", EXIT_FAIL)
    if args.no_fe:
        res.confirm = sizing.closed_form_confirm(model, res)
    out = sizing.to_json(res)
    out["name"] = model.name
    out["file"] = str(args.file)
    if args.json:
        atomic_write(args.json, json.dumps(out, indent=1, default=str) + "\n")
    if args.format == "json":
        print(json.dumps(out, indent=1, default=str))
    else:
        print(_text(model, res))
    return EXIT_OK if res.confirm["pass"] or sizing.partial(checks, criterion) else EXIT_FAIL


def _fmt(x) -> str:
    if x is None:
        return "n/a"
    return "inf" if math.isinf(x) else f"{x:.3g}"


def _text(model, res) -> str:
    L = [
        f"shaftfem size: {model.name}",
        f"  vary {res.vary}, criterion {res.criterion}; required: "
        + ", ".join(f"{k} {v:.4g}" for k, v in res.required.items()),
    ]
    tube = f" = stock tube {res.chosen_tube['designation']}" if res.chosen_tube else ""
    L.append(
        f"  sized section: od {res.od * 1e3:.3f} mm, id {res.id * 1e3:.3f} mm (K {res.id / res.od:.3f}){tube}, "
        f"mass {res.mass:.3f} kg"
    )
    L.append(f"  governed by {res.governing}" + (f"; limited by {res.limited_by}" if res.limited_by else ""))
    L.append("  FOS: " + ", ".join(f"{k} {_fmt(v)}" for k, v in res.fos.items()))
    L.append(
        f"  the file's section: od {res.reference_od * 1e3:.3f} / id {res.reference_id * 1e3:.3f} mm, "
        f"{res.reference_mass:.3f} kg (FOS " + ", ".join(f"{k} {_fmt(v)}" for k, v in res.reference_fos.items()) + ")"
    )
    L.append(f"  mass saving against it: {res.saving_kg:+.3f} kg ({res.saving_percent:+.1f} %)")
    for n in res.notes:
        L.append(f"  {n}")
    c = res.confirm or {}
    how = "3D FE check" if c.get("fe") else "closed-form check"
    verdict = "pass" if c.get("pass") else "FAIL"
    L.append(
        f"  re-check ({how}): {verdict} — "
        + ", ".join(f"{k} {_fmt(v['fos'])}/{v['required']:g}" for k, v in (c.get("checks") or {}).items())
    )
    if c.get("note"):
        L.append(f"  note: {c['note']}")
    return "\n".join(L)
