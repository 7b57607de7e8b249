#include "vesselsim/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// Text sizes of this page as fractions of its height: every margin is so many text lines, so that the
// panels take all the height the labels leave (issue #11: the fixed fractions left a fifth of a
// two-panel figure blank).
struct PageText {
  double line = 0.02;  // one character height [fraction of the page height]
};
PageText MeasurePageText() {
  PLFLT def = 0, ht = 0, xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  plschr(0, 0.8);
  plgchr(&def, &ht);
  plgspa(&xmin, &xmax, &ymin, &ymax);
  PageText t;
  if (ymax > ymin && ht > 0) t.line = ht / (ymax - ymin);
  return t;
}

// Panel `index` of `count`, top to bottom: the title needs three text lines above its box, the tick
// labels and the x label 4.6 below it (its descenders clear the image's edge).
std::array<double, 2> PanelBand(const PageText& text, int index, int count) {
  const double above = 3.0 * text.line, below = 4.6 * text.line;
  const double h = (1.0 - count * (above + below)) / count;
  const double top = 1.0 - above - index * (h + above + below);
  return {top - h, top};
}

constexpr double kBoxRight = 0.97;  // the boxes' right edge where no legend is beside them

// `right`: the box's right edge [fraction of the image width], left of a legend outside it.
void SetViewport(const Panel& p, const Bounds& b, const std::array<double, 2>& band, double right) {
  plvpor(0.09, right, band[0], band[1]);
  if (p.equal_axes) plvpas(0.09, right, band[0], band[1], (b.y1 - b.y0) / (b.x1 - b.x0));  // one metre = one metre
  plwind(b.x0, b.x1, b.y0, b.y1);
}

// Decades between labels on a log axis `decades` long on `length_mm` of paper: the first of 1, 2, 5,
// 10, 20 that keeps labels `min_gap_mm` apart.
int DecadesPerLabel(double decades, double length_mm, double min_gap_mm) {
  for (int k : {1, 2, 5, 10, 20}) {
    if (length_mm / std::max(decades / k, 1.0) >= min_gap_mm) return k;
  }
  return 50;
}

void PowerOfTenLabel(PLINT, PLFLT value, char* text, PLINT length, PLPointer) {
  std::snprintf(text, static_cast<std::size_t>(length), "10#u%ld#d", std::lround(value));
}

// One axis' plbox options and tick interval: PLplot's own log labels ("l") put one at every decade
// whatever xtick says, so where that crams them, they are our own ("o") every k decades with a minor
// tick at each decade.
struct AxisTicks {
  std::string options;
  double tick = 0;
  int minor = 0;
  int decades_per_label = 1;
};
AxisTicks Ticks(bool log, std::string options, double lo, double hi, double length_mm, double min_gap_mm) {
  AxisTicks a;
  if (!log) {
    a.options = options;
    return a;
  }
  a.decades_per_label = DecadesPerLabel(hi - lo, length_mm, min_gap_mm);
  if (a.decades_per_label == 1) {
    a.options = options + "l";
  } else {
    a.options = options + "o";
    a.tick = a.decades_per_label;
    a.minor = a.decades_per_label;
  }
  return a;
}

