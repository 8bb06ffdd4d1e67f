"""Generated input documents for the fuzz tests: every input kind, mutated (issue 27).

One generator serves both the Hypothesis properties (tests/test_properties.py: ``st.randoms()``
drives it, so failures shrink) and the seeded corpus of the slow suite (tests/test_fuzz_corpus.py:
``random.Random(seed)``): :func:`document` returns a load-case document and the files beside it
(a geometry file, a duty CSV series), built from a seed of :data:`SEEDS`, each mutated by
:data:`MUTATIONS`, with blocks from :data:`BLOCKS` (one generator per optional input block: a new
block of the input is one entry there) and leaves from :func:`leaf` (NaN, inf, huge and negative
numbers, unit strings of every kind, unicode names, wrong types, deep nesting). Shared
sub-structures become YAML anchors and aliases when the document is written (:func:`write`);
:func:`yaml_text_mutation` adds text-level cases (tags, bombs, duplicate keys, broken syntax).

:func:`outcome` is the property: ``shaftfem.load`` either raises ``InputError`` whose every
problem is one line naming the file and a key path (or a file-level problem: syntax, size,
aliases), or gives a model that ``shaftfem.check(fe=False)`` runs to a verdict whose results
are valid JSON (no NaN); any other exception fails the test.
"""

from __future__ import annotations

import copy
import json
import math
import re
from pathlib import Path

import yaml
from conftest import GEOMETRY, LOADCASES

import shaftfem
from shaftfem.model import InputError

# ------------------------------------------------------------------------------ leaves
UNITS = {
    "length": ["mm", "in", "m", "ft", "um", "cm"],
    "force": ["N", "kN", "lbf"],
    "torque": ["N*m", "lbf*in", "kN*m"],
    "stress": ["MPa", "ksi", "GPa", "psi", "Pa"],
    "mass": ["kg", "lb", "g"],
    "speed": ["km/h", "mph", "m/s"],
    "angle": ["deg", "rad"],
    "angular_speed": ["rpm", "rad/s"],
    "power": ["kW", "hp", "W"],
    "density": ["kg/m**3", "g/cm**3"],
    "weird": [
        "degC",
        "delta_degC",
        "%",
        "dimensionless",
        "mm**2",
        "1/mm",
        "m/s**2",
        "N/mm",
        "furlong",
        "parsec",
        "",
        "  ",
        "mm mm",
    ],
}
NUMBER_TEXT = [
    "12",
    "0",
    "-0",
    "-3.5",
    "1e3",
    "1.0e400",
    "1e-400",
    "nan",
    "inf",
    "-inf",
    "3/32",
    "1/0",
    "0x10",
    "1_000",
    "½",
    "٣",
    "1,5",
    "9**9**9",
    "2**64",
    "(1+2)",
    "1e308*10",
    ".",
    "e5",
    "+-1",
]
NAMES = [
    "a",
    "x" * 300,
    "",
    " ",
    "  padded  ",
    "ключ",
    "軸受け",
    "عمود",
    "🚀 hub",
    "a/b",
    "../../etc",
    "$x_1^2$",
    "\\frac{a}{b}",
    "100%",
    "{braces}",
    "tab\there",
    "new\nline",
    "nul\x00byte",
    "ZWJ\u200d",
    "\u202eRTL",
    "drive",
    "coast",
    "hub",
    "wheel",
    "A",
    "B",
    "hub-a",
    "null",
    "true",
    "1e3",
    "~",
]
HUGE_INTS = [10**30, -(10**30), 10**400, 2**63, -(2**63) - 1]
FLOATS = [math.nan, math.inf, -math.inf, 0.0, -0.0, 1e308, -1e308, 5e-324, 1e-12, 1.5, -1.5, 0.999999999, 1e15]


def unit_string(r) -> str:
    """A number and a unit, or text that is almost one."""
    kind = r.choice(list(UNITS))
    num = r.choice(
        NUMBER_TEXT + [f"{r.uniform(-1e3, 1e3):.6g}", f"{r.uniform(0, 1e6):g}", f"{r.expovariate(1e-2):.3e}"]
    )
    sep = r.choice([" ", "", "  ", "\t", "*"])
    return f"{num}{sep}{r.choice(UNITS[kind])}"


