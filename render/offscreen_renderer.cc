#include "render/offscreen_renderer.h"

#include <GLFW/glfw3.h>
#include <lodepng.h>

#include <cstring>
#include <mutex>

#include "common/config.h"

namespace sa::render {
namespace {

// GLFW is initialised once per process and terminated at exit.
void InitGlfwOnce() {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] {
    ok = glfwInit() == GLFW_TRUE;
    if (ok) std::atexit(glfwTerminate);
  });
  if (!ok)
    throw JobFailed(
        "cannot initialise GLFW (no display?): run under `xvfb-run -a` for headless rendering");
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height)
    : model_(m), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw InputError("render size must be within 1..8192 pixels (got " + std::to_string(width) +
                     "x" + std::to_string(height) + ")");
  InitGlfwOnce();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(64, 64, "skillagent offscreen", nullptr, nullptr);
  if (!window)
    throw JobFailed("cannot create an OpenGL window: run under `xvfb-run -a` (Mesa GL)");
  window_ = window;
  glfwMakeContextCurrent(window);

  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);
  mjv_makeScene(m, &scene_, 4000);
  // The offscreen buffer size is read from the model; a shallow copy carries the requested size
  // (mjr_makeContext only reads the model).
  mjModel sized = *m;
  sized.vis.global.offwidth = width;
  sized.vis.global.offheight = height;
  mjr_makeContext(&sized, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width ||
      context_.offHeight < height) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    glfwDestroyWindow(window);
    throw JobFailed("offscreen framebuffer not available in this OpenGL context");
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  glfwDestroyWindow(static_cast<GLFWwindow*>(window_));
}

void OffscreenRenderer::MakeCurrent() {
  glfwMakeContextCurrent(static_cast<GLFWwindow*>(window_));
}

void OffscreenRenderer::Render(const mjModel* m, mjData* d, const Camera& camera,
                               std::vector<unsigned char>* rgb) {
  if (m->ngeom != model_->ngeom || m->nbody != model_->nbody || m->nmesh != model_->nmesh)
    throw InputError("OffscreenRenderer::Render: model differs from the renderer's model");
  MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat[i];
  cam.distance = camera.distance;
  cam.azimuth = camera.azimuth_deg;
  cam.elevation = camera.elevation_deg;
  mjv_updateScene(m, d, &option_, nullptr, &cam, mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  const size_t row = static_cast<size_t>(width_) * 3;
  flipped_.resize(row * height_);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_);
  // OpenGL rows run bottom-up; images run top-down.
  rgb->resize(row * height_);
  for (int y = 0; y < height_; ++y)
    std::memcpy(rgb->data() + row * y, flipped_.data() + row * (height_ - 1 - y), row);
}

void OffscreenRenderer::RenderPng(const mjModel* m, mjData* d, const Camera& camera,
                                  const std::string& path) {
  std::vector<unsigned char> rgb;
  Render(m, d, camera, &rgb);
  WritePng(path, rgb, width_, height_);
}

void RenderToPng(const mjModel* m, mjData* d, const Camera& camera, int width, int height,
                 const std::string& path) {
  OffscreenRenderer renderer(m, width, height);
  renderer.RenderPng(m, d, camera, path);
}

void WritePng(const std::string& path, const std::vector<unsigned char>& rgb, int width,
              int height) {
  if (rgb.size() != static_cast<size_t>(width) * height * 3)
    throw InputError("WritePng: buffer size does not match " + std::to_string(width) + "x" +
                     std::to_string(height) + " RGB");
  unsigned err = lodepng::encode(path, rgb, static_cast<unsigned>(width),
                                 static_cast<unsigned>(height), LCT_RGB, 8);
  if (err) throw InputError(path + ": cannot write PNG (" + lodepng_error_text(err) + ")");
}

}  // namespace sa::render
