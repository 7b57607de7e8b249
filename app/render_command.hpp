#pragma once
// `vesselsim render DIR`: renders a finished run again from its log, with another camera or size,
// without rerunning the physics.
#include <ostream>
#include <string>

#include "command.hpp"
#include "frames.hpp"

namespace vesselsim::app {

struct RenderArgs {
  std::string dir, out_dir;  // the run folder; the frames folder (default DIR/frames_<camera>)
  FrameFlags frame;
  bool quiet = false;
};

void AddRenderCommand(CLI::App& app, Command& selected);

// kPicturesFailed when the frames could not be made.
int DoRender(const RenderArgs& a, std::ostream& out, std::ostream& err);

}  // namespace vesselsim::app
