// The SQP + HPIPM backend against the Ipopt reference on the benchmark's
// problems (the second cycle of a moving horizon, cold and warm): the same
// objective to 1e-6 (relative), the same trajectory to 1e-4, the same
// multipliers, and the bounds kept (a stop point, the lateral comfort bound).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "coopdrive/planning/planner.hpp"
#include "coopdrive/planning/sqp_hpipm.hpp"
#include "../planning_support.hpp"

using namespace coopdrive;
using namespace coopdrive::planning;

namespace {

struct Problem {
  PlannerConfig cfg;
  std::shared_ptr<const common::ReferencePath> path;
  PreparedOcp warm, cold;
};

// As bench/planner_bench.cpp builds its cases.
Problem makeProblem(const std::string& road, const State& x0, double v_des, int steps,
                    double stop_s = std::numeric_limits<double>::infinity()) {
  Problem p;
  p.cfg = test::behaviourConfig();
  p.cfg.ocp.horizon_steps = steps;
  p.cfg.solver.backend = SolverBackend::kIpopt;
  p.path = test::road(road);
  MovingHorizonPlanner mh(p.cfg, p.path);
  const PlanResult first = mh.plan(0.0, x0, v_des, stop_s);
  EXPECT_EQ(first.source, PlanSource::kOptimal) << road << ": " << first.solve.status;
  const Input u = first.trajectory.front().u;
  auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(p.cfg.vehicle, z, u.data(), dz); };
  const State x1 = rk4Step<double, 5>(f, x0, p.cfg.ocp.step);
  p.warm = mh.prepare(p.cfg.ocp.step, x1, v_des, stop_s);
  p.cold = p.warm;
  p.cold.warm = false;
  p.cold.duals = OcpNlp::Duals{};
  p.cold.start = initialSolution(p.cfg.vehicle, p.cfg.ocp, *p.path, p.warm.instance.initial_state, v_des,
                                 p.cfg.moving_horizon.initial_acceleration);
  return p;
}

// The reference at its best: Ipopt to 1e-10, so that its interior-point
// offset from active bounds (the lateral comfort speed bound on the curves)
// does not count as a difference.
SolveOutcome ipopt(const Problem& p, const PreparedOcp& o) {
  SolverSettings tight = p.cfg.solver;
  tight.tolerance = 1e-10;
  OcpSolver s(p.cfg.vehicle, p.cfg.ocp, tight);
  return s.solve(p.path->centreLine(), o.instance, o.start, o.warm ? &o.duals : nullptr);
}

SqpResult sqp(const Problem& p, const PreparedOcp& o) {
  SqpHpipmSolver s(p.cfg.vehicle, p.cfg.ocp, p.cfg.solver.sqp);
  return s.solve(p.path->centreLine(), o.instance, o.start, o.warm ? &o.duals.lambda : nullptr,
                 std::chrono::steady_clock::time_point::max());
}

void expectSame(const Problem& p, const PreparedOcp& o, const std::string& what) {
  const SolveOutcome ref = ipopt(p, o);
  ASSERT_TRUE(ref.success) << what << ": Ipopt " << ref.status;
  const SqpResult r = sqp(p, o);
  ASSERT_TRUE(r.converged) << what << ": " << r.status << " after " << r.iterations;
  EXPECT_NEAR(r.objective, ref.objective, 1e-6 * std::max(1.0, std::abs(ref.objective))) << what;
  ASSERT_EQ(r.z.size(), ref.z.size());
  const int N = p.cfg.ocp.horizon_steps;
  double dev = 0.0;
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < 5; ++i) dev = std::max(dev, std::abs(r.z[7 * k + i] - ref.z[7 * k + i]));
    if (k < N) {
      dev = std::max(dev, std::abs(r.z[7 * k + 5] - ref.z[7 * k + 5]));
      dev = std::max(dev, std::abs(r.z[7 * k + 6] - ref.z[7 * k + 6]) / p.cfg.vehicle.mass);
    }
  }
  EXPECT_LT(dev, 1e-4) << what << ": largest state / input difference (F_D / m)";
  // The multipliers are the same too (so each backend warm-starts the other);
  // the SQP holds u_0's input-step rows as bounds of u_0 (in z_lower / z_upper).
  ASSERT_EQ(r.lambda.size(), ref.duals.lambda.size());
  double lam_dev = 0.0, lam_max = 0.0;
  for (std::size_t i = 0; i < ref.duals.lambda.size(); ++i) {
    if (i == static_cast<std::size_t>(5 * N) || i == static_cast<std::size_t>(5 * N + 1)) continue;
    lam_dev = std::max(lam_dev, std::abs(r.lambda[i] - ref.duals.lambda[i]));
    lam_max = std::max(lam_max, std::abs(ref.duals.lambda[i]));
  }
  EXPECT_LT(lam_dev, 1e-3 * std::max(1.0, lam_max)) << what;
  std::printf("%-28s ipopt %2d it %.9f | sqp %d it (%d qp it) %.9f | dz %.1e\n", what.c_str(), ref.iterations,
              ref.objective, r.iterations, r.qp_iterations, r.objective, dev);
}

