#pragma once
//! Elliptic Kepler equation M = E - e sin E, solved with a bounded number of iterations.

namespace srpgnc::ephemeris {

//! [rad] eccentric anomaly E for mean anomaly M [rad] and eccentricity e in [0, 1).
//! Danby's starting guess and at most kKeplerMaxIterations Halley steps; converges to a few ulp
//! for e <= 0.99. The result is in [-pi, pi] for M wrapped to [-pi, pi].
[[nodiscard]] double eccentricAnomalyFromMean(double meanAnomaly, double e) noexcept;

//! [rad] mean anomaly from eccentric anomaly (Kepler's equation).
[[nodiscard]] double meanAnomalyFromEccentric(double eccentricAnomaly, double e) noexcept;

//! [rad] true anomaly from eccentric anomaly, quadrant-safe.
[[nodiscard]] double trueAnomalyFromEccentric(double eccentricAnomaly, double e) noexcept;
//! The same from the eccentric anomaly's cosine and sine.
[[nodiscard]] double trueAnomalyFromEccentric(double cosE, double sinE, double e) noexcept;

//! [rad] eccentric anomaly from true anomaly, quadrant-safe.
[[nodiscard]] double eccentricAnomalyFromTrue(double trueAnomaly, double e) noexcept;

}  // namespace srpgnc::ephemeris
