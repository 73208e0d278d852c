#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/control/trajectory_tracker.hpp"
#include "coopdrive/planning/planner.hpp"
#include "coopdrive/sim/vehicle_plant.hpp"
#include "../planning_support.hpp"

using namespace coopdrive;
using control::ReferencePoint;

namespace {
control::TrackerParams trackerParams() {
  return control::loadTrackerParams(std::string(COOPDRIVE_CONFIG_DIR) + "/controller.yaml");
}
std::vector<ReferencePoint> straightAlongX(double v, double force) {
  std::vector<ReferencePoint> tr;
  for (int k = 0; k <= 10; ++k) tr.push_back({0.1 * k, v * 0.1 * k, 0.0, 0.0, v, 0.01, force});
  return tr;
}
}  // namespace

TEST(TrajectoryTracker, FeedbackActsOnLateralHeadingAndSpeedError) {
  const control::TrackerParams p = trackerParams();
  const control::TrajectoryTracker tracker(p);
  // At t = 0.5 the reference is at x = 5, yaw 0, 10 m/s; the car 0.5 m left,
  // yawed 0.1 rad left, at 9 m/s.
  const control::Command c = tracker.compute(straightAlongX(10.0, 300.0), 0.5, {5.0, 0.5, 0.1, 9.0});
  EXPECT_NEAR(c.lateral_error, 0.5, 1e-12);
  EXPECT_NEAR(c.heading_error, 0.1, 1e-12);
  EXPECT_NEAR(c.speed_error, 1.0, 1e-12);
  // delta = 0.01 - 0.3 * 0.5 - 1.0 * 0.1 = -0.24 rad; F = 300 + 1500 * 1.0 * 1 = 1800 N.
  EXPECT_NEAR(c.steering, 0.01 - p.lateral_gain * 0.5 - p.heading_gain * 0.1, 1e-12);
  EXPECT_NEAR(c.force, 300.0 + p.mass * p.speed_gain * 1.0, 1e-9);
  // Saturation.
  const control::Command s = tracker.compute(straightAlongX(10.0, 300.0), 0.5, {5.0, -20.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(s.steering, p.max_steering);
  EXPECT_DOUBLE_EQ(s.force, p.max_force);
}

TEST(TrajectoryTracker, RejectsBadTrajectories) {
  const control::TrajectoryTracker tracker(trackerParams());
  auto tr = straightAlongX(10.0, 0.0);
  EXPECT_THROW(tracker.compute({tr[0]}, 0.0, {}), std::invalid_argument);
  tr[3].x = NAN;
  EXPECT_THROW(tracker.compute(tr, 0.0, {}), std::invalid_argument);
  tr = straightAlongX(10.0, 0.0);
  tr[4].t = tr[3].t;
  EXPECT_THROW(tracker.compute(tr, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(tracker.compute(straightAlongX(10.0, 0.0), NAN, {}), std::invalid_argument);
}

// Planner (single-track model, eq. 11) -> tracker -> plant (linear tyres,
// actuator lags, other mass and resistance) on the S-curve: the feedback
// closes the gap the model mismatch opens.
double closedLoopRmsDeviation(const control::TrackerParams& tp) {
  const planning::PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("s_curve");
  planning::MovingHorizonPlanner planner(cfg, road);
  const control::TrajectoryTracker tracker(tp);
  sim::PlantState s0;
  s0.x = 20.0;
  s0.vx = 9.0;
  const auto g = test::vehicleGeometry();
  sim::VehiclePlant plant(sim::loadPlantParams(std::string(COOPDRIVE_CONFIG_DIR) + "/plant.yaml", g.lf, g.lr), s0);
  double sum = 0.0;
  int n = 0;
  std::vector<ReferencePoint> ref;
  for (int cycle = 0; cycle < 200; ++cycle) {  // 20 s: through both arcs
    const auto& ps = plant.state();
    const double t = plant.time();
    const planning::PlanResult r = planner.plan(t, {ps.x, ps.y, ps.psi, plant.speed(), 0.0}, 9.0);
    ref.clear();
    for (const auto& p : r.trajectory) ref.push_back({p.t, p.x[0], p.x[1], p.x[2], p.x[3], p.u[0], p.u[1]});
    for (int i = 0; i < 10; ++i) {  // controller at 100 Hz
      const auto& q = plant.state();
      const control::Command c = tracker.compute(ref, plant.time(), {q.x, q.y, q.psi, plant.speed()});
      plant.step(0.01, c.steering, c.force);
    }
    double d = 0.0;
    road->centreLine().project({plant.state().x, plant.state().y}, &d);
    sum += d * d;
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(TrajectoryTracker, ClosedLoopOnTheRicherPlantStaysOnTheLane) {
  const control::TrackerParams with_feedback = trackerParams();
  control::TrackerParams feedforward_only = with_feedback;
  feedforward_only.lateral_gain = feedforward_only.heading_gain = feedforward_only.speed_gain = 0.0;
  const double rms_fb = closedLoopRmsDeviation(with_feedback);
  const double rms_ff = closedLoopRmsDeviation(feedforward_only);
  std::cout << "RMS deviation from the centre line: with feedback " << rms_fb << " m, feedforward only "
            << rms_ff << " m\n";
  EXPECT_LT(rms_fb, 0.1) << "feedforward only: " << rms_ff;
  EXPECT_LT(rms_fb, rms_ff);
}
