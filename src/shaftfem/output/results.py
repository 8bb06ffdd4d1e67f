"""The result of a check and its results file (contract schema shaftfem-results/1).

:class:`Result` is the typed :class:`~shaftfem.assess.pipeline.Assessment` (SI) that knows
where its input came from; :meth:`Result.to_dict` is the results JSON, in the contract's file
units (mm, MPa, N·m): the only place that conversion happens.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

from shaftfem._version import __version__
from shaftfem.assess.din743 import STANDARD as DIN743_STANDARD
from shaftfem.assess.din743 import surface_rz
from shaftfem.assess.local_strain import SN_FLOOR
from shaftfem.assess.pipeline import Assessment
from shaftfem.fe.submodel import CUT_FEATURE_D, CUT_SEAT_D
from shaftfem.io.atomic import atomic_write
from shaftfem.output.fmt import mm, mpa, shown
from shaftfem.output.remedies import remedies_json
from shaftfem.strength.din743 import K1, K1_equation

SCHEMA = "shaftfem-results/1"


def significant(x, nd: int = 6):
    """``nd`` significant digits for the results file; inf as the string 'infinite'.

    >>> significant(52.36250000000001), significant(float("inf"))
    (52.3625, 'infinite')
    """
    if x is None:
        return None
    if isinstance(x, str):
        return x
    x = float(x)
    if math.isinf(x):
        return "infinite"
    if x == 0:
        return 0.0
    return float(f"{x:.{nd}g}")


def _mm(x):
    """m -> mm (output.fmt.mm), to the results file's significant digits."""
    return significant(mm(x))


def _mpa(x):
    """Pa -> MPa (output.fmt.mpa), to the results file's significant digits."""
    return significant(mpa(x))


def file_sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _case_json(a: Assessment, name: str) -> dict:
    cs = a.statics.cases[name]
    st = a.closed.cases[name]
    c = st.critical()
    Mmax, xM = cs.max_moment()
    defl = np.hypot(cs.deflection_y, cs.deflection_z)
    i_d = int(np.argmax(defl))
    out = {
        "description": a.model.cases[name].description,
        "reactions_N": {s: [significant(v[1]), significant(v[2])] for s, v in cs.reactions.items()},
        "axial_reactions_N": {s: significant(v[0]) for s, v in cs.reactions.items()},
        "critical": {
            "x_mm": _mm(c.x),
            "od_mm": _mm(c.od),
            "id_mm": _mm(c.id),
            "bending_moment_Nm": significant(c.M),
            "torque_Nm": significant(abs(c.T)),
            "sigma_bending_MPa": _mpa(c.sigma_b),
            "tau_torsion_MPa": _mpa(c.tau),
            "sigma_axial_MPa": _mpa(c.sigma_axial),
            "sigma_mnst_MPa": _mpa(c.sigma_mnst),
            "sigma_von_mises_MPa": _mpa(c.sigma_vm),
        },
        "max_bending_moment_Nm": significant(Mmax),
        "max_bending_moment_x_mm": _mm(xM),
        "max_torque_Nm": significant(float(np.max(np.abs(cs.T)))),
        "max_deflection_mm": _mm(defl[i_d]),
        "max_deflection_x_mm": _mm(cs.x[i_d]),
        "bearing_slopes_rad": {k: significant(v) for k, v in cs.bearing_slopes(a.model.supports).items()},
        "diagram": {
            "x_mm": [_mm(v) for v in cs.x],
            "Vy_N": [significant(v) for v in cs.Vy],
            "Vz_N": [significant(v) for v in cs.Vz],
            "Mz_Nm": [significant(v) for v in cs.Mz],
            "My_Nm": [significant(v) for v in cs.My],
            "M_Nm": [significant(v) for v in cs.M],
            "T_Nm": [significant(v) for v in cs.T],
            "deflection_mm": [_mm(v) for v in defl],
            "sigma_bending_MPa": [_mpa(v) for v in st.sigma_b],
            "tau_torsion_MPa": [_mpa(v) for v in st.tau],
            "sigma_mnst_MPa": [_mpa(v) for v in st.sigma_mnst],
            "sigma_von_mises_MPa": [_mpa(v) for v in st.sigma_vm],
        },
    }
    if a.fe_cases is not None and name in a.fe_cases:
        out["fe"] = fe_case_json(a.fe_cases[name])
    return out


def _key_json(a: Assessment, k) -> dict:
    w = k.worst
    return {
        "keyseats": list(next(kk.keyseats for kk in a.model.keys if kk.name == k.name)),
        "material": next(kk.material.name for kk in a.model.keys if kk.name == k.name),
        "standard": next(kk.standard for kk in a.model.keys if kk.name == k.name),  # b, h, t1 from it (None: given)
        "governing_case": k.governing_case,
        "torque_Nm": significant(w.torque),
        "shear_MPa": _mpa(w.shear),
        "crushing_MPa": _mpa(w.crushing),
        "fos_shear": significant(k.fos_shear),
        "fos_crushing": significant(k.fos_crushing),
        "crushing_shaft_MPa": _mpa(w.crushing_shaft),
        "crushing_hub_MPa": _mpa(w.crushing_hub),
        "fos_crushing_shaft": significant(k.fos_crushing_shaft),
        "fos_crushing_hub": significant(k.fos_crushing_hub),
        "fos_crushing_textbook": significant(k.fos_crushing_textbook),
        "bearing_length_mm": _mm(k.bearing_length),
        "form": k.form,
        "keys_carrying": significant(k.n_eff),
        "hub_material": k.hub_material,
        "crushing_shaft_allowable_MPa": _mpa(k.crush_shaft_allow),
        "crushing_hub_allowable_MPa": _mpa(k.crush_hub_allow),
        "fos": significant(k.fos),
        "shear_allowable_MPa": _mpa(k.shear_allow),
        "crushing_allowable_MPa": _mpa(k.crush_allow),
        "paper_crushing_allowable_MPa": _mpa(k.paper_crush_allow),
        "dimensions_mm": {"d": _mm(k.d), "b": _mm(k.b), "h": _mm(k.h), "L": _mm(k.L), "t1": _mm(k.t1)},
        "keys_sharing_torque": k.sharing,
        "din6892_method_c": {
            "pressure_MPa": _mpa(w.din_pressure),
            "allowable_MPa": _mpa(k.din_allow),
            "fos": significant(k.fos_din),
        },
        "per_case": {
            c: {"torque_Nm": significant(v.torque), "shear_MPa": _mpa(v.shear), "crushing_MPa": _mpa(v.crushing)}
            for c, v in k.per_case.items()
        },
        "fatigue": None
        if k.fatigue is None
        else {
            "tau_a_MPa": _mpa(k.fatigue.tau_a),
            "tau_m_MPa": _mpa(k.fatigue.tau_m),
            "fos": significant(k.fatigue.fos),
            "fos_yield": significant(k.fatigue.fos_yield),
            "criterion": k.fatigue.criterion,
            "cycle": list(k.fatigue.cycle),
        },
    }


