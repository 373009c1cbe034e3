#include "srpgnc/sim/dormand_prince.hpp"
#include "srpgnc/sim/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace srpgnc::sim {

namespace {

using dormand_prince::kA;
using dormand_prince::kC;
using dormand_prince::kE;

constexpr double kSafety = 0.9, kGrowthMax = 10.0, kShrinkMin = 0.2;
//! [-] errors below which the growth factor kSafety err^(-1/5) exceeds kGrowthMax: (0.09)^5.
constexpr double kErrorForMaxGrowth = 0.09 * 0.09 * 0.09 * 0.09 * 0.09;
constexpr double kShrinkOnFailure = 0.25;  //!< after a recoverable right-hand-side failure

//! Cubic Hermite interpolant of a step [0, h] at theta in [0, 1].
State6 hermite(const State6& y0, const State6& f0, const State6& y1, const State6& f1, double h, double theta) {
  const double t2 = theta * theta, t3 = t2 * theta;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + theta, h01 = 3.0 * t2 - 2.0 * t3, h11 = t3 - t2;
  State6 y{};
  for (std::size_t i = 0; i < 6; ++i) y[i] = h00 * y0[i] + h * (h10 * f0[i] + h11 * f1[i]) + h01 * y1[i];
  return y;
}

bool signChanged(double g0, double g1) { return g0 != 0.0 && (g1 == 0.0 || (g0 < 0.0) != (g1 < 0.0)); }

}  // namespace

DormandPrince::DormandPrince(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots)
    : options_(options), rhs_(std::move(rhs)), roots_(std::move(roots)), nRoots_(nRoots) {
  if (nRoots < 0 || nRoots > 8) throw std::invalid_argument("dp54: at most 8 root functions");
  const bool fixed = options.fixedStep > 0.0;
  if (!fixed && (!(options.rtol > 0.0) || !std::isfinite(options.rtol) || !(options.atolPosition >= 0.0) ||
                 !(options.atolVelocity >= 0.0) || !(options.rtol + options.atolPosition > 0.0))) {
    throw std::invalid_argument("dp54: the tolerances must be finite, rtol > 0 and the absolute ones >= 0");
  }
  if (!std::isfinite(options.fixedStep) || options.fixedStep < 0.0 || options.maxSteps <= 0) {
    throw std::invalid_argument("dp54: fixedStep must be finite and >= 0, maxSteps > 0");
  }
}

int DormandPrince::callRhs(double t, const State6& y, State6& f) {
  const int status = rhs_(t, y, f);
  ++stats_.rhsEvals;
  bool finite = true;
  for (double v : f) finite = finite && std::isfinite(v);
  if (status < 0 || !finite) {  // a NaN derivative is unrecoverable, as for SUNDIALS
    throw NumericalError("dp54: the right-hand side failed unrecoverably (" +
                         std::string(finite ? "its status" : "a value not finite") + ") at t = " + numberText(t) +
                         " s");
  }
  return status;
}

void DormandPrince::evaluate(double t, const State6& y, State6& f) {
  if (callRhs(t, y, f) != 0) {
    throw NumericalError("dp54: the right-hand side failed (its status) at t = " + numberText(t) + " s");
  }
}

void DormandPrince::reset(double t0, const State6& y0) {
  if (started_) ++stats_.reinits;
  started_ = true;
  t_ = t0;
  y_ = y0;
  haveF_ = false;
  if (nRoots_ > 0) {
    roots_(t_, y_, g_.data());
    ++stats_.rootEvals;
  }
}

double DormandPrince::weightedRms(const State6& v, const State6& yScale) const noexcept {
  double sum = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    const double atol = i < 3 ? options_.atolPosition : options_.atolVelocity;
    const double w = v[i] / (options_.rtol * std::abs(yScale[i]) + atol);
    sum += w * w;
  }
  return std::sqrt(sum / 6.0);
}

