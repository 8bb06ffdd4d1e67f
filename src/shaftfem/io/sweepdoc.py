"""Design documents of a sweep: the load-case file with its shaft inlined and values set at key paths.

``--vary PATH=START:STOP:STEP`` (STOP included when the steps land on it) or ``PATH=v1,v2,...``;
PATH is a key path of the load-case file as the error messages name them
(``shaft.segments[0].od``, ``keys[0].height``, ``cases.braking.loads[1].torque``), in the file's
units (a bare number is mm, N, N·m, MPa as the file reads it); ``od`` and ``id`` alone set every
segment's diameter. A design's identity is the SHA-256 of its resolved document (with the FE
settings and the shaftfem version): the cache key that lets an interrupted sweep resume.
"""

from __future__ import annotations

import copy
import csv
import hashlib
import itertools
import json
import math
import re
from pathlib import Path

from shaftfem._version import __version__
from shaftfem.io.atomic import OutputSet, atomic_write
from shaftfem.io.reader import named_file
from shaftfem.io.yamlfile import read_yaml
from shaftfem.model import InputError, Problem

MAX_VALUES = 1000  # values of one --vary (a sweep of more is a typo in STEP)
MAX_DESIGNS = 10_000  # designs of one sweep, all --vary combined

_STEP = re.compile(r"^\s*([-+0-9.eE]+)\s*:\s*([-+0-9.eE]+)\s*:\s*([-+0-9.eE]+)\s*$")
_TOKEN = re.compile(r"([^.\[\]]+)|\[(\d+)\]")
_PATH = re.compile(r"[A-Za-z_][\w-]*(\[\d+\])*(\.[A-Za-z_][\w-]*(\[\d+\])*)*")


def parse_vary(spec: str) -> tuple[str, list[float]]:
    """``PATH=START:STOP:STEP`` or ``PATH=v1,v2,...`` -> (PATH, values).

    >>> parse_vary("od=30:34:2")
    ('od', [30.0, 32.0, 34.0])
    >>> parse_vary("shaft.segments[0].id=24, 25")
    ('shaft.segments[0].id', [24.0, 25.0])
    """
    if "=" not in spec:
        raise ValueError(f"--vary {spec!r}: expected PATH=START:STOP:STEP or PATH=v1,v2,...")
    path, rhs = (s.strip() for s in spec.split("=", 1))
    if not _PATH.fullmatch(path):
        raise ValueError(f"--vary {spec!r}: {path!r} is not a key path (e.g. shaft.segments[0].od, od, id)")
    m = _STEP.match(rhs)
    try:
        if m:
            a, b, h = (float(g) for g in m.groups())
            if not all(math.isfinite(v) for v in (a, b, h)) or h <= 0 or b < a:
                raise ValueError
            steps = (b - a) / h
            if not math.isfinite(steps) or steps + 1 > MAX_VALUES:
                raise ValueError(f"--vary {spec!r}: {steps + 1:.3g} values; at most {MAX_VALUES} per path")
            vals = [a + i * h for i in range(int(steps + 1e-9) + 1)]
        else:
            vals = [float(v) for v in rhs.split(",") if v.strip()]
    except ValueError as e:
        if str(e).startswith("--vary"):
            raise
        raise ValueError(f"--vary {spec!r}: values must be numbers, START <= STOP and STEP > 0") from None
    if not vals:
        raise ValueError(f"--vary {spec!r}: no values")
    if not all(math.isfinite(v) for v in vals):
        raise ValueError(f"--vary {spec!r}: values must be finite numbers")
    if len(vals) > MAX_VALUES:
        raise ValueError(f"--vary {spec!r}: {len(vals)} values; at most {MAX_VALUES} per path")
    return path, [round(v, 12) for v in vals]


def _tokens(path: str) -> list:
    out = []
    for part in path.split("."):
        for name, idx in _TOKEN.findall(part):
            out.append(name if name else int(idx))
    return out


def _shown(toks: list) -> str:
    return "".join(f"[{t}]" if isinstance(t, int) else (f".{t}" if i else t) for i, t in enumerate(toks))


def set_path(doc: dict, path: str, value: float) -> None:
    """Set ``value`` at ``path`` in a resolved document; ``od``/``id`` set every segment's. KeyError
    (with the path) if the path does not name a number of the document."""
    if path in ("od", "id"):
        for seg in doc["shaft"]["segments"]:
            seg[path] = value
        return
    toks = _tokens(path)
    node = doc
    for k, t in enumerate(toks[:-1]):
        try:
            node = node[t]
        except (KeyError, IndexError, TypeError):
            raise KeyError(f"{path}: the load-case file has no {_shown(toks[: k + 1])}") from None
    last = toks[-1]
    try:
        old = node[last]
    except (KeyError, IndexError, TypeError):
        raise KeyError(f"{path}: no such key in the load-case file") from None
    if (
        isinstance(old, bool)
        or not isinstance(old, (int, float, str))
        or (isinstance(old, str) and not re.match(r"^\s*[-+0-9.]", old))
    ):
        raise KeyError(f"{path}: not a number in the load-case file (it is {old!r})")
    node[last] = value


