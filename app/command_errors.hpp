#pragma once
// The two ways a command-line mistake is told: as an input error naming the flag (thrown by a command,
// caught by the dispatcher like a scenario's), or printed as "vesselsim <command>: ..." with exit 2.
#include <ostream>
#include <string>

#include "vesselsim/scenario/input_error.hpp"

namespace vesselsim::app {

// A bad value of `flag` ("--periods"): what was expected and what was found, sourced "command line".
scenario::InputError CommandLineError(const std::string& flag, const std::string& expected, const std::string& found);

// An output folder a command cannot or must not fill: the folder, what was expected and what was found.
scenario::InputError OutputFolderError(const std::string& folder, const std::string& expected, const std::string& found);

// Prints "vesselsim <command>: <message>" ("vesselsim: <message>" without a command) on err and
// returns kBadInput.
int ReportBadInput(std::ostream& err, const std::string& command, const std::string& message);

}  // namespace vesselsim::app