double DormandPrince::startingStep(double tEnd) {
  // Hairer, Norsett & Wanner (1993), II.4: a first guess from the sizes of y and f, an Euler
  // step to estimate the second derivative, then the step of a unit error at order 5.
  const double d0 = weightedRms(y_, y_), d1 = weightedRms(f_, y_);
  const double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  State6 y1{}, f1{};
  for (std::size_t i = 0; i < 6; ++i) y1[i] = y_[i] + h0 * f_[i];
  evaluate(t_ + h0, y1, f1);
  State6 df{};
  for (std::size_t i = 0; i < 6; ++i) df[i] = f1[i] - f_[i];
  const double d2 = weightedRms(df, y_) / h0;
  const double dMax = std::max(d1, d2);
  const double h1 = dMax <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / dMax, 1.0 / 5.0);
  return std::min({100.0 * h0, h1, tEnd - t_});
}

bool DormandPrince::tryStep(double h, double tNew, State6& yNew, State6& fNew, double& errNorm) {
  std::array<State6, 7> k;
  k[0] = f_;
  State6 ys;
  // Stage S with its number of terms known at compile time (the sums unroll and vectorise).
  const auto stage = [&]<std::size_t S>() {
    for (std::size_t i = 0; i < 6; ++i) {
      double acc = kA[S][0] * k[0][i];
      for (std::size_t j = 1; j < S; ++j) acc += kA[S][j] * k[j][i];
      ys[i] = y_[i] + h * acc;
    }
    const double ts = kC[S] == 1.0 ? tNew : t_ + kC[S] * h;  // the step's end exactly (a restart's first stage)
    return callRhs(ts, ys, k[S]) == 0;
  };
  const bool ok = [&]<std::size_t... S>(std::index_sequence<S...>) {
    return (stage.template operator()<S + 1>() && ...);
  }
  (std::make_index_sequence<6>{});
  if (!ok) return false;
  yNew = ys;  // the last stage's argument is the 5th-order solution (FSAL)
  fNew = k[6];
  State6 err;
  for (std::size_t i = 0; i < 6; ++i) {
    double acc = kE[0] * k[0][i];
    for (std::size_t j = 2; j < 7; ++j) acc += kE[j] * k[j][i];  // kE[1] = 0
    err[i] = h * acc;
  }
  errNorm = options_.fixedStep > 0.0 ? 0.0 : weightedRms(err, y_);
  return std::isfinite(errNorm);
}

void DormandPrince::locateRoot(double t1, const State6& y1, const State6& f1, const std::array<double, 8>& g1,
                               double& tRoot, State6& yRoot, std::array<double, 8>& gRoot) {
  const double h = t1 - t_;
  // Time resolution of the search: SUNDIALS' 100 units of roundoff of |t| + |h|.
  const double tol = 100.0 * std::numeric_limits<double>::epsilon() * (std::abs(t_) + std::abs(h));
  std::array<double, 8> g{};
  const auto at = [&](double t, State6& y) {
    y = hermite(y_, f_, y1, f1, h, (t - t_) / h);
    roots_(t, y, g.data());
    ++stats_.rootEvals;
  };
  tRoot = t1;
  yRoot = y1;
  gRoot = g1;
  for (int c = 0; c < nRoots_; ++c) {
    const std::size_t ci = static_cast<std::size_t>(c);
    if (!signChanged(g_[ci], g1[ci])) continue;
    // Illinois on component c over [lo, hi] (hi on the far side of the change), within the
    // earliest root found so far.
    double lo = t_, hi = t1, gLo = g_[ci], gHi = g1[ci];
    State6 yHi = y1;
    std::array<double, 8> gAtHi = g1;
    int side = 0;
    for (int it = 0; it < 100 && hi - lo > tol && gHi != 0.0; ++it) {
      double tc = (lo * gHi - hi * gLo) / (gHi - gLo);
      if (!(tc > lo && tc < hi)) tc = 0.5 * (lo + hi);
      State6 yc{};
      at(tc, yc);
      const double gc = g[ci];
      if (gc == 0.0 || (gc < 0.0) == (gHi < 0.0)) {
        hi = tc;
        gHi = gc;
        yHi = yc;
        gAtHi = g;
        if (side == 1) gLo *= 0.5;
        side = 1;
      } else {
        lo = tc;
        gLo = gc;
        if (side == -1) gHi *= 0.5;
        side = -1;
      }
    }
    if (hi < tRoot - tol) {
      rootsFound_.fill(0);
      tRoot = hi;
      yRoot = yHi;
      gRoot = gAtHi;
    }
    if (hi <= tRoot + tol) rootsFound_[ci] = g1[ci] > g_[ci] ? 1 : -1;
  }
}

