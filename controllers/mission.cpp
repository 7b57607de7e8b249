#include "vesselsim/controllers/mission.hpp"

namespace vesselsim::controllers {

const char* ToString(MissionPhase p) {
  switch (p) {
    case MissionPhase::kTransit: return "transit";
    case MissionPhase::kHold: return "hold";
    case MissionPhase::kReturn: return "return";
    case MissionPhase::kDone: return "done";
    case MissionPhase::kAborted: return "aborted";
  }
  return "unknown";
}

Mission::Mission(MissionConfig config) : config_(std::make_shared<const MissionConfig>(std::move(config))) {
  if (config_->waypoints.empty()) {
    phase_ = config_->return_home ? MissionPhase::kReturn : MissionPhase::kDone;
    index_ = -1;
  }
}

Eigen::Vector2d Mission::target() const {
  if (index_ < 0) return Eigen::Vector2d::Zero();  // home
  return config_->waypoints[static_cast<std::size_t>(index_)].north_east;
}

void Mission::StartLeg(double t, const Eigen::Vector2d& from, int index, MissionPhase phase) {
  index_ = index;
  phase_ = phase;
  leg_start_ = from;
  leg_start_t_ = t;
}

void Mission::Update(double t, const Eigen::Vector2d& position) {
  if (!started_) {
    started_ = true;
    leg_start_ = position;
    leg_start_t_ = t;
  }
  const double distance = (target() - position).norm();
  const double r = config_->acceptance_radius;
  switch (phase_) {
    case MissionPhase::kTransit:
      if (distance <= r) {
        phase_ = MissionPhase::kHold;
        hold_start_t_ = t;
        events_.push_back({t, index_, "arrived"});
      } else if (t - leg_start_t_ > config_->leg_timeout) {
        events_.push_back({t, index_, "timeout"});
        aborted_ = true;
        if (config_->return_home) {
          StartLeg(t, position, -1, MissionPhase::kReturn);
        } else {
          phase_ = MissionPhase::kAborted;
        }
      }
      break;
    case MissionPhase::kHold:
      if (t - hold_start_t_ >= config_->waypoints[static_cast<std::size_t>(index_)].hold_s) {
        events_.push_back({t, index_, "sampled"});
        const Eigen::Vector2d here = target();
        if (static_cast<std::size_t>(index_ + 1) < config_->waypoints.size()) {
          StartLeg(t, here, index_ + 1, MissionPhase::kTransit);
        } else if (config_->return_home) {
          StartLeg(t, here, -1, MissionPhase::kReturn);
        } else {
          phase_ = MissionPhase::kDone;
        }
      }
      break;
    case MissionPhase::kReturn:
      if (distance <= r) {
        phase_ = MissionPhase::kDone;
        events_.push_back({t, -1, "home"});
      } else if (!aborted_ && t - leg_start_t_ > config_->leg_timeout) {
        events_.push_back({t, -1, "timeout"});
        aborted_ = true;
        phase_ = MissionPhase::kAborted;
      }
      break;
    case MissionPhase::kDone:
    case MissionPhase::kAborted:
      break;
  }
}

}  // namespace vesselsim::controllers
