// Double-precision readers for the text formats the suite's meshes come in. Internal.
#pragma once

#include <string>

#include "ccd/mesh.h"

namespace ccd {

// Reads an OBJ or ASCII PLY file into `mesh` (vertices and triangles in file order,
// polygons as fans) and returns true; returns false, reading nothing, for any other file
// (a binary PLY, other formats), which assimp reads. Throws InputError naming the file and
// line of anything malformed.
bool read_text_mesh(const std::string& path, Mesh& mesh);

}  // namespace ccd
