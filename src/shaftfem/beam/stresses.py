"""Closed-form section stresses along the shaft (the hand formulas), per case.

Nominal stresses of the full (un-notched) hollow section, outer fibre, SI units (Pa):
  bending   σb = 32·M·Do / (π(Do⁴ − Di⁴))            (= 32M/(πD³(1−K⁴)))
  torsion   τ  = 16·T·Do / (π(Do⁴ − Di⁴))
  axial     σa = 4·N / (π(Do² − Di²))
  the paper's maximum-normal-stress equivalent σmnst = σ/2 + √((σ/2)² + τ²),
      which for N = 0 is 16·Do(M + √(M² + T²)) / (π(Do⁴ − Di⁴))
  von Mises σvm = √(σ² + 3τ²), σ = |σb| + |σa| (the worst fibre).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from shaftfem.beam.statics import Statics
from shaftfem.model import Model
from shaftfem.strength.section import section_stresses


@dataclass(frozen=True)
class Critical:
    """The closed-form stresses at one station (Pa; x, od, id m; M, T N·m)."""

    x: float
    od: float
    id: float
    M: float
    T: float
    sigma_b: float
    tau: float
    sigma_axial: float
    sigma_mnst: float
    sigma_vm: float


@dataclass
class CaseStress:
    """Closed-form stresses at every statics station of a case (arrays, Pa; x in m)."""

    name: str
    x: np.ndarray
    side: np.ndarray
    od: np.ndarray
    id: np.ndarray
    M: np.ndarray
    T: np.ndarray
    sigma_b: np.ndarray
    tau: np.ndarray
    sigma_axial: np.ndarray
    sigma_mnst: np.ndarray
    sigma_vm: np.ndarray

    @property
    def critical_index(self) -> int:
        """Station with the largest von Mises stress (ties: largest σmnst, then first)."""
        order = np.lexsort((-np.arange(len(self.x)), self.sigma_mnst, self.sigma_vm))
        return int(order[-1])

    def critical(self) -> Critical:
        """The station of largest von Mises stress (the contract's ``critical`` section)."""
        i = self.critical_index
        return Critical(
            *(
                float(getattr(self, k)[i])
                for k in ("x", "od", "id", "M", "T", "sigma_b", "tau", "sigma_axial", "sigma_mnst", "sigma_vm")
            )
        )


@dataclass
class ClosedForm:
    cases: dict  # name -> CaseStress
    Sy: float

    @property
    def max_von_mises(self) -> tuple[float, str]:
        """(largest von Mises over all cases, Pa; case name)."""
        best = max(self.cases.values(), key=lambda c: c.sigma_vm[c.critical_index])
        return float(best.sigma_vm[best.critical_index]), best.name

    @property
    def static_fos(self) -> float:
        """Sy over the largest von Mises stress of every case (distortion-energy yield)."""
        vm, _ = self.max_von_mises
        return math.inf if vm == 0 else self.Sy / vm


def case_stresses(model: Model, cs) -> CaseStress:
    shaft = model.shaft
    segs = [shaft.segment_at(x, int(sd)) for x, sd in zip(cs.x, cs.side)]
    od = np.array([s.od for s in segs])
    idd = np.array([s.id for s in segs])
    M = cs.M
    T = cs.T
    out = [section_stresses(o, i, m, t, n) for o, i, m, t, n in zip(od, idd, M, T, cs.N)]

    def arr(attr):
        return np.array([getattr(s, attr) for s in out])

    return CaseStress(
        cs.name,
        cs.x,
        cs.side,
        od,
        idd,
        M,
        T,
        arr("sigma_b"),
        arr("tau"),
        arr("sigma_axial"),
        arr("sigma_mnst"),
        arr("sigma_vm"),
    )


def closed_form(model: Model, statics: Statics) -> ClosedForm:
    return ClosedForm({n: case_stresses(model, cs) for n, cs in statics.cases.items()}, model.material.Sy)
