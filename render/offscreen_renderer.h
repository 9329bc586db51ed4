// Offscreen rendering of MuJoCo scenes to RGB buffers and PNG files.
//
// Works headless under `xvfb-run -a` (Mesa software GL): a hidden, single-buffered GLFW window
// provides the OpenGL context, MuJoCo renders into its offscreen framebuffer, and the pixels are
// read back and written with lodepng. See notes/mujoco-2.2.2.md, "Offscreen rendering to PNG".
//
// Threading: GLFW must be initialised and windows created on the main thread, and an OpenGL
// context is current in one thread at a time. Create and use renderers from the main thread.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

namespace sa::render {

/// A free (orbiting) camera: it looks at `lookat` from `distance` metres, rotated by
/// `azimuth_deg` about the world z axis and tilted by `elevation_deg` (negative looks down).
struct Camera {
  std::array<double, 3> lookat{0.0, 0.0, 0.8};
  double distance = 2.5;
  double azimuth_deg = 135.0;
  double elevation_deg = -20.0;
};

/// An OpenGL context and MuJoCo scene for one model, rendering frames of a fixed size.
/// The model passed to the constructor must outlive the renderer; Render() accepts that model or
/// any copy of it with the same assets (e.g. a per-env copy with randomised parameters).
class OffscreenRenderer {
 public:
  /// Creates the context (uploads textures and meshes). The offscreen buffer is sized
  /// `width` x `height` regardless of the model's <visual><global offwidth offheight>.
  /// Throws sa::JobFailed when no display or OpenGL is available (hint: run under xvfb-run -a),
  /// sa::InputError for a non-positive size.
  OffscreenRenderer(const mjModel* m, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders the state in `d` (kinematics must be current, e.g. after mj_forward) into `rgb`:
  /// width*height*3 bytes, top row first.
  void Render(const mjModel* m, mjData* d, const Camera& camera, std::vector<unsigned char>* rgb);

  /// Renders and writes a PNG file. Throws sa::InputError if the file cannot be written.
  void RenderPng(const mjModel* m, mjData* d, const Camera& camera, const std::string& path);

  /// Visualisation flags (sites, contact points/forces, frames, geom groups); edit before Render.
  mjvOption& options() { return option_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void MakeCurrent();

  const mjModel* model_;
  int width_;
  int height_;
  void* window_ = nullptr;  // GLFWwindow*, kept opaque so the header does not need GLFW.
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  std::vector<unsigned char> flipped_;
};

/// Renders one frame of (m, d) and writes it to `path` as PNG (creates a renderer for the call).
void RenderToPng(const mjModel* m, mjData* d, const Camera& camera, int width, int height,
                 const std::string& path);

/// Writes an RGB buffer (width*height*3 bytes, top row first) as a PNG file.
/// Throws sa::InputError on failure.
void WritePng(const std::string& path, const std::vector<unsigned char>& rgb, int width,
              int height);

}  // namespace sa::render
