"""Work spread over forked processes that stop at once on SIGINT / SIGTERM: the sweep's grid
lines and the batch fit's trials.

:func:`interrupts` records the signals instead of raising, so the caller's loop can stop the
processes and keep what it already wrote; :func:`forked_map` yields results as they complete
and kills its processes when a signal was caught or when the caller stops; a process that
dies (or, in a batch, runs past its time limit) is reported with the item it was on.  A worker
process dies with its parent (Linux ``PR_SET_PDEATHSIG``), so ``kill -9`` of the main process
leaves nothing running.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
import time
from multiprocessing import get_context
from multiprocessing.connection import wait

from ..model.parameters import ParameterError

#: How often a waiting loop wakes to notice a signal or a lost process (s).
POLL_S = 0.25


@contextlib.contextmanager
def interrupts():
    """Record SIGINT / SIGTERM in the yielded list instead of raising (main thread only), so
    the loop can stop the workers and keep what was written; the old handlers come back after.
    Where both are ignored (a worker process), they stay ignored and nothing is recorded."""
    caught: list[int] = []
    ignored = all(signal.getsignal(s) is signal.SIG_IGN for s in (signal.SIGINT, signal.SIGTERM))
    if threading.current_thread() is not threading.main_thread() or ignored:
        # a worker that leaves the signals to its main process (die_with_parent) keeps doing
        # so in nested work: a batch trial's grid sweep must not turn Ctrl-C into its own stop
        yield caught
        return

    def handler(signum, _frame):
        caught.append(signum)

    previous = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield caught
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def die_with_parent() -> None:
    """In a worker process: be killed when the main process dies (Linux PR_SET_PDEATHSIG),
    and leave SIGINT / SIGTERM to the main process, which stops us."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # not Linux: the parent still terminates the pool
        pass
    if os.getppid() == 1:  # the parent died before prctl took effect
        os._exit(1)


def _results(function, item, streams: bool):
    """The results of one item: ``function(item)``, or each value it yields if ``streams``."""
    return function(item) if streams else (function(item),)


def _worker(function, items, connection, streams) -> None:
    """A worker process: apply ``function`` to the items whose indices arrive on
    ``connection``, sending (False, result) for each result and (True, None) when an item is
    finished."""
    die_with_parent()
    while True:
        for result in _results(function, items[connection.recv()], streams):
            connection.send((False, result))
        connection.send((True, None))


def _death(process) -> str:
    """Why a worker process ended (joined)."""
    code = process.exitcode
    if code is not None and code < 0:
        return f"worker killed by signal {-code} ({signal.Signals(-code).name})"
    return f"worker exited with status {code}"


def forked_map(
    function,
    items,
    workers,
    caught,
    name: str,
    *,
    streams: bool = False,
    lost=None,
    time_limit: float | None = None,
):
    """Yield ``function(item)`` for every item, in the order they complete, on ``workers``
    forked processes (default: all cores; one: in this process, unless ``lost`` is given);
    with ``streams``, ``function(item)`` is an iterator and each of its values is yielded as
    it comes.  Stops at once when ``caught`` (signals) is non-empty: the processes are killed
    and whatever they were computing is dropped.

    Each process is handed one item at a time, so the item of a process that dies is known.
    With ``lost``, a function (item, reason) -> result, that item's result is ``lost(item,
    reason)`` (reason: "worker killed by signal 9 (SIGKILL)", or the ``time_limit`` in
    seconds an item ran past, when its process is killed), a new process takes its place and
    the others go on; without it, a process that dies is an error naming the ``name``
    ("sweep") whose finished results the caller kept."""
    if not items:
        return
    if time_limit is not None and lost is None:
        raise ValueError("a time limit needs lost() for the items that run past it")
    workers = min(workers or os.cpu_count() or 1, len(items))
    if workers == 1 and lost is None:
        for item in items:
            if caught:
                return
            for result in _results(function, item, streams):
                yield result
                if caught:
                    return
        return
    context = get_context("fork")
    todo = list(range(len(items)))[::-1]  # the next item last
    busy = {}  # connection -> (process, item index, start time s)

    def hire():
        """A new process, given the next item."""
        here, there = context.Pipe()
        process = context.Process(
            target=_worker, args=(function, items, there, streams), daemon=True
        )
        process.start()
        there.close()
        busy[here] = (process, todo.pop(), time.monotonic())
        here.send(busy[here][1])

    def fire(connection):
        """Stop the process of ``connection`` (it may have died); returns it."""
        process = busy.pop(connection)[0]
        if process.is_alive():
            process.kill()
        process.join()
        connection.close()
        return process

    try:
        for _ in range(workers):
            hire()
        while busy:
            if caught:
                return
            for connection in wait(list(busy), timeout=POLL_S):
                index = busy[connection][1]
                try:
                    item_done, result = connection.recv()
                except (EOFError, OSError):  # its process died on this item
                    reason = _death(fire(connection))
                    if lost is None:
                        raise ParameterError(
                            f"a {name} process died ({reason}); the rows finished so far "
                            "are kept: run the same command to resume"
                        ) from None
                    yield lost(items[index], reason)
                    if todo:
                        hire()
                    continue
                if not item_done:
                    yield result
                elif todo:
                    busy[connection] = (busy[connection][0], todo[-1], time.monotonic())
                    connection.send(todo.pop())
                else:
                    fire(connection)
            now = time.monotonic()
            for connection, (_, index, started) in list(busy.items()):
                if time_limit is not None and now - started > time_limit:
                    fire(connection)
                    yield lost(items[index], f"stopped after the {time_limit:g} s time limit")
                    if todo:
                        hire()
    finally:
        for connection in list(busy):
            fire(connection)
