"""Explore the model in the browser: sliders for every parameter, the gait re-solved live.

    python -m rollerwalk.explore --port 5006     # then open http://127.0.0.1:5006

Serves on 127.0.0.1 only (``--address`` to change), prints the URL and opens no browser
unless ``--open``.  Inputs outside their bounds are refused on the page, and every solve runs
in a worker process under a wall-time cap (rollerwalk.explore.work), so no request can stall
the others.  ``--data`` shows a measured data set (C3D, force table or averaged CSV, as
``fit`` reads them) beside the model's walking forces; by default the repository's GATK
trial when it is there.  ``--atlas DIR`` shows the (K, Theta) map of the inputs from an atlas
(``rollerwalk atlas``) when it holds that plane, instead of computing it.  Ctrl-C or SIGTERM
stops the server.  Exit status: 0 stopped, 2 bad input.
"""

from __future__ import annotations

import argparse
import logging
import re
import signal
import sys

from ..data.shipped import EXPLORER_DEFAULT
from .common import EXIT_OK, EXIT_USAGE, Parser, number

#: The measured trial shown by default (in a clone of the repository): its file, its
#: subject's body mass (kg) and treadmill speed (m/s), as `make figures` uses them.
DEFAULT_DATA = (EXPLORER_DEFAULT.file, EXPLORER_DEFAULT.mass, EXPLORER_DEFAULT.speed)


_OPTION = re.compile(r"--(mass|speed)\b")


def build_parser(prog: str = "python -m rollerwalk.explore") -> argparse.ArgumentParser:
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add = parser.add_argument
    add("--port", type=int, default=5006, help="TCP port (default 5006)")
    add("--address", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    add("--open", action="store_true", help="open the page in the default browser")
    add("--data", metavar="PATH", help="measured walking shown beside the model's forces")
    add("--data-mass", type=number, help="body mass of --data (kg), when the file lacks it")
    add("--data-speed", type=number, help="walking speed of --data (m/s), when the file lacks it")
    add("--no-data", action="store_true", help="show no measured data")
    add(
        "--atlas",
        metavar="DIR",
        help="an atlas (rollerwalk atlas --out DIR): the map of a plane it holds is read from it",
    )
    return parser


def _human(args, parser):
    from ..data.inputs import DataError
    from ..data.loader import load

    if args.no_data:
        return None
    if args.data:
        try:
            return load(args.data, args.data_mass, args.data_speed)
        except (DataError, OSError) as error:
            # the loader names fit's options; here they are --data-mass / --data-speed
            parser.error("cannot use --data: " + _OPTION.sub(r"--data-\1", str(error)))
    path, mass, speed = DEFAULT_DATA
    if not path.is_file():
        return None
    try:
        return load(path, mass, speed)
    except (DataError, OSError):
        return None


def _atlas(args, parser):
    """The atlas of --atlas, opened (a bad folder: one line, exit 2), or None."""
    if args.atlas is None:
        return None
    from ..model.parameters import ParameterError
    from ..solve.atlas_reader import open_atlas

    try:
        return open_atlas(args.atlas)
    except ParameterError as error:
        parser.error(f"--atlas: {error}")


def _quiet_closed_tabs(loop):
    """A tab closed with messages on their way: tornado reports each failed write as an
    unretrieved task exception; those are expected, every other error is still printed."""
    from tornado.iostream import StreamClosedError
    from tornado.websocket import WebSocketClosedError

    def handler(loop, context):
        if not isinstance(context.get("exception"), (StreamClosedError, WebSocketClosedError)):
            loop.default_exception_handler(context)

    loop.set_exception_handler(handler)


def main(argv=None, prog: str = "python -m rollerwalk.explore") -> int:
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    if not 0 < args.port < 65536:
        parser.error(f"--port must be in 1-65535, got {args.port}")
    if not args.address.strip():
        parser.error("--address is empty (give a host name or IP address, e.g. 127.0.0.1)")
    human = _human(args, parser)
    atlas = _atlas(args, parser)
    try:
        import panel as pn
    except ImportError:
        print(
            f"{parser.prog}: error: the explorer needs Panel: pip install 'rollerwalk[explore]'",
            file=sys.stderr,
        )
        return EXIT_USAGE
    from ..explore.app import build_page, start_workers, stop_workers

    def page():
        return build_page(human, atlas)

    pn.config.global_loading_spinner = True  # not a blank page while the first one is built
    # a tab closed while its page updates: Bokeh logs each dropped message; nothing is wrong
    logging.getLogger("bokeh.server.views.ws").setLevel(logging.ERROR)
    origins = [f"{args.address}:{args.port}", f"localhost:{args.port}", f"127.0.0.1:{args.port}"]
    try:
        server = pn.serve(
            {"/": page},
            port=args.port,
            address=args.address,
            websocket_origin=origins,
            show=False,
            start=False,
            title="rollerwalk explorer",
            print=False,
            # a closed tab's session (its timers, its references) goes within a few seconds
            check_unused_sessions=1000,
            unused_session_lifetime=2000,
        )
    except OSError as error:
        print(
            f"{parser.prog}: error: cannot serve on {args.address}:{args.port}: {error}",
            file=sys.stderr,
        )
        return EXIT_USAGE
    url = f"http://{args.address}:{args.port}/"
    print(f"rollerwalk explorer at {url} (Ctrl-C stops it)", flush=True)
    if args.open:
        import webbrowser

        webbrowser.open(url)

    _quiet_closed_tabs(server.io_loop.asyncio_loop)

    def stop(_signum, _frame):
        raise KeyboardInterrupt  # SIGTERM stops the server as Ctrl-C does

    signal.signal(signal.SIGTERM, stop)
    start_workers()
    try:
        server.start()
        server.io_loop.start()
    except KeyboardInterrupt:
        pass
    finally:
        stop_workers()
    print("stopped", file=sys.stderr)
    return EXIT_OK


if __name__ == "__main__":
    from .common import exit_cli

    exit_cli(main())