def _model_json(a: Assessment) -> dict:
    m = a.model
    mat = m.material
    return {
        "shaft": {
            "name": m.shaft.name,
            "length_mm": _mm(m.shaft.length),
            "segments": [
                {
                    "x0_mm": _mm(s.x0),
                    "length_mm": _mm(s.length),
                    "od_mm": _mm(s.od),
                    "id_mm": _mm(s.id),
                    "fillet_mm": _mm(s.fillet),
                }
                for s in m.shaft.segments
            ],
            "keyseats": [
                {
                    "name": k.name,
                    "x_mm": _mm(k.x),
                    "length_mm": _mm(k.length),
                    "width_mm": _mm(k.width),
                    "depth_mm": _mm(k.depth),
                    "angle_deg": significant(math.degrees(k.angle)),
                    "profile": k.profile,
                    "fillet_mm": _mm(k.fillet),
                }
                for k in m.shaft.keyseats
            ],
            "mass_kg": significant(m.shaft.volume() * mat.density),
        },
        "material": {
            "name": mat.name,
            "E_MPa": _mpa(mat.E),
            "nu": mat.nu,
            "Sut_MPa": _mpa(mat.Sut),
            "Sy_MPa": _mpa(mat.Sy),
            "density_kg_m3": significant(mat.density),
            "sources": mat.sources,
            "basis": mat.basis,
            "minimum": None
            if mat.minimum is None
            else {"Sut_MPa": _mpa(mat.minimum[0]), "Sy_MPa": _mpa(mat.minimum[1]), "source": mat.minimum_source},
            **({"din743": din743_material_json(mat.din743)} if mat.din743 is not None else {}),
        },
        "surface": m.finish.outer,
        "surfaces": {w: m.finish.of(w) for w in ("outer", "bore", "keyseat")},
        "roughness_Rz_um": {w: significant(surface_rz(m, w) * 1e6) for w in ("outer", "bore", "keyseat")},
        "reliability": m.reliability,
        "supports": [
            {"name": s.name, "x_mm": _mm(s.x), "width_mm": _mm(s.width), "axial": s.axial} for s in m.supports
        ],
        "loads": {
            c.name: [
                {
                    "name": ld.name,
                    "x_mm": _mm(ld.x),
                    "width_mm": _mm(ld.width),
                    "Fy_N": significant(ld.Fy),
                    "Fz_N": significant(ld.Fz),
                    "Fx_N": significant(ld.Fx),
                    "torque_Nm": significant(ld.torque),
                }
                for ld in c.loads
            ]
            for c in m.cases.values()
        },
    }


def _static_json(a: Assessment) -> dict:
    vm, case = a.closed.max_von_mises
    crit = a.closed.cases[case].critical()
    gov = a.static_governing
    out = {
        "fos": significant(a.static_fos),
        "required": a.model.required_fos.static,
        "governing_case": gov.case,
        "governed_by": gov.method + (f" ({gov.feature})" if gov.feature else ""),
        "x_mm": _mm(gov.x),
        "method": gov.method,
        "gross": {
            "fos": significant(a.closed.static_fos),
            "case": case,
            "x_mm": _mm(crit.x),
            "sigma_von_mises_MPa": _mpa(vm),
        },
        "sigma_von_mises_MPa": _mpa(vm),
        "Sy_MPa": _mpa(a.model.material.Sy),
        "checks": [
            {
                "method": c.method,
                "fos": significant(c.fos),
                "at_mm": decimals(c.x * 1e3, 3),
                "case": c.case,
                "feature": c.feature,
                "sigma_MPa": _mpa(c.sigma),
                "tau_MPa": _mpa(c.tau),
                "note": c.note,
                **_line_json(c.line, a.model.material.Sy),
            }
            for c in a.static
        ],
    }
    if a.fe_cases:
        peak_case = max(a.fe_cases, key=lambda c: a.fe_cases[c].max_von_mises)
        peak = a.fe_cases[peak_case].max_von_mises / MPA
        out["fe_peak"] = {
            "case": peak_case,
            "von_mises_MPa": significant(peak),
            "Sy_over_peak": significant(a.model.material.Sy / 1e6 / peak),
            "note": "elastic notch peak; a value below 1 means local yielding at the notch, "
            "judged by the 'FE local' check with its plastic support factor",
        }
    return out


