// Firmware in the loop (issue #14): the Sungai Pasu mission flown by the boat's Arduino Mega sketch on
// the emulated ATmega2560 (scenarios/swath_firmware_mission.yaml). Prints the real-time factor of the
// whole run, where the time goes (the MCU's share of the wall time, the emulated clock rate the
// MCU part runs at), and the same for the sketch built without its idle sleep between ticks (a copy
// of firmware/paper_autopilot with `sleep_mode();` removed): busy-polling millis() and Serial1, which
// simavr must emulate instruction by instruction instead of jumping to the next interrupt.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "vesselsim/record/run.hpp"
#include "vesselsim/sim/firmware_board.hpp"
#include "vesselsim/sim/model.hpp"

namespace {

using namespace vesselsim;
namespace fs = std::filesystem;

// The shipped sketch copied without its sleep (the busy-polling variant), in the temporary folder.
std::string BusyPollingSketch() {
  const fs::path src = VESSELSIM_SOURCE_DIR "/firmware/paper_autopilot", dst = fs::temp_directory_path() / "paper_autopilot_busy";
  fs::create_directories(dst);
  fs::copy_file(src / "autopilot_config.h", dst / "autopilot_config.h", fs::copy_options::overwrite_existing);
  std::ifstream in(src / "paper_autopilot.ino");
  std::stringstream text;
  text << in.rdbuf();
  std::string ino = text.str();
  const std::string sleep = "  sleep_mode();\n";
  ino.replace(ino.find(sleep), sleep.size(), "");
  std::ofstream(dst / "paper_autopilot_busy.ino") << ino;
  return dst.string();
}

void RunMission(benchmark::State& bench, const std::vector<scenario::Override>& overrides) {
  const auto model = sim::Compile(scenario::LoadScenario(VESSELSIM_SOURCE_DIR "/scenarios/swath_firmware_mission.yaml", overrides));
  double simulated = 0, wall = 0, mcu = 0, cycles = 0;
  for (auto _ : bench) {
    const record::RunResult r = record::Run(model);
    simulated += r.final_state.t;
    wall += r.wall_time_s;
    mcu += r.final_state.firmware->wall_time_s;
    cycles += static_cast<double>(sim::Stats(*r.final_state.firmware).cycles);
  }
  bench.counters["real_time_factor"] = simulated / wall;
  bench.counters["mcu_share_of_wall"] = mcu / wall;
  bench.counters["emulated_MHz_in_mcu"] = cycles / mcu / 1e6;
}

void BM_FirmwareMission(benchmark::State& bench) { RunMission(bench, {}); }
BENCHMARK(BM_FirmwareMission)->Unit(benchmark::kSecond)->Iterations(1);

void BM_FirmwareMissionBusyPolling(benchmark::State& bench) {
  RunMission(bench, {{"autopilot.firmware", BusyPollingSketch(), {}}, {"simulation.duration_s", "100", {}}});
}
BENCHMARK(BM_FirmwareMissionBusyPolling)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
