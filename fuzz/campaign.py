"""The long fuzz run as a resumable, cumulative campaign (docs/reliability.md, "The long run").

    python fuzz/run.py --cpu-seconds 600 optimizer     # 600 CPU seconds more for one target
    python fuzz/run.py --until 3600                    # bring every target, in order, to 1 CPU-hour
    python fuzz/run.py --ledger                        # print the ledger's table

A target's budget counts the CPU time (user + system) of its own fuzzing process, not wall
time, so a run at ``nice -n 19`` on a busy machine still counts only the work it did. The
time is read from /proc while the child runs and taken exactly from its resource usage
(``wait4``) when it ends. The child is stopped with SIGUSR1 when its budget is spent (libFuzzer
then finishes the input, prints its final statistics and exits 0); a finding stops it by itself.

Each target runs in segments (``--segment``, default 600 CPU seconds); after every segment the
ledger ``fuzz/campaign.json`` is rewritten atomically, so a campaign that is stopped (SIGINT or
SIGTERM to this script: the running segment is stopped and counted) or killed loses at most
one segment. The corpus the campaign grows lives in ``build/fuzz/campaign/corpus/<target>/``
(starting from the committed seeds, which are only read), so the next run continues where the
last one stopped. Findings are copied to ``build/fuzz/campaign/findings/<target>/`` and named
in the ledger.
"""
from __future__ import annotations

import datetime as _dt
import hashlib
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict, List, Optional

import hyperspring as hs

FUZZ = Path(__file__).resolve().parent
ROOT = FUZZ.parent
LEDGER = FUZZ / "campaign.json"
WORK = ROOT / "build" / "fuzz" / "campaign"
_TICK = os.sysconf("SC_CLK_TCK")


class _Stop:
    requested = False


def _on_signal(signum, frame) -> None:  # noqa: ARG001 - signal handler signature
    _Stop.requested = True


def proc_cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of a running process (and of its waited-for children), from /proc."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return 0.0
    fields = stat[stat.rindex(")") + 2:].split()
    return sum(int(fields[i]) for i in (11, 12, 13, 14)) / _TICK


def source_digest() -> str:
    """A digest of the tracked sources the fuzzed code is built from (src, bindings, python, fuzz)."""
    try:
        out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-s", "src", "bindings", "python", "fuzz"],
                             capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    lines = [ln for ln in out.splitlines() if not ln.endswith("fuzz/campaign.json")]
    return hashlib.sha256("\n".join(lines).encode()).hexdigest()[:16]


def load_ledger() -> Dict:
    if LEDGER.exists():
        return json.loads(LEDGER.read_text())
    return {"about": "cumulative long fuzz run: CPU seconds of each target's fuzzing process (fuzz/campaign.py)",
            "targets": {}}


def save_ledger(ledger: Dict) -> None:
    tmp = LEDGER.with_name(LEDGER.name + ".tmp")
    tmp.write_text(json.dumps(ledger, indent=1, sort_keys=True) + "\n")
    os.replace(tmp, LEDGER)


def _entry(ledger: Dict, name: str) -> Dict:
    return ledger["targets"].setdefault(name, {
        "cpu_seconds": 0.0, "executions": 0, "segments": 0, "corpus_files": 0, "coverage": None,
        "crashes": 0, "hangs": 0, "findings": [], "first_run": None, "last_run": None, "version": None,
        "source_digest": None})


def _stats(log: str) -> Dict:
    execs = re.findall(r"stat::number_of_executed_units:\s*(\d+)", log)
    if not execs:  # no final statistics (killed): the last progress line's count
        execs = re.findall(r"^#(\d+)\s", log, flags=re.M)
    cov = re.findall(r"cov: (\d+) ft: (\d+)", log)
    return {"executions": int(execs[-1]) if execs else 0,
            "coverage": f"{cov[-1][0]} / {cov[-1][1]}" if cov else None}


def _wait_budget(proc: subprocess.Popen, budget: float, wall_cap: float):
    """Poll the child until it exits; SIGINT it when its CPU time reaches ``budget`` (or on a stop request)."""
    started, interrupted_at = time.monotonic(), None
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            proc.returncode = os.waitstatus_to_exitcode(status)
            return proc.returncode, usage.ru_utime + usage.ru_stime, interrupted_at is not None
        cpu = proc_cpu_seconds(proc.pid)
        over = cpu >= budget or _Stop.requested or time.monotonic() - started > wall_cap
        if over and interrupted_at is None:
            interrupted_at = time.monotonic()
            proc.send_signal(signal.SIGUSR1)  # libFuzzer: finish the input, print the statistics, exit 0
        elif interrupted_at is not None and time.monotonic() - interrupted_at > 60:
            proc.kill()
        time.sleep(0.5)


