// Fitting an RSS to a point set, after PQP's RSS fit.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "ccd/rss.h"

namespace ccd {

double Rss::bounding_radius() const {
  return 0.5 * std::hypot(length[0], length[1]) + radius;
}

Rss Rss::transformed(const Mat3& rotation, const Vec3& translation) const {
  Rss r = *this;
  r.corner = rotation * corner + translation;
  r.axes = rotation * axes;
  return r;
}

namespace {

double rectangle_point_squared_distance(const Rss& rss, const Vec3& x) {
  const Vec3 local = rss.axes.transpose() * (x - rss.corner);
  const double dx = std::max({0.0, -local.x(), local.x() - rss.length[0]});
  const double dy = std::max({0.0, -local.y(), local.y() - rss.length[1]});
  return dx * dx + dy * dy + local.z() * local.z();
}

}  // namespace

double rectangle_point_distance(const Rss& rss, const Vec3& x) {
  return std::sqrt(rectangle_point_squared_distance(rss, x));
}

Rss rss_fit(const std::vector<Vec3>& points) {
  std::vector<Vec3> scratch;
  return rss_fit(points, scratch);
}

Rss rss_fit(const std::vector<Vec3>& points, std::vector<Vec3>& local) {
  Rss rss;
  if (points.empty()) return rss;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  // The six sums of the symmetric covariance in registers (adding an outer-product
  // matrix a point went through memory, the fit's dearest loop).
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
  for (const Vec3& p : points) {
    const Vec3 d = p - mean;
    xx += d.x() * d.x(), xy += d.x() * d.y(), xz += d.x() * d.z();
    yy += d.y() * d.y(), yz += d.y() * d.z(), zz += d.z() * d.z();
  }
  Mat3 covariance;
  covariance << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  // Eigenvalues ascend: the widest spread is e0, the least the normal.
  Mat3 axes;
  axes.col(0) = eigen.eigenvectors().col(2).normalized();
  axes.col(1) = eigen.eigenvectors().col(1).normalized();
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  axes.col(1) = axes.col(2).cross(axes.col(0));

  local.resize(points.size());  // the points in the fit's frame
  double z_lo = INFINITY, z_hi = -INFINITY;
  for (std::size_t i = 0; i < points.size(); ++i) {
    local[i] = axes.transpose() * (points[i] - mean);
    z_lo = std::min(z_lo, local[i].z());
    z_hi = std::max(z_hi, local[i].z());
  }
  const double radius = 0.5 * (z_hi - z_lo);
  const double z_mid = 0.5 * (z_hi + z_lo);

  // A point at height dz off the rectangle's plane may lie up to sqrt(r^2 - dz^2) beyond
  // an edge: shrink each side as far as every point allows.
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double dz = local[i].z() - z_mid;
    const double slack = std::sqrt(std::max(0.0, radius * radius - dz * dz));
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], local[i][k] + slack);
      hi[k] = std::max(hi[k], local[i][k] - slack);
    }
  }
  for (int k = 0; k < 2; ++k)
    if (lo[k] > hi[k]) lo[k] = hi[k] = 0.5 * (lo[k] + hi[k]);
  // A point beyond a corner can still be too far: take it in along the axis that costs
  // the rectangle less (then the other axis alone is within its slack).
  for (std::size_t i = 0; i < points.size(); ++i) {
    double out[2];
    for (int k = 0; k < 2; ++k) out[k] = std::max({0.0, lo[k] - local[i][k], local[i][k] - hi[k]});
    const double dz = local[i].z() - z_mid;
    if (out[0] * out[0] + out[1] * out[1] + dz * dz <= radius * radius) continue;
    const int k = out[0] <= out[1] ? 0 : 1;
    lo[k] = std::min(lo[k], local[i][k]);
    hi[k] = std::max(hi[k], local[i][k]);
  }

  rss.axes = axes;
  rss.corner = mean + axes * Vec3(lo[0], lo[1], z_mid);
  rss.length[0] = hi[0] - lo[0];
  rss.length[1] = hi[1] - lo[1];
  // The construction above bounds every point by `radius` up to rounding; measuring it
  // makes containment exact for the returned volume.
  // (The root of the largest square: sqrt is correctly rounded and monotone, so that is the
  // largest of the distances exactly.)
  double measured = 0.0;
  for (const Vec3& p : points) measured = std::max(measured, rectangle_point_squared_distance(rss, p));
  rss.radius = std::sqrt(measured);
  return rss;
}

}  // namespace ccd
