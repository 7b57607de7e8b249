#include "vesselsim/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

#include <plplot.h>

#include "vesselsim/base/unique_name.hpp"
#include "vesselsim/render/image.hpp"

namespace vesselsim::render {
namespace {

std::mutex plplot_mutex;  // PLplot keeps global state

struct Bounds {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};

Bounds BoundsOf(const Panel& p) {
  Bounds b;
  for (const Series& s : p.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double y = p.log_y ? std::log10(std::max(s.y[i], 1e-300)) : s.y[i];
      const double x = p.log_x ? std::log10(std::max(s.x[i], 1e-300)) : s.x[i];
      b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
    }
  }
  if (b.x0 > b.x1) b = {0, 1, 0, 1};
  if (p.log_y) b.y0 = std::max(b.y0, b.y1 - 8);  // eight decades are plenty
  if (p.y_range) b.y0 = (*p.y_range)[0], b.y1 = (*p.y_range)[1];
  if (b.x1 - b.x0 < 1e-12) b.x0 -= 0.5, b.x1 += 0.5;
  if (b.y1 - b.y0 < 1e-12) b.y0 -= 0.5, b.y1 += 0.5;
  const double pad = 0.05 * (b.y1 - b.y0);
  b.y0 -= pad, b.y1 += pad;
  if (p.equal_axes) {  // a track: margin on both axes so points at the ends are not cut
    const double xpad = 0.05 * (b.x1 - b.x0);
    b.x0 -= xpad, b.x1 += xpad;
  }
  return b;
}

// The panel's place in the image (index of count, top to bottom), its axes, grid and labels.
void DrawFrame(const Panel& p, const Bounds& b, int index, int count) {
  const double top = 0.93 - index * (0.85 / count), bottom = top - 0.85 / count + (count > 1 ? 0.13 : 0.09);
  plcol0(15);
  plvpor(0.09, 0.97, bottom, top);
  if (p.equal_axes) plvpas(0.09, 0.97, bottom, top, (b.y1 - b.y0) / (b.x1 - b.x0));  // one metre = one metre
  plwind(b.x0, b.x1, b.y0, b.y1);
  plcol0(15);
  plschr(0, 0.8);
  plbox(p.log_x ? "bcgnstl" : "bcgnst", 0, 0, p.log_y ? "bcgnstvl" : "bcgnstv", 0, 0);
  pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
}

// A series in plot coordinates (log10 on log axes), in pieces: a non-finite value breaks a line (a
// heading wrapping from 359 to 0 deg).
struct Pieces {
  std::vector<std::vector<PLFLT>> xs, ys;
};
Pieces SplitAtGaps(const Panel& p, const Series& s) {
  Pieces out;
  out.xs.resize(1);
  out.ys.resize(1);
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      if (!out.xs.back().empty()) out.xs.emplace_back(), out.ys.emplace_back();
      continue;
    }
    out.xs.back().push_back(p.log_x ? std::log10(std::max(s.x[i], 1e-300)) : s.x[i]);
    out.ys.back().push_back(p.log_y ? std::log10(std::max(s.y[i], 1e-300)) : s.y[i]);
  }
  return out;
}

// Points coloured by value along a straight blue-to-red ramp (PLplot's default passes through black).
void DrawValuePoints(const Series& s, const std::vector<PLFLT>& x, const std::vector<PLFLT>& y, PLINT color) {
  const PLFLT pos[] = {0.0, 1.0}, red[] = {0.12, 0.84}, green[] = {0.47, 0.15}, blue[] = {0.71, 0.16};
  plscmap1n(256);
  plscmap1l(1, 2, pos, red, green, blue, nullptr);
  const auto [lo, hi] = std::minmax_element(s.values.begin(), s.values.end());
  const double span = *hi - *lo > 0 ? *hi - *lo : 1.0;
  plschr(0, 0.45);
  for (std::size_t point = 0; point < x.size(); ++point) {
    plcol1((s.values[point] - *lo) / span);
    plstring(1, &x[point], &y[point], "●");
  }
  plschr(0, 0.8);
  plcol0(color);
}

void DrawSeries(const Panel& p, const Series& s, PLINT color) {
  plscol0(color, s.color[0], s.color[1], s.color[2]);
  plcol0(color);
  const Pieces pieces = SplitAtGaps(p, s);
  for (std::size_t piece = 0; piece < pieces.xs.size(); ++piece) {
    const std::vector<PLFLT>& x = pieces.xs[piece];
    const std::vector<PLFLT>& y = pieces.ys[piece];
    const PLINT n = static_cast<PLINT>(x.size());
    if (s.style == Series::Style::kPoints && !s.values.empty() && s.values.size() == s.x.size() && pieces.xs.size() == 1) {
      DrawValuePoints(s, x, y, color);
    } else if (s.style == Series::Style::kPoints) {
      plschr(0, 0.45);
      plstring(n, x.data(), y.data(), "●");
      plschr(0, 0.8);
    } else {
      pllsty(s.style == Series::Style::kDashed ? 2 : 1);
      plwidth(2.0);
      plline(n, x.data(), y.data());
      pllsty(1);
      plwidth(1.0);
    }
  }
}

