// The default SWATH in river chop (issue 13): JONSWAP Hs 0.1 m, Tp 1.0 / 1.5 / 2.0 s with 64
// components, and Tp 3 s with 64 and 256, cos-2s spreading s = 4, 500 Hz. Beside each speed, the error
// of the pressure wrench the run uses against the exact evaluation at every vertex
// (HullPressureIntegrator::PressureWrenchReference) on the states the run passes through: RMS of the
// difference over RMS of the exact wrench's fluctuation, force and moment. Counters: real_time_factor
// (simulated seconds per CPU second), force_error and moment_error (fractions), resolved_force_error
// and resolved_moment_error (against the evaluation on the subdivided hull, MeasureError),
// mesh_force_error and mesh_moment_error (the exact evaluation's own against it), wave_points (wave
// expansions or vertices per step, averaged) and fresh_expansions (of the expansions, those summed
// afresh rather than reused, HullPressureIntegrator::SetReuse).
//
// `vesselsim_bench_chop --scaling=DIR` instead writes how the cost grows (issue 13): the real-time
// factor against the number of components (16 to 1,024), against the hull's triangles (about 1k to
// 68k, the SWATH meshed finer) and against the peak period, as DIR/scaling.md and DIR/scaling.png.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "vesselsim/render/plot.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/sim/simulator.hpp"

