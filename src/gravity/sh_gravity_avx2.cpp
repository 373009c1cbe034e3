// The degree-16 spherical-harmonic kernel compiled for AVX2 + FMA, chosen at run time by
// ShGravity::configure() when the CPU has them (the rest of the build stays x86-64 baseline).
// Empty on other targets and in the portable build (SRPGNC_PORTABLE).
#include "srpgnc/gravity/sh_gravity.hpp"

#if defined(SRPGNC_SH_AVX2_DISPATCH)
namespace srpgnc::gravity {

__attribute__((target("avx2,fma"))) Status shAccelerationAvx2(const ShGravity<kMaxGravityDegree>& g, const Vec3& r,
                                                              Vec3& a) noexcept {
  return g.degree() == kMaxGravityDegree ? ShGravity<kMaxGravityDegree>::kernelFull(g, r, a)
                                         : ShGravity<kMaxGravityDegree>::kernel(g, r, a);
}

}  // namespace srpgnc::gravity
#endif
