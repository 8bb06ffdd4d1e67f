"""shaftfem.assess.fatigue.evaluate on a fake beam statics and a synthetic FE field.

The statics is a two-bearing simply supported beam written here (internal loads on the
left part, the sign convention of beam.statics). The FE field is built from the same beam theory
(Saint-Venant stresses at outer-surface nodes of a hollow tube: σx = -Mz·y/I + My·z/I,
τxy = -T·z/J, τxz = T·y/J), so its unit fields are exact closed forms and the FE fatigue
check must reproduce the DE shaft equations. A "notched" variant multiplies the unit fields
inside a keyseat by Peterson's Kt (bending) and Kts (torsion), emulating an FE whose peak
equals the chart value there, so the FE Neuber treatment must reproduce the closed-form
keyseat check. Tolerance 1 % (issue 4): the closed form sits exactly at a load point, the
FE stations 0.1 mm beside it, and node angles are 5° apart.
"""

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pytest

from shaftfem.assess import fatigue
from shaftfem.fe.field import FEField
from shaftfem.io.presets import preset
from shaftfem.model import Case, Finish, Keyseat, Load, Material, Model, Segment, Shaft, Support
from shaftfem.model import FatigueSettings as Settings
from shaftfem.output.results import fatigue_json
from shaftfem.strength import notch, sn


def FatigueSettings(**kw) -> Settings:  # noqa: N802 - stands in for the model's class
    """These tests check the stress-life method against hand calculations, so it is forced (the
    default, ``life: auto``, takes the local strain approach where a notch root yields:
    tests/test_local_strain.py)."""
    return Settings(**{"life": "stress-life", **kw})


DO, DI, L = 0.032, 0.025, 0.88
I = math.pi / 64 * (DO**4 - DI**4)
J = 2 * I
A = math.pi / 4 * (DO**2 - DI**2)
MAT = Material(name="AISI 1020 as rolled", E=205e9, nu=0.29, Sut=394.72e6, Sy=294.74e6, density=7870.0)
SUPPORTS = (Support("bearing-left", 0.125), Support("bearing-right", 0.755, axial=True))
KEYSEAT = Keyseat(name="hub-a", x=0.2, length=0.03, width=0.004, depth=0.0025, fillet=0.2e-3)  # 1 mm ligament
# within the charts: r/d 0.4/32 = 0.0125 inside both fits' ranges, ligament 2.5 mm > depth 1 mm
SHALLOW = Keyseat(name="hub-a", x=0.2, length=0.03, width=0.004, depth=0.001, fillet=0.4e-3)


# ---------------------------------------------------------------- fake statics


@dataclass
class Sec:
    My: float
    Mz: float
    T: float
    Fx: float = 0.0

    @property
    def M(self):
        return math.hypot(self.My, self.Mz)


def _points(loads, supports):
    """Loads plus simple-support reactions as (x, Fy, Fz, Fx, T)."""
    xa, xb = supports[0].x, supports[1].x
    pts = [(ld.x, ld.Fy, ld.Fz, ld.Fx, ld.torque) for ld in loads]
    Ry_b = -sum((p[0] - xa) * p[1] for p in pts) / (xb - xa)
    Rz_b = -sum((p[0] - xa) * p[2] for p in pts) / (xb - xa)
    Ry_a = -sum(p[1] for p in pts) - Ry_b
    Rz_a = -sum(p[2] for p in pts) - Rz_b
    return pts + [(xa, Ry_a, Rz_a, 0.0, 0.0), (xb, Ry_b, Rz_b, -sum(p[3] for p in pts), 0.0)]


def _internal(pts, x, side=+1):
    """Internal loads on the left part at x: Mz = Σ(x - xi)Fy, My = -Σ(x - xi)Fz, T = -ΣTi."""
    left = [p for p in pts if p[0] < x or (p[0] == x and side > 0)]
    return Sec(
        My=-sum((x - p[0]) * p[2] for p in left),
        Mz=sum((x - p[0]) * p[1] for p in left),
        T=-sum(p[4] for p in left),
        Fx=-sum(p[3] for p in left),
    )


class FakeCase:
    def __init__(self, case, supports):
        self.pts = _points(case.loads, supports)
        self.x = np.array(sorted({p[0] for p in self.pts} | {0.0, L}))

    def at(self, x, side=+1):
        return _internal(self.pts, x, side)


class FakeStatics:
    def __init__(self, model):
        self.cases = {n: FakeCase(c, model.supports) for n, c in model.cases.items()}


