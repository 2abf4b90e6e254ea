"""``python -m rollerwalk.explore``: the explorer's server (see rollerwalk.cli.explore)."""

from ..cli.common import exit_cli
from ..cli.explore import main

if __name__ == "__main__":
    exit_cli(main())
