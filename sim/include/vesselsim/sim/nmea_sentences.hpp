#pragma once
// NMEA 0183 sentences of the boat's GPS fix and heading, as marine tools (gpsd, OpenCPN) and the
// boat's own firmware read them:
//   $GPGGA (fix), $GPRMC (recommended minimum: position, speed, course, date), $HCHDT (true heading),
// each "$" + fields + "*" + two hex digits of the XOR of every character between "$" and "*" + CRLF
// (NMEA 0183 v4.11, sec. 5.2.1). In sim/ because the emulated board's GPS port (firmware_board.hpp)
// speaks them inside the step; record/nmea.hpp writes them to DIR/nmea.txt.
#include <string>

#include <Eigen/Core>

#include "vesselsim/controllers/autopilot.hpp"

namespace vesselsim::sim {

// XOR of the characters of `body` (the part between "$" and "*").
unsigned NmeaChecksum(const std::string& body);
std::string NmeaSentence(const std::string& body);  // "$body*HH\r\n"

// utc: seconds since 1970 (fractional); speed in m/s; angles in degrees.
std::string Gga(double utc, double latitude_deg, double longitude_deg, int satellites, double hdop, double altitude_m);
std::string Rmc(double utc, double latitude_deg, double longitude_deg, double speed_m_s, double course_deg);
std::string Hdt(double heading_deg);

// A GPS module's output for one fix: GGA then RMC (8 satellites, HDOP 1.2), the speed and course over
// ground from the velocity v_N [m/s] (NED).
std::string FixSentences(double utc, const controllers::GpsFix& fix, const Eigen::Vector3d& v_N, double altitude_m);

// Seconds since 1970 of an ISO 8601 UTC time "YYYY-MM-DDTHH:MM:SSZ"; -1 when malformed.
double ParseUtc(const std::string& iso);

}  // namespace vesselsim::sim
