#include "srpgnc/control/qlaw_gain.hpp"

#include <cmath>

#include "srpgnc/core/math.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"

namespace srpgnc::control {

using namespace orbit;

ParamStatus QlawGain::configure(const QlawParams& p) noexcept {
  const double scalars[] = {p.wp, p.m, p.n, p.r, p.b, p.rpMin, p.k};
  for (double v : scalars) {
    if (!std::isfinite(v)) return {Status::kNonFinite, "qlaw", "parameters must be finite"};
  }
  for (double w : p.w) {
    if (!std::isfinite(w)) return {Status::kNonFinite, "w", "must be finite"};
    if (w < 0.0) return {Status::kInvalidParameter, "w", "must be >= 0"};
  }
  if (p.wp < 0.0) return {Status::kInvalidParameter, "wp", "must be >= 0"};
  if (!(p.m > 0.0)) return {Status::kInvalidParameter, "m", "must be > 0"};
  if (!(p.n > 0.0) || !(p.n <= kMaxExponentN) || std::fmod(p.n, 2.0) != 0.0) {
    return {Status::kInvalidParameter, "n", "must be a positive even number up to 64"};
  }
  if (!(p.r > 0.0)) return {Status::kInvalidParameter, "r", "must be > 0"};
  if (p.b < 0.0) return {Status::kInvalidParameter, "b", "must be >= 0"};
  if (!(p.rpMin > 0.0)) return {Status::kInvalidParameter, "rp_min", "must be > 0"};
  if (p.k < 0.0) return {Status::kInvalidParameter, "k", "must be >= 0"};
  if (p.bestRates != BestCaseRates::kPetropoulos && p.bestRates != BestCaseRates::kSrpAware) {
    return {Status::kInvalidParameter, "best_rates", "must be kPetropoulos or kSrpAware"};
  }
  if (p.angleDerivative != AngleDistanceDerivative::kExact && p.angleDerivative != AngleDistanceDerivative::kPaper) {
    return {Status::kInvalidParameter, "angle_derivative",
            "must be set: kPaper or kExact (no default; docs/control.md)"};
  }
  params_ = p;
  return {};
}

double QlawGain::cosTrueAnomalyOmegaMax(double e) noexcept {
  const double a = (1.0 - e * e) / (2.0 * e * e * e);
  const double s = std::sqrt(a * a + 1.0 / 27.0);
  // u = cbrt(A + s) - cbrt(s - A) is the real root of u^3 + u = 2 A (Cardano). Both
  // subtractions cancel for small e (A ~ 1/(2 e^3)): s - A = (1/27)/(s + A) exactly, and with
  // w = e u, cos f* = u - 1/e = (u^3 - 1/e^3)/(u^2 + u/e + 1/e^2) = -e (w + 1)/(w^2 + w + 1).
  // cbrt((1/27)/(s + A)) = 1/(3 cbrt(s + A)): one cube root.
  const double c = std::cbrt(a + s);
  const double w = e * (c - 1.0 / (3.0 * c));
  return -e * (w + 1.0) / (w * w + w + 1.0);
}

Status QlawGain::rates(const Vec5& x, double g0, double mu, double b, QlawRates& out,
                       const orbit::ElementTrig* trig) noexcept {
  out = QlawRates{};
  const double a = x(kA), e = x(kE), inc = x(kI), omega = x(kOmega);
  // omega = theta - f: its cosine and sine from theirs when given.
  const double sinI = trig != nullptr ? trig->sinI : std::sin(inc), cosI = trig != nullptr ? trig->cosI : std::cos(inc);
  if (!(a > 0.0) || !(e > 0.0) || !(e < 1.0) || !(std::abs(sinI) > 0.0) || !(g0 > 0.0) || !(mu > 0.0)) {
    return Status::kSingularElements;
  }
  const double p = a * (1.0 - e * e);
  const double h = std::sqrt(mu * p);
  const double so = trig != nullptr ? trig->sinTheta * trig->cosF - trig->cosTheta * trig->sinF : std::sin(omega);
  const double co = trig != nullptr ? trig->cosTheta * trig->cosF + trig->sinTheta * trig->sinF : std::cos(omega);
  // Eq. 19.
  out.xdotMax(kA) = 2.0 * g0 * std::sqrt(a * a * a * (1.0 + e) / (mu * (1.0 - e)));
  out.xdotMax(kE) = 2.0 * g0 * std::sqrt(p / mu);
  out.xdotMax(kI) = p * g0 / (h * (std::sqrt(1.0 - e * e * so * so) - e * std::abs(co)));
  const double raanDot = p * g0 / (h * std::abs(sinI) * (std::sqrt(1.0 - e * e * co * co) - e * std::abs(so)));
  out.xdotMax(kRaan) = raanDot;
  // Petropoulos (2005): omega in-plane maximum at f*, out-of-plane via the node rate.
  const double cf = cosTrueAnomalyOmegaMax(e);
  const double sf2 = std::max(0.0, 1.0 - cf * cf);
  const double rStar = p / (1.0 + e * cf);
  const double omegaIn = g0 / (e * h) * std::sqrt(p * p * cf * cf + (p + rStar) * (p + rStar) * sf2);
  const double omegaOut = raanDot * std::abs(cosI);
  out.xdotMax(kOmega) = (omegaIn + b * omegaOut) / (1.0 + b);
  // Eq. 20: only the a and e partials are kept.
  out.dXdotMaxDx(kA) = 3.0 * g0 * std::sqrt(a * (1.0 + e) / (mu * (1.0 - e)));
  out.dXdotMaxDx(kE) = -2.0 * g0 * e * std::sqrt(a / (mu * (1.0 - e * e)));
  return Status::kOk;
}

double QlawGain::srpRatePerG0(int j, const Vec5& x, double direction, double mu, Vec3* best3) const noexcept {
  const auto rateAt = [&](double f) {
    Mat53 B;
    if (gaussMatrixAch(orbit::elementsOf(x, f), mu, B) != Status::kOk) return -1e300;
    const Vec3 chi = direction * B.row(j).transpose();
    AttitudeCommand cmd;
    if (law_.solve(chi, cmd) == Status::kNonFinite) return -1e300;
    return -cmd.jPerG0;  // J/g0 = -chi . ghat: the law's maximum of chi . ghat
  };
  double best = -1e300, fb = 0.0;
  constexpr double step = 2.0 * kPi / kSrpRateAnomalies;
  for (int k = 0; k < kSrpRateAnomalies; ++k) {
    const double f = -kPi + step * k;
    if (const double r = rateAt(f); r > best) {
      best = r;
      fb = f;
    }
  }
  // Refine: golden-section search on [fb - step, fb + step] (the rate is smooth in f).
  constexpr double kGolden = 0.6180339887498949;
  double lo = fb - step, hi = fb + step;
  double f1 = hi - kGolden * (hi - lo), f2 = lo + kGolden * (hi - lo);
  double r1 = rateAt(f1), r2 = rateAt(f2);
  for (int it = 0; it < 12; ++it) {
    if (r1 < r2) {
      lo = f1;
      f1 = f2;
      r1 = r2;
      f2 = lo + kGolden * (hi - lo);
      r2 = rateAt(f2);
    } else {
      hi = f2;
      f2 = f1;
      r2 = r1;
      f1 = hi - kGolden * (hi - lo);
      r1 = rateAt(f1);
    }
  }
  if (std::max(r1, r2) > best) {
    best = std::max(r1, r2);
    fb = r1 > r2 ? f1 : f2;
  }
  if (best3 != nullptr) {
    Mat53 B;
    AttitudeCommand cmd;
    if (gaussMatrixAch(orbit::elementsOf(x, fb), mu, B) == Status::kOk)
      (void)law_.solve(direction * B.row(j).transpose(), cmd);
    *best3 = Vec3(fb, cmd.alpha, cmd.beta);
  }
  return best;
}

Status QlawGain::srpRates(const Vec5& x, const Vec5& d, double g0, double mu, QlawRates& out) const noexcept {
  QlawRates paper;
  if (const Status st = rates(x, g0, mu, params_.b, paper); st != Status::kOk) return st;
  out = QlawRates{};
  for (int j = 0; j < 5; ++j) {
    const double direction = d(j) > 0.0 ? -1.0 : 1.0;  // towards the target (either way at d = 0)
    const double floor = kSrpRateFloor * paper.xdotMax(j);
    Vec3 arg;  // (f, alpha, beta) of the maximum
    const double rate = g0 * srpRatePerG0(j, x, direction, mu, &arg);
    out.xdotMax(j) = std::max(rate, floor);
    if (j != kA && j != kE) continue;  // Eq. 20 keeps the a and e partials only
    if (rate <= floor) {
      out.dXdotMaxDx(j) = kSrpRateFloor * paper.dXdotMaxDx(j);
      continue;
    }
    // Danskin: the partial of the maximum is the partial at the maximiser, attitude and f held.
    const double h = j == kA ? 1e-6 * x(kA) : 1e-6;
    const auto held = [&](double dx) {
      Vec5 xs = x;
      xs(j) += dx;
      Mat53 B;
      if (gaussMatrixAch(orbit::elementsOf(xs, arg(0)), mu, B) != Status::kOk) return 0.0;
      return -g0 * law_.costPerG0(direction * B.row(j).transpose(), arg(1), arg(2));
    };
    out.dXdotMaxDx(j) = (held(h) - held(-h)) / (2.0 * h);
  }
  return Status::kOk;
}

Status QlawGain::evaluate(const GainInput& in, GainOutput& out) const noexcept {
  out = GainOutput{};
  if (!in.x.allFinite() || !in.xRef.allFinite() || !in.B_ACH.allFinite() || !std::isfinite(in.g0)) {
    return Status::kNonFinite;
  }
  const QlawParams& q = params_;
  // Distances (Eq. 11) and their derivatives; the angles' distance acos(cos(delta)) is the
  // magnitude of delta wrapped to [-pi, pi], the sign of sin(delta) its sign.
  out.error = wrappedElementErrors(in.x, in.xRef);
  Vec5 d, dd;
  for (int j = 0; j < 5; ++j) {
    const double delta = out.error(j);
    if (j == kOmega || j == kRaan) {
      d(j) = std::abs(delta);
      dd(j) =
          q.angleDerivative == AngleDistanceDerivative::kPaper ? 1.0 : (delta > 0.0 ? 1.0 : (delta < 0.0 ? -1.0 : 0.0));
    } else {
      d(j) = delta;
      dd(j) = 1.0;
    }
  }
  QlawRates rt;
  const Status rateStatus = q.bestRates == BestCaseRates::kSrpAware ? srpRates(in.x, d, in.g0, in.mu, rt)
                                                                    : rates(in.x, in.g0, in.mu, q.b, rt, in.trig);
  if (rateStatus != Status::kOk) return rateStatus;

  // Scaled distances x^_j = d_j / xdot~_j and Eq. 15's first line (docs/design.md §4 correction).
  Vec5 xh, dxh;
  for (int j = 0; j < 5; ++j) {
    const double rate = rt.xdotMax(j);
    xh(j) = d(j) / rate;
    dxh(j) = dd(j) / rate - d(j) / (rate * rate) * rt.dXdotMaxDx(j);
  }

  // S_a (Eq. 11) and its derivative with the chain factor 1/(m a_r) (docs/design.md §4).
  const double aRef = in.xRef(kA);
  // n is a positive even integer (configure): u^(n-1) and u^n by products, one pow for the r-th root.
  const double u = (in.x(kA) - aRef) / (q.m * aRef);
  double unm1 = 1.0;
  for (int k = 1; k < static_cast<int>(q.n); ++k) unm1 *= u;
  const double un = unm1 * u;
  const double sa = q.r == 1.0 ? 1.0 + un : (q.r == 2.0 ? std::sqrt(1.0 + un) : std::pow(1.0 + un, 1.0 / q.r));
  const double dSa = (q.n / q.r) * (sa / (1.0 + un)) * unm1 / (q.m * aRef);

  // Penalty P (Eq. 11) with the exact partials of exp(k (1 - a (1 - e) / rp_min)).
  const double rp = in.x(kA) * (1.0 - in.x(kE));
  const double penalty = q.wp > 0.0 ? std::exp(q.k * (1.0 - rp / q.rpMin)) : 0.0;
  const double dPda = -q.k * (1.0 - in.x(kE)) / q.rpMin * penalty;
  const double dPde = q.k * in.x(kA) / q.rpMin * penalty;
  const double scale = 1.0 + q.wp * penalty;

  // K (Eq. 10) diagonal.
  Vec5 kd;
  kd(kA) = q.w[0] * sa;
  for (int j = 1; j < 5; ++j) kd(j) = q.w[static_cast<std::size_t>(j)];
  const double quad = [&] {
    double acc = 0.0;
    for (int j = 0; j < 5; ++j) acc += kd(j) * xh(j) * xh(j);
    return acc;
  }();
  out.V = 0.5 * scale * quad;

  // Row j of x^T K^ (Eq. 14): K_jj x^_j dx^_j/dx_j + 1/2 x^T (dK/dx_j) x^.
  for (int j = 0; j < 5; ++j) out.gradV(j) = scale * kd(j) * xh(j) * dxh(j);
  out.gradV(kA) += 0.5 * (q.wp * dPda * quad + scale * q.w[0] * dSa * xh(kA) * xh(kA));
  out.gradV(kE) += 0.5 * q.wp * dPde * quad;

  // Eq. 16.
  out.chi_ACH = -(out.gradV.transpose() * in.B_ACH).transpose();
  return Status::kOk;
}

}  // namespace srpgnc::control
