"""What every command line shares: the process around a command (Ctrl-C and a closed stdout
end it in one line, never a traceback), a parser that reports a user mistake in one line
(exit 2), number and output-path checks, exit codes, and an exit that skips the interpreter's
final collection.

This module imports only the standard library: :func:`run_command` is in place before a
command imports numpy, numba or matplotlib (a second or more of a run's start).
"""

from __future__ import annotations

import argparse
import gc
import importlib
import json
import math
import os
import signal
import sys
import warnings
from pathlib import Path

EXIT_OK, EXIT_NO_GAIT, EXIT_USAGE = 0, 1, 2
#: What :func:`warnings.showwarning` takes of a held warning.
WARNING_FIELDS = ("message", "category", "filename", "lineno")
#: Stopped by Ctrl-C; the reader of stdout went away (128 + the signal, as a shell reports a
#: tool killed by it).
EXIT_INTERRUPTED, EXIT_PIPE = 128 + signal.SIGINT, 128 + signal.SIGPIPE


def run_command(main, prog: str):
    """Run ``main()`` (a command; it returns the exit status) as the whole process and exit.

    Installed before the command's heavy imports, so that at any moment: Ctrl-C ends the run
    with one line and status 130 (a command that stops cleaner, e.g. a sweep keeping its rows,
    catches it first); a closed stdout (``| head``, ``| true``) ends it silently with status
    141; a stdout that cannot be written (``> /dev/full``) ends it with one line, status 2.
    Python warnings are held to the end and shown only when the command succeeded or found
    no gait (0, 1): a refused or interrupted run prints its one line alone."""
    if sys.stdout is not None:  # None: started with stdout closed, print() does nothing
        sys.stdout = _Stdout(sys.stdout)
    try:
        with warnings.catch_warnings(record=True) as held:
            try:
                status = main()
            except SystemExit as done:  # argparse: --help, a usage error
                status = done.code
        if status in (EXIT_OK, EXIT_NO_GAIT):  # else the one line says it all
            for warning in held:
                warnings.showwarning(*(getattr(warning, k) for k in WARNING_FIELDS))
        if sys.stdout is not None:
            sys.stdout.flush()
    except KeyboardInterrupt:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C: no traceback either
        _say(f"{prog}: interrupted")
        status = EXIT_INTERRUPTED
    except StdoutError as failed:
        error = failed.__cause__
        if isinstance(error, BrokenPipeError):
            status = EXIT_PIPE
        else:
            _say(f"{prog}: error: cannot write to standard output: {error.strerror or error}")
            status = EXIT_USAGE
        # what is still buffered goes nowhere, not into a traceback at the interpreter's exit
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    exit_cli(status)


def run_module(command: str):
    """``python -m rollerwalk.<command>``: that command's ``main`` under :func:`run_command`."""
    prog = f"python -m rollerwalk.{command}"
    run_command(lambda: importlib.import_module(f"rollerwalk.cli.{command}").main(), prog)


class StdoutError(Exception):
    """Writing the standard output failed (its ``__cause__``: the OSError); not an OSError, so
    that a command's handling of its own files does not report it as theirs."""


class _Stdout:
    """``sys.stdout`` whose write errors are :class:`StdoutError`."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text):
        try:
            return self._stream.write(text)
        except OSError as error:
            raise StdoutError() from error

    def flush(self):
        try:
            self._stream.flush()
        except OSError as error:
            raise StdoutError() from error

    def __getattr__(self, name):
        return getattr(self._stream, name)


def _say(line: str) -> None:
    try:
        print(line, file=sys.stderr, flush=True)
    except OSError:  # stderr closed too: the status says it
        pass


class Parser(argparse.ArgumentParser):
    """argparse that reports a user mistake in one line and exits with status 2."""

    def error(self, message):
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def exit_cli(status: int):
    """sys.exit(status) without the interpreter's last full garbage collection.

    numba's type and target registries stay alive to the end of a run, and the collection
    over them at interpreter shutdown took ~0.3 s of a ~1 s CLI run here.  Frozen objects are
    still freed by reference counting; only reference cycles are left to the OS at exit."""
    gc.freeze()
    sys.exit(status)


def number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite: {text!r}")
    return value


#: Image formats a figure can be written in (matplotlib's, by extension).
FIGURE_FORMATS = (".png", ".pdf", ".svg", ".jpg", ".jpeg", ".eps", ".ps", ".tif", ".tiff")


def writable_output(path, suffixes, option: str) -> Path:
    """``path`` (as typed) as the file an output will be written to exactly; refused before
    any work (a ParameterError naming ``option``) when it is empty, a folder, of a type not in
    ``suffixes``, or in a folder that is missing or not writable."""
    from ..model.parameters import ParameterError  # numpy: only once a command runs

    text = os.fspath(path)
    if not text.strip():
        raise ParameterError(f"{option}: empty path (give a file name, e.g. out{suffixes[0]})")
    path = Path(text)
    if path.is_dir():
        raise ParameterError(f"{option} {path}: is a folder (give a file name in it)")
    if path.suffix.lower() not in suffixes:
        raise ParameterError(
            f"{option} {path}: unknown file type {path.suffix or '(none)'!r} "
            f"(use {', '.join(suffixes)})"
        )
    folder = path.parent
    if not folder.is_dir():
        raise ParameterError(f"{option} {path}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise ParameterError(f"{option} {path}: not writable")
    return path


def strict_json(result: dict) -> str:
    """JSON that every parser accepts: a non-finite number (no gait was found, so e.g. the
    residual is infinite) becomes null, and ``not_finite`` says what it was and where."""
    replaced = {}

    def clean(value, path):
        if isinstance(value, float) and not math.isfinite(value):
            replaced[path] = repr(value)
            return None
        if isinstance(value, dict):
            return {k: clean(v, f"{path}.{k}" if path else k) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(v, f"{path}[{i}]") for i, v in enumerate(value)]
        return value

    cleaned = clean(result, "")
    if replaced:
        cleaned["not_finite"] = replaced
    return json.dumps(cleaned, indent=2, allow_nan=False)
