// `skillagent plan`: the task's plan, checked before execution (executor/plan.h): every pose
// the hand must reach for a task model on a robot at the scene's placement, solved as the run
// solves them, with the joint-limit margin, the manipulability and, for the first unreachable
// pose, the pose, the joint at its limit and the miss. Exit 1 if a pose is unreachable.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "common/rng.h"
#include "envs/env_config.h"
#include "executor/plan.h"
#include "executor/run.h"
#include "executor/task_model.h"
#include "executor/world.h"
#include "robots/robot.h"

namespace sa::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct PlanArgs {
  std::string task, robot, envs_dir, json;
  double error_scale = 1.0;
  int trials = 0;
  uint64_t seed = 1;
};

std::string EnvFile(const std::string& base_skill) {
  if (base_skill == "PR-PR") return "pr_pr.yaml";
  if (base_skill == "RV-RV") return "rv_rv.yaml";
  return "pc1_pc1.yaml";
}

/// What the plan reads of each contact skill's agent (step, ramp, coupling, wrist, control
/// period, trained error range), from its env config as `run` reads it; no controller.
executor::AgentSet PlanAgents(const executor::TaskModel& model, const std::string& envs_dir) {
  executor::AgentSet set;
  set.kind = "plan";
  std::set<std::string> bases;
  for (const executor::Task& t : model.tasks)
    if (!executor::BaseSkillOf(t.skill).empty()) bases.insert(executor::BaseSkillOf(t.skill));
  for (const std::string& b : bases) {
    const envs::EnvConfig env = envs::LoadEnvConfig(envs_dir + "/" + EnvFile(b));
    executor::SkillAgent s;
    s.base_skill = b;
    s.agent = envs::AgentConfigFrom(env);
    s.control_period_s = env.common.timestep_s * env.common.substeps;
    s.coupling_stiffness_n_per_m = env.common.weld_stiffness_n_per_m;
    s.coupling_damping_ratio_s = env.common.weld_damping_ratio_s;
    s.wrist_stiffness_nm_per_rad = env.common.wrist_stiffness_nm_per_rad;
    s.max_error_deg = env.common.max_error_deg;
    set.agents.push_back(s);
  }
  return set;
}

std::string Margin(const executor::TaskPlan& t) {
  if (!std::isfinite(t.min_margin)) return "-";
  char buf[48];
  if (t.margin_prismatic)
    std::snprintf(buf, sizeof buf, "%.1f mm (%.0f%%)", 1e3 * t.min_margin,
                  100 * t.min_margin_fraction);
  else
    std::snprintf(buf, sizeof buf, "%.1f deg (%.0f%%)", t.min_margin * 180 / kPi,
                  100 * t.min_margin_fraction);
  return buf;
}

void PrintPlan(const executor::Plan& plan, std::FILE* out) {
  const executor::Pose& s = plan.placement.nominal;
  const double yaw = 2 * std::atan2(s.quat.z(), s.quat.w()) * 180 / kPi;
  std::fprintf(out, "plan: %s on %s, scene at (%.3f, %.3f, %.3f) m yaw %.1f deg: %s (%.2f s)\n",
               plan.task_model.c_str(), plan.robot.c_str(), s.pos.x(), s.pos.y(), s.pos.z(), yaw,
               plan.reachable() ? "reachable" : "UNREACHABLE", plan.wall_time_s);
  std::fprintf(out, "%-4s %-8s %-14s %-9s %6s %16s  %-22s %9s\n", "task", "skill", "written",
               "reachable", "poses", "margin", "margin joint", "min manip");
  for (const executor::TaskPlan& t : plan.tasks) {
    char manip[32] = "-";
    if (std::isfinite(t.min_manipulability))
      std::snprintf(manip, sizeof manip, "%.4f", t.min_manipulability);
    std::fprintf(out, "%-4d %-8s %-14s %-9s %6d %16s  %-22s %9s\n", t.index, t.skill.c_str(),
                 t.written.c_str(), t.reachable ? "yes" : "NO", t.poses, Margin(t).c_str(),
                 t.margin_joint.c_str(), manip);
  }
  if (!plan.reachable()) std::fprintf(out, "%s\n", executor::PlanDiagnosis(plan).c_str());
}

