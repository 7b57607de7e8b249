#pragma once
// The JSON reports of the command line's analysis tools (`vesselsim hydrostatics --json`,
// `autopilot analyze --json`, `wqi --json`), here below app/ so that the Python module prints the same
// numbers from the same code.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/controllers/heading_loop.hpp"
#include "vesselsim/controllers/transfer_function.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::record {

// HydrostaticsJson(model) with the analytic natural periods ("analytic": heave, roll, pitch [s]).
nlohmann::json HydrostaticsWithPeriodsJson(const sim::Model& model);

// The factor from a log column's unit to SI for the decay analysis (DecayOptions::to_si): pi / 180 for a
// column named *_deg, else 1.
double DecayColumnToSi(const std::string& column);

// The seed paper's yaw-rate model r/delta, the default plant of `autopilot analyze`.
controllers::TransferFunction PaperYawRatePlant();

// What the heading-loop analysis found; the JSON and the CLI's text are both printed from it. Copyable.
struct HeadingLoopAnalysis {
  controllers::PidGains gains;
  std::vector<controllers::Complex> plant_poles, closed_poles;
  bool plant_stable = false, stable = false;
  std::optional<controllers::StepMetrics> step;  // of the closed loop, when it is stable and not too stiff
  bool step_too_stiff = false;                   // stable, but its poles span too much to simulate the step
  controllers::Margins margins;                  // of the open loop
  double pole_backward_error = 0;  // controllers::RootBackwardError of closed_poles
  controllers::DerivativeOn derivative_on = controllers::DerivativeOn::kMeasurement;  // of the step
};
// The PID heading loop on yaw-rate plant `plant`, psi = r / s, in negative feedback on the heading; its
// step with the derivative on the measured rate, as the firmware runs it (controllers/heading_loop.hpp),
// or on the error.
HeadingLoopAnalysis AnalyseHeadingLoop(const controllers::TransferFunction& plant, const controllers::PidGains& gains,
                                       controllers::DerivativeOn derivative_on = controllers::DerivativeOn::kMeasurement);
nlohmann::json HeadingLoopJson(const HeadingLoopAnalysis& analysis);

// The DOE WQI with its sub-indices and the INWQS classes of one set of values: DO [% saturation], BOD,
// COD, ammoniacal nitrogen, suspended solids [mg/L], pH, and DO [mg/L] for its INWQS class.
nlohmann::json WqiJson(double do_pct, double bod, double cod, double an, double ss, double ph, double do_mg_l);

}  // namespace vesselsim::record
