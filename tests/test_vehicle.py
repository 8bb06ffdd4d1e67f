"""The vehicle load generator (shaftfem.loads.vehicle): the paper's numbers from vehicle inputs alone,
the twins of the hand-written load cases, and the full load path against hand calculations.

Sources: DIGEST rows (Kumar, Mathur, Natu 2020) named at each assertion; closed forms derived in
the tests. Tolerances: DIGEST values are printed to 4-5 significant digits, so a reproduction
is asserted to half a unit of the last printed digit (stated per assertion); derived hand
calculations to 1e-9 (the same arithmetic, float noise only).
"""

import math

import numpy as np
import pytest
import yaml
from conftest import GEOMETRY, LOADCASES
from helpers import generate, generate_cases, write_case

from shaftfem.beam.statics import solve_statics
from shaftfem.io.loadcase import load_model
from shaftfem.loads import vehicle as V
from shaftfem.model.errors import InputError


def raw(stem: str) -> dict:
    return yaml.safe_load((LOADCASES / f"{stem}_vehicle.yaml").read_text())


def sections(stem: str, **vehicle_over):
    d = raw(stem)
    veh = dict(d["vehicle"], **vehicle_over)
    return veh, d["drivetrain"]


def generated(stem: str, **vehicle_over):
    veh, dt = sections(stem, **vehicle_over)
    v, d, cases, notes, problems = generate(veh, dt, LOADCASES)
    assert problems == []
    return v, d, cases, notes


def model_of(stem: str, tmp_path, **vehicle_over):
    """The twin file with the vehicle section changed, as a validated Model."""
    d = raw(stem)
    d["vehicle"] = dict(d["vehicle"], **vehicle_over)
    d["shaft"] = str(GEOMETRY / f"{stem}.yaml")  # the twins share the hand-written files' geometry
    return load_model(write_case(tmp_path, d, f"{stem}.yaml"))


# ------------------------------------------------------------------ DIGEST numbers from vehicle inputs
def test_dynamic_rear_axle_loads():
    v, d, cases, _ = generated("manual_rear_axle")
    # DIGEST "Vehicle": W_rA = m·g·wr + m·a·hcg/Lwb = 1072.5 N (check 1072.4), printed to 0.1 N: ±0.1 N
    assert v.rear_axle_load(v.acceleration) == pytest.approx(1072.5, abs=0.1)
    # DIGEST: W_rB = m·g·wr − m·0.7g·hcg/Lwb = 837.8 N, printed to 0.1 N
    assert v.rear_axle_load(-v.brake_deceleration) == pytest.approx(837.8, abs=0.05)
    # the generated wheel loads carry exactly those loads, half per wheel (the wheels' Fy sum)
    for name, W in (
        ("acceleration", v.rear_axle_load(v.acceleration)),
        ("braking", v.rear_axle_load(-v.brake_deceleration)),
    ):
        fy = [ld["force"][0] for ld in cases[name].loads if ld["name"].startswith("wheel")]
        assert fy == pytest.approx([W / 2, W / 2], rel=1e-9)
    # the paper prints 418.9 N for W_rB, the per-wheel value (DIGEST)
    assert cases["braking"].loads[0]["force"][0] == pytest.approx(418.9, abs=0.05)


def test_drive_torques_and_startup_ratio():
    _, _, man, _ = generated("manual_rear_axle")
    _, d_cvt, cvt, _ = generated("cvt_rear_axle")
    v_j, d_j, jack, _ = generated("jackshaft")
    # DIGEST shaft 1: MtA1 = Te1·Pr1·G1·Sr1 = 153 N·m (check 153.02): ±0.005 N·m of the check value
    assert man["acceleration"].drive_torque == pytest.approx(153.02, abs=0.005)
    # DIGEST shaft 3: MtA2 = Te2·Cmax·Sr2 = 128.785 N·m (check 128.79): ±0.0005
    assert cvt["acceleration"].drive_torque == pytest.approx(128.785, abs=5e-4)
    # DIGEST shaft 2: Mt2 = Te2·Cmax = 41.106 N·m (exact product of the printed inputs)
    assert jack["acceleration"].drive_torque == pytest.approx(41.106, rel=1e-12)
    # the paper's fatigue ranges: 153 -> 51.64 (manual, 5th gear), 31.37 at Cmin (CVT axle), 10 (jackshaft)
    assert man["fifth-gear"].drive_torque == pytest.approx(51.64, abs=0.005)
    assert cvt["top-speed"].drive_torque == pytest.approx(31.37, abs=0.005)
    assert jack["top-speed"].drive_torque == pytest.approx(10.0, abs=0.02)
    # DIGEST shaft 3 "start-up check": friction torque m·g·wr·rg·μ = 117.3 N·m -> Cmax needed 3.55
    assert V.startup_cvt_ratio(v_j, d_j) == pytest.approx(3.55, abs=0.005)
    v = v_j
    assert v.mass * v.g * v.rear_weight_fraction * v.wheel_radius * v.tyre_mu == pytest.approx(117.3, abs=0.05)
    assert V.startup_cvt_ratio(*generated("cvt_rear_axle")[:2]) == pytest.approx(3.55, abs=0.005)


