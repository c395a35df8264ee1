#include "stability_cases.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace experiments {
namespace {

using ccd::Vec3;
constexpr double kPi = 3.14159265358979323846;

// ---- meshes -------------------------------------------------------------------------
// Every coordinate below is a dyadic number (k / 2^n) small enough to be exact in single
// precision, which is what assimp stores: the files hold exactly the geometry the answers
// are computed on.

void add_box(CaseMesh& m, const Vec3& centre, const Vec3& half) {
  const auto base = static_cast<std::int32_t>(m.vertices.size());
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + Vec3((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                       (i & 4) ? half.z() : -half.z()));
  // Corner i = x + 2y + 4z; two triangles a face, counter-clockwise seen from outside.
  static const int faces[12][3] = {{0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}, {0, 1, 5}, {0, 5, 4},
                                   {2, 6, 7}, {2, 7, 3}, {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}};
  for (const auto& f : faces) m.triangles.push_back({base + f[0], base + f[1], base + f[2]});
}

CaseMesh box(const std::string& file, const Vec3& half, const Vec3& centre = Vec3::Zero()) {
  CaseMesh m;
  m.file = file;
  add_box(m, centre, half);
  return m;
}

CaseMesh cube(const std::string& file, double half = 0.5, const Vec3& centre = Vec3::Zero()) {
  return box(file, Vec3::Constant(half), centre);
}

// Square pyramid, apex (0, 0, -1/2) pointing down, base the square z = 1/2, |x|, |y| <= 1/2.
CaseMesh pyramid(const std::string& file) {
  CaseMesh m;
  m.file = file;
  m.vertices = {{-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, 0.5, 0.5}, {-0.5, 0.5, 0.5}, {0.0, 0.0, -0.5}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 1, 0}, {4, 2, 1}, {4, 3, 2}, {4, 0, 3}};
  return m;
}

// One triangle in the plane x = 0.
CaseMesh single_triangle(const std::string& file) {
  CaseMesh m;
  m.file = file;
  m.vertices = {{0.0, -0.5, -0.5}, {0.0, 0.5, -0.5}, {0.0, 0.0, 0.5}};
  m.triangles = {{0, 1, 2}};
  return m;
}

// The nearest multiple of 2^-20: exact in single precision for |x| < 16.
double dyadic(double x) { return std::round(x * 1048576.0) / 1048576.0; }

// A closed prism, as CAD exporters write a shaft: a regular `sides`-gon of apothem 1
// extruded from -32 to 32 along z (`along_y`: along y, the polygon then in x and z), each
// side one quad of two sliver triangles as long as the shaft (64 by 0.1 at 64 sides), each
// end fanned from its centre. The side facing +x (`facing` +1; -1: mirrored, facing -x) is
// the plane x = facing, |w| <= h, its corners exact; every other vertex is rounded to a
// dyadic number and lies short of that plane (by 0.0096 and more at 64 sides, far beyond
// the rounding's 2^-21).
CaseMesh shaft(const std::string& file, int sides, double facing, bool along_y) {
  CaseMesh m;
  m.file = file;
  const double h = dyadic(std::tan(kPi / sides));
  const double radius = 1.0 / std::cos(kPi / sides);
  for (double end : {-32.0, 32.0})
    for (int k = 0; k < sides; ++k) {
      const double angle = kPi * (2 * k + 1) / sides;  // the side from k = sides - 1 to 0 faces +x
      const bool corner = k == 0 || k == sides - 1;
      const double x = corner ? 1.0 : dyadic(radius * std::cos(angle));
      const double w = corner ? (k == 0 ? h : -h) : dyadic(radius * std::sin(angle));
      m.vertices.push_back(along_y ? Vec3(facing * x, end, w) : Vec3(facing * x, w, end));
    }
  const auto n = static_cast<std::int32_t>(sides);
  m.vertices.push_back(along_y ? Vec3(0.0, -32.0, 0.0) : Vec3(0.0, 0.0, -32.0));
  m.vertices.push_back(along_y ? Vec3(0.0, 32.0, 0.0) : Vec3(0.0, 0.0, 32.0));
  for (std::int32_t k = 0; k < n; ++k) {
    const std::int32_t j = (k + 1) % n;
    m.triangles.push_back({k, j, n + j});
    m.triangles.push_back({k, n + j, n + k});
    m.triangles.push_back({2 * n, j, k});
    m.triangles.push_back({2 * n + 1, n + k, n + j});
  }
  return m;
}

