"""The alternating and mean stress of a node's stress history: the longest von Mises chord of the
ellipses a rotating shaft traces per state (a 36-angle grid polished by Newton), or of the points of
steady states (module doc of :mod:`shaftfem.assess.fatigue`).
"""

from __future__ import annotations

import numpy as np

from shaftfem.fe.threads import run_all, workers

N_THETA = 36  # shaft angles sampled per state before the Newton polish
GRID_CHUNK = 48  # nodes per grid product: their (48, 36, 36) squared chords stay in the
#                            core's cache (0.5 MB); much larger chunks spill it (benchmarks/bench_fe.py)


def major_angle(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Shaft angle θ* of the largest |b·cosθ + c·sinθ| (rows of (n, 6)): the ellipse's major axis.

    >>> float(major_angle(np.array([[1.0, 0, 0, 0, 0, 0]]), np.array([[0, 2.0, 0, 0, 0, 0]]))[0]) == np.pi / 2
    True
    """
    return 0.5 * np.arctan2(2 * (b * c).sum(-1), (b * b).sum(-1) - (c * c).sum(-1))


def sections_at(shaft, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(od, id) (m) of the segment at each x (m), the right one at a step (Shaft.segment_at's
    rule, vectorised over the surface nodes)."""
    segs = shaft.segments
    k = np.clip(np.searchsorted([sg.x1 for sg in segs], x, side="right"), 0, len(segs) - 1)
    return np.array([sg.od for sg in segs])[k], np.array([sg.id for sg in segs])[k]


def ellipse_semi_major(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Largest semi-axis of the ellipse b·cosθ + c·sinθ (rows of (n, 6))."""
    bb, cc, bc = (b * b).sum(-1), (c * c).sum(-1), (b * c).sum(-1)
    return np.sqrt(np.maximum(0.5 * (bb + cc) + np.sqrt(0.25 * (bb - cc) ** 2 + bc**2), 0.0))


def chord_static(P: np.ndarray):
    """Longest chord among k points per node: P (n, k, 6) -> (p, q) endpoints (n, 6) each."""
    d2 = ((P[:, :, None, :] - P[:, None, :, :]) ** 2).sum(-1)
    n, k = P.shape[:2]
    flat = d2.reshape(n, -1).argmax(1)
    i, j = flat // k, flat % k
    idx = np.arange(n)
    return P[idx, i], P[idx, j]


def _ellipse_point(a, b, c, t):
    return a + b * np.cos(t)[:, None] + c * np.sin(t)[:, None]


def _polish_chord(a1, b1, c1, a2, b2, c2, t1, t2, dmax, iters=8):
    """Newton ascent of |P1(t1) - P2(t2)|² over the two angles, one step at most dmax,
    a step kept only if it lengthens the chord. Rows are nodes. A row whose step is refused
    would be offered the same step again: it leaves the iteration (the same answer, bit for
    bit; most rows converge in three or four steps)."""
    p, q = _ellipse_point(a1, b1, c1, t1), _ellipse_point(a2, b2, c2, t2)
    f = ((p - q) ** 2).sum(-1)
    t1, t2 = np.array(t1, dtype=float), np.array(t2, dtype=float)
    live = np.arange(len(f))
    for _ in range(iters):
        if not live.size:
            break
        A1, B1, C1, A2, B2, C2 = (v[live] for v in (a1, b1, c1, a2, b2, c2))
        u1, u2, P, Q = t1[live], t2[live], p[live], q[live]
        d1 = -B1 * np.sin(u1)[:, None] + C1 * np.cos(u1)[:, None]
        d2 = -B2 * np.sin(u2)[:, None] + C2 * np.cos(u2)[:, None]
        D = P - Q
        g1, g2 = 2 * (D * d1).sum(-1), -2 * (D * d2).sum(-1)
        h11 = 2 * ((d1 * d1).sum(-1) - (D * (P - A1)).sum(-1))
        h22 = 2 * ((d2 * d2).sum(-1) + (D * (Q - A2)).sum(-1))
        h12 = -2 * (d1 * d2).sum(-1)
        det = h11 * h22 - h12**2
        ok = (h11 < 0) & (det > 0)  # negative definite: a maximum nearby
        safe = np.where(ok, det, 1.0)
        s1 = np.clip(np.where(ok, -(h22 * g1 - h12 * g2) / safe, 0.0), -dmax, dmax)
        s2 = np.clip(np.where(ok, -(-h12 * g1 + h11 * g2) / safe, 0.0), -dmax, dmax)
        p_n, q_n = _ellipse_point(A1, B1, C1, u1 + s1), _ellipse_point(A2, B2, C2, u2 + s2)
        f_n = ((p_n - q_n) ** 2).sum(-1)
        acc = f_n > f[live]
        rows = live[acc]
        t1[rows], t2[rows] = u1[acc] + s1[acc], u2[acc] + s2[acc]
        p[rows], q[rows], f[rows] = p_n[acc], q_n[acc], f_n[acc]
        live = rows
    return p, q, f


def chord_rotating(a, b, c, n_theta=N_THETA, chunk=GRID_CHUNK):
    """Longest chord of the union over states of the ellipses a + b·cosθ + c·sinθ.

    a, b, c: (n, k, 6). Within one state the longest chord is the major axis (closed form);
    between two states a grid search over (θ1, θ2) is polished by Newton. Returns the chord's
    endpoints p, q (n, 6) and the largest point norm of the history (n,; grid + endpoints).
    """
    n, k, _ = a.shape
    bb, cc, bc = (b * b).sum(-1), (c * c).sum(-1), (b * c).sum(-1)
    t_major = 0.5 * np.arctan2(2 * bc, bb - cc)  # (n, k)
    E = b * np.cos(t_major)[..., None] + c * np.sin(t_major)[..., None]
    f_same = 4 * (E * E).sum(-1)
    best = f_same.argmax(1)
    rows = np.arange(n)
    p, q = a[rows, best] + E[rows, best], a[rows, best] - E[rows, best]
    f = f_same[rows, best]

    th = 2 * np.pi * np.arange(n_theta) / n_theta
    ct, st = np.cos(th), np.sin(th)
    aa, ab, ac = (a * a).sum(-1), (a * b).sum(-1), (a * c).sum(-1)
    # |P(θ)|² = α·U(θ) in the degree-2 trigonometric basis U = (1, cos, sin, cos 2θ, sin 2θ)
    alpha = np.stack([aa + 0.5 * (bb + cc), 2 * ab, 2 * ac, 0.5 * (bb - cc), bc], -1)  # (n, k, 5)
    U = np.column_stack([np.ones(n_theta), ct, st, np.cos(2 * th), np.sin(2 * th)])  # (N, 5)
    vmax = np.sqrt(np.maximum((alpha @ U.T).max(axis=(1, 2)), 0.0))  # grid |P| max
    for c1 in range(k):
        B1 = np.stack([a[:, c1], b[:, c1], c[:, c1]], 1)  # (n, 3, 6)
        for c2 in range(c1 + 1, k):
            B2 = np.stack([a[:, c2], b[:, c2], c[:, c2]], 1)
            # |P1(θi) - P2(θj)|² = U(θi)·Q·U(θj): |P1|² in the column of U(θj)'s constant,
            # |P2|² in the row of U(θi)'s, the cross term -2 P1·P2 in the first 3x3 block
            Q = np.zeros((n, 5, 5))
            Q[:, :3, :3] = -2.0 * np.einsum("npk,nqk->npq", B1, B2)
            Q[:, :, 0] += alpha[:, c1]
            Q[:, 0, :] += alpha[:, c2]
            i = np.empty(n, int)
            j = np.empty(n, int)
            parts = np.array_split(np.arange(n), workers())

            def grid(r, Q=Q, i=i, j=j):
                for s0 in range(r[0], r[-1] + 1, chunk) if r.size else ():
                    sl = slice(s0, min(r[-1] + 1, s0 + chunk))
                    flat = ((U @ Q[sl]) @ U.T).reshape(sl.stop - sl.start, -1).argmax(1)
                    i[sl], j[sl] = flat // n_theta, flat % n_theta

            # parts fill disjoint rows; numpy releases the GIL in the products: every core
            run_all(grid, parts)

            def polish(r, c1=c1, c2=c2, i=i, j=j):
                return _polish_chord(
                    a[r, c1], b[r, c1], c[r, c1], a[r, c2], b[r, c2], c[r, c2], th[i[r]], th[j[r]], np.pi / n_theta
                )

            done = run_all(polish, parts)
            pc, qc, fc = (np.concatenate([d[m] for d in done]) for m in range(3))
            longer = fc > f
            p, q, f = np.where(longer[:, None], pc, p), np.where(longer[:, None], qc, q), np.where(longer, fc, f)
    vmax = np.maximum(vmax, np.maximum(np.linalg.norm(p, axis=1), np.linalg.norm(q, axis=1)))
    return p, q, vmax