def test_generated_cases_state_the_numbers():
    _, _, cases, notes = generated("cvt_rear_axle")
    text = "\n".join(notes)
    assert "W_rA" in text and "1072.4 N" in text
    assert "start-up CVT ratio" in text and "3.552" in text
    assert "load path: chain pull, tyre forces, caliper, lateral included" in text
    for c in cases.values():
        assert c.description and "load path" in c.description


# ------------------------------------------------------------------ twins of the hand-written files
@pytest.mark.parametrize("stem", ["manual_rear_axle", "cvt_rear_axle", "jackshaft"])
def test_paper_path_twin_equals_hand_written(stem, tmp_path):
    """With the paper's free body and load path, the generated cases give the hand-written file's statics.

    The hand-written files carry the DIGEST's rounded values (536.25 N for the generated 536.22 N,
    153.02 for 153.0233 N·m): reactions, moments and torques agree to 1e-4.
    """
    over = {"mounted_weights": "as-paper", "load_path": "paper"}
    if stem == "jackshaft":
        over = {"load_path": "paper"}
    twin = model_of(stem, tmp_path, **over)
    hand = load_model(LOADCASES / f"{stem}.yaml")
    st_t, st_h = solve_statics(twin), solve_statics(hand)
    assert set(st_t.cases) >= set(st_h.cases)
    for name in st_h.cases:
        a, b = st_t.cases[name], st_h.cases[name]
        for s in hand.supports:
            assert a.reactions[s.name][1] == pytest.approx(b.reactions[s.name][1], rel=1e-4, abs=1e-6)
        assert a.max_moment()[0] == pytest.approx(b.max_moment()[0], rel=1e-4)
        assert a.max_moment()[1] == pytest.approx(b.max_moment()[1], abs=1e-9)
        assert np.max(np.abs(a.T)) == pytest.approx(np.max(np.abs(b.T)), rel=1e-4)


def test_twin_reproduces_the_hand_calc_bending():
    # DIGEST shaft 1: MbA1 = (W_rA/2)·a = 67.03 N·m and MbB1 = 52.36 N·m at the bearings, whatever the
    # weight directions (the overhang carries only the wheel load): the physical twin as shipped
    m = load_model(LOADCASES / "manual_rear_axle_vehicle.yaml")
    st = solve_statics(m)
    assert st.cases["acceleration"].at(0.125, -1).M == pytest.approx(67.03, abs=0.005)
    assert st.cases["braking"].at(0.755, +1).M == pytest.approx(52.36, abs=0.005)


def test_physical_weights_add_to_the_span_moment():
    """Derived: wheels up W/2 at the ends, weights down; at the sprocket (645 mm) the weights' sagging
    adds 39.2·0.52·0.11/0.63 + 29.4·0.075·0.11/0.63 N·m to the overhang moment (W/2)·0.125."""
    m = load_model(LOADCASES / "manual_rear_axle_vehicle.yaml")
    v, *_ = generated("manual_rear_axle")
    W = v.rear_axle_load(v.acceleration)
    st = solve_statics(m).cases["acceleration"]
    extra = 39.2 * 0.520 * 0.110 / 0.630 + 29.4 * 0.075 * 0.110 / 0.630
    assert st.at(0.645, +1).M == pytest.approx(W / 2 * 0.125 + extra, rel=1e-9)
    # reactions: the bearings push down W − 68.6 N in all (statics of the free body)
    assert sum(r[1] for r in st.reactions.values()) == pytest.approx(-(W - 68.6), rel=1e-9)


