// The paper's potential on a 2 m × 0.5 m object: pseudo-distance and push of a
// few obstacle points, and how the push splits between the two robots.
#include <hyperspring/method/hyperelliptic_potential.hpp>

#include <iostream>

int main() {
  hyperspring::PotentialParams params;  // n = 10, B = 0.020 m, d_max = 1, d_min = 1.25
  params.length = 2.0;
  params.width = 0.5;
  params.robot_distance = 1.5;
  const hyperspring::HyperellipticPotential potential(params);

  hyperspring::RowMatrixX2d obstacles(3, 2);
  obstacles << 0.9, 0.45, 1.4, 0.0, 5.0, 5.0;
  const hyperspring::Pose2 pose(0.0, 0.0, 0.0);
  std::cout << "d = " << potential.distance(obstacles).transpose() << "\n";
  const auto net = potential.net_repulsion(obstacles, pose);
  std::cout << "net push [m] = " << net.force.transpose() << ", torque [m^2] = " << net.torque
            << ", active = " << net.active << "\nrobot 1 share = " << net.support_forces.row(0)
            << ", robot 2 share = " << net.support_forces.row(1) << "\n";
  return net.active == 2 ? 0 : 1;
}
