#include "robots/ik.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace sa::robots {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
// Regularisation of the null-space projector (J J^T + eps I)^-1: small enough that the posture
// step leaks < 1e-7 of itself into the task for a well-conditioned Jacobian.
constexpr double kNullSpaceEps = 1e-10;
// Fraction of a joint's range near each limit where the limit avoidance acts (the step's weight
// grows and the null-space term pushes away from the limit).
constexpr double kLimitMargin = 0.1;
// Largest joint change of the posture term per iteration (rad or m).
constexpr double kMaxPostureStep = 0.05;
// An attempt "stalls" (and restarts) when its cost has not dropped by 20% within this many iterations.
constexpr int kStallWindow = 10;
constexpr double kStallRatio = 0.8;
// The limit push turns off for the rest of a solve at the first iteration whose squared error is
// above this fraction of the previous one's.
constexpr double kPushStallRatio = 0.5;

}  // namespace

bool IkInputValid(const Pose& target, double dt_s) {
  const double n = target.quat.coeffs().norm();
  return target.pos.allFinite() && target.quat.coeffs().allFinite() &&
         std::abs(n - 1.0) <= kIkQuatNormTolerance && std::isfinite(dt_s) && dt_s >= 0;
}

std::string IkInputProblem(const Pose& target, double dt_s) {
  std::ostringstream ss;
  ss.precision(10);
  const auto& p = target.pos;
  const auto& q = target.quat;
  if (!p.allFinite()) {
    ss << "target position (" << p.x() << ", " << p.y() << ", " << p.z() << ") is not finite";
  } else if (!q.coeffs().allFinite()) {
    ss << "target quaternion (w, x, y, z) = (" << q.w() << ", " << q.x() << ", " << q.y() << ", "
       << q.z() << ") is not finite";
  } else if (std::abs(q.coeffs().norm() - 1.0) > kIkQuatNormTolerance) {
    ss << "target quaternion (w, x, y, z) = (" << q.w() << ", " << q.x() << ", " << q.y() << ", "
       << q.z() << ") is not a unit quaternion (norm " << q.coeffs().norm() << "; within "
       << kIkQuatNormTolerance << " of 1 is normalised)";
  } else if (!std::isfinite(dt_s) || dt_s < 0) {
    ss << "time step " << dt_s << " s must be finite and >= 0 (0: no velocity limit)";
  }
  return ss.str();
}

const char* IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged:
      return "converged";
    case IkStatus::kMaxIterations:
      return "max_iterations";
    case IkStatus::kUnreachable:
      return "unreachable";
  }
  return "?";
}

IkSolver::IkSolver(std::shared_ptr<const Robot> robot) : IkSolver(robot, robot->ik_options()) {}

IkSolver::IkSolver(std::shared_ptr<const Robot> robot, const IkOptions& options)
    : robot_(std::move(robot)),
      m_(robot_->model()),
      d_(robot_->MakeData()),
      options_(options),
      rng_(options.seed),
      n_(robot_->dof()) {
  lower_.resize(n_);
  upper_.resize(n_);
  step_limit_.resize(n_);
  q_.resize(n_);
  dq_.resize(n_);
  best_q_.resize(n_);
  posture_w_.resize(n_);
  limit_s_.resize(n_);
  jac_.resize(6, n_);
  for (int i = 0; i < n_; ++i) posture_w_[i] = robot_->joints()[i].posture_weight;
}

void IkSolver::Evaluate(const Pose& target) {
  const auto& joints = robot_->joints();
  for (int i = 0; i < n_; ++i) d_->qpos[joints[i].qpos_adr] = q_[i];
  mj_kinematics(m_, d_.get());
  const int s = robot_->tool_site();
  const Eigen::Map<const Eigen::Vector3d> p(d_->site_xpos + 3 * s);
  mjtNum quat[4];
  mju_mat2Quat(quat, d_->site_xmat + 9 * s);
  const Eigen::Quaterniond r(quat[0], quat[1], quat[2], quat[3]);
  const double rs = options_.rotation_scale_m;
  e_.head<3>() = target.pos - p;
  e_.tail<3>() = RotationError(target.quat, r);
  pos_err_ = e_.head<3>().norm();
  rot_err_ = e_.tail<3>().norm();
  e_.tail<3>() *= rs;
  // Geometric Jacobian from MuJoCo's joint axes and anchors (world frame).
  for (int i = 0; i < n_; ++i) {
    const int j = joints[i].joint_id;
    const Eigen::Map<const Eigen::Vector3d> axis(d_->xaxis + 3 * j);
    if (joints[i].kind == JointKind::kPrismatic) {
      jac_.col(i).head<3>() = axis;
      jac_.col(i).tail<3>().setZero();
    } else {
      const Eigen::Map<const Eigen::Vector3d> anchor(d_->xanchor + 3 * j);
      jac_.col(i).head<3>() = axis.cross(p - anchor);
      jac_.col(i).tail<3>() = rs * axis;
    }
  }
}

