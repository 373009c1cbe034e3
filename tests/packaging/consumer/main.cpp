// Links the installed library and checks one closed form: C1..C3 of paper Table 2.
#include <cmath>
#include <cstdio>

#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/version.hpp"

int main() {
  srpgnc::srp::OpticalSrp srp;
  if (!srp.configure({1.0 / 74.0, 0.5, 2.0 / 3.0, 0.8, 0.8, 2.0 / 3.0}).ok()) return 1;
  const auto& c = srp.coefficients();
  const bool ok =
      std::abs(c.c1 - 2.0 / 3.0) < 1e-15 && std::abs(c.c2 - 1.0 / 9.0) < 1e-15 && std::abs(c.c3 - 2.0 / 3.0) < 1e-15;
  std::printf("srpgnc %s consumer: C = (%.4f, %.4f, %.4f) %s\n", srpgnc::kVersionString, c.c1, c.c2, c.c3,
              ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
