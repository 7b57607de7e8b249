// Scenario files: every class of bad input gets a message with file, line, column, key, expected
// and found.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/scenario_fixtures.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/scenario/scenario.hpp"

namespace vesselsim::sim {
namespace {

using testing::BoxScenario;

using testing::Problems;

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

const std::string kBox = BoxScenario("{heave_m: 0.02}");

TEST(ScenarioLoader, ReadsAValidScenarioInSiUnits) {
  const scenario::Scenario s = scenario::LoadScenarioFromString(BoxScenario("{roll_deg: 2.0, heading_deg: 90}"), "box.yaml");
  EXPECT_EQ(s.name, "box_reference");
  EXPECT_NEAR(s.initial.roll, 2.0 * 3.14159265358979 / 180, 1e-12);
  EXPECT_NEAR(s.initial.heading, 3.14159265358979 / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.simulation.dt, 0.002);
  EXPECT_TRUE(std::holds_alternative<scenario::BoxHull>(s.vessel.hull));
  EXPECT_TRUE(Problems(kBox).empty());
}

TEST(ScenarioLoader, SyntaxErrorNamesLineAndColumn) {
  const auto p = Problems("name: x\nvessel: {hull: [1, 2\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.file, "test.yaml");
  EXPECT_GE(p[0].where.line, 2);
  EXPECT_NE(p[0].found.find("syntax error"), std::string::npos);
}

TEST(ScenarioLoader, WrongTypeNamesKeyExpectedAndFound) {
  const auto p = Problems(Replace(kBox, "length_m: 2.0", "length_m: long"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "vessel.hull.length_m");
  EXPECT_EQ(p[0].where.line, 4);
  EXPECT_EQ(p[0].expected, "a number in (0, 1000]");
  EXPECT_EQ(p[0].found, "'long'");
  EXPECT_NE(p[0].ToString().find("test.yaml:4:"), std::string::npos);
}

TEST(ScenarioLoader, UnknownKeyIsRejectedWithASuggestion) {
  const auto p = Problems(Replace(kBox, "beam_m", "bem_m"));
  ASSERT_EQ(p.size(), 2u);  // the unknown key, and the required one it was meant to be
  bool suggested = false;
  for (const auto& d : p) suggested |= d.found == "unknown key 'bem_m'" && d.hint == "did you mean 'beam_m'?";
  EXPECT_TRUE(suggested) << p[0].ToString() << "\n" << p[1].ToString();
  const auto top = Problems(Replace(kBox, "simulation:", "simulaton:"));
  ASSERT_FALSE(top.empty());
  EXPECT_EQ(top[0].hint, "did you mean 'simulation'?");
}

TEST(ScenarioLoader, MissingRequiredKeyPointsAtItsMapping) {
  const auto p = Problems(Replace(kBox, " beam_m: 1.0,", ""));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "vessel.hull.beam_m");
  EXPECT_EQ(p[0].found, "no value (the key is required)");
  EXPECT_EQ(p[0].where.line, 4);
}

TEST(ScenarioLoader, NegativeOrZeroSizesAndMassesAreOutOfRange) {
  auto p = Problems(Replace(kBox, "height_m: 0.6", "height_m: -0.6"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].expected, "a number in (0, 1000]");
  EXPECT_EQ(p[0].found, "-0.6");
  p = Problems(Replace(kBox, "mass_kg: 500.0", "mass_kg: 0"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "vessel.mass_properties.mass_kg");
  p = Problems(Replace(kBox, "dt_s: 0.002", "dt_s: .nan"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "simulation.dt_s");
}

TEST(ScenarioLoader, ALoadingThatSinksTheVesselIsBadInput) {
  // The box displaces 1200 kg fully submerged.
  const auto p = Problems(Replace(kBox, "mass_kg: 500.0", "mass_kg: 1500.0"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].expected.find("at most 1200 kg"), std::string::npos) << p[0].ToString();
  EXPECT_NE(p[0].found.find("1500 kg, which sinks"), std::string::npos);
  // The SWATH's payload is named when it is what sinks it.
  const auto s = Problems(testing::SwathScenario("{roll_deg: 5}", 40.0));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].where.key_path, "vessel.payload.mass_kg");
}

TEST(ScenarioLoader, MissingMeshFileIsNamedWithItsResolvedPath) {
  const std::string yaml = "vessel:\n  hull: {type: mesh, file: no_such_hull.stl}\n"
                           "  mass_properties: {mass_kg: 10, cg_m: [0, 0, 0], inertia_kgm2: [1, 1, 1]}\n";
  const auto p = Problems(yaml, "/tmp/scenarios/x.yaml");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "vessel.hull.file");
  EXPECT_EQ(p[0].where.line, 2);
  EXPECT_NE(p[0].found.find("/tmp/scenarios/no_such_hull.stl"), std::string::npos);
}

// Found by tools/fuzz.sh (mesh_file harness): an OBJ whose faces name vertices it does not have. assimp
// (Debian 12's 5.2) refuses it and leaks the half-built mesh (assimp issue 4131, fixed upstream in PR
// 5645; .ci/lsan.supp); what we owe the user is an error naming the key and the file.
TEST(ScenarioLoader, AnObjWhoseFacesNameMissingVerticesIsAnInputError) {
  const std::string file = VESSELSIM_SOURCE_DIR "/tests/data/fuzz_findings/mesh_obj_face_index_past_the_vertices.obj";
  const std::string yaml = "vessel:\n  hull: {type: mesh, file: " + file + "}\n"
                           "  mass_properties: {mass_kg: 10, cg_m: [0, 0, 0], inertia_kgm2: [1, 1, 1]}\n";
  const auto p = Problems(yaml, "/tmp/scenarios/x.yaml");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "vessel.hull.file");
  EXPECT_NE(p[0].found.find("mesh_obj_face_index_past_the_vertices.obj"), std::string::npos) << p[0].found;
}

// Found by tools/fuzz.sh (scenario_loader harness, tests/data/fuzz_findings/scenario_from_name_too_long.yaml):
// a file name longer than the system allows (255 bytes) made the existence checks throw
// std::filesystem_error past the loader. Every file a scenario names is looked for without throwing.
TEST(ScenarioLoader, AFileNameTooLongForTheSystemIsAnInputErrorAtItsKey) {
  const std::string name(300, 'n');
  const auto from = Problems("vessel:\n  from: " + name + ".yaml\n", "/tmp/scenarios/x.yaml");
  ASSERT_EQ(from.size(), 1u);
  EXPECT_EQ(from[0].where.key_path, "vessel.from");
  const auto mesh = Problems("vessel:\n  hull: {type: mesh, file: " + name + ".stl}\n"
                             "  mass_properties: {mass_kg: 10, cg_m: [0, 0, 0], inertia_kgm2: [1, 1, 1]}\n",
                             "/tmp/x.yaml");  // a folder that exists: the name itself is what fails
  ASSERT_EQ(mesh.size(), 1u);
  EXPECT_EQ(mesh[0].where.key_path, "vessel.hull.file");
  EXPECT_NE(mesh[0].found.find("cannot be examined"), std::string::npos) << mesh[0].found;
}

TEST(ScenarioLoader, LogRateMustBeAWholeMultipleOfTheStep) {
  const auto p = Problems(Replace(kBox, "log_rate_hz: 100", "log_rate_hz: 300"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "outputs.log_rate_hz");
  EXPECT_NE(p[0].found.find("300 Hz"), std::string::npos);
}

TEST(ScenarioLoader, ErrorsInAVesselFileNameThatFile) {
  const std::string dir = ::testing::TempDir() + "vesselsim_from_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/boat.yaml") << "hull: {type: box, length_m: 2, beam_m: 1, height_m: 0.6}\nmass_properties: {mass_kg: 500, cg_m: [0, 0, -0.1], inertia_kgm2: [40, 150, 180]}\ncolour: red\n";
  const auto p = Problems("vessel: {from: boat.yaml}\n", dir + "/scenario.yaml");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.file, dir + "/boat.yaml");
  EXPECT_EQ(p[0].where.line, 3);
  EXPECT_EQ(p[0].found, "unknown key 'colour'");
}

