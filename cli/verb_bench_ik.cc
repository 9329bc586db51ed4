// `skillagent bench ik`: IK success rate and speed on random targets.
//   global:   target = FK(random q within limits), solve from home (restarts allowed).
//   tracking: a random joint-space walk whose tool moves <= 5 mm / 1 deg per step; each step is
//             one Track() call seeded with the previous solution (what a skill agent does).
// Reports solve_rate, median_us, p99_us (and more) per mode.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "common/rng.h"
#include "robots/ik.h"
#include "robots/report.h"
#include "robots/robot.h"

namespace {

using sa::Json;
using sa::robots::IkResult;
using sa::robots::IkSolver;
using sa::robots::IkStatus;
using sa::robots::Pose;
using sa::robots::Robot;
using Clock = std::chrono::steady_clock;

struct BenchArgs {
  std::string robot;
  std::string lock;
  std::string unlock;
  std::string json;
  std::string mode = "both";
  int samples = 1000;
  uint64_t seed = 1;
  int walk_steps = 200;
};

Eigen::VectorXd RandomQ(const Robot& robot, sa::Rng& rng, double margin) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const auto& j = robot.joints()[i];
    double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
    double hi = std::isfinite(j.upper) ? j.upper : M_PI;
    const double shrink = margin * (hi - lo);
    q[i] = rng.Uniform(lo + shrink, hi - shrink);
  }
  return q;
}

// Timing and outcome statistics of one mode.
struct Stats {
  std::vector<double> us;
  int converged = 0;
  int unreachable = 0;
  long iterations = 0;
  long attempts = 0;

  void Add(double t_us, const IkResult& r) {
    us.push_back(t_us);
    converged += r.status == IkStatus::kConverged;
    unreachable += r.status == IkStatus::kUnreachable;
    iterations += r.iterations;
    attempts += r.attempts;
  }

  Json ToJson() {
    Json j = Json::MakeObject();
    const int n = static_cast<int>(us.size());
    std::vector<double> sorted = us;
    std::sort(sorted.begin(), sorted.end());
    auto pct = [&](double p) {
      return n ? sorted[std::min(n - 1, static_cast<int>(std::floor(p * (n - 1) + 0.5)))] : 0.0;
    };
    double sum = 0;
    for (double t : us) sum += t;
    j["samples"] = n;
    j["solve_rate"] = n ? static_cast<double>(converged) / n : 0.0;
    j["failures"] = n - converged;
    j["unreachable"] = unreachable;
    j["median_us"] = pct(0.5);
    j["p99_us"] = pct(0.99);
    j["mean_us"] = n ? sum / n : 0.0;
    j["max_us"] = n ? sorted.back() : 0.0;
    j["mean_iterations"] = n ? static_cast<double>(iterations) / n : 0.0;
    j["mean_attempts"] = n ? static_cast<double>(attempts) / n : 0.0;
    return j;
  }
};

double Microseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

Stats BenchGlobal(std::shared_ptr<const Robot> robot, const BenchArgs& a) {
  sa::robots::IkOptions o = robot->ik_options();
  o.seed = a.seed;
  IkSolver solver(robot, o);
  auto d = robot->MakeData();
  sa::Rng rng(a.seed);
  Stats s;
  IkResult r;
  for (int i = 0; i < a.samples; ++i) {
    const Pose target = robot->ToolPose(RandomQ(*robot, rng, 0.0), d.get());
    const auto t0 = Clock::now();
    solver.Solve(target, robot->home(), &r);
    s.Add(Microseconds(t0, Clock::now()), r);
  }
  return s;
}

// One step of the reference walk: a smooth random joint direction scaled so that the tool moves
// at most 5 mm and 1 deg (linearised with the Jacobian, then exact by FK).
Eigen::VectorXd WalkStep(const Robot& robot, IkSolver& solver, const Eigen::VectorXd& q,
                         Eigen::VectorXd* dir, sa::Rng& rng) {
  for (int i = 0; i < dir->size(); ++i) (*dir)[i] = 0.8 * (*dir)[i] + 0.6 * rng.Normal();
  const Eigen::VectorXd dx = solver.ToolJacobian(q) * (*dir);
  const double dp = dx.head<3>().norm(), dr = dx.tail<3>().norm();
  const double scale = std::min(0.005 / std::max(dp, 1e-12), (M_PI / 180) / std::max(dr, 1e-12));
  Eigen::VectorXd next = q + scale * (*dir);
  for (int i = 0; i < next.size(); ++i) {
    const auto& j = robot.joints()[i];
    if (next[i] > j.upper || next[i] < j.lower) (*dir)[i] = -(*dir)[i];  // bounce off limits
  }
  robot.Clamp(next);
  return next;
}

