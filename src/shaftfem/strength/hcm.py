"""Material memory of the local stress-strain path of a repeated block (HCM), vectorised over locations.

The HCM method of Clormann & Seeger (*Rainflow-HCM: ein Zählverfahren für Betriebsfestigkeits-
nachweise auf werkstoffmechanischer Grundlage*, Stahlbau 55, 1986, 65-71; FKM-nonlinear 2019, §2.9)
counts closed hysteresis loops on the local stress-strain path with Masing's memory rules:

1. after a reversal the path follows a Masing branch (the doubled cyclic curve) from that reversal;
2. when the path reaches the stress of an earlier reversal whose loop it closes, the loop is
   counted and the path continues on the branch it had before that loop opened, as if the loop had
   never happened (memory 1 and 2);
3. when it exceeds the largest value of the first loading, it returns to the cyclic (initial) curve.

For a block repeated many times the stabilised path starts at the point of largest |s| on the
cyclic curve and closes there at the end of the block: every loop closes (rule 3 never acts
again) and each loop is counted once per block. The loops are then those of rainflow counting of
the block rotated to that point (ASTM E1049-85 for repeated histories; tested against the
``rainflow`` package), but each loop also knows where it sits: its tips' local stresses.

Which point is a reversal, which loop closes when and which branch each point lies on depend only
on the order of the elastic values, so locations whose rotated histories rank alike share one
:class:`HCMPath`; the local stresses along it are then evaluated for all of them at once
(:func:`local_loops`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shaftfem.strength.strainlife import CyclicCurve, notch_range, notch_stress


@dataclass(frozen=True)
class HCMPath:
    """The memory structure of a repeated block of m points whose point 0 has the largest |s|.

    parent[k]: the point whose branch point k lies on (-1 for point 0, on the cyclic curve);
    order: points in the order they are reached; cycles: the closed loops (i, j), i the point the
    loop's branch starts from, j its other tip (parent[j] == i), each once per block.
    """

    parent: tuple[int, ...]
    cycles: tuple[tuple[int, int], ...]


def hcm_path(values) -> HCMPath:
    """The HCM structure of one block of elastic values (any numbers ordered like them, e.g. ranks),
    point 0 being the one of largest |s|; the block closes back at point 0.

    >>> hcm_path([4.0, -1.0, 2.0, -3.0])     # 4 -> -1 -> 2 closes nothing; -3 passes -1: loop (-1, 2)
    HCMPath(parent=(-1, 0, 1, 0), cycles=((1, 2), (0, 3)))
    """
    v = [float(x) for x in values]
    m = len(v)
    parent = [-1] * m
    cycles: list[tuple[int, int]] = []
    stack = [0]
    for k in list(range(1, m)) + [0]:
        vk = v[k]
        # the loop from point 0 closes only at the block's end: a later value equal to point 0's (a tie,
        # which ranks may order either way) reaches the envelope but does not pass it
        while (len(stack) > 2 or (len(stack) == 2 and k == 0)) and abs(vk - v[stack[-1]]) >= abs(
            v[stack[-1]] - v[stack[-2]]
        ):
            cycles.append((stack[-2], stack[-1]))
            del stack[-2:]
        if k == 0:
            break
        parent[k] = stack[-1]
        nxt = v[(k + 1) % m]
        if (vk - v[parent[k]]) * (nxt - vk) < 0:  # a reversal: a branch may start from it
            stack.append(k)
    return HCMPath(tuple(parent), tuple(cycles))


def rotate_to_peak(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows of s (n, m) rotated to start at their largest |s|: (rotated values, original column per column)."""
    n, m = s.shape
    k0 = np.argmax(np.abs(s), axis=1)
    cols = (k0[:, None] + np.arange(m)[None, :]) % m
    return np.take_along_axis(s, cols, axis=1), cols


