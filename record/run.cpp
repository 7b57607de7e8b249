#include "vesselsim/record/run.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <filesystem>
#include <cmath>

#include "vesselsim/record/autopilot_report.hpp"
#include "vesselsim/analysis/response_analysis.hpp"
#include "vesselsim/record/nmea.hpp"
#include "vesselsim/record/sampling_report.hpp"
#include "vesselsim/sim/firmware_board.hpp"
#include "vesselsim/record/stop_request.hpp"
#include "vesselsim/record/streamed_file.hpp"
#include "vesselsim/sim/simulator.hpp"
#include "vesselsim/base/units.hpp"

namespace vesselsim::record {

using hydro::Mat3;
using hydro::Mat6;
using hydro::Vec3;
using hydro::Vec6;
namespace {

using base::kRadToDeg;

std::vector<double> LogRow(const sim::Model& m, const sim::State& s, const sim::StepForces& f) {
  const Vec3 euler = hydro::EulerFromRotation(s.q_NB.toRotationMatrix());
  const Vec6 nu = s.BodyVelocity();
  hydro::Wrench hydro_wrench{f.pressure.force_B + f.damping.force_B + f.wave_inertia.force_B,
                             f.pressure.torque_B + f.damping.torque_B + f.wave_inertia.torque_B};
  if (m.radiation) hydro_wrench += f.radiation;  // (only then: keeps a -0 of the other models' logs)
  return {s.t,
          s.p_NB_N.x(), s.p_NB_N.y(), s.p_NB_N.z(),
          s.p_NB_N.z() - m.equilibrium.pose.p_NB_N.z(),
          euler.x() * kRadToDeg, euler.y() * kRadToDeg, euler.z() * kRadToDeg,
          nu[0], nu[1], nu[2],
          nu[3] * kRadToDeg, nu[4] * kRadToDeg, nu[5] * kRadToDeg,
          hydro_wrench.force_B.x(), hydro_wrench.force_B.y(), hydro_wrench.force_B.z(),
          hydro_wrench.torque_B.x(), hydro_wrench.torque_B.y(), hydro_wrench.torque_B.z(),
          m.waves->Elevation(s.p_NB_N.x(), s.p_NB_N.y(), s.t)};
}

std::vector<double> FullLogRow(const sim::Model& m, const sim::State& s, const sim::StepForces& f) {
  std::vector<double> row = LogRow(m, s, f);
  AppendControlRow(m, s, row);
  return row;
}

// Time series of a wave run, sampled with the log, for the response statistics.
struct ResponseRecord {
  std::vector<double> heave, roll, pitch, elevation;  // [m], [deg], [deg], [m]
  struct Point {
    std::vector<double> heave;                       // [m] vertical displacement from equilibrium
    std::vector<double> acceleration, vertical_acceleration;  // [m/s^2] magnitude, vertical component
  };
  std::vector<Point> points;

