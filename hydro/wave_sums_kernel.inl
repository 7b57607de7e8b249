// The body of SumComponents for one lane type V (double, or a vector of doubles with GCC/clang
// vector-extension arithmetic) and its math M (M::SinCos(x, &s, &c), M::Exp(x), M::Load(p),
// M::Broadcast(x), M::Sum(v), M::Cos(x), M::Store(p, v)). Included by wave_sums.cpp and wave_sums_avx2.cpp only.
//
// Component i: theta = w t + phase - k (x cos b + y sin b), zeta = a cos(theta); below the mean level
// the head is q = a cos(theta) ch(z) and the velocity a w (cs(z) cos(theta) along b, -ss(z) sin(theta)
// down), with the depth profiles of linear_waves.hpp written with decaying exponentials (linear_waves.cpp).

// The 22 sums of SumComponentsWith, one vector of lanes each.
template <class V>
struct LaneSums {
  V z, zx, zy, zxx, zxy, zyy, q, qx, qy, qz, qxx, qxy, qyy, qxz, qyz, qzz, u, v, w, ut, vt, wt;
};

// The seven of them the first-order kernels sum (SumGradientsWith, SumGradientsInTimeFrom): on their
// own, so that the accumulators of the sums and their rates stay in registers.
template <class V>
struct LaneGradients {
  V z, zx, zy, q, qx, qy, qz;
};

// The phase theta of components [i, i + kWidth) at (X, Y) and time T.
template <class V, class M>
[[gnu::always_inline]] inline V Phase(const ComponentArrays& c, std::size_t i, V k, V cb, V sb, V X, V Y, V T) {
  return M::Load(c.omega + i) * T + M::Load(c.phase + i) - k * (cb * X + sb * Y);
}

// Depth profiles ch, sh, cs, ss of linear_waves.cpp from ea = e^{-kz}; in deep water (kDeep: every
// bottom term 0, every normalisation 1) all four are ea.
template <bool kDeep, class V, class M>
[[gnu::always_inline]] inline void Profiles(const ComponentArrays& c, std::size_t i, V ea, V* ch, V* sh, V* cs, V* ss) {
  if constexpr (kDeep) {
    *ch = *sh = *cs = *ss = ea;
  } else {
    const V eb = M::Load(c.bottom + i) / ea;
    const V ic1 = M::Load(c.inv_c1 + i), ic2 = M::Load(c.inv_c2 + i);
    *ch = (ea + eb) * ic1;
    *sh = (ea - eb) * ic1;
    *cs = (ea + eb) * ic2;
    *ss = (ea - eb) * ic2;
  }
}

// One lane of components' terms into the lane sums, for the phasor (co, si) = (cos theta, sin theta):
// the elevation, the head and their gradients, and with kSecondOrder their Hessians and the orbital
// velocity and its rate as well. Every term is linear in the phasor, so the same terms of its time
// rate (-w sin theta, w cos theta) are the sums' time rates.
template <bool kSecondOrder, class V, class M, class Sums>
[[gnu::always_inline]] inline void AddTerms(const ComponentArrays& c, std::size_t i, V a, V cb, V sb, V co, V si, V ch,
                                            V sh, V cs, V ss, Sums& s) {
  // zeta = a cos(theta): gradient a k dir sin(theta), Hessian -a k^2 dir dir^T cos(theta).
  // q = a cos(theta) ch(z), d ch/dz = -k sh, d sh/dz = -k ch.
  const V ak = M::Load(c.ak + i);
  const V ak_si = ak * si, ak_si_ch = ak_si * ch;
  s.z += a * co;
  s.zx += ak_si * cb;
  s.zy += ak_si * sb;
  s.q += a * co * ch;
  s.qx += ak_si_ch * cb;
  s.qy += ak_si_ch * sb;
  s.qz -= ak * co * sh;
  if constexpr (kSecondOrder) {
    const V cbcb = cb * cb, cbsb = cb * sb, sbsb = sb * sb;
    const V akk = M::Load(c.akk + i);
    const V akk_co = akk * co, akk_co_ch = akk_co * ch, akk_si_sh = akk * si * sh;
    s.zxx -= akk_co * cbcb;
    s.zxy -= akk_co * cbsb;
    s.zyy -= akk_co * sbsb;
    s.qxx -= akk_co_ch * cbcb;
    s.qxy -= akk_co_ch * cbsb;
    s.qyy -= akk_co_ch * sbsb;
    s.qxz -= akk_si_sh * cb;
    s.qyz -= akk_si_sh * sb;
    s.qzz += akk_co_ch;
    // Orbital velocity and its time derivative (d cos(theta)/dt = -w sin(theta)).
    const V aw = M::Load(c.aw + i), aww = M::Load(c.aww + i);
    const V horizontal = aw * cs * co, horizontal_dt = -(aww * cs * si);
    s.u += horizontal * cb;
    s.v += horizontal * sb;
    s.w -= aw * ss * si;
    s.ut += horizontal_dt * cb;
    s.vt += horizontal_dt * sb;
    s.wt -= aww * ss * co;
  }
}

