"""`shaftfem sweep LOADCASE.yaml --vary PATH=START:STOP:STEP [--vary PATH=v1,v2,...]`: a design sweep.

Registered by :mod:`shaftfem.cli.commands`. Exit status: 0 once the sweep ran (designs that fail
their checks or cannot be built are rows with their verdict or error), 2 for bad input or usage
(the base file, a --vary spec, a key path the file does not have: one line each, nothing written).
"""

from __future__ import annotations

import sys
from pathlib import Path

import shaftfem.api as api
from shaftfem.cli.common import EXIT_INPUT, EXIT_OK, Progress, interrupt_note, load_or_report


def add_parser(sub) -> None:
    p = sub.add_parser("sweep", help="every combination of varied inputs, one task each on Dask")
    p.add_argument("file", type=Path, help="load-case YAML (the base design)")
    p.add_argument(
        "--vary",
        action="append",
        required=True,
        metavar="PATH=START:STOP:STEP|PATH=v1,v2",
        help="a key path of the file (shaft.segments[0].od, keys[0].height, od, id) and its values",
    )
    p.add_argument("--fe", action="store_true", help="include the 3D FE stage in every design")
    p.add_argument("--mesh", choices=("coarse", "default", "fine"), default="default", help="mesh preset with --fe")
    g = p.add_mutually_exclusive_group()
    g.add_argument(
        "--workers", type=int, help="LocalCluster workers (default: cores that fit in memory; 1 = in this process)"
    )
    g.add_argument("--scheduler", help="address of a running dask.distributed scheduler (tcp://host:8786)")
    p.add_argument("--out", type=Path, help="output folder (default reports/<stem>-sweep/)")
    p.add_argument("--write-designs", action="store_true", help="also write each design's results.json")
    p.add_argument("--quiet", action="store_true", help="no progress messages")
    p.set_defaults(run=cmd_sweep)


def cmd_sweep(args) -> int:
    if load_or_report(args.file) is None:  # the base design must be valid itself
        return EXIT_INPUT
    if args.workers is not None and args.workers < 1:
        print("shaftfem sweep: --workers must be 1 or more", file=sys.stderr)
        return EXIT_INPUT
    try:
        api.sweep_plan(args.file, args.vary)
    except (ValueError, KeyError) as e:
        print(f"shaftfem sweep: {e.args[0]}", file=sys.stderr)
        return EXIT_INPUT
    out = args.out or Path("reports") / f"{args.file.stem}-sweep"
    rep = api.sweep_and_report(
        args.file,
        args.vary,
        out,
        fe=args.fe,
        mesh=args.mesh,
        workers=args.workers,
        scheduler=args.scheduler,
        write_designs=args.write_designs,
        progress=Progress(args.quiet),
        command=f"shaftfem sweep {args.file}",
        on_open=lambda outs: interrupt_note(lambda: _resume_note(out)),
    )
    res, best = rep.result, rep.lightest
    print(_table(res.rows, rep.pareto))
    print("")
    print(
        "lightest feasible design: "
        + (
            "none passes"
            if best is None
            else ", ".join(f"{p} = {v:g}" for p, v in best["values"].items())
            + f" ({best['mass_kg']:g} kg, governing {best['governing_check']}"
            f" at {best['governing_ratio']:g} × required)"
        )
    )
    print(
        f"sweep: {len(res.rows)} designs ({res.reused} reused, {res.computed} run; {res.workers}); "
        f"{rep.files['json']}, {rep.files['csv']}, {rep.files['pareto']}"
    )
    return EXIT_OK


def _resume_note(out: Path) -> str:
    """What an interrupted sweep leaves: its finished designs, cached for the same command."""
    n = len(list((out / "cache").glob("*.json"))) if (out / "cache").is_dir() else 0
    return (
        f"{n} finished design{'s' if n != 1 else ''} cached in {out / 'cache'}: the same command resumes "
        f"from {'them' if n != 1 else 'it'}"
    )


def _table(rows: list, front: list) -> str:
    paths = list(rows[0]["values"])
    din = any(r.get("din743") for r in rows)  # DIN 743 beside Shigley: its S_D and S_F columns
    head = (
        "  ".join(f"{p:>14s}" for p in paths)
        + f"  {'verdict':>7s} {'static':>7s} {'fatigue':>7s} {'key':>7s} "
        + (f"{'S_D':>7s} {'S_F':>7s} " if din else "")
        + f"{'mass kg':>8s}  governed by / error"
    )
    lines = [head]
    for i, r in enumerate(rows):
        f = r.get("fos") or {}

        def g(v):
            return f"{v:>7.3g}" if isinstance(v, (int, float)) else f"{str(v or '-'):>7s}"

        tail = r["error"] or (r.get("governed_by") or "") + ("  (Pareto)" if i in front else "")
        dn = r.get("din743") or {}
        lines.append(
            "  ".join(f"{r['values'][p]:>14g}" for p in paths) + f"  {str(r.get('verdict') or '-'):>7s} "
            f"{g(f.get('static'))} {g(f.get('fatigue'))} {g(f.get('key'))} "
            + (f"{g(dn.get('S_D'))} {g(dn.get('S_F'))} " if din else "")
            + f"{g(r.get('mass_kg')):>8s}  {tail}"
        )
    return "\n".join(lines)
