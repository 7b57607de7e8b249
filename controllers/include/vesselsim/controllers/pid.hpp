#pragma once
// A discrete PID as firmware runs it, at a fixed period dt:
//   u = Kp e + Ki I - Kd y_dot_f,  with I += e dt,
// where y_dot_f is the measured rate of the controlled variable through a first-order low-pass of
// time constant T_f (derivative on measurement: no kick when the set point jumps; for a constant set
// point -y_dot = de/dt, so this is the textbook Kd de/dt). The filter is discretised exactly:
// y_dot_f += (1 - e^{-dt/T_f}) (y_dot - y_dot_f).
// Anti-windup (Astrom & Hagglund, Advanced PID Control, 2006, sec. 3.5): the output is clamped to
// +-limit, the integrator is not advanced while the output is saturated in the direction the error
// pushes it (conditional integration), and Ki |I| never exceeds the limit on its own.
namespace vesselsim::controllers {

struct PidConfig {
  double kp = 0, ki = 0, kd = 0;
  double derivative_filter_s = 0.1;  // T_f [s]; 0: no filter
  double output_limit = 1e300;       // |u| <= limit, in the output's unit
};

// Copyable value: the configuration and its memory.
class Pid {
 public:
  explicit Pid(PidConfig config) : config_(config) {}

  // One update: error e = set point - measurement, measured rate of the controlled variable.
  double Update(double error, double measured_rate, double dt);
  void Reset() { integral_ = 0, rate_filtered_ = 0, primed_ = false; }

  double integral() const { return integral_; }
  bool saturated() const { return saturated_; }
  const PidConfig& config() const { return config_; }

 private:
  PidConfig config_;
  double integral_ = 0;       // int e dt
  double rate_filtered_ = 0;  // y_dot_f
  bool primed_ = false;       // the filter starts at the first measured rate, not at zero
  bool saturated_ = false;
};

}  // namespace vesselsim::controllers
