// Shared base of the three contact-skill environments: episode bookkeeping, randomisation draws,
// metrics and traces. The skill agent's side (observation, action decoding, speed ramp, the
// skill-condition check: paper section 4.2) is skills/agent.h, shared with the executor.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/env.h"
#include "envs/env_config.h"
#include "envs/scene.h"
#include "skills/agent.h"
#include "skills/reward.h"

namespace sa::envs {

class ContactEnv : public Env {
 public:
  ContactEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base);
  ~ContactEnv() override;
  ContactEnv(const ContactEnv&) = delete;
  ContactEnv& operator=(const ContactEnv&) = delete;

  const EnvSpec& spec() const override { return spec_; }
  EpisodeMetrics Metrics() const override { return metrics_; }
  /// Benchmarks: accumulate the time spent inside mj_step into *ns (nullptr: off).
  void set_physics_timer(int64_t* ns) { hand_.set_physics_timer(ns); }

 protected:
  /// Resets physics, metrics and the RNG for an episode drawn from `seed`.
  void BeginEpisode(uint64_t seed);
  double Uniform(double lo, double hi);
  double Uniform(const Range& r) { return Uniform(r.first, r.second); }
  /// The demonstration error angle of this episode, radians (uniform up to the maximum).
  double DrawErrorRad();
  /// Scene-geometry randomisation: tilts the static `body` so that its `nominal` axis becomes
  /// `*tilted`, by an angle drawn from `tilt_deg` about a random perpendicular axis; returns the
  /// body's new orientation (written into the model copy).
  Quat TiltBody(int body, const Vec3& nominal, const Range& tilt_deg, Vec3* tilted);
  /// Simulates `settle_s` with the target at rest so the first observation comes from motion.
  void Settle();
  /// Decodes the action (skills::DecodeAction) and drives the hand along the decoded move;
  /// returns the move and writes the step-mean force on the hand (world frame) into *f.
  skills::AgentMove DriveAgent(const double* action, Vec3* f);
  /// Updates per-step metrics (|f| mean and peak) and the trace.
  void RecordStep(const Vec3& f_world, double f_normal, const Vec3& dir_est, const Vec3& dir_true);
  /// Marks the first penalty of the episode.
  void FirePenalty(const std::string& reason);
  /// skills::CheckStep on this step (the force on the hand f in the skill's frame, s along the
  /// motion; the position along s against goal-s); the episode's first penalty is recorded with
  /// the library's reason. Returns whether the reward (goal) condition holds.
  bool CheckSkill(const Vec3& f, const Vec3& s, const Vec3& t, const Vec3& u, double pos_s,
                  double goal_s, double tol_s);
  /// Ends the episode's metrics (success, step count).
  void EndEpisode(bool success);
  /// Effective stiffness of the hand weld and a contact in series, N/m.
  double SeriesStiffness(double k_contact) const;
  /// The episode's hand-weld stiffness: the nominal one times a log-uniform draw from
  /// randomisation.hand_stiffness_scale.
  double DrawHandStiffness(uint64_t seed) const;

  EnvConfig cfg_;
  skills::AgentConfig agent_cfg_;
  skills::AgentState agent_;  // the agent's episode state (direction estimate, commanded pose)
  EnvSpec spec_;
  skills::RewardProgram program_;
  skills::Thresholds thresholds_;
  std::shared_ptr<mjModel> model_;  // per-env copy: randomised per episode
  mjData* data_ = nullptr;
  Hand hand_;
  std::mt19937_64 rng_;
  EpisodeMetrics metrics_;
  int t_ = 0;
  double weld_k_ = 0;  // this episode's hand-weld stiffness, N/m
  double sum_abs_force_ = 0;
  bool penalty_ = false;
};

/// Builds the env for the config's skill.
std::unique_ptr<Env> MakeContactEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base);

}  // namespace sa::envs
