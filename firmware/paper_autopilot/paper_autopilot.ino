// The paper's water-quality SWATH autopilot for an Arduino Mega 2560, as its team would write it:
// GPS (NMEA $GPRMC) on Serial1, an HMC5883L compass on I2C, pH and EC probe boards on A0/A1, four
// ESCs on hardware-timer servo pulses, telemetry and sample records to the shore over the XBee on
// Serial2, debug prints on Serial. Every number is in autopilot_config.h.
//
// The loop runs at a fixed 10 Hz from millis() and sleeps (idle mode) in between: the timers, the
// UARTs and the TWI keep running, and any interrupt (timer 0's millis tick, a received byte) wakes
// it. One tick, in order: compass -> heading and its rate; set point (heading test or mission:
// line of sight along the leg, station keeping at the sampling points); heading PID (derivative on
// the measured rate, conditional-integration anti-windup); surge; thrust allocation with yaw first;
// thrust -> pulse width through the thrusters' bench fit; failsafe (no compass or lost GPS fix:
// all ESCs neutral).
//
// Written without relying on the Arduino IDE's prototype generation (every function is defined
// before it is used), so that plain avr-g++ builds it (tools/build_firmware.sh).
#include <Arduino.h>
#include <Wire.h>
#include <avr/sleep.h>
#include <math.h>

#include "autopilot_config.h"

static const int kWaypointCount = sizeof(kWaypoints) / sizeof(kWaypoints[0]);
static const int kHeadingStepCount = sizeof(kHeadingSteps) / sizeof(kHeadingSteps[0]);
static const float kPeriodS = LOOP_PERIOD_MS / 1000.0f;
static const float kDegToRad = 0.017453292519943f;
static const float kRadToDeg = 57.29577951308232f;

// ---------------------------------------------------------------------------------------------
// Angles

// Wrapped into (-pi, pi]: the heading error across north is the short way round.
static float WrapPi(float a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

static float Compass(float a) {  // [0, 2 pi)
  while (a < 0) a += 2 * M_PI;
  while (a >= 2 * M_PI) a -= 2 * M_PI;
  return a;
}

// ---------------------------------------------------------------------------------------------
// ESCs: Timer5 (OC5A/B/C) and Timer1 (OC1A) in fast PWM mode 14, TOP = ICR = 39999, prescaler 8.

static void SetupEscTimers() {
  pinMode(ESC_PORT_FORE_PIN, OUTPUT);
  pinMode(ESC_STARBOARD_FORE_PIN, OUTPUT);
  pinMode(ESC_PORT_AFT_PIN, OUTPUT);
  pinMode(ESC_STARBOARD_AFT_PIN, OUTPUT);
  // TOP before the mode, the clock last: no runt pulse while the timer is being set up.
  TCCR5B = 0;
  ICR5 = 39999;
  TCCR5A = _BV(COM5A1) | _BV(COM5B1) | _BV(COM5C1) | _BV(WGM51);
  TCCR5B = _BV(WGM53) | _BV(WGM52) | _BV(CS51);
  TCCR1B = 0;
  ICR1 = 39999;
  TCCR1A = _BV(COM1A1) | _BV(WGM11);
  TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS11);
}

static uint16_t g_pulse_us[4] = {ESC_NEUTRAL_US, ESC_NEUTRAL_US, ESC_NEUTRAL_US, ESC_NEUTRAL_US};

// Pulse widths in us, thrusters in the order port fore, starboard fore, port aft, starboard aft.
static void WriteEscs(const uint16_t us[4]) {
  uint16_t c[4];
  for (int i = 0; i < 4; ++i) {
    uint16_t p = us[i] < ESC_MIN_US ? ESC_MIN_US : (us[i] > ESC_MAX_US ? ESC_MAX_US : us[i]);
    g_pulse_us[i] = p;
    c[i] = 2 * p;  // 0.5 us per count
  }
  OCR5A = c[0];
  OCR5B = c[1];
  OCR5C = c[2];
  OCR1A = c[3];
}