// ---- distances in closed form ---------------------------------------------------------

// Two axis-aligned boxes (solids; equal to the surfaces' distance unless one holds the other).
double box_distance(const Vec3& c1, const Vec3& h1, const Vec3& c2, const Vec3& h2) {
  const Vec3 gap = ((c1 - c2).cwiseAbs() - (h1 + h2)).cwiseMax(0.0);
  return gap.norm();
}

ccd::LinearMotion translation(const Vec3& p0, const Vec3& p1) {
  ccd::LinearMotion m;
  m.start.translation = p0;
  m.end_translation = p1;
  m.spin_axis = Vec3::UnitZ();
  m.spin_angle = 0.0;
  return m;
}

ccd::LinearMotion spin_in_place(const Vec3& axis, double angle, const Vec3& at = Vec3::Zero()) {
  ccd::LinearMotion m;
  m.start.translation = at;
  m.end_translation = at;
  m.spin_axis = axis.normalized();
  m.spin_angle = angle;
  return m;
}

Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return (1.0 - t) * a + t * b; }

// A moving box translating past or into a fixed box, both axis-aligned with identity
// orientations: the distance is box_distance at the interpolated centre.
std::function<double(double)> boxes_translating(const Vec3& p0, const Vec3& p1, const Vec3& moving_centre,
                                                const Vec3& moving_half, const Vec3& fixed_centre,
                                                const Vec3& fixed_half) {
  return [=](double t) { return box_distance(lerp(p0, p1, t) + moving_centre, moving_half, fixed_centre, fixed_half); };
}

StabilityCase base(const std::string& name, const std::string& category, const std::string& description) {
  StabilityCase c;
  c.name = name;
  c.category = category;
  c.description = description;
  return c;
}

void analytic(StabilityCase& c, double t_thr, double t_touch, double min_distance) {
  c.expected = t_thr >= 0.0 ? Expected::contact : Expected::none;
  c.source = "analytic";
  c.t_thr = t_thr;
  c.t_touch = t_touch;
  c.min_distance = min_distance;
}

// The moving box approaching the fixed one along a straight line that closes the gap g(s)
// = s - s_contact of a direction where the distance is k * g (k = 1 face-face, sqrt 2 edges,
// sqrt 3 vertices): s(t) = s0 + (s1 - s0) t, so t_thr solves k (s - s_contact) = threshold.
void approach(StabilityCase& c, double s0, double s1, double s_contact, double k) {
  const double t_thr = (s0 - (s_contact + c.threshold / k)) / (s0 - s1);
  const double t_touch = (s0 - s_contact) / (s0 - s1);
  analytic(c, t_thr, t_touch, 0.0);
}

// A bar |x| <= b, |y| <= a, |z| <= c spinning about z from the y axis: its largest x at
// angle theta is b |cos| + a |sin|; a wall whose face is the plane x = D (the fixed model
// x in [0, 1], |y| <= 4, |z| <= 1, placed at (D, 0, 0)) is D - that away.
constexpr double kBarA = 2.0, kBarB = 0.125, kBarC = 0.125;

StabilityCase spinning_bar(const std::string& name, const std::string& description, double wall, double angle) {
  StabilityCase c = base(name, "rotation", description);
  c.moving = box(name + "-bar.obj", Vec3(kBarB, kBarA, kBarC));
  c.fixed = box(name + "-wall.obj", Vec3(0.5, 4.0, 1.0), Vec3(0.5, 0.0, 0.0));
  c.fixed_pose.translation = Vec3(wall, 0.0, 0.0);
  c.motion = spin_in_place(Vec3::UnitZ(), angle);
  c.distance = [wall, angle](double t) {
    const double theta = t * angle;
    return std::max(0.0, wall - (kBarB * std::abs(std::cos(theta)) + kBarA * std::abs(std::sin(theta))));
  };
  // The first time b cos + a sin = R sin(theta + phi) reaches D - d, within the first
  // quarter turn (the largest x grows there from b to R).
  const double radius = std::hypot(kBarA, kBarB), phi = std::atan2(kBarB, kBarA);
  auto first = [&](double d) {
    const double target = (wall - d) / radius;
    if (target > 1.0) return -1.0;
    const double theta = std::asin(target) - phi;
    return theta / angle <= 1.0 ? theta / angle : -1.0;
  };
  const double t_thr = first(c.threshold), t_touch = first(0.0);
  analytic(c, t_thr, t_touch, std::max(0.0, wall - radius));
  return c;
}

