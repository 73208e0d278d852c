#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "coopdrive/planning/planner.hpp"
#include "../planning_support.hpp"

using namespace coopdrive;
using namespace coopdrive::planning;

namespace {
State step(const PlannerConfig& cfg, const State& x, const Input& u) {
  auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(cfg.vehicle, z, u.data(), dz); };
  return rk4Step<double, 5>(f, x, cfg.ocp.step);
}
}  // namespace

TEST(MovingHorizon, WarmStartNeedsFewerIterationsThanColdStart) {
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("s_curve"));
  State x{50.0, 0.2, 0.0, 11.0, 50.0};
  const PlanResult cold = planner.plan(0.0, x, 12.0);
  ASSERT_EQ(cold.source, PlanSource::kOptimal);
  EXPECT_FALSE(cold.warm_started);
  x = step(cfg, x, cold.trajectory.front().u);
  const PlanResult warm = planner.plan(cfg.ocp.step, x, 12.0);
  ASSERT_EQ(warm.source, PlanSource::kOptimal);
  EXPECT_TRUE(warm.warm_started);
  EXPECT_LT(warm.solve.iterations, cold.solve.iterations)
      << "warm " << warm.solve.iterations << " cold " << cold.solve.iterations;
  // Warm and cold starts of the very same OCP reach the same optimum.
  MovingHorizonPlanner again(cfg, test::road("s_curve"));
  again.plan(0.0, State{50.0, 0.2, 0.0, 11.0, 50.0}, 12.0);
  const PreparedOcp p = again.prepare(cfg.ocp.step, x, 12.0);
  ASSERT_TRUE(p.warm);
  const SolveOutcome w = again.solver().solve(again.path().centreLine(), p.instance, p.start, &p.duals);
  const std::vector<double> cold_start = initialSolution(cfg.vehicle, cfg.ocp, again.path(), p.instance.initial_state, 12.0, 1.5);
  const SolveOutcome c = again.solver().solve(again.path().centreLine(), p.instance, cold_start, nullptr);
  ASSERT_TRUE(w.success && c.success);
  EXPECT_NEAR(w.objective, c.objective, 1e-6 * std::abs(c.objective));
  EXPECT_LT(w.iterations, c.iterations);
}

TEST(MovingHorizon, FailedSolveWithoutHistoryBrakesAlongTheCentreLine) {
  const PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("curve_r50");
  MovingHorizonPlanner planner(cfg, road);
  planner.solver().setCpuBudget(1e-9);  // forced overrun
  const PlanResult r = planner.plan(0.0, State{50.0, 0.0, 0.0, 12.0, 50.0}, 12.0);
  EXPECT_FALSE(r.solve.success);
  ASSERT_EQ(r.source, PlanSource::kBraking);
  ASSERT_EQ(r.trajectory.size(), static_cast<std::size_t>(cfg.ocp.horizon_steps + 1));
  // 3 m/s^2 from 12 m/s: 0.3 m/s per 0.1 s step, standstill after 4 s (k = 40).
  EXPECT_NEAR(r.trajectory[10].x[3], 12.0 - 3.0, 1e-9);
  EXPECT_NEAR(r.trajectory[40].x[3], 0.0, 1e-9);
  EXPECT_NEAR(r.trajectory.back().x[3], 0.0, 1e-12);
  // Stopping distance v^2 / (2 a) = 144 / 6 = 24 m.
  EXPECT_NEAR(r.trajectory.back().x[4] - 50.0, 24.0, 1e-6);
  for (const auto& p : r.trajectory) {
    double d = 1.0;
    road->centreLine().project({p.x[0], p.x[1]}, &d);
    EXPECT_NEAR(d, 0.0, 1e-6);
  }
}

