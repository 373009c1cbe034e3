// The degree-16 spherical-harmonic kernel compiled for AVX2 + FMA, chosen at run time by
// ShGravity::configure() when the CPU has them (the rest of the build stays x86-64 baseline).
// The GCC/Clang extensions of the dispatch live here, not in the flight header: the CPU test
// and the lanes as one 4-wide generic vector (one AVX2 register; Eigen's packets follow the
// translation unit's flags, which stay baseline). Empty on other targets and in the portable
// build (SRPGNC_PORTABLE).
#include "srpgnc/gravity/sh_gravity.hpp"

#include <cstring>

#if defined(SRPGNC_SH_AVX2_DISPATCH)
namespace srpgnc::gravity {

namespace {
//! ShLanes' interface and summation order on a generic vector.
struct Avx2Lanes {
  using Pack = double __attribute__((vector_size(kShLanes * sizeof(double))));
  Pack l = {};
  [[gnu::always_inline]] void add(const double* cv, const double* v, const double* cw, const double* w) noexcept {
    Pack a, b, c, d;  // loads through memcpy: no aliasing question, no alignment assumed
    std::memcpy(&a, cv, sizeof a);
    std::memcpy(&b, v, sizeof b);
    std::memcpy(&c, cw, sizeof c);
    std::memcpy(&d, w, sizeof d);
    l += a * b + c * d;
  }
  [[nodiscard]] double total() const noexcept { return (l[0] + l[1]) + (l[2] + l[3]); }
};
}  // namespace

__attribute__((target("avx2,fma"))) Status shAccelerationAvx2(const ShGravity<kMaxGravityDegree>& g, const Vec3& r,
                                                              Vec3& a) noexcept {
  return g.degree() == kMaxGravityDegree ? ShGravity<kMaxGravityDegree>::kernelFull<Avx2Lanes>(g, r, a)
                                         : ShGravity<kMaxGravityDegree>::kernel<Avx2Lanes>(g, r, a);
}

bool shAvx2Available() noexcept {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

}  // namespace srpgnc::gravity
#endif
