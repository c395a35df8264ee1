#include "test_meshes.h"

#include <cmath>

namespace fast_test {

ccd::Mesh sphere(int slices, int stacks, double radius, double bumps) {
  ccd::Mesh m;
  m.name = "sphere";
  auto point = [&](double theta, double phi) {
    const double r = radius * (1.0 + bumps * std::sin(3.0 * phi) * std::sin(2.0 * theta));
    return ccd::Vec3(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
  };
  m.vertices.push_back(point(0.0, 0.0));     // north pole
  m.vertices.push_back(point(M_PI, 0.0));    // south pole
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) m.vertices.push_back(point(M_PI * i / stacks, 2.0 * M_PI * j / slices));
  auto ring = [&](int i, int j) { return 2 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) {
    m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    m.triangles.push_back({1, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
    for (int i = 1; i + 1 < stacks; ++i) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  return m;
}

ccd::Mesh torus(int major_segments, int minor_segments, double major_radius, double minor_radius) {
  ccd::Mesh m;
  m.name = "torus";
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j) {
      const double u = 2.0 * M_PI * i / major_segments, v = 2.0 * M_PI * j / minor_segments;
      const double r = major_radius + minor_radius * std::cos(v);
      m.vertices.emplace_back(r * std::cos(u), r * std::sin(u), minor_radius * std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % major_segments) * minor_segments + (j % minor_segments); };
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

ccd::Mesh unwelded(const ccd::Mesh& mesh) {
  ccd::Mesh m;
  m.name = mesh.name + "-unwelded";
  for (const auto& t : mesh.triangles) {
    const std::int32_t base = static_cast<std::int32_t>(m.vertices.size());
    for (std::int32_t v : t) m.vertices.push_back(mesh.vertices[v]);
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}

}  // namespace fast_test
