#pragma once
//! Spherical-harmonic gravity of degree and order <= N in the body-fixed frame (ACAF), from
//! fully normalized coefficients. Singularity-free Cartesian recursion of the exterior solid
//! harmonics V_nm + i W_nm = (R/r)^{n+1} P_nm(sin phi) e^{i m lambda} (Cunningham 1970;
//! Montenbruck & Gill 2000, §3.2): exact on the polar axis, no trigonometry, no heap.
#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <complex>

#include <Eigen/Core>

#include "srpgnc/core/capacity.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"

// The kernel's dot products run on Eigen's packets (SSE2 or NEON at a target's baseline, AVX
// where the build enables it): portable C++20 on every compiler. Unless SRPGNC_PORTABLE is
// defined (a CMake option of the core, docs/conventions.md), on x86-64 with GCC or Clang
// configure() chooses a copy of the kernel built for AVX2 + FMA when the CPU has them
// (src/gravity/sh_gravity_avx2.cpp: the CPU test and the 4-wide lanes live there).
#if !defined(SRPGNC_PORTABLE) && (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define SRPGNC_SH_AVX2_DISPATCH 1
#endif

namespace srpgnc::gravity {

//! Fully normalized (4 pi, no Condon-Shortley phase) coefficients of degree <= N.
//! N_nm = sqrt((2 - delta_m0)(2n + 1)(n - m)!/(n + m)!), C_nm = N_nm Cbar_nm.
template <int N>
struct ShCoefficients {
  double mu = 0.0;                               //!< [m^3/s^2] gravitational parameter the field is scaled to
  double radius = 0.0;                           //!< [m] reference radius R
  int degree = 0;                                //!< [-] runtime degree and order, <= N
  std::array<double, (N + 1) * (N + 1)> cBar{};  //!< [-] Cbar_nm at index n (N + 1) + m
  std::array<double, (N + 1) * (N + 1)> sBar{};  //!< [-] Sbar_nm at index n (N + 1) + m

  //! The array index of (n, m), 0 <= m <= n <= N.
  [[nodiscard]] static constexpr std::size_t index(int n, int m) noexcept {
    return static_cast<std::size_t>(n) * static_cast<std::size_t>(N + 1) + static_cast<std::size_t>(m);
  }
  [[nodiscard]] double& c(int n, int m) noexcept { return cBar[index(n, m)]; }
  [[nodiscard]] double& s(int n, int m) noexcept { return sBar[index(n, m)]; }
  [[nodiscard]] double c(int n, int m) const noexcept { return cBar[index(n, m)]; }
  [[nodiscard]] double s(int n, int m) const noexcept { return sBar[index(n, m)]; }
};

//! [-] normalization factor N_nm (computed without overflow for n <= 85).
[[nodiscard]] inline double shNormalization(int n, int m) noexcept {
  double ratio = 1.0;  // (n - m)!/(n + m)!
  for (int k = n - m + 1; k <= n + m; ++k) ratio /= static_cast<double>(k);
  return std::sqrt((m == 0 ? 1.0 : 2.0) * (2.0 * n + 1.0) * ratio);
}

//! Partial sums in one dot product of the degree-16 kernel.
inline constexpr int kShLanes = 4;

//! kShLanes partial sums of a dot product on Eigen's packets: the same sums in the same order on
//! every path (src/gravity/sh_gravity_avx2.cpp has the AVX2 copy's lanes, with this interface).
struct ShLanes {
  using Pack = Eigen::Array<double, kShLanes, 1>;
  using In = Eigen::Map<const Pack>;  // unaligned loads
  Pack l = Pack::Zero();
  //! One lane group of a harmonic row: vk = (ra z0) v1 - (rb rho2) v2, the same for w, plus
  //! the sectoral (sv, sw) on the unit lane when `unit` is given; stored whole.
  [[gnu::always_inline]] static void group(const double* ra, const double* rb, double z0, double rho2, const double* v1,
                                           const double* w1, const double* v2, const double* w2, const double* unit,
                                           double sv, double sw, double* vk, double* wk, Pack& vv, Pack& ww) noexcept {
    const Pack fa = In(ra) * z0, fb = In(rb) * rho2;
    vv = fa * In(v1) - fb * In(v2);
    ww = fa * In(w1) - fb * In(w2);
    if (unit != nullptr) {
      vv += In(unit) * sv;
      ww += In(unit) * sw;
    }
    Eigen::Map<Pack> outV(vk), outW(wk);
    outV = vv;
    outW = ww;
  }
  [[gnu::always_inline]] static void zero(double* p) noexcept {
    Eigen::Map<Pack> out(p);
    out.setZero();
  }
  [[gnu::always_inline]] void add(const double* cv, const Pack& v, const double* cw, const Pack& w) noexcept {
    l += In(cv) * v + In(cw) * w;
  }
  [[nodiscard]] double total() const noexcept { return (l[0] + l[1]) + (l[2] + l[3]); }
};

template <int N = kMaxGravityDegree>
class ShGravity {
 public:
  //! Degree <= N, mu > 0, R > 0, finite coefficients, Cbar_00 = 1.
  [[nodiscard]] ParamStatus configure(const ShCoefficients<N>& coefficients) noexcept;