def leaf(r, depth: int = 0):
    """A value of any kind a YAML file can hold, biased to the troublesome ones."""
    k = r.randrange(12)
    if k == 0:
        return None
    if k == 1:
        return r.choice([True, False])
    if k == 2:
        return r.choice([r.randint(-5, 5), r.randint(-(10**6), 10**6), *HUGE_INTS])
    if k == 3:
        return r.choice(FLOATS + [r.uniform(-1e4, 1e4), r.expovariate(1e-3)])
    if k in (4, 5):
        return unit_string(r)
    if k == 6:
        return r.choice(NAMES)
    if k == 7 and depth < 3:
        return [leaf(r, depth + 1) for _ in range(r.randrange(4))]
    if k == 8 and depth < 3:
        return {r.choice(NAMES + ["x", "od", "name", "case"]): leaf(r, depth + 1) for _ in range(r.randrange(3))}
    if k == 9:
        return deep(r, r.randrange(1, 90))
    if k == 10:
        return r.choice(["", "yes", "no", "on", "2024-01-01", "0o17", "-.inf", ".nan"])
    return r.uniform(-1e3, 1e3)


def deep(r, levels: int):
    """A value nested ``levels`` deep in lists and mappings (a file's nesting limit is 64)."""
    v = r.choice([1, "x", None])
    for _ in range(levels):
        v = [v] if r.random() < 0.5 else {"k": v}
    return v


# ------------------------------------------------------------------------------ blocks
def material_block(r):
    """A library name (exact, other case, a typo) or an inline material, sometimes with its S-N table."""
    if r.random() < 0.4:
        return r.choice(["AISI 1020 as rolled", "aisi 1045 cd", "AISI 1020 as roled", "SS 304", "Unobtainium", ""])
    m = {
        "name": r.choice(NAMES[:8]),
        "E": r.choice([200000, "200 GPa", 0, -1, 2e12, "29e3 ksi"]),
        "nu": r.choice([0.29, 0.5, -0.1, 0.0, "0.3"]),
        "Sut": r.choice([441, "64 ksi", 1e-3, 0]),
        "Sy": r.choice([262, 500, "38 ksi", 441]),
        "density": r.choice([7850, "7.85 g/cm**3", 0, -1]),
    }
    if r.random() < 0.3:
        m["sn_curve"] = {
            "cycles": r.choice([[1e3, 1e6], [1e6, 1e3], [1, 2, 3], []]),
            "amplitude": r.choice([[300, 150], [150, 300], ["300 MPa", "150 MPa"], [0, 0]]),
        }
    if r.random() < 0.2:
        m["group"] = r.choice(["steel", "cast iron", "aluminium", "wood"])
    if r.random() < 0.3:
        m["cyclic"] = cyclic_block(r)
    if r.random() < 0.3:
        m["din743"] = din743_material_block(r)
    return m


def cyclic_block(r):
    """material.cyclic (issue 23): the stable cyclic curve and strain-life constants, some out of range."""
    c = {
        "K_prime": r.choice([772, "772 MPa", 0, -5]),
        "n_prime": r.choice([0.18, 0, 1, 1.5]),
        "sigma_f": r.choice([896, "130 ksi", 0]),
        "b": r.choice([-0.12, 0, -1.5, 0.1]),
        "eps_f": r.choice([0.41, 0, 20, "0.4"]),
        "c": r.choice([-0.51, 0, -2.5]),
    }
    for k in r.sample(list(c), r.randrange(0, 2)):
        del c[k]
    return c


def din743_material_block(r):
    """material.din743 (issue 24): DIN 743-3 class and strengths at the reference diameter."""
    d = {
        "class": r.choice(["structural", "quenched and tempered", "case hardening", "nitriding", "annealed"]),
        "sigma_B": r.choice([700, "100 ksi", 0, 200]),
        "sigma_S": r.choice([490, 800, "-1 MPa"]),
        "d_B": r.choice([16, 0, 600, "0.63 in"]),
    }
    for k in r.sample(list(d), r.randrange(0, 2)):
        del d[k]
    return d