namespace {

using namespace vesselsim;

std::shared_ptr<const sim::Model> ChopModel(double tp, int components, std::vector<scenario::Override> more = {}) {
  const auto set = [](const std::string& key, const std::string& value) {
    return scenario::Override{key, value, {"chop_bench", 0, 0, key}};
  };
  more.push_back(set("environment.waves.hs_m", "0.1"));
  more.push_back(set("environment.waves.tp_s", std::to_string(tp)));
  more.push_back(set("environment.waves.components", std::to_string(components)));
  return sim::Compile(scenario::LoadScenario(VESSELSIM_SOURCE_DIR "/scenarios/swath_jonswap.yaml", more));
}

// The exact evaluation at every vertex interpolates the head linearly between vertices, so on waves
// short for the facets it is itself off the Froude-Krylov wrench of the hull's surface by about
// sum a (k l)^2 / 8 (l the edge). The resolved evaluation is the same on the hull subdivided three
// times (hydro::Subdivided: the same facets, each in 64, edges an eighth), where that error is 1/64th.
// Tp 1 s chop, on 100 states of a run (a probe, each error over the waves' own part of the wrench):
// the exact evaluation on the default mesh is 1.36 % / 1.92 % (force / moment) off once-subdivided,
// 1.66 % / 2.31 % twice and 1.75 % / 2.43 % three times; converging as the edge squared, three leave
// about 0.03 % of it.
constexpr int kResolvingSubdivisions = 3;

struct ChopErrors {
  hydro::WrenchError exact;     // the run's wrench against the exact evaluation (the goal's measure)
  hydro::WrenchError resolved;  // the run's wrench against the resolved evaluation
  hydro::WrenchError mesh;      // the exact evaluation itself against the resolved one
};

// Every 50th step over 10 s after the ramp: the run's wrench and the exact and resolved ones on the
// same state.
ChopErrors MeasureError(const sim::Model& m, sim::Simulator& simulator, sim::State& s) {
  const hydro::HullPressureIntegrator resolving(hydro::Subdivided(m.hull_B, kResolvingSubdivisions),
                                                hydro::HullPressureIntegrator::kPerVertex);
  std::vector<hydro::Wrench> fast, exact, resolved;
  for (int i = 0; i < 5000; ++i) {
    simulator.Step(s);
    if (i % 50 != 0) continue;
    fast.push_back(m.pressure->PressureWrench(s.pose(), m.rho * m.g, *m.waves, s.t));
    exact.push_back(m.pressure->PressureWrenchReference(s.pose(), m.rho * m.g, *m.waves, s.t));
    resolved.push_back(resolving.PressureWrench(s.pose(), m.rho * m.g, *m.waves, s.t));
  }
  return {hydro::RelativeRmsError(fast, exact, exact), hydro::RelativeRmsError(fast, resolved, resolved),
          hydro::RelativeRmsError(exact, resolved, resolved)};
}

void BM_Chop(benchmark::State& bench) {
  const double tp = static_cast<double>(bench.range(0)) / 10.0;
  const auto model = ChopModel(tp, static_cast<int>(bench.range(1)));
  sim::Simulator simulator(model);
  sim::State s = simulator.InitialState();
  for (int i = 0; i < 5000; ++i) simulator.Step(s);  // past the 10 s ramp
  const ChopErrors error = MeasureError(*model, simulator, s);
  const sim::State start = s;
  std::int64_t steps = 0;
  hydro::PressureStats stats;
  double points = 0, fresh = 0;
  for (auto _ : bench) {
    simulator.Step(s);
    // A boat that capsized stops stepping: its speed would be no speed at all.
    if (s.status != sim::RunStatus::kOk) {
      bench.SkipWithError(("the run ended early: " + s.reason).c_str());
      return;
    }
    if (s.t > start.t + 100.0) s = start;
    ++steps;
  }
  hydro::HullPressureIntegrator::Scratch scratch;  // as the simulator's, kept step to step
  for (int i = 0; i < 100; ++i) {
    simulator.Step(s);
    model->pressure->PressureWrench(s.pose(), model->rho * model->g, *model->waves, s.t, &stats, &scratch);
    points += static_cast<double>(stats.wave_expansions + stats.wave_points) / 100.0;
    fresh += static_cast<double>(stats.fresh_expansions) / 100.0;
  }
  bench.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(steps) * model->dt, benchmark::Counter::kIsRate);
  bench.counters["force_error"] = error.exact.force;
  bench.counters["moment_error"] = error.exact.moment;
  bench.counters["resolved_force_error"] = error.resolved.force;
  bench.counters["resolved_moment_error"] = error.resolved.moment;
  bench.counters["mesh_force_error"] = error.mesh.force;
  bench.counters["mesh_moment_error"] = error.mesh.moment;
  bench.counters["wave_points"] = points;
  bench.counters["fresh_expansions"] = fresh;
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

// Simulated seconds per CPU second over at least 0.5 s of CPU time, after the ramp's first second.
double RealTimeFactor(const std::shared_ptr<const sim::Model>& model) {
  sim::Simulator simulator(model);
  sim::State s = simulator.InitialState();
  for (int i = 0; i < 500; ++i) simulator.Step(s);
  const std::clock_t start = std::clock();
  int steps = 0;
  while (steps < 200 || std::clock() - start < CLOCKS_PER_SEC / 2) {
    simulator.Step(s);
    if (s.status != sim::RunStatus::kOk) {
      std::cerr << "vesselsim_bench_chop: the run ended early: " << s.reason << "\n";
      std::exit(3);
    }
    ++steps;
  }
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return steps * model->dt / cpu;
}

std::string Method(const sim::Model& m) {
  if (m.wave_method == "stations") return std::to_string(m.wave_stations) + " stations";
  return m.wave_method + " (" + std::to_string(m.wave_points) + ")";
}

int WriteScaling(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream md(dir / "scaling.md");
  md << "# River chop: how the cost grows (default SWATH, JONSWAP Hs 0.1 m, s = 4, 500 Hz)\n\n"
        "Real-time factor = simulated seconds per CPU second, one core.\n";
  std::vector<render::Panel> panels;
  const auto table = [&](const std::string& title, const std::string& x_name, const std::vector<std::string>& names,
                         const std::vector<double>& xs, const std::vector<std::vector<std::shared_ptr<const sim::Model>>>& runs,
                         const std::vector<std::string>& series_names) {
    md << "\n## " << title << "\n\n| " << x_name;
    for (const auto& n : series_names) md << " | " << n << " | method";
    md << " |\n|---";
    for (std::size_t i = 0; i < series_names.size(); ++i) md << "|---|---";
    md << "|\n";
    render::Panel panel(title, x_name, "real-time factor [-]");
    panel.log_y = true;
    std::vector<std::vector<double>> factors(series_names.size());
    for (std::size_t r = 0; r < xs.size(); ++r) {
      md << "| " << names[r];
      for (std::size_t k = 0; k < series_names.size(); ++k) {
        const double f = RealTimeFactor(runs[k][r]);
        factors[k].push_back(f);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.1fx", f);
        md << " | " << buf << " | " << Method(*runs[k][r]);
        std::cerr << title << ": " << names[r] << " " << series_names[k] << " " << buf << "\n";
      }
      md << " |\n";
    }
    for (std::size_t k = 0; k < series_names.size(); ++k) {
      panel.series.emplace_back(series_names[k], xs, factors[k], render::Series::Style::kLine, render::PlotColor(static_cast<int>(k)));
    }
    panel.series.emplace_back("100x (issue 13's goal at Tp 1-2 s)", std::vector<double>{xs.front(), xs.back()},
                              std::vector<double>{100.0, 100.0}, render::Series::Style::kDashed,
                              std::array<int, 3>{110, 110, 110});
    panel.y_range = std::array<double, 2>{0.0, 2.6};  // log10: 1x to 400x, the same on every panel
    panels.push_back(panel);
  };
  {
    const std::vector<int> counts{16, 32, 64, 128, 256, 512, 1024};
    std::vector<double> xs;
    std::vector<std::string> names;
    std::vector<std::vector<std::shared_ptr<const sim::Model>>> runs(2);
    for (int n : counts) {
      xs.push_back(n);
      names.push_back(std::to_string(n));
      runs[0].push_back(ChopModel(3.0, n));
      runs[1].push_back(ChopModel(2.0, n));
    }
    table("Against the number of components", "components", names, xs, runs, {"Tp 3 s", "Tp 2 s"});
    panels.back().log_x = true;
  }
  {
    const auto set = [](const std::string& key, const std::string& value) {
      return scenario::Override{key, value, {"chop_bench", 0, 0, key}};
    };
    const std::vector<std::pair<int, double>> meshes{{16, 0.1}, {24, 0.07}, {32, 0.05}, {64, 0.025}, {128, 0.0125}};
    std::vector<double> xs;
    std::vector<std::string> names;
    std::vector<std::vector<std::shared_ptr<const sim::Model>>> runs(2);
    for (const auto& [around, edge] : meshes) {
      const std::vector<scenario::Override> mesh{set("vessel.hull.mesh.around", std::to_string(around)),
                                                 set("vessel.hull.mesh.max_edge_m", std::to_string(edge))};
      runs[0].push_back(ChopModel(3.0, 64, mesh));
      runs[1].push_back(ChopModel(2.0, 64, mesh));
      const std::size_t triangles = runs[0].back()->hull_B.triangles.size();
      xs.push_back(static_cast<double>(triangles));
      names.push_back(std::to_string(triangles));
    }
    table("Against the hull's triangles (64 components)", "triangles", names, xs, runs, {"Tp 3 s", "Tp 2 s"});
    panels.back().log_x = true;
  }
  {
    const std::vector<double> periods{1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0};
    std::vector<std::string> names;
    std::vector<std::vector<std::shared_ptr<const sim::Model>>> runs(1);
    for (double tp : periods) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%.2f s", tp);
      names.push_back(buf);
      runs[0].push_back(ChopModel(tp, 64));
    }
    table("Against the peak period (64 components)", "Tp [s]", names, periods, runs, {"64 components"});
  }
  render::WritePlot((dir / "scaling.png").string(), panels, 1200, 1100);
  std::cout << "wrote " << (dir / "scaling.md").string() << " and " << (dir / "scaling.png").string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--scaling=", 0) == 0) return WriteScaling(arg.substr(10));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
