// The video of `skillagent run --video F.mp4` (paper section 6): trial 0 rendered headless with
// the project's offscreen renderer (render/), raw RGB frames piped to ffmpeg, key frames as PNG.
//
// Recording and rendering are split: the executor's on_physics_step hook runs on the trial's
// thread, while an OpenGL context belongs to one thread (GLFW: the main thread). So the hook only
// snapshots the state every 1/fps s of simulated time (qpos and mocap poses, a few hundred bytes a
// frame; the model once, with the trial's scene placement), and Write() renders the snapshots on
// the calling (main) thread after the run. The trial's timing and results are not affected.
//
// Headless: run under `xvfb-run -a` (Mesa software GL), as `skillagent render` does.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "executor/run.h"
#include "executor/world.h"

namespace sa::cli {

/// True when skillagent was built with the offscreen renderer (SA_HAVE_RENDER).
bool VideoSupported();

struct VideoOptions {
  std::string mp4;         ///< output file
  std::string frames_dir;  ///< key frames (PNG) go here; created
  int width = 960, height = 540;
  double fps = 30;  ///< frames per second of simulated time (the video plays in real time)
};

class VideoRecorder {
 public:
  /// Checks that ffmpeg runs and opens the OpenGL context now (on the main thread), so that a
  /// missing display fails before the trials run: sa::JobFailed (exit 1); sa::InputError (exit 2)
  /// when built without rendering.
  VideoRecorder(std::shared_ptr<const executor::World> world, VideoOptions options);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// The hook for executor::RunOptions::on_physics_step (records trial 0).
  std::function<void(int, double, const mjModel*, const mjData*)> Hook();

  /// Renders the recorded frames into the MP4 and writes the key frames: the first, one at the
  /// start of each task of `trial0` (every 2 s when the trial has a single task), the last.
  /// Returns the key frames' paths.
  std::vector<std::string> Write(const executor::TrialOutcome& trial0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sa::cli