  //! [m/s^2] acceleration at r [m], both in ACAF. kInsideReferenceSphere when |r| < R (the
  //! series may diverge there; the value is still returned), kNonFinite for r = 0 or NaN.
  [[nodiscard]] Status acceleration(const Vec3& r, Vec3& a) const noexcept;
  //! The acceleration kernel on the lanes L (ShLanes, or another type with its interface):
  //! inlined into acceleration() (the target's baseline instruction set) and, on x86-64 unless
  //! SRPGNC_PORTABLE is defined, into shAccelerationAvx2() (compiled for AVX2 + FMA, chosen at
  //! configure() when the CPU has them).
  template <class L = ShLanes>
  [[gnu::always_inline]] static inline Status kernel(const ShGravity& g, const Vec3& r, Vec3& a) noexcept;
  //! The same for degree == N, with every row's length known at compile time.
  template <class L = ShLanes>
  [[gnu::always_inline]] static inline Status kernelFull(const ShGravity& g, const Vec3& r, Vec3& a) noexcept;
  //! [m^2/s^2] potential with the sign of point_mass.hpp (U = -mu/r + ...; a = -grad U).
  [[nodiscard]] Status potential(const Vec3& r, double& u) const noexcept;
  //! Acceleration and its gradient d a / d r [1/s^2] (symmetric, trace 0 outside the body).
  [[nodiscard]] Status accelerationAndGradient(const Vec3& r, Vec3& a, Mat3& gradient) const noexcept;

  [[nodiscard]] int degree() const noexcept { return degree_; }
  [[nodiscard]] double radius() const noexcept { return radius_; }
  [[nodiscard]] double mu() const noexcept { return mu_; }

 private:
  static constexpr int kRows = N + 3;  // the gradient needs degree N + 2
  using Table = std::array<double, static_cast<std::size_t>(kRows* kRows)>;
  [[nodiscard]] static constexpr std::size_t idx(int n, int m) noexcept {
    return static_cast<std::size_t>(n) * static_cast<std::size_t>(kRows) + static_cast<std::size_t>(m);
  }

  //! Row n of V, W (m = 0..n) from rows n - 1 and n - 2 (n <= N + 2).
  void buildRow(int n, double x0, double y0, double z0, double rho2, Table& v, Table& w) const noexcept;
  //! V_nm, W_nm for n <= nMax. Returns the status of the point.
  [[nodiscard]] Status harmonics(const Vec3& r, int nMax, Table& v, Table& w) const noexcept;