static void AllNeutral() {
  const uint16_t n[4] = {ESC_NEUTRAL_US, ESC_NEUTRAL_US, ESC_NEUTRAL_US, ESC_NEUTRAL_US};
  WriteEscs(n);
}

// Thrust [N] -> pulse [us] by the bench fit's inverse; nothing inside the dead band.
static uint16_t PulseFor(float thrust) {
  const float span_fwd = ESC_MAX_US - ESC_DEADBAND_HIGH_US, span_rev = ESC_DEADBAND_LOW_US - ESC_MIN_US;
  if (thrust > 0) return (uint16_t)(ESC_DEADBAND_HIGH_US + span_fwd * sqrt(fmin(1.0f, thrust / THRUST_MAX_FORWARD_N)) + 0.5f);
  if (thrust < 0) return (uint16_t)(ESC_DEADBAND_LOW_US - span_rev * sqrt(fmin(1.0f, -thrust / THRUST_MAX_REVERSE_N)) + 0.5f);
  return ESC_NEUTRAL_US;
}

// The largest s in [0, 1] with base + s dir within [-reverse, forward].
static float LargestFit(float base, float dir) {
  if (dir > 0) return fmin(1.0f, (THRUST_MAX_FORWARD_N - base) / dir);
  if (dir < 0) return fmin(1.0f, (-THRUST_MAX_REVERSE_N - base) / dir);
  return 1.0f;
}

static float MaxYawMoment() { return 4 * THRUSTER_Y_M * fmin(THRUST_MAX_FORWARD_N, THRUST_MAX_REVERSE_N); }

// Least-norm allocation of surge X [N] and yaw N [N m] on four thrusters ahead at +-y, yaw first:
// f = X/4 -+ N/(4 y) (port gets + for a turn to starboard), each part scaled to fit.
static void Allocate(float surge, float yaw, uint16_t pulse[4]) {
  const float yaw_part = yaw / (4 * THRUSTER_Y_M);
  const float sign[4] = {+1, -1, +1, -1};  // port, starboard, port, starboard
  float s_yaw = 1, s_surge = 1;
  for (int i = 0; i < 4; ++i) s_yaw = fmin(s_yaw, LargestFit(0, sign[i] * yaw_part));
  for (int i = 0; i < 4; ++i) s_surge = fmin(s_surge, LargestFit(s_yaw * sign[i] * yaw_part, surge / 4));
  if (s_surge < 0) s_surge = 0;
  for (int i = 0; i < 4; ++i) pulse[i] = PulseFor(s_yaw * sign[i] * yaw_part + s_surge * surge / 4);
}

// ---------------------------------------------------------------------------------------------
// Compass: HMC5883L, continuous mode; heading of the sensor's x axis from its x and y.

static bool CompassWrite(uint8_t reg, uint8_t value) {
  Wire.beginTransmission(HMC5883L_ADDRESS);
  Wire.write(reg);
  Wire.write(value);
  return Wire.endTransmission() == 0;
}

static bool SetupCompass() {
  return CompassWrite(HMC5883L_CONFIG_A, 0x70) && CompassWrite(HMC5883L_CONFIG_B, 0x20) &&
         CompassWrite(HMC5883L_MODE, 0x00);
}

static unsigned long g_compass_naks = 0;

// Heading [rad] of the boat, or false when the part does not answer or overflows.
static bool ReadCompass(float* heading) {
  Wire.beginTransmission(HMC5883L_ADDRESS);
  Wire.write(HMC5883L_DATA_X_MSB);
  if (Wire.endTransmission() != 0) {
    ++g_compass_naks;
    return false;
  }
  if (Wire.requestFrom(HMC5883L_ADDRESS, 6) != 6) {
    ++g_compass_naks;
    return false;
  }
  int16_t v[3];
  for (int i = 0; i < 3; ++i) {
    const uint8_t hi = Wire.read(), lo = Wire.read();
    v[i] = (int16_t)((hi << 8) | lo);
  }
  const int16_t x = v[0], y = v[2];  // register order X, Z, Y
  if (x == -4096 || y == -4096) return false;
  // The chip sits flat, x to the bow, z up, so y points to port: north to port is heading east.
  *heading = Compass(atan2((float)y, (float)x) - COMPASS_MOUNTING_DEG * kDegToRad);
  return true;
}

