#include <gtest/gtest.h>

#include <string>

#include <iterator>

#include <fstream>

#include <cmath>

#include "coopdrive/model/single_track.hpp"
#include "coopdrive/planning/ocp.hpp"
#include "coopdrive/planning/rk4.hpp"
#include "../planning_support.hpp"

using namespace coopdrive;

TEST(SingleTrack, SteadyStateCorneringRadius) {
  const model::VehicleParams vp = test::plannerConfig().vehicle;
  const double delta = 0.1, v = 2.0;  // low speed: kinematic regime
  // Hold speed: F_D = F_L(v).
  const planning::Input u{delta, model::resistance(vp, v)};
  planning::State x{0, 0, 0, v, 0};
  auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(vp, z, u.data(), dz); };
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (int i = 0; i < 10000; ++i) {  // 100 s at 10 ms: 200 m, more than one circle (169 m)
    x = planning::rk4Step<double, 5>(f, x, 0.01);
    min_x = std::min(min_x, x[0]); max_x = std::max(max_x, x[0]);
    min_y = std::min(min_y, x[1]); max_y = std::max(max_y, x[1]);
  }
  EXPECT_NEAR(x[3], v, 1e-9);  // speed held exactly
  // The centre of gravity runs on a circle of radius sqrt(R^2 + l_r^2), where
  // R = wheelbase / tan(delta) = 2.7 / tan(0.1) = 26.91 m is the rear axle's.
  const double R = vp.wheelbase() / std::tan(delta);
  const double r_cg = std::hypot(R, vp.lr);
  EXPECT_NEAR(0.5 * (max_x - min_x), r_cg, 1e-3);
  EXPECT_NEAR(0.5 * (max_y - min_y), r_cg, 1e-3);
  // Yaw rate v / r_cg, i.e. the rear axle radius is wheelbase / tan(delta).
  double dz[5];
  model::singleTrackDerivative(vp, x.data(), u.data(), dz);
  EXPECT_NEAR(v / dz[2], r_cg, 1e-9);
  EXPECT_NEAR(std::sqrt(r_cg * r_cg - vp.lr * vp.lr), R, 1e-9);
}

TEST(SingleTrack, CourseAngleFollowsSideSlipSign) {
  const model::VehicleParams vp = test::plannerConfig().vehicle;
  // Steering left: the centre of gravity moves left of the heading, so with
  // eq. 11's psi - beta, beta < 0 and dy/dt > 0 at psi = 0.
  const double x[5] = {0, 0, 0, 10, 0}, u[2] = {0.2, 0};
  double dz[5];
  model::singleTrackDerivative(vp, x, u, dz);
  EXPECT_LT(model::sideSlip(vp, 0.2), 0.0);
  EXPECT_GT(dz[1], 0.0);
  EXPECT_GT(dz[2], 0.0);
  // tan(course) = l_r / L tan(delta).
  EXPECT_NEAR(dz[1] / dz[0], vp.lr / vp.wheelbase() * std::tan(0.2), 1e-12);
}

TEST(SingleTrack, ResistanceDeceleratesCoasting) {
  const model::VehicleParams vp = test::plannerConfig().vehicle;
  const double x[5] = {0, 0, 0, 20, 0}, u[2] = {0, 0};
  double dz[5];
  model::singleTrackDerivative(vp, x, u, dz);
  // F_L = c_r m g + 0.5 rho cwA v^2 = 0.012*1500*9.81 + 0.5*1.2*0.7*400 = 176.58 + 168 N.
  EXPECT_NEAR(-dz[3] * vp.mass, 176.58 + 168.0, 1e-9);
}

TEST(VehicleParams, ValidateNamesTheField) {
  model::VehicleParams vp = test::plannerConfig().vehicle;
  EXPECT_NO_THROW(vp.validate());
  vp.lr = -1.0;
  try {
    vp.validate();
    FAIL() << "expected throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lr"), std::string::npos) << e.what();
  }
  vp = test::plannerConfig().vehicle;
  vp.mass = NAN;
  EXPECT_THROW(vp.validate(), std::invalid_argument);
}