  // Acceleration kernel: the coefficient of V_kj and W_kj (row k = n + 1 of the harmonics) in
  // each acceleration component, combined at configure() from the three terms of Montenbruck &
  // Gill (2000) Eq. 3.33 that use that harmonic; rows padded to kLanes with zeros.
  static constexpr int kLanes = kShLanes;
  template <class L>
  struct Sums {
    L x, y, z;
  };
  template <class L>
  [[gnu::always_inline]] static inline void row(const ShGravity& g, int k, const double* v1, const double* w1,
                                                const double* v2, const double* w2, double* vk, double* wk, double x0,
                                                double y0, double z0, double rho2, Sums<L>& sums) noexcept;
  template <class L>
  [[gnu::always_inline]] static inline Status finish(const ShGravity& g, const Sums<L>& sums, double r2,
                                                     Vec3& a) noexcept;
  static constexpr int kRowStride = ((N + 2 + kLanes - 1) / kLanes) * kLanes;  // j = 0..N+1, padded
  using RowTable = std::array<double, static_cast<std::size_t>((N + 2) * kRowStride)>;
  [[nodiscard]] static constexpr std::size_t ridx(int k, int j) noexcept {
    return static_cast<std::size_t>(k) * static_cast<std::size_t>(kRowStride) + static_cast<std::size_t>(j);
  }
  alignas(32) RowTable xv_{}, xw_{}, yv_{}, yw_{}, zv_{}, zw_{};
  //! Cunningham's recursion of row k on whole lanes: recA, recB for j <= k - 2, (2k - 1, 0) at
  //! j = k - 1 (the first sub-diagonal: row k - 2 is zero there), zeros beyond.
  alignas(32) RowTable rowA_{}, rowB_{};
  //! Row k's sectoral harmonic (j = k) enters its last lane group as this unit lane (k mod kLanes).
  alignas(32) std::array<double, kShLanes * kShLanes> unitLane_{};

