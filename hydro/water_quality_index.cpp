#include "vesselsim/hydro/water_quality_index.hpp"

#include <algorithm>
#include <cmath>

namespace vesselsim::hydro {

double SubIndexDO(double x) {
  if (x <= 8) return 0;
  if (x >= 92) return 100;
  return -0.395 + 0.030 * x * x - 0.00020 * x * x * x;
}

double SubIndexBOD(double x) {
  if (x <= 5) return 100.4 - 4.23 * x;
  return 108 * std::exp(-0.055 * x) - 0.1 * x;
}

double SubIndexCOD(double x) {
  if (x <= 20) return -1.33 * x + 99.1;
  return 103 * std::exp(-0.0157 * x) - 0.04 * x;
}

double SubIndexAN(double x) {
  if (x <= 0.3) return 100.5 - 105 * x;
  if (x < 4) return 94 * std::exp(-0.573 * x) - 5 * std::abs(x - 2);
  return 0;
}

double SubIndexSS(double x) {
  if (x <= 100) return 97.5 * std::exp(-0.00676 * x) + 0.05 * x;
  if (x < 1000) return 71 * std::exp(-0.0016 * x) - 0.015 * x;
  return 0;
}

double SubIndexPH(double x) {
  if (x < 5.5) return 17.2 - 17.2 * x + 5.02 * x * x;
  if (x < 7) return -242 + 95.5 * x - 6.67 * x * x;
  if (x < 8.75) return -181 + 82.4 * x - 6.05 * x * x;
  return 536 - 77.0 * x + 2.76 * x * x;
}

std::string WqiClass(double w) {
  if (w > 92.7) return "I";
  if (w >= 76.5) return "II";
  if (w >= 51.9) return "III";
  if (w >= 31.0) return "IV";
  return "V";
}

std::string WqiStatus(double w) {
  if (w >= 81) return "clean";
  if (w >= 60) return "slightly polluted";
  return "polluted";
}

WqiResult WaterQualityIndex(const WqiInput& in) {
  WqiResult r;
  // Sub-indices are 0-100 by definition; the fitted polynomials stray slightly outside at their ends.
  const auto clamp = [](double v) { return std::clamp(v, 0.0, 100.0); };
  r.si_do = clamp(SubIndexDO(in.do_pct_sat));
  r.si_bod = clamp(SubIndexBOD(in.bod));
  r.si_cod = clamp(SubIndexCOD(in.cod));
  r.si_an = clamp(SubIndexAN(in.an));
  r.si_ss = clamp(SubIndexSS(in.ss));
  r.si_ph = clamp(SubIndexPH(in.ph));
  r.wqi = 0.22 * r.si_do + 0.19 * r.si_bod + 0.16 * r.si_cod + 0.15 * r.si_an + 0.16 * r.si_ss + 0.12 * r.si_ph;
  r.wqi_class = WqiClass(r.wqi);
  r.status = WqiStatus(r.wqi);
  return r;
}

namespace {

const char* kClasses[] = {"I", "II", "III", "IV", "V"};

// Class of a value whose upper class limits are `limits` (I, II, III, IV); above the last: V.
std::string ByUpperLimits(double v, const double (&limits)[4]) {
  for (int i = 0; i < 4; ++i) {
    if (v <= limits[i]) return kClasses[i];
  }
  return "V";
}

int Rank(const std::string& c) {
  for (int i = 0; i < 5; ++i) {
    if (c == kClasses[i]) return i;
  }
  return 4;
}

}  // namespace

InwqsClasses InwqsClassify(double an, double bod, double cod, double tss, double do_mg_l, double ph) {
  InwqsClasses c;
  c.an = ByUpperLimits(an, {0.1, 0.3, 0.9, 2.7});
  c.bod = ByUpperLimits(bod, {1, 3, 6, 12});
  c.cod = ByUpperLimits(cod, {10, 25, 50, 100});
  c.tss = ByUpperLimits(tss, {25, 50, 150, 300});
  c.do_mg_l = do_mg_l >= 7 ? "I" : do_mg_l >= 5 ? "II" : do_mg_l >= 3 ? "III" : do_mg_l >= 1 ? "IV" : "V";
  c.ph = (ph >= 6.5 && ph <= 8.5) ? "I" : (ph >= 6 && ph <= 9) ? "II" : (ph >= 5 && ph <= 9) ? "III" : "V";
  int worst = 0;
  for (const std::string* s : {&c.an, &c.bod, &c.cod, &c.tss, &c.do_mg_l, &c.ph}) worst = std::max(worst, Rank(*s));
  c.overall = kClasses[worst];
  return c;
}

double OxygenSaturation(double temperature_c) {
  const double T = temperature_c + 273.15;
  return std::exp(-139.34411 + 1.575701e5 / T - 6.642308e7 / (T * T) + 1.243800e10 / (T * T * T) -
                  8.621949e11 / (T * T * T * T));
}

}  // namespace vesselsim::hydro
