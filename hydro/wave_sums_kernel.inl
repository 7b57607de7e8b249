// The body of SumComponents for one lane type V (double, or a vector of doubles with GCC/clang
// vector-extension arithmetic) and its math M (M::SinCos(x, &s, &c), M::Exp(x), M::Load(p),
// M::Broadcast(x), M::Sum(v), M::Cos(x)). Included by wave_sums.cpp and wave_sums_avx2.cpp only.
//
// Component i: theta = w t - kx x - ky y + phase, zeta = a cos(theta); below the mean level the head is
// q = a cos(theta) ch(z) and the velocity a w (cs(z) cos(theta) along b, -ss(z) sin(theta) down), with
// the depth profiles of linear_waves.hpp written with decaying exponentials (linear_waves.cpp).
template <class V, class M>
WaveSums SumComponentsWith(const ComponentArrays& c, double x, double y, double zp, double t) {
  const V zero = M::Broadcast(0.0);
  V z = zero, zx = zero, zy = zero, zxx = zero, zxy = zero, zyy = zero;
  V q = zero, qx = zero, qy = zero, qz = zero, qxx = zero, qxy = zero, qyy = zero, qxz = zero, qyz = zero,
    qzz = zero;
  V u = zero, v = zero, w = zero, ut = zero, vt = zero, wt = zero;
  const V X = M::Broadcast(x), Y = M::Broadcast(y), Z = M::Broadcast(zp), T = M::Broadcast(t);
  for (std::size_t i = 0; i < c.size; i += M::kWidth) {
    const V a = M::Load(c.a + i), omega = M::Load(c.omega + i), k = M::Load(c.k + i);
    const V cb = M::Load(c.cb + i), sb = M::Load(c.sb + i);
    const V theta = omega * T - M::Load(c.kx + i) * X - M::Load(c.ky + i) * Y + M::Load(c.phase + i);
    V si, co;
    M::SinCos(theta, &si, &co);
    const V ea = M::Exp(-(k * Z));
    const V eb = M::Load(c.bottom + i) / ea;
    const V ic1 = M::Load(c.inv_c1 + i), ic2 = M::Load(c.inv_c2 + i);
    const V ch = (ea + eb) * ic1, sh = (ea - eb) * ic1, cs = (ea + eb) * ic2, ss = (ea - eb) * ic2;
    // zeta = a cos(theta): gradient a k dir sin(theta), Hessian -a k^2 dir dir^T cos(theta).
    const V ak = a * k, akk = ak * k;
    const V akk_co = akk * co, ak_si = ak * si;
    z += a * co;
    zx += ak_si * cb;
    zy += ak_si * sb;
    zxx -= akk_co * cb * cb;
    zxy -= akk_co * cb * sb;
    zyy -= akk_co * sb * sb;
    // q = a cos(theta) ch(z), d ch/dz = -k sh, d sh/dz = -k ch.
    const V akk_co_ch = akk_co * ch, ak_si_ch = ak_si * ch, akk_si_sh = akk * si * sh;
    q += a * co * ch;
    qx += ak_si_ch * cb;
    qy += ak_si_ch * sb;
    qz -= ak * co * sh;
    qxx -= akk_co_ch * cb * cb;
    qxy -= akk_co_ch * cb * sb;
    qyy -= akk_co_ch * sb * sb;
    qxz -= akk_si_sh * cb;
    qyz -= akk_si_sh * sb;
    qzz += akk_co_ch;
    // Orbital velocity and its time derivative (d cos(theta)/dt = -w sin(theta)).
    const V aw = a * omega, aww = aw * omega;
    const V horizontal = aw * cs * co, horizontal_dt = -(aww * cs * si);
    u += horizontal * cb;
    v += horizontal * sb;
    w -= aw * ss * si;
    ut += horizontal_dt * cb;
    vt += horizontal_dt * sb;
    wt -= aww * ss * co;
  }
  return {M::Sum(z),  M::Sum(zx),  M::Sum(zy),  M::Sum(zxx), M::Sum(zxy), M::Sum(zyy), M::Sum(q),  M::Sum(qx),
          M::Sum(qy), M::Sum(qz),  M::Sum(qxx), M::Sum(qxy), M::Sum(qyy), M::Sum(qxz), M::Sum(qyz), M::Sum(qzz),
          M::Sum(u),  M::Sum(v),   M::Sum(w),   M::Sum(ut),  M::Sum(vt),  M::Sum(wt)};
}

// zeta and q only, point by point (the hull pressure's per-vertex evaluation).
template <class V, class M>
void SumHeadsWith(const ComponentArrays& c, const double* x, const double* y, const double* zp, std::size_t n,
                  double t, double* zeta, double* q) {
  const V T = M::Broadcast(t);
  for (std::size_t j = 0; j < n; ++j) {
    const V X = M::Broadcast(x[j]), Y = M::Broadcast(y[j]), Z = M::Broadcast(zp[j]);
    V zs = M::Broadcast(0.0), qs = M::Broadcast(0.0);
    for (std::size_t i = 0; i < c.size; i += M::kWidth) {
      const V theta =
          M::Load(c.omega + i) * T - M::Load(c.kx + i) * X - M::Load(c.ky + i) * Y + M::Load(c.phase + i);
      const V ac = M::Load(c.a + i) * M::Cos(theta);
      const V ea = M::Exp(-(M::Load(c.k + i) * Z));
      const V ch = (ea + M::Load(c.bottom + i) / ea) * M::Load(c.inv_c1 + i);
      zs += ac;
      qs += ac * ch;
    }
    zeta[j] = M::Sum(zs);
    q[j] = M::Sum(qs);
  }
}
