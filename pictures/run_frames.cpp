#include "vesselsim/pictures/run_frames.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

#include "vesselsim/pictures/vessel_visual.hpp"
#include "vesselsim/controllers/angles.hpp"
#include "vesselsim/render/frame_writer.hpp"
#include "vesselsim/render/chart_overlay.hpp"
#include "vesselsim/render/image.hpp"
#include "vesselsim/render/renderer.hpp"
#include "vesselsim/base/units.hpp"

namespace vesselsim::pictures {

using hydro::Mat3;
using hydro::Mat6;
using hydro::Vec3;
using hydro::Vec6;
namespace {

namespace fs = std::filesystem;
using base::kDegToRad;

double Lerp(double a, double b, double u) { return a + u * (b - a); }
double LerpDeg(double a, double b, double u) { return a + u * std::remainder(b - a, 360.0); }

struct LogPose {
  hydro::Pose pose;
  double heave = 0, roll = 0, pitch = 0, yaw = 0, speed = 0;  // m, deg, deg, deg, m/s
};

// `row`: where the search starts, and where it ends (frames come in time order, so each search
// picks up where the last one stopped instead of rescanning the log from the top).
LogPose PoseAt(const record::CsvTable& log, double t, std::size_t& row) {
  const int it = log.Find("t_s");
  std::size_t& i = row;
  while (i + 2 < log.rows.size() && log.rows[i + 1][static_cast<std::size_t>(it)] <= t) ++i;
  const auto& a = log.rows[i];
  const auto& b = log.rows[std::min(i + 1, log.rows.size() - 1)];
  const double ta = a[static_cast<std::size_t>(it)], tb = b[static_cast<std::size_t>(it)];
  const double u = tb > ta ? std::clamp((t - ta) / (tb - ta), 0.0, 1.0) : 0.0;
  const auto col = [&](const char* name) { return static_cast<std::size_t>(log.Find(name)); };
  LogPose p;
  p.roll = Lerp(a[col("roll_deg")], b[col("roll_deg")], u);
  p.pitch = Lerp(a[col("pitch_deg")], b[col("pitch_deg")], u);
  p.yaw = LerpDeg(a[col("yaw_deg")], b[col("yaw_deg")], u);
  p.heave = Lerp(a[col("heave_m")], b[col("heave_m")], u);
  p.speed = std::hypot(Lerp(a[col("u_m_s")], b[col("u_m_s")], u), Lerp(a[col("v_m_s")], b[col("v_m_s")], u));
  p.pose.p_NB_N = hydro::Vec3(Lerp(a[col("x_m")], b[col("x_m")], u), Lerp(a[col("y_m")], b[col("y_m")], u),
                              Lerp(a[col("z_m")], b[col("z_m")], u));
  p.pose.R_NB = hydro::RotationFromEuler(p.roll * kDegToRad, p.pitch * kDegToRad, p.yaw * kDegToRad);
  return p;
}

std::string Overlay(const char* label, double value, int precision, const char* unit, bool sign = true) {
  std::ostringstream s;
  s << std::left << std::setw(8) << label << std::right << (sign ? std::showpos : std::noshowpos) << std::fixed
    << std::setprecision(precision) << std::setw(8) << value << " " << unit;
  return s.str();
}

}  // namespace

int RenderFrames(const sim::Model& m, const record::CsvTable& log, const std::string& dir, const FrameOptions& o) {
  render::VesselVisual visual = BuildVesselVisual(m);
  const double length = visual.length;
  render::Renderer renderer(o.width, o.height, std::move(visual));
  fs::create_directories(dir);
  const int it = log.Find("t_s");
  const double t0 = log.rows.front()[static_cast<std::size_t>(it)], t1 = log.rows.back()[static_cast<std::size_t>(it)];
  render::FrameWriter writer;
  const int total = static_cast<int>(std::floor((t1 - t0) * o.fps + 1e-9)) + 1;  // the loop's count
  int n = 0;
  std::size_t row = 0;
  // The top camera is a chart: the track so far (every logged row up to the frame's time, then the
  // frame's own position) and the mission's waypoints.
  std::optional<render::ChartOverlay> chart;
  if (o.camera == "top") {
    chart.emplace();
    for (const sim::MissionPoint& w : m.mission) chart->waypoints_N.push_back(w.p_N);
  }
  std::size_t tracked = 0;
  const std::size_t x_col = static_cast<std::size_t>(log.Find("x_m")), y_col = static_cast<std::size_t>(log.Find("y_m"));
  for (double t = t0; t <= t1 + 1e-9; t = t0 + (n + 0.0) / o.fps) {
    const LogPose p = PoseAt(log, t, row);
    render::Frame f;
    f.camera = *render::PresetCamera(o.camera, p.pose, length);
    f.pose = p.pose;
    f.waves = m.waves.get();
    f.t = t;
    if (chart) {
      if (!chart->track_N.empty()) chart->track_N.pop_back();  // the last frame's interpolated point
      for (; tracked <= row && tracked < log.rows.size(); ++tracked) {
        chart->track_N.emplace_back(log.rows[tracked][x_col], log.rows[tracked][y_col]);
      }
      chart->track_N.emplace_back(p.pose.p_NB_N.x(), p.pose.p_NB_N.y());
      f.chart = chart;
    }
    if (o.overlay) {
      double heading = controllers::CompassDegrees(p.yaw);
      if (heading >= 359.95) heading = 0;  // shown to 0.1 deg: 359.96 reads 000.0, not 360.0
      f.overlay = {Overlay("time", t, 2, "s", false), Overlay("heave", p.heave, 3, "m"), Overlay("roll", p.roll, 2, "deg"),
                   Overlay("pitch", p.pitch, 2, "deg"), Overlay("heading", heading, 1, "deg", false),
                   Overlay("speed", p.speed, 2, "m/s", false)};
    }
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", n);
    writer.Write((fs::path(dir) / name).string(), renderer.Render(f));
    ++n;
    if (o.progress) o.progress(n, total);
  }
  writer.Finish();
  return n;
}

bool MakeVideo(const std::string& frames_dir, const std::string& video_stem, double fps, std::ostream& out) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    out << "  no video: ffmpeg is not installed (apt-get install ffmpeg); the frames are in " << frames_dir << "\n";
    return false;
  }
  std::ostringstream rate;
  rate << fps;
  const std::string input = "'" + frames_dir + "/%06d.png'";
  const std::string mp4 = "ffmpeg -loglevel error -y -framerate " + rate.str() + " -i " + input +
                          " -c:v libx264 -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' '" + video_stem + ".mp4'";
  const std::string gif = "ffmpeg -loglevel error -y -framerate " + rate.str() + " -i " + input +
                          " -vf 'scale=640:-1:flags=lanczos,split[a][b];[a]palettegen[p];[b][p]paletteuse' '" + video_stem + ".gif'";
  const bool ok = std::system(mp4.c_str()) == 0 && std::system(gif.c_str()) == 0;
  out << (ok ? "  wrote " + video_stem + ".mp4 and .gif\n" : "  ffmpeg failed to make the video\n");
  return ok;
}

}  // namespace vesselsim::pictures
