#include "ccd/convex_hull.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace ccd {
namespace {

// qhull reports flat input as an error; the fallback handles it, so its text is dropped.
FILE* quiet_stream() {
  static FILE* null_stream = std::fopen("/dev/null", "w");
  return null_stream;
}

ConvexHull distinct_points(const std::vector<Vec3>& points) {
  std::vector<std::int32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](std::int32_t a, std::int32_t b) {
    const Vec3 &p = points[a], &q = points[b];
    return p.x() != q.x() ? p.x() < q.x() : p.y() != q.y() ? p.y() < q.y() : p.z() < q.z();
  };
  std::sort(order.begin(), order.end(), less);
  ConvexHull hull;
  for (std::size_t k = 0; k < order.size(); ++k)
    if (k == 0 || less(order[k - 1], order[k])) hull.vertices.push_back(order[k]);
  return hull;
}

}  // namespace

ConvexHull convex_hull(const std::vector<Vec3>& points) {
  if (points.size() < 4) return distinct_points(points);
  std::vector<coordT> coords(3 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i][k];

  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, quiet_stream());
  char options[] = "qhull Qt";  // Qt: triangulated facets
  const int status = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr,
                                  quiet_stream());
  ConvexHull hull;
  if (status == 0) {
    hull.full_dimensional = true;
    vertexT* vertex;
    FORALLvertices hull.vertices.push_back(qh_pointid(qh, vertex->point));
    std::sort(hull.vertices.begin(), hull.vertices.end());
    facetT* facet;
    FORALLfacets {
      std::array<std::int32_t, 3> tri{};
      int k = 0;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) if (k < 3) tri[k++] = qh_pointid(qh, vertex->point);
      if (k == 3) hull.facets.push_back(tri);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return status == 0 ? hull : distinct_points(points);
}

}  // namespace ccd
