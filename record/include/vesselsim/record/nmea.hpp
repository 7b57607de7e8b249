#pragma once
// DIR/nmea.txt: the boat's GPS fixes and headings as NMEA 0183 (the sentences: sim/nmea_sentences.hpp).
#include <ctime>
#include <string>

#include "vesselsim/sim/nmea_sentences.hpp"

#include "vesselsim/sim/model.hpp"
#include "vesselsim/sim/state.hpp"

namespace vesselsim::record {

// The sentences themselves live in sim/ (the emulated board's GPS port speaks them too).
using sim::Gga;
using sim::Hdt;
using sim::NmeaChecksum;
using sim::NmeaSentence;
using sim::ParseUtc;
using sim::Rmc;

// DIR/nmea.txt: GGA and RMC at every new GPS fix, HDT with the compass, sampled from the state after
// each step like the log. Copyable.
class NmeaRecorder {
 public:
  explicit NmeaRecorder(const sim::Model& m);
  void Sample(const sim::State& s);
  const std::string& text() const { return text_; }

 private:
  const sim::Model* model_;
  double utc0_ = 0;    // [s] since 1970 at t = 0
  long last_fix_ = -1;
  std::string text_;
};

}  // namespace vesselsim::record
