#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/control/trajectory_tracker.hpp"
#include "coopdrive/model/single_track.hpp"
#include "coopdrive/planning/planner.hpp"
#include "coopdrive/sim/vehicle_plant.hpp"
#include "../planning_support.hpp"

using namespace coopdrive;
using control::ReferencePoint;

namespace {
control::TrackerParams trackerParams() {
  return control::loadTrackerParams(std::string(COOPDRIVE_CONFIG_DIR) + "/controller.yaml", test::vehicleGeometry());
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
  // delta = 0.01 (1 + 10^2 / v_ch^2) - k_lat 0.5 - k_psi 0.1; F = 300 + m k_v 1.0.
  const double understeer = 1.0 + 100.0 / (p.characteristic_speed * p.characteristic_speed);
  EXPECT_NEAR(c.steering, 0.01 * understeer - p.lateral_gain * 0.5 - p.heading_gain * 0.1, 1e-12);
  EXPECT_NEAR(c.force, 300.0 + p.mass * p.speed_gain * 1.0, 1e-9);
  // Saturation.
  const control::Command s = tracker.compute(straightAlongX(10.0, 300.0), 0.5, {5.0, -20.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(s.steering, p.max_steering);
  EXPECT_DOUBLE_EQ(s.force, p.max_force);
}

// Without a usable trajectory the node brakes with straight wheels at the
// configured deceleration of the controller's model of the car.
TEST(TrajectoryTracker, TheFallbackBrakesAtTheConfiguredDeceleration) {
  control::TrackerParams p = trackerParams();
  const control::Command c = control::TrajectoryTracker(p).fallback();
  EXPECT_DOUBLE_EQ(c.steering, 0.0);
  EXPECT_DOUBLE_EQ(c.force, -p.mass * p.fallback_deceleration);
  p.fallback_deceleration = 50.0;  // more than the actuator: held at min_force
  EXPECT_DOUBLE_EQ(control::TrajectoryTracker(p).fallback().force, p.min_force);
  p.fallback_deceleration = 0.0;
  EXPECT_THROW(control::TrajectoryTracker{p}, std::invalid_argument);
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
// closes the gap the model mismatch opens. model_yaw: planner and tracker get
// the measured course mapped into the model's yaw (model::modelYaw, as the
// nodes do), else the plant's yaw as is.
struct ClosedLoop {
  double rms_deviation = 0.0;  // [m]
  double max_lat_accel = 0.0;  // [m/s^2]
};
ClosedLoop closedLoop(const control::TrackerParams& tp, bool model_yaw, double speed) {
  const planning::PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("s_curve");
  planning::MovingHorizonPlanner planner(cfg, road);
  const control::TrajectoryTracker tracker(tp);
  sim::PlantState s0;
  s0.x = 20.0;
  s0.vx = speed;
  const auto g = test::vehicleGeometry();
  sim::VehiclePlant plant(sim::loadPlantParams(std::string(COOPDRIVE_CONFIG_DIR) + "/plant.yaml", g), s0);
  auto yaw = [&](const sim::PlantState& q) {
    return model_yaw ? model::modelYaw(g.lr, g.wheelbase(), q.psi, q.vx, q.vy, q.delta) : q.psi;
  };
  double sum = 0.0, max_lat = 0.0;
  int n = 0;
  std::vector<ReferencePoint> ref;
  for (int cycle = 0; cycle < 200; ++cycle) {  // 20 s: through both arcs
    const auto& ps = plant.state();
    const double t = plant.time();
    const planning::PlanResult r = planner.plan(t, {ps.x, ps.y, yaw(ps), plant.speed(), 0.0}, speed);
    ref.clear();
    for (const auto& p : r.trajectory) ref.push_back({p.t, p.x[0], p.x[1], p.x[2], p.x[3], p.u[0], p.u[1]});
    for (int i = 0; i < 10; ++i) {  // controller at 100 Hz
      const auto& q = plant.state();
      const control::Command c = tracker.compute(ref, plant.time(), {q.x, q.y, yaw(q), plant.speed()});
      plant.step(0.01, c.steering, c.force);
      max_lat = std::max(max_lat, std::abs(plant.acceleration()[1]));
    }
    double d = 0.0;
    road->centreLine().project({plant.state().x, plant.state().y}, &d);
    sum += d * d;
    ++n;
  }
  return {std::sqrt(sum / n), max_lat};
}

TEST(TrajectoryTracker, ClosedLoopOnTheRicherPlantStaysOnTheLane) {
  const control::TrackerParams with_feedback = trackerParams();
  control::TrackerParams feedforward_only = with_feedback;
  feedforward_only.lateral_gain = feedforward_only.heading_gain = feedforward_only.speed_gain = 0.0;
  const double rms_fb = closedLoop(with_feedback, true, 9.0).rms_deviation;
  const double rms_ff = closedLoop(feedforward_only, true, 9.0).rms_deviation;
  std::cout << "RMS deviation from the centre line: with feedback " << rms_fb << " m, feedforward only "
            << rms_ff << " m\n";
  EXPECT_LT(rms_fb, 0.1) << "feedforward only: " << rms_ff;
  EXPECT_LT(rms_fb, rms_ff);
}

// The kinematic model slips more at the centre of gravity than the plant does
// when it corners: given the plant's yaw as is, planner and tracker steer
// against the difference and the car runs outside its lane's centre. With the
// measured course mapped into the model's yaw it follows closer, at 12 m/s
// through the S-curve, without more lateral acceleration.
TEST(TrajectoryTracker, TheModelsYawFromTheMeasuredCourseFollowsTheLaneCloser) {
  const control::TrackerParams p = trackerParams();
  const ClosedLoop raw = closedLoop(p, false, 12.0), mapped = closedLoop(p, true, 12.0);
  std::cout << "12 m/s, S-curve: RMS deviation " << raw.rms_deviation << " m with the plant's yaw, "
            << mapped.rms_deviation << " m with the model's; max |a_lat| " << raw.max_lat_accel << " / "
            << mapped.max_lat_accel << " m/s^2\n";
  EXPECT_LT(mapped.rms_deviation, 0.7 * raw.rms_deviation);
  EXPECT_LE(mapped.max_lat_accel, raw.max_lat_accel * 1.02);
}

// The plant understeers (linear tyres, 80 / 90 kN/rad): the planned kinematic
// steering alone leaves the car outside the curve until the feedback has built
// up, and the correction overshoots the lateral acceleration. Scaled by the
// understeer the controller expects, it follows closer at 12 m/s through the
// S-curve with less peak lateral acceleration.
TEST(TrajectoryTracker, UndersteerFeedforwardFollowsCloserWithLessLateralAcceleration) {
  const control::TrackerParams p = trackerParams();
  control::TrackerParams neutral = p;
  neutral.characteristic_speed = 1e9;
  const ClosedLoop with = closedLoop(p, true, 12.0), without = closedLoop(neutral, true, 12.0);
  std::cout << "12 m/s, S-curve: RMS deviation " << with.rms_deviation << " m with the understeer feedforward, "
            << without.rms_deviation << " m without; max |a_lat| " << with.max_lat_accel << " / "
            << without.max_lat_accel << " m/s^2\n";
  EXPECT_LT(with.rms_deviation, 0.8 * without.rms_deviation);
  EXPECT_LT(with.max_lat_accel, without.max_lat_accel);
}

TEST(ModelYaw, MapsTheMeasuredCourseIntoTheKinematicModel) {
  const auto g = test::vehicleGeometry();
  const double delta = 0.05, psi = 0.3;
  // No side slip measured: the model's course psi - beta(delta) equals psi.
  const double m = model::modelYaw(g.lr, g.wheelbase(), psi, 10.0, 0.0, delta);
  EXPECT_NEAR(m + std::atan(g.lr / g.wheelbase() * std::tan(delta)), psi, 1e-12);
  // A measured slip v_y / v_x turns the course, and the model's yaw with it.
  const double m2 = model::modelYaw(g.lr, g.wheelbase(), psi, 10.0, 0.2, delta);
  EXPECT_NEAR(m2 - m, std::atan(0.02), 1e-12);
  // Too slow to measure a course: the yaw is the course.
  EXPECT_NEAR(model::modelYaw(g.lr, g.wheelbase(), psi, 0.1, 0.05, delta),
              psi - std::atan(g.lr / g.wheelbase() * std::tan(delta)), 1e-12);
}
