"""Every validation rule: one line per problem naming the file and key path, exit 2, no results."""

import copy

import pytest
from helpers import base_case, run_cli, write_case

INLINE = {"name": "inline steel", "E": 207000, "nu": 0.29, "Sut": 700, "Sy": 490, "density": 7850}
DIN = {"class": "quenched and tempered", "sigma_B": 700, "sigma_S": 490, "d_B": 16}


def mutate(fn):
    d = copy.deepcopy(base_case())
    fn(d)
    return d


def _set(path, value):
    def f(d):
        node = d
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value

    return f


def _delete(path):
    def f(d):
        node = d
        for k in path[:-1]:
            node = node[k]
        del node[path[-1]]

    return f


def _add_keyseat(**kw):
    def f(d):
        d["shaft"]["keyseats"].append({"name": "second", "x": 300, "length": 40, "width": 4, "depth": 2, **kw})

    return f


# the contract's example cyclic constants (1020 HR)
CYCLIC = {"K_prime": 772, "n_prime": 0.18, "sigma_f": 896, "b": -0.12, "eps_f": 0.41, "c": -0.51}

CASES = {
    "unknown key with a hint": (_set(["supports", 0, "widht"], 20), "supports[0].widht", "did you mean 'width'"),
    "unknown top-level key": (_set(["materail"], "x"), "materail", "did you mean 'material'"),
    "missing required key": (_delete(["supports", 1, "x"]), "supports[1].x", "missing required key"),
    "missing shaft": (_delete(["shaft"]), "shaft", "missing required key"),
    "non-positive dimension": (_set(["shaft", "segments", 0, "od"], -30), "shaft.segments[0].od", "must be positive"),
    "zero length": (_set(["shaft", "segments", 0, "length"], 0), "shaft.segments[0].length", "must be positive"),
    "non-numeric dimension": (_set(["shaft", "segments", 0, "od"], "thirty"), "shaft.segments[0].od", "cannot read"),
    "wrong unit dimension": (_set(["shaft", "segments", 0, "od"], "30 N"), "shaft.segments[0].od", "is not a length"),
    "id >= od": (_set(["shaft", "segments", 0, "id"], 30), "shaft.segments[0].id", "must be smaller than od"),
    "keyseat deeper than the wall": (
        _set(["shaft", "keyseats", 0, "depth"], 3),
        "shaft.keyseats[0].depth",
        "cuts through the 3 mm wall",
    ),
    "keyseat overhangs the segment end": (
        _set(["shaft", "keyseats", 0, "x"], 590),
        "shaft.keyseats[0]",
        "outside the shaft",
    ),
    "keyseat overhangs a step": (
        lambda d: d["shaft"].update(
            segments=[{"length": 310, "od": 30, "id": 24}, {"length": 290, "od": 28, "id": 24}]
        ),
        "shaft.keyseats[0]",
        "overhangs the end of its segment",
    ),
    "overlapping keyseats": (_add_keyseat(x=320, angle=10), "shaft.keyseats[1]", "overlaps keyseat 'hub-a'"),
    "load outside the shaft": (
        _set(["cases", "drive", "loads", 0, "x"], 950),
        "cases.drive.loads[0].x",
        "950 mm lies outside the shaft (0-600 mm)",
    ),
    "support outside the shaft": (_set(["supports", 1, "x"], -5), "supports[1].x", "lies outside the shaft"),
    "fewer than two supports": (lambda d: d["supports"].pop(), "supports", "at least two supports"),
    "unknown material": (_set(["material"], "AISI 1020 as roled"), "material", "did you mean 'AISI 1020 as rolled'"),
    "unbalanced torques": (
        _delete(["cases", "coast", "loads", 1, "torque"]),
        "cases.coast.loads",
        "a torque of -20 N·m is missing",
    ),
    "fatigue cycle names a missing case": (
        _set(["fatigue", "cycle"], ["drive", "braking"]),
        "fatigue.cycle[1]",
        "no case named 'braking'",
    ),
    "bad criterion": (_set(["fatigue", "criterion"], "goodmann"), "fatigue.criterion", "did you mean 'goodman'"),
    "key names a missing keyseat": (
        _set(["keys", 0, "keyseats"], ["hub-b"]),
        "keys[0].keyseats[0]",
        "no keyseat named 'hub-b'",
    ),
    "key lower than its keyseat": (_set(["keys", 0, "height"], 2), "keys[0].height", "does not stand out"),
    "load seat moves between cases": (
        _set(["cases", "coast", "loads", 0, "x"], 320),
        "cases.coast.loads[0]",
        "a name means one hub seat",
    ),
    "force is not a pair": (
        _set(["cases", "drive", "loads", 0, "force"], [1, 2, 3]),
        "cases.drive.loads[0].force",
        "expected [Fy, Fz]",
    ),
    "reliability out of range": (_set(["reliability"], 1.5), "reliability", "must lie between"),
    "boolean where a number goes": (_set(["supports", 0, "x"], True), "supports[0].x", "expected a number"),
    "surface finish unknown": (_set(["surface"], "polished"), "surface", "is not one of"),
    "fillet without a step": (_set(["shaft", "segments", 0, "fillet"], 1), "shaft.segments[0].fillet", "no step"),
    # issue 23: the cyclic block of an inline material and the local-strain settings
    "partial cyclic block": (
        _set(["material"], {**INLINE, "cyclic": {"K_prime": 772, "n_prime": 0.18}}),
        "material.cyclic.sigma_f",
        "missing required key",
    ),
    "cyclic n' not positive": (
        _set(["material"], {**INLINE, "cyclic": {**CYCLIC, "n_prime": 0}}),
        "material.cyclic.n_prime",
        "lies between 0 and 1",
    ),
    "cyclic b not negative": (
        _set(["material"], {**INLINE, "cyclic": {**CYCLIC, "b": 0.12}}),
        "material.cyclic.b",
        "is negative",
    ),
    "cyclic c not negative": (
        _set(["material"], {**INLINE, "cyclic": {**CYCLIC, "c": 0}}),
        "material.cyclic.c",
        "is negative",
    ),
    "cyclic K' not positive": (
        _set(["material"], {**INLINE, "cyclic": {**CYCLIC, "K_prime": -772}}),
        "material.cyclic.K_prime",
        "must be positive",
    ),
    "cyclic eps_f not positive": (
        _set(["material"], {**INLINE, "cyclic": {**CYCLIC, "eps_f": 0}}),
        "material.cyclic.eps_f",
        "must be positive",
    ),
    "cyclic unknown key": (
        _set(["material"], {**INLINE, "cyclic": {**CYCLIC, "Kprime": 1}}),
        "material.cyclic.Kprime",
        "did you mean 'K_prime'",
    ),
    "unknown life method": (_set(["fatigue", "life"], "strain-life"), "fatigue.life", "is not one of"),
    "unknown damage parameter": (
        _set(["fatigue", "damage_parameter"], "swat"),
        "fatigue.damage_parameter",
        "did you mean 'swt'",
    ),
    "unknown notch rule": (_set(["fatigue", "notch_rule"], "neuberr"), "fatigue.notch_rule", "did you mean 'neuber'"),
    # DIN 743 (issue 24)
    "din743 unknown class": (
        _set(["material"], {**INLINE, "din743": {**DIN, "class": "quenched"}}),
        "material.din743.class",
        "did you mean 'quenched and tempered'",
    ),
    "din743 d_B not positive": (
        _set(["material"], {**INLINE, "din743": {**DIN, "d_B": 0}}),
        "material.din743.d_B",
        "must be positive",
    ),
    "din743 partial block": (
        _set(["material"], {**INLINE, "din743": {"class": "structural", "sigma_B": 400}}),
        "material.din743.sigma_S",
        "missing required key",
    ),
    "din743 yield above tensile": (
        _set(["material"], {**INLINE, "din743": {**DIN, "sigma_S": 800}}),
        "material.din743.sigma_S",
        "exceeds the tensile strength",
    ),
    "din743 case 3": (_set(["din743"], {"case": 3}), "din743.case", "mean-stress cases 1"),
    "din743 unknown key": (_set(["din743"], {"cases": 2}), "din743.cases", "did you mean 'case'"),
    "din743 K_V out of range": (_set(["din743"], {"K_V": 5}), "din743.K_V", "must lie between"),
    "din743 press fit of no load": (
        _set(["din743"], {"press_fits": ["hubb"]}),
        "din743.press_fits[0]",
        "did you mean 'hub'",
    ),
    "Rz not positive": (
        _set(["surface"], {"outer": {"finish": "ground", "Rz": 0}}),
        "surface.outer.Rz",
        "must be positive",
    ),
    "Rz without its finish": (
        _set(["surface"], {"outer": {"Rz": 3.2}}),
        "surface.outer.finish",
        "missing required key",
    ),
    "unknown standard": (
        _set(["fatigue", "standards"], ["shigley", "iso"]),
        "fatigue.standards[1]",
        "is not one of shigley, din743",
    ),
    "din743 without DIN data": (
        lambda d: (d.update(material="SS 304"), d["fatigue"].update(standards=["din743"])),
        "material",
        "has no DIN 743-3 data",
    ),
    "unknown bearing type": (
        _set(["supports", 1, "type"], "needle roller"),
        "supports[1].type",
        "unknown bearing type 'needle roller'",
    ),
    "sharing larger than the group's keys": (
        _set(["keys", 0, "sharing"], 2),
        "keys[0].sharing",
        "2 keys cannot share the torque of a group of 1",
    ),
    "sharing not a whole number": (_set(["keys", 0, "sharing"], 1.5), "keys[0].sharing", "a whole number from 1 to 1"),
    "hub no larger than the shaft": (
        _set(["cases", "drive", "loads", 0, "hub"], {"od": 30}),
        "cases.drive.loads[0].hub.od",
        "is not larger than the shaft's 30 mm",
    ),
    "hub without od": (
        _set(["cases", "drive", "loads", 0, "hub"], {"length": 40}),
        "cases.drive.loads[0].hub.od",
        "missing required key",
    ),
    "hub friction out of range": (
        _set(["cases", "drive", "loads", 0, "hub"], {"od": 50, "friction": 1.5}),
        "cases.drive.loads[0].hub",
        "must lie between",
    ),
    "contact key load without the hub": (
        _set(["keys", 0, "fe_torque"], "contact"),
        "keys[0].fe_torque",
        "contact needs the hub's geometry",
    ),
    # found by the fuzz suite (issue 27; tests/fuzz.py, tests/test_fuzz_corpus.py): each had raised
    # another exception (a traceback), or given a problem without a key path or on two lines
    "sigma_f below the endurance limit": (
        _set(
            ["material"],
            {
                **INLINE,
                "cyclic": {"K_prime": 772, "n_prime": 0.18, "sigma_f": 8.96e-7, "b": -0.12, "eps_f": 0.41, "c": -0.51},
            },
        ),
        "material.cyclic.sigma_f",
        "below the endurance limit S'e",
    ),  # fuzz corpus document 8243 (seed 272026)
    "integer beyond float range": (
        _set(["shaft", "segments", 0, "od"], 10**400),
        "shaft.segments[0].od",
        "expected a finite number, got an integer of 401 digits",
    ),
    "NaN where a number goes": (_set(["supports", 0, "x"], float("nan")), "supports[0].x", "expected a finite number"),
    "empty string where a number goes": (_set(["supports", 0, "x"], ""), "supports[0].x", "no number in it"),
    "a blank key": (_set([""], 1), "''", "unknown key"),
    "a key with a line break": (_set(["shaft", "new\nline"], 1), "shaft.new\\nline", "unknown key"),
    "segment od far below the largest": (
        lambda d: d["shaft"].update(segments=[{"length": 400, "od": 30, "id": 24}, {"length": 200, "od": 0.5}]),
        "shaft.segments[1].od",
        "less than 1/50 of the largest",
    ),
    "fillet below 0.01 mm": (
        _set(["shaft", "keyseats", 0, "fillet"], 0.001),
        "shaft.keyseats[0].fillet",
        "below 0.01 mm",
    ),
    "fatigue.sn material without a table": (
        _set(["fatigue", "sn"], "material"),
        "fatigue.sn",
        "AISI 1020 as rolled has none",
    ),
    # a vanishing stiffness or section (the beam's slopes grow as 1/(E·I)): Hypothesis drew E = 1.3e-264 MPa
    # (bearing slopes 3.3e266 rad); E typed in GPa where MPa goes; od or a wall below what a shaft can be
    "E vanishingly small": (_set(["material"], {**INLINE, "E": 1.3e-264}), "material.E", "implausibly small"),
    "E given in GPa": (_set(["material"], {**INLINE, "E": 207}), "material.E", "implausibly small"),
    "Sut/E beyond the uniform material law": (
        _set(["material"], {**INLINE, "E": 45000}),
        "material.E",
        "beyond the uniform material law",
    ),
    "od below 1 mm": (
        lambda d: d["shaft"].update(segments=[{"length": 600, "od": 0.03}]),
        "shaft.segments[0].od",
        "below 1 mm",
    ),
    "wall below 0.01 mm": (_set(["shaft", "segments", 0, "id"], 29.995), "shaft.segments[0].id", "below 0.01 mm"),
    "geometry file name with a NUL byte": (_set(["shaft"], "geom\x00.yaml"), "shaft", "not found"),
    "geometry file name too long": (_set(["shaft"], "g" * 5000), "shaft", "not found"),
}