def din743_block(r, d):
    """din743: {case, d_eff, K_V, hard_surface, press_fits} (issue 24)."""
    hubs = [
        ld.get("name")
        for c in (d.get("cases") or {}).values()
        if isinstance(c, dict)
        for ld in (c.get("loads") or [])
        if isinstance(ld, dict)
    ] or ["hub"]
    out = {}
    for k, vals in (
        ("case", [1, 2, 3, "2", True]),
        ("d_eff", [30, 0, 600, "1.2 in"]),
        ("K_V", [1.0, 0.5, 3.5]),
        ("hard_surface", [False, True, "no"]),
        ("press_fits", [hubs[:1], ["nope"], "hub", []]),
    ):
        if r.random() < 0.5:
            out[k] = r.choice(vals)
    return out


def finish_spec(r):
    """A finish name, or {finish, Rz} (Rz µm, issue 24)."""
    if r.random() < 0.6:
        return r.choice(["ground", "machined", "cold-drawn", "hot-rolled", "as-forged", "polished", "mirror"])
    spec = {"finish": r.choice(["ground", "machined", "hot-rolled", "glass"])}
    if r.random() < 0.8:
        spec["Rz"] = r.choice([1.0, 6.3, 0, -1, 2000, "6.3 um", "0.001 mm", "1 m"])
    return spec


def surface_block(r):
    if r.random() < 0.5:
        return finish_spec(r)
    return {k: finish_spec(r) for k in r.sample(["outer", "bore", "keyseat", "flank"], r.randrange(1, 4))}


def fatigue_block(r, cases):
    f = {
        "cycle": r.choice(["all", list(cases)[:2], [r.choice(NAMES)], [], "all cases"]),
        "rotating": r.choice([True, False, "yes"]),
        "criterion": r.choice(["goodman", "gerber", "soderberg", "asme-elliptic", "goodmann"]),
    }
    for k, vals in (
        ("design_life", [1e6, 0, -1, 1e13, "1e6"]),
        ("kd", [1.0, 0.0, 2.0]),
        ("kf", [1.0, 0.5, 1.5]),
        ("temperature", [20, -300, 700, "20 degC"]),
        ("sn", ["shigley", "material", "ansys-structural-steel", "nope"]),
        ("notch", ["gradient", "neuber", "full", "sharp"]),
        # issue 23 (local strain) and 24 (DIN 743)
        ("life", ["auto", "stress-life", "local-strain", "forever"]),
        ("damage_parameter", ["swt", "morrow", "smith"]),
        ("notch_rule", ["neuber", "glinka", "extended-neuber", "kuhn"]),
        ("standards", [["shigley", "din743"], ["din743"], ["shigley", "shigley"], "din743", [], ["fkm"]]),
    ):
        if r.random() < 0.3:
            f[k] = r.choice(vals)
    return f


def duty_block(r, cases):
    d = {"block": r.choice(["lap", "", "ラップ", 3]), "miner": r.choice(["haibach", "elementary", "palmgren"])}
    if r.random() < 0.3:
        d["distance_km"] = r.choice([1.2, 0, -1, "1.2 km"])
    if r.random() < 0.3:
        d["duration_h"] = r.choice([0.02, 0, math.inf])
    if r.random() < 0.75:
        d["events"] = [
            {
                "case": r.choice(list(cases) + [r.choice(NAMES)]),
                "revolutions": r.choice([10, 1e3, 0, -5, math.nan, "12", 1e300]),
            }
            for _ in range(r.randrange(0, 6))
        ]
    else:
        d["series"] = r.choice(["series.csv", "missing.csv", 12, ""])
    return d


def series_csv(r, cases) -> str:
    """A duty time series: header time_s, rpm, w:<case> columns, rows (sometimes broken)."""
    cols = ["time_s", "rpm"] + [f"w:{c}" for c in list(cases)[:2]]
    if r.random() < 0.2:
        cols = r.sample(cols + ["w:nope", "extra", ""], r.randrange(1, len(cols) + 2))
    rows, t = [cols], 0.0
    for _ in range(r.randrange(0, 12)):
        t += r.choice([0.5, 1.0, 0.0, -1.0])
        row = [t, r.choice([600, 0, -10, 3000]), *[r.choice([1, 0, 0.5, -1]) for _ in cols[2:]]]
        if r.random() < 0.1:
            row[r.randrange(len(row))] = r.choice(["nan", "inf", "x", "", "1e400"])
        if r.random() < 0.05:
            row = row[:-1]
        rows.append(row)
    return "\n".join(",".join(str(v) for v in row) for row in rows) + "\n"


