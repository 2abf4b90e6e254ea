"""The process around a command: Ctrl-C and a closed or full stdout end it in one line (or
silently), with the conventional status, never a traceback; exit codes; an exit that skips the
interpreter's final collection.

This module imports only what the interpreter has loaded at its start, so that
:func:`run_command` is in place a few milliseconds into a run, before the command imports
argparse, numpy, numba or matplotlib (a second or more of a run's start).
"""

from __future__ import annotations

import gc
import importlib
import os
import signal
import sys
import warnings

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


def exit_cli(status: int):
    """sys.exit(status) without the interpreter's last full garbage collection.

    numba's type and target registries stay alive to the end of a run, and the collection
    over them at interpreter shutdown took ~0.3 s of a ~1 s CLI run here.  Frozen objects are
    still freed by reference counting; only reference cycles are left to the OS at exit."""
    gc.freeze()
    sys.exit(status)