# ---------------------------------------------------------------- synthetic FE field


def _beam_stress(sec, y, z):
    s = np.zeros((y.size, 6))
    s[:, 0] = -sec.Mz * y / I + sec.My * z / I + sec.Fx / A
    s[:, 3] = -sec.T * z / J
    s[:, 5] = sec.T * y / J
    return s


def synthetic_field(model, stations, n_phi=72, notch_k=None):
    """Outer-surface nodes at ``stations`` x n_phi angles; exact beam unit fields.

    notch_k = (keyseat, Kt, Kts): multiply bending/axial fields by Kt and torsion by Kts at
    nodes inside the keyseat's length.
    """
    phi = 2 * np.pi * np.arange(n_phi) / n_phi
    X = np.repeat(stations, n_phi)
    Y = np.tile(DO / 2 * np.cos(phi), len(stations))
    Z = np.tile(DO / 2 * np.sin(phi), len(stations))
    nodes = np.column_stack([X, Y, Z])
    unit = {}
    names = {ld.name: ld for c in model.cases.values() for ld in c.loads}
    for name, ld in names.items():
        for comp in ("Fx", "Fy", "Fz", "T"):
            one = Load(
                name,
                ld.x,
                ld.width,
                **{"Fx": 0.0, "Fy": 0.0, "Fz": 0.0, "torque": 0.0, {"T": "torque"}.get(comp, comp): 1.0},
            )
            pts = _points([one], model.supports)
            s = np.zeros((X.size, 6))
            for x in np.unique(X):
                m = X == x
                s[m] = _beam_stress(_internal(pts, x), Y[m], Z[m])
            if notch_k is not None:
                ks, kt, kts = notch_k
                inside = (X >= ks.x0) & (X <= ks.x1)
                s[inside] *= kts if comp == "T" else kt
            unit[(name, comp)] = s
    regions = {}
    if notch_k is not None:  # the nodes inside the keyseat's length stand for its floor and fillets
        regions["keyseat:" + notch_k[0].name] = np.nonzero((X >= notch_k[0].x0) & (X <= notch_k[0].x1))[0]
    return FEField(nodes=nodes, surface=np.arange(X.size), unit_stress=unit, regions=regions)


# ---------------------------------------------------------------- model


def make_model(t1=50.0, t2=-150.0, fy2=None, fatigue_settings=None, keyseats=(), scale=1.0):
    """Paper-like tube on two bearings; two states with the same transverse loads (unless
    fy2 is given) and hub/disc torques t1 -> t2."""

    def case(name, t, fy):
        return Case(
            name,
            (
                Load("hub", 0.2, 0.03, Fy=scale * fy, Fz=scale * 300.0, torque=scale * t),
                Load("disc", 0.68, 0.03, Fy=scale * -200.0, torque=-scale * t),
            ),
        )

    cases = {"s1": case("s1", t1, -900.0), "s2": case("s2", t2, -900.0 if fy2 is None else fy2)}
    shaft = Shaft("tube", (Segment(0.0, L, DO, DI),), tuple(keyseats))
    return Model(
        name="t",
        source=Path("t.yaml"),
        shaft=shaft,
        material=MAT,
        finish=Finish.everywhere("machined"),
        reliability=0.99,
        supports=SUPPORTS,
        cases=cases,
        fatigue=fatigue_settings,
    )


STATIONS = np.unique(np.concatenate([np.linspace(0.0, L, 89), [0.2001, 0.1999, 0.6801, 0.186, 0.214]]))


def hand_de_goodman(model, x, side, Kf=1.0, Kfs=1.0, rotating=True, moduli=None):
    """DE-Goodman safety factor derived here from the fake statics and Marin factors.

    moduli = (σ per N·m of bending, τ per N·m of torque) replaces the full tube's."""
    s = [FakeStatics(model).cases[c].at(x, side) for c in ("s1", "s2")]
    T = [v.T for v in s]
    Ta, Tm = (max(T) - min(T)) / 2, (max(T) + min(T)) / 2
    M = s[0].M
    Ma, Mm = (M, 0.0) if rotating else (0.0, M)
    den = math.pi * (DO**4 - DI**4)
    cb, ct = moduli or (32 * DO / den, 16 * DO / den)
    sa = math.hypot(Kf * cb * Ma, math.sqrt(3) * Kfs * ct * Ta)
    sm = math.hypot(Kf * cb * Mm, math.sqrt(3) * Kfs * ct * Tm)
    Se = (
        sn.surface_factor(MAT.Sut, "machined")
        * 1.24
        * (DO * 1e3) ** -0.107
        * sn.reliability_factor(0.99)
        * 0.5
        * MAT.Sut
    )
    return 1 / (sa / Se + sm / MAT.Sut)


