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
  //! One lane group of a harmonic row (ShLanes::group).
  [[gnu::always_inline]] static void group(const double* ra, const double* rb, double z0, double rho2, const double* v1,
                                           const double* w1, const double* v2, const double* w2, const double* unit,
                                           double sv, double sw, double* vk, double* wk, Pack& vv, Pack& ww) noexcept {
    Pack a, b, pv1, pw1, pv2, pw2;
    load(a, ra);
    load(b, rb);
    load(pv1, v1);
    load(pw1, w1);
    load(pv2, v2);
    load(pw2, w2);
    const Pack fa = a * z0, fb = b * rho2;
    vv = fa * pv1 - fb * pv2;
    ww = fa * pw1 - fb * pw2;
    if (unit != nullptr) {
      Pack u;
      load(u, unit);
      vv += u * sv;
      ww += u * sw;
    }
    std::memcpy(vk, &vv, sizeof vv);
    std::memcpy(wk, &ww, sizeof ww);
  }
  [[gnu::always_inline]] static void zero(double* p) noexcept {
    const Pack z = {};
    std::memcpy(p, &z, sizeof z);
  }
  [[gnu::always_inline]] void add(const double* cv, const Pack& v, const double* cw, const Pack& w) noexcept {
    Pack a, c;
    load(a, cv);
    load(c, cw);
    l += a * v + c * w;
  }
  [[nodiscard]] double total() const noexcept { return (l[0] + l[1]) + (l[2] + l[3]); }

 private:
  //! Through memcpy: no aliasing question, no alignment assumed.
  [[gnu::always_inline]] static void load(Pack& v, const double* p) noexcept { std::memcpy(&v, p, sizeof v); }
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
