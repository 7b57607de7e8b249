#pragma once
// Frames of a finished run, rendered from its log (so `vesselsim render DIR` needs no physics), and
// the video ffmpeg makes of them where it is installed.
#include <functional>
#include <ostream>
#include <string>

#include "vesselsim/render/camera.hpp"
#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::pictures {

struct FrameOptions {
  std::string camera = "chase";  // a preset name (render::CameraPresets())
  int width = 1280, height = 720;
  double fps = 10;
  bool overlay = true;
  std::function<void(int done, int total)> progress;  // after each frame, if set
};

// Renders frames at `fps` over the log's time span into dir/000000.png, ... and returns how many.
// The pose between log rows is interpolated linearly (angles the short way round). Throws
// render::RenderError where OSMesa cannot render.
int RenderFrames(const sim::Model& model, const record::CsvTable& log, const std::string& dir, const FrameOptions& o);

// Makes video_stem.mp4 (H.264) and video_stem.gif from dir/%06d.png with ffmpeg if it is on the PATH;
// returns false, saying so on `out`, if it is not.
bool MakeVideo(const std::string& frames_dir, const std::string& video_stem, double fps, std::ostream& out);

}  // namespace vesselsim::pictures
