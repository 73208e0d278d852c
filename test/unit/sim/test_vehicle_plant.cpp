#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/sim/vehicle_plant.hpp"
#include "../test_support.hpp"

using namespace coopdrive::sim;

namespace {
PlantParams params() {
  const auto g = coopdrive::test::vehicleGeometry();
  return loadPlantParams(std::string(COOPDRIVE_CONFIG_DIR) + "/plant.yaml", g);
}
double resistance(const PlantParams& p, double v) {
  return p.rolling * p.mass * p.gravity + 0.5 * p.air_density * p.drag_area * v * v;
}
}  // namespace

TEST(VehiclePlant, SteeringActuatorIsAFirstOrderLag) {
  const PlantParams p = params();
  PlantState s0;
  s0.vx = 10.0;
  VehiclePlant plant(p, s0);
  // After one time constant of a step command: 1 - 1/e = 63.2 % of it.
  plant.step(p.steering_lag, 0.05, resistance(p, 10.0));
  EXPECT_NEAR(plant.state().delta, 0.05 * (1.0 - std::exp(-1.0)), 1e-6);
  // Saturation: a command beyond max_steering settles at max_steering.
  for (int i = 0; i < 30; ++i) plant.step(0.1, 2.0, resistance(p, plant.state().vx));
  EXPECT_NEAR(plant.state().delta, p.max_steering, 1e-4);
}

TEST(VehiclePlant, SteadyStateYawRateShowsTheUndersteerGradient) {
  // Linear single track: r = v delta / (L + K v^2) with
  // K = m / L (l_r / C_f - l_f / C_r) = 1550 / 2.7 (1.5 / 80000 - 1.2 / 90000) = 3.11e-3 s^2/m.
  const PlantParams p = params();
  const double L = p.lf + p.lr, v = 15.0, delta = 0.02;
  const double K = p.mass / L * (p.lr / p.cornering_front - p.lf / p.cornering_rear);
  PlantState s0;
  s0.vx = v;
  s0.delta = delta;
  VehiclePlant plant(p, s0);
  for (int i = 0; i < 100; ++i) {
    // Hold the speed: drive force balances resistance and the tyres' drag.
    plant.step(0.1, delta, resistance(p, plant.state().vx) + 40.0 * (v - plant.state().vx) * p.mass / 10.0);
  }
  EXPECT_NEAR(plant.state().vx, v, 0.05);
  const double expected = v * delta / (L + K * v * v);  // 0.0962 rad/s
  EXPECT_NEAR(plant.state().yaw_rate, expected, 0.02 * expected);
  // It differs from the kinematic (planner) model's v tan(delta) / L = 0.111 rad/s.
  EXPECT_LT(plant.state().yaw_rate, 0.95 * v * std::tan(delta) / L);
}

TEST(VehiclePlant, LowSpeedCorneringIsKinematic) {
  const PlantParams p = params();
  const double L = p.lf + p.lr, delta = 0.1, v = 0.8;  // below kinematic_speed / 2
  PlantState s0;
  s0.vx = v;
  s0.delta = delta;
  VehiclePlant plant(p, s0);
  for (int i = 0; i < 50; ++i) plant.step(0.1, delta, resistance(p, plant.state().vx));
  // Rear-axle radius L / tan(delta): yaw rate v_x tan(delta) / L.
  EXPECT_NEAR(plant.state().yaw_rate, plant.state().vx * std::tan(delta) / L, 1e-3);
}

TEST(VehiclePlant, CoastingDeceleratesByResistanceAndBrakingHolds) {
  const PlantParams p = params();
  PlantState s0;
  s0.vx = 20.0;
  VehiclePlant plant(p, s0);
  const auto a = plant.acceleration();
  EXPECT_NEAR(-a[0], resistance(p, 20.0) / p.mass, 1e-9);
  // Full braking from 20 m/s: stops and stays at v = 0 (no rolling back).
  for (int i = 0; i < 100; ++i) plant.step(0.1, 0.0, -8000.0);
  EXPECT_DOUBLE_EQ(plant.state().vx, 0.0);
  const double x = plant.state().x;
  plant.step(1.0, 0.0, -8000.0);
  EXPECT_DOUBLE_EQ(plant.state().x, x);
}

TEST(VehiclePlant, RejectsBadInput) {
  PlantParams p = params();
  EXPECT_THROW(VehiclePlant(p, PlantState{NAN, 0, 0, 0, 0, 0, 0, 0}), std::invalid_argument);
  VehiclePlant plant(p, PlantState{});
  EXPECT_THROW(plant.step(0.1, NAN, 0.0), std::invalid_argument);
  EXPECT_THROW(plant.step(-0.1, 0.0, 0.0), std::invalid_argument);
  p.cornering_rear = 0.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cornering_rear"), std::string::npos);
  }
}

// An AV that enters the world later (scenario.yaml depart) starts its plant at
// that time: the clock starts there, the motion is the same as from t = 0.
TEST(VehiclePlant, APlantStartedLaterKeepsItsOwnClockAndTheSameMotion) {
  const PlantParams p = params();
  PlantState s0;
  s0.vx = 8.0;
  VehiclePlant early(p, s0), late(p, s0, 13.4);
  EXPECT_DOUBLE_EQ(late.time(), 13.4);
  for (int i = 0; i < 20; ++i) {
    early.step(0.1, 0.02, 800.0);
    late.step(0.1, 0.02, 800.0);
  }
  EXPECT_NEAR(late.time(), 13.4 + 2.0, 1e-9);
  EXPECT_NEAR(late.state().x, early.state().x, 1e-9);
  EXPECT_NEAR(late.state().y, early.state().y, 1e-9);
  EXPECT_NEAR(late.state().vx, early.state().vx, 1e-9);
  EXPECT_THROW(VehiclePlant(p, s0, NAN), std::invalid_argument);
}

// A car standing with its wheels turned (stopped on a tight curve) drives off when driven: the
// tyre model's lateral force does not hold it back below kinematic_speed, where the car rolls as
// the kinematic bicycle. Before, alpha_f = delta at standstill gave Fyf sin(delta) ~ C_f delta^2
// (here 80000 * 0.36^2 = 10 kN) against the drive force, and the car never moved again
// (maps/doerpfeldstr, a 7 m radius).
TEST(VehiclePlant, AStandingCarWithItsWheelsTurnedDrivesOff) {
  PlantParams p = params();
  p.max_steering = 0.5;  // this test's own limit: the turned wheels are its point
  PlantState s0;
  s0.delta = 0.36;  // [rad] atan(L kappa) on kappa = 0.14 1/m
  VehiclePlant plant(p, s0);
  const double force = 2000.0;  // [N] ~1.3 m/s^2 net of rolling resistance
  for (int i = 0; i < 20; ++i) plant.step(0.1, 0.36, force);  // the force lag builds it up in ~1 s
  EXPECT_GT(plant.state().vx, 0.8);
  // Kinematic at low speed: the path's curvature is tan(delta) / L, so the heading turned by
  // about the distance driven times it (within the lag of the blend).
  const double driven = std::hypot(plant.state().x, plant.state().y);
  EXPECT_GT(driven, 0.5);
  EXPECT_NEAR(plant.state().psi / driven, std::tan(0.36) / (p.lf + p.lr), 0.05);
}
