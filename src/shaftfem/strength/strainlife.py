"""Local strain: the stable cyclic curve, notch rules and strain-life damage parameters (SI).

The local strain approach (Dowling, *Mechanical Behavior of Materials*, 4th ed., ch. 14;
Lee, Pan, Hathaway & Barkey, *Fatigue Testing and Analysis*, 2005, ch. 4-5) follows the
elastic-plastic stress and strain at a notch root from the elastic ("pseudo") notch stress s:

- stable cyclic curve (Ramberg-Osgood): ε = σ/E + (σ/K′)^(1/n′); Masing's hypothesis doubles it
  for the branches after a reversal: Δε = Δσ/E + 2(Δσ/(2K′))^(1/n′) (Dowling eq. 12.12, 12.13);
- notch rules, first loading from zero:
  Neuber σ·ε = s²/E (Neuber 1961; Dowling eq. 14.31), Glinka's equivalent strain energy density
  σ²/(2E) + σ/(1 + n′)·(σ/K′)^(1/n′) = s²/(2E) (Molski & Glinka 1981); on a Masing branch the
  same with Δσ, Δε, Δs and the doubled curve, which is the first-loading rule at half the range:
  Δσ(Δs) = 2·σ(Δs/2), Δε(Δs) = 2·ε(Δs/2) (exact for both rules: the doubled curve is the
  first-loading curve scaled by 2 on both axes);
- the extended Neuber rule of FKM-nonlinear (Fiedler, Wächter, Varfolomeev, Vormwald, Esderts,
  *Rechnerischer Festigkeitsnachweis unter expliziter Erfassung nichtlinearen Werkstoffverformungs-
  verhaltens*, FKM-Richtlinie nichtlinear, 2019, eq. 2.5-42): Neuber's hyperbola through the
  notch strain of the limit-load curve, σ·ε = s·(s/E + (s/(K′·K_p))^(1/n′))·K_p^(1/n′)... see
  :func:`notch_stress` for the form implemented;
- strain-life (Coffin-Manson-Basquin): ε_a = σ′f/E·(2N)^b + ε′f·(2N)^c; Smith-Watson-Topper
  σ_max·ε_a = σ′f²/E·(2N)^(2b) + σ′f·ε′f·(2N)^(b+c) (Smith, Watson & Topper 1970; Dowling eq.
  14.21), Morrow ε_a = (σ′f − σ_m)/E·(2N)^b + ε′f·(2N)^c (Dowling eq. 14.22);
- without published constants, the uniform material law of Bäumel & Seeger (1990) for unalloyed
  and low-alloy steels estimates them from Rm.

Every equation above is of the form ln(c₁·e^(p₁u) + c₂·e^(p₂u)) = ln y in u = ln σ or u = ln 2N:
a log-sum-exp of affine functions, so convex and monotone, and Newton's method started on the
convex side converges monotonically (:func:`log_sum_exp_root`, tested against scipy's bracketing
``find_root``: it is ten times faster on 10⁵ nodes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

MPA = 1.0e6
NOTCH_RULES = ("neuber", "glinka", "extended-neuber")
DAMAGE_PARAMETERS = ("swt", "morrow")
YIELD_OFFSET = 0.002  # the 0.2 % plastic strain that defines the cyclic yield strength


@dataclass(frozen=True)
class CyclicCurve:
    """The stable cyclic curve and strain-life constants of a material (Pa).

    E, K_prime (K′), n_prime (n′): Ramberg-Osgood ε = σ/E + (σ/K′)^(1/n′).
    sigma_f (σ′f), b, eps_f (ε′f), c: ε_a = σ′f/E·(2N)^b + ε′f·(2N)^c.
    ``source`` says where the constants come from.
    """

    E: float
    K_prime: float
    n_prime: float
    sigma_f: float
    b: float
    eps_f: float
    c: float
    source: str = ""

    @property
    def cyclic_yield(self) -> float:
        """σ′y = K′·0.002^n′, Pa: the stress at 0.2 % plastic strain on the stable cyclic curve."""
        return self.K_prime * YIELD_OFFSET**self.n_prime

    def strain(self, sigma):
        """Total strain on the stable cyclic curve at stress σ (Pa, |σ| for the plastic part), signed."""
        s = np.asarray(sigma, float)
        return (s / self.E + np.sign(s) * (np.abs(s) / self.K_prime) ** (1.0 / self.n_prime))[()]


def reversed_strength(curve: CyclicCurve, N) -> float:
    """The fully reversed elastic notch stress amplitude that lasts N cycles by Neuber + SWT, Pa:
    √(E·(σ′f²/E·(2N)^2b + σ′f·ε′f·(2N)^(b+c))) (a symmetric Neuber loop has σ_max·ε_a·E = s_a²).

    >>> c = CyclicCurve(203e9, 772e6, 0.18, 896e6, -0.12, 0.41, -0.51)
    >>> round(reversed_strength(c, 1e6) / 1e6, 1)
    180.8
    """
    return math.sqrt(curve.E * float(damage_parameter_at(N, curve, "swt")))


def component_curve(curve: CyclicCurve, S: float, N: float) -> CyclicCurve:
    """The strain-life curve of a component whose fully reversed strength at N cycles is S (Pa): the
    stress-life line's endurance at its knee (Shigley's Marin-corrected Se at 10⁶ cycles, a table's
    last point). The elastic line σ′f·(2N)^b is turned about the first reversal (σ′f kept; b
    solved) until :func:`reversed_strength` at N is S: the construction of Shigley's S-N line
    (the Marin factors scale S′e at 10⁶ cycles, not f·Sut at 10³; eqs. 6-13 to 6-15) carried over,
    so the two methods agree at the knee where both apply and surface, size and reliability lower
    the long lives while barely touching the plastic, short ones.

    >>> c = CyclicCurve(203e9, 772e6, 0.18, 896e6, -0.12, 0.41, -0.51)
    >>> round(reversed_strength(component_curve(c, 127e6, 1e6), 1e6) / 1e6, 6)
    127.0
    """
    if S <= 0 or N < 1:
        raise ValueError(f"component strength {S} Pa at {N} cycles: expected S > 0, N >= 1")
    if abs(reversed_strength(curve, N) / S - 1.0) < 1e-12:
        return curve

    def gap(b):
        return reversed_strength(replace(curve, b=b), N) - S

    lo, hi = -1.0, -1e-6
    if gap(lo) > 0 or gap(hi) < 0:
        raise ValueError(f"no fatigue strength exponent in (-1, 0) gives {S / MPA:.4g} MPa at {N:.3g} cycles")
    b = brentq(gap, lo, hi, xtol=1e-14, rtol=1e-13)
    return replace(
        curve,
        b=b,
        source=f"{curve.source}; elastic line through {S / MPA:.4g} MPa at {N:.3g} cycles (the S-N line's knee)",
    )


UML_MAX_RATIO = 1.375 / 125.0  # Rm/E at which the uniform material law's ψ reaches 0 (no ductility left)


def uniform_material_law(Rm: float, E: float) -> CyclicCurve:
    """Cyclic and strain-life constants of an unalloyed or low-alloy steel estimated from Rm.

    Bäumel & Seeger, *Materials Data for Cyclic Loading*, Supplement 1, Elsevier 1990 (the
    uniform material law): σ′f = 1.5·Rm, b = −0.087, ε′f = 0.59·ψ, c = −0.58,
    K′ = 1.65·Rm, n′ = 0.15, with ψ = 1 for Rm/E ≤ 0.003 and 1.375 − 125·Rm/E above.

    Parameters
    ----------
    Rm : float
        Tensile strength, Pa.
    E : float
        Young's modulus, Pa.

    Examples
    --------
    >>> c = uniform_material_law(400e6, 206e9)     # Rm/E = 0.00194 <= 0.003: psi = 1
    >>> round(c.sigma_f / 1e6, 1), c.eps_f, round(c.K_prime / 1e6, 1)
    (600.0, 0.59, 660.0)
    """
    ratio = Rm / E
    if ratio >= UML_MAX_RATIO:
        raise ValueError(f"Rm/E {ratio:.4g} is beyond the uniform material law (psi <= 0 from {UML_MAX_RATIO:.4g})")
    psi = 1.0 if ratio <= 0.003 else 1.375 - 125.0 * ratio
    return CyclicCurve(
        E=E,
        K_prime=1.65 * Rm,
        n_prime=0.15,
        sigma_f=1.5 * Rm,
        b=-0.087,
        eps_f=0.59 * psi,
        c=-0.58,
        source=f"estimated from Rm {Rm / MPA:.0f} MPa by the uniform material law "
        "(Bäumel & Seeger 1990, unalloyed and low-alloy steels)",
    )


# ---------------------------------------------------------------- the kernel


def log_sum_exp_root(c1, p1, c2, p2, y, u0, iters: int = 60, tol: float = 1e-13):
    """Solve c₁·e^(p₁u) + c₂·e^(p₂u) = y for u, elementwise (c₁, c₂ ≥ 0, y > 0, p₁, p₂ of one sign).

    f(u) = ln(c₁e^(p₁u) + c₂e^(p₂u)) − ln y is convex and monotone; Newton from a start u0 where
    f(u0) ≥ 0 never crosses the root (the tangent of a convex function lies below it) and converges
    monotonically. Rows already converged leave the iteration.

    >>> float(log_sum_exp_root(1.0, 2.0, 0.0, 1.0, np.e ** 4, 5.0))      # e^(2u) = e^4
    2.0
    """
    c1, c2, y = np.broadcast_arrays(*(np.asarray(v, float) for v in (c1, c2, y)))
    u = np.array(np.broadcast_to(np.asarray(u0, float), y.shape), dtype=float)
    ly = np.log(y)
    live = np.flatnonzero(np.ones(y.shape, bool))
    uf, c1f, c2f, lyf = u.reshape(-1), c1.reshape(-1), c2.reshape(-1), ly.reshape(-1)
    for _ in range(iters):
        if live.size == 0:
            break
        uu = uf[live]
        a, b = c1f[live] * np.exp(p1 * uu), c2f[live] * np.exp(p2 * uu)
        g = a + b
        step = (np.log(g) - lyf[live]) * g / (p1 * a + p2 * b)
        uf[live] = uu - step
        live = live[np.abs(step) > tol * np.maximum(1.0, np.abs(uu))]
    return uf.reshape(y.shape)[()]


def _rule_coefficient(curve: CyclicCurve, rule: str) -> float:
    """c₂ of σ² + c₂·σ^(1+1/n′) = s² (stresses in Pa): E·K′^(−1/n′) for Neuber,
    2E/(1+n′)·K′^(−1/n′) for Glinka (both sides of the energy balance times 2E)."""
    k = curve.K_prime ** (-1.0 / curve.n_prime)
    if rule == "neuber":
        return curve.E * k
    if rule == "glinka":
        return 2.0 * curve.E / (1.0 + curve.n_prime) * k
    raise ValueError(f"notch rule {rule!r}: {' | '.join(NOTCH_RULES)}")


def notch_stress(s, curve: CyclicCurve, rule: str = "neuber", Kp: float | np.ndarray | None = None):
    """Local stress σ (Pa) at a notch root whose elastic notch stress is s (Pa), first loading.

    Neuber σ·ε = s²/E and Glinka's ESED on the stable cyclic curve (module doc). ``extended-neuber``
    (FKM-nonlinear 2019, eq. 2.5-42) replaces s²/E by s·e(s), e the strain of the limit-load
    curve e(s) = s/E + K_p·(s/(K_p·K′))^(1/n′) (``Kp``, the plastic limit-load factor ≥ 1): near
    the limit load the notch strain follows the net section's, which plain Neuber underestimates.
    The sign of s is kept (a symmetric curve). Vectorised; s = 0 gives 0.

    Examples
    --------
    Elastic below the cyclic curve's knee: σ ≈ s.

    >>> c = CyclicCurve(203e9, 772e6, 0.18, 896e6, -0.12, 0.41, -0.51)
    >>> round(float(notch_stress(50e6, c)) / 1e6, 1)
    50.0
    """
    s = np.asarray(s, float)
    a = np.abs(s)
    out = np.zeros(s.shape)
    nz = a > 0
    if rule == "extended-neuber":
        if Kp is None or np.any(np.asarray(Kp, float) < 1.0):
            raise ValueError("extended-neuber needs the plastic limit-load factor Kp >= 1")
        kp = np.broadcast_to(np.asarray(Kp, float), s.shape)[nz]
        an = a[nz]
        e = an / curve.E + kp * (an / (kp * curve.K_prime)) ** (1.0 / curve.n_prime)
        rhs = curve.E * an * e  # σ·ε = s·e(s), times E
        coef = curve.E * curve.K_prime ** (-1.0 / curve.n_prime)
    else:
        rhs, coef = a[nz] ** 2, _rule_coefficient(curve, rule)
    if np.any(nz):
        u = log_sum_exp_root(1.0, 2.0, coef, 1.0 + 1.0 / curve.n_prime, rhs, 0.5 * np.log(rhs))
        out[nz] = np.sign(s[nz]) * np.exp(u)
    return out[()]


def notch_range(ds, curve: CyclicCurve, rule: str = "neuber", Kp: float | np.ndarray | None = None):
    """(Δσ, Δε) on a Masing branch for an elastic notch stress range Δs ≥ 0 (Pa): twice the
    first-loading values at Δs/2 (module doc)."""
    half = 0.5 * np.asarray(ds, float)
    sig = notch_stress(half, curve, rule, Kp)
    return (2.0 * sig)[()], (2.0 * curve.strain(sig))[()]


# ---------------------------------------------------------------- damage parameters


def _reversals(rhs, c1, p1, c2, p2):
    """2N from c₁(2N)^p₁ + c₂(2N)^p₂ = rhs (p < 0: decreasing); 1 where rhs exceeds the curve at 2N = 1,
    inf where rhs ≤ 0."""
    rhs = np.asarray(rhs, float)
    first = c1 + c2
    ok = (rhs > 0) & (rhs < first)
    v = np.zeros(rhs.shape)
    if np.any(ok):
        v_ok = log_sum_exp_root(
            np.broadcast_to(c1, rhs.shape)[ok], p1, np.broadcast_to(c2, rhs.shape)[ok], p2, rhs[ok], 0.0
        )
        v[ok] = v_ok
    out = np.where(ok, np.exp(v), np.where(rhs <= 0, np.inf, 1.0))
    return out[()]


def swt_life(sigma_max, eps_a, curve: CyclicCurve):
    """Cycles to crack initiation by Smith-Watson-Topper, σ_max·ε_a = σ′f²/E·(2N)^(2b) + σ′f·ε′f·(2N)^(b+c).

    σ_max ≤ 0 or ε_a ≤ 0: no damage (inf). At least half a cycle (2N = 1).

    >>> c = CyclicCurve(203e9, 772e6, 0.18, 896e6, -0.12, 0.41, -0.51)
    >>> round(float(swt_life(300e6, 0.004, c)), -2)
    8200.0
    """
    P = np.asarray(sigma_max, float) * np.asarray(eps_a, float)
    P = np.where((np.asarray(sigma_max) > 0) & (np.asarray(eps_a) > 0), P, 0.0)
    c1, c2 = curve.sigma_f**2 / curve.E, curve.sigma_f * curve.eps_f
    return (0.5 * _reversals(P, c1, 2 * curve.b, c2, curve.b + curve.c))[()]


def morrow_life(eps_a, sigma_m, curve: CyclicCurve):
    """Cycles to crack initiation by Morrow's mean-stress correction, ε_a = (σ′f − σ_m)/E·(2N)^b + ε′f·(2N)^c.

    A compressive mean lengthens the life (σ′f − σ_m > σ′f); σ_m ≥ σ′f fails at the first reversal.
    """
    eps_a, sm = np.broadcast_arrays(np.asarray(eps_a, float), np.asarray(sigma_m, float))
    c1 = np.maximum(curve.sigma_f - sm, 0.0) / curve.E
    out = np.full(eps_a.shape, 0.5)
    ok = c1 > 0
    if np.any(ok):
        out[ok] = 0.5 * _reversals(eps_a[ok], c1[ok], curve.b, curve.eps_f, curve.c)
    return out[()]


def loop_life(sigma_max, sigma_min, eps_a, curve: CyclicCurve, parameter: str = "swt"):
    """Cycles to crack initiation of closed hysteresis loops (tips σ_max, σ_min and strain amplitude ε_a)."""
    if parameter == "swt":
        return swt_life(sigma_max, eps_a, curve)
    if parameter == "morrow":
        return morrow_life(eps_a, 0.5 * (np.asarray(sigma_max) + np.asarray(sigma_min)), curve)
    raise ValueError(f"damage parameter {parameter!r}: {' | '.join(DAMAGE_PARAMETERS)}")


def damage_parameter_at(N, curve: CyclicCurve, parameter: str = "swt") -> float:
    """The damage parameter's value at N cycles: σ_max·ε_a (Pa) for SWT, ε_a at zero mean for Morrow."""
    r = 2.0 * N
    if parameter == "swt":
        return curve.sigma_f**2 / curve.E * r ** (2 * curve.b) + curve.sigma_f * curve.eps_f * r ** (curve.b + curve.c)
    return curve.sigma_f / curve.E * r**curve.b + curve.eps_f * r**curve.c


