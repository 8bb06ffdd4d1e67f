"""Output files that are whole or absent, and the files of one run published together.

One file (:func:`atomic_write`, :func:`atomic_path`): written under a hidden temporary name in
its own folder (``.name.shaftfem-tmp-<pid>-<random>.ext``, the extension kept for writers that go
by it) and renamed onto its name when complete (``os.replace``: atomic on POSIX and Windows
within one file system). A reader sees the old file or the new one, never part of one.

The files of one run (:class:`OutputSet`: a check's results.json, report.pdf, plots/,
stress.vtu, shaft.stl; a comparison's or a sweep's): every writer writes into a hidden staging
folder inside the output folder (``.shaftfem-staging-<run id>/``, the final layout); the
*record* (results.json, compare.json, sweep.json) lists every file of the set with its size and
SHA-256 and the run id (``run`` in the record; the report prints the id too). :meth:`OutputSet.commit`
then, with signals held (model.interrupts.critical):

1. moves the old record aside (``.shaftfem-previous-<record>``, hidden: a run killed inside
   the commit leaves the next run its list of files), so that no record is ever beside files
   it does not list;
2. renames every staged file onto its place (one rename each, microseconds);
3. removes the files the previous record listed that this run did not write (a report from
   an earlier run beside a ``--no-report`` results.json would disagree with it);
4. renames the new record onto its place, last, and removes the old one.

A run killed before the commit (SIGKILL: the out-of-memory killer, a closed laptop) leaves the
previous complete set untouched, plus a hidden staging folder that the next run removes; one
killed inside the commit's renames leaves no record, so never a record that disagrees with the
files beside it. An interrupted or failed run (Ctrl-C, SIGTERM, an error) removes its staging
folder itself. The guarantees cover a killed process, not a power cut (nothing is fsync'ed).

Two runs never write one folder at once: :class:`OutputSet` holds an exclusive lock on
``.shaftfem.lock`` in it (``flock``; the system drops it when the process ends, however it
ends) and refuses with :class:`~shaftfem.model.OutputLocked` when another run holds it.

>>> import tempfile, json
>>> folder = Path(tempfile.mkdtemp())
>>> with OutputSet(folder, "record.json") as run:
...     _ = run.path("data.txt").write_text("42")
...     files = run.manifest()
...     paths = run.commit(json.dumps({"run": {"id": run.run_id, "files": files}}))
>>> sorted(p.name for p in folder.iterdir())
['.shaftfem.lock', 'data.txt', 'record.json']
>>> verify(folder, "record.json")
[]
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import secrets
import shutil
import sys
import threading
import time
from contextlib import contextmanager
from pathlib import Path

from shaftfem.model.errors import OutputError, OutputLocked
from shaftfem.model.hooks import checkpoint
from shaftfem.model.interrupts import critical

TMP_MARK = ".shaftfem-tmp-"
STAGING = ".shaftfem-staging-"
LOCK = ".shaftfem.lock"
PREVIOUS = ".shaftfem-previous-"


def new_run_id() -> str:
    """A run's id: its start time (local, to the second) and six random hex digits.

    >>> len(new_run_id()), new_run_id()[8]
    (22, 'T')
    """
    return time.strftime("%Y%m%dT%H%M%S") + "-" + secrets.token_hex(3)


def _tmp_name(path: Path) -> Path:
    return path.with_name(f".{path.stem}{TMP_MARK}{os.getpid()}-{secrets.token_hex(3)}{path.suffix}")


@contextmanager
def atomic_path(path):
    """A temporary path beside ``path`` to write; renamed onto ``path`` if the block ends
    normally, removed if it raises (or the process is interrupted).

    >>> import tempfile
    >>> p = Path(tempfile.mkdtemp()) / "a.txt"
    >>> with atomic_path(p) as tmp:
    ...     _ = tmp.write_text("whole")
    >>> p.read_text()
    'whole'
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _tmp_name(path)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def atomic_write(path, data: str | bytes) -> Path:
    """Write ``data`` (text as UTF-8) at ``path`` through :func:`atomic_path`; returns the path."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data.encode() if isinstance(data, str) else data)
    return Path(path)


def sha256_of(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


# ------------------------------------------------------------------------------------ the lock
class _Lock:
    """An exclusive, non-blocking lock on ``path`` (flock on POSIX, msvcrt elsewhere), with the
    holder's pid, command and start written into the file for the refusal's message. The open
    descriptor is the lock: child processes forked while it is held hold it too (they write
    into the same staging folder), and the system releases it when the last of them ends."""

    def __init__(self, path: Path, command: str):
        self.path = path
        self.fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            self._acquire()
        except OSError as e:
            os.close(self.fd)
            if e.errno not in (errno.EAGAIN, errno.EACCES, errno.EWOULDBLOCK, errno.EDEADLK):
                raise
            raise OutputLocked(self._refusal()) from None
        info = {"pid": os.getpid(), "command": command, "started": time.strftime("%Y-%m-%d %H:%M:%S")}
        os.ftruncate(self.fd, 0)
        os.lseek(self.fd, 0, os.SEEK_SET)
        os.write(self.fd, (json.dumps(info) + "\n").encode())

    def _acquire(self) -> None:
        if sys.platform == "win32":  # pragma: no cover - the project runs on Linux
            import msvcrt

            msvcrt.locking(self.fd, msvcrt.LK_NBLCK, 1)
        else:
            import fcntl

            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)

    def _refusal(self) -> str:
        try:
            info = json.loads(self.path.read_text() or "{}")
        except (OSError, ValueError):
            info = {}
        who = ", ".join(
            str(v)
            for v in (
                f"pid {info['pid']}" if "pid" in info else None,
                info.get("command"),
                f"since {info['started']}" if "started" in info else None,
            )
            if v
        )
        return (
            f"{self.path.parent}: another shaftfem run is writing this folder"
            + (f" ({who})" if who else "")
            + "; wait for it to end or write elsewhere (--out)"
        )

    def release(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None


# ------------------------------------------------------------------------------------ the set
class OutputSet:
    """The files of one run into ``folder``, published together (module doc).

    Parameters
    ----------
    folder : path-like
        The output folder (created if missing).
    record : str
        The file name of the set's record (results.json): written by :meth:`commit`, last.
    legacy : tuple of str
        Glob patterns (relative to ``folder``) of the files a previous record without a ``run``
        block stands for (one written before records listed their files).
    command : str
        What runs (shown to a second run that finds the folder locked).

    Use it as a context manager: it locks the folder and makes the staging folder on entry;
    leaving the block without :meth:`commit` (an error, an interrupt) removes the staging
    folder, and the folder keeps its previous set.
    """

    def __init__(self, folder, record: str = "results.json", *, legacy: tuple = (), command: str = "shaftfem"):
        self.folder = Path(folder)
        self.record = record
        self.legacy = tuple(legacy)
        self.command = command
        self.run_id = new_run_id()
        self.staging = self.folder / f"{STAGING}{self.run_id}"
        self.state = "new"  # new | open | committed | aborted
        self._lock: _Lock | None = None
        self._mutex = threading.Lock()
        self._on_abort: list = []

    # -- life cycle
    def open(self) -> "OutputSet":
        """Make and lock the folder, remove a killed run's leftovers, make the staging folder.
        Raises OutputLocked (another run holds it) or OutputError (it cannot be written)."""
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            self._lock = _Lock(self.folder / LOCK, self.command)
        except OSError as e:
            raise OutputError(f"{self.folder}: cannot write the output folder ({e.strerror or e})") from None
        try:
            self._remove_stale()
            self.staging.mkdir()
        except BaseException:
            self._lock.release()
            raise
        self.state = "open"
        return self

    def __enter__(self) -> "OutputSet":
        return self.open()

    def __exit__(self, *exc) -> None:
        if self.state != "committed":
            self.abort()

    def on_abort(self, fn) -> None:
        """Call ``fn()`` first when the set is aborted (stop the child processes writing into
        the staging folder before it is removed)."""
        self._on_abort.append(fn)

    def abort(self) -> None:
        """Drop the staged files and release the folder; the previous set stays as it was."""
        with self._mutex:
            if self.state in ("committed", "aborted"):
                return
            self.state = "aborted"
        for fn in self._on_abort:
            try:
                fn()
            except Exception:  # noqa: BLE001 - the staged files go whatever a hook meets
                pass
        shutil.rmtree(self.staging, ignore_errors=True)
        self._release()

    def _release(self) -> None:
        if self._lock is not None:
            self._lock.release()
            self._lock = None

    def _remove_stale(self) -> None:
        """Staging folders and temporary files of runs that were killed (the lock says none runs)."""
        for p in self.folder.glob(f"{STAGING}*"):
            shutil.rmtree(p, ignore_errors=True) if p.is_dir() else p.unlink(missing_ok=True)
        for pattern in (f".*{TMP_MARK}*", f"*/.*{TMP_MARK}*"):
            for p in self.folder.glob(pattern):
                if p.is_file():
                    p.unlink(missing_ok=True)

    # -- writing
    def path(self, rel) -> Path:
        """Where a writer writes the set's file ``rel`` (e.g. "report.pdf", "plots/shaft.pdf"):
        its place in the staging folder (parents made)."""
        if self.state != "open":
            raise RuntimeError(f"output set of {self.folder} is {self.state}, not open")
        p = self.staging / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        return p

    def final(self, rel) -> Path:
        """Where the file ``rel`` is once the set is committed."""
        return self.folder / rel

    def staged(self) -> list[str]:
        """The staged files (relative POSIX paths), the record excluded, sorted. Entries whose
        name starts with "." at the staging folder's top are scratch space, not the set's."""
        out = []
        for root, dirs, names in os.walk(self.staging):
            if Path(root) == self.staging:
                dirs[:] = [d for d in dirs if not d.startswith(".")]
                names = [n for n in names if not n.startswith(".")]
            for n in names:
                rel = (Path(root) / n).relative_to(self.staging).as_posix()
                if rel != self.record:
                    out.append(rel)
        return sorted(out)

    def manifest(self) -> dict:
        """{rel: {"bytes", "sha256"}} of every staged file: the record's ``run.files``."""
        return {
            rel: {"bytes": (self.staging / rel).stat().st_size, "sha256": sha256_of(self.staging / rel)}
            for rel in self.staged()
        }

    # -- publishing
    def commit(self, record: str | bytes) -> list[Path]:
        """Publish the staged files and then ``record`` as the set's record (module doc, steps
        1-4); returns the final paths. Signals are held during the renames."""
        self.path(self.record).write_bytes(record.encode() if isinstance(record, str) else record)
        checkpoint("commit:begin")
        new = self.staged()
        with critical(), self._mutex:
            if self.state != "open":
                raise RuntimeError(f"output set of {self.folder} is {self.state}, not open")
            previous = self.previous_files()
            rec, aside = self.final(self.record), self.final(PREVIOUS + self.record)
            if rec.exists():
                os.replace(rec, aside)
            checkpoint("commit:record-removed")
            for rel in new:
                dest = self.final(rel)
                dest.parent.mkdir(parents=True, exist_ok=True)
                os.replace(self.staging / rel, dest)
            for rel in sorted(set(previous) - set(new)):
                self._remove_old(rel)
            checkpoint("commit:before-record")
            os.replace(self.staging / self.record, rec)
            aside.unlink(missing_ok=True)
            self.state = "committed"
        shutil.rmtree(self.staging, ignore_errors=True)
        self._release()
        return [self.final(rel) for rel in new] + [rec]

    def previous_files(self) -> list[str]:
        """The files the folder's record lists (``run.files``), with those of a record a killed
        commit moved aside; for a record without that block the ``legacy`` patterns' matches;
        only paths inside the folder."""
        listed: list[str] = []
        for rec in (self.final(self.record), self.final(PREVIOUS + self.record)):
            if not rec.exists():
                continue
            files = None
            try:
                data = json.loads(rec.read_text())
                files = data.get("run", {}).get("files") if isinstance(data, dict) else None
            except (OSError, ValueError, AttributeError):
                pass
            if isinstance(files, dict):
                listed += list(files)
            else:
                listed += [
                    p.relative_to(self.folder).as_posix()
                    for pat in self.legacy
                    for p in self.folder.glob(pat)
                    if p.is_file()
                ]
        return [rel for rel in dict.fromkeys(listed) if self._inside(rel)]

    def _inside(self, rel: str) -> bool:
        """A path of the folder's own (not the record, the lock or a staging folder; no '..')."""
        parts = Path(rel).parts
        if not parts or Path(rel).is_absolute() or ".." in parts or rel in (self.record, LOCK, PREVIOUS + self.record):
            return False
        return not parts[0].startswith(STAGING)

    def _remove_old(self, rel: str) -> None:
        p = self.final(rel)
        if p.is_file() and not p.is_symlink():
            p.unlink()
        parent = p.parent
        while parent != self.folder and parent.is_dir() and not any(parent.iterdir()):
            parent.rmdir()
            parent = parent.parent


def verify(folder, record: str = "results.json") -> list[str]:
    """What is wrong with the set in ``folder``: [] when ``record`` is absent (no set) or lists
    only files that are there with their recorded size and SHA-256; else one line per file that
    differs or is missing.

    >>> import tempfile
    >>> verify(tempfile.mkdtemp())
    []
    """
    folder = Path(folder)
    rec = folder / record
    if not rec.exists():
        return []
    try:
        files = json.loads(rec.read_text())["run"]["files"]
    except (OSError, ValueError, KeyError, TypeError):
        return [f"{rec}: no run.files block"]
    bad = []
    for rel, want in files.items():
        p = folder / rel
        if not p.is_file():
            bad.append(f"{rel}: missing")
        elif p.stat().st_size != want.get("bytes") or sha256_of(p) != want.get("sha256"):
            bad.append(f"{rel}: not the file the record lists")
    return bad