// The axes, grid and labels of the box the viewport holds.
void DrawAxes(const Panel& p, const Bounds& b, const PageText& text, PanelLayout& layout) {
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  plgvpd(&x0, &x1, &y0, &y1);
  PLFLT sx0 = 0, sx1 = 0, sy0 = 0, sy1 = 0;
  plgspa(&sx0, &sx1, &sy0, &sy1);
  const double line_mm = text.line * (sy1 - sy0);
  const AxisTicks xt = Ticks(p.log_x, "bcgnst", b.x0, b.x1, (x1 - x0) * (sx1 - sx0), 6.0 * line_mm);
  const AxisTicks yt = Ticks(p.log_y, "bcgnstv", b.y0, b.y1, (y1 - y0) * (sy1 - sy0), 3.0 * line_mm);
  layout.x_decades_per_label = xt.decades_per_label;
  layout.y_decades_per_label = yt.decades_per_label;
  layout.viewport_y = {y0, y1};
  plcol0(15);
  plschr(0, 0.8);
  plslabelfunc(PowerOfTenLabel, nullptr);
  plbox(xt.options.c_str(), xt.tick, xt.minor, yt.options.c_str(), yt.tick, yt.minor);
  plslabelfunc(nullptr, nullptr);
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

// How a series' lines are drawn: a line that coincides with an earlier one is dashed (a pattern of
// its own) over that one drawn wide, so that a reader sees both.
struct LineLook {
  int style = 1;
  double width = 2.0;
};

// The share of b's points (up to 2000 of them) within `tolerance` of a's line at the same x; 0 where a's
// x does not increase (a track), which has no "same x".
double CoincidentShare(const Pieces& a, const Pieces& b, double tolerance) {
  std::vector<PLFLT> ax, ay;
  for (std::size_t k = 0; k < a.xs.size(); ++k) ax.insert(ax.end(), a.xs[k].begin(), a.xs[k].end()), ay.insert(ay.end(), a.ys[k].begin(), a.ys[k].end());
  if (ax.size() < 2 || !std::is_sorted(ax.begin(), ax.end())) return 0;
  std::size_t total = 0, hits = 0;
  for (std::size_t k = 0; k < b.xs.size(); ++k) total += b.xs[k].size();
  const std::size_t stride = std::max<std::size_t>(1, total / 2000);
  std::size_t seen = 0, counted = 0;
  for (std::size_t k = 0; k < b.xs.size(); ++k) {
    for (std::size_t i = 0; i < b.xs[k].size(); ++i, ++seen) {
      if (seen % stride != 0) continue;
      const auto it = std::lower_bound(ax.begin(), ax.end(), b.xs[k][i]);
      if (it == ax.end()) continue;
      ++counted;
      hits += std::abs(ay[static_cast<std::size_t>(it - ax.begin())] - b.ys[k][i]) <= tolerance;
    }
  }
  return counted > 0 ? static_cast<double>(hits) / static_cast<double>(counted) : 0.0;
}

std::vector<LineLook> LineLooks(const Panel& p, const std::vector<Pieces>& pieces, const Bounds& b) {
  std::vector<LineLook> looks(p.series.size());
  std::vector<int> base(p.series.size(), -1);  // the earlier line each one coincides with
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    if (p.series[k].style == Series::Style::kDashed) looks[k].style = 2;
    if (p.series[k].style == Series::Style::kPoints) continue;
    for (std::size_t j = 0; j < k; ++j) {
      if (base[j] >= 0 || p.series[j].style == Series::Style::kPoints) continue;
      if (CoincidentShare(pieces[j], pieces[k], 0.01 * (b.y1 - b.y0)) < 0.98) continue;  // curves that only decay to one baseline are not one
      base[k] = static_cast<int>(j);
      break;
    }
  }
  // Over a base line of n coincident ones: the base widest, each later one narrower and dashed in a
  // pattern of its own (PLplot's 2..8), so that every one shows at the edges of the one above it.
  for (std::size_t j = 0; j < p.series.size(); ++j) {
    int over = 0;
    for (std::size_t k = j + 1; k < p.series.size(); ++k) over += base[k] == static_cast<int>(j);
    if (over == 0) continue;
    looks[j].width = 2.0 + 2.5 * over;
    int i = 0;
    for (std::size_t k = j + 1; k < p.series.size(); ++k) {
      if (base[k] != static_cast<int>(j)) continue;
      ++i;
      looks[k].width = 2.0 + 2.5 * (over - i);
      looks[k].style = 2 + ((i - 1) % 7);
    }
  }
  return looks;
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

void DrawSeries(const Series& s, const Pieces& pieces, const LineLook& look, PLINT color) {
  plscol0(color, s.color[0], s.color[1], s.color[2]);
  plcol0(color);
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
      pllsty(look.style);
      plwidth(look.width);
      plline(n, x.data(), y.data());
      pllsty(1);
      plwidth(1.0);
    }
  }
}

// The legend's entries, in PLplot's parallel arrays.
constexpr PLINT kInvisible = 13;  // a colour of alpha 0: the measuring pass draws nothing
struct Legend {
  std::vector<PLINT> opts, line_colors, line_styles, symbol_colors, symbol_numbers;
  std::vector<PLFLT> line_widths, symbol_scales;
  std::vector<const char*> texts, symbols;

