// The executor's scenes (models/scenes/*.xml, docs/scenes.md): each loads alone and merged with
// each robot; the named elements the executor relies on exist; the scene is at rest under gravity
// (drawer and door stay closed, the eraser stays on its ledge), also when placed by writing the
// pose of the "scene" body; the drawer's stop is its joint limit at 0; the door handle moves on
// the circle about the hinge axis. The pick-and-place scenes (plate_table, shelf, bin): the objects
// stand on their supports, the success geometry the verdicts use (plate rim, shelf boards, bin
// inside), the demonstrated bring paths of the task models clear the fixtures under the executor's
// placement offsets, and a can dropped over the bin lands in it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "executor/task_model.h"
#include "physics/compliance.h"

namespace {

namespace fs = std::filesystem;

const std::string kRoot = SA_SOURCE_DIR;
const std::vector<std::string> kScenes = {"cabinet", "fridge", "whiteboard",
                                          "plate_table", "shelf", "bin"};
const std::vector<std::string> kRobots = {"fetch", "nextage"};

std::string ScenePath(const std::string& name) { return kRoot + "/models/scenes/" + name + ".xml"; }
std::string RobotPath(const std::string& name) { return kRoot + "/models/robots/" + name + ".xml"; }

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

ModelPtr Load(const std::string& path, std::string* error) {
  char err[1000] = "";
  ModelPtr m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  *error = err;
  return m;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A per-test temporary directory, removed at the end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("sa_scene_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  // path relative to this directory (absolute paths are taken as relative by MuJoCo 2.2.2)
  std::string Relative(const std::string& path) const {
    return fs::relative(fs::absolute(path), path_).string();
  }

 private:
  fs::path path_;
};

// The robot file to include. The robot files carried a <keyframe> whose qpos has the robot's
// size only, which no longer compiles once a scene adds joints; it is being removed from them.
// While a robot still has one, include a copy without it (the robots use primitive geoms only,
// so the copy needs no relative asset paths); otherwise the original.
std::string RobotForInclude(const std::string& robot, const TempDir& dir) {
  const std::string path = RobotPath(robot);
  std::string text = ReadFile(path);
  const auto begin = text.find("<keyframe>");
  if (begin == std::string::npos) return path;
  const std::string end_tag = "</keyframe>";
  const auto end = text.find(end_tag, begin);
  if (end == std::string::npos) return path;
  text.erase(begin, end + end_tag.size() - begin);
  return dir.Write(robot + "_nokey.xml", text);
}

// One model from <include>s, as the executor composes it. MuJoCo 2.2.2 resolves an include's
// file relative to the directory of the including model even when it is absolute (it prepends
// that directory), so the wrapper names the files relative to its own directory. With no robot,
// a radian compiler and the robots' options stand in for the robot file.
ModelPtr Compose(const std::string& robot, const std::string& scene, const TempDir& dir,
                 std::string* error, const std::string& extra_include = "") {
  std::string xml = "<mujoco model=\"compose\">\n";
  if (robot.empty()) {
    xml += "  <compiler angle=\"radian\"/>\n  <option timestep=\"0.002\" integrator=\"implicit\"/>\n";
  } else {
    xml += "  <include file=\"" + dir.Relative(RobotForInclude(robot, dir)) + "\"/>\n";
  }
  xml += "  <include file=\"" + dir.Relative(ScenePath(scene)) + "\"/>\n";
  if (!extra_include.empty()) xml += "  <include file=\"" + dir.Relative(extra_include) + "\"/>\n";
  xml += "</mujoco>\n";
  return Load(dir.Write("compose_" + robot + "_" + scene + ".xml", xml), error);
}

int Id(const mjModel* m, mjtObj type, const char* name) { return mj_name2id(m, type, name); }

// Writes the placement of the "scene" body as the executor does after loading.
void Place(mjModel* m, const double pos[3], double yaw) {
  const int b = Id(m, mjOBJ_BODY, "scene");
  for (int i = 0; i < 3; ++i) m->body_pos[3 * b + i] = pos[i];
  m->body_quat[4 * b + 0] = std::cos(yaw / 2);
  m->body_quat[4 * b + 1] = 0;
  m->body_quat[4 * b + 2] = 0;
  m->body_quat[4 * b + 3] = std::sin(yaw / 2);
}

double Dist(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// Simulates 1 s from qpos0 and reports how far the named joint (or body, for the eraser) moved.
struct Rest {
  double joint_motion = 0;  // |qpos(1 s) - qpos0| of the joint, m or rad
  double body_motion = 0;   // displacement of the body's frame, m
  int contacts = 0;         // contacts of the body at the end
};
Rest Settle(const mjModel* m, const char* joint, const char* body) {
  DataPtr d(mj_makeData(m));
  mj_forward(m, d.get());
  const int b = Id(m, mjOBJ_BODY, body);
  const double p0[3] = {d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]};
  const int steps = static_cast<int>(std::lround(1.0 / m->opt.timestep));
  for (int i = 0; i < steps; ++i) mj_step(m, d.get());
  Rest r;
  if (joint) {
    const int j = Id(m, mjOBJ_JOINT, joint);
    r.joint_motion = std::abs(d->qpos[m->jnt_qposadr[j]] - m->qpos0[m->jnt_qposadr[j]]);
  }
  r.body_motion = Dist(d->xpos + 3 * b, p0);
  for (int i = 0; i < d->ncon; ++i) {
    r.contacts += m->geom_bodyid[d->contact[i].geom1] == b || m->geom_bodyid[d->contact[i].geom2] == b;
  }
  return r;
}

TEST(Scenes, EachLoadsAlone) {
  for (const auto& s : kScenes) {
    std::string err;
    ModelPtr m = Load(ScenePath(s), &err);
    ASSERT_TRUE(m) << s << ": " << err;
    EXPECT_EQ(err, "") << s;
  }
}

TEST(Scenes, OnlyMergeableElements) {
  for (const auto& s : kScenes) {
    std::string text = ReadFile(ScenePath(s));
    for (auto b = text.find("<!--"); b != std::string::npos; b = text.find("<!--")) {
      text.erase(b, text.find("-->", b) + 3 - b);  // the header comments name the tags
    }
    for (const char* tag : {"<compiler", "<option", "<size", "<visual", "<default", "<keyframe"}) {
      EXPECT_EQ(text.find(tag), std::string::npos) << s << " has " << tag;
    }
  }
}

TEST(Scenes, LoadWithEachRobot) {
  TempDir dir;
  for (const auto& r : kRobots) {
    for (const auto& s : kScenes) {
      std::string err;
      ModelPtr m = Compose(r, s, dir, &err);
      ASSERT_TRUE(m) << r << " + " << s << ": " << err;
      EXPECT_GE(Id(m.get(), mjOBJ_GEOM, "floor"), 0);
      const int scene = Id(m.get(), mjOBJ_BODY, "scene");
      ASSERT_GE(scene, 0);
      EXPECT_EQ(m->body_parentid[scene], 0);
      // The robot's <default> does not leak into the scene: its geoms keep their classes.
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->body_rootid[m->geom_bodyid[g]] != scene) continue;
        const int ct = m->geom_contype[g], ca = m->geom_conaffinity[g];
        EXPECT_TRUE((ct == 2 && ca == 2) || (ct == 0 && ca == 0)) << r << " + " << s << " geom " << g;
      }
    }
  }
}

