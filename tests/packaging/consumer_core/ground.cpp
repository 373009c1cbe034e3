// Links the installed ground tools and checks one closed form: the volume and centroid of a
// 2 x 2 x 2 m cube centred at (1, 2, 3) m (8 m^3, the centre).
#include <array>
#include <cmath>
#include <cstdio>

#include "srpgnc/ground/shape_harmonics.hpp"

int main() {
  using srpgnc::Vec3;
  std::array<Vec3, 8> v;
  for (int i = 0; i < 8; ++i)
    v[static_cast<std::size_t>(i)] = Vec3(i & 1 ? 2.0 : 0.0, i & 2 ? 3.0 : 1.0, i & 4 ? 4.0 : 2.0);
  // Outward triangles of the six faces (vertex index bits: x = 1, y = 2, z = 4).
  const std::array<srpgnc::gravity::Face, 12> f = {{{0, 2, 1},
                                                    {1, 2, 3},
                                                    {4, 5, 6},
                                                    {5, 7, 6},
                                                    {0, 1, 4},
                                                    {1, 5, 4},
                                                    {2, 6, 3},
                                                    {3, 6, 7},
                                                    {0, 4, 2},
                                                    {2, 4, 6},
                                                    {1, 3, 5},
                                                    {3, 7, 5}}};
  const srpgnc::ground::MassProperties m = srpgnc::ground::massProperties(v, f);
  const bool ok = std::abs(m.volume - 8.0) < 1e-12 && (m.centroid - Vec3(1.0, 2.0, 3.0)).norm() < 1e-12;
  std::printf("ground consumer: volume %.6f m^3, centroid (%.3f, %.3f, %.3f) %s\n", m.volume, m.centroid.x(),
              m.centroid.y(), m.centroid.z(), ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
