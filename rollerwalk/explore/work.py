"""Bounded work for the explorer: every solve runs in a worker process under a wall-time cap,
so one slow or hostile request costs its own session a refusal, never the server's event
loop or another session's page.

Why processes: the compiled kernels hold the GIL while they run, so a solve in a thread of the
server would stall every session, and a running kernel cannot be stopped; a process can.  A
:class:`Lane` is a few long-lived workers (spawned once, kernels loaded once by a warm-up
solve); :meth:`Lane.call` hands a job to an idle worker and waits on its pipe, so only the
calling thread waits.  A job that outlives its cap has its worker killed and replaced and
raises :class:`WorkTimeout`; a job whose caller sets its ``cancel`` event is stopped the same
way within POLL_S and raises :class:`WorkCancelled`.
"""

from __future__ import annotations

import multiprocessing
import queue
import threading
import time

#: Wall-time cap of the warm-up solve a new worker runs before its first job (s): the first
#: run after a change of the sources compiles the kernels (about two minutes on 2 cores).
WARM_UP_S = 300.0
#: How often a cancellable job's caller looks at its cancel event (s).
POLL_S = 0.1


class WorkTimeout(Exception):
    """A job ran past its wall-time cap; its worker was killed."""

    def __init__(self, seconds: float):
        self.seconds = seconds
        super().__init__(f"stopped after {seconds:g} s (the wall-time cap)")


class WorkCancelled(Exception):
    """A job was cancelled by its caller; its worker was killed (or it never started)."""

    def __init__(self):
        super().__init__("cancelled")


class WorkerLost(Exception):
    """A worker process ended without answering (killed from outside, out of memory)."""


def _warm_up(progress=None):
    from .view import gait_view

    gait_view({})


def _serve(connection):
    """A worker's loop: (function, args, wants_progress) in, ("progress" | "done" | "error",
    value) out; ends when the server's end of the pipe closes."""
    while True:
        try:
            function, args, wants_progress = connection.recv()
        except (EOFError, OSError, KeyboardInterrupt):
            return
        options = {}
        if wants_progress:
            options["progress"] = lambda *values: connection.send(("progress", values))
        try:
            answer = ("done", function(*args, **options))
        except Exception as error:
            answer = ("error", error)
        try:
            connection.send(answer)
        except (EOFError, OSError, BrokenPipeError):
            return
        except Exception as error:  # an unpicklable answer: say what it was
            connection.send(("error", RuntimeError(f"{type(error).__name__}: {error}")))


class _Worker:
    """One worker process and the server's end of its pipe (started on first use)."""

    def __init__(self):
        self._process = None
        self._connection = None

    def _start(self, cancel=None):
        context = multiprocessing.get_context("spawn")
        ours, theirs = context.Pipe()
        self._process = context.Process(
            target=_serve, args=(theirs,), daemon=True, name="rollerwalk-explore-worker"
        )
        self._process.start()
        theirs.close()
        self._connection = ours
        self._exchange(_warm_up, (), WARM_UP_S, None, cancel)

    def ready(self, cancel=None):
        """Start (and warm up) the process unless it is running."""
        if self._process is None or not self._process.is_alive():
            self.stop()
            self._start(cancel)

    def run(self, function, args, seconds, progress, cancel):
        self.ready(cancel)
        return self._exchange(function, args, seconds, progress, cancel)

    def _exchange(self, function, args, seconds, progress, cancel):
        deadline = time.monotonic() + seconds
        try:
            self._connection.send((function, args, progress is not None))
            while True:
                if cancel is not None and cancel.is_set():
                    self.stop()
                    raise WorkCancelled()
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    self.stop()
                    raise WorkTimeout(seconds)
                if not self._connection.poll(remaining if cancel is None else POLL_S):
                    continue
                kind, value = self._connection.recv()
                if kind == "progress":
                    progress(*value)
                elif kind == "error":
                    raise value
                else:
                    return value
        except (EOFError, OSError) as error:
            self.stop()
            raise WorkerLost(f"the worker process ended ({error or 'no answer'})") from None

    def stop(self):
        if self._process is not None:
            self._process.kill()
            self._process.join()
            self._connection.close()
        self._process = self._connection = None


class Lane:
    """``workers`` worker processes taking jobs in turn; a job waits for an idle one."""

    def __init__(self, workers: int):
        self._workers = [_Worker() for _ in range(workers)]
        self._idle = queue.Queue()
        for worker in self._workers:
            self._idle.put(worker)

    def call(self, function, *args, seconds: float, progress=None, cancel=None):
        """``function(*args)`` in a worker (``progress=`` passed on when given, called here
        with what the worker reports); raises what it raised, WorkTimeout past ``seconds``
        of its own run (the wait for an idle worker is not counted: each job before it is
        capped too), or WorkCancelled once the ``cancel`` event (threading.Event) is set."""
        while True:
            try:
                worker = self._idle.get(timeout=None if cancel is None else POLL_S)
                break
            except queue.Empty:
                if cancel.is_set():
                    raise WorkCancelled() from None
        try:
            return worker.run(function, args, seconds, progress, cancel)
        finally:
            self._idle.put(worker)

    def warm(self):
        """Start every worker in the background (each loads the kernels once)."""
        for _ in self._workers:
            threading.Thread(target=self._warm_one, daemon=True).start()

    def _warm_one(self):
        worker = self._idle.get()
        try:
            worker.ready()
        except Exception:
            pass  # the first job starts it again and reports what goes wrong
        finally:
            self._idle.put(worker)

    def close(self):
        for worker in self._workers:
            worker.stop()