// ---------------------------------------------------------------------------------------------
// GPS: $GPRMC from Serial1, checksum checked; positions in 1e-7 degrees.

struct Fix {
  bool valid;
  long lat_e7, lon_e7;
  long utc_cs;  // centiseconds of the day
};

static char g_nmea[96];
static uint8_t g_nmea_len = 0;
static Fix g_fix = {false, 0, 0, 0};
static bool g_fix_new = false;
static unsigned long g_fix_ms = 0;
static bool g_had_fix = false;

static int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// "ddmm.mmmmm" (lat, 2 degree digits) or "dddmm.mmmmm" (lon, 3) -> 1e-7 degrees.
static long ParseAngleE7(const char* s, int degree_digits) {
  long deg = 0, minutes_e5 = 0;
  int i = 0;
  for (; i < degree_digits; ++i) deg = deg * 10 + (s[i] - '0');
  long whole = 0;
  for (; s[i] >= '0' && s[i] <= '9'; ++i) whole = whole * 10 + (s[i] - '0');
  long frac = 0, scale = 100000;
  if (s[i] == '.') {
    for (++i; s[i] >= '0' && s[i] <= '9' && scale > 1; ++i) frac = frac * 10 + (s[i] - '0'), scale /= 10;
  }
  minutes_e5 = whole * 100000L + frac * scale;
  return deg * 10000000L + (minutes_e5 * 10L) / 6L;  // minutes / 60 * 1e7 = minutes_e5 * 100 / 60
}

// The n-th comma-separated field (0 = sentence name) of g_nmea, or 0.
static const char* Field(int n) {
  const char* p = g_nmea;
  for (int k = 0; k < n; ++k) {
    while (*p && *p != ',') ++p;
    if (!*p) return 0;
    ++p;
  }
  return p;
}

static void ParseSentence() {
  // g_nmea holds "GPRMC,...*HH" without the '$'.
  char* star = strchr(g_nmea, '*');
  if (!star || HexDigit(star[1]) < 0 || HexDigit(star[2]) < 0) return;
  uint8_t sum = 0;
  for (char* p = g_nmea; p < star; ++p) sum ^= (uint8_t)*p;
  if (sum != (uint8_t)(HexDigit(star[1]) * 16 + HexDigit(star[2]))) return;
  *star = 0;
  if (strncmp(g_nmea, "GPRMC,", 6) != 0) return;
  const char *time = Field(1), *status = Field(2), *lat = Field(3), *ns = Field(4), *lon = Field(5), *ew = Field(6);
  if (!time || !status || !lat || !ns || !lon || !ew) return;
  if (*status != 'A' || *lat == ',' || *lon == ',') {
    g_fix.valid = false;
    return;
  }
  Fix f;
  f.valid = true;
  f.lat_e7 = ParseAngleE7(lat, 2) * (*ns == 'S' ? -1 : 1);
  f.lon_e7 = ParseAngleE7(lon, 3) * (*ew == 'W' ? -1 : 1);
  const long hh = (time[0] - '0') * 10 + (time[1] - '0'), mm = (time[2] - '0') * 10 + (time[3] - '0');
  const long ss = (time[4] - '0') * 10 + (time[5] - '0');
  long cs = 0;
  if (time[6] == '.') cs = (time[7] - '0') * 10 + (time[8] >= '0' && time[8] <= '9' ? time[8] - '0' : 0);
  f.utc_cs = ((hh * 60 + mm) * 60 + ss) * 100 + cs;
  g_fix = f;
  g_fix_new = true;
  g_fix_ms = millis();
  g_had_fix = true;
}

