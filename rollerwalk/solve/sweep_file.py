"""The sweep's output file as a contract: what it holds, who may write it, and how to resume.

A sweep writes ``OUT`` (CSV, one row per grid point, streamed as lines finish) and beside it
``OUT.meta.json``, which records the format version, the columns, every axis and parameter of
the grid (mass, height, gravity, rtol, the variant parameters).  A resume checks that record
and refuses a mismatch; an existing file without one is not a rollerwalk sweep and is never
touched.  While a sweep runs it holds an OS lock (``flock``) on ``OUT.lock``: a second writer is
refused, and the lock of a killed process is released by the kernel, so it never blocks a
resume.

Why CSV and not SQLite: one append per finished line, flushed to the kernel at once (so a kill,
even ``kill -9``, loses at most the torn last line, removed on resume) and fsync'd at most every
FSYNC_INTERVAL_S seconds and at the end (what only a power loss or an OS crash could take), is
read by pandas and any tool without a driver, and the sidecar makes the file self-describing;
SQLite would add transactions the append-only pattern does not need.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import stat
import time
from pathlib import Path

from ..model.parameters import ParameterError

FORMAT_VERSION = 2
#: Longest time (s) between fsyncs of the table while a sweep runs: each line is flushed to the
#: kernel as it finishes, which is all a killed process needs; an fsync per line cost 5-8 % of
#: a one-worker map (issue 13), one per interval bounds what a power loss could take.
FSYNC_INTERVAL_S = 2.0


class SweepFileError(ParameterError):
    """The output file cannot be used for this sweep (the message says why, in one line)."""


def meta_path(out: Path) -> Path:
    return out.with_name(out.name + ".meta.json")


def lock_path(out: Path) -> Path:
    return out.with_name(out.name + ".lock")


def describe(grid, columns) -> dict:
    """The record a resume must match: format, columns, axes and parameters."""
    from .sweep import AXES

    return dict(
        format="rollerwalk sweep",
        version=FORMAT_VERSION,
        columns=list(columns),
        axes={axis: list(values) for axis, values in zip(AXES, grid.axes_values)},
        parameters=dict(
            mass=grid.mass, height=grid.height, gravity=grid.gravity, rtol=grid.rtol, gait=grid.gait
        ),
    )


def complete_lines(path: Path) -> list[str]:
    """The lines of an append-only table, after cutting a torn last line (a process killed
    mid-write) off the file itself."""
    data = Path(path).read_bytes()
    if data and not data.endswith(b"\n"):
        data = data[: data.rfind(b"\n") + 1]
        with open(path, "r+b") as handle:
            handle.truncate(len(data))
    return data.decode(errors="replace").splitlines()


def _shown(value):
    return f"{len(value)} values" if isinstance(value, list) and len(value) > 3 else value


def _differences(old: dict, new: dict, prefix="") -> list[str]:
    out = []
    for key in sorted(set(old) | set(new)):
        a, b = old.get(key), new.get(key)
        if isinstance(a, dict) and isinstance(b, dict):
            out += _differences(a, b, f"{prefix}{key}.")
        elif a != b:
            out.append(f"{prefix}{key} {_shown(a)} -> {_shown(b)}")
    return out


def _check_regular(path: Path) -> None:
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        return
    if not stat.S_ISREG(mode):
        raise SweepFileError(f"{path} exists and is not a regular file; choose another --out")


class SweepFile:
    """Open (or create) the output for ``grid``: lock, check or write the record, and return
    the indices already done.  Use as a context manager; rows are appended with :meth:`write`."""

    def __init__(self, out: Path, grid, columns):
        self.out, self.columns = Path(out), list(columns)
        self.record = describe(grid, columns)
        self._lock = None
        self._handle = None
        self.done: set[int] = set()

    def __enter__(self):
        out = self.out
        _check_regular(out)
        self._lock = os.open(lock_path(out), os.O_CREAT | os.O_RDWR, 0o644)
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(self._lock)
            self._lock = None
            raise SweepFileError(
                f"{out} is being written by another sweep right now (lock {lock_path(out).name}); "
                "wait for it to finish or choose another --out"
            ) from None
        try:
            self._open()
        except BaseException:
            self._release()
            raise
        return self

    def _open(self) -> None:
        out, meta = self.out, meta_path(self.out)
        existing = out.exists() and out.stat().st_size > 0
        if existing:
            if not meta.exists():
                raise SweepFileError(
                    f"{out} exists and is not a rollerwalk sweep (no {meta.name}); it was left "
                    "untouched: choose another --out"
                )
            try:
                old = json.loads(meta.read_text())
            except (OSError, ValueError):
                raise SweepFileError(
                    f"{meta} is not a readable sweep record; {out} was left untouched"
                ) from None
            differences = _differences(old, self.record)
            if differences:
                shown = "; ".join(differences[:3])
                raise SweepFileError(
                    f"{out} holds a sweep of another grid or parameters ({shown}); it was left "
                    "untouched: resume with the same options or choose another --out"
                )
            self.done = self._finished()
        else:
            temporary = meta.with_name(meta.name + ".tmp")
            temporary.write_text(json.dumps(self.record, indent=1) + "\n")
            os.replace(temporary, meta)
        self._handle = open(out, "a", newline="")
        self._synced = time.monotonic()
        if not existing:
            self.write(",".join(self.columns) + "\n")

    def _finished(self) -> set[int]:
        """Indices already in the file; a torn last line (from a kill) is removed."""
        lines = complete_lines(self.out)
        if not lines or lines[0].split(",") != self.columns:
            raise SweepFileError(
                f"{self.out} exists but its header is not a rollerwalk sweep "
                "table's; it was left untouched"
            )
        return {int(line.split(",", 1)[0]) for line in lines[1:] if line}

    def write(self, text: str) -> None:
        """Append rows and hand them to the kernel (a kill after this loses none of them);
        fsync when FSYNC_INTERVAL_S has passed since the last one."""
        try:
            self._handle.write(text)
            self._handle.flush()
            if time.monotonic() - self._synced >= FSYNC_INTERVAL_S:
                self._sync()
        except OSError as error:
            reason = "the disk is full" if error.errno == errno.ENOSPC else error.strerror
            raise SweepFileError(
                f"cannot write {self.out}: {reason}; the rows written before are kept: free "
                "space and run the same command to resume"
            ) from None

    def _sync(self) -> None:
        os.fsync(self._handle.fileno())
        self._synced = time.monotonic()

    def _release(self) -> None:
        if self._handle is not None:
            try:
                self._sync()
                self._handle.close()
            except OSError:
                pass
            self._handle = None
        if self._lock is not None:
            os.close(self._lock)  # closing releases the flock
            self._lock = None

    def __exit__(self, *exc):
        self._release()
        return False
