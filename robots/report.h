// Helpers shared by the robot command-line verbs: overrides from flags and JSON of robot data.
#pragma once

#include <string>

#include "common/json.h"
#include "robots/ik.h"
#include "robots/robot.h"

namespace sa::robots {

/// Splits comma-separated joint names of --lock / --unlock into overrides ("" = none).
RobotOverrides ParseOverrides(const std::string& lock_csv, const std::string& unlock_csv);

/// {"pos": [x, y, z], "quat": [w, x, y, z]}.
Json PoseJson(const Pose& p);

/// Name, files, joints (kind, limits, velocity, home), locked joints, tool pose at home.
Json RobotInfoJson(const Robot& robot);

/// Reads a q vector of robot.dof() numbers; throws sa::InputError naming `option` otherwise.
Eigen::VectorXd QFromList(const Robot& robot, const std::vector<double>& values,
                          const std::string& option);

}  // namespace sa::robots