@pytest.mark.parametrize("name", list(CASES))
def test_rule(name, tmp_path, capsys):
    fn, path, text = CASES[name]
    f = write_case(tmp_path, mutate(fn))
    out = tmp_path / "out"
    rc = run_cli(["check", f, "--no-fe", "--out", out])
    err = capsys.readouterr().err
    assert rc == 2
    assert "Traceback" not in err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    hit = [ln for ln in lines if f": {path}" in ln and text in ln]
    assert hit, f"no line naming {path!r} with {text!r} in:\n{err}"
    assert f.name in hit[0]  # names the file
    assert not out.exists()  # no results written


def _write_raw(tmp_path, text):
    p = tmp_path / "raw.yaml"
    p.write_text(text)
    return p


def test_yaml_syntax_error(tmp_path, capsys):
    f = _write_raw(tmp_path, "name: x\nsupports: [a, b\n")
    assert run_cli(["check", f, "--no-fe", "--out", tmp_path / "o"]) == 2
    err = capsys.readouterr().err
    assert "raw.yaml" in err and "YAML syntax error" in err and "line" in err


def test_empty_file(tmp_path, capsys):
    f = _write_raw(tmp_path, "# nothing here\n")
    assert run_cli(["check", f, "--no-fe", "--out", tmp_path / "o"]) == 2
    assert "raw.yaml: the file is empty" in capsys.readouterr().err


