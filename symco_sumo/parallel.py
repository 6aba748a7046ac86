"""One way to run jobs in parallel: in this process, in spawned processes, or on Ray.

libsumo runs one simulation per process, so every parallel job that touches SUMO runs in
a process of its own. :class:`WorkerPool` is used by training (rollout episodes, in
long-lived workers that keep their env between episodes) and by the experiments (whole
trials, ``fresh_process=True``: a new process per trial).

- ``workers == 1`` and no Ray: jobs run here, one after another (no pickling).
- ``workers > 1``: a :class:`~concurrent.futures.ProcessPoolExecutor` with the ``spawn``
  start method (a forked libsumo is unsafe).
- ``ray``: Ray tasks on ``"local"`` (start Ray here), ``"auto"`` (a running cluster) or an
  address; :func:`start_ray` is the only place Ray is started. A local Ray runs its
  workers at this process's priority: Ray's default (nice 15) starves a trial beside any
  other busy process on the machine.

A job is ``fn(*args)`` with a picklable top-level ``fn``; results come back in job order
from :meth:`WorkerPool.map`, or as they finish from :meth:`WorkerPool.as_completed`.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import signal
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

from symco_sumo.errors import ConfigError


def interrupt_children() -> None:
    """Send SIGINT to every child process of this one. A SIGTERM, or a SIGINT sent to this
    process alone (a Ctrl-C reaches the whole process group), does not reach the spawned
    workers; passed on, each stops as after a Ctrl-C (a trainer: after its episode, with a
    checkpoint)."""
    for child in mp.active_children():
        if child.pid is None:  # not started
            continue
        with contextlib.suppress(OSError):
            os.kill(child.pid, signal.SIGINT)


def _worker_init(ignore_sigint: bool) -> None:
    """A spawned worker's start: it dies with its parent (Linux ``PR_SET_PDEATHSIG``: a
    ``kill -9`` of the main process leaves no orphan at 100 % CPU); a rollout worker also
    ignores SIGINT, so that a Ctrl-C to the process group reaches the trainer alone, which
    stops after its episode with a checkpoint (a trial process keeps SIGINT: it is such a
    trainer itself)."""
    if ignore_sigint:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    if os.uname().sysname == "Linux":
        import ctypes

        with contextlib.suppress(OSError, AttributeError):
            PR_SET_PDEATHSIG = 1
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
        if os.getppid() == 1:  # the parent died before the line above ran
            os._exit(1)


def start_ray(address: str):
    """Connect to (``"auto"``, an address) or start (``"local"``) Ray, once per process;
    returns the ``ray`` module.

    A local Ray's workers keep this process's niceness (``RAY_worker_niceness=0`` unless
    the environment sets it); a cluster's workers are the cluster's business."""
    try:
        import ray
    except ImportError:
        raise ConfigError("--ray needs Ray: pip install 'symco-sumo[ray]'") from None
    if not ray.is_initialized():
        if address == "local":
            os.environ.setdefault("RAY_worker_niceness", "0")  # the raylet reads it at start
            _watch_local_ray()  # before ray.init: a kill during its start is covered too
        ray.init(
            address=None if address == "local" else address,
            include_dashboard=False,
            ignore_reinit_error=True,
            log_to_driver=False,
        )
    return ray


# A local Ray's own processes (gcs_server, raylet, its agents and workers) outlive a driver
# killed with SIGKILL: the raylet's agents (ray::DashboardAgent, ray::RuntimeEnvAgent) are
# not fate-shared with it. This watchdog, a child of the driver, keeps a list of the
# driver's descendants (from /proc) while it lives and kills what is left of them once it
# is gone; after a normal exit Ray has stopped them and it finds nothing to kill.
_WATCHDOG = """
import os, signal, sys, time
signal.signal(signal.SIGINT, signal.SIG_IGN)  # a Ctrl-C is the driver's to handle
driver, me, seen = int(sys.argv[1]), os.getpid(), {}

def started(pid):  # the start time in /proc/PID/stat: a reused pid has another
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[19]
    except OSError:
        return None

def children(pid):
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return [int(c) for c in f.read().split()]
    except OSError:
        return []

while os.getppid() == driver:
    todo = children(driver)
    while todo:
        pid = todo.pop()
        if pid != me and pid not in seen:
            seen[pid] = started(pid)
        todo += children(pid)
    time.sleep(1.0)
for pid, start in seen.items():
    if start is not None and started(pid) == start:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
"""


def _watch_local_ray() -> None:
    """Start the watchdog of :data:`_WATCHDOG` (Linux: it reads /proc)."""
    import subprocess
    import sys

    if not os.path.exists(f"/proc/{os.getpid()}/task"):
        return

    subprocess.Popen(
        [sys.executable, "-c", _WATCHDOG, str(os.getpid())],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        close_fds=True,
    )


class WorkerPool:
    """Runs jobs here, in ``workers`` spawned processes, or as Ray tasks.

    Args:
        workers: parallel jobs (1: in this process).
        ray: a Ray address (see :func:`start_ray`) or None.
        fresh_process: give every job a new process (a trial owns its process).
    """

    def __init__(self, workers: int = 1, *, ray: str | None = None, fresh_process: bool = False):
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise ConfigError(f"workers: expected an integer >= 1, got {workers!r}")
        self.workers = workers
        self.fresh_process = fresh_process
        self._ray = start_ray(ray) if ray else None
        self._remotes: dict = {}
        self._executor: ProcessPoolExecutor | None = None
        if self._ray is None and workers > 1:
            self._executor = ProcessPoolExecutor(
                max_workers=workers,
                mp_context=mp.get_context("spawn"),
                max_tasks_per_child=1 if fresh_process else None,
                initializer=_worker_init,
                initargs=(not fresh_process,),
            )

    @property
    def in_process(self) -> bool:
        """Jobs run in this process."""
        return self._ray is None and self._executor is None

    def as_completed(self, fn: Callable, jobs: Sequence[tuple]) -> Iterator[tuple[int, Any]]:
        """``(job index, result)`` as each job finishes (in order when in process, lazily:
        stopping the iteration stops the work)."""
        if self.in_process:
            for i, args in enumerate(jobs):
                yield i, fn(*args)
            return
        if self._ray is not None:
            ray = self._ray
            remote = self._remotes.get(fn)
            if remote is None:
                remote = ray.remote(num_cpus=1, max_calls=1 if self.fresh_process else 0)(fn)
                self._remotes[fn] = remote
            refs = {remote.remote(*args): i for i, args in enumerate(jobs)}
            todo = list(refs)
            while todo:
                ready, todo = ray.wait(todo, num_returns=1)
                for r in ready:
                    yield refs[r], ray.get(r)
            return
        assert self._executor is not None  # neither in process nor on Ray: the process pool
        futures = {self._executor.submit(fn, *args): i for i, args in enumerate(jobs)}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()

    def map(self, fn: Callable, jobs: Sequence[tuple]) -> list:
        """Results of ``fn(*args)`` for every job, in job order."""
        out: list = [None] * len(jobs)
        for i, result in self.as_completed(fn, jobs):
            out[i] = result
        return out

    def close(self) -> None:
        """Stop the worker processes (Ray's stay with the cluster); safe to call twice."""
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
