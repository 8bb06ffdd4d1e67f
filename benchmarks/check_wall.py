"""The whole `shaftfem check` of a load case against a baseline commit, in one run.

    python benchmarks/check_wall.py [loadcase.yaml] [--baseline REF] [--pairs N] [--mesh PRESET]

Runs ``python -m shaftfem check <case> --out <fresh folder> --quiet`` as a child process,
the baseline's code (REF checked out into a temporary git worktree, run through PYTHONPATH)
and this tree's code in interleaved pairs, baseline first, so that both see the same host.
Before every run it states the host's other load: the CPU the rest of the machine used in
the second before (from /proc/stat, in cores), the load average, and the time of a fixed
3M-step Python loop (0.23 s on the project machine when it is quiet). Prints each run's wall
time, CPU of the process tree (user + system, children included), peak resident memory of the
check's process (the largest of its tree: the children fork from it with less), and the
numbers the check found (verdict, static and fatigue FOS: the two codes must agree), then the
median and best of each side and the target (issue 13: 25 s wall and 2.5 GB at the default
mesh, 40 s at the fine one). Memory in GB of 10^9 bytes.
Without ``--baseline`` only this tree's code runs.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# issue 13's targets of the whole check: wall s, peak GB (None: no target)
TARGETS = {"default": (25.0, 2.5), "fine": (40.0, None)}


def busy_cores(seconds: float = 1.0) -> float:
    """Cores the whole machine kept busy over ``seconds`` (from /proc/stat; NaN elsewhere)."""

    def sample():
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
        return sum(v), v[3] + v[4]  # total, idle + iowait

    try:
        t0, i0 = sample()
        time.sleep(seconds)
        t1, i1 = sample()
    except OSError:
        return float("nan")
    return (os.cpu_count() or 1) * (1 - (i1 - i0) / max(t1 - t0, 1))


def loop_s() -> float:
    """Wall time of a fixed 3M-step Python loop: the speed one core gives now."""
    t = time.perf_counter()
    s = 0
    for i in range(3_000_000):
        s += i
    return time.perf_counter() - t


def host() -> dict:
    return {
        "other_cores_busy": round(busy_cores(), 2),
        "loadavg_1min": round(os.getloadavg()[0], 2),
        "loop_s": round(loop_s(), 3),
    }


def run_check(src: Path, case: Path, mesh: str, out: Path) -> dict:
    """One check in a child process with ``src`` first on its path; wall, CPU, peak RSS, numbers."""
    env = dict(os.environ, PYTHONPATH=str(src))
    cmd = [sys.executable, "-m", "shaftfem", "check", str(case), "--out", str(out), "--quiet", "--mesh", mesh]
    out.mkdir(parents=True)
    with open(out / "stderr.txt", "w+") as err:  # a file, not a pipe: a long traceback cannot block
        t = time.perf_counter()
        p = subprocess.Popen(cmd, env=env, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=err)
        _, status, ru = os.wait4(p.pid, 0)  # wall, and the tree's CPU and peak memory
        wall = time.perf_counter() - t
        p.returncode = os.waitstatus_to_exitcode(status)
        if p.returncode not in (0, 1):  # 1: the check ran and its verdict is fail
            err.seek(0)
            raise SystemExit(f"check failed ({p.returncode}) with {src}:\n{err.read()}")
    res = json.loads((out / "results.json").read_text())
    fos = {name: c["fos"] for name, c in res.get("checks", {}).items()}
    return {
        "wall_s": wall,
        "cpu_s": ru.ru_utime + ru.ru_stime,
        "rss_GB": ru.ru_maxrss * 1024 / 1e9,
        "verdict": res.get("verdict"),
        "static_fos": fos.get("static"),
        "fatigue_fos": fos.get("fatigue"),
        "fe_s": res.get("timings_s", {}).get("fe_total"),
    }


def which(src: Path) -> str:
    """The shaftfem package a child with ``src`` on PYTHONPATH imports (checked: not this tree's by mistake)."""
    out = subprocess.run(
        [sys.executable, "-c", "import shaftfem; print(shaftfem.__file__)"],
        check=True,
        env=dict(os.environ, PYTHONPATH=str(src)),
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    return out.stdout.strip()


def describe(ref: str) -> str:
    return subprocess.run(
        ["git", "-C", str(ROOT), "log", "-1", "--format=%h %s", ref], check=True, capture_output=True, text=True
    ).stdout.strip()[:72]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default=str(ROOT / "loadcases" / "cvt_rear_axle.yaml"))
    ap.add_argument("--baseline", help="git ref of the baseline (omitted: this tree only)")
    ap.add_argument("--pairs", type=int, default=3)
    ap.add_argument("--mesh", default="default", choices=("coarse", "default", "fine", "converged"))
    args = ap.parse_args(argv)
    case = Path(args.case).resolve()
    tmp = Path(tempfile.mkdtemp(prefix="shaftfem-checkwall-"))
    sides = [("this tree", ROOT / "src")]
    wt = tmp / "baseline"
    try:
        if args.baseline:
            made = subprocess.run(
                ["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(wt), args.baseline],
                capture_output=True,
                text=True,
            )
            if made.returncode:
                raise SystemExit(f"--baseline {args.baseline}: {made.stderr.strip().splitlines()[-1]}")
            sides.insert(0, (f"baseline {describe(args.baseline)}", wt / "src"))
        for name, src in sides:
            got = Path(which(src)).resolve()
            if not got.is_relative_to(src.resolve()):
                raise SystemExit(f"{name}: PYTHONPATH={src} imports {got}")
        print(
            f"machine: {os.cpu_count()} cores, Python {sys.version.split()[0]}; case {case.name}, "
            f"mesh {args.mesh}; {args.pairs} interleaved pairs"
        )
        for name, _ in sides:
            print(f"  {name}")
        runs = {name: [] for name, _ in sides}
        for i in range(args.pairs):
            for name, src in sides:
                h = host()
                r = run_check(src, case, args.mesh, tmp / f"out-{i}-{len(runs[name])}-{name[:4]}")
                runs[name].append(r)
                print(
                    f"pair {i + 1} {name[:40]:40s} wall {r['wall_s']:6.2f} s  CPU {r['cpu_s']:6.1f} s  "
                    f"peak {r['rss_GB']:.2f} GB  FE {r['fe_s'] or 0:5.1f} s | {r['verdict']} static "
                    f"{r['static_fos']:.4g} fatigue {r['fatigue_fos']:.4g} | other load "
                    f"{h['other_cores_busy']:.2f} cores, loadavg {h['loadavg_1min']}, loop {h['loop_s']} s",
                    flush=True,
                )
        for name, rs in runs.items():
            walls = [r["wall_s"] for r in rs]
            rss = max(r["rss_GB"] for r in rs)
            print(
                f"{name[:40]:40s} wall median {statistics.median(walls):.2f} s, best {min(walls):.2f} s; "
                f"peak {rss:.2f} GB"
            )
        if args.mesh in TARGETS:
            t_s, t_gb = TARGETS[args.mesh]
            walls = [r["wall_s"] for r in runs["this tree"]]
            rss = max(r["rss_GB"] for r in runs["this tree"])
            met = statistics.median(walls) <= t_s and (t_gb is None or rss <= t_gb)
            print(
                f"target {t_s:g} s wall"
                + (f" and {t_gb:g} GB" if t_gb else "")
                + f" (median of this tree's runs): {'met' if met else 'not met'}"
            )
        if len(runs) == 2:
            a, b = runs.values()
            ratio = statistics.median(r["wall_s"] for r in a) / statistics.median(r["wall_s"] for r in b)
            same = all(
                (x["verdict"], x["static_fos"], x["fatigue_fos"]) == (y["verdict"], y["static_fos"], y["fatigue_fos"])
                for x, y in zip(a, b)
            )
            print(f"ratio baseline/this tree {ratio:.3f}; verdict and FOS identical: {same}")
    finally:
        if wt.exists():
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(wt)], check=False)
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