# ---------------------------------------------------------------- closed form


def test_closed_form_plain_section_matches_hand_de_goodman():
    model = make_model(fatigue_settings=FatigueSettings(cycle=("s1", "s2")))
    res = fatigue.evaluate(model, FakeStatics(model))
    assert res.method == "closed-form" and res.governed_by == "plain section"
    # the hub load point carries the largest moment and (just right of it) the torque
    assert res.at_x == pytest.approx(0.2)
    assert res.fos == pytest.approx(hand_de_goodman(model, 0.2, +1), rel=1e-9)
    plain = [s for s in res.sections if s.feature == "plain"]
    assert any(s.where.startswith("max moment") for s in plain) and any(s.where == "worst plain" for s in plain)
    assert res.node_fields is None and res.fe is None


def test_closed_form_keyseat_uses_kf_from_notch():
    model = make_model(fatigue_settings=FatigueSettings(cycle=("s1", "s2")), keyseats=(SHALLOW,))
    res = fatigue.evaluate(model, FakeStatics(model))
    Kt, Kts = notch.keyseat_factors(SHALLOW, model.shaft)
    q, qs = notch.neuber_q(MAT.Sut, 0.4e-3), notch.neuber_q(MAT.Sut, 0.4e-3, "torsion")
    Kf, Kfs = 1 + q * (Kt - 1), 1 + qs * (Kts - 1)
    ks = [s for s in res.sections if s.feature == "keyseat hub-a"]
    assert [s.where for s in ks] == ["end", "centre", "end"]
    assert all(not s.out_of_range and s.nominal == "full section" for s in ks)
    assert ks[1].Kf == pytest.approx(Kf) and ks[1].Kfs == pytest.approx(Kfs)
    assert ks[1].fos == pytest.approx(hand_de_goodman(model, 0.2, +1, Kf, Kfs), rel=1e-9)
    assert res.governed_by == "keyseat hub-a" and res.fos == pytest.approx(ks[1].fos)
    # notch = full: q = 1, Kf = Kt, lower safety factor
    full = fatigue.evaluate(
        replace(model, fatigue=FatigueSettings(cycle=("s1", "s2"), notch="full")), FakeStatics(model)
    )
    assert full.fos == pytest.approx(hand_de_goodman(model, 0.2, +1, Kt, Kts), rel=1e-9) and full.fos < res.fos


def test_thin_ligament_takes_the_thin_wall_estimate_without_fe():
    """Issue 10: a 1 mm ligament under a 2.5 mm keyseat lies outside the solid-shaft charts. Without
    FE the thin-wall estimate takes the charts' peak referred to the net section, never below the
    net section's own stress (issue 28: Kf on the net section counted the cut twice): max(Kf·σ_full,
    σ_net), max(Kfs·τ_full, τ_net) with the net section's weakest bending modulus and Bredt's
    torsion of the ligament, derived here from strength.section.net_section; the charts on the full
    section are kept beside it, and the method says the FE must confirm."""
    from shaftfem.strength.section import net_section, section_moduli

    model = make_model(fatigue_settings=FatigueSettings(cycle=("s1", "s2")), keyseats=(KEYSEAT,))
    res = fatigue.evaluate(model, FakeStatics(model))
    Kt, Kts = notch.keyseat_factors(KEYSEAT, model.shaft)
    q, qs = notch.neuber_q(MAT.Sut, 0.2e-3), notch.neuber_q(MAT.Sut, 0.2e-3, "torsion")
    Kf, Kfs = 1 + q * (Kt - 1), 1 + qs * (Kts - 1)
    ns = net_section(DO, DI, KEYSEAT.width, KEYSEAT.depth)
    centre = [s for s in res.sections if s.feature == "keyseat hub-a" and s.where == "centre"][0]
    assert "ligament" in centre.out_of_range and centre.nominal.startswith("net section")
    cb, ct, _ = section_moduli(DO, DI)
    moduli = (max(cb, 1 / (ns.Z_min * Kf)), max(ct, ns.torsion_stress(1.0) / Kfs))
    assert moduli[1] == ns.torsion_stress(1.0) / Kfs  # the 1 mm ligament: Bredt's τ beats Kfs·τ_full
    net = hand_de_goodman(model, 0.2, +1, Kf, Kfs, moduli=moduli)
    assert centre.fos == pytest.approx(net, rel=1e-9)
    assert centre.full_section[0] == pytest.approx(hand_de_goodman(model, 0.2, +1, Kf, Kfs), rel=1e-9)
    assert centre.fos < centre.full_section[0]  # the net section only raises the stress
    assert res.fos == pytest.approx(net, rel=1e-9)
    assert "thin-wall estimate" in res.method and "confirm" in res.method_note
    js = fatigue_json(res, model)
    row = [s for s in js["sections"] if s["where"] == "centre"][0]
    assert row["nominal"].startswith("net section") and row["fos_full_section"] == pytest.approx(
        centre.full_section[0], abs=1e-4
    )