void IkSolver::PostureGradient(bool home, bool limits, VecN* v) const {
  const auto& joints = robot_->joints();
  const double k = home ? options_.posture_gain : 0.0;
  const double kl = limits ? options_.limit_gain : 0.0;
  for (int i = 0; i < n_; ++i) {
    const double h = robot_->home()[i];
    if (joints[i].kind == JointKind::kContinuous) {
      (*v)[i] = k * posture_w_[i] * std::remainder(h - q_[i], 2 * kPi);
      continue;
    }
    (*v)[i] = k * posture_w_[i] * (h - q_[i]);
    // Joint-limit avoidance: a push away from a limit within the last kLimitMargin of the range,
    // so redundant arms leave limits through the null space before they block the task.
    const double margin = kLimitMargin * (joints[i].upper - joints[i].lower);
    if (q_[i] > joints[i].upper - margin)
      (*v)[i] -= kl * (q_[i] - (joints[i].upper - margin)) / margin;
    else if (q_[i] < joints[i].lower + margin)
      (*v)[i] += kl * ((joints[i].lower + margin) - q_[i]) / margin;
  }
}

void IkSolver::LimitWeights(const VecN& dir) {
  // `dir` is the plain step: a joint is weighted only while the task moves it toward its nearer
  // limit (as Chan & Dubey 1995 weigh by the limit cost's gradient), so the weight never holds
  // a joint near a limit it is leaving.
  const auto& joints = robot_->joints();
  for (int i = 0; i < n_; ++i) {
    limit_s_[i] = 1.0;
    const double range = joints[i].upper - joints[i].lower;
    if (options_.limit_weight <= 0 || !(range > 0) || !std::isfinite(range)) continue;
    // Inside the last kLimitMargin of the range (d = distance to the nearer limit over the
    // range, d0 = kLimitMargin): w = 1 + limit_weight ((d0 - d) / d)^2, 1 at the zone's edge
    // (with zero slope), infinite at the limit; outside the zone w = 1, so a joint in mid-range
    // is never preferred over another (continuous joints have no zone).
    const double x = std::clamp((q_[i] - joints[i].lower) / range, 0.0, 1.0);
    const double d = std::min(x, 1.0 - x);
    if (d >= kLimitMargin) continue;
    const double toward = x < 0.5 ? -1.0 : 1.0;  // direction of the nearer limit
    if (!(toward * dir[i] > 0)) continue;  // moving away from it (or not moving)
    const double r = (kLimitMargin - d) / d;  // +inf at the limit: s = 0, the joint frozen
    limit_s_[i] = 1.0 / std::sqrt(1.0 + options_.limit_weight * r * r);
  }
}

