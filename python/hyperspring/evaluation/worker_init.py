"""Loaded by every worker process of the LocalCluster that ``evaluate`` and ``tune`` start.

Ctrl-C in a terminal reaches the whole process group, the workers too; a worker that took it
would print Dask's shutdown tracebacks. The command itself answers Ctrl-C
(:mod:`hyperspring.interrupts`) and the workers end with it (Dask ends a worker process whose
parent is gone), so the workers ignore SIGINT.
"""
from __future__ import annotations

import signal
from typing import Any


def dask_setup(worker: Any) -> None:
    """Dask's preload hook: SIGINT ignored in this worker process."""
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # not the process's main thread: nothing to change here
        pass
