"""What every command line shares: a parser that reports a user mistake in one line (exit 2),
number parsing, exit codes, and an exit that skips the interpreter's final collection."""

from __future__ import annotations

import argparse
import gc
import json
import math
import sys

EXIT_OK, EXIT_NO_GAIT, EXIT_USAGE = 0, 1, 2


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
