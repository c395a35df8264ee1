// Loading a mesh file with assimp, keeping every triangle as given.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "ccd/mesh.h"
#include "mesh_read_text.h"

namespace ccd {
namespace {

std::string file_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Appends the triangles of every mesh below `node`, with the node transforms applied.
void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Mesh& mesh) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& part = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<std::int32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D x = transform * part.mVertices[v];
      mesh.vertices.emplace_back(x.x, x.y, x.z);
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not surface
      mesh.triangles.push_back({base + static_cast<std::int32_t>(face.mIndices[0]),
                                base + static_cast<std::int32_t>(face.mIndices[1]),
                                base + static_cast<std::int32_t>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) append_node(scene, *node.mChildren[c], transform, mesh);
}

}  // namespace

Mesh load_mesh(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path + ": cannot open mesh file (" + std::strerror(errno) + ")");
  }
  Mesh mesh;
  mesh.name = file_name(path);
  try {
    if (read_text_mesh(path, mesh)) {
      validate_mesh(mesh);
      return mesh;
    }
  } catch (const InputError& e) {
    const std::string what = e.what();
    throw InputError(what.rfind(path, 0) == 0 ? what : path + ": " + what);
  }
  Assimp::Importer importer;
  // Only positions matter: dropping normals and texture coordinates lets assimp share
  // vertices that the file shares (or that are bit-identical) without moving any of them.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS);
  // Single precision is what assimp stores: exact for binary formats of floats.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(path + ": cannot read mesh (" + importer.GetErrorString() + ")");

  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  try {
    validate_mesh(mesh);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  return mesh;
}

void validate_mesh(const Mesh& mesh) {
  if (mesh.triangles.empty()) throw InputError("mesh has no triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      throw InputError("vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
  const auto n = static_cast<std::int64_t>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::int32_t v : mesh.triangles[t])
      if (v < 0 || v >= n) throw InputError("triangle " + std::to_string(t) + " has a vertex index out of range");
}

std::size_t Mesh::degenerate_triangle_count() const {
  std::size_t count = 0;
  for (const auto& t : triangles) {
    const Vec3 e1 = vertices[t[1]] - vertices[t[0]];
    const Vec3 e2 = vertices[t[2]] - vertices[t[0]];
    if (e1.cross(e2).squaredNorm() == 0.0) ++count;
  }
  return count;
}

std::size_t Mesh::memory_bytes() const {
  return vertices.size() * sizeof(Vec3) + triangles.size() * sizeof(triangles[0]);
}

}  // namespace ccd
