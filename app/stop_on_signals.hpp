#pragma once
// Ctrl-C and kill on a long run (issue #11, interruption): while a StopOnSignals lives, SIGINT and
// SIGTERM do not kill the process but ask the run to end at its next step (record::RequestStop), so
// that what it measured is written with status `interrupted`. The handlers reset themselves when they
// fire (SA_RESETHAND): a second Ctrl-C kills the process as before, and a run folder left half-staged
// by it is recognised as stale and removed by the next run (staged_folder.hpp).
#include <csignal>

namespace vesselsim::app {

// Not copyable or movable: it restores the handlers it replaced when it goes.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction previous_int_{}, previous_term_{};
};

// The exit code of a run a signal ended: 128 + the signal, as a shell reports a process the signal
// killed (130 for SIGINT, 143 for SIGTERM).
int InterruptedExitCode(int signal);

}  // namespace vesselsim::app