  void Add(const Series& s, const LineLook& look, PLINT color) {
    opts.push_back(s.style == Series::Style::kPoints ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
    line_colors.push_back(color);
    line_styles.push_back(look.style);
    line_widths.push_back(look.width);
    symbol_colors.push_back(color);
    symbol_scales.push_back(1.0);
    symbol_numbers.push_back(1);
    symbols.push_back("●");
    texts.push_back(s.label.c_str());
  }
  // Draws it in a column at `corner` (PL_POSITION_*) inside the box, or `outside` it on the right,
  // and returns its size as fractions of the box; `invisible`: in a colour of alpha 0, only to learn
  // that size from PLplot's own text metrics.
  std::array<double, 2> Draw(PLINT corner, bool outside, bool invisible) {
    PLFLT legend_w = 0, legend_h = 0;
    plscol0a(14, 255, 255, 255, 0.85);
    plscol0a(kInvisible, 0, 0, 0, 0.0);
    const std::size_t n = texts.size();
    const std::vector<PLINT> text_colors(n, invisible ? kInvisible : 15), box_colors(n, 0), box_patterns(n, 0);
    const std::vector<PLINT> hidden(n, kInvisible);
    const std::vector<PLFLT> box_scales(n, 1.0), box_widths(n, 1.0);
    const PLINT position = outside ? PL_POSITION_RIGHT | PL_POSITION_OUTSIDE : corner | PL_POSITION_INSIDE;  // outside: centred on the right
    pllegend(&legend_w, &legend_h, invisible ? 0 : PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, kLegendOffset[0],
             outside ? 0.0 : kLegendOffset[1], 0.08, 14, 15, 1, 0, 0, static_cast<PLINT>(n), opts.data(), 1.0, 0.65, 1.6, 1.0,
             text_colors.data(), texts.data(), box_colors.data(), box_patterns.data(), box_scales.data(), box_widths.data(),
             invisible ? hidden.data() : line_colors.data(), line_styles.data(), line_widths.data(),
             invisible ? hidden.data() : symbol_colors.data(), symbol_scales.data(), symbol_numbers.data(), symbols.data());
    return {legend_w, legend_h};
  }
  static constexpr std::array<double, 2> kLegendOffset = {0.01, 0.02};  // from the box's corner [box fractions]
};

// The four corners a legend may take, most wanted first.
constexpr std::array<PLINT, 4> kCorners = {PL_POSITION_TOP | PL_POSITION_RIGHT, PL_POSITION_TOP | PL_POSITION_LEFT,
                                           PL_POSITION_BOTTOM | PL_POSITION_RIGHT, PL_POSITION_BOTTOM | PL_POSITION_LEFT};

// The legend's box in plot coordinates at `corner`, `size` in box fractions, with a small clearance.
std::array<double, 4> LegendBox(const Bounds& b, PLINT corner, const std::array<double, 2>& size) {
  const double clear = 0.01;
  const double w = size[0] + clear, h = size[1] + clear;
  const double ox = Legend::kLegendOffset[0], oy = Legend::kLegendOffset[1];
  const double fx0 = (corner & PL_POSITION_RIGHT) ? 1 - ox - w : ox - clear;
  const double fy0 = (corner & PL_POSITION_TOP) ? 1 - oy - h : oy - clear;
  const double dx = b.x1 - b.x0, dy = b.y1 - b.y0;
  return {b.x0 + fx0 * dx, b.x0 + (fx0 + w) * dx, b.y0 + fy0 * dy, b.y0 + (fy0 + h) * dy};
}

// Whether the segment from (ax, ay) to (bx, by) enters the box (Liang-Barsky clipping).
bool SegmentEnters(double ax, double ay, double bx, double by, const std::array<double, 4>& box) {
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const std::array<double, 4> p = {-dx, dx, -dy, dy}, q = {ax - box[0], box[1] - ax, ay - box[2], box[3] - ay};
  for (std::size_t i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

bool DataEnters(const Panel& p, const std::vector<Pieces>& pieces, const std::array<double, 4>& box) {
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const bool points = p.series[k].style == Series::Style::kPoints;
    for (std::size_t piece = 0; piece < pieces[k].xs.size(); ++piece) {
      const auto& x = pieces[k].xs[piece];
      const auto& y = pieces[k].ys[piece];
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] >= box[0] && x[i] <= box[1] && y[i] >= box[2] && y[i] <= box[3]) return true;
        if (!points && i > 0 && SegmentEnters(x[i - 1], y[i - 1], x[i], y[i], box)) return true;
      }
    }
  }
  return false;
}

// A panel ready to draw: its range, its data in plot coordinates, how its lines look, its legend and
// where that goes.
struct PlannedPanel {
  const Panel* panel = nullptr;
  Bounds b;
  std::vector<Pieces> pieces;
  std::vector<LineLook> looks;
  Legend legend;
  std::array<double, 2> band{};
  PLINT corner = kCorners[0];
  bool outside = false;         // no corner is free: beside the box, right of it
  double outside_width = 0;     // what it takes there [fraction of the image width]
  PanelLayout layout;
};

