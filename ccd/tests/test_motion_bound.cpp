// Motion bounds (thesis eqs. 3.4, 3.5) hold for sampled points of random motions, and the
// advancement steps built on them keep the models the promised clearance apart.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ccd/bvh.h"
#include "ccd/distance_query.h"
#include "ccd/motion.h"
#include "ccd/motion_bound.h"
#include "test_support.h"

using namespace ccd_test;
using ccd::LinearMotion;
using ccd::RelativeVelocity;

namespace {

RelativeVelocity velocity_of(const LinearMotion& m) { return {m.linear_velocity(), m.angular_velocity()}; }

// A random motion of the scenario's form, with any spin angle (up to two turns).
LinearMotion random_motion(std::mt19937& rng) {
  return random_shoot_motion(rng, uniform(rng, 0.0, 200.0), 30.0, uniform(rng, -4.0 * M_PI, 4.0 * M_PI));
}

// A point within r of the origin; a third of them on the sphere, where the bound is tight.
Vec3 random_point_within(std::mt19937& rng, double r) {
  return uniform(rng, 0, 1) < 1.0 / 3.0 ? r * random_unit_vector(rng) : random_point_in_ball(rng, r);
}

}  // namespace

TEST(Motion, PoseAlgebra) {
  std::mt19937 rng(1);
  for (int i = 0; i < 50; ++i) {
    const Pose a = random_pose(rng, 10.0), b = random_pose(rng, 10.0);
    const Vec3 x = random_vector(rng, 10.0);
    EXPECT_LE((a.inverse().apply(a.apply(x)) - x).norm(), 1e-12);
    EXPECT_LE(((a * b).apply(x) - a.apply(b.apply(x))).norm(), 1e-12);
  }
}

