"""Quantities at the edges: bare numbers carry the contract's file unit, strings carry their own.

File units (contract): lengths mm, forces N, moments N·m, stresses MPa, masses kg,
angles degrees. Everything is returned in SI (m, N, N·m, Pa, kg, rad).
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

import pint

# dimension name -> (file unit, SI unit)
DIMENSIONS = {
    "length": ("mm", "m"),
    "roughness": ("µm", "m"),  # Rz: a bare number is µm
    "force": ("N", "N"),
    "torque": ("N*m", "N*m"),
    "stress": ("MPa", "Pa"),
    "mass": ("kg", "kg"),
    "angle": ("deg", "rad"),
    "density": ("kg/m**3", "kg/m**3"),
    "acceleration": ("m/s**2", "m/s**2"),
    "speed": ("km/hour", "m/s"),
    "angular_speed": ("rpm", "rad/s"),
    "power": ("W", "W"),
    "time": ("s", "s"),
    "temperature": ("degC", "degC"),
    "dimensionless": ("", ""),
}


class UnitProblem(ValueError):
    """A value that is not a number, not a quantity, or of the wrong dimension."""


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    return pint.UnitRegistry(autoconvert_offset_to_baseunit=True)


def file_unit(dim: str) -> str:
    return DIMENSIONS[dim][0]


MAX_STRING = 80  # a number and a unit; longer text is not a quantity (and pint evaluates what it parses)
# an exponent of a number (pint would evaluate 9**9**9 exactly: minutes and gigabytes), or a
# chained or many-digit exponent of a unit
_NUMBER_POWER = re.compile(r"(\d|\.|\))\s*(\*\*|\^)")
_BIG_POWER = re.compile(r"(\*\*|\^)\s*\(?\s*[-+]?\s*(\d{3,}|\d*\.?\d+\s*\)?\s*(\*\*|\^))")


@lru_cache(maxsize=None)
def _factor(dim: str) -> float:
    """SI per file unit (pint's own conversion of 1: x · factor is what pint computes for x)."""
    fu, si = DIMENSIONS[dim]
    return float(registry().Quantity(1.0, fu).to(si).magnitude)


def shown(value) -> str:
    """A value as a message quotes it: repr, an integer too long to print by its size.

    >>> shown(2.5), shown("3 in"), shown(10**400)
    ('2.5', "'3 in'", 'an integer of 401 digits')
    """
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 64:
        return f"an integer of {int(value.bit_length() * math.log10(2)) + 1} digits"
    if isinstance(value, str) and len(value) > MAX_STRING:
        return repr(value[:MAX_STRING]) + "..."
    return repr(value)


def to_si(value, dim: str) -> float:
    """Convert a YAML value (bare number in the file unit, or a string with a unit) to SI.

    >>> to_si(25.4, "length"), to_si("1 in", "length")
    (0.0254, 0.0254)
    """
    if isinstance(value, bool) or value is None:
        raise UnitProblem(f"expected a number{_unit_hint(dim)}, got {value!r}")
    fu, si = DIMENSIONS[dim]
    if isinstance(value, (int, float)):
        try:
            x = float(value)
        except OverflowError:
            raise UnitProblem(f"expected a finite number, got {shown(value)}") from None
        if not math.isfinite(x):
            raise UnitProblem(f"expected a finite number, got {value!r}")
        if dim == "angle":
            return math.radians(x)
        if dim in ("dimensionless", "temperature"):
            return x
        return x * _factor(dim)
    if not isinstance(value, str):
        raise UnitProblem(f"expected a number{_unit_hint(dim)}, got {type(value).__name__} {shown(value)}")
    return _string_si(value.strip(), dim)


@lru_cache(maxsize=4096)
def _string_si(text: str, dim: str) -> float:
    """:func:`to_si` of a string (cached: a file repeats its quantities, pint takes a millisecond)."""
    fu, si = DIMENSIONS[dim]
    if not any(c.isdigit() for c in text):
        raise UnitProblem(f"cannot read {shown(text)} as a number with a unit (no number in it)")
    if len(text) > MAX_STRING or _NUMBER_POWER.search(text) or _BIG_POWER.search(text):
        raise UnitProblem(f"cannot read {shown(text)} as a number with a unit (write 1e3, not 10**3)")
    ureg = registry()
    try:
        q = ureg.Quantity(text)
        if not isinstance(q, pint.Quantity):
            q = ureg.Quantity(float(q), fu)
        elif q.dimensionless and dim not in ("dimensionless", "angle"):
            q = ureg.Quantity(float(q.magnitude), fu)
    except Exception:  # pint raises many kinds; all mean "not a quantity"
        raise UnitProblem(f"cannot read {shown(text)} as a number with a unit") from None
    try:
        x = float(q.to(si).magnitude)
    except pint.DimensionalityError:
        raise UnitProblem(f"{shown(text)} is not a {dim.replace('_', ' ')} (expected units like {fu})") from None
    except Exception:  # noqa: BLE001 - offset units, complex magnitudes...: not a quantity of this kind
        raise UnitProblem(f"cannot read {shown(text)} as a {dim.replace('_', ' ')}") from None
    if not math.isfinite(x):
        raise UnitProblem(f"expected a finite number, got {shown(text)}")
    return x


def _unit_hint(dim: str) -> str:
    fu = DIMENSIONS[dim][0]
    return f" (in {fu}, or a string with a unit)" if fu else ""