def test_rotating_is_worse_than_non_rotating_closed_form():
    st = FatigueSettings(cycle=("s1", "s2"))
    m_rot = make_model(fatigue_settings=st)
    m_fix = make_model(fatigue_settings=replace(st, rotating=False))
    rot, fix = fatigue.evaluate(m_rot, FakeStatics(m_rot)), fatigue.evaluate(m_fix, FakeStatics(m_fix))
    assert rot.fos < fix.fos
    assert fix.fos == pytest.approx(hand_de_goodman(m_fix, 0.2, +1, rotating=False), rel=1e-9)


def test_contract_json_and_infinite_life():
    model = make_model(fatigue_settings=FatigueSettings(cycle=("s1", "s2")), keyseats=(SHALLOW,), scale=0.3)
    out = fatigue_json(fatigue.evaluate(model, FakeStatics(model)), model)
    for key in ("criterion", "Se_MPa", "fos", "life_cycles", "at_mm", "governed_by", "sections"):
        assert key in out
    for key in ("x_mm", "feature", "Kt", "Kts", "q", "qs", "Kf", "Kfs", "sigma_a_MPa", "sigma_m_MPa", "fos"):
        assert key in out["sections"][0]
    assert out["criterion"] == "goodman" and out["at_mm"] == pytest.approx(200.0)
    assert out["governed_by"] == "keyseat hub-a"
    # these loads leave σrev below Se everywhere: life is the string "infinite" and the
    # note says what that means
    assert out["fos"] > 1 and out["life_cycles"] == "infinite" and "infinite" in out["life_note"]
    # ten times those loads: finite life, a number
    big = make_model(fatigue_settings=FatigueSettings(cycle=("s1", "s2")), keyseats=(SHALLOW,), scale=3.0)
    out = fatigue_json(fatigue.evaluate(big, FakeStatics(big)), big)
    assert out["fos"] < 1 and isinstance(out["life_cycles"], float) and out["life_cycles"] < 1e6
    json.dumps(out, allow_nan=False)  # strict JSON: no NaN/Infinity leaks


def test_shoulder_checked_on_the_small_diameter():
    # step at x = 0.3 (between hub and disc) from a 36/25 to the 32/25 tube, 1 mm fillet
    model = make_model(fatigue_settings=FatigueSettings(cycle=("s1", "s2")))
    shaft = Shaft("stepped", (Segment(0.0, 0.3, 0.036, DI), Segment(0.3, L - 0.3, DO, DI, fillet=1e-3)))
    model = replace(model, shaft=shaft)
    res = fatigue.evaluate(model, FakeStatics(model))
    (sh,) = [s for s in res.sections if s.feature == "shoulder"]
    Kt, Kts = notch.shoulder_factors(1e-3, 0.036, DO)
    q, qs = notch.neuber_q(MAT.Sut, 1e-3), notch.neuber_q(MAT.Sut, 1e-3, "torsion")
    assert (sh.x, sh.od, sh.Kt, sh.Kts) == (0.3, DO, Kt, Kts)
    assert sh.fos == pytest.approx(hand_de_goodman(model, 0.3, +1, 1 + q * (Kt - 1), 1 + qs * (Kts - 1)), rel=1e-9)


def test_ansys_preset_rerun_setting():
    st = FatigueSettings(
        cycle=("s1", "s2"), rotating=False, sn="ansys-structural-steel", sn_curve=preset("ansys-structural-steel")
    )
    model = make_model(fatigue_settings=st)
    res = fatigue.evaluate(model, FakeStatics(model))
    out = fatigue_json(res, model)
    assert out["Se_MPa"] == pytest.approx(86.2) and out["Sf_MPa"] == pytest.approx(86.2)
    assert "nothing" in out["marin"]["applied_to"]  # tables carry no Marin factors
    assert "1e+06" in out["life_note"] and "not a computed life" in out["life_note"]
    gov = min(res.sections, key=lambda s: s.fos)
    assert res.fos == pytest.approx(1 / (gov.sigma_a / 86.2e6 + gov.sigma_m / MAT.Sut))