def supports_block(r, L):
    n = r.choice([0, 1, 2, 2, 2, 3])
    out = []
    for i in range(n):
        s = {"name": r.choice([f"S{i}", "A", "A"]), "x": r.choice([0.1 * L, 0.9 * L, 0.5 * L, -5, L + 1, "50 mm"])}
        if r.random() < 0.4:
            s["width"] = r.choice([20, 0, -1, "1 in"])
        if r.random() < 0.3:
            s["type"] = r.choice(["deep-groove ball", "self-aligning ball", "cylindrical roller", "magic"])
        if r.random() < 0.2:
            s["axial"] = r.choice([True, "true", 1])
        out.append(s)
    return out


def keys_block(r, seats):
    out = []
    for i in range(r.randrange(0, 3)):
        k = {
            "name": r.choice([f"key {i}", "κλειδί", ""]),
            "keyseats": r.choice([seats[:1], seats, ["nope"], [], "hub-a"]),
            "material": r.choice(["SS 304", "AISI 1020 as rolled", "pixie dust"]),
        }
        for q, vals in (
            ("height", [4, 2, 0, "0.2 in"]),
            ("standard", ["DIN 6885 A", "DIN 6885 Z"]),
            ("sharing", [1, 2, 0, 1.5, True]),
            ("form", ["A", "B", "Q"]),
            ("fe_torque", ["flank", "seat", "x"]),
            ("hub_depth", [1.5, -1]),
            ("width", [4, 5]),
            ("t1", [2, 2.5]),
        ):
            if r.random() < (0.8 if q == "height" else 0.2):
                k[q] = r.choice(vals)
        out.append(k)
    return out


def required_fos_block(r):
    return {
        k: r.choice([1.5, 0.1, 200, "2", None])
        for k in r.sample(["static", "fatigue", "key", "life"], r.randrange(0, 4))
    }


def vehicle_sections(r):
    """The jackshaft's vehicle and drivetrain sections (shipped), a few values changed."""
    d = copy.deepcopy(VEHICLE_SEED)
    sec = {"vehicle": d["vehicle"], "drivetrain": d["drivetrain"]}
    for _ in range(r.randrange(0, 4)):
        mutate_once(sec, r)
    return sec


# key -> (generator(r, doc) of a value for that top-level key): one entry per optional input block
BLOCKS = {
    "material": lambda r, d: material_block(r),
    "surface": lambda r, d: surface_block(r),
    "reliability": lambda r, d: r.choice([0.99, 0.5, 1.0, 0.4, "0.9", 0.999999]),
    "fatigue": lambda r, d: fatigue_block(r, _cases(d)),
    "duty": lambda r, d: duty_block(r, _cases(d)),
    "supports": lambda r, d: supports_block(r, _length(d)),
    "keys": lambda r, d: keys_block(r, _seats(d)),
    "required_fos": lambda r, d: required_fos_block(r),
    "notes": lambda r, d: r.choice([["a note"], "text", [1, None]]),
    "din743": din743_block,
}


def _cases(d) -> list:
    c = d.get("cases")
    return list(c) if isinstance(c, dict) and c else ["drive"]


def _length(d) -> float:
    try:
        return float(sum(s["length"] for s in d["shaft"]["segments"]))
    except (KeyError, TypeError, ValueError):
        return 600.0


def _seats(d) -> list:
    try:
        return [k["name"] for k in d["shaft"]["keyseats"]] or ["hub-a"]
    except (KeyError, TypeError):
        return ["hub-a"]


# ------------------------------------------------------------------------------ seeds
def _tiny() -> dict:
    """One plain tube, two bearings, one case: the cheapest valid check."""
    return {
        "name": "tiny",
        "shaft": {"segments": [{"length": 400, "od": 30, "id": 20}]},
        "material": "AISI 1020 as rolled",
        "supports": [{"name": "A", "x": 50}, {"name": "B", "x": 350}],
        "cases": {
            "drive": {
                "loads": [
                    {"name": "hub", "x": 200, "force": [-800, 100], "torque": 60},
                    {"name": "wheel", "x": 400, "torque": -60},
                ]
            }
        },
    }


