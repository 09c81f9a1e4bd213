"""Peak memory per pixel of hyperspring.maps.load_ros_map on PNG maps.

Each case writes, in one interpreter, a SIDE x SIDE PNG of the given Pillow mode
(random free / occupied / unknown pixels, seeded); a fresh interpreter then measures the process's peak resident set
(ru_maxrss) before and after loading it, and reports (after - before) / pixels. Usage:

    .venv/bin/python benchmarks/map_memory.py [--side 4000] [--out benchmarks/results/map_memory.json]
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

CHILD = r"""
import sys
import numpy as np
from PIL import Image
side, mode, folder = int(sys.argv[1]), sys.argv[2], sys.argv[3]
rng = np.random.default_rng(1)
grey = rng.choice(np.array([0, 205, 254], dtype=np.uint8), size=(side, side))
if mode == "L":
    img = Image.fromarray(grey, "L")
elif mode == "RGB":
    img = Image.fromarray(np.dstack([grey] * 3), "RGB")
else:
    img = Image.fromarray(np.dstack([grey] * 3 + [np.full_like(grey, 255)]), "RGBA")
img.save(f"{folder}/m.png")
with open(f"{folder}/m.yaml", "w") as f:
    f.write("image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.25\n")
"""

LOAD = r"""
import resource, sys
import hyperspring.maps as maps
side, folder = int(sys.argv[1]), sys.argv[2]
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
g = maps.load_ros_map(f"{folder}/m.yaml")
after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print((after - before) * 1024 / (side * side))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--side", type=int, default=4000)
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    rows = {}
    for mode in ("L", "RGB", "RGBA"):
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([sys.executable, "-c", CHILD, str(args.side), mode, d], check=True)
            out = subprocess.run([sys.executable, "-c", LOAD, str(args.side), d], check=True,
                                 capture_output=True, text=True).stdout
        rows[mode] = round(float(out.strip().splitlines()[-1]), 2)
        print(f"{mode:5s} {args.side}x{args.side}: {rows[mode]:.2f} bytes per pixel (peak RSS increase)")
    if args.out:
        Path(args.out).write_text(json.dumps({"side": args.side, "bytes_per_pixel": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
