"""DIN 743 (2012): fatigue safety S_D and static safety S_F of a shaft at one notch, pure functions.

DIN 743-1:2012-12 (component strengths, mean stress, safety factors), DIN 743-2:2012-12 (notch,
size and roughness factors) and DIN 743-3 (material strengths). Equation, table and section
numbers below are those editions'. The standard's text was not available to the project: the
numbers are cited as two public implementations give them (OttoElle/Shaft-Calculator,
src/core/{calculate,notches,sizeFactors}.ts; hanslhansl/din743, din743/din743_{1,2,3}.py) and the
formulas are checked against the worked examples of DIN 743 Beiblatt 1 (examples 5.2 and 5.3) and
course exam solutions (tests/test_din743.py). Where the two implementations differ, the one that
reproduces the worked examples is followed; hanslhansl/din743's known slips (K3 above 150 mm with
the natural log, the K1 branch for σ_B that is always taken, the ring-groove ρ* sign) are not
repeated.

Units: SI in and out (m, Pa). The standard writes its formulas in mm and N/mm² inside logarithms
and roots; the conversion happens here. Load kinds are ``"zd"`` (tension/compression), ``"b"``
(bending) and ``"t"`` (torsion), as the standard's subscripts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from shaftfem.model import Din743Material as Material  # class, σ_B, σ_S at d_B: the DIN 743-3 data

MM = 1e-3
MPA = 1e6

CLASSES = ("structural", "quenched and tempered", "case hardening", "case hardening CrNiMo", "nitriding")
KINDS = ("zd", "b", "t")
CASES = (1, 2)  # DIN 743-1 section 4.3 mean-stress cases

# Rz (m) taken for a finish name when none is given: the finish's usual mean roughness Ra (an
# assumption: ground N6 Ra 0.8 µm, machined and cold-drawn N8 Ra 3.2 µm, hot-rolled N11 Ra 25 µm,
# as-forged N12 Ra 50 µm) converted to Rz by the ISO 1302 roughness-grade table as Ceratizit prints it
# ("Oberflächengüte", cuttingtools.ceratizit.com: Ra 0.8 -> Rz 4-6.3, 3.2 -> 16-25, 25 -> 100,
# 50 -> 160 µm), the upper end where it gives a range (the rougher, the lower K_F: conservative).
DEFAULT_RZ = {"ground": 6.3e-6, "machined": 25e-6, "cold-drawn": 25e-6, "hot-rolled": 100e-6, "as-forged": 160e-6}
D_MAX = 0.5  # m: K1 is given up to d_eff = 500 mm (DIN 743-2 section 6.2)
ALPHA_MAX = 6.0  # DIN 743-2 Table 3 shoulder formula: alpha <= 6, r/t >= 0.03, d/D <= 0.98
R_OVER_T_MIN = 0.03
D_OVER_D_MAX = 0.98
SIGMA_B_HARD_CHECK = 1300e6  # above this (or with a hard surface layer) DIN 743-1 5.1.2 asks for a crack check

# K1 laws, DIN 743-2 eqs. (10)-(14): K1 = 1 - a·lg(d_eff / ref) for ref < d_eff < d_high, 1 below
# ref, the printed constant above d_high. ref "dB" is the strengths' reference diameter d_B, "2dB"
# twice it, a number a fixed diameter in mm. (equation, a, ref, d_high mm, constant above)
_K1: dict[tuple[str, str], tuple[str, float, float | str, float, float]] = {
    ("structural", "B"): ("(10)", 0.23, 100.0, 300.0, 0.89),
    ("structural", "S"): ("(11)", 0.26, "2dB", 300.0, 0.75),
    ("quenched and tempered", "B"): ("(12)", 0.26, "dB", 300.0, 0.67),
    ("quenched and tempered", "S"): ("(14)", 0.34, "dB", 300.0, 0.57),
    ("case hardening", "B"): ("(13)", 0.41, "dB", 150.0, 0.60),
    ("case hardening", "S"): ("(13)", 0.41, "dB", 150.0, 0.60),
    ("case hardening CrNiMo", "B"): ("(12)", 0.26, "dB", 300.0, 0.67),
    ("case hardening CrNiMo", "S"): ("(12)", 0.26, "dB", 300.0, 0.67),
    ("nitriding", "B"): ("(10)", 0.23, 100.0, 300.0, 0.89),
    ("nitriding", "S"): ("(10)", 0.23, 100.0, 300.0, 0.89),
}


def K1(d_eff: float, cls: str, strength: str, d_B: float = 0.016) -> float:
    """Technological size factor K1(d_eff), DIN 743-2 eqs. (10) to (14).

    Parameters
    ----------
    d_eff : float
        Diameter that sets the heat treatment (or rolling) of the blank, m.
    cls : str
        Material class, one of :data:`CLASSES` (DIN 743-3 Tables A.1 to A.5).
    strength : {"B", "S"}
        For the tensile strength σ_B or the yield strength σ_S.
    d_B : float
        Reference diameter of the material's strengths, m (16 mm in DIN 743-3's tables; for
        structural steels eq. (11) refers σ_S to 2·d_B, and eq. (10) σ_B to 100 mm).

    Returns
    -------
    float
        σ(d_eff) / σ(d_B).

    Examples
    --------
    DIN 743 Beiblatt 1 example 5.2 (34CrMo4, d_eff 50 mm): K1 0.871 for σ_B, 0.832 for σ_S.

    >>> round(K1(0.050, "quenched and tempered", "B"), 3), round(K1(0.050, "quenched and tempered", "S"), 3)
    (0.871, 0.832)
    >>> K1(0.032, "structural", "S"), round(K1(0.080, "structural", "S"), 4)
    (1.0, 0.8965)
    """
    _, a, ref, d_high, const = _K1[(cls, strength)]
    ref_mm = {"dB": d_B / MM, "2dB": 2 * d_B / MM}[ref] if isinstance(ref, str) else ref
    d = d_eff / MM
    if d <= ref_mm:
        return 1.0
    if d >= d_high:
        return const
    return 1.0 - a * math.log10(d / ref_mm)


def K1_equation(cls: str, strength: str) -> str:
    """The DIN 743-2 equation number of :func:`K1` for a class (text, e.g. "(12)")."""
    return _K1[(cls, strength)][0]


def K2(d: float, kind: str) -> float:
    """Geometric size factor K2(d), DIN 743-2 eqs. (15), (16); 1 below 7.5 mm (section 6.1).

    >>> K2(0.060, "zd"), round(K2(0.060, "b"), 5), K2(0.2, "t")
    (1.0, 0.86117, 0.8)
    """
    if kind == "zd":
        return 1.0
    dm = d / MM
    if dm < 7.5:
        return 1.0
    if dm >= 150.0:
        return 0.8
    return 1.0 - 0.2 * math.log10(dm / 7.5) / math.log10(20.0)


def K3(d: float, alpha: float) -> float:
    """Geometric size factor of the notch effect K3(d), DIN 743-2 eq. (17).

    ``alpha`` is the stress concentration factor, or for an experimental notch factor its
    β(d_BK). Above 150 mm the decimal log: 1 - 0.2·lg α (hanslhansl/din743 takes ln there).

    >>> round(K3(0.040, 2.95), 3), round(K3(0.050, 2.95), 3), round(K3(0.2, 2.0), 4)
    (0.947, 0.94, 0.9398)
    """
    dm = d / MM
    if dm < 7.5:
        return 1.0
    if dm >= 150.0:
        return 1.0 - 0.2 * math.log10(alpha)
    return 1.0 - 0.2 * math.log10(alpha) * math.log10(dm / 7.5) / math.log10(20.0)


def beta_at(beta_BK: float, d: float, d_BK: float) -> float:
    """An experimental notch factor measured at d_BK, at diameter d: β(d_BK)·K3(d_BK)/K3(d),
    DIN 743-2 eq. (3), K3 with β(d_BK) in place of α."""
    return beta_BK * K3(d_BK, beta_BK) / K3(d, beta_BK)


def K_F(Rz: float, sigma_B: float, kind: str = "b") -> float:
    """Surface roughness factor K_Fσ (kinds "zd", "b"), DIN 743-2 eq. (18), or K_Fτ ("t"), eq. (19).

    Rz in m (µm in the formula; Rz below 1 µm counts as polished, K_F = 1), σ_B(d) in Pa.
    DIN 743 Beiblatt 1 example 5.2 (Rz 5 µm, σ_B(d) 871.3 N/mm²) prints 0.902 and 0.944 (from the
    rounded 0.902).

    >>> round(K_F(5e-6, 871.3e6), 3), round(K_F(5e-6, 871.3e6, "t"), 4), K_F(0.5e-6, 700e6)
    (0.902, 0.9435, 1.0)
    """
    rz = max(Rz / 1e-6, 1.0)
    k = min(1.0, 1.0 - 0.22 * math.log10(rz) * (math.log10(sigma_B / MPA / 20.0) - 1.0))
    return 0.575 * k + 0.425 if kind == "t" else k


def support_number(G: float, sigma_S: float, hard: bool = False) -> float:
    """Support number n from the related stress gradient G' (1/m), DIN 743-2 eqs. (5), (6).

    n = 1 + √(G'·mm)·10^-(0.33 + σ_S(d)/712 N/mm²), with a hard surface layer 1 + √(G'·mm)·10^-0.7.

    >>> round(support_number(0.5425e3, 665.4e6), 3)
    1.04
    """
    g = max(G * MM, 0.0)
    return 1.0 + math.sqrt(g) * 10 ** (-0.7 if hard else -(0.33 + sigma_S / MPA / 712.0))


# Shoulder (Absatz) stress concentration, DIN 743-2 eq. (9) with the constants A, B, C, z of Table 3
_SHOULDER = {"zd": (0.62, 3.5, 0.0, 0.0), "b": (0.62, 5.8, 0.2, 3.0), "t": (3.4, 19.0, 1.0, 2.0)}


def shoulder_alpha(D: float, d: float, r: float, kind: str) -> float:
    """Stress concentration factor of a shoulder fillet, DIN 743-2 eq. (9), Table 3.

    α = 1 + 1/√(A·r/t + 2B·(r/d)·(1 + 2r/d)² + C·(r/t)^z·d/D), t = (D - d)/2.

    >>> round(shoulder_alpha(0.050, 0.042, 0.005, "b"), 3), round(shoulder_alpha(0.050, 0.042, 0.005, "t"), 3)
    (1.557, 1.283)
    """
    A, B, C, z = _SHOULDER[kind]
    t = (D - d) / 2
    rt, rd = r / t, r / d
    return 1.0 + 1.0 / math.sqrt(A * rt + 2 * B * rd * (1 + 2 * rd) ** 2 + C * rt**z * d / D)


def shoulder_gradient(D: float, d: float, r: float, kind: str) -> float:
    """Related stress gradient G' (1/m) at a shoulder fillet, DIN 743-2 Table 2.

    Tension and bending 2.3·(1 + φ)/r, φ = 1/(4√(t/r) + 2) for d/D > 0.67, else 0; torsion 1.15/r.

    >>> G = lambda kind: shoulder_gradient(0.050, 0.042, 0.005, kind) * 1e-3
    >>> round(G("b"), 3), round(G("t"), 2)
    (0.542, 0.23)
    """
    if kind == "t":
        return 1.15 / r
    t = (D - d) / 2
    phi = 1.0 / (4 * math.sqrt(t / r) + 2) if d / D > 0.67 else 0.0
    return 2.3 * (1 + phi) / r


def shoulder_validity(D: float, d: float, r: float) -> list[str]:
    """Why the shoulder formula (eq. (9)) does not apply: r/t < 0.03, d/D > 0.98, α > 6 (empty: it does)."""
    t = (D - d) / 2
    out = []
    if r / t < R_OVER_T_MIN:
        out.append(f"r/t = {r / t:.3g} < {R_OVER_T_MIN:g}")
    if d / D > D_OVER_D_MAX:
        out.append(f"d/D = {d / D:.3g} > {D_OVER_D_MAX:g}")
    alpha = max(shoulder_alpha(D, d, r, k) for k in KINDS)
    if alpha > ALPHA_MAX:
        out.append(f"α = {alpha:.3g} > {ALPHA_MAX:g}")
    return out


def keyway_beta(sigma_B: float, d: float, keys: int = 1) -> tuple[float, float]:
    """Notch factors (β_σ, β_τ) of a keyed shaft-hub joint at diameter d, DIN 743-2 Table 1.

    β_σ(d_BK) = 3.0·(σ_B(d)/1000 N/mm²)^0.38 (tension and bending), β_τ(d_BK) = 0.56·β_σ(d_BK) + 0.1,
    d_BK = 40 mm, taken to d by eq. (3); two keyways multiply both by 1.15 (Table 1). K_F = 1: the
    roughness is part of the tested β. σ_B in Pa, d in m.

    DIN 743 Beiblatt 1 example 5.3 (42CrMo4, σ_B(d) 958.4 N/mm², d 50 mm): β_σ(d_BK) 2.95, β_σ 2.972
    (from K3 rounded to 0.947 and 0.94; unrounded 2.974).

    >>> round(keyway_beta(958.4e6, 0.050)[0], 3)
    2.974
    """
    b_s = 3.0 * (sigma_B / MPA / 1000.0) ** 0.38
    b_t = 0.56 * b_s + 0.1
    f = 1.15 if keys == 2 else 1.0
    return f * beta_at(b_s, d, 0.040), f * beta_at(b_t, d, 0.040)


def press_fit_beta(sigma_B: float, d: float) -> tuple[float, float]:
    """Notch factors (β_σ, β_τ) at the end of a press-fitted hub seat, DIN 743-2 Table 1.

    β_σ(d_BK) = 2.7·(σ_B(d)/1000 N/mm²)^0.43, β_τ(d_BK) = 0.65·β_σ(d_BK), d_BK = 40 mm, eq. (3); K_F = 1.

    >>> [round(v, 4) for v in press_fit_beta(1000e6, 0.040)]
    [2.7, 1.755]
    """
    b_s = 2.7 * (sigma_B / MPA / 1000.0) ** 0.43
    return beta_at(b_s, d, 0.040), beta_at(0.65 * b_s, d, 0.040)


def gamma_F(alpha: float, circumferential: bool, hard: bool, kind: str) -> float:
    """Yield point increase at a notch γ_F, DIN 743-1 Table 2: a circumferential notch without a hard
    surface layer, in tension or bending, by α: up to 1.5: 1.0; to 2: 1.05; to 3: 1.1; above: 1.15.
    Torsion, hard surface layers and other notches (keyways, press fits): 1.0.

    >>> gamma_F(2.0, True, False, "b"), gamma_F(2.5, True, False, "t"), gamma_F(2.5, False, False, "b")
    (1.05, 1.0, 1.0)
    """
    if kind == "t" or hard or not circumferential:
        return 1.0
    return 1.0 if alpha <= 1.5 else 1.05 if alpha <= 2.0 else 1.1 if alpha <= 3.0 else 1.15


def K2F(kind: str, hollow: bool, hard: bool) -> float:
    """Static support factor K_2F, DIN 743-1 Table 3: tension 1.0; bending 1.2 solid, 1.1 hollow;
    torsion 1.2 solid, 1.0 hollow; 1.0 with a hard surface layer.

    >>> K2F("b", False, False), K2F("b", True, False), K2F("t", True, False), K2F("t", False, True)
    (1.2, 1.1, 1.0, 1.0)
    """
    if hard or kind == "zd":
        return 1.0
    return {"b": 1.1, "t": 1.0}[kind] if hollow else 1.2


W_FRACTION = {"zd": 0.4, "b": 0.5, "t": 0.3}  # DIN 743-3 eqs. (2), (1), (3): σ_W(d_B) / σ_B(d_B)


def total_factor(beta: float, K2_: float, KF: float, KV: float = 1.0) -> float:
    """Total influence factor K_σ (K_τ) = (β/K2(d) + 1/K_F - 1)/K_V, DIN 743-1 eqs. (8), (9).

    >>> round(total_factor(1.497, 0.885, 0.902), 3)
    1.8
    """
    return (beta / K2_ + 1.0 / KF - 1.0) / KV


def mean_sensitivity(sigma_WK: float, sigma_B_deff: float) -> float:
    """ψ_σK (ψ_τK) = σ_WK/(2·K1(d_eff)·σ_B(d_B) - σ_WK), DIN 743-1 eqs. (20) to (22)."""
    return sigma_WK / (2.0 * sigma_B_deff - sigma_WK)


def amplitude_strength(case: int, WK: float, FK: float, psi: float, mv: float, a: float) -> tuple[float, str]:
    """Permissible amplitude σ_ADK (τ_ADK) for the mean stress mv (≥ 0) and amplitude a, Pa.

    Case 1 (the mean stays as the load grows), DIN 743-1 eqs. (10) to (14): WK - ψ·mv while
    mv ≤ (FK - WK)/(1 - ψ), else FK - mv. Case 2 (mean and amplitude grow together), eqs. (15)
    to (19): WK/(1 + ψ·mv/a) while mv/a ≤ (FK - WK)/(WK - FK·ψ), else FK/(1 + mv/a). Without an
    amplitude case 2 is undefined; the case-1 value is returned for information (the amplitude
    adds nothing to S_D). Returns (value, which branch: "mean line" | "yield limit").

    >>> v, how = amplitude_strength(1, 241.9e6, 838.7e6, 0.1613, 529.1e6, 50e6); round(v / 1e6, 1), how
    (156.6, 'mean line')
    """
    if case == 1 or a <= 0:
        line, cap = WK - psi * mv, FK - mv
        if case == 1 and mv <= (FK - WK) / (1 - psi):
            return line, "mean line"
        if case == 1:
            return cap, "yield limit"
        return min(line, cap), "mean line" if line <= cap else "yield limit"
    q = mv / a
    den = WK - FK * psi
    limit = (FK - WK) / den if den > 0 else math.inf
    if q <= limit:
        return WK / (1 + psi * q), "mean line"
    return FK / (1 + q), "yield limit"


def interaction(zd: float, b: float, t: float) -> float:
    """1/√((zd + b)² + t²): DIN 743-1 eq. (2) (S_D, ratios of amplitude to permissible amplitude)
    and eq. (25) (S_F, ratios of maximum to yield). Infinite when every ratio is zero.

    >>> interaction(0.5, 0.0, 0.0), interaction(0, 0, 0)
    (2.0, inf)
    """
    s = math.hypot(zd + b, t)
    return math.inf if s == 0 else 1.0 / s


@dataclass(frozen=True)
class Notch:
    """The notch of a section as DIN 743-2 describes it.

    ``beta`` per kind (zd, b, t); ``alpha`` and ``n`` per kind where β = α/n (shoulder), else
    None; ``roughness``: whether K_F comes from Rz (False where the tested β contains the surface:
    keyways, press fits); ``circumferential``: γ_F applies (DIN 743-1 Table 2); ``kind`` names it.
    """

    kind: str
    beta: dict
    alpha: dict | None = None
    n: dict | None = None
    roughness: bool = True
    circumferential: bool = False
    notes: tuple[str, ...] = ()


def plain_notch() -> Notch:
    """An unnotched section: β = 1, K_F from the roughness."""
    return Notch("plain", {k: 1.0 for k in KINDS})


def shoulder_notch(D: float, d: float, r: float, sigma_S: float, hard: bool = False) -> Notch:
    """A shoulder fillet of radius r between diameters D > d: β = α/n (DIN 743-2 eq. (4)), n ≤ α
    (Figure 4, note 1), α by eq. (9), n by eqs. (5)/(6) with G' of Table 2 and σ_S(d) in Pa."""
    alpha = {k: shoulder_alpha(D, d, r, k) for k in KINDS}
    n = {k: min(support_number(shoulder_gradient(D, d, r, k), sigma_S, hard), alpha[k]) for k in KINDS}
    return Notch("shoulder", {k: alpha[k] / n[k] for k in KINDS}, alpha, n, True, True)


