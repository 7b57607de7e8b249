#pragma once
// Heading control on a Nomoto model (the paper's section on heading control; Fossen 2021, ch. 15).
//   Plant: yaw rate r / delta = num / den; heading psi = r / s.
//   PID on the heading error e = psi_ref - psi: delta = Kp e + Ki int e + Kd de/dt, i.e.
//   C(s) = (Kd s^2 + Kp s + Ki) / s, in unity negative feedback: L = C G / s.
//   Pole placement (Fossen 2021, eq. 15.59, on the first-order Nomoto equivalent K / (s (T s + 1)),
//   m = T / K, d = 1 / K): Kp = m wn^2, Kd = 2 zeta wn m - d, Ki = wn / 10 Kp.
#include "vesselsim/controllers/transfer_function.hpp"

namespace vesselsim::controllers {

struct PidGains {
  double kp = 0, ki = 0, kd = 0;
};

// The paper's second-order Nomoto model, r / delta = (1.9103 s + 5.799) / (0.3037 s^2 + 0.7488 s - 1).
TransferFunction PaperNomotoModel();

TransferFunction PidController(const PidGains& g);
// L(s) = C(s) G(s) / s for yaw-rate plant G.
TransferFunction HeadingOpenLoop(const TransferFunction& yaw_rate_plant, const PidGains& g);

// First-order Nomoto equivalent of a second-order model K (1 + T3 s) / ((1 + T1 s)(1 + T2 s)):
// K = num(0) / den(0), T = T1 + T2 - T3 (Fossen 2021, eq. 7.30).
struct FirstOrderNomoto {
  double K = 0, T = 0;
};
FirstOrderNomoto EquivalentFirstOrder(const TransferFunction& yaw_rate_plant);

PidGains DesignHeadingPid(const TransferFunction& yaw_rate_plant, double wn, double zeta);

}  // namespace vesselsim::controllers
