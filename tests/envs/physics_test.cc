// The physics the environments promise: configured stiffness is measured stiffness, forces point
// the way the paper's F-s / F+s notation says.
#include <gtest/gtest.h>

#include <cmath>

#include "envs/scene.h"

namespace sa::envs {
namespace {

std::string Model(const char* name) { return std::string(SA_SOURCE_DIR) + "/models/training/" + name; }

struct Press {
  std::shared_ptr<mjModel> m;
  mjData* d;
  Hand hand;
  explicit Press(const char* model) : m(LoadModel(Model(model))) {
    d = mj_makeData(m.get());
    hand.Bind(m.get());
  }
  ~Press() { mj_deleteData(d); }
  // Moves the target from a to b over `seconds`, then holds it; returns the mean force on the
  // tool over the last 50 control steps of the hold.
  Vec3 MoveAndHold(const Vec3& a, const Vec3& b, double seconds) {
    const int n = 10, steps = static_cast<int>(seconds / (m->opt.timestep * n));
    Vec3 f, prev = a;
    for (int i = 1; i <= steps; ++i) {
      Vec3 p = a + (b - a) * (static_cast<double>(i) / steps);
      hand.Drive(m.get(), d, prev, Quat::Identity(), p, Quat::Identity(), n, &f, nullptr);
      prev = p;
    }
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i < 50; ++i) {
      hand.Drive(m.get(), d, b, Quat::Identity(), b, Quat::Identity(), n, &f, nullptr);
      sum += f;
    }
    return sum / 50;
  }
};

// Pad on a flat board: pressing the target 4 mm below the touching point compresses the weld and
// the contact in series. Each spring's measured stiffness equals its configured value within 5%.
TEST(Physics, ContactAndWeldStiffnessAreAsConfigured) {
  for (double k_contact : {3000.0, 8000.0, 20000.0}) {
    Press p("pc1_pc1.xml");
    const double k_weld = 5000;
    SetWeld(p.m.get(), p.hand.grip_eq(), k_weld, k_weld * 0.02, 0.9, 1250);
    const int board = GeomId(p.m.get(), "board"), pad = GeomId(p.m.get(), "pad");
    SetGeomContact(p.m.get(), board, p.hand.tool_body(), k_contact, k_contact * 0.002, 0.9, 0.3);
    SetGeomContact(p.m.get(), pad, BodyId(p.m.get(), "surface"), k_contact, k_contact * 0.002, 0.9, 0.3);
    p.hand.Place(p.m.get(), p.d, Vec3::Zero(), Quat::Identity());
    mj_forward(p.m.get(), p.d);
    const Vec3 target(0, 0, -0.004);
    const Vec3 f = p.MoveAndHold(Vec3::Zero(), target, 0.5);
    const double penetration = -p.hand.ToolPos(p.d).z();  // pad bottom is at the tool origin
    const double weld_stretch = p.hand.ToolPos(p.d).z() - target.z();
    ASSERT_GT(penetration, 0);
    EXPECT_NEAR(f.z() / penetration, k_contact, 0.05 * k_contact) << "contact";
    EXPECT_NEAR(f.z() / weld_stretch, k_weld, 0.05 * k_weld) << "weld";
    EXPECT_NEAR(f.z(), 0.004 / (1 / k_weld + 1 / k_contact), 0.05 * f.z()) << "series";
  }
}

// The environment's force on the hand opposes the motion into a constraint: the drag F-s of the
// paper (the surface pushes back along +n when the hand presses along -n).
TEST(Physics, ReactionForceOpposesPress) {
  Press p("pc1_pc1.xml");
  SetWeld(p.m.get(), p.hand.grip_eq(), 5000, 100, 0.9, 1250);
  p.hand.Place(p.m.get(), p.d, Vec3::Zero(), Quat::Identity());
  mj_forward(p.m.get(), p.d);
  const Vec3 f = p.MoveAndHold(Vec3::Zero(), Vec3(0, 0, -0.002), 0.3);
  EXPECT_GT(f.z(), 1.0);
  EXPECT_LT(std::fabs(f.x()) + std::fabs(f.y()), 0.05 * f.z());
}

// Peg in channel: pushing the hand sideways into the +y wall yields a force on the hand along -y.
TEST(Physics, ChannelWallPushesBack) {
  Press p("pr_pr.xml");
  SetWeld(p.m.get(), p.hand.grip_eq(), 5000, 100, 0.9, 1250);
  p.hand.Place(p.m.get(), p.d, Vec3::Zero(), Quat::Identity());
  mj_forward(p.m.get(), p.d);
  const Vec3 f = p.MoveAndHold(Vec3::Zero(), Vec3(0, 0.004, 0), 0.3);
  EXPECT_LT(f.y(), -1.0);
  EXPECT_LT(std::fabs(f.x()) + std::fabs(f.z()), 0.05 * std::fabs(f.y()));
  // Free motion along the channel axis feels (almost) nothing.
  Press q("pr_pr.xml");
  SetWeld(q.m.get(), q.hand.grip_eq(), 5000, 100, 0.9, 1250);
  q.hand.Place(q.m.get(), q.d, Vec3::Zero(), Quat::Identity());
  mj_forward(q.m.get(), q.d);
  EXPECT_LT(q.MoveAndHold(Vec3::Zero(), Vec3(0.05, 0, 0), 0.5).norm(), 0.1);
}

TEST(Scene, TiltAboutKeepsAngleAndNorm) {
  for (double phi : {0.0, 1.0, 2.5, 4.0}) {
    const Vec3 v = Vec3(0.3, -0.2, 0.9).normalized();
    const Vec3 w = TiltAbout(v, 0.2, phi);
    EXPECT_NEAR(w.norm(), 1.0, 1e-12);
    EXPECT_NEAR(AngleDeg(v, w), 0.2 * 180 / M_PI, 1e-9);
  }
}

}  // namespace
}  // namespace sa::envs