TEST(MovingHorizon, FailedSolveReusesTheShiftedPreviousTrajectoryWhileValid) {
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("curve_r50"));
  State x{50.0, 0.0, 0.0, 12.0, 50.0};
  const PlanResult ok = planner.plan(0.0, x, 12.0);
  ASSERT_EQ(ok.source, PlanSource::kOptimal);
  x = step(cfg, x, ok.trajectory.front().u);
  planner.solver().setCpuBudget(1e-9);
  const PlanResult r = planner.plan(cfg.ocp.step, x, 12.0);
  ASSERT_EQ(r.source, PlanSource::kShiftedPrevious);
  // The previous plan from its second point on: N points, starting at t = dt.
  ASSERT_EQ(r.trajectory.size(), ok.trajectory.size() - 1);
  EXPECT_DOUBLE_EQ(r.trajectory.front().t, ok.trajectory[1].t);
  EXPECT_DOUBLE_EQ(r.trajectory.front().x[4], ok.trajectory[1].x[4]);
  // Past the validity window (1 s) it brakes instead.
  const PlanResult late = planner.plan(cfg.moving_horizon.fallback_validity + 0.5, x, 12.0);
  EXPECT_EQ(late.source, PlanSource::kBraking);
}

TEST(MovingHorizon, RejectsNonFiniteInput) {
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  EXPECT_THROW(planner.plan(0.0, State{NAN, 0, 0, 10, 0}, 10.0), std::invalid_argument);
  EXPECT_THROW(planner.plan(0.0, State{0, 0, 0, 10, 0}, NAN), std::invalid_argument);
  EXPECT_THROW(planner.plan(0.0, State{0, 0, 0, 10, 0}, -1.0), std::invalid_argument);
}

TEST(MovingHorizon, LbfgsIsSelectableAndReachesTheSameOptimum) {
  PlannerConfig cfg = test::behaviourConfig();
  cfg.solver.backend = SolverBackend::kIpopt;  // L-BFGS is an Ipopt option
  cfg.ocp.horizon_steps = 10;  // L-BFGS converges slowly: a short horizon keeps the test quick
  const State x{50.0, 0.2, 0.0, 11.0, 50.0};
  MovingHorizonPlanner exact(cfg, test::road("s_curve"));
  const PlanResult a = exact.plan(0.0, x, 12.0);
  cfg.solver.exact_hessian = false;
  cfg.solver.max_iterations = 3000;
  cfg.solver.tolerance = 1e-4;  // quasi-Newton converges linearly: a looser stop, compared below at 1e-3
  cfg.solver.cpu_budget = 10.0;
  MovingHorizonPlanner lbfgs(cfg, test::road("s_curve"));
  const PlanResult b = lbfgs.plan(0.0, x, 12.0);
  ASSERT_EQ(a.source, PlanSource::kOptimal);
  ASSERT_EQ(b.source, PlanSource::kOptimal) << b.solve.status;
  EXPECT_NEAR(a.solve.objective, b.solve.objective, 1e-3 * std::abs(a.solve.objective));
  EXPECT_GT(b.solve.iterations, a.solve.iterations);
}

TEST(MovingHorizon, HandsOutTheExecutedPortion) {
  PlannerConfig cfg = test::behaviourConfig();
  cfg.moving_horizon.executed_portion = 0.3;  // xi = 3 dt: 4 points, 3 inputs to apply
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  const PlanResult r = planner.plan(2.0, State{20.0, 0.0, 0.0, 10.0, 20.0}, 12.0);
  ASSERT_EQ(r.source, PlanSource::kOptimal);
  ASSERT_EQ(r.executed.size(), 4u);
  EXPECT_DOUBLE_EQ(r.executed.back().t, 2.3);
  for (std::size_t i = 0; i < r.executed.size(); ++i) EXPECT_EQ(r.executed[i].u, r.trajectory[i].u);
  cfg.moving_horizon.executed_portion = 0.25;  // not a multiple of dt
  EXPECT_THROW(MovingHorizonPlanner(cfg, test::road("straight")), std::invalid_argument);
}