const State kStraight{20.0, 0.3, 0.0, 10.0, 20.0};
const State kCurve{55.0, 0.0, 0.0, 10.0, 55.0};

}  // namespace

TEST(Sqp, SameOptimumAsIpoptOnEveryBenchCase) {
  for (const char* road : {"straight", "curve_r50", "s_curve"}) {
    const bool straight = std::string(road) == "straight";
    for (int steps : {25, 50, 100}) {
      const Problem p = makeProblem(road, straight ? kStraight : kCurve, straight ? 13.0 : 10.0, steps);
      const std::string name = std::string(road) + "/N" + std::to_string(steps);
      expectSame(p, p.cold, name + "/cold");
      expectSame(p, p.warm, name + "/warm");
    }
  }
}

TEST(Sqp, KeepsAStopPointAndMatchesIpopt) {
  const Problem p = makeProblem("straight", State{20.0, 0.0, 0.0, 10.0, 20.0}, 13.0, 50, 60.0);
  ASSERT_TRUE(std::isfinite(p.warm.instance.max_s));
  expectSame(p, p.warm, "straight/stop/warm");
  const SqpResult r = sqp(p, p.warm);
  for (int k = 1; k <= 50; ++k) {
    EXPECT_LE(r.z[7 * k + 4], 60.0 + 1e-6) << "node " << k;
    EXPECT_GE(r.z[7 * k + 3], -1e-9) << "node " << k;
  }
}

// A timed stop point (a red whose latest end falls in the horizon): the bound
// on the nodes before it only; both backends reach the same optimum, and it
// passes the stop point afterwards (the untimed one cannot).
TEST(Sqp, KeepsATimedStopPointOnItsNodesOnlyAndMatchesIpopt) {
  Problem p = makeProblem("straight", State{20.0, 0.0, 0.0, 10.0, 20.0}, 13.0, 50, 45.0);
  p.warm.instance.max_s_nodes = 30;
  expectSame(p, p.warm, "straight/timed stop/warm");
  p.cold.instance.max_s_nodes = 30;
  expectSame(p, p.cold, "straight/timed stop/cold");
  const SqpResult r = sqp(p, p.warm);
  ASSERT_TRUE(r.converged) << r.status;
  for (int k = 1; k <= 30; ++k) EXPECT_LE(r.z[7 * k + 4], 45.0 + 1e-6) << "node " << k;
  EXPECT_GT(r.z[7 * 50 + 4], 45.0 + 5.0);  // beyond it once the bound ends
}

TEST(Sqp, WarmStartTakesFewIterations) {
  for (const char* road : {"curve_r50", "s_curve"}) {
    const Problem p = makeProblem(road, kCurve, 10.0, 50);
    const SqpResult r = sqp(p, p.warm);
    ASSERT_TRUE(r.converged) << road << ": " << r.status;
    EXPECT_LE(r.iterations, 3) << road;
  }
}

TEST(Sqp, RejectsAStartOfTheWrongSize) {
  const Problem p = makeProblem("straight", kStraight, 13.0, 25);
  SqpHpipmSolver s(p.cfg.vehicle, p.cfg.ocp, p.cfg.solver.sqp);
  EXPECT_THROW(s.solve(p.path->centreLine(), p.warm.instance, std::vector<double>(10, 0.0), nullptr,
                       std::chrono::steady_clock::time_point::max()),
               std::invalid_argument);
}

