"""The fatigue strength per section: S-N curve, Marin factors and the fatigue strength at the
design life by outer diameter and kind of surface (the local strain approach's cyclic curve too).
"""

from __future__ import annotations

import shaftfem.assess.local_strain as ls
from shaftfem.model import FatigueSettings
from shaftfem.strength.sn import (
    ShigleyCurve,
    fatigue_strength_fraction,
    marin_factors,
    sn_spec,
)
from shaftfem.strength.strainlife import component_curve


class SectionStrength:
    """S-N curve and Marin factors per outer diameter (kb depends on it), cached."""

    def __init__(self, model, settings: FatigueSettings):
        self.model, self.settings = model, settings
        self.spec = sn_spec(settings.sn, model.material, settings.sn_curve)
        self._cache: dict = {}
        self.estimated = model.material.cyclic is None  # the cyclic curve comes from the uniform material law

    def finish(self, where: str = "outer") -> str:
        """The finish of a kind of surface (outer, bore, keyseat)."""
        return self.model.finish.of(where)

    def at(self, od: float, where: str = "outer"):
        """(curve, Marin factors, Sf at the design life) of a section of outer diameter od, on that surface."""
        surface = self.finish(where)
        key = (round(od, 9), surface)
        if key not in self._cache:
            m, st = self.model.material, self.settings
            marin = marin_factors(
                m.Sut,
                surface,
                od,
                self.model.reliability,
                kd=st.kd,
                temperature=st.temperature,
                kf_misc=st.kf_misc,
                rotating=True,
            )
            if self.spec.kind == "shigley":
                curve = ShigleyCurve(Sut=m.Sut, Se=marin.Se, f=fatigue_strength_fraction(m.Sut))
            else:
                curve = self.spec.table
            self._cache[key] = (curve, marin, float(curve.strength(st.design_life)))
        return self._cache[key]

    def local_curve(self, od: float, where: str = "outer"):
        """The cyclic curve of the local strain approach at a section of outer diameter od, on that
        surface: the material's, its elastic line through the S-N line's endurance at the knee (the
        Marin-corrected Se at 10⁶ cycles, or a table's last point; strength.strainlife.component_curve)."""
        key = ("local", round(od, 9), self.finish(where))
        if key not in self._cache:
            base, self.estimated = ls.material_curve(self.model.material)
            sn = self.at(od, where)[0]
            self._cache[key] = component_curve(base, sn.endurance, sn.knee_cycles)
        return self._cache[key]