TEST(ScenarioLoader, EveryShippedScenarioIsValid) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourcePath("scenarios"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW(Compile(scenario::LoadScenario(entry.path().string()))) << entry.path();
  }
  EXPECT_GE(count, 8);
}

// Input that was accepted and should not be (issue #11, item 6).

TEST(ScenarioLoader, AKeyWrittenTwiceIsAnErrorNamingBothLines) {
  // In a section, and a whole section twice: yaml-cpp keeps both and reads the first, silently.
  const auto in_section = Problems(Replace(kBox, "outputs: {log_rate_hz: 100}", "outputs: {log_rate_hz: 100, log_rate_hz: 50}"));
  ASSERT_EQ(in_section.size(), 1u) << in_section[0].ToString();
  EXPECT_EQ(in_section[0].where.key_path, "outputs.log_rate_hz");
  EXPECT_NE(in_section[0].found.find("again (first at line"), std::string::npos) << in_section[0].ToString();
  const auto sections = Problems(kBox + "simulation: {dt_s: 0.01}\n");
  ASSERT_FALSE(sections.empty());
  EXPECT_EQ(sections[0].where.key_path, "simulation");
  EXPECT_EQ(sections[0].where.line, static_cast<int>(std::count(kBox.begin(), kBox.end(), '\n')) + 1);
}

