"""The 3D model: gmsh geometry and mesh, scikit-fem assembly, solve, stress recovery, cross-check.

``shaftfem.fe.run(model, mesh)`` meshes, assembles, factors once, solves every unit load and
returns the :class:`~shaftfem.fe.field.FEField` of unit-load stress fields.
"""

from shaftfem.fe.assembly import (
    FEMesh,
    facet_quad,
    fe_mesh,
    from_shaft_mesh,
    full_from_upper,
    lame,
    load_vector,
    rigid_modes,
    stiffness,
)
from shaftfem.fe.field import FEField
from shaftfem.fe.linsolve import solve_constrained
from shaftfem.fe.recovery import nodal_stress
from shaftfem.fe.system import FESystem, build_system, run, solve_system

__all__ = [
    "FEField",
    "FEMesh",
    "FESystem",
    "build_system",
    "facet_quad",
    "full_from_upper",
    "lame",
    "load_vector",
    "nodal_stress",
    "rigid_modes",
    "run",
    "solve_constrained",
    "solve_system",
    "stiffness",
    "fe_mesh",
    "from_shaft_mesh",
]
