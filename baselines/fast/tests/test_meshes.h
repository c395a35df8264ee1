// Small closed meshes made in code for the FAST-like baseline's tests.
#pragma once

#include "ccd/mesh.h"

namespace fast_test {

// A UV sphere, outward winding; `bumps` > 0 modulates the radius so the surface is no
// longer convex.
ccd::Mesh sphere(int slices, int stacks, double radius, double bumps = 0.0);
ccd::Mesh torus(int major_segments, int minor_segments, double major_radius, double minor_radius);
// Every triangle with its own three vertices, as STL files store them.
ccd::Mesh unwelded(const ccd::Mesh& mesh);

}  // namespace fast_test
