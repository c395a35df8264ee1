// RSS-CA-ToC: options and the method object; the search itself is in toc_search.cpp.
#include "ccd/rssca_toc.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "ccd/method_settings.h"
#include "ccd/node_hulls.h"
#include "node_pair_bound.h"
#include "origin_support.h"

namespace ccd {

RssCaTocOptions rssca_toc_options(const MethodSettings& settings) {
  const char* m = "rssca-toc";
  RssCaTocOptions o;
  for (const auto& [key, value] : settings) {
    if (key == "stage1") o.sphere_stage = setting_switch(m, key, value);
    else if (key == "directional") o.directional = setting_switch(m, key, value);
    else if (key == "center_bound") o.center_bound = setting_switch(m, key, value);
    else if (key == "long_axes") o.long_axes = setting_switch(m, key, value);
    else if (key == "origin_line") o.origin_line = setting_switch(m, key, value);
    else if (key == "origin_support") o.origin_support = setting_switch(m, key, value);
    else if (key == "exact_rss") o.exact_rss = setting_switch(m, key, value);
    else if (key == "plane_bound") o.plane_bound = setting_switch(m, key, value);
    else if (key == "leaf_vertices") o.leaf_vertices = setting_switch(m, key, value);
    else if (key == "hull_bound") o.hull_bound = setting_switch(m, key, value);
    else if (key == "hull_descent") o.hull_descent = setting_switch(m, key, value);
    else if (key == "hull_corners") o.hull_corners = setting_switch(m, key, value);
    else if (key == "hull_vertices") o.hull_vertices = static_cast<int>(setting_number(m, key, value, 4.0, 1e6));
    else if (key == "split_by_reach") o.split_by_reach = setting_switch(m, key, value);
    else if (key == "breadth_ratio") o.breadth_ratio = setting_number(m, key, value, 0.0, 1e9);
    else if (key == "step_aging") o.step_aging = setting_switch(m, key, value);
    else if (key == "split_ratio") o.split_ratio = setting_number(m, key, value, 0.0, 1e3);
    else if (key == "split_by_breadth") o.split_by_breadth = setting_switch(m, key, value);
    else if (key == "contact_margin") o.contact_margin = setting_number(m, key, value, 0.0, 0.999);
    else if (key == "memory_budget") o.memory_budget = setting_number(m, key, value, 0.0, 1e9);
    else if (key == "memory_floor") o.memory_floor = setting_number(m, key, value, 0.0, 1e12);
    else if (key == "max_evaluations") o.max_evaluations = static_cast<std::int64_t>(setting_number(m, key, value, 1.0, 1e12));
    else if (key == "leaf_size") o.bvh.max_leaf_triangles = static_cast<int>(setting_number(m, key, value, 1.0, RssNode::kMaxCount));
    else if (key == "hierarchy_split") o.bvh.split = setting_bvh_split(m, key, value);
    else throw std::invalid_argument("unknown rssca-toc setting '" + key + "'");
  }
  return o;
}

RssCaToc::RssCaToc(const Mesh& moving, const Mesh& fixed, const RssCaTocOptions& options)
    : moving_(std::make_shared<RssBvh>(moving, options.bvh)),
      fixed_(&moving == &fixed ? moving_ : std::make_shared<RssBvh>(fixed, options.bvh)),
      moving_hulls_(options.hull_bound ? std::make_shared<NodeHulls>(*moving_, options.hull_vertices) : nullptr),
      fixed_hulls_(!options.hull_bound ? nullptr
                   : fixed_ == moving_ ? moving_hulls_
                                       : std::make_shared<NodeHulls>(*fixed_, options.hull_vertices)),
      options_(options),
      supports_(2) {
  // Each waiting pair costs its heap entry and, at most, a quarter of a front entry of the
  // features query (which starts from the root when more would be needed); never less
  // than the floor.
  const double left = std::max(options.memory_floor, options.memory_budget * static_cast<double>(moving.triangle_count()) -
                                                         static_cast<double>(moving_->memory_bytes()));
  max_waiting_ = options.memory_budget > 0.0
                     ? static_cast<std::size_t>(std::max(16.0, left / (sizeof(TimedPair) + sizeof(FrontNode) / 4.0)))
                     : std::numeric_limits<std::size_t>::max();
  // The root pair's two nodes and two more for each split on the depth-first path below
  // it, one level of one tree each: reserved once, as it never holds more.
  placed_.reserve(2 + 2 * static_cast<std::size_t>(moving_->depth() + fixed_->depth()));
  if (options.hull_bound && options.hull_corners) corners_.reserve(static_cast<std::size_t>(options.hull_vertices / 2));
}

RssCaToc::~RssCaToc() = default;

std::size_t RssCaToc::memory_bytes() const {
  return moving_->memory_bytes() + (moving_hulls_ ? moving_hulls_->memory_bytes() : 0) +
         queue_.capacity() * sizeof(TimedPair) + stack_.capacity() * sizeof(EvaluatedPair) +
         placed_.capacity() * sizeof(PlacedNode) + corners_.capacity() * sizeof(std::int32_t) +
         supports_[0].memory_bytes() + supports_[1].memory_bytes() +
         (start_front_.capacity() + unused_front_.capacity()) * sizeof(FrontNode);
}

}  // namespace ccd