TEST(Scenes, RootBodyAndWorkSite) {
  for (const auto& s : kScenes) {
    std::string err;
    ModelPtr m = Load(ScenePath(s), &err);
    ASSERT_TRUE(m) << err;
    const int scene = Id(m.get(), mjOBJ_BODY, "scene");
    ASSERT_GE(scene, 0) << s;
    EXPECT_EQ(m->body_parentid[scene], 0) << s;
    EXPECT_EQ(m->body_jntnum[scene], 0) << s << ": the scene body is static";
    // One root: every other body of the file descends from "scene".
    for (int b = 1; b < m->nbody; ++b) EXPECT_EQ(m->body_rootid[b], scene) << s;
    const int work = Id(m.get(), mjOBJ_SITE, "work");
    ASSERT_GE(work, 0) << s;
    EXPECT_EQ(m->site_bodyid[work], scene) << s;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(m->site_pos[3 * work + i], 0.0) << s;
    // Collision classes: scene geoms are 2/2 with condim 3, or visual 0/0.
    for (int g = 0; g < m->ngeom; ++g) {
      const bool visual = m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0;
      const bool fixture = m->geom_contype[g] == 2 && m->geom_conaffinity[g] == 2;
      EXPECT_TRUE(visual || fixture) << s << " geom " << g;
      if (fixture) {
        EXPECT_EQ(m->geom_condim[g], 3) << s << " geom " << g;
      }
    }
    // Moving bodies: plausible inertia (triangle inequality of the principal moments).
    for (int b = 1; b < m->nbody; ++b) {
      if (m->body_jntnum[b] == 0) continue;
      const double* I = m->body_inertia + 3 * b;
      EXPECT_GT(m->body_mass[b], 0) << s;
      EXPECT_LE(I[0], I[1] + I[2]) << s;
      EXPECT_LE(I[1], I[0] + I[2]) << s;
      EXPECT_LE(I[2], I[0] + I[1]) << s;
    }
  }
}

TEST(Scenes, NamedElements) {
  TempDir dir;
  std::string err;
  ModelPtr cab = Compose("", "cabinet", dir, &err);
  ASSERT_TRUE(cab) << err;
  EXPECT_GE(Id(cab.get(), mjOBJ_BODY, "drawer"), 0);
  EXPECT_GE(Id(cab.get(), mjOBJ_SITE, "handle"), 0);
  EXPECT_NEAR(cab->body_mass[Id(cab.get(), mjOBJ_BODY, "drawer")], 2.0, 1e-12);

  ModelPtr fr = Compose("", "fridge", dir, &err);
  ASSERT_TRUE(fr) << err;
  EXPECT_GE(Id(fr.get(), mjOBJ_BODY, "door"), 0);
  EXPECT_GE(Id(fr.get(), mjOBJ_SITE, "handle"), 0);
  EXPECT_EQ(fr->site_bodyid[Id(fr.get(), mjOBJ_SITE, "hinge")], Id(fr.get(), mjOBJ_BODY, "scene"));
  EXPECT_NEAR(fr->body_mass[Id(fr.get(), mjOBJ_BODY, "door")], 3.0, 1e-12);
  const int hinge = Id(fr.get(), mjOBJ_JOINT, "door_hinge");
  ASSERT_GE(hinge, 0);
  EXPECT_TRUE(fr->jnt_limited[hinge]);
  EXPECT_EQ(fr->jnt_range[2 * hinge], 0.0);
  EXPECT_NEAR(fr->jnt_range[2 * hinge + 1], 1.75, 1e-12) << "radians under the robot's compiler";
  EXPECT_EQ(fr->dof_damping[fr->jnt_dofadr[hinge]], 1.0);

  ModelPtr wb = Compose("", "whiteboard", dir, &err);
  ASSERT_TRUE(wb) << err;
  const int strip = Id(wb.get(), mjOBJ_GEOM, "strip");
  ASSERT_GE(strip, 0);
  EXPECT_EQ(wb->geom_contype[strip], 0);
  EXPECT_EQ(wb->geom_conaffinity[strip], 0);
  EXPECT_NEAR(wb->geom_size[3 * strip + 1], 0.15, 1e-12);  // half-length along y
  EXPECT_NEAR(wb->geom_size[3 * strip + 2], 0.03, 1e-12);  // half-height: 0.06 m strip
  EXPECT_NEAR(wb->geom_pos[3 * strip + 2], 0.0, 1e-12);
  const int eraser = Id(wb.get(), mjOBJ_BODY, "eraser");
  ASSERT_GE(eraser, 0);
  EXPECT_NEAR(wb->body_mass[eraser], 0.1, 1e-12);
  EXPECT_EQ(wb->body_dofnum[eraser], 6);
  const int pad = Id(wb.get(), mjOBJ_GEOM, "pad");
  ASSERT_GE(pad, 0);
  EXPECT_EQ(wb->geom_bodyid[pad], eraser);
  EXPECT_EQ(wb->geom_contype[pad], 2);
  EXPECT_EQ(wb->geom_conaffinity[pad], 2);
  DataPtr d(mj_makeData(wb.get()));
  mj_forward(wb.get(), d.get());
  const double* grasp = d->site_xpos + 3 * Id(wb.get(), mjOBJ_SITE, "grasp");
  EXPECT_NEAR(grasp[0], -0.05, 1e-12);
  EXPECT_NEAR(grasp[1], 0.0, 1e-12);
  EXPECT_NEAR(grasp[2], -0.25, 1e-12);
  // The pad is the eraser's +x face, in front of the board face (x = 0).
  const double pad_front = d->geom_xpos[3 * pad] + wb->geom_size[3 * pad];
  EXPECT_LT(pad_front, 0.0);
  EXPECT_GT(pad_front, -0.01);
}