void IkSolver::Step(double lambda, bool home, bool limits) {
  // Clamping loop: joints whose step would cross a limit are fixed at that limit; the rest of
  // the step is recomputed from the remaining error with the remaining joints.
  VecN free = VecN::Ones(n_);
  VecN fixed_dq = VecN::Zero(n_);
  Mat6N jf(6, n_);
  for (int pass = 0; pass <= n_; ++pass) {
    jf = jac_ * free.asDiagonal();
    const Eigen::Matrix<double, 6, 6> jjt_plain = jf * jf.transpose();
    Eigen::Matrix<double, 6, 6> jjt = jjt_plain;
    const Vec6 residual = e_ - jac_ * fixed_dq;
    Eigen::LDLT<Eigen::Matrix<double, 6, 6>> damped(jjt +
                                                    lambda * Eigen::Matrix<double, 6, 6>::Identity());
    // The damped least-squares step sets what the step does to the task, J dq.
    dq_ = jf.transpose() * damped.solve(residual);
    // Joint-limit weighting: the same task motion J dq made with the least weighted norm
    // dq^T W dq (W = diag(1 / s^2) from LimitWeights), dq = W^-1 J^T (J W^-1 J^T)^-1 J dq. A
    // joint approaching its limit takes less of it and the rest of a redundant arm more, so it
    // slows down smoothly instead of stopping at the limit within one step. It only
    // redistributes what the task asks: no self-motion (a still target moves nothing), the same
    // task progress as the plain step (the damping is the plain step's), and for a
    // non-redundant arm the same step. So it is active in every solve, tracking included.
    if (pass == 0) LimitWeights(dq_);
    const VecN s = free.cwiseProduct(limit_s_);
    const bool weighted = (s - free).cwiseAbs().maxCoeff() > 0;
    if (weighted) {
      jf = jac_ * s.asDiagonal();
      jjt = jf * jf.transpose();
      Eigen::LDLT<Eigen::Matrix<double, 6, 6>> weighted(
          jjt + kNullSpaceEps * Eigen::Matrix<double, 6, 6>::Identity());
      const Vec6 task = jac_ * dq_;
      dq_ = s.asDiagonal() * (jf.transpose() * weighted.solve(task));
    }
    if (home || limits) {
      // Null-space step toward home and away from the limits: v - W^-1 J^T (J W^-1 J^T)^-1 J v
      // (the projector of the weighted metric, so the task step is unchanged).
      VecN v(n_);
      PostureGradient(home, limits, &v);
      v = v.cwiseProduct(free);
      Eigen::LDLT<Eigen::Matrix<double, 6, 6>> exact(
          jjt + kNullSpaceEps * Eigen::Matrix<double, 6, 6>::Identity());
      v = v - s.asDiagonal() * (jf.transpose() * exact.solve(jac_ * v));
      if (weighted) {
        // A nearly frozen joint leaves J W^-1 J^T close to singular, and the weighted projector
        // inexact: the plain projector removes what is left of the task motion.
        const Mat6N jp = jac_ * free.asDiagonal();
        Eigen::LDLT<Eigen::Matrix<double, 6, 6>> plain(
            jjt_plain + kNullSpaceEps * Eigen::Matrix<double, 6, 6>::Identity());
        v = v - jp.transpose() * plain.solve(jac_ * v);
      }
      // Cap the null-space step: a distant home must not dominate a solve, and the task error
      // the step induces (second order, ~|v|^2) must stay below the current error so that the
      // posture fades out as the solve converges.
      const double cap = std::min(kMaxPostureStep, 0.5 * std::sqrt(e_.norm()));
      const double peak = v.cwiseAbs().maxCoeff();
      if (peak > cap) v *= cap / peak;
      dq_ += v;
    }
    dq_ += fixed_dq;
    bool violated = false;
    for (int i = 0; i < n_; ++i) {
      if (free[i] == 0) continue;
      const double next = q_[i] + dq_[i];
      if (next > upper_[i] || next < lower_[i]) {
        fixed_dq[i] = (next > upper_[i] ? upper_[i] : lower_[i]) - q_[i];
        free[i] = 0;
        violated = true;
      }
    }
    if (!violated) break;
    dq_ = fixed_dq.cwiseProduct(VecN::Ones(n_) - free) + dq_.cwiseProduct(free);
  }
  // Step limit: scale the whole step (keeps its direction and keeps clamped joints in range).
  double scale = 1.0;
  for (int i = 0; i < n_; ++i)
    if (std::abs(dq_[i]) > step_limit_[i]) scale = std::min(scale, step_limit_[i] / std::abs(dq_[i]));
  dq_ *= scale;
}

IkSolver::Attempt IkSolver::Run(const Pose& target, int max_iterations, bool stop_on_stall) {
  Attempt a;
  double checkpoint_cost = kInf;
  bool posture_on = options_.posture_gain > 0;
  // The limit push stays on until convergence, in tracking solves too (the executor turns the
  // home posture off there, executor/carrier.cc): it is zero outside the last kLimitMargin of
  // each range, and its step is capped with the error (Step), so its second-order task error
  // shrinks with it. Where it does not (near a singularity, joints held by the velocity bounds),
  // the first iteration that fails to halve the squared error turns it off for the rest of the
  // solve. A solve that starts converged (a still target) moves nothing.
  bool limits_on = options_.limit_gain > 0;
  double previous_cost = kInf;
  for (int it = 0;; ++it) {
    Evaluate(target);
    ++iterations_;
    const double cost = e_.squaredNorm();
    if (!std::isfinite(cost)) break;
    const bool converged =
        pos_err_ < options_.pos_tolerance_m && rot_err_ < options_.rot_tolerance_rad;
    if (converged || cost < best_cost_) {
      best_cost_ = converged ? -1.0 : cost;  // a converged iterate beats any other
      best_q_ = q_;
      best_pos_err_ = pos_err_;
      best_rot_err_ = rot_err_;
    }
    if (converged) {
      a.converged = true;
      break;
    }
    if (it >= max_iterations) break;
    if (it % kStallWindow == 0) {
      if (stop_on_stall && cost > kStallRatio * checkpoint_cost) break;
      checkpoint_cost = cost;
    }
    const double lambda = options_.damping + options_.error_damping * cost;
    // The posture term shapes the path while the error is large; once the error has dropped
    // below posture_min_error_m it stays off, so its second-order task error cannot keep the
    // solve from converging.
    if (std::sqrt(cost) <= options_.posture_min_error_m) posture_on = false;
    if (cost > kPushStallRatio * previous_cost) limits_on = false;
    previous_cost = cost;
    Step(lambda, posture_on, limits_on);
    q_ += dq_;
    q_ = q_.cwiseMax(lower_).cwiseMin(upper_);
  }
  return a;
}

