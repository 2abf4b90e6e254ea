"""The ``rollerwalk`` command: ``rollerwalk COMMAND [options]``, one of :data:`COMMANDS`.

Each subcommand is the ``main`` of the module :data:`COMMANDS` names in this package
(``rollerwalk shoot --help`` is ``python -m rollerwalk.shoot --help``).
"""

from __future__ import annotations

import importlib
import sys

from .. import __version__
from .process import EXIT_USAGE, run_command

#: Subcommand -> (module of rollerwalk.cli, one-line description).
COMMANDS = {
    "shoot": ("shoot", "solve one periodic gait and print its measures and stability"),
    "sweep": ("sweep", "map limit cycles over a grid of parameters (parallel, resumable)"),
    "atlas": ("atlas", "an atlas: a grid's gaits as Parquet (K, Theta) planes (resumable)"),
    "continue": ("branch", "follow a gait family in one parameter, with its folds and flips"),
    "boundary": (
        "boundary",
        "trace a stability boundary (flip, +1, Neimark-Sacker) in two parameters",
    ),
    "fit": ("fit", "fit the model to measured walking (C3D, force table, averaged CSV)"),
    "figures": ("figures", "regenerate the paper's figures, our maps and docs/results.md"),
    "explore": ("explore", "explore the model in the browser: sliders, live gait and stability"),
    "compile": ("compile", "compile every numerical kernel now (a first run's half minute or so)"),
}


def usage() -> str:
    width = max(map(len, COMMANDS))
    lines = [
        "usage: rollerwalk {" + ",".join(COMMANDS) + "} [options]",
        "",
        "The roller-foot spring-mass walking model (J Biomech Eng 2009, 131:011013).",
        "",
        "commands:",
    ]
    lines += [f"  {name:<{width}}  {text}" for name, (_, text) in COMMANDS.items()]
    lines += ["", "rollerwalk COMMAND --help shows the options of one command."]
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(usage(), file=sys.stdout if argv else sys.stderr)  # no command: a usage error
        return 0 if argv else EXIT_USAGE
    if argv[0] == "--version":
        print(f"rollerwalk {__version__}")
        return 0
    if argv[0] not in COMMANDS:
        print(
            f"rollerwalk: error: unknown command {argv[0]!r} (choose from {', '.join(COMMANDS)})",
            file=sys.stderr,
        )
        return EXIT_USAGE
    module = importlib.import_module(f"rollerwalk.cli.{COMMANDS[argv[0]][0]}")
    return module.main(argv[1:], prog=f"rollerwalk {argv[0]}")


def run() -> None:
    """Console-script entry point: :func:`main` under the process handling of
    :func:`~rollerwalk.cli.process.run_command` (this module and the package import only the
    standard library, so that handling is in place before a command's heavy imports)."""
    command = sys.argv[1] if len(sys.argv) > 1 and sys.argv[1] in COMMANDS else None
    run_command(main, "rollerwalk" + (f" {command}" if command else ""))


if __name__ == "__main__":
    run()