TEST(MovingHorizon, TheBudgetIsPerSolveNotCumulative) {
  // Regression: Ipopt 3.11's max_cpu_time counts across ReOptimizeTNLP calls,
  // which made every warm solve fail once the cycles together had used one
  // budget. 300 cycles of a few ms each use far more than 0.5 s in total,
  // while no single solve comes near it.
  PlannerConfig cfg = test::plannerConfig();
  cfg.solver.cpu_budget = 0.5;
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  State x{20.0, 0.0, 0.0, 10.0, 20.0};
  int optimal = 0;
  for (int i = 0; i < 300; ++i) {
    const PlanResult r = planner.plan(i * cfg.ocp.step, x, 12.0);
    optimal += r.source == PlanSource::kOptimal;
    auto f = [&](const double* z, double* dz) {
      model::singleTrackDerivative(cfg.vehicle, z, r.trajectory.front().u.data(), dz);
    };
    x = rk4Step<double, 5>(f, x, cfg.ocp.step);
  }
  EXPECT_EQ(optimal, 300);
}

namespace {
/// A straight lane parallel to demo_roads/straight, `offset` metres to its left.
std::shared_ptr<const common::ReferencePath> parallelLane(double offset) {
  std::vector<double> xs, ys;
  for (double x = 0.0; x <= 600.0; x += 2.5) {
    xs.push_back(x);
    ys.push_back(offset);
  }
  return std::make_shared<const common::ReferencePath>(common::ArcLengthSpline(xs, ys), std::vector<double>{0.0, 600.0},
                                                       std::vector<double>{1.75, 1.75}, std::vector<double>{1.75, 1.75},
                                                       std::vector<double>{13.89, 13.89});
}
}  // namespace

TEST(MovingHorizon, ALaneChangeFollowsTheTransitionPathOntoTheTargetLane) {
  // D3.3 3.1.3.1: the lane change reformulates the OCP: the reference becomes
  // a transition from where the car is onto the target lane's centre line
  // (48 m at 12 m/s), with the boundaries widened by the lane being left.
  // Closed loop on the planner's model; the switch at t = 1 s.
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  const auto target = parallelLane(3.5);
  State x{50.0, 0.0, 0.0, 12.0, 50.0};
  double max_lat_acc = 0.0, max_y = 0.0, t_in_lane = -1.0;
  int optimal = 0, cycles = 0;
  for (double t = 0.0; t < 10.0; t += cfg.ocp.step, ++cycles) {
    if (cycles == 10) {
      const auto transition = std::make_shared<const common::ReferencePath>(
          common::lateralTransition(*target, x[model::kX], x[model::kY] - 3.5, 48.0, 2.0));
      // Widened: at the car the corridor spans both lanes, at the end as well.
      EXPECT_NEAR(transition->rightBoundary(x[model::kX]), 1.75, 0.05);
      EXPECT_NEAR(transition->leftBoundary(x[model::kX]), 1.75 + 3.5, 0.05);
      EXPECT_NEAR(transition->rightBoundary(x[model::kX] + 60.0), 1.75 + 3.5, 0.05);
      planner.setReferencePath(transition);
      const PreparedOcp p = planner.prepare(t, x, 12.0);
      EXPECT_TRUE(p.warm);  // the previous solution, re-projected onto the new path
      EXPECT_NEAR(p.instance.initial_state[model::kS], x[model::kX], 0.05);
    }
    if (cycles == 70) planner.setReferencePath(target);  // done: the lane's own path and boundaries
    const PlanResult r = planner.plan(t, x, 12.0);
    optimal += r.source == PlanSource::kOptimal;
    const State prev = x;
    x = step(cfg, x, r.trajectory.front().u);
    const double yaw_rate = std::remainder(x[model::kPsi] - prev[model::kPsi], 2 * M_PI) / cfg.ocp.step;
    max_lat_acc = std::max(max_lat_acc, std::abs(yaw_rate * x[model::kV]));
    max_y = std::max(max_y, x[model::kY]);
    if (t_in_lane < 0.0 && std::abs(x[model::kY] - 3.5) < 0.2) t_in_lane = t;
  }
  EXPECT_EQ(optimal, cycles);
  ASSERT_GT(t_in_lane, 0.0) << "never reached the target lane";
  EXPECT_LT(t_in_lane - 1.0, 5.0);   // 4 s of transition, within 1 s more
  EXPECT_GT(t_in_lane - 1.0, 2.5);   // it is not a jump onto the new centre line
  EXPECT_LT(max_y, 3.5 + 0.15);      // no overshoot into the next lane
  EXPECT_NEAR(x[model::kY], 3.5, 0.1);
  // 5.77 * 3.5 * (12 / 48)^2 = 1.26 m/s^2 on the path; the D3.3 comfort limit is 2.
  EXPECT_LT(max_lat_acc, 2.0);
  std::printf("lane change: in lane %.1f s after the switch, max |a_lat| %.2f m/s^2, max y %.2f m\n", t_in_lane - 1.0,
              max_lat_acc, max_y);
  EXPECT_THROW(planner.setReferencePath(nullptr), std::invalid_argument);
  EXPECT_THROW(common::lateralTransition(*target, 0.0, std::nan(""), 48.0, 2.0), std::invalid_argument);
  EXPECT_THROW(common::lateralTransition(*target, 0.0, 1.0, 0.0, 2.0), std::invalid_argument);
}

