// `vesselsim render DIR` (issue #11): a progress line as `run` has, on a terminal only and never with
// -q; the `top` camera's frames of a mission carry its chart (the track so far and the scale bar).
#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli_runner.hpp"
#include "support/scenario_fixtures.hpp"
#include "vesselsim/render/image.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunBinary;

// A short mission run to render from.
fs::path MissionRun(const fs::path& dir) {
  const CliResult run = RunBinary({"run", testing::SourcePath("scenarios/swath_sungai_pasu_mission.yaml"), "-o", (dir / "run").string(),
                                   "--duration", "20", "--no-plots", "-q"});
  EXPECT_EQ(run.code, 0) << run.err;
  return dir / "run";
}

std::vector<std::string> RenderTop(const fs::path& run, const std::vector<std::string>& flags) {
  std::vector<std::string> args = {"render", run.string(), "--camera", "top", "--fps", "1", "--width", "320", "--height", "180"};
  args.insert(args.end(), flags.begin(), flags.end());
  return args;
}

int PixelsNear(const render::Image& img, int r, int g, int b) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.At(x, y);
      n += std::abs(p[0] - r) + std::abs(p[1] - g) + std::abs(p[2] - b) < 60;
    }
  }
  return n;
}

TEST(RenderCommand, TheProgressLineIsDrawnOnATerminalOnly) {
  const fs::path dir = testing::FreshTempDir("render_progress");
  const fs::path run = MissionRun(dir);
  const std::string shown = testing::RunOnTerminal(RenderTop(run, {}), dir / "typescript.txt");
  EXPECT_NE(shown.find("\r  render: "), std::string::npos) << shown;
  EXPECT_NE(shown.find("of 21 frames ("), std::string::npos) << shown;
  EXPECT_EQ(testing::RunOnTerminal(RenderTop(run, {"-q"}), dir / "typescript.txt").find("render: "), std::string::npos);
  const CliResult to_a_file = RunBinary(RenderTop(run, {}));
  ASSERT_EQ(to_a_file.code, 0) << to_a_file.err;
  EXPECT_EQ(to_a_file.err.find('\r'), std::string::npos) << to_a_file.err;
}

TEST(RenderCommand, TopFramesOfAMissionCarryTheChart) {
  const fs::path dir = testing::FreshTempDir("render_top");
  const fs::path run = MissionRun(dir);
  const CliResult r = RunBinary(RenderTop(run, {"-q"}));
  ASSERT_EQ(r.code, 0) << r.err;
  const render::Image first = render::ReadPng((run / "frames_top" / "000000.png").string());
  const render::Image last = render::ReadPng((run / "frames_top" / "000020.png").string());
  // The track grows: the last frame has the orange of 20 s of track behind the boat, the first none.
  EXPECT_LT(PixelsNear(first, 255, 140, 20), 5);
  EXPECT_GT(PixelsNear(last, 255, 140, 20), 40);
  // The scale bar: white along the bottom left of every frame.
  EXPECT_GT(PixelsNear(first, 255, 255, 255), 100);
}

}  // namespace
}  // namespace vesselsim::app
