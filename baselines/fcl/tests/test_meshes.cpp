#include "test_meshes.h"

#include <cmath>
#include <map>
#include <utility>

namespace baselines::test {

ccd::Mesh icosphere(double radius, int subdivisions) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  ccd::Mesh m;
  m.name = "icosphere";
  m.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoints;  // shared edges get one midpoint: the mesh stays closed
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]) / 2.0);
      return midpoints[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<std::array<std::int32_t, 3>> finer;
    for (const auto& t : m.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = std::move(finer);
  }
  for (ccd::Vec3& v : m.vertices) v = v.normalized() * radius;
  return m;
}

ccd::Mesh torus(double ring_radius, double tube_radius, int around, int across) {
  ccd::Mesh m;
  m.name = "torus";
  const double two_pi = 2.0 * std::acos(-1.0);
  for (int i = 0; i < around; ++i) {
    const double u = two_pi * i / around;
    for (int j = 0; j < across; ++j) {
      const double v = two_pi * j / across;
      const double r = ring_radius + tube_radius * std::cos(v);
      m.vertices.emplace_back(r * std::cos(u), r * std::sin(u), tube_radius * std::sin(v));
    }
  }
  auto index = [&](int i, int j) { return (i % around) * across + (j % across); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < across; ++j) {
      m.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      m.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  return m;
}

}  // namespace baselines::test
