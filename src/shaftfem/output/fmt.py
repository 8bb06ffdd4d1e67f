"""Number formats of the text outputs (summary, report, compare): one place, one style.

>>> f_fos(0.8761), f_fos(4.1), f_fos(250.4), f_life(345000.0)
('0.876', '4.10', '250', '345,000')
"""

from __future__ import annotations

import math


def shown(v):
    """A number as the outputs show it: inf as 'infinite', NaN (or None) as None, -0.0 as 0.0.

    >>> shown(float("inf")), shown(float("nan")), shown(-0.0)
    ('infinite', None, 0.0)
    """
    if v is None:
        return None
    v = float(v)
    if math.isnan(v):
        return None
    if math.isinf(v):
        return "infinite"
    return v + 0.0


def mm(v):
    """m -> mm as the outputs show it (:func:`shown`: None and NaN None, inf 'infinite').

    >>> mm(0.0325), mm(None)
    (32.5, None)
    """
    return None if v is None else shown(float(v) * 1e3)


def mpa(v):
    """Pa -> MPa as the outputs show it (:func:`shown`).

    >>> mpa(48e6), mpa(float("inf"))
    (48.0, 'infinite')
    """
    return None if v is None else shown(float(v) / 1e6)


def fixed(v, nd: int = 2) -> str:
    """Fixed decimals; '-' for None, a string as it is."""
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:.{nd}f}"


def f_fos(v, none: str = "-") -> str:
    """Safety factor: 3 significant digits, trailing zeros kept (4.16, 0.876, 2.10, 12.3), whole
    numbers from 100 up; ``none`` for None.

    >>> f_fos(999.6), f_fos(None), f_fos(None, none="n/a"), f_fos("infinite")
    ('1000', '-', 'n/a', 'infinite')
    """
    if v is None:
        return none
    if isinstance(v, str):
        return v
    return f"{v:.0f}" if abs(v) >= 100 else f"{v:#.3g}"


def f2(v) -> str:
    """Stress (MPa), force (N), moment or torque (N·m): 2 decimals."""
    return fixed(v, 2)


def f_mm(v, nd: int = 1) -> str:
    """Lengths (mm): fixed decimals."""
    return fixed(v, nd)


def f_g(v, nd: int = 4) -> str:
    if v is None:
        return "-"
    if isinstance(v, (str, bool)):
        return str(v)
    return f"{v:.{nd}g}"


def f_int(v) -> str:
    """A count (nodes, elements, DOFs): whole, with thousands separators."""
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return f"{v:,.0f}"
    return "-" if v is None else str(v)


def f_life(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:,.0f}"