def test_no_fatigue_block_searches_every_cycle():
    """No fatigue block: the default settings search every case alone and every pair (issue 10)."""
    model = make_model()
    res = fatigue.evaluate(model, FakeStatics(model))
    out = fatigue_json(res, model)
    assert "no fatigue block" in out["assumed"] and out["cycle_states"] == ["s1", "s2"]
    alone = [
        fatigue.evaluate(replace(model, fatigue=FatigueSettings(cycle=(c,))), FakeStatics(model)).fos
        for c in ("s1", "s2")
    ]
    both = fatigue.evaluate(replace(model, fatigue=FatigueSettings(cycle=("s1", "s2"))), FakeStatics(model))
    assert res.fos == pytest.approx(both.fos, rel=1e-12) and res.fos <= min(alone) + 1e-12
    assert tuple(out["cycle"]) in {("s1",), ("s2",), ("s1", "s2")}
    with pytest.raises(ValueError, match="unknown case"):
        fatigue.evaluate(replace(model, fatigue=FatigueSettings(cycle=("s9",))), FakeStatics(model))


# ---------------------------------------------------------------- FE field


@pytest.mark.parametrize("rotating", [True, False])
def test_fe_plain_shaft_matches_closed_form_de_goodman(rotating):
    model = make_model(fatigue_settings=FatigueSettings(cycle=("s1", "s2"), rotating=rotating))
    statics = FakeStatics(model)
    res = fatigue.evaluate(model, statics, synthetic_field(model, STATIONS))
    cf = min(s.fos for s in res.sections)
    assert res.fe.min_fos == pytest.approx(cf, rel=0.01)
    assert res.fe.coords[res.fe.imin][0] == pytest.approx(0.2, abs=2e-4)  # at or just right of the hub
    assert res.fe.zone[res.fe.imin] == "plain section"
    nf = res.node_fields
    assert set(nf) == {"fatigue_fos", "fatigue_life_log10", "fatigue_sigma_a_MPa", "fatigue_sigma_m_MPa"}
    assert all(v.shape == (STATIONS.size * 72,) for v in nf.values())
    assert np.nanmax(nf["fatigue_fos"]) <= fatigue.FIELD_FOS_CAP
    assert nf["fatigue_sigma_a_MPa"][res.fe.imin] == pytest.approx(res.fe.sigma_a[res.fe.imin] / 1e6)
    assert "fe" in fatigue_json(res, model)


def test_fe_rotating_worse_than_non_rotating():
    st = FatigueSettings(cycle=("s1", "s2"))
    fos = {}
    for rot in (True, False):
        m = make_model(fatigue_settings=replace(st, rotating=rot))
        fos[rot] = fatigue.evaluate(m, FakeStatics(m), synthetic_field(m, STATIONS)).fe.min_fos
    assert fos[True] < fos[False]


def test_fe_exact_rotation_single_state():
    # one state, rotating: every node of a station sees |M|·32·Do/(π(Do⁴-Di⁴)) fully reversed,
    # whatever its angle; the mean is the torsion alone
    model = make_model(fatigue_settings=FatigueSettings(cycle=("s1",)))
    stations = np.array([0.15, 0.2001, 0.4])
    res = fatigue.evaluate(model, FakeStatics(model), synthetic_field(model, stations, n_phi=24))
    cs = FakeStatics(model).cases["s1"]
    for i, x in enumerate(stations):
        rows = slice(24 * i, 24 * (i + 1))
        sec = cs.at(x)
        assert res.fe.sigma_a[rows] == pytest.approx(
            np.full(24, 32 * sec.M * DO / (math.pi * (DO**4 - DI**4))), rel=1e-9
        )
        assert res.fe.sigma_m[rows] == pytest.approx(
            np.full(24, math.sqrt(3) * 16 * abs(sec.T) * DO / (math.pi * (DO**4 - DI**4))), rel=1e-9, abs=1e-3
        )


