// RSS-CA: the pipeline of the three stages behind the CcdMethod interface.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ccd/method_settings.h"
#include "stages.h"

namespace ccd {
namespace {

ExactStepBound parse_exact_bound(const std::string& value) {
  if (value == "radius") return ExactStepBound::model_radius;
  if (value == "effective") return ExactStepBound::effective_radius;
  if (value == "directional") return ExactStepBound::directional;
  throw std::invalid_argument("rssca setting exact_bound=" + value + ": expected radius, effective or directional");
}

}  // namespace

RssCaOptions rssca_options(const MethodSettings& settings) {
  RssCaOptions o;
  for (const auto& [key, value] : settings) {
    if (key == "stage1") o.sphere_stage = setting_switch("rssca", key, value);
    else if (key == "stage2") o.upper_stage = setting_switch("rssca", key, value);
    else if (key == "upper_start") o.upper_start = setting_number("rssca", key, value, 0.0, 1.0);
    else if (key == "upper_stop") o.upper_stop = setting_number("rssca", key, value, 0.0, 1.0);
    else if (key == "tracking") o.front_tracking = setting_switch("rssca", key, value);
    else if (key == "tracking_change") o.tracking_change = setting_number("rssca", key, value, 0.0, 1.0);
    else if (key == "aging") o.front_aging = setting_switch("rssca", key, value);
    else if (key == "exact_bound") o.exact_bound = parse_exact_bound(value);
    else if (key == "contact_margin") o.contact_margin = setting_number("rssca", key, value, 0.0, 0.999);
    else if (key == "max_iterations") o.max_iterations = static_cast<int>(setting_number("rssca", key, value, 1.0, 1e9));
    else if (key == "front_budget") o.front_budget = setting_number("rssca", key, value, 0.0, 1e9);
    else if (key == "leaf_size") o.bvh.max_leaf_triangles = static_cast<int>(setting_number("rssca", key, value, 1.0, RssNode::kMaxCount));
    else if (key == "hierarchy_split") o.bvh.split = setting_bvh_split("rssca", key, value);
    else throw std::invalid_argument("unknown rssca setting '" + key + "'");
  }
  return o;
}

RssCa::RssCa(const Mesh& moving, const Mesh& fixed, const RssCaOptions& options)
    : moving_(std::make_shared<RssBvh>(moving, options.bvh)),
      fixed_(&moving == &fixed ? moving_ : std::make_shared<RssBvh>(fixed, options.bvh)),
      options_(options) {
  // The three fronts share what the budget leaves beside the hierarchy.
  const double budget = options.front_budget * static_cast<double>(moving.triangle_count()) -
                        static_cast<double>(moving_->memory_bytes());
  max_front_entries_ = static_cast<std::size_t>(std::max(16.0, budget / (3.0 * sizeof(FrontNode))));
}

CcdResult RssCa::query(const CcdQuery& query) {
  if (!(query.threshold > 0.0) || !std::isfinite(query.threshold))
    throw std::invalid_argument("rssca: the distance threshold must be positive and finite");
  CcdResult result;
  QueryState state{*moving_,        *fixed_, options_, query.moving.relative_to(query.fixed), {}, query.threshold,
                   max_front_entries_, 0.0,     result};
  state.velocity = {state.motion.linear_velocity(), state.motion.angular_velocity()};

  if (options_.sphere_stage && !stage_sphere(state)) return result;
  const FrontList* start = &upper_front_;
  if (options_.upper_stage) {
    if (!stage_upper(state, upper_front_, scratch_front_)) return result;
  } else {
    upper_front_ = root_front(*moving_);
  }
  stage_exact(state, *start, exact_front_, scratch_front_);
  if (result.collide) {
    result.point_moving = query.fixed.apply(result.point_moving);
    result.point_fixed = query.fixed.apply(result.point_fixed);
  }
  return result;
}

std::size_t RssCa::memory_bytes() const {
  const std::size_t fronts = (upper_front_.capacity() + exact_front_.capacity() + scratch_front_.capacity()) * sizeof(FrontNode);
  return moving_->memory_bytes() + fronts;
}

}  // namespace ccd
