// `vesselsim run` as a run you can trust (issue #11): interrupted runs write what they measured, a run
// folder is one consistent set (staged, published whole, locked, listed with SHA-256 in summary.json),
// and an output folder that cannot be written is refused before the simulation.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/scenario_fixtures.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunBinary;

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("run_" + name); }

// The roll decay of the box, long enough (an hour simulated) that no test waits for its end.
std::string LongScenario(const fs::path& dir) {
  const fs::path path = dir / "long.yaml";
  std::ofstream(path) << testing::BoxScenario("{roll_deg: 5}", 0.002, 3600);
  return path.string();
}

using testing::ReadJson;

// The binary started in the background, its output to files; waited for with Wait.
struct Background {
  pid_t pid = -1;
  fs::path out, err;
};

Background Start(const std::vector<std::string>& args, const fs::path& dir) {
  Background b{-1, dir / "bg.out", dir / "bg.err"};
  std::vector<std::string> argv = {VESSELSIM_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  b.pid = ::fork();
  if (b.pid == 0) {
    const int out = ::open(b.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), err = ::open(b.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> c;
    for (std::string& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    ::execv(c[0], c.data());
    ::_exit(127);
  }
  return b;
}

int Wait(const Background& b) {
  int status = 0;
  ::waitpid(b.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Entries of `parent` whose name starts with `prefix`.
std::vector<std::string> EntriesStartingWith(const fs::path& parent, const std::string& prefix) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(parent)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path().filename().string());
  }
  return found;
}

// Until the run's staging folder exists: the simulation starts right after it is made.
bool WaitForStaging(const fs::path& parent, const std::string& name) {
  for (int i = 0; i < 600; ++i) {
    if (!EntriesStartingWith(parent, "." + name + ".staging.").empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

std::vector<std::vector<double>> LogRows(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// A signal ends the run at its next step; what it measured is written and says so.
void ExpectInterruptedBy(int signal, const std::string& name, int expected_code) {
  const fs::path dir = TempDir("interrupted_" + name);
  const Background run = Start({"run", LongScenario(dir), "-o", (dir / "out").string(), "--no-plots"}, dir);
  ASSERT_TRUE(WaitForStaging(dir, "out"));
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(run.pid, signal);
  EXPECT_EQ(Wait(run), expected_code) << testing::ReadText(run.err.string());
  EXPECT_NE(testing::ReadText(run.err.string()).find("interrupted by " + name), std::string::npos);
  const nlohmann::json s = ReadJson(dir / "out" / "summary.json");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_NE(s["reason"].get<std::string>().find(name), std::string::npos);
  const double t = s["sim_time_s"].get<double>();
  EXPECT_GT(t, 0.05);
  EXPECT_LT(t, 3600.0);
  // log.csv holds the rows up to the interruption: one every 0.01 s from 0 to the last logged step.
  const auto rows = LogRows(dir / "out" / "log.csv");
  ASSERT_GE(rows.size(), 5u);
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_NEAR(rows.back()[0], t, 0.01 + 1e-9);
  EXPECT_NEAR(rows[rows.size() - 1][0] - rows[rows.size() - 2][0], 0.01, 1e-9);
  EXPECT_TRUE(EntriesStartingWith(dir, ".out.staging.").empty());
}

TEST(RunCommand, SigintEndsTheRunWithWhatItMeasuredAndExit130) { ExpectInterruptedBy(SIGINT, "SIGINT", 130); }

TEST(RunCommand, SigtermEndsTheRunWithWhatItMeasuredAndExit143) { ExpectInterruptedBy(SIGTERM, "SIGTERM", 143); }

// Every file but summary.json is listed with the size and the SHA-256 that sha256sum gives; nothing
// else is in the folder, and each run has its own id.
TEST(RunCommand, SummaryListsEveryOtherFileWithItsSizeAndSha256) {
  const fs::path dir = TempDir("manifest"), out = dir / "out";
  const std::string scenario = testing::SourcePath("scenarios/swath_roll_decay.yaml");
  const CliResult r = RunBinary({"run", scenario, "-o", out.string(), "-q", "--duration", "4"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = ReadJson(out / "summary.json");
  ASSERT_TRUE(s.contains("files"));
  std::size_t on_disk = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file() || e.path().filename() == "summary.json") continue;
    ++on_disk;
    const std::string name = fs::relative(e.path(), out).generic_string();
    ASSERT_TRUE(s["files"].contains(name)) << name;
    EXPECT_EQ(s["files"][name]["size_bytes"].get<std::uintmax_t>(), fs::file_size(e.path())) << name;
    const fs::path sum = dir / "sum.txt";
    ASSERT_EQ(std::system(("sha256sum '" + e.path().string() + "' > '" + sum.string() + "'").c_str()), 0);
    EXPECT_EQ(s["files"][name]["sha256"].get<std::string>(), testing::ReadText(sum.string()).substr(0, 64)) << name;
  }
  EXPECT_EQ(s["files"].size(), on_disk);
  EXPECT_TRUE(s["files"].contains("log.csv"));
  EXPECT_TRUE(s["files"].contains("plots/motions.png"));
  ASSERT_EQ(RunBinary({"run", scenario, "-o", out.string(), "-q", "--duration", "2", "--no-plots"}).code, 0);
  const nlohmann::json again = ReadJson(out / "summary.json");
  EXPECT_NE(again["run_id"], s["run_id"]);
  // The second run replaced the first whole: its plots went with it.
  EXPECT_FALSE(fs::exists(out / "plots"));
  EXPECT_EQ(again["files"].size(), 1u);
  for (const std::string& left : EntriesStartingWith(dir, ".out.")) EXPECT_EQ(left, ".out.lock");
}

TEST(RunCommand, TheSummarySaysWhichWaveModelTheRunUsedAndHowFarOffItIs) {
  // Issue 13's contract: method, stations, estimated_error; with the levels of detail and the errors
  // measured against the exact evaluation when the scenario was compiled, and the force and moment
  // errors estimated when the levels were chosen. Tp 2 s chop on the SWATH: levels of detail, the
  // longest components on 4 stations (tests/sim/model_compiler_test.cpp), their expansions reused.
  const fs::path out = TempDir("wave_model") / "out";
  const CliResult r = RunBinary({"run", testing::SourcePath("scenarios/swath_jonswap.yaml"), "-o", out.string(), "-q",
                                 "--duration", "2", "--no-plots", "--set", "environment.waves.hs_m=0.1", "--set",
                                 "environment.waves.tp_s=2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json w = ReadJson(out / "summary.json")["wave_model"];
  EXPECT_EQ(w["method"], "stations");
  int stations = 0, components = 0;
  for (const auto& level : w["levels"]) {
    stations += level["stations"].get<int>();
    components += level["components"].get<int>();
  }
  EXPECT_EQ(w["stations"].get<int>(), stations);
  EXPECT_EQ(components, 64);
  EXPECT_EQ(w["levels"][0]["stations"], 4);
  EXPECT_LE(w["estimated_error"].get<double>(), w["tolerance_m"].get<double>());
  for (const char* key : {"force_error", "moment_error"}) {
    EXPECT_GT(w[key].get<double>(), 0.0) << key;
    EXPECT_LT(w[key].get<double>(), 0.1) << key;
  }
  EXPECT_DOUBLE_EQ(w["wrench_tolerance"].get<double>(), 0.02);
  for (const char* key : {"estimated_force_error", "estimated_moment_error"}) {
    EXPECT_GT(w[key].get<double>(), 0.0) << key;
    EXPECT_LE(w[key].get<double>(), w["wrench_tolerance"].get<double>()) << key;
  }
  // The stations' expansions reused over a lattice and intervals of time (hull_pressure.hpp).
  EXPECT_GT(w.at("reuse_lattice_m").get<double>(), 0.0);
  EXPECT_GT(w.at("reuse_interval_s").get<double>(), 0.0);
  // Against the hull subdivided once (Tp 2 s's shortest waves on 5 cm facets, sim/model_compiler.cpp):
  // the exact evaluation's own error is small beside the model's (0.1 % / 0.2 % against 0.6 % / 1.6 %).
  EXPECT_EQ(w.at("resolving_subdivisions").get<int>(), 1);
  for (const char* key : {"force", "moment"}) {
    const std::string resolved = std::string("resolved_") + key + "_error", mesh = std::string("mesh_") + key + "_error";
    EXPECT_GT(w.at(resolved).get<double>(), 0.0) << key;
    EXPECT_LT(w.at(resolved).get<double>(), 0.03) << key;  // 1.5 x the 2 %, as the compiler's tests
    EXPECT_GT(w.at(mesh).get<double>(), 0.0) << key;
    EXPECT_LT(w.at(mesh).get<double>(), 0.5 * w.at(std::string(key) + "_error").get<double>()) << key;
  }
}

// A second run into a folder that a live run holds is refused, before it simulates anything.
TEST(RunCommand, ASecondRunIntoAFolderALiveRunHoldsIsRefused) {
  const fs::path dir = TempDir("locked");
  const std::string scenario = LongScenario(dir);
  const Background first = Start({"run", scenario, "-o", (dir / "out").string(), "--no-plots"}, dir);
  ASSERT_TRUE(WaitForStaging(dir, "out"));
  const CliResult second = RunBinary({"run", scenario, "-o", (dir / "out").string(), "-q"});
  EXPECT_EQ(second.code, 2);
  EXPECT_NE(second.err.find("a live run (pid " + std::to_string(first.pid) + ") holds it"), std::string::npos) << second.err;
  ::kill(first.pid, SIGINT);
  EXPECT_EQ(Wait(first), 130);
  EXPECT_EQ(ReadJson(dir / "out" / "summary.json")["status"], "interrupted");
}

// A staging folder of a run whose process is gone (kill -9) is removed by the next run into that
// folder; a live process's is left alone.
TEST(RunCommand, StagingFoldersOfDeadRunsAreRemoved) {
  const fs::path dir = TempDir("stale");
  pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);  // reaped: its pid is no process's now
  const fs::path stale = dir / (".out.staging." + std::to_string(dead) + ".0.deadbeef");
  const fs::path live = dir / (".out.staging." + std::to_string(::getpid()) + ".0.cafe");
  fs::create_directories(stale);
  fs::create_directories(live);
  std::ofstream(stale / "log.csv") << "t_s\n0\n";
  const CliResult r = RunBinary({"run", testing::SourcePath("scenarios/swath_roll_decay.yaml"), "-o", (dir / "out").string(),
                                 "-q", "--duration", "1", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
}

// Folders a run cannot or must not fill are refused with the path and the cause, exit 2, at once (the
// scenario simulates an hour: a refusal after the simulation would time the test out).
TEST(RunCommand, AnOutputFolderThatCannotBeUsedIsRefusedBeforeTheSimulation) {
  const fs::path dir = TempDir("refused");
  const std::string scenario = LongScenario(dir);
  std::ofstream(dir / "a_file") << "x\n";
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "\\chapter{}\n";
  const struct {
    fs::path output;
    const char* says;
  } cases[] = {{dir / "a_file", "a file, not a folder"}, {dir / "a_file" / "out", "a file, not a folder"}, {dir / "mine", "no summary.json"}};
  for (const auto& c : cases) {
    const CliResult r = RunBinary({"run", scenario, "-o", c.output.string(), "-q"});
    EXPECT_EQ(r.code, 2) << c.output;
    EXPECT_NE(r.err.find(c.output.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::exists(dir / "mine" / "thesis.tex"));
  EXPECT_EQ(testing::ReadText((dir / "a_file").string()), "x\n");
}

// A mounted file system for one test, unmounted when it goes; skipped where this user cannot mount.
struct Mount {
  fs::path at;
  bool mounted = false;
  Mount(const fs::path& dir, const char* options) : at(dir) {
    fs::create_directories(at);
    mounted = ::mount("tmpfs", at.c_str(), "tmpfs", 0, options) == 0;
  }
  ~Mount() {
    if (mounted) ::umount(at.c_str());
  }
};

TEST(RunCommand, AReadOnlyFolderIsRefusedBeforeTheSimulation) {
  const fs::path dir = TempDir("read_only");
  const std::string scenario = LongScenario(dir);
  const Mount ro(dir / "ro", "size=64k");
  if (!ro.mounted || ::mount("tmpfs", ro.at.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a read-only tmpfs here (not root)";
  }
  const CliResult r = RunBinary({"run", scenario, "-o", (ro.at / "out").string(), "-q"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find((ro.at / "out").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
}

// On a full disk the run says which file and why, exits 5 and publishes nothing (no folder that looks
// whole), and leaves no staging folder behind.
TEST(RunCommand, AFullDiskIsReportedAndNothingIsPublished) {
  const fs::path dir = TempDir("full");
  const Mount small(dir / "small", "size=200k");
  if (!small.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (not root)";
  const CliResult r = RunBinary({"run", testing::SourcePath("scenarios/swath_roll_decay.yaml"), "-o", (small.at / "out").string(),
                                 "-q", "--duration", "10", "--no-plots"});  // a log of about 1 MB
  EXPECT_EQ(r.code, 5);
  EXPECT_NE(r.err.find("log.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(small.at / "out"));
  EXPECT_TRUE(EntriesStartingWith(small.at, ".out.staging.").empty());
}

// ffmpeg stand-ins on the PATH: one that makes the file it is asked for, one that fails.
fs::path FakeFfmpeg(const fs::path& dir, bool works) {
  const fs::path bin = dir / (works ? "ffmpeg_ok" : "ffmpeg_fails");
  fs::create_directories(bin);
  std::ofstream(bin / "ffmpeg") << (works ? "#!/bin/sh\nfor last; do :; done\necho video > \"$last\"\n" : "#!/bin/sh\nexit 1\n");
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  return bin;
}

CliResult WithPath(const fs::path& bin, const std::vector<std::string>& args) {
  const std::string path = ::getenv("PATH");
  ::setenv("PATH", (bin.string() + ":" + path).c_str(), 1);
  CliResult r = RunBinary(args);
  ::setenv("PATH", path.c_str(), 1);
  return r;
}

// A re-render writes run_<camera>.mp4 beside the run's own run.mp4, never over it; a failed ffmpeg is
// a pictures failure (exit 4), not a success.
TEST(RunCommand, VideosOfReRendersKeepTheirOwnNamesAndFfmpegFailuresExit4) {
  const fs::path dir = TempDir("video"), out = dir / "out";
  const std::vector<std::string> run = {"run", testing::SourcePath("scenarios/swath_roll_decay.yaml"), "-o", out.string(), "-q",
                                        "--duration", "2", "--frames", "--fps", "1", "--width", "64", "--height", "48", "--no-plots"};
  const CliResult made = WithPath(FakeFfmpeg(dir, true), run);
  ASSERT_EQ(made.code, 0) << made.err;
  ASSERT_TRUE(fs::exists(out / "run.mp4"));
  const std::string own = testing::ReadText((out / "run.mp4").string());
  const nlohmann::json s = ReadJson(out / "summary.json");
  EXPECT_TRUE(s["files"].contains("run.mp4"));
  EXPECT_TRUE(s["files"].contains("frames/000002.png"));
  const CliResult side = WithPath(FakeFfmpeg(dir, true), {"render", out.string(), "--camera", "side", "--width", "64",
                                                          "--height", "48", "--fps", "1"});
  ASSERT_EQ(side.code, 0) << side.err;
  EXPECT_TRUE(fs::exists(out / "run_side.mp4"));
  EXPECT_EQ(testing::ReadText((out / "run.mp4").string()), own);
  const CliResult failed = WithPath(FakeFfmpeg(dir, false), run);
  EXPECT_EQ(failed.code, 4);
  EXPECT_NE(failed.err.find("ffmpeg failed"), std::string::npos) << failed.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}


// simulation.stop: mission_done ends a mission run once the boat is home, long before its duration.
TEST(RunCommand, AMissionRunStopsWhenTheMissionIsDone) {
  const fs::path dir = TempDir("mission_done");
  const CliResult r = RunBinary({"run", testing::SourcePath("scenarios/swath_sungai_pasu_mission.yaml"), "-o", (dir / "out").string(),
                                 "-q", "--no-plots", "--duration", "3000", "--set", "simulation.stop=mission_done"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = ReadJson(dir / "out" / "summary.json");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["ended_by"], "mission_done");
  EXPECT_LT(s["sim_time_s"].get<double>(), 3000.0);
  const auto rows = LogRows(dir / "out" / "log.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_NEAR(rows.back()[0], s["sim_time_s"].get<double>(), 1e-9);  // the last state is logged
  const CliResult bad = RunBinary({"run", testing::SourcePath("scenarios/swath_roll_decay.yaml"), "-o", (dir / "bad").string(),
                                   "-q", "--set", "simulation.stop=mission_done"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("simulation.stop"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
}


// The progress line: drawn on a terminal (script(1) gives the run one), never into a file or with -q.
TEST(RunCommand, TheProgressLineIsDrawnOnATerminalOnly) {
  const fs::path dir = TempDir("progress");
  const std::string scenario = testing::SourcePath("scenarios/swath_roll_decay.yaml");
  const auto on_terminal = [&](const std::vector<std::string>& flags) {
    std::vector<std::string> args = {"run", scenario, "-o", (dir / "out").string(), "--duration", "5", "--no-plots"};
    args.insert(args.end(), flags.begin(), flags.end());
    return testing::RunOnTerminal(args, dir / "typescript.txt");
  };
  const std::string shown = on_terminal({});
  EXPECT_NE(shown.find("\r  run: t "), std::string::npos) << shown;
  EXPECT_NE(shown.find("of 5.0 s ("), std::string::npos) << shown;
  EXPECT_NE(shown.find("x real time"), std::string::npos) << shown;
  EXPECT_NE(shown.find("ETA "), std::string::npos) << shown;
  EXPECT_EQ(on_terminal({"-q"}).find("run: t "), std::string::npos);
  const CliResult to_a_file = RunBinary({"run", scenario, "-o", (dir / "out").string(), "--duration", "5", "--no-plots"});
  ASSERT_EQ(to_a_file.code, 0) << to_a_file.err;
  EXPECT_EQ(to_a_file.err.find('\r'), std::string::npos) << to_a_file.err;
}

}  // namespace
}  // namespace vesselsim::app