def test_fe_non_proportional_history_amplitude():
    # different bending in the two states (only y-plane loads, so M keeps its direction):
    # at a node with bending amplitudes σ1, σ2 and torsion τ1, τ2, the history is two
    # segments in the (σ, √3τ) plane and the longest chord gives, derived here,
    # σ'a = max(σ1, σ2, √(((σ1+σ2)/2)² + 3τa²)); the DE formula would give √(max σ² + 3τa²)
    st = FatigueSettings(cycle=("s1", "s2"))
    model = make_model(fatigue_settings=st, fy2=-300.0)
    model = replace(
        model, cases={k: Case(k, tuple(replace(ld, Fz=0.0) for ld in c.loads)) for k, c in model.cases.items()}
    )
    stations = np.array([0.2001, 0.3, 0.5])
    res = fatigue.evaluate(model, FakeStatics(model), synthetic_field(model, stations, n_phi=12))
    den = math.pi * (DO**4 - DI**4)
    for i, x in enumerate(stations):
        s1, s2 = (FakeStatics(model).cases[c].at(x) for c in ("s1", "s2"))
        a1, a2 = 32 * s1.M * DO / den, 32 * s2.M * DO / den
        t1, t2 = 16 * s1.T * DO / den, 16 * s2.T * DO / den
        ta = abs(t1 - t2) / 2
        expect = max(a1, a2, math.hypot((a1 + a2) / 2, math.sqrt(3) * ta))
        got = res.fe.sigma_a[12 * i : 12 * (i + 1)]
        assert got == pytest.approx(np.full(12, expect), rel=1e-6)
    # the closed form (max |M| with the torque range, conservative) is never above the FE
    assert res.fe.min_fos >= min(s.fos for s in res.sections) * (1 - 1e-9)


def test_fe_keyseat_neuber_acts_on_the_excess_over_the_net_section():
    """Issue 10: Neuber's q reduces only the FE stress above the net section's nominal (bending on
    the net section modulus, Bredt's torsion of the ligament), never the wall's membrane stress.
    FE peak = Kt·gross nominal inside the keyseat: the FE FOS lies between notch: full (Kf = Kt)
    and the closed-form chart check (Kf = 1 + q(Kt - 1) on the gross nominal; derived: the FE's
    r + q(Kt - r) with r = net/gross nominal >= 1 is never below it)."""
    st = FatigueSettings(cycle=("s1", "s2"), notch="neuber")
    model = make_model(fatigue_settings=st, keyseats=(KEYSEAT,))
    Kt, Kts = notch.keyseat_factors(KEYSEAT, model.shaft)
    field = synthetic_field(model, STATIONS, notch_k=(KEYSEAT, Kt, Kts))
    res = fatigue.evaluate(model, FakeStatics(model), field)
    # the charts on the full section (the thin-wall estimate governs the closed form here: 1 mm ligament)
    cf = min(s.full_section[0] for s in res.sections if s.feature == "keyseat hub-a")
    assert res.fe.zone[res.fe.imin] == "keyseat hub-a"
    full = replace(model, fatigue=replace(st, notch="full"))
    rf = fatigue.evaluate(full, FakeStatics(full), field)
    cf_full = min(s.full_section[0] for s in rf.sections if s.feature == "keyseat hub-a")
    assert rf.fe.min_fos == pytest.approx(cf_full, rel=0.01)  # q = 1: FE and chart agree
    assert rf.fe.min_fos < res.fe.min_fos <= cf * 1.01  # sampling: 1 %


def test_fe_membrane_stress_of_the_ligament_is_not_reduced():
    """FE stress exactly the net section's nominal on the keyseat (a membrane, no peak): the Neuber
    check equals notch: full, to round-off."""
    from shaftfem.strength.section import net_section

    st = FatigueSettings(cycle=("s1", "s2"), notch="neuber")
    model = make_model(fatigue_settings=st, keyseats=(KEYSEAT,))
    ns = net_section(DO, DI, KEYSEAT.width, KEYSEAT.depth)
    gross_Z = math.pi * (DO**4 - DI**4) / (32 * DO)
    gross_tau_per_T = 16 * DO / (math.pi * (DO**4 - DI**4))
    r_b, r_t = gross_Z / ns.Z_min, ns.torsion_stress(1.0) / gross_tau_per_T
    field = synthetic_field(model, STATIONS, notch_k=(KEYSEAT, r_b, r_t))
    a = fatigue.evaluate(model, FakeStatics(model), field).fe
    full = replace(model, fatigue=replace(st, notch="full"))
    b = fatigue.evaluate(full, FakeStatics(full), field).fe
    assert a.fos == pytest.approx(b.fos, rel=1e-9)
