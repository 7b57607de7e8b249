#include "vesselsim/sim/nmea_sentences.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <sstream>

#include "vesselsim/base/units.hpp"
#include "vesselsim/controllers/angles.hpp"

namespace vesselsim::sim {

namespace {

std::string Clock(double utc) {
  const auto whole = static_cast<std::time_t>(std::floor(utc));
  std::tm tm{};
  gmtime_r(&whole, &tm);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%02d%02d%05.2f", tm.tm_hour, tm.tm_min, tm.tm_sec + (utc - std::floor(utc)));
  return buf;
}

std::string Date(double utc) {
  const auto whole = static_cast<std::time_t>(std::floor(utc));
  std::tm tm{};
  gmtime_r(&whole, &tm);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%02d%02d%02d", tm.tm_mday, tm.tm_mon + 1, tm.tm_year % 100);
  return buf;
}

// ddmm.mmmmm,N or dddmm.mmmmm,E.
std::string Angle(double degrees, bool latitude) {
  const double a = std::abs(degrees);
  const int d = static_cast<int>(a);
  const double minutes = (a - d) * 60;
  char buf[32];
  if (latitude) std::snprintf(buf, sizeof buf, "%02d%08.5f,%c", d, minutes, degrees >= 0 ? 'N' : 'S');
  else std::snprintf(buf, sizeof buf, "%03d%08.5f,%c", d, minutes, degrees >= 0 ? 'E' : 'W');
  return buf;
}

}  // namespace

unsigned NmeaChecksum(const std::string& body) {
  unsigned c = 0;
  for (char ch : body) c ^= static_cast<unsigned char>(ch);
  return c;
}

std::string NmeaSentence(const std::string& body) {
  char sum[4];
  std::snprintf(sum, sizeof sum, "%02X", NmeaChecksum(body));
  return "$" + body + "*" + sum + "\r\n";
}

std::string Gga(double utc, double lat, double lon, int satellites, double hdop, double altitude) {
  std::ostringstream b;
  b << std::fixed << "GPGGA," << Clock(utc) << "," << Angle(lat, true) << "," << Angle(lon, false) << ",1,"
    << std::setw(2) << std::setfill('0') << satellites << std::setfill(' ') << "," << std::setprecision(1) << hdop << ","
    << altitude << ",M,0.0,M,,";
  return NmeaSentence(b.str());
}

std::string Rmc(double utc, double lat, double lon, double speed, double course) {
  std::ostringstream b;
  b << std::fixed << "GPRMC," << Clock(utc) << ",A," << Angle(lat, true) << "," << Angle(lon, false) << ","
    << std::setprecision(2) << speed / 0.514444 << "," << std::setprecision(1) << course << "," << Date(utc) << ",,,A";
  return NmeaSentence(b.str());
}

std::string Hdt(double heading) {
  std::ostringstream b;
  b << std::fixed << std::setprecision(1) << "HCHDT," << heading << ",T";
  return NmeaSentence(b.str());
}

double ParseUtc(const std::string& iso) {
  std::tm tm{};
  std::istringstream in(iso);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return -1;
  return static_cast<double>(timegm(&tm));
}

std::string FixSentences(double utc, const controllers::GpsFix& fix, const Eigen::Vector3d& v, double altitude_m) {
  const double lat = fix.latitude_rad * base::kRadToDeg, lon = fix.longitude_rad * base::kRadToDeg;
  const double course = controllers::CompassAngle(std::atan2(v.y(), v.x())) * base::kRadToDeg;
  return Gga(utc, lat, lon, 8, 1.2, altitude_m) + Rmc(utc, lat, lon, v.head<2>().norm(), course);
}

}  // namespace vesselsim::sim
