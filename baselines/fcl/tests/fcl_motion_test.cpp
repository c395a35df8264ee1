// FCL's InterpMotion, as baselines::to_fcl_motion builds it, is the suite's motion.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fcl_motion.h"
#include "test_support.h"

namespace {

using ccd_test::random_unit_vector;

ccd::LinearMotion random_motion(std::mt19937& rng, double spin_angle) {
  std::uniform_real_distribution<double> u(-150.0, 150.0), angle(0.0, std::acos(-1.0));
  ccd::LinearMotion m;
  m.start.rotation = Eigen::AngleAxisd(angle(rng), random_unit_vector(rng)).toRotationMatrix();
  m.start.translation = ccd::Vec3(u(rng), u(rng), u(rng));
  m.end_translation = ccd::Vec3(u(rng), u(rng), u(rng));
  m.spin_axis = random_unit_vector(rng);
  m.spin_angle = spin_angle;
  return m;
}

void expect_same_pose(const fcl::MotionBase<double>& fcl_motion, const ccd::Pose& expected, double t) {
  fcl::Transform3d tf;
  fcl_motion.getCurrentTransform(tf);
  EXPECT_LT((tf.linear() - expected.rotation).norm(), 1e-12) << "rotation at t = " << t;
  EXPECT_LT((tf.translation() - expected.translation).norm(), 1e-10) << "translation at t = " << t;
}

TEST(FclMotion, InterpMotionIsTheScenarioMotion) {
  std::mt19937 rng(7);
  const double pi = std::acos(-1.0);
  for (const double spin : {pi / 4, 0.01, 1.0, 2.5, -pi / 3}) {
    for (int trial = 0; trial < 20; ++trial) {
      const ccd::LinearMotion motion = random_motion(rng, spin);
      const fcl::InterpMotion<double> fcl_motion = baselines::to_fcl_motion(motion);
      for (const double t : {0.0, 0.1, 0.25, 0.5, 0.618, 0.9, 1.0}) {
        fcl_motion.integrate(t);
        expect_same_pose(fcl_motion, motion.at(t), t);
      }
    }
  }
}

TEST(FclMotion, FixedPoseStays) {
  std::mt19937 rng(11);
  const ccd::LinearMotion any = random_motion(rng, 0.0);
  const fcl::InterpMotion<double> fcl_motion = baselines::to_fcl_motion(any.start);
  for (const double t : {0.0, 0.3, 1.0}) {
    fcl_motion.integrate(t);
    expect_same_pose(fcl_motion, any.start, t);
  }
}

}  // namespace