def _base() -> dict:
    from helpers import base_case

    d = base_case()
    d["cases"].pop("coast")
    d["fatigue"]["cycle"] = ["drive"]
    return d


def _stepped() -> dict:
    d = _tiny()
    d["shaft"] = {
        "segments": [
            {"length": 100, "od": 25},
            {"length": 200, "od": 32, "fillet": 1.0},
            {"length": 100, "od": 25, "fillet": 1.0},
        ],
        "keyseats": [{"name": "k", "x": 200, "length": 30, "width": 10, "depth": 5, "fillet": 0.4}],
    }
    d["keys"] = [{"name": "kk", "keyseats": ["k"], "standard": "DIN 6885 A", "material": "SS 304"}]
    return d


def _with_duty() -> dict:
    d = _tiny()
    d["duty"] = {"block": "lap", "events": [{"case": "drive", "revolutions": 100}], "distance_km": 1.0}
    return d


def _with_series() -> dict:
    d = _tiny()
    d["duty"] = {"block": "log", "series": "series.csv"}
    return d


def _with_geometry_file() -> dict:
    d = _tiny()
    d["shaft"] = "geom.yaml"
    return d


def _din743() -> dict:
    """DIN 743 beside Shigley on a library steel with DIN 743-3 data, the local-strain life on."""
    d = _stepped()
    d["material"] = "C45"
    d["fatigue"] = {"standards": ["shigley", "din743"], "life": "auto"}
    d["din743"] = {"case": 2}
    d["surface"] = {"outer": {"finish": "ground", "Rz": 1.0}, "keyseat": "machined"}
    return d


def _local_strain() -> dict:
    """The local-strain life forced, on an inline material with its cyclic constants."""
    d = _base()
    d["material"] = {
        "name": "1020 HR",
        "E": 203000,
        "nu": 0.29,
        "Sut": 441,
        "Sy": 262,
        "density": 7850,
        "cyclic": {"K_prime": 772, "n_prime": 0.18, "sigma_f": 896, "b": -0.12, "eps_f": 0.41, "c": -0.51},
    }
    d["fatigue"].update(life="local-strain", damage_parameter="swt", notch_rule="neuber")
    return d


def _vehicle() -> dict:
    d = copy.deepcopy(VEHICLE_SEED)
    d["vehicle"]["cases"] = {"acceleration": d["vehicle"]["cases"]["acceleration"]}
    d["fatigue"] = {"cycle": "all"}
    return d


VEHICLE_SEED = yaml.safe_load((LOADCASES / "jackshaft_vehicle.yaml").read_text())
VEHICLE_SEED["shaft"] = str(GEOMETRY / "jackshaft.yaml")
GEOM_TEXT = {"segments": [{"length": 400, "od": 30, "id": 20}]}
SEEDS = {
    "tiny": _tiny,
    "base": _base,
    "stepped": _stepped,
    "duty": _with_duty,
    "series": _with_series,
    "geometry file": _with_geometry_file,
    "vehicle": _vehicle,
    "din743": _din743,
    "local strain": _local_strain,
}


# ------------------------------------------------------------------------------ mutations
def _paths(node, prefix=(), above=frozenset()):
    """Every key path of ``node``; a structure shared into itself is not entered again."""
    yield prefix
    if id(node) in above or len(prefix) > 100:
        return
    inside = above | {id(node)}
    if isinstance(node, dict):
        for k, v in list(node.items()):
            yield from _paths(v, prefix + (k,), inside)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, prefix + (i,), inside)


def _contains(node, target) -> bool:
    """Whether ``target`` (by identity) is ``node`` or inside it."""
    stack, seen = [node], set()
    while stack:
        n = stack.pop()
        if n is target:
            return True
        if id(n) in seen:
            continue
        seen.add(id(n))
        stack.extend(n.values() if isinstance(n, dict) else n if isinstance(n, list) else ())
    return False


def _at(doc, path):
    node = doc
    for k in path:
        node = node[k]
    return node


def _numbers(doc):
    return [p for p in _paths(doc) if p and isinstance(_at(doc, p), (int, float)) and not isinstance(_at(doc, p), bool)]


