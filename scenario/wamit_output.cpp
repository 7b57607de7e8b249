#include "vesselsim/scenario/wamit_output.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include "vesselsim/base/units.hpp"

namespace vesselsim::scenario {
namespace {

using hydro::Complex;
using hydro::ComplexVec6;
using hydro::Mat6;

// T = diag(1, -1, -1, 1, -1, -1): WAMIT's axes (x fwd, y port, z up) to ours (x fwd, y stbd, z down).
constexpr std::array<double, 6> kAxisSign = {1, -1, -1, 1, -1, -1};

struct Token {
  std::string text;
  int column = 0;  // 1-based
};
struct Line {
  int number = 0;  // 1-based
  std::vector<Token> tokens;
};

[[noreturn]] void Fail(const std::string& file, int line, int column, const std::string& key, std::string expected,
                       std::string found) {
  throw InputError({Diagnostic{{file, line, column, key}, std::move(expected), std::move(found), {}}});
}

// The non-blank lines of `path`, split at whitespace.
std::vector<Line> ReadLines(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) Fail(path, 0, 0, "", "an existing file", "no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec)) Fail(path, 0, 0, "", "a readable text file", "cannot open it");
  std::vector<Line> lines;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    Line l{number, {}};
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i > start) l.tokens.push_back({text.substr(start, i - start), static_cast<int>(start) + 1});
    }
    if (!l.tokens.empty()) lines.push_back(std::move(l));
  }
  if (in.bad()) Fail(path, 0, 0, "", "a readable text file", "a read error");
  if (lines.empty()) Fail(path, 0, 0, "", "WAMIT records, one a line", "an empty file");
  return lines;
}

void RequireColumns(const std::string& file, const Line& l, std::size_t low, std::size_t high, const std::string& layout) {
  if (l.tokens.size() >= low && l.tokens.size() <= high) return;
  std::string expected = std::to_string(low);
  if (high > low) expected.append("-").append(std::to_string(high));
  expected.append(" columns (").append(layout).append(")");
  Fail(file, l.number, 1, "", expected, std::to_string(l.tokens.size()));
}

// A finite number (Fortran's D exponent accepted).
double Number(const std::string& file, const Line& l, std::size_t i, const std::string& key) {
  std::string s = l.tokens[i].text;
  for (auto& ch : s)
    if (ch == 'D' || ch == 'd') ch = 'E';
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    Fail(file, l.number, l.tokens[i].column, key, "a finite number", "\"" + l.tokens[i].text + "\"");
  return v;
}

// Mode number I of body N -> 0..5; -1 for another body's mode.
int Mode(const std::string& file, const Line& l, std::size_t i, const std::string& key, int body) {
  const double v = Number(file, l, i, key);
  if (v != std::floor(v) || v < 1 || v > 6e6)
    Fail(file, l.number, l.tokens[i].column, key, "a mode number 1, 2, ... (6 per body)", l.tokens[i].text);
  const int mode = static_cast<int>(v) - 1;
  return mode / 6 == body - 1 ? mode % 6 : -1;
}

int Rotational(int mode) { return mode >= 3 ? 1 : 0; }

// PER values must come in blocks, each value once, the blocks strictly monotonic.
class PeriodBlocks {
 public:
  explicit PeriodBlocks(std::string file) : file_(std::move(file)) {}
  void Add(double per, const Line& l) {
    if (!values_.empty() && values_.back() == per) return;
    if (std::find(values_.begin(), values_.end(), per) != values_.end())
      Fail(file_, l.number, l.tokens[0].column, "PER", "each PER's records in one block, each PER once",
           "PER " + l.tokens[0].text + " again");
    if (values_.size() >= 1) {
      const int direction = per > values_.back() ? 1 : -1;
      if (direction_ != 0 && direction != direction_)
        Fail(file_, l.number, l.tokens[0].column, "PER", "PER strictly monotonic (ascending or descending)",
             FormatNumber(values_.back(), 8) + " then " + l.tokens[0].text);
      direction_ = direction;
    }
    values_.push_back(per);
  }

 private:
  std::string file_;
  std::vector<double> values_;
  int direction_ = 0;
};

