#include "vesselsim/pictures/bem_plots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "vesselsim/base/dof.hpp"
#include "vesselsim/render/plot.hpp"

namespace vesselsim::pictures {
namespace {

namespace fs = std::filesystem;
using hydro::Mat6;
using render::Panel;
using render::PlotColor;
using render::Series;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMainCoupling = 0.02;  // see the header: |P_ij| >= 2 % of sqrt(|P_ii| |P_jj|)

// "A33 heave", "B15 surge-pitch": Capytaine's and WAMIT's 1-based indices, then the names.
std::string PairName(const char* symbol, int i, int j) {
  std::string s = symbol + std::to_string(i + 1) + std::to_string(j + 1) + " " + base::kDofNames[static_cast<std::size_t>(i)];
  if (i != j) s += std::string("-") + base::kDofNames[static_cast<std::size_t>(j)];
  return s;
}

std::string Fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

// The units of a 6x6 block entry: translation-translation, translation-rotation, rotation-rotation.
int UnitGroup(int i, int j) { return (i >= 3) + (j >= 3); }

// Couplings i < j whose largest |value| over the samples reaches kMainCoupling of the diagonal bound.
std::vector<std::array<int, 2>> MainCouplings(const std::vector<Mat6>& samples) {
  Mat6 peak = Mat6::Zero();
  for (const Mat6& m : samples) peak = peak.cwiseMax(m.cwiseAbs());
  std::vector<std::array<int, 2>> out;
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      const double bound = std::sqrt(peak(i, i) * peak(j, j));
      if (bound > 0 && peak(i, j) >= kMainCoupling * bound) out.push_back({i, j});
    }
  }
  return out;
}

// Every quantity here is read against zero: the y axis starts there (or below, for a negative
// coupling). The legend finds its own room (render/plot.hpp).
void StartAtZero(Panel& p) {
  double lo = 1e300, hi = -1e300;
  for (const Series& s : p.series) {
    for (double y : s.y) {
      if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
    }
  }
  if (!(hi > lo) || p.log_y) return;
  p.y_range = std::array<double, 2>{std::min(lo, 0.0), std::max(hi, 0.0)};
}

// Values below 1e-9 of the panel's largest are rounding (a coupling that symmetry makes zero): drawn as
// zero, not autoscaled into noise.
void ClearRounding(Panel& p) {
  double top = 0;
  for (const Series& s : p.series) {
    for (double y : s.y) {
      if (std::isfinite(y)) top = std::max(top, std::abs(y));
    }
  }
  for (Series& s : p.series) {
    for (double& y : s.y) {
      if (std::abs(y) < 1e-9 * top) y = 0;
    }
  }
}

std::string Write(const std::string& dir, const std::string& name, std::vector<Panel> panels) {
  const int n = static_cast<int>(panels.size());
  const int height = n == 1 ? 600 : n == 2 ? 900 : 420 * n;
  for (Panel& p : panels) {
    ClearRounding(p);
    StartAtZero(p);
  }
  const std::string path = (fs::path(dir) / name).string();
  render::WritePlot(path, panels, 1200, height);
  return path;
}

// Irregular-frequency marks on a frequency panel: points on its first series at the flagged omegas.
void MarkIrregular(Panel& p, const std::vector<bool>& irregular) {
  if (p.series.empty()) return;
  const Series& first = p.series.front();
  Series marks("", {}, {}, Series::Style::kPoints, {0, 0, 0});  // named in the panel's title
  for (std::size_t i = 0; i < irregular.size() && i < first.x.size(); ++i) {
    if (irregular[i]) marks.x.push_back(first.x[i]), marks.y.push_back(first.y[i]);
  }
  if (!marks.x.empty()) {
    p.series.push_back(marks);
    p.title += "; dots: irregular frequency";
  }
}

// A(w) or B(w) on the diagonal: translations and rotations, A_inf dashed in the same colour where given.
std::vector<Panel> DiagonalPanels(const hydro::HydrodynamicCoefficients& c, const std::vector<Mat6>& table,
                                  const char* symbol, const std::string& what, const std::array<const char*, 3>& units,
                                  const Mat6* infinite) {
  std::vector<Panel> panels;
  for (int block = 0; block < 2; ++block) {
    Panel p(what + (block == 0 ? ", translations" : ", rotations") + (infinite ? "; dashed: " + std::string(symbol) + "_inf" : ""),
            "omega [rad/s]", std::string(symbol) + " [" + units[static_cast<std::size_t>(2 * block)] + "]");
    for (int k = 0; k < 3; ++k) {
      const int i = 3 * block + k;
      Series s(PairName(symbol, i, i), c.omega, {}, Series::Style::kLine, PlotColor(k));
      for (const Mat6& m : table) s.y.push_back(m(i, i));
      p.series.push_back(s);
      if (infinite) {
        p.series.push_back(Series("", {c.omega.front(), c.omega.back()}, {(*infinite)(i, i), (*infinite)(i, i)},
                                  Series::Style::kDashed, PlotColor(k)));
      }
    }
    MarkIrregular(p, c.irregular);
    panels.push_back(p);
  }
  return panels;
}

