#include "validate_command.hpp"

#include <memory>

#include "frames.hpp"
#include "hydrostatics_command.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::app {

void AddValidateCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<ValidateArgs>();  // owned by the callback, so it lives as long as app
  CLI::App* cmd = app.add_subcommand("validate", "check a scenario without running it");
  cmd->add_option("scenario", a->scenario, "scenario YAML file")->required();
  SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream&) { return DoValidate(*a, out); });
}

int DoValidate(const ValidateArgs& a, std::ostream& out) {
  const scenario::Scenario scenario = scenario::LoadScenario(a.scenario);
  CheckedFrameOptions(scenario.render, {});  // the render section's camera and sizes
  const auto model = sim::Compile(scenario);
  out << a.scenario << ": valid (" << model->run.name << ", " << model->hull_B.TriangleCount() << " hull triangles)\n";
  PrintHydrostatics(*model, out);
  for (const std::string& w : model->warnings) out << "  warning: " << w << "\n";
  return kOk;
}

}  // namespace vesselsim::app
