// The URDF's fixed joints as static frames (include/coopdrive/model/urdf_frames.hpp),
// on urdf/vehicle.urdf: base_link -> front_axle (1.2 m) / rear_axle (-1.5 m),
// and its revolute joints (the steered wheels) front_axle -> front_left_wheel (+0.8 m) /
// front_right_wheel (-0.8 m), published at the steering angle.
#include <gtest/gtest.h>

// STL
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "coopdrive/model/urdf_frames.hpp"

using namespace coopdrive::model;

namespace {
const std::string kUrdf = std::string(COOPDRIVE_URDF_DIR) + "/vehicle.urdf";

std::string writeUrdf(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(StaticFrames, TheVehiclesFixedJointsPrefixedLikeTheBaseFrame) {
  const std::vector<StaticFrame> frames = loadStaticFrames(kUrdf, "av1/base_link");
  std::map<std::string, StaticFrame> by_child;
  for (const StaticFrame& f : frames) by_child[f.child_frame] = f;
  ASSERT_EQ(by_child.size(), 2u);  // the wheels steer: not static
  ASSERT_EQ(frames.size(), 2u);
  const StaticFrame& front = by_child.at("av1/front_axle");
  EXPECT_EQ(front.parent_frame, "av1/base_link");
  EXPECT_EQ(front.joint, "base_to_front_axle");
  EXPECT_DOUBLE_EQ(front.xyz[0], 1.2);
  EXPECT_DOUBLE_EQ(front.xyz[1], 0.0);
  EXPECT_DOUBLE_EQ(by_child.at("av1/rear_axle").xyz[0], -1.5);
  EXPECT_EQ(by_child.count("av1/front_left_wheel"), 0u);
  for (const StaticFrame& f : frames) {  // rpy 0 0 0: the identity
    EXPECT_NEAR(f.quaternion[3], 1.0, 1e-12) << f.joint;
    EXPECT_NEAR(std::hypot(f.quaternion[0], f.quaternion[1], f.quaternion[2]), 0.0, 1e-12) << f.joint;
  }
  // Without a namespace the frames are the links' names.
  EXPECT_EQ(loadStaticFrames(kUrdf, "base_link").front().parent_frame.find('/'), std::string::npos);
}

TEST(RevoluteFrames, TheSteeredWheelsTurnAboutZByTheAngle) {
  const std::vector<RevoluteFrame> wheels = loadRevoluteFrames(kUrdf, "av1/base_link");
  std::map<std::string, RevoluteFrame> by_child;
  for (const RevoluteFrame& f : wheels) by_child[f.child_frame] = f;
  ASSERT_EQ(by_child.size(), 2u);
  const RevoluteFrame& left = by_child.at("av1/front_left_wheel");
  EXPECT_EQ(left.parent_frame, "av1/front_axle");
  EXPECT_EQ(left.joint, "front_left_steering");
  EXPECT_DOUBLE_EQ(left.xyz[1], 0.8);
  EXPECT_DOUBLE_EQ(by_child.at("av1/front_right_wheel").xyz[1], -0.8);
  EXPECT_DOUBLE_EQ(left.axis[2], 1.0);
  // 0.3 rad to the left: a yaw of 0.3 about z, (0, 0, sin 0.15, cos 0.15).
  const std::array<double, 4> q = left.rotationAt(0.3);
  EXPECT_NEAR(q[0], 0.0, 1e-12);
  EXPECT_NEAR(q[1], 0.0, 1e-12);
  EXPECT_NEAR(q[2], std::sin(0.15), 1e-12);
  EXPECT_NEAR(q[3], std::cos(0.15), 1e-12);
}

TEST(RevoluteFrames, TheAngleTurnsAfterTheOrigin) {
  // origin yawed 90 deg, axis x (in the joint frame): q = rot_z(90) * rot_x(a).
  const std::string path = writeUrdf("rev.urdf", R"(<?xml version="1.0"?>
<robot name="r">
  <link name="base_link"/><link name="flap"/>
  <joint name="hinge" type="revolute">
    <parent link="base_link"/><child link="flap"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/><axis xyz="2 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="0"/>
  </joint>
</robot>)");
  const std::vector<RevoluteFrame> f = loadRevoluteFrames(path, "base_link");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_DOUBLE_EQ(f[0].axis[0], 1.0);  // normalised
  const double a = 0.4, h = std::sqrt(0.5);
  const std::array<double, 4> q = f[0].rotationAt(a);
  // (0, 0, h, h) * (sin a/2, 0, 0, cos a/2)
  EXPECT_NEAR(q[0], h * std::sin(a / 2), 1e-12);
  EXPECT_NEAR(q[1], h * std::sin(a / 2), 1e-12);
  EXPECT_NEAR(q[2], h * std::cos(a / 2), 1e-12);
  EXPECT_NEAR(q[3], h * std::cos(a / 2), 1e-12);
  EXPECT_TRUE(loadStaticFrames(path, "base_link").empty());
}

TEST(StaticFrames, RotationsAndMovingJoints) {
  const std::string path = writeUrdf("frames.urdf", R"(<?xml version="1.0"?>
<robot name="r">
  <link name="base_link"/><link name="mast"/><link name="wheel"/>
  <joint name="base_to_mast" type="fixed">
    <parent link="base_link"/><child link="mast"/>
    <origin xyz="0 0 2" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="base_to_wheel" type="continuous">
    <parent link="base_link"/><child link="wheel"/><axis xyz="0 1 0"/>
  </joint>
</robot>)");
  const std::vector<StaticFrame> frames = loadStaticFrames(path, "x/base_link");
  ASSERT_EQ(frames.size(), 1u) << "the continuous joint is not static";
  EXPECT_EQ(frames[0].child_frame, "x/mast");
  EXPECT_DOUBLE_EQ(frames[0].xyz[2], 2.0);
  // Yaw 90 deg: (0, 0, sin 45, cos 45).
  EXPECT_NEAR(frames[0].quaternion[2], std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(frames[0].quaternion[3], std::sqrt(0.5), 1e-9);
}

TEST(StaticFrames, ErrorsNameTheFileAndTheProblem) {
  auto expectError = [](const std::string& path, const std::string& base, const std::string& what) {
    try {
      loadStaticFrames(path, base);
      ADD_FAILURE() << "accepted " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectError(kUrdf, "av1/chassis", "does not end in the root link's name 'base_link'");
  expectError(testing::TempDir() + "no_such.urdf", "base_link", "cannot read or parse");
  expectError(writeUrdf("bad.urdf", "<robot name=\"r\"><joint name=\"j\" type=\"fixed\"/></robot>"), "base_link",
              "cannot read or parse");
}
