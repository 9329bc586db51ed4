// `skillagent robot info|fk|ik`: inspect a robot adapter config, its forward and inverse
// kinematics. Poses on the command line and in the output are in the robot's base frame
// (Fetch base_link, Nextage WAIST); quaternions are w,x,y,z.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "robots/ik.h"
#include "robots/report.h"
#include "robots/robot.h"

namespace {

using sa::Json;
using sa::robots::IkResult;
using sa::robots::IkSolver;
using sa::robots::Pose;
using sa::robots::Robot;

// Bounds of the numbers on the command line: joint values (rad or m) and base-frame positions.
constexpr double kMaxJointValue = 100;
constexpr double kMaxPositionM = 100;

struct RobotArgs {
  std::string robot;
  std::string lock;
  std::string unlock;
  std::string json;
};

void AddRobotOptions(CLI::App* cmd, RobotArgs* a) {
  cmd->add_option("--robot", a->robot, "Robot config, e.g. configs/robots/fetch.yaml")->required();
  cmd->add_option("--lock", a->lock, "Comma-separated IK joints to hold at home");
  cmd->add_option("--unlock", a->unlock, "Comma-separated config joints to add to the IK");
  cmd->add_option("--json", a->json, "Write results as JSON to FILE ('-' for stdout)");
}

std::shared_ptr<const Robot> LoadRobot(const RobotArgs& a) {
  return Robot::Load(a.robot, sa::robots::ParseOverrides(a.lock, a.unlock));
}

std::string Vec(const Eigen::VectorXd& v) {
  std::ostringstream ss;
  ss << std::setprecision(6);
  for (int i = 0; i < v.size(); ++i) ss << (i ? "," : "") << v[i];
  return ss.str();
}

void PrintPose(std::ostream& out, const char* label, const Pose& p) {
  out << std::fixed << std::setprecision(5) << label << " pos " << p.pos.x() << "," << p.pos.y()
      << "," << p.pos.z() << "  quat(w,x,y,z) " << p.quat.w() << "," << p.quat.x() << ","
      << p.quat.y() << "," << p.quat.z() << "\n"
      << std::defaultfloat;
}

void RunInfo(const RobotArgs& a) {
  auto robot = LoadRobot(a);
  Json info = sa::robots::RobotInfoJson(*robot);
  std::ostream& human = sa::cli::HumanOut(a.json);
  human << robot->name() << ": " << robot->dof() << " IK joints, MJCF " << robot->mjcf_path()
        << "\n";
  for (const auto& j : robot->joints())
    human << "  " << std::left << std::setw(22) << j.name << std::setw(11)
          << sa::robots::JointKindName(j.kind) << " [" << j.lower << ", " << j.upper << "]  vmax "
          << j.max_velocity << "  home " << j.home << "\n";
  for (const auto& j : robot->locked_joints())
    human << "  (locked) " << j.name << " at " << j.home << "\n";
  auto d = robot->MakeData();
  PrintPose(human, "tool at home (base frame):",
            robot->WorldToBase(robot->ToolPose(robot->home(), d.get())));
  if (!a.json.empty()) sa::WriteJson(a.json, info);
}

void RunFk(const RobotArgs& a, const std::vector<double>& q_list) {
  auto robot = LoadRobot(a);
  Eigen::VectorXd q = robot->home();
  if (!q_list.empty()) q = sa::robots::QFromList(*robot, q_list, "--q");
  auto d = robot->MakeData();
  const Pose tool_world = robot->ToolPose(q, d.get());
  const Pose tool_base = robot->WorldToBase(tool_world);
  PrintPose(sa::cli::HumanOut(a.json), "tool (base frame):", tool_base);
  Json j = Json::MakeObject();
  j["robot"] = robot->name();
  j["q"] = std::vector<double>(q.data(), q.data() + q.size());
  j["within_limits"] = robot->WithinLimits(q);
  j["frame"] = robot->base_body_name();
  j["pos"] = std::vector<double>{tool_base.pos.x(), tool_base.pos.y(), tool_base.pos.z()};
  j["quat"] = std::vector<double>{tool_base.quat.w(), tool_base.quat.x(), tool_base.quat.y(),
                                  tool_base.quat.z()};
  j["tool_world"] = sa::robots::PoseJson(tool_world);
  if (!a.json.empty()) sa::WriteJson(a.json, j);
}

struct IkArgs {
  std::vector<double> pos;
  std::vector<double> quat;
  std::vector<double> seed;
  std::string mode = "global";
  double dt_s = 0;
};

void RunIk(const RobotArgs& a, const IkArgs& k) {
  auto robot = LoadRobot(a);
  const std::vector<double>& pos = k.pos;
  const std::vector<double>& quat = k.quat;
  if (pos.size() != 3) throw sa::InputError("--pos: expected x,y,z");
  if (quat.size() != 4) throw sa::InputError("--quat: expected w,x,y,z");
  Pose target_base;
  target_base.pos = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  target_base.quat = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]);
  // Refused, not solved for: Inf/NaN, a quaternion far from unit norm, a bad time step.
  if (const std::string why = sa::robots::IkInputProblem(target_base, k.dt_s); !why.empty())
    throw sa::InputError("robot ik --pos " + sa::cli::NumberListText(pos) + " --quat " +
                         sa::cli::NumberListText(quat) + " --dt " +
                         std::to_string(k.dt_s) + ": " + why);
  target_base.quat.normalize();
  Eigen::VectorXd seed = robot->home();
  if (!k.seed.empty())
    seed = sa::robots::QFromList(*robot, k.seed, "--seed-q");
  IkSolver solver(robot);
  IkResult r;
  if (k.mode == "track")
    solver.Track(robot->BaseToWorld(target_base), seed, k.dt_s, &r);
  else
    solver.Solve(robot->BaseToWorld(target_base), seed, &r);
  sa::cli::HumanOut(a.json) << "status " << sa::robots::IkStatusName(r.status) << "  q " << Vec(r.q)
                            << "\n  pos_err_m " << r.pos_err_m << "  rot_err_rad " << r.rot_err_rad
                            << "  iterations " << r.iterations << "  attempts " << r.attempts
                            << "\n";
  Json j = Json::MakeObject();
  j["robot"] = robot->name();
  j["status"] = sa::robots::IkStatusName(r.status);
  j["q"] = std::vector<double>(r.q.data(), r.q.data() + r.q.size());
  j["joints"] = Json::MakeArray();
  for (const auto& jt : robot->joints()) j["joints"].Push(jt.name);
  j["pos_err_m"] = r.pos_err_m;
  j["rot_err_rad"] = r.rot_err_rad;
  j["iterations"] = r.iterations;
  j["attempts"] = r.attempts;
  j["target_base"] = sa::robots::PoseJson(target_base);
  if (!a.json.empty()) sa::WriteJson(a.json, j);
  if (r.status != sa::robots::IkStatus::kConverged)
    throw sa::JobFailed(std::string("IK did not converge: ") + sa::robots::IkStatusName(r.status));
}

