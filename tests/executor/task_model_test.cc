// Task models (executor/task_model.h): parsing, inheritance, aliases, every rejection with its
// file:line and key, the taxonomy's sequence rule, the shipped configs/tasks/, and the CLI's
// `task check` exit codes.
#include "executor/task_model.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "common/config.h"

namespace {

using sa::InputError;
using sa::executor::LoadTaskModel;
using sa::executor::ParseTaskModel;
using sa::executor::Task;
using sa::executor::TaskModel;

// Lines 1-7; the grasp is tasks[0] at t.yaml:4, the next task starts at line 8.
const std::string kHead =
    "name: t\n"
    "scene: s.xml\n"
    "tasks:\n"
    "  - skill: grasp\n"
    "    object: drawer\n"
    "    approach_direction: [1, 0, 0]\n"
    "    end_position: [0, 0, 0]\n";

const std::string kOpen =
    "  - skill: drawer-open\n"
    "    detach_direction: [-1, 0, 0]\n"
    "    start_position: inherit\n"
    "    end_position: [-0.15, 0, 0]\n";

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseTaskModel(yaml, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

#define EXPECT_HAS(text, part) EXPECT_TRUE(Has(text, part)) << "'" << (part) << "' not in: " << (text)

TEST(TaskModel, ParsesGraspSkillRelease) {
  const TaskModel m = ParseTaskModel(kHead + kOpen + "  - skill: release\n", "dir/t.yaml");
  EXPECT_EQ(m.name, "t");
  EXPECT_EQ(m.scene, "dir/s.xml");
  ASSERT_EQ(m.tasks.size(), 3u);
  const Task& g = m.tasks[0];
  EXPECT_EQ(g.skill, "grasp");
  EXPECT_EQ(g.where, "dir/t.yaml:4");
  EXPECT_EQ(g.object, "drawer");
  EXPECT_TRUE(g.has("approach_direction"));
  EXPECT_FALSE(g.has("start_position"));  // defaulted, not given
  EXPECT_TRUE(g.defaulted.count("start_position"));
  EXPECT_TRUE(g.start_position.isApprox(Eigen::Vector3d(-0.10, 0, 0)));
  EXPECT_TRUE(g.object_upright_direction.isApprox(Eigen::Vector3d::UnitZ()));
  const Task& o = m.tasks[1];
  EXPECT_EQ(o.skill, "OP-PR");
  EXPECT_EQ(o.written, "drawer-open");
  EXPECT_EQ(o.where, "dir/t.yaml:8");
  EXPECT_EQ(o.object, "drawer");
  EXPECT_TRUE(o.detach_direction.isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(o.end_position.isApprox(Eigen::Vector3d(-0.15, 0, 0)));
  const Task& r = m.tasks[2];
  EXPECT_EQ(r.skill, "release");
  EXPECT_FALSE(r.has("withdraw_direction"));
  EXPECT_TRUE(r.withdraw_direction.isApprox(Eigen::Vector3d(-1, 0, 0)));  // minus the approach
  EXPECT_DOUBLE_EQ(r.withdraw_distance_m, 0.10);
}

TEST(TaskModel, InheritanceResolved) {
  const std::string yaml = kHead + kOpen +
                           "  - skill: PR-OP\n"
                           "    attach_direction: [1, 0, 0]\n"
                           "    start_position: inherit\n"
                           "    end_position: [0, 0, 0]\n";
  const TaskModel m = ParseTaskModel(yaml, "t.yaml");
  const Task& o = m.tasks[1];
  EXPECT_TRUE(o.has("start_position"));
  EXPECT_TRUE(o.inherited.count("start_position"));
  EXPECT_TRUE(o.start_position.isApprox(Eigen::Vector3d::Zero()));  // the grasp's end_position
  const Task& c = m.tasks[2];
  EXPECT_TRUE(c.start_position.isApprox(Eigen::Vector3d(-0.15, 0, 0)));  // drawer-open's end
  EXPECT_FALSE(c.inherited.count("end_position"));
  EXPECT_HAS(sa::executor::TaskParameterText(c), "start_position=[-0.15, 0, 0] (inherited)");
}

TEST(TaskModel, InheritsDerivedEndOfWipeAndDoor) {
  const std::string wipe =
      "name: w\nscene: s.xml\ntasks:\n"
      "  - {skill: grasp, object: eraser, approach_direction: [1, 0, 0], end_position: [0, 0, 0]}\n"
      "  - {skill: place, attach_direction: [1, 0, 0], start_position: inherit, end_position: [0.1, -0.15, 0]}\n"
      "  - {skill: wipe, surface_normal: [-1, 0, 0], wipe_direction: [0, 1, 0], wipe_length_m: 0.3,"
      " target_force_n: 10, start_position: inherit}\n"
      "  - {skill: pick, detach_direction: [-1, 0, 0], start_position: inherit, end_position: [0, 0.15, 0]}\n";
  const TaskModel m = ParseTaskModel(wipe, "t.yaml");
  EXPECT_TRUE(m.tasks[2].derived.count("end_position"));
  EXPECT_FALSE(m.tasks[2].has("end_position"));
  EXPECT_TRUE(m.tasks[3].start_position.isApprox(Eigen::Vector3d(0.1, 0.15, 0)));

  const std::string door =
      "name: d\nscene: s.xml\ntasks:\n"
      "  - {skill: grasp, object: door, approach_direction: [1, 0, 0], end_position: [0, 0, 0]}\n"
      "  - {skill: OR-RV, rotation_axis: [0, 0, 1], rotation_center_position: [0, 0.5, 0],"
      " rotation_radius: 0.5, goal_angle_deg: 90, start_position: inherit}\n"
      "  - {skill: RV-RV, rotation_axis: [0, 0, 1], rotation_center_position: [0, 0.5, 0],"
      " rotation_radius: 0.5, goal_angle_deg: 10, start_position: inherit}\n";
  const TaskModel d = ParseTaskModel(door, "t.yaml");
  // (0,-0.5,0) about +z through (0,0.5,0) by 90 deg: (0.5, 0.5, 0).
  EXPECT_TRUE(d.tasks[1].end_position.isApprox(Eigen::Vector3d(0.5, 0.5, 0), 1e-9));
  EXPECT_TRUE(d.tasks[2].start_position.isApprox(Eigen::Vector3d(0.5, 0.5, 0), 1e-9));
}

TEST(TaskModel, AliasesResolveToCanonicalNames) {
  const std::pair<const char*, const char*> cases[] = {
      {"PTG31", "OP-PR"}, {"Drawer-open", "OP-PR"}, {"op-pr", "OP-PR"}};
  for (const auto& [alias, canonical] : cases) {
    std::string yaml = kHead + kOpen;
    yaml.replace(yaml.find("drawer-open"), 11, alias);
    const TaskModel m = ParseTaskModel(yaml, "t.yaml");
    EXPECT_EQ(m.tasks[1].skill, canonical) << alias;
    EXPECT_EQ(m.tasks[1].written, alias);
  }
  const std::string more =
      "name: w\nscene: s.xml\ntasks:\n"
      "  - {skill: GRASP, object: o, approach_direction: [1, 0, 0], end_position: [0, 0, 0]}\n"
      "  - {skill: PTG13, start_position: inherit, end_position: [0.1, 0, 0]}\n"
      "  - {skill: Wipe, surface_normal: [0, 0, 1], wipe_direction: [1, 0, 0], wipe_length_m: 0.3,"
      " target_force_n: 10, start_position: inherit}\n"
      "  - {skill: PTG11, detach_direction: [0, 0, 1], start_position: inherit, end_position: [0, 0, 0.1]}\n"
      "  - {skill: bring, start_position: inherit, end_position: [0, 0, 0.3],"
      " hand_trajectory: [[0, 0, 0.2], [0, 0, 0.25]]}\n";
  const TaskModel m = ParseTaskModel(more, "t.yaml");
  EXPECT_EQ(m.tasks[0].skill, "grasp");
  EXPECT_EQ(m.tasks[1].skill, "NC-PC-a");
  EXPECT_TRUE(m.tasks[1].defaulted.count("attach_direction"));  // the template's [0, 0, -1]
  EXPECT_TRUE(m.tasks[1].attach_direction.isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_EQ(m.tasks[2].skill, "PC1-PC1");
  EXPECT_EQ(m.tasks[3].skill, "PC-NC-a");
  EXPECT_EQ(m.tasks[4].skill, "NC-NC");
  ASSERT_EQ(m.tasks[4].hand_trajectory.size(), 2u);
  EXPECT_TRUE(m.tasks[4].hand_trajectory[1].isApprox(Eigen::Vector3d(0, 0, 0.25)));
  // The model ends holding: allowed.
  EXPECT_EQ(m.tasks.size(), 5u);
}

TEST(TaskModel, UnknownSkillListsCandidates) {
  std::string e = ErrorOf(kHead + "  - skill: teleport\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "'tasks[1].skill'");
  EXPECT_HAS(e, "unknown skill 'teleport'");
  e = ErrorOf(kHead + "  - skill: PC-NC\n");  // two scenarios: ambiguous
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "PC-NC-a");
  EXPECT_HAS(e, "PC-NC-b");
}

TEST(TaskModel, SkillWithoutAgentRefused) {
  std::string e = ErrorOf(kHead + "  - skill: door-close\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "'tasks[1].skill'");
  EXPECT_HAS(e, "no skill agent for 'RV-OR' yet");
  e = ErrorOf(kHead + "  - skill: TR-NC\n");
  EXPECT_HAS(e, "no skill agent for 'TR-NC' yet");
  // Every library skill either has a parameter table or is refused.
  EXPECT_EQ(sa::executor::SupportedSkills().size(), 9u);
}

TEST(TaskModel, MissingParameterRefused) {
  std::string e = ErrorOf(kHead +
                          "  - skill: drawer-open\n"
                          "    detach_direction: [-1, 0, 0]\n"
                          "    start_position: inherit\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "'tasks[1].end_position'");
  EXPECT_HAS(e, "missing");
  // No silent inheritance: an omitted start_position is missing, not inherited.
  e = ErrorOf(kHead +
              "  - skill: drawer-open\n"
              "    detach_direction: [-1, 0, 0]\n"
              "    end_position: [-0.15, 0, 0]\n");
  EXPECT_HAS(e, "'tasks[1].start_position'");
  EXPECT_HAS(e, "missing");
  e = ErrorOf("name: t\nscene: s.xml\ntasks:\n  - skill: grasp\n    approach_direction: [1, 0, 0]\n"
              "    end_position: [0, 0, 0]\n");
  EXPECT_HAS(e, "t.yaml:4");
  EXPECT_HAS(e, "'tasks[0].object'");
  e = ErrorOf(kHead + "  - object: x\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "'tasks[1].skill'");
  e = ErrorOf(kHead + kOpen.substr(0, kOpen.rfind("    end_position")) +
              "    end_position:\n");  // a key without a value
  EXPECT_HAS(e, "'tasks[1].end_position'");
}

TEST(TaskModel, UnknownParameterRefused) {
  // rotation_axis is a parameter of OR-RV, not of OP-PR.
  std::string e = ErrorOf(kHead + kOpen + "    rotation_axis: [0, 0, 1]\n");
  EXPECT_HAS(e, "t.yaml:12");
  EXPECT_HAS(e, "unknown key 'tasks[1].rotation_axis'");
  EXPECT_HAS(e, "not a parameter of OP-PR");
  e = ErrorOf(kHead + kOpen + "  - skill: release\n    approach_direction: [1, 0, 0]\n");
  EXPECT_HAS(e, "t.yaml:13");
  EXPECT_HAS(e, "unknown key 'tasks[2].approach_direction'");
  e = ErrorOf(kHead + "    joint: 3\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "unknown key 'tasks[0].joint'");
  e = ErrorOf(kHead + "robot: fetch\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "unknown key 'robot'");
}

// Found by fuzz_task_model (CI smoke): a list used as a task's key escaped as yaml-cpp's
// TypedBadConversion instead of an InputError.
TEST(TaskModel, ListOrMappingAsKeyRefused) {
  std::string e = ErrorOf(kHead + kOpen + "    ? [a, b]\n    : 1\n");
  EXPECT_HAS(e, "t.yaml:12");
  EXPECT_HAS(e, "a key under 'tasks[1]' is a list or mapping; keys are plain names");
  e = ErrorOf(kHead + "    {a: 1}: 2\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "is a list or mapping");
}

TEST(TaskModel, WrongTypesAndShapesRefused) {
  std::string e = ErrorOf(kHead + "  - skill: drawer-open\n    detach_direction: [-1, 0]\n");
  EXPECT_HAS(e, "t.yaml:9");
  EXPECT_HAS(e, "'tasks[1].detach_direction'");
  EXPECT_HAS(e, "expected 3 numbers, got 2");
  e = ErrorOf(kHead + "  - skill: drawer-open\n    detach_direction: [-1, zero, 0]\n");
  EXPECT_HAS(e, "t.yaml:9");
  EXPECT_HAS(e, "'tasks[1].detach_direction'");
  EXPECT_HAS(e, "expected a number");
  e = ErrorOf(kHead + "  - skill: drawer-open\n    detach_direction: west\n");
  EXPECT_HAS(e, "'tasks[1].detach_direction'");
  EXPECT_HAS(e, "expected a list of numbers");
  const std::string door =
      "  - skill: OR-RV\n"
      "    rotation_axis: [0, 0, 1]\n"
      "    rotation_center_position: [0, 0.5, 0]\n"
      "    rotation_radius: 0.5\n"
      "    start_position: inherit\n";
  e = ErrorOf(kHead + door + "    goal_angle_deg: sixty\n");
  EXPECT_HAS(e, "t.yaml:13");
  EXPECT_HAS(e, "'tasks[1].goal_angle_deg'");
  EXPECT_HAS(e, "expected a number, got 'sixty'");
  e = ErrorOf(kHead + door + "    goal_angle_deg: 60\n    hand_trajectory: [[0, 0, 0], [0.1, 0]]\n");
  EXPECT_HAS(e, "t.yaml:14");
  EXPECT_HAS(e, "'tasks[1].hand_trajectory[1]'");
  EXPECT_HAS(e, "3 numbers");
  e = ErrorOf("name: t\nscene: s.xml\ntasks:\n  - skill: grasp\n    object: [a, b]\n");
  EXPECT_HAS(e, "t.yaml:5");
  EXPECT_HAS(e, "'tasks[0].object'");
  e = ErrorOf("name: t\nscene: s.xml\ntasks: {skill: grasp}\n");
  EXPECT_HAS(e, "t.yaml:3");
  EXPECT_HAS(e, "'tasks'");
}

TEST(TaskModel, NonFiniteValuesRefused) {
  std::string e = ErrorOf(kHead + "  - skill: drawer-open\n    detach_direction: [.nan, 0, 0]\n");
  EXPECT_HAS(e, "t.yaml:9");
  EXPECT_HAS(e, "'tasks[1].detach_direction'");
  EXPECT_HAS(e, "finite");
  e = ErrorOf("name: t\nscene: s.xml\ntasks:\n  - skill: grasp\n    object: o\n"
              "    approach_direction: [1, 0, 0]\n    end_position: [0, .inf, 0]\n");
  EXPECT_HAS(e, "t.yaml:7");
  EXPECT_HAS(e, "'tasks[0].end_position'");
  EXPECT_HAS(e, "finite");
  e = ErrorOf(kHead + kOpen + "  - skill: release\n    withdraw_distance_m: .inf\n");
  EXPECT_HAS(e, "t.yaml:13");
  EXPECT_HAS(e, "'tasks[2].withdraw_distance_m'");
}

TEST(TaskModel, NonUnitAndZeroDirectionsRefused) {
  std::string e = ErrorOf(kHead + "  - skill: drawer-open\n    detach_direction: [-0.9, 0, 0]\n");
  EXPECT_HAS(e, "t.yaml:9");
  EXPECT_HAS(e, "'tasks[1].detach_direction'");
  EXPECT_HAS(e, "unit vector");
  e = ErrorOf(kHead + "  - skill: drawer-open\n    detach_direction: [0, 0, 0]\n");
  EXPECT_HAS(e, "'tasks[1].detach_direction'");
  EXPECT_HAS(e, "zero norm");
  // Within 1e-3 of unit norm: accepted and normalised.
  std::string ok = kHead + kOpen;
  ok.replace(ok.find("[-1, 0, 0]"), 10, "[-1.0005, 0, 0]");
  const TaskModel m = ParseTaskModel(ok, "t.yaml");
  EXPECT_NEAR(m.tasks[1].detach_direction.norm(), 1.0, 1e-12);
}

TEST(TaskModel, ParameterRelationsChecked) {
  // OP-PR must travel along its detach_direction.
  std::string bad = kHead + kOpen;
  bad.replace(bad.find("[-0.15, 0, 0]"), 13, "[0.15, 0, 0]");
  std::string e = ErrorOf(bad);
  EXPECT_HAS(e, "t.yaml:11");
  EXPECT_HAS(e, "'tasks[1].end_position'");
  EXPECT_HAS(e, "must be > 0");
  // Door: the radius must agree with the start's distance from the axis; the angle in (0, 180).
  const std::string door =
      "  - skill: OR-RV\n"
      "    rotation_axis: [0, 0, 1]\n"
      "    rotation_center_position: [0, 0.5, 0]\n"
      "    start_position: inherit\n";
  e = ErrorOf(kHead + door + "    rotation_radius: 0.7\n    goal_angle_deg: 60\n");
  EXPECT_HAS(e, "t.yaml:12");
  EXPECT_HAS(e, "'tasks[1].rotation_radius'");
  EXPECT_HAS(e, "10%");
  e = ErrorOf(kHead + door + "    rotation_radius: 0.52\n    goal_angle_deg: 180\n");
  EXPECT_HAS(e, "t.yaml:13");
  EXPECT_HAS(e, "'tasks[1].goal_angle_deg'");
  e = ErrorOf(kHead + door + "    rotation_radius: -0.5\n    goal_angle_deg: 60\n");
  EXPECT_HAS(e, "'tasks[1].rotation_radius'");
  EXPECT_HAS(e, "> 0");
  // Wipe: the direction lies in the surface.
  e = ErrorOf(kHead +
              "  - {skill: wipe, surface_normal: [-1, 0, 0], wipe_direction: [0.1, 0.995, 0],"
              " wipe_length_m: 0.3, target_force_n: 10, start_position: inherit}\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "'tasks[1].wipe_direction'");
  EXPECT_HAS(e, "orthogonal");
  // Grasp: the upright direction fixes the roll, so it must not be parallel to the approach.
  e = ErrorOf("name: t\nscene: s.xml\ntasks:\n  - skill: grasp\n    object: o\n"
              "    approach_direction: [0, 0, -1]\n    end_position: [0, 0, 0]\n");
  EXPECT_HAS(e, "t.yaml:6");
  EXPECT_HAS(e, "parallel");
  e = ErrorOf(kHead + "    object_upright_direction: [1, 0, 0]\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "'tasks[0].object_upright_direction'");
  EXPECT_HAS(e, "parallel");
}

TEST(TaskModel, InheritRefusedWhereNothingToInherit) {
  // A release's withdraw position is not a parameter: inheriting from it is refused (the only
  // task that may follow a release is a grasp).
  std::string e = ErrorOf(kHead + kOpen + "  - skill: release\n" +
                          "  - {skill: grasp, object: o, approach_direction: [1, 0, 0],"
                          " end_position: [0, 0, 0], start_position: inherit}\n");
  EXPECT_HAS(e, "t.yaml:13");
  EXPECT_HAS(e, "'tasks[3].start_position'");
  EXPECT_HAS(e, "cannot inherit from tasks[2] 'release' at t.yaml:12");
  e = ErrorOf("name: t\nscene: s.xml\ntasks:\n  - skill: grasp\n    start_position: inherit\n"
              "    object: o\n    approach_direction: [1, 0, 0]\n    end_position: [0, 0, 0]\n");
  EXPECT_HAS(e, "t.yaml:5");
  EXPECT_HAS(e, "'tasks[0].start_position'");
  EXPECT_HAS(e, "no previous task");
  e = ErrorOf(kHead + kOpen + "  - skill: release\n" +
              "  - {skill: grasp, object: o, approach_direction: [1, 0, 0], end_position: [0, 0, 0]}\n" +
              kOpen);
  EXPECT_TRUE(Has(e, "(accepted)")) << e;  // inheriting from the new grasp is fine
  e = ErrorOf(kHead + kOpen.substr(0, kOpen.rfind("    end_position")) + "    end_position: inherit\n");
  EXPECT_HAS(e, "'tasks[1].end_position'");
  EXPECT_HAS(e, "cannot be inherited");
}

TEST(TaskModel, SequenceRuleNamesBothTasks) {
  const std::string door =
      "  - skill: door-open\n"
      "    rotation_axis: [0, 0, 1]\n"
      "    rotation_center_position: [0, 0.5, 0]\n"
      "    rotation_radius: 0.5\n"
      "    goal_angle_deg: 60\n"
      "    start_position: [0, 0, 0]\n";
  const std::string e = ErrorOf(kHead + kOpen + door);
  EXPECT_HAS(e, "t.yaml:12");
  EXPECT_HAS(e, "'tasks[2].skill'");
  EXPECT_HAS(e, "tasks[2] 'OR-RV' (written 'door-open') at t.yaml:12");
  EXPECT_HAS(e, "tasks[1] 'OP-PR' (written 'drawer-open') at t.yaml:8");
  EXPECT_HAS(e, "contact state OR");
  EXPECT_HAS(e, "ends in PR");
  // OP-PR (OP -> PR) then PR-PR (PR -> PR) then PR-OP (PR -> OP) chains.
  const std::string chain = kHead + kOpen +
                            "  - {skill: PR-PR, drawing_axis: [-1, 0, 0], start_position: inherit,"
                            " end_position: [-0.1, 0, 0]}\n"
                            "  - {skill: PR-OP, attach_direction: [1, 0, 0], start_position: inherit,"
                            " end_position: [0, 0, 0]}\n";
  EXPECT_EQ(ParseTaskModel(chain, "t.yaml").tasks[3].skill, "PR-OP");
  // After a release and a new grasp the chain starts afresh.
  const std::string regrasp = kHead + kOpen + "  - skill: release\n" +
                              "  - {skill: grasp, object: door, approach_direction: [1, 0, 0],"
                              " end_position: [0, -0.5, 0]}\n" + door;
  EXPECT_EQ(ParseTaskModel(regrasp, "t.yaml").tasks[4].skill, "OR-RV");
}

TEST(TaskModel, HandOperationsChecked) {
  std::string e = ErrorOf("name: t\nscene: s.xml\ntasks:\n" + kOpen);
  EXPECT_HAS(e, "t.yaml:4");
  EXPECT_HAS(e, "'tasks[0].skill'");
  EXPECT_HAS(e, "outside a grasp");
  e = ErrorOf(kHead + "  - skill: release\n" +
              "  - {skill: PC-NC-a, detach_direction: [0, 0, 1], start_position: [0, 0, 0],"
              " end_position: [0, 0, 0.1]}\n");
  EXPECT_HAS(e, "t.yaml:9");
  EXPECT_HAS(e, "outside a grasp");
  EXPECT_HAS(e, "after tasks[1] 'release' at t.yaml:8");
  e = ErrorOf("name: t\nscene: s.xml\ntasks:\n  - skill: release\n");
  EXPECT_HAS(e, "t.yaml:4");
  EXPECT_HAS(e, "release without grasp");
  e = ErrorOf(kHead + "  - skill: release\n  - skill: release\n");
  EXPECT_HAS(e, "t.yaml:9");
  EXPECT_HAS(e, "release without grasp");
  e = ErrorOf(kHead + "  - {skill: grasp, object: o, approach_direction: [1, 0, 0], end_position: [0, 0, 0]}\n");
  EXPECT_HAS(e, "t.yaml:8");
  EXPECT_HAS(e, "grasp while holding 'drawer'");
  EXPECT_HAS(e, "t.yaml:4");
  // Ending while holding is allowed.
  EXPECT_EQ(ParseTaskModel(kHead, "t.yaml").tasks.size(), 1u);
}

TEST(TaskModel, TopLevelChecked) {
  std::string e = ErrorOf("name: t\ntasks:\n  - skill: release\n");
  EXPECT_HAS(e, "'scene'");
  EXPECT_HAS(e, "missing");
  e = ErrorOf("name: t\nscene: s.xml\ntasks: []\n");
  EXPECT_HAS(e, "t.yaml:3");
  EXPECT_HAS(e, "'tasks'");
  EXPECT_HAS(e, "non-empty");
  e = ErrorOf("scene: s.xml\ntasks: []\n");
  EXPECT_HAS(e, "'name'");
  e = ErrorOf("name: t\nscene: s.xml\ntasks:\n  - skill: grasp\n    object: [\n");
  EXPECT_HAS(e, "t.yaml:");
  EXPECT_HAS(e, "malformed YAML");
  EXPECT_THROW(LoadTaskModel("/nonexistent/task.yaml"), InputError);
}

TEST(TaskModel, JsonCarriesParametersAndProvenance) {
  const TaskModel m = ParseTaskModel(kHead + kOpen + "  - skill: release\n", "t.yaml");
  const std::string j = sa::executor::TaskModelJson(m).Dump(-1);
  EXPECT_HAS(j, "\"skill\":\"OP-PR\"");
  EXPECT_HAS(j, "\"written\":\"drawer-open\"");
  EXPECT_HAS(j, "\"where\":\"t.yaml:8\"");
  EXPECT_HAS(j, "\"start_position\":\"inherited\"");
  EXPECT_HAS(j, "\"withdraw_direction\":\"default\"");
}

// Every shipped task model loads; their parameters are the ones the files promise.
TEST(TaskModel, ShippedConfigsLoad) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SA_SOURCE_DIR) / "configs" / "tasks";
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    TaskModel m;
    ASSERT_NO_THROW(m = LoadTaskModel(entry.path().string())) << entry.path();
    EXPECT_FALSE(m.tasks.empty());
    EXPECT_NE(m.scene.find("models/scenes/"), std::string::npos) << m.scene;
    EXPECT_TRUE(fs::exists(m.scene)) << m.scene;
    EXPECT_TRUE(m.tasks.front().is_grasp()) << entry.path();
    EXPECT_TRUE(m.tasks.back().is_release()) << entry.path();
  }
  EXPECT_GE(n, 3);

  const std::string src = SA_SOURCE_DIR;
  const TaskModel d = LoadTaskModel(src + "/configs/tasks/drawer.yaml");
  ASSERT_EQ(d.tasks.size(), 4u);
  EXPECT_EQ(d.tasks[1].skill, "OP-PR");
  EXPECT_EQ(d.tasks[2].skill, "PR-OP");
  EXPECT_TRUE(d.tasks[2].start_position.isApprox(Eigen::Vector3d(-0.15, 0, 0)));

  // The fridge door opens toward the robot: the handle's first motion is along -x.
  const TaskModel f = LoadTaskModel(src + "/configs/tasks/open_fridge.yaml");
  ASSERT_EQ(f.tasks.size(), 3u);
  const Task& door = f.tasks[1];
  EXPECT_EQ(door.skill, "OR-RV");
  const Eigen::Vector3d tangent =
      door.rotation_axis.cross(door.start_position - door.rotation_center_position);
  EXPECT_LT(tangent.x(), 0.0);
  EXPECT_LT(door.end_position.x(), door.start_position.x());

  const TaskModel w = LoadTaskModel(src + "/configs/tasks/wipe.yaml");
  ASSERT_EQ(w.tasks.size(), 9u);
  EXPECT_EQ(w.tasks[1].skill, "PC-NC-a");  // off the ledge
  EXPECT_EQ(w.tasks[2].skill, "NC-NC");
  EXPECT_EQ(w.tasks[3].skill, "NC-PC-a");  // onto the board
  EXPECT_EQ(w.tasks[4].skill, "PC1-PC1");
  EXPECT_EQ(w.tasks[5].skill, "PC-NC-a");
  // The pick after the wipe starts where the wipe's derived end lies: 0.30 m along +y.
  EXPECT_TRUE(w.tasks[5].start_position.isApprox(Eigen::Vector3d(-0.045, 0.15, 0)));
  EXPECT_EQ(w.tasks[4].object, "eraser");
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int RunCli(const std::string& args, const std::string& err_file) {
  const std::string cmd = std::string(SA_BINARY_DIR) + "/cli/skillagent " + args +
                          " >/dev/null 2>" + err_file;
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(TaskCli, CheckExitCodes) {
  const std::string src = SA_SOURCE_DIR, bin = SA_BINARY_DIR;
  const std::string err = bin + "/task_check_err.txt";
  // A valid model whose scene exists (a training scene stands in).
  const std::string good = bin + "/task_check_good.yaml";
  std::ofstream(good) << "name: t\nscene: " << src << "/models/training/pr_pr.xml\ntasks:\n"
                      << kHead.substr(kHead.find("  - skill")) << kOpen << "  - skill: release\n";
  const std::string json = bin + "/task_check_good.json";
  std::filesystem::remove(json);
  EXPECT_EQ(RunCli("task check --task " + good + " --json " + json, err), 0) << ReadText(err);
  EXPECT_HAS(ReadText(json), "\"start_position\":");
  EXPECT_HAS(ReadText(json), "\"OP-PR\"");

  // Bad parameter: exit 2, the message names file:line and the key.
  const std::string bad = bin + "/task_check_bad.yaml";
  std::ofstream(bad) << "name: t\nscene: " << src << "/models/training/pr_pr.xml\ntasks:\n"
                     << kHead.substr(kHead.find("  - skill")) << kOpen
                     << "    rotation_axis: [0, 0, 1]\n";
  EXPECT_EQ(RunCli("task check --task " + bad, err), 2);
  const std::string msg = ReadText(err);
  EXPECT_HAS(msg, bad + ":12");
  EXPECT_HAS(msg, "'tasks[1].rotation_axis'");

  // A missing scene file is bad input too.
  const std::string noscene = bin + "/task_check_noscene.yaml";
  std::ofstream(noscene) << "name: t\nscene: nowhere.xml\ntasks:\n"
                         << kHead.substr(kHead.find("  - skill"));
  EXPECT_EQ(RunCli("task check --task " + noscene, err), 2);
  EXPECT_HAS(ReadText(err), noscene + ":2");
  EXPECT_HAS(ReadText(err), "scene file not found");

  EXPECT_EQ(RunCli("task check --task /nonexistent.yaml", err), 2);
  EXPECT_EQ(RunCli("task check", err), 2);
  EXPECT_EQ(RunCli("task check --help", err), 0);
}

}  // namespace