TEST(MovingHorizon, StandingAtAStopPointIsHeldWithoutFallbackAndStartsCleanly) {
  // Issue #8: at a red light the OCP at v ~ 0 against s <= stop_s failed into
  // shifted_previous / braking cycles and took 25-70 ms. Closed loop on the
  // planner's own model: approach a stop point at 8 m/s, stand, then go.
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  State x{100.0, 0.0, 0.0, 8.0, 100.0};
  const double stop_s = 130.0;
  int holds = 0, fallbacks = 0;
  double t = 0.0;
  for (int k = 0; k < 150; ++k, t += cfg.ocp.step) {  // 15 s toward the stop point
    const double vdes = std::min(8.0, std::sqrt(2.0 * 2.0 * std::max(0.0, stop_s - x[4])));
    const PlanResult r = planner.plan(t, x, vdes, stop_s);
    holds += r.source == PlanSource::kHold;
    fallbacks += r.source == PlanSource::kShiftedPrevious || r.source == PlanSource::kBraking;
    x = step(cfg, x, r.trajectory.front().u);
    x[3] = std::max(0.0, x[3]);
  }
  EXPECT_EQ(fallbacks, 0);
  EXPECT_GT(holds, 30);                 // it stood, held
  EXPECT_LE(x[4], stop_s + 0.05);       // before the stop point
  EXPECT_GT(x[4], stop_s - 1.0);        // and close to it
  EXPECT_LT(x[3], cfg.moving_horizon.hold_speed);
  // The hold keeps the car where it is.
  const PlanResult h = planner.plan(t, x, 0.0, stop_s);
  ASSERT_EQ(h.source, PlanSource::kHold);
  EXPECT_NEAR(h.trajectory.back().x[4], x[4], 0.01);
  EXPECT_NEAR(h.trajectory.back().x[3], 0.0, 1e-12);
  // Green: v_des up, no stop point -> an optimal plan from standstill at once, cold from 3.1.1.
  x[3] = 0.0;
  for (int k = 0; k < 30; ++k, t += cfg.ocp.step) {
    const PlanResult r = planner.plan(t, x, 13.89, std::numeric_limits<double>::infinity());
    ASSERT_EQ(r.source, PlanSource::kOptimal) << "k = " << k << ": " << r.solve.status;
    x = step(cfg, x, r.trajectory.front().u);
  }
  EXPECT_GT(x[3], 2.0);  // it drove off
}

