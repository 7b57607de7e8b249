// The dispatcher: a list of the commands, the parse, and the mapping of what went wrong to an exit
// code. Each command lives in its own file.
//
// Adding a command, say `vesselsim bem` (issue #12), is a new file pair and one line here:
//
//   app/bem_command.hpp  struct BemArgs { ... };                        // its options, as parsed
//                        void AddBemCommand(CLI::App& app, Command& selected);
//                        int DoBem(const BemArgs& a, std::ostream& out);  // the work
//   app/bem_command.cpp  void AddBemCommand(CLI::App& app, Command& selected) {
//                          const auto a = std::make_shared<BemArgs>();  // lives in the callback, as long as app
//                          CLI::App* cmd = app.add_subcommand("bem", "one line for --help");
//                          cmd->add_option("scenario", a->scenario, "scenario YAML file")->required();
//                          SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream&) { return DoBem(*a, out); });
//                        }
//   here                 AddBemCommand(app, selected);  in the list below, whose order is --help's
//   app/CMakeLists.txt   bem_command.cpp
//
// The work returns an exit code (command.hpp: kOk, kAbnormal, kPicturesFailed, 128 + a signal) and reports bad input
// by throwing scenario::InputError (CommandLineError(flag, expected, found) for an option): it is
// caught here, once, and exits 2; a file that could not be written (record::WriteError) exits 5.
// Output folders of results (run, rao, calibrate, manoeuvre) are a StagedFolder (staged_folder.hpp),
// probed and locked before the work, filled in a staging folder and published whole with a
// summary.json naming the run and its files, so that bad input or a failure publishes nothing.
#include "cli.hpp"

#include <optional>

#include <CLI/CLI.hpp>

#include "autopilot_command.hpp"
#include "bem_command.hpp"
#include "calibrate_command.hpp"
#include "command.hpp"
#include "command_errors.hpp"
#include "decay_command.hpp"
#include "hydrostatics_command.hpp"
#include "manoeuvre_command.hpp"
#include "rao_command.hpp"
#include "render_command.hpp"
#include "run_command.hpp"
#include "sweep_command.hpp"
#include "firmware_command.hpp"
#include "validate_command.hpp"
#include "vesselsim/analysis/decay_analysis.hpp"
#include "vesselsim/record/atomic_file.hpp"
#include "vesselsim/scenario/input_error.hpp"
#include "wqi_command.hpp"

namespace vesselsim::app {
namespace {

// The exit code where parsing ends the command line (help, or a usage error); nothing to run then.
std::optional<int> Parse(CLI::App& app, int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kOk;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return kOk;
  } catch (const CLI::ParseError& e) {
    return ReportBadInput(err, "", std::string(e.what()) + "\nrun 'vesselsim --help' for usage");
  }
  return std::nullopt;
}

// Runs the selected command; bad input (DESIGN.md, errors) is caught here and nowhere else.
int RunSelected(const Command& selected, std::ostream& out, std::ostream& err) {
  if (!selected) return kInternal;  // parsing succeeded without a command: a registration without SelectWhenParsed
  try {
    return selected(out, err);
  } catch (const scenario::InputError& e) {
    err << e.what() << "\n";  // the diagnostics name their file, line and key themselves
    return kBadInput;
  } catch (const analysis::DecayError& e) {
    return ReportBadInput(err, "decay", e.what());
  } catch (const record::WriteError& e) {
    err << "vesselsim: " << e.what() << " (nothing of it is published)\n";
    return kWriteFailed;
  } catch (const std::exception& e) {
    err << "vesselsim: internal error: " << e.what() << "\n";
    return kInternal;
  }
}

}  // namespace

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"vesselsim: 6-DOF simulator of small autonomous surface vehicles", "vesselsim"};
  app.require_subcommand(1);
  Command selected;
  AddRunCommand(app, selected);
  AddRenderCommand(app, selected);
  AddValidateCommand(app, selected);
  AddHydrostaticsCommand(app, selected);
  AddDecayCommand(app, selected);
  AddRaoCommand(app, selected);
  AddCalibrateCommand(app, selected);
  AddAutopilotCommand(app, selected);
  AddManoeuvreCommand(app, selected);
  AddWqiCommand(app, selected);
  AddBemCommand(app, selected);
  AddSweepCommand(app, selected);
  AddFirmwareCommand(app, selected);
  if (const std::optional<int> code = Parse(app, argc, argv, out, err)) return *code;
  return RunSelected(selected, out, err);
}

}  // namespace vesselsim::app