  Table c_{};     //!< unnormalized C_nm
  Table s_{};     //!< unnormalized S_nm
  Table recA_{};  //!< (2n - 1)/(n - m): Cunningham's recursion along n for m <= n - 2
  Table recB_{};  //!< (n + m - 1)/(n - m)
  double mu_ = 0.0;
  double radius_ = 0.0;
  int degree_ = -1;
  bool useAvx2_ = false;  //!< runtime dispatch (SRPGNC_SH_AVX2_DISPATCH, N = kMaxGravityDegree only)
};

#if defined(SRPGNC_SH_AVX2_DISPATCH)
//! ShGravity<kMaxGravityDegree>::kernel compiled for AVX2 + FMA (src/gravity/sh_gravity_avx2.cpp).
[[nodiscard]] Status shAccelerationAvx2(const ShGravity<kMaxGravityDegree>& g, const Vec3& r, Vec3& a) noexcept;
//! True when the CPU runs shAccelerationAvx2 (AVX2 and FMA).
[[nodiscard]] bool shAvx2Available() noexcept;
#endif

// ---------------------------------------------------------------------------------------------

template <int N>
ParamStatus ShGravity<N>::configure(const ShCoefficients<N>& k) noexcept {
  degree_ = -1;
  if (k.degree < 0 || k.degree > N) return {Status::kInvalidParameter, "degree", "must be in [0, capacity]"};
  if (!std::isfinite(k.mu) || !(k.mu > 0.0)) return {Status::kInvalidParameter, "mu", "must be > 0"};
  if (!std::isfinite(k.radius) || !(k.radius > 0.0)) return {Status::kInvalidParameter, "radius", "must be > 0"};
  for (int n = 0; n <= k.degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (!std::isfinite(k.c(n, m)) || !std::isfinite(k.s(n, m))) {
        return {Status::kNonFinite, "coefficients", "must be finite"};
      }
    }
  }
  if (std::abs(k.c(0, 0) - 1.0) > 1e-12) return {Status::kInvalidParameter, "C00", "must be 1"};
  c_.fill(0.0);
  s_.fill(0.0);
  for (int n = 0; n <= k.degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const double norm = shNormalization(n, m);
      c_[idx(n, m)] = norm * k.c(n, m);
      s_[idx(n, m)] = m == 0 ? 0.0 : norm * k.s(n, m);
    }
  }
  for (int n = 0; n < kRows; ++n) {
    for (int m = 0; m < n; ++m) {
      recA_[idx(n, m)] = (2.0 * n - 1.0) / (n - m);
      recB_[idx(n, m)] = (n + m - 1.0) / (n - m);
    }
  }
  rowA_.fill(0.0);
  rowB_.fill(0.0);
  for (int kk = 1; kk <= N + 1; ++kk) {
    for (int j = 0; j <= kk - 2; ++j) {
      rowA_[ridx(kk, j)] = recA_[idx(kk, j)];
      rowB_[ridx(kk, j)] = recB_[idx(kk, j)];
    }
    rowA_[ridx(kk, kk - 1)] = 2.0 * kk - 1.0;
  }
  unitLane_.fill(0.0);
  for (int lane = 0; lane < kShLanes; ++lane) unitLane_[static_cast<std::size_t>(lane) * (kShLanes + 1)] = 1.0;
  // Combined kernel coefficients: harmonic (k, j) enters degree n = k - 1 through the orders
  // m = j - 1 (the d/dx + i d/dy ladder), m = j + 1 (the d/dx - i d/dy ladder, factor
  // L = (n - m + 2)(n - m + 1)) and m = j (d/dz, factor n - m + 1).
  xv_.fill(0.0);
  xw_.fill(0.0);
  yv_.fill(0.0);
  yw_.fill(0.0);
  zv_.fill(0.0);
  zw_.fill(0.0);
  for (int kk = 1; kk <= k.degree + 1; ++kk) {
    const int n = kk - 1;
    for (int j = 0; j <= kk; ++j) {
      const std::size_t e = ridx(kk, j);
      if (j - 1 == 0) {  // m = 0: -C V_{n+1,1} in x, -C W_{n+1,1} in y
        xv_[e] -= c_[idx(n, 0)];
        yw_[e] -= c_[idx(n, 0)];
      } else if (j - 1 >= 1 && j - 1 <= n) {
        const int m = j - 1;
        xv_[e] -= 0.5 * c_[idx(n, m)];
        xw_[e] -= 0.5 * s_[idx(n, m)];
        yv_[e] += 0.5 * s_[idx(n, m)];
        yw_[e] -= 0.5 * c_[idx(n, m)];
      }
      if (j + 1 >= 1 && j + 1 <= n) {
        const int m = j + 1;
        const double ladder = (n - m + 2.0) * (n - m + 1.0);
        xv_[e] += 0.5 * ladder * c_[idx(n, m)];
        xw_[e] += 0.5 * ladder * s_[idx(n, m)];
        yv_[e] += 0.5 * ladder * s_[idx(n, m)];
        yw_[e] -= 0.5 * ladder * c_[idx(n, m)];
      }
      if (j <= n) {
        zv_[e] -= (n - j + 1.0) * c_[idx(n, j)];
        zw_[e] -= (n - j + 1.0) * s_[idx(n, j)];
      }
    }
  }
  mu_ = k.mu;
  radius_ = k.radius;
  degree_ = k.degree;
#if defined(SRPGNC_SH_AVX2_DISPATCH)
  if constexpr (N == kMaxGravityDegree) useAvx2_ = shAvx2Available();
#endif
  return {};
}

template <int N>
void ShGravity<N>::buildRow(int n, double x0, double y0, double z0, double rho2, Table& v, Table& w) const noexcept {
  // Sectoral term and first sub-diagonal from row n - 1 (Montenbruck & Gill 2000, Eq. 3.29) ...
  double* __restrict vn = &v[idx(n, 0)];
  double* __restrict wn = &w[idx(n, 0)];
  const double* __restrict v1 = &v[idx(n - 1, 0)];
  const double* __restrict w1 = &w[idx(n - 1, 0)];
  const double f = 2.0 * n - 1.0;
  vn[n] = f * (x0 * v1[n - 1] - y0 * w1[n - 1]);
  wn[n] = f * (x0 * w1[n - 1] + y0 * v1[n - 1]);
  vn[n - 1] = f * z0 * v1[n - 1];
  wn[n - 1] = f * z0 * w1[n - 1];
  if (n < 2) return;
  // ... then the rest of the row from rows n - 1 and n - 2: no dependency along m, so the loop
  // vectorises (a recursion along n for each m would be latency bound).
  const double* __restrict za = &recA_[idx(n, 0)];
  const double* __restrict zb = &recB_[idx(n, 0)];
  const double* __restrict v2 = &v[idx(n - 2, 0)];
  const double* __restrict w2 = &w[idx(n - 2, 0)];
  for (int m = 0; m <= n - 2; ++m) {
    const double fa = za[m] * z0, fb = zb[m] * rho2;
    vn[m] = fa * v1[m] - fb * v2[m];
    wn[m] = fa * w1[m] - fb * w2[m];
  }
}