// A stop point that appears inside the stopping distance (an object cutting into the
// path) used to make the OCP infeasible: the planner fell back to the shifted previous
// plan, which drives on toward the old stop (red_light seed 4: 7 such cycles). Now the
// stop moves to the nearest reachable point, the OCP brakes at its limit, and the cycle
// says it braked for safety. Closed loop on the planner's own model until standstill.
TEST(MovingHorizon, AStopPointInsideTheStoppingDistanceBrakesAtTheLimit) {
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  State x{100.0, 0.0, 0.0, 10.0, 100.0};
  const PlanResult before = planner.plan(0.0, x, 10.0);  // driving on, then the stop point appears
  ASSERT_EQ(before.source, PlanSource::kOptimal);
  EXPECT_FALSE(before.safety_braking);
  x = step(cfg, x, before.trajectory.front().u);
  const double stop_s = x[4] + 1.0;  // 1 m ahead at 10 m/s: 6.25 m needed at 8 m/s^2
  const double a_max = -cfg.ocp.min_drive_force / cfg.vehicle.mass;
  // The nearest point the OCP's nodes reach: whole steps braking at a_max, the last one
  // ending at standstill (v >= 0 at the nodes, the input held over a step), so a little
  // beyond v^2 / (2 a_max).
  double node_reach = 0.0;
  for (double v = x[3]; v > 0.0;) {
    const double dt = cfg.ocp.step;
    node_reach += v <= a_max * dt ? 0.5 * v * dt : v * dt - 0.5 * a_max * dt * dt;
    v = v <= a_max * dt ? 0.0 : v - a_max * dt;
  }
  EXPECT_GT(node_reach, x[3] * x[3] / (2.0 * a_max));
  const double reach = x[4] + node_reach + cfg.moving_horizon.stop_reach_margin;
  const PreparedOcp p = planner.prepare(cfg.ocp.step, x, 0.0, stop_s);
  EXPECT_TRUE(p.stop_unreachable);
  EXPECT_NEAR(p.instance.max_s, reach, 1e-9);
  double t = cfg.ocp.step;
  int safety = 0;
  for (int k = 0; k < 40 && x[3] > cfg.moving_horizon.hold_speed; ++k, t += cfg.ocp.step) {
    const PlanResult r = planner.plan(t, x, 0.0, stop_s);
    ASSERT_EQ(r.source, PlanSource::kOptimal) << "k = " << k << ": " << r.solve.status;
    safety += r.safety_braking;
    if (k == 0) {  // hard at once: beyond half the limit (the margin and the rate term leave it short of it)
      EXPECT_LT(r.trajectory.front().u[1], 0.5 * cfg.ocp.min_drive_force);
    }
    x = step(cfg, x, r.trajectory.front().u);
    x[3] = std::max(0.0, x[3]);
  }
  EXPECT_GE(safety, 1);
  EXPECT_LE(x[3], cfg.moving_horizon.hold_speed);  // it stood ...
  EXPECT_LE(x[4], reach + 0.05);                   // ... within the reach it was given
  // A stop point the car can keep is left where it is.
  EXPECT_FALSE(planner.prepare(t, State{100.0, 0.0, 0.0, 10.0, 100.0}, 0.0, 130.0).stop_unreachable);
}

