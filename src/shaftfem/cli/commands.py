"""Command line (contract): `shaftfem check`, `shaftfem materials`, and more. Thin by design."""

from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path

import shaftfem.api as api
import shaftfem.cli.common as common
import shaftfem.cli.compare as cli_compare
import shaftfem.cli.size as cli_size
import shaftfem.cli.sweep as cli_sweep
from shaftfem._version import __version__
from shaftfem.cli.common import (
    EXIT_CANNOT,
    EXIT_FAIL,
    EXIT_INPUT,
    EXIT_OK,
    Progress,
    interrupt_notes,
    load_or_report,
    outputs_note,
)
from shaftfem.io.materials import from_library, library_names
from shaftfem.model import InsufficientMemory, OutputError, OutputLocked, interrupts
from shaftfem.output.results import write
from shaftfem.reporting.summary import summary_text


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # usage errors are input errors: exit 2, one line, no traceback
        self.print_usage(sys.stderr)
        print(f"shaftfem: {message}", file=sys.stderr)
        raise SystemExit(EXIT_INPUT)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="shaftfem", description="Verify rotating shafts and their keys: statics, closed form, 3D FE and fatigue."
    )
    p.add_argument("--version", action="version", version=f"shaftfem {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    c = sub.add_parser("check", help="check one load-case file")
    c.add_argument("file", type=Path, help="load-case YAML")
    c.add_argument("--no-fe", action="store_true", help="skip the 3D finite-element stage")
    c.add_argument(
        "--mesh",
        choices=("coarse", "default", "fine", "converged"),
        default="default",
        help="mesh density preset; converged: the shaft on the coarse mesh and a submodel around "
        "each keyed hub and shoulder on the default mesh and two meshes refined at its fillets, each "
        "keyseat's peak and the fatigue FOS extrapolated with an error bar",
    )
    c.add_argument("--out", type=Path, help="output folder (default reports/<loadcase stem>/)")
    c.add_argument("--json", type=Path, help="also write the results JSON here")
    c.add_argument("--format", choices=("text", "json"), default="text", help="summary on stdout")
    c.add_argument("--quiet", action="store_true", help="no progress messages")
    c.add_argument("--no-report", action="store_true", help="skip the PDF report and plots")
    c.add_argument("--png", action="store_true", help="also write every plot as a 300 dpi PNG")
    c.add_argument("--open", action="store_true", help="print the command that opens the report")
    c.add_argument(
        "--no-remedy",
        action="store_true",
        help="skip the remedies (the smallest change that passes each failing check, and every check)",
    )
    sub.add_parser("materials", help="list the material library")
    cli_size.add_parser(sub)
    cli_compare.add_parser(sub)
    cli_sweep.add_parser(sub)
    return p


def main(argv=None) -> int:
    """Run one command; its exit status (cli.common: 0 pass, 1 fail, 2 bad input, 3 cannot run
    here, 130 / 143 / 129 stopped by SIGINT / SIGTERM / SIGHUP)."""
    args = _parser().parse_args(argv)
    installed = interrupts.install()
    interrupt_notes()  # none left over from an earlier command in this process
    try:
        if args.command == "check":
            return cmd_check(args)
        if args.command == "materials":
            return cmd_materials()
        return args.run(args)
    except (KeyboardInterrupt, interrupts.Terminated) as e:
        signum = getattr(e, "signum", signal.SIGINT)
        notes = interrupt_notes()
        print(
            f"shaftfem {args.command}: stopped by {signal.Signals(signum).name}"
            + (f"; {'; '.join(notes)}" if notes else ""),
            file=sys.stderr,
        )
        return interrupts.EXIT.get(int(signum), 128 + int(signum))
    except (OutputLocked, InsufficientMemory) as e:
        print(f"shaftfem {args.command}: {e}", file=sys.stderr)
        return EXIT_CANNOT
    except OutputError as e:  # --out names a file, or a folder this user cannot write
        print(f"shaftfem {args.command}: {e}", file=sys.stderr)
        return EXIT_INPUT
    finally:
        if installed:
            interrupts.restore()


def _stop_children() -> None:
    """Kill this process's children (the report's and STL's forks, a sweep's Dask workers) the
    moment a signal stops the run: they only write into its staging folder or cache, which
    the unwinding removes or keeps, and must not outlive it. Not multiprocessing's resource
    tracker: it cleans up after this process and ends with it. Dask's shutdown warnings are muted."""
    import logging

    import psutil

    logging.getLogger("distributed").setLevel(logging.CRITICAL)
    procs = []
    for p in psutil.Process().children(recursive=True):
        try:
            if not any("resource_tracker" in a or "semaphore_tracker" in a for a in p.cmdline()):
                procs.append(p)
        except psutil.Error:
            pass
    for p in procs:
        try:
            p.kill()
        except psutil.Error:
            pass
    psutil.wait_procs(procs, timeout=2.0)


interrupts.on_stop(_stop_children)


def cmd_check(args) -> int:
    model = load_or_report(args.file)
    if model is None:
        return EXIT_INPUT
    out = args.out or Path("reports") / args.file.stem
    # the folder is locked from the start (a second check on it is refused at once); every file is
    # published with results.json last (io.atomic)
    result = api.check_and_report(
        model,
        out,
        fe=not args.no_fe,
        mesh=args.mesh,
        pdf=not args.no_report,
        png=args.png,
        progress=Progress(args.quiet),
        command=f"shaftfem check {args.file}",
        on_open=outputs_note,
        remedies=common.remedies_wanted(args.no_remedy),
    )
    result.source = args.file
    res = result.to_dict()
    if args.json:
        write(res, args.json)
    if args.format == "json":
        print(json.dumps(res, indent=1, default=str))
    else:
        print(summary_text(result, color=sys.stdout.isatty()))
        print(f"results: {out / 'results.json'}")
    if args.open:
        _open_hint(out / ("results.json" if args.no_report else "report.pdf"), args.format == "json")
    return EXIT_OK if result.verdict == "pass" else EXIT_FAIL


def _open_hint(path: Path, to_stderr: bool) -> None:
    """One line: how to open the output on this platform (stdout stays pure JSON with --format json)."""
    opener = {"darwin": "open", "win32": 'start ""'}.get(sys.platform, "xdg-open")
    print(f"open: {opener} {path.resolve()}", file=sys.stderr if to_stderr else sys.stdout)


def cmd_materials() -> int:
    print(f"{'name':28s} {'E GPa':>7s} {'nu':>5s} {'Sut MPa':>8s} {'Sy MPa':>7s} {'kg/m3':>6s}")
    for n in library_names():
        m = from_library(n)
        print(f"{n:28s} {m.E / 1e9:7.1f} {m.nu:5.3f} {m.Sut / 1e6:8.1f} {m.Sy / 1e6:7.1f} {m.density:6.0f}")
        print(
            f"    strength basis: {m.basis}"
            + (
                f" (specified minimum Sut {m.minimum[0] / 1e6:g}, Sy {m.minimum[1] / 1e6:g} MPa: {m.minimum_source})"
                if m.minimum
                else ""
            )
        )
        for prop, src in m.sources.items():
            print(f"    {prop}: {src}")
        if m.din743 is not None:
            d = m.din743
            print(
                f"    DIN 743: {d.cls}, sigma_B {d.sigma_B / 1e6:g} MPa, sigma_S {d.sigma_S / 1e6:g} MPa at "
                f"d_B {d.d_B * 1e3:g} mm ({d.source})"
            )
    return EXIT_OK


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