def keyway_notch(sigma_B: float, d: float, keys: int = 1) -> Notch:
    """A keyway of a keyed hub (one or two keys), :func:`keyway_beta`."""
    bs, bt = keyway_beta(sigma_B, d, keys)
    return Notch("keyway", {"zd": bs, "b": bs, "t": bt}, roughness=False)


def press_fit_notch(sigma_B: float, d: float) -> Notch:
    """The end of a press-fitted hub seat, :func:`press_fit_beta`."""
    bs, bt = press_fit_beta(sigma_B, d)
    return Notch("press fit", {"zd": bs, "b": bs, "t": bt}, roughness=False)


@dataclass(frozen=True)
class Stresses:
    """Nominal stresses of the section, Pa: means m (≥ 0), amplitudes a, maxima max, per kind."""

    m: dict
    a: dict
    max: dict


@dataclass
class Result:
    """Every factor of one DIN 743 section assessment (SI; per kind zd, b, t where a dict)."""

    K1B: float
    K1S: float
    sigma_B: float  # σ_B(d_eff) = K1B·σ_B(d_B)
    sigma_S: float  # σ_S(d_eff) = K1S·σ_S(d_B)
    K2: dict
    KF: dict
    K: dict
    W: dict  # material fatigue strengths at d_B
    WK: dict
    psi: dict
    FK: dict
    gamma_F: dict
    K2F: dict
    sigma_mv: float
    tau_mv: float
    ADK: dict
    ADK_branch: dict
    S_D: float
    S_F: float
    notes: list = field(default_factory=list)


