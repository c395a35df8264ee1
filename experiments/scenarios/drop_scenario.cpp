#include "drop_scenario.h"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "frames.h"

namespace experiments {
namespace {

using ccd::Mat3;
using ccd::Vec3;

// The moving body: pose, and velocities that stay constant through a step.
struct Body {
  ccd::Pose pose;
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

Vec3 unit_vector(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Vec3 v(u(rng), u(rng), u(rng));
    const double n = v.norm();
    if (n > 1e-3 && n <= 1.0) return v / n;
  }
}

// Shoemake's uniform random rotation.
Mat3 random_rotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return ccd::Quat(b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
                   b * std::sin(2 * M_PI * u3))
      .normalized()
      .toRotationMatrix();
}

// Inverse inertia of the model's bounding box as a solid of unit mass, in model
// coordinates: all the scene needs for a plausible bounce.
Mat3 inverse_box_inertia(const ccd::Mesh& mesh) {
  Vec3 lo = mesh.vertices.front(), hi = lo;
  for (const Vec3& x : mesh.vertices) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Vec3 s = hi - lo;
  const Vec3 inertia((s.y() * s.y() + s.z() * s.z()) / 12, (s.x() * s.x() + s.z() * s.z()) / 12,
                     (s.x() * s.x() + s.y() * s.y()) / 12);
  return inertia.cwiseInverse().asDiagonal();
}

nlohmann::json pose_json(const ccd::Pose& pose) {
  const ccd::Quat q(pose.rotation);
  return {{"q", {q.w(), q.x(), q.y(), q.z()}}, {"p", {pose.translation.x(), pose.translation.y(), pose.translation.z()}}};
}

}  // namespace

DropRun simulate_drops(const ccd::Mesh& mesh, const DropSettings& s, void (*progress)(int, int, long)) {
  ReferenceOracle oracle(mesh, mesh);
  DropRun run;
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> jitter(-s.jitter, s.jitter), spin(0.0, s.max_spin);
  const Mat3 inverse_inertia = inverse_box_inertia(mesh);
  const Vec3 fixed_axis = unit_vector(rng);
  nlohmann::json frames = nlohmann::json::array();

  for (int drop = 0; drop < s.drops; ++drop) {
    ccd::Pose fixed;
    fixed.rotation = Eigen::AngleAxisd(2 * M_PI * drop / s.drops, fixed_axis).toRotationMatrix();
    Body body;
    body.pose.rotation = random_rotation(rng);
    body.pose.translation = Vec3(jitter(rng), jitter(rng), s.height);
    body.angular_velocity = unit_vector(rng) * spin(rng);
    int contacts = 0;
    for (int step = 0; step < s.max_steps && contacts < s.max_contacts; ++step) {
      // Semi-implicit Euler: gravity sets the step's velocity, then the step is the
      // scenario's linear motion.
      body.velocity.z() -= s.gravity * s.step_seconds;
      ccd::LinearMotion step_motion;
      step_motion.start = body.pose;
      step_motion.end_translation = body.pose.translation + body.velocity * s.step_seconds;
      const double w = body.angular_velocity.norm();
      step_motion.spin_axis = w > 0.0 ? Vec3(body.angular_velocity / w) : Vec3::UnitX();
      step_motion.spin_angle = w * s.step_seconds;
      frames.push_back({{"drop", drop}, {"step", step}, {"fixed", pose_json(fixed)},
                        {"start", pose_json(step_motion.start)}, {"end", pose_json(step_motion.at(1.0))},
                        {"spin_axis", {step_motion.spin_axis.x(), step_motion.spin_axis.y(), step_motion.spin_axis.z()}},
                        {"spin_angle", step_motion.spin_angle}});
      // The step as the file gives it back (the quaternions' rounding): what every method
      // and the reference are asked.
      const Frame frame = read_frame(frames.back(), "drop " + std::to_string(drop) + " step " + std::to_string(step));
      const ccd::LinearMotion& motion = frame.moving;

      const ccd::CcdQuery query{motion, frame.fixed, s.threshold};
      const ReferenceAnswer contact = oracle.answer(query);
      run.references.push_back(contact);
      if (contact.t_thr < 0.0) {
        body.pose = motion.at(1.0);
        continue;
      }
      body.pose = motion.at(contact.t_thr);
      Vec3 point_moving, point_fixed;
      oracle.distance_at(query, contact.t_thr, &point_moving, &point_fixed);
      Vec3 normal = point_moving - point_fixed;  // from the fixed model to the moving one
      normal = normal.norm() > 0.0 ? Vec3(normal.normalized()) : Vec3(body.pose.translation.normalized());
      const Vec3 arm = point_moving - body.pose.translation;
      const double approach = (body.velocity + body.angular_velocity.cross(arm)).dot(normal);
      if (approach >= 0.0) {  // already separating: the contact needs no response
        if (contact.t_thr == 0.0) body.pose = motion.at(1.0);
        continue;
      }
      // Impulse against an immovable body: j = -(1 + e) u.n / (1/m + n.((I^-1 (r x n)) x r)), m = 1.
      const Mat3 world_inverse_inertia = body.pose.rotation * inverse_inertia * body.pose.rotation.transpose();
      const double k = 1.0 + normal.dot((world_inverse_inertia * arm.cross(normal)).cross(arm));
      const double j = -(1.0 + s.restitution) * approach / k;
      body.velocity += j * normal;
      body.angular_velocity += world_inverse_inertia * arm.cross(j * normal);
      ++contacts;
    }
    if (progress != nullptr) progress(drop + 1, s.drops, static_cast<long>(frames.size()));
  }

  nlohmann::json doc = {{"scenario", "drop"},
                        {"model", mesh.name},
                        {"seed", s.seed},
                        {"threshold", s.threshold},
                        {"quaternion_order", "w x y z"},
                        {"settings",
                         {{"drops", s.drops},
                          {"max_steps", s.max_steps},
                          {"max_contacts", s.max_contacts},
                          {"step_seconds", s.step_seconds},
                          {"gravity", s.gravity},
                          {"height", s.height},
                          {"jitter", s.jitter},
                          {"max_spin", s.max_spin},
                          {"restitution", s.restitution}}},
                        {"frames", frames}};
  run.frames_json = doc.dump(1) + "\n";
  return run;
}

}  // namespace experiments
