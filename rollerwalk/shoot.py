"""``python -m rollerwalk.shoot`` and the ``rollerwalk-shoot`` script: the command line of
:mod:`rollerwalk.cli.shoot`."""


def run() -> None:
    """Console-script entry point (``rollerwalk-shoot``)."""
    from .cli.process import run_module

    run_module("shoot")


if __name__ == "__main__":
    run()