// The second time derivatives of the elevation and the head (d^2 cos(theta)/dt^2 = -w^2 cos(theta)).
template <class V>
struct LaneSecondRates {
  V ztt, qtt;
};

// Where a lane's phasor (cos theta, sin theta) and decay e^{-kz} come from: computed at a point (X,
// Y, Z) and time T, or (OnLattice) taken from the rows of a lattice point (LatticePhasors), where the
// phasor of theta is the product of the point's horizontal ones and its time's.
template <class V, class M>
struct AtPoint {
  V X, Y, Z, T;
  [[gnu::always_inline]] void operator()(const ComponentArrays& c, std::size_t i, V* co, V* si, V* ea) const {
    const V k = M::Load(c.k + i);
    M::SinCos(Phase<V, M>(c, i, k, M::Load(c.cb + i), M::Load(c.sb + i), X, Y, T), si, co);
    *ea = M::Exp(-(k * Z));
  }
};

template <class V, class M>
struct OnLattice {
  LatticePhasors p;
  [[gnu::always_inline]] void operator()(const ComponentArrays&, std::size_t i, V* co, V* si, V* ea) const {
    const V xr = M::Load(p.x_re + i), xi = M::Load(p.x_im + i), yr = M::Load(p.y_re + i), yi = M::Load(p.y_im + i);
    const V tr = M::Load(p.t_re + i), ti = M::Load(p.t_im + i);
    const V sr = xr * yr - xi * yi, sim = xr * yi + xi * yr;
    *co = tr * sr - ti * sim;
    *si = ti * sr + tr * sim;
    *ea = M::Load(p.decay + i);
  }
};

// Components [begin, end) into the lane sums (AddTerms); with kRates their time rates into `rates` and
// the second rates of zeta and q into `second` as well.
template <bool kDeep, bool kSecondOrder, bool kRates, class V, class M, class Sums, class Source>
[[gnu::always_inline]] inline void AddComponents(const ComponentArrays& c, std::size_t begin, std::size_t end,
                                                 const Source& source, Sums& s, Sums* rates = nullptr,
                                                 LaneSecondRates<V>* second = nullptr) {
  for (std::size_t i = begin; i < end; i += M::kWidth) {
    const V a = M::Load(c.a + i);
    const V cb = M::Load(c.cb + i), sb = M::Load(c.sb + i);
    V si, co, ea;
    source(c, i, &co, &si, &ea);
    V ch, sh, cs, ss;
    Profiles<kDeep, V, M>(c, i, ea, &ch, &sh, &cs, &ss);
    AddTerms<kSecondOrder, V, M>(c, i, a, cb, sb, co, si, ch, sh, cs, ss, s);
    if constexpr (kRates) {
      const V w = M::Load(c.omega + i);
      AddTerms<kSecondOrder, V, M>(c, i, a, cb, sb, -(w * si), w * co, ch, sh, cs, ss, *rates);
      const V aww_co = M::Load(c.aww + i) * co;
      second->ztt -= aww_co;
      second->qtt -= aww_co * ch;
    }
  }
}

template <class V, class M>
LaneSums<V> ZeroLaneSums() {
  const V zero = M::Broadcast(0.0);
  return {zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero,
          zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero};
}

template <class V, class M>
LaneGradients<V> ZeroLaneGradients() {
  const V zero = M::Broadcast(0.0);
  return {zero, zero, zero, zero, zero, zero, zero};
}

// All components, the finite-depth lanes and then the deep ones (AddComponents), from `source`.
template <bool kSecondOrder, bool kRates, class V, class M, class Sums, class Source>
void AddAllComponents(const ComponentArrays& c, const Source& source, Sums& s, Sums* rates = nullptr,
                      LaneSecondRates<V>* second = nullptr) {
  AddComponents<false, kSecondOrder, kRates, V, M>(c, 0, c.deep_begin, source, s, rates, second);
  AddComponents<true, kSecondOrder, kRates, V, M>(c, c.deep_begin, c.size, source, s, rates, second);
}