# ------------------------------------------------------------------ the full load path
def test_chain_pull_traction_caliper_against_hand_calc(tmp_path):
    """Forces and directions of the full load path, each derived here from its definition."""
    v, d, cases, _ = generated("cvt_rear_axle")
    acc, brk = cases["acceleration"], cases["braking"]
    loads = {ld["name"]: ld for ld in acc.loads}
    T = 10.54 * 3.9 * 3.133  # N·m, MtA2 from the printed inputs
    # chain pull at the driven 47-tooth, 0.25 in sprocket: pitch diameter p/sin(180°/N) = 95.07 mm
    # (DIGEST "left out" 2: 95.1 mm, 2.7 kN), along the chain line (chain_angle 0: forward, +z)
    Dp = 0.25 * 25.4e-3 / math.sin(math.pi / 47)
    assert Dp == pytest.approx(95.1e-3, abs=0.05e-3)
    F_chain = T / (Dp / 2)
    assert F_chain == pytest.approx(2.7e3, rel=0.01)  # DIGEST prints 2.7 kN
    assert loads["sprocket"]["force"] == pytest.approx([-4 * 9.8, F_chain], rel=1e-9)
    # the tight strand pulls the top of the sprocket toward the driver (+z): its torque about +x is
    # (r ŷ) × (F ẑ) = +r·F x̂ = +T, the drive torque the sprocket puts in
    assert (Dp / 2) * F_chain == pytest.approx(loads["sprocket"]["torque"], rel=1e-9)
    # traction at the right tyre (it reacts the torque): the ground pushes the contact patch at
    # y = −rg forward with F; (−rg ŷ) × (F ẑ) = −rg·F x̂ must be the wheel's torque −T
    rg = 0.1397
    wr = loads["wheel-right"]
    assert wr["torque"] == pytest.approx(-T, rel=1e-9)
    assert wr["force"][1] == pytest.approx(T / rg, rel=1e-9)
    assert -rg * wr["force"][1] == pytest.approx(wr["torque"], rel=1e-9)
    assert loads["wheel-left"]["force"][1] == 0.0
    # braking: the tyre pushed backward (−z) by Tb/rg; the caliper (pad radius 80 mm, 270° about +x
    # from +y: behind the axle) pushes the disc against its motion. Disc spin +x: surface velocity at
    # the pad p = r(cos φ ŷ + sin φ ẑ) is x̂ × p; friction F_c = Tb/r opposes it.
    Tb, r, phi = 153.58, 0.080, math.radians(270)
    bl = {ld["name"]: ld for ld in brk.loads}
    assert bl["wheel-right"]["force"][1] == pytest.approx(-Tb / rg, rel=1e-9)
    p = np.array([0.0, math.cos(phi), math.sin(phi)])
    vel = np.cross([1.0, 0.0, 0.0], p)
    Fc = -Tb / r * vel / np.linalg.norm(vel)
    assert np.cross(r * p, Fc)[0] == pytest.approx(-Tb, rel=1e-9)  # the brake torque on the disc
    assert bl["disc"]["force"] == pytest.approx([-3 * 9.8 + Fc[1], Fc[2]], rel=1e-9, abs=1e-6)
    assert bl["disc"]["torque"] == pytest.approx(-Tb)
    assert brk.caliper_force == pytest.approx(Tb / r, rel=1e-12)


def test_full_path_statics_balance():
    """Every generated case: forces, moments about x = 0 and torques of loads + reactions sum to zero."""
    m = load_model(LOADCASES / "cvt_rear_axle_vehicle.yaml")
    st = solve_statics(m)
    for name, cs in st.cases.items():
        F = np.zeros(3)
        Mo = np.zeros(2)  # moments about the z and y axes through x = 0
        for f in cs.forces:
            F += [f.Fx, f.Fy, f.Fz]
            Mo += [f.x * f.Fy, -f.x * f.Fz]
        scale = max(abs(f.Fy) + abs(f.Fz) for f in cs.forces)
        assert np.abs(F).max() <= 1e-9 * scale, name
        assert np.abs(Mo).max() <= 1e-9 * scale, name
        assert abs(sum(ld.torque for ld in m.cases[name].loads)) <= 1e-9
        # the internal moment vanishes beyond both ends
        assert cs.at(m.shaft.length, +1).M == pytest.approx(0.0, abs=1e-6 * scale)