static void ReadGps() {
  while (Serial1.available()) {
    const char c = (char)Serial1.read();
    if (c == '$') {
      g_nmea_len = 0;
    } else if (c == '\r' || c == '\n') {
      if (g_nmea_len > 0) {
        g_nmea[g_nmea_len] = 0;
        ParseSentence();
      }
      g_nmea_len = 0;
    } else if (g_nmea_len < sizeof(g_nmea) - 1) {
      g_nmea[g_nmea_len++] = c;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Navigation: a flat earth around home (WGS84 radii there), the GPS velocity low-passed.

static float g_metres_per_e7_north = 0, g_metres_per_e7_east = 0;

static void SetupPlane() {
  const float a = 6378137.0f, e2 = 6.69437999014e-3f;
  const float lat0 = HOME_LAT_E7 * 1e-7f * kDegToRad;
  const float s = sin(lat0), w = 1 - e2 * s * s;
  const float meridional = a * (1 - e2) / (w * sqrt(w)), transverse = a / sqrt(w);
  g_metres_per_e7_north = meridional * 1e-7f * kDegToRad;
  g_metres_per_e7_east = transverse * cos(lat0) * 1e-7f * kDegToRad;
}

static void NorthEast(long lat_e7, long lon_e7, float* n, float* e) {
  *n = (lat_e7 - HOME_LAT_E7) * g_metres_per_e7_north;  // differences in integers first: no float loss
  *e = (lon_e7 - HOME_LON_E7) * g_metres_per_e7_east;
}

struct Navigation {
  bool have;
  float n, e, vn, ve;  // [m], [m/s]
  long utc_cs;
};
static Navigation g_nav = {false, 0, 0, 0, 0, 0};

static void TrackFix() {
  if (!g_fix_new) return;
  g_fix_new = false;
  float n, e;
  NorthEast(g_fix.lat_e7, g_fix.lon_e7, &n, &e);
  long dcs = g_fix.utc_cs - g_nav.utc_cs;
  if (dcs < 0) dcs += 8640000L;  // past midnight
  if (g_nav.have && dcs > 0) {
    const float dt = dcs / 100.0f;
    const float a = 1 - exp(-dt / SPEED_FILTER_S);
    g_nav.vn += a * ((n - g_nav.n) / dt - g_nav.vn);
    g_nav.ve += a * ((e - g_nav.e) / dt - g_nav.ve);
  }
  g_nav.have = true;
  g_nav.n = n, g_nav.e = e, g_nav.utc_cs = g_fix.utc_cs;
}

// ---------------------------------------------------------------------------------------------
// Heading PID: u = Kp e + Ki I - Kd r_f, r_f the low-passed measured rate; the integrator stops
// while the output is saturated in the direction the error pushes it, and Ki |I| <= limit.

struct Pid {
  float integral, rate_f;
  bool primed;
};
static Pid g_pid = {0, 0, false};

static float PidUpdate(float error, float rate) {
  const float limit = MaxYawMoment();
  if (!g_pid.primed) {
    g_pid.rate_f = rate;
    g_pid.primed = true;
  } else {
    g_pid.rate_f += (1 - exp(-kPeriodS / RATE_FILTER_S)) * (rate - g_pid.rate_f);
  }
  const float without_i = HEADING_KP * error - HEADING_KD * g_pid.rate_f;
  const float unclamped = without_i + HEADING_KI * (g_pid.integral + error * kPeriodS);
  const bool pushing_out = (unclamped > limit && error > 0) || (unclamped < -limit && error < 0);
  if (!pushing_out) g_pid.integral += error * kPeriodS;
  const float bound = limit / HEADING_KI;
  g_pid.integral = g_pid.integral > bound ? bound : (g_pid.integral < -bound ? -bound : g_pid.integral);
  const float u = without_i + HEADING_KI * g_pid.integral;
  return u > limit ? limit : (u < -limit ? -limit : u);
}

// ---------------------------------------------------------------------------------------------
// Telemetry and records to the shore: "$TYPE,fields*HH\r\n", NMEA-style checksum.

static char g_line[112];

static void SendXbee(const char* body) {
  uint8_t sum = 0;
  for (const char* p = body; *p; ++p) sum ^= (uint8_t)*p;
  Serial2.print('$');
  Serial2.print(body);
  Serial2.print('*');
  if (sum < 16) Serial2.print('0');
  Serial2.print(sum, HEX);
  Serial2.print("\r\n");
}

// ---------------------------------------------------------------------------------------------
// Mission: transit(i) -> hold(i) -> ... -> return -> done; a leg over its timeout aborts.

enum Phase { kTransit = 0, kHold = 1, kReturn = 2, kDone = 3, kAborted = 4 };
struct MissionState {
  Phase phase;
  int index;  // -1: home
  bool started, aborted;
  float leg_start_t, hold_start_t, leg_n, leg_e;
  float hold_heading;
  bool hold_heading_set;
  float ph_sum, ec_sum;
  int samples_in_window;
  int sample_sequence;
};
static MissionState g_mission = {kTransit, 0, false, false, 0, 0, 0, 0, 0, false, 0, 0, 0, 0};

static void TargetOf(int index, float* n, float* e) {
  if (index < 0) {
    *n = 0, *e = 0;
    return;
  }
  NorthEast(kWaypoints[index].lat_e7, kWaypoints[index].lon_e7, n, e);
}

static void MissionEvent(float t, int index, const char* what) {
  snprintf(g_line, sizeof g_line, "EVT,%lu,%s,%s", (unsigned long)(t * 1000 + 0.5f), index < 0 ? "home" : kWaypoints[index].name, what);
  SendXbee(g_line);
  Serial.print(t, 1);
  Serial.print(" s: ");
  Serial.print(index < 0 ? "home" : kWaypoints[index].name);
  Serial.print(' ');
  Serial.println(what);
}

static void StartLeg(float t, float n, float e, int index, Phase phase) {
  g_mission.index = index, g_mission.phase = phase, g_mission.leg_n = n, g_mission.leg_e = e, g_mission.leg_start_t = t;
}

static void SendSample(float t) {
  const float n = g_mission.samples_in_window > 0 ? (float)g_mission.samples_in_window : 1.0f;
  const float ph = g_mission.ph_sum / n, ec = g_mission.ec_sum / n;
  snprintf(g_line, sizeof g_line, "SMP,%d,%s,%lu,%ld,%ld,%d.%02d,%ld", g_mission.sample_sequence++,
           kWaypoints[g_mission.index].name, (unsigned long)(t * 1000 + 0.5f), g_fix.lat_e7, g_fix.lon_e7, (int)ph,
           (int)((ph - (int)ph) * 100 + 0.5f) % 100, (long)(ec + 0.5f));
  SendXbee(g_line);
}

static void MissionAdvanceHold(float t) {
  MissionEvent(t, g_mission.index, "sampled");
  SendSample(t);
  float n, e;
  TargetOf(g_mission.index, &n, &e);
  if (g_mission.index + 1 < kWaypointCount) {
    StartLeg(t, n, e, g_mission.index + 1, kTransit);
  } else if (RETURN_HOME) {
    StartLeg(t, n, e, -1, kReturn);
  } else {
    g_mission.phase = kDone;
  }
}

static void MissionUpdate(float t, float n, float e) {
  if (!g_mission.started) {
    g_mission.started = true;
    g_mission.leg_n = n, g_mission.leg_e = e, g_mission.leg_start_t = t;
  }
  float tn, te;
  TargetOf(g_mission.index, &tn, &te);
  const float distance = sqrt((tn - n) * (tn - n) + (te - e) * (te - e));
  switch (g_mission.phase) {
    case kTransit:
      if (distance <= ACCEPTANCE_RADIUS_M) {
        g_mission.phase = kHold, g_mission.hold_start_t = t;
        g_mission.ph_sum = g_mission.ec_sum = 0, g_mission.samples_in_window = 0;
        MissionEvent(t, g_mission.index, "arrived");
      } else if (t - g_mission.leg_start_t > LEG_TIMEOUT_S) {
        MissionEvent(t, g_mission.index, "timeout");
        g_mission.aborted = true;
        if (RETURN_HOME) StartLeg(t, n, e, -1, kReturn);
        else g_mission.phase = kAborted;
      }
      break;
    case kHold:
      if (t - g_mission.hold_start_t >= kWaypoints[g_mission.index].hold_s) MissionAdvanceHold(t);
      break;
    case kReturn:
      if (distance <= ACCEPTANCE_RADIUS_M) {
        g_mission.phase = kDone;
        MissionEvent(t, -1, "home");
      } else if (!g_mission.aborted && t - g_mission.leg_start_t > LEG_TIMEOUT_S) {
        MissionEvent(t, -1, "timeout");
        g_mission.aborted = true;
        g_mission.phase = kAborted;
      }
      break;
    default:
      break;
  }
}

// Probe boards: averaged over the last SAMPLE_AVERAGE_S of a hold.
static void ReadProbes(float t) {
  if (g_mission.phase != kHold) return;
  const float hold = kWaypoints[g_mission.index].hold_s;
  if (t - g_mission.hold_start_t < hold - SAMPLE_AVERAGE_S) return;
  const float volts_per_count = 5.0f / 1023.0f;
  g_mission.ph_sum += analogRead(PH_PIN) * volts_per_count * PH_PER_VOLT;
  g_mission.ec_sum += analogRead(EC_PIN) * volts_per_count * EC_US_CM_PER_VOLT;
  ++g_mission.samples_in_window;
}

// ---------------------------------------------------------------------------------------------
// Set points

struct SetPoint {
  float heading, surge;  // [rad], [N]
};

static SetPoint HoldSetPoint(float n, float e, float heading, float tn, float te) {
  if (sqrt((tn - n) * (tn - n) + (te - e) * (te - e)) > 0.3f * ACCEPTANCE_RADIUS_M || !g_mission.hold_heading_set) {
    g_mission.hold_heading = atan2(te - e, tn - n);
    g_mission.hold_heading_set = true;
  }
  const float fn = cos(heading), fe = sin(heading);
  const float along = (tn - n) * fn + (te - e) * fe;
  float surge = HOLD_GAIN_N_PER_M * along - HOLD_DAMPING_NS_PER_M * (g_nav.vn * fn + g_nav.ve * fe);
  surge = surge > CRUISE_SURGE_N ? CRUISE_SURGE_N : (surge < -CRUISE_SURGE_N ? -CRUISE_SURGE_N : surge);
  SetPoint s = {g_mission.hold_heading, surge};
  return s;
}

// Line of sight on the leg (Fossen): course = leg direction - atan(cross track / lookahead).
static SetPoint TransitSetPoint(float n, float e, float heading, float tn, float te) {
  g_mission.hold_heading_set = false;
  const float ln = tn - g_mission.leg_n, le = te - g_mission.leg_e;
  float course;
  if (sqrt(ln * ln + le * le) < 1e-3f) {
    course = atan2(te - e, tn - n);
  } else {
    const float leg = atan2(le, ln), dn = n - g_mission.leg_n, de = e - g_mission.leg_e;
    const float cross = -dn * sin(leg) + de * cos(leg);
    course = leg - atan(cross / LOOKAHEAD_M);
  }
  float approach = sqrt((tn - n) * (tn - n) + (te - e) * (te - e)) / SLOW_RADIUS_M;
  approach = approach > 1 ? 1 : (approach < MIN_SURGE_FRACTION ? MIN_SURGE_FRACTION : approach);
  float align = cos(WrapPi(course - heading));
  if (align < 0) align = 0;
  SetPoint s = {course, CRUISE_SURGE_N * approach * align * align};
  return s;
}

static SetPoint MissionSetPoint(float t, float heading) {
  MissionUpdate(t, g_nav.n, g_nav.e);
  float tn, te;
  TargetOf(g_mission.index, &tn, &te);
  if (g_mission.phase == kAborted) {
    SetPoint s = {heading, 0};
    return s;
  }
  if (g_mission.phase == kHold || g_mission.phase == kDone) return HoldSetPoint(g_nav.n, g_nav.e, heading, tn, te);
  return TransitSetPoint(g_nav.n, g_nav.e, heading, tn, te);
}

// ---------------------------------------------------------------------------------------------
// The loop

static bool g_mission_mode = true;
static bool g_have_start = false, g_have_last = false;
static float g_start_heading = 0, g_last_heading = 0, g_heading_ref = 0, g_heading = 0;
static unsigned long g_compass_ok_ms = 0, g_next_tick = 0, g_next_telemetry = 0;
static bool g_failsafe = false;

static void Failsafe(bool on, const char* why) {
  if (on && !g_failsafe) {
    Serial.print("FAILSAFE: ");
    Serial.println(why);
    snprintf(g_line, sizeof g_line, "ALM,%lu,%s", millis(), why);
    SendXbee(g_line);
  }
  g_failsafe = on;
  if (on) AllNeutral();
}

static void SendTelemetry(unsigned long now) {
  if ((long)(now - g_next_telemetry) < 0) return;
  g_next_telemetry += TELEMETRY_PERIOD_MS;
  snprintf(g_line, sizeof g_line, "TLM,%lu,%ld,%ld,%d,%d,%d,%d,%u,%u,%u,%u", now, g_fix.lat_e7, g_fix.lon_e7,
           (int)(g_heading * kRadToDeg * 10), (int)(Compass(g_heading_ref) * kRadToDeg * 10), (int)g_mission.phase,
           g_mission.index, g_pulse_us[0], g_pulse_us[1], g_pulse_us[2], g_pulse_us[3]);
  SendXbee(g_line);
}

static void Tick(unsigned long now) {
  const float t = now / 1000.0f;
  float heading;
  if (ReadCompass(&heading)) {
    g_compass_ok_ms = now;
  } else {
    if (now - g_compass_ok_ms > COMPASS_TIMEOUT_MS) Failsafe(true, "compass lost");
    return;
  }
  TrackFix();
  float rate = 0;
  if (g_have_last) rate = WrapPi(heading - g_last_heading) / kPeriodS;
  g_last_heading = heading, g_have_last = true, g_heading = heading;
  if (!g_have_start) g_start_heading = heading, g_have_start = true;

  SetPoint set = {g_start_heading, CRUISE_SURGE_N};
  if (!g_mission_mode) {
    for (int k = 0; k < kHeadingStepCount; ++k) {
      if (t >= kHeadingSteps[k].t_s) set.heading = kHeadingSteps[k].heading_deg * kDegToRad;
    }
  } else if (g_had_fix && now - g_fix_ms > GPS_TIMEOUT_MS) {
    Failsafe(true, "gps fix lost");
    return;
  } else if (!g_nav.have) {
    set.surge = 0;  // no fix yet: hold the heading, wait
  } else {
    set = MissionSetPoint(t, heading);
    ReadProbes(t);
  }
  if (g_failsafe) {
    Serial.println("failsafe cleared");
    g_failsafe = false;
  }
  g_heading_ref = set.heading;
  const float yaw = PidUpdate(WrapPi(set.heading - heading), rate);
  uint16_t pulse[4];
  Allocate(set.surge, yaw, pulse);
  WriteEscs(pulse);
}

void setup() {
  AllNeutral();
  SetupEscTimers();
  pinMode(MODE_PIN, INPUT_PULLUP);
  Serial.begin(DEBUG_BAUD);
  Serial1.begin(GPS_BAUD);
  Serial2.begin(XBEE_BAUD);
  Wire.begin();
  SetupPlane();
  g_mission_mode = digitalRead(MODE_PIN) == HIGH;
  Serial.print("paper_autopilot: ");
  Serial.println(g_mission_mode ? "mission" : "heading test");
  if (!SetupCompass()) Serial.println("compass: no answer at 0x1E");
  g_compass_ok_ms = millis();
  g_next_tick = (millis() / LOOP_PERIOD_MS + 1) * LOOP_PERIOD_MS;
  g_next_telemetry = g_next_tick;
}

void loop() {
  ReadGps();
  const unsigned long now = millis();
  if ((long)(now - g_next_tick) >= 0) {
    g_next_tick += LOOP_PERIOD_MS;
    Tick(now);
    SendTelemetry(now);
  }
  // Idle until the next interrupt: millis' timer 0 tick or a received byte.
  set_sleep_mode(SLEEP_MODE_IDLE);
  sleep_mode();
}