TEST(Scenes, DrawerStopIsTheJointLimitAtZero) {
  TempDir dir;
  std::string err;
  ModelPtr m = Compose("", "cabinet", dir, &err);
  ASSERT_TRUE(m) << err;
  const int j = Id(m.get(), mjOBJ_JOINT, "drawer_slide");
  ASSERT_GE(j, 0);
  EXPECT_EQ(m->jnt_type[j], mjJNT_SLIDE);
  EXPECT_TRUE(m->jnt_limited[j]);
  EXPECT_EQ(m->jnt_range[2 * j + 1], 0.0);
  EXPECT_NEAR(m->jnt_range[2 * j], -0.30, 1e-12);
  EXPECT_EQ(m->dof_damping[m->jnt_dofadr[j]], 2.0);
  EXPECT_EQ(m->dof_frictionloss[m->jnt_dofadr[j]], 0.5);
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int handle = Id(m.get(), mjOBJ_SITE, "handle");
  const int work = Id(m.get(), mjOBJ_SITE, "work");
  EXPECT_LT(Dist(d->site_xpos + 3 * handle, d->site_xpos + 3 * work), 1e-12);
  // Opening moves the handle toward the robot (-x) by the joint displacement.
  d->qpos[m->jnt_qposadr[j]] = -0.1;
  mj_forward(m.get(), d.get());
  EXPECT_NEAR(d->site_xpos[3 * handle], -0.1, 1e-12);
  EXPECT_NEAR(d->site_xpos[3 * handle + 1], 0.0, 1e-12);
  // Pushing past closed: the limit engages.
  d->qpos[m->jnt_qposadr[j]] = 0.005;
  mj_forward(m.get(), d.get());
  bool limit = false;
  for (int i = 0; i < d->nefc; ++i) limit |= d->efc_type[i] == mjCNSTR_LIMIT_JOINT;
  EXPECT_TRUE(limit);
}

TEST(Scenes, DoorHandleOnTheCircleAboutTheHinge) {
  TempDir dir;
  std::string err;
  ModelPtr m = Compose("", "fridge", dir, &err);
  ASSERT_TRUE(m) << err;
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int handle = Id(m.get(), mjOBJ_SITE, "handle");
  const int hinge = Id(m.get(), mjOBJ_SITE, "hinge");
  const int work = Id(m.get(), mjOBJ_SITE, "work");
  const double* h = d->site_xpos + 3 * handle;
  const double* c = d->site_xpos + 3 * hinge;
  EXPECT_LT(Dist(h, d->site_xpos + 3 * work), 1e-12);
  EXPECT_NEAR(c[0], 0.05, 1e-12);
  EXPECT_NEAR(c[1], 0.45, 1e-12);
  EXPECT_NEAR(c[2], 0.0, 1e-12);
  const double radius = std::hypot(0.05, 0.45);  // 0.4528 m: the handle stands 0.05 m off
  EXPECT_NEAR(Dist(h, c), radius, 1e-12);
  // The hinge axis passes through the hinge site.
  const int j = Id(m.get(), mjOBJ_JOINT, "door_hinge");
  EXPECT_LT(Dist(d->xanchor + 3 * j, c), 1e-12);
  EXPECT_NEAR(std::abs(d->xaxis[3 * j + 2]), 1.0, 1e-12);

  const double angle = 1.0;
  d->qpos[m->jnt_qposadr[j]] = angle;
  mj_forward(m.get(), d.get());
  EXPECT_NEAR(Dist(h, c), radius, 1e-12);
  EXPECT_NEAR(h[2], 0.0, 1e-12);
  // Positive qpos opens: the handle turns by -angle about +z (axis -z), toward the robot (-x).
  const double x0 = -0.05, y0 = -0.45;
  EXPECT_NEAR(h[0], 0.05 + std::cos(-angle) * x0 - std::sin(-angle) * y0, 1e-12);
  EXPECT_NEAR(h[1], 0.45 + std::sin(-angle) * x0 + std::cos(-angle) * y0, 1e-12);
  EXPECT_LT(h[0], -0.3);
  std::printf("door at 1 rad: handle (%.4f, %.4f, %.4f), radius %.6f m\n", h[0], h[1], h[2],
              Dist(h, c));
}

