"""Notch support from the relative stress gradient: the FKM guideline's n_σ(G, Rm).

Source: FKM Guideline "Analytical Strength Assessment of Components", 6th ed. (VDMA 2012),
chapter 4 (fatigue strength with local stresses), section 4.3.1.3, the support factor from
the relative stress gradient G (in 1/mm, Rm in MPa):

    G ≤ 0.1:        n = 1 + G · 10^-(a_G - 0.5 + Rm/b_G)
    0.1 < G ≤ 1:    n = 1 + √G · 10^-(a_G + Rm/b_G)
    1 < G ≤ 100:    n = 1 + G^(1/4) · 10^-(a_G + Rm/b_G)

with the material constants a_G, b_G of its table (below); for shear the same with G_τ and
f_W,τ·Rm in place of Rm. The three branches meet at G = 0.1 and G = 1 (the -0.5 in the first
exponent is what makes them continuous). G ≤ 0 (the stress rises into the material) gives
n = 1; above 100 mm⁻¹ the value at 100 is held (the formula's range). The local stress is
divided by n (equivalently, the local fatigue strength multiplied by it).
"""

from __future__ import annotations

import numpy as np

# FKM Guideline 6th ed., table of a_G, b_G (MPa) and f_W,τ per material group
FKM_GROUPS = {
    "stainless steel": (0.40, 2400.0, 0.577),
    "steel": (0.50, 2700.0, 0.577),  # steels other than stainless
    "cast steel": (0.25, 2000.0, 0.577),
    "nodular cast iron": (0.05, 3200.0, 0.65),
    "malleable cast iron": (-0.05, 3200.0, 0.75),
    "grey cast iron": (-0.05, 3200.0, 1.0),
    "wrought aluminium": (0.05, 850.0, 0.577),
    "cast aluminium": (-0.05, 3200.0, 0.75),
}
G_MAX_PER_MM = 100.0


def fkm_support_factor(G, Rm: float, group: str = "steel", load: str = "normal"):
    """FKM support factor n_σ (``load="normal"``) or n_τ (``"shear"``) for gradient G (1/m).

    Parameters
    ----------
    G : float or ndarray
        Relative stress gradient along the inward normal, 1/m (positive: the stress falls
        into the material).
    Rm : float
        Tensile strength, Pa.
    group : str
        A material group of :data:`FKM_GROUPS`.
    load : str
        ``normal`` (bending, tension) or ``shear`` (torsion: f_W,τ·Rm in place of Rm).

    Returns
    -------
    float or ndarray
        n ≥ 1 (FKM 6th ed. section 4.3.1.3; see the module doc).

    Examples
    --------
    A 0.2 mm notch radius (G ≈ 2/r = 10 mm⁻¹) in a 380 MPa steel:
    1 + 10^(1/4)·10^-(0.5 + 380/2700) = 1.407

    >>> round(float(fkm_support_factor(10e3, 380e6)), 3)
    1.407
    """
    if group not in FKM_GROUPS:
        raise ValueError(f"FKM material group {group!r}: one of {', '.join(FKM_GROUPS)}")
    if load not in ("normal", "shear"):
        raise ValueError(f"load {load!r}: normal | shear")
    aG, bG, fwt = FKM_GROUPS[group]
    rm = Rm / 1e6 * (fwt if load == "shear" else 1.0)
    g = np.clip(np.asarray(G, dtype=float) * 1e-3, 0.0, G_MAX_PER_MM)  # 1/mm
    c = 10.0 ** -(aG + rm / bG)
    n = np.where(
        g <= 0.1, 1.0 + g * 10.0 ** -(aG - 0.5 + rm / bG), np.where(g <= 1.0, 1.0 + np.sqrt(g) * c, 1.0 + g**0.25 * c)
    )
    return n if n.ndim else float(n)