// The legend's entries, in PLplot's parallel arrays; drawn inside the top right corner.
struct Legend {
  std::vector<PLINT> opts, line_colors, line_styles, symbol_colors, symbol_numbers;
  std::vector<PLFLT> line_widths, symbol_scales;
  std::vector<const char*> texts, symbols;

  void Add(const Series& s, PLINT color) {
    opts.push_back(s.style == Series::Style::kPoints ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
    line_colors.push_back(color);
    line_styles.push_back(s.style == Series::Style::kDashed ? 2 : 1);
    line_widths.push_back(2.0);
    symbol_colors.push_back(color);
    symbol_scales.push_back(1.0);
    symbol_numbers.push_back(1);
    symbols.push_back("●");
    texts.push_back(s.label.c_str());
  }
  void Draw() {
    if (texts.empty()) return;
    PLFLT legend_w = 0, legend_h = 0;
    plscol0a(14, 255, 255, 255, 0.85);
    const std::size_t n = texts.size();
    const std::vector<PLINT> text_colors(n, 15), box_colors(n, 0), box_patterns(n, 0);
    const std::vector<PLFLT> box_scales(n, 1.0), box_widths(n, 1.0);
    pllegend(&legend_w, &legend_h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE,
             0.01, 0.02, 0.08, 14, 15, 1, 0, 0, static_cast<PLINT>(n), opts.data(), 1.0, 0.65, 1.6, 1.0,
             text_colors.data(), texts.data(), box_colors.data(), box_patterns.data(), box_scales.data(), box_widths.data(),
             line_colors.data(), line_styles.data(), line_widths.data(), symbol_colors.data(), symbol_scales.data(),
             symbol_numbers.data(), symbols.data());
  }
};

void DrawPanel(const Panel& p, int index, int count) {
  DrawFrame(p, BoundsOf(p), index, count);
  Legend legend;
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const PLINT color = static_cast<PLINT>(k + 1);
    DrawSeries(p, p.series[k], color);
    if (!p.series[k].label.empty()) legend.Add(p.series[k], color);  // unlabelled: drawn, not listed
  }
  legend.Draw();
}

}  // namespace

std::array<int, 3> PlotColor(int index) {
  // Matplotlib's "tab10", which stays distinguishable in print and for most colour vision.
  static const std::array<std::array<int, 3>, 6> colors = {
      {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14}, {148, 103, 189}, {140, 86, 75}}};
  return colors[static_cast<std::size_t>(index) % colors.size()];
}

void WritePlot(const std::string& path, const std::vector<Panel>& panels, int width, int height) {
  const std::filesystem::path target(path);
  std::string hidden = ".";
  hidden += target.filename().string();
  hidden += ".tmp" + base::UniqueSuffix() + ".png";  // unique: two runs into one folder once shared a fixed name
  const std::filesystem::path temp = target.parent_path() / hidden;
  {
    std::lock_guard<std::mutex> lock(plplot_mutex);
    PLINT stream = 0;
    plmkstrm(&stream);  // a fresh stream each time: nothing leaks from the last plot
    plsdev("pngcairo");
    plsfnam(temp.c_str());
    const std::string geometry = std::to_string(width) + "x" + std::to_string(height);
    plsetopt("geometry", geometry.c_str());
    plscolbg(255, 255, 255);
    plscol0(15, 30, 30, 30);  // axes and text
    plinit();
    pladv(0);
    for (std::size_t i = 0; i < panels.size(); ++i) DrawPanel(panels[i], static_cast<int>(i), static_cast<int>(panels.size()));
    plend1();
  }
  if (!std::filesystem::exists(temp)) throw RenderError("PLplot did not write '" + path + "' (is plplot-driver-cairo installed?)");
  // PLplot does not report a failed write (issue #11: a full disk cut a plot at 4,096 bytes and the run
  // exited 0): the file is decoded whole before it takes the target's name.
  std::error_code ec;
  try {
    ReadPng(temp.string());
  } catch (const RenderError&) {
    std::filesystem::remove(temp, ec);
    throw RenderError("PLplot could not write '" + path + "' whole (is the disk full?)");
  }
  std::filesystem::rename(temp, target, ec);
  if (ec) throw RenderError("cannot write '" + path + "': " + ec.message());
}

}  // namespace vesselsim::render