// At the point (x, y, zp) and time t.
template <class V, class M>
AtPoint<V, M> At(double x, double y, double zp, double t) {
  return {M::Broadcast(x), M::Broadcast(y), M::Broadcast(zp), M::Broadcast(t)};
}

template <class V, class M>
WaveSums Reduce(const LaneSums<V>& s) {
  return {M::Sum(s.z),   M::Sum(s.zx),  M::Sum(s.zy),  M::Sum(s.zxx), M::Sum(s.zxy), M::Sum(s.zyy),
          M::Sum(s.q),   M::Sum(s.qx),  M::Sum(s.qy),  M::Sum(s.qz),  M::Sum(s.qxx), M::Sum(s.qxy),
          M::Sum(s.qyy), M::Sum(s.qxz), M::Sum(s.qyz), M::Sum(s.qzz), M::Sum(s.u),   M::Sum(s.v),
          M::Sum(s.w),   M::Sum(s.ut),  M::Sum(s.vt),  M::Sum(s.wt)};
}

template <class V, class M>
WaveGradients ReduceGradients(const LaneGradients<V>& s) {
  return {M::Sum(s.z), M::Sum(s.zx), M::Sum(s.zy), M::Sum(s.q), M::Sum(s.qx), M::Sum(s.qy), M::Sum(s.qz)};
}

template <class V, class M>
WaveSums SumComponentsWith(const ComponentArrays& c, double x, double y, double zp, double t) {
  LaneSums<V> s = ZeroLaneSums<V, M>();
  AddAllComponents<true, false, V, M>(c, At<V, M>(x, y, zp, t), s);
  return Reduce<V, M>(s);
}

// The sums and their time rates (SumComponentsInTime), from `source`.
template <class V, class M, class Source>
WaveSumsInTime SumComponentsInTimeFrom(const ComponentArrays& c, const Source& source) {
  LaneSums<V> s = ZeroLaneSums<V, M>(), rates = s;
  LaneSecondRates<V> second{M::Broadcast(0.0), M::Broadcast(0.0)};
  AddAllComponents<true, true, V, M>(c, source, s, &rates, &second);
  return {Reduce<V, M>(s), Reduce<V, M>(rates), M::Sum(second.ztt), M::Sum(second.qtt)};
}

template <class V, class M>
WaveSumsInTime SumComponentsInTimeWith(const ComponentArrays& c, double x, double y, double zp, double t) {
  return SumComponentsInTimeFrom<V, M>(c, At<V, M>(x, y, zp, t));
}

// zeta and q with their gradients alone: the first-order model of the per-cluster fallback.
template <class V, class M>
WaveGradients SumGradientsWith(const ComponentArrays& c, double x, double y, double zp, double t) {
  LaneGradients<V> s = ZeroLaneGradients<V, M>();
  AddAllComponents<false, false, V, M>(c, At<V, M>(x, y, zp, t), s);
  return ReduceGradients<V, M>(s);
}

// The same with their time rates (SumGradientsInTime), from `source`.
template <class V, class M, class Source>
WaveGradientsInTime SumGradientsInTimeFrom(const ComponentArrays& c, const Source& source) {
  LaneGradients<V> s = ZeroLaneGradients<V, M>(), rates = s;
  LaneSecondRates<V> second{M::Broadcast(0.0), M::Broadcast(0.0)};
  AddAllComponents<false, true, V, M>(c, source, s, &rates, &second);
  return {ReduceGradients<V, M>(s), ReduceGradients<V, M>(rates), M::Sum(second.ztt), M::Sum(second.qtt)};
}

template <class V, class M>
WaveGradientsInTime SumGradientsInTimeWith(const ComponentArrays& c, double x, double y, double zp, double t) {
  return SumGradientsInTimeFrom<V, M>(c, At<V, M>(x, y, zp, t));
}

// The same two at a lattice point, from its rows: no sin, cos or exp of its own.
template <class V, class M>
WaveSumsInTime SumComponentsInTimeOnLatticeWith(const ComponentArrays& c, const LatticePhasors& p) {
  return SumComponentsInTimeFrom<V, M>(c, OnLattice<V, M>{p});
}

template <class V, class M>
WaveGradientsInTime SumGradientsInTimeOnLatticeWith(const ComponentArrays& c, const LatticePhasors& p) {
  return SumGradientsInTimeFrom<V, M>(c, OnLattice<V, M>{p});
}

