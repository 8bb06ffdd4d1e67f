"""Mean-stress criteria: safety factor, first-cycle yield and equivalent reversed amplitude.

Shigley's Mechanical Engineering Design, 9th ed., section 6-12 (eqs. 6-45 to 6-49, Tables 6-6 to 6-8).
"""

from __future__ import annotations

import numpy as np

CRITERIA = ("goodman", "soderberg", "gerber", "asme-elliptic")


def check_criterion(criterion: str) -> None:
    if criterion not in CRITERIA:
        raise ValueError(f"criterion {criterion!r}: expected one of {', '.join(CRITERIA)}")


def criterion_fos(sigma_a, sigma_m, Se, Sut, Sy, criterion: str = "goodman"):
    """Fatigue safety factor on a proportional load line (Shigley 9th ed. eqs. 6-45 to 6-48,
    Tables 6-6 to 6-8), for von Mises σ'a, σ'm (Pa, arrays allowed).

    Goodman 1/n = σa/Se + σm/Sut; Soderberg 1/n = σa/Se + σm/Sy;
    Gerber n·σa/Se + (n·σm/Sut)² = 1, solved as n = 2/(x + √(x² + 4y²)), x = σa/Se,
    y = σm/Sut (the rationalised Table 6-7 root); ASME-elliptic 1/n = √((σa/Se)² + (σm/Sy)²).
    Negative means are treated as zero (no credit for compression).
    """
    check_criterion(criterion)
    sa = np.abs(np.asarray(sigma_a, dtype=float))
    sm = np.maximum(np.asarray(sigma_m, dtype=float), 0.0)
    x = sa / Se
    with np.errstate(divide="ignore", invalid="ignore"):
        if criterion == "goodman":
            n = 1.0 / (x + sm / Sut)
        elif criterion == "soderberg":
            n = 1.0 / (x + sm / Sy)
        elif criterion == "gerber":
            y = sm / Sut
            n = 2.0 / (x + np.sqrt(x * x + 4.0 * y * y))
        else:
            n = 1.0 / np.hypot(x, sm / Sy)
    return n[()]


def langer_fos(sigma_a, sigma_m, Sy):
    """Langer first-cycle yield n_y = Sy/(σa + σm) (eq. 6-49)."""
    with np.errstate(divide="ignore"):
        return (Sy / (np.abs(sigma_a) + np.abs(sigma_m)))[()]


def mean_factor(sigma_m, Sut, Sy, criterion: str = "goodman"):
    """The criterion's failure line as a fraction of Se at mean σm: σa,limit = Se·factor
    (Goodman 1 − σm/Sut, Soderberg 1 − σm/Sy, Gerber 1 − (σm/Sut)², ASME-elliptic √(1 − (σm/Sy)²));
    negative means count as zero.

    >>> float(mean_factor(100e6, 400e6, 300e6, "goodman"))
    0.75
    """
    check_criterion(criterion)
    sm = np.maximum(np.asarray(sigma_m, dtype=float), 0.0)
    if criterion == "goodman":
        return 1.0 - sm / Sut
    if criterion == "soderberg":
        return 1.0 - sm / Sy
    if criterion == "gerber":
        return 1.0 - (sm / Sut) ** 2
    return np.sqrt(np.maximum(1.0 - (sm / Sy) ** 2, 0.0))


def equivalent_reversed(sigma_a, sigma_m, Sut, Sy, criterion: str = "goodman"):
    """Equivalent fully reversed amplitude for reading a life off the S-N curve (section 6-12):
    the zero-mean end of the criterion's line through (σa, σm), σa / :func:`mean_factor`;
    inf when the mean alone reaches the strength."""
    sa = np.abs(np.asarray(sigma_a, dtype=float))
    den = mean_factor(sigma_m, Sut, Sy, criterion)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(den > 0, sa / np.where(den > 0, den, 1.0), np.inf)
    return out[()]
