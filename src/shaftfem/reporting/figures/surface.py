"""The outer surface of the FE mesh (bore and end faces removed) with the point fields the FE
figures draw, from the Result's FE field or from a stress.vtu file."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from shaftfem.fe.field import von_mises
from shaftfem.output.vtu import read_vtu

if TYPE_CHECKING:
    from shaftfem.output.results import Result


@dataclass
class Surface:
    """Outer surface of the FE mesh (bore and end faces removed), in mm.

    tris: corner-node triangles (one per boundary face); fine: for 10-node tetrahedra each
    face split at its mid-side nodes into 4 triangles, so mid-side peaks (where a P2 mesh
    often has its maximum) are drawn; equal to tris for linear meshes."""

    points: np.ndarray  # (n, 3) mm
    tris: np.ndarray  # (m, 3)
    fine: np.ndarray  # (4m, 3) or (m, 3)
    data: dict  # point arrays (all nodes; NaN off the surface where built from a Result)
    radius: np.ndarray  # (n,) mm
    theta: np.ndarray  # (n,) rad, atan2(z, y): angle about x from +y


_TET_FACES = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
# VTK / meshio tetra10 mid-side nodes: 4 on edge 01, 5 on 12, 6 on 02, 7 on 03, 8 on 13, 9 on 23;
# per local face (i, j, k) above, the nodes on its edges ij, jk, ik
_TET10_FACE_MIDS = np.array([[4, 5, 6], [4, 8, 7], [6, 9, 7], [5, 9, 8]])


def _surface(pts: np.ndarray, cells: list, data: dict, shaft) -> Surface | None:
    """The outer surface of a tetrahedral mesh (points in mm; ``cells`` [(cell type,
    connectivity)], 'tetra' or 'tetra10', or surface 'triangle'/'triangle6' blocks): its
    boundary faces less the bore and the end faces of ``shaft`` (a model Shaft, m)."""
    blocks = [c for t, c in cells if t in ("tetra", "tetra10")]
    tris_given = [c[:, :3] for t, c in cells if t in ("triangle", "triangle6")]
    fine = None
    if blocks:
        quad = all(b.shape[1] == 10 for b in blocks)
        t = np.concatenate([b if quad else b[:, :4] for b in blocks])
        loc = t[:, _TET_FACES]  # (nt, 4, 3) corners, face order kept
        f = np.sort(loc.reshape(-1, 3), axis=1).astype(np.int64)
        n = np.int64(len(pts) + 1)
        key = (f[:, 0] * n + f[:, 1]) * n + f[:, 2]
        _, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
        once = np.nonzero(cnt[inv] == 1)[0]
        faces = loc.reshape(-1, 3)[once]
        if quad:
            mids = t[:, _TET10_FACE_MIDS].reshape(-1, 3)[once]
            a, b, c = faces.T
            mab, mbc, mac = mids.T
            fine = np.concatenate(
                [np.stack(v, 1) for v in ((a, mab, mac), (mab, b, mbc), (mac, mbc, c), (mab, mbc, mac))]
            )
    elif tris_given:
        faces = np.concatenate(tris_given)
    else:
        return None
    r = np.hypot(pts[:, 1], pts[:, 2])
    th = np.arctan2(pts[:, 2], pts[:, 1])
    segs = shaft.segments
    L = shaft.length * 1e3
    edges = np.array([s.x0 * 1e3 for s in segs] + [L])
    si = np.clip(np.searchsorted(edges, pts[:, 0], side="right") - 1, 0, len(segs) - 1)
    rid = np.array([s.id * 1e3 / 2 for s in segs])[si]
    tol = 2e-3 * max(s.od * 1e3 for s in segs)
    on_bore = (rid > 0) & (np.abs(r - rid) < tol)
    on_end = (np.abs(pts[:, 0]) < tol) | (np.abs(pts[:, 0] - L) < tol)
    keep = ~(on_bore[faces].all(1) | on_end[faces].all(1))
    faces = faces[keep]
    fine = faces if fine is None else fine[np.tile(keep, 4)]
    data = {k: np.asarray(v, float) for k, v in data.items()}
    return Surface(points=pts, tris=faces, fine=fine, data=data, radius=r, theta=th)


def surface_of(result: Result) -> Surface | None:
    """The outer surface of the Result's FE mesh (boundary faces of its tetrahedra, less the bore
    and the end faces), points in mm, with the point data the figures draw, named as in
    stress.vtu: "<case>/von_mises_MPa" of every case, evaluated at the surface's nodes only (NaN
    elsewhere), and the fatigue stage's node fields. None when the 3D stage did not run."""
    fld = result.fe_field
    if fld is None or fld.cells is None:
        return None
    cells = np.asarray(fld.cells)
    surf = _surface(
        np.asarray(fld.nodes, float) * 1e3,
        [("tetra10" if cells.shape[1] == 10 else "tetra", cells)],
        {},
        result.model.shaft,
    )
    on = np.unique(surf.fine)
    n = len(surf.points)
    for name, case in result.model.cases.items():
        vm = np.full(n, np.nan)
        vm[on] = von_mises(fld.stress(case, nodes=on)) / 1e6
        surf.data[f"{name}/von_mises_MPa"] = vm
    node_fields = getattr(result.fatigue, "node_fields", None) or {}
    surf.data.update({k: np.asarray(v, float) for k, v in node_fields.items()})
    return surf


def read_surface(vtu_path: Path, result: Result) -> Surface | None:
    """The outer surface of a stress.vtu file (as :func:`surface_of` builds it from the Result's
    field; the shaft's bore and ends from ``result.model``). Points are returned in mm whatever
    the file's unit (detected from the shaft length). None if the file is missing or has no
    tetrahedra."""
    p = Path(vtu_path)
    if not p.is_file():
        return None
    pts, cells, point_data = read_vtu(p)
    L = result.model.shaft.length * 1e3
    span = float(pts[:, 0].max() - pts[:, 0].min()) if len(pts) else 0.0
    if span and abs(span - L / 1e3) < abs(span - L):
        pts = pts * 1e3
    return _surface(pts, cells, point_data, result.model.shaft)


def vm_field_name(surf: Surface, case: str) -> str | None:
    for k in (f"{case}/von_mises_MPa", f"{case}/von_mises", f"{case}:von_mises_MPa"):
        if k in surf.data:
            return k
    return None


FOS_FIELD = "fatigue_fos"  # node field of the fatigue stage in stress.vtu (NaN off the outer surface)
