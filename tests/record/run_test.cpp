// The run driver's log (issue #11): streamed to disk as the run goes, byte for byte the table the run
// keeps in memory, and the analyses the same without the kept rows.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/scenario_fixtures.hpp"
#include "vesselsim/record/run.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::record {
namespace {

namespace fs = std::filesystem;

// The same model run twice: the log kept in memory, then streamed with no rows kept.
void ExpectStreamedLogIsTheKeptOne(const scenario::Scenario& s, const std::string& name) {
  const auto model = sim::Compile(s);
  const fs::path path = fs::path(::testing::TempDir()) / ("vesselsim_streamed_" + name + ".csv");
  const RunResult kept = Run(model);
  RunOptions streamed;
  streamed.log_path = path.string();
  streamed.keep_log_rows = false;
  const RunResult flat = Run(model, streamed);
  EXPECT_EQ(testing::ReadText(path.string()), kept.log.ToText());
  EXPECT_GT(kept.log.rows.size(), 100u);
  EXPECT_TRUE(flat.log.rows.empty());
  EXPECT_EQ(flat.log.columns, kept.log.columns);
  // Every figure but the wall-clock ones is the same with or without the rows.
  nlohmann::json a = kept.summary, b = flat.summary;
  for (nlohmann::json* j : {&a, &b}) {
    j->erase("wall_time_s");
    j->erase("real_time_factor");
  }
  EXPECT_EQ(a, b);
}

TEST(Run, AStreamedDecayLogIsTheKeptLogAndGivesTheSameDecay) {
  const scenario::Scenario s = scenario::LoadScenarioFromString(testing::BoxScenario("{roll_deg: 5}", 0.002, 10), "box.yaml");
  ExpectStreamedLogIsTheKeptOne(s, "decay");
}

TEST(Run, AStreamedAutopilotLogIsTheKeptLogAndGivesTheSameHeadingSteps) {
  scenario::Scenario s = scenario::LoadScenario(testing::SourcePath("scenarios/swath_heading_step.yaml"));
  s.simulation.duration = 25;
  ExpectStreamedLogIsTheKeptOne(s, "autopilot");
}

}  // namespace
}  // namespace vesselsim::record