def _line_json(ln, Sy: float) -> dict:
    """The linearized checks' governing stress classification line (assess.static.LinearizedLine):
    membrane and membrane + bending von Mises and tensors in the line's frame (n, t, x), or the
    shakedown range, with the limits they are held against."""
    if ln is None:
        return {}
    comps = ("nn", "tt", "xx", "nt", "tx", "nx")
    line = {
        "from_mm": [_mm(v) for v in ln.line.start],
        "to_mm": [_mm(v) for v in ln.line.end],
        "where": ln.line.where,
        "thickness_mm": _mm(ln.line.t),
        "frame": "n along the line (bore to keyseat), t = n × x, x the shaft axis",
    }
    if ln.range is not None:
        return {
            "range_MPa": _mpa(ln.range),
            "limit_MPa": _mpa(2 * Sy),
            "states": list(ln.states),
            "angles_deg": [significant(math.degrees(v)) for v in ln.angles],
            "line": line,
        }
    return {
        "membrane_MPa": _mpa(ln.sigma_m),
        "membrane_bending_MPa": _mpa(ln.sigma_mb),
        "membrane_limit_MPa": _mpa(Sy),
        "membrane_bending_limit_MPa": _mpa(1.5 * Sy),
        "angle_deg": significant(math.degrees(ln.angle)),
        "end": "bore" if ln.end == 0 else "keyseat",
        "membrane_tensor_MPa": dict(zip(comps, (_mpa(v) for v in ln.membrane))),
        "bending_tensor_MPa": dict(zip(comps, (_mpa(v) for v in ln.bending))),
        "line": line,
    }


@dataclass
class Result(Assessment):
    """A check's typed outputs (:class:`Assessment`), its input file and the files written from it.

    ``verdict`` is 'pass' or 'fail'; ``checks`` every safety factor against its requirement.
    """

    source: Path | None = None
    files: dict = field(default_factory=dict)  # kind -> path of every output written
    run: dict = field(default_factory=dict)  # {"id", "files"} of the output set written (io.atomic)
    remedies: list = field(default_factory=list)  # studies.remedy.Remedy: what passes the failing checks
    remedies_status: str = "skipped"  # computed | not needed | skipped (output.remedies)

    @classmethod
    def of(cls, a: Assessment, source=None) -> "Result":
        """The Result of an assessment (``source``: the load-case file, default the model's)."""
        return cls(**{f.name: getattr(a, f.name) for f in fields(Assessment)}, source=Path(source or a.model.source))

    def to_dict(self) -> dict:
        """The results JSON as a dict (contract keys, file units)."""
        res = build(self, self.source)
        res["remedies"], res["remedies_status"] = remedies_json(self, significant)
        if self.files:
            res["files"] = {k: str(v) for k, v in self.files.items()}
        if self.run:
            res["run"] = dict(self.run)
        return res

    def write_json(self, path) -> Path:
        """Write :meth:`to_dict` as JSON at ``path``; returns the path."""
        write(self.to_dict(), Path(path))
        return Path(path)


def build(a: Assessment, source: Path | None = None) -> dict:
    """The results dict of an assessment (see :meth:`Result.to_dict`)."""
    m = a.model
    src = Path(source or m.source)
    res = {
        "schema": SCHEMA,
        "name": m.name,
        "shaftfem_version": __version__,
        "input": {"file": str(src), "sha256": file_sha256(src) if src.is_file() else None},
        "verdict": a.verdict,
        "verdict_provisional": a.provisional or None,
        "checks": {c.name: {"fos": significant(c.fos), "required": c.required, "pass": c.passed} for c in a.checks},
        "notes": list(m.notes),
        "warnings": list(a.warnings),
        "model": _model_json(a),
        "cases": {n: _case_json(a, n) for n in m.cases},
        "keys": {n: _key_json(a, k) for n, k in a.keys.items()},
        "static": _static_json(a),
        "timings_s": dict(a.timings),
    }
    if a.basis is not None:
        res["strength_basis"] = basis_json(a.basis)
    res["fatigue"] = fatigue_json(a.fatigue, a.model)
    _life_hours(a, res["fatigue"])
    if a.duty is not None:
        res["fatigue"]["duty"] = duty_json(a.duty)
    if a.din743 is not None:
        res["din743"] = din743_json(a.din743, a.model)
    if a.dynamics is not None:
        res["dynamics"] = dynamics_json(a.dynamics)
    if a.fe_field is not None:
        res["mesh"] = mesh_facts(a.fe_field)
        if a.convergence is not None:
            res["mesh"]["convergence"] = convergence_json(a.convergence)
        if a.fe_field.info.get("submodels"):
            res["mesh"]["submodels"] = submodels_json(a.fe_field.info)
        res["fe_loads"] = {
            "torque_input": dict(a.fe_field.info.get("torque_input", {})),
            "note": "a keyed hub's torque enters through its keys (the sense of the torque picks "
            "the loaded flank): 'contact', the tractions of key, keyseat and hub bore in "
            "plane-strain contact where the hub's geometry is given (hub: {od, length}), else "
            "'uniform flank', uniform pressure on the loaded flank (DIN 6892 method C), or "
            "'seat' (fe_torque: seat); the key's lateral force balanced on the hub seat; "
            "radial forces act on the seat",
        }
    return res


def basis_json(b) -> dict:
    """``strength_basis``: each material's basis (minimum | typical | unstated) and, where one is
    typical with a known minimum, every verdict check's FOS on the specified minimum beside it."""
    return {
        "materials": [
            {
                "part": m.part,
                "material": m.material,
                "basis": m.basis,
                "Sut_MPa": _mpa(m.Sut),
                "Sy_MPa": _mpa(m.Sy),
                "minimum": None
                if m.minimum is None
                else {"Sut_MPa": _mpa(m.minimum[0]), "Sy_MPa": _mpa(m.minimum[1]), "source": m.source},
            }
            for m in b.materials
        ],
        "fos_on_minimum": {k: significant(v) for k, v in b.fos_minimum.items()},
        "method": "every verdict check again with each material's specified minimum Sut and Sy (the linearized "
        "static checks scaled by Sy_min/Sy); fatigue only where it passes on the values in use "
        "(null: not run again)",
        "warning": b.warning or None,
    }


MESH_KEYS = (
    "nodes",
    "elements",
    "dofs",
    "order",
    "preset",
    "solver",
    "min_scaled_jacobian",
    "peak_tolerance",
    "warnings",
)


