// Compiling scenarios: the default SWATH's mass and hydrostatics, and textbook reference hulls.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include "support/scenario_fixtures.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::sim {
namespace {

using testing::BoxScenario;
using testing::SwathScenario;

std::shared_ptr<const Model> CompileText(const std::string& yaml) { return Compile(scenario::LoadScenarioFromString(yaml, "t.yaml")); }

TEST(ModelCompiler, DefaultSwathHasPositiveGmOverItsWholePayloadRange) {
  for (double payload : {0.0, 1.0, 2.5, 4.0, 5.0}) {
    const auto m = CompileText(SwathScenario("{roll_deg: 1}", payload));
    EXPECT_GT(m->hydrostatics.gm_transverse_m, 0.03) << payload;
    EXPECT_GT(m->hydrostatics.gm_longitudinal_m, 0.03) << payload;
    // A SWATH: the pontoons stay under, the struts pierce the surface, the deck stays dry.
    EXPECT_GT(m->hydrostatics.draft_m, 0.1071) << payload;
    EXPECT_GT(m->hydrostatics.freeboard_m, 0.1) << payload;
    EXPECT_NEAR(m->hydrostatics.heel_deg, 0.0, 1e-6);
    EXPECT_NEAR(m->hydrostatics.trim_deg, 0.0, 1e-6);
  }
}

TEST(ModelCompiler, SwathMeshIsClosedAndLargeEnoughForTheBenchmark) {
  const auto m = CompileText(SwathScenario("{roll_deg: 1}"));
  EXPECT_TRUE(hydro::CheckClosure(m->hull_B).closed());
  EXPECT_GE(m->hull_B.TriangleCount(), 2000u);
  // The mesh is shifted so that its origin is the CG.
  EXPECT_NEAR(m->mass.cg.norm(), 0.0, 1e-15);
  EXPECT_LT(m->cg_V.z(), 0.0);  // above the keel
}

TEST(ModelCompiler, SwathMassAddsUpFromItsParts) {
  // Structure: two 4-inch SDR 35 pontoons and four struts as PVC shells (with their end caps),
  // the plywood deck; items: 4.3 kg ballast, 4 x 0.73 kg thrusters, 2.2 + 1.0 + 0.3 kg on board.
  const auto m = CompileText(SwathScenario("{roll_deg: 1}", 0.0));
  const double r = 0.1071 / 2, t = 0.00306, pvc = 1400;
  const double pipe = pvc * t * (2 * std::numbers::pi * r * 1.0 + 2 * std::numbers::pi * r * r);
  const double strut = pvc * t * (2 * std::numbers::pi * r * 0.35 + 2 * std::numbers::pi * r * r);
  const double deck = 600 * 0.6 * 0.9 * 0.009;
  const double items = 4.3 + 4 * 0.73 + 2.2 + 1.0 + 0.3;
  // The equal-area facets (hull_shapes.hpp) make the faceted pipe walls 0.16 % larger than the
  // round ones at 32 facets: 0.01 kg here.
  EXPECT_NEAR(m->mass.mass, 2 * pipe + 4 * strut + deck + items, 0.02);
}

TEST(ModelCompiler, SwathAddedMassIsOfTheOrderOfItsMassAndSymmetric) {
  const auto m = CompileText(SwathScenario("{roll_deg: 1}", 0.0));
  const Mat6& A = m->added_mass;
  EXPECT_GT(A(2, 2), 0.5 * m->mass.mass);  // heave: two pontoons, Ca = 1
  EXPECT_GT(A(1, 1), 0.5 * m->mass.mass);
  EXPECT_LT(A(0, 0), 0.3 * m->mass.mass);  // surge: slender bodies end-on
  EXPECT_NEAR((A - A.transpose()).norm(), 0.0, 1e-9);
  // Pontoons below the CG couple sway and roll.
  EXPECT_GT(std::abs(A(1, 3)), 0.1);
}

TEST(ModelCompiler, BoxNaturalPeriodsFollowTheTextbook) {
  // Heave T = 2 pi sqrt((m + A33) / (rho g L B)); roll T = 2 pi sqrt((Ixx + A44) / (rho g V GM)).
  const auto m = CompileText(BoxScenario("{heave_m: 0.01}"));
  const double g = 9.81, rho = 1000, V = 0.5, gm = 0.125 + 1.0 / (12 * 0.25) - 0.1;
  EXPECT_NEAR(m->natural.period_s[0], 2 * std::numbers::pi * std::sqrt(700.0 / (rho * g * 2.0)), 1e-9);
  EXPECT_NEAR(m->natural.period_s[1], 2 * std::numbers::pi * std::sqrt(50.0 / (rho * g * V * gm)), 1e-9);
  EXPECT_EQ(m->run.decay, base::Dof::kHeave);
}

}  // namespace
}  // namespace vesselsim::sim

