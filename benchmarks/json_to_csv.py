"""Converts Google Benchmark JSON (--benchmark_out_format=json) to CSV: one row
per aggregate (median, mean, stddev, cv) or plain run, counters in one column.
(Google Benchmark's own CSV reporter refuses benchmarks with different counters.)
Usage: python json_to_csv.py in.json out.csv"""
import csv
import json
import sys

STD = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations", "real_time",
       "cpu_time", "time_unit", "aggregate_name", "aggregate_unit", "family_index", "per_family_instance_index"}

data = json.load(open(sys.argv[1]))
with open(sys.argv[2], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["name", "aggregate", "iterations", "real_time", "cpu_time", "time_unit", "counters"])
    for b in data["benchmarks"]:
        counters = ";".join(f"{k}={v:.6g}" for k, v in b.items() if k not in STD and isinstance(v, (int, float)))
        w.writerow([b["run_name"], b.get("aggregate_name", ""), b["iterations"], f"{b['real_time']:.6g}",
                    f"{b['cpu_time']:.6g}", b["time_unit"], counters])
print(f"wrote {sys.argv[2]}")
