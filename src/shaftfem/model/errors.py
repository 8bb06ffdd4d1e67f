"""Input problems that users can act on: one line each, naming the file and the key path."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    file: str
    path: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}: " if self.file else ""
        return f"{where}{self.path}: {self.message}" if self.path else f"{where}{self.message}"


class InputError(Exception):
    """Raised with every problem found in the input, never on the first one only."""

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class OutputLocked(RuntimeError):
    """Another shaftfem run holds the output folder (io.atomic): nothing was written.
    ``str()`` is one line naming the folder and that run."""


class InsufficientMemory(MemoryError):
    """The 3D model will not fit in the memory that is free (fe.memory), found before meshing or
    before assembly: nothing was allocated for it. ``str()`` is one line that says what it
    needs, what is free and which mesh preset fits."""
