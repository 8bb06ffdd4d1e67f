"""The one Reader of input files: values at key paths, converted to SI, every problem collected."""

from __future__ import annotations

import difflib
import math
from pathlib import Path

from shaftfem.io.units import UnitProblem, file_unit, to_si
from shaftfem.model import Problem

# Magnitudes (SI) beyond which a value is a typo, not a shaft: keeps overflow out of the solvers.
PLAUSIBLE = {
    "length": 100.0,
    "roughness": 1e-3,
    "force": 1e8,
    "torque": 1e8,
    "stress": 1e12,
    "mass": 1e6,
    "density": 1e5,
    "dimensionless": 1e15,
}


def join(path: str, key) -> str:
    """The key path of ``key`` under ``path``; a key of only blanks (or none) is quoted, so that
    the path still names it.

    >>> join("cases", "braking"), join("", "shaft"), join("supports", 1), join("", "")
    ('cases.braking', 'shaft', 'supports[1]', "''")
    """
    if isinstance(key, int) and not isinstance(key, bool):
        return f"{path}[{key}]"
    key = str(key)
    if not key.strip():
        key = repr(key)
    return f"{path}.{key}" if path else key


def named_file(base, name) -> Path | None:
    """The existing file a key's text names (relative to ``base`` unless absolute), or None:
    not a file, or text that cannot be a path (empty, a NUL byte, too long). Never raises.

    >>> named_file(".", "nul\\x00byte") is None, named_file(".", "") is None
    (True, True)
    """
    if not isinstance(name, str) or not name.strip() or "\x00" in name or len(name) > 4096:
        return None
    try:
        p = Path(name)
        p = (p if p.is_absolute() else Path(base) / p).resolve()
        return p if p.is_file() else None
    except (OSError, ValueError, RuntimeError):
        return None


def fmt_mm(x: float) -> str:
    return f"{x * 1e3:g} mm"


