#pragma once
// Frames of a scene rendered offscreen through VTK (no window, no Qt): PNG files, and a video
// through ffmpeg when it is installed. Used by `polyp-cli render` and the app's File → Render.

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "polyp/anim/scene.h"

namespace polyp::app {

struct RenderOptions {
  int width = 640, height = 480;
  double fps = 30.0;
  bool frameRange = false;  ///< frames first…last; else the whole loop (frame 0 alone if nothing moves)
  int first = 0, last = 0;
  std::optional<anim::Vec3> view;  ///< look from this direction; else the saved camera, else front-above
};

/// The frames a render covers.
std::pair<int, int> renderedFrames(const anim::Scene& scene, const RenderOptions& options);

/// Renders frames into `folder` as frame_0000.png, frame_0001.png… (numbered by frame). `progress`
/// (may be empty) gets the fraction done and may return false to stop (model::Cancelled).
/// Throws anim::Error naming what failed. Returns the files written.
std::vector<std::filesystem::path> renderFrames(const anim::Scene& scene, const std::filesystem::path& folder,
                                                const RenderOptions& options,
                                                const std::function<bool(double)>& progress = {});

/// Encodes PNG frames (frame_%04d.png in `folder`, starting at `first`) into `video` (.mp4 or
/// .gif) with ffmpeg. Throws anim::Error when ffmpeg is not installed (saying so) or fails.
void encodeVideo(const std::filesystem::path& folder, int first, double fps,
                 const std::filesystem::path& video);

/// Whether `out` names a video (.mp4 or .gif) rather than a folder of frames.
bool isVideo(const std::filesystem::path& out);

/// Renders to `out`: PNG frames into that folder, or a video (.mp4, .gif) through ffmpeg — its
/// frames go to a hidden folder beside it, removed afterwards (also on failure or cancel); a
/// missing ffmpeg is said before anything is rendered. Returns the number of frames.
std::size_t renderTo(const anim::Scene& scene, const std::filesystem::path& out, const RenderOptions& options,
                     const std::function<bool(double)>& progress = {});

/// The ffmpeg program on PATH, or empty.
std::filesystem::path findFfmpeg();

}  // namespace polyp::app