def test_two_bearing_reactions_by_hand():
    """Derived: two simple supports A, B; R_B = −Σ F_i (x_i − x_A)/(x_B − x_A), R_A = −ΣF − R_B, each plane."""
    m = load_model(LOADCASES / "cvt_rear_axle_vehicle.yaml")
    st = solve_statics(m)
    A, B = m.supports
    for name, case in m.cases.items():
        for k in (1, 2):  # y, z
            Fs = [(ld.x, (ld.Fy, ld.Fz)[k - 1]) for ld in case.loads]
            RB = -sum(F * (x - A.x) for x, F in Fs) / (B.x - A.x)
            RA = -sum(F for _, F in Fs) - RB
            assert st.cases[name].reactions[B.name][k] == pytest.approx(RB, rel=1e-9, abs=1e-9)
            assert st.cases[name].reactions[A.name][k] == pytest.approx(RA, rel=1e-9, abs=1e-9)


def test_cornering_one_wheel_and_lateral_moment():
    v, d, cases, _ = generated("cvt_rear_axle")
    c = cases["cornering-left-lifted"]
    loads = {ld["name"]: ld for ld in c.loads}
    W = 160 * 9.8 * 0.63  # static rear-axle load, N
    # the lifted (left) wheel carries nothing, the right one the whole axle load and torque
    assert loads["wheel-left"]["force"] == [0.0, 0.0] and loads["wheel-left"]["torque"] == 0.0
    assert loads["wheel-right"]["force"][0] == pytest.approx(W, rel=1e-12)
    assert loads["wheel-right"]["torque"] == pytest.approx(-10.54 * 3.9 * 3.133, rel=1e-9)
    # lateral force μ·W (a_y = μ·g gives m·wr·a_y = μ·W), toward the lifted wheel (−x), as an axial load
    F = 0.85 * W
    assert c.lateral_force == pytest.approx(F, rel=1e-12)
    assert loads["wheel-right"]["axial"] == pytest.approx(-F, rel=1e-12)
    # ... and its moment about the hub: (−rg ŷ) × (−F x̂) = −rg·F ẑ, the couple of the two half-seat loads
    a, b = loads["wheel-right-lateral-a"], loads["wheel-right-lateral-b"]
    Mz = (a["x"] - 880) * 1e-3 * a["force"][0] + (b["x"] - 880) * 1e-3 * b["force"][0]
    assert Mz == pytest.approx(-0.1397 * F, rel=1e-9)
    assert a["force"][0] + b["force"][0] == pytest.approx(0.0, abs=1e-6)
    # the couple sits inside the shaft, on the inboard half of the hub seat
    assert 860 <= min(a["x"], b["x"]) and max(a["x"], b["x"]) <= 880
    # statics: the moment about z at the bearing (755) is W·0.125 − rg·F (derived: the contact force
    # (−F, W) at (880, −rg) about the point (755, 0)); the chain pull does not enter that plane
    st = solve_statics(load_model(LOADCASES / "cvt_rear_axle_vehicle.yaml")).cases["cornering-left-lifted"]
    assert abs(st.at(0.755, +1).Mz) == pytest.approx(abs(W * 0.125 - 0.1397 * F), rel=1e-9)
    # the axial force goes to the axial bearing
    assert st.reactions["bearing-right"][0] == pytest.approx(F, rel=1e-9)


# ------------------------------------------------------------------ input handling
def test_bad_vehicle_input_names_the_key():
    veh, dt = sections("cvt_rear_axle")
    veh = dict(veh, mass=-5, wheelbase="1.1 kg", mounted_weights="upside-down")
    cases, notes, problems = generate_cases(veh, dt, LOADCASES)
    assert cases == {} and notes == []
    paths = dict(problems)
    assert "must be positive" in paths["vehicle.mass"]
    assert "not a length" in paths["vehicle.wheelbase"]
    assert "not one of" in paths["vehicle.mounted_weights"]


def test_missing_input_for_a_case():
    veh, dt = sections("cvt_rear_axle")
    veh = {k: val for k, val in veh.items() if k != "wheel_hubs"}
    dt = {k: val for k, val in dt.items() if k != "disc"}
    _, _, problems = generate_cases(veh, dt, LOADCASES)
    paths = [p for p, _ in problems]
    assert "vehicle.wheel_hubs" in paths
    veh, dt = sections("cvt_rear_axle")
    dt = {k: val for k, val in dt.items() if k != "disc"}
    _, _, problems = generate_cases(veh, dt, LOADCASES)
    assert ("drivetrain.disc", "missing: the brake disc hub {x, width, mass}") in problems