template <int N>
Status ShGravity<N>::harmonics(const Vec3& r, int nMax, Table& v, Table& w) const noexcept {
  if (degree_ < 0) return Status::kNotConfigured;
  const double r2 = r.squaredNorm();
  if (!std::isfinite(r2) || !(r2 > 0.0)) return Status::kNonFinite;
  const double rho = radius_ / r2;
  v[idx(0, 0)] = radius_ / std::sqrt(r2);
  w[idx(0, 0)] = 0.0;
  for (int n = 1; n <= nMax; ++n) buildRow(n, r.x() * rho, r.y() * rho, r.z() * rho, radius_ * rho, v, w);
  return r2 < radius_ * radius_ ? Status::kInsideReferenceSphere : Status::kOk;
}

template <int N>
Status ShGravity<N>::acceleration(const Vec3& r, Vec3& a) const noexcept {
#if defined(SRPGNC_SH_AVX2_DISPATCH)
  if constexpr (N == kMaxGravityDegree) {
    if (useAvx2_) return shAccelerationAvx2(*this, r, a);
  }
#endif
  return degree_ == N ? kernelFull(*this, r, a) : kernel(*this, r, a);
}

template <int N>
template <class L>
Status ShGravity<N>::kernel(const ShGravity& g, const Vec3& r, Vec3& a) noexcept {
  // Rows k = 1..degree + 1 of the harmonics (V + i W, Cunningham's recursion as buildRow) are
  // built in three rotating buffers, and each is consumed right away by six dot products with
  // the combined coefficient rows: no table of harmonics, no per-order partial sums in memory.
  // The dot products keep kLanes partial sums (Sums); the rows are zero-padded.
  a.setZero();
  if (g.degree_ < 0) return Status::kNotConfigured;
  const double r2 = r.squaredNorm();
  if (!std::isfinite(r2) || !(r2 > 0.0)) return Status::kNonFinite;
  const double radius = g.radius_;
  const double rho = radius / r2;
  const double x0 = r.x() * rho, y0 = r.y() * rho, z0 = r.z() * rho;
  const double rho2 = radius * rho;
  alignas(32) double bufV[3][kRowStride] = {}, bufW[3][kRowStride] = {};
  double* v2 = bufV[0];  // row k - 2
  double* w2 = bufW[0];
  double* v1 = bufV[1];  // row k - 1
  double* w1 = bufW[1];
  double* vk = bufV[2];  // row k
  double* wk = bufW[2];
  v1[0] = radius / std::sqrt(r2);  // row 0
  Sums<L> sums;
  for (int k = 1; k <= g.degree_ + 1; ++k) {
    row(g, k, v1, w1, v2, w2, vk, wk, x0, y0, z0, rho2, sums);
    double* tv = v2;  // rotate: k - 2 <- k - 1 <- k <- (old k - 2)
    double* tw = w2;
    v2 = v1;
    w2 = w1;
    v1 = vk;
    w1 = wk;
    vk = tv;
    wk = tw;
  }
  return finish(g, sums, r2, a);
}