TEST(VehicleGeometry, FromTheUrdf) {
  const model::VehicleGeometry g = test::vehicleGeometry();
  // urdf/vehicle.urdf: axles at +1.2 / -1.5 m, wheels at +-0.8 m, body 4.6 x 1.8 m
  // whose centre is 0.1 m behind the CoG: front bumper 2.3 - 0.1 = 2.2 m ahead.
  EXPECT_DOUBLE_EQ(g.lf, 1.2);
  EXPECT_DOUBLE_EQ(g.lr, 1.5);
  EXPECT_DOUBLE_EQ(g.wheelbase(), 2.7);
  EXPECT_DOUBLE_EQ(g.track, 1.6);
  EXPECT_DOUBLE_EQ(g.length, 4.6);
  EXPECT_DOUBLE_EQ(g.width, 1.8);
  EXPECT_DOUBLE_EQ(g.front_offset, 2.2);
  // The steering joints' <limit>: +-0.5 rad, 0.5 rad/s.
  EXPECT_DOUBLE_EQ(g.max_steering, 0.5);
  EXPECT_DOUBLE_EQ(g.max_steering_rate, 0.5);
  const planning::PlannerConfig c = test::plannerConfig();
  EXPECT_DOUBLE_EQ(c.vehicle.lf, g.lf);  // the planner's only source
  EXPECT_DOUBLE_EQ(c.ocp.max_steering, g.max_steering);  // eq. 6's bound: the URDF's, nowhere else
  EXPECT_THROW(model::loadVehicleGeometry("/nonexistent.urdf"), std::runtime_error);
}

// The steering limit is read from the URDF's steering joints and nothing else: a joint that
// does not steer, an asymmetric or missing limit, or two wheels that disagree is refused with
// the file and the joint named.
TEST(VehicleGeometry, SteeringLimitsComeFromTheSteeringJoints) {
  std::ifstream in(std::string(COOPDRIVE_URDF_DIR) + "/vehicle.urdf");
  const std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(urdf.find("front_left_steering"), std::string::npos);
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to, int nth = 0) {
    std::string t = urdf;
    std::size_t at = t.find(from);
    for (int i = 0; i < nth && at != std::string::npos; ++i) at = t.find(from, at + 1);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << t;
    return path;
  };
  auto expectError = [](const std::string& path, const std::string& what) {
    try {
      model::loadVehicleGeometry(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  // A tighter limit is read as it stands, on both wheels alike.
  const std::string tight = variant("steer_tight.urdf", R"(lower="-0.5" upper="0.5" velocity="0.5")",
                                    R"(lower="-0.4" upper="0.4" velocity="0.3")");
  const std::string tight2 = variant("steer_tight2.urdf", R"(lower="-0.5" upper="0.5" velocity="0.5")",
                                     R"(lower="-0.4" upper="0.4" velocity="0.3")", 1);
  expectError(tight, "different limits");  // only the left one changed
  {
    std::ifstream a(tight);
    const std::string t((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
    std::string both = t;
    const std::string from = R"(lower="-0.5" upper="0.5" velocity="0.5")";
    both.replace(both.find(from), from.size(), R"(lower="-0.4" upper="0.4" velocity="0.3")");
    const std::string path = ::testing::TempDir() + "steer_both.urdf";
    std::ofstream(path) << both;
    const model::VehicleGeometry g = model::loadVehicleGeometry(path);
    EXPECT_DOUBLE_EQ(g.max_steering, 0.4);
    EXPECT_DOUBLE_EQ(g.max_steering_rate, 0.3);
  }
  expectError(tight2, "different limits");
  expectError(variant("steer_fixed.urdf", R"(name="front_right_steering" type="revolute")",
                      R"(name="front_right_steering" type="fixed")"),
              "'front_right_steering' must be revolute about z");
  expectError(variant("steer_axis.urdf", R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 1 0"/>)"),
              "'front_left_steering' must be revolute about z");
  expectError(variant("steer_asym.urdf", R"(lower="-0.5" upper="0.5")", R"(lower="-0.3" upper="0.5")"),
              "'front_left_steering' needs <limit");
  // urdfdom itself refuses a revolute joint without a <limit>.
  expectError(variant("steer_nolimit.urdf", R"(<limit lower="-0.5" upper="0.5" velocity="0.5" effort="0"/>)", ""),
              "cannot parse URDF");
  expectError(variant("steer_norate.urdf", R"(velocity="0.5")", R"(velocity="0")"), "'front_left_steering' needs <limit");
  expectError(variant("steer_missing.urdf", R"(name="front_left_steering")", R"(name="front_left_hinge")"),
              "has no joint 'front_left_steering'");
}
