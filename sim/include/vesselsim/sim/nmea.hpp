#pragma once
// NMEA 0183 sentences of the boat's GPS fix and heading, as marine tools (gpsd, OpenCPN) read them:
//   $GPGGA (fix), $GPRMC (recommended minimum: position, speed, course, date), $HCHDT (true heading),
// each "$" + fields + "*" + two hex digits of the XOR of every character between "$" and "*" + CRLF
// (NMEA 0183 v4.11, sec. 5.2.1).
#include <ctime>
#include <string>

namespace vesselsim::sim {

// XOR of the characters of `body` (the part between "$" and "*").
unsigned NmeaChecksum(const std::string& body);
std::string NmeaSentence(const std::string& body);  // "$body*HH\r\n"

// utc: seconds since 1970 (fractional); latitude, longitude in degrees; speed in m/s; angles in degrees.
std::string Gga(double utc, double latitude, double longitude, int satellites, double hdop, double altitude_m);
std::string Rmc(double utc, double latitude, double longitude, double speed_m_s, double course_deg);
std::string Hdt(double heading_deg);

// Seconds since 1970 of an ISO 8601 UTC time "YYYY-MM-DDTHH:MM:SSZ"; nullopt-like -1 when malformed.
double ParseUtc(const std::string& iso);

}  // namespace vesselsim::sim
