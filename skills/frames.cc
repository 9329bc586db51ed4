#include "skills/frames.h"

#include <Eigen/Geometry>
#include <cmath>

namespace sa::skills {

void Perpendiculars(const Eigen::Vector3d& s, Eigen::Vector3d* t, Eigen::Vector3d* u) {
  Eigen::Vector3d ref = std::fabs(s.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  *t = ref.cross(s).normalized();
  *u = s.cross(*t);
}

Eigen::Vector3d TiltAxis(const Eigen::Vector3d& v, double phi) {
  Eigen::Vector3d t, u;
  Perpendiculars(v.normalized(), &t, &u);
  return std::cos(phi) * t + std::sin(phi) * u;
}

Eigen::Vector3d TiltAbout(const Eigen::Vector3d& v, double angle_rad, double phi) {
  return Eigen::AngleAxisd(angle_rad, TiltAxis(v, phi)) * v;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

}  // namespace sa::skills
