// The command line as a user meets it: exit codes, files written or not, JSON keys of the contract.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>


#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/scenario_fixtures.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;

using Result = testing::CliResult;

Result Cli(const std::vector<std::string>& args) { return testing::RunBinary(args); }

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("cli_" + name); }

std::string WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

using testing::ReadJson;

TEST(Cli, RunWritesTheLogAndASummaryWithTheContractKeys) {
  const fs::path dir = TempDir("run");
  const Result r = Cli({"run", testing::SourcePath("scenarios/swath_roll_decay.yaml"), "-o", (dir / "out").string(),
                        "--duration", "20"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("real time"), std::string::npos);
  EXPECT_NE(r.out.find((dir / "out" / "summary.json").string()), std::string::npos);
  const nlohmann::json s = ReadJson(dir / "out" / "summary.json");
  for (const char* key : {"status", "sim_time_s", "wall_time_s", "real_time_factor", "steps", "hull_triangles",
                          "hydrostatics", "decay"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["status"], "ok");
  EXPECT_NEAR(s["sim_time_s"].get<double>(), 20.0, 1e-9);
  EXPECT_EQ(s["steps"], 10000);
  for (const char* key : {"displacement_m3", "draft_m", "waterplane_area_m2", "gm_transverse_m", "gm_longitudinal_m"}) {
    EXPECT_TRUE(s["hydrostatics"].contains(key)) << key;
  }
  for (const char* key : {"signal", "period_s", "log_decrement", "damping_ratio", "damped_frequency_rad_s",
                          "natural_frequency_rad_s"}) {
    EXPECT_TRUE(s["decay"].contains(key)) << key;
  }
  EXPECT_EQ(s["decay"]["signal"], "roll");
  std::ifstream log(dir / "out" / "log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,z_m,heave_m,roll_deg,pitch_deg,yaw_deg,u_m_s", 0), 0u);
  // No temporary file is left beside the outputs.
  for (const auto& e : fs::directory_iterator(dir / "out")) EXPECT_NE(e.path().filename().string()[0], '.');
}

TEST(Cli, RunSetOverridesAnyKeyWithTheLoadersChecks) {
  const fs::path dir = TempDir("set");
  const std::string roll = testing::SourcePath("scenarios/swath_roll_decay.yaml");
  const Result ok = Cli({"run", roll, "-o", (dir / "ok").string(), "-q", "--no-plots", "--set", "simulation.duration_s=3",
                         "--set", "vessel.payload.mass_kg=4"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NEAR(ReadJson(dir / "ok" / "summary.json")["sim_time_s"].get<double>(), 3.0, 1e-9);
  const Result bad = Cli({"run", roll, "-o", (dir / "bad").string(), "--set", "vessel.payload.mass_kg=-1"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--set vessel.payload.mass_kg=-1: vessel.payload.mass_kg: expected"), std::string::npos) << bad.err;
  EXPECT_EQ(Cli({"run", roll, "-o", (dir / "bad").string(), "--set", "novalue"}).code, 2);
  // A seed a scenario file cannot hold: -1 was wrapped to 2^64 - 1 and run.
  for (const char* seed : {"-1", "9007199254740993"}) {
    const Result r = Cli({"run", roll, "-o", (dir / "bad").string(), "--seed", seed});
    EXPECT_EQ(r.code, 2) << seed;
    EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

TEST(Cli, DecayOfTheRunLogReproducesTheSummary) {
  const fs::path dir = TempDir("decay");
  ASSERT_EQ(Cli({"run", testing::SourcePath("scenarios/swath_heave_decay.yaml"), "-o", dir.string(), "-q"}).code, 0);
  const Result r = Cli({"decay", (dir / "log.csv").string(), "--signal", "heave", "--baseline", "0", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json d = nlohmann::json::parse(r.out);
  const nlohmann::json s = ReadJson(dir / "summary.json");
  EXPECT_EQ(d["signal"], "heave_m");
  EXPECT_NEAR(d["period_s"].get<double>(), s["decay"]["period_s"].get<double>(), 1e-9);
  EXPECT_NEAR(d["damping_ratio"].get<double>(), s["decay"]["damping_ratio"].get<double>(), 1e-9);
  // A column that is not there: bad input, exit 2, the known columns listed.
  const Result bad = Cli({"decay", (dir / "log.csv").string(), "--signal", "sway"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("roll_deg"), std::string::npos);
}

TEST(Cli, BadScenarioExitsWith2AndWritesNothing) {
  const fs::path dir = TempDir("bad");
  const std::string yaml = testing::BoxScenario("{heave_m: 0.02}");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"syntax", "name: [x\n"},
      {"type", std::string(yaml).replace(yaml.find("beam_m: 1.0"), 11, "beam_m: wide")},
      {"unknown", std::string(yaml).replace(yaml.find("beam_m"), 6, "baem_m")},
      {"missing", std::string(yaml).replace(yaml.find(" beam_m: 1.0,"), 13, "")},
      {"negative", std::string(yaml).replace(yaml.find("height_m: 0.6"), 13, "height_m: -1")},
      {"zero_mass", std::string(yaml).replace(yaml.find("mass_kg: 500.0"), 14, "mass_kg: 0")},
      {"sinks", std::string(yaml).replace(yaml.find("mass_kg: 500.0"), 14, "mass_kg: 5000")},
      {"mesh", "vessel:\n  hull: {type: mesh, file: missing.obj}\n"},
  };
  for (const auto& [name, text] : cases) {
    const std::string file = WriteFile(dir / (name + ".yaml"), text);
    const fs::path out = dir / ("out_" + name);
    const Result r = Cli({"run", file, "-o", out.string()});
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(file + ":"), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find("expected"), std::string::npos) << name;
    EXPECT_FALSE(fs::exists(out)) << name;
    EXPECT_EQ(Cli({"validate", file}).code, 2) << name;
  }
}

TEST(Cli, ValidateAcceptsAShippedScenarioAndPrintsItsHydrostatics) {
  const Result r = Cli({"validate", testing::SourcePath("scenarios/swath_roll_decay_full.yaml")});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("valid"), std::string::npos);
  EXPECT_NE(r.out.find("GM_T"), std::string::npos);
  const Result j = Cli({"hydrostatics", testing::SourcePath("scenarios/box_heave_decay.yaml"), "--json"});
  ASSERT_EQ(j.code, 0);
  EXPECT_NEAR(nlohmann::json::parse(j.out)["draft_m"].get<double>(), 0.25, 1e-9);
}

TEST(Cli, ACapsizeEndsWithExit3AndTheMeasuredPartWritten) {
  const fs::path dir = TempDir("capsize");
  std::string yaml = testing::BoxScenario("{roll_deg: 5}", 0.002, 30);
  yaml.replace(yaml.find("cg_m: [0.0, 0.0, -0.1]"), 22, "cg_m: [0.0, 0.0, -0.9]");
  const Result r = Cli({"run", WriteFile(dir / "tender.yaml", yaml), "-o", (dir / "out").string(), "-q"});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("capsized"), std::string::npos);
  EXPECT_EQ(ReadJson(dir / "out" / "summary.json")["status"], "capsized");
  EXPECT_TRUE(fs::exists(dir / "out" / "log.csv"));
}

TEST(Cli, RaoWritesTheContractTable) {
  const fs::path dir = TempDir("rao");
  const Result r = Cli({"rao", testing::SourcePath("scenarios/box_heave_decay.yaml"), "--periods", "2:8:3", "-o",
                        dir.string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream csv(dir / "rao.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "period_s,wave_amplitude_m,heave_rao,heave_phase_deg,roll_rao_deg_per_m,roll_phase_deg,"
                    "pitch_rao_deg_per_m,pitch_phase_deg");
  const nlohmann::json j = ReadJson(dir / "rao.json");
  ASSERT_EQ(j["rao"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["rao"][1]["period_s"].get<double>(), 5.0);
  EXPECT_EQ(Cli({"rao", testing::SourcePath("scenarios/box_heave_decay.yaml"), "--periods", "8:2:3"}).code, 2);
  EXPECT_EQ(Cli({"rao", testing::SourcePath("scenarios/box_heave_decay.yaml"), "--periods", "2:8"}).code, 2);
  // Trailing junk and periods a scenario's regular wave could not have (0.2 to 60 s) were accepted.
  for (const char* periods : {"1:2:3junk", "1:2:3:4", "0.1:2:3", "2:90:3"}) {
    EXPECT_EQ(Cli({"rao", testing::SourcePath("scenarios/box_heave_decay.yaml"), "--periods", periods}).code, 2) << periods;
  }
}

TEST(Cli, CalibrateFitsATableRowAndRejectsABadOne) {
  const fs::path dir = TempDir("calibrate");
  const std::string scenario = testing::SourcePath("scenarios/box_roll_decay.yaml");
  const Result ok = Cli({"calibrate", scenario, "--signal", "roll", "--table-row", "5,2,1,5.3", "--linear-only", "-o",
                         dir.string(), "-q"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir / "damping.yaml"));
  EXPECT_GT(ReadJson(dir / "calibration.json")["linear"].get<double>(), 0.0);
  const Result bad = Cli({"calibrate", scenario, "--signal", "roll", "--table-row", "5,1,2,5.3"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--table-row"), std::string::npos);
  EXPECT_EQ(Cli({"calibrate", scenario, "--signal", "sway", "--table-row", "5,2,1,5"}).code, 2);
  EXPECT_EQ(Cli({"calibrate", scenario, "--signal", "roll"}).code, 2);  // neither --peaks nor --table-row
}

TEST(Cli, AutopilotAnalyzeKeepsItsContract) {
  const Result r = Cli({"autopilot", "analyze", "--num", "1.9103,5.799", "--den", "0.3037,0.7488,-1", "--kp", "1.2",
                        "--ki", "0.15", "--kd", "0.6", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"open_loop_poles", "closed_loop_poles", "stable", "step", "gain_margin_db", "phase_margin_deg"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["closed_loop_poles"].size(), 4u);
  EXPECT_NEAR(j["open_loop_poles"][0][0].get<double>(), 0.961, 1e-3);
  for (const char* key : {"rise_time_s", "overshoot_pct", "settling_time_s"}) EXPECT_TRUE(j["step"].contains(key));
  const Result design = Cli({"autopilot", "analyze", "--design", "2,0.8", "--json"});
  ASSERT_EQ(design.code, 0);
  EXPECT_GT(nlohmann::json::parse(design.out)["gains"]["kp"].get<double>(), 0.0);
  // The firmware's structure by default (derivative on the measured rate), the textbook one on request.
  const std::vector<std::string> paper_gains = {"autopilot", "analyze", "--kp", "2", "--ki", "0.2", "--kd", "0.8", "--json"};
  const nlohmann::json measured = nlohmann::json::parse(Cli(paper_gains).out);
  std::vector<std::string> on_error = paper_gains;
  on_error.insert(on_error.end(), {"--derivative-on", "error"});
  const nlohmann::json error = nlohmann::json::parse(Cli(on_error).out);
  EXPECT_EQ(measured["derivative_on"], "measurement");
  EXPECT_NEAR(measured["step"]["overshoot_pct"].get<double>(), 16.3, 0.1);
  EXPECT_NEAR(error["step"]["overshoot_pct"].get<double>(), 34.9, 0.1);
  EXPECT_EQ(Cli({"autopilot", "analyze", "--kp", "1", "--ki", "1", "--kd", "1", "--derivative-on", "rate"}).code, 2);
  EXPECT_EQ(Cli({"autopilot", "analyze", "--kp", "1"}).code, 2);                                // gains missing
  EXPECT_EQ(Cli({"autopilot", "analyze", "--kp", "1", "--ki", "nan", "--kd", "1"}).code, 2);    // not finite
  EXPECT_EQ(Cli({"autopilot", "analyze", "--design", "2", "--num", "1,x"}).code, 2);
}

TEST(Cli, AutopilotAnalyzeRefusesLoopsDoublePrecisionCannotCarry) {
  // Gains of 1e300 once printed closed-loop poles of exactly 0 (the small ones lost to a polynomial
  // spanning 300 decades) and --design 1e300,0.7 printed NaN gains and poles: both exit 2 now, naming
  // the flags. Gains of 1e6 are analysed (their poles are placed to round-off), but their step is
  // not simulated: its poles run from 0.1 to 6e5 rad/s.
  for (const std::vector<std::string>& gains :
       {std::vector<std::string>{"--kp", "1e300", "--ki", "1", "--kd", "1"}, {"--kp", "2", "--ki", "0.2", "--kd", "1e18"}}) {
    std::vector<std::string> args{"autopilot", "analyze"};
    args.insert(args.end(), gains.begin(), gains.end());
    const Result r = Cli(args);
    EXPECT_EQ(r.code, 2) << gains[1] << gains[5];
    EXPECT_NE(r.err.find("--kp/--ki/--kd"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos);
  }
  const Result design = Cli({"autopilot", "analyze", "--design", "1e300,0.7"});
  EXPECT_EQ(design.code, 2);
  EXPECT_NE(design.err.find("--design"), std::string::npos) << design.err;
  const Result stiff = Cli({"autopilot", "analyze", "--kp", "1e6", "--ki", "1e5", "--kd", "1e5", "--json"});
  ASSERT_EQ(stiff.code, 0) << stiff.err;
  const nlohmann::json j = nlohmann::json::parse(stiff.out);
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_TRUE(j["step"].is_null());
}

TEST(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(Cli({}).code, 2);
  EXPECT_EQ(Cli({"run"}).code, 2);
  EXPECT_EQ(Cli({"fly", "x"}).code, 2);
  EXPECT_EQ(Cli({"run", testing::SourcePath("scenarios/swath_roll_decay.yaml"), "--dt", "-1"}).code, 2);
  EXPECT_EQ(Cli({"--help"}).code, 0);
}

TEST(Cli, ManoeuvreJsonHasTheContractKeys) {
  const fs::path dir = TempDir("manoeuvre");
  const Result r = Cli({"manoeuvre", "step", testing::SourcePath("scenarios/swath_zigzag.yaml"), "--duration", "20", "-o",
                        dir.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"K", "T", "T1", "T2", "T3"}) EXPECT_TRUE(j["nomoto"].contains(key)) << key;
  EXPECT_TRUE(fs::exists(dir / "manoeuvre.json"));
  EXPECT_TRUE(fs::exists(dir / "log_1.csv"));
  EXPECT_EQ(Cli({"manoeuvre", "spin", testing::SourcePath("scenarios/swath_zigzag.yaml")}).code, 2);
  EXPECT_EQ(Cli({"manoeuvre", "zigzag", testing::SourcePath("scenarios/swath_roll_decay.yaml")}).code, 2);  // no autopilot
}

TEST(Cli, MissionRunAddsTheMissionToTheSummary) {
  const fs::path dir = TempDir("mission");
  ASSERT_EQ(Cli({"run", testing::SourcePath("scenarios/swath_sungai_pasu_mission.yaml"), "-o", dir.string(), "-q",
                 "--duration", "60"}).code, 0);
  const auto j = ReadJson(dir / "summary.json");
  const auto& w = j["mission"]["waypoints"].at(0);
  for (const char* key : {"reached", "time_s", "closest_approach_m"}) EXPECT_TRUE(w.contains(key)) << key;
  EXPECT_TRUE(w["reached"].get<bool>());
}

TEST(Cli, FramesPlotsAndRenderAgainFromTheLog) {
  const fs::path dir = TempDir("frames");
  const std::string scenario = testing::SourcePath("scenarios/swath_roll_decay.yaml");
  const Result r = Cli({"run", scenario, "-o", dir.string(), "-q", "--duration", "8", "--frames", "--fps", "1", "--width",
                        "320", "--height", "240", "--camera", "bow"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "frames" / "000000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "000008.png"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "motions.png"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "decay.png"));
  const Result again = Cli({"render", dir.string(), "--camera", "top", "--width", "160", "--height", "120", "--fps", "1",
                            "-o", (dir / "top").string()});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(fs::exists(dir / "top" / "000002.png"));
}

TEST(Cli, BadRenderRequestsExitWith2AndWriteNothing) {
  const std::string scenario = testing::SourcePath("scenarios/swath_roll_decay.yaml");
  for (const std::vector<std::string>& flags : {std::vector<std::string>{"--camera", "drone"},
                                                 std::vector<std::string>{"--width", "0"},
                                                 std::vector<std::string>{"--height", "100000"}}) {
    const fs::path dir = TempDir("bad_render");
    fs::remove_all(dir);
    std::vector<std::string> args = {"run", scenario, "-o", dir.string(), "--frames"};
    args.insert(args.end(), flags.begin(), flags.end());
    const Result r = Cli(args);
    EXPECT_EQ(r.code, 2) << flags[0];
    EXPECT_FALSE(fs::exists(dir)) << flags[0];
  }
  EXPECT_EQ(Cli({"render", TempDir("not_a_run").string()}).code, 2);
}

TEST(Cli, WithoutOSMesaTheResultsAreStillWritten) {
  const fs::path dir = TempDir("no_osmesa");
  setenv("VESSELSIM_OSMESA_DISABLE", "1", 1);
  const Result r = Cli({"run", testing::SourcePath("scenarios/swath_roll_decay.yaml"), "-o", dir.string(), "-q",
                        "--duration", "2", "--frames", "--no-plots"});
  unsetenv("VESSELSIM_OSMESA_DISABLE");
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("OSMesa"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "log.csv"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

TEST(Cli, AutopilotAnalyzeDrawsItsPlots) {
  const fs::path dir = TempDir("analyze_plots");
  const Result r = Cli({"autopilot", "analyze", "--design", "2,0.8", "--plots", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"root_locus.png", "step.png", "bode.png"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
}

TEST(Cli, WqiKeepsItsContract) {
  const Result r = Cli({"wqi", "--do", "90", "--bod", "1", "--cod", "5", "--an", "0.05", "--ss", "10", "--ph", "7.2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["wqi"].get<double>(), 95.147, 1e-3);
  EXPECT_EQ(j["class"], "I");
  EXPECT_EQ(j["status"], "clean");
  for (const char* k : {"do", "bod", "cod", "an", "ss", "ph"}) EXPECT_TRUE(j["subindices"].contains(k)) << k;
  EXPECT_EQ(Cli({"wqi", "--do", "90", "--bod", "1", "--cod", "5", "--an", "0.05", "--ss", "10", "--ph", "14.5"}).code, 2);
  EXPECT_EQ(Cli({"wqi", "--do", "90", "--bod", "1", "--cod", "-5", "--an", "0.05", "--ss", "10", "--ph", "7"}).code, 2);
}

TEST(Cli, AFieldDayWritesSamplesAndShoreLogsThatWqiReads) {
  const fs::path dir = TempDir("field_day");
  ASSERT_EQ(Cli({"run", testing::SourcePath("scenarios/swath_sungai_pasu_field_day.yaml"), "-o", dir.string(), "-q",
                 "--no-plots"}).code, 0);
  for (const char* f : {"samples.csv", "shore.csv", "nmea.txt"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const Result r = Cli({"wqi", "--samples", (dir / "samples.csv").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["samples"].size(), 3u);
  const auto summary = ReadJson(dir / "summary.json");
  EXPECT_NEAR(j["samples"][0]["wqi"].get<double>(), summary["water_quality"]["samples"][0]["wqi"].get<double>(), 1e-6);
}

TEST(Cli, RunPrintsTheAutopilotsHeadlineFigures) {
  const fs::path dir = TempDir("heading_step");
  const Result r = Cli({"run", testing::SourcePath("scenarios/swath_heading_step.yaml"), "-o", dir.string(), "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("heading step to 30 deg at 10 s: overshoot"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(linear prediction"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace vesselsim::app
