"""VTU files of the FE fields (meshio, tetra10): written for ParaView, read back for the report."""

from __future__ import annotations

import meshio
import numpy as np

from shaftfem.fe.field import FEField, principal_closed_form, von_mises
from shaftfem.model import Model
from shaftfem.model.hooks import checkpoint


def write_vtu(path, model: Model, field: FEField, extra_point_data: dict | None = None) -> None:
    """Write the mesh with per-case displacement (m), stress tensor (Voigt xx yy zz xy yz
    xz), von Mises and principal stresses (MPa) as point data named "<case>/<quantity>",
    plus ``extra_point_data`` (name -> one value or row per node), via meshio (tetra10)."""
    data = {}
    for name, case in model.cases.items():
        s = field.stress(case)
        data[f"{name}/displacement_m"] = field.displacement(case)
        data[f"{name}/stress_MPa"] = s / 1e6
        data[f"{name}/von_mises_MPa"] = von_mises(s) / 1e6
        data[f"{name}/principal_MPa"] = principal_closed_form(s) / 1e6  # eigvalsh to 1e-8 |σ|: float32 holds less
    for k, v in (extra_point_data or {}).items():
        data[k] = np.asarray(v)
    # float32 halves the file; 7 digits are more than the stresses have
    data = {k: v.astype(np.float32) if v.dtype.kind == "f" else v for k, v in data.items()}
    meshio.write(str(path), meshio.Mesh(field.nodes, [("tetra10", field.cells)], point_data=data))
    checkpoint("vtu:written")  # tests: killed with the VTU complete in the staging folder only


def read_vtu(path):
    """(points (n, 3), [(cell type, connectivity)], point_data dict) of a VTU file, via meshio."""
    m = meshio.read(str(path))
    return np.asarray(m.points, float), [(c.type, np.asarray(c.data)) for c in m.cells], dict(m.point_data)
