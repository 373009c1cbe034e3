#pragma once
//! Programmer-error checks that print the values that failed (after F Prime's FW_ASSERT):
//! SRPGNC_ASSERT(alpha >= 0.0, alpha, alphaMax) reports the condition, the place and
//! "alpha, alphaMax = -0.1, 0.26" before aborting. Active when NDEBUG is not defined (Debug
//! builds, the CI's Debug leg); in Release the caller's status path handles the case.
#include <cstdio>
#include <cstdlib>

namespace srpgnc::detail {

inline void printValue(double v) noexcept { std::fprintf(stderr, "%.17g", v); }
inline void printValue(long long v) noexcept { std::fprintf(stderr, "%lld", v); }
inline void printValue(bool v) noexcept { std::fprintf(stderr, "%s", v ? "true" : "false"); }
inline void printValue(int v) noexcept { std::fprintf(stderr, "%d", v); }

template <class... Values>
[[noreturn]] void assertFailed(const char* condition, const char* names, const char* file, int line,
                               const Values&... values) noexcept {
  std::fprintf(stderr, "srpgnc: assertion failed: %s at %s:%d", condition, file, line);
  if constexpr (sizeof...(Values) > 0) {
    std::fprintf(stderr, " with %s = ", names);
    bool first = true;
    ((std::fprintf(stderr, first ? "" : ", "), printValue(values), first = false), ...);
  }
  std::fprintf(stderr, "\n");
  std::abort();
}

}  // namespace srpgnc::detail

#ifdef NDEBUG
#define SRPGNC_ASSERT(condition, ...) ((void)0)
#else
#define SRPGNC_ASSERT(condition, ...) \
  ((condition)                        \
       ? (void)0                      \
       : ::srpgnc::detail::assertFailed(#condition, #__VA_ARGS__, __FILE__, __LINE__ __VA_OPT__(, ) __VA_ARGS__))
#endif