TEST(ScenarioLoader, AVesselFileMayStartFromAnotherAndACycleIsAnError) {
  const std::string dir = ::testing::TempDir() + "vesselsim_from_chain";
  std::filesystem::create_directories(dir);
  // heavy.yaml is the paper's SWATH with a 3 kg payload: a variant of a base boat.
  std::ofstream(dir + "/heavy.yaml") << "from: " << testing::SourcePath("assets/vessels/paper_swath.yaml")
                                     << "\npayload: {mass_kg: 3.0, position_m: [0, 0, -0.517]}\n";
  const scenario::Scenario s = scenario::LoadScenarioFromString("vessel: {from: heavy.yaml}\n", dir + "/scenario.yaml");
  EXPECT_DOUBLE_EQ(s.vessel.payload.mass, 3.0);
  EXPECT_EQ(s.vessel.name, "paper_swath");  // from the base, two files down
  std::ofstream(dir + "/a.yaml") << "from: b.yaml\n";
  std::ofstream(dir + "/b.yaml") << "from: a.yaml\n";
  const auto p = Problems("vessel: {from: a.yaml}\n", dir + "/scenario.yaml");
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p[0].where.file, dir + "/b.yaml");
  EXPECT_NE(p[0].found.find("a cycle"), std::string::npos) << p[0].ToString();
}

TEST(ScenarioLoader, AStrutWallThickerThanItsRadiusIsAnError) {
  const std::string yaml = "vessel:\n  from: " + testing::SourcePath("assets/vessels/paper_swath.yaml") +
                           "\n  hull:\n    type: swath\n"
                           "    pontoons: {diameter_m: 0.1071, wall_m: 0.00306, length_m: 1.0, spacing_m: 0.8}\n"
                           "    struts: {diameter_m: 0.1071, wall_m: 0.06, height_m: 0.35, x_m: [-0.42, 0.42]}\n"
                           "    deck: {length_m: 0.6, width_m: 0.9, thickness_m: 0.009}\n";
  const auto p = Problems(yaml, testing::SourcePath("scenarios/x.yaml"));
  ASSERT_EQ(p.size(), 1u) << p[0].ToString();
  EXPECT_EQ(p[0].where.key_path, "vessel.hull.struts.wall_m");
}

TEST(ScenarioLoader, ANameThatEscapesRunsIsAnError) {
  for (const std::string name : {"../x", "/tmp/x", "''", "a/b", ".hidden"}) {
    const auto p = Problems(Replace(kBox, "name: box_reference", "name: " + name));
    ASSERT_EQ(p.size(), 1u) << name;
    EXPECT_EQ(p[0].where.key_path, "name") << p[0].ToString();
  }
}

TEST(ScenarioLoader, AMeshPastItsTriangleCapIsRefusedAndTheCapCanBeRaised) {
  const std::string hull = "vessel:\n  hull: {type: mesh, file: " + testing::SourcePath("assets/meshes/reference_box.obj") + "%s}\n"
                           "  mass_properties: {mass_kg: 10, cg_m: [0, 0, 0], inertia_kgm2: [1, 1, 1]}\n";
  const auto with = [&](const std::string& extra) { return Replace(hull, "%s", extra); };
  const auto p = Problems(with(", max_triangles: 10"));
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p[0].where.key_path, "vessel.hull.file");
  EXPECT_NE(p[0].expected.find("at most 10 triangles"), std::string::npos) << p[0].ToString();
  EXPECT_NE(p[0].found.find("with 12"), std::string::npos) << p[0].ToString();
  for (const auto& d : Problems(with(", max_triangles: 12"))) EXPECT_EQ(d.expected.find("at most"), std::string::npos) << d.ToString();
}

TEST(ScenarioLoader, ThousandsOfProblemsPrintAHundredAndACount) {
  std::string yaml = kBox;
  for (int i = 0; i < 500; ++i) yaml += "unknown_" + std::to_string(i) + ": 1\n";
  const auto p = Problems(yaml);
  ASSERT_EQ(p.size(), 101u);
  EXPECT_NE(p.back().found.find("400 more not shown"), std::string::npos) << p.back().ToString();
}


// simulation.stop (issue #11): `duration` (the default) or `mission_done`, which needs a mission to end.
TEST(ScenarioLoader, StopWhenTheMissionIsDoneOnlyWithAMission) {
  const std::string stop = Replace(kBox, "seed: 3}", "seed: 3, stop: mission_done}");
  const auto p = Problems(stop);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].where.key_path, "simulation.stop");
  EXPECT_EQ(p[0].where.line, 11);
  EXPECT_EQ(p[0].found, "no autopilot");
  const auto bad = Problems(Replace(kBox, "seed: 3}", "seed: 3, stop: whenever}"));
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].where.key_path, "simulation.stop");
  EXPECT_FALSE(scenario::LoadScenarioFromString(Replace(kBox, "seed: 3}", "seed: 3, stop: duration}"), "box.yaml")
                   .simulation.stop_when_mission_done);
  const scenario::Scenario mission = scenario::LoadScenario(testing::SourcePath("scenarios/swath_sungai_pasu_mission.yaml"),
                                                            {{"simulation.stop", "mission_done", {"--set", 0, 0, ""}}});
  EXPECT_TRUE(mission.simulation.stop_when_mission_done);
  EXPECT_TRUE(Compile(mission)->run.stop_when_mission_done);
}

}  // namespace
}  // namespace vesselsim::sim
