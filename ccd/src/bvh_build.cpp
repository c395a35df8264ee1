// Top-down construction of the RSS hierarchy: each node is split along its widest
// axis at the mean of its triangles' centroids (as PQP), or by the area heuristic
// (BvhOptions), children stored side by side.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "ccd/bvh.h"
#include "round_up.h"

namespace ccd {
namespace {

// Ritter's bounding sphere: not minimal, within a few percent of it.
void bounding_sphere(const std::vector<Vec3>& points, Vec3* center, double* radius) {
  auto farthest = [&](const Vec3& from) {
    return *std::max_element(points.begin(), points.end(), [&](const Vec3& p, const Vec3& q) {
      return (p - from).squaredNorm() < (q - from).squaredNorm();
    });
  };
  const Vec3 x = farthest(points.front());
  const Vec3 y = farthest(x);
  Vec3 c = 0.5 * (x + y);
  double r = 0.5 * (x - y).norm();
  for (const Vec3& p : points) {
    const double d = (p - c).norm();
    if (d > r) {
      const double grown = 0.5 * (r + d);
      c += (d - grown) / d * (p - c);
      r = grown;
    }
  }
  for (const Vec3& p : points) r = std::max(r, (p - c).norm());  // exact containment
  *center = c;
  *radius = r;
}

class Builder {
 public:
  Builder(const Mesh& mesh, const BvhOptions& options, std::vector<RssNode>& nodes,
          std::vector<std::int32_t>& order)
      : mesh_(mesh), options_(options), nodes_(nodes), order_(order) {
    centroids_.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
      centroids_.push_back((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0);
  }

  // Fills node `index` for order_[begin, end) and its subtree; returns the subtree depth.
  // `fitted_already`: the range's fit when the split that made it has one (the same
  // points in the same order, so the same fit).
  int build(std::int32_t index, std::int32_t begin, std::int32_t end, const Rss* fitted_already = nullptr) {
    const Rss fitted = fit(begin, end, fitted_already);
    store(nodes_[index], fitted, points_);

    const std::int32_t count = end - begin;
    if (count <= options_.max_leaf_triangles) {
      nodes_[index].set_children(begin, count);
      return 0;
    }
    Rss children[2];
    const bool by_area = options_.split == BvhOptions::Split::area_heuristic;
    const std::int32_t middle =
        by_area ? cheapest_split(fitted.axes, begin, end, children) : split_at_mean(fitted.axes.col(0), begin, end);
    const auto first = static_cast<std::int32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);  // invalidates references into nodes_
    nodes_[index].set_children(first, 0);
    const int left = build(first, begin, middle, by_area ? &children[0] : nullptr);
    const int right = build(first + 1, middle, end, by_area ? &children[1] : nullptr);
    return 1 + std::max(left, right);
  }

 private:
  // Partitions order_[begin, end) at the mean centroid along `axis`, at the median if
  // that leaves a side empty; returns where the second child's triangles start.
  std::int32_t split_at_mean(const Vec3& axis, std::int32_t begin, std::int32_t end) {
    double mean = 0.0;
    for (std::int32_t s = begin; s < end; ++s) mean += axis.dot(centroids_[order_[s]]);
    mean /= (end - begin);
    auto* first = order_.data() + begin;
    auto* last = order_.data() + end;
    auto* middle = std::partition(first, last, [&](std::int32_t t) { return axis.dot(centroids_[t]) < mean; });
    if (middle == first || middle == last) return split_at_median(axis, begin, end);
    return static_cast<std::int32_t>(middle - order_.data());
  }

  std::int32_t split_at_median(const Vec3& axis, std::int32_t begin, std::int32_t end) {
    const std::int32_t middle = begin + (end - begin) / 2;
    std::nth_element(order_.data() + begin, order_.data() + middle, order_.data() + end,
                     [&](std::int32_t p, std::int32_t q) { return axis.dot(centroids_[p]) < axis.dot(centroids_[q]); });
    return middle;
  }

