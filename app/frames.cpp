#include "frames.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "command_errors.hpp"
#include "progress_line.hpp"
#include "vesselsim/render/camera.hpp"
#include "vesselsim/render/image.hpp"

namespace vesselsim::app {

namespace fs = std::filesystem;

void AddFrameFlags(CLI::App& cmd, FrameFlags& f) {
  cmd.add_option("--camera", f.camera, "camera preset: chase, side, bow, stern, top");
  cmd.add_option("--width", f.width, "frame width [px]");
  cmd.add_option("--height", f.height, "frame height [px]");
  cmd.add_option("--fps", f.fps, "frames per simulated second");
}

pictures::FrameOptions CheckedFrameOptions(const scenario::RenderSpec& spec, const FrameFlags& flags) {
  pictures::FrameOptions o;
  const auto& camera = flags.camera;
  o.camera = camera.value_or(spec.camera);
  o.width = flags.width.value_or(spec.width);
  o.height = flags.height.value_or(spec.height);
  o.fps = flags.fps.value_or(spec.fps);
  const auto& names = render::CameraPresets();
  if (std::find(names.begin(), names.end(), o.camera) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    // A bad preset is the flag's fault when it was given, else the scenario's render section's.
    const scenario::SourceMark at = camera ? scenario::SourceMark{"command line", 0, 0, "--camera"} : spec.camera_mark;
    throw scenario::InputError({{at, "a camera preset (" + list + ")", "'" + o.camera + "'", {}}});
  }
  if (o.width < 16 || o.width > 8192 || o.height < 16 || o.height > 8192) {
    throw CommandLineError("--width/--height", "a frame size from 16x16 to 8192x8192 pixels",
                           std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  if (!(o.fps > 0 && o.fps <= 120)) {
    throw CommandLineError("--fps", "a frame rate in (0, 120] per simulated second", std::to_string(o.fps));
  }
  return o;
}

bool WriteFrames(const sim::Model& model, const record::CsvTable& log, const FrameTargets& to, const pictures::FrameOptions& o,
                 bool video, bool quiet, std::ostream& out, std::ostream& err) {
  try {
    const int n = [&] {
      ProgressLine progress(err, "render", "frames", !quiet);  // cleared before the lines below
      pictures::FrameOptions with_progress = o;
      if (progress.shown()) with_progress.progress = [&](int done, int total) { progress.Update(done, total); };
      return pictures::RenderFrames(model, log, to.frames_dir, with_progress);
    }();
    if (!quiet) out << "  wrote " << n << " frames (" << o.camera << ", " << o.width << "x" << o.height << ") to " << to.shown_frames_dir << "\n";
  } catch (const render::RenderError& e) {
    err << "vesselsim: no frames: " << e.what() << " (the run's log and summary are written)\n";
    return false;
  }
  if (!video) return true;
  std::ostringstream said;  // MakeVideo's own lines name the staging paths: ours name the final ones
  if (pictures::MakeVideo(to.frames_dir, to.video_stem, o.fps, said)) {
    if (!quiet) out << "  wrote " << to.shown_video_stem << ".mp4 and .gif\n";
    return true;
  }
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {  // not installed: said, not a failure (README)
    if (!quiet) out << "  no video: ffmpeg is not installed (apt-get install ffmpeg); the frames are in " << to.shown_frames_dir << "\n";
    return true;
  }
  err << "vesselsim: no video: ffmpeg failed to make " << to.shown_video_stem << ".mp4 (the frames are written)\n";
  return false;
}

}  // namespace vesselsim::app
