#pragma once
// An Arduino Mega 2560 emulated instruction by instruction by simavr (libsimavr): the ATmega2560 at
// f_cpu, with the boat's parts on its pins:
//   UART1 (GPS, Serial1)  <- NMEA bytes, each handed over when its stop bit ends at the GPS's baud
//   UART0 (Serial)        -> the sketch's prints, kept as text (DIR/firmware.log)
//   UART2 (XBee, Serial2) -> bytes to the radio
//   TWI                   <-> an HMC5883L at 0x1E (hmc5883l.hpp); a START to another address is NAKed
//   ADC0..15              <- volts
//   PA0 (pin 22)          <- the mode switch
//   OC5A/B/C (PL3/4/5, pins 46/45/44), OC1A (PB5, pin 11) -> servo pulses (servo_pulse_decoder.hpp)
// simavr's own throttles are switched off: its idle sleep (it would usleep in real time) and its
// UARTs' poll-sleep and stdio echo. A sleeping sketch lets simavr jump to the next timer event.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "vesselsim/board/hmc5883l.hpp"
#include "vesselsim/board/servo_pulse_decoder.hpp"
#include "vesselsim/board/uart_schedule.hpp"

namespace vesselsim::board {

struct BoardConfig {
  std::filesystem::path elf;
  double f_cpu_hz = 16e6;     // [Hz] the Mega's crystal
  double gps_baud = 9600;     // [bit/s] the GPS module's rate, 8N1
};

struct BoardCounters {
  long serial_overruns = 0;   // GPS bytes lost: the UART's receive FIFO was full when they completed
  long i2c_naks = 0;          // START to an address no part answers
  long resets = 0;            // MCU resets after power on (watchdog, a jump to 0)
};

// Not copyable (owns the simavr core, whose peripherals point at each other); movable only by
// pointer. The State holds it through a shared pointer (sim/state.hpp says what that means).
class AvrBoard {
 public:
  static constexpr int kEscs = 4;
  // Loads and resets the MCU; throws FirmwareError (firmware_elf.hpp) for a bad ELF.
  explicit AvrBoard(BoardConfig config);
  ~AvrBoard();
  AvrBoard(const AvrBoard&) = delete;
  AvrBoard& operator=(const AvrBoard&) = delete;

  // Inputs, effective from the current cycle.
  void SendGps(const std::string& bytes);
  void SetCompassField(double x_gauss, double y_gauss, double z_gauss);
  void SetAdcVolts(int channel, double volts);
  void SetPin(char port, int bit, bool high);

  // Runs until `cycle` (absolute, from power on), or until the MCU stops. False when it crashed or
  // stopped; reason() says why.
  bool RunTo(std::uint64_t cycle);

  std::uint64_t cycle() const;
  double f_cpu_hz() const { return config_.f_cpu_hz; }
  const ServoPulseDecoder& esc(int i) const { return escs_[static_cast<std::size_t>(i)]; }
  // Text the sketch printed on Serial / sent on the XBee port since the last call.
  std::string TakeSerial();
  std::string TakeXbee();
  const BoardCounters& counters() const { return counters_; }
  const std::string& reason() const { return reason_; }
  const Hmc5883l& compass() const { return compass_; }

  struct Sim;  // simavr glue (avr_board.cpp)

 private:
  friend struct BoardHooks;
  BoardConfig config_;
  std::unique_ptr<Sim> sim_;
  UartSchedule gps_;
  Hmc5883l compass_;
  std::array<ServoPulseDecoder, kEscs> escs_;
  std::string serial_, xbee_;
  BoardCounters counters_;
  std::string reason_;
};

}  // namespace vesselsim::board
