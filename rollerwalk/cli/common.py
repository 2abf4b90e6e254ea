"""What every command line shares: a parser that reports a user mistake in one line (exit 2),
and number and output-path checks.  The process around a command (Ctrl-C, a closed stdout,
the exit codes) is :mod:`rollerwalk.cli.process`; strict JSON is
:mod:`rollerwalk.solve.json_output`."""

from __future__ import annotations

import argparse
import math
import os
from pathlib import Path

from ..generated.layout import INTEGRATOR_NAMES
from .process import EXIT_NO_GAIT as EXIT_NO_GAIT
from .process import EXIT_OK as EXIT_OK
from .process import EXIT_USAGE
from .process import exit_cli as exit_cli


class Parser(argparse.ArgumentParser):
    """argparse that reports a user mistake in one line and exits with status 2, with the
    ``--integrator`` every command takes (it sets the process's integrator, and its worker
    processes', solve/integration.py)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.add_argument(
            "--integrator",
            choices=INTEGRATOR_NAMES,
            default=None,
            help="the phase integrator: dop853 (default) or taylor (the Taylor series "
            "generated from the model; its tolerance is the relative tolerance)",
        )

    def error(self, message):
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")

    def parse_args(self, args=None, namespace=None):
        parsed = super().parse_args(args, namespace)
        if parsed.integrator is not None:
            from ..solve.integration import ENVIRONMENT

            os.environ[ENVIRONMENT] = parsed.integrator
        return parsed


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
