"""``python -m rollerwalk.figures``: the command line of :mod:`rollerwalk.cli.figures`."""

if __name__ == "__main__":
    from .cli.process import run_module

    run_module("figures")
