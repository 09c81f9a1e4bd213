"""Loaded by every worker process of the LocalCluster that ``evaluate`` and ``tune`` start.

Ctrl-C in a terminal reaches the whole process group, the workers too; a worker that took it
would print Dask's shutdown tracebacks. The command itself answers Ctrl-C
(:mod:`hyperspring.interrupts`) and the workers end with it (Dask ends a worker process whose
parent is gone), so the workers ignore SIGINT. Until this hook runs -- while the worker process
starts and imports Dask -- SIGINT is blocked: the cluster's threads that spawn the workers have it
blocked (:func:`hyperspring.interrupts.children_start_deaf`) and a spawned process inherits that.
Here it is ignored first and then unblocked, which discards one that came in the meantime.
"""
from __future__ import annotations

import logging
import signal
from typing import Any


def dask_setup(worker: Any) -> None:
    """Dask's preload hook: SIGINT ignored in this worker process (and no longer blocked)."""
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # not the process's main thread: it stays blocked, which keeps it away too
        return
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    # the command that started this worker closes its scheduler when it ends (or on Ctrl-C) and then
    # ends the worker: a heartbeat that meets the closed scheduler in between is not news
    logging.getLogger("distributed.worker").addFilter(_ignore_heartbeat_after_close)


def _ignore_heartbeat_after_close(record: logging.LogRecord) -> bool:
    return not str(record.msg).startswith("Failed to communicate with scheduler during heartbeat")
