"""Simulate the doorway scenario in closed loop: Box2D physics, both robots' lasers, the wrong
prior map, path correction by the hyperelliptic method, tracking.

The Python twin of examples/simulator/simulate_doorway.cpp. Usage: python simulate_doorway.py
[SCENARIO] [--method M] (SCENARIO: a file or a shipped name, default the shipped doorway;
M: hyperelliptic, baseline, none or adaptive). Exit 0 when the object reached the goal without
a collision or a drop, 1 otherwise.
"""
import sys

import hyperspring as hs
from hyperspring.scenario import load_scenario


def main(argv):
    method = argv[argv.index("--method") + 1] if "--method" in argv else None
    names = [a for i, a in enumerate(argv) if a != "--method" and (i == 0 or argv[i - 1] != "--method")]
    sc = load_scenario(names[0] if names else "doorway")
    result = hs.sim.simulate(sc.scene(method))
    s = result.summary()
    print(f"{sc.name} / {method or sc.method}: reached goal {s['reached_goal']}, collided {s['collided']}, "
          f"dropped {s['dropped']}, min clearance {s['min_clearance']:+.3f} m, {s['time']:.1f} s simulated, "
          f"{s['replans']} replans")
    return 0 if s["reached_goal"] and not s["collided"] and not s["dropped"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
