#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/planning/planner.hpp"
#include "../planning_support.hpp"

using namespace coopdrive;
using namespace coopdrive::planning;

namespace {

// Closed loop with the planner's own model as the plant: apply the first
// input of each plan for one step dt (xi = dt), replan.
struct ClosedLoop {
  ClosedLoop(MovingHorizonPlanner& p, const State& x0) : planner(p), x(x0) {}
  MovingHorizonPlanner& planner;
  State x;
  double t = 0.0;
  PlanResult last;
  void run(double seconds, double v_des) {
    const auto& cfg = planner.config();
    const int steps = static_cast<int>(std::lround(seconds / cfg.ocp.step));
    for (int i = 0; i < steps; ++i) {
      last = planner.plan(t, x, v_des);
      ASSERT_EQ(last.source, PlanSource::kOptimal) << last.solve.status << " at t=" << t;
      const Input u = last.trajectory.front().u;
      auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(cfg.vehicle, z, u.data(), dz); };
      x = rk4Step<double, 5>(f, x, cfg.ocp.step);
      t += cfg.ocp.step;
    }
  }
};

double lateral(const common::ReferencePath& p, const State& x) {
  double d = 0.0;
  p.centreLine().project({x[0], x[1]}, &d);
  return d;
}

}  // namespace

TEST(Ocp, StraightRoadConvergesToDesiredSpeedOnTheCentreLine) {
  const PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("straight");
  MovingHorizonPlanner planner(cfg, road);
  ClosedLoop loop{planner, State{20.0, 0.5, 0.0, 8.0, 20.0}};
  loop.run(10.0, 12.0);
  // Stationary speed of eq. 13 + 14: minimise W_v (v - v_des)^2 - W_s v per
  // second, so v* = v_des + W_s / (2 W_v) = 12 + 0.1 / 2 = 12.05 m/s.
  const double v_star = 12.0 + cfg.ocp.w_distance / (2.0 * cfg.ocp.w_velocity);
  EXPECT_NEAR(loop.x[3], v_star, 0.05);
  EXPECT_LT(std::abs(lateral(*road, loop.x)), 0.02);  // alpha -> 0 from 0.5 m
  EXPECT_LT(std::abs(loop.x[2]), 0.01);               // heading along the road
}

TEST(Ocp, CurveR50StaysInsideBoundsWithLateralAccelerationVSquaredOverR) {
  const PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("curve_r50");
  MovingHorizonPlanner planner(cfg, road);
  // Enter the arc (it starts at s = 60 m) at 10 m/s, v_des = 10 m/s.
  ClosedLoop loop{planner, State{40.0, 0.0, 0.0, 10.0, 40.0}};
  loop.run(8.0, 10.0);  // 80 m: well inside the 157 m arc
  const double rb = road->leftBoundary(0) - 0.5 * cfg.vehicle.width - cfg.ocp.boundary_margin;
  for (const TrajectoryPoint& p : loop.last.trajectory) {
    if (p.x[4] > 60.0 + 50.0 * M_PI) break;  // leaving the arc
    EXPECT_LT(std::abs(lateral(*road, p.x)), rb) << "s=" << p.x[4];
  }
  // At the current state in the arc: a_lat = v * dpsi/dt = v^2 / R = 100 / 50 = 2 m/s^2
  // (to within the shift of the car inside the curve and the slip angle).
  double dz[5];
  const Input u = loop.last.trajectory.front().u;
  model::singleTrackDerivative(cfg.vehicle, loop.x.data(), u.data(), dz);
  const double v = loop.x[3];
  EXPECT_NEAR(v * dz[2], v * v / 50.0, 0.1);
  EXPECT_NEAR(v, 10.0, 0.2);
  EXPECT_LT(std::abs(lateral(*road, loop.x)), 0.1);
}

TEST(Ocp, WithoutTheMayerTermTheCarStopsWithItItDoesNot) {
  // Eq. 14 exists because standstill satisfies most of the cost: with
  // v_des = 0 and W_s = 0 the car stops; with W_s > 0 it keeps moving at the
  // stationary speed v* = W_s / (2 W_v) = 6 / 2 = 3 m/s.
  PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("straight");
  cfg.ocp.w_distance = 0.0;
  {
    MovingHorizonPlanner planner(cfg, road);
    ClosedLoop loop{planner, State{20.0, 0.0, 0.0, 10.0, 20.0}};
    loop.run(10.0, 0.0);
    EXPECT_LT(loop.x[3], 0.1);
  }
  cfg.ocp.w_distance = 6.0;
  {
    MovingHorizonPlanner planner(cfg, road);
    ClosedLoop loop{planner, State{20.0, 0.0, 0.0, 10.0, 20.0}};
    loop.run(10.0, 0.0);
    EXPECT_NEAR(loop.x[3], cfg.ocp.w_distance / (2.0 * cfg.ocp.w_velocity), 0.05);
  }
}

TEST(Ocp, InitialSolutionFollowsTheCentreLineWithKinematicSteering) {
  const PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("curve_r50");
  const State x0{70.0 - 10.0, 0.0, 0.0, 10.0, 60.0};
  const std::vector<double> z = initialSolution(cfg.vehicle, cfg.ocp, *road, x0, 10.0, 1.5);
  const ShootingLayout L{cfg.ocp.horizon_steps};
  // In the arc: delta_init = atan(L / R) = atan(2.7 / 50) = 0.05395 rad.
  EXPECT_NEAR(z[L.input(20)], std::atan(2.7 / 50.0), 2e-3);
  // Constant speed, s advances by v dt.
  EXPECT_NEAR(z[L.state(10) + 4], 60.0 + 10.0 * 10 * 0.1, 1e-9);
  double d = 1.0;
  road->centreLine().project({z[L.state(30)], z[L.state(30) + 1]}, &d);
  EXPECT_NEAR(d, 0.0, 1e-6);
}

TEST(Ocp, AHardStopPointIsNeverPassed) {
  // A red light's stop line 40 m ahead of a car at 10 m/s wanting 12 m/s: the
  // plan stops at it (s bound), in closed loop, without passing it.
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  State x{20.0, 0.0, 0.0, 10.0, 20.0};
  const double stop_s = 60.0;
  double max_s = 0.0;
  for (int i = 0; i < 150; ++i) {
    const PlanResult r = planner.plan(0.1 * i, x, 12.0, stop_s);
    // Optimal all the way, then held once standing at the stop point.
    ASSERT_TRUE(r.source == PlanSource::kOptimal || r.source == PlanSource::kHold) << r.solve.status;
    if (r.source == PlanSource::kHold) {
      EXPECT_LE(x[3], cfg.moving_horizon.hold_speed);
      EXPECT_GE(x[4], stop_s - cfg.moving_horizon.hold_distance - 1e-9);
    }
    for (const auto& p : r.trajectory) EXPECT_LE(p.x[4], stop_s + 1e-6);
    const Input u = r.trajectory.front().u;
    auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(cfg.vehicle, z, u.data(), dz); };
    x = rk4Step<double, 5>(f, x, cfg.ocp.step);
    max_s = std::max(max_s, x[4]);
  }
  EXPECT_LE(max_s, stop_s + 0.05);  // the plant is the model: at most the integration's slack
  EXPECT_GT(max_s, stop_s - 2.0);   // and it drives up to the line
  // With v_des = 12 m/s the Mayer term keeps pulling it against the bound, so it
  // creeps at the line (the tactical decision's stop profile sends v_des -> 0 there).
  EXPECT_LT(x[3], 0.5);
}
