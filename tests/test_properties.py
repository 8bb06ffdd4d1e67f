"""Property tests: equilibrium on random valid shafts, no traceback on random malformed input of any kind."""

import copy
import math
import os
from pathlib import Path

import numpy as np
import pytest
from conftest import examples
from helpers import base_case
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from shaftfem.assess import pipeline
from shaftfem.beam.statics import solve_statics
from shaftfem.io.loadcase import parse_model
from shaftfem.model.errors import InputError

FAKE = Path("prop.yaml")


@st.composite
def valid_models(draw):
    nseg = draw(st.integers(1, 4))
    segs = []
    for _ in range(nseg):
        od = draw(st.floats(15, 60))
        segs.append({"length": draw(st.floats(30, 400)), "od": od, "id": draw(st.floats(0, 0.85)) * od})
    L = sum(s["length"] for s in segs)
    xs = st.floats(0, L)
    nsup = draw(st.integers(2, 4))
    sup_x = sorted(draw(st.lists(xs, min_size=nsup, max_size=nsup, unique_by=lambda v: round(v, 3))))
    if min(b - a for a, b in zip(sup_x, sup_x[1:])) < 1.0:
        sup_x = [L * (i + 0.5) / nsup for i in range(nsup)]
    supports = [{"name": f"S{i}", "x": x} for i, x in enumerate(sup_x)]
    nload = draw(st.integers(1, 5))
    force = st.floats(-5000, 5000)
    loads = [
        {
            "name": f"L{i}",
            "x": draw(xs),
            "force": [draw(force), draw(force)],
            "torque": draw(st.floats(-500, 500)),
            "axial": draw(st.floats(-1000, 1000)),
        }
        for i in range(nload)
    ]
    loads.append({"name": "react", "x": draw(xs), "torque": -sum(ld["torque"] for ld in loads)})
    return {
        "shaft": {"segments": segs},
        "material": "AISI 1045 CD",
        "supports": supports,
        "cases": {"c": {"loads": loads}},
    }


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(valid_models())
def test_equilibrium(data):
    m = parse_model(data, FAKE)
    cs = solve_statics(m).cases["c"]
    F = [(f.x, f.Fx, f.Fy, f.Fz, f.T) for f in cs.forces]  # applied loads and reactions
    scale_F = max(abs(v) for f in F for v in f[1:4]) or 1.0
    scale_M = scale_F * m.shaft.length
    for k in (1, 2, 3):
        assert abs(sum(f[k] for f in F)) <= 1e-9 * scale_F
    assert abs(sum(f[2] * f[0] for f in F)) <= 1e-9 * scale_M  # Σ Fy·x about x = 0
    assert abs(sum(f[3] * f[0] for f in F)) <= 1e-9 * scale_M
    end = cs.at(m.shaft.length, +1)  # nothing is left over past the right end
    assert abs(end.Mz) <= 1e-9 * scale_M and abs(end.My) <= 1e-9 * scale_M
    assert abs(end.Vy) <= 1e-9 * scale_F and abs(end.T) <= 1e-9 * max(1.0, max(abs(f[4]) for f in F))
    assert all(math.isfinite(v) for v in cs.deflection_y)


LEAVES = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=True),
    st.text(max_size=12),
    st.lists(st.integers(), max_size=3),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
)


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, prefix + (i,))


@st.composite
def malformed(draw):
    d = copy.deepcopy(base_case())
    for _ in range(draw(st.integers(1, 4))):
        paths = [p for p in _paths(d) if p]
        p = draw(st.sampled_from(paths))
        node = d
        for k in p[:-1]:
            node = node[k]
        if draw(st.booleans()) and isinstance(node, dict):
            del node[p[-1]]
        else:
            node[p[-1]] = draw(LEAVES)
    return d


