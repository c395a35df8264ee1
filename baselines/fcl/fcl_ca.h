// FCL 0.7's conservative advancement as a suite method (README.md): `fcl` runs the public
// fcl::continuousCollide, `fcl-oriented` FCL's oriented mesh routine. Both report FCL's
// answer as it is. This header includes no FCL header, so users need no FCL build flags.
#pragma once

#include <memory>

#include "ccd/mesh.h"
#include "ccd/method.h"

namespace baselines {

enum class FclMode {
  continuous_collide,  // fcl::continuousCollide with CCDC_CONSERVATIVE_ADVANCEMENT
  oriented,            // fcl::detail::conservativeAdvancementMeshOriented
};

enum class FclBv { obbrss, rss };

struct FclCaOptions {
  FclMode mode = FclMode::oriented;
  FclBv bv = FclBv::obbrss;
  // One fcl::distance call at FCL's contact pose fills the triangle pair, points and
  // distance; off: only collide and toc (to time FCL's query alone with ccd-query).
  bool features = true;
};

// Reads the settings "bv" (obbrss, rss) and "features" (on, off); throws
// std::invalid_argument naming an unknown key or a bad value.
FclCaOptions fcl_ca_options(FclMode mode, const ccd::MethodSettings& settings);

class FclCa final : public ccd::CcdMethod {
 public:
  // The two models may be the same mesh object: then one BVHModel serves both.
  FclCa(const ccd::Mesh& moving, const ccd::Mesh& fixed, const FclCaOptions& options);
  ~FclCa() override;

  // FCL does not count its iterations, BV tests or triangle tests: the stats are -1.
  // The time of query() includes the contact-feature distance call (when features are on);
  // stats.feature_seconds is that call's share, so drivers can time FCL's CCD alone.
  ccd::CcdResult query(const ccd::CcdQuery& query) override;
  // FCL's BVHModel of the moving model (fcl_model_bytes); FCL keeps no state between queries.
  std::size_t memory_bytes() const override;

  class Engine;  // one per BV type, in fcl_ca.cpp

 private:
  std::unique_ptr<Engine> engine_;
  FclCaOptions options_;
};

}  // namespace baselines
