"""Small builders shared by the tests."""

from __future__ import annotations

import json
from pathlib import Path

import yaml
from conftest import GEOMETRY

from shaftfem.cli.commands import main


def run_cli(args: list[str], capsys=None) -> int:
    try:
        return main([str(a) for a in args])
    except SystemExit as e:  # argparse usage errors
        return int(e.code)


def check_json(loadcase: Path, tmp_path: Path, extra=()) -> tuple[int, dict]:
    """Run `shaftfem check --no-fe` and return (exit code, results dict)."""
    out = tmp_path / "out"
    js = tmp_path / "r.json"
    rc = run_cli(["check", loadcase, "--no-fe", "--no-report", "--quiet", "--out", out, "--json", js, *extra])
    return rc, json.loads(js.read_text()) if js.exists() else None


def write_case(tmp_path: Path, data: dict, name: str = "case.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


def base_case(**over) -> dict:
    """A small valid load case: 600 mm 30/24 tube, two bearings, one keyed hub, two cases."""
    d = {
        "name": "test shaft",
        "shaft": {
            "segments": [{"length": 600, "od": 30, "id": 24}],
            "keyseats": [
                {
                    "name": "hub-a",
                    "x": 300,
                    "length": 40,
                    "width": 4,
                    "depth": 2,
                    "profile": "end-milled",
                    "fillet": 0.2,
                }
            ],
        },
        "material": "AISI 1020 as rolled",
        "supports": [{"name": "A", "x": 100, "width": 20}, {"name": "B", "x": 500, "width": 20, "axial": True}],
        "cases": {
            "drive": {
                "loads": [
                    {"name": "hub", "x": 300, "width": 40, "force": [-1000, 200], "torque": 100},
                    {"name": "wheel", "x": 600, "width": 30, "torque": -100},
                ]
            },
            "coast": {
                "loads": [
                    {"name": "hub", "x": 300, "width": 40, "force": [-500, 0], "torque": 20},
                    {"name": "wheel", "x": 600, "width": 30, "torque": -20},
                ]
            },
        },
        "keys": [{"name": "hub key", "keyseats": ["hub-a"], "height": 4, "material": "SS 304"}],
        "fatigue": {"cycle": ["drive", "coast"], "rotating": True, "criterion": "goodman"},
        "required_fos": {"static": 1.5, "fatigue": 1.5, "key": 1.5},
    }
    d.update(over)
    return d


GEOM = GEOMETRY


# ------------------------------------------------------------------ the vehicle path from raw sections
def vehicle_sections(raw_vehicle, raw_drivetrain, base):
    """(Vehicle, Drivetrain, problems [(key path, message)]) of raw ``vehicle:``/``drivetrain:`` mappings,
    read by the load-case file's Reader (shaftfem.io.vehicle)."""
    from shaftfem.io.reader import Reader
    from shaftfem.io.vehicle import read_sections

    r = Reader("")
    v, d = read_sections(raw_vehicle, raw_drivetrain, r, base)
    return v, d, [(p.path, p.message) for p in r.problems]


def load_dict(ld) -> dict:
    """A generated Load in the load-case file's form and units (mm, N, N·m), for assertions."""
    out = {"name": ld.name, "x": ld.x * 1e3, "width": ld.width * 1e3, "force": [ld.Fy, ld.Fz], "torque": ld.torque}
    if ld.Fx:
        out["axial"] = ld.Fx
    return out


def generate(raw_vehicle, raw_drivetrain, base):
    """(Vehicle, Drivetrain, {case: CaseLoads with .loads as load_dict}, notes, problems)."""
    from dataclasses import replace

    from shaftfem.loads.vehicle import generate as gen

    v, d, problems = vehicle_sections(raw_vehicle, raw_drivetrain, base)
    if problems:
        return v, d, {}, [], problems
    cases, notes, problems = gen(v, d)
    return v, d, {n: replace(c, loads=[load_dict(ld) for ld in c.loads]) for n, c in cases.items()}, notes, problems


def generate_cases(raw_vehicle, raw_drivetrain, base):
    """({case: {"description", "loads": [load_dict]}}, notes, problems), the old raw form."""
    _, _, cases, notes, problems = generate(raw_vehicle, raw_drivetrain, base)
    return {n: {"description": c.description, "loads": c.loads} for n, c in cases.items()}, notes, problems