double OmegaOf(double per, const WamitOptions& o) {
  switch (o.period_column) {
    case WamitPeriodColumn::kPeriod: return 2 * base::kPi / per;
    case WamitPeriodColumn::kAngularFrequency: return per;
    case WamitPeriodColumn::kInfiniteDepthWavenumber: return std::sqrt(per * o.g / o.ulen);
    case WamitPeriodColumn::kFiniteDepthWavenumber: {
      const double nu = per / o.ulen;
      return std::sqrt(o.g * nu * (std::isinf(o.depth) ? 1.0 : std::tanh(nu * o.depth)));
    }
  }
  return per;
}

struct RadiationBlock {
  double per = 0;
  int first_line = 0;
  Mat6 a = Mat6::Zero(), b = Mat6::Zero();  // WAMIT's axes, dimensional
  std::array<bool, 36> seen{};
};

// .1: PER I J Abar [Bbar] -> A(0), A(inf), and A(w), B(w) at the regular frequencies in ascending order.
void ReadRadiationFile(const std::string& file, const WamitOptions& o, const std::string& body_modes,
                       hydro::HydrodynamicCoefficients& c) {
  const auto lines = ReadLines(file);
  PeriodBlocks blocks(file);
  std::map<double, RadiationBlock> by_per;  // PER -> its block (-1 and 0 included)
  bool any = false;
  for (const auto& l : lines) {
    RequireColumns(file, l, 4, 5, "PER I J Abar Bbar");
    const double per = Number(file, l, 0, "PER");
    const bool special = per == -1 || per == 0;
    if (per < 0 && !special)
      Fail(file, l.number, l.tokens[0].column, "PER", "a positive PER, or -1 (zero frequency) or 0 (infinite frequency)",
           l.tokens[0].text);
    if (!special) {
      RequireColumns(file, l, 5, 5, "PER I J Abar Bbar");
      blocks.Add(per, l);
    }
    const int i = Mode(file, l, 1, "I", o.body), j = Mode(file, l, 2, "J", o.body);
    const double abar = Number(file, l, 3, "Abar");
    const double bbar = l.tokens.size() > 4 ? Number(file, l, 4, "Bbar") : 0.0;
    if (i < 0 || j < 0) continue;
    any = true;
    auto& block = by_per[per];
    if (block.first_line == 0) {
      block.per = per;
      block.first_line = l.number;
    }
    if (block.seen[static_cast<std::size_t>(6 * i + j)])
      Fail(file, l.number, l.tokens[1].column, "I, J", "one record per (PER, I, J)",
           "a second (" + l.tokens[0].text + ", " + l.tokens[1].text + ", " + l.tokens[2].text + ")");
    block.seen[static_cast<std::size_t>(6 * i + j)] = true;
    const double k = 3 + Rotational(i) + Rotational(j);
    const double scale = o.rho * std::pow(o.ulen, k);
    block.a(i, j) = abar * scale;
    block.b(i, j) = special ? 0.0 : bbar * scale * OmegaOf(per, o);
  }
  if (!any) Fail(file, 0, 0, "I", body_modes, "none");
  std::vector<std::pair<double, const RadiationBlock*>> regular;
  for (const auto& [per, block] : by_per) {
    if (per == -1) {
      c.added_mass_zero = block.a;
      c.has_zero = true;
    } else if (per == 0) {
      c.added_mass_infinite = block.a;
      c.has_infinite = true;
    } else {
      const double w = OmegaOf(per, o);
      if (!(w > 0) || !std::isfinite(w))
        Fail(file, block.first_line, 1, "PER", "a PER giving a positive finite frequency", FormatNumber(per));
      regular.emplace_back(w, &block);
    }
  }
  std::sort(regular.begin(), regular.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t n = 1; n < regular.size(); ++n)
    if (!(regular[n].first > regular[n - 1].first))
      Fail(file, regular[n].second->first_line, 1, "PER", "distinct frequencies",
           "omega = " + FormatNumber(regular[n].first, 10) + " twice");
  for (const auto& [w, block] : regular) {
    c.omega.push_back(w);
    c.added_mass.push_back(block->a);
    c.radiation_damping.push_back(block->b);
  }
  c.irregular.assign(c.omega.size(), false);
}