def test_unknown_key_hint_and_load_model_error(tmp_path):
    d = raw("manual_rear_axle")
    d["shaft"] = str(GEOMETRY / "manual_rear_axle.yaml")
    d["vehicle"]["mas"] = 160
    with pytest.raises(InputError) as e:
        load_model(write_case(tmp_path, d))
    text = str(e.value)
    assert "vehicle.mas: unknown key (did you mean 'mass'?)" in text


def test_an_input_that_does_nothing_is_rejected(tmp_path, capsys):
    """vehicle.braking.from_speed was read and used by nothing: now a one-line error with its key
    path, exit 2, nothing written."""
    from helpers import run_cli

    d = raw("manual_rear_axle")
    d["shaft"] = str(GEOMETRY / "manual_rear_axle.yaml")
    d["vehicle"]["braking"] = dict(d["vehicle"]["braking"], from_speed="70 km/h")
    out = tmp_path / "out"
    assert run_cli(["check", write_case(tmp_path, d), "--no-fe", "--quiet", "--out", out]) == 2
    err = capsys.readouterr().err
    assert "vehicle.braking.from_speed: no load or check uses the speed braking starts from" in err
    assert not out.exists()


def test_units_as_strings_give_the_same_cases():
    veh, dt = sections("manual_rear_axle")
    veh2 = dict(
        veh,
        mass="160 kg",
        wheel_radius="0.1397 m",
        wheelbase="1.1 m",
        cg_height="15.04 cm",
        braking={"deceleration": "6.86 m/s^2", "torque": "153.58 N*m"},
    )
    a, _, _ = generate_cases(veh, dt, LOADCASES)
    b, _, p = generate_cases(veh2, dt, LOADCASES)
    assert p == []
    for name in a:
        for la, lb in zip(a[name]["loads"], b[name]["loads"]):
            assert la["force"] == pytest.approx(lb["force"], rel=1e-12)
            assert la["torque"] == pytest.approx(lb["torque"], rel=1e-12)


def test_torque_paths():
    veh, dt = sections("cvt_rear_axle", load_path="paper")
    out = {}
    for how in ("near", "far", "split", "left"):
        cs = dict(veh["cases"])
        cs["acceleration"] = dict(cs["acceleration"], torque_wheel=how)
        c, _, p = generate_cases(dict(veh, cases=cs), dt, LOADCASES)
        assert p == []
        out[how] = {ld["name"]: ld["torque"] for ld in c["acceleration"]["loads"]}
    T = 10.54 * 3.9 * 3.133
    assert out["near"]["wheel-left"] == pytest.approx(-T) and out["near"]["wheel-right"] == 0  # sprocket at 200
    assert out["far"]["wheel-right"] == pytest.approx(-T) and out["far"]["wheel-left"] == 0
    assert out["split"]["wheel-left"] == pytest.approx(-T / 2) == out["split"]["wheel-right"]
    assert out["left"] == out["near"]


def test_default_cases_and_section_from_file(tmp_path):
    """No cases listed: acceleration, top-speed, braking for an axle; a section may be a file path."""
    veh, dt = sections("cvt_rear_axle")
    veh = {k: v for k, v in veh.items() if k != "cases"}
    (tmp_path / "kart.yaml").write_text(yaml.safe_dump(veh))
    cases, _, problems = generate_cases("kart.yaml", dt, tmp_path)
    assert problems == []
    assert list(cases) == ["acceleration", "top-speed", "braking"]


def test_a_generated_load_off_the_shaft_is_named_at_its_vehicle_key(tmp_path, capsys):
    """Issue 9: vehicle.wheel_hubs.right: 5000 is reported at the key the user wrote, once, exit 2,
    nothing written (before, seven `cases.<case>.loads[1].x` lines named generated keys)."""
    d = raw("cvt_rear_axle")
    d["shaft"] = str(GEOMETRY / "cvt_rear_axle.yaml")
    d["vehicle"]["wheel_hubs"] = dict(d["vehicle"]["wheel_hubs"], right=5000)
    d["drivetrain"]["disc"] = dict(d["drivetrain"]["disc"], x=-10)
    path = write_case(tmp_path, d, "cvt.yaml")
    out = tmp_path / "out"
    from helpers import run_cli

    assert run_cli(["check", path, "--no-fe", "--quiet", "--out", out]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert [ln.split(": ", 1)[1] for ln in err] == [
        "drivetrain.disc.x: must not be negative, got -10 mm",
        "vehicle.wheel_hubs.right: 5000 mm lies outside the shaft (0-880 mm)",
    ], err
    assert not out.exists()