TEST(Motion, InterpolatesTheScenarioMotion) {
  std::mt19937 rng(2);
  for (int i = 0; i < 50; ++i) {
    const LinearMotion m = random_motion(rng);
    const Pose p0 = m.at(0.0), p1 = m.at(1.0);
    EXPECT_LE((p0.rotation - m.start.rotation).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((p0.translation - m.start.translation).norm(), 1e-12);
    EXPECT_LE((p1.translation - m.end_translation).norm(), 1e-12);
    // scenario.md: R(t) = Rot(axis, t angle) R0 and p(t) = (1 - t) p0 + t p1.
    const double t = uniform(rng, 0, 1);
    const Mat3 expected = Eigen::AngleAxisd(t * m.spin_angle, m.spin_axis).toRotationMatrix() * m.start.rotation;
    EXPECT_LE((m.at(t).rotation - expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((m.at(t).translation - ((1 - t) * m.start.translation + t * m.end_translation)).norm(), 1e-10);
  }
}

TEST(Motion, SamplerGivesTheMotionsPoses) {
  std::mt19937 rng(4);
  for (int i = 0; i < 50; ++i) {
    const LinearMotion m = random_motion(rng);
    const ccd::MotionSampler sampler(m);
    for (int k = 0; k <= 10; ++k) {
      const double t = k == 10 ? uniform(rng, 0, 1) : k / 9.0;
      const Pose p = sampler.at(t), expected = m.at(t);
      EXPECT_LE((p.rotation - expected.rotation).cwiseAbs().maxCoeff(), 1e-12) << "t " << t;
      EXPECT_LE((p.rotation.transpose() * p.rotation - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LE((p.translation - expected.translation).norm(), 1e-10);
    }
  }
}

TEST(Motion, RelativeMotionIsTheMotionSeenFromTheFrame) {
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const LinearMotion m = random_motion(rng);
    const Pose frame = random_pose(rng, 50.0);
    const LinearMotion relative = m.relative_to(frame);
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      const Vec3 x = random_vector(rng, 50.0);
      EXPECT_LE((relative.at(t).apply(x) - frame.inverse().apply(m.at(t).apply(x))).norm(), 1e-9);
    }
    // And motion_in_frame (the test helper) is its inverse.
    const LinearMotion back = motion_in_frame(relative, frame);
    for (int k = 0; k <= 4; ++k) {
      const Vec3 x = random_vector(rng, 50.0);
      EXPECT_LE((back.at(k / 4.0).apply(x) - m.at(k / 4.0).apply(x)).norm(), 1e-9);
    }
  }
}

TEST(MotionBound, UndirectedBoundHoldsForSampledPoints) {
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const LinearMotion m = random_motion(rng);
    const double r = uniform(rng, 0.0, 80.0);
    const double bound = ccd::motion_bound_undirected(velocity_of(m), r);
    for (int k = 0; k < 200; ++k) {
      const Vec3 x = random_point_within(rng, r);
      const double t = uniform(rng, 0.0, 1.0), s = uniform(rng, 0.0, 1.0 - t) * (k % 4 == 0 ? 1e-3 : 1.0);
      const double moved = (m.at(t + s).apply(x) - m.at(t).apply(x)).norm();
      ASSERT_LE(moved, s * bound + 1e-9) << describe(m) << " x=" << x.transpose() << " t=" << t << " s=" << s;
    }
  }
}

TEST(MotionBound, DirectionalBoundHoldsForSampledPoints) {
  std::mt19937 rng(12);
  for (int i = 0; i < 200; ++i) {
    const LinearMotion m = random_motion(rng);
    const double r = uniform(rng, 0.0, 80.0);
    for (int j = 0; j < 10; ++j) {
      const Vec3 n = random_unit_vector(rng);
      const double bound = ccd::motion_bound_directional(velocity_of(m), n, r);
      // It never exceeds the undirected bound.
      EXPECT_LE(bound, ccd::motion_bound_undirected(velocity_of(m), r) + 1e-9);
      for (int k = 0; k < 40; ++k) {
        const Vec3 x = random_point_within(rng, r);
        const double t = uniform(rng, 0.0, 1.0), s = uniform(rng, 0.0, 1.0 - t) * (k % 4 == 0 ? 1e-3 : 1.0);
        const double approach = n.dot(m.at(t + s).apply(x) - m.at(t).apply(x));
        ASSERT_LE(approach, s * bound + 1e-9)
            << describe(m) << " n=" << n.transpose() << " x=" << x.transpose() << " t=" << t << " s=" << s;
      }
    }
  }
}

TEST(MotionBound, ApproachBoundAboutACentreHolds) {
  // RSS-CA-ToC's step: a point within `radius` of a centre c (itself within the model
  // radius of the origin) gains at most `room` along n over step(room), by either bound.
  std::mt19937 rng(14);
  for (int i = 0; i < 200; ++i) {
    const LinearMotion m = random_motion(rng);
    const double t = uniform(rng, 0.0, 1.0);
    const double radius = uniform(rng, 0.0, 10.0);
    const Vec3 c = random_point_within(rng, uniform(rng, 0.0, 70.0));  // model coordinates
    const double radius_bound = c.norm() + radius;
    const Vec3 n = random_unit_vector(rng);
    const Vec3 c_now = m.at(t).apply(c);
    const ccd::ApproachBound about_center(velocity_of(m), n, radius_bound, c_now - m.at(t).translation, radius);
    const ccd::ApproachBound directional(velocity_of(m), n, radius_bound);
    for (int j = 0; j < 10; ++j) {
      const double room = uniform(rng, 0.0, 20.0) * (j % 3 == 0 ? 1e-3 : 1.0);
      const double step = about_center.step(room);
      EXPECT_GE(step, directional.step(room)) << "the larger of the two safe steps";
      if (std::isfinite(step) && step > 0.0) {  // stays_within is step(room) >= duration
        EXPECT_TRUE(about_center.stays_within(room, step * (1.0 - 1e-9)));
        EXPECT_FALSE(about_center.stays_within(room, step * (1.0 + 1e-9)));
      }
      for (int k = 0; k < 20; ++k) {
        const Vec3 x = c + random_point_within(rng, radius);
        const double s = std::min(1.0 - t, step) * uniform(rng, 0.0, 1.0);
        const double gain = n.dot(m.at(t + s).apply(x) - m.at(t).apply(x));
        ASSERT_LE(gain, room + 1e-9) << describe(m) << " t=" << t << " s=" << s << " step=" << step;
      }
    }
  }
}

TEST(MotionBound, ApproachBoundStepOfAFractionOfTheRoomIsAtLeastThatFraction) {
  // RSS-CA-ToC's features query ages a waiting pair by interpolating its own step: a
  // gain bound convex in time (linear, or alpha s + beta s^2 with beta >= 0) reaches a
  // fraction of the room in no less than that fraction of the step.
  std::mt19937 rng(15);
  for (int i = 0; i < 200; ++i) {
    const LinearMotion m = random_motion(rng);
    const double t = uniform(rng, 0.0, 1.0);
    const Vec3 c = random_point_within(rng, uniform(rng, 0.0, 70.0));
    const double radius = uniform(rng, 0.0, 10.0);
    const Vec3 n = random_unit_vector(rng);
    const ccd::ApproachBound bound(velocity_of(m), n, c.norm() + radius, m.at(t).apply(c) - m.at(t).translation,
                                   radius);
    const double room = uniform(rng, 1e-4, 20.0);
    const double step = bound.step(room);
    if (!std::isfinite(step)) continue;
    for (int j = 1; j < 10; ++j) {
      const double fraction = j / 10.0;
      EXPECT_GE(bound.step(fraction * room), fraction * step * (1.0 - 1e-12)) << describe(m);
    }
  }
}

TEST(MotionBound, BoundsHoldInTheFixedModelFrame) {
  // The stages bound the relative motion: the moving model seen from a rotated fixed model.
  std::mt19937 rng(13);
  for (int i = 0; i < 100; ++i) {
    const LinearMotion world = random_motion(rng);
    const Pose fixed = random_pose(rng, 50.0);
    const LinearMotion m = world.relative_to(fixed);
    const double r = uniform(rng, 0.0, 80.0);
    const Vec3 n = random_unit_vector(rng);
    const double undirected = ccd::motion_bound_undirected(velocity_of(m), r);
    const double directional = ccd::motion_bound_directional(velocity_of(m), n, r);
    for (int k = 0; k < 100; ++k) {
      const Vec3 x = random_point_within(rng, r);
      const double t = uniform(rng, 0.0, 1.0), s = uniform(rng, 0.0, 1.0 - t);
      const Vec3 a = fixed.inverse().apply(world.at(t).apply(x));
      const Vec3 b = fixed.inverse().apply(world.at(t + s).apply(x));
      ASSERT_LE((b - a).norm(), s * undirected + 1e-9);
      ASSERT_LE(n.dot(b - a), s * directional + 1e-9);
    }
  }
}

// ---------------------------------------------------------------- advancement steps

namespace {

// After the step the exact distance must stay at least `clearance` at every sampled time
// of [t, t + step]: that is what conservative advancement rests on.
void expect_step_keeps_clearance(const CulledDistance& exact, const LinearMotion& motion, double t, double step,
                                 double clearance) {
  const double span = std::isfinite(step) ? step : 1.0;
  for (int k = 0; k <= 100; ++k) {
    const double u = t + span * k / 100.0;
    const double d = exact(motion.at(u), Pose()).distance;
    ASSERT_GE(d, clearance - 1e-9) << describe(motion) << " t=" << t << " step=" << step << " at " << u;
  }
}

}  // namespace

TEST(Advancement, StepsKeepTheClearance) {
  std::mt19937 rng(21);
  const Mesh moving = random_triangle_soup(200, 15.0, 8.0, 22);
  const Mesh fixed = torus_mesh(20.0, 6.0, 16, 8);
  const ccd::RssBvh moving_bvh(moving), fixed_bvh(fixed);
  const CulledDistance exact(moving, fixed);
  int steps = 0;
  for (int i = 0; i < 60; ++i) {
    // The moving model in the fixed model's frame (the fixed one sits at the identity).
    const LinearMotion m = random_shoot_motion(rng, 60.0, 20.0, uniform(rng, -M_PI, M_PI));
    const RelativeVelocity v = velocity_of(m);
    const double t = uniform(rng, 0.0, 0.5);
    const double d = exact(m.at(t), Pose()).distance;
    if (d <= 1e-3) continue;  // in contact: no step to take
    const double clearance = uniform(rng, 0.0, 0.9) * d;
    for (int level : {0, 2, 4, ccd::kFullDepth}) {
      ccd::FrontList front;
      const ccd::DistanceResult result =
          ccd::distance_query(moving_bvh, fixed_bvh, m.at(t), ccd::root_front(moving_bvh), level, front);
      if (result.distance <= clearance) continue;
      SCOPED_TRACE("level " + std::to_string(level));
      // RSS-CA's steps: the least over the front of each entry's own step (stage 2 and 3).
      auto least_step = [&](bool directional) {
        const ccd::StepRule rule{directional, v, clearance};
        double step = INFINITY;
        for (const ccd::FrontNode& f : front) step = std::min(step, ccd::front_entry_step(f, rule));
        return step;
      };
      const double directional = least_step(true);
      expect_step_keeps_clearance(exact, m, t, directional, clearance);
      const double undirected = least_step(false);
      expect_step_keeps_clearance(exact, m, t, undirected, clearance);
      double least = INFINITY;
      for (const ccd::FrontNode& f : front) least = std::min(least, f.distance);
      EXPECT_EQ(least, result.distance) << "the front's least bound is the query's distance";
      // The whole-model bound (eq. 3.5 with the model's radius) never gives a larger step.
      const double whole = (least - clearance) / ccd::motion_bound_undirected(v, moving_bvh.origin_sphere_radius());
      EXPECT_GE(undirected, whole * (1 - 1e-12));
      ++steps;
    }
  }
  EXPECT_GT(steps, 20) << "too few steps were checked";
}