def run_segment(name: str, budget: float, timeout: int, rss_mb: int, seed: int) -> Dict:
    """One segment of one target: fuzz until the child has used ``budget`` CPU seconds."""
    corpus, findings, logs = WORK / "corpus" / name, WORK / "findings" / name, WORK / "logs"
    for d in (corpus, findings, logs):
        d.mkdir(parents=True, exist_ok=True)
    before = set(findings.iterdir())
    started = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    args = [f"-max_total_time={int(budget * 50) + 600}", f"-timeout={timeout}", f"-rss_limit_mb={rss_mb}",
            f"-seed={seed}", "-print_final_stats=1", f"-artifact_prefix={findings}/", "-max_len=8192"]
    cmd = [sys.executable, str(FUZZ / "run.py"), "--child", name, *args, str(corpus), str(FUZZ / "corpus" / name)]
    log_path = logs / f"{name}.log"
    with open(log_path, "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=str(ROOT))
        code, cpu, interrupted = _wait_budget(proc, budget, wall_cap=budget * 50 + 600)
    text = log_path.read_text(errors="replace")
    new = sorted(str(p.relative_to(ROOT)) for p in set(findings.iterdir()) - before)
    ok = code == 0 and not new
    return {"cpu": cpu, "code": code, "ok": ok, "new_findings": new, "stopped": interrupted, "started": started,
            "hang": any(Path(f).name.startswith("timeout-") for f in new),
            "corpus_files": sum(1 for _ in corpus.iterdir()), **_stats(text)}


def record(ledger: Dict, name: str, seg: Dict) -> None:
    """Add one segment's CPU time, executions and findings to the target's ledger entry."""
    e = _entry(ledger, name)
    now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    e["cpu_seconds"] = round(e["cpu_seconds"] + seg["cpu"], 1)
    e["executions"] += seg["executions"]
    e["segments"] += 1
    e["corpus_files"] = seg["corpus_files"]
    e["coverage"] = seg["coverage"] or e["coverage"]
    e["first_run"] = e["first_run"] or seg.get("started", now)
    e["last_run"] = now
    e["version"] = str(hs.__version__)
    e["source_digest"] = source_digest()
    if not seg["ok"]:
        e["hangs" if seg["hang"] else "crashes"] += 1
        e["findings"].append({"date": now, "exit": seg["code"], "inputs": seg["new_findings"]})


def campaign(names: List[str], per_target: Optional[float], until: Optional[float], segment: float,
             timeout: int, rss_mb: int, seed: int) -> int:
    """Run each target in turn, ``per_target`` CPU seconds more, or up to ``until`` in the ledger."""
    signal.signal(signal.SIGINT, _on_signal)
    signal.signal(signal.SIGTERM, _on_signal)
    failed = 0
    for name in names:
        ledger = load_ledger()
        done = _entry(ledger, name)["cpu_seconds"]
        left = per_target if per_target is not None else max(0.0, (until or 0.0) - done)
        while left > 1.0 and not _Stop.requested:
            ledger = load_ledger()
            n = _entry(ledger, name)
            seg = run_segment(name, min(segment, left), timeout, rss_mb, seed + n["segments"])
            record(ledger, name, seg)
            save_ledger(ledger)
            left -= seg["cpu"]
            e = ledger["targets"][name]
            print(f"[campaign] {name}: +{seg['cpu']:.0f} CPU s ({e['cpu_seconds']:.0f} in all), "
                  f"{seg['executions']} executions, corpus {seg['corpus_files']}, "
                  f"{'ok' if seg['ok'] else 'FINDING exit %d: %s' % (seg['code'], seg['new_findings'])}", flush=True)
            if not seg["ok"]:
                failed += 1
                break
        if _Stop.requested:
            break
    print(table(load_ledger(), names, until))
    return 1 if failed else 0


def table(ledger: Dict, names: List[str], goal: Optional[float] = None) -> str:
    """The ledger as a Markdown table, one row per target in ``names`` (docs/reliability.md shows it)."""
    goal = goal or 3600.0
    rows = ["| target | CPU time | of the 1 CPU-hour goal | executions | corpus files | coverage (edges / features) "
            "| crashes | hangs | last run |", "| --- | ---: | ---: | ---: | ---: | --- | ---: | ---: | --- |"]
    for name in names:
        e = ledger["targets"].get(name)
        if e is None:
            rows.append(f"| `{name}` | 0 | 0 % | 0 | – | – | – | – | not started |")
            continue
        rows.append(f"| `{name}` | {e['cpu_seconds'] / 60:.1f} min | {min(100.0, 100 * e['cpu_seconds'] / goal):.0f} % "
                    f"| {e['executions']:,} | {e['corpus_files']} | {e['coverage'] or '?'} | {e['crashes']} "
                    f"| {e['hangs']} | {e['last_run']} |".replace(",", " "))
    return "\n".join(rows)
