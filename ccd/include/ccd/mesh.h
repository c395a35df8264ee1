// A triangle model as given: a polygon soup, no manifold assumption.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccd/types.h"

namespace ccd {

// Thrown for any input the suite cannot use; the message names the input.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Mesh {
  std::string name;                                // file name, for messages and CSV rows
  std::vector<Vec3> vertices;                      // model coordinates
  std::vector<std::array<std::int32_t, 3>> triangles;  // every triangle as given, degenerate ones too

  std::size_t triangle_count() const { return triangles.size(); }
  // Zero-area triangles (kept, only counted).
  std::size_t degenerate_triangle_count() const;
  // Bytes of vertex and triangle storage.
  std::size_t memory_bytes() const;
};

// Reads any format assimp reads (OBJ, PLY, STL, OFF, ...). Polygons are triangulated,
// nothing is welded or removed. Throws InputError for a missing or unreadable file, an
// empty mesh, or a non-finite coordinate.
Mesh load_mesh(const std::string& path);

// Throws InputError when the mesh has no triangles, an index out of range or a NaN or
// infinite coordinate.
void validate_mesh(const Mesh& mesh);

// scenario.md: move the centre of the axis-aligned bounding box to the origin and scale
// uniformly so that the bounding-box diagonal is `diagonal`.
void normalize_mesh(Mesh& mesh, double diagonal = 100.0);

}  // namespace ccd
