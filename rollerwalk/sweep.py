"""``python -m rollerwalk.sweep``: the command line of :mod:`rollerwalk.cli.sweep`."""

if __name__ == "__main__":
    from .cli.process import run_module

    run_module("sweep")