PlannedPanel Prepare(const Panel& p, const PageText& text, int index, int count) {
  PlannedPanel q;
  q.panel = &p;
  q.b = BoundsOf(p);
  for (const Series& s : p.series) q.pieces.push_back(SplitAtGaps(p, s));
  q.looks = LineLooks(p, q.pieces, q.b);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    if (!p.series[k].label.empty()) q.legend.Add(p.series[k], q.looks[k], static_cast<PLINT>(k + 1));  // unlabelled: drawn, not listed
  }
  q.band = PanelBand(text, index, count);
  return q;
}

// The first corner of the box, with the box's right edge at `right`, that no data enter; else
// outside, beside the box on the right.
void PlaceLegend(PlannedPanel& q, double right) {
  if (q.legend.texts.empty()) return;
  SetViewport(*q.panel, q.b, q.band, right);
  const std::array<double, 2> size = q.legend.Draw(kCorners[0], false, true);
  const auto free = std::find_if(kCorners.begin(), kCorners.end(),
                                 [&](PLINT c) { return !DataEnters(*q.panel, q.pieces, LegendBox(q.b, c, size)); });
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  plgvpd(&x0, &x1, &y0, &y1);
  q.outside = free == kCorners.end();
  if (!q.outside) {
    q.corner = *free;
    q.layout.legend = LegendBox(q.b, q.corner, size);
    return;
  }
  const double dx = q.b.x1 - q.b.x0, dy = q.b.y1 - q.b.y0, ox = Legend::kLegendOffset[0];
  q.outside_width = (size[0] + 2 * ox) * (x1 - x0);
  q.layout.legend = std::array<double, 4>{q.b.x1 + ox * dx, q.b.x1 + (ox + size[0]) * dx, q.b.y0 + (0.5 - 0.5 * size[1]) * dy,
                                          q.b.y0 + (0.5 + 0.5 * size[1]) * dy};
}

void Draw(PlannedPanel& q, const PageText& text, double right) {
  const Panel& p = *q.panel;
  SetViewport(p, q.b, q.band, right);
  DrawAxes(p, q.b, text, q.layout);
  for (std::size_t k = 0; k < p.series.size(); ++k) DrawSeries(p.series[k], q.pieces[k], q.looks[k], static_cast<PLINT>(k + 1));
  if (!q.legend.texts.empty()) q.legend.Draw(q.corner, q.outside, false);
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  plgvpd(&x0, &x1, &y0, &y1);
  q.layout.viewport_x = {x0, x1};
  q.layout.box = {q.b.x0, q.b.x1, q.b.y0, q.b.y1};
  for (const LineLook& look : q.looks) q.layout.line_styles.push_back(look.style), q.layout.line_widths.push_back(look.width);
}

// The panels of one image: where any legend has no free corner, every box of the image narrows by the
// widest such legend (stacked time axes stay aligned), and the legends look for corners again in the
// narrower boxes.
std::vector<PanelLayout> DrawPanels(const std::vector<Panel>& panels, const PageText& text) {
  std::vector<PlannedPanel> planned;
  planned.reserve(panels.size());  // Legend keeps pointers into the panels' labels, not into this vector
  for (std::size_t i = 0; i < panels.size(); ++i) planned.push_back(Prepare(panels[i], text, static_cast<int>(i), static_cast<int>(panels.size())));
  double right = kBoxRight, beside = 0;
  for (PlannedPanel& q : planned) PlaceLegend(q, right), beside = std::max(beside, q.outside ? q.outside_width : 0.0);
  if (beside > 0) {
    right = std::max(0.5, kBoxRight - beside);
    for (PlannedPanel& q : planned) PlaceLegend(q, right);
  }
  std::vector<PanelLayout> layouts;
  for (PlannedPanel& q : planned) {
    Draw(q, text, right);
    layouts.push_back(q.layout);
  }
  return layouts;
}

}  // namespace

std::array<int, 3> PlotColor(int index) {
  // Matplotlib's "tab10", which stays distinguishable in print and for most colour vision.
  static const std::array<std::array<int, 3>, 6> colors = {
      {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14}, {148, 103, 189}, {140, 86, 75}}};
  return colors[static_cast<std::size_t>(index) % colors.size()];
}

std::vector<PanelLayout> WritePlot(const std::string& path, const std::vector<Panel>& panels, int width, int height) {
  const std::filesystem::path target(path);
  std::string hidden = ".";
  hidden += target.filename().string();
  hidden += ".tmp" + base::UniqueSuffix() + ".png";  // unique: two runs into one folder once shared a fixed name
  const std::filesystem::path temp = target.parent_path() / hidden;
  std::vector<PanelLayout> layouts;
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
    const PageText text = MeasurePageText();
    layouts = DrawPanels(panels, text);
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
  return layouts;
}

}  // namespace vesselsim::render