template <int N>
template <class L>
[[gnu::always_inline]] inline void ShGravity<N>::row(const ShGravity& g, int k, const double* __restrict v1,
                                                     const double* __restrict w1, const double* __restrict v2,
                                                     const double* __restrict w2, double* __restrict vk,
                                                     double* __restrict wk, double x0, double y0, double z0,
                                                     double rho2, Sums<L>& sums) noexcept {
  // Row k of V + i W (Cunningham's recursion, as buildRow) one lane group at a time, each group
  // consumed from registers by the six dot products with the combined coefficient rows and
  // stored whole for the next two rows (no scalar store under a vector load). Rows k - 1 and
  // k - 2 are zero past their ends, so the recursion gives j = k - 1 and the zero padding; the
  // sectoral j = k is added to the last group as a unit lane.
  const int groups = (k + kLanes) / kLanes;  // j = 0..k
  const double f = 2.0 * k - 1.0;
  const double sv = f * (x0 * v1[k - 1] - y0 * w1[k - 1]), sw = f * (x0 * w1[k - 1] + y0 * v1[k - 1]);
  const double* __restrict ra = &g.rowA_[ridx(k, 0)];
  const double* __restrict rb = &g.rowB_[ridx(k, 0)];
  const double* __restrict xv = &g.xv_[ridx(k, 0)];
  const double* __restrict xw = &g.xw_[ridx(k, 0)];
  const double* __restrict yv = &g.yv_[ridx(k, 0)];
  const double* __restrict yw = &g.yw_[ridx(k, 0)];
  const double* __restrict zv = &g.zv_[ridx(k, 0)];
  const double* __restrict zw = &g.zw_[ridx(k, 0)];
  const double* unit = &g.unitLane_[static_cast<std::size_t>(k % kLanes) * kLanes];
  for (int q = 0; q < groups; ++q) {
    const int j = q * kLanes;
    typename L::Pack vv, ww;  // the group, also stored for the next two rows
    L::group(ra + j, rb + j, z0, rho2, v1 + j, w1 + j, v2 + j, w2 + j, q == groups - 1 ? unit : nullptr, sv, sw, vk + j,
             wk + j, vv, ww);
    sums.x.add(xv + j, vv, xw + j, ww);
    sums.y.add(yv + j, vv, yw + j, ww);
    sums.z.add(zv + j, vv, zw + j, ww);
  }
  // Row k + 1 reads one group further (when k + 1 is a multiple of kLanes): zeros there.
  if (groups * kLanes < kRowStride) {
    L::zero(vk + groups * kLanes);
    L::zero(wk + groups * kLanes);
  }
}

template <int N>
template <class L>
[[gnu::always_inline]] inline Status ShGravity<N>::finish(const ShGravity& g, const Sums<L>& sums, double r2,
                                                          Vec3& a) noexcept {
  const double scale = g.mu_ / (g.radius_ * g.radius_);
  a = Vec3(scale * sums.x.total(), scale * sums.y.total(), scale * sums.z.total());
  return r2 < g.radius_ * g.radius_ ? Status::kInsideReferenceSphere : Status::kOk;
}

template <int N>
template <class L>
Status ShGravity<N>::kernelFull(const ShGravity& g, const Vec3& r, Vec3& a) noexcept {
  a.setZero();
  if (g.degree_ < 0) return Status::kNotConfigured;
  const double r2 = r.squaredNorm();
  if (!std::isfinite(r2) || !(r2 > 0.0)) return Status::kNonFinite;
  const double radius = g.radius_;
  const double rho = radius / r2;
  const double x0 = r.x() * rho, y0 = r.y() * rho, z0 = r.z() * rho;
  const double rho2 = radius * rho;
  // Rows 0..N + 1 at index k + 1 (index 0: row -1, zero); not zero-filled: each row writes all
  // it is read at, its padding included.
  alignas(32) double V[N + 3][kRowStride], W[N + 3][kRowStride];
  for (int j = 0; j < kLanes; ++j) V[0][j] = W[0][j] = V[1][j] = W[1][j] = 0.0;  // rows -1 and 0 (one group is read)
  V[1][0] = radius / std::sqrt(r2);                                              // row 0
  Sums<L> sums;
  // k = Ks + 1 a constant in each call: the loops unroll and vectorise.
  [&]<int... Ks>(std::integer_sequence<int, Ks...>) {
    (row(g, Ks + 1, V[Ks + 1], W[Ks + 1], V[Ks], W[Ks], V[Ks + 2], W[Ks + 2], x0, y0, z0, rho2, sums), ...);
  }
  (std::make_integer_sequence<int, N + 1>{});
  return finish(g, sums, r2, a);
}

