#!/usr/bin/env python3
"""Time-boxed, coverage-guided fuzzing of hyperspring with atheris (docs/reliability.md, "Fuzzing").

    python fuzz/run.py                      # every target, 10 s each
    python fuzz/run.py --time 60 optimizer  # one target for a minute
    python fuzz/run.py --replay             # only re-run the committed corpus (no fuzzing)
    python fuzz/run.py --until 3600         # the long run: each target to 1 CPU-hour (fuzz/campaign.py)

Each target (fuzz/targets.py) runs in a child process under atheris/libFuzzer with the
committed seed corpus fuzz/corpus/<target>/ (read only; new inputs go to a scratch folder
under build/fuzz/ unless --grow), a per-input timeout and a memory limit. A crash, an
exception outside the documented types, a non-finite result or a slow input leaves its
input in build/fuzz/findings/<target>/ and makes this script exit 1. The last line is
"N passed, N failed" over the targets.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))


def child(target: str, argv: list) -> None:
    """In the child: instrument hyperspring's Python code, then hand over to libFuzzer."""
    import atheris

    with atheris.instrument_imports(include=["hyperspring", "targets", "ros_targets", "fuzz_common"]):
        import targets
    fn = targets.TARGETS[target]
    atheris.Setup([sys.argv[0], *argv], fn)
    atheris.Fuzz()


def replay(names) -> int:
    import targets
    failed = 0
    for name in names:
        for f in sorted((ROOT / "corpus" / name).glob("*")):
            try:
                targets.TARGETS[name](f.read_bytes())
            except Exception as e:  # noqa: BLE001 - report every finding, then fail
                failed += 1
                print(f"[fuzz] {name}: {f.name}: {type(e).__name__}: {e}")
    return failed


def main() -> int:
    import campaign
    import targets
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("targets", nargs="*", help=f"targets (default all): {', '.join(targets.TARGETS)}")
    p.add_argument("--time", type=int, default=10, help="seconds of fuzzing per target (default 10)")
    p.add_argument("--timeout", type=int, default=10, help="seconds one input may take (default 10)")
    p.add_argument("--rss-mb", type=int, default=3072, help="memory limit of the fuzzing process [MB]")
    p.add_argument("--grow", action="store_true", help="add new coverage-increasing inputs to the committed corpus")
    p.add_argument("--replay", action="store_true", help="run the committed corpus once, without fuzzing")
    p.add_argument("--seed", type=int, default=1, help="libFuzzer seed (default 1: reproducible starts)")
    p.add_argument("--cpu-seconds", type=float, help="campaign: this many CPU seconds more per target, "
                   "added to the ledger fuzz/campaign.json (fuzz/campaign.py)")
    p.add_argument("--until", type=float, help="campaign: bring each target's CPU seconds in the ledger up to this")
    p.add_argument("--segment", type=float, default=600.0, help="campaign: CPU seconds between ledger updates")
    p.add_argument("--ledger", action="store_true", help="print the campaign ledger's table and exit")
    a = p.parse_args()
    names = a.targets or list(targets.TARGETS)
    unknown = [n for n in names if n not in targets.TARGETS]
    if unknown:
        p.error(f"unknown target(s) {', '.join(unknown)}; known: {', '.join(targets.TARGETS)}")
    if a.ledger:
        print(campaign.table(campaign.load_ledger(), names, a.until))
        return 0
    if a.cpu_seconds is not None or a.until is not None:
        return campaign.campaign(names, a.cpu_seconds, a.until, a.segment, a.timeout, a.rss_mb, a.seed)
    if a.replay:
        failed = replay(names)
        print(f"fuzz replay: {len(names) - min(failed, len(names))} passed, {min(failed, len(names))} failed")
        return 1 if failed else 0

    work = ROOT.parent / "build" / "fuzz"
    passed = failed = 0
    for name in names:
        seeds = ROOT / "corpus" / name
        seeds.mkdir(parents=True, exist_ok=True)
        scratch = seeds if a.grow else work / "corpus" / name
        scratch.mkdir(parents=True, exist_ok=True)
        findings = work / "findings" / name
        findings.mkdir(parents=True, exist_ok=True)
        args = [f"-max_total_time={a.time}", f"-timeout={a.timeout}", f"-rss_limit_mb={a.rss_mb}",
                f"-seed={a.seed}", "-print_final_stats=1", f"-artifact_prefix={findings}/", "-max_len=8192"]
        dirs = [str(scratch)] + ([] if a.grow else [str(seeds)])
        cmd = [sys.executable, __file__, "--child", name, *args, *dirs]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=a.time * 3 + 120)
        out = proc.stdout + proc.stderr
        execs = re.findall(r"stat::number_of_executed_units:\s*(\d+)", out)
        cov = re.findall(r"cov: (\d+) ft: (\d+)", out)
        stats = f"{execs[-1] if execs else '?'} executions, cov {cov[-1][0] if cov else '?'} ft {cov[-1][1] if cov else '?'}"
        for line in sorted(set(re.findall(r"\[fuzz\] known finding.*", out))):
            print(f"[fuzz] {name}: {line[7:]}")
        if proc.returncode == 0:
            passed += 1
            print(f"[fuzz] {name}: ok, {a.time} s, {stats}")
        else:
            failed += 1
            tail = "\n".join(out.strip().splitlines()[-30:])
            print(f"[fuzz] {name}: FINDING (exit {proc.returncode}), {stats}; input in {findings}\n{tail}")
        if not a.grow:
            shutil.rmtree(scratch, ignore_errors=True)
    print(f"fuzz: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--child":
        child(sys.argv[2], sys.argv[3:])
    else:
        sys.exit(main())