// The main couplings of A(w) or B(w) (symmetrised), one panel per unit group that has any.
std::vector<Panel> CouplingPanels(const hydro::HydrodynamicCoefficients& c, const std::vector<Mat6>& table,
                                  const char* symbol, const std::string& what, const std::array<const char*, 3>& units) {
  const auto couplings = MainCouplings(table);
  std::vector<Panel> panels;
  for (int group = 0; group < 3; ++group) {
    Panel p(what + ", main couplings", "omega [rad/s]", std::string(symbol) + " [" + units[static_cast<std::size_t>(group)] + "]");
    int color = 0;
    for (const auto& [i, j] : couplings) {
      if (UnitGroup(i, j) != group) continue;
      Series s(PairName(symbol, i, j), c.omega, {}, Series::Style::kLine, PlotColor(color++));
      for (const Mat6& m : table) s.y.push_back(0.5 * (m(i, j) + m(j, i)));
      p.series.push_back(s);
    }
    if (!p.series.empty()) panels.push_back(p);
  }
  return panels;
}

std::string Degrees(double b) { return Fixed(std::remainder(b, 2 * kPi) * 180 / kPi, 0); }

// A(w), B(w) on the diagonal, and their main couplings.
void WriteRadiationPlots(const hydro::HydrodynamicCoefficients& c, const std::string& dir, std::vector<std::string>& files) {
  const std::string n = std::to_string(c.panels) + " panels";
  const std::array<const char*, 3> mass_units = {"kg", "kg m", "kg m^2"}, damping_units = {"kg/s", "kg m/s", "kg m^2/s"};
  files.push_back(Write(dir, "added_mass.png",
                        DiagonalPanels(c, c.added_mass, "A", "added mass A(omega), " + n, mass_units,
                                       c.has_infinite ? &c.added_mass_infinite : nullptr)));
  files.push_back(Write(dir, "radiation_damping.png",
                        DiagonalPanels(c, c.radiation_damping, "B", "radiation damping B(omega), " + n, damping_units, nullptr)));
  std::vector<Panel> couplings = CouplingPanels(c, c.added_mass, "A", "added mass", mass_units);
  for (Panel& p : CouplingPanels(c, c.radiation_damping, "B", "radiation damping", damping_units)) couplings.push_back(p);
  if (!couplings.empty()) files.push_back(Write(dir, "couplings.png", couplings));
}

// Excitation, one file per wave direction: forces and moments, one curve per DOF.
void WriteExcitationPlots(const hydro::HydrodynamicCoefficients& c, const std::string& dir, std::vector<std::string>& files) {
  for (std::size_t d = 0; d < c.wave_direction.size() && !c.excitation.empty(); ++d) {
    const std::string deg = Degrees(c.wave_direction[d]);
    std::vector<Panel> panels;
    for (int group = 0; group < 2; ++group) {
      Panel p(std::string("excitation ") + (group == 0 ? "forces" : "moments") + " per metre of wave amplitude, waves toward " + deg + " deg from the bow",
              "omega [rad/s]", group == 0 ? "|X| [N/m]" : "|X| [N m/m]");
      for (int k = 0; k < 3; ++k) {
        const int j = 3 * group + k;
        Series s(base::kDofNames[static_cast<std::size_t>(j)], c.omega, {}, Series::Style::kLine, PlotColor(k));
        for (std::size_t i = 0; i < c.omega.size(); ++i) s.y.push_back(std::abs(c.excitation[i][d](j)));
        p.series.push_back(s);
      }
      MarkIrregular(p, c.irregular);
      panels.push_back(p);
    }
    files.push_back(Write(dir, "excitation_" + deg + "deg.png", panels));
  }
}

// How many kernel samples to draw: up to 1.5 times the last time any fitted kernel exceeds 1 % of its
// own peak. The kernel is sampled until its slowest diagonal decays to 1e-3 (impulse_response.hpp),
// which leaves most of a plot of the full length flat.
int ShownKernelSamples(const hydro::RadiationKernel& kernel, const std::vector<hydro::RadiationPairFit>& fits) {
  int shown = 2;
  for (const hydro::RadiationPairFit& f : fits) {
    for (int k = kernel.samples() - 1; k >= 0; --k) {
      const Mat6& m = kernel.K[static_cast<std::size_t>(k)];
      if (std::abs(0.5 * (m(f.i, f.j) + m(f.j, f.i))) > 0.01 * f.peak) {
        shown = std::max(shown, k + 1);
        break;
      }
    }
  }
  return std::min(kernel.samples(), static_cast<int>(1.5 * shown) + 1);
}