def unique_rows(ranks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(ranks, axis=0, return_inverse=True)`` of rows of ranks (n, m), values in
    [0, m): each row read as one base-m number (the first column most significant, so the
    numbers sort as the rows do) and those made unique, an order of magnitude faster than numpy's
    row sort (which sorts structured records); numpy's own where the number would not fit in 63 bits.

    >>> p, inv = unique_rows(np.array([[1, 0], [0, 1], [1, 0]]))
    >>> p.tolist(), inv.tolist()
    ([[0, 1], [1, 0]], [1, 0, 1])
    """
    n, m = ranks.shape
    if m < 2 or m**m >= 2**63 or n == 0:
        patterns, inverse = np.unique(ranks, axis=0, return_inverse=True)
        return patterns, inverse.ravel()
    weights = m ** np.arange(m - 1, -1, -1, dtype=np.int64)
    _, first, inverse = np.unique(ranks.astype(np.int64) @ weights, return_index=True, return_inverse=True)
    return ranks[first], inverse.ravel()


@dataclass
class LocalLoops:
    """Closed loops of a repeated block at each location (arrays (n, n_loops), Pa and strain) and the
    local stress at each point of the block (n, m), in the block's original point order.

    ``points[c]`` is the (i, j) pair of original point indices of loop column c, ``-1`` where the
    location has fewer loops than the widest pattern (their ε_a is 0: no damage)."""

    sigma: np.ndarray
    sigma_max: np.ndarray
    sigma_min: np.ndarray
    eps_a: np.ndarray
    ds: np.ndarray
    points: np.ndarray  # (n, n_loops, 2) int


def local_loops(s: np.ndarray, curve: CyclicCurve, rule: str = "neuber", Kp=None) -> LocalLoops:
    """HCM of the repeated block of elastic notch stresses s (n locations, m points, Pa): every closed
    loop's tips and strain amplitude, and the local stress at every point (module doc).

    Kp: the extended Neuber rule's plastic limit-load factor per location (n,) or one value.
    """
    s = np.asarray(s, float)
    n, m = s.shape
    rot, cols = rotate_to_peak(s)
    ranks = np.argsort(np.argsort(rot, axis=1, kind="stable"), axis=1)
    patterns, inverse = unique_rows(ranks)
    paths = [hcm_path(p) for p in patterns]
    width = max((len(p.cycles) for p in paths), default=0)
    sig_rot = np.zeros((n, m))
    out = LocalLoops(
        np.zeros((n, m)),
        np.zeros((n, width)),
        np.zeros((n, width)),
        np.zeros((n, width)),
        np.zeros((n, width)),
        np.full((n, width, 2), -1, int),
    )
    kp = None if Kp is None else np.broadcast_to(np.asarray(Kp, float), (n,))
    for g, path in enumerate(paths):
        rows = np.flatnonzero(inverse == g)
        r, kr = rot[rows], (None if kp is None else kp[rows])
        sig = np.zeros((rows.size, m))
        sig[:, 0] = notch_stress(r[:, 0], curve, rule, kr)
        for k in range(1, m):  # parents come before their children in block order
            p = path.parent[k]
            ds = r[:, k] - r[:, p]
            dsig, _ = notch_range(np.abs(ds), curve, rule, kr)
            sig[:, k] = sig[:, p] + np.sign(ds) * dsig
        sig_rot[rows] = sig
        for c, (i, j) in enumerate(path.cycles):
            ds = np.abs(r[:, j] - r[:, i])
            _, deps = notch_range(ds, curve, rule, kr)
            out.sigma_max[rows, c] = np.maximum(sig[:, i], sig[:, j])
            out.sigma_min[rows, c] = np.minimum(sig[:, i], sig[:, j])
            out.eps_a[rows, c] = 0.5 * deps
            out.ds[rows, c] = ds
            out.points[rows, c, 0], out.points[rows, c, 1] = cols[rows, i], cols[rows, j]
    np.put_along_axis(out.sigma, cols, sig_rot, axis=1)
    return out


def local_path(s, curve: CyclicCurve, rule: str = "neuber", Kp=None) -> tuple[np.ndarray, np.ndarray, tuple, tuple]:
    """The stabilised local path of one repeated block of elastic notch stresses s (m,), Pa: the local
    stress and strain at each point (in the block's order), each point's parent (the point its
    branch starts from; -1: on the cyclic curve) and the closed loops (i, j) (parent[j] == i). For
    figures and checks; :func:`local_loops` is the vectorised evaluation.

    >>> c = CyclicCurve(200e9, 1000e6, 0.2, 900e6, -0.1, 0.5, -0.6)
    >>> sig, eps, parent, loops = local_path([100e6, -100e6], c)
    >>> parent, loops, round(float(sig[0] + sig[1]), 6)
    ((-1, 0), ((0, 1),), 0.0)
    """
    s = np.asarray(s, float)
    m = s.size
    k0 = int(np.argmax(np.abs(s)))
    order = [(k0 + i) % m for i in range(m)]
    path = hcm_path(s[order])
    sig, eps = np.zeros(m), np.zeros(m)
    sig[k0] = float(notch_stress(s[k0], curve, rule, Kp))
    eps[k0] = float(curve.strain(sig[k0]))
    parent = [-1] * m
    for j in range(1, m):
        k, p = order[j], order[path.parent[j]]
        ds = s[k] - s[p]
        dsig, deps = notch_range(abs(ds), curve, rule, Kp)
        sig[k], eps[k] = sig[p] + np.sign(ds) * dsig, eps[p] + np.sign(ds) * deps
        parent[k] = p
    return sig, eps, tuple(parent), tuple((order[i], order[j]) for i, j in path.cycles)
