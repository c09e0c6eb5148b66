"""The Dask side: a client of an embedded LocalCluster or of a running
scheduler, and the loop that keeps a window of tasks in flight.

* :func:`client_for` -- ``scheduler=None``: a LocalCluster of ``workers``
  processes (default: one per core), one thread each (the simulation
  releases the GIL, but a process per core is simple and a crash takes
  one case with it); else a running scheduler's address
  (``tcp://host:8786``), a ``distributed.Client`` or a cluster object
  (``SLURMCluster``, ``LocalCluster``: anything with ``scheduler_address``).
* :func:`run_tasks` -- submits one task per item, at most a window ahead of
  the results (about four per worker thread, refreshed as workers join),
  hands each result to a callback in completion order, resubmits a task
  whose worker died (up to ``attempts`` times: ``KilledWorker``) and stops
  early when the callback says so, cancelling what is still queued.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import threading
import time
import uuid
from typing import Any, Callable, Iterable, Iterator, Optional, Tuple

#: How many times the LocalCluster's scheduler lets a task's worker die
#: before giving up on the task (``distributed.scheduler.allowed-failures``);
#: the driver then resubmits it up to ATTEMPTS times.
ALLOWED_FAILURES = 5
ATTEMPTS = 3


class ClusterError(RuntimeError):
    """The Dask cluster could not be started or reached."""


def _default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0)) or 1
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def check_workers(workers: Any) -> Optional[int]:
    """``workers`` as a positive int (or None), TypeError/ValueError otherwise."""
    if workers is None:
        return None
    if isinstance(workers, bool) or not isinstance(workers, int):
        raise TypeError(f"workers must be a whole number, got {workers!r}")
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    return workers


@contextlib.contextmanager
def _workers_ignore_interrupts() -> Iterator[None]:
    """Worker processes started inside ignore SIGINT: a Ctrl-C on the
    terminal reaches the whole process group, and the workers would each
    print a traceback under the driver's one-line message. The driver
    alone stops the sweep (its KeyboardInterrupt cancels the tasks and
    closes the cluster, which ends the workers). An ignored signal stays
    ignored across the workers' start (exec and Python's start-up keep
    it); outside the main thread signals cannot be changed and nothing is
    done."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def client_for(workers: Optional[int] = None, scheduler: Any = None) -> Iterator[Tuple[Any, str]]:
    """Yields ``(client, description)``; closes what it opened (a client given
    as ``scheduler`` is left open)."""
    import dask
    from distributed import Client, LocalCluster

    if scheduler is None:
        n = workers or _default_workers()
        try:
            with dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES}), _workers_ignore_interrupts():
                cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=logging.ERROR)
        except Exception as e:  # noqa: BLE001 -- any start-up failure is reported, not traced
            raise ClusterError(f"cannot start a local Dask cluster of {n} workers: {e}") from None
        try:
            with Client(cluster) as client:
                yield client, f"a local Dask cluster of {n} worker processes"
        finally:
            cluster.close()
        return
    if isinstance(scheduler, Client):
        yield scheduler, f"the Dask scheduler at {scheduler.scheduler.address}"
        return
    address = getattr(scheduler, "scheduler_address", scheduler)
    if not isinstance(address, str):
        raise TypeError(f"scheduler must be an address (tcp://host:8786), a distributed.Client or a cluster, not {type(scheduler).__name__}")
    try:
        client = Client(address, timeout="20s")
    except Exception as e:  # noqa: BLE001
        raise ClusterError(f"cannot connect to the Dask scheduler at {address}: {e}") from None
    with client:
        yield client, f"the Dask scheduler at {address}"


def worker_threads(client: Any) -> int:
    """The number of worker threads the scheduler has now."""
    try:
        return sum(client.nthreads().values())
    except Exception:  # noqa: BLE001 -- a count for sizing the window only
        return 0


def run_tasks(
    client: Any,
    func: Callable[..., Any],
    jobs: Iterable[Tuple[str, tuple]],
    on_result: Callable[[str, Any], bool],
    prefix: str = "task",
    attempts: int = ATTEMPTS,
) -> bool:
    """Runs ``func(*args)`` for every ``(name, args)`` of ``jobs`` on the
    cluster; ``on_result(name, value)`` receives the return value, or the
    exception the task raised (a ``KilledWorker`` once its ``attempts`` are
    spent), and returns False to stop. Returns True when every job ran,
    False when stopped; queued tasks are cancelled either way (also on
    KeyboardInterrupt)."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    token = uuid.uuid4().hex[:8]
    source = iter(jobs)
    inflight = {}
    ac = as_completed()
    window = max(8, 4 * worker_threads(client))
    refreshed = time.monotonic()

    def submit(name: str, args: tuple, attempt: int) -> None:
        future = client.submit(func, *args, key=f"{prefix}-{name}-{token}-{attempt}", pure=False)
        inflight[future.key] = (name, args, attempt, future)
        ac.add(future)

    def fill() -> None:
        nonlocal window, refreshed
        if time.monotonic() - refreshed > 5.0:
            window = max(window, 4 * worker_threads(client))
            refreshed = time.monotonic()
        while len(inflight) < window:
            try:
                name, args = next(source)
            except StopIteration:
                return
            submit(name, args, 1)

    completed = False
    try:
        fill()
        if not inflight:
            return True
        for future in ac:
            name, args, attempt, _ = inflight.pop(future.key)
            if future.status == "finished":
                value = future.result()
            else:
                try:
                    value = future.exception()
                except Exception as e:  # noqa: BLE001 -- a cancelled future
                    value = e
                if isinstance(value, KilledWorker) and attempt < attempts:
                    future.release()
                    submit(name, args, attempt + 1)
                    continue
            future.release()
            if not on_result(name, value):
                return False
            fill()
            if not inflight:
                break
        completed = True
        return True
    finally:
        if not completed and inflight:
            with contextlib.suppress(Exception):
                client.cancel([f for *_, f in inflight.values()])


def add_arguments(parser: Any, folder: str) -> None:
    """The options of a command that runs on a cluster: ``--workers``,
    ``--scheduler`` (whose workers must see ``folder``), ``--no-progress``."""
    parser.add_argument("--workers", type=int, metavar="N",
                        help="worker processes of the local Dask cluster (default: one per core; "
                             "not with --scheduler)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="a running Dask scheduler (tcp://host:8786) instead of a local cluster; its "
                             f"workers need bearing_rotor installed and must see {folder} under the same path")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar (it is shown on a terminal only)")


def check_arguments(parser: Any, args: Any) -> None:
    """Refuses ``--workers`` with ``--scheduler`` and a worker count below 1
    (``parser.error``: exit status 2)."""
    if args.workers is not None and args.scheduler:
        parser.error("--workers sizes the local cluster; with --scheduler the cluster's own workers run the cases")
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers must be at least 1, got {args.workers}")