void RunPlan(const PlanArgs& a_in) {
  PlanArgs a = a_in;
  if (a.envs_dir.empty()) a.envs_dir = SourceDir() + "/configs/envs";
  const executor::TaskModel model = executor::LoadTaskModel(a.task);
  auto robot = robots::Robot::Load(a.robot);
  auto world = executor::World::Build(robot, model.scene, executor::GraspedObjects(model));
  const executor::AgentSet agents = PlanAgents(model, a.envs_dir);
  executor::PlanOptions opt;
  opt.error_scale = a.error_scale;
  const executor::Plan plan =
      executor::PlanTasks(*world, model, agents, executor::NominalPlacement(*world), opt);
  PrintPlan(plan, HumanFile(a.json));
  Json j = executor::PlanJson(plan);
  // Each randomised trial's own plan (its placement drawn as `run` draws trial k's).
  int reachable = 0;
  std::string first;
  if (a.trials > 0) {
    executor::RunOptions ro;
    ro.error_scale = a.error_scale;
    Json bad = Json::MakeArray();
    for (int k = 0; k < a.trials; ++k) {
      Rng rng(StreamSeed(a.seed, static_cast<uint64_t>(k)));
      const executor::PlanPlacement place{world->scene_pose(),
                                          executor::TrialScenePose(*world, ro, &rng)};
      const executor::Plan p = executor::PlanTasks(*world, model, agents, place, opt);
      if (p.reachable()) {
        ++reachable;
        continue;
      }
      Json b;
      b["trial"] = k;
      b["diagnosis"] = executor::PlanDiagnosis(p);
      bad.Push(b);
      if (first.empty()) first = "trial " + std::to_string(k) + ": " + executor::PlanDiagnosis(p);
    }
    std::fprintf(HumanFile(a.json), "trials: %d of %d plans reachable (seed %llu)%s%s\n", reachable,
                 a.trials, static_cast<unsigned long long>(a.seed), first.empty() ? "" : "; first ",
                 first.c_str());
    Json t;
    t["count"] = a.trials;
    t["seed"] = a.seed;
    t["reachable"] = reachable;
    t["unreachable"] = bad;
    j["trials"] = t;
  }
  if (!a.json.empty()) WriteJson(a.json, j);
  if (!plan.reachable()) throw JobFailed(executor::PlanDiagnosis(plan));
  if (!first.empty())
    throw JobFailed(std::to_string(a.trials - reachable) + " of " + std::to_string(a.trials) +
                    " trials' plans unreachable; " + first);
}

void SetupPlan(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  auto* cmd = app.add_subcommand(
      "plan", "Check a task model's plan on a robot before execution: every hand pose solved as "
              "`run` solves it (exit 1 if one is unreachable)");
  cmd->add_option("--task", args->task, "Task model (configs/tasks/*.yaml)")->required();
  cmd->add_option("--robot", args->robot, "Robot config (configs/robots/*.yaml)")->required();
  cmd->add_option("--envs", args->envs_dir,
                  "Folder of the skills' env configs (default: configs/envs): step, coupling, "
                  "wrist, trained error range");
  AddNumber(cmd, "--error-scale", args->error_scale,
            "The skills' error range as a multiple of each one's trained range (0: the "
            "demonstration exactly)",
            0.0, 5.0);
  AddNumber(cmd, "--trials", args->trials,
            "Also plan N randomised trials, each at its own placement (trial k as `run` draws it)",
            0, 1000000);
  AddNumber(cmd, "--seed", args->seed, "Seed of the trials", 0, UINT64_MAX);
  cmd->add_option("--json", args->json, "Write the plan as JSON to FILE ('-' for stdout)");
  cmd->callback([args] { RunPlan(*args); });
}

}  // namespace
}  // namespace sa::cli

SA_REGISTER_VERB("plan", sa::cli::SetupPlan);