def assess(
    material: Material,
    notch: Notch,
    stresses: Stresses,
    d: float,
    d_eff: float,
    *,
    hollow: bool = False,
    Rz: float = 25e-6,
    case: int = 2,
    K_V: float = 1.0,
    hard: bool = False,
) -> Result:
    """S_D and S_F of one section (DIN 743-1 sections 4 and 5) from its nominal stresses.

    Parameters
    ----------
    material : Material
        DIN 743-3 class and strengths at d_B.
    notch : Notch
        From :func:`plain_notch`, :func:`shoulder_notch`, :func:`keyway_notch`, :func:`press_fit_notch`.
    stresses : Stresses
        Nominal stresses in the notch section (DIN 743-1 Table 1 for means and amplitudes, Table 4
        for the maxima), Pa. Means are taken unsigned: a compressive mean gets no credit.
    d, d_eff : float
        Diameter of the notch section and the heat-treatment diameter, m.
    hollow : bool
        A hollow section (K_2F, DIN 743-1 Table 3).
    Rz : float
        Mean roughness depth of the notch's surface, m (unused where K_F = 1).
    case : {1, 2}
        DIN 743-1 section 4.3 mean-stress case.
    K_V, hard : float, bool
        Surface treatment factor (DIN 743-2 section 8, Table 4) and whether it leaves a hard
        surface layer (n by eq. (6), K_2F = γ_F = 1).

    Returns
    -------
    Result

    Examples
    --------
    DIN 743 Beiblatt 1 example 5.2: 34CrMo4 shoulder d 42 / D 50 mm, r 5 mm, Rz 5 µm, σ_bm 500,
    σ_ba 50, τ_tm 100, τ_ta 30 N/mm², case 1: S_D 2.62, S_F 1.40 (maxima = mean + amplitude).

    >>> mat = Material("quenched and tempered", 1000e6, 800e6)
    >>> sS = K1(0.050, mat.cls, "S") * mat.sigma_S
    >>> s = Stresses({"zd": 0, "b": 500e6, "t": 100e6}, {"zd": 0, "b": 50e6, "t": 30e6},
    ...              {"zd": 0, "b": 550e6, "t": 130e6})
    >>> r = assess(mat, shoulder_notch(0.050, 0.042, 0.005, sS), s, 0.042, 0.050, Rz=5e-6, case=1)
    >>> round(r.S_D, 2), round(r.S_F, 2)
    (2.62, 1.4)
    """
    K1B = K1(d_eff, material.cls, "B", material.d_B)
    K1S = K1(d_eff, material.cls, "S", material.d_B)
    sB, sS = K1B * material.sigma_B, K1S * material.sigma_S
    K2_ = {k: K2(d, k) for k in KINDS}
    KF = {k: (K_F(Rz, sB, k) if notch.roughness else 1.0) for k in KINDS}
    K = {k: total_factor(notch.beta[k], K2_[k], KF[k], K_V) for k in KINDS}
    W = {k: W_FRACTION[k] * material.sigma_B for k in KINDS}
    WK = {k: W[k] * K1B / K[k] for k in KINDS}  # DIN 743-1 eqs. (5) to (7)
    psi = {k: mean_sensitivity(WK[k], sB) for k in KINDS}
    alpha = notch.alpha or notch.beta
    gF = {k: gamma_F(alpha[k], notch.circumferential, hard, k) for k in KINDS}
    k2f = {k: K2F(k, hollow, hard) for k in KINDS}
    FK = {
        k: K1S * k2f[k] * gF[k] * material.sigma_S / (math.sqrt(3.0) if k == "t" else 1.0) for k in KINDS
    }  # DIN 743-1 eqs. (31), (32)
    m = {k: abs(stresses.m.get(k, 0.0)) for k in KINDS}
    a = {k: abs(stresses.a.get(k, 0.0)) for k in KINDS}
    mx = {k: abs(stresses.max.get(k, 0.0)) for k in KINDS}
    sigma_mv = math.hypot(m["zd"] + m["b"], math.sqrt(3.0) * m["t"])  # DIN 743-1 eq. (23)
    tau_mv = sigma_mv / math.sqrt(3.0)  # eq. (24)
    ADK, branch = {}, {}
    for k in KINDS:
        ADK[k], branch[k] = amplitude_strength(case, WK[k], FK[k], psi[k], tau_mv if k == "t" else sigma_mv, a[k])

    def ratio(k):
        if a[k] == 0:
            return 0.0
        return a[k] / ADK[k] if ADK[k] > 0 else math.inf

    S_D = interaction(ratio("zd"), ratio("b"), ratio("t"))
    S_F = interaction(mx["zd"] / FK["zd"], mx["b"] / FK["b"], mx["t"] / FK["t"])
    notes = []
    if hard or material.sigma_B > SIGMA_B_HARD_CHECK:
        notes.append(
            "a hard surface layer or σ_B > 1300 N/mm²: DIN 743-1 5.1.2's check against cracks of the "
            "surface layer is not included"
        )
    return Result(
        K1B,
        K1S,
        sB,
        sS,
        K2_,
        KF,
        K,
        W,
        WK,
        psi,
        FK,
        gF,
        k2f,
        sigma_mv,
        tau_mv,
        ADK,
        branch,
        S_D if math.isinf(S_D) else float(S_D),
        float(S_F),
        notes,
    )
