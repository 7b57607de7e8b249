// The physics step: equilibrium holds, energy never grows, runs repeat bit for bit, and light
// boats with large added mass stay stable at every step size we ship.
#include <gtest/gtest.h>

#include <cmath>

#include "support/scenario_fixtures.hpp"
#include "vesselsim/record/run.hpp"
#include "vesselsim/sim/simulator.hpp"

namespace vesselsim::sim {
namespace {

using testing::BoxScenario;
using testing::SwathScenario;

std::shared_ptr<const Model> CompileText(const std::string& yaml) { return Compile(scenario::LoadScenarioFromString(yaml, "t.yaml")); }

TEST(Simulator, ReleasedAtRestAtEquilibriumItStaysThereForTenMinutes) {
  // Issue: no drift in 10 minutes. Drift would come from a force imbalance at equilibrium or from
  // integration error; both must stay at round-off.
  const auto model = CompileText(SwathScenario("{roll_deg: 0}", 2.5, 600));
  Simulator sim(model);
  State s = sim.InitialState();
  const State start = s;
  while (s.step < model->steps && s.status == RunStatus::kOk) sim.Step(s);
  ASSERT_EQ(s.status, RunStatus::kOk);
  EXPECT_NEAR(s.t, 600.0, 1e-9);
  EXPECT_LT((s.p_NB_N - start.p_NB_N).norm(), 1e-6);  // [m]
  EXPECT_LT(s.q_NB.angularDistance(start.q_NB), 1e-6);  // [rad]
  EXPECT_LT(s.v_NB_N.norm() + s.w_NB_N.norm(), 1e-8);
}

TEST(Simulator, CalmWaterDecayNeverGainsEnergy) {
  // A passive body in calm water only loses energy to damping. The semi-implicit step conserves a
  // nearby energy, so E(t) may wobble by O(omega dt) within a cycle; the envelope must not grow.
  for (const std::string initial : {"{heave_m: 0.05}", "{roll_deg: 10}", "{pitch_deg: 8}"}) {
    const auto model = CompileText(SwathScenario(initial, 2.5, 30));
    Simulator sim(model);
    State s = sim.InitialState();
    const double e0 = MechanicalEnergy(*model, s);
    const double e_rest = MechanicalEnergy(*model, [&] {
      State rest = s;
      rest.p_NB_N = model->equilibrium.pose.p_NB_N;
      rest.q_NB = Eigen::Quaterniond(model->equilibrium.pose.R_NB);
      return rest;
    }());
    double previous_cycle_max = e0;
    double cycle_max = -1e300;
    const std::int64_t per_cycle = std::llround(model->natural.period_s[0] / model->dt);
    while (s.step < model->steps) {
      sim.Step(s);
      ASSERT_EQ(s.status, RunStatus::kOk);
      if (s.step % 10 == 0) cycle_max = std::max(cycle_max, MechanicalEnergy(*model, s));
      if (s.step % per_cycle == 0) {
        EXPECT_LE(cycle_max - e_rest, (previous_cycle_max - e_rest) * (1 + 1e-3)) << initial << " t=" << s.t;
        previous_cycle_max = cycle_max;
        cycle_max = -1e300;
      }
    }
    EXPECT_LT(MechanicalEnergy(*model, s) - e_rest, 0.2 * (e0 - e_rest)) << initial;
  }
}

// A State copied after `before` steps resumes in a fresh simulator to the bit over `after` more.
void ExpectACopiedStateResumesIdentically(const std::shared_ptr<const Model>& model, int before, int after) {
  Simulator s1(model), s2(model);
  State x = s1.InitialState();
  for (int i = 0; i < before; ++i) s1.Step(x);
  State y = x;
  for (int i = 0; i < after; ++i) {
    s1.Step(x);
    s2.Step(y);
  }
  EXPECT_EQ(x.p_NB_N, y.p_NB_N);
  EXPECT_EQ(x.q_NB.coeffs(), y.q_NB.coeffs());
  EXPECT_EQ(x.v_NB_N, y.v_NB_N);
}

TEST(Simulator, TwoRunsOfOneScenarioAreBitIdentical) {
  const auto model = CompileText(SwathScenario("{roll_deg: 7, pitch_deg: 3, heave_m: 0.02}", 2.5, 5));
  const record::RunResult a = record::Run(model), b = record::Run(model);
  EXPECT_EQ(a.log.ToText(), b.log.ToText());
  // And a State copied mid-run resumes identically in another simulator.
  ExpectACopiedStateResumesIdentically(model, 500, 500);
}

TEST(Simulator, AStateCopiedInChopResumesIdenticallyThoughTheWaveExpansionsAreReused) {
  // In Tp 1.5 s chop the stations' expansions are reused step to step (HullPressureIntegrator::SetReuse),
  // memoised in the simulator. The memo only saves work: a fresh simulator, whose memo is empty,
  // resumes a copied State to the bit.
  const auto model = CompileText(
      "name: chop_resume\nvessel:\n  from: " + testing::SourcePath("assets/vessels/paper_swath.yaml") +
      "\nenvironment:\n  waves: {type: irregular, spectrum: jonswap, hs_m: 0.1, tp_s: 1.5, components: 64,"
      " spreading_s: 4, direction_deg: 90, ramp_s: 1}\nsimulation: {dt_s: 0.002, duration_s: 4, seed: 3}\n");
  ASSERT_EQ(model->wave_method, "stations");
  ASSERT_GT(model->pressure->ReuseLattice(), 0.0);
  ExpectACopiedStateResumesIdentically(model, 1000, 500);
}

TEST(Simulator, LightestBoatWithLargeAddedMassIsStableAtEveryShippedStep) {
  // The empty SWATH (19 kg) has heave and sway added mass of about its own mass; explicit
  // added-mass forces from a lagged acceleration would go unstable here (gz-sim #1462).
  for (double dt : {0.001, 0.002, 0.005, 0.01}) {
    const auto model = CompileText(SwathScenario("{heave_m: 0.03, roll_deg: 8}", 0.0, 30, dt));
    ASSERT_GT(model->added_mass(2, 2), 0.8 * model->mass.mass);
    const record::RunResult r = record::Run(model);
    EXPECT_EQ(r.final_state.status, RunStatus::kOk) << dt << " " << r.final_state.reason;
    const auto roll = r.log.Column(r.log.Find("roll_deg"));
    double late = 0;
    for (std::size_t i = roll.size() * 3 / 4; i < roll.size(); ++i) late = std::max(late, std::abs(roll[i]));
    EXPECT_LT(late, 8.0 * 0.5) << dt;  // decays instead of growing
  }
}

TEST(Simulator, AnUnstableLoadingEndsTheRunAsCapsized) {
  // CG 0.5 m above the keel of a 0.25 m draft box: GM < 0, so the box rolls over.
  std::string yaml = BoxScenario("{roll_deg: 5}", 0.002, 30);
  yaml.replace(yaml.find("cg_m: [0.0, 0.0, -0.1]"), 22, "cg_m: [0.0, 0.0, -0.9]");
  const auto model = CompileText(yaml);
  EXPECT_LT(model->hydrostatics.gm_transverse_m, 0.0);
  const record::RunResult r = record::Run(model);
  EXPECT_EQ(r.final_state.status, RunStatus::kCapsized);
  EXPECT_EQ(r.summary["status"], "capsized");
  EXPECT_LT(r.final_state.t, 30.0);
  // The loading is a warning of the run itself (its output and summary.json), not only of validate.
  ASSERT_TRUE(r.summary.contains("warnings"));
  EXPECT_NE(r.summary["warnings"].dump().find("negative metacentric height"), std::string::npos);
}

TEST(Simulator, ABlowUpIsReportedAsDivergedNeverAsCapsizedOrSank) {
  // A box with 0.05 kg m^2 of roll inertia and no roll added mass at dt = 0.02 s: roll stiffness
  // ~1300 N m/rad gives w = 160 rad/s, w dt = 3.2 > 2, past the stability limit of the semi-implicit
  // step, so the roll grows eightfold a step. It used to end as whatever attitude or depth the blow-up
  // reached first (capsized here); it is a numerical failure and must say so.
  std::string yaml = BoxScenario("{roll_deg: 2}", 0.02, 10);
  yaml.replace(yaml.find("inertia_kgm2: [40.0,"), 20, "inertia_kgm2: [0.05,");
  yaml.replace(yaml.find("roll_kgm2: 10.0"), 15, "roll_kgm2: 0.0");
  yaml.replace(yaml.find("log_rate_hz: 100"), 16, "log_rate_hz: 50");
  const auto model = CompileText(yaml);
  const record::RunResult r = record::Run(model);
  EXPECT_EQ(r.final_state.status, RunStatus::kDiverged) << r.final_state.reason;
  EXPECT_EQ(r.summary["status"], "diverged");
  EXPECT_NE(r.final_state.reason.find("blew up"), std::string::npos) << r.final_state.reason;
  EXPECT_LT(r.final_state.t, 2.0);
}

}  // namespace
}  // namespace vesselsim::sim