class Reader:
    """Reads values at key paths of one file, collecting problems."""

    def __init__(self, label: str):
        self.label = label
        self.problems: list[Problem] = []

    def bad(self, path: str, message: str) -> None:
        self.problems.append(Problem(self.label, path, message))

    def mapping(
        self, node, path: str, allowed: set, required: set = frozenset(), retired: dict | None = None
    ) -> dict | None:
        """``node`` as a mapping of the ``allowed`` keys with the ``required`` ones; ``retired``:
        {key: why} of keys that once were read and no longer do anything (rejected with why)."""
        if not isinstance(node, dict):
            self.bad(path, f"expected a mapping (key: value), got {describe(node)}")
            return None
        for k in node:
            if retired and k in retired:
                self.bad(join(path, k), f"{retired[k]}: remove it")
            elif k not in allowed:
                hint = difflib.get_close_matches(str(k), sorted(allowed), n=1, cutoff=0.6)
                tip = f" (did you mean '{hint[0]}'?)" if hint else f" (allowed: {', '.join(sorted(allowed))})"
                self.bad(join(path, k), f"unknown key{tip}")
        for k in sorted(required):
            if k not in node:
                self.bad(join(path, k), "missing required key")
        return node

    def seq(self, node, path: str, min_len: int = 0) -> list | None:
        if not isinstance(node, list):
            self.bad(path, f"expected a list, got {describe(node)}")
            return None
        if len(node) < min_len:
            self.bad(path, f"needs at least {min_len} entr{'y' if min_len == 1 else 'ies'}, got {len(node)}")
        return node

    def num(
        self, m: dict, key: str, dim: str, path: str, default=None, *, positive=False, nonneg=False, lo=None, hi=None
    ):
        """A quantity in SI, or None (problem recorded) / default when absent."""
        p = join(path, key)
        if key not in m:
            return default
        try:
            v = to_si(m[key], dim)
        except UnitProblem as e:
            self.bad(p, str(e))
            return None
        shown = show(m[key], dim)
        if abs(v) > PLAUSIBLE.get(dim, math.inf):
            self.bad(p, f"{shown} is implausibly large for a shaft")
            return None
        if positive and not v > 0:
            self.bad(p, f"must be positive, got {shown}")
            return None
        if nonneg and v < 0:
            self.bad(p, f"must not be negative, got {shown}")
            return None
        if lo is not None and v < lo or hi is not None and v > hi:
            rng = (
                f"lie between {lo:g} and {hi:g}"
                if lo is not None and hi is not None
                else f"be at least {lo:g}"
                if lo is not None
                else f"be at most {hi:g}"
            )
            self.bad(p, f"must {rng}, got {shown}")
            return None
        return v

    def text(self, m: dict, key: str, path: str, *, default=None, choices=None):
        p = join(path, key)
        if key not in m:
            return default
        v = m[key]
        if not isinstance(v, str) or not v.strip():
            self.bad(p, f"expected a name (text), got {describe(v)}")
            return None
        if choices and v not in choices:
            hint = difflib.get_close_matches(v, choices, n=1, cutoff=0.5)
            tip = f"did you mean '{hint[0]}'? " if hint else ""
            self.bad(p, f"'{v}' is not one of {', '.join(choices)} ({tip}".rstrip(" (") + (")" if hint else ""))
            return None
        return v.strip()

    def flag(self, m: dict, key: str, path: str, default: bool) -> bool:
        if key not in m:
            return default
        if not isinstance(m[key], bool):
            self.bad(join(path, key), f"expected true or false, got {describe(m[key])}")
            return default
        return m[key]

    def section(self, node, path: str, allowed: set, retired: dict | None = None) -> dict | None:
        """An optional mapping: absent (None) reads as empty."""
        return {} if node is None else self.mapping(node, path, allowed, retired=retired)

    def choice(self, m: dict, key: str, path: str, choices, default):
        """One of ``choices`` (any type), or None (problem recorded) / default when absent."""
        if key not in m:
            return default
        v = m[key]
        if v not in choices:
            hint = difflib.get_close_matches(str(v), [str(c) for c in choices], n=1, cutoff=0.5)
            tip = f" (did you mean '{hint[0]}'?)" if hint else ""
            self.bad(join(path, key), f"{v!r} is not one of {', '.join(map(str, choices))}{tip}")
            return None
        return v

    def count(self, m: dict, key: str, path: str, lo: int = 1):
        """A whole number ≥ lo, or None."""
        if key not in m:
            return None
        v = m[key]
        if isinstance(v, bool) or not isinstance(v, int) or v < lo:
            self.bad(join(path, key), f"expected a whole number ≥ {lo}, got {describe(v)}")
            return None
        return v

    def numlist(self, m: dict, key: str, dim: str, path: str, *, positive=True):
        """A non-empty list of quantities in SI (a tuple), or None."""
        if key not in m:
            return None
        raw = m[key]
        p = join(path, key)
        if not isinstance(raw, list) or not raw:
            self.bad(p, f"expected a non-empty list, got {describe(raw)}")
            return None
        out = []
        for i, x in enumerate(raw):
            try:
                v = to_si(x, dim)
            except UnitProblem as e:
                self.bad(join(p, i), str(e))
                return None
            if positive and not v > 0:
                self.bad(join(p, i), f"must be positive, got {x!r}")
                return None
            out.append(v)
        return tuple(out)


def describe(v) -> str:
    if v is None:
        return "nothing"
    if isinstance(v, bool):
        return f"{str(v).lower()}"
    if isinstance(v, (int, float, str)):
        return repr(v)
    return {dict: "a mapping", list: "a list"}.get(type(v), type(v).__name__)


def show(v, dim: str) -> str:
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        u = file_unit(dim)
        return f"{v:g} {u}".strip() if dim not in ("angle", "temperature") else f"{v:g}"
    return repr(v)
