"""``python -m rollerwalk COMMAND``: the ``rollerwalk`` command."""

from .cli.main import run

run()