namespace vesselsim::sim {
namespace {

std::string MeshBoxScenario(const std::string& file) {
  return "vessel:\n  hull: {type: mesh, file: " + file + ", axes: FLU}\n"
         "  mass_properties: {mass_kg: 500.0, cg_m: [0.0, 0.0, -0.1], inertia_kgm2: [40.0, 150.0, 180.0]}\n"
         "initial: {heave_m: 0.01}\n";
}

TEST(ModelCompiler, ARunShorterThanTheWaveRampIsWarnedOf) {
  // The sea is ramped in over ramp_s (10 s here): a 5 s run never meets the sea it names.
  std::string yaml = BoxScenario("{}", 0.002, 5);
  yaml.insert(yaml.find("simulation:"),
              "environment:\n  waves: {type: regular, height_m: 0.05, period_s: 3.0, direction_deg: 0, ramp_s: 10}\n");
  const auto short_run = CompileText(yaml);
  bool warned = false;
  for (const auto& w : short_run->warnings) warned |= w.find("has not built up") != std::string::npos;
  EXPECT_TRUE(warned);
  yaml.replace(yaml.find("duration_s: 5"), 13, "duration_s: 20");
  const auto long_run = CompileText(yaml);  // held: a range-for over a temporary's member would dangle
  for (const auto& w : long_run->warnings) EXPECT_EQ(w.find("has not built up"), std::string::npos) << w;
}

std::shared_ptr<const Model> SwathInChop(double tp, int components = 64) {
  const auto set = [](const std::string& key, const std::string& value) {
    return scenario::Override{key, value, {"test", 0, 0, key}};
  };
  return Compile(scenario::LoadScenario(VESSELSIM_SOURCE_DIR "/scenarios/swath_jonswap.yaml",
                                        {set("environment.waves.hs_m", "0.1"),
                                         set("environment.waves.tp_s", std::to_string(tp)),
                                         set("environment.waves.components", std::to_string(components))}));
}

TEST(ModelCompiler, TheWaveModelIsChosenBySeaAndMesh) {
  // The default SWATH (5 cm edges) in JONSWAP Hs 0.1 m. Tp 3 s and Tp 2 s take levels of detail, the
  // longest waves on 4 stations, the shorter Tp 2 s on more stations in all; each choice is within the
  // 2 % of force and moment it was chosen for, and within the head tolerance. Tp 1 s is short even for
  // one station per group and falls to one expansion per cluster (README, bench/chop_bench.cpp).
  const auto swell = SwathInChop(3.0), chop = SwathInChop(2.0), short_chop = SwathInChop(1.0);
  for (const auto* m : {swell.get(), chop.get()}) {
    EXPECT_EQ(m->wave_method, "stations");
    ASSERT_GE(m->wave_levels.size(), 1u);
    EXPECT_EQ(m->wave_levels[0].first, 4);
    int carried = 0;
    for (std::size_t l = 0; l < m->wave_levels.size(); ++l) {
      carried += m->wave_levels[l].second;
      if (l > 0) {
        EXPECT_GT(m->wave_levels[l].first, m->wave_levels[l - 1].first);
      }
    }
    EXPECT_EQ(carried, 64);
    EXPECT_DOUBLE_EQ(m->wave_wrench_tolerance, 0.02);
    EXPECT_LE(m->wave_estimated_error.force, m->wave_wrench_tolerance);
    EXPECT_LE(m->wave_estimated_error.moment, m->wave_wrench_tolerance);
    EXPECT_GT(m->wave_estimated_error.moment, 0.0);  // measured, not assumed
    EXPECT_LE(m->wave_model_error_m, m->wave_model_tolerance_m);
  }
  // The stations reuse their expansions over a lattice of 0.1 / k_max and intervals of 0.25 / w, w the
  // amplitude-weighted cubic mean frequency; the clusters over 0.4 / k_max and 0.5 / w (their own
  // radius dwarfs the lattice's reach): both estimates bound the lattice's and the time's terms.
  for (const auto* m : {swell.get(), chop.get(), short_chop.get()}) {
    const auto* sea = dynamic_cast<const hydro::LinearWaveField*>(m->waves.get());
    ASSERT_NE(sea, nullptr);
    const bool clusters = m == short_chop.get();
    EXPECT_DOUBLE_EQ(m->pressure->ReuseLattice(), (clusters ? 0.4 : 0.1) / sea->components().back().k);
    double w_max = 0;
    for (const auto& c : sea->components()) w_max = std::max(w_max, c.omega);
    EXPECT_NEAR(m->pressure->ReuseInterval(), (clusters ? 0.5 : 0.25) / sea->MeanCubicFrequency(), 1e-12);
    EXPECT_GT(m->pressure->ReuseInterval(), 0.4 / w_max);  // JONSWAP's tail is light
  }
  EXPECT_GT(chop->wave_stations, swell->wave_stations);
  EXPECT_EQ(short_chop->wave_method, "clusters");
  EXPECT_EQ(static_cast<std::size_t>(short_chop->wave_points), short_chop->pressure->ClusterCount());
  // The clusters' estimate takes the radii of the part a crest can reach (0.030 m, where the whole
  // hull's, half of it dry deck, is 0.142 m): the clusters' estimate is within tolerance (0.0048 m of
  // head against 0.0050 m), so they serve before the vertices, which are slower. Over the whole hull it
  // read 0.0166 m.
  EXPECT_LE(short_chop->wave_model_error_m, short_chop->wave_model_tolerance_m);
  EXPECT_GT(short_chop->wave_model_error_m, 0.5 * short_chop->wave_model_tolerance_m);
  for (const auto& w : short_chop->warnings) EXPECT_EQ(w.find("above the tolerance"), std::string::npos) << w;
}

TEST(ModelCompiler, TheWaveModelIsAlsoMeasuredAgainstTheHullResolvedForTheWaves) {
  // On the default SWATH's 5 cm facets Tp 1 s's shortest waves (0.18 m) are short: the exact
  // evaluation at the vertices interpolates their head badly, and the compiler measures against the
  // hull subdivided three times as well (16 states, sim/model_compiler.cpp). Measured: the exact
  // evaluation 2.2 % / 2.3 % off it (force / moment, over the waves' own), which the run warns of; the
  // clusters 1.5 % / 1.5 %, within issue 13's 2 % (3.5 % / 3.4 % off the exact evaluation itself).
  // Tp 3 s waves are long for the facets: nothing to subdivide, and the two measurements are one.
  const auto short_chop = SwathInChop(1.0), swell = SwathInChop(3.0);
  EXPECT_EQ(short_chop->wave_resolving_subdivisions, 3);
  EXPECT_GT(short_chop->wave_mesh_error.force, 0.02);
  EXPECT_GT(short_chop->wave_mesh_error.moment, 0.02);
  EXPECT_LT(short_chop->wave_resolved_error.force, 0.02);
  EXPECT_LT(short_chop->wave_resolved_error.moment, 0.02);
  EXPECT_GT(short_chop->wave_measured_error.moment, 0.02);
  bool warned = false;
  for (const auto& w : short_chop->warnings) warned = warned || w.find("the hull mesh is coarse") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_EQ(swell->wave_resolving_subdivisions, 0);
  EXPECT_EQ(swell->wave_resolved_error.force, swell->wave_measured_error.force);
  EXPECT_EQ(swell->wave_resolved_error.moment, swell->wave_measured_error.moment);
  EXPECT_EQ(swell->wave_mesh_error.force, 0.0);
  for (const auto& w : swell->warnings) EXPECT_EQ(w.find("the hull mesh is coarse"), std::string::npos) << w;
}

TEST(ModelCompiler, TheChosenWaveModelHoldsTheExactEvaluationOverARangeOfSeas) {
  // The levels are chosen on an estimate made at rest, one component at a time (MeasureLevelErrors in
  // sim/model_compiler.cpp). Two checks away from rest, with the whole sea:
  // - the compiler's own measurement on 16 states (heave within Hs / 2, roll and pitch within 5 deg),
  //   relative to the waves' part of the exact force and moment. Bound: 1.5 times the 2 % the estimate
  //   is held to. Measured (force, moment), with the stations' expansions reused: Tp 1.5 s 1.7 %, 2.8 %;
  //   Tp 2 s 0.6 %, 1.6 %; Tp 3 s 0.4 %, 1.9 %; Tp 3 s with 256 components 0.5 %, 1.6 % (estimated
  //   0.9 %, 1.9 %; 0.9 %, 1.8 %; 0.3 %, 1.8 %; 0.4 %, 2.0 %).
  // - the pressure wrench against PressureWrenchReference at 20 other states (heave +-3 cm, roll and
  //   pitch +-5 deg, any heading, times after the ramp), RMS of the difference over RMS of the exact
  //   wrench's fluctuation (as bench/chop_bench.cpp measures the runs). Bound: issue 13's 2 %.
  //   Measured: 0.4 %, 1.5 %; 0.4 %, 0.7 %; 0.2 %, 0.5 %; 0.3 %, 0.7 %.
  for (const auto& [tp, components] : std::vector<std::pair<double, int>>{{1.5, 64}, {2.0, 64}, {3.0, 64}, {3.0, 256}}) {
    const auto m = SwathInChop(tp, components);
    ASSERT_EQ(m->wave_method, "stations") << tp;
    EXPECT_LE(m->wave_measured_error.force, 1.5 * m->wave_wrench_tolerance) << "Tp " << tp << " s, " << components;
    EXPECT_LE(m->wave_measured_error.moment, 1.5 * m->wave_wrench_tolerance) << "Tp " << tp << " s, " << components;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<hydro::Wrench> fast, exact;
    for (int i = 0; i < 20; ++i) {
      const hydro::Pose& rest = m->equilibrium.pose;
      const double deg = std::numbers::pi / 180;
      const hydro::Pose pose{hydro::RotationFromEuler(5 * deg * u(rng), 5 * deg * u(rng), std::numbers::pi * u(rng)),
                             rest.p_NB_N + hydro::Vec3(2 * u(rng), 2 * u(rng), 0.03 * u(rng))};
      const double t = 20 + 50 * (u(rng) + 1);
      fast.push_back(m->pressure->PressureWrench(pose, m->rho * m->g, *m->waves, t));
      exact.push_back(m->pressure->PressureWrenchReference(pose, m->rho * m->g, *m->waves, t));
    }
    const auto [force_error, moment_error] = hydro::RelativeRmsError(fast, exact, exact);
    EXPECT_LT(force_error, 0.02) << "Tp " << tp << " s, " << components << " components";
    EXPECT_LT(moment_error, 0.02) << "Tp " << tp << " s, " << components << " components";
    RecordProperty("tp_" + std::to_string(static_cast<int>(10 * tp)) + "_" + std::to_string(components),
                   std::to_string(force_error) + " " + std::to_string(moment_error));
    if (std::getenv("VESSELSIM_PRINT_TABLES")) {
      std::printf("Tp %.1f s, %d components: %d stations, estimated %.4f %.4f, measured %.4f %.4f, reference %.4f %.4f\n",
                  tp, components, m->wave_stations, m->wave_estimated_error.force, m->wave_estimated_error.moment,
                  m->wave_measured_error.force, m->wave_measured_error.moment, force_error, moment_error);
    }
  }
}

TEST(ModelCompiler, MeshFileHullMatchesTheParametricBox) {
  const auto mesh = CompileText(MeshBoxScenario(testing::SourcePath("assets/meshes/reference_box.obj")));
  const auto box = CompileText(testing::BoxScenario("{heave_m: 0.01}"));
  EXPECT_NEAR(mesh->hydrostatics.draft_m, 0.25, 1e-9);
  EXPECT_NEAR(mesh->hydrostatics.gm_transverse_m, box->hydrostatics.gm_transverse_m, 1e-9);
  EXPECT_NEAR(mesh->hydrostatics.waterplane_area_m2, 2.0, 1e-12);
}

TEST(ModelCompiler, StlWithoutSharedVerticesIsJoinedAndClosed) {
  // STL stores every triangle's corners separately; the loader joins coincident ones.
  const auto box = CompileText(MeshBoxScenario(testing::SourcePath("assets/meshes/reference_box.obj")));
  const std::string path = ::testing::TempDir() + "vesselsim_box.stl";
  {
    std::ofstream out(path);
    out << "solid box\n";
    // Back to the file's FLU axes (a half turn about x), keel at z = 0.
    for (const auto& t : box->hull_B.triangles) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (int k : t) {
        const Vec3 v = box->hull_B.vertices[k] + box->cg_V;
        out << "   vertex " << v.x() << " " << -v.y() << " " << -v.z() << "\n";
      }
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid box\n";
  }
  const auto stl = CompileText(MeshBoxScenario(path));
  EXPECT_TRUE(hydro::CheckClosure(stl->hull_B).closed());
  EXPECT_NEAR(stl->hydrostatics.draft_m, 0.25, 1e-6);
}

TEST(ModelCompiler, AnOpenMeshIsBadInput) {
  const std::string path = ::testing::TempDir() + "vesselsim_open.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n";  // one face missing
  try {
    CompileText(MeshBoxScenario(path));
    FAIL();
  } catch (const scenario::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("closed (watertight)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 open edges"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vesselsim::sim
