#include "fcl_model.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace baselines {

template <typename BV>
std::shared_ptr<fcl::BVHModel<BV>> make_fcl_model(const ccd::Mesh& mesh) {
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);

  auto model = std::make_shared<fcl::BVHModel<BV>>();
  if (model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size())) != fcl::BVH_OK ||
      model->addSubModel(vertices, triangles) != fcl::BVH_OK || model->endModel() != fcl::BVH_OK)
    throw std::runtime_error("FCL could not build a BVHModel of " + mesh.name);
  return model;
}

template <typename BV>
std::size_t fcl_model_bytes(const fcl::BVHModel<BV>& model) {
  const auto count = [](int n) { return static_cast<std::size_t>(n); };
  // endModel() shrinks the vertex and triangle arrays to size and allocates 2 n - 1 BV
  // nodes and as many primitive indices (the allocated counts themselves are private).
  const std::size_t vertex_arrays = model.prev_vertices ? 2 : 1;
  const std::size_t index_slots = model.num_tris > 0 ? 2 * count(model.num_tris) - 1 : 0;
  return sizeof(model) + vertex_arrays * count(model.num_vertices) * sizeof(fcl::Vector3d) +
         count(model.num_tris) * sizeof(fcl::Triangle) + count(model.getNumBVs()) * sizeof(fcl::BVNode<BV>) +
         index_slots * sizeof(unsigned int);
}

template std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> make_fcl_model(const ccd::Mesh&);
template std::shared_ptr<fcl::BVHModel<fcl::RSSd>> make_fcl_model(const ccd::Mesh&);
template std::size_t fcl_model_bytes(const fcl::BVHModel<fcl::OBBRSSd>&);
template std::size_t fcl_model_bytes(const fcl::BVHModel<fcl::RSSd>&);

}  // namespace baselines
