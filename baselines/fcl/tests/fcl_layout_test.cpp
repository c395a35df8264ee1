// FCL's structs must have the layout libfcl.so was built with: code compiled here reads
// fields that the library writes, and the other way round.
#include <gtest/gtest.h>

#include <fcl/math/motion/interp_motion.h>

namespace {

// Reads InterpMotion's protected fields at this file's offsets; its getters are the
// library's (InterpMotion<double> is an extern template of libfcl.so).
struct InterpMotionFields : fcl::InterpMotion<double> {
  using fcl::InterpMotion<double>::InterpMotion;
  const fcl::Vector3d& our_linear_velocity() const { return linear_vel; }
  const fcl::Vector3d& our_angular_axis() const { return angular_axis; }
  double our_angular_velocity() const { return angular_vel; }
  const fcl::Vector3d& our_reference_point() const { return reference_p; }
};

TEST(FclLayout, EigenAlignmentIsTheLibrarys) {
  // Debian builds libfcl.so for baseline x86-64: 16-byte Eigen alignment.
  EXPECT_EQ(EIGEN_MAX_ALIGN_BYTES, 16);
  EXPECT_EQ(EIGEN_MAX_STATIC_ALIGN_BYTES, 16);
  EXPECT_EQ(alignof(fcl::Transform3d), 16u);
  EXPECT_EQ(sizeof(fcl::Transform3d), 16 * sizeof(double));
}

TEST(FclLayout, InterpMotionFieldsAreWhereTheLibraryPutsThem) {
  const fcl::Matrix3d r0 = Eigen::AngleAxisd(0.3, fcl::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const fcl::Matrix3d r1 = Eigen::AngleAxisd(0.7, fcl::Vector3d(-1, 0, 2).normalized()).toRotationMatrix() * r0;
  const fcl::Vector3d t0(1, -2, 3), t1(-4, 5, 6), o(0.5, 0.25, -0.125);
  const InterpMotionFields m(r0, t0, r1, t1, o);  // the library's constructor fills the fields

  EXPECT_EQ(&m.our_linear_velocity(), &m.getLinearVelocity());
  EXPECT_EQ(&m.our_angular_axis(), &m.getAngularAxis());
  EXPECT_EQ(m.our_angular_velocity(), m.getAngularVelocity());  // returned by value
  EXPECT_EQ(&m.our_reference_point(), &m.getReferencePoint());
  EXPECT_EQ(m.our_reference_point(), o);
  EXPECT_NEAR(m.our_angular_velocity(), 0.7, 1e-12);
  EXPECT_TRUE(m.our_linear_velocity().isApprox((r1 * o + t1) - (r0 * o + t0), 1e-12));

  fcl::Transform3d tf;
  m.getCurrentTransform(tf);  // virtual, the library's; tf starts at (R0, T0)
  EXPECT_TRUE(tf.linear().isApprox(r0, 1e-12));
  EXPECT_TRUE(tf.translation().isApprox(t0, 1e-12));
}

}  // namespace
