#pragma once
// Standard manoeuvring tests flown on the 6-DOF boat by its own firmware (ITTC Recommended
// Procedure 7.5-04-02-01; IMO MSC.137(76) criteria), and the Nomoto models identified from them.
//   zigzag: z/z tests (10/10 and 20/20 by default): yaw command +-z "rudder degrees" switched when
//           the heading passes +-z from the approach heading; first and second overshoot angles,
//           time to the first switch, period.
//   turn:   hard over (35 rudder degrees = the largest yaw moment the thrusters give): advance and
//           transfer at 90 deg of heading change, tactical diameter at 180 deg, steady turning
//           diameter 2 U / r and speed loss.
//   step:   a yaw-moment step of `delta` rudder degrees; the first-order fit's K and T.
// A rudder degree is (1 / 35) of the largest yaw moment, so that a differential-thrust boat can be
// compared with the rudder boats the criteria were written for.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vesselsim/controllers/nomoto_identification.hpp"
#include "vesselsim/record/run.hpp"
#include "vesselsim/scenario/scenario.hpp"

namespace vesselsim::experiments {

struct ManoeuvreOptions {
  std::vector<double> angles_deg;  // zigzag: z of each z/z test (default 10 and 20); step: delta (10); turn: 35
  double approach_s = 20;          // [s] straight run at cruise thrust before the manoeuvre
  double duration_s = 90;          // [s] after the approach
  // Called as each test ends, with how many have and how many there are (a progress line); may be
  // empty. Called from the pool's threads.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct ManoeuvreTest {
  std::string name;              // "10/10 zig-zag", "turning circle 35", "step 10"
  nlohmann::json figures;        // the test's figures, SI with unit suffixes
  controllers::NomotoFit nomoto;
  record::RunResult run;
};

// Runs the manoeuvre `type` (zigzag, turn, step) on the scenario's vessel. The scenario needs heading
// gains for the approach (autopilot.heading, or a vessel Nomoto model to design them on); its
// autopilot mode and schedule are replaced. Throws InputError where the scenario cannot fly it.
std::vector<ManoeuvreTest> RunManoeuvre(const scenario::Scenario& scenario, const std::string& type, const ManoeuvreOptions& o);

nlohmann::json ManoeuvreJson(const std::vector<ManoeuvreTest>& tests);

}  // namespace vesselsim::experiments
