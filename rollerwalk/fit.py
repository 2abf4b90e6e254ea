"""``python -m rollerwalk.fit``: the command line of :mod:`rollerwalk.cli.fit`."""

from .cli.fit import main

if __name__ == "__main__":
    from .cli.common import exit_cli

    exit_cli(main())