# 300 examples in the full run; 100 in the fast one (the full run's seeded corpus, tests/test_fuzz_corpus.py,
# mutates the same base case's keys in 10 000 more documents)
@settings(
    max_examples=int(os.environ.get("SHAFTFEM_FUZZ", examples(300, 100))),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(malformed())
def test_malformed_input_never_crashes(data):
    try:
        m = parse_model(data, FAKE)
    except InputError as e:
        assert e.problems and all(str(p) for p in e.problems)
        return
    pipeline.run(m, fe=False)  # a mutation that stayed valid must run through


@settings(max_examples=100, deadline=None)
@given(st.one_of(st.none(), st.integers(), st.text(), st.lists(st.integers())))
def test_non_mapping_top_level(data):
    try:
        parse_model(data, FAKE)
    except InputError:
        return
    raise AssertionError("a non-mapping file was accepted")


# ------------------------------------------------------------------------------ issue 27: every input kind
# The generators are tests/fuzz.py's (shared with the seeded 10 000-document corpus of
# tests/test_fuzz_corpus.py); Hypothesis drives them through st.randoms(), so a failure shrinks
# to few, small draws. Each property: a valid result, or InputError naming a key path.
import tempfile  # noqa: E402

import fuzz  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

from shaftfem.io.sweepdoc import designs, parse_vary  # noqa: E402
from shaftfem.io.units import DIMENSIONS, UnitProblem, to_si  # noqa: E402
from shaftfem.io.yamlfile import read_yaml  # noqa: E402

N = int(os.environ.get("SHAFTFEM_FUZZ_KIND", 60))
KIND = settings(max_examples=N, deadline=None, suppress_health_check=[HealthCheck.too_slow])
RANDOMS = st.randoms(use_true_random=False, note_method_calls=False)


def _through_load(rnd, seeds, text=False):
    with tempfile.TemporaryDirectory(prefix="shaftfem-fuzz-") as d, threadpool_limits(1):
        doc, files = fuzz.document(rnd, seeds=seeds)
        mutation = (lambda t: fuzz.yaml_text_mutation(t, rnd)) if text else None
        return fuzz.outcome(fuzz.write(Path(d), doc, files, mutation))


@KIND
@given(RANDOMS)
def test_fuzzed_load_cases_give_a_result_or_a_key_path(rnd):
    """Load-case files (tubes, a stepped solid shaft with a DIN key, a keyed tube), mutated: leaves of
    every kind (NaN, inf, integers of 400 digits, unit strings, unicode names), keys missing or
    unknown, blocks replaced by generated ones, shared objects (YAML aliases), deep nesting."""
    _through_load(rnd, ("tiny", "base", "stepped"))


@KIND
@given(RANDOMS)
def test_fuzzed_shaft_files_give_a_result_or_a_key_path(rnd):
    """A separate geometry file (``shaft: geom.yaml``), itself mutated: its problems name it."""
    _through_load(rnd, ("geometry file",))


@KIND
@given(RANDOMS)
def test_fuzzed_vehicle_sections_give_a_result_or_a_key_path(rnd):
    """Loads generated from the jackshaft's vehicle and drivetrain sections, values changed."""
    _through_load(rnd, ("vehicle",))


@KIND
@given(RANDOMS)
def test_fuzzed_duty_blocks_and_series_give_a_result_or_a_key_path(rnd):
    """Duty events, and duty CSV series with broken headers, rows, NaN, text and time going back."""
    _through_load(rnd, ("duty", "series"))


@KIND
@given(RANDOMS)
def test_fuzzed_din743_and_local_strain_blocks_give_a_result_or_a_key_path(rnd):
    """DIN 743 beside Shigley (fatigue.standards, din743: {case, d_eff, K_V, hard_surface,
    press_fits}, material.din743), the local-strain life (fatigue.life, damage_parameter,
    notch_rule, material.cyclic) and surfaces as {finish, Rz}: the blocks of issues 23 and 24."""
    _through_load(rnd, ("din743", "local strain"))


def test_the_vanishing_youngs_modulus_hypothesis_found_is_rejected(tmp_path):
    """The example the block above found: the local-strain seed with E drawn as 1.3e-264 MPa ran to
    bearing slopes of 3.3e266 rad; a stiffness no shaft has is an input error at material.E."""
    doc = fuzz.SEEDS["local strain"]()
    doc["material"]["E"] = 1.3e-264
    assert fuzz.outcome(fuzz.write(tmp_path, doc, {})) == ("rejected", "material.E")


@KIND
@given(RANDOMS)
def test_fuzzed_yaml_text_gives_a_result_or_a_file_level_problem(rnd):
    """YAML broken as text: a billion-laughs bomb, a Python tag, a recursive alias, a duplicate
    key, the text cut anywhere, a tab, a second document, a BOM, nesting past the limit, an
    integer of 5000 digits."""
    _through_load(rnd, tuple(fuzz.SEEDS), text=True)


@settings(max_examples=300, deadline=None)
@given(RANDOMS, st.sampled_from(sorted(DIMENSIONS)))
def test_unit_strings_convert_or_say_why(rnd, dim):
    """Any unit string in any dimension: a finite SI number, or UnitProblem (its one-line message)."""
    text = fuzz.unit_string(rnd)
    try:
        v = to_si(text, dim)
    except UnitProblem as e:
        assert str(e) and "\n" not in str(e)
        return
    assert math.isfinite(v)


@settings(max_examples=200, deadline=None)
@given(RANDOMS)
def test_vary_specs_give_designs_or_a_message(rnd):
    """``--vary`` specifications (a key path of the file or not; ranges, lists, NaN, text, a
    billion steps): designs, or ValueError / KeyError with a message that names the spec or path."""
    spec = fuzz.vary_spec(rnd, fuzz.SEEDS["base"]())
    try:
        path, values = parse_vary(spec)
    except ValueError as e:
        assert str(e).startswith("--vary")
        return
    assert values and len(values) <= 1000 and all(math.isfinite(v) for v in values)
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "case.yaml"
        f.write_text(fuzz.dump(fuzz.SEEDS["base"]()))
        try:
            docs = designs(f, [(path, values[:2])])
        except (KeyError, ValueError) as e:
            assert path in str(e.args[0]) or str(e.args[0]).startswith("--vary")
            return
        for _, doc in docs:
            try:
                parse_model(doc, f)
            except InputError as e:
                assert all(p.path for p in e.problems)


@settings(max_examples=200, deadline=None)
@given(RANDOMS)
def test_fuzzed_material_blocks_give_a_result_or_a_key_path(rnd):
    """Inline materials (strengths out of order, zero, with units, S-N tables misordered) and
    library names (other case, typos, unknown)."""
    d = fuzz.SEEDS["tiny"]()
    d["material"] = fuzz.material_block(rnd)
    try:
        m = parse_model(d, FAKE)
    except InputError as e:
        assert all(p.path.startswith("material") for p in e.problems), e
        return
    assert m.material.Sy <= m.material.Sut and m.material.E > 0


def test_the_yaml_limits_answer_quickly(tmp_path):
    """The alias bomb (10^9 strings in 400 bytes), a file over the size limit and a recursive alias
    are refused in one line naming the file, each in well under a second of parsing."""
    import time

    from shaftfem.io.yamlfile import MAX_BYTES

    cases = {
        "bomb.yaml": fuzz.BOMB,
        "self.yaml": "a: &a [1, *a]\n",
        "deep.yaml": "a: " + "[" * 200 + "]" * 200,
        "tag.yaml": "a: !!python/object/apply:os.system ['true']\n",
        "int.yaml": "a: " + "9" * 5000 + "\n",
    }
    for name, text in cases.items():
        (tmp_path / name).write_text(text)
    with open(tmp_path / "big.yaml", "wb") as fh:
        fh.write(b"# " + b"x" * (MAX_BYTES + 10) + b"\n")
    for p in sorted(tmp_path.iterdir()):
        t = time.perf_counter()
        with pytest.raises(InputError) as e:
            read_yaml(p, p.name)
        assert time.perf_counter() - t < 1.0, p.name
        (problem,) = e.value.problems
        assert problem.file == p.name and "\n" not in str(problem)


def test_a_one_sided_bound_is_stated():
    """Regression (fuzz): a bound with no lower limit (the vehicle's tyre_mu, hi 3) crashed its message."""
    from shaftfem.io.reader import Reader

    r = Reader("f.yaml")
    assert r.num({"mu": 7}, "mu", "dimensionless", "vehicle", hi=3.0) is None
    assert r.problems[0].message == "must be at most 3, got 7"


def test_a_unit_string_cannot_make_pint_compute_forever():
    """Regression (fuzz): pint evaluates what it parses: '9**9**9 mm' took minutes and gigabytes;
    exponents of numbers are refused. An empty string or a unit alone is not a number."""
    import time

    for text in ("9**9**9 mm", "2**10000 mm", "5 m**(9**9)", "", "mm", "in"):
        t = time.perf_counter()
        with pytest.raises(UnitProblem):
            to_si(text, "length")
        assert time.perf_counter() - t < 0.5
    assert to_si("3/32 in", "length") == pytest.approx(3 / 32 * 0.0254, rel=1e-12)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(valid_models(), st.lists(st.floats(0, 1), min_size=1, max_size=8), st.sampled_from([-1, 1]))
def test_section_loads_at_one_station_are_the_array_ones_bit_for_bit(data, fractions, side):
    """The single-station sum in Python floats (beam.statics) gives the array path's numbers
    exactly: the same additions in the same order (at load points too, where side decides)."""
    from shaftfem.beam.statics import section_loads

    m = parse_model(data, FAKE)
    cs = solve_statics(m).cases["c"]
    xs = [f * m.shaft.length for f in fractions] + [f.x for f in cs.forces]
    arr = section_loads(cs.forces, np.array(xs), side)
    for i, x in enumerate(xs):
        one = section_loads(cs.forces, x, side)
        assert one == arr.row(i)


def test_a_jackshaft_vehicle_without_a_wheel_radius_still_checks():
    """Regression (fuzz corpus, document 635 of seed 272026): a CVT jackshaft's vehicle section
    without wheel_radius (its loads do not need it) crashed the start-up note with a TypeError."""
    d = fuzz.SEEDS["vehicle"]()
    del d["vehicle"]["wheel_radius"]
    m = parse_model(d, FAKE)
    assert not any("start-up CVT ratio" in n for n in m.notes)
    pipeline.run(m, fe=False)


def test_an_engine_idling_above_its_maximum_speed_is_an_input_error():
    """Regression (fuzz corpus, document 5085): idle_speed 1.6e12 rpm above max_speed passed and
    sent the CVT model's integrals astray (scipy IntegrationWarning); the speeds must be ordered."""
    d = fuzz.SEEDS["vehicle"]()
    d["drivetrain"]["engine"]["idle_speed"] = 1.625e12
    with pytest.raises(InputError) as e:
        parse_model(d, FAKE)
    assert [p.path for p in e.value.problems] == ["drivetrain.engine.idle_speed"]


def test_a_top_speed_the_engine_cannot_reach_gives_no_racing_life_and_no_warning():
    """Regression (fuzz corpus, document 4112): with a 666 mm wheel the CVT jackshaft's engine
    cannot overcome the rolling resistance before the top speed; the acceleration model integrated
    1/a through a ≤ 0 (IntegrationWarning, a meaningless time). It now stops before integrating,
    and the life in hours of racing is left out."""
    import warnings

    d = fuzz.SEEDS["vehicle"]()
    d["vehicle"]["wheel_radius"] = 666.0
    m = parse_model(d, FAKE)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a = pipeline.run(m, fe=False)
    assert a.racing_life is None