// Gravity on, 1 s from rest: nothing drifts. Alone (under a radian compiler), with each robot
// (its arm swings but never touches the scene), and placed by writing the "scene" body pose.
TEST(Scenes, AtRestUnderGravity) {
  TempDir dir;
  const double place[3] = {0.75, -0.1, 0.7};
  for (const std::string robot : {"", "fetch", "nextage"}) {
    for (const bool placed : {false, true}) {
      const std::string what = (robot.empty() ? "alone" : robot) + (placed ? " placed" : "");
      std::string err;
      ModelPtr cab = Compose(robot, "cabinet", dir, &err);
      ASSERT_TRUE(cab) << err;
      ModelPtr fr = Compose(robot, "fridge", dir, &err);
      ASSERT_TRUE(fr) << err;
      ModelPtr wb = Compose(robot, "whiteboard", dir, &err);
      ASSERT_TRUE(wb) << err;
      if (placed) {
        Place(cab.get(), place, 0.3);
        Place(fr.get(), place, -0.2);
        Place(wb.get(), place, 0.1);
      }
      ASSERT_LT(std::abs(cab->opt.gravity[2] + 9.81), 1e-9);
      const Rest drawer = Settle(cab.get(), "drawer_slide", "drawer");
      const Rest door = Settle(fr.get(), "door_hinge", "door");
      const Rest eraser = Settle(wb.get(), nullptr, "eraser");
      EXPECT_LT(drawer.joint_motion, 1e-3) << what;
      EXPECT_LT(door.joint_motion, 0.5 * M_PI / 180) << what;
      EXPECT_LT(eraser.body_motion, 2e-3) << what;
      EXPECT_GT(eraser.contacts, 0) << what << ": the eraser stands on the ledge";
      std::printf("%-14s drawer %.2e m, door %.2e rad, eraser %.2e m (%d contacts)\n",
                  what.c_str(), drawer.joint_motion, door.joint_motion, eraser.body_motion,
                  eraser.contacts);
    }
  }
}

// The eraser's contacts at rest are with the ledge (not the board): it stands, pad toward +x.
TEST(Scenes, EraserStandsOnTheLedge) {
  TempDir dir;
  std::string err;
  ModelPtr m = Compose("", "whiteboard", dir, &err);
  ASSERT_TRUE(m) << err;
  DataPtr d(mj_makeData(m.get()));
  for (int i = 0; i < 500; ++i) mj_step(m.get(), d.get());
  const int ledge = Id(m.get(), mjOBJ_GEOM, "ledge");
  const int eraser = Id(m.get(), mjOBJ_BODY, "eraser");
  ASSERT_GT(d->ncon, 0);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int other = m->geom_bodyid[c.geom1] == eraser ? c.geom2 : c.geom1;
    EXPECT_EQ(other, ledge);
  }
  const double* grasp = d->site_xpos + 3 * Id(m.get(), mjOBJ_SITE, "grasp");
  EXPECT_NEAR(grasp[2], -0.25, 1e-3);
}

// ---- The pick-and-place scenes (plate_table, shelf, bin) ------------------------------------------

// A graspable object of a pick-and-place scene: body, mass, the fixture it stands on at rest.
struct Graspable {
  const char* scene;
  const char* body;
  double mass;
  const char* support;  // the geom it stands on at rest
  const char* task;     // configs/tasks/<task>.yaml
};
const std::vector<Graspable> kGraspables = {
    {"plate_table", "box", 0.2, "table", "place_on_plate"},
    {"shelf", "cup", 0.25, "shelf_bottom", "shelf_sequence"},
    {"bin", "can", 0.3, "table", "throw_away"},
};

std::string TaskPath(const std::string& name) { return kRoot + "/configs/tasks/" + name + ".yaml"; }

// Top (+1) or bottom (-1) of an axis-aligned box geom, at the current kinematics.
double BoxFace(const mjModel* m, const mjData* d, const char* geom, int side) {
  const int g = Id(m, mjOBJ_GEOM, geom);
  EXPECT_GE(g, 0) << geom;
  EXPECT_EQ(m->geom_type[g], mjGEOM_BOX) << geom;
  return d->geom_xpos[3 * g + 2] + side * m->geom_size[3 * g + 2];
}

// The angle (deg) between a body's z axis and the world's.
double TiltDeg(const mjData* d, int body) {
  return std::acos(std::min(1.0, d->xmat[9 * body + 8])) * 180 / M_PI;
}

// Names of the geoms that touch `body` now.
std::vector<std::string> Touching(const mjModel* m, const mjData* d, int body) {
  std::vector<std::string> out;
  for (int i = 0; i < d->ncon; ++i) {
    int g1 = d->contact[i].geom1, g2 = d->contact[i].geom2;
    if (m->geom_bodyid[g2] == body) std::swap(g1, g2);
    if (m->geom_bodyid[g1] != body) continue;
    const char* n = mj_id2name(m, mjOBJ_GEOM, g2);
    out.push_back(n ? n : "?");
  }
  return out;
}

// Sets the object's slides and ball so that its body origin is at `p` (scene frame of a scene
// body at the origin), upright.
void PutObject(const mjModel* m, mjData* d, const char* body, const double p[3]) {
  const int b = Id(m, mjOBJ_BODY, body);
  const int j = m->body_jntadr[b];
  for (int i = 0; i < 3; ++i) d->qpos[m->jnt_qposadr[j + i]] = p[i] - m->body_pos[3 * b + i];
  double* q = d->qpos + m->jnt_qposadr[j + 3];
  q[0] = 1;
  q[1] = q[2] = q[3] = 0;
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0;
}

