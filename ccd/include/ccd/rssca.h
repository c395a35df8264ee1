// RSS-CA: three-stage conservative advancement over RSS hierarchies (thesis chapter 3).
#pragma once

#include <memory>

#include "ccd/bvh.h"
#include "ccd/front_list.h"
#include "ccd/method.h"

namespace ccd {

// How stage 3 bounds its step.
enum class ExactStepBound {
  model_radius,      // thesis eq. 3.5 with the moving model's radius
  effective_radius,  // thesis 3.5.2: each front entry's own radius (default)
  directional,       // each front entry's own slab, eq. 3.4 as in stage 2 (not in the thesis)
};

// Every technique can be switched off or tuned, for the ablations.
struct RssCaOptions {
  bool sphere_stage = true;          // stage 1: bounding spheres (thesis 3.3)
  bool upper_stage = true;           // stage 2: CA on the upper levels (thesis 3.4)
  double upper_start = 0.5;          // stage 2 starts at depth upper_start * h ...
  double upper_stop = 0.75;          // ... and ends after an iteration at upper_stop * h
  bool front_tracking = true;        // stage 3 restarts from its own last front (3.5.1)
  double tracking_change = 0.2;      // ... while the front changes by less than this fraction
  // A front pair whose bound from an earlier iteration, lowered by how far the model can
  // have moved since, still exceeds the minimum is kept without a new test (FrontAging).
  bool front_aging = true;
  ExactStepBound exact_bound = ExactStepBound::effective_radius;
  // Stage 3 steps keep a guaranteed clearance of contact_margin * threshold, so the models
  // never touch before the reported time; a motion whose distance dips to at most
  // (1 + contact_margin) / 2 * threshold is never stepped over (ccd/README.md).
  double contact_margin = 0.9;
  int max_iterations = 1000000;      // per query; beyond it the query reports iteration_limit
  // Bytes a triangle the method may hold, hierarchy and kept fronts together: a front that
  // would need more is not kept (the next query starts afresh instead of tracking it).
  double front_budget = 120.0;
  BvhOptions bvh;  // PQP's hierarchy, as the thesis
};

// Reads "key=value" settings (stage1, stage2, upper_start, upper_stop, tracking,
// tracking_change, aging, exact_bound (radius, effective, directional), contact_margin,
// max_iterations, front_budget, leaf_size, hierarchy_split); throws
// std::invalid_argument naming an unknown key or a bad value.
RssCaOptions rssca_options(const MethodSettings& settings);

class RssCa final : public CcdMethod {
 public:
  // The two models may be the same mesh object: then one hierarchy serves both.
  RssCa(const Mesh& moving, const Mesh& fixed, const RssCaOptions& options = {});

  CcdResult query(const CcdQuery& query) override;
  std::size_t memory_bytes() const override;

  const RssBvh& moving_bvh() const { return *moving_; }
  const RssBvh& fixed_bvh() const { return *fixed_; }

 private:
  std::shared_ptr<const RssBvh> moving_;
  std::shared_ptr<const RssBvh> fixed_;
  RssCaOptions options_;
  // Scratch fronts kept between queries so a query allocates nothing once warm.
  FrontList upper_front_, exact_front_, scratch_front_;
  std::size_t max_front_entries_ = 0;  // per front, from options_.front_budget
};

}  // namespace ccd