def _richardson_json(r, scale: float = 1.0, unit: str = "") -> dict:
    return {
        f"values{unit}": [v / scale for v in r.values],
        f"estimate{unit}": r.estimate / scale,
        f"error{unit}": r.error / scale,
        "rel_error": r.rel_error,
        "order": r.order,
        "order_observed": r.observed,
        "trend": r.trend,
    }


def convergence_json(c) -> dict:
    """``mesh.convergence``: the levels, each keyseat's von Mises peak per case and level with its
    Richardson estimate and error band (MPa), and the FE fatigue FOS at the governing node."""
    out = {
        "method": "feature submodels (mesh.submodels), each refined at its fillets (sizes / ratio per "
        "level, grading and all other sizes kept); Richardson extrapolation with Roache's GCI band (Fs 1.25 with an "
        "observed order, else the finest level with Fs 3 on the half-range of the levels)",
        "ratio": c.ratio,
        "levels": [
            {
                "refine": lv.refine,
                "fillet_h_over_r": lv.fillet_h_over_r,
                "end_fillet_h_over_r": lv.end_fillet_h_over_r,
                "elements": lv.elements,
                "dofs": lv.dofs,
                "seconds": lv.seconds,
            }
            for lv in c.levels
        ],
        "features": {
            ks: {case: _richardson_json(r, MPA, "_MPa") for case, r in per.items()} for ks, per in c.peaks.items()
        },
    }
    if c.fatigue_fos is not None:
        out["fatigue_fos"] = _richardson_json(c.fatigue_fos)
        if c.fatigue_at is not None:
            out["fatigue_fos"]["at_mm"] = [v * 1e3 for v in c.fatigue_at]
    return out


def submodels_json(info: dict) -> dict:
    """``mesh.submodels``: each feature submodel (fe.submodel) with its extent, the zone whose
    stresses it gives, its cuts and its meshes per level; ``cut_checks``: the global FE against the
    closed form at every cut and case (is the shaft a beam there?), relative to the closed form there
    and to the window's nominal stress at its features."""

    def level(i: dict) -> dict:
        keys = ("refine", "rung", "fillet_h_over_r", "end_fillet_h_over_r", "elements", "dofs", "solver")
        return {k: i[k] for k in keys} | {"seconds": round(i["seconds"], 3)}

    return {
        "method": "the whole shaft on the coarse mesh; around each keyseat and shoulder a 3D submodel cut "
        f"at least {CUT_FEATURE_D:g} diameters from its features and {CUT_SEAT_D:g} from any seat or step, "
        "loaded by the seats inside it, the global reactions of its bearings and, on its "
        "cut faces, the beam's section forces as Saint-Venant tractions (exact resultants), solved "
        "free-free; its stresses replace the global ones inside its zone",
        "windows": [
            {
                "name": s["window"].name,
                "x0_mm": _mm(s["window"].x0),
                "x1_mm": _mm(s["window"].x1),
                "zone_mm": [_mm(v) for v in s["window"].zone],
                "cuts_mm": [_mm(v) for v in s["window"].cuts],
                "features": list(s["window"].features),
                "levels": [level(i) for i in s["levels"]],
            }
            for s in info["submodels"]
        ],
        "cut_checks": [
            {
                "x_mm": _mm(c.x),
                "case": c.case,
                "fe_MPa": _mpa(c.fe_von_mises),
                "closed_form_MPa": _mpa(c.closed_form_von_mises),
                "rel_error": None if c.rel_error is None else significant(c.rel_error),
                "window_nominal_MPa": _mpa(c.nominal),
                "error_of_nominal": None if c.error_of_nominal is None else significant(c.error_of_nominal),
            }
            for c in info["cut_checks"]
        ],
    }


def mesh_facts(field) -> dict:
    """The results' ``mesh`` block: the FE field's mesh and solver facts that results.json lists."""
    return {k: field.info.get(k) for k in MESH_KEYS if k in field.info}


def _life_hours(a: Assessment, fat: dict) -> None:
    """Fatigue life in hours of racing, where the file describes the vehicle (acceleration model)."""
    h = a.racing_life
    if h is not None:
        fat["life_hours"] = {
            f.name: (significant(getattr(h, f.name)) if isinstance(getattr(h, f.name), float) else getattr(h, f.name))
            for f in fields(h)
        }


# the files of a check's output set besides results.json (io.atomic.OutputSet's ``legacy``: what an
# older results.json without a ``run`` block stands for)
REPORT_FILES = ("report.pdf", "stress.vtu", "shaft.stl", "plots/*.pdf", "plots/*.png")


def dumps(res: dict) -> str:
    """The results file's text of a results dict: valid JSON whatever a value overflowed to (an
    infinite float is written as :func:`significant` writes it, 'infinite' or '-infinite'; NaN as
    null), never JSON's non-standard Infinity or NaN.

    >>> dumps({"slope": [float("inf"), -float("inf"), float("nan"), 1.5]})
    '{\\n "slope": [\\n  "infinite",\\n  "-infinite",\\n  null,\\n  1.5\\n ]\\n}\\n'
    """
    return json.dumps(_finite(res), indent=1, default=_json_default, allow_nan=False) + "\n"


def _finite(v):
    if isinstance(v, (np.ndarray, np.generic)):
        v = v.tolist()
    if isinstance(v, float) and not math.isfinite(v):
        return None if math.isnan(v) else ("infinite" if v > 0 else "-infinite")
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_finite(x) for x in v]
    return v


def write(res: dict, path: Path) -> None:
    """Write a results dict as JSON at ``path``, whole or not at all (io.atomic)."""
    atomic_write(Path(path), dumps(res))


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


# ---------------------------------------------------------------- fatigue and dynamics blocks
MPA = 1.0e6