// Near standstill a moved stop point the car has crept up to stays reachable by the OCP:
// at 0.29 m/s the car stops within one step, and its nodes can only stop it at that step's
// end (v dt / 2 = 1.5 cm), not at v^2 / (2 a_max) = 1.0 cm. The stop point was kept 1.1 cm
// ahead, between the two, and the OCP had no solution (HPIPM status 2, Ipopt infeasible):
// Bologna after a 300 s warm-up, behind a queue, two cycles on the shifted previous plan.
TEST(MovingHorizon, AMovedStopPointNearStandstillStaysReachableByTheNodes) {
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  const double stop_s = 100.3;  // 0.3 m ahead at 3 m/s: unreachable, so it is moved
  const State a{100.0, 0.0, 0.0, 3.0, 100.0};
  const double moved = planner.prepare(0.0, a, 0.0, stop_s).instance.max_s;
  ASSERT_GT(moved, stop_s);
  ASSERT_EQ(planner.plan(0.0, a, 0.0, stop_s).source, PlanSource::kOptimal);
  // The car braked less than planned and stands 1.1 cm before the moved stop at 0.2945 m/s.
  const State b{100.0 + (moved - 100.0) - 0.011, 0.0, 0.0, 0.2945, moved - 0.011};
  const PreparedOcp p = planner.prepare(cfg.ocp.step, b, 0.0, stop_s);
  EXPECT_GE(p.instance.max_s - b[4], 0.5 * b[3] * cfg.ocp.step);  // the nodes can stop there
  const PlanResult r = planner.plan(cfg.ocp.step, b, 0.0, stop_s);
  EXPECT_EQ(r.source, PlanSource::kOptimal) << r.solve.status;
}

TEST(MovingHorizon, TheLateralComfortBoundHoldsAlongTheHorizon) {
  // Into the R = 50 m arc at 14 m/s wanting 14 m/s: every node of the plan
  // keeps v^2 |kappa| <= lateral_comfort_accel (2 m/s^2: 10 m/s in the arc),
  // except where braking_deceleration from the measured speed cannot get there.
  const PlannerConfig cfg = test::behaviourConfig();
  const auto road = test::road("curve_r50");
  MovingHorizonPlanner planner(cfg, road);
  State x{0.0, 0.0, 0.0, 14.0, 0.0};
  const auto& line = road->centreLine();
  x[0] = line.position(20.0).x();
  x[1] = line.position(20.0).y();
  x[2] = line.heading(20.0);
  x[4] = 20.0;
  const PlanResult r = planner.plan(0.0, x, 14.0);
  ASSERT_EQ(r.source, PlanSource::kOptimal) << r.solve.status;
  const double a = cfg.moving_horizon.lateral_comfort_accel, b = cfg.moving_horizon.braking_deceleration;
  bool in_arc = false;
  for (std::size_t k = 1; k < r.trajectory.size(); ++k) {
    const double s = r.trajectory[k].x[4], v = r.trajectory[k].x[3];
    double kappa = 0.0;
    const double w = cfg.moving_horizon.curvature_window;
    for (double ds = -w; ds <= w + 1e-9; ds += 0.1) kappa = std::max(kappa, std::abs(line.curvature(s + ds)));
    if (kappa < 1e-3) continue;
    in_arc = true;
    const double bound = std::max(std::sqrt(a * (1.0 + cfg.moving_horizon.lateral_comfort_margin) / kappa),
                                  14.0 - b * k * cfg.ocp.step);
    EXPECT_LE(v, bound + 0.05) << "k = " << k << ", s = " << s;
  }
  EXPECT_TRUE(in_arc);
  // The bound has a size per node or none.
  PreparedOcp p = planner.prepare(0.1, x, 14.0);
  EXPECT_EQ(p.instance.max_speeds.size(), static_cast<std::size_t>(cfg.ocp.horizon_steps));
  p.instance.max_speeds.pop_back();
  EXPECT_THROW(planner.solver().solve(line, p.instance, p.start, nullptr), std::invalid_argument);
}