TEST(Scenes, PickAndPlaceNamedElements) {
  TempDir dir;
  for (const Graspable& o : kGraspables) {
    std::string err;
    ModelPtr m = Compose("", o.scene, dir, &err);
    ASSERT_TRUE(m) << err;
    const int b = Id(m.get(), mjOBJ_BODY, o.body);
    ASSERT_GE(b, 0) << o.body;
    EXPECT_EQ(m->body_parentid[b], Id(m.get(), mjOBJ_BODY, "scene")) << o.body;
    EXPECT_NEAR(m->body_mass[b], o.mass, 1e-12) << o.body;
    // Six DoF: slides along the scene axes, then a ball (the eraser's pattern: no free joint).
    ASSERT_EQ(m->body_jntnum[b], 4) << o.body;
    EXPECT_EQ(m->body_dofnum[b], 6) << o.body;
    const char* suffix[3] = {"_x", "_y", "_z"};
    for (int i = 0; i < 3; ++i) {
      const int j = Id(m.get(), mjOBJ_JOINT, (std::string(o.body) + suffix[i]).c_str());
      ASSERT_EQ(j, m->body_jntadr[b] + i) << o.body << suffix[i];
      EXPECT_EQ(m->jnt_type[j], mjJNT_SLIDE);
      EXPECT_FALSE(m->jnt_limited[j]);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(m->jnt_axis[3 * j + k], k == i ? 1.0 : 0.0);
    }
    const int rot = Id(m.get(), mjOBJ_JOINT, (std::string(o.body) + "_rot").c_str());
    ASSERT_EQ(rot, m->body_jntadr[b] + 3);
    EXPECT_EQ(m->jnt_type[rot], mjJNT_BALL);
    // Every collision geom of the object is a contact geom the executor configures (2/2).
    int collide = 0;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == b && m->geom_contype[g]) ++collide;
    EXPECT_GE(collide, 1) << o.body;
    // The task model grasps the object at its `grasp` site, the body's origin.
    const int grasp = Id(m.get(), mjOBJ_SITE, "grasp");
    ASSERT_GE(grasp, 0) << o.scene;
    EXPECT_EQ(m->site_bodyid[grasp], b);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(m->site_pos[3 * grasp + i], 0.0);
    const sa::executor::TaskModel tm = sa::executor::LoadTaskModel(TaskPath(o.task));
    EXPECT_EQ(fs::path(tm.scene).filename().string(), std::string(o.scene) + ".xml");
    ASSERT_FALSE(tm.tasks.empty());
    EXPECT_TRUE(tm.tasks.front().is_grasp());
    EXPECT_EQ(tm.tasks.front().object, o.body);
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(tm.tasks.front().end_position[i], d->site_xpos[3 * grasp + i], 1e-12) << o.task;
  }

  std::string err;
  ModelPtr pl = Compose("", "plate_table", dir, &err);
  ASSERT_TRUE(pl) << err;
  EXPECT_GE(Id(pl.get(), mjOBJ_SITE, "plate_centre"), 0);
  EXPECT_GE(Id(pl.get(), mjOBJ_GEOM, "plate_floor"), 0);
  const int rim_body = Id(pl.get(), mjOBJ_BODY, "plate_rim");
  ASSERT_GE(rim_body, 0);
  int rims = 0;
  for (int g = 0; g < pl->ngeom; ++g) {
    if (pl->geom_bodyid[g] != rim_body) continue;
    ++rims;
    EXPECT_EQ(std::string(mj_id2name(pl.get(), mjOBJ_GEOM, g)).rfind("plate_rim_", 0), 0u);
    EXPECT_EQ(pl->geom_contype[g], 2);
  }
  EXPECT_EQ(rims, 24);

  ModelPtr sh = Compose("", "shelf", dir, &err);
  ASSERT_TRUE(sh) << err;
  const int shelf = Id(sh.get(), mjOBJ_BODY, "shelf");
  ASSERT_GE(shelf, 0);
  EXPECT_EQ(sh->body_jntnum[shelf], 0);
  int structure = 0;
  for (int g = 0; g < sh->ngeom; ++g) {
    const std::string n = mj_id2name(sh.get(), mjOBJ_GEOM, g);
    // The shelf's structure is every geom of body "shelf", named shelf_*, and nothing else.
    EXPECT_EQ(sh->geom_bodyid[g] == shelf, n.rfind("shelf_", 0) == 0) << n;
    structure += sh->geom_bodyid[g] == shelf && sh->geom_contype[g] == 2;
  }
  EXPECT_EQ(structure, 6);  // three boards, two side walls, the back
  EXPECT_EQ(sh->site_bodyid[Id(sh.get(), mjOBJ_SITE, "shelf_target")], shelf);

  ModelPtr bn = Compose("", "bin", dir, &err);
  ASSERT_TRUE(bn) << err;
  const int bin = Id(bn.get(), mjOBJ_BODY, "bin");
  ASSERT_GE(bin, 0);
  EXPECT_EQ(bn->body_jntnum[bin], 0);
  for (const char* g : {"bin_floor", "bin_wall_front", "bin_wall_back", "bin_wall_left", "bin_wall_right"}) {
    const int id = Id(bn.get(), mjOBJ_GEOM, g);
    ASSERT_GE(id, 0) << g;
    EXPECT_EQ(bn->geom_bodyid[id], bin) << g;
    EXPECT_EQ(bn->geom_contype[id], 2) << g;
  }
  EXPECT_EQ(bn->site_bodyid[Id(bn.get(), mjOBJ_SITE, "bin_floor_centre")], bin);
}