  void Add(const sim::Model& m, const sim::State& s, const Vec6& nu_dot) {
    const Mat3 R = s.q_NB.toRotationMatrix();
    const Vec3 euler = hydro::EulerFromRotation(R) * kRadToDeg;
    heave.push_back(s.p_NB_N.z() - m.equilibrium.pose.p_NB_N.z());
    roll.push_back(euler.x() - m.equilibrium.roll * kRadToDeg);
    pitch.push_back(euler.y() - m.equilibrium.pitch * kRadToDeg);
    elevation.push_back(m.waves->Elevation(s.p_NB_N.x(), s.p_NB_N.y(), s.t));
    const Vec6 nu = s.BodyVelocity();
    const Vec3 v = nu.head<3>(), w = nu.tail<3>();
    points.resize(m.points_B.size());
    for (std::size_t i = 0; i < m.points_B.size(); ++i) {
      const Vec3& r = m.points_B[i].position_B;
      // a_P = a_G + alpha x r + w x (w x r), in body axes (a_G = v_dot + w x v), then to NED.
      const Vec3 a_B = nu_dot.head<3>() + w.cross(v) + nu_dot.tail<3>().cross(r) + w.cross(w.cross(r));
      const Vec3 a_N = R * a_B;
      const double z_eq = (m.equilibrium.pose.R_NB * r).z() + m.equilibrium.pose.p_NB_N.z();
      points[i].heave.push_back((R * r).z() + s.p_NB_N.z() - z_eq);
      points[i].acceleration.push_back(a_N.norm());
      points[i].vertical_acceleration.push_back(a_N.z());
    }
  }
};

nlohmann::json ResponseJson(const sim::Model& m, const ResponseRecord& rec, double dt_log, double from_s) {
  const analysis::ResponseStatistics heave = analysis::Statistics(rec.heave), roll = analysis::Statistics(rec.roll), pitch = analysis::Statistics(rec.pitch);
  nlohmann::json j;
  j["response"] = {{"heave_significant_m", heave.significant}, {"roll_significant_deg", roll.significant},
                   {"pitch_significant_deg", pitch.significant}, {"heave_max_m", heave.maximum},
                   {"roll_max_deg", roll.maximum}, {"pitch_max_deg", pitch.maximum},
                   {"from_s", from_s}, {"definition", "significant = 2 sqrt(m0) single amplitude; max = max |x - mean|"}};
  const analysis::Spectrum sea = analysis::WelchSpectrum(rec.elevation, dt_log);
  j["sea"] = {{"hs_m", 2 * analysis::Statistics(rec.elevation).significant}, {"tp_s", analysis::PeakPeriod(sea)}};
  const analysis::Spectrum sh = analysis::WelchSpectrum(rec.heave, dt_log), sr = analysis::WelchSpectrum(rec.roll, dt_log),
                 sp = analysis::WelchSpectrum(rec.pitch, dt_log);
  nlohmann::json spectra = {{"frequency_hz", nlohmann::json::array()}, {"elevation_m2_hz", nlohmann::json::array()},
                            {"heave_m2_hz", nlohmann::json::array()}, {"roll_deg2_hz", nlohmann::json::array()},
                            {"pitch_deg2_hz", nlohmann::json::array()}};
  for (std::size_t k = 0; k < sea.frequency_hz.size() && sea.frequency_hz[k] <= 2.0; ++k) {
    spectra["frequency_hz"].push_back(sea.frequency_hz[k]);
    spectra["elevation_m2_hz"].push_back(sea.density[k]);
    spectra["heave_m2_hz"].push_back(sh.density[k]);
    spectra["roll_deg2_hz"].push_back(sr.density[k]);
    spectra["pitch_deg2_hz"].push_back(sp.density[k]);
  }
  j["spectra"] = spectra;
  nlohmann::json points = nlohmann::json::object();
  for (std::size_t i = 0; i < rec.points.size(); ++i) {
    const analysis::ResponseStatistics z = analysis::Statistics(rec.points[i].heave);
    points[m.points_B[i].name] = {{"heave_significant_m", z.significant}, {"heave_max_m", z.maximum},
                                  {"acceleration_rms_m_s2", analysis::Statistics(rec.points[i].acceleration).rms},
                                  {"vertical_acceleration_rms_m_s2", analysis::Statistics(rec.points[i].vertical_acceleration).rms}};
  }
  j["points"] = points;
  return j;
}

nlohmann::json Vector(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::vector<std::string> LogColumns(const sim::Model& m) {
  std::vector<std::string> columns = {
      "t_s", "x_m", "y_m", "z_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg",
      "u_m_s", "v_m_s", "w_m_s", "p_deg_s", "q_deg_s", "r_deg_s",
      "fx_hydro_N", "fy_hydro_N", "fz_hydro_N", "mx_hydro_Nm", "my_hydro_Nm", "mz_hydro_Nm", "wave_elevation_m"};
  for (const std::string& c : ControlColumns(m)) columns.push_back(c);
  return columns;
}

analysis::DecayResult AnalyseLoggedDecay(const sim::Model& m, const CsvTable& log, base::Dof signal, int skip_cycles) {
  const int restored = base::RestoredIndex(signal);
  const bool heave = signal == base::Dof::kHeave;
  const std::string column = heave ? "heave_m" : std::string(base::Name(signal)) + "_deg";
  analysis::DecayOptions o;
  o.skip_cycles = skip_cycles;
  o.baseline = heave ? 0.0 : (signal == base::Dof::kRoll ? m.equilibrium.roll : m.equilibrium.pitch) * kRadToDeg;
  o.inertia = m.natural.inertia[static_cast<std::size_t>(restored)];
  o.to_si = heave ? 1.0 : 1.0 / kRadToDeg;
  return analysis::AnalyseDecay(log.Column(log.Find("t_s")), log.Column(log.Find(column)), o);
}

nlohmann::json DecayJson(const analysis::DecayResult& d, const std::string& signal) {
  nlohmann::json j = {{"signal", signal},
                      {"period_s", d.period_s},
                      {"log_decrement", d.log_decrement},
                      {"damping_ratio", d.damping_ratio},
                      {"damping_ratio_paper_convention", d.damping_ratio_paper_convention},
                      {"damped_frequency_rad_s", d.damped_frequency_rad_s},
                      {"natural_frequency_rad_s", d.natural_frequency_rad_s},
                      {"cycles", d.cycles},
                      {"elapsed_s", d.elapsed_s},
                      {"baseline", d.baseline},
                      {"first_amplitude", d.used_peaks.front().value},
                      {"last_amplitude", d.used_peaks.back().value}};
  if (d.stiffness) {
    j["stiffness"] = *d.stiffness;
    j["damping"] = *d.damping;
    j["critical_damping"] = *d.critical_damping;
  }
  if (d.p) {
    j["pq"] = {{"p", *d.p}, {"q", *d.q}};
    if (d.linear_damping) {
      j["pq"]["linear_damping"] = *d.linear_damping;
      j["pq"]["quadratic_damping"] = *d.quadratic_damping;
    }
  }
  // How the figures were found (analysis/decay_analysis.hpp): which peak method, how many cycles it
  // used of those above the noise floor, the record's noise, and the damped-sinusoid fit beside it.
  j["method"] = analysis::Name(d.method);
  j["cycles_used"] = d.cycles;
  j["cycles_found"] = d.cycles_found;
  if (d.simple_method_cycles) j["simple_method_cycles"] = *d.simple_method_cycles;
  j["noise_rms"] = d.noise_rms;
  j["noise_floor"] = d.noise_floor;
  j["drift_per_s"] = d.drift_per_s;
  if (d.p) {
    j["pq"]["cycles"] = d.pq_cycles;
    j["pq"]["skipped_cycles"] = d.pq_skipped_cycles;
    if (d.q_standard_error) j["pq"]["q_standard_error"] = *d.q_standard_error;
    j["pq"]["q_negative"] = d.q_negative;
  }
  if (d.fit) {
    const analysis::DampedSinusoidFit& f = *d.fit;
    j["fit"] = {{"converged", f.converged}, {"period_s", f.period_s}, {"damping_ratio", f.damping_ratio},
                {"natural_frequency_rad_s", f.natural_frequency_rad_s}, {"damped_frequency_rad_s", f.damped_frequency_rad_s},
                {"log_decrement", f.log_decrement}, {"amplitude", f.amplitude}, {"phase_rad", f.phase_rad},
                {"baseline", f.baseline}, {"drift_per_s", f.drift_per_s}, {"residual_rms", f.residual_rms},
                {"t0_s", f.t0_s}, {"t_end_s", f.t_end_s}, {"samples", f.samples}};
  }
  if (!d.warnings.empty()) j["warnings"] = d.warnings;
  nlohmann::json peaks = nlohmann::json::array();
  for (const auto& p : d.peaks) peaks.push_back({p.t, p.value});
  j["peaks"] = peaks;
  return j;
}

nlohmann::json HydrostaticsJson(const sim::Model& m) {
  const hydro::HydrostaticReport& h = m.hydrostatics;
  return {{"displacement_m3", h.displacement_m3},
          {"displacement_kg", h.displacement_kg},
          {"draft_m", h.draft_m},
          {"freeboard_m", h.freeboard_m},
          {"waterplane_area_m2", h.waterplane_area_m2},
          {"waterplane_inertia_transverse_m4", h.waterplane_inertia_transverse_m4},
          {"waterplane_inertia_longitudinal_m4", h.waterplane_inertia_longitudinal_m4},
          {"kb_m", h.kb_m},
          {"kg_m", h.kg_m},
          {"bm_transverse_m", h.bm_transverse_m},
          {"bm_longitudinal_m", h.bm_longitudinal_m},
          {"gm_transverse_m", h.gm_transverse_m},
          {"gm_longitudinal_m", h.gm_longitudinal_m},
          {"heave_stiffness_N_m", h.heave_stiffness_N_m},
          {"roll_stiffness_Nm_rad", h.roll_stiffness_Nm_rad},
          {"pitch_stiffness_Nm_rad", h.pitch_stiffness_Nm_rad},
          {"reserve_buoyancy_kg", h.reserve_buoyancy_kg},
          {"heel_deg", h.heel_deg},
          {"trim_deg", h.trim_deg}};
}

namespace {

// The log as the run goes: every row into the streamed file and/or the kept table; without the kept
// rows, the few columns the analyses read (AnalyseLoggedDecay, AutopilotJson) in a table of their own.
class LogRecorder {
 public:
  LogRecorder(const sim::Model& m, const RunOptions& o, CsvTable& log) : log_(log), keep_(o.keep_log_rows) {
    log_.columns = LogColumns(m);
    if (!o.log_path.empty()) {
      file_.emplace(o.log_path);
      AppendCsvHeader(log_.columns, file_->buffer());
    }
    if (keep_) return;
    std::vector<std::string> wanted = {"t_s", "yaw_deg"};
    if (m.run.decay) wanted.push_back(*m.run.decay == base::Dof::kHeave ? "heave_m" : std::string(base::Name(*m.run.decay)) + "_deg");
    for (const std::string& c : wanted) {
      const int i = log_.Find(c);
      if (i >= 0 && std::find(analysed_.columns.begin(), analysed_.columns.end(), c) == analysed_.columns.end()) {
        analysed_.columns.push_back(c);
        picked_.push_back(static_cast<std::size_t>(i));
      }
    }
  }

  void Add(std::vector<double> row) {
    if (file_) {
      AppendCsvRow(row, file_->buffer());
      file_->Flushed();
    }
    if (keep_) {
      log_.rows.push_back(std::move(row));
      return;
    }
    std::vector<double> few;
    few.reserve(picked_.size());
    for (std::size_t i : picked_) few.push_back(row[i]);
    analysed_.rows.push_back(std::move(few));
  }

  void Close() {
    if (file_) file_->Close();
  }
  const CsvTable& analysed() const { return keep_ ? log_ : analysed_; }

 private:
  CsvTable& log_;
  bool keep_;
  std::optional<StreamedFile> file_;
  CsvTable analysed_;
  std::vector<std::size_t> picked_;
};

// What a run samples beside the log: the mission judged on the true track, the NMEA output and the
// response series of a wave run.
struct Recorders {
  explicit Recorders(const sim::Model& m) : tracker(m), nmea(m) {}
  MissionTracker tracker;
  NmeaRecorder nmea;
  ResponseRecord response;
};

// Steps to the end, until the state goes bad or until a stop is requested, logging every log_every steps.
sim::State StepToTheEnd(sim::Simulator& sim, const sim::Model& m, const RunOptions& o, LogRecorder& log, Recorders& rec) {
  sim::State s = sim.InitialState();
  sim::StepForces forces;
  sim.Acceleration(s, &forces);
  log.Add(FullLogRow(m, s, forces));
  auto next_report = std::chrono::steady_clock::now();
  const bool waves = !m.waves->IsCalm();
  const bool mission = m.autopilot && m.autopilot->mode == controllers::AutopilotMode::kMission;
  while (s.step < m.steps && s.status == sim::RunStatus::kOk) {
    if (const int signal = StopSignal()) {  // a request to stop (stop_request.hpp): end here, keep what was measured
      s.status = sim::RunStatus::kInterrupted;
      s.reason = std::string("interrupted by ") + SignalName(signal) + " at t = " + std::to_string(s.t) + " s";
      break;
    }
    forces = sim.Step(s);
    if (o.progress && (s.step & 255) == 0 && std::chrono::steady_clock::now() >= next_report) {
      o.progress(s);
      next_report = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
    }
    if (mission) rec.tracker.Add(s);
    if (m.run.nmea) rec.nmea.Sample(s);
    const bool mission_over = m.run.stop_when_mission_done && (s.autopilot_output.phase == controllers::MissionPhase::kDone ||
                                                             s.autopilot_output.phase == controllers::MissionPhase::kAborted);
    if (mission_over && s.status == sim::RunStatus::kOk) {  // simulation.stop: mission_done; its last state logged
      log.Add(FullLogRow(m, s, forces));
      break;
    }
    if (s.status != sim::RunStatus::kOk || s.step % m.log_every != 0) continue;
    log.Add(FullLogRow(m, s, forces));
    if (waves && s.t >= m.run.response_from_s) rec.response.Add(m, s, sim.Acceleration(s));
  }
  return s;
}

// summary.json's fixed part: the run, the vessel's hydrostatics, mass, added mass, damping, periods.
void SummariseVessel(const sim::Model& m, const sim::State& s, const RunResult& r, nlohmann::json& j) {
  j["scenario"] = m.run.name;
  j["scenario_path"] = m.run.scenario_path;
  j["status"] = s.status == sim::RunStatus::kOk ? "ok" : sim::ToString(s.status);
  if (!s.reason.empty()) j["reason"] = s.reason;
  j["sim_time_s"] = s.t;
  j["ended_by"] = s.status != sim::RunStatus::kOk ? "status" : (s.step < m.steps ? "mission_done" : "duration");
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? s.t / r.wall_time_s : 0.0;
  j["steps"] = s.step;
  j["dt_s"] = m.dt;
  j["seed"] = m.run.seed;
  j["hull_triangles"] = m.hull_B.TriangleCount();
  j["hydrostatics"] = HydrostaticsJson(m);
  j["mass"] = {{"mass_kg", m.mass.mass},
               {"cg_vessel_frame_m", Vector(m.cg_V)},
               {"inertia_kgm2", {m.mass.inertia_cg(0, 0), m.mass.inertia_cg(1, 1), m.mass.inertia_cg(2, 2)}}};
  nlohmann::json added = nlohmann::json::object(), linear = nlohmann::json::object(),
                 quadratic = nlohmann::json::object();
  for (int i = 0; i < 6; ++i) {
    added[base::kDofNames[static_cast<std::size_t>(i)]] = m.added_mass(i, i);
    linear[base::kDofNames[static_cast<std::size_t>(i)]] = m.damping.linear[i];
    quadratic[base::kDofNames[static_cast<std::size_t>(i)]] = m.damping.quadratic[i];
  }
  j["added_mass"] = added;
  // The 6x6 the run used, about the CG in body axes (rows and columns surge .. yaw), and where it came
  // from (issue #12's contract: hydrodynamics {model, source}).
  nlohmann::json added_6x6 = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < 6; ++k) row.push_back(m.added_mass(i, k));
    added_6x6.push_back(row);
  }
  j["added_mass_6x6"] = added_6x6;
  nlohmann::json hydrodynamics = {{"model", m.hydrodynamics.model}, {"source", m.hydrodynamics.source},
                                  {"panels", m.hydrodynamics.panels}};
  if (m.radiation) {
    nlohmann::json fits = nlohmann::json::array();
    for (const auto& fit : m.radiation->fits()) {
      fits.push_back({{"i", fit.i}, {"j", fit.j}, {"order", fit.fit.model.order()}, {"r2", fit.fit.r2},
                      {"passive", !fit.passivity.checked || fit.passivity.passive}});
    }
    hydrodynamics["radiation_memory"] = {{"states", m.radiation->states()}, {"fits", fits}};
  } else {
    hydrodynamics["radiation_memory"] = nullptr;
  }
  hydrodynamics["diffraction"] = m.diffraction != nullptr;
  j["hydrodynamics"] = hydrodynamics;
  j["damping"] = {{"linear", linear}, {"quadratic", quadratic}};
  j["analytic"] = {{"heave_period_s", m.natural.period_s[0]},
                   {"roll_period_s", m.natural.period_s[1]},
                   {"pitch_period_s", m.natural.period_s[2]}};
}

// The water-quality report and the files of a sampling mission.
void SummariseSampling(const sim::Model& m, const sim::State& s, const NmeaRecorder& nmea, RunResult& r) {
  r.summary["water_quality"] = SamplingJson(m, s.logger);
  if (m.run.radio || !s.logger.samples->empty()) {
    r.samples_csv = SamplesCsv(m, s.logger);
    r.shore_csv = ShoreCsv(s.logger);
  }
  r.nmea = nmea.text();
  if (s.step > 0) {
    const std::string map = DepthMapCsv(s.logger);
    if (map.find('\n') + 1 < map.size()) r.depth_map_csv = map;
  }
}

// The emulated board: what ran (issue #14's contract: mcu, f_cpu_hz, cycles, elf, sha256) and what it
// counted; DIR/firmware.log.
void SummariseFirmware(const sim::Model& m, const sim::State& s, RunResult& r) {
  const sim::FirmwareConfig& f = *m.firmware;
  nlohmann::json j = {{"mcu", f.mcu}, {"f_cpu_hz", f.f_cpu_hz}, {"elf", f.elf}, {"sha256", f.sha256}, {"source", f.source},
                      {"mode_switch", f.mission_mode ? "mission" : "heading"}};
  if (s.firmware) {
    const sim::FirmwareStats st = sim::Stats(*s.firmware);
    j["cycles"] = st.cycles;
    j["serial_overruns"] = st.serial_overruns;
    j["i2c_naks"] = st.i2c_naks;
    j["resets"] = st.resets;
    j["xbee_lines"] = st.xbee_lines;
    j["mcu_wall_time_s"] = s.firmware->wall_time_s;
    r.firmware_log = s.firmware->log;
  }
  r.summary["firmware"] = j;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> RunFiles(const RunResult& r) {
  std::vector<std::pair<std::string, std::string>> files{{"log.csv", r.log.ToText()}, {"summary.json", r.summary.dump(2) + "\n"}};
  for (const auto& [name, text] : {std::pair<std::string, const std::string*>{"samples.csv", &r.samples_csv},
                                   {"shore.csv", &r.shore_csv}, {"nmea.txt", &r.nmea}, {"depth_map.csv", &r.depth_map_csv},
                                   {"firmware.log", &r.firmware_log}}) {
    if (!text->empty()) files.emplace_back(name, *text);
  }
  return files;
}

RunResult Run(const std::shared_ptr<const sim::Model>& model, const RunOptions& options) {
  sim::Simulator sim(model);
  const sim::Model& m = *model;
  RunResult r;
  LogRecorder log(m, options, r.log);
  Recorders rec(m);
  const auto start = std::chrono::steady_clock::now();
  const sim::State s = StepToTheEnd(sim, m, options, log, rec);
  log.Close();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.final_state = s;
  if (m.run.decay) {
    try {
      r.decay = AnalyseLoggedDecay(m, log.analysed(), *m.run.decay, m.run.skip_cycles);
    } catch (const analysis::DecayError& e) {
      r.decay_error = e.what();
    }
  }

  nlohmann::json& j = r.summary;
  SummariseVessel(m, s, r, j);
  const bool waves = !m.waves->IsCalm();
  if (r.decay) j["decay"] = DecayJson(*r.decay, base::Name(*m.run.decay));
  if (waves && rec.response.heave.size() >= 16) j.update(ResponseJson(m, rec.response, m.log_every * m.dt, m.run.response_from_s));
  if (!m.warnings.empty()) j["warnings"] = m.warnings;
  if (waves) {
    // estimated_error is estimated_rms_error_m under the name issue 13's contract gives it.
    j["wave_model"] = {{"method", m.wave_method},
                       {"stations", m.wave_stations},
                       {"estimated_rms_error_m", m.wave_model_error_m},
                       {"estimated_error", m.wave_model_error_m},
                       {"tolerance_m", m.wave_model_tolerance_m}};
    if (m.wave_method != "stations") j["wave_model"]["points"] = m.wave_points;
    // Measured when the scenario was compiled (sim/model_compiler.cpp): against the exact evaluation.
    j["wave_model"]["force_error"] = m.wave_measured_error.force;
    j["wave_model"]["moment_error"] = m.wave_measured_error.moment;
    // The same against the evaluation on the hull subdivided where its facets are long for the waves,
    // and the exact evaluation's own difference from that (the mesh's).
    j["wave_model"]["resolving_subdivisions"] = m.wave_resolving_subdivisions;
    j["wave_model"]["resolved_force_error"] = m.wave_resolved_error.force;
    j["wave_model"]["resolved_moment_error"] = m.wave_resolved_error.moment;
    j["wave_model"]["mesh_force_error"] = m.wave_mesh_error.force;
    j["wave_model"]["mesh_moment_error"] = m.wave_mesh_error.moment;
    if (m.wave_method == "stations") {  // what the levels were chosen on (sim/model_compiler.cpp)
      j["wave_model"]["estimated_force_error"] = m.wave_estimated_error.force;
      j["wave_model"]["estimated_moment_error"] = m.wave_estimated_error.moment;
      j["wave_model"]["wrench_tolerance"] = m.wave_wrench_tolerance;
    }
    if (m.pressure->ReuseLattice() > 0) {  // expansions reused over a world lattice and intervals of time
      j["wave_model"]["reuse_lattice_m"] = m.pressure->ReuseLattice();
      j["wave_model"]["reuse_interval_s"] = m.pressure->ReuseInterval();
    }
    for (const auto& [stations, components] : m.wave_levels) {
      j["wave_model"]["levels"].push_back({{"stations", stations}, {"components", components}});
    }
  }
  if (!r.decay_error.empty()) j["decay_error"] = r.decay_error;
  if (m.autopilot) j["autopilot"] = AutopilotJson(m, log.analysed());
  if (m.autopilot && m.autopilot->mode == controllers::AutopilotMode::kMission) j["mission"] = rec.tracker.Json(s);
  if (m.run.sampling) SummariseSampling(m, s, rec.nmea, r);
  if (m.firmware) SummariseFirmware(m, s, r);
  const Vec3 euler = hydro::EulerFromRotation(s.q_NB.toRotationMatrix()) * kRadToDeg;
  j["final"] = {{"t_s", s.t}, {"position_m", Vector(s.p_NB_N)}, {"euler_deg", Vector(euler)}};
  return r;
}

}  // namespace vesselsim::record
