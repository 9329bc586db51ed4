// `skillagent render --robot R [--q ...] --out FILE.png`: a picture of a robot (headless: run
// under `xvfb-run -a`). The camera frames the robot's geoms unless --lookat/--distance are given.
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "cli/verb.h"
#include "common/config.h"
#include "robots/report.h"
#include "robots/robot.h"
#ifdef SA_HAVE_RENDER
#include "render/offscreen_renderer.h"
#endif

namespace {

struct RenderArgs {
  std::string robot;
  std::vector<double> q;
  std::string out;
  std::vector<double> lookat;
  std::string lock;
  std::string unlock;
  int width = 640;
  int height = 480;
  double distance = 0;
  double azimuth = 150;
  double elevation = -15;
};

#ifdef SA_HAVE_RENDER
// Centre and size of the axis-aligned box around the robot's (non-plane) geoms.
void FrameRobot(const mjModel* m, const mjData* d, std::array<double, 3>* center, double* size) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::numeric_limits<double>::infinity();
    hi[k] = -lo[k];
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE) continue;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], d->geom_xpos[3 * g + k] - m->geom_rbound[g]);
      hi[k] = std::max(hi[k], d->geom_xpos[3 * g + k] + m->geom_rbound[g]);
    }
  }
  *size = 0;
  for (int k = 0; k < 3; ++k) {
    (*center)[k] = 0.5 * (lo[k] + hi[k]);
    *size = std::max(*size, hi[k] - lo[k]);
  }
}

void RunRender(const RenderArgs& a) {
  auto robot = sa::robots::Robot::Load(a.robot, sa::robots::ParseOverrides(a.lock, a.unlock));
  Eigen::VectorXd q = robot->home();
  if (!a.q.empty())
    q = sa::robots::QFromList(*robot, a.q, "--q");
  if (!robot->WithinLimits(q)) throw sa::InputError("--q: outside the joint limits");
  sa::robots::MjDataPtr d = robot->MakeData();
  robot->SetQ(q, d.get());
  mj_forward(robot->model(), d.get());
  sa::render::Camera cam;
  double size = 1;
  FrameRobot(robot->model(), d.get(), &cam.lookat, &size);
  cam.distance = a.distance > 0 ? a.distance : 1.6 * size;
  if (!a.lookat.empty()) {
    const std::vector<double>& v = a.lookat;
    if (v.size() != 3) throw sa::InputError("--lookat: expected x,y,z");
    cam.lookat = {v[0], v[1], v[2]};
  }
  cam.azimuth_deg = a.azimuth;
  cam.elevation_deg = a.elevation;
  sa::render::RenderToPng(robot->model(), d.get(), cam, a.width, a.height, a.out);
  std::cout << "wrote " << a.out << " (" << a.width << "x" << a.height << ")\n";
}
#else
void RunRender(const RenderArgs&) {
  throw sa::JobFailed("skillagent was built without rendering (needs libglfw3-dev, liblodepng-dev)");
}
#endif

void SetupRender(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render a robot to a PNG (headless: xvfb-run -a)");
  cmd->add_option("--robot", a->robot, "Robot config, e.g. configs/robots/fetch.yaml")->required();
  using sa::cli::AddNumber;
  sa::cli::AddNumberList(cmd, "--q", a->q, "IK joint values q1,q2,... in rad or m (default: home)",
                         -100.0, 100.0);
  cmd->add_option("--out", a->out, "Output PNG file")->required();
  AddNumber(cmd, "--width", a->width, "Image width in pixels (default 640)", 16, 8192);
  AddNumber(cmd, "--height", a->height, "Image height in pixels (default 480)", 16, 8192);
  AddNumber(cmd, "--distance", a->distance, "Camera distance in m (default: frames the robot)", 0.0,
            1000.0);
  AddNumber(cmd, "--azimuth", a->azimuth, "Camera azimuth in degrees (default 150)", -360.0, 360.0);
  AddNumber(cmd, "--elevation", a->elevation, "Camera elevation in degrees (default -15)", -90.0,
            90.0);
  sa::cli::AddNumberList(cmd, "--lookat", a->lookat,
                         "Camera target x,y,z in m (default: centre of the robot)", -1000.0,
                         1000.0);
  cmd->add_option("--lock", a->lock, "Comma-separated IK joints to hold at home");
  cmd->add_option("--unlock", a->unlock, "Comma-separated config joints to add to the IK");
  cmd->callback([a] { RunRender(*a); });
}

}  // namespace
SA_REGISTER_VERB("render", SetupRender);