// The objects stand on their supports: 1 s under gravity alone, with each robot, and placed by
// writing the scene body's pose, they move less than 1 mm, tilt less than 0.5 deg and touch
// their support only.
TEST(Scenes, PickAndPlaceObjectsAtRest) {
  TempDir dir;
  const double place[3] = {0.75, -0.1, 0.7};
  for (const std::string robot : {"", "fetch", "nextage"}) {
    for (const bool placed : {false, true}) {
      for (const Graspable& o : kGraspables) {
        const std::string what = (robot.empty() ? "alone" : robot) + (placed ? " placed " : " ") + o.body;
        std::string err;
        ModelPtr m = Compose(robot, o.scene, dir, &err);
        ASSERT_TRUE(m) << err;
        if (placed) Place(m.get(), place, 0.2);
        const Rest r = Settle(m.get(), nullptr, o.body);
        EXPECT_LT(r.body_motion, 1e-3) << what;
        EXPECT_GT(r.contacts, 0) << what;
        DataPtr d(mj_makeData(m.get()));
        for (int i = 0; i < 500; ++i) mj_step(m.get(), d.get());
        const int b = Id(m.get(), mjOBJ_BODY, o.body);
        // placed: the scene turned by 0.2 rad about z, which does not tilt it
        EXPECT_LT(TiltDeg(d.get(), b), 0.5) << what;
        for (const std::string& g : Touching(m.get(), d.get(), b)) EXPECT_EQ(g, o.support) << what;
        std::printf("%-22s %.2e m, tilt %.3f deg, %d contacts\n", what.c_str(), r.body_motion,
                    TiltDeg(d.get(), b), r.contacts);
      }
    }
  }
}

// place_on_plate: the box stands on the table, the plate on the table, and the success geometry
// of docs/scenes.md: the floor's top at plate_centre, the rim from radius 0.085 at the floor to
// 0.11 at 18 mm; a box set down anywhere within 0.043 m of the centre stands on the floor.
TEST(Scenes, BoxStandsOnTheTableAndFitsOnThePlate) {
  TempDir dir;
  std::string err;
  ModelPtr m = Compose("", "plate_table", dir, &err);
  ASSERT_TRUE(m) << err;
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const double table_top = BoxFace(m.get(), d.get(), "table", +1);
  EXPECT_NEAR(table_top, -0.03, 1e-12);
  EXPECT_NEAR(BoxFace(m.get(), d.get(), "box", -1), table_top, 1e-12) << "the box stands on the table";
  EXPECT_NEAR(BoxFace(m.get(), d.get(), "plate_floor", -1), table_top, 1e-12) << "the plate too";
  const double* centre = d->site_xpos + 3 * Id(m.get(), mjOBJ_SITE, "plate_centre");
  EXPECT_NEAR(centre[0], 0.0, 1e-12);
  EXPECT_NEAR(centre[1], 0.12, 1e-12);
  EXPECT_NEAR(centre[2], -0.018, 1e-12);
  EXPECT_NEAR(BoxFace(m.get(), d.get(), "plate_floor", +1), centre[2], 1e-12);
  const int box = Id(m.get(), mjOBJ_BODY, "box");
  EXPECT_NEAR(d->xpos[3 * box + 1], -0.12, 1e-12);

  // The rim: every slab's top face, at its inner and outer edges (the midpoints of the box's
  // +-x edges on its +z face, in the slab's frame).
  double r_in = 1, r_out = 0, top = -1, bottom = 1;
  for (int g = 0; g < m->ngeom; ++g) {
    if (std::string(mj_id2name(m.get(), mjOBJ_GEOM, g)).rfind("plate_rim_", 0) != 0) continue;
    const double* sz = m->geom_size + 3 * g;
    const double* R = d->geom_xmat + 9 * g;
    for (int sx : {-1, 1}) {
      double p[3];
      for (int i = 0; i < 3; ++i)
        p[i] = d->geom_xpos[3 * g + i] + R[3 * i] * sx * sz[0] + R[3 * i + 2] * sz[2] - centre[i];
      const double r = std::hypot(p[0], p[1]);
      if (sx < 0) {
        r_in = std::min(r_in, r);
        bottom = std::min(bottom, p[2]);
      } else {
        r_out = std::max(r_out, r);
        top = std::max(top, p[2]);
      }
    }
  }
  EXPECT_NEAR(r_in, 0.085, 0.002) << "the rim's inner radius at the floor";
  EXPECT_NEAR(bottom, 0.0, 0.002) << "the rim starts at the floor";
  EXPECT_NEAR(r_out, 0.11, 0.002) << "outer diameter 0.22 m";
  EXPECT_NEAR(top, 0.018, 0.002) << "the rim's height above the floor";
  std::printf("plate rim: inner radius %.4f m at %.4f m, outer %.4f m at %.4f m above the floor\n",
              r_in, bottom, r_out, top);

  // Set down on the plate: at the centre and 0.043 m off it (the verdict's limit: 0.085 minus the
  // box's half-diagonal 0.0424), in each direction: it stands on the floor, upright.
  const double half_diag = 0.03 * std::sqrt(2.0);
  EXPECT_NEAR(0.085 - half_diag, 0.0426, 1e-4);
  for (int k = -1; k < 8; ++k) {
    const double a = k * M_PI / 4, off = k < 0 ? 0.0 : 0.043;
    const double p[3] = {centre[0] + off * std::cos(a), centre[1] + off * std::sin(a),
                         centre[2] + 0.03 + 0.005};  // dropped from 5 mm
    mj_resetData(m.get(), d.get());
    PutObject(m.get(), d.get(), "box", p);
    for (int i = 0; i < 500; ++i) mj_step(m.get(), d.get());
    EXPECT_LT(TiltDeg(d.get(), box), 1.0) << k;
    EXPECT_NEAR(d->xpos[3 * box + 2], centre[2] + 0.03, 1e-3) << k;
    const std::vector<std::string> t = Touching(m.get(), d.get(), box);
    EXPECT_FALSE(t.empty()) << k;
    for (const std::string& g : t) EXPECT_EQ(g, "plate_floor") << k;
  }
}