// The .3 file's records, matched to the frequencies of the .1 file.
struct ExcitationRecords {
  // omega index -> BETA [deg] -> X (WAMIT's axes and phase, dimensional), and which modes were seen.
  std::vector<std::map<double, std::pair<ComplexVec6, std::array<bool, 6>>>> by_omega;
  std::vector<double> betas;                  // [deg] in the order first seen
  int inconsistent = 0, inconsistent_line = 0;  // lines whose Mod, Pha disagree with Re, Im; the first
};

ExcitationRecords ReadExcitationRecords(const std::string& file, const WamitFiles& files, const WamitOptions& o,
                                        const std::string& body_modes, const hydro::HydrodynamicCoefficients& c) {
  const auto lines = ReadLines(file);
  PeriodBlocks blocks(file);
  ExcitationRecords r;
  r.by_omega.resize(c.omega.size());
  bool any = false;
  for (const auto& l : lines) {
    RequireColumns(file, l, 7, 7, "PER BETA I Mod Pha Re Im");
    const double per = Number(file, l, 0, "PER");
    if (!(per > 0))
      Fail(file, l.number, l.tokens[0].column, "PER", "a positive PER (the .3 file has no zero or infinite period)",
           l.tokens[0].text);
    blocks.Add(per, l);
    const double beta = Number(file, l, 1, "BETA");
    const int i = Mode(file, l, 2, "I", o.body);
    const double mod = Number(file, l, 3, "Mod");
    const double pha = Number(file, l, 4, "Pha");
    const double re = Number(file, l, 5, "Re"), im = Number(file, l, 6, "Im");
    if (i < 0) continue;
    any = true;
    const double w = OmegaOf(per, o);
    std::size_t n = 0;
    while (n < c.omega.size() && std::abs(c.omega[n] - w) > 1e-6 * w) ++n;
    if (n == c.omega.size())
      Fail(file, l.number, l.tokens[0].column, "PER", "a PER of " + files.added_mass_damping,
           l.tokens[0].text + " (omega = " + FormatNumber(w) + " rad/s)");
    // Mod and Pha repeat Re and Im; a mismatch means shuffled columns.
    const double expected_mod = std::hypot(re, im);
    const double pha_rad = pha * base::kPi / 180;
    if (std::abs(mod - expected_mod) > 1e-3 * std::max(mod, expected_mod) + 1e-9 ||
        (expected_mod > 0 && std::abs(std::remainder(std::atan2(im, re) - pha_rad, 2 * base::kPi)) > 1e-2)) {
      if (r.inconsistent++ == 0) r.inconsistent_line = l.number;
    }
    auto& entry = r.by_omega[n][beta];
    if (entry.second[static_cast<std::size_t>(i)])
      Fail(file, l.number, l.tokens[2].column, "I", "one record per (PER, BETA, I)",
           "a second (" + l.tokens[0].text + ", " + l.tokens[1].text + ", " + l.tokens[2].text + ")");
    entry.second[static_cast<std::size_t>(i)] = true;
    const double scale = o.rho * o.g * std::pow(o.ulen, 2 + Rotational(i));
    entry.first[i] = Complex(re, im) * scale;
    if (std::find(r.betas.begin(), r.betas.end(), beta) == r.betas.end()) r.betas.push_back(beta);
  }
  if (!any) Fail(file, 0, 0, "I", body_modes, "none");
  return r;
}

// .3: PER BETA I Mod Pha Re Im -> X(w, b) in our axes and phase, b ascending.
void ReadExcitationFile(const WamitFiles& files, const WamitOptions& o, const std::string& body_modes,
                        BemFileContents& out) {
  const std::string& file = files.excitation;
  auto& c = out.coefficients;
  ExcitationRecords r = ReadExcitationRecords(file, files, o, body_modes, c);
  if (r.inconsistent > 0)
    out.warnings.push_back({{file, r.inconsistent_line, 1, "Mod, Pha"},
                            "Mod and Pha equal to the modulus and phase of Re + i Im",
                            "a mismatch on " + std::to_string(r.inconsistent) + " lines (Re and Im were used)",
                            {}});
  // b = -BETA: ascending b is descending BETA.
  std::sort(r.betas.begin(), r.betas.end(), std::greater<>());
  for (double beta : r.betas) {
    const double b = -beta * base::kPi / 180;
    c.wave_direction.push_back(b == 0 ? 0.0 : b);
  }
  for (std::size_t n = 0; n < c.omega.size(); ++n) {
    std::vector<ComplexVec6> row;
    for (double beta : r.betas) {
      const auto it = r.by_omega[n].find(beta);
      if (it == r.by_omega[n].end())
        Fail(file, 0, 0, "PER", "records at every period of " + files.added_mass_damping + " and every BETA",
             "none at omega = " + FormatNumber(c.omega[n]) + " rad/s, BETA = " + FormatNumber(beta) + " deg");
      ComplexVec6 x;
      for (int j = 0; j < 6; ++j) x[j] = kAxisSign[j] * std::conj(it->second.first[j]);  // X = T conj(X_W)
      row.push_back(x);
    }
    c.excitation.push_back(std::move(row));
  }
}

