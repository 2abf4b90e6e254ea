"""``python -m rollerwalk.fit``: the command line of :mod:`rollerwalk.cli.fit`."""

if __name__ == "__main__":
    from .cli.process import run_module

    run_module("fit")