std::string number(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

}  // namespace

const char* expected_name(Expected e) {
  switch (e) {
    case Expected::contact: return "contact";
    case Expected::none: return "none";
    case Expected::refusal: return "refusal";
    case Expected::unknown: return "unknown";
  }
  return "?";
}

std::vector<StabilityCase> stability_cases() {
  std::vector<StabilityCase> out;
  const double tau = 1e-3;
  const Vec3 half = Vec3::Constant(0.5);

  // ---- grazing: a cube sliding past a cube, faces parallel, at a gap g above the top face.
  for (const auto& [name, factor] : {std::pair<const char*, double>{"graze_above", 1.5}, {"graze_below", 0.5}}) {
    StabilityCase c = base(name, "grazing",
                           std::string("cube slides past a cube along x, minimum distance ") + number(factor) +
                               " x threshold (face over face)");
    const double g = factor * tau;
    c.moving = cube(c.name + "-moving.obj");
    c.fixed = cube(c.name + "-fixed.obj");
    const Vec3 p0(-3.0, 1.0 + g, 0.0), p1(3.0, 1.0 + g, 0.0);
    c.motion = translation(p0, p1);
    c.distance = boxes_translating(p0, p1, Vec3::Zero(), half, Vec3::Zero(), half);
    // Before the x extents overlap the distance is sqrt(dx^2 + g^2), dx = -x - 1, x = -3 + 6t.
    const double t_thr = g <= tau ? (2.0 - std::sqrt(tau * tau - g * g)) / 6.0 : -1.0;
    analytic(c, t_thr, -1.0, g);
    out.push_back(c);
  }

  // ---- thin geometry moving fast: 100 units per interval through or past 1/128-thick plates.
  {
    const double e = 1.0 / 256.0;  // half thickness
    const Vec3 plate(e, 0.5, 0.5), needle(e, e, 0.5);
    struct Fast {
      const char* name;
      const char* description;
      Vec3 half;
      double y;  // the moving centre's y
    };
    const double beside = 0.5 + e;  // the needle's side touches the plate's edge plane at y = beside
    const Fast cases[] = {
        {"fast_plate_through", "thin plate (1/128 thick) at 100 units per interval through a thin plate", plate, 0.0},
        {"fast_needle_through", "needle (1/128 wide) at 100 units per interval through a thin plate", needle, 0.0},
        {"fast_needle_past_above", "needle at 100 units per interval past a plate's edge, minimum distance 1.5 x threshold",
         needle, beside + 1.5 * tau},
        {"fast_needle_past_below", "needle at 100 units per interval past a plate's edge, minimum distance 0.5 x threshold",
         needle, beside + 0.5 * tau},
    };
    for (const Fast& f : cases) {
      StabilityCase c = base(f.name, "tunnelling", f.description);
      c.moving = box(c.name + "-moving.obj", f.half);
      c.fixed = box(c.name + "-fixed.obj", plate);
      const Vec3 p0(-50.0, f.y, 0.0), p1(50.0, f.y, 0.0);
      c.motion = translation(p0, p1);
      c.distance = boxes_translating(p0, p1, Vec3::Zero(), f.half, Vec3::Zero(), plate);
      const double g = std::max(0.0, f.y - beside);  // the y gap (0: the paths cross)
      // x(t) = -50 + 100 t; the x gap is -x - 2e; the distance sqrt(gap_x^2 + g^2).
      const double t_thr = g <= tau ? (50.0 - 2.0 * e - std::sqrt(tau * tau - g * g)) / 100.0 : -1.0;
      const double t_touch = g == 0.0 ? (50.0 - 2.0 * e) / 100.0 : -1.0;
      analytic(c, t_thr, t_touch, g);
      out.push_back(c);
    }
  }

  // ---- contact features.
  {
    StabilityCase c = base("face_face", "features", "cube translates onto a cube's face, faces parallel");
    c.moving = cube(c.name + "-moving.obj");
    c.fixed = cube(c.name + "-fixed.obj");
    const Vec3 p0(-3.0, 0.0, 0.0), p1(-0.5, 0.0, 0.0);
    c.motion = translation(p0, p1);
    c.distance = boxes_translating(p0, p1, Vec3::Zero(), half, Vec3::Zero(), half);
    approach(c, 3.0, 0.5, 1.0, 1.0);  // s = -x, contact at s = 1
    out.push_back(c);
  }
  {
    StabilityCase c = base("edge_edge_parallel", "features",
                           "cube translates along the xy diagonal onto a cube's edge: two parallel edges meet");
    c.moving = cube(c.name + "-moving.obj");
    c.fixed = cube(c.name + "-fixed.obj");
    const Vec3 p0(3.0, 3.0, 0.0), p1(0.75, 0.75, 0.0);
    c.motion = translation(p0, p1);
    c.distance = boxes_translating(p0, p1, Vec3::Zero(), half, Vec3::Zero(), half);
    approach(c, 3.0, 0.75, 1.0, std::sqrt(2.0));
    out.push_back(c);
  }
  {
    StabilityCase c = base("vertex_vertex", "features", "cube translates along the space diagonal: corner meets corner");
    c.moving = cube(c.name + "-moving.obj");
    c.fixed = cube(c.name + "-fixed.obj");
    const Vec3 p0(3.0, 3.0, 3.0), p1(0.75, 0.75, 0.75);
    c.motion = translation(p0, p1);
    c.distance = boxes_translating(p0, p1, Vec3::Zero(), half, Vec3::Zero(), half);
    approach(c, 3.0, 0.75, 1.0, std::sqrt(3.0));
    out.push_back(c);
  }
  {
    StabilityCase c = base("vertex_face", "features", "pyramid descends apex first onto a cube's top face");
    c.moving = pyramid(c.name + "-moving.obj");
    c.fixed = cube(c.name + "-fixed.obj");
    const Vec3 p0(0.0, 0.0, 3.0), p1(0.0, 0.0, 0.75);
    c.motion = translation(p0, p1);
    // The pyramid lies above its apex, whose projection is inside the top face.
    c.distance = [p0, p1](double t) { return std::max(0.0, lerp(p0, p1, t).z() - 1.0); };
    approach(c, 3.0, 0.75, 1.0, 1.0);
    out.push_back(c);
  }

  // ---- the start of the interval and no motion.
  {
    struct Start {
      const char* name;
      const char* description;
      double x0, x1;
    };
    const Start cases[] = {
        {"touch_at_start", "cubes touching face to face at t = 0 (distance 0), then separating", -1.0, -3.0},
        {"overlap_at_start", "cubes overlapping by half at t = 0, then separating", -0.5, -3.0},
        {"static_apart", "no motion at all, distance 1.5 x threshold", -1.0 - 1.5 * tau, -1.0 - 1.5 * tau},
        {"static_near", "no motion at all, distance 0.5 x threshold", -1.0 - 0.5 * tau, -1.0 - 0.5 * tau},
    };
    for (const Start& s : cases) {
      StabilityCase c = base(s.name, "start", s.description);
      c.moving = cube(c.name + "-moving.obj");
      c.fixed = cube(c.name + "-fixed.obj");
      const Vec3 p0(s.x0, 0.0, 0.0), p1(s.x1, 0.0, 0.0);
      c.motion = translation(p0, p1);
      c.distance = boxes_translating(p0, p1, Vec3::Zero(), half, Vec3::Zero(), half);
      const double d0 = std::max(0.0, -s.x0 - 1.0);  // the least distance: it only grows from t = 0
      analytic(c, d0 <= tau ? 0.0 : -1.0, d0 == 0.0 ? 0.0 : -1.0, d0);
      out.push_back(c);
    }
  }

  // ---- rotation.
  out.push_back(spinning_bar("pure_rotation", "bar 4 long spins a quarter turn in place into a wall", 1.5, kPi / 2.0));
  out.push_back(spinning_bar("spin_3turns_hit", "bar spins three turns (6 pi) in one interval, into a wall", 1.5, 6.0 * kPi));
  {
    const double radius = std::hypot(kBarA, kBarB);
    out.push_back(spinning_bar("spin_3turns_graze_above",
                               "bar spins three turns past a wall, minimum distance 1.5 x threshold (six passes)",
                               radius + 1.5 * tau, 6.0 * kPi));
    out.push_back(spinning_bar("spin_3turns_graze_below",
                               "bar spins three turns past a wall, minimum distance 0.5 x threshold",
                               radius + 0.5 * tau, 6.0 * kPi));
  }
  {
    // The moving box lies 2 to 2.5 from its own origin, which sits inside the fixed arm: the
    // rotation axis (z through the origin) passes through the fixed model, and the box
    // orbits into the arm's side x = w. Its point of least x is the corner (r1, h):
    // x = r1 cos - h sin = rho cos(theta + psi); the distance is x - w until they touch.
    StabilityCase c = base("axis_through_fixed", "rotation",
                           "box orbits a quarter turn about an axis through the fixed arm, into the arm's side");
    const double r1 = 2.0, h = 0.125, w = 0.25, angle = kPi / 2.0;
    c.moving = box(c.name + "-moving.obj", Vec3(0.25, h, h), Vec3(r1 + 0.25, 0.0, 0.0));
    c.fixed = box(c.name + "-fixed.obj", Vec3(w, 2.25, 0.5), Vec3(0.0, 1.75, 0.0));  // y in [-0.5, 4]
    c.motion = spin_in_place(Vec3::UnitZ(), angle);
    const double rho = std::hypot(r1, h), psi = std::atan2(h, r1);
    c.distance = [=](double t) { return std::max(0.0, rho * std::cos(t * angle + psi) - w); };
    const double t_thr = (std::acos((w + tau) / rho) - psi) / angle;
    const double t_touch = (std::acos(w / rho) - psi) / angle;
    analytic(c, t_thr, t_touch, 0.0);
    out.push_back(c);
  }
  {
    // No closed form: the answer comes from the reference oracle (--reference).
    StabilityCase c = base("tumble", "rotation",
                           "cube tumbles two turns about a skew axis while translating into a cube (answer: reference)");
    c.moving = cube(c.name + "-moving.obj");
    c.fixed = cube(c.name + "-fixed.obj");
    c.motion = translation(Vec3(-4.0, 0.25, 0.125), Vec3(0.0, 0.0, 0.0));
    c.motion.spin_axis = Vec3(1.0, 2.0, 3.0).normalized();
    c.motion.spin_angle = 4.0 * kPi;
    c.source = "reference";
    out.push_back(c);
  }

  // ---- meshes: degenerate, duplicated, single triangles, far away, tiny.
  {
    // The moving cube carries two zero-area triangles: a sliver on its leading face's
    // edge (a repeated vertex) and a segment (three collinear vertices) sticking out 1/4
    // ahead of the face at (0.5..0.75, 0, 0). The segment is geometry and meets the fixed
    // cube first: the contact is the tip at x + 0.75 reaching the face x = -0.5.
    StabilityCase c = base("zero_area_triangles", "mesh",
                           "cube with zero-area triangles, one a segment ahead of its face, translates onto a cube");
    c.moving = cube(c.name + "-moving.obj");
    const auto n = static_cast<std::int32_t>(c.moving.vertices.size());
    c.moving.vertices.push_back(Vec3(0.5, 0.0, 0.0));
    c.moving.vertices.push_back(Vec3(0.75, 0.0, 0.0));
    c.moving.vertices.push_back(Vec3(0.625, 0.0, 0.0));
    c.moving.triangles.push_back({n, n + 1, n + 2});
    c.moving.triangles.push_back({1, 1, 3});  // corners (+x, -y, -z), (+x, +y, -z): an edge
    c.fixed = cube(c.name + "-fixed.obj");
    c.fixed_pose.translation = Vec3::Zero();
    const Vec3 p0(-3.0, 0.0, 0.0), p1(-0.5, 0.0, 0.0);
    c.motion = translation(p0, p1);
    c.distance = [=](double t) {
      const Vec3 p = lerp(p0, p1, t);
      return std::min(box_distance(p, half, Vec3::Zero(), half),
                      box_distance(p + Vec3(0.625, 0.0, 0.0), Vec3(0.125, 0.0, 0.0), Vec3::Zero(), half));
    };
    approach(c, 3.0, 0.5, 1.25, 1.0);  // the tip: -x - 0.75 - 0.5 = 0 at s = -x = 1.25
    out.push_back(c);
  }
  {
    StabilityCase c = base("duplicate_triangles", "mesh", "both cubes list every triangle twice; face-to-face approach");
    c.moving = cube(c.name + "-moving.obj");
    c.fixed = cube(c.name + "-fixed.obj");
    for (CaseMesh* m : {&c.moving, &c.fixed}) {
      const auto tris = m->triangles;
      m->triangles.insert(m->triangles.end(), tris.begin(), tris.end());
    }
    const Vec3 p0(-3.0, 0.0, 0.0), p1(-0.5, 0.0, 0.0);
    c.motion = translation(p0, p1);
    c.distance = boxes_translating(p0, p1, Vec3::Zero(), half, Vec3::Zero(), half);
    approach(c, 3.0, 0.5, 1.0, 1.0);
    out.push_back(c);
  }
  {
    // Two identical triangles in parallel planes x = x(t) and x = 0: the distance is |x|.
    // The moving one passes through the fixed one's plane (coplanar at t_touch) and out.
    StabilityCase c = base("single_triangle", "mesh",
                           "one triangle a model; the moving one passes face-first through the fixed one");
    c.moving = single_triangle(c.name + "-moving.obj");
    c.fixed = single_triangle(c.name + "-fixed.obj");
    const Vec3 p0(-2.0, 0.0, 0.0), p1(0.5, 0.0, 0.0);
    c.motion = translation(p0, p1);
    c.distance = [=](double t) { return std::abs(lerp(p0, p1, t).x()); };
    approach(c, 2.0, -0.5, 0.0, 1.0);
    out.push_back(c);
  }
  {
    // Both meshes hold coordinates near 1e6 (the cubes sit at (1e6, 1e6, 1e6) in their own
    // coordinates); the motion is face_face's, so the answer is face_face's.
    StabilityCase c = base("far_from_origin", "mesh",
                           "unit cubes with coordinates near 1e6 (threshold 1e-3); face-to-face approach");
    const Vec3 far = Vec3::Constant(1e6);
    c.moving = cube(c.name + "-moving.obj", 0.5, far);
    c.fixed = cube(c.name + "-fixed.obj", 0.5, far);
    const Vec3 p0(-3.0, 0.0, 0.0), p1(-0.5, 0.0, 0.0);
    c.motion = translation(p0, p1);
    c.distance = boxes_translating(p0, p1, far, half, far, half);
    approach(c, 3.0, 0.5, 1.0, 1.0);
    out.push_back(c);
  }
  {
    // Cubes of side 2^-11 (diagonal 8.5e-4), threshold 1e-8 (about scenario.md's 1e-5 of
    // the diameter); face-to-face approach from 6 h to -h (h the half side).
    StabilityCase c = base("tiny", "mesh", "cubes of side 2^-11 (diagonal 8.5e-4), threshold 1e-8; face-to-face approach");
    const double h = 1.0 / 4096.0;
    c.threshold = 1e-8;
    c.moving = cube(c.name + "-moving.obj", h);
    c.fixed = cube(c.name + "-fixed.obj", h);
    const Vec3 p0(-6.0 * h, 0.0, 0.0), p1(-h, 0.0, 0.0);
    c.motion = translation(p0, p1);
    c.distance = boxes_translating(p0, p1, Vec3::Zero(), Vec3::Constant(h), Vec3::Zero(), Vec3::Constant(h));
    approach(c, 6.0 * h, h, 2.0 * h, 1.0);
    out.push_back(c);
  }

  {
    // Two shafts of sliver triangles (CAD's way of writing a cylinder) cross at right
    // angles: the moving one along z, its axis at x = -s, s from 6 to 1; the fixed one
    // along y about the origin. Every point of the moving shaft has x <= 1 - s and every
    // point of the fixed one x >= -1, and their facing sides (x = 1 - s and x = -1) overlap
    // where the shafts cross, so the distance is s - 2.
    StabilityCase c = base("crossing_shafts", "mesh",
                           "shafts of 64 sliver quads with fanned ends cross at right angles; flat sides meet");
    c.moving = shaft(c.name + "-moving.obj", 64, 1.0, false);
    c.fixed = shaft(c.name + "-fixed.obj", 64, -1.0, true);
    const Vec3 p0(-6.0, 0.0, 0.0), p1(-1.0, 0.0, 0.0);
    c.motion = translation(p0, p1);
    c.distance = [=](double t) { return std::max(0.0, -lerp(p0, p1, t).x() - 2.0); };
    approach(c, 6.0, 1.0, 2.0, 1.0);
    out.push_back(c);
  }

  // ---- bad input: each must be refused (exit 2) with a message naming the file.
  auto bad = [&](const std::string& name, const std::string& description) {
    StabilityCase c = base(name, "bad_input", description);
    c.moving = cube(name + "-moving.obj");
    c.fixed = cube(name + "-fixed.obj");
    c.motion = translation(Vec3(-3.0, 0.0, 0.0), Vec3(-0.5, 0.0, 0.0));
    c.expected = Expected::refusal;
    c.source = "input";
    return c;
  };
  {
    StabilityCase c = bad("bad_nan_mesh", "the moving mesh has a NaN coordinate");
    // The first vertex, (-0.5, -0.5, -0.5), with its x replaced by "nan".
    std::string text = obj_text(c.moving);
    const auto line = text.find("\nv ") + 1;
    text.replace(line, text.find('\n', line) - line, "v nan -0.5 -0.5");
    c.moving.raw = text;
    c.offender = c.moving.file;
    out.push_back(c);
  }
  {
    StabilityCase c = bad("bad_empty_mesh", "the moving mesh file holds no geometry (a comment only)");
    c.moving.raw = "# an empty mesh: no vertices, no faces\n";
    c.offender = c.moving.file;
    out.push_back(c);
  }
  {
    StabilityCase c = bad("bad_missing_file", "the moving mesh file does not exist");
    c.moving.file = "bad_missing_file-does-not-exist.obj";
    c.write_moving = false;
    c.offender = c.moving.file;
    out.push_back(c);
  }
  {
    StabilityCase c = bad("bad_frames_syntax", "the frames file is not valid JSON (cut off mid-object)");
    c.frames_raw = frames_text(c);
    c.frames_raw = c.frames_raw.substr(0, c.frames_raw.find("\"end\""));  // truncated
    c.offender = c.frames_file();
    out.push_back(c);
  }
  {
    StabilityCase c = bad("bad_frames_quaternion", "the frames file's start orientation is not a unit quaternion");
    c.frames_raw = frames_text(c);
    const std::string unit = "\"start\": {\"q\": [1, 0, 0, 0]";
    const auto at = c.frames_raw.find(unit);
    if (at == std::string::npos) throw std::logic_error("bad_frames_quaternion: no identity start to replace");
    c.frames_raw.replace(at, unit.size(), "\"start\": {\"q\": [1, 0.5, 0, 0]");
    c.offender = c.frames_file();
    out.push_back(c);
  }
  return out;
}

