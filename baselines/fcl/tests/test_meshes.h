// Small closed meshes made in code, for the brute-force comparisons.
#pragma once

#include "ccd/mesh.h"

namespace baselines::test {

// Subdivided icosahedron with its vertices on the sphere (80 triangles at level 1).
ccd::Mesh icosphere(double radius, int subdivisions);

// Torus about the z axis: `around` segments along the ring, `across` round the tube.
ccd::Mesh torus(double ring_radius, double tube_radius, int around, int across);

}  // namespace baselines::test
