"""Work spread over forked processes that stop at once on SIGINT / SIGTERM: the sweep's grid
lines and the batch fit's trials.

:func:`interrupts` records the signals instead of raising, so the caller's loop can stop the
processes and keep what it already wrote; :func:`forked_map` yields results as they complete
and kills its processes when a signal was caught, when the caller stops, or when one of them
dies.  A worker process dies with its parent (Linux ``PR_SET_PDEATHSIG``), so ``kill -9`` of
the main process leaves nothing running.
"""

from __future__ import annotations

import contextlib
import os
import queue
import signal
import threading
from multiprocessing import get_context

from ..model.parameters import ParameterError

#: How often a waiting loop wakes to notice a signal or a lost process (s).
POLL_S = 0.25


@contextlib.contextmanager
def interrupts():
    """Record SIGINT / SIGTERM in the yielded list instead of raising (main thread only), so
    the loop can stop the workers and keep what was written; the old handlers come back after."""
    caught: list[int] = []
    if threading.current_thread() is not threading.main_thread():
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


def _worker(function, tasks, results, streams) -> None:
    """A worker process: apply ``function`` to items from ``tasks`` until the None sentinel,
    sending (False, result) for each result and (True, None) when an item is finished."""
    die_with_parent()
    while (item := tasks.get()) is not None:
        for result in _results(function, item, streams):
            results.put((False, result))
        results.put((True, None))


def forked_map(function, items, workers, caught, name: str, *, streams: bool = False):
    """Yield ``function(item)`` for every item, in the order they complete, on ``workers``
    forked processes (default: all cores; one: in this process); with ``streams``,
    ``function(item)`` is an iterator and each of its values is yielded as it comes.  Stops at
    once when ``caught`` (signals) is non-empty: the processes are killed and whatever they
    were computing is dropped.  A process that dies is an error naming the ``name`` ("sweep",
    "batch") whose finished results the caller kept."""
    if not items:
        return
    workers = min(workers or os.cpu_count() or 1, len(items))
    if workers == 1:
        for item in items:
            if caught:
                return
            for result in _results(function, item, streams):
                yield result
                if caught:
                    return
        return
    context = get_context("fork")
    tasks, results = context.Queue(), context.Queue()
    for item in items:
        tasks.put(item)
    for _ in range(workers):
        tasks.put(None)
    processes = [
        context.Process(target=_worker, args=(function, tasks, results, streams), daemon=True)
        for _ in range(workers)
    ]
    for process in processes:
        process.start()
    try:
        finished = 0
        while finished < len(items):
            if caught:
                return
            try:
                item_done, result = results.get(timeout=POLL_S)
            except queue.Empty:
                lost = [p for p in processes if p.exitcode not in (None, 0)]
                if lost and not caught:
                    raise ParameterError(
                        f"a {name} process died (exit code {lost[0].exitcode}); the rows "
                        "finished so far are kept: run the same command to resume"
                    ) from None
                continue
            if item_done:
                finished += 1
            else:
                yield result
    finally:
        for process in processes:
            if process.is_alive():
                process.kill()
        for process in processes:
            process.join()
        for q in (tasks, results):
            q.cancel_join_thread()
            q.close()
