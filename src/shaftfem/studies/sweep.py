"""Design sweeps on Dask (`shaftfem sweep`): every combination of the varied inputs, one task each.

Each task runs the same pipeline as `shaftfem check` (assess.pipeline.run, the Python API's
engine) on one design document (io.sweepdoc) and returns a small row: the varied values, the
verdict, the static, fatigue and key safety factors, the governing check and its ratio to the
required FOS, life, mass, maximum deflection, what governs fatigue, the timings. FE fields stay
on the worker (``write_designs`` writes each design's results.json under ``out/designs/<hash>/``).
A design whose input is invalid or whose solve fails is a row with its error: the sweep goes on.

Engine: a ``dask.distributed`` LocalCluster (one single-threaded worker process per design at a
time, so one FE per worker) or a running scheduler's address; ``workers=1`` without a scheduler
runs in this process. Every finished row is cached under ``out/cache/<hash>.json`` (the hash of
the resolved design, FE settings and version) as it arrives, so a killed sweep resumes with the
designs it had finished.
"""

from __future__ import annotations

import math
import os
import time
from contextlib import suppress
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import shaftfem.assess.pipeline as pipeline
from shaftfem.io.loadcase import parse_model
from shaftfem.io.sweepdoc import design_hash, designs, read_cached, write_cached
from shaftfem.model import InputError, interrupts
from shaftfem.model.hooks import checkpoint
from shaftfem.output.results import Result, significant, write

FE_WORKER_GB = 4.0  # one FE check at the default mesh, with margin (CVT axle: 2.39-2.42 GB peak, benchmarks/README.md)
CF_WORKER_GB = 0.5  # a closed-form check


@dataclass
class SweepResult:
    """The rows in design order, and how many were reused from the cache or computed now."""

    rows: list
    reused: int = 0
    computed: int = 0
    workers: str = ""
    notes: list = field(default_factory=list)


def _empty_row(values: dict, h: str) -> dict:
    return {
        "values": values,
        "hash": h,
        "verdict": None,
        "fos": {"static": None, "fatigue": None, "key": None},
        "governing_check": None,
        "governing_ratio": None,
        "life_cycles": None,
        "life_method": None,
        "mass_kg": None,
        "max_deflection_mm": None,
        "governed_by": None,
        "din743": None,
        "timings_s": {},
        "error": None,
    }


def run_design(doc: dict, source: str, values: dict, fe: bool, mesh: str, h: str, write_dir: str | None = None) -> dict:
    """One design through the pipeline of `shaftfem check`; its row (module doc). Never raises for
    the design's own problems: an input error or a failing stage is the row's ``error``."""
    t0 = time.perf_counter()
    row = _empty_row(values, h)
    try:
        model = parse_model(doc, Path(source))
    except InputError as e:
        row["error"] = (
            "input: "
            + "; ".join(str(p) for p in e.problems[:3])
            + (f" (+{len(e.problems) - 3} more)" if len(e.problems) > 3 else "")
        )
        return row
    try:
        a = pipeline.run(model, fe=fe, mesh=mesh)
    except Exception as e:  # noqa: BLE001 - a design that fails is its row's error, the sweep goes on
        row["error"] = f"{type(e).__name__}: {e}"
        return row
    res = Result.of(a, Path(source)).to_dict()  # the row's numbers are the results file's
    chk = res["checks"]
    keys = [v["fos"] for k, v in chk.items() if k.startswith("key ") and not k.endswith("fatigue")]
    ratios = {
        k: (v["fos"] / v["required"] if isinstance(v["fos"], (int, float)) and v["required"] else math.inf)
        for k, v in chk.items()
    }
    gov = min(ratios, key=ratios.get)
    defl = max(float(np.max(np.hypot(cs.deflection_y, cs.deflection_z))) for cs in a.statics.cases.values())
    fat = res.get("fatigue") or {}
    row.update(
        verdict=res["verdict"],
        governing_check=gov,
        governing_ratio=significant(ratios[gov]),
        fos={
            "static": res["static"]["fos"],
            "fatigue": fat.get("fos"),
            "key": min(keys, key=lambda v: v if isinstance(v, (int, float)) else math.inf) if keys else None,
        },
        life_cycles=fat.get("life_cycles"),
        life_method=fat.get("life_method"),
        mass_kg=significant(model.shaft.volume() * model.material.density),
        max_deflection_mm=significant(defl * 1e3),
        governed_by=fat.get("governed_by"),
        din743=_din743_row(res.get("din743")),
        timings_s={
            "total": round(time.perf_counter() - t0, 3),
            **({"fe": a.timings["fe_total"]} if "fe_total" in a.timings else {}),
        },
    )
    if write_dir:
        write(res, Path(write_dir) / h / "results.json")
    return row