// shelf_sequence: the cup stands on the lower board, the target site is on the upper board's
// top, the boards' front edges are at x = 0.03; the cup set down at the target stands there.
TEST(Scenes, CupOnTheLowerBoardTargetOnTheUpper) {
  TempDir dir;
  std::string err;
  ModelPtr m = Compose("", "shelf", dir, &err);
  ASSERT_TRUE(m) << err;
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const double lower = BoxFace(m.get(), d.get(), "shelf_bottom", +1);
  const double upper = BoxFace(m.get(), d.get(), "shelf_board", +1);
  EXPECT_NEAR(lower, -0.08, 1e-12);
  EXPECT_NEAR(upper, 0.12, 1e-12);
  EXPECT_NEAR(BoxFace(m.get(), d.get(), "shelf_board", -1) - lower, 0.182, 1e-12) << "clear height";
  EXPECT_NEAR(BoxFace(m.get(), d.get(), "shelf_top", -1) - upper, 0.182, 1e-12);
  for (const char* board : {"shelf_bottom", "shelf_board", "shelf_top"}) {
    const int g = Id(m.get(), mjOBJ_GEOM, board);
    EXPECT_NEAR(d->geom_xpos[3 * g] - m->geom_size[3 * g], 0.03, 1e-12) << board << " front edge";
  }
  const int cup = Id(m.get(), mjOBJ_BODY, "cup");
  // The cup's lowest point is its foot's bottom, 0.045 m below its centre.
  EXPECT_NEAR(BoxFace(m.get(), d.get(), "cup_foot", -1), lower, 1e-12);
  EXPECT_NEAR(d->xpos[3 * cup + 2] - 0.045, lower, 1e-12);
  const double* target = d->site_xpos + 3 * Id(m.get(), mjOBJ_SITE, "shelf_target");
  EXPECT_NEAR(target[0], 0.10, 1e-12);
  EXPECT_NEAR(target[1], 0.0, 1e-12);
  EXPECT_NEAR(target[2], upper, 1e-12);
  const double p[3] = {target[0], target[1], target[2] + 0.045 + 0.005};
  PutObject(m.get(), d.get(), "cup", p);
  for (int i = 0; i < 500; ++i) mj_step(m.get(), d.get());
  EXPECT_LT(TiltDeg(d.get(), cup), 0.5);
  EXPECT_NEAR(d->xpos[3 * cup + 2], target[2] + 0.045, 1e-3);
  const std::vector<std::string> t = Touching(m.get(), d.get(), cup);
  EXPECT_FALSE(t.empty());
  for (const std::string& g : t) EXPECT_EQ(g, "shelf_board");
}

// The demonstrated bring segments of the three task models keep the carried object 1 cm or more
// clear of every fixture, also with the scene off its nominal pose as the executor's trials put
// it (+-2 cm in x and y, +-2 deg about the work site): the executor carries the object along the
// nominal path while the scene stands where it was placed. Checked every 5 mm along each segment
// with the fixtures' contact margins at 1 cm (MuJoCo then reports any pair closer than that).
TEST(Scenes, BringPathsClearTheFixtures) {
  TempDir dir;
  for (const Graspable& o : kGraspables) {
    std::string err;
    ModelPtr m = Compose("", o.scene, dir, &err);
    ASSERT_TRUE(m) << err;
    const int b = Id(m.get(), mjOBJ_BODY, o.body);
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] != b) m->geom_margin[g] = 0.01;
    const sa::executor::TaskModel tm = sa::executor::LoadTaskModel(TaskPath(o.task));
    DataPtr d(mj_makeData(m.get()));
    int segments = 0, checked = 0;
    for (const sa::executor::Task& t : tm.tasks) {
      if (t.skill != "NC-NC") continue;
      ++segments;
      std::vector<std::array<double, 3>> path;
      path.push_back({t.start_position[0], t.start_position[1], t.start_position[2]});
      for (const auto& v : t.hand_trajectory) path.push_back({v[0], v[1], v[2]});
      path.push_back({t.end_position[0], t.end_position[1], t.end_position[2]});
      for (double dx : {-0.02, 0.0, 0.02}) {
        for (double dy : {-0.02, 0.0, 0.02}) {
          for (double yaw_deg : {-2.0, 0.0, 2.0}) {
            const double yaw = yaw_deg * M_PI / 180, c = std::cos(yaw), s = std::sin(yaw);
            const double pos[3] = {dx, dy, 0};  // the work site (0,0,0) is the turning point
            Place(m.get(), pos, yaw);
            for (size_t k = 0; k + 1 < path.size(); ++k) {
              const double len = Dist(path[k].data(), path[k + 1].data());
              const int n = std::max(1, static_cast<int>(std::ceil(len / 0.005)));
              for (int i = 0; i <= n; ++i) {
                double w[3], local[3];  // w: the nominal point (world = nominal scene frame)
                for (int a = 0; a < 3; ++a) w[a] = path[k][a] + (path[k + 1][a] - path[k][a]) * i / n;
                // ... in the placed scene's frame (the held object keeps its orientation there)
                const double rx = w[0] - dx, ry = w[1] - dy;
                local[0] = c * rx + s * ry;
                local[1] = -s * rx + c * ry;
                local[2] = w[2];
                PutObject(m.get(), d.get(), o.body, local);
                mj_forward(m.get(), d.get());
                ++checked;
                const std::vector<std::string> touch = Touching(m.get(), d.get(), b);
                EXPECT_TRUE(touch.empty())
                    << o.task << " bring at " << t.where << ": (" << w[0] << ", " << w[1] << ", "
                    << w[2] << ") with the scene off by (" << dx << ", " << dy << ") and "
                    << yaw_deg << " deg comes within 1 cm of " << touch.front();
              }
            }
          }
        }
      }
    }
    EXPECT_EQ(segments, std::string(o.task) == "shelf_sequence" ? 3 : 1) << o.task;
    std::printf("%-15s %d bring segment(s), %d poses clear by 1 cm\n", o.task, segments, checked);
  }
}