TEST(Sqp, ReportsANonFiniteStartInsteadOfReturningIt) {
  const Problem p = makeProblem("straight", kStraight, 13.0, 25);
  std::vector<double> start = p.warm.start;
  start[7 * 3 + 1] = std::nan("");
  SqpHpipmSolver s(p.cfg.vehicle, p.cfg.ocp, p.cfg.solver.sqp);
  const SqpResult r = s.solve(p.path->centreLine(), p.warm.instance, start, nullptr,
                              std::chrono::steady_clock::time_point::max());
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, "invalid_number_detected");
}

TEST(Sqp, StopsAtTheDeadline) {
  const Problem p = makeProblem("curve_r50", kCurve, 10.0, 50);
  SqpHpipmSolver s(p.cfg.vehicle, p.cfg.ocp, p.cfg.solver.sqp);
  const SqpResult r = s.solve(p.path->centreLine(), p.cold.instance, p.cold.start, nullptr,
                              std::chrono::steady_clock::now());
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, "time_budget_exceeded");
  EXPECT_EQ(r.iterations, 1);
}

TEST(Sqp, WithoutPartialCondensingTheSameOptimum) {
  for (const char* road : {"straight", "s_curve"}) {
    const bool straight = std::string(road) == "straight";
    Problem p = makeProblem(road, straight ? kStraight : kCurve, straight ? 13.0 : 10.0, 50);
    ASSERT_GT(p.cfg.solver.sqp.qp_condensing, 1) << "the shipped config condenses; this test checks the other path";
    const SqpResult condensed = sqp(p, p.warm);
    p.cfg.solver.sqp.qp_condensing = 0;
    expectSame(p, p.warm, std::string(road) + "/N50/warm/no_condensing");
    const SqpResult plain = sqp(p, p.warm);
    ASSERT_TRUE(condensed.converged && plain.converged);
    EXPECT_NEAR(condensed.objective, plain.objective, 1e-9 * std::max(1.0, std::abs(plain.objective))) << road;
  }
}

// The comfort bounds on the input steps (max_jerk, max_steering_rate): active
// from the first step (a car 0.6 m off its lane, asked for 13 m/s from 10 with
// the previous input zero), kept by both backends, and the same optimum.
TEST(Sqp, KeepsTheInputStepBoundsAndMatchesIpopt) {
  for (int steps : {25, 50}) {
    Problem p = makeProblem("straight", State{20.0, 0.6, 0.0, 10.0, 20.0}, 13.0, steps);
    const OcpInstance& in = p.warm.instance;
    ASSERT_TRUE(in.rateBounded());
    const double d_force = p.cfg.ocp.max_jerk * p.cfg.vehicle.mass * p.cfg.ocp.step;
    const double d_delta = p.cfg.ocp.max_steering_rate * p.cfg.ocp.step;
    EXPECT_NEAR(in.rate_upper[1], d_force, 1e-9);
    EXPECT_NEAR(in.rate_lower[0], -d_delta, 1e-12);
    for (const PreparedOcp* o : {&p.cold, &p.warm}) {
      const std::string what = "straight/N" + std::to_string(steps) + (o->warm ? "/warm" : "/cold") + "/steps";
      expectSame(p, *o, what);
      const SqpResult r = sqp(p, *o);
      const SolveOutcome ref = ipopt(p, *o);
      int active = 0;
      for (const std::vector<double>* z : {&r.z, &ref.z}) {
        for (int k = 0; k < steps; ++k) {
          for (int i = 0; i < 2; ++i) {
            const double prev = k == 0 ? in.previous_input[i] : (*z)[7 * (k - 1) + 5 + i];
            const double step = (*z)[7 * k + 5 + i] - prev;
            const double tol = i == 1 ? 1e-6 * p.cfg.vehicle.mass : 1e-8;
            EXPECT_LE(step, in.rate_upper[i] + tol) << what << " k " << k << " input " << i;
            EXPECT_GE(step, in.rate_lower[i] - tol) << what << " k " << k << " input " << i;
            if (std::abs(step - in.rate_upper[i]) < 1e-3 * std::abs(in.rate_upper[i])) ++active;
          }
        }
      }
      EXPECT_GT(active, 2) << what << ": the bound must be active for the test to mean anything";
    }
  }
}