def decimals(v, nd=4):
    """The fatigue block's rounding: ``nd`` decimals, inf as 'infinite', NaN as None."""
    v = shown(v)
    return v if v is None or isinstance(v, str) else round(v, nd) + 0.0  # + 0.0 turns -0.0 into 0.0


def whole_cycles(v):
    v = float(v)
    return "infinite" if math.isinf(v) else round(v, 0)


def marin_json(m) -> dict:
    """Marin factors (eq. 6-18) of a :class:`~shaftfem.strength.sn.Marin`."""
    return {
        "ka": round(m.ka, 4),
        "kb": round(m.kb, 4),
        "kc": m.kc,
        "kd": round(m.kd, 4),
        "ke": round(m.ke, 4),
        "kf": m.kf,
        "Se_prime_MPa": round(m.Se_prime / MPA, 2),
        "Se_MPa": round(m.Se / MPA, 2),
    }


def curve_json(c) -> dict:
    """The S-N curve in use: Shigley's line (a, b, Se) or a table (its points)."""
    if c.kind == "shigley":
        return {
            "kind": "shigley",
            "source": "Shigley 9th ed. eqs. 6-13 to 6-17 (Basquin line f·Sut at 1e3 cycles to Se at 1e6)",
            "f": round(c.f, 4),
            "a_MPa": round(c.a / MPA, 2),
            "b": round(c.b, 5),
            "endurance_MPa": round(c.Se / MPA, 2),
            "knee_cycles": 1.0e6,
            "end_rule": "amplitudes below Se (the endurance limit at 1e6 cycles) have infinite life",
        }
    return {
        "kind": "table",
        "name": c.name,
        "source": c.source,
        "points": [[float(n), round(s / MPA, 3)] for n, s in zip(c.cycles, c.amplitude)],
        "endurance_MPa": round(c.endurance / MPA, 3),
        "knee_cycles": c.knee_cycles,
        "end_rule": (
            f"the table ends at {c.knee_cycles:.3g} cycles; amplitudes below its last "
            f"point ({c.endurance / MPA:.4g} MPa) are reported as infinite life, i.e. "
            "'beyond the end of the curve', not a computed life"
        ),
    }


def section_json(s) -> dict:
    """One closed-form notch check (:class:`~shaftfem.assess.fatigue.SectionCheck`)."""
    c, r = s.cycle, decimals
    return {
        "x_mm": r(s.x * 1e3, 3),
        "side": s.side,
        "feature": s.feature,
        "where": s.where,
        "Kt": r(s.Kt, 4),
        "Kts": r(s.Kts, 4),
        "q": r(s.q, 4),
        "qs": r(s.qs, 4),
        "Kf": r(s.Kf, 4),
        "Kfs": r(s.Kfs, 4),
        "sigma_a_MPa": r(s.sigma_a / MPA, 3),
        "sigma_m_MPa": r(s.sigma_m / MPA, 3),
        "sigma_max_MPa": r(s.sigma_max / MPA, 3),
        "fos": r(s.fos, 4),
        "fos_yield": r(s.fos_yield, 4),
        "life_cycles": whole_cycles(s.life),
        "Se_MPa": r(s.Se / MPA, 3),
        "Sf_MPa": r(s.Sf / MPA, 3),
        "kb": r(s.kb, 4),
        "od_mm": r(s.od * 1e3, 3),
        "id_mm": r(s.id * 1e3, 3),
        "notch_radius_mm": r(s.r * 1e3, 4),
        "Ma_Nm": r(c.Ma, 4),
        "Mm_Nm": r(c.Mm, 4),
        "Ta_Nm": r(c.Ta, 4),
        "Tm_Nm": r(c.Tm, 4),
        "Fa_N": r(c.Fa, 4),
        "Fm_N": r(c.Fm, 4),
        "cycle": list(s.cases),
        "charts_apply": not s.out_of_range,
        "out_of_range": s.out_of_range,
        "nominal": s.nominal,
        "life_method": s.life_method,
        **(
            {
                "local_strain": {
                    "elastic_notch_stress_MPa": r((s.local[0] - s.local[1]) / 2 / MPA, 3),
                    "elastic_notch_max_MPa": r(s.local[0] / MPA, 3),
                    "sigma_max_MPa": r(s.local[2] / MPA, 3),
                    "sigma_min_MPa": r(s.local[3] / MPA, 3),
                    "eps_a": float(f"{s.local[4]:.6g}"),
                }
            }
            if s.local
            else {}
        ),
        **(
            {"fos_full_section": r(s.full_section[0], 4), "life_full_section": whole_cycles(s.full_section[1])}
            if s.full_section
            else {}
        ),
        "notes": list(s.notes),
    }


def fe_fatigue_json(fe) -> dict:
    """The FE surface check's governing node (:class:`~shaftfem.assess.fatigue.FEFatigue`)."""
    i, r = fe.imin, decimals
    return {
        "fos": r(fe.min_fos, 4),
        "at_mm": [r(v * 1e3, 3) for v in fe.coords[i]],
        "governed_by": fe.zone[i],
        "sigma_a_MPa": r(fe.sigma_a[i] / MPA, 3),
        "sigma_m_MPa": r(fe.sigma_m[i] / MPA, 3),
        "Sf_MPa": r(fe.Sf[i] / MPA, 3),
        "life_cycles": whole_cycles(float(np.min(fe.life))),
        "fos_yield": r(float(np.min(fe.fos_yield)), 4),
        "surface_nodes": int(fe.nodes.size),
        "life_method": _node_life_method(fe, int(np.argmin(fe.life))),  # of the node whose life is given
        "local_strain_nodes": int(fe.local.mask.sum()) if fe.local is not None else 0,
        **({"support": support_json(fe.support, i)} if fe.support else {}),
    }


def _node_life_method(fe, i: int) -> str:
    return "local-strain" if fe.local is not None and fe.local.mask[i] else "stress-life"


