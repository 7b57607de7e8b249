#pragma once
// The frames of a run, shared by `run` and `render` (and checked by `validate`): the flags that
// choose them, checked against the scenario's render section, and their writing with the video.
#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "vesselsim/pictures/run_frames.hpp"
#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::app {

// --camera, --width, --height, --fps; unset ones fall back to the scenario's render section.
struct FrameFlags {
  std::optional<std::string> camera;
  std::optional<int> width, height;
  std::optional<double> fps;
};

void AddFrameFlags(CLI::App& cmd, FrameFlags& f);

// Frame options from the scenario's render section with the command line's overrides, checked
// before anything runs (bad input writes nothing).
pictures::FrameOptions CheckedFrameOptions(const scenario::RenderSpec& spec, const FrameFlags& flags);

// Where a run's frames go: written into frames_dir and the video into video_stem.mp4/.gif (in a run's
// staging folder), reported as the paths they will have (shown_*) once the folder is published.
struct FrameTargets {
  std::string frames_dir, video_stem;
  std::string shown_frames_dir, shown_video_stem;
};

// Frames and, with `video`, the video (where ffmpeg is installed; its absence is said, not a failure);
// false (with the reason on err) where rendering or ffmpeg failed.
bool WriteFrames(const sim::Model& model, const record::CsvTable& log, const FrameTargets& to, const pictures::FrameOptions& o,
                 bool video, bool quiet, std::ostream& out, std::ostream& err);

}  // namespace vesselsim::app
