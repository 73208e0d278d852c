// planner_bench: times OcpSolver::solve (the configured backend, or --backend,
// on the OCP of eq. 2-15) with
// Google Benchmark, and exports the very same problems for the CasADi peer
// (coopdrive_tools.bench.casadi_peer). coopdrive_tools.bench.run runs both side by side.
//
//   planner_bench --config config/planner.yaml --roads maps/demo_roads --export problems.json
//   planner_bench --config config/planner.yaml --roads maps/demo_roads [benchmark flags]
//
// Cases: road (straight, curve_r50, s_curve, red_light) x N (25, 50, 100) x start (cold, warm).
// Both starts solve one OCP instance: the second cycle of a moving horizon,
// started warm from the shifted first solution (primal and dual), or cold
// from the initial solution of 3.1.1.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "coopdrive/planning/planner.hpp"

using namespace coopdrive;
using namespace coopdrive::planning;

namespace {

struct Case {
  std::string name, road;
  int steps = 0;
  bool warm = false;
  PlannerConfig cfg;
  std::shared_ptr<const common::ReferencePath> path;
  PreparedOcp problem;
  std::unique_ptr<OcpSolver> solver;
};

struct RoadStart {
  const char* name;  // the case
  const char* road;  // maps/demo_roads/<road>.yaml
  State x0;
  double v_des;
  double stop_s = std::numeric_limits<double>::infinity();      // [m] a stop point
  double stop_until = std::numeric_limits<double>::infinity();  // [s] ... binding until then (a red's end)
};
// Straight: 0.3 m off the centre line, accelerating 10 -> 13 m/s.
// Curve and S-curve: entering the first 50 m arc (it starts at s = 60 m) at 10 m/s.
// Red light: the straight at 10 m/s, a stop line 40 m ahead whose red ends at
// 3.5 s (timed stop point: it binds the nodes before 3.5 s + red_end_margin
// only; with N = 25, 2.5 s, all of them).
const RoadStart kStarts[] = {{"straight", "straight", {20.0, 0.3, 0.0, 10.0, 20.0}, 13.0},
                             {"curve_r50", "curve_r50", {55.0, 0.0, 0.0, 10.0, 55.0}, 10.0},
                             {"s_curve", "s_curve", {55.0, 0.0, 0.0, 10.0, 55.0}, 10.0},
                             {"red_light", "straight", {20.0, 0.0, 0.0, 10.0, 20.0}, 13.0, 60.0, 3.5}};

std::vector<std::unique_ptr<Case>> makeCases(const std::string& config, const std::string& urdf,
                                             const std::string& roads, const std::string& backend) {
  std::vector<std::unique_ptr<Case>> cases;
  for (const RoadStart& rs : kStarts) {
    auto path = std::make_shared<const common::ReferencePath>(
        common::loadRoadFile(roads + "/" + rs.road + ".yaml"));
    for (int steps : {25, 50, 100}) {
      PlannerConfig cfg = loadPlannerConfig(config, model::loadVehicleGeometry(urdf));
      cfg.ocp.horizon_steps = steps;
      cfg.solver.cpu_budget = 10.0;  // the benchmark times; it must not cut solves short
      // The problems come from Ipopt, the reference, whichever backend is timed.
      const SolverBackend timed = backend.empty() ? cfg.solver.backend
                                  : backend == "ipopt" ? SolverBackend::kIpopt : SolverBackend::kSqpHpipm;
      cfg.solver.backend = SolverBackend::kIpopt;
      MovingHorizonPlanner mh(cfg, path);
      const PlanResult first = mh.plan(0.0, rs.x0, rs.v_des, rs.stop_s, rs.stop_until);
      if (first.source != PlanSource::kOptimal)
        throw std::runtime_error(std::string("first solve failed on ") + rs.name);
      const Input u = first.trajectory.front().u;
      auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(cfg.vehicle, z, u.data(), dz); };
      const State x1 = rk4Step<double, 5>(f, rs.x0, cfg.ocp.step);
      const PreparedOcp warm = mh.prepare(cfg.ocp.step, x1, rs.v_des, rs.stop_s, rs.stop_until);
      for (bool w : {false, true}) {
        auto c = std::make_unique<Case>();
        c->road = rs.name;
        c->steps = steps;
        c->warm = w;
        c->name = std::string(rs.name) + "/N" + std::to_string(steps) + (w ? "/warm" : "/cold");
        c->cfg = cfg;
        c->cfg.solver.backend = timed;
        c->path = path;
        c->problem = warm;
        if (!w) {
          c->problem.warm = false;
          c->problem.duals = OcpNlp::Duals{};
          // The planner's own cold start from that state (the initial solution
          // of 3.1.1, re-timed to the lateral comfort's v_des profile).
          const MovingHorizonPlanner fresh(cfg, path);
          c->problem.start = fresh.prepare(cfg.ocp.step, x1, rs.v_des, rs.stop_s, rs.stop_until).start;
        }
        c->solver = std::make_unique<OcpSolver>(c->cfg.vehicle, c->cfg.ocp, c->cfg.solver);
        cases.push_back(std::move(c));
      }
    }
  }
  return cases;
}

