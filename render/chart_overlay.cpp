#include "vesselsim/render/chart_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "vesselsim/render/text_overlay.hpp"

namespace vesselsim::render {
namespace {

constexpr unsigned char kTrack[3] = {255, 140, 20};    // orange: reads over blue water
constexpr unsigned char kWaypoint[3] = {220, 30, 40};  // red
constexpr unsigned char kInk[3] = {15, 15, 15};
constexpr unsigned char kPaper[3] = {255, 255, 255};
// The top right corner the north arrow and its N take, in text lines from the image's right and top.
constexpr double kNorthCorner[2] = {4.0, 7.5};

std::optional<Eigen::Vector2d> OnWater(const Camera& c, const Image& img, const Eigen::Vector2d& p_N) {
  return ProjectToPixel(c, img.width, img.height, Eigen::Vector3d(p_N.x(), p_N.y(), 0));
}

// A line `width` px wide, as overlapping discs every half pixel (antialiased at its edge).
void DrawLine(Image& img, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const unsigned char rgb[3], double width) {
  const double r = 0.5 * width;
  const int steps = std::max(1, static_cast<int>(std::ceil(2 * (b - a).norm())));
  if (steps > 20000) return;  // a point far behind the frame: nothing of it would show
  const Eigen::Vector2d lo = a.cwiseMin(b).array() - r - 1, hi = a.cwiseMax(b).array() + r + 1;
  for (int y = std::max(0, static_cast<int>(lo.y())); y <= std::min(img.height - 1, static_cast<int>(hi.y())); ++y) {
    for (int x = std::max(0, static_cast<int>(lo.x())); x <= std::min(img.width - 1, static_cast<int>(hi.x())); ++x) {
      // Distance from the pixel centre to the segment.
      const Eigen::Vector2d p(x + 0.5, y + 0.5), d = b - a;
      const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      const double coverage = std::clamp(r + 0.5 - (p - (a + t * d)).norm(), 0.0, 1.0);
      if (coverage > 0) Blend(img, x, y, rgb, coverage);
    }
  }
}

void DrawRing(Image& img, const Eigen::Vector2d& c, double radius, const unsigned char rgb[3], double width) {
  constexpr int kSides = 32;
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2 * 3.14159265358979 * i / kSides, a1 = 2 * 3.14159265358979 * (i + 1) / kSides;
    DrawLine(img, c + radius * Eigen::Vector2d(std::cos(a0), std::sin(a0)), c + radius * Eigen::Vector2d(std::cos(a1), std::sin(a1)), rgb, width);
  }
}

// The length in metres as the bar's label: "5 m", "0.5 m", "200 m".
std::string LengthLabel(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%g m", metres);
  return text;
}

}  // namespace

double MetresPerPixel(const Camera& camera, int width, int height) {
  const Eigen::Vector2d below(camera.target_N.x(), camera.target_N.y());
  const Camera& c = camera;
  const auto a = ProjectToPixel(c, width, height, Eigen::Vector3d(below.x(), below.y(), 0));
  const auto b = ProjectToPixel(c, width, height, Eigen::Vector3d(below.x(), below.y() + 1.0, 0));
  if (!a || !b || (*b - *a).norm() <= 0) return 0;
  return 1.0 / (*b - *a).norm();
}

double RoundLength(double at_most_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(at_most_m)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= at_most_m * (1 + 1e-12)) return m * decade;
  }
  return decade;
}