std::string obj_text(const CaseMesh& mesh) {
  if (!mesh.raw.empty()) return mesh.raw;
  std::ostringstream s;
  s << std::setprecision(17) << "# " << mesh.file << ": written by ccd-stability-gen\n";
  for (const Vec3& v : mesh.vertices) s << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return s.str();
}

std::string frames_text(const StabilityCase& c) {
  if (!c.frames_raw.empty()) return c.frames_raw;
  auto quat = [](const ccd::Mat3& r) {
    const ccd::Quat q(r);
    // Integers print as such ("1"), so the identity reads [1, 0, 0, 0].
    return "[" + number(q.w()) + ", " + number(q.x()) + ", " + number(q.y()) + ", " + number(q.z()) + "]";
  };
  auto vec = [](const Vec3& v) { return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]"; };
  const ccd::Pose end = c.motion.at(1.0);
  std::ostringstream s;
  s << "{\"scenario\": \"stability\", \"case\": \"" << c.name << "\", \"threshold\": " << number(c.threshold)
    << ", \"quaternion_order\": \"w x y z\", \"frames\": [\n"
    << "{\"fixed\": {\"q\": " << quat(c.fixed_pose.rotation) << ", \"p\": " << vec(c.fixed_pose.translation)
    << "}, \"start\": {\"q\": " << quat(c.motion.start.rotation) << ", \"p\": " << vec(c.motion.start.translation)
    << "}, \"end\": {\"q\": " << quat(end.rotation) << ", \"p\": " << vec(c.motion.end_translation)
    << "}, \"spin_axis\": " << vec(c.motion.spin_axis) << ", \"spin_angle\": " << number(c.motion.spin_angle)
    << "}\n]}\n";
  return s.str();
}

}  // namespace experiments
