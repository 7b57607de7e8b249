#include "vesselsim/record/stop_request.hpp"

#include <atomic>
#include <csignal>

namespace vesselsim::record {
namespace {

// A handler may only store to a lock-free atomic (or a volatile sig_atomic_t): C++17 [support.signal].
static_assert(std::atomic<int>::is_always_lock_free);
std::atomic<int> stop_signal{0};

}  // namespace

void RequestStop(int signal) noexcept {
  int none = 0;
  stop_signal.compare_exchange_strong(none, signal);
}

int StopSignal() noexcept { return stop_signal.load(); }

void ClearStopRequest() noexcept { stop_signal.store(0); }

const char* SignalName(int signal) noexcept {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

}  // namespace vesselsim::record
