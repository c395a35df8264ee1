// FAST-like continuous collision detection (Zhang, Lee and Kim 2006): conservative
// advancement over two convex hull trees, GJK between hulls, the directional motion bound
// of each front pair, and front tracking between iterations.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ccd/method.h"
#include "ccd/mesh.h"
#include "ccd/motion_bound.h"
#include "ccd/triangle_distance.h"
#include "ccd/gjk_distance.h"
#include "fast/preprocess.h"

namespace fast {

struct FastCaOptions {
  // Steps keep a clearance of contact_margin * threshold, as RSS-CA's (ccd/README.md).
  double contact_margin = 0.9;
  int max_iterations = 1000000;  // per query; beyond it the query reports iteration_limit
  bool front_tracking = true;    // restart each iteration from the last front, else the roots
  std::string cache_dir = default_cache_dir();  // empty: no cache
  PatchBound decomposition = DecompositionOptions{}.bound;  // what bounds a convex patch
};

// Reads "key=value" settings (contact_margin, max_iterations, tracking, cache,
// decomposition=virtual_faces|depth); throws
// std::invalid_argument naming an unknown key or a bad value.
FastCaOptions fast_options(const ccd::MethodSettings& settings);

class FastCa final : public ccd::CcdMethod {
 public:
  // Throws ccd::NotApplicable unless both models are closed 2-manifolds. The two models
  // may be the same mesh object: then one tree serves both.
  FastCa(const ccd::Mesh& moving, const ccd::Mesh& fixed, const FastCaOptions& options = {});

  ccd::CcdResult query(const ccd::CcdQuery& query) override;
  std::size_t memory_bytes() const override;

  const HullTree& moving_tree() const { return *moving_.tree; }
  const PreprocessStats& moving_stats() const { return moving_.stats; }

 private:
  struct FrontPair {
    std::int32_t a, b;  // nodes of the moving and the fixed tree
    ccd::GjkSimplex simplex;  // GJK's warm start for the next iteration
  };
  struct Evaluated {
    FrontPair pair;
    double lower_bound;
    ccd::Vec3 normal;  // from a to b, fixed model frame
    double step;       // how long the pair surely keeps the clearance
  };
  struct Contact {
    double distance = std::numeric_limits<double>::infinity();
    std::int32_t slot_a = -1, slot_b = -1;
    ccd::Vec3 point_a = ccd::Vec3::Zero(), point_b = ccd::Vec3::Zero();  // fixed model frame
  };

  // One CA iteration at pose `a_to_b` of the moving model: returns the safe step, at most
  // `remaining`, or fills `contact` (distance at most the threshold).
  double advance(const ccd::Pose& a_to_b, double remaining, Contact& contact, ccd::QueryStats& stats);
  Evaluated evaluate(const FrontPair& pair, const ccd::Pose& a_to_b, const ccd::Vec3& guess, ccd::QueryStats& stats) const;
  // Exact distance of the two leaves' patches, triangle by triangle; pairs that cannot be
  // closer than the best distance so far, by their projections on `normal` (the hulls'
  // direction from a to b, fixed model frame) or by their bounding spheres, are skipped.
  Contact patch_distance(const HullNode& a, const HullNode& b, const ccd::Pose& a_to_b, const ccd::Vec3& normal,
                         ccd::QueryStats& stats);

  Preprocessed moving_, fixed_;
  FastCaOptions options_;
  // Per-query state, kept so a warm query allocates nothing.
  ccd::RelativeVelocity velocity_{};
  double threshold_ = 0.0, clearance_ = 0.0;
  std::vector<FrontPair> front_, next_front_;
  std::vector<Evaluated> stack_;
  struct PlacedTriangle {
    ccd::Triangle triangle;  // fixed model frame
    ccd::Vec3 centre;
    double radius;  // of a sphere about centre holding the triangle
    double extent;  // along patch_distance's normal: the moving one's largest, the fixed one's smallest
    std::int32_t slot;
  };
  std::vector<PlacedTriangle> patch_a_, patch_b_;  // patch_distance's leaves
  std::size_t critical_ = 0;  // front index of the pair that set the last step: tried first
};

}  // namespace fast
