#pragma once
// Test support: the closed-form double pendulum of
// models/test/double_pendulum.urdf, against which both dynamics engines
// (plants/simbody, plants/tree) are checked. Uniform rods, absolute angle t1
// of the upper rod, relative angle t2 of the lower one, both about +y from
// straight down.

#include <Eigen/Dense>
#include <cmath>

namespace marlo::plants::testing {

struct DoublePendulum {
  double m1 = 1.0, l1 = 1.0, a1 = 0.5, I1 = 1.0 / 12;
  double m2 = 0.5, a2 = 0.4, I2 = 0.5 * 0.8 * 0.8 / 12;
  double g = 9.81;

  Eigen::Matrix2d M(double t2) const {
    Eigen::Matrix2d m;
    const double c = std::cos(t2);
    m(0, 0) = I1 + m1 * a1 * a1 + I2 + m2 * (l1 * l1 + a2 * a2 + 2 * l1 * a2 * c);
    m(0, 1) = m(1, 0) = I2 + m2 * (a2 * a2 + l1 * a2 * c);
    m(1, 1) = I2 + m2 * a2 * a2;
    return m;
  }
  Eigen::Vector2d Accelerations(double t1, double t2, double w1, double w2,
                                const Eigen::Vector2d& tau) const {
    const double h = m2 * l1 * a2 * std::sin(t2);
    const Eigen::Vector2d coriolis(-h * (2 * w1 * w2 + w2 * w2), h * w1 * w1);
    const Eigen::Vector2d gravity(
        g * ((m1 * a1 + m2 * l1) * std::sin(t1) + m2 * a2 * std::sin(t1 + t2)),
        g * m2 * a2 * std::sin(t1 + t2));
    return M(t2).ldlt().solve(tau - coriolis - gravity);
  }
};

}  // namespace marlo::plants::testing
