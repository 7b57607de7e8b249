// Water quality: the DOE WQI and INWQS classes against hand values, conductivity compensation against
// ISO 7888, the outfall plume, the river bed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vesselsim/hydro/water_quality.hpp"
#include "vesselsim/hydro/water_quality_index.hpp"

namespace vesselsim::hydro {
namespace {

TEST(WaterQualityIndex, SubIndicesOnBothSidesOfEveryBranch) {
  // Hand values from the DOE formulas (REFERENCES.md), computed independently.
  EXPECT_DOUBLE_EQ(SubIndexDO(5), 0);
  EXPECT_NEAR(SubIndexDO(50), 49.605, 1e-9);
  EXPECT_DOUBLE_EQ(SubIndexDO(95), 100);
  EXPECT_NEAR(SubIndexBOD(2), 91.94, 1e-9);
  EXPECT_NEAR(SubIndexBOD(10), 61.31058, 1e-5);
  EXPECT_NEAR(SubIndexCOD(10), 85.8, 1e-9);
  EXPECT_NEAR(SubIndexCOD(40), 53.366779, 1e-5);
  EXPECT_NEAR(SubIndexAN(0.2), 79.5, 1e-9);
  EXPECT_NEAR(SubIndexAN(1.0), 48.000152, 1e-5);
  EXPECT_DOUBLE_EQ(SubIndexAN(5), 0);
  EXPECT_NEAR(SubIndexSS(50), 72.036541, 1e-5);
  EXPECT_NEAR(SubIndexSS(500), 24.402356, 1e-5);
  EXPECT_DOUBLE_EQ(SubIndexSS(1500), 0);
  EXPECT_NEAR(SubIndexPH(5), 56.7, 1e-9);
  EXPECT_NEAR(SubIndexPH(6.5), 96.9425, 1e-9);
  EXPECT_NEAR(SubIndexPH(7.5), 96.6875, 1e-9);
  EXPECT_NEAR(SubIndexPH(9), 66.56, 1e-9);
}

TEST(WaterQualityIndex, ACleanRiverIsClassIAndAPollutedOneIsNot) {
  // DO 90 %, BOD 1, COD 5, AN 0.05, SS 10 mg/L, pH 7.2: WQI 95.147 by hand (sub-indices 96.805,
  // 96.17 ... as printed in the test above's formulas).
  const WqiResult clean = WaterQualityIndex({90, 1, 5, 0.05, 10, 7.2});
  EXPECT_NEAR(clean.wqi, 95.146954, 1e-5);
  EXPECT_EQ(clean.wqi_class, "I");
  EXPECT_EQ(clean.status, "clean");
  const WqiResult bad = WaterQualityIndex({30, 15, 80, 3, 400, 5.8});
  EXPECT_LT(bad.wqi, 60);
  EXPECT_EQ(bad.status, "polluted");
  // Class limits of the index itself.
  EXPECT_EQ(WqiClass(92.71), "I");
  EXPECT_EQ(WqiClass(92.7), "II");
  EXPECT_EQ(WqiClass(76.5), "II");
  EXPECT_EQ(WqiClass(76.49), "III");
  EXPECT_EQ(WqiClass(51.9), "III");
  EXPECT_EQ(WqiClass(31.0), "IV");
  EXPECT_EQ(WqiClass(30.99), "V");
  EXPECT_EQ(WqiStatus(81), "clean");
  EXPECT_EQ(WqiStatus(80.9), "slightly polluted");
  EXPECT_EQ(WqiStatus(59.9), "polluted");
}

TEST(Inwqs, ClassesAtTheirLimits) {
  // On a limit: the better class; just above: the next.
  EXPECT_EQ(InwqsClassify(0.1, 1, 10, 25, 7, 7).overall, "I");
  EXPECT_EQ(InwqsClassify(0.11, 1, 10, 25, 7, 7).an, "II");
  EXPECT_EQ(InwqsClassify(0.3, 3.01, 10, 25, 7, 7).bod, "III");
  EXPECT_EQ(InwqsClassify(0.3, 3, 100.5, 25, 7, 7).cod, "V");
  EXPECT_EQ(InwqsClassify(0.3, 3, 10, 150, 7, 7).tss, "III");
  EXPECT_EQ(InwqsClassify(0.3, 3, 10, 25, 4.99, 7).do_mg_l, "III");
  EXPECT_EQ(InwqsClassify(0.3, 3, 10, 25, 0.9, 7).do_mg_l, "V");
  EXPECT_EQ(InwqsClassify(0.1, 1, 10, 25, 7, 8.6).ph, "II");
  EXPECT_EQ(InwqsClassify(0.1, 1, 10, 25, 7, 5.5).ph, "III");
  EXPECT_EQ(InwqsClassify(0.1, 1, 10, 25, 7, 4.9).ph, "V");
  EXPECT_EQ(InwqsClassify(2.8, 1, 10, 25, 7, 7).overall, "V");
}

TEST(Inwqs, LimitsAgreeWithThePapersTable3) {
  // assets/standards/inwqs_paper_table3.csv: the upper limits of classes I, IIA, III, IV of NH3-N,
  // BOD and COD, and the lower DO limit of class I.
  std::ifstream in(std::string(VESSELSIM_SOURCE_DIR) + "/assets/standards/inwqs_paper_table3.csv");
  ASSERT_TRUE(in);
  std::string line;
  std::getline(in, line);
  int checked = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    const auto cls = [&](double v) {
      if (c[0] == "ammoniacal_nitrogen") return InwqsClassify(v, 0, 0, 0, 8, 7).an;
      if (c[0] == "bod") return InwqsClassify(0, v, 0, 0, 8, 7).bod;
      return InwqsClassify(0, 0, v, 0, 8, 7).cod;
    };
    if (c[0] == "ammoniacal_nitrogen" || c[0] == "bod" || c[0] == "cod") {
      const char* names[] = {"I", "II", "III", "IV"};
      const int columns[] = {2, 3, 5, 6};
      for (int k = 0; k < 4; ++k) {
        const double limit = std::stod(c[static_cast<std::size_t>(columns[k])]);
        EXPECT_EQ(cls(limit), names[k]) << c[0] << " at " << limit;
        EXPECT_NE(cls(limit * 1.01), names[k]) << c[0] << " above " << limit;
        ++checked;
      }
    }
    if (c[0] == "do") {
      EXPECT_EQ(InwqsClassify(0, 0, 0, 0, std::stod(c[2]), 7).do_mg_l, "I");
      ++checked;
    }
  }
  EXPECT_EQ(checked, 13);
}

TEST(Conductivity, Iso7888FactorsMatchThePublishedTable) {
  // ISO 7888:1985 Table 1, f_25 for natural waters: 0 C 1.918, 10 C 1.428, 20 C 1.116, 25 C 1.000.
  EXPECT_NEAR(Iso7888Factor(0), 1.918, 0.002);
  EXPECT_NEAR(Iso7888Factor(10), 1.428, 0.002);
  EXPECT_NEAR(Iso7888Factor(20), 1.116, 0.002);
  EXPECT_NEAR(Iso7888Factor(25), 1.000, 0.002);
  EXPECT_NEAR(EcAtTemperature(Iso7888Ec25(13500, 31), 31), 13500, 1e-6);
  // The paper's field day: 13.5 mS/cm at 31 C reads about 2.4 mS/cm lower at the lab's 21 C with
  // alpha = 2 %/C (and 2.53 mS/cm by ISO 7888): more than the "1-2 mS/cm" the paper reports, which
  // would take an effective coefficient of about 1.2-1.5 %/C.
  const double at21 = 13500 * (1 + 0.02 * (21 - 25)) / (1 + 0.02 * (31 - 25));
  EXPECT_NEAR(LinearEc25(13500, 31), LinearEc25(at21, 21), 1e-9);
  EXPECT_NEAR(13500 - EcAtTemperature(Iso7888Ec25(13500, 31), 21), 2534, 5);
}

TEST(Conductivity, NernstSlopeAt25CIs59mV) {
  EXPECT_NEAR(NernstSlope_mV(25), 59.16, 0.01);
  // Oxygen saturation (APHA 4500-O table): 8.26 mg/L at 25 C, 7.56 at 30 C.
  EXPECT_NEAR(OxygenSaturation(25), 8.26, 0.02);
  EXPECT_NEAR(OxygenSaturation(30), 7.56, 0.02);
}

TEST(WaterQualityField, APlumeThinsDownstreamAndSpreadsAcross) {
  WaterQualitySpec spec;
  spec.outfalls.push_back({"drain", {0, 0}, 0.02, {}});
  spec.outfalls[0].effluent.bod_mg_l = 40;
  spec.background.bod_mg_l = 2;
  const WaterQualityField field(spec, Eigen::Vector2d(0.3, 0));  // current 0.3 m/s to the north
  const Outfall& o = field.spec().outfalls[0];
  const double f10 = field.EffluentFraction(o, {10, 0}), f40 = field.EffluentFraction(o, {40, 0});
  // Centre-line fraction falls as 1 / sqrt(x): a quarter the distance, twice the fraction.
  EXPECT_NEAR(f10 / f40, 2.0, 1e-9);
  EXPECT_GT(f10, field.EffluentFraction(o, {10, 2}));    // off the centre line
  EXPECT_EQ(field.EffluentFraction(o, {-10, 0}), 0.0);   // nothing upstream
  EXPECT_GT(field.Sample({10, 0}, 0).bod_mg_l, field.Sample({40, 0}, 0).bod_mg_l);
  EXPECT_NEAR(field.Sample({-10, 0}, 0).bod_mg_l, 2.0, 1e-12);
}

TEST(Bathymetry, AParabolicChannelBetweenBanks) {
  Bathymetry b;
  b.direction = 0;  // channel runs north
  b.half_width = 10;
  b.max_depth = 2;
  b.bank_depth = 0.2;
  EXPECT_NEAR(b.DepthAt({50, 0}), 2.2, 1e-12);
  EXPECT_NEAR(b.DepthAt({0, 5}), 0.2 + 2 * 0.75, 1e-12);
  EXPECT_NEAR(b.DepthAt({0, 12}), 0.0, 1e-12);  // beyond the bank
}

}  // namespace
}  // namespace vesselsim::hydro
