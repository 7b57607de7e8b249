#pragma once
// A request from outside to end the run at its next step (issue #11, interruption): a signal handler
// (SIGINT, SIGTERM) stores the signal's number, Run (run.hpp) reads it before every step and ends the
// run with status `interrupted`, so what was measured until then is written. One per process, as
// signals are. A lock-free atomic, so that storing to it is async-signal-safe.
namespace vesselsim::record {

// Async-signal-safe: may be called from a signal handler. The first request is kept.
void RequestStop(int signal) noexcept;

// The signal that asked the run to stop; 0 when none has.
int StopSignal() noexcept;

// Forgets a request (tests; a process that starts a new run after an interrupted one).
void ClearStopRequest() noexcept;

// "SIGINT", "SIGTERM", "SIGHUP", else "a signal".
const char* SignalName(int signal) noexcept;

}  // namespace vesselsim::record
