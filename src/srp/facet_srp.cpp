#include "srpgnc/srp/facet_srp.hpp"

#include <cmath>

namespace srpgnc::srp {

namespace {
[[nodiscard]] bool fraction(double v) noexcept { return v >= 0.0 && v <= 1.0; }

//! Eq. 2 of the side whose reflectivity is (rho, s), emissivity eps and Lambertian coefficient b
//! facing the Sun, with (epsOther, bOther) on the far side: C2's emission term is
//! (b eps - bOther epsOther)/(eps + epsOther), the paper's B_L (eps_f - eps_b)/(eps_f + eps_b)
//! when both coefficients are B_L.
[[nodiscard]] OpticalCoefficients sideCoefficients(double rho, double s, double eps, double b, double epsOther,
                                                   double bOther) noexcept {
  return {2.0 * rho * s, b * rho * (1.0 - s) + (b * eps - bOther * epsOther) / (eps + epsOther), 1.0 - rho * s};
}
}  // namespace

ParamStatus FacetSrp::configure(std::span<const Facet> facets, double mass) noexcept {
  if (facets.empty() || facets.size() > kMaxFacets) {
    return {Status::kInvalidParameter, "facets", "must hold 1 to 32 facets"};
  }
  if (!(std::isfinite(mass) && mass > 0.0)) return {Status::kInvalidParameter, "mass", "must be finite and > 0"};
  for (std::size_t k = 0; k < facets.size(); ++k) {
    const Facet& f = facets[k];
    const double n = f.normal_P.stableNorm();  // scaled: [1e200, 0, 0] does not overflow
    if (!(std::isfinite(f.area) && f.area > 0.0)) return {Status::kInvalidParameter, "facets.area", "must be > 0"};
    if (!(std::isfinite(n) && n > 0.0)) return {Status::kInvalidParameter, "facets.normal", "must be a nonzero vector"};
    if (!(fraction(f.rho) && fraction(f.s) && fraction(f.epsFront) && fraction(f.epsBack) && fraction(f.bFront) &&
          fraction(f.bBack))) {
      return {Status::kInvalidParameter, "facets.optics", "rho, s, eps and B must be in [0, 1]"};
    }
    if (f.epsFront + f.epsBack <= 0.0) {
      return {Status::kInvalidParameter, "facets.optics", "eps_front + eps_back must be > 0 (Eq. 2)"};
    }
  }
  count_ = facets.size();
  mass_ = mass;
  for (std::size_t k = 0; k < count_; ++k) {
    const Facet& f = facets[k];
    Entry& e = facets_[k];
    e.area = f.area;
    e.normal_P = f.normal_P / f.normal_P.stableNorm();
    e.front = sideCoefficients(f.rho, f.s, f.epsFront, f.bFront, f.epsBack, f.bBack);
    e.back = sideCoefficients(f.rho, f.s, f.epsBack, f.bBack, f.epsFront, f.bFront);
    e.twoSided = f.twoSided;
  }
  return {};
}

Facet plateFacet(const OpticalSrpParams& plate) noexcept {
  Facet f;
  f.area = plate.sigma;
  f.normal_P = Vec3::UnitZ();
  f.rho = plate.rho;
  f.s = plate.s;
  f.epsFront = plate.epsFront;
  f.epsBack = plate.epsBack;
  f.bFront = plate.lambertian;
  f.bBack = plate.lambertian;
  f.twoSided = true;
  return f;
}

Vec3 FacetSrp::accelerationP(const Vec3& source_P, double pressure) const noexcept {
  Vec3 force_P = Vec3::Zero();  // [m^2] per unit pressure
  for (std::size_t k = 0; k < count_; ++k) {
    const Entry& e = facets_[k];
    const double cosFront = e.normal_P.dot(source_P);
    const bool front = cosFront > 0.0;
    if (!front && !(e.twoSided && cosFront < 0.0)) continue;  // unlit (or seen edge-on)
    const Vec3 n = front ? e.normal_P : Vec3(-e.normal_P);
    const double ct = front ? cosFront : -cosFront;
    const OpticalCoefficients& c = front ? e.front : e.back;
    force_P -= e.area * ct * (c.c3 * source_P + (c.c1 * ct + c.c2) * n);
  }
  return (pressure / mass_) * force_P;
}

Vec3 FacetSrp::accelerationACH(double alpha, double beta, double d) const noexcept {
  return accelerationACH(panelFrameACH(alpha, beta), d);
}

Vec3 FacetSrp::accelerationACH(const Mat3& dcm_P_ACH, double d) const noexcept {
  // In P axes: the direction to the Sun is -x_ACH.
  return dcm_P_ACH.transpose() * accelerationP(-dcm_P_ACH.col(0), solarPressure(d));
}

}  // namespace srpgnc::srp