def _din743_row(d: dict | None) -> dict | None:
    """A row's DIN 743 numbers (results.json's din743 block): S_D and S_F over the valid rows and what
    governs them; None unless the design's fatigue.standards lists din743."""
    if d is None:
        return None
    return {
        "S_D": d["S_D"],
        "S_F": d["S_F"],
        "governed_by": d["governed_by"],
        "governs": d["governs"],
        "not_valid": sorted({v["feature"] for v in d["not_valid"]}),
    }


def default_workers(fe: bool) -> int:
    """One worker per core, as many as the memory holds (FE_WORKER_GB per FE check)."""
    import psutil  # a dependency of dask.distributed

    cores = os.cpu_count() or 1
    gb = psutil.virtual_memory().available / 2**30
    return max(1, min(cores, int(gb // (FE_WORKER_GB if fe else CF_WORKER_GB))))


def sweep(
    path: Path,
    varies: list,
    fe: bool = False,
    mesh: str = "default",
    workers: int | None = None,
    scheduler: str | None = None,
    out: Path = Path("reports/sweep"),
    write_designs: bool = False,
    progress=None,
) -> SweepResult:
    """Run every design (see the module doc); rows in the order of the Cartesian product."""
    say = progress or (lambda msg: None)
    items = designs(Path(path), varies)
    cache = Path(out) / "cache"
    wd = str(Path(out) / "designs") if write_designs else None
    rows: list = [None] * len(items)
    todo = []
    for i, (values, doc) in enumerate(items):
        h = design_hash(doc, fe, mesh)
        hit = read_cached(cache, h)
        if hit is not None:
            rows[i] = {**hit, "values": values}
        else:
            todo.append((i, values, doc, h))
    res = SweepResult(rows, reused=len(items) - len(todo))
    say(f"{len(items)} designs: {res.reused} from the cache, {len(todo)} to run")

    def done(i, row, k):
        rows[i] = row
        write_cached(cache, row["hash"], row)
        checkpoint("sweep:row")
        mark = "error" if row["error"] else row["verdict"]
        say(f"[{k}/{len(todo)}] {', '.join(f'{p}={v:g}' for p, v in row['values'].items())}: {mark}")

    if not todo:
        res.workers = "none needed"
    elif scheduler is None and (workers or default_workers(fe)) == 1:
        res.workers = "1 (in this process)"
        for k, (i, values, doc, h) in enumerate(todo, 1):
            done(i, run_design(doc, str(path), values, fe, mesh, h, wd), k)
    else:
        from dask.distributed import Client, LocalCluster, as_completed

        n = workers or default_workers(fe)
        # the worker processes ignore Ctrl-C (a terminal sends it to them too): the command stops
        # them itself, with one message (model.interrupts, cli.commands)
        with interrupts.children_ignore_sigint():
            cluster = (
                None
                if scheduler
                else LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
            )
        client = Client(scheduler) if scheduler else Client(cluster)
        res.workers = f"scheduler {scheduler}" if scheduler else f"LocalCluster, {n} workers"
        try:
            futs = {
                client.submit(
                    run_design,
                    doc,
                    str(Path(path).resolve()),
                    values,
                    fe,
                    mesh,
                    h,
                    wd,
                    key=f"shaftfem-design-{h}",
                    pure=False,
                ): (i, values, h)
                for i, values, doc, h in todo
            }
            for k, fut in enumerate(as_completed(futs), 1):
                i, values, h = futs[fut]
                try:
                    row = fut.result()
                except Exception as e:  # noqa: BLE001 - a worker lost mid-task: that design's error row
                    row = {**_empty_row(values, h), "error": f"worker: {type(e).__name__}: {e}"}
                done(i, row, k)
        finally:
            with suppress(Exception):  # after an interrupt the workers are already gone
                client.close()
            if cluster is not None:
                with suppress(Exception):
                    cluster.close()
    res.computed = len(todo)
    return res


def lightest_feasible(rows: list) -> dict | None:
    """The passing design of least mass (None if none passes)."""
    ok = [r for r in rows if r.get("verdict") == "pass" and r.get("mass_kg") is not None]
    return min(ok, key=lambda r: r["mass_kg"]) if ok else None


def pareto_front(rows: list) -> list[int]:
    """Indices of the designs no other design beats on both mass (lower) and governing ratio (higher)."""
    pts = [
        (i, r["mass_kg"], r["governing_ratio"])
        for i, r in enumerate(rows)
        if isinstance(r.get("mass_kg"), (int, float)) and isinstance(r.get("governing_ratio"), (int, float))
    ]
    return [i for i, m, g in pts if not any((m2 <= m and g2 >= g) and (m2 < m or g2 > g) for _, m2, g2 in pts)]
