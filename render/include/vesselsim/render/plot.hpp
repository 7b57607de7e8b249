#pragma once
// PNG plots of time series and x-y data through PLplot's pngcairo device (Debian libplplot-dev,
// plplot-driver-cairo): panels stacked top to bottom, filling the image, each with axis labels
// carrying units, a title and a legend. What a reader must be able to see is laid out from the data
// (issue #11): the legend goes into a corner of the box that no line or point enters (its size is
// measured by PLplot itself), or beside the box where none is free (every box of the image then
// narrows alike, so stacked time axes stay aligned); a line drawn over another that it
// coincides with (fore and aft thrusters given the same command) is dashed over a wider one, so both
// show; log axes label every 1, 2, 5, ... decades so that labels keep three text lines apart.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace vesselsim::render {

struct Series {
  enum class Style { kLine, kDashed, kPoints };
  Series() = default;
  Series(std::string l, std::vector<double> xs, std::vector<double> ys, Style st = Style::kLine,
         std::array<int, 3> c = {31, 119, 180})
      : label(std::move(l)), x(std::move(xs)), y(std::move(ys)), style(st), color(c) {}
  std::string label;
  std::vector<double> x, y;
  std::vector<double> values;  // kPoints: a value per point, coloured blue (low) to red (high)
  Style style = Style::kLine;
  std::array<int, 3> color{31, 119, 180};  // RGB 0-255
};

struct Panel {
  Panel() = default;
  Panel(std::string t, std::string xl, std::string yl, std::vector<Series> s = {})
      : title(std::move(t)), x_label(std::move(xl)), y_label(std::move(yl)), series(std::move(s)) {}
  std::string title, x_label, y_label;  // labels name their units: "t [s]"
  std::vector<Series> series;
  bool equal_axes = false;              // a track: metres east and north at one scale
  bool log_x = false, log_y = false;    // a Bode plot, a spectrum
  std::optional<std::array<double, 2>> y_range;
};

// The standard colours, for series that want to be told apart.
std::array<int, 3> PlotColor(int index);

// Where a panel's parts were drawn, in its plot coordinates (log10 of the value on a log axis), so that
// what a reader sees can be checked.
struct PanelLayout {
  std::array<double, 4> box{};                  // x0, x1, y0, y1: the axes' ranges
  std::optional<std::array<double, 4>> legend;  // x0, x1, y0, y1 of the legend's box (x0 > box's x1: beside it)
  std::array<double, 2> viewport_x{};           // left, right of the box [fraction of the image width]
  std::array<double, 2> viewport_y{};           // bottom, top of the box [fraction of the image height]
  int x_decades_per_label = 1, y_decades_per_label = 1;  // log axes
  std::vector<int> line_styles;                 // per series: PLplot's pllsty (1 solid, 2.. dashes)
  std::vector<double> line_widths;              // per series
};

// Writes the panels as one PNG of width x height pixels (temporary name, then rename) and returns
// their layout. Throws RenderError when PLplot cannot write it.
std::vector<PanelLayout> WritePlot(const std::string& path, const std::vector<Panel>& panels, int width = 1200,
                                   int height = 700);

}  // namespace vesselsim::render
