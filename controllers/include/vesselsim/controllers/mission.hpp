#pragma once
// The sampling mission as the boat's firmware runs it: a state machine over pre-programmed waypoints.
//
//   transit(i) --within acceptance radius--> hold(i) --hold time elapsed (sample taken)--> transit(i+1)
//   transit(last) ... hold(last) --> return (to home) --> done (holding station at home)
//   transit(i) --leg timeout--> return (aborted) or, without return_home, aborted (thrusters off)
//
// Positions are metres north/east of home in the firmware's local tangent plane. Every transition is
// recorded as an event with the firmware's time, as the boat's telemetry would log it.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vesselsim::controllers {

struct MissionWaypoint {
  std::string name;
  Eigen::Vector2d north_east = Eigen::Vector2d::Zero();  // [m] from home
  double hold_s = 0;                                     // [s] station keeping while sampling
};

struct MissionConfig {
  std::vector<MissionWaypoint> waypoints;
  double acceptance_radius = 3.0;  // [m] arrival, and the radius the hold counts time in
  double leg_timeout = 300;        // [s] a transit leg taking longer aborts the mission
  bool return_home = true;
};

enum class MissionPhase { kTransit, kHold, kReturn, kDone, kAborted };
const char* ToString(MissionPhase p);

struct MissionEvent {
  double t = 0;          // [s] firmware time
  int waypoint = -1;     // index, -1 for home
  std::string what;      // arrived, sampled, timeout, home
};

// Copyable value: the plan is shared and immutable, the phase and events are its own.
class Mission {
 public:
  explicit Mission(MissionConfig config);

  // Advances the state machine with the firmware's estimate of the position at time t.
  void Update(double t, const Eigen::Vector2d& position);

  MissionPhase phase() const { return phase_; }
  int index() const { return index_; }  // the waypoint being approached or held; -1 at home
  // The leg being steered: from where it started to its target.
  const Eigen::Vector2d& leg_start() const { return leg_start_; }
  Eigen::Vector2d target() const;
  bool holding() const { return phase_ == MissionPhase::kHold || phase_ == MissionPhase::kDone; }
  bool aborted() const { return aborted_; }
  const std::vector<MissionEvent>& events() const { return events_; }
  const MissionConfig& config() const { return *config_; }

 private:
  void StartLeg(double t, const Eigen::Vector2d& from, int index, MissionPhase phase);

  std::shared_ptr<const MissionConfig> config_;
  MissionPhase phase_ = MissionPhase::kTransit;
  int index_ = 0;
  bool started_ = false, aborted_ = false;
  double leg_start_t_ = 0, hold_start_t_ = 0;
  Eigen::Vector2d leg_start_ = Eigen::Vector2d::Zero();
  std::vector<MissionEvent> events_;
};

}  // namespace vesselsim::controllers
