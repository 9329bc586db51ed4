#include "robots/report.h"

#include <sstream>

#include "common/config.h"

namespace sa::robots {
namespace {

std::vector<std::string> SplitCsv(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream ss(csv);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

RobotOverrides ParseOverrides(const std::string& lock_csv, const std::string& unlock_csv) {
  RobotOverrides o;
  o.lock = SplitCsv(lock_csv);
  o.unlock = SplitCsv(unlock_csv);
  return o;
}

Json PoseJson(const Pose& p) {
  Json j = Json::MakeObject();
  j["pos"] = std::vector<double>{p.pos.x(), p.pos.y(), p.pos.z()};
  j["quat"] = std::vector<double>{p.quat.w(), p.quat.x(), p.quat.y(), p.quat.z()};
  return j;
}

Json RobotInfoJson(const Robot& robot) {
  Json j = Json::MakeObject();
  j["name"] = robot.name();
  j["config"] = robot.config_path();
  j["mjcf"] = robot.mjcf_path();
  j["base_body"] = robot.base_body_name();
  j["tool_site"] = robot.tool_site_name();
  j["ft_site"] = robot.ft_site_name();
  j["dof"] = robot.dof();
  auto joints_json = [](const std::vector<IkJoint>& joints) {
    Json arr = Json::MakeArray();
    for (const IkJoint& jt : joints) {
      Json e = Json::MakeObject();
      e["name"] = jt.name;
      e["kind"] = JointKindName(jt.kind);
      e["lower"] = jt.lower;  // non-finite (continuous) becomes null
      e["upper"] = jt.upper;
      e["max_velocity"] = jt.max_velocity;
      e["home"] = jt.home;
      e["posture_weight"] = jt.posture_weight;
      e["actuated"] = jt.actuator_id >= 0;
      arr.Push(e);
    }
    return arr;
  };
  j["joints"] = joints_json(robot.joints());
  j["locked_joints"] = joints_json(robot.locked_joints());
  MjDataPtr d = robot.MakeData();
  const Pose tool_world = robot.ToolPose(robot.home(), d.get());
  j["tool_at_home_base"] = PoseJson(robot.WorldToBase(tool_world));
  j["tool_at_home_world"] = PoseJson(tool_world);
  j["base_world"] = PoseJson(robot.base_pose());
  return j;
}

Eigen::VectorXd QFromList(const Robot& robot, const std::vector<double>& values,
                          const std::string& option) {
  if (static_cast<int>(values.size()) != robot.dof())
    throw InputError(option + ": expected " + std::to_string(robot.dof()) +
                     " joint values (the IK joints of " + robot.config_path() + "), got " +
                     std::to_string(values.size()));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), robot.dof());
}

}  // namespace sa::robots
