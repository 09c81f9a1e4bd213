"""Ctrl-C for the command line: one line, exit 130 within a second, at any moment.

:func:`install` (called by ``hyperspring``'s ``main``) sets a SIGINT (and SIGTERM) handler
that prints ``hyperspring: interrupted ...`` once and raises ``KeyboardInterrupt`` so the
command's own ``except`` / ``finally`` blocks run (a study marks its trials in flight).
A watchdog then ends the process with exit code 130 after :data:`GRACE` seconds whatever
is still running: a Dask cluster closing, a held-out wait, a ``KeyboardInterrupt`` that
landed in a ``Future.__del__`` or a weakref callback (where Python swallows it) or in an
import. Before it exits it kills the worker processes this process started, so nothing
is left running. A second Ctrl-C exits at once. Once the command has returned, the command
line waits for its threads and runs the exit callbacks with the handler still installed, then
ends with the streams flushed and ``os._exit`` (no interpreter finalisation, in which a late
Ctrl-C would be lost and which would tear down what an interrupt left half built), and the worker processes it starts
(:func:`children_start_deaf`) take no part in Ctrl-C.

Nothing a resume trusts is lost by the hard exit: every result, chunk, summary, run file
and bag is written to a temporary file and renamed (:mod:`hyperspring.safe_io`), and a
study's trials left running are recovered by the next ``tune`` of the same study.
"""
from __future__ import annotations

import atexit
import contextlib
import os
import signal
import sys
import threading
import functools
from typing import Any, Callable, Iterator, Optional, Tuple, TypeVar, cast

__all__ = ["GRACE", "EXIT_INTERRUPTED", "install", "install_early", "is_command_line", "restore", "interrupted",
           "exit_now", "guarded", "track", "children_start_deaf"]
_F = TypeVar("_F", bound=Callable[..., int])

#: seconds the command's own clean-up may take after Ctrl-C before the process ends
GRACE = 0.6
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it
MESSAGE = "hyperspring: interrupted (exit 130; rerun the same command to resume)"
_state: dict = {"hit": False, "message": MESSAGE, "processes": []}
_TRACKER_QUIET = "ignore::UserWarning:multiprocessing.resource_tracker"


def interrupted() -> bool:
    """Whether Ctrl-C (or SIGTERM) has been received since :func:`install`."""
    return bool(_state["hit"])


def track(process: Any) -> Any:
    """Ends ``process`` (a ``subprocess.Popen``) with this one when Ctrl-C's watchdog ends it; returns it."""
    _state["processes"] = [p for p in _state["processes"] if p.poll() is None] + [process]
    return process


@contextlib.contextmanager
def children_start_deaf() -> Iterator[None]:
    """Threads started inside this block, and the threads and processes they start, have SIGINT blocked.

    Ctrl-C in a terminal reaches the whole process group. A worker process (a Dask nanny's, spawned
    by one of the cluster's threads) that took it while still importing would print a traceback
    before its own start-up code could ignore it. Spawned from a thread with SIGINT blocked, it
    starts with SIGINT blocked (the mask survives ``exec``): the signal stays pending until the
    worker's start-up hook (:mod:`hyperspring.evaluation.worker_init`) ignores it and unblocks it,
    which discards it. The command's main thread keeps SIGINT unblocked, so this process still
    answers it at once. (CPython's own resource tracker is started the same way.)
    """
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    previous = threading.gettrace()

    def first_call(frame: Any, event: Any, arg: Any) -> Any:  # runs in the new thread, before its run()
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        sys.settrace(previous)  # the tracer that was asked for (coverage), if any, from here on
        return previous(frame, event, arg) if previous is not None else None

    threading.settrace(first_call)
    try:
        yield
    finally:
        threading.settrace(previous)


def _kill_children() -> None:
    for p in _state["processes"]:
        try:
            if p.poll() is None:
                p.kill()
        except (OSError, ValueError, AttributeError):
            pass
    try:
        import multiprocessing

        for p in multiprocessing.active_children():
            try:
                p.kill()
            except (OSError, ValueError, AttributeError):
                pass
    except Exception:  # noqa: BLE001 -- best effort while exiting
        pass


def exit_now(code: int = EXIT_INTERRUPTED) -> None:
    """Kill the child processes, flush the streams and end the process with ``code`` (no clean-up)."""
    _kill_children()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError, AttributeError):
            pass
    os._exit(code)


def _finish() -> None:
    """What the interpreter's exit does before its finalisation: wait for the non-daemon threads,
    then run the exit callbacks (temporary folders, worker pools, logging)."""
    shutdown = getattr(threading, "_shutdown", None)
    if shutdown is not None:
        shutdown()
    atexit._run_exitfuncs()


def _quiet_unraisable(hook: Any) -> Any:
    def quiet(unraisable: Any) -> None:
        if _state["hit"]:
            # after Ctrl-C, nothing "ignored" is news: the KeyboardInterrupt that landed in a destructor
            # or a callback (the watchdog ends the process), or what it broke in an atexit callback (a
            # Dask cluster closed while its workers were still starting)
            return
        hook(unraisable)

    return quiet