void IkSolver::RandomQ() {
  for (int i = 0; i < n_; ++i) {
    const double lo = std::isfinite(lower_[i]) ? lower_[i] : -kPi;
    const double hi = std::isfinite(upper_[i]) ? upper_[i] : kPi;
    q_[i] = rng_.Uniform(lo, hi);
  }
}

bool IkSolver::SetTarget(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed,
                         double dt_s, IkResult* out) {
  const auto& joints = robot_->joints();
  for (int i = 0; i < n_; ++i) {
    lower_[i] = joints[i].lower;
    upper_[i] = joints[i].upper;
    step_limit_[i] =
        joints[i].kind == JointKind::kPrismatic ? options_.max_step_m : options_.max_step_rad;
    const double s = (seed.size() == n_ && std::isfinite(seed[i])) ? seed[i] : joints[i].home;
    q_[i] = std::clamp(s, lower_[i], upper_[i]);
  }
  best_q_ = q_;
  best_cost_ = kInf;
  best_pos_err_ = kInf;
  best_rot_err_ = kInf;
  iterations_ = 0;
  if (out->q.size() != n_) out->q.resize(n_);
  if (IkInputValid(target_world, dt_s)) return true;
  out->q = q_;
  out->status = IkStatus::kUnreachable;
  out->pos_err_m = kInf;
  out->rot_err_rad = kInf;
  out->iterations = 0;
  out->attempts = 0;
  return false;
}

void IkSolver::Finish(int attempts, IkResult* out) {
  out->q = best_q_;
  out->pos_err_m = best_pos_err_;
  out->rot_err_rad = best_rot_err_;
  out->iterations = iterations_;
  out->attempts = attempts;
  if (best_pos_err_ < options_.pos_tolerance_m && best_rot_err_ < options_.rot_tolerance_rad)
    out->status = IkStatus::kConverged;
  else if (best_pos_err_ > options_.unreachable_pos_m ||
           best_rot_err_ > options_.unreachable_rot_rad)
    out->status = IkStatus::kUnreachable;
  else
    out->status = IkStatus::kMaxIterations;
}

void IkSolver::Solve(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed,
                     IkResult* out) {
  if (!SetTarget(target_world, seed, 0.0, out)) return;
  Pose target{target_world.pos, target_world.quat.normalized()};
  int attempts = 1;
  bool converged = Run(target, options_.max_iterations, true).converged;
  while (!converged && attempts <= options_.restarts) {
    RandomQ();
    converged = Run(target, options_.max_iterations, true).converged;
    ++attempts;
  }
  Finish(attempts, out);
}

IkResult IkSolver::Solve(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed) {
  IkResult out;
  Solve(target_world, seed, &out);
  return out;
}

void IkSolver::Track(const Pose& target_world, const Eigen::Ref<const Eigen::VectorXd>& seed,
                     double dt_s, IkResult* out) {
  if (!SetTarget(target_world, seed, dt_s, out)) return;
  if (dt_s > 0) {
    const auto& joints = robot_->joints();
    for (int i = 0; i < n_; ++i) {
      const double reach = joints[i].max_velocity * dt_s;
      lower_[i] = std::max(lower_[i], q_[i] - reach);
      upper_[i] = std::min(upper_[i], q_[i] + reach);
    }
  }
  Pose target{target_world.pos, target_world.quat.normalized()};
  Run(target, options_.tracking_iterations, false);
  Finish(1, out);
}

Pose IkSolver::ToolPose(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return robot_->ToolPose(q, d_.get());
}

Eigen::MatrixXd IkSolver::ToolJacobian(const Eigen::Ref<const Eigen::VectorXd>& q) {
  q_ = q;
  Evaluate(Pose{});
  Eigen::MatrixXd jac = jac_;
  jac.bottomRows<3>() /= options_.rotation_scale_m;
  return jac;
}

}  // namespace sa::robots
