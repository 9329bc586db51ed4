#include "robots/pose.h"

#include <cmath>

namespace sa::robots {

Pose Compose(const Pose& a, const Pose& b) {
  Pose out;
  out.pos = a.pos + a.quat * b.pos;
  out.quat = (a.quat * b.quat).normalized();
  return out;
}

Pose Inverse(const Pose& a) {
  Pose out;
  out.quat = a.quat.conjugate();
  out.pos = -(out.quat * a.pos);
  return out;
}

Eigen::Vector3d RotationError(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from) {
  Eigen::Quaterniond e = to * from.conjugate();
  if (e.w() < 0) e.coeffs() = -e.coeffs();  // the short way round
  const Eigen::Vector3d v = e.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return v * (2.0 * std::atan2(s, e.w()) / s);
}

bool IsFinite(const Pose& p) {
  return p.pos.allFinite() && p.quat.coeffs().allFinite() && p.quat.norm() > 1e-6;
}

}  // namespace sa::robots