def _handler(signum: int, frame: Any) -> None:
    if _state["hit"]:
        exit_now()
    _state["hit"] = True
    # the watchdog first: whatever follows (or the command) may fail, the process still ends in GRACE
    timer = threading.Timer(GRACE, exit_now)
    timer.daemon = True
    timer.start()
    try:
        os.write(2, (("\n" if sys.stderr.isatty() else "") + str(_state["message"]) + "\n").encode())
    except OSError:
        pass
    # no shutdown noise after the one line; logging is not imported here (it would add 50 ms to the
    # start of every command, before install_early): without it nothing can log. A Ctrl-C during
    # ``import logging`` finds it partially initialised (no getLogger yet): then it is left alone.
    logging = sys.modules.get("logging")
    try:
        for name in ("distributed", "tornado", "asyncio", "optuna"):
            logging.getLogger(name).setLevel(logging.CRITICAL + 1)  # type: ignore[union-attr]
    except Exception:  # noqa: BLE001 - absent or half-imported: nothing has logged through it yet
        pass
    raise KeyboardInterrupt


def _early(signum: int, frame: Any) -> None:
    try:
        os.write(2, (("\n" if sys.stderr.isatty() else "") + MESSAGE + "\n").encode())
    except OSError:
        pass
    os._exit(EXIT_INTERRUPTED)  # nothing to clean up yet: the command has not started


def is_command_line(argv0: str) -> bool:
    """Whether this process is ``hyperspring``'s command line: ``python -m hyperspring`` (while the
    package is imported for it, ``sys.argv[0]`` is ``-m``) or the ``hyperspring`` entry point."""
    return argv0 == "-m" or os.path.basename(argv0) == "hyperspring"


def install_early() -> bool:
    """Ctrl-C (or SIGTERM) before the command's :func:`install`: the one line and exit 130 at once.

    Called when the package is imported for the command line (:func:`is_command_line`), before the
    imports that take most of a command's first second (the compiled module, NumPy, matplotlib,
    Dask, rclpy), where Python's default handler would end in a traceback. Only default handlers
    are replaced, only on the main thread; returns whether it installed them.
    """
    if threading.current_thread() is not threading.main_thread() or not is_command_line(sys.argv[0] if sys.argv else ""):
        return False
    _state["command_line"] = True
    if signal.getsignal(signal.SIGINT) is not signal.default_int_handler:
        return False
    signal.signal(signal.SIGINT, _early)
    if signal.getsignal(signal.SIGTERM) == signal.SIG_DFL:
        signal.signal(signal.SIGTERM, _early)
    return True


def install(message: Optional[str] = None) -> Optional[Tuple[Any, Any, Any, Any]]:
    """Install the handlers (main thread only; elsewhere a no-op returning None).

    ``message``: the one line printed. Returns what :func:`restore` puts back.
    """
    if threading.current_thread() is not threading.main_thread():
        return None
    _state["message"] = message or MESSAGE
    _state["hit"] = False
    previous = (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM), sys.unraisablehook,
                os.environ.get("PYTHONWARNINGS"))
    # multiprocessing's resource tracker (a helper process that outlives the hard exit and frees
    # the worker pool's semaphores) would otherwise add a warning after the one line
    os.environ["PYTHONWARNINGS"] = ",".join(w for w in (previous[3], _TRACKER_QUIET) if w)
    signal.signal(signal.SIGINT, _handler)
    signal.signal(signal.SIGTERM, _handler)
    sys.unraisablehook = _quiet_unraisable(previous[2])
    return previous


def restore(previous: Optional[Tuple[Any, Any, Any, Any]]) -> None:
    """Put back the handlers :func:`install` replaced (when the command returns normally).

    After Ctrl-C nothing is put back: the process is ending, and the interpreter's exit (atexit
    callbacks, destructors) stays as quiet as the command's last moments.
    """
    if previous is None or threading.current_thread() is not threading.main_thread() or interrupted():
        return
    sigint, sigterm, hook, warn = previous
    if warn is None:
        os.environ.pop("PYTHONWARNINGS", None)
    else:
        os.environ["PYTHONWARNINGS"] = warn
    signal.signal(signal.SIGINT, sigint if sigint is not None else signal.SIG_DFL)
    signal.signal(signal.SIGTERM, sigterm if sigterm is not None else signal.SIG_DFL)
    sys.unraisablehook = hook


def guarded(command: _F) -> _F:
    """``command`` (returning an exit code) run with the handlers installed; KeyboardInterrupt → 130."""
    @functools.wraps(command)
    def run(*args: Any, **kwargs: Any) -> int:
        previous = install()
        try:
            code = command(*args, **kwargs)
            code = EXIT_INTERRUPTED if interrupted() else code  # a Ctrl-C the command caught still ends it so
        except KeyboardInterrupt:
            if not interrupted():  # raised by something else than the handler (which printed its line)
                print("hyperspring: interrupted", file=sys.stderr)
            code = EXIT_INTERRUPTED
        except Exception:  # noqa: BLE001 - after Ctrl-C, what it broke (an import, a close) is not news
            if not interrupted():
                raise
            code = EXIT_INTERRUPTED
        finally:
            if not _state.get("command_line"):
                restore(previous)
        if _state.get("command_line"):
            # the command line ends here, with the handlers still installed: a Ctrl-C while it waits
            # for its threads or runs the exit callbacks is still one line and exit 130. Then the
            # streams are flushed and the process ends without the interpreter's finalisation, in
            # which a late Ctrl-C was lost (exit 0, or the default action) and which after Ctrl-C
            # would tear down what the interrupt left half built (an extension module whose import
            # it broke, a Dask cluster closing) and once ended in "Fatal Python error:
            # PyThreadState_Get" (SIGABRT) instead of exit 130
            if not interrupted():
                try:
                    _finish()
                except KeyboardInterrupt:
                    pass
            exit_now(EXIT_INTERRUPTED if interrupted() else code)
        return code

    return cast(_F, run)