  // The surface area heuristic of ray-tracing hierarchies, with an RSS's swept rectangle
  // for its surface: of the splits at the mean and at the median along each of the node's
  // three axes, the one whose children, fitted, have the least sum of area times
  // triangles. A pair of nodes is split about as often as the two come close, which
  // grows with their areas, and costs what lies below them. Leaves order_ so split, and
  // the two children's fits in `children`.
  std::int32_t cheapest_split(const Mat3& axes, std::int32_t begin, std::int32_t end, Rss children[2]) {
    double least = INFINITY;
    std::int32_t best = begin;
    for (const bool at_median : {false, true}) {
      for (int k = 0; k < 3; ++k) {
        const std::int32_t middle =
            at_median ? split_at_median(axes.col(k), begin, end) : split_at_mean(axes.col(k), begin, end);
        const Rss first = fit(begin, middle), second = fit(middle, end);
        const double cost = area_cost(first, middle - begin) + area_cost(second, end - middle);
        if (cost < least) {
          least = cost;
          best = middle;
          children[0] = first;
          children[1] = second;
          best_order_.assign(order_.begin() + begin, order_.begin() + end);
        }
      }
    }
    std::copy(best_order_.begin(), best_order_.end(), order_.begin() + begin);
    return best;
  }

  // The area of a fitted RSS seen along its normal, times its triangles.
  static double area_cost(const Rss& r, std::int32_t triangles) {
    return (r.length[0] + 2.0 * r.radius) * (r.length[1] + 2.0 * r.radius) * triangles;
  }

  // Puts the vertices of order_[begin, end)'s triangles in points_.
  void gather(std::int32_t begin, std::int32_t end) {
    points_.clear();
    for (std::int32_t s = begin; s < end; ++s)
      for (std::int32_t v : mesh_.triangles[order_[s]]) points_.push_back(mesh_.vertices[v]);
  }

  // The RSS fit of order_[begin, end)'s triangles, whose vertices it leaves in points_;
  // `known`, when given, is that fit already made.
  Rss fit(std::int32_t begin, std::int32_t end, const Rss* known = nullptr) {
    gather(begin, end);
    return known != nullptr ? *known : rss_fit(points_, fit_scratch_);
  }

  // Rounds the fit to single precision, then measures the radius against the volume that
  // RssNode::rss() rebuilds from the rounded values, so that volume holds every point.
  static void store(RssNode& node, const Rss& fitted, const std::vector<Vec3>& points) {
    Quat q(fitted.axes);
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the same rotation, with w >= 0 as axes() recovers it
    node.orientation[0] = static_cast<float>(q.x());
    node.orientation[1] = static_cast<float>(q.y());
    node.orientation[2] = static_cast<float>(q.z());
    const Vec3 center = fitted.center();
    for (int k = 0; k < 3; ++k) node.center[k] = static_cast<float>(center[k]);
    // Lengths rounded up, so rounding only grows the rectangle.
    node.length[0] = round_up(fitted.length[0]);
    node.length[1] = round_up(fitted.length[1]);
    node.radius = 0.0f;
    const Rss stored = node.rss();
    double radius = 0.0, radius_bound = 0.0, nearest = INFINITY;
    for (const Vec3& p : points) {
      radius = std::max(radius, rectangle_point_distance(stored, p));
      const double from_origin = p.norm();
      radius_bound = std::max(radius_bound, from_origin);
      nearest = std::min(nearest, from_origin);
    }
    node.radius = round_up(radius);
    node.radius_bound = round_up(radius_bound);
    node.set_hugs_origin_ball(radius_bound - nearest <= RssNode::kThinShell * node.sphere_radius());
  }