Stats BenchTracking(std::shared_ptr<const Robot> robot, const BenchArgs& a, Json* extra) {
  IkSolver solver(robot);
  IkSolver walker(robot);  // Jacobians for the reference walk (not timed)
  auto d = robot->MakeData();
  sa::Rng rng(a.seed + 1000003);
  Stats s;
  IkResult r;
  Eigen::VectorXd q_ref, q, dir = Eigen::VectorXd::Zero(robot->dof());
  double step_m = 0, step_rad = 0;
  for (int i = 0; i < a.samples; ++i) {
    if (i % a.walk_steps == 0) {  // a new walk from a random configuration
      q_ref = RandomQ(*robot, rng, 0.05);
      q = q_ref;
      dir.setZero();
    }
    const Pose from = robot->ToolPose(q, d.get());
    q_ref = WalkStep(*robot, walker, q_ref, &dir, rng);
    const Pose target = robot->ToolPose(q_ref, d.get());
    step_m += (target.pos - from.pos).norm();
    step_rad += sa::robots::RotationError(target.quat, from.quat).norm();
    const auto t0 = Clock::now();
    solver.Track(target, q, 0.0, &r);
    s.Add(Microseconds(t0, Clock::now()), r);
    q = r.q;
  }
  (*extra)["mean_step_m"] = a.samples ? step_m / a.samples : 0.0;
  (*extra)["mean_step_rad"] = a.samples ? step_rad / a.samples : 0.0;
  return s;
}

std::string Summary(Stats& s) {
  const int n = static_cast<int>(s.us.size());
  std::vector<double> sorted = s.us;
  std::sort(sorted.begin(), sorted.end());
  char buf[200];
  std::snprintf(buf, sizeof(buf), "solve_rate %.4f%% (%d/%d)  median %.1f us  p99 %.1f us",
                n ? 100.0 * s.converged / n : 0.0, s.converged, n,
                n ? sorted[n / 2] : 0.0,
                n ? sorted[std::min(n - 1, static_cast<int>(0.99 * (n - 1) + 0.5))] : 0.0);
  return buf;
}

void RunBenchIk(const BenchArgs& a) {
  auto robot = Robot::Load(a.robot, sa::robots::ParseOverrides(a.lock, a.unlock));
  Json j = Json::MakeObject();
  j["robot"] = robot->name();
  j["config"] = robot->config_path();
  j["dof"] = robot->dof();
  j["joints"] = Json::MakeArray();
  for (const auto& jt : robot->joints()) j["joints"].Push(jt.name);
  j["locked"] = Json::MakeArray();
  for (const auto& jt : robot->locked_joints()) j["locked"].Push(jt.name);
  j["samples"] = a.samples;
  j["seed"] = static_cast<uint64_t>(a.seed);
  j["pos_tolerance_m"] = robot->ik_options().pos_tolerance_m;
  j["rot_tolerance_rad"] = robot->ik_options().rot_tolerance_rad;
  std::ostream& human = sa::cli::HumanOut(a.json);
  human << robot->name() << " (" << robot->dof() << " IK joints), " << a.samples
        << " samples, seed " << a.seed << "\n";
  if (a.mode == "global" || a.mode == "both") {
    Stats s = BenchGlobal(robot, a);
    j["global"] = s.ToJson();
    human << "global:   " << Summary(s) << "\n";
  }
  if (a.mode == "tracking" || a.mode == "both") {
    Json extra = Json::MakeObject();
    Stats s = BenchTracking(robot, a, &extra);
    Json t = s.ToJson();
    t["mean_step_m"] = extra["mean_step_m"];
    t["mean_step_rad"] = extra["mean_step_rad"];
    t["walk_steps"] = a.walk_steps;
    j["tracking"] = t;
    human << "tracking: " << Summary(s) << "\n";
  }
  if (!a.json.empty()) sa::WriteJson(a.json, j);
}

void SetupBenchIk(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("ik", "IK solve rate and time: global and tracking modes");
  cmd->add_option("--robot", args->robot, "Robot config, e.g. configs/robots/fetch.yaml")
      ->required();
  sa::cli::AddNumber(cmd, "--samples", args->samples, "Targets per mode (default 1000)", 1,
                     100000000);
  sa::cli::AddNumber(cmd, "--seed", args->seed, "Random seed (default 1)", 0, UINT64_MAX);
  cmd->add_option("--json", args->json, "Write results as JSON to FILE ('-' for stdout)");
  cmd->add_option("--mode", args->mode, "global, tracking or both (default)")
      ->check(CLI::IsMember({"global", "tracking", "both"}));
  cmd->add_option("--lock", args->lock, "Comma-separated IK joints to hold at home");
  cmd->add_option("--unlock", args->unlock, "Comma-separated config joints to add to the IK");
  sa::cli::AddNumber(cmd, "--walk-steps", args->walk_steps,
                     "Tracking: steps per random walk before a new random start (default 200)", 1,
                     100000000);
  cmd->callback([args] { RunBenchIk(*args); });
}

}  // namespace
SA_REGISTER_VERB("bench ik", SetupBenchIk);