def test_duplicate_key(tmp_path, capsys):
    f = _write_raw(tmp_path, "name: a\nname: b\n")
    assert run_cli(["check", f, "--no-fe"]) == 2
    assert "duplicate key 'name' (line 2)" in capsys.readouterr().err


def test_missing_file(tmp_path, capsys):
    assert run_cli(["check", tmp_path / "nope.yaml", "--no-fe"]) == 2
    assert "nope.yaml: file not found" in capsys.readouterr().err


def test_problem_in_geometry_file_names_that_file(tmp_path, capsys):
    g = tmp_path / "geom.yaml"
    g.write_text("segments:\n  - {length: 600, od: 30, id: 31}\n")
    d = base_case(shaft=str(g))
    d.pop("keys")
    f = write_case(tmp_path, d)
    assert run_cli(["check", f, "--no-fe"]) == 2
    err = capsys.readouterr().err
    assert "geom.yaml: segments[0].id: bore 31 mm must be smaller than od 30 mm" in err


def test_every_problem_reported_at_once(tmp_path, capsys):
    d = base_case()
    d["supports"][0]["x"] = 900
    d["cases"]["drive"]["loads"][0]["x"] = "abc"
    f = write_case(tmp_path, d)
    assert run_cli(["check", f, "--no-fe"]) == 2
    err = capsys.readouterr().err
    assert "supports[0].x" in err and "cases.drive.loads[0].x" in err


def test_units_in_strings_are_converted(tmp_path):
    # 600 mm = 23.622 in; a string with a unit must give the same model as the bare number
    from shaftfem.io.loadcase import load_model

    d = base_case()
    d["shaft"]["segments"][0]["length"] = f"{600 / 25.4} in"
    d["cases"]["drive"]["loads"][0]["torque"] = "885.0746 lbf*in"  # 100 N·m = 885.0746 lbf·in
    d["cases"]["drive"]["loads"][1]["torque"] = -100
    m = load_model(write_case(tmp_path, d))
    assert m.shaft.length == pytest.approx(0.6, rel=1e-12)
    assert m.cases["drive"].loads[0].torque == pytest.approx(100.0, rel=1e-6)


def test_usage_error_exits_2(capsys):
    assert run_cli(["check"]) == 2
    assert "Traceback" not in capsys.readouterr().err