// The can let go over the bin (throw_away's release point, and 2 cm off it, upright or tilted by
// 10 deg) falls in: after 1.5 s it is inside the bin (centre within the walls less its radius,
// below the rim). With MuJoCo's default contacts it is also at rest; with the contacts the
// executor sets (20 kN/m, C/K = 2 ms, impedance 0.9, friction 0.3: Carrier::SetContacts) it
// bounces for seconds but stays inside: the thick floor and walls keep it from sinking through.
TEST(Scenes, CanDroppedOverTheBinLandsInIt) {
  TempDir dir;
  const sa::executor::TaskModel tm = sa::executor::LoadTaskModel(TaskPath("throw_away"));
  const sa::executor::Task* bring = nullptr;
  for (const sa::executor::Task& t : tm.tasks)
    if (t.skill == "NC-NC") bring = &t;
  ASSERT_NE(bring, nullptr);
  for (const bool executor_contacts : {false, true}) {
    std::string err;
    ModelPtr m = executor_contacts
                     ? Compose("fetch", "bin", dir, &err, kRoot + "/models/hands/compliant_hand.xml")
                     : Compose("", "bin", dir, &err);
    ASSERT_TRUE(m) << err;
    m->opt.timestep = 0.001;  // the executor's (robot configs: timestep_s)
    m->opt.cone = mjCONE_ELLIPTIC;
    if (executor_contacts) {
      const int tool = Id(m.get(), mjOBJ_BODY, "tool");
      ASSERT_GE(tool, 0);
      const int scene = Id(m.get(), mjOBJ_BODY, "scene");
      for (int g = 0; g < m->ngeom; ++g)
        if ((m->geom_contype[g] & 2) && m->body_rootid[m->geom_bodyid[g]] == scene)
          sa::physics::SetGeomContact(m.get(), g, tool, 20000, 20000 * 0.002, 0.9, 0.3);
    }
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    const double* floor = d->site_xpos + 3 * Id(m.get(), mjOBJ_SITE, "bin_floor_centre");
    const double fx = floor[0], fy = floor[1], fz = floor[2];
    EXPECT_NEAR(fz, -0.27, 1e-12);
    EXPECT_NEAR(BoxFace(m.get(), d.get(), "bin_floor", +1), fz, 1e-12);
    const double rim = BoxFace(m.get(), d.get(), "bin_wall_left", +1);
    EXPECT_NEAR(rim, -0.03, 1e-12);
    const int wall = Id(m.get(), mjOBJ_GEOM, "bin_wall_back");
    const double inner = d->geom_xpos[3 * wall] - m->geom_size[3 * wall] - fx;
    EXPECT_NEAR(inner, 0.117, 1e-12) << "inside half-width";
    // The release point is above the bin's centre, the can's bottom 4 cm or more above the rim.
    EXPECT_NEAR(bring->end_position[0], fx, 1e-12);
    EXPECT_NEAR(bring->end_position[1], fy, 1e-12);
    EXPECT_GT(bring->end_position[2] - 0.0575, rim + 0.04);
    const int can = Id(m.get(), mjOBJ_BODY, "can");
    const int rot = Id(m.get(), mjOBJ_JOINT, "can_rot");
    for (const double off : {0.0, 0.02}) {
      for (const double tilt_deg : {0.0, 10.0}) {
        const double p[3] = {bring->end_position[0] + off, bring->end_position[1] - off,
                             bring->end_position[2]};
        mj_resetData(m.get(), d.get());
        PutObject(m.get(), d.get(), "can", p);
        double* q = d->qpos + m->jnt_qposadr[rot];
        q[0] = std::cos(tilt_deg * M_PI / 360);
        q[1] = std::sin(tilt_deg * M_PI / 360);
        const int steps = static_cast<int>(std::lround(1.5 / m->opt.timestep));
        for (int i = 0; i < steps; ++i) mj_step(m.get(), d.get());
        const double* c = d->xpos + 3 * can;
        mjtNum v[6];
        mj_objectVelocity(m.get(), d.get(), mjOBJ_BODY, can, v, 0);
        const double speed = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
        const std::string what = std::string(executor_contacts ? "executor" : "default") +
                                 " contacts, off " + std::to_string(off) + ", tilt " +
                                 std::to_string(tilt_deg);
        EXPECT_LT(std::fabs(c[0] - fx), inner - 0.033) << what;
        EXPECT_LT(std::fabs(c[1] - fy), inner - 0.033) << what;
        EXPECT_GT(c[2], fz) << what;
        EXPECT_LT(c[2], rim - 0.02) << what;
        if (!executor_contacts) {
          // On the scene's own contacts it stands on its base (1 deg: 1.2 mm across the 66 mm
          // base); on the tool's spring it bounces and may end on its side.
          EXPECT_LT(speed, 0.005) << what << ": at rest";
          EXPECT_LT(TiltDeg(d.get(), can), 1.0) << what << ": upright";
        }
        std::printf("can %-45s at (%+.3f, %+.3f, %+.3f) from the floor centre, tilt %5.1f deg, "
                    "%.3f m/s\n", what.c_str(), c[0] - fx, c[1] - fy, c[2] - fz,
                    TiltDeg(d.get(), can), speed);
      }
    }
  }
}

}  // namespace