def resolved(path: Path) -> dict:
    """The load-case file as data, its shaft file inlined (so a design is one self-contained document)."""
    doc = read_yaml(path, path.name)
    if not isinstance(doc, dict):
        raise InputError([Problem(path.name, "", "expected a mapping at the top level")])
    if isinstance(doc.get("shaft"), str):
        g = named_file(path.parent, doc["shaft"])
        doc["shaft"] = read_yaml(g, g.name) if g is not None else doc["shaft"]
    return doc


def designs(path: Path, varies: list[tuple[str, list[float]]]) -> list[tuple[dict, dict]]:
    """Every combination of the varied values: (values {PATH: value}, document). KeyError for a path
    the file does not have (checked once, on the first design); ValueError for more than
    MAX_DESIGNS combinations."""
    total = math.prod(len(v) for _, v in varies)
    if total > MAX_DESIGNS:
        raise ValueError(f"--vary: {total} combinations; a sweep runs at most {MAX_DESIGNS} designs")
    base = resolved(path)
    out = []
    for combo in itertools.product(*[v for _, v in varies]):
        doc = copy.deepcopy(base)
        values = {}
        for (p, _), v in zip(varies, combo):
            set_path(doc, p, v)
            values[p] = v
        out.append((values, doc))
    return out


def design_hash(doc: dict, fe: bool, mesh: str) -> str:
    """SHA-256 of the design's resolved document, the FE settings and the shaftfem version."""
    blob = json.dumps(
        {"doc": doc, "fe": fe, "mesh": mesh if fe else None, "version": __version__}, sort_keys=True, default=str
    )
    return hashlib.sha256(blob.encode()).hexdigest()


def read_cached(cache: Path, h: str) -> dict | None:
    p = cache / f"{h}.json"
    if not p.is_file():
        return None
    try:
        return json.loads(p.read_text())
    except (OSError, ValueError):
        return None  # a half-written file of a killed sweep: run it again


def write_cached(cache: Path, h: str, row: dict) -> None:
    """Written to a temporary name and renamed (io.atomic), so a killed sweep never leaves half a row."""
    atomic_write(cache / f"{h}.json", json.dumps(row, indent=1))


SWEEP_FILES = ("sweep.csv", "pareto.pdf", "pareto.png")  # the set beside sweep.json (io.atomic's legacy)


def write_outputs(outputs: OutputSet, rows: list[dict], meta: dict) -> tuple[Path, Path]:
    """Stage sweep.csv (one flat row per design) in ``outputs`` and publish it with sweep.json
    ({"rows": [...]}, the sweep's settings and ``run``: the set's id and files, io.atomic), the
    record, last; whatever else was staged (the Pareto plot) is published with them. Returns
    the final (sweep.json, sweep.csv)."""
    paths = list(dict.fromkeys(p for r in rows for p in r["values"]))
    cols = paths + [
        "verdict",
        "fos_static",
        "fos_fatigue",
        "fos_key",
        "din743_S_D",
        "din743_S_F",
        "governing_ratio",
        "life_cycles",
        "life_method",
        "mass_kg",
        "max_deflection_mm",
        "governed_by",
        "error",
        "hash",
    ]
    with outputs.path("sweep.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(cols)
        for r in rows:
            f = r.get("fos") or {}
            dn = r.get("din743") or {}
            w.writerow(
                [r["values"].get(p) for p in paths]
                + [
                    r.get("verdict"),
                    f.get("static"),
                    f.get("fatigue"),
                    f.get("key"),
                    dn.get("S_D"),
                    dn.get("S_F"),
                    r.get("governing_ratio"),
                    r.get("life_cycles"),
                    r.get("life_method"),
                    r.get("mass_kg"),
                    r.get("max_deflection_mm"),
                    r.get("governed_by"),
                    r.get("error"),
                    r.get("hash"),
                ]
            )
    record = {**meta, "rows": rows, "run": {"id": outputs.run_id, "files": outputs.manifest()}}
    outputs.commit(json.dumps(record, indent=1))
    return outputs.final("sweep.json"), outputs.final("sweep.csv")
