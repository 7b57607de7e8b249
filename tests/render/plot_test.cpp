// Plots a reader can read (issue #11), checked on the layout PLplot drew and on the pixels: the legend
// sits where no data goes, coincident lines both show, log axes are not crammed, the panels take the
// image's height.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "vesselsim/render/image.hpp"
#include "vesselsim/render/plot.hpp"

namespace vesselsim::render {
namespace {

namespace fs = std::filesystem;

std::string TempPng(const std::string& name) { return (fs::path(::testing::TempDir()) / ("vesselsim_" + name + ".png")).string(); }

// Whether any point of the series, or the straight line between two of its points, lies in the box.
bool Enters(const Series& s, const std::array<double, 4>& box) {
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const int substeps = i == 0 || s.style == Series::Style::kPoints ? 1 : 50;
    for (int k = 0; k < substeps; ++k) {
      const double u = substeps == 1 ? 1.0 : (k + 1.0) / substeps;
      const double x = i == 0 ? s.x[i] : s.x[i - 1] + u * (s.x[i] - s.x[i - 1]);
      const double y = i == 0 ? s.y[i] : s.y[i - 1] + u * (s.y[i] - s.y[i - 1]);
      if (x >= box[0] && x <= box[1] && y >= box[2] && y <= box[3]) return true;
    }
  }
  return false;
}

TEST(Plot, TheLegendTakesACornerNoDataEnters) {
  // A line from the bottom left to the top right, as the mission's track runs: the top right corner,
  // where the legend used to sit, is taken.
  Series rising("rising", {}, {}, Series::Style::kLine, PlotColor(0));
  Series dots("samples", {}, {}, Series::Style::kPoints, PlotColor(1));
  for (int i = 0; i <= 100; ++i) {
    rising.x.push_back(i), rising.y.push_back(0.6 * i);
    if (i % 10 == 0) dots.x.push_back(i), dots.y.push_back(0.6 * i);
  }
  for (const bool track : {false, true}) {
    Panel p("track", "east [m]", "north [m]", {rising, dots});
    p.equal_axes = track;
    const auto layout = WritePlot(TempPng("legend_corner"), {p}, 1200, 900);
    ASSERT_EQ(layout.size(), 1u);
    ASSERT_TRUE(layout[0].legend.has_value());
    const auto& legend = *layout[0].legend;
    EXPECT_FALSE(Enters(rising, legend)) << "track " << track;
    EXPECT_FALSE(Enters(dots, legend)) << "track " << track;
    // And it is inside the box, where PLplot was told to put it.
    EXPECT_GE(legend[0], layout[0].box[0]);
    EXPECT_LE(legend[1], layout[0].box[1]);
  }
}

TEST(Plot, DataInEveryCornerPutTheLegendBesideTheBoxAndKeepTheTimeAxesAligned) {
  // Noise over the whole span, as a heave signal, above a panel with a free corner: the first legend
  // goes beside its box, and both boxes narrow alike so that one time reads at one x.
  Series noise("heave", {}, {}, Series::Style::kLine, PlotColor(0));
  for (int i = 0; i <= 2000; ++i) noise.x.push_back(0.1 * i), noise.y.push_back(std::sin(1.7 * i) * std::cos(0.31 * i));
  Series second("pitch", noise.x, {}, Series::Style::kLine, PlotColor(1));
  for (double y : noise.y) second.y.push_back(-y);
  Series ramp("surge force", noise.x, {}, Series::Style::kLine, PlotColor(2));
  for (double x : ramp.x) ramp.y.push_back(x);
  const Panel crowded("motions", "t [s]", "x [m]", {noise, second}), clear("command", "t [s]", "F [N]", {ramp});
  const auto layout = WritePlot(TempPng("legend_beside"), {crowded, clear}, 1200, 700);
  ASSERT_EQ(layout.size(), 2u);
  for (const PanelLayout& l : layout) {
    ASSERT_TRUE(l.legend.has_value());
    EXPECT_FALSE(Enters(noise, *l.legend));
    EXPECT_FALSE(Enters(second, *l.legend));
    EXPECT_FALSE(Enters(ramp, *l.legend));
  }
  EXPECT_GT((*layout[0].legend)[0], layout[0].box[1]);  // beside the box, right of it
  EXPECT_LE((*layout[1].legend)[1], layout[1].box[1]);  // the clear panel's stays inside
  EXPECT_LT(layout[0].viewport_x[1], 0.95);
  EXPECT_DOUBLE_EQ(layout[0].viewport_x[0], layout[1].viewport_x[0]);
  EXPECT_DOUBLE_EQ(layout[0].viewport_x[1], layout[1].viewport_x[1]);
  EXPECT_DOUBLE_EQ(layout[0].box[1], 200.0);  // and no range grew to make room
}

// Pixels within 40 of a colour (sum of absolute differences).
int PixelsOf(const Image& img, const std::array<int, 3>& rgb) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.At(x, y);
      n += std::abs(p[0] - rgb[0]) + std::abs(p[1] - rgb[1]) + std::abs(p[2] - rgb[2]) < 40;
    }
  }
  return n;
}

