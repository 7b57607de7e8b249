// The default SWATH in river chop (issue 13): JONSWAP Hs 0.1 m, Tp 1.0 / 1.5 / 2.0 s with 64
// components, and Tp 3 s with 64 and 256, cos-2s spreading s = 4, 500 Hz. Beside each speed, the error
// of the pressure wrench the run uses against the exact evaluation at every vertex
// (HullPressureIntegrator::PressureWrenchReference) on the states the run passes through: RMS of the
// difference over RMS of the exact wrench's fluctuation, force and moment. Counters: real_time_factor
// (simulated seconds per CPU second), force_error and moment_error (fractions), wave_points (wave
// expansions per step, averaged).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "vesselsim/sim/model.hpp"
#include "vesselsim/sim/simulator.hpp"

namespace {

using namespace vesselsim;

std::shared_ptr<const sim::Model> ChopModel(double tp, int components) {
  const auto set = [](const std::string& key, const std::string& value) {
    return scenario::Override{key, value, {"chop_bench", 0, 0, key}};
  };
  return sim::Compile(scenario::LoadScenario(VESSELSIM_SOURCE_DIR "/scenarios/swath_jonswap.yaml",
                                             {set("environment.waves.hs_m", "0.1"),
                                              set("environment.waves.tp_s", std::to_string(tp)),
                                              set("environment.waves.components", std::to_string(components))}));
}

struct WrenchError {
  double force = 0, moment = 0;
};

// Every 50th step over 10 s after the ramp: the run's wrench and the exact one on the same state.
WrenchError MeasureError(const sim::Model& m, sim::Simulator& simulator, sim::State& s) {
  std::vector<hydro::Wrench> fast, exact;
  for (int i = 0; i < 5000; ++i) {
    simulator.Step(s);
    if (i % 50 != 0) continue;
    fast.push_back(m.pressure->PressureWrench(s.pose(), m.rho * m.g, *m.waves, s.t));
    exact.push_back(m.pressure->PressureWrenchReference(s.pose(), m.rho * m.g, *m.waves, s.t));
  }
  hydro::Vec3 mean_f = hydro::Vec3::Zero(), mean_m = hydro::Vec3::Zero();
  for (const auto& w : exact) {
    mean_f += w.force_B / exact.size();
    mean_m += w.torque_B / exact.size();
  }
  double df = 0, dm = 0, vf = 0, vm = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    df += (fast[i].force_B - exact[i].force_B).squaredNorm();
    dm += (fast[i].torque_B - exact[i].torque_B).squaredNorm();
    vf += (exact[i].force_B - mean_f).squaredNorm();
    vm += (exact[i].torque_B - mean_m).squaredNorm();
  }
  return {std::sqrt(df / vf), std::sqrt(dm / vm)};
}

void BM_Chop(benchmark::State& bench) {
  const double tp = static_cast<double>(bench.range(0)) / 10.0;
  const auto model = ChopModel(tp, static_cast<int>(bench.range(1)));
  sim::Simulator simulator(model);
  sim::State s = simulator.InitialState();
  for (int i = 0; i < 5000; ++i) simulator.Step(s);  // past the 10 s ramp
  const WrenchError error = MeasureError(*model, simulator, s);
  const sim::State start = s;
  std::int64_t steps = 0;
  hydro::PressureStats stats;
  double points = 0;
  for (auto _ : bench) {
    simulator.Step(s);
    if (s.t > start.t + 100.0) s = start;
    ++steps;
  }
  for (int i = 0; i < 100; ++i) {
    model->pressure->PressureWrench(s.pose(), model->rho * model->g, *model->waves, s.t, &stats);
    points += static_cast<double>(stats.wave_expansions + stats.wave_points) / 100.0;
  }
  bench.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(steps) * model->dt, benchmark::Counter::kIsRate);
  bench.counters["force_error"] = error.force;
  bench.counters["moment_error"] = error.moment;
  bench.counters["wave_points"] = points;
}
BENCHMARK(BM_Chop)
    ->ArgNames({"tp_ds", "components"})
    ->Args({10, 64})
    ->Args({15, 64})
    ->Args({20, 64})
    ->Args({30, 64})
    ->Args({30, 256})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