Integrator::Outcome DormandPrince::advance(double tout, double tstop, double& t, State6& y) {
  const double tEnd = std::min(tout, tstop);
  if (!haveF_) {
    evaluate(t_, y_, f_);
    haveF_ = true;
  }
  const bool fixed = options_.fixedStep > 0.0;
  if (tEnd > t_ && !(hNext_ > 0.0)) hNext_ = fixed ? options_.fixedStep : startingStep(tEnd);
  long steps = 0;
  while (tEnd > t_) {
    if (++steps > options_.maxSteps) {
      throw NumericalError("dp54: too much work: more than " + std::to_string(options_.maxSteps) +
                           " steps before t = " + numberText(tEnd) + " s (at t = " + numberText(t_) + " s)");
    }
    const double hProposed = hNext_;
    double h = std::min(hProposed, tEnd - t_);
    State6 yNew{}, fNew{};
    double errNorm = 0.0;
    bool rejected = false;
    bool last = false;
    double tNew = 0.0;
    for (;;) {
      last = h >= tEnd - t_;
      tNew = last ? tEnd : t_ + h;
      const bool ok = tryStep(h, tNew, yNew, fNew, errNorm);
      if (ok && errNorm <= 1.0) break;
      if (ok) ++stats_.errTestFails;
      rejected = true;
      h *= ok ? std::max(kShrinkMin, kSafety * std::pow(errNorm, -0.2)) : kShrinkOnFailure;
      if (!(h > 1e-12 * std::max(1.0, std::abs(t_))) || fixed) {
        throw NumericalError(
            "dp54: " + std::string(ok ? "the error test failed" : "the right-hand side failed recoverably") +
            " at t = " + numberText(t_) + " s with the step at " + numberText(h) + " s");
      }
    }
    // The next step: grown or shrunk from this one's error; a step shortened to end at tEnd
    // keeps the proposal it was cut from.
    double hControl =
        fixed ? options_.fixedStep
              : h * std::clamp(errNorm > kErrorForMaxGrowth ? kSafety * std::pow(errNorm, -0.2) : kGrowthMax,
                               kShrinkMin, rejected ? 1.0 : kGrowthMax);
    if (last && !rejected && h < hProposed) hControl = std::max(hControl, hProposed);
    hNext_ = hControl;
    ++stats_.steps;
    if (nRoots_ > 0) {
      std::array<double, 8> gNew{};
      roots_(tNew, yNew, gNew.data());
      ++stats_.rootEvals;
      bool any = false;
      for (int c = 0; c < nRoots_; ++c)
        any = any || signChanged(g_[static_cast<std::size_t>(c)], gNew[static_cast<std::size_t>(c)]);
      if (any) {
        rootsFound_.fill(0);
        double tRoot = tNew;
        State6 yRoot{};
        std::array<double, 8> gRoot{};
        locateRoot(tNew, yNew, fNew, gNew, tRoot, yRoot, gRoot);
        t_ = tRoot;
        y_ = yRoot;
        g_ = gRoot;
        if (tRoot == tNew) {
          f_ = fNew;
        } else {
          haveF_ = false;  // evaluated at the next advance
        }
        t = t_;
        y = y_;
        return Outcome::kRoot;
      }
      g_ = gNew;
    }
    t_ = tNew;
    y_ = yNew;
    f_ = fNew;
  }
  t = t_;
  y = y_;
  return Outcome::kReached;
}

}  // namespace srpgnc::sim
