#include "envs/scene.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "common/config.h"

namespace sa::envs {

std::shared_ptr<mjModel> LoadModel(const std::string& mjcf_path) {
  if (!std::filesystem::exists(mjcf_path)) throw InputError(mjcf_path + ": MJCF file not found");
  static std::mutex mu;  // mj_loadXML uses a global parser state
  std::lock_guard<std::mutex> lock(mu);
  char err[1024] = "";
  mjModel* m = mj_loadXML(mjcf_path.c_str(), nullptr, err, sizeof err);
  if (!m) throw InputError(mjcf_path + ": cannot compile MJCF: " + err);
  return std::shared_ptr<mjModel>(m, mj_deleteModel);
}

std::shared_ptr<mjModel> CopyModel(const mjModel* m) {
  return std::shared_ptr<mjModel>(mj_copyModel(nullptr, m), mj_deleteModel);
}

namespace {
int Require(int id, const char* kind, const char* name) {
  if (id < 0) throw ModelElementMissing(std::string("model has no ") + kind + " '" + name + "'");
  return id;
}
}  // namespace

int BodyId(const mjModel* m, const char* n) { return Require(mj_name2id(m, mjOBJ_BODY, n), "body", n); }
int GeomId(const mjModel* m, const char* n) { return Require(mj_name2id(m, mjOBJ_GEOM, n), "geom", n); }
int SiteId(const mjModel* m, const char* n) { return Require(mj_name2id(m, mjOBJ_SITE, n), "site", n); }
int EqId(const mjModel* m, const char* n) { return Require(mj_name2id(m, mjOBJ_EQUALITY, n), "equality", n); }
int SensorAdr(const mjModel* m, const char* n) {
  return m->sensor_adr[Require(mj_name2id(m, mjOBJ_SENSOR, n), "sensor", n)];
}

void Hand::Bind(const mjModel* m) {
  hand_body_ = BodyId(m, "hand");
  tool_body_ = BodyId(m, "tool");
  mocap_ = m->body_mocapid[BodyId(m, "target")];
  if (mocap_ < 0) throw ModelElementMissing("model body 'target' is not a mocap body");
  ft_site_ = SiteId(m, "ft");
  force_adr_ = SensorAdr(m, "ft_force");
  torque_adr_ = SensorAdr(m, "ft_torque");
  grip_eq_ = EqId(m, "grip");
  const int jnt = m->body_jntadr[hand_body_];
  if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE)
    throw ModelElementMissing("model body 'hand' needs a free joint");
  qpos_adr_ = m->jnt_qposadr[jnt];
  qvel_adr_ = m->jnt_dofadr[jnt];
}

void Hand::Place(const mjModel* m, mjData* d, const Vec3& p, const Quat& q) const {
  for (int i = 0; i < 3; ++i) {
    d->qpos[qpos_adr_ + i] = p[i];
    d->mocap_pos[3 * mocap_ + i] = p[i];
  }
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 4; ++i) {
    d->qpos[qpos_adr_ + 3 + i] = wxyz[i];
    d->mocap_quat[4 * mocap_ + i] = wxyz[i];
  }
  for (int i = 0; i < 6; ++i) d->qvel[qvel_adr_ + i] = 0;
}

void Hand::Drive(const mjModel* m, mjData* d, const Vec3& p0, const Quat& q0, const Vec3& p1,
                 const Quat& q1, int substeps, Vec3* f_world, Vec3* tau_world) const {
  Vec3 f_sum = Vec3::Zero(), tau_sum = Vec3::Zero();
  const bool rotate = !q0.isApprox(q1, 1e-15);
  for (int k = 1; k <= substeps; ++k) {
    const double alpha = static_cast<double>(k) / substeps;
    const Vec3 p = p0 + alpha * (p1 - p0);
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap_ + i] = p[i];
    if (rotate) {
      const Quat q = q0.slerp(alpha, q1);
      d->mocap_quat[4 * mocap_ + 0] = q.w();
      d->mocap_quat[4 * mocap_ + 1] = q.x();
      d->mocap_quat[4 * mocap_ + 2] = q.y();
      d->mocap_quat[4 * mocap_ + 3] = q.z();
    }
    if (physics_ns_) {
      const auto t0 = std::chrono::steady_clock::now();
      mj_step(m, d);
      *physics_ns_ += std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::steady_clock::now() - t0)
                          .count();
    } else {
      mj_step(m, d);
    }
    // The sensor reads the tool's interaction with the hand in the site frame; the wrench the
    // environment exerts on the tool is minus that (up to the tool's small inertial force).
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> r(d->site_xmat + 9 * ft_site_);
    f_sum -= r * Eigen::Map<const Vec3>(d->sensordata + force_adr_);
    tau_sum -= r * Eigen::Map<const Vec3>(d->sensordata + torque_adr_);
  }
  *f_world = f_sum / substeps;
  if (tau_world) *tau_world = tau_sum / substeps;
}

Vec3 Hand::ToolPos(const mjData* d) const { return Eigen::Map<const Vec3>(d->xpos + 3 * tool_body_); }


}  // namespace sa::envs