// One row of LatticePhasors: per component, the phasor of -k cos(b) s (axis 0), -k sin(b) s (axis 1)
// or w s + phase (axis 2) into (re, im), or e^{-k s} (axis 3) into re.
template <class V, class M>
void LatticeRowWith(const ComponentArrays& c, int axis, double s, double* re, double* im) {
  const V S = M::Broadcast(s);
  for (std::size_t i = 0; i < c.size; i += M::kWidth) {
    const V k = M::Load(c.k + i);
    if (axis == 3) {
      M::Store(re + i, M::Exp(-(k * S)));
      continue;
    }
    const V theta = axis == 0   ? -(k * M::Load(c.cb + i)) * S
                    : axis == 1 ? -(k * M::Load(c.sb + i)) * S
                                : M::Load(c.omega + i) * S + M::Load(c.phase + i);
    V si, co;
    M::SinCos(theta, &si, &co);
    M::Store(re + i, co);
    M::Store(im + i, si);
  }
}

// zeta and q only, point by point (the hull pressure's per-vertex evaluation), with cos alone.
template <bool kDeep, class V, class M>
[[gnu::always_inline]] inline void AddHeads(const ComponentArrays& c, std::size_t begin, std::size_t end, V X, V Y,
                                            V Z, V T, V& zs, V& qs) {
  for (std::size_t i = begin; i < end; i += M::kWidth) {
    const V k = M::Load(c.k + i);
    const V ac = M::Load(c.a + i) * M::Cos(Phase<V, M>(c, i, k, M::Load(c.cb + i), M::Load(c.sb + i), X, Y, T));
    V ch, sh, cs, ss;
    Profiles<kDeep, V, M>(c, i, M::Exp(-(k * Z)), &ch, &sh, &cs, &ss);
    zs += ac;
    qs += ac * ch;
  }
}

template <class V, class M>
void SumHeadsWith(const ComponentArrays& c, const double* x, const double* y, const double* zp, std::size_t n,
                  double t, double* zeta, double* q) {
  const V T = M::Broadcast(t);
  for (std::size_t j = 0; j < n; ++j) {
    const V X = M::Broadcast(x[j]), Y = M::Broadcast(y[j]), Z = M::Broadcast(zp[j]);
    V zs = M::Broadcast(0.0), qs = M::Broadcast(0.0);
    AddHeads<false, V, M>(c, 0, c.deep_begin, X, Y, Z, T, zs, qs);
    AddHeads<true, V, M>(c, c.deep_begin, c.size, X, Y, Z, T, zs, qs);
    zeta[j] = M::Sum(zs);
    q[j] = M::Sum(qs);
  }
}

// An upper bound of the elevation over the disc of `radius` about (x, y) and the times within
// `half_interval` of t: over it each component's phase stays within d = k radius + w half_interval of
// theta (|dtheta| <= k |dx| + w |dt|), where cos is at most 1 if the range holds a multiple of 2 pi
// (cos theta >= cos d, d < pi) and else cos(|theta| - d) = cos theta cos d + |sin theta| sin d, at its
// nearer end (theta reduced into [-pi, pi]).
template <class V, class M>
double ElevationBoundWith(const ComponentArrays& c, double x, double y, double t, double radius,
                          double half_interval) {
  const V X = M::Broadcast(x), Y = M::Broadcast(y), T = M::Broadcast(t);
  const V R = M::Broadcast(radius), H = M::Broadcast(half_interval);
  const V zero = M::Broadcast(0.0), pi = M::Broadcast(3.141592653589793);
  V s = zero;
  for (std::size_t i = 0; i < c.size; i += M::kWidth) {
    const V k = M::Load(c.k + i);
    V si, co, sd, cd;
    M::SinCos(Phase<V, M>(c, i, k, M::Load(c.cb + i), M::Load(c.sb + i), X, Y, T), &si, &co);
    const V w = M::Load(c.omega + i);
    const V d = (k < zero ? -k : k) * R + (w < zero ? -w : w) * H;  // |k| and |w|: a table takes any sign
    M::SinCos(d < pi ? d : pi, &sd, &cd);
    // a cos(theta) = |a| cos(theta + pi) for a < 0: the same with a cos(theta) and |a| |sin(theta)|.
    const V a = M::Load(c.a + i), ac = a * co;
    const V aa = a < zero ? -a : a, aa_si = aa * (si < zero ? -si : si);
    s += ac >= aa * cd ? aa : ac * cd + aa_si * sd;
  }
  return M::Sum(s);
}