def support_json(support: dict, i: int) -> dict:
    """FKM gradient support at node ``i``: G (1/mm) and n per load part (null where a part is absent)."""

    def val(x, scale=1.0):
        return None if not np.isfinite(x) else decimals(float(x) * scale, 4)

    return {
        "method": "FKM Guideline 6th ed. 4.3.1.3: n_σ(G, Rm), n_τ(G_τ, f_W,τ·Rm); G along the inward "
        "normal from the FE field; the part's stress divided by n",
        "G_per_mm": {p: val(v["G"][i], 1e-3) for p, v in support.items()},
        "n": {p: val(v["n"][i]) for p, v in support.items()},
    }


def local_strain_json(L) -> dict:
    """The contract's ``fatigue.local_strain`` block of a :class:`~shaftfem.assess.local_strain.LocalStrainSummary`."""
    r, c = decimals, L.curve
    out = {
        "method": L.notch_rule,
        "damage_parameter": L.damage_parameter,
        "elastic_notch_stress_MPa": r(L.s_a / MPA, 3),
        "elastic_notch_max_MPa": r(L.s_hi / MPA, 3),
        "elastic_notch_min_MPa": r(L.s_lo / MPA, 3),
        "sigma_a_MPa": r(L.sigma_a / MPA, 3),
        "sigma_m_MPa": r(L.sigma_m / MPA, 3),
        "sigma_max_MPa": r(L.sigma_max / MPA, 3),
        "sigma_min_MPa": r(L.sigma_min / MPA, 3),
        "eps_a": float(f"{L.eps_a:.6g}"),
        "life_cycles": whole_cycles(L.life),
        "fos": r(L.fos, 4),
        "at_mm": r(L.at_x * 1e3, 3),
        "governed_by": L.governed_by,
        "cycle": list(L.cycle),
        "from": L.method,
        "surface": L.surface,
        "material_source": c.source,
        "estimated": L.estimated,
        "cyclic": {
            "E_MPa": r(c.E / MPA, 1),
            "K_prime_MPa": r(c.K_prime / MPA, 2),
            "n_prime": c.n_prime,
            "sigma_f_MPa": r(c.sigma_f / MPA, 2),
            "b": r(c.b, 5),
            "eps_f": c.eps_f,
            "c": c.c,
            "cyclic_yield_MPa": r(c.cyclic_yield / MPA, 2),
        },
    }
    if L.at_xyz is not None:
        out["at_xyz_mm"] = [r(v * 1e3, 3) for v in L.at_xyz]
    if L.Kp is not None:
        out["Kp"] = r(L.Kp, 4)
        out["Kp_source"] = (
            "FKM-nonlinear's plastic notch factor: the section's plastic limit-load factor times the "
            "elastic notch stress, over Sy (net section under a keyseat)"
        )
    return out


def fatigue_json(f, model) -> dict:
    """The results' ``fatigue`` block of a :class:`~shaftfem.assess.fatigue.FatigueResult`."""
    st, r = f.settings, decimals
    sn = curve_json(f.curve)
    marin = marin_json(f.marin)
    marin.update(
        surface=f.finish or model.finish.outer,
        reliability=model.reliability,
        applied_to=(
            "the Shigley S-N line (Se)"
            if f.marin_applies
            else "nothing: the S-N table is taken as the component's curve"
        ),
    )
    out = {
        "criterion": st.criterion,
        "Se_MPa": r(f.Se / MPA, 3),
        "fos": r(f.fos, 4),
        "life_cycles": whole_cycles(f.life_cycles),
        "at_mm": r(f.at_x * 1e3, 3),
        "governed_by": f.governed_by,
        "method": f.method,
        "method_note": f.method_note,
        "Sf_MPa": r(f.Sf / MPA, 3),
        "fos_yield": r(f.fos_yield, 4),
        "design_life": st.design_life,
        "cycle": list(f.cycle),
        "cycle_states": list(f.states),
        "cycle_search": "every state alone and every pair of states, per section and per FE node",
        "rotating": st.rotating,
        "notch": st.notch,
        "sn": sn,
        "marin": marin,
        "life_note": sn.get("end_rule", ""),
        "sections": [section_json(s) for s in f.sections],
        "notes": list(f.notes),
    }
    if f.at_xyz is not None:
        out["at_xyz_mm"] = [r(v * 1e3, 3) for v in f.at_xyz]
    out["life_method"] = f.life_method
    out["life_mode"] = st.life
    if f.life_method == "stress-life" and f.life_cycles <= SN_FLOOR:
        out["life_bound"] = "upper"
        out["life_bound_note"] = (
            "below 1e3 cycles: the S-N line is not read there, the life is at most this "
            "(fatigue.life: auto gives the local-strain life)"
        )
    if f.local_strain is not None:
        out["local_strain"] = local_strain_json(f.local_strain)
    if f.fe is not None:
        out["fe"] = fe_fatigue_json(f.fe)
    if f.assumed:
        out["assumed"] = f.assumed
    return out


def duty_cycle_json(c) -> dict:
    """One counted cycle class of a duty block: elastic amplitude and mean (MPa), count, damage, and
    for local strain the loop's tips and strain amplitude."""
    r = decimals
    out = {
        "sigma_a_MPa": r(c.sigma_a / MPA, 3),
        "sigma_m_MPa": r(c.sigma_m / MPA, 3),
        "count": significant(c.count),
        "damage": float(f"{c.damage:.6g}"),
    }
    if c.eps_a is not None:
        out.update(
            local_sigma_max_MPa=r(c.sigma_max_local / MPA, 3),
            local_sigma_min_MPa=r(c.sigma_min_local / MPA, 3),
            eps_a=float(f"{c.eps_a:.6g}"),
        )
    return out


