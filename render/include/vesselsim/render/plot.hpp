#pragma once
// PNG plots of time series and x-y data through PLplot's pngcairo device (Debian libplplot-dev,
// plplot-driver-cairo): panels stacked top to bottom, each with axis labels carrying units, a title
// and a legend.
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

// Writes the panels as one PNG of width x height pixels (temporary name, then rename). Throws
// RenderError when PLplot cannot write it.
void WritePlot(const std::string& path, const std::vector<Panel>& panels, int width = 1200, int height = 700);

}  // namespace vesselsim::render
