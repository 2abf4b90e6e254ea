"""``python -m rollerwalk.sweep``: the command line of :mod:`rollerwalk.cli.sweep`."""

from .cli.sweep import main

if __name__ == "__main__":
    from .cli.common import exit_cli

    exit_cli(main())