def duty_json(d) -> dict:
    """The contract's ``fatigue.duty`` block of an :class:`~shaftfem.assess.duty.DutyResult`."""
    r, du = decimals, d.duty

    def life(v):
        return "infinite" if math.isinf(v) else significant(v)

    out = {
        "block": du.block,
        "source": du.source,
        "miner": du.miner,
        "miner_rule": (
            "elementary Miner over the local-strain loops (the strain-life curve has no knee)"
            if d.life_method == "local-strain"
            else "Haibach's modified Miner: slope 2k-1 below the knee"
            if du.miner == "haibach"
            else "elementary Miner: no damage below the knee"
        ),
        "damage_per_block": float(f"{d.damage_per_block:.6g}"),
        "life_blocks": life(d.life_blocks),
        "life_km": None if d.life_km is None else life(d.life_km),
        "life_hours": None if d.life_hours is None else life(d.life_hours),
        "at_mm": r(d.at_x * 1e3, 3),
        "governed_by": d.governed_by,
        "method": d.method,
        "events": [{"case": c, "revolutions": significant(n), "damage": float(f"{dm:.6g}")} for c, n, dm in d.events],
        "cycles": [duty_cycle_json(c) for c in d.cycles if c.count > 0],
        "life_method": d.life_method,
        "counting": (
            "HCM (Clormann & Seeger 1986): rainflow-closed hysteresis loops on the local stress-strain "
            "path with material memory; elastic notch stress projected on the history's longest chord "
            "or its peak, whichever damages more"
            if d.life_method == "local-strain"
            else "rainflow (ASTM E1049-85) of the reversals projected on the history's dominant direction; "
            "amplitude and mean of each cycle from the full stress (von Mises of half the difference, "
            "of the mean)"
        ),
        "locations": d.locations,
    }
    if d.at_xyz is not None:
        out["at_xyz_mm"] = [r(v * 1e3, 3) for v in d.at_xyz]
    return out


def dynamics_json(d) -> dict:
    """The results' ``dynamics`` block (rpm, rad, kg, mm) of a :class:`~shaftfem.beam.dynamics.DynamicsCheck`."""
    rpm = 30 / math.pi
    ms, mc, msu = d.max_slope
    return {
        "first_critical_speed_rpm": round(d.first_critical * rpm, 1),
        "rayleigh_critical_speed_rpm": round(d.rayleigh * rpm, 1),
        "method": "beam eigenproblem (Euler-Bernoulli, stepped section, mounted point masses, "
        "simple supports); Rayleigh from the gravity deflection beside it",
        "max_operating_speed_rpm": None if not d.max_operating else round(d.max_operating * rpm, 1),
        "margin": None if d.margin is None else round(d.margin, 3),
        "margin_required": d.margin_required,
        "critical_speed_ok": d.critical_ok,
        "mounted_masses": [{"name": n, "x_mm": round(x * 1e3, 3), "mass_kg": m} for n, x, m in d.masses],
        "bearing_slopes_rad": {c: {s: float(f"{v:.6g}") for s, v in sl.items()} for c, sl in d.slopes.items()},
        "max_bearing_slope_rad": float(f"{ms:.6g}"),
        "max_bearing_slope_at": {"case": mc, "support": msu},
        "bearing_slope_limit_rad": d.slope_limit,
        "bearing_slope_limit_source": d.slope_limit_source,
        "bearing_slope_limits_rad": {s: {"limit": lim, "source": src} for s, (lim, src) in d.limits.items()},
        "bearing_slope_fos": significant(d.slope_ratio[0]),
        "bearing_slope_governing": {"case": d.slope_ratio[1], "support": d.slope_ratio[2]},
        "bearing_slope_ok": d.slope_ok,
        "notes": list(d.notes),
    }


def fe_case_json(c) -> dict:
    """The contract's ``cases.<case>.fe`` block of an :class:`~shaftfem.fe.crosscheck.FECase`."""
    return {
        "max_von_mises_MPa": c.max_von_mises / MPA,
        "max_von_mises_at_mm": [v * 1e3 for v in c.max_von_mises_at],
        "max_principal_MPa": c.max_principal / MPA,
        "reactions_N": {k: [r[0], r[1]] for k, r in c.reactions.items()},
        "features": {
            n: {
                "max_von_mises_MPa": f.max_von_mises / MPA,
                "at_mm": [v * 1e3 for v in f.at],
                "nominal_von_mises_MPa": f.nominal_von_mises / MPA,
                "k_fe": f.k_fe,
                "kt_reference": f.kt_reference,
                "kt": f.kt,
                "kts": f.kts,
                "kt_source": f.kt_source,
                "kt_fe": f.kt_fe,
                "kts_fe": f.kts_fe,
                "kts_fe_case": f.kts_fe_case,
            }
            for n, f in c.features.items()
        },
        "cross_check": [
            {
                "x_mm": k.x * 1e3,
                "fe_von_mises_MPa": k.fe_von_mises / MPA,
                "closed_form_von_mises_MPa": k.closed_form_von_mises / MPA,
                "rel_error": k.rel_error,
                "closed_form_with_shear_MPa": k.closed_form_with_shear / MPA,
                "rel_error_with_shear": k.rel_error_with_shear,
                "distance_diameters": significant(k.distance_d),
            }
            for k in c.cross_check
        ],
    }


# ---------------------------------------------------------------- DIN 743


def din743_material_json(d) -> dict:
    """A material's DIN 743-3 data (class, strengths at d_B) in file units."""
    return {
        "class": d.cls,
        "sigma_B_MPa": _mpa(d.sigma_B),
        "sigma_S_MPa": _mpa(d.sigma_S),
        "d_B_mm": _mm(d.d_B),
        "source": d.source,
    }


def _kinds(v: dict, scale: float = 1.0, nd: int = 4) -> dict:
    return {k: decimals(v[k] / scale, nd) for k in ("zd", "b", "t")}


