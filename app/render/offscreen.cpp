#include "offscreen.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "polyp/anim/message.h"
#include "polyp/anim/sync.h"
#include "polyp/model/core/progress.h"
#include "scene_actors.h"
#include "scene_style.h"

namespace polyp::app {

using anim::Error;
using anim::message;

std::pair<int, int> renderedFrames(const anim::Scene& scene, const RenderOptions& options) {
  if (options.frameRange) return {options.first, options.last};
  const double loop = anim::sceneLength(scene);
  return {0, loop > 0.0 ? std::max(0, static_cast<int>(std::lround(loop * options.fps)) - 1) : 0};
}

std::vector<std::filesystem::path> renderFrames(const anim::Scene& scene, const std::filesystem::path& folder,
                                                const RenderOptions& options,
                                                const std::function<bool(double)>& progress) {
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw Error(message("the frame size must be between 16×16 and 8192×8192 (got ", options.width, "×",
                        options.height, ")"));
  if (!(options.fps > 0.0)) throw Error("the frame rate must be positive");
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw Error(message("cannot create the folder ", folder.string()));
  vtkNew<vtkRenderer> renderer;
  styleRenderer(renderer);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.width, options.height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  SceneActors actors(renderer);
  actors.rebuild(scene);
  actors.setJointsVisible(false);
  // Framed on the rest shape, so the whole loop stays around the middle of the picture.
  actors.update(scene, anim::evaluateRest(scene));
  if (options.view)
    frameCamera(renderer, *options.view);
  else if (scene.camera)
    applyCamera(renderer, *scene.camera);
  else
    frameCamera(renderer, anim::Vec3(0.0, 0.6, 1.0));
  const auto [first, last] = renderedFrames(scene, options);
  std::vector<std::filesystem::path> files;
  for (int f = first; f <= last; ++f) {
    actors.update(scene, anim::evaluate(scene, f / options.fps));
    renderer->ResetCameraClippingRange();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->Update();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    const std::filesystem::path file = folder / name;
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(file.string().c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0 || !std::filesystem::exists(file))
      throw Error(message("cannot write ", file.string()));
    files.push_back(file);
    if (progress && !progress(static_cast<double>(f - first + 1) / (last - first + 1)))
      throw model::Cancelled();
  }
  return files;
}

bool isVideo(const std::filesystem::path& out) {
  const std::string ext = out.extension().string();
  return ext == ".mp4" || ext == ".gif";
}

std::size_t renderTo(const anim::Scene& scene, const std::filesystem::path& out, const RenderOptions& options,
                     const std::function<bool(double)>& progress) {
  if (!isVideo(out)) return renderFrames(scene, out, options, progress).size();
  if (findFfmpeg().empty()) encodeVideo({}, 0, 1.0, out);  // says ffmpeg is missing
  std::string hidden = ".";
  hidden.append(out.stem().string()).append(".frames");
  const std::filesystem::path folder = out.parent_path() / hidden;
  try {
    const std::size_t frames = renderFrames(scene, folder, options, progress).size();
    encodeVideo(folder, renderedFrames(scene, options).first, options.fps, out);
    std::filesystem::remove_all(folder);
    return frames;
  } catch (...) {
    std::filesystem::remove_all(folder);
    throw;
  }
}

std::filesystem::path findFfmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  const std::string s = path;
  for (std::size_t from = 0; from <= s.size();) {
    const std::size_t to = std::min(s.find(':', from), s.size());
    const std::filesystem::path candidate = std::filesystem::path(s.substr(from, to - from)) / "ffmpeg";
    std::error_code ec;
    if (to > from && std::filesystem::is_regular_file(candidate, ec)) return candidate;
    from = to + 1;
  }
  return {};
}

void encodeVideo(const std::filesystem::path& folder, int first, double fps,
                 const std::filesystem::path& video) {
  const std::string ext = video.extension().string();
  if (ext != ".mp4" && ext != ".gif")
    throw Error(message("a video must end in .mp4 or .gif: ", video.string()));
  const std::filesystem::path ffmpeg = findFfmpeg();
  if (ffmpeg.empty()) {
    throw Error(
        message("cannot make ", video.filename().string(),
                ": ffmpeg is not installed (apt install ffmpeg), or render PNG frames into a folder"));
  }
  const std::string input = (folder / "frame_%04d.png").string();
  const std::string codec = ext == ".mp4"
                                ? "-c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2'"
                                : "-vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse'";
  std::string hidden = ".";
  hidden.append(video.stem().string()).append(".partial").append(ext);
  const std::filesystem::path partial = video.parent_path() / hidden;
  const std::string cmd =
      message("'", ffmpeg.string(), "' -loglevel error -y -framerate ", fps, " -start_number ", first,
              " -i '", input, "' ", codec, " '", partial.string(), "'");
  if (std::system(cmd.c_str()) != 0) {
    std::filesystem::remove(partial);
    throw Error(message("ffmpeg could not encode ", video.string()));
  }
  std::filesystem::rename(partial, video);  // whole or not at all
}

}  // namespace polyp::app
