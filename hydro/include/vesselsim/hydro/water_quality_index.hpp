#pragma once
// Malaysia's Department of Environment Water Quality Index and the National Water Quality Standards
// (INWQS) classes (REFERENCES.md, water quality; DOE Malaysia, Environmental Quality Report; the seed
// paper's Table 3 is assets/standards/inwqs_paper_table3.csv).
//   WQI = 0.22 SIDO + 0.19 SIBOD + 0.16 SICOD + 0.15 SIAN + 0.16 SISS + 0.12 SIpH,
// DO in percent saturation, BOD, COD, AN (ammoniacal nitrogen) and SS in mg/L; each sub-index
// formula is beside its code. Status: clean 81-100, slightly polluted 60-80, polluted 0-59; class
// I > 92.7, II 76.5-92.7, III 51.9-76.5, IV 31.0-51.9, V < 31.0.
#include <string>

namespace vesselsim::hydro {

double SubIndexDO(double do_pct_sat);
double SubIndexBOD(double bod_mg_l);
double SubIndexCOD(double cod_mg_l);
double SubIndexAN(double an_mg_l);
double SubIndexSS(double ss_mg_l);
double SubIndexPH(double ph);

struct WqiInput {
  double do_pct_sat = 0, bod = 0, cod = 0, an = 0, ss = 0, ph = 7;  // %, mg/L x4, pH
};

struct WqiResult {
  double wqi = 0;
  double si_do = 0, si_bod = 0, si_cod = 0, si_an = 0, si_ss = 0, si_ph = 0;
  std::string wqi_class;  // I .. V
  std::string status;     // clean, slightly polluted, polluted
};

WqiResult WaterQualityIndex(const WqiInput& in);
std::string WqiClass(double wqi);
std::string WqiStatus(double wqi);

// INWQS class of each parameter (I, IIA/IIB reported as II, III, IV, V) from the class limits:
// NH3-N 0.1, 0.3, 0.9, 2.7; BOD 1, 3, 6, 12; COD 10, 25, 50, 100; TSS 25, 50, 150, 300 mg/L (upper
// limits of I, II, III, IV); DO (mg/L) > 7 I, 5-7 II, 3-5 III, 1-3 IV, < 1 V; pH 6.5-8.5 I, 6-9 II,
// 5-9 III/IV, else V. A value on a limit belongs to the better class.
struct InwqsClasses {
  std::string an, bod, cod, tss, do_mg_l, ph, overall;  // overall: the worst of them
};
InwqsClasses InwqsClassify(double an, double bod, double cod, double tss, double do_mg_l, double ph);

// Dissolved-oxygen saturation in fresh water at 1 atm [mg/L] at temperature [deg C] (Benson & Krause
// 1984 as in APHA Standard Methods 4500-O):
//   ln Cs = -139.34411 + 1.575701e5 / T - 6.642308e7 / T^2 + 1.243800e10 / T^3 - 8.621949e11 / T^4, T in K.
double OxygenSaturation(double temperature_c);

}  // namespace vesselsim::hydro
