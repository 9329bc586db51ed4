// Inverse kinematics of the tool site on MuJoCo's kinematics: hand pose in (world frame), joint
// targets out. Skills and the executor use only this interface and robots/robot.h; they never see
// joint names (paper section 5.2: swapping robots swaps the IK, never a skill).
//
// Method (per iteration): mj_kinematics; the 6-D pose error e = (p* - p, log(R* R^T)), orientation
// weighed by rotation_scale_m; the geometric Jacobian of the tool site from MuJoCo's joint axes
// and anchors (identical to mj_jacSite restricted to the IK joints; a test checks it);
// a damped least-squares step dq = J^T (J J^T + lambda I)^-1 e with lambda = damping +
// error_damping * |e|^2 (Levenberg-Marquardt style: Gauss-Newton near the solution, gradient-like
// far away), weighted per joint (dq = W^-1 J^T (J W^-1 J^T + lambda I)^-1 e): a joint in the last
// 10% of its range moving toward the limit weighs more (IkOptions::limit_weight), so a redundant
// arm shifts the motion onto joints far from their limits; a null-space step away from the limits
// in that zone (limit_gain, every solve until converged, tracking included) and toward home
// (posture_gain, while the error is large); joint limits handled by clamping: a joint whose step
// would leave its range is fixed at the limit and the step is recomputed for the remaining
// joints (repeated until no joint violates); a per-joint step limit; and, for global solves,
// random restarts within the limits when an attempt stalls.
//
// Guarantees: the returned q is always finite and within the joint limits (also for unreachable
// or invalid targets); the status says whether the tolerance was met. An invalid input (see
// IkInputProblem: a non-finite position, a NaN or non-unit quaternion, a NaN, negative or
// infinite time step) is never solved for: the status is kUnreachable with infinite errors and q
// the seed clamped to the limits; callers that take the pose from a user refuse it first with
// IkInputProblem's message.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "common/rng.h"
#include "robots/pose.h"
#include "robots/robot.h"

namespace sa::robots {

/// Outcome of a solve.
enum class IkStatus {
  kConverged,      ///< position and orientation errors within tolerance
  kMaxIterations,  ///< iterations (and restarts) used up; best q is close but not within tolerance
  kUnreachable,    ///< best error above unreachable_pos_m / unreachable_rot_rad (or bad target)
};

/// "converged", "max_iterations" or "unreachable".
const char* IkStatusName(IkStatus status);

/// A target quaternion's norm may differ from 1 by this much (rounding in a config or on the
/// command line, e.g. 0.7071); it is normalised. Further off it is refused, not normalised.
inline constexpr double kIkQuatNormTolerance = 1e-3;

/// True when the solver can take `target` and `dt_s` (dt_s: Track's time step; 0 = none).
/// Allocation-free (the tracking path calls it every step).
bool IkInputValid(const Pose& target, double dt_s = 0);

/// Why the solver would refuse `target` or `dt_s`, quoting the offending value ("" if it takes
/// them): e.g. "position (inf, 0, 0.5) is not finite", "quaternion (2, 0, 0, 0) is not a unit
/// quaternion (norm 2)", "time step -0.05 s must be finite and >= 0".
std::string IkInputProblem(const Pose& target, double dt_s = 0);

/// Result of a solve. `q` is finite and within limits whatever the status.
struct IkResult {
  IkStatus status = IkStatus::kUnreachable;
  Eigen::VectorXd q;         ///< joint targets in Robot::joints() order
  double pos_err_m = 0;      ///< |p* - p(q)|
  double rot_err_rad = 0;    ///< angle of R* R(q)^T
  int iterations = 0;        ///< iterations over all attempts
  int attempts = 0;          ///< 1 + restarts used
};

/// Per-thread IK workspace for one robot. Construction allocates (mjData); solving does not,
/// once `out->q` has the right size (the tracking path is allocation-free; a test checks it).
class IkSolver {
 public:
  explicit IkSolver(std::shared_ptr<const Robot> robot);
  IkSolver(std::shared_ptr<const Robot> robot, const IkOptions& options);

  /// Global solve: one attempt from `seed`, then random restarts within the limits until the
  /// tolerance is met or restarts run out. Returns the best configuration found.
  void Solve(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed,
             IkResult* out);
  IkResult Solve(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed);

  /// Tracking solve (a skill step: the target moved a few mm / a degree): a single attempt of at
  /// most tracking_iterations from `seed`, no restarts, so the solution stays on the seed's
  /// branch. If dt_s > 0, each joint also stays within max_velocity * dt_s of the seed.
  void Track(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed, double dt_s,
             IkResult* out);

  /// World pose of the tool site at q (uses this solver's mjData).
  Pose ToolPose(const Eigen::Ref<const Eigen::VectorXd>& q);

  /// Geometric Jacobian (6 x dof: linear rows, then angular rows, world frame) of the tool site
  /// at q, as the solver computes it.
  Eigen::MatrixXd ToolJacobian(const Eigen::Ref<const Eigen::VectorXd>& q);

  const Robot& robot() const { return *robot_; }
  const IkOptions& options() const { return options_; }
  void set_options(const IkOptions& options) { options_ = options; }
  /// Reseeds the restart generator (global solves are deterministic given the seed).
  void Reseed(uint64_t seed) { rng_.Seed(seed); }

 private:
  static constexpr int kMax = Robot::kMaxDof;
  using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;
  using Mat6N = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMax>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;

  struct Attempt {
    bool converged = false;
  };

  // One attempt from q_ (in place); keeps the best configuration in best_q_ / best_cost_.
  Attempt Run(const Pose& target, int max_iterations, bool stop_on_stall);
  // Pose error at q_ (orientation rows weighted) and the weighted Jacobian.
  void Evaluate(const Pose& target);
  // Null-space gradient at q_: toward home (if `home`), away from joint limits near them (if
  // `limits`).
  void PostureGradient(bool home, bool limits, VecN* v) const;
  // Joint-limit weights of the step into limit_s_ (W^-1/2 per joint, 1 = unweighted), given
  // the plain step `dir`.
  void LimitWeights(const VecN& dir);
  // Limit-aware damped least-squares step (with posture term) into dq_.
  void Step(double lambda, bool home, bool limits);
  void RandomQ();
  void Finish(int attempts, IkResult* out);
  // Starts a solve; false (and `out` filled as for an invalid input) if !IkInputValid.
  bool SetTarget(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed,
                 double dt_s, IkResult* out);

  std::shared_ptr<const Robot> robot_;
  const mjModel* m_;
  MjDataPtr d_;
  IkOptions options_;
  Rng rng_;
  int n_;
  VecN lower_, upper_;    // effective limits of the current solve
  VecN step_limit_;       // per-joint step limit
  VecN q_, dq_, best_q_, posture_w_, limit_s_;
  Vec6 e_;
  Mat6N jac_;
  double pos_err_ = 0, rot_err_ = 0;
  double best_cost_ = 0, best_pos_err_ = 0, best_rot_err_ = 0;
  int iterations_ = 0;
};

}  // namespace sa::robots