// .hst: I J Cbar -> C in WAMIT's axes.
void ReadHydrostaticsFile(const std::string& file, const WamitOptions& o, const std::string& body_modes,
                          BemFileContents& out) {
  const auto lines = ReadLines(file);
  Mat6 cw = Mat6::Zero();
  std::array<bool, 36> seen{};
  bool any = false;
  for (const auto& l : lines) {
    RequireColumns(file, l, 3, 3, "I J C");
    const int i = Mode(file, l, 0, "I", o.body), j = Mode(file, l, 1, "J", o.body);
    const double cbar = Number(file, l, 2, "C");
    if (i < 0 || j < 0) continue;
    any = true;
    if (seen[static_cast<std::size_t>(6 * i + j)])
      Fail(file, l.number, l.tokens[0].column, "I, J", "one record per (I, J)",
           "a second (" + l.tokens[0].text + ", " + l.tokens[1].text + ")");
    seen[static_cast<std::size_t>(6 * i + j)] = true;
    cw(i, j) = cbar * o.rho * o.g * std::pow(o.ulen, 2 + Rotational(i) + Rotational(j));
  }
  if (!any) Fail(file, 0, 0, "I", body_modes, "none");
  out.hydrostatic_stiffness = cw;
  out.has_hydrostatic_stiffness = true;
}

// WAMIT's axes to ours, once: M <- T M T.
void ToOurAxes(BemFileContents& out) {
  auto& c = out.coefficients;
  auto to_ours = [](Mat6& m) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) m(i, j) *= kAxisSign[i] * kAxisSign[j];
  };
  to_ours(c.added_mass_zero);
  to_ours(c.added_mass_infinite);
  for (auto& m : c.added_mass) to_ours(m);
  for (auto& m : c.radiation_damping) to_ours(m);
  to_ours(out.hydrostatic_stiffness);
}

}  // namespace

BemFileContents ReadWamitOutput(const WamitFiles& files, const WamitOptions& o) {
  if (!(o.ulen > 0) || !(o.rho > 0) || !(o.g > 0) || !(o.depth > 0) || !std::isfinite(o.ulen) || !std::isfinite(o.rho) ||
      !std::isfinite(o.g) || o.body < 1)
    Fail(files.added_mass_damping, 0, 0, "options", "positive ULEN, rho, g, depth and a body number >= 1",
         "ULEN " + FormatNumber(o.ulen) + ", rho " + FormatNumber(o.rho) + ", g " + FormatNumber(o.g) + ", depth " +
             FormatNumber(o.depth) + ", body " + std::to_string(o.body));
  BemFileContents out;
  auto& c = out.coefficients;
  c.rho = o.rho;
  c.g = o.g;
  c.depth = o.depth;
  c.source = files.added_mass_damping;
  out.body = "N=" + std::to_string(o.body);
  const std::string body_modes =
      "modes of body " + std::to_string(o.body) + " (" + std::to_string(6 * o.body - 5) + "-" + std::to_string(6 * o.body) + ")";

  ReadRadiationFile(files.added_mass_damping, o, body_modes, c);
  if (!files.excitation.empty()) ReadExcitationFile(files, o, body_modes, out);
  if (!files.hydrostatics.empty()) ReadHydrostaticsFile(files.hydrostatics, o, body_modes, out);
  ToOurAxes(out);

  auto warnings = CoefficientWarnings(c, files.added_mass_damping, "Abar", "Bbar");
  out.warnings.insert(out.warnings.end(), warnings.begin(), warnings.end());
  return out;
}

}  // namespace vesselsim::scenario