def mutate_once(doc: dict, r) -> None:
    """One change at a random place of ``doc`` (in place)."""
    paths = [p for p in _paths(doc) if p]
    if not paths:
        return
    op = r.randrange(11)
    p = r.choice(paths)
    parent = _at(doc, p[:-1])
    if op == 0:  # a value of another kind
        parent[p[-1]] = leaf(r)
    elif op == 1 and isinstance(parent, dict):  # a key missing
        del parent[p[-1]]
    elif op == 2 and isinstance(parent, dict):  # a key that is not one
        parent[r.choice(NAMES + ["widht", "od ", "Cases"])] = leaf(r)
    elif op == 3 and _numbers(doc):  # a number with a unit, of this or another dimension
        q = r.choice(_numbers(doc))
        _at(doc, q[:-1])[q[-1]] = unit_string(r)
    elif op == 4 and _numbers(doc):  # a number scaled out of its range
        q = r.choice(_numbers(doc))
        v = _at(doc, q)
        try:
            _at(doc, q[:-1])[q[-1]] = v * r.choice([0, -1, 1e-9, 1e9, 1e300, 1 + 1e-12])
        except OverflowError:
            _at(doc, q[:-1])[q[-1]] = math.inf
    elif op == 5:  # one object in two places: a YAML anchor and alias
        q = r.choice(paths)
        target = _at(doc, q)
        if q[: len(p)] != p and p[: len(q)] != q and not _contains(target, parent):
            parent[p[-1]] = target
    elif op == 6:  # nested deep
        parent[p[-1]] = deep(r, r.randrange(1, 80)) if r.random() < 0.5 else [parent[p[-1]]]
    elif op == 7:  # a whole block generated
        key = r.choice(list(BLOCKS))
        doc[key] = BLOCKS[key](r, doc)
    elif op == 8 and isinstance(_at(doc, p), list):  # lists emptied, doubled, reversed
        lst = _at(doc, p)
        parent[p[-1]] = r.choice([[], lst + lst, lst[::-1], lst[:1]])
    elif op == 9:  # a name changed: references break, unicode comes in
        names = [q for q in paths if q[-1] == "name" or q[-1] == "case"]
        if names:
            q = r.choice(names)
            _at(doc, q[:-1])[q[-1]] = r.choice(NAMES)
        elif isinstance(doc.get("cases"), dict) and doc["cases"]:
            c = r.choice(list(doc["cases"]))
            doc["cases"][r.choice(NAMES)] = doc["cases"].pop(c)
    elif op == 10 and "vehicle" not in doc and r.random() < 0.3:
        doc.update(vehicle_sections(r))  # loads from the vehicle too
        if r.random() < 0.5:
            doc.pop("cases", None)


def document(r, max_mutations: int = 4, seeds=None, min_mutations: int = 0) -> tuple[dict, dict]:
    """(document, {file name: text} of the files beside it) from a seed (one of ``seeds``,
    default any of :data:`SEEDS`), mutated min..max times."""
    name = r.choice(list(seeds or SEEDS))
    doc = SEEDS[name]()
    for _ in range(r.randrange(min_mutations, max_mutations + 1)):
        mutate_once(doc, r)
    files = {}
    if isinstance(doc.get("duty"), dict) and doc["duty"].get("series") == "series.csv":
        files["series.csv"] = series_csv(r, _cases(doc))
    if doc.get("shaft") == "geom.yaml":
        g = copy.deepcopy(GEOM_TEXT)
        for _ in range(r.randrange(0, 3)):
            mutate_once(g, r)
        files["geom.yaml"] = dump(g)
    return doc, files


