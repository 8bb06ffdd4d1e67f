"""Beam statics against closed-form beam cases derived here (Euler-Bernoulli, point loads)."""

import math

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from shaftfem.beam.statics import solve_statics
from shaftfem.model import Case, Finish, Load, Material, Model, Segment, Shaft, Support

STEEL = Material("steel", E=207e9, nu=0.3, Sut=400e6, Sy=300e6, density=7800)


def make(segments, supports, loads, name="c"):
    segs, x0 = [], 0.0
    for L, od, idd in segments:
        segs.append(Segment(x0, L, od, idd))
        x0 += L
    shaft = Shaft("t", tuple(segs))
    sups = tuple(Support(f"S{i}", x) for i, x in enumerate(supports))
    case = Case(name, tuple(Load(f"L{i}", x, 0.02, Fy=fy, Fz=fz, torque=t) for i, (x, fy, fz, t) in enumerate(loads)))
    return Model("t", None, shaft, STEEL, Finish.everywhere("machined"), 0.99, sups, {name: case})


def test_two_plane_simply_supported():
    # Span L = 1 m, Fy = -1000 N at a = 0.3 m, Fz = 500 N at b = 0.6 m.
    # Reactions: R_A = F(L-a)/L, R_B = F·a/L per plane; |Mz| max = F·a(L-a)/L under the load.
    m = make([(1.0, 0.04, 0.0)], [0.0, 1.0], [(0.3, -1000, 0, 0), (0.6, 0, 500, 0)])
    cs = solve_statics(m).cases["c"]
    assert cs.reactions["S0"][1] == pytest.approx(1000 * 0.7, rel=1e-12)
    assert cs.reactions["S1"][1] == pytest.approx(1000 * 0.3, rel=1e-12)
    assert cs.reactions["S0"][2] == pytest.approx(-500 * 0.4, rel=1e-12)
    assert cs.reactions["S1"][2] == pytest.approx(-500 * 0.6, rel=1e-12)
    assert cs.at(0.3).Mz == pytest.approx(1000 * 0.3 * 0.7, rel=1e-12)  # sagging > 0
    # My = −Σ_left Fz·(x − xi) = −(R_Az)·0.6 = −(−200)·0.6
    assert cs.at(0.6).My == pytest.approx(500 * 0.4 * 0.6, rel=1e-12)
    # resultant at x = 0.45 m, both planes linear between the loads
    mz = 700 * 0.45 - 1000 * 0.15
    my = 200 * 0.45
    assert cs.at(0.45).M == pytest.approx(math.hypot(mz, my), rel=1e-12)


def test_overhang_and_jumps():
    # Supports at 0 and L = 0.8 m, load P = -600 N at the overhang tip c = 0.2 m beyond B.
    # R_B = P(L + c)/L (up), R_A = −P·c/L (down); M_B = P·c.
    P, L, c = -600.0, 0.8, 0.2
    m = make([(1.0, 0.035, 0.028)], [0.0, L], [(L + c, P, 0, 0)])
    cs = solve_statics(m).cases["c"]
    assert cs.reactions["S1"][1] == pytest.approx(-P * (L + c) / L, rel=1e-12)
    assert cs.reactions["S0"][1] == pytest.approx(P * c / L, rel=1e-12)
    assert abs(cs.at(L).Mz) == pytest.approx(abs(P) * c, rel=1e-12)
    # shear jumps by the reaction across B, moment is continuous
    assert cs.at(L, +1).Vy - cs.at(L, -1).Vy == pytest.approx(cs.reactions["S1"][1], rel=1e-12)
    assert cs.at(L, +1).Mz == pytest.approx(cs.at(L, -1).Mz, rel=1e-12)
    # both sides of every support appear in the station arrays
    assert np.sum(np.isclose(cs.x, L)) == 2


def test_three_supports_indeterminate():
    # Continuous beam, two equal spans l, P at the middle of span 1 (standard result, e.g. AISC
    # Manual beam diagram "continuous beam - two equal spans - concentrated load at centre of one span"):
    # R1 = 13P/32, R2 = 11P/16, R3 = −3P/32.
    P, l = 1000.0, 0.5
    m = make([(2 * l, 0.03, 0.0)], [0.0, l, 2 * l], [(l / 2, -P, 0, 0)])
    cs = solve_statics(m).cases["c"]
    assert cs.reactions["S0"][1] == pytest.approx(13 * P / 32, rel=1e-9)
    assert cs.reactions["S1"][1] == pytest.approx(11 * P / 16, rel=1e-9)
    assert cs.reactions["S2"][1] == pytest.approx(-3 * P / 32, rel=1e-9)
    assert cs.deflection_y[np.isclose(cs.x, l)] == pytest.approx(0.0, abs=1e-15)


def test_uniform_midspan_deflection():
    # δ = P·L³/(48·E·I) under a central load on a uniform simply supported beam.
    P, L, od, idd = -2000.0, 0.9, 0.035, 0.028
    m = make([(L, od, idd)], [0.0, L], [(L / 2, P, 0, 0)])
    cs = solve_statics(m).cases["c"]
    I = math.pi / 64 * (od**4 - idd**4)
    delta = P * L**3 / (48 * STEEL.E * I)
    assert cs.deflection_y[np.argmin(np.abs(cs.x - L / 2))] == pytest.approx(delta, rel=1e-9)
    # end slope P·L²/(16·E·I)
    assert cs.slope_y[0] == pytest.approx(P * L**2 / (16 * STEEL.E * I), rel=1e-9)


def test_stepped_deflection_against_independent_integration():
    # Stepped shaft: w'' = M/(EI) integrated twice on a fine grid (trapezoid), then the linear term
    # that puts w = 0 at both bearings. Tolerance 1e-4: the trapezoid rule's error on 20 001 points.
    segs = [(0.15, 0.030, 0.0), (0.30, 0.040, 0.020), (0.25, 0.032, 0.0)]
    sup = [0.05, 0.62]
    m = make(segs, sup, [(0.25, -1500, 0, 0), (0.45, -800, 0, 0), (0.70, 300, 0, 0)])
    cs = solve_statics(m).cases["c"]
    x = np.linspace(0, 0.70, 20001)
    M = np.array([cs.at(v).Mz for v in x])
    EI = np.array([STEEL.E * m.shaft.segment_at(v).I for v in x])
    w = cumulative_trapezoid(cumulative_trapezoid(M / EI, x, initial=0), x, initial=0)
    wa, wb = np.interp(sup, x, w)
    w -= wa + (wb - wa) * (x - sup[0]) / (sup[1] - sup[0])
    probe = [0.0, 0.15, 0.3, 0.45, 0.7]
    ref = np.interp(probe, x, w)
    got = np.interp(probe, cs.x, cs.deflection_y)
    assert np.allclose(got, ref, rtol=1e-4, atol=1e-4 * np.max(np.abs(ref)))


def test_torque_diagram_between_hubs():
    # T = −Σ_left Ti: +100 N·m input at 0.2, −100 N·m out at 0.8 -> −100 N·m carried in between.
    m = make([(1.0, 0.03, 0.0)], [0.1, 0.9], [(0.2, 0, 0, 100.0), (0.8, 0, 0, -100.0)])
    cs = solve_statics(m).cases["c"]
    assert cs.at(0.5).T == pytest.approx(-100.0)
    assert cs.at(0.1).T == 0.0 and cs.at(0.9).T == 0.0
    assert cs.at(0.2, -1).T == 0.0 and cs.at(0.2, +1).T == pytest.approx(-100.0)