// Injected solver faults (issue 11): every k-th solve fails or overruns, and
// each such cycle falls back (a trajectory every cycle), the others solve.
TEST(MovingHorizon, InjectedFaultsFailEveryKthSolveAndFallBack) {
  const PlannerConfig cfg = test::behaviourConfig();
  MovingHorizonPlanner planner(cfg, test::road("curve_r50"));
  EXPECT_THROW(planner.setFaults({-1, 0}), std::invalid_argument);
  planner.setFaults({3, 5});
  State x{50.0, 0.0, 0.0, 12.0, 50.0};
  int failed = 0, overrun = 0, optimal = 0;
  for (int k = 1; k <= 15; ++k) {
    const PlanResult r = planner.plan((k - 1) * cfg.ocp.step, x, 12.0);
    ASSERT_FALSE(r.trajectory.empty()) << "cycle " << k;
    const bool fail = k % 3 == 0, over = !fail && k % 5 == 0;
    EXPECT_EQ(r.solve.success, !fail && !over) << "cycle " << k << ": " << r.solve.status;
    EXPECT_EQ(r.solve.overrun, over) << "cycle " << k;
    if (fail || over) {
      EXPECT_EQ(r.source, PlanSource::kShiftedPrevious) << "cycle " << k;
      EXPECT_EQ(r.solve.status, fail ? "injected failure" : "injected overrun");
    } else {
      EXPECT_EQ(r.source, PlanSource::kOptimal) << "cycle " << k << ": " << r.solve.status;
    }
    failed += fail;
    overrun += over;
    optimal += r.source == PlanSource::kOptimal;
    x = step(cfg, x, r.trajectory.front().u);
  }
  EXPECT_EQ(failed, 5);   // 3, 6, 9, 12, 15
  EXPECT_EQ(overrun, 2);  // 5, 10 (15 fails)
  EXPECT_EQ(optimal, 8);
}

// A red light whose latest end is known (SPaT maxEndTime, the tactical's
// stop_until): the stop point binds the plan's nodes before it only, so a car
// timed to arrive at the end of the red rolls through at speed instead of
// braking for a stop it will not make (under the jerk bound a stop plan
// brakes seconds earlier). The same approach without the timing stands.
// Closed loop on the planner's own model; the stop point is held throughout,
// as the tactical holds it until it sees green (here: at the red's end).
TEST(MovingHorizon, ATimedStopPointIsPassedOnlyAfterItEnds) {
  const PlannerConfig cfg = test::behaviourConfig();
  const double dt = cfg.ocp.step, v0 = 8.0, stop_s = 130.0, until = 4.2;  // 30 m at 8 m/s: 3.75 s
  auto drive = [&](double stop_until, double& v_min, double& s_at_until, int& safety, double& max_jerk) {
    MovingHorizonPlanner planner(cfg, test::road("straight"));
    State x{100.0, 0.0, 0.0, v0, 100.0};
    v_min = v0;
    s_at_until = 0.0;
    safety = 0;
    max_jerk = 0.0;
    double a_prev = 0.0;
    for (int k = 0; k < 90; ++k) {
      const double t = k * dt;
      // The tactical lifts the stop point once it sees green (at the red's end).
      const double stop = t < stop_until ? stop_s : std::numeric_limits<double>::infinity();
      const PlanResult r = planner.plan(t, x, v0, stop, stop_until);
      if (r.source == PlanSource::kHold) break;  // stood at the stop point
      EXPECT_EQ(r.source, PlanSource::kOptimal) << "t = " << t << ": " << r.solve.status;
      if (r.source != PlanSource::kOptimal) return;
      safety += r.safety_braking;
      for (const TrajectoryPoint& q : r.trajectory) {  // every node before the end keeps behind it
        if (q.t < stop_until) {
          EXPECT_LE(q.x[4], stop_s + 1e-3) << "t = " << t << ", node t = " << q.t;
        }
      }
      const State xn = step(cfg, x, r.trajectory.front().u);
      const double a = (xn[3] - x[3]) / dt;
      if (k > 0) max_jerk = std::max(max_jerk, std::abs(a - a_prev) / dt);
      a_prev = a;
      x = xn;
      x[3] = std::max(0.0, x[3]);
      if (t + dt < stop_until) {
        EXPECT_LE(x[4], stop_s + 1e-3) << "t = " << t + dt;
      }
      if (std::abs(t + dt - until) < 0.5 * dt) s_at_until = x[4];
      v_min = std::min(v_min, x[3]);
    }
  };
  double v_min = 0.0, s_until = 0.0, jerk = 0.0;
  int safety = 0;
  drive(until, v_min, s_until, safety, jerk);
  std::printf("timed stop: v_min %.2f m/s, s at its end %.2f m (stop %.1f), max jerk %.2f m/s^3\n", v_min, s_until,
              stop_s, jerk);
  EXPECT_GT(v_min, 4.0);                // rolls through: never close to standing
  EXPECT_GT(s_until, stop_s - 4.0);     // at the stop point when the red ends, not far behind it
  EXPECT_EQ(safety, 0);
  EXPECT_LE(jerk, cfg.ocp.max_jerk + 0.3);  // plan rates hold on the model (+ the resistances' change)
  double v_min_untimed = 0.0, s_dummy = 0.0, jerk_untimed = 0.0;
  int safety_untimed = 0;
  drive(std::numeric_limits<double>::infinity(), v_min_untimed, s_dummy, safety_untimed, jerk_untimed);
  EXPECT_LT(v_min_untimed, 0.3);  // without the timing it stops (creeping into the hold at the end)

  // Which nodes it binds: those before stop_until, and always the executed one;
  // past the horizon it is a plain stop.
  MovingHorizonPlanner planner(cfg, test::road("straight"));
  const State x{100.0, 0.0, 0.0, v0, 100.0};
  EXPECT_EQ(planner.prepare(0.0, x, v0, stop_s, 2.0).instance.max_s_nodes, 20);
  EXPECT_EQ(planner.prepare(0.0, x, v0, stop_s, 2.05).instance.max_s_nodes, 21);
  EXPECT_EQ(planner.prepare(0.0, x, v0, stop_s, -1.0).instance.max_s_nodes, 1);
  EXPECT_FALSE(planner.prepare(0.0, x, v0, stop_s, 1e3).instance.max_s_nodes < cfg.ocp.horizon_steps);
  EXPECT_THROW(planner.prepare(0.0, x, v0, stop_s, std::nan("")), std::invalid_argument);
}

