"""An append-only result table as a contract: the output of ``rollerwalk sweep`` and of batch
fits (``rollerwalk fit DIR --out``).

A run writes ``OUT`` (CSV, one row per finished item, streamed) and beside it
``OUT.meta.json``, the record of what the rows depend on: the format, its version, the columns
and every option that changes a row.  Opening the table for a run always goes in this order,
and nothing is written to an existing table before the last step:

1. an OS lock (``flock``) on ``OUT`` itself: a second writer is refused, and the lock of a
   killed process is released by the kernel, so it never blocks a resume;
2. the record: an existing table without one is not ours; a record that is not a JSON object,
   of another kind of table, or made with other options is refused, naming the difference;
3. the rows: the header must be the columns, and every complete row must have one cell per
   column and a key of its own that belongs to this run (:meth:`OutputTable.key`);
4. only then a torn last line (a process killed mid-write) is cut off.

Every refusal is one line (:class:`OutputTableError`, a :class:`ParameterError`) and leaves
``OUT`` byte for byte as it was.

Why CSV and not SQLite: one append per finished item, flushed to the kernel at once (so a
kill, even ``kill -9``, loses at most the torn last line) and fsync'd at most every
FSYNC_INTERVAL_S seconds and at the end (what only a power loss or an OS crash could take), is
read by pandas and any tool without a driver, and the record makes the file self-describing;
SQLite would add transactions the append-only pattern does not need.
"""

from __future__ import annotations

import csv
import errno
import fcntl
import json
import os
import stat
import time
from pathlib import Path

from ..model.parameters import ParameterError

#: Longest time (s) between fsyncs of the table while a run writes it: each row is flushed to
#: the kernel as it finishes, which is all a killed process needs; an fsync per row cost 5-8 %
#: of a one-worker map, one per interval bounds what a power loss could take.
FSYNC_INTERVAL_S = 2.0


class OutputTableError(ParameterError):
    """The output table cannot be used for this run (the message says why, in one line)."""


def meta_path(out: Path) -> Path:
    return out.with_name(out.name + ".meta.json")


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


def check_record(path: Path, record: dict, what: str, refuse) -> None:
    """Call ``refuse(why[, advice])`` (it raises) unless ``path`` holds a JSON object of
    ``record``'s format made with the same options; ``what`` names the run ("sweep")."""
    try:
        old = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        old = None
    if not isinstance(old, dict):
        refuse(f"has no readable record ({path.name} is not a JSON object)")
    if old.get("format") != record["format"]:
        refuse(f"holds a {old.get('format')!r} table, not a {record['format']!r}")
    differences = _differences(old, record)
    if differences:
        article = "an" if what[0] in "aeiou" else "a"
        refuse(
            f"holds {article} {what} made with other options ({'; '.join(differences[:3])})",
            "resume with the same options or choose another --out",
        )


class OutputTable:
    """Open (or create) the table ``out`` for a run described by ``record`` (a JSON-able dict
    with at least ``format``; its ``columns`` are set here) and find the keys already done.
    Use as a context manager; rows are appended with :meth:`write`.  Subclasses say what a
    row's key is (:meth:`key`) and name the run in messages (``what``)."""

    what = "table"

    def __init__(self, out, record: dict, columns):
        self.out, self.columns = Path(out), list(columns)
        # as it reads back from JSON (tuples become lists), so a resume compares like with like
        self.record = json.loads(json.dumps({**record, "columns": self.columns}))
        self._handle = None
        self.done: set = set()

    def key(self, row: list[str]):
        """The key of a complete row (one cell per column), unique in the table; raise
        ValueError, saying why, for a row that does not belong to this run."""
        return row[0]

    def __enter__(self):
        out = self.out
        try:
            if not stat.S_ISREG(out.stat().st_mode):
                raise OutputTableError(
                    f"{out} exists and is not a regular file; choose another --out"
                )
        except FileNotFoundError:
            pass
        self._handle = open(out, "a+b")  # creates a missing table; an existing one is not changed
        try:
            try:
                fcntl.flock(self._handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                raise OutputTableError(
                    f"{out} is being written by another {self.what} right now; it was left "
                    "untouched: wait for it to finish or choose another --out"
                ) from None
            self._open()
        except BaseException:
            self._handle.close()  # closing releases the flock
            self._handle = None
            raise
        return self

    def _open(self) -> None:
        self._synced = time.monotonic()
        size = os.fstat(self._handle.fileno()).st_size
        if size:
            self._check_record()
            self.done, complete = self._rows()
            if complete < size:  # the table is ours and every row sound: cut the torn line
                self._handle.truncate(complete)
            return
        meta = meta_path(self.out)
        temporary = meta.with_name(meta.name + ".tmp")
        temporary.write_text(json.dumps(self.record, indent=1) + "\n")
        os.replace(temporary, meta)
        self.write(",".join(self.columns) + "\n")

    def _refuse(self, why: str, advice: str = "choose another --out"):
        raise OutputTableError(f"{self.out} {why}; it was left untouched: {advice}")

    def _check_record(self) -> None:
        meta = meta_path(self.out)
        if not meta.exists():
            self._refuse(f"exists and is not a rollerwalk {self.what} table (no {meta.name})")
        check_record(meta, self.record, self.what, self._refuse)

    def _rows(self) -> tuple[set, int]:
        """(the keys of the complete rows, their length in bytes with the header's); a torn
        last line (no newline) is not read."""
        self._handle.seek(0)
        complete = 0

        def lines():
            nonlocal complete
            for raw in self._handle:
                if not raw.endswith(b"\n"):
                    return
                complete += len(raw)
                yield raw.decode()

        keys = set()
        try:
            rows = csv.reader(lines())
            if next(rows, None) != self.columns:
                self._refuse(f"exists but its header is not a rollerwalk {self.what} table's")
            for number, row in enumerate(rows, start=2):
                try:
                    if len(row) != len(self.columns):
                        raise ValueError(f"{len(row)} cells, not {len(self.columns)}")
                    key = self.key(row)
                    if key in keys:
                        raise ValueError(f"{key} appears twice")
                except ValueError as why:
                    self._refuse(f"line {number} is not a row of this {self.what} ({why})")
                keys.add(key)
        except (UnicodeDecodeError, csv.Error):
            self._refuse(f"is not a rollerwalk {self.what} table (not CSV text)")
        return keys, complete

    def write(self, text: str) -> None:
        """Append rows (CSV text) and hand them to the kernel (a kill after this loses none of
        them); fsync when FSYNC_INTERVAL_S has passed since the last one."""
        try:
            self._handle.write(text.encode())
            self._handle.flush()
            if time.monotonic() - self._synced >= FSYNC_INTERVAL_S:
                self._sync()
        except OSError as error:
            reason = "the disk is full" if error.errno == errno.ENOSPC else error.strerror
            raise OutputTableError(
                f"cannot write {self.out}: {reason}; the rows written before are kept: free "
                "space and run the same command to resume"
            ) from None

    def _sync(self) -> None:
        os.fsync(self._handle.fileno())
        self._synced = time.monotonic()

    def __exit__(self, *exc):
        if self._handle is not None:
            try:
                self._sync()
            except OSError:
                pass
            finally:
                self._handle.close()  # closing releases the flock
                self._handle = None
        return False