template <int N>
Status ShGravity<N>::potential(const Vec3& r, double& u) const noexcept {
  u = 0.0;
  Table v, w;
  const Status status = harmonics(r, degree_, v, w);
  if (status == Status::kNonFinite || status == Status::kNotConfigured) return status;
  double sum = 0.0;
  for (int n = 0; n <= degree_; ++n) {
    for (int m = 0; m <= n; ++m) sum += c_[idx(n, m)] * v[idx(n, m)] + s_[idx(n, m)] * w[idx(n, m)];
  }
  u = -mu_ / radius_ * sum;
  return status;
}

template <int N>
Status ShGravity<N>::accelerationAndGradient(const Vec3& r, Vec3& a, Mat3& gradient) const noexcept {
  using Cx = std::complex<double>;
  a.setZero();
  gradient.setZero();
  Table v, w;
  const Status status = harmonics(r, degree_ + 2, v, w);
  if (status == Status::kNonFinite || status == Status::kNotConfigured) return status;
  // F_{n,m} = V + i W, extended to negative orders by F_{n,-k} = (-1)^k (n-k)!/(n+k)! conj(F_{n,k}).
  const auto F = [&](int n, int m) -> Cx {
    if (m >= 0) return {v[idx(n, m)], w[idx(n, m)]};
    const double nn = n;
    if (m == -1) return -std::conj(Cx(v[idx(n, 1)], w[idx(n, 1)])) / (nn * (nn + 1.0));
    return std::conj(Cx(v[idx(n, 2)], w[idx(n, 2)])) / ((nn - 1.0) * nn * (nn + 1.0) * (nn + 2.0));  // m = -2
  };
  // Ladder operators (per 1/R): (d/dx + i d/dy) F_nm = -F_{n+1,m+1},
  // (d/dx - i d/dy) F_nm = (n-m+2)(n-m+1) F_{n+1,m-1}, d/dz F_nm = -(n-m+1) F_{n+1,m}.
  Cx gxx = 0.0, gyy = 0.0, gzz = 0.0, gxy = 0.0, gxz = 0.0, gyz = 0.0;
  double ax = 0.0, ay = 0.0, az = 0.0;
  const Cx i1(0.0, 1.0);
  for (int n = 0; n <= degree_; ++n) {
    const int n2 = n + 2;
    for (int m = 0; m <= n; ++m) {
      const Cx q(c_[idx(n, m)], -s_[idx(n, m)]);
      const double k1 = n - m + 1.0, k2 = n - m + 2.0, k3 = n - m + 3.0, k4 = n - m + 4.0;
      // First derivatives (degree n + 1).
      const Cx plus = -F(n + 1, m + 1);
      const Cx minus = k2 * k1 * F(n + 1, m - 1);
      ax += (q * 0.5 * (plus + minus)).real();
      ay += (q * (-0.5 * i1) * (plus - minus)).real();
      az += (q * (-k1) * F(n + 1, m)).real();
      // Second derivatives (degree n + 2).
      const Cx pp = F(n2, m + 2);
      const Cx pm = -k2 * k1 * F(n2, m);
      const Cx mm = k2 * k1 * k4 * k3 * F(n2, m - 2);
      const Cx zz = k1 * k2 * F(n2, m);
      const Cx zp = k1 * F(n2, m + 1);
      const Cx zm = -k1 * k3 * k2 * F(n2, m - 1);
      gxx += q * 0.25 * (pp + 2.0 * pm + mm);
      gyy += q * -0.25 * (pp - 2.0 * pm + mm);
      gzz += q * zz;
      gxy += q * (-0.25 * i1) * (pp - mm);
      gxz += q * 0.5 * (zp + zm);
      gyz += q * (-0.5 * i1) * (zp - zm);
    }
  }
  const double scaleA = mu_ / (radius_ * radius_);
  a = Vec3(scaleA * ax, scaleA * ay, scaleA * az);
  const double scale = scaleA / radius_;
  gradient << gxx.real(), gxy.real(), gxz.real(), gxy.real(), gyy.real(), gyz.real(), gxz.real(), gyz.real(),
      gzz.real();
  gradient *= scale;
  return status;
}

}  // namespace srpgnc::gravity