TEST(Plot, CoincidentLinesBothShow) {
  // The fore and aft thrusters given one command: the second line used to hide the first whole.
  Series fore("port_fore", {}, {}, Series::Style::kLine, {31, 119, 180});
  for (int i = 0; i <= 400; ++i) fore.x.push_back(i), fore.y.push_back(5 + 3 * std::sin(0.05 * i));
  Series aft = fore;
  aft.label = "port_aft";
  aft.color = {214, 39, 40};
  const Panel p("thrusters", "t [s]", "thrust [N]", {fore, aft});
  const std::string path = TempPng("coincident");
  const auto layout = WritePlot(path, {p}, 1200, 500);
  ASSERT_EQ(layout[0].line_styles.size(), 2u);
  EXPECT_EQ(layout[0].line_styles[0], 1);
  EXPECT_NE(layout[0].line_styles[1], 1);                        // dashed over ...
  EXPECT_GT(layout[0].line_widths[0], layout[0].line_widths[1]);  // ... a wider line
  const Image img = ReadPng(path);
  // Both colours are on the picture in quantity, not the first only in its legend entry.
  EXPECT_GT(PixelsOf(img, fore.color), 500);
  EXPECT_GT(PixelsOf(img, aft.color), 500);
  // Lines that only cross are left as they are.
  Series other("other", fore.x, {}, Series::Style::kLine, {44, 160, 44});
  for (double x : other.x) other.y.push_back(5 - 3 * std::sin(0.05 * x));
  const auto apart = WritePlot(TempPng("apart"), {Panel("two", "t [s]", "y", {fore, other})}, 1200, 500);
  EXPECT_EQ(apart[0].line_styles[1], 1);
  EXPECT_EQ(apart[0].line_widths[0], apart[0].line_widths[1]);
}

TEST(Plot, LogAxesLabelEveryFewDecadesWhereOneAWouldCram) {
  Series spectrum("heave", {}, {}, Series::Style::kLine, PlotColor(0));
  for (int i = 1; i <= 200; ++i) spectrum.x.push_back(0.01 * i), spectrum.y.push_back(std::pow(10.0, -8.0 * i / 200));
  Panel p("spectra", "f [Hz]", "S [m^2/Hz]", {spectrum});
  p.log_y = true;
  // Eight decades on a two-panel 700 px figure: one label a decade put them 25 px apart.
  const auto small = WritePlot(TempPng("log_small"), {p, p}, 1200, 700);
  EXPECT_GE(small[0].y_decades_per_label, 2);
  // Three decades on a tall single panel have room for one a decade.
  Series short_span = spectrum;
  for (double& y : short_span.y) y = std::pow(y, 3.0 / 8.0);
  Panel q("spectrum", "f [Hz]", "S", {short_span});
  q.log_y = true;
  EXPECT_EQ(WritePlot(TempPng("log_tall"), {q}, 1200, 900)[0].y_decades_per_label, 1);
}

TEST(Plot, PanelsTakeTheImagesHeight) {
  // Two panels once left a fifth of the image blank below them.
  const Panel p("sine", "t [s]", "x [m]", {Series("sin", {0, 1, 2, 3}, {0, 0.84, 0.91, 0.14})});
  const auto layout = WritePlot(TempPng("fill"), {p, p}, 1200, 700);
  ASSERT_EQ(layout.size(), 2u);
  EXPECT_GT(layout[0].viewport_y[1], 0.9);               // the first box starts below the title only
  EXPECT_LT(layout[1].viewport_y[0], 0.1);               // the last ends above the x labels only
  EXPECT_GT(layout[0].viewport_y[0], layout[1].viewport_y[1] + 0.08);  // room between for labels and title
  const double h0 = layout[0].viewport_y[1] - layout[0].viewport_y[0], h1 = layout[1].viewport_y[1] - layout[1].viewport_y[0];
  EXPECT_NEAR(h0, h1, 1e-9);
  EXPECT_GT(h0 + h1, 0.64);  // the boxes hold nearly two thirds of the height (0.59 before, with titles on labels)
}

}  // namespace
}  // namespace vesselsim::render
