"""``python -m rollerwalk COMMAND``: the ``rollerwalk`` command."""

from .cli.main import run

if __name__ == "__main__":
    run()
