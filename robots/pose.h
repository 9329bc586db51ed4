// Rigid poses and the 6-D pose error used by the IK.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sa::robots {

/// A rigid pose: position in metres and a unit quaternion (Eigen stores x, y, z, w; construct it
/// as Eigen::Quaterniond(w, x, y, z)). The frame it is expressed in is part of the variable name
/// at the call site (e.g. `tool_world`, `target_base`).
struct Pose {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
};

/// a * b: the pose b (expressed in frame a) expressed in a's parent frame.
Pose Compose(const Pose& a, const Pose& b);

/// The inverse transform of `a`.
Pose Inverse(const Pose& a);

/// Rotation vector (axis * angle, angle in [0, pi]) of the rotation from `from` to `to`,
/// expressed in the parent frame: to = exp(v) * from. Accurate for tiny angles.
Eigen::Vector3d RotationError(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from);

/// True if every component of the pose is finite and the quaternion has a usable norm.
bool IsFinite(const Pose& p);

}  // namespace sa::robots
