#pragma once
// What every command file shares with the dispatcher (cli.cpp): the exit codes, and the work a parsed
// subcommand leaves behind for the dispatcher to run.
#include <functional>
#include <ostream>
#include <utility>

#include <CLI/CLI.hpp>

namespace vesselsim::app {

// Exit codes everywhere (README, the command line).
constexpr int kOk = 0;
constexpr int kInternal = 1;        // a failure of ours
constexpr int kBadInput = 2;        // the input is wrong: nothing is written
constexpr int kAbnormal = 3;        // the run ended early (diverged, capsized, sank): what it measured is written
constexpr int kPicturesFailed = 4;  // the results are written; their plots or frames could not be made
constexpr int kWriteFailed = 5;     // a result could not be written (disk full, I/O error): nothing is published
// A run that a signal ended exits 128 + the signal (130 SIGINT, 143 SIGTERM: stop_on_signals.hpp).

// The work of the one subcommand the command line named, its parsed arguments bound; empty until
// parsing selects one. Copyable.
using Command = std::function<int(std::ostream& out, std::ostream& err)>;

// Makes `work` the selected command once `cmd` has been parsed. CLI11 calls a subcommand's callback
// only when that subcommand was given and the whole line parsed, so nothing runs during parsing.
inline void SelectWhenParsed(CLI::App& cmd, Command& selected, Command work) {
  cmd.callback([&selected, work = std::move(work)] { selected = work; });
}

}  // namespace vesselsim::app
