#include "fcl_ca.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include <fcl/narrowphase/continuous_collision.h>
#include <fcl/narrowphase/detail/conservative_advancement_func_matrix.h>
#include <fcl/narrowphase/distance.h>

#include "fcl_model.h"
#include "ccd/method_settings.h"
#include "fcl_motion.h"

namespace baselines {

namespace {

struct FclAnswer {
  bool collide = false;
  double toc = 1.0;
  fcl::Transform3d moving_at_toc, fixed_at_toc;  // FCL's poses at toc
};

}  // namespace

class FclCa::Engine {
 public:
  virtual ~Engine() = default;
  virtual FclAnswer continuous_collide(const fcl::InterpMotion<double>& moving,
                                       const fcl::InterpMotion<double>& fixed) const = 0;
  virtual FclAnswer oriented(const fcl::InterpMotion<double>& moving, const fcl::InterpMotion<double>& fixed) const = 0;
  virtual fcl::DistanceResultd distance(const fcl::Transform3d& moving, const fcl::Transform3d& fixed) const = 0;
  virtual std::size_t moving_bytes() const = 0;
};

namespace {

template <typename BV>
class BvEngine final : public FclCa::Engine {
 public:
  BvEngine(const ccd::Mesh& moving, const ccd::Mesh& fixed)
      : moving_(make_fcl_model<BV>(moving)), fixed_(&fixed == &moving ? moving_ : make_fcl_model<BV>(fixed)) {}

  FclAnswer continuous_collide(const fcl::InterpMotion<double>& moving,
                               const fcl::InterpMotion<double>& fixed) const override {
    // FCL ignores num_max_iterations and toc_err for two meshes; the defaults stand.
    fcl::ContinuousCollisionRequestd request;
    request.ccd_solver_type = fcl::CCDC_CONSERVATIVE_ADVANCEMENT;
    request.ccd_motion_type = fcl::CCDM_LINEAR;
    fcl::ContinuousCollisionResultd result;
    fcl::continuousCollide(moving_.get(), &moving, fixed_.get(), &fixed, request, result);
    FclAnswer a;
    a.collide = result.is_collide;
    a.toc = result.time_of_contact;
    a.moving_at_toc = result.contact_tf1;
    a.fixed_at_toc = result.contact_tf2;
    return a;
  }

  FclAnswer oriented(const fcl::InterpMotion<double>& moving, const fcl::InterpMotion<double>& fixed) const override {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    FclAnswer a;
    // What the 8-argument conservativeAdvancement overloads forward to for two meshes.
    a.collide = fcl::detail::ConservativeAdvancementImpl<double, fcl::BVHModel<BV>, fcl::detail::GJKSolver_libccdd>::run(
        *moving_, &moving, *fixed_, &fixed, nullptr, request, result, a.toc);
    // The routine leaves the motions at its last step; FCL's pose at toc is theirs at toc.
    moving.integrate(a.toc);
    fixed.integrate(a.toc);
    moving.getCurrentTransform(a.moving_at_toc);
    fixed.getCurrentTransform(a.fixed_at_toc);
    return a;
  }

  fcl::DistanceResultd distance(const fcl::Transform3d& moving, const fcl::Transform3d& fixed) const override {
    fcl::DistanceRequestd request(true);  // nearest points
    fcl::DistanceResultd result;
    fcl::distance(moving_.get(), moving, fixed_.get(), fixed, request, result);
    return result;
  }

  std::size_t moving_bytes() const override { return fcl_model_bytes(*moving_); }

 private:
  std::shared_ptr<fcl::BVHModel<BV>> moving_, fixed_;
};

}  // namespace

FclCaOptions fcl_ca_options(FclMode mode, const ccd::MethodSettings& settings) {
  FclCaOptions o;
  o.mode = mode;
  for (const auto& [key, value] : settings) {
    if (key == "bv") {
      if (value == "obbrss") o.bv = FclBv::obbrss;
      else if (value == "rss") o.bv = FclBv::rss;
      else throw std::invalid_argument("setting bv expects obbrss or rss, got '" + value + "'");
    } else if (key == "features") {
      o.features = ccd::setting_switch("fcl", key, value);
    } else {
      throw std::invalid_argument("unknown FCL setting '" + key + "' (known: bv, features)");
    }
  }
  return o;
}

FclCa::FclCa(const ccd::Mesh& moving, const ccd::Mesh& fixed, const FclCaOptions& options) : options_(options) {
  if (options.bv == FclBv::obbrss)
    engine_ = std::make_unique<BvEngine<fcl::OBBRSSd>>(moving, fixed);
  else
    engine_ = std::make_unique<BvEngine<fcl::RSSd>>(moving, fixed);
}

FclCa::~FclCa() = default;

ccd::CcdResult FclCa::query(const ccd::CcdQuery& query) {
  const fcl::InterpMotion<double> moving = to_fcl_motion(query.moving);
  const fcl::InterpMotion<double> fixed = to_fcl_motion(query.fixed);
  const FclAnswer answer = options_.mode == FclMode::continuous_collide ? engine_->continuous_collide(moving, fixed)
                                                                         : engine_->oriented(moving, fixed);
  ccd::CcdResult r;
  r.collide = answer.collide;
  r.toc = answer.collide ? answer.toc : 1.0;
  r.stats.iterations[0] = r.stats.iterations[1] = 0;
  r.stats.iterations[2] = -1;
  r.stats.bv_tests = r.stats.tri_tests = -1;
  if (!answer.collide || !options_.features) return r;

  const auto start = std::chrono::steady_clock::now();
  const fcl::DistanceResultd d = engine_->distance(answer.moving_at_toc, answer.fixed_at_toc);
  r.stats.feature_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.distance = d.min_distance;
  r.tri_moving = static_cast<std::int32_t>(d.b1);
  r.tri_fixed = static_cast<std::int32_t>(d.b2);
  r.point_moving = d.nearest_points[0];  // FCL 0.7 gives them in world coordinates
  r.point_fixed = d.nearest_points[1];
  return r;
}

std::size_t FclCa::memory_bytes() const { return engine_->moving_bytes(); }

}  // namespace baselines
