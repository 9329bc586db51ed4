// What the robot tests share: a path in the source tree, and a random joint configuration
// within each joint's limits (+-pi for an unlimited joint), drawn from `rng` joint by joint.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "common/rng.h"
#include "robots/robot.h"

namespace sa::robots::test {

inline std::string Source(const std::string& rel) {
  return std::string(SA_SOURCE_DIR) + "/" + rel;
}

inline Eigen::VectorXd RandomQ(const Robot& robot, Rng& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const IkJoint& j = robot.joints()[i];
    q[i] = rng.Uniform(std::isfinite(j.lower) ? j.lower : -M_PI,
                       std::isfinite(j.upper) ? j.upper : M_PI);
  }
  return q;
}

}  // namespace sa::robots::test