// Each kernel solid with its state-space fit dashed in the same colour; the fit's order and R^2 in the
// kernel's legend entry. Diagonals in one file, couplings in another.
void WriteKernelPlots(const hydro::RadiationKernel& kernel, const std::vector<hydro::RadiationPairFit>& fits,
                      const std::string& dir, std::vector<std::string>& files) {
  static const std::array<const char*, 5> names = {"translations", "rotations", "couplings of translations",
                                                   "translation-rotation couplings", "couplings of rotations"};
  static const std::array<const char*, 5> units = {"K [kg/s^2]", "K [kg m^2/s^2]", "K [kg/s^2]", "K [kg m/s^2]",
                                                   "K [kg m^2/s^2]"};
  std::array<Panel, 5> groups;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    groups[g] = Panel(std::string("radiation kernels K(t), ") + names[g] + "; dashed: state-space fits", "t [s]", units[g]);
  }
  std::array<int, 5> colors{};
  const int shown = ShownKernelSamples(kernel, fits);
  std::vector<double> t;
  for (int k = 0; k < shown; ++k) t.push_back(kernel.time(k));
  for (const hydro::RadiationPairFit& f : fits) {
    const int u = UnitGroup(f.i, f.j);
    const std::size_t g = static_cast<std::size_t>(f.i == f.j ? (u == 0 ? 0 : 1) : 2 + u);
    const std::array<int, 3> color = PlotColor(colors[g]++);
    std::ostringstream label;
    label << PairName("K", f.i, f.j) << ": order " << f.fit.model.order() << ", R^2 " << Fixed(f.fit.r2, 5)
          << (f.passivity.checked && !f.passivity.passive ? ", not passive" : "");
    Series k(label.str(), t, {}, Series::Style::kLine, color);
    for (int s = 0; s < shown; ++s) {
      const Mat6& m = kernel.K[static_cast<std::size_t>(s)];
      k.y.push_back(0.5 * (m(f.i, f.j) + m(f.j, f.i)));
    }
    groups[g].series.push_back(k);
    groups[g].series.push_back(Series("", t, f.fit.model.SampledImpulseResponse(kernel.dt, shown),
                                      Series::Style::kDashed, color));
  }
  std::vector<Panel> diagonal, coupled;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (!groups[g].series.empty()) (g < 2 ? diagonal : coupled).push_back(groups[g]);
  }
  if (!diagonal.empty()) files.push_back(Write(dir, "impulse_response.png", diagonal));
  if (!coupled.empty()) files.push_back(Write(dir, "impulse_response_couplings.png", coupled));
}

// The frequency-domain RAO: one curve per wave direction; the colours are named once, in the heave panel.
void WriteRaoPlot(const hydro::HydrodynamicCoefficients& c, const hydro::FrequencyDomainRao& rao, const std::string& dir,
                  std::vector<std::string>& files) {
  const double deg = 180 / kPi;
  std::vector<Panel> panels;
  const std::array<std::pair<int, const char*>, 3> dofs = {{{2, "|heave| [m/m]"}, {3, "|roll| [deg/m]"}, {4, "|pitch| [deg/m]"}}};
  for (const auto& [j, label] : dofs) {
    Panel p(std::string(base::kDofNames[static_cast<std::size_t>(j)]) + " RAO, frequency domain" +
                (j == 2 ? "; colour: wave direction (dashed after the first)" : "; colours as above"),
            "omega [rad/s]", label);
    for (std::size_t d = 0; d < rao.wave_direction.size(); ++d) {
      // Dashed after the first, so that a direction whose curve coincides with the first (head and
      // following seas on a fore-aft symmetric hull) does not hide it.
      Series s(j == 2 ? Degrees(rao.wave_direction[d]) + " deg" : "", c.omega, {},
               d == 0 ? Series::Style::kLine : Series::Style::kDashed, PlotColor(static_cast<int>(d)));
      for (std::size_t i = 0; i < rao.omega.size(); ++i) s.y.push_back((j == 2 ? 1.0 : deg) * std::abs(rao.rao[i][d](j)));
      p.series.push_back(s);
    }
    MarkIrregular(p, rao.irregular);
    panels.push_back(p);
  }
  files.push_back(Write(dir, "rao.png", panels));
}

}  // namespace

std::vector<std::string> WriteBemPlots(const hydro::HydrodynamicCoefficients& c, const hydro::RadiationKernel& kernel,
                                       const std::vector<hydro::RadiationPairFit>& fits,
                                       const hydro::FrequencyDomainRao& rao, const std::string& dir) {
  fs::create_directories(dir);
  std::vector<std::string> files;
  if (c.omega.empty()) return files;
  WriteRadiationPlots(c, dir, files);
  WriteExcitationPlots(c, dir, files);
  if (kernel.samples() > 1 && !fits.empty()) WriteKernelPlots(kernel, fits, dir, files);
  if (!rao.rao.empty()) WriteRaoPlot(c, rao, dir, files);
  return files;
}

}  // namespace vesselsim::pictures
