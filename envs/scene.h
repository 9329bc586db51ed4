// MuJoCo machinery shared by the contact-skill scenes (paper section 4.2): a position-driven hand
// (free body welded to a mocap target: the hardware compliance), spring-damper contacts configured
// in N/m and N s/m, and a wrist force sensor averaged over the substeps of a control step.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "common/config.h"
#include "physics/compliance.h"
#include "skills/frames.h"

namespace sa::envs {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// Compiles an MJCF file (load phase; errors are sa::InputError naming the file).
std::shared_ptr<mjModel> LoadModel(const std::string& mjcf_path);
std::shared_ptr<mjModel> CopyModel(const mjModel* m);

// Contacts, welds and limits in physical units: physics/compliance.h (shared with the executor).
using physics::FlatSolimp;
using physics::SetGeomContact;
using physics::SetWeld;
using physics::SolrefForStiffness;

/// A model that lacks a body, geom, site, joint, equality or sensor the skill's env needs (an
/// MJCF that does not fit the skill); MakeContactEnv adds the MJCF file and the skill.
class ModelElementMissing : public InputError {
 public:
  using InputError::InputError;
};

/// Element ids by name; ModelElementMissing ("model has no body 'door'") if absent.
int BodyId(const mjModel* m, const char* name);
int GeomId(const mjModel* m, const char* name);
int SiteId(const mjModel* m, const char* name);
int EqId(const mjModel* m, const char* name);
int SensorAdr(const mjModel* m, const char* name);

/// The hand: free body `hand` welded (eq `grip`) to mocap body `target`; a jointless child `tool`
/// carries the contact geoms and the F/T site `ft` with sensors `ft_force` / `ft_torque`.
class Hand {
 public:
  void Bind(const mjModel* m);
  /// Places hand and mocap target at pose (p, q) with zero velocity.
  void Place(const mjModel* m, mjData* d, const Vec3& p, const Quat& q) const;
  /// Moves the mocap target linearly from (p0, q0) to (p1, q1) over `substeps` physics steps
  /// and returns the step means of the wrench the environment exerts on the tool (world frame).
  void Drive(const mjModel* m, mjData* d, const Vec3& p0, const Quat& q0, const Vec3& p1,
             const Quat& q1, int substeps, Vec3* f_world, Vec3* tau_world) const;
  /// Current position of the tool body's origin (the grasp centre) in the world frame.
  Vec3 ToolPos(const mjData* d) const;
  /// When set, Drive adds the wall time spent inside mj_step (ns) to *ns (benchmarks).
  void set_physics_timer(int64_t* ns) { physics_ns_ = ns; }
  int hand_body() const { return hand_body_; }
  int tool_body() const { return tool_body_; }
  int grip_eq() const { return grip_eq_; }

 private:
  int hand_body_ = -1, tool_body_ = -1, mocap_ = -1, ft_site_ = -1, force_adr_ = -1,
      torque_adr_ = -1, grip_eq_ = -1, qpos_adr_ = -1, qvel_adr_ = -1;
  int64_t* physics_ns_ = nullptr;
};

// Skill-frame vectors and the demonstration's error: skills/frames.h (shared with the executor).
using skills::AngleDeg;
using skills::Perpendiculars;
using skills::TiltAbout;

}  // namespace sa::envs
