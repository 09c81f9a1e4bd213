"""The trial loop: ask trials from the study, run their scenes on Dask in two stages, prune, tell.

Up to ``workers`` trials are in flight at once; each stage's scenes go out in chunks, so a
trial's scenes spread over the idle workers. Every trial is recorded in the study's storage
as it finishes, so a study stopped at any point resumes from the trials already told.
"""
from __future__ import annotations

import math
import os
import socket
import sys
import time
from typing import Any, Dict, List, Optional, Set

from .spaces import SearchSpace
from .study import _chunks, _tally, family_with_method
from ..evaluation.harness import run_chunk
from ..evaluation.stats import wilson

TUNER = {"host": socket.gethostname(), "pid": os.getpid()}


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def recover_stale(study) -> List[int]:
    """Trials left RUNNING by a tuner on this host that is gone (killed): failed, their values re-enqueued.

    A RUNNING trial of a live tuner, or of another host, is left alone (several tuners may share a study).
    A RUNNING trial with no tuner recorded was asked by a tuner killed before it could tag it: stale too."""
    import optuna

    redone = []
    for t in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
        owner = t.user_attrs.get("tuner") or {}
        if owner and (owner.get("host") != TUNER["host"] or
                      (owner.get("pid") != TUNER["pid"] and _alive(int(owner.get("pid", -1))))):
            continue
        study.tell(t.number, state=optuna.trial.TrialState.FAIL)
        params = t.params or t.system_attrs.get("fixed_params")   # an enqueued trial not yet suggested
        if params:
            study.enqueue_trial(params, user_attrs={"retry_of": t.number})
        redone.append(t.number)
    return redone


def finished_count(study) -> int:
    import optuna

    states = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)
    return len(study.get_trials(deepcopy=False, states=states))


def best_rate(study) -> Optional[float]:
    import optuna

    done = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    return max((t.values[0] for t in done), default=None)


def should_prune(successes: int, n: int, best: Optional[float]) -> bool:
    """The pruning rule: the upper end of the Wilson 95 % interval of k/n is below the best complete rate."""
    return best is not None and n > 0 and wilson(successes, n)[1] < best


class _Trial:
    def __init__(self, trial, values: Dict[str, Any], raw: Dict[str, Any]):
        self.trial, self.values, self.raw = trial, values, raw
        self.stage = 1
        self.rows: List[Any] = []
        self.pending: Set[Any] = set()


