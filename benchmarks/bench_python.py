"""Times one optimisation in the paper's configuration (the doorway problem of
bench_scene.hpp: 30 pathway points, 30 sweeps, 1597 scan points) through the
Python API and through the NumPy peer (numpy_reference.py), side by side in one
run, and optimize_batch on 100 independent problems with 1 and 2 threads.
Prints medians and ratios and writes benchmarks/results/python.csv.

Usage: python benchmarks/bench_python.py [--repeats R]
"""
import argparse
import csv
import pathlib
import statistics
import sys
import time

import numpy as np

import hyperspring as hs

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import numpy_reference as ref  # noqa: E402


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    P, theta, obstacles, g = ref.doorway_problem()
    pot = hs.HyperellipticPotential(g["length"], g["width"], s1=g["s1"], s2=g["s2"])
    opt = hs.SpringPathOptimizer(pot)
    peer = ref.Reference(**g)
    r, n = opt.optimize(P, theta, obstacles), peer.optimize(P, theta, obstacles)
    agreement = float(np.abs(r.P - n["P"]).max())
    rows = []
    # interleave the two so that load on the machine hits both alike
    cpp_t, np_t = [], []
    for _ in range(args.repeats):
        cpp_t.append(median_time(lambda: opt.optimize(P, theta, obstacles), 20)[0])
        np_t.append(median_time(lambda: peer.optimize(P, theta, obstacles), 1)[0])
    c, p = statistics.median(cpp_t), statistics.median(np_t)
    print(f"one optimisation (N=30, 30 sweeps, M={len(obstacles)}): C++ via Python {c * 1e3:.3f} ms, "
          f"NumPy {p * 1e3:.1f} ms, ratio {p / c:.0f}x; max |dP| = {agreement:.2e} m")
    rows += [("optimize_python_api", c, len(obstacles), 1), ("optimize_numpy_reference", p, len(obstacles), 1)]

    # 100 independent problems: the doorway path shifted and rotated, each with its own scan copy
    rng = np.random.default_rng(0)
    problems = []
    for _ in range(100):
        a = rng.uniform(-0.2, 0.2)
        R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
        sh = rng.uniform(-0.3, 0.3, 2)
        problems.append((P @ R.T + sh, theta + a, obstacles @ R.T + sh))
    serial = [opt.optimize(*q) for q in problems]
    batch = hs.method.optimize_batch(opt, problems, threads=2)
    identical = all(a.P.tobytes() == b.P.tobytes() and a.theta.tobytes() == b.theta.tobytes()
                    for a, b in zip(serial, batch))
    t1s, t2s = [], []
    for _ in range(args.repeats):
        t1s.append(median_time(lambda: hs.method.optimize_batch(opt, problems, threads=1), 1)[0])
        t2s.append(median_time(lambda: hs.method.optimize_batch(opt, problems, threads=2), 1)[0])
    t1, t2 = statistics.median(t1s), statistics.median(t2s)
    print(f"optimize_batch, 100 problems: 1 thread {t1 * 1e3:.1f} ms, 2 threads {t2 * 1e3:.1f} ms, "
          f"speed-up {t1 / t2:.2f}x; identical to serial: {identical}")
    rows += [("optimize_batch_100_threads1", t1, len(obstacles), 1), ("optimize_batch_100_threads2", t2, len(obstacles), 2)]
    out = HERE / "results" / "python.csv"
    out.parent.mkdir(exist_ok=True)
    with out.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["name", "median_s", "obstacle_points", "threads", "repeats"])
        for name, t, m, th in rows:
            w.writerow([name, f"{t:.6g}", m, th, args.repeats])
        w.writerow(["ratio_numpy_over_cpp", f"{p / c:.4g}", len(obstacles), 1, args.repeats])
        w.writerow(["batch_speedup_2_threads", f"{t1 / t2:.4g}", len(obstacles), 2, args.repeats])
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