void writeArray(std::ostream& o, const std::vector<double>& v) {
  o << '[';
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << v[i];
  o << ']';
}

// The centre line over the window [s_from, s_to] as knots and per-segment
// coefficients, for the peer's exact re-implementation of the spline.
void writeSpline(std::ostream& o, const common::ArcLengthSpline& sp, double s_from, double s_to) {
  const std::size_t i0 = sp.segmentIndex(s_from), i1 = sp.segmentIndex(s_to);
  std::vector<double> knots, ax, bx, cx, dx, ay, by, cy, dy;
  for (std::size_t i = i0; i <= i1; ++i) {
    knots.push_back(sp.knots()[i]);
    const auto& x = sp.coeffsX()[i];
    const auto& y = sp.coeffsY()[i];
    ax.push_back(x.a); bx.push_back(x.b); cx.push_back(x.c); dx.push_back(x.d);
    ay.push_back(y.a); by.push_back(y.b); cy.push_back(y.c); dy.push_back(y.d);
  }
  o << "{\"knots\":"; writeArray(o, knots);
  o << ",\"window_end\":" << (i1 + 1 < sp.knots().size() ? sp.knots()[i1 + 1] : 1e9);
  o << ",\"x\":{\"a\":"; writeArray(o, ax); o << ",\"b\":"; writeArray(o, bx);
  o << ",\"c\":"; writeArray(o, cx); o << ",\"d\":"; writeArray(o, dx); o << '}';
  o << ",\"y\":{\"a\":"; writeArray(o, ay); o << ",\"b\":"; writeArray(o, by);
  o << ",\"c\":"; writeArray(o, cy); o << ",\"d\":"; writeArray(o, dy); o << "}}";
}

void exportCases(const std::vector<std::unique_ptr<Case>>& cases, const std::string& file) {
  std::ofstream o(file);
  if (!o) throw std::runtime_error("cannot write " + file);
  o << std::setprecision(17) << "[\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = *cases[i];
    const auto& v = c.cfg.vehicle;
    const auto& op = c.cfg.ocp;
    const auto& so = c.cfg.solver;
    const auto& in = c.problem.instance;
    const double s0 = in.initial_state[model::kS];
    const double reach = 1.5 * std::max(in.initial_state[model::kV], in.desired_speed) * op.horizon() + 20.0;
    o << "{\"name\":\"" << c.name << "\",\"road\":\"" << c.road << "\",\"N\":" << c.steps
      << ",\"warm\":" << (c.warm ? "true" : "false") << ",\"dt\":" << op.step;
    o << ",\"vehicle\":{\"lf\":" << v.lf << ",\"lr\":" << v.lr << ",\"mass\":" << v.mass
      << ",\"drag_area\":" << v.drag_area << ",\"air_density\":" << v.air_density
      << ",\"rolling\":" << v.rolling << ",\"gravity\":" << v.gravity << '}';
    o << ",\"weights\":{\"centre_line\":" << op.w_centre_line << ",\"offset\":" << op.w_offset
      << ",\"velocity\":" << op.w_velocity << ",\"distance\":" << op.w_distance
      << ",\"steering_rate\":" << op.w_steering_rate << ",\"accel_rate\":" << op.w_accel_rate << '}';
    o << ",\"bounds\":{\"max_steering\":" << op.max_steering << ",\"min_drive_force\":" << op.min_drive_force
      << ",\"max_drive_force\":" << op.max_drive_force << ",\"max_speed\":" << op.max_speed << '}';
    o << ",\"ipopt\":{\"tol\":" << so.tolerance << ",\"max_iter\":" << so.max_iterations
      << ",\"linear_solver\":\"" << so.linear_solver << "\",\"hessian\":\""
      << (so.exact_hessian ? "exact" : "lbfgs") << "\",\"warm_start_bound_push\":" << so.warm_bound_push
      << ",\"warm_start_mult_bound_push\":" << so.warm_mult_bound_push << ",\"warm_mu_init\":" << so.warm_mu_init
      << ",\"options\":{";
    bool first = true;
    for (const auto& [k, val] : so.ipopt_options) {
      o << (first ? "" : ",") << '"' << k << "\":\"" << val << '"';
      first = false;
    }
    o << "}}";
    o << ",\"x0\":"; writeArray(o, {in.initial_state.begin(), in.initial_state.end()});
    o << ",\"u_prev\":"; writeArray(o, {in.previous_input.begin(), in.previous_input.end()});
    // The input-step bounds (comfort): u_k - u_{k-1} in [rate_lower, rate_upper]
    // [rad, N], k = 0..N-1 with u_{-1} = u_prev; 1e300 = none.
    auto finiteOr = [](double v) { return std::isfinite(v) ? v : (v > 0 ? 1e300 : -1e300); };
    o << ",\"rate_lower\":"; writeArray(o, {finiteOr(in.rate_lower[0]), finiteOr(in.rate_lower[1])});
    o << ",\"rate_upper\":"; writeArray(o, {finiteOr(in.rate_upper[0]), finiteOr(in.rate_upper[1])});
    o << ",\"v_des\":" << in.desired_speed;
    // v_des per interval (eq. 13 with the stop / slow-down ramp), the hard
    // speed bound per node 1..N (lateral comfort, sqrt(a (1 + margin) / kappa))
    // and the stop point: every part of OcpInstance the NLP reads.
    std::vector<double> vdes(static_cast<std::size_t>(c.steps));
    for (int k = 0; k < c.steps; ++k) vdes[static_cast<std::size_t>(k)] = in.desiredSpeed(k);
    o << ",\"v_des_k\":"; writeArray(o, vdes);
    o << ",\"max_speeds\":"; writeArray(o, in.max_speeds);
    o << ",\"max_s\":" << (std::isfinite(in.max_s) ? in.max_s : 1e300);
    o << ",\"max_s_nodes\":" << std::min(in.max_s_nodes, op.horizon_steps);
    o << ",\"rb_upper\":"; writeArray(o, in.rb_upper);
    o << ",\"rb_lower\":"; writeArray(o, in.rb_lower);
    o << ",\"start\":"; writeArray(o, c.problem.start);
    if (c.warm) {
      o << ",\"lambda\":"; writeArray(o, c.problem.duals.lambda);
      o << ",\"z_lower\":"; writeArray(o, c.problem.duals.z_lower);
      o << ",\"z_upper\":"; writeArray(o, c.problem.duals.z_upper);
    }
    o << ",\"spline\":";
    writeSpline(o, c.path->centreLine(), s0 - 10.0, s0 + reach);
    o << '}' << (i + 1 < cases.size() ? ",\n" : "\n");
  }
  o << "]\n";
}