ScaleBar DrawChart(Image& image, const Camera& camera, const ChartOverlay& chart) {
  const int line = std::max(12, image.height / 40);  // the text overlay's size (renderer.cpp)
  // The track so far, then the waypoints over it.
  std::optional<Eigen::Vector2d> last;
  for (const Eigen::Vector2d& p : chart.track_N) {
    const auto px = OnWater(camera, image, p);
    if (px && last && (*px - *last).norm() > 1e-6) DrawLine(image, *last, *px, kTrack, std::max(2.0, line / 6.0));
    last = px;
  }
  const Eigen::Vector2d centre(0.5 * image.width, 0.5 * image.height);
  const Eigen::Vector2d boat_N(camera.target_N.x(), camera.target_N.y());
  for (std::size_t i = 0; i < chart.waypoints_N.size(); ++i) {
    const auto px = OnWater(camera, image, chart.waypoints_N[i]);
    if (!px) continue;
    const std::string name = std::to_string(i + 1);
    const Eigen::Vector2d d = *px - centre;
    const double margin = 1.5 * line;
    const double reach = std::min(std::abs(d.x()) > 0 ? (centre.x() - margin) / std::abs(d.x()) : 1e300,
                                  std::abs(d.y()) > 0 ? (centre.y() - margin) / std::abs(d.y()) : 1e300);
    if (reach >= 1) {
      DrawRing(image, *px, 0.6 * line, kWaypoint, std::max(2.0, line / 6.0));
      DrawText(image, static_cast<int>(px->x() + 0.8 * line), static_cast<int>(px->y() + 0.4 * line), name, line,
               {kWaypoint[0], kWaypoint[1], kWaypoint[2]});
      continue;
    }
    // Out of the picture (a boat-sized view of a mission tens of metres across): an arrowhead at the
    // edge, the way to it, with its number and distance, so that the next waypoint is never lost;
    // kept below the north arrow's corner, which it would cross for a waypoint to the north-east.
    const Eigen::Vector2d way = d.normalized(), side(-way.y(), way.x());
    Eigen::Vector2d tip = centre + reach * d;
    if (tip.x() > image.width - kNorthCorner[0] * line && tip.y() < kNorthCorner[1] * line && d.y() < 0) {
      tip = centre + (centre.y() - kNorthCorner[1] * line) / std::abs(d.y()) * d;
    }
    // A long head on a shaft: an equilateral head alone reads as pointing any of three ways.
    DrawLine(image, tip - 2.2 * line * way, tip - 0.5 * line * way, kWaypoint, 3.0);
    for (double w = 0; w <= 0.35 * line; w += 0.5) {
      DrawLine(image, tip - 1.1 * line * way + w * side, tip, kWaypoint, 2.0);
      DrawLine(image, tip - 1.1 * line * way - w * side, tip, kWaypoint, 2.0);
    }
    char label[48];
    std::snprintf(label, sizeof label, "%s: %.0f m", name.c_str(), (chart.waypoints_N[i] - boat_N).norm());
    const Eigen::Vector2d at = tip - 2.8 * line * way;
    DrawText(image, static_cast<int>(at.x() - 0.5 * TextWidth(label, line) * (1 + way.x())), static_cast<int>(at.y() + 0.4 * line),
             label, line, {kPaper[0], kPaper[1], kPaper[2]});
  }
  ScaleBar bar;
  const double m_per_px = MetresPerPixel(camera, image.width, image.height);
  if (m_per_px > 0) {
    bar.length_m = RoundLength(0.2 * image.width * m_per_px);
    const double y = image.height - 1.5 * line;
    bar.from_px = Eigen::Vector2d(1.5 * line, y);
    bar.to_px = bar.from_px + Eigen::Vector2d(bar.length_m / m_per_px, 0);
    const double thick = std::max(4.0, line / 3.0);
    DrawLine(image, bar.from_px, bar.to_px, kInk, thick + 2);
    DrawLine(image, bar.from_px, bar.to_px, kPaper, thick);
    const std::string label = LengthLabel(bar.length_m);
    const int label_x = static_cast<int>(0.5 * (bar.from_px.x() + bar.to_px.x())) - TextWidth(label, line) / 2;
    DrawText(image, label_x, static_cast<int>(y - thick), label, line, {kPaper[0], kPaper[1], kPaper[2]});
  }
  // North: the way a step north moves on the picture, from the point below the target.
  const Eigen::Vector2d below(camera.target_N.x(), camera.target_N.y());
  const auto p0 = OnWater(camera, image, below), p1 = OnWater(camera, image, below + Eigen::Vector2d(1, 0));
  if (p0 && p1 && (*p1 - *p0).norm() > 0) {
    const Eigen::Vector2d up = (*p1 - *p0).normalized(), side(-up.y(), up.x());
    const Eigen::Vector2d base(image.width - 2.0 * line, 4.5 * line), tip = base + 2.5 * line * up;
    for (const auto& [rgb, w] : {std::pair{kInk, 5.0}, std::pair{kPaper, 3.0}}) {
      DrawLine(image, base, tip, rgb, w);
      DrawLine(image, tip, tip - 0.8 * line * up + 0.5 * line * side, rgb, w);
      DrawLine(image, tip, tip - 0.8 * line * up - 0.5 * line * side, rgb, w);
    }
    const Eigen::Vector2d n_at = tip + 0.9 * line * up;
    DrawText(image, static_cast<int>(n_at.x() - TextWidth("N", line) / 2.0), static_cast<int>(n_at.y() + 0.4 * line), "N", line,
             {kPaper[0], kPaper[1], kPaper[2]});
  }
  return bar;
}

}  // namespace vesselsim::render
