// The executor's scenes (models/scenes/*.xml, docs/scenes.md): each loads alone and merged with
// each robot; the named elements the executor relies on exist; the scene is at rest under gravity
// (drawer and door stay closed, the eraser stays on its ledge), also when placed by writing the
// pose of the "scene" body; the drawer's stop is its joint limit at 0; the door handle moves on
// the circle about the hinge axis.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kRoot = SA_SOURCE_DIR;
const std::vector<std::string> kScenes = {"cabinet", "fridge", "whiteboard"};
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
                 std::string* error) {
  std::string xml = "<mujoco model=\"compose\">\n";
  if (robot.empty()) {
    xml += "  <compiler angle=\"radian\"/>\n  <option timestep=\"0.002\" integrator=\"implicit\"/>\n";
  } else {
    xml += "  <include file=\"" + dir.Relative(RobotForInclude(robot, dir)) + "\"/>\n";
  }
  xml += "  <include file=\"" + dir.Relative(ScenePath(scene)) + "\"/>\n</mujoco>\n";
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

}  // namespace
