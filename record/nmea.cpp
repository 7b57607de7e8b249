#include "vesselsim/record/nmea.hpp"

#include <algorithm>
#include <cmath>

#include "vesselsim/base/units.hpp"
#include "vesselsim/controllers/angles.hpp"


namespace vesselsim::record {

using hydro::Mat3;
using hydro::Mat6;
using hydro::Vec3;
using hydro::Vec6;
NmeaRecorder::NmeaRecorder(const sim::Model& m) : model_(&m), utc0_(std::max(0.0, ParseUtc(m.run.nmea_start_utc))) {}

void NmeaRecorder::Sample(const sim::State& s) {
  if (!s.sensors.latest.gps || s.sensors.latest.gps->sequence == last_fix_) return;
  const controllers::GpsFix& fix = *s.sensors.latest.gps;
  last_fix_ = fix.sequence;
  text_ += sim::FixSentences(utc0_ + fix.t, fix, s.v_NB_N, model_->run.origin_height_m);
  if (s.sensors.latest.compass_heading) text_ += Hdt(*s.sensors.latest.compass_heading * base::kRadToDeg);
}

}  // namespace vesselsim::record
