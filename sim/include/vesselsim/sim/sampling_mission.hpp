#pragma once
// What a sampling mission ends in: the boat's probes read through the run; at the end of each hold
// (the firmware's "sampled" event) the on-board logger stores a sample: time, GPS position, each
// probe's reading averaged over the last `sample_average_s` of the hold, and quality flags (dry: a
// probe tip left the water during the average; unsettled: the hold was shorter than five time
// constants of the slowest probe, 99 % of a step; moving: GPS speed above 0.3 m/s). A bottle taken
// there goes to the lab for BOD, COD, NH3-N and TSS (the paper's lab parameters; the probes give pH,
// EC, temperature, DO). Each sample gets the DOE WQI and INWQS classes, and is queued on the radio
// to shore. The GPS fixes can also be written as NMEA 0183 (GGA, RMC, HDT).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vesselsim/hydro/water_quality_index.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/sim/radio_link.hpp"
#include "vesselsim/sim/state.hpp"

namespace vesselsim::sim {

struct SampleRecord {
  long sequence = 0;
  std::string waypoint;
  double t = 0;                                  // [s] when the logger stored it
  double latitude = 0, longitude = 0;            // [deg] the boat's GPS fix
  double north = 0, east = 0;                    // [m] true position (for the report only)
  std::vector<double> probe_mean;                // per probe, its unit
  std::vector<double> probe_wet_fraction;        // per probe
  double ec25_linear = 0, ec25_iso = 0;          // [uS/cm] of the first EC probe
  bool dry = false, unsettled = false, moving = false;
  hydro::WaterSample bottle;                     // the water there (the lab's bottle)
  double do_pct_sat = 0;
  hydro::WqiResult wqi;
  hydro::InwqsClasses inwqs;
};

// Copyable. Step() once per physics step, after the physics.
class SamplingMission {
 public:
  explicit SamplingMission(const Model& m);
  void Step(const State& s);

  const std::vector<SampleRecord>& samples() const { return samples_; }
  const RadioLink* radio() const { return radio_ ? &*radio_ : nullptr; }
  nlohmann::json Json() const;
  std::string SamplesCsv() const;  // DIR/samples.csv
  std::string ShoreCsv() const;    // DIR/shore.csv
  const std::string& nmea() const { return nmea_; }  // DIR/nmea.txt
  // The depth sounder's readings binned on a grid of kDepthCell metres by the GPS position: the depth
  // map of the track (DIR/depth_map.csv: cell centre north and east, mean depth, readings).
  std::string DepthMapCsv() const;
  static constexpr double kDepthCell = 2.0;  // [m]

 private:
  void TakeSample(const State& s, int waypoint);
  const SampleRecord* BySequence(long sequence) const;

  const Model* model_;
  ProbeState probes_;
  struct Reading {
    double t;
    std::vector<double> value, ec25_linear, ec25_iso;
    std::vector<bool> wet;
  };
  std::vector<Reading> window_;  // readings of the last sample_average_s
  std::size_t events_seen_ = 0;
  std::vector<SampleRecord> samples_;
  std::optional<RadioLink> radio_;
  std::string nmea_;
  long last_fix_ = -1;
  struct DepthCell {
    double sum = 0;
    int count = 0;
  };
  std::map<std::pair<long, long>, DepthCell> depth_map_;  // (north, east) cell index
  double utc0_ = 0;
};

}  // namespace vesselsim::sim
