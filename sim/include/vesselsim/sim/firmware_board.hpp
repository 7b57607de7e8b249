#pragma once
// Firmware in the loop: the boat's own Arduino Mega sketch on the emulated ATmega2560
// (board/avr_board.hpp), behind the same step as the built-in autopilot (controllers/autopilot.hpp):
// both read only the sensors' readings and both write State::pwm.
//
// Each physics step, after the sensors have sampled (sensors.hpp):
//   - a new GPS fix is sent to UART1 as the module's $GPGGA + $GPRMC at its 9600 baud byte timing
//     (nmea_sentences.hpp): about 140 bytes, 0.15 s on the line, so the sketch has the fix that late;
//   - a new compass reading becomes an HMC5883L measurement: the field of the reading's heading h
//     (true heading + mounting + bias + noise, sensors.hpp) in the chip's axes, flat with x to the
//     bow, z up and so y to port: (H cos h, H sin h, -Z_down) with H = 0.40 gauss and Z_down =
//     -0.035 gauss (IGRF-13 near Kuala Lumpur, inclination about -5 deg; the heading does not depend
//     on them as long as the part does not overflow);
//   - the pH and EC probes' latest readings become the probe boards' volts on A0 / A1 (the
//     transfer functions of firmware/paper_autopilot/autopilot_config.h: pH / 2.8, EC / 5000);
//   - the MCU runs to round((t + dt) f_cpu) cycles from power on;
//   - each ESC's last decoded pulse width becomes its thruster's PWM; the sketch's Serial text goes to
//     DIR/firmware.log; its XBee lines ($TLM, $EVT, $SMP, $ALM) set the log's autopilot columns and
//     the mission's events.
// The run ends (status "firmware", exit 3) when the MCU crashes, resets, or no ESC has had a pulse
// for no_pulse_timeout_s.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vesselsim/controllers/autopilot.hpp"
#include "vesselsim/controllers/local_tangent_plane.hpp"

namespace vesselsim::board {
class AvrBoard;
}

namespace vesselsim::sim {

struct Model;
struct State;

// The compiled firmware (Model::firmware). Copyable.
struct FirmwareConfig {
  std::string source;          // the scenario's autopilot.firmware, absolute: an ELF or a sketch folder
  std::string elf;             // the ELF that runs (a folder's cached build)
  std::string sha256;          // of the ELF
  std::string mcu = "atmega2560";
  double f_cpu_hz = 16e6;      // [Hz]
  bool mission_mode = true;    // the sketch's mode switch (PA0): high flies the mission, low the heading test
  double gps_baud = 9600;      // [bit/s]
  double no_pulse_timeout_s = 2;
  double utc0 = 0;             // [s since 1970] of t = 0, for the NMEA time
  double origin_height_m = 0;  // [m] for GGA
  int ph_probe = -1, ec_probe = -1;  // indices in Model::probes feeding A0 and A1, -1 without
  std::vector<std::size_t> escs;     // the model thruster each ESC output drives (port fore, stbd fore, port aft, stbd aft)
};

// The board's run-time side, carried in State::firmware. Not copyable (the MCU is simavr's): State
// copies share one board, so a copied State does not resume the firmware independently; the step
// advances the shared board once per step, as a run does.
struct FirmwareBoard {
  explicit FirmwareBoard(const FirmwareConfig& config);
  ~FirmwareBoard();
  FirmwareBoard(const FirmwareBoard&) = delete;
  FirmwareBoard& operator=(const FirmwareBoard&) = delete;

  std::unique_ptr<board::AvrBoard> mcu;
  std::string log;                  // everything the sketch printed on Serial (DIR/firmware.log)
  std::string xbee_partial;         // bytes of the XBee line not yet ended
  std::vector<std::string> xbee_lines;  // "t_s <line>": what the sketch sent to the shore
  long gps_sequence = -1;           // the last fix sent
  std::vector<controllers::MissionEvent> events;  // from its $EVT lines
  controllers::MissionPhase phase = controllers::MissionPhase::kTransit;
  bool aborted = false;
  double wall_time_s = 0;           // [s] spent in the MCU
};

std::shared_ptr<FirmwareBoard> StartFirmware(const Model& m);

// The board's counters for the summary.
struct FirmwareStats {
  std::uint64_t cycles = 0;   // from power on
  long serial_overruns = 0, i2c_naks = 0, resets = 0;
  std::size_t xbee_lines = 0;
};
FirmwareStats Stats(const FirmwareBoard& board);

// The firmware's part of a step (see above); sets s.status and s.reason when the board fails.
void StepFirmware(const Model& m, State& s);

// The mission's events, phase and abort as the boat's autopilot (built-in or firmware) records them.
const std::vector<controllers::MissionEvent>& MissionEvents(const State& s);
controllers::MissionPhase MissionPhaseOf(const State& s);
bool MissionAborted(const State& s);

}  // namespace vesselsim::sim
