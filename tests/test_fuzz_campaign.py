"""The long fuzz run's campaign (fuzz/campaign.py): it counts the fuzzing process's own CPU time, not
wall time, and its ledger accumulates segments. docs/reliability.md, "The long run"."""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

if not Path("/proc/self/stat").is_file():
    pytest.skip("the campaign reads CPU time from /proc (Linux)", allow_module_level=True)

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fuzz"))
import campaign  # noqa: E402


def _cpu_of(code: str) -> tuple:
    p = subprocess.Popen([sys.executable, "-c", code])
    t0 = time.monotonic()
    _, cpu, _ = campaign._wait_budget(p, budget=1e9, wall_cap=60.0)
    return cpu, time.monotonic() - t0


def test_a_sleeping_child_uses_little_cpu_time_and_a_busy_one_much():
    sleeping, wall = _cpu_of("import time; time.sleep(1.5)")
    assert wall >= 1.5 and sleeping < 0.5 * wall, (sleeping, wall)
    busy, _ = _cpu_of("import time\nt = time.process_time()\nwhile time.process_time() - t < 0.8: pass")
    assert busy >= 0.8, busy


def test_a_child_over_its_budget_is_stopped():
    p = subprocess.Popen([sys.executable, "-c", "import signal, time\n"
                          "signal.signal(signal.SIGUSR1, lambda *a: exit(0))\nwhile True: pass"])
    code, cpu, stopped = campaign._wait_budget(p, budget=0.5, wall_cap=120.0)
    assert stopped and code == 0 and 0.5 <= cpu < 30, (code, cpu, stopped)


def test_the_ledger_accumulates_segments_and_findings():
    ledger = {"targets": {}}
    ok = {"cpu": 12.5, "code": 0, "ok": True, "new_findings": [], "hang": False, "corpus_files": 7,
          "executions": 1000, "coverage": "9 / 11"}
    campaign.record(ledger, "bag", ok)
    campaign.record(ledger, "bag", {**ok, "cpu": 2.5, "executions": 10, "ok": False, "code": 77, "hang": True,
                                    "new_findings": ["build/fuzz/campaign/findings/bag/timeout-1"]})
    e = ledger["targets"]["bag"]
    assert (e["cpu_seconds"], e["executions"], e["segments"], e["hangs"], e["crashes"]) == (15.0, 1010, 2, 1, 0)
    assert e["findings"][0]["inputs"] == ["build/fuzz/campaign/findings/bag/timeout-1"]
    rows = campaign.table(ledger, ["bag", "scene"]).splitlines()
    assert rows[2].startswith("| `bag` | 0.2 min | 0 % | 1 010 |") and "not started" in rows[3]
