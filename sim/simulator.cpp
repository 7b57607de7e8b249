#include "vesselsim/sim/simulator.hpp"

#include <cmath>

#include "bullet_body.hpp"
#include "vesselsim/sim/firmware_board.hpp"
#include "vesselsim/sim/onboard_logger.hpp"

namespace vesselsim::sim {

using hydro::Skew;
using hydro::Vec3;

const char* ToString(RunStatus s) {
  switch (s) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kCapsized: return "capsized";
    case RunStatus::kSank: return "sank";
    case RunStatus::kFirmware: return "firmware";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "unknown";
}

Vec6 State::BodyVelocity() const {
  const Mat3 R = q_NB.toRotationMatrix();
  Vec6 nu;
  nu << R.transpose() * v_NB_N, R.transpose() * w_NB_N;
  return nu;
}

Simulator::Simulator(std::shared_ptr<const Model> model)
    : model_(std::move(model)),
      body_(std::make_unique<BulletBody>(model_->mass.mass, model_->mass.inertia_cg.diagonal(), model_->hull_B)) {}

Simulator::~Simulator() = default;

State Simulator::InitialState() const {
  const Model& m = *model_;
  State s;
  const hydro::Equilibrium& eq = m.equilibrium;
  s.p_NB_N = eq.pose.p_NB_N + Vec3(0, 0, m.initial_heave);
  s.q_NB = Eigen::Quaterniond(
      hydro::RotationFromEuler(eq.roll + m.initial_roll, eq.pitch + m.initial_pitch, m.initial_heading));
  s.thrust.assign(m.thrusters.size(), 0.0);
  for (const hydro::Thruster& t : m.thrusters) s.pwm.push_back(t.spec().pwm_neutral);
  s.sensors = InitialSensorState(m.seed);
  if (m.firmware) {
    s.firmware = StartFirmware(m);
  } else if (m.autopilot) {
    s.autopilot.emplace(*m.autopilot);
  }
  s.logger = InitialLoggerState(m);
  if (m.radiation) s.radiation = m.radiation->InitialState();
  return s;
}

Vec6 Simulator::Acceleration(const State& state, StepForces* forces) const {
  return Acceleration(state, state.radiation, forces);
}

Vec6 Simulator::Acceleration(const State& state, const std::vector<double>& radiation, StepForces* forces) const {
  const Model& m = *model_;
  const hydro::Pose pose = state.pose();
  const Vec6 nu = state.BodyVelocity();
  StepForces f;
  hydro::PressureStats water;
  f.pressure = m.pressure->PressureWrench(pose, m.rho * m.g, *m.waves, state.t, &water, &pressure_scratch_);
  // Damping and added-mass Coriolis act on the velocity relative to the water: current plus the mean
  // orbital velocity over the hull (Fossen 2021, eq. 10.1).
  Vec6 nu_r = nu;
  nu_r.head<3>() -= pose.R_NB.transpose() * (m.current_N + water.water_velocity_N);
  f.damping = m.damping.Force(nu_r);
  if (m.drag_model == Model::DragModel::kPanels) {
    const double surface_z = -m.waves->Elevation(pose.p_NB_N.x(), pose.p_NB_N.y(), state.t);
    f.damping += m.panel_drag->Force(pose, nu_r, m.rho, surface_z);
  } else if (m.drag_model == Model::DragModel::kPaper) {
    f.damping += m.paper_drag.Force(nu_r, m.rho);
  }
  if (m.wind) {
    const Vec3 air_B = pose.R_NB.transpose() * m.wind->Velocity(state.t) - nu.head<3>();
    f.wind = hydro::WindLoad(m.dry, air_B, m.air_density, m.wind_cd);
  }
  for (std::size_t i = 0; i < m.thrusters.size(); ++i) {
    f.thrust += m.thrusters[i].Load(state.thrust[i]);
    f.thrust += m.thrusters[i].Reaction(state.thrust[i], m.thruster_spin[i]);
  }
  f.gravity.force_B = pose.R_NB.transpose() * Vec3(0, 0, m.mass.mass * m.g);
  // The added-mass part of the wave-inertia force, M_A nu_dot_water (Morison's Ca term: the
  // Froude-Krylov part is in the pressure), with the water's mean acceleration over the hull.
  Vec6 water_acceleration = Vec6::Zero();
  water_acceleration.head<3>() = pose.R_NB.transpose() * water.water_acceleration_N;
  if (m.diffraction) {
    const Vec6 diffraction = m.diffraction->Force(pose.p_NB_N.x(), pose.p_NB_N.y(),
                                                  hydro::EulerFromRotation(pose.R_NB).z(), state.t);
    f.wave_inertia.force_B = diffraction.head<3>();
    f.wave_inertia.torque_B = diffraction.tail<3>();
  } else {
    f.wave_inertia.force_B = (m.added_mass * water_acceleration).head<3>();
    f.wave_inertia.torque_B = (m.added_mass * water_acceleration).tail<3>();
  }
  if (m.radiation) {
    const Vec6 mu = m.radiation->Force(radiation);
    f.radiation.force_B = -mu.head<3>();
    f.radiation.torque_B = -mu.tail<3>();
  }
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  Vec6 coriolis;
  coriolis << m.mass.mass * w.cross(v), w.cross(m.mass.inertia_cg * w);
  const Vec6 Anu = m.added_mass * nu_r;
  const Vec3 a1 = Anu.head<3>(), a2 = Anu.tail<3>(), vr = nu_r.head<3>();
  Vec6 coriolis_added;  // C_A(nu_r) nu_r = [-a1 x w; -a1 x v_r - a2 x w]
  coriolis_added << -a1.cross(w), -a1.cross(vr) - a2.cross(w);
  Vec6 tau = f.pressure.AsVector() + f.damping.AsVector() + f.gravity.AsVector() + f.wave_inertia.AsVector() +
             f.wind.AsVector() + f.thrust.AsVector();
  if (m.radiation) tau += f.radiation.AsVector();
  if (forces) *forces = f;
  return m.total_mass_inverse * (tau - coriolis - coriolis_added);
}

void Simulator::UpdateControl(State& s) const {
  const Model& m = *model_;
  if (m.thrusters.empty()) return;
  // Sensors are read only where someone reads them: the autopilot, or the NMEA output.
  if (s.autopilot || s.firmware || m.sensors_always) SampleSensors(m.sensors, s, m.dt, s.sensors);
  if (s.firmware) {
    StepFirmware(m, s);  // the emulated board reads the sensors and writes s.pwm
  } else if (s.autopilot && s.step % m.autopilot_every == 0) {
    // The firmware sees the sensor readings and nothing else of the state.
    s.autopilot_output = s.autopilot->Update(s.sensors.latest);
    for (std::size_t j = 0; j < m.autopilot_thrusters.size(); ++j) s.pwm[m.autopilot_thrusters[j]] = s.autopilot_output.pwm[j];
  }
  for (std::size_t i = 0; i < m.thrusters.size(); ++i) s.thrust[i] = m.thrusters[i].Respond(s.thrust[i], s.pwm[i], m.rho, m.dt);
}

StepForces Simulator::Step(State& state) {
  const Model& m = *model_;
  StepForces forces;
  // The memory states are moved out and back rather than copied with the State: no allocation.
  std::vector<double> radiation = std::move(state.radiation);
  State next = state;
  UpdateControl(next);
  const Vec6 nu_dot = Acceleration(next, radiation, &forces);
  const Mat3 R = state.q_NB.toRotationMatrix();
  const Vec6 nu = state.BodyVelocity();
  // World-frame force and torque that give Bullet's body (mass m, principal inertia I_b) the
  // acceleration solved above: m R (v_dot + w x v) and R I_b w_dot.
  const Vec3 force_N = m.mass.mass * R * (nu_dot.head<3>() + nu.tail<3>().cross(nu.head<3>()));
  const Vec3 torque_N = R * body_->inertia().cwiseProduct(nu_dot.tail<3>());
  body_->Step(next, force_N, torque_N, m.dt);
  next.step = state.step + 1;
  next.t = static_cast<double>(next.step) * m.dt;
  const auto failed = [&] { state.radiation = std::move(radiation); };  // the state as it was
  if (!next.p_NB_N.allFinite() || !next.q_NB.coeffs().allFinite() || !next.v_NB_N.allFinite() ||
      !next.w_NB_N.allFinite()) {
    failed();
    state.status = RunStatus::kDiverged;
    state.reason = "non-finite state at t = " + std::to_string(next.t) + " s";
    return forces;
  }
  // No small surface vehicle, capsizing or sinking, moves at 100 m/s or turns at 100 rad/s: past them the
  // integration has blown up (a step too long for the stiffness, a mass matrix near singular), whatever
  // the attitude or depth it happens to have reached, so a blow-up is never reported as capsized or sank.
  constexpr double kMaxSpeed = 100.0, kMaxTurnRate = 100.0;  // [m/s], [rad/s]
  if (next.v_NB_N.norm() > kMaxSpeed || next.w_NB_N.norm() > kMaxTurnRate) {
    failed();
    state.status = RunStatus::kDiverged;
    state.reason = "diverged at t = " + std::to_string(next.t) + " s (speed " + std::to_string(next.v_NB_N.norm()) +
                   " m/s, turn rate " + std::to_string(next.w_NB_N.norm()) + " rad/s: the integration blew up)";
    return forces;
  }
  const Mat3 Rn = next.q_NB.toRotationMatrix();
  if (Rn(2, 2) <= 0) {  // body z no longer points below the horizon: heel or trim past 90 degrees
    failed();
    state.status = RunStatus::kCapsized;
    state.reason = "capsized at t = " + std::to_string(next.t) + " s (heel or trim past 90 deg)";
    return forces;
  }
  if (next.p_NB_N.z() > 2 * m.hull_radius) {  // every hull point is then a hull size under water
    failed();
    state.status = RunStatus::kSank;
    state.reason = "sank at t = " + std::to_string(next.t) + " s (the whole hull far under water)";
    return forces;
  }
  // The memory advances over the step with nu at its start and its end (first-order hold).
  if (m.radiation) m.radiation->Step(radiation, nu, next.BodyVelocity());
  next.radiation = std::move(radiation);
  state = std::move(next);
  if (m.logger_enabled) StepLogger(m, state);
  return forces;
}

double MechanicalEnergy(const Model& m, const State& state) {
  const Vec6 nu = state.BodyVelocity();
  const double kinetic = 0.5 * nu.dot((m.rigid_body_mass + m.added_mass) * nu);
  const hydro::SubmergedGeometry sub = hydro::AnalyseSubmerged(m.hull_B, state.pose());
  return kinetic - m.mass.mass * m.g * state.p_NB_N.z() + m.rho * m.g * sub.depth_moment;
}

}  // namespace vesselsim::sim