void runCase(benchmark::State& state, Case* c) {
  SolveOutcome out;
  for (auto _ : state) {
    out = c->solver->solve(c->path->centreLine(), c->problem.instance, c->problem.start,
                           c->warm ? &c->problem.duals : nullptr);
    // No benchmark::DoNotOptimize(out.objective): with GCC 12 and Google
    // Benchmark 1.7.1 its "+r" constraint garbled the double. The solve has
    // side effects, so nothing is optimised away.
  }
  if (!out.success) state.SkipWithError(("solve failed: " + out.status).c_str());
  state.counters["iterations"] = out.iterations;
  state.counters["qp_iterations"] = out.qp_iterations;
  state.counters["objective"] = out.objective;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config = "config/planner.yaml", roads = "maps/demo_roads", urdf = "urdf/vehicle.urdf", exportFile,
              backend;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "usage: planner_bench [--config FILE] [--urdf FILE] [--roads DIR] [--backend sqp_hpipm|ipopt]\n"
                   "                     [--export FILE] [benchmark flags]\n"
                   "  --backend NAME  time this backend instead of the config's solver.backend\n"
                   "  --export FILE  write the benchmark problems as JSON (for coopdrive_tools.bench.casadi_peer) and exit\n"
                   "  other flags go to Google Benchmark (--benchmark_filter, --benchmark_repetitions, ...)\n";
      benchmark::PrintDefaultHelp();
      return 0;
    }
    if ((a == "--config" || a == "--roads" || a == "--export" || a == "--urdf" || a == "--backend") && i + 1 < argc) {
      (a == "--config" ? config : a == "--roads" ? roads : a == "--urdf" ? urdf : a == "--backend" ? backend : exportFile) =
          argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  try {
    if (!backend.empty() && backend != "sqp_hpipm" && backend != "ipopt")
      throw std::invalid_argument("--backend must be sqp_hpipm or ipopt, got '" + backend + "'");
    auto cases = makeCases(config, urdf, roads, backend);
    if (!exportFile.empty()) {
      exportCases(cases, exportFile);
      std::cout << "exported " << cases.size() << " problems to " << exportFile << "\n";
      return 0;
    }
    for (auto& c : cases)
      benchmark::RegisterBenchmark(c->name.c_str(), runCase, c.get())
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    int n = static_cast<int>(rest.size());
    benchmark::Initialize(&n, rest.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "planner_bench: " << e.what() << "\n";
    return 1;
  }
}
