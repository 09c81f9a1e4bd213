"""Compares two dumps of benchmarks/result_fingerprint (P and θ of every case):
prints the largest |ΔP| [m] and |Δθ| [rad] per case that differs.
Usage: python compare_fingerprints.py before.txt after.txt"""
import sys

import numpy as np


def load(path):
    out = {}
    for line in open(path):
        parts = line.split()
        nums = []
        while parts and _is_number(parts[-1]):
            nums.append(float(parts.pop()))
        out[" ".join(parts)] = np.array(nums[::-1]).reshape(-1, 3)
    return out


def _is_number(s):
    try:
        float(s)
        return not s.startswith("(")
    except ValueError:
        return False


a, b = load(sys.argv[1]), load(sys.argv[2])
worst = 0.0
for name in a:
    d = np.abs(a[name] - b[name])
    dp, dt = (d[:, :2].max(), d[:, 2].max()) if d.size else (0.0, 0.0)
    worst = max(worst, dp)
    if dp or dt:
        print(f"{name:45s} max|dP| = {dp:.3g} m  max|dtheta| = {dt:.3g} rad")
print(f"cases: {len(a)}, identical: {sum(1 for n in a if np.array_equal(a[n], b[n]))}, largest |dP| = {worst:.3g} m")
