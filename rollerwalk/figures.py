"""``python -m rollerwalk.figures``: the command line of :mod:`rollerwalk.cli.figures`."""

from .cli.figures import main

if __name__ == "__main__":
    from .cli.common import exit_cli

    exit_cli(main())
