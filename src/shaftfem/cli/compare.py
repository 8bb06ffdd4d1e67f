"""`shaftfem compare A.yaml B.yaml [...]`: side-by-side table and figure of designs.

Registered by :mod:`shaftfem.cli.commands` (which calls ``args.run(args)``).
Exit status (contract): 0, or 2 for bad input or usage (one line per problem, no
traceback, nothing written). A design that fails its checks is a result, not an error.

FE: off by default. A comparison is a quick what-if between designs; the 3D FE stage costs
minutes per design at the default mesh, and the closed form is what the safety factors of
the paper (and of every design card) are built on. `--fe` adds the 3D stage (with `--mesh`),
`--no-fe` is accepted for symmetry with `check`.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import shaftfem.api as api
import shaftfem.cli.common as common
from shaftfem.cli.common import EXIT_INPUT, EXIT_OK, Progress, load_or_report, outputs_note


def add_parser(sub) -> None:
    p = sub.add_parser("compare", help="compare designs side by side (table, chart, moment diagrams)")
    p.add_argument("files", nargs="+", type=Path, help="two or more load-case YAML files")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--fe", dest="fe", action="store_true", help="include the 3D FE stage (minutes per design)")
    g.add_argument("--no-fe", dest="fe", action="store_false", help="closed form only (the default)")
    p.set_defaults(fe=False)
    p.add_argument("--mesh", choices=("coarse", "default", "fine"), default="default", help="mesh preset with --fe")
    p.add_argument(
        "--out", type=Path, default=Path("reports") / "compare", help="output folder (default reports/compare/)"
    )
    p.add_argument("--format", choices=("text", "json"), default="text", help="table on stdout")
    p.add_argument("--quiet", action="store_true", help="no progress messages")
    p.add_argument("--no-remedy", action="store_true", help="skip the remedies of the failing designs")
    p.set_defaults(run=cmd_compare)


def cmd_compare(args) -> int:
    if len(args.files) < 2:
        print("shaftfem compare: give two or more load-case files", file=sys.stderr)
        return EXIT_INPUT
    models = [load_or_report(f) for f in args.files]  # every file is checked: all problems at once
    if any(m is None for m in models):
        return EXIT_INPUT
    cmp = api.compare_and_report(
        args.files,
        args.out,
        models=models,
        fe=args.fe,
        mesh=args.mesh,
        progress=Progress(args.quiet),
        remedies=common.remedies_wanted(args.no_remedy),
        command="shaftfem compare " + " ".join(map(str, args.files)),
        on_open=outputs_note,
    )
    if args.format == "json":
        print(json.dumps(cmp, indent=1))
    else:
        from shaftfem.reporting.compare import text_table

        print(text_table(cmp, color=sys.stdout.isatty()))
        print(f"\ncompare: {args.out / 'compare.pdf'}, {args.out / 'compare.json'}, {args.out / 'compare.png'}")
    return EXIT_OK
