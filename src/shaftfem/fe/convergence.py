"""Mesh convergence of FE peaks: Richardson extrapolation with Roache's error band.

A peak computed on meshes refined by a constant ratio r (element size h, h/r, h/r², ...
at the hot spots, everything else fixed) behaves as f(h) = f* + C·h^p once the meshes are
in the asymptotic range. From the last three levels the observed order is

    p = ln((f₁ - f₀) / (f₂ - f₁)) / ln r

and the extrapolated value and the error band of the finest level are

    f* ≈ f₂ + (f₂ - f₁) / (r^p - 1),   band = Fs·|f₂ - f₁| / (r^p - 1)

with Fs = 1.25 for three levels: Roache's Grid Convergence Index (Roache, Verification and
Validation in Computational Science and Engineering, 1998; the procedure of Celik et al.,
J. Fluids Eng. 130 (2008) 078001). Where no reasonable order is observed - two levels, three
that oscillate, or an order outside [P_MIN, P_MAX] - Roache reverts to the formal order with
Fs = 3 (J. Fluids Eng. 133 (2011) 115501); nothing is extrapolated then, the estimate is the
finest level, and the band is also never less than Fs = 3 times the half-range of the levels
(this project's rule: least-squares GCI procedures use the data range for such cases).
Unstructured meshes refined by a size field are not geometrically similar, so a peak picked
from their nodes carries a noise of about 1 % (the Lamé cylinder of tests/test_convergence.py);
the range rule covers it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

FS_THREE = 1.25  # Roache's safety factor with an observed order (three levels)
FS_TWO = 3.0  # ... with an assumed order (two levels, or three not in the asymptotic range)
P_MIN, P_MAX = 0.5, 4.0  # observed orders outside this are not trusted (not asymptotic)
NOISE = 0.01  # steps below this fraction of the value: mesh noise (Lamé cylinder, ~1 %)


@dataclass(frozen=True)
class Richardson:
    """Extrapolated value ``estimate`` ± ``error`` of a sequence ``values`` (coarse to fine)
    on meshes refined by ``ratio``; ``order`` the convergence order used, ``observed`` whether
    it was observed (True) or assumed (False)."""

    values: tuple
    ratio: float
    estimate: float
    error: float
    order: float
    observed: bool
    trend: str = "converging"  # converging | within noise | oscillating | diverging (steps not shrinking)

    @property
    def low(self) -> float:
        return self.estimate - self.error

    @property
    def high(self) -> float:
        return self.estimate + self.error

    @property
    def rel_error(self) -> float:
        return self.error / abs(self.estimate) if self.estimate else math.inf


def richardson(values, ratio: float, order: float = 2.0) -> Richardson:
    """Richardson estimate and GCI error band of ``values`` (coarse to fine, >= 2 levels).

    Parameters
    ----------
    values : sequence of float
        The quantity on each level, coarsest first.
    ratio : float
        Refinement ratio between consecutive levels (h_k / h_k+1 > 1).
    order : float
        Formal order assumed where none can be observed.

    Returns
    -------
    Richardson

    Examples
    --------
    A quantity converging as 2 + h²: levels at h = 1, 0.5, 0.25.

    >>> r = richardson([3.0, 2.25, 2.0625], ratio=2.0)
    >>> round(r.order, 6), round(r.estimate, 6), round(r.error, 6)
    (2.0, 2.0, 0.078125)
    """
    f = [float(v) for v in values]
    if len(f) < 2 or ratio <= 1.0:
        raise ValueError("richardson needs two levels or more and a refinement ratio above 1")
    e_fine = f[-1] - f[-2]
    observed = False
    p = order
    trend = "converging"
    if len(f) >= 3:
        e_coarse = f[-2] - f[-3]
        if max(abs(e_coarse), abs(e_fine)) <= NOISE * abs(f[-1]):
            trend = "within noise"
        elif e_coarse * e_fine < 0:
            trend = "oscillating"
        elif abs(e_fine) >= abs(e_coarse) and e_fine != 0:
            trend = "diverging"
        if e_coarse * e_fine > 0 and abs(e_fine) < abs(e_coarse):
            p_obs = math.log(e_coarse / e_fine) / math.log(ratio)
            if P_MIN <= p_obs <= P_MAX:
                p, observed = p_obs, True
    denom = ratio**p - 1.0
    if observed:
        estimate = f[-1] + e_fine / denom
        error = FS_THREE * abs(e_fine) / denom
    else:
        last = f[-3:]
        estimate = f[-1]
        error = max(FS_TWO * (max(last) - min(last)) / 2, FS_TWO * abs(e_fine) / denom)
    return Richardson(tuple(f), float(ratio), float(estimate), float(error), float(p), observed, trend)


@dataclass
class Level:
    """One mesh of a convergence study: its fillet refinement (sizes / refine), the
    fillet size per radius along and at the ends, elements, DOFs and FE seconds."""

    refine: float
    fillet_h_over_r: float
    end_fillet_h_over_r: float
    elements: int
    dofs: int
    seconds: float


@dataclass
class ConvergenceStudy:
    """Local mesh convergence of a check: ``levels`` coarse to fine (ratio between them);
    ``peaks``: keyseat name -> case -> Richardson of its FE von Mises peak (Pa); ``fatigue_fos``:
    Richardson of the FE surface fatigue FOS at the governing node (None without it)."""

    ratio: float
    levels: list
    peaks: dict
    fatigue_fos: Richardson | None = None
    fatigue_at: tuple | None = None  # the governing node on the finest level (m)


def study(ratio: float, levels: list, peaks_per_level: list, fos_per_level: list, fatigue_at=None) -> ConvergenceStudy:
    """A :class:`ConvergenceStudy` from each level's peaks {keyseat: {case: Pa}} and FE fatigue
    FOS (None where the level has none)."""
    names = peaks_per_level[0].keys()
    peaks = {
        ks: {case: richardson([lv[ks][case] for lv in peaks_per_level], ratio) for case in peaks_per_level[0][ks]}
        for ks in names
    }
    fos = None
    if all(v is not None and math.isfinite(v) for v in fos_per_level):
        fos = richardson(fos_per_level, ratio)
    return ConvergenceStudy(ratio, levels, peaks, fos, fatigue_at)
