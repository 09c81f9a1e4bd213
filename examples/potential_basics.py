"""The paper's potential on a 2 m x 0.5 m object: pseudo-distance and push of a
few obstacle points, and how the push splits between the two robots.
The Python twin of examples/potential_basics.cpp. Usage: python potential_basics.py.
Exit 0 when exactly the two near points push."""
import sys

import numpy as np

import hyperspring as hs


def main():
    potential = hs.HyperellipticPotential(2.0, 0.5, robot_distance=1.5)  # n = 10, B = 0.020 m, d_max = 1, d_min = 1.25
    obstacles = np.array([[0.9, 0.45], [1.4, 0.0], [5.0, 5.0]])
    pose = (0.0, 0.0, 0.0)
    print("d =", potential.distance(obstacles))
    net = potential.net_repulsion(obstacles, pose)
    print(f"net push [m] = {net.force}, torque [m^2] = {net.torque:.6g}, active = {net.active}")
    print(f"robot 1 share = {net.support_forces[0]}, robot 2 share = {net.support_forces[1]}")
    return 0 if net.active == 2 else 1


if __name__ == "__main__":
    sys.exit(main())
