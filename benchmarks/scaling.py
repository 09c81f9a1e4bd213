"""Scaling of one optimisation (paper configuration, doorway scene): time vs
obstacle points (the 1597 scan points plus 0 ... 1,000,000 points >= 5 m from the
path, as on a warehouse map; and scans of 50 ... 10,000 beams, every point near
the path), vs pathway points (10 ... 1000), and the PointGrid build alone.
Runs build/cpp/benchmarks/bench_optimizer, writes benchmarks/results/scaling.csv
and benchmarks/results/scaling.png.

Usage: python benchmarks/scaling.py [--build build/cpp] [--repetitions 3]
"""
import argparse
import csv
import json
import pathlib
import subprocess

HERE = pathlib.Path(__file__).resolve().parent


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=str(HERE.parent / "build" / "cpp"))
    ap.add_argument("--repetitions", type=int, default=3)
    args = ap.parse_args()
    exe = pathlib.Path(args.build) / "benchmarks" / "bench_optimizer"
    out = subprocess.run([str(exe), "--benchmark_filter=Scaling|PointGridBuild", "--benchmark_format=json",
                          f"--benchmark_repetitions={args.repetitions}", "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    rows = []
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        series, arg = b["run_name"].split("/")[:2]
        rows.append({"series": series.replace("BM_", ""), "arg": int(arg), "cpu_ms": b["cpu_time"] / 1e3,
                     "obstacles": int(b.get("obstacles", 0)), "active": int(b.get("active", 0))})
    res = HERE / "results"
    res.mkdir(exist_ok=True)
    with (res / "scaling.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(f"{r['series']:20s} {r['arg']:>8d}  obstacles {r['obstacles']:>8d}  {r['cpu_ms']:9.3f} ms")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for series, label in (("ScalingFarPoints", "1597 scan points + far points"),
                          ("ScalingNearPoints", "scan points only (beams varied)"),
                          ("PointGridBuild", "PointGrid build over all points")):
        s = sorted((r for r in rows if r["series"] == series), key=lambda r: r["obstacles"])
        a.loglog([r["obstacles"] for r in s], [r["cpu_ms"] for r in s], "o-", label=label)
    a.set_xlabel("obstacle points M")
    a.set_ylabel("CPU time, median [ms]")
    a.set_title("one optimisation (N = 30, 30 sweeps) vs M")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)
    s = sorted((r for r in rows if r["series"] == "ScalingPathPoints"), key=lambda r: r["arg"])
    b.loglog([r["arg"] for r in s], [r["cpu_ms"] for r in s], "o-", label="1597 scan points")
    b.set_xlabel("pathway points N")
    b.set_title("one optimisation (30 sweeps) vs N")
    b.grid(True, which="both", alpha=0.3)
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(res / "scaling.png", dpi=110)
    print(f"wrote {res / 'scaling.csv'} and {res / 'scaling.png'}")


if __name__ == "__main__":
    main()
