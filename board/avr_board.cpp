#include "vesselsim/board/avr_board.hpp"

#include <simavr/avr_adc.h>
#include <simavr/avr_ioport.h>
#include <simavr/avr_timer.h>
#include <simavr/avr_twi.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <simavr/sim_io.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "vesselsim/board/firmware_elf.hpp"
#include "elf_firmware_memory.hpp"

namespace vesselsim::board {

// The simavr core and the hooks that tie its IRQs to this board's parts.
struct AvrBoard::Sim {
  avr_io_t reset_watch{};     // first: an io module whose reset hook counts MCU resets
  AvrBoard* board = nullptr;
  avr_t* avr = nullptr;
  avr_uart_t* gps_uart = nullptr;
  avr_irq_t* gps_in = nullptr;
  avr_irq_t* twi_in = nullptr;
  std::uint8_t selected = 0;  // the I2C address byte of the transaction, 0 when not ours
  bool timer_armed = false;
  bool powered = false;

  ~Sim() {
    if (avr) avr_terminate(avr);
    std::free(avr);
  }
};

namespace {

void NoSleep(avr_t*, avr_cycle_count_t) {}  // simavr's default usleeps to keep real time

// simavr's messages to stdout would mix with the command line's output: only its errors are kept.
void QuietLogger(avr_t*, const int level, const char* format, va_list ap) {
  if (level <= LOG_ERROR) std::vfprintf(stderr, format, ap);
}

// Bytes waiting in a UART's receive FIFO (simavr's fifo_declare.h arithmetic; its accessor is not
// instantiated in the installed headers).
unsigned Unread(const avr_uart_t& u) {
  return static_cast<unsigned>((u.input.write + uart_fifo_fifo_size) - u.input.read) & (uart_fifo_fifo_size - 1);
}

avr_uart_t* FindUart(avr_t* avr, char name) {
  for (avr_io_t* io = avr->io_port; io; io = io->next) {
    if (io->kind && std::strcmp(io->kind, "uart") == 0 && reinterpret_cast<avr_uart_t*>(io)->name == name) {
      return reinterpret_cast<avr_uart_t*>(io);
    }
  }
  return nullptr;
}

}  // namespace

// Hooks with access to the board's private parts.
struct BoardHooks {
  static void CountReset(avr_io_t* io) {
    auto* sim = reinterpret_cast<AvrBoard::Sim*>(io);  // reset_watch is Sim's first member
    if (sim->powered) ++sim->board->counters_.resets;
  }
  static void SerialOut(avr_irq_t*, uint32_t value, void* param) {
    static_cast<AvrBoard*>(param)->serial_.push_back(static_cast<char>(value));
  }
  static void XbeeOut(avr_irq_t*, uint32_t value, void* param) {
    static_cast<AvrBoard*>(param)->xbee_.push_back(static_cast<char>(value));
  }
  // A timer's compare output (simavr raises its level on the timer's COMP IRQ, not on the port pin).
  template <int kEsc>
  static void Pin(avr_irq_t*, uint32_t value, void* param) {
    auto* b = static_cast<AvrBoard*>(param);
    b->escs_[kEsc].Edge(value != 0, b->sim_->avr->cycle);
  }
  // TWI master -> slave (simavr's i2c_eeprom part shows the protocol): address bytes carry R/W in bit 0.
  static void Twi(avr_irq_t*, uint32_t value, void* param) {
    auto* b = static_cast<AvrBoard*>(param);
    AvrBoard::Sim& s = *b->sim_;
    avr_twi_msg_irq_t v;
    v.u.v = value;
    if (v.u.twi.msg & TWI_COND_STOP) s.selected = 0;
    if (v.u.twi.msg & TWI_COND_START) {
      s.selected = 0;
      if ((v.u.twi.addr >> 1) == Hmc5883l::kAddress) {
        s.selected = v.u.twi.addr;
        if (!(v.u.twi.addr & 1)) b->compass_.BeginWrite();
        avr_raise_irq(s.twi_in, avr_twi_irq_msg(TWI_COND_ACK, s.selected, 1));
      } else {
        ++b->counters_.i2c_naks;
      }
    }
    if (!s.selected) return;
    if (v.u.twi.msg & TWI_COND_WRITE) {
      avr_raise_irq(s.twi_in, avr_twi_irq_msg(TWI_COND_ACK, s.selected, 1));
      b->compass_.Write(v.u.twi.data);
    }
    if (v.u.twi.msg & TWI_COND_READ) avr_raise_irq(s.twi_in, avr_twi_irq_msg(TWI_COND_READ, s.selected, b->compass_.Read()));
  }
  // Hands the GPS bytes over as they complete. simavr queues them in the UART's 64-byte FIFO and
  // presents them to the sketch one every 11 bit times (it counts a parity bit that 8N1 has not), so
  // the sketch sees a 140-byte fix some 14 ms later than the line delivers it; a byte finding that
  // FIFO full (the sketch not reading its serial port at all) is lost and counted as an overrun.
  static avr_cycle_count_t GpsByte(avr_t* avr, avr_cycle_count_t when, void* param) {
    auto* b = static_cast<AvrBoard*>(param);
    while (auto byte = b->gps_.Take(when)) {
      if (b->sim_->gps_uart && Unread(*b->sim_->gps_uart) >= uart_fifo_fifo_size - 1) {
        ++b->counters_.serial_overruns;
      } else {
        avr_raise_irq(b->sim_->gps_in, *byte);
      }
    }
    const auto next = b->gps_.next_due();
    b->sim_->timer_armed = next.has_value();
    (void)avr;
    return next ? *next : 0;
  }
};

AvrBoard::AvrBoard(BoardConfig config)
    : config_(std::move(config)), sim_(std::make_unique<Sim>()), gps_(config_.gps_baud, config_.f_cpu_hz),
      escs_{ServoPulseDecoder(config_.f_cpu_hz), ServoPulseDecoder(config_.f_cpu_hz), ServoPulseDecoder(config_.f_cpu_hz),
            ServoPulseDecoder(config_.f_cpu_hz)} {
  CheckFirmwareElf(config_.elf);
  Sim& s = *sim_;
  s.board = this;
  avr_global_logger_set(QuietLogger);
  elf_firmware_t fw{};
  if (elf_read_firmware(config_.elf.c_str(), &fw) != 0) throw FirmwareError("firmware " + config_.elf.string() + ": simavr could not read it");
  s.avr = avr_make_mcu_by_name("atmega2560");
  if (!s.avr) throw FirmwareError("simavr has no atmega2560 core");
  avr_init(s.avr);
  s.avr->log = 0;
  fw.frequency = static_cast<uint32_t>(config_.f_cpu_hz);
  avr_load_firmware(s.avr, &fw);
  FreeElfFirmware(fw);
  s.avr->frequency = static_cast<uint32_t>(config_.f_cpu_hz);
  s.avr->sleep = NoSleep;
  s.reset_watch.kind = "vesselsim_reset_watch";
  s.reset_watch.reset = BoardHooks::CountReset;
  avr_register_io(s.avr, &s.reset_watch);
  for (char u : {'0', '1', '2', '3'}) {
    uint32_t flags = 0;  // no poll-sleep, no stdio echo
    avr_ioctl(s.avr, AVR_IOCTL_UART_SET_FLAGS(u), &flags);
  }
  avr_irq_register_notify(avr_io_getirq(s.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), BoardHooks::SerialOut, this);
  avr_irq_register_notify(avr_io_getirq(s.avr, AVR_IOCTL_UART_GETIRQ('2'), UART_IRQ_OUTPUT), BoardHooks::XbeeOut, this);
  s.gps_in = avr_io_getirq(s.avr, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_INPUT);
  s.gps_uart = FindUart(s.avr, '1');
  s.twi_in = avr_io_getirq(s.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(s.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT), BoardHooks::Twi, this);
  // ESCs: OC5A/B/C (PL3/4/5, pins 46/45/44) and OC1A (PB5, pin 11).
  avr_irq_register_notify(avr_io_getirq(s.avr, AVR_IOCTL_TIMER_GETIRQ('5'), TIMER_IRQ_OUT_COMP + 0), BoardHooks::Pin<0>, this);
  avr_irq_register_notify(avr_io_getirq(s.avr, AVR_IOCTL_TIMER_GETIRQ('5'), TIMER_IRQ_OUT_COMP + 1), BoardHooks::Pin<1>, this);
  avr_irq_register_notify(avr_io_getirq(s.avr, AVR_IOCTL_TIMER_GETIRQ('5'), TIMER_IRQ_OUT_COMP + 2), BoardHooks::Pin<2>, this);
  avr_irq_register_notify(avr_io_getirq(s.avr, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_COMP + 0), BoardHooks::Pin<3>, this);
  s.powered = true;
}

AvrBoard::~AvrBoard() = default;

void AvrBoard::SendGps(const std::string& bytes) {
  gps_.Queue(bytes, sim_->avr->cycle);
  if (!sim_->timer_armed && gps_.next_due()) {
    const std::uint64_t due = *gps_.next_due();
    const std::uint64_t now = sim_->avr->cycle;
    avr_cycle_timer_register(sim_->avr, due > now ? due - now : 1, BoardHooks::GpsByte, this);
    sim_->timer_armed = true;
  }
}

void AvrBoard::SetCompassField(double x, double y, double z) { compass_.Measure(x, y, z); }

void AvrBoard::SetAdcVolts(int channel, double volts) {
  avr_raise_irq(avr_io_getirq(sim_->avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + channel),
                static_cast<uint32_t>(std::lround(std::max(0.0, volts) * 1000)));
}

// Driven from outside, as a switch to ground or to 5 V: simavr's "external" pin state survives the
// sketch's own pull-up (a raised pin IRQ would be overwritten by its write to PORTx).
void AvrBoard::SetPin(char port, int bit, bool high) {
  avr_ioport_external_t e{};
  e.name = static_cast<unsigned long>(port) & 0x7f;
  const auto pin = static_cast<unsigned char>(1u << bit);  // bit-fields of 8 bits
  e.mask = pin & 0xffu;
  e.value = high ? pin & 0xffu : 0u;
  avr_ioctl(sim_->avr, AVR_IOCTL_IOPORT_SET_EXTERNAL(port), &e);
  avr_raise_irq(avr_io_getirq(sim_->avr, AVR_IOCTL_IOPORT_GETIRQ(port), bit), high ? 1 : 0);
}

std::uint64_t AvrBoard::cycle() const { return sim_->avr->cycle; }

bool AvrBoard::RunTo(std::uint64_t target) {
  avr_t* avr = sim_->avr;
  while (avr->cycle < target) {
    const int state = avr_run(avr);
    if (state == cpu_Done || state == cpu_Crashed) {
      char pc[32];
      std::snprintf(pc, sizeof pc, "0x%05x", static_cast<unsigned>(avr->pc));
      reason_ = std::string(state == cpu_Crashed ? "firmware crashed at pc " : "firmware stopped (sleep with interrupts off) at pc ") + pc;
      return false;
    }
  }
  return true;
}

std::string AvrBoard::TakeSerial() { return std::exchange(serial_, {}); }
std::string AvrBoard::TakeXbee() { return std::exchange(xbee_, {}); }

}  // namespace vesselsim::board
