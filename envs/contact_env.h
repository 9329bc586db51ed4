// Shared base of the three contact-skill environments: episode bookkeeping, randomisation draws,
// the observed force (unit vector and coarse magnitude, paper section 4.2), metrics and traces.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/env.h"
#include "envs/env_config.h"
#include "envs/scene.h"
#include "skills/reward.h"

namespace sa::envs {

class ContactEnv : public Env {
 public:
  ContactEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base);
  ~ContactEnv() override;
  ContactEnv(const ContactEnv&) = delete;
  ContactEnv& operator=(const ContactEnv&) = delete;

  const EnvSpec& spec() const override { return spec_; }
  /// The scene's Reset/Step followed by the observation history (observation.history_steps).
  void Reset(uint64_t episode_seed, double* obs) final;
  StepResult Step(const double* action, double* obs) final;
  EpisodeMetrics Metrics() const override { return metrics_; }
  /// Benchmarks: accumulate the time spent inside mj_step into *ns (nullptr: off).
  void set_physics_timer(int64_t* ns) { hand_.set_physics_timer(ns); }

 protected:
  /// The scene's own episode start and control step: they write the scene observation, the
  /// first components of obs (the paper's observation).
  virtual void ResetScene(uint64_t episode_seed, double* obs) = 0;
  virtual StepResult StepScene(const double* action, double* obs) = 0;
  /// Sets the spec from the scene's observation and action names, adding the history's names.
  void DeclareSpaces(std::vector<std::string> obs_names, std::vector<std::string> act_names);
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
  /// Step length of control step t (0-based) with the start-up speed ramp.
  double StepLength(int t) const;
  /// Writes the unit force (zero below the noise floor) into fhat and returns floor(|f|/f_step).
  double ObserveForce(const Vec3& f, double* fhat) const;
  /// Updates per-step metrics (|f| mean and peak) and the trace.
  void RecordStep(const Vec3& f_world, double f_normal, const Vec3& dir_est, const Vec3& dir_true);
  /// Marks the first penalty of the episode.
  void FirePenalty(const std::string& reason);
  /// Evaluates the skill's reward program (skills/ library, compiled from the paper's rules) on
  /// this step: the force on the hand f in the skill's frame (s along the motion, t, u
  /// orthogonal) and the position along s against goal-s. A fired penalty is recorded with the
  /// library's reason. Returns whether the reward (goal) condition holds.
  bool CheckSkill(const Vec3& f, const Vec3& s, const Vec3& t, const Vec3& u, double pos_s,
                  double goal_s, double tol_s);
  /// Ends the episode's metrics (success, step count).
  void EndEpisode(bool success);
  /// Effective stiffness of the hand weld and a contact in series, N/m.
  double SeriesStiffness(double k_contact) const;

  EnvConfig cfg_;
  EnvSpec spec_;
  skills::RewardProgram program_;
  skills::Thresholds thresholds_;
  std::shared_ptr<mjModel> model_;  // per-env copy: randomised per episode
  mjData* data_ = nullptr;
  Hand hand_;
  std::mt19937_64 rng_;
  EpisodeMetrics metrics_;
  int t_ = 0;
  double sum_abs_force_ = 0;
  bool penalty_ = false;

 private:
  void AppendHistory(double* obs) const;

  int scene_obs_dim_ = 0;
  std::vector<double> history_;         // history_steps x (scene obs, clipped action), newest first
  std::vector<double> last_scene_obs_;  // o_t, the newest history entry's observation next step
};

/// Builds the env for the config's skill.
std::unique_ptr<Env> MakeContactEnv(const EnvConfig& cfg, const std::shared_ptr<const mjModel>& base);

}  // namespace sa::envs
