#include "stop_on_signals.hpp"

#include "vesselsim/record/stop_request.hpp"

namespace vesselsim::app {
namespace {

extern "C" void AskTheRunToStop(int signal) { record::RequestStop(signal); }  // async-signal-safe: one atomic store

}  // namespace

StopOnSignals::StopOnSignals() {
  record::ClearStopRequest();
  struct sigaction action {};
  action.sa_handler = AskTheRunToStop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;  // once; system calls in flight carry on
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int InterruptedExitCode(int signal) { return 128 + signal; }

}  // namespace vesselsim::app
