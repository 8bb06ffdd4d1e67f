"""Input problems that users can act on: one line each, naming the file and the key path."""

from __future__ import annotations

from dataclasses import dataclass


def one_line(text: str) -> str:
    r"""``text`` with every character that is not printable (line breaks, tabs, NUL, bidi
    overrides) written as its escape: a name from the file never breaks a problem's line or
    reorders it on a terminal.

    >>> print(one_line("new\nline \u202eRTL"))
    new\nline \u202eRTL
    """
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


@dataclass(frozen=True)
class Problem:
    """One input problem: the file, the key path in it ("" for the whole file), the message.
    ``str()`` is the one line the command line prints."""

    file: str
    path: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}: " if self.file else ""
        return one_line(f"{where}{self.path}: {self.message}" if self.path else f"{where}{self.message}")


class InputError(Exception):
    """Raised with every problem found in the input, never on the first one only."""

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class OutputError(RuntimeError):
    """The output folder cannot be written (a file of that name, no permission; io.atomic):
    nothing was written. ``str()`` is one line naming the folder."""


class OutputLocked(OutputError):
    """Another shaftfem run holds the output folder (io.atomic): nothing was written.
    ``str()`` is one line naming the folder and that run."""


class InsufficientMemory(MemoryError):
    """The 3D model will not fit in the memory that is free (fe.memory), found before meshing or
    before assembly: nothing was allocated for it. ``str()`` is one line that says what it
    needs, what is free and which mesh preset fits."""