// jerkAwareApproachSpeed against a simulated slow-down: from the speed it
// returns, braking built up at j to at most a and released at j again, the car
// reaches v_target with zero acceleration within d (long and short ramps).
TEST(JerkAwareApproach, ASimulatedJerkLimitedSlowDownReachesTheTargetWithinTheDistance) {
  const double a = 2.0, j = 2.5;
  for (const double v_target : {0.0, 5.0, 8.3}) {
    double last = v_target;
    for (const double d : {0.5, 2.0, 8.0, 25.0, 60.0}) {
      const double v0 = jerkAwareApproachSpeed(d, v_target, a, j);
      EXPECT_GT(v0, last) << "d = " << d;  // increasing in d
      last = v0;
      // Build up braking at j, hold at most a, release when the release alone
      // (a_now^2 / (2j) of speed) just brings the speed to v_target.
      const double h = 1e-5;
      double v = v0, acc = 0.0, s = 0.0;
      while (v > v_target + 1e-9 && s < 2.0 * d + 1.0) {
        if (v - v_target <= acc * acc / (2.0 * j) + 1e-12)
          acc = std::min(0.0, acc + j * h);
        else
          acc = std::max(-a, acc - j * h);
        s += v * h;
        v += acc * h;
      }
      EXPECT_NEAR(s, d, 0.01 * d + 0.02) << "v_target = " << v_target << ", d = " << d << ", v0 = " << v0;
    }
  }
  EXPECT_DOUBLE_EQ(jerkAwareApproachSpeed(0.0, 7.0, a, j), 7.0);
  // Long ramps: d = (v0^2 - vt^2) / (2a) + (v0 + vt) a / (2j).
  const double v0 = jerkAwareApproachSpeed(60.0, 5.0, a, j);
  EXPECT_NEAR((v0 * v0 - 25.0) / (2.0 * a) + (v0 + 5.0) * a / (2.0 * j), 60.0, 1e-9);
}