void SetupRobot(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Robot adapters: joints, forward and inverse kinematics");
  robot->require_subcommand(1);

  auto info_args = std::make_shared<RobotArgs>();
  auto* info = robot->add_subcommand("info", "Joints, limits and the tool pose at home");
  AddRobotOptions(info, info_args.get());
  info->callback([info_args] { RunInfo(*info_args); });

  auto fk_args = std::make_shared<RobotArgs>();
  auto fk_q = std::make_shared<std::vector<double>>();
  auto* fk = robot->add_subcommand("fk", "Tool site pose (base frame) for joint values");
  AddRobotOptions(fk, fk_args.get());
  sa::cli::AddNumberList(fk, "--q", *fk_q, "IK joint values q1,q2,... in rad or m (default: home)",
                         -kMaxJointValue, kMaxJointValue);
  fk->callback([fk_args, fk_q] { RunFk(*fk_args, *fk_q); });

  auto ik_args = std::make_shared<RobotArgs>();
  auto ik_k = std::make_shared<IkArgs>();
  auto* ik = robot->add_subcommand("ik", "Joint values for a tool pose (base frame); exit 1 if "
                                         "the IK does not converge");
  AddRobotOptions(ik, ik_args.get());
  sa::cli::AddNumberList(ik, "--pos", ik_k->pos, "Target position x,y,z (m)", -kMaxPositionM,
                         kMaxPositionM)
      ->required();
  sa::cli::AddNumberList(ik, "--quat", ik_k->quat, "Target orientation w,x,y,z (unit)", -1.0, 1.0)
      ->required();
  sa::cli::AddNumberList(ik, "--seed-q", ik_k->seed, "Start configuration (default: home)",
                         -kMaxJointValue, kMaxJointValue);
  ik->add_option("--mode", ik_k->mode, "global (restarts) or track (one attempt from the seed)")
      ->check(CLI::IsMember({"global", "track"}));
  sa::cli::AddNumber(ik, "--dt", ik_k->dt_s,
                     "track: time step (s); each joint stays within max_velocity * dt of the seed",
                     0.0, 10.0);
  ik->callback([ik_args, ik_k] { RunIk(*ik_args, *ik_k); });
}

}  // namespace
SA_REGISTER_VERB("robot", SetupRobot);