  const Mesh& mesh_;
  const BvhOptions& options_;
  std::vector<RssNode>& nodes_;
  std::vector<std::int32_t>& order_;
  std::vector<Vec3> centroids_;
  std::vector<Vec3> points_;
  std::vector<std::int32_t> best_order_;  // cheapest_split's best candidate so far
  std::vector<Vec3> fit_scratch_;  // rss_fit's
};

// The vertices the triangles use, each distinct position once, in the mesh's order, into
// `distinct`; returns each mesh vertex's index among them (-1: unused). Positions are compared
// bit for bit, so the geometry is the mesh's exactly. A soup written with every triangle's
// own three corners (as STL and some OBJ and PLY exporters write it) would otherwise hold
// three vertices a triangle, 72 bytes in double precision, where a shared mesh holds one
// vertex for about two triangles.
std::vector<std::int32_t> distinct_used_vertices(const Mesh& mesh, std::vector<Vec3>* distinct) {
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles)
    for (std::int32_t v : t) used[static_cast<std::size_t>(v)] = true;
  using Bits = std::array<std::uint64_t, 3>;
  struct Hash {
    std::size_t operator()(const Bits& b) const {
      return static_cast<std::size_t>((b[0] * 0x9E3779B97F4A7C15u) ^ (b[1] * 0xC2B2AE3D27D4EB4Fu) ^ (b[2] * 0x165667B19E3779F9u));
    }
  };
  std::unordered_map<Bits, std::int32_t, Hash> first;
  first.reserve(mesh.vertices.size());
  std::vector<std::int32_t> index(mesh.vertices.size(), -1);
  distinct->clear();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!used[i]) continue;
    Bits bits;
    std::memcpy(bits.data(), mesh.vertices[i].data(), sizeof bits);
    const auto [it, added] = first.try_emplace(bits, static_cast<std::int32_t>(distinct->size()));
    if (added) distinct->push_back(mesh.vertices[i]);
    index[i] = it->second;
  }
  distinct->shrink_to_fit();
  return index;
}

}  // namespace

void RssNode::set_children(std::int32_t first, std::int32_t count) {
  if (first < 0 || first > kMaxFirst || count < 0 || count > kMaxCount)
    throw std::length_error("RssNode: child or slot index beyond the node format");
  packed_ = (packed_ & kHugsBit) | static_cast<std::uint32_t>(first) | (static_cast<std::uint32_t>(count) << kFirstBits);
}

Rss RssNode::rss() const {
  Rss r;
  r.axes = axes();
  r.length[0] = length[0];
  r.length[1] = length[1];
  r.corner = center_point() - 0.5 * (r.length[0] * r.axes.col(0) + r.length[1] * r.axes.col(1));
  r.radius = radius;
  return r;
}

RssBvh::RssBvh(const Mesh& mesh, const BvhOptions& options) {
  validate_mesh(mesh);
  if (options.max_leaf_triangles < 1 || options.max_leaf_triangles > RssNode::kMaxCount)
    throw std::invalid_argument("BvhOptions: max_leaf_triangles must be 1 to " + std::to_string(RssNode::kMaxCount));
  if (mesh.triangles.size() > static_cast<std::size_t>(RssNode::kMaxFirst / 2))
    throw std::length_error("RssBvh: " + std::to_string(mesh.triangles.size()) + " triangles, more than the " +
                            std::to_string(RssNode::kMaxFirst / 2) + " the node format holds");
  std::vector<std::int32_t> order(mesh.triangles.size());
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * mesh.triangles.size() / options.max_leaf_triangles + 1);
  nodes_.resize(1);
  Builder builder(mesh, options, nodes_, order);
  depth_ = builder.build(0, 0, static_cast<std::int32_t>(order.size()));
  nodes_.shrink_to_fit();

  const std::vector<std::int32_t> distinct_index = distinct_used_vertices(mesh, &vertices_);
  slot_ids_ = order;
  narrow_ = vertices_.size() <= kNarrowVertices;
  if (narrow_) narrow_slots_.reserve(3 * order.size());
  else wide_slots_.reserve(3 * order.size());
  for (std::int32_t id : order)
    for (std::int32_t v : mesh.triangles[static_cast<std::size_t>(id)]) {
      const std::int32_t k = distinct_index[static_cast<std::size_t>(v)];
      if (narrow_) narrow_slots_.push_back(static_cast<std::uint16_t>(k));
      else wide_slots_.push_back(k);
    }

  std::vector<Vec3> used;
  used.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (std::int32_t v : t) used.push_back(mesh.vertices[v]);
  bounding_sphere(used, &sphere_center_, &sphere_radius_);
}

std::size_t RssBvh::memory_bytes() const {
  return nodes_.size() * sizeof(RssNode) + vertices_.size() * sizeof(Vec3) +
         narrow_slots_.size() * sizeof(std::uint16_t) + wide_slots_.size() * sizeof(std::int32_t) +
         slot_ids_.size() * sizeof(std::int32_t);
}

}  // namespace ccd