def vary_spec(r, doc) -> str:
    """A --vary specification: a key path of the document (or not), values as a range or a
    list, some of them not numbers or far too many."""
    nums = [p for p in _numbers(doc)]
    if nums and r.random() < 0.7:
        p = r.choice(nums)
        path = "".join(f"[{k}]" if isinstance(k, int) else (f".{k}" if i else str(k)) for i, k in enumerate(p))
    else:
        path = r.choice(
            [
                "od",
                "id",
                "shaft.segments[0].od",
                "shaft.segments[9].od",
                "keys[0].height",
                "nope",
                "a..b",
                "[0]",
                "",
                "cases.drive.loads[0].torque",
                "ключ",
                "od[",
                "x y",
            ]
        )
    rhs = r.choice(
        [
            f"{r.uniform(10, 40):.3g}:{r.uniform(10, 40):.3g}:{r.choice([1, 0.5, 0, -1, 1e-9])}",
            ",".join(
                r.choice(["30", "32", "nan", "inf", "1e400", "", "x", "-1", "0", "1 in"])
                for _ in range(r.randrange(1, 4))
            ),
            "0:1e9:1e-9",
            "",
            ":",
            "1:2:3:4",
        ]
    )
    return f"{path}{r.choice(['=', '=', ' = ', ':'])}{rhs}"


# ------------------------------------------------------------------------------ YAML text
Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def dump(doc) -> str:
    """YAML text of ``doc``; shared objects become anchors and aliases."""
    return yaml.dump(doc, Dumper=Dumper, allow_unicode=True, sort_keys=False)


BOMB = "lol: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{c}: &{c} [{', '.join(['*' + p] * 10)}]\n" for p, c in zip("abcdefgh", "bcdefghi")
)


def yaml_text_mutation(text: str, r) -> str:
    """The document's text broken at the YAML level."""
    k = r.randrange(10)
    if k == 0:
        return text + BOMB  # billion laughs
    if k == 1:
        return text + "evil: !!python/object/apply:os.system ['true']\n"
    if k == 2:
        return text.replace("name:", "name: &n [*n]\nx:", 1) if "name:" in text else text + "r: &r [*r]\n"
    if k == 3:
        lines = text.splitlines(keepends=True)
        return "".join(lines + lines[:1])  # a duplicate key
    if k == 4:
        return text[: r.randrange(len(text) + 1)]  # cut off anywhere
    if k == 5:
        return "\t" + text  # a tab where YAML forbids it
    if k == 6:
        return text + "---\nsecond: document\n"
    if k == 7:
        return "\ufeff" + text  # a byte-order mark (allowed)
    if k == 8:
        return text + "n: " + "[" * 100 + "]" * 100 + "\n"  # nested past the limit
    return text + "big: " + "9" * 5000 + "\n"  # an integer Python will not read


def write(folder: Path, doc, files: dict, text_mutation=None) -> Path:
    """Write the document (as ``case.yaml``) and its files into ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(text, encoding="utf-8", errors="surrogatepass")
    text = dump(doc)
    if text_mutation is not None:
        text = text_mutation(text)
    p = folder / "case.yaml"
    p.write_bytes(text.encode("utf-8", errors="surrogatepass"))
    return p


# ------------------------------------------------------------------------------ the property
FILE_LEVEL = (
    "file not found",
    "cannot read",
    "the file is",
    "not UTF-8",
    "YAML syntax error",
    "YAML error",
    "refused:",
    "duplicate key",
    "expected a mapping",
)


def key_of(problem) -> str:
    """The problem's key path with indices and case names generalised (the corpus's tally)."""
    if not problem.path:
        return "(file)"
    p = re.sub(r"\[\d+\]", "[]", problem.path)
    p = re.sub(r"^cases\.[^.]+", "cases.*", p)
    p = re.sub(r"^(vehicle\.cases)\.[^.]+", r"\1.*", p)
    return ".".join(p.split(".")[:2])


def outcome(path: Path) -> tuple[str, str]:
    """("valid", verdict) or ("rejected", key path of the first problem); asserts the property
    of the module doc (any other exception propagates: a failure)."""
    try:
        model = shaftfem.load(path)
    except InputError as e:
        assert e.problems, "an InputError without problems"
        for p in e.problems:
            line = str(p)
            assert "\n" not in line and "\r" not in line, f"a problem of more than one line: {line!r}"
            assert p.file, f"a problem that does not name its file: {line!r}"
            assert p.path or p.message.startswith(FILE_LEVEL), f"a problem without a key path: {line!r}"
        return "rejected", key_of(e.problems[0])
    result = shaftfem.check(model, fe=False)
    assert result.verdict in ("pass", "fail")
    json.dumps(result.to_dict(), allow_nan=False, default=str)  # valid JSON: no NaN, no inf
    return "valid", result.verdict
