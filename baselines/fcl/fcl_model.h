// ccd::Mesh as FCL's BVHModel. Include only from files built with FCL_EIGEN_ABI_DEFINITIONS
// (CMakeLists.txt): FCL's struct layout depends on Eigen's alignment.
#pragma once

#include <cstddef>
#include <memory>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/math/bv/RSS.h>

#include "ccd/mesh.h"

namespace baselines {

// Triangles in the mesh's order, so FCL's triangle ids are the suite's indices. Throws
// std::runtime_error when FCL refuses the mesh.
template <typename BV>
std::shared_ptr<fcl::BVHModel<BV>> make_fcl_model(const ccd::Mesh& mesh);

// Bytes the model's arrays hold (vertices, triangles, BV nodes, primitive indices) plus
// the BVHModel object itself, counted from its fields.
template <typename BV>
std::size_t fcl_model_bytes(const fcl::BVHModel<BV>& model);

}  // namespace baselines
