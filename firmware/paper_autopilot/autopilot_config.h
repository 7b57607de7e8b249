// The paper's boat, as its team configures it: every gain, pin and waypoint in this one header.
// Units: SI unless the name says otherwise; angles in degrees only where the name ends in _DEG.
// The numbers are the ones vesselsim's shipped scenarios fly (scenarios/swath_firmware_*.yaml): change
// both together, or the comparison with the built-in autopilot compares two different boats.
#ifndef AUTOPILOT_CONFIG_H
#define AUTOPILOT_CONFIG_H

// ---- Loop -------------------------------------------------------------------------------------
#define LOOP_PERIOD_MS 100UL          // 10 Hz control loop, timed from millis()

// ---- Pins (Arduino Mega 2560) -----------------------------------------------------------------
// The four ESCs take servo pulses from two 16-bit timers in fast PWM (mode 14, TOP = ICR = 39999,
// prescaler 8: 50 Hz, 0.5 us per count). Debian's Arduino core has no Servo library, and a timer's
// compare outputs give jitter-free pulses anyway.
#define ESC_PORT_FORE_PIN 46          // OC5A (PL3)
#define ESC_STARBOARD_FORE_PIN 45     // OC5B (PL4)
#define ESC_PORT_AFT_PIN 44           // OC5C (PL5)
#define ESC_STARBOARD_AFT_PIN 11      // OC1A (PB5)
#define MODE_PIN 22                   // PA0, pulled up: HIGH (open) flies the mission, LOW the heading test
#define PH_PIN A0                     // pH probe board's analog output
#define EC_PIN A1                     // EC probe board's analog output
// Serial (UART0, USB): debug prints. Serial1 (pins 18/19): GPS at 9600 8N1. Serial2 (16/17): XBee
// at 9600 8N1. Wire (pins 20/21): the compass.
#define GPS_BAUD 9600UL
#define XBEE_BAUD 9600UL
#define DEBUG_BAUD 115200UL

// ---- ESCs and thrusters -----------------------------------------------------------------------
#define ESC_MIN_US 1100
#define ESC_NEUTRAL_US 1500
#define ESC_MAX_US 1900
#define ESC_DEADBAND_LOW_US 1472      // the Smart Drive / BTD150 dead band around neutral
#define ESC_DEADBAND_HIGH_US 1528
// Bench fit of the Seabotix BTD150: thrust = T_max c^2 forward, 0.75 T_max c^2 reverse, c the
// command from the edge of the dead band to the end of the range (2.2 kgf rated).
#define THRUST_MAX_FORWARD_N 21.575f
#define THRUST_MAX_REVERSE_N 16.181f
// Thrusters' lateral offsets from the centre line: port -0.40 m, starboard +0.40 m, all pointing ahead.
#define THRUSTER_Y_M 0.40f

// ---- Heading PID (yaw moment [N m] per rad of error) ------------------------------------------
// Pole placement on the first-order Nomoto model K = 0.22 rad/s per N m, T = 1.96 s at wn = 2 rad/s,
// zeta = 1 (Fossen's rule: Kp = m wn^2, Kd = 2 zeta wn m - d, Ki = wn/10 Kp, m = T/K, d = 1/K).
#define HEADING_KP 35.636f
#define HEADING_KI 7.127f
#define HEADING_KD 31.091f
#define RATE_FILTER_S 0.05f           // low-pass of the differenced compass heading
#define COMPASS_MOUNTING_DEG 0.0f     // the compass's forward axis, clockwise from the bow

// ---- Mission ----------------------------------------------------------------------------------
#define CRUISE_SURGE_N 20.0f
#define SLOW_RADIUS_M 8.0f
#define MIN_SURGE_FRACTION 0.3f
#define LOOKAHEAD_M 5.0f
#define HOLD_GAIN_N_PER_M 2.0f
#define HOLD_DAMPING_NS_PER_M 10.0f
#define SPEED_FILTER_S 2.0f
#define ACCEPTANCE_RADIUS_M 3.0f
#define LEG_TIMEOUT_S 150.0f
#define RETURN_HOME 1
#define SAMPLE_AVERAGE_S 10.0f        // probe readings averaged over the end of each hold
// Home and waypoints in 1e-7 degrees: a float has 24 bits, ~1 m at longitude 101 deg.
#define HOME_LAT_E7 32513000L
#define HOME_LON_E7 1017363000L
struct Waypoint {
  const char* name;
  long lat_e7, lon_e7;
  float hold_s;
};
static const Waypoint kWaypoints[] = {
    {"pasu_1", 32515000L, 1017364000L, 30.0f},
    {"pasu_2", 32517000L, 1017366000L, 30.0f},
    {"pasu_3", 32518500L, 1017369000L, 30.0f},
};

// ---- Heading test (MODE_PIN low): hold the start heading, then steps ---------------------------
struct HeadingStep {
  float t_s, heading_deg;
};
static const HeadingStep kHeadingSteps[] = {{10.0f, 30.0f}};

// ---- Failsafe ---------------------------------------------------------------------------------
#define GPS_TIMEOUT_MS 2000UL         // no valid RMC for this long: thrusters off (mission mode)
#define COMPASS_TIMEOUT_MS 1000UL     // no good compass reading for this long: thrusters off

// ---- Telemetry --------------------------------------------------------------------------------
#define TELEMETRY_PERIOD_MS 1000UL

// ---- Probe boards (analog outputs, 5 V reference, 10-bit ADC) ----------------------------------
// pH board: V = 0.357 V/pH * pH (DFRobot SEN0161 class, 0-14 pH -> 0-5 V).
// EC board: V = EC / 5000 uS/cm per V (0-20 mS/cm -> 0-4 V).
#define PH_PER_VOLT 2.8f
#define EC_US_CM_PER_VOLT 5000.0f

// ---- Compass: HMC5883L (Honeywell, 3-axis, I2C address 0x1E) -----------------------------------
#define HMC5883L_ADDRESS 0x1E
#define HMC5883L_CONFIG_A 0x00        // 0x70: 8 samples averaged, 15 Hz, normal
#define HMC5883L_CONFIG_B 0x01        // 0x20: gain 1090 LSB/gauss
#define HMC5883L_MODE 0x02            // 0x00: continuous measurement
#define HMC5883L_DATA_X_MSB 0x03      // X, Z, Y, each MSB first; -4096 on overflow
#define HMC5883L_STATUS 0x09          // bit 0 RDY
#define HMC5883L_ID_A 0x0A            // 'H', '4', '3'

#endif
