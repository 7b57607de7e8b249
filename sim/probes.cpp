#include "vesselsim/sim/probes.hpp"

#include <cmath>

namespace vesselsim::sim {

const char* ProbeUnit(const std::string& kind) {
  if (kind == "ph") return "pH";
  if (kind == "ec") return "uS_cm";
  if (kind == "temperature") return "C";
  if (kind == "do") return "mg_L";
  if (kind == "turbidity") return "NTU";
  return "m";
}

ProbeState InitialProbeState(const ProbeSuite& suite, std::uint64_t seed) {
  ProbeState s;
  std::seed_seq seq{seed, std::uint64_t{0x9e0be5}};  // the probes' own stream
  s.rng.seed(seq);
  s.response.assign(suite.probes.size(), 0.0);
  s.readings.assign(suite.probes.size(), {});
  return s;
}

hydro::WaterSample TrueWater(const ProbeSuite& suite, const hydro::Vec3& p_N, double t) {
  if (!suite.field) return hydro::WaterSample{};
  return suite.field->Sample(p_N.head<2>(), t);
}

namespace {

// What the sensing element sees before its own dynamics and errors, in the reading's unit.
double Stimulus(const std::string& kind, const hydro::WaterSample& w, double depth_below_transducer) {
  if (kind == "ph") return w.ph;
  if (kind == "ec") return hydro::EcAtTemperature(w.ec25_uS_cm, w.temperature_c);
  if (kind == "temperature") return w.temperature_c;
  if (kind == "do") return w.do_mg_l;
  if (kind == "turbidity") return w.turbidity_ntu;
  return depth_below_transducer;
}

}  // namespace

void SampleProbes(const ProbeSuite& suite, const hydro::WaveField& waves, const State& truth, double dt, ProbeState& ps) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const hydro::Mat3 R = truth.q_NB.toRotationMatrix();
  // The temperature the firmware compensates with: its temperature probe if it has one.
  std::optional<double> measured_temperature;
  for (std::size_t i = 0; i < suite.probes.size(); ++i) {
    if (suite.probes[i].kind == "temperature" && ps.readings[i].valid) measured_temperature = ps.readings[i].value;
  }
  for (std::size_t i = 0; i < suite.probes.size(); ++i) {
    if (truth.step % suite.every[i] != 0) continue;
    const ProbeSpec& p = suite.probes[i];
    const hydro::Vec3 tip_N = truth.p_NB_N + R * p.position;
    const double surface_z = -waves.Elevation(tip_N.x(), tip_N.y(), truth.t);
    ProbeReading& r = ps.readings[i];
    r.t = truth.t;
    // The sounder looks down through the water from a wet transducer; every probe must be wet.
    r.wet = tip_N.z() > surface_z;
    if (!r.wet) continue;  // holds its last value, flagged dry
    const hydro::WaterSample w = TrueWater(suite, tip_N, truth.t);
    const double bed = suite.has_bathymetry ? suite.bathymetry.DepthAt(tip_N.head<2>()) : 1e3;
    const double stimulus = Stimulus(p.kind, w, bed - tip_N.z());
    const double h = static_cast<double>(suite.every[i]) * dt;
    if (!r.valid) ps.response[i] = stimulus;  // a probe switched on in the water starts settled
    else if (p.time_constant > 0) ps.response[i] += (1 - std::exp(-h / p.time_constant)) * (stimulus - ps.response[i]);
    else ps.response[i] = stimulus;
    const double error = p.offset + p.drift_per_hour * truth.t / 3600 + p.noise * normal(ps.rng);
    double value = ps.response[i] + error;
    if (p.kind == "ph") {
      // E = S(T_true) (7 - pH); the firmware divides by S(T_measured).
      const double e_mV = hydro::NernstSlope_mV(w.temperature_c) * (7 - value);
      value = 7 - e_mV / hydro::NernstSlope_mV(measured_temperature.value_or(25.0));
    }
    if (p.resolution > 0) value = std::round(value / p.resolution) * p.resolution;
    r.value = value;
    r.valid = true;
    if (p.kind == "ec") {
      const double T = measured_temperature.value_or(w.temperature_c);
      r.ec25_linear = hydro::LinearEc25(value, T);
      r.ec25_iso = hydro::Iso7888Ec25(value, T);
    }
  }
}

}  // namespace vesselsim::sim
