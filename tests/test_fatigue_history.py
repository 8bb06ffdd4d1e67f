"""The FE stress-history reduction: longest von Mises chord of a rotating, cycling history.

Checked against brute force (a dense 1440-angle grid, i.e. 0.25° steps, whose chord
falls short of the true maximum by at most 1 - cos(π/1440) ≈ 2.4e-6: tolerance 5e-6), and
against the closed forms a single ellipse has (its major axis).
"""

import math

import numpy as np
import pytest

from shaftfem.assess import fatigue
from shaftfem.fe.field import von_mises, von_mises_coordinates


def brute_chord(a, b, c, n=1440):
    th = 2 * np.pi * np.arange(n) / n
    P = (a[:, None, :] + b[:, None, :] * np.cos(th)[None, :, None] + c[:, None, :] * np.sin(th)[None, :, None]).reshape(
        -1, a.shape[-1]
    )
    sq = (P * P).sum(1)
    d2 = sq[:, None] + sq[None, :] - 2 * P @ P.T
    return math.sqrt(d2.max()), math.sqrt(sq.max())


@pytest.mark.parametrize("k", [1, 2, 3])
def test_chord_matches_brute_force(k):
    rng = np.random.default_rng(42 + k)
    n = 6
    a, b, c = (rng.normal(size=(n, k, 6)) for _ in range(3))
    a *= rng.uniform(0.2, 2.0, size=(n, k, 1))
    p, q, vmax = fatigue.chord_rotating(a, b, c)
    got = np.linalg.norm(p - q, axis=1)
    for m in range(n):
        ref, ref_max = brute_chord(a[m], b[m], c[m])
        # never longer than a real chord, and within the brute force's own grid error
        assert got[m] == pytest.approx(ref, rel=5e-6)
        assert vmax[m] >= ref_max * (1 - 1e-2)  # point-norm max is sampled at 10°: ≥ cos(5°)


def test_single_ellipse_major_axis():
    # pure bending b = (σ, 0...), c = (0, σ/2 ...): semi-major |b|, chord 2|b|, centre a
    a = np.array([[[0, 0, 0, 0, 0, 5.0]]])
    b = np.array([[[3.0, 0, 0, 0, 0, 0]]])
    c = np.array([[[0, 1.5, 0, 0, 0, 0]]])
    p, q, _ = fatigue.chord_rotating(a, b, c)
    assert np.linalg.norm(p - q) == pytest.approx(6.0)
    assert (p + q) / 2 == pytest.approx(a[0])


def test_vm_coords_norm_is_von_mises():
    rng = np.random.default_rng(1)
    s = rng.normal(size=(50, 6))
    assert np.linalg.norm(von_mises_coordinates(s), axis=1) == pytest.approx(von_mises(s), rel=1e-12)
    # hydrostatic stress has no von Mises part
    assert np.linalg.norm(von_mises_coordinates(np.array([[2.0, 2.0, 2.0, 0, 0, 0]]))) == pytest.approx(0.0, abs=1e-12)


def test_static_chord_and_steady_state():
    P = np.array([[[1.0, 0, 0, 0, 0, 0], [0, 0, 0, 2.0, 0, 0], [0.5, 0, 0, 0, 0, 0]]])
    p, q = fatigue.chord_static(P)
    assert np.linalg.norm(p - q) == pytest.approx(math.sqrt(5.0))
    p, q = fatigue.chord_static(P[:, :1])
    assert np.linalg.norm(p - q) == 0.0