def din743_section_json(s) -> dict:
    """One DIN 743 row (:class:`~shaftfem.assess.din743.DinSection`): the contract's keys (bending
    for the σ ones, with tension beside them), every factor per kind (zd, b, t), and its validity."""
    r, res, st, n = decimals, s.result, s.stresses, s.notch
    out = {
        "x_mm": r(s.x * 1e3, 3),
        "side": s.side,
        "feature": s.feature,
        "where": s.where,
        "notch": n.kind,
        "od_mm": r(s.od * 1e3, 3),
        "id_mm": r(s.id * 1e3, 3),
        "beta_sigma": r(n.beta["b"], 4),
        "beta_tau": r(n.beta["t"], 4),
        "beta_sigma_zd": r(n.beta["zd"], 4),
        "alpha_sigma": None if n.alpha is None else r(n.alpha["b"], 4),
        "alpha_tau": None if n.alpha is None else r(n.alpha["t"], 4),
        "n_sigma": None if n.n is None else r(n.n["b"], 4),
        "n_tau": None if n.n is None else r(n.n["t"], 4),
        "K1": r(res.K1B, 4),
        "K1_S": r(res.K1S, 4),
        "K2": r(res.K2["b"], 4),
        "KF_sigma": r(res.KF["b"], 4),
        "KF_tau": r(res.KF["t"], 4),
        "K_sigma": r(res.K["b"], 4),
        "K_tau": r(res.K["t"], 4),
        "K_sigma_zd": r(res.K["zd"], 4),
        "sigma_WK_MPa": r(res.WK["b"] / MPA, 3),
        "tau_WK_MPa": r(res.WK["t"] / MPA, 3),
        "sigma_zdWK_MPa": r(res.WK["zd"] / MPA, 3),
        "psi_sigma": r(res.psi["b"], 4),
        "psi_tau": r(res.psi["t"], 4),
        "sigma_a_MPa": r(st.a["b"] / MPA, 3),
        "tau_a_MPa": r(st.a["t"] / MPA, 3),
        "sigma_zda_MPa": r(st.a["zd"] / MPA, 3),
        "sigma_mv_MPa": r(res.sigma_mv / MPA, 3),
        "tau_mv_MPa": r(res.tau_mv / MPA, 3),
        "sigma_ADK_MPa": r(res.ADK["b"] / MPA, 3),
        "tau_ADK_MPa": r(res.ADK["t"] / MPA, 3),
        "ADK_branch": dict(res.ADK_branch),
        "sigma_FK_MPa": r(res.FK["b"] / MPA, 3),
        "tau_FK_MPa": r(res.FK["t"] / MPA, 3),
        "gamma_F": r(res.gamma_F["b"], 4),
        "K2F": _kinds(res.K2F),
        "max_MPa": _kinds(st.max, MPA, 3),
        "mean_MPa": _kinds(st.m, MPA, 3),
        "amplitude_MPa": _kinds(st.a, MPA, 3),
        "S_D": r(s.S_D, 4),
        "S_F": r(s.S_F, 4),
        "cycle": list(s.cycle),
        "case_S_F": s.case_F,
        "valid": s.valid,
        "notes": list(s.reasons) + list(s.notes),
    }
    if s.fallback is not None:
        out["rely_on"] = {"method": s.fallback[0], "fos": r(s.fallback[1], 4) if s.fallback[1] is not None else None}
    if s.S_D_net is not None:
        out["S_D_net_section"] = r(s.S_D_net, 4)
        out["S_D_net_section_note"] = (
            "outside the standard, for orientation only: the row's DIN factors on the net "
            "section's nominal stresses (bending on its weakest modulus, Bredt's torsion "
            "of the ligament), as the Shigley thin-wall estimate reads its charts"
        )
    return out


def din743_json(d, model) -> dict:
    """The results' ``din743`` block of a :class:`~shaftfem.assess.din743.Din743Result`."""
    r, st, mat = decimals, d.settings, d.material
    K1B = K1(d.d_eff, mat.cls, "B", mat.d_B)
    K1S = K1(d.d_eff, mat.cls, "S", mat.d_B)
    return {
        "standard": DIN743_STANDARD,
        "case": st.case,
        "governs": d.governs,
        "S_D": None if d.S_D is None else r(d.S_D, 4),
        "S_F": None if d.S_F is None else r(d.S_F, 4),
        "governed_by": d.governed_by or None,
        "at_mm": None if d.at_x is None else r(d.at_x * 1e3, 3),
        "cycle": list(d.cycle),
        "S_F_governed_by": d.S_F_governed_by or None,
        "S_F_at_mm": None if d.S_F_at_x is None else r(d.S_F_at_x * 1e3, 3),
        "S_F_case": d.S_F_case or None,
        "required": {"S_D": model.required_fos.fatigue, "S_F": model.required_fos.static},
        "d_eff_mm": r(d.d_eff * 1e3, 3),
        "K_V": st.K_V,
        "hard_surface": st.hard_surface,
        "press_fits": list(st.press_fits),
        "material": {
            **din743_material_json(mat),
            "K1_B": r(K1B, 4),
            "K1_S": r(K1S, 4),
            "K1_equations": f"DIN 743-2 eqs. {K1_equation(mat.cls, 'B')} (sigma_B), "
            f"{K1_equation(mat.cls, 'S')} (sigma_S)",
            "sigma_B_deff_MPa": r(K1B * mat.sigma_B / MPA, 3),
            "sigma_S_deff_MPa": r(K1S * mat.sigma_S / MPA, 3),
        },
        "roughness_Rz_um": significant(surface_rz(model, "outer") * 1e6),
        "sections": [din743_section_json(s) for s in d.sections],
        "not_valid": [
            {
                "feature": s.feature,
                "x_mm": r(s.x * 1e3, 3),
                "reason": s.reasons[0],
                "rely_on": s.fallback[0],
                "fos": None if s.fallback[1] is None else r(s.fallback[1], 4),
            }
            for s in d.invalid
        ],
        "fallback_fos": None if d.fallback_fos is None else r(d.fallback_fos, 4),
        "notes": list(d.notes),
    }
