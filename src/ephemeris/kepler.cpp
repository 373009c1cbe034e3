#include "srpgnc/ephemeris/kepler.hpp"

#include <cmath>

#include "srpgnc/core/capacity.hpp"
#include "srpgnc/core/math.hpp"

namespace srpgnc::ephemeris {

double eccentricAnomalyFromMean(double meanAnomaly, double e) noexcept {
  const double m = wrapToPi(meanAnomaly);
  // Danby (1987) starting value: E0 = M + 0.85 e sign(sin M).
  double ecc = m + (m >= 0.0 ? 0.85 : -0.85) * e;
  for (int k = 0; k < kKeplerMaxIterations; ++k) {
    const double s = e * std::sin(ecc);
    const double c = e * std::cos(ecc);
    const double f0 = ecc - s - m;
    const double f1 = 1.0 - c;
    const double f2 = s;
    // Halley step.
    const double delta = f0 / (f1 - 0.5 * f0 * f2 / f1);
    ecc -= delta;
    if (std::abs(delta) <= 1e-15 * (1.0 + std::abs(ecc))) break;
  }
  return ecc;
}

double meanAnomalyFromEccentric(double eccentricAnomaly, double e) noexcept {
  return eccentricAnomaly - e * std::sin(eccentricAnomaly);
}

double trueAnomalyFromEccentric(double eccentricAnomaly, double e) noexcept {
  return trueAnomalyFromEccentric(std::cos(eccentricAnomaly), std::sin(eccentricAnomaly), e);
}

double trueAnomalyFromEccentric(double cosE, double sinE, double e) noexcept {
  return std::atan2(std::sqrt(1.0 - e * e) * sinE, cosE - e);
}

double eccentricAnomalyFromTrue(double trueAnomaly, double e) noexcept {
  const double beta = std::sqrt(1.0 - e * e);
  return std::atan2(beta * std::sin(trueAnomaly), e + std::cos(trueAnomaly));
}

}  // namespace srpgnc::ephemeris
