"""``python -m rollerwalk.shoot``: the command line of :mod:`rollerwalk.cli.shoot`."""

from .cli.shoot import main

if __name__ == "__main__":
    from .cli.common import exit_cli

    exit_cli(main())
