// Vector helpers of a skill's local frame (paper section 3.3.1: S along the motion, T and U
// orthogonal) and of the demonstration's error, shared by the training envs and the executor.
// No MuJoCo.
#pragma once

#include <Eigen/Core>

namespace sa::skills {

/// An orthonormal pair (t, u) perpendicular to unit `s`, with s x t = u.
void Perpendiculars(const Eigen::Vector3d& s, Eigen::Vector3d* t, Eigen::Vector3d* u);
/// Rotates `v` by `angle_rad` about an axis perpendicular to it chosen by `phi` in [0, 2 pi):
/// the demonstration's direction error (paper section 4.2 domain randomisation).
Eigen::Vector3d TiltAbout(const Eigen::Vector3d& v, double angle_rad, double phi);
/// The axis TiltAbout turns `v` about: cos(phi) t + sin(phi) u of Perpendiculars(v / |v|).
Eigen::Vector3d TiltAxis(const Eigen::Vector3d& v, double phi);
/// The angle between a and b, degrees.
double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace sa::skills
