"""STL of the shaft's surface (trimesh), in mm as CAD tools expect."""

from __future__ import annotations

from pathlib import Path

from shaftfem.fe.geometry import shaft_and_seats, surface_triangles


def write_stl(model_or_shaft, path, size: float | None = None) -> dict:
    """Write the shaft's surface as STL (trimesh, in mm as CAD tools expect) and check it.

    Returns {"path", "triangles", "watertight", "volume_m3", "closed_form_volume_m3",
    "rel_error", "mass_kg" (when a Model with a material is given)}; the closed form is
    :meth:`Shaft.volume` (segments minus keyseat prisms). Raises RuntimeError if the surface
    is not watertight or misses the closed form by more than 0.5 %.
    """
    import trimesh  # 0.3 s to import: only when an STL is written (shaftfem check: in its child)

    shaft, _, density = shaft_and_seats(model_or_shaft)
    v, f = surface_triangles(model_or_shaft, size)
    mesh = trimesh.Trimesh(vertices=v, faces=f, process=True)
    if mesh.volume < 0:  # OCC's orientation convention flipped: turn all at once
        mesh.invert()
    vol = float(mesh.volume)
    ref = shaft.volume()
    out = {
        "path": str(path),
        "triangles": int(len(mesh.faces)),
        "watertight": bool(mesh.is_watertight and mesh.is_winding_consistent),
        "volume_m3": vol,
        "closed_form_volume_m3": ref,
        "rel_error": vol / ref - 1,
    }
    if density is not None:
        out["mass_kg"] = vol * density
    if not out["watertight"]:
        raise RuntimeError(f"{shaft.name}: the STL surface is not watertight")
    if abs(out["rel_error"]) > 0.005:
        raise RuntimeError(
            f"{shaft.name}: STL volume {vol * 1e9:.0f} mm³ is {out['rel_error']:+.2%} "
            f"off the closed form {ref * 1e9:.0f} mm³"
        )
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    mesh.apply_scale(1e3)
    mesh.export(str(path))
    return out