class TrialLoop:
    """Runs trials until the study holds ``target`` finished (complete or pruned) trials."""

    def __init__(self, study, fam, sp: SearchSpace, client, *, target: int, n_train: int, stage1: int, mode: str,
                 seed: int, workers: int, chunk: int, progress: bool = True, stream=sys.stderr):
        self.study, self.fam, self.sp, self.client = study, fam, sp, client
        self.target, self.n_train, self.stage1, self.mode, self.seed = target, n_train, stage1, mode, seed
        self.workers, self.chunk, self.progress, self.stream = workers, chunk, progress, stream
        self.owner: Dict[Any, _Trial] = {}
        self.running: List[_Trial] = []
        self.finished = finished_count(study)
        self.t0 = time.perf_counter()
        self.ran = 0

    def _launch(self, ac) -> None:
        t = self.study.ask()
        values = self.sp.suggest(t)
        section = self.sp.to_method(values)
        t.set_user_attr("tuner", TUNER)
        t.set_user_attr("method_section", section)
        tr = _Trial(t, values, family_with_method(self.fam.raw, section, self.sp.method))
        self.running.append(tr)
        self._submit(tr, range(0, self.stage1 if self.stage1 < self.n_train else self.n_train), ac)

    def _submit(self, tr: _Trial, indices, ac) -> None:
        for c in _chunks(indices, self.chunk):
            f = self.client.submit(run_chunk, tr.raw, self.fam.source, str(self.fam.base_dir), c, [self.sp.method],
                                   self.mode, self.seed, False, pure=False)
            tr.pending.add(f)
            self.owner[f] = tr
            ac.add(f)

    def _fill(self, ac) -> None:
        while self.finished + len(self.running) < self.target and len(self.running) < self.workers:
            self._launch(ac)

    def run(self) -> int:
        """Runs to the target; returns the number of trials this call finished."""
        from dask.distributed import as_completed

        ac = as_completed([])
        try:
            self._fill(ac)
            for f in ac:
                self._collect(f, ac)
                self._fill(ac)
        except BaseException:
            self._abandon()
            raise
        return self.ran

    def _collect(self, f, ac) -> None:
        import optuna

        tr = self.owner.pop(f)
        tr.pending.discard(f)
        if tr not in self.running:
            return
        try:
            tr.rows.extend(f.result())
        except Exception as e:  # noqa: BLE001 - a failing task fails its trial, not the study
            tr.trial.set_user_attr("error", f"{type(e).__name__}: {e}")
            self._end(tr, state=optuna.trial.TrialState.FAIL)
            return
        if tr.pending:
            return
        if tr.stage == 1 and self.stage1 < self.n_train:
            if self._maybe_prune(tr):
                return
            tr.stage = 2
            self._submit(tr, range(self.stage1, self.n_train), ac)
            return
        tally = _tally(tr.rows)
        for k in ("n", "successes", "ci95", "path_length_mean", "failures", "wall_time"):
            tr.trial.set_user_attr(k, tally[k])
        if not math.isfinite(tally["path_length_mean"]):
            self._end(tr, state=optuna.trial.TrialState.FAIL)
            return
        self._end(tr, values=[tally["rate"], tally["path_length_mean"]])

    def _maybe_prune(self, tr: _Trial) -> bool:
        import optuna

        tally = _tally(tr.rows)
        tr.trial.set_user_attr("stage1", {k: tally[k] for k in ("n", "successes", "rate", "ci95", "path_length_mean")})
        best = best_rate(self.study)
        if not should_prune(tally["successes"], tally["n"], best):
            return False
        tr.trial.set_user_attr("pruned_because", f"Wilson upper bound {tally['ci95'][1]:.3f} on {tally['n']} scenes "
                                                 f"< best complete success rate {best:.3f}")
        self._end(tr, state=optuna.trial.TrialState.PRUNED)
        return True

    def _end(self, tr: _Trial, values=None, state=None) -> None:
        import optuna

        for f in list(tr.pending):
            f.cancel()
            self.owner.pop(f, None)
        tr.pending.clear()
        self.running.remove(tr)
        self.study.tell(tr.trial, values, state=state)
        if state != optuna.trial.TrialState.FAIL:
            self.finished += 1
            self.ran += 1
        self._report(tr, values, state)

    def _report(self, tr: _Trial, values, state) -> None:
        if not self.progress:
            return
        el = time.perf_counter() - self.t0
        what = (f"success {values[0]:.3f}, path {values[1]:.2f} m" if values is not None
                else getattr(state, "name", str(state)).lower())
        self.stream.write(f"[tune] trial {tr.trial.number}: {what}  ({self.finished}/{self.target} finished, "
                          f"{60 * self.ran / el if el > 0 else 0:.2f} trials/min)\n")
        self.stream.flush()

    def _abandon(self) -> None:
        """On an interrupt: fail the trials in flight and re-enqueue their values (the restart reruns them)."""
        import optuna

        for tr in list(self.running):
            for f in tr.pending:
                f.cancel()
            try:
                self.study.tell(tr.trial, state=optuna.trial.TrialState.FAIL)
                self.study.enqueue_trial(tr.trial.params, user_attrs={"retry_of": tr.trial.number})
            except Exception:  # noqa: BLE001 - best effort while stopping; recover_stale covers the rest
                pass
        self.running.clear()