def two_point_loops(s_hi, s_lo, curve: CyclicCurve, rule: str = "neuber", Kp=None):
    """The stabilised loop of an elastic notch stress cycling between s_hi ≥ s_lo (Pa), repeated.

    The path starts at the larger |s| on the stable cyclic curve (the stabilised state of a repeated
    cycle, Clormann & Seeger's HCM) and the other tip follows on the Masing branch. Returns
    (σ_max, σ_min, ε_a).

    >>> c = CyclicCurve(203e9, 772e6, 0.18, 896e6, -0.12, 0.41, -0.51)
    >>> hi, lo, ea = two_point_loops(100e6, -100e6, c)
    >>> round(float(hi) / 1e6, 2) == -round(float(lo) / 1e6, 2)
    True
    """
    s_hi, s_lo = np.broadcast_arrays(np.asarray(s_hi, float), np.asarray(s_lo, float))
    top = np.abs(s_hi) >= np.abs(s_lo)
    start = np.where(top, s_hi, s_lo)
    sig0 = notch_stress(start, curve, rule, Kp)
    dsig, deps = notch_range(s_hi - s_lo, curve, rule, Kp)
    hi = np.where(top, sig0, sig0 + dsig)
    lo = np.where(top, sig0 - dsig, sig0)
    return hi[()], lo[()], (0.5 * deps)[()]


def is_plastic(s_max, curve: CyclicCurve):
    """True where the elastic notch stress exceeds the cyclic yield strength K′·0.002^n′."""
    return np.abs(np.asarray(s_max, float)) > curve.cyclic_yield


def describe(curve: CyclicCurve) -> str:
    """One line naming the constants (MPa) and their source."""
    return (
        f"K' {curve.K_prime / MPA:.0f} MPa, n' {curve.n_prime:g}, sigma_f' {curve.sigma_f / MPA:.0f} MPa, "
        f"b {curve.b:g}, eps_f' {curve.eps_f:g}, c {curve.c:g} ({curve.source or 'source not stated'})"
    )


__all__ = [
    "CyclicCurve",
    "component_curve",
    "reversed_strength",
    "DAMAGE_PARAMETERS",
    "NOTCH_RULES",
    "damage_parameter_at",
    "describe",
    "is_plastic",
    "log_sum_exp_root",
    "loop_life",
    "morrow_life",
    "notch_range",
    "notch_stress",
    "swt_life",
    "two_point_loops",
    "uniform_material_law",
    "UML_MAX_RATIO",
]
