// planner_demo: the moving-horizon planner in closed loop on a shipped road,
// without ROS. The plant is the planner's own single-track model (the richer
// plant and the controller arrive with the ROS stack). Writes CSV for
// coopdrive plot demo.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

#include "coopdrive/planning/planner.hpp"

using namespace coopdrive;
using namespace coopdrive::planning;

namespace {

void usage() {
  std::cout << "usage: planner_demo --config FILE --urdf FILE --road FILE --out DIR [--duration S]\n"
               "  Runs the moving-horizon OCP planner (D3.3 3.1.1-3.1.2) in closed loop on a\n"
               "  road file and writes DIR/<road>_log.csv (one row per cycle) and\n"
               "  DIR/<road>_plans.csv (every 10th planned trajectory).\n"
               "  --duration S   simulated time [s], default: until the end of the road\n";
}

// Desired speed for the demo only: the speed limit, capped by the lateral
// comfort speed sqrt(a_lat / |kappa|) over the next 60 m (a_lat = 2 m/s^2,
// D3.3 3.1.3.2). The tactical decision module takes this over.
double demoDesiredSpeed(const common::ReferencePath& path, double s) {
  double v = path.speedLimit(s);
  for (double ds = 0.0; ds <= 60.0; ds += 2.0) {
    const double k = std::abs(path.centreLine().curvature(std::min(s + ds, path.length())));
    if (k > 1e-6) v = std::min(v, std::sqrt(2.0 / k));
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config, road, out, urdf;
  double duration = -1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "planner_demo: " << a << " needs a value\n";
      usage();
      return 2;
    }
    if (a == "--config") config = argv[++i];
    else if (a == "--road") road = argv[++i];
    else if (a == "--urdf") urdf = argv[++i];
    else if (a == "--out") out = argv[++i];
    else if (a == "--duration") duration = std::stod(argv[++i]);
    else {
      std::cerr << "planner_demo: unknown option " << a << "\n";
      usage();
      return 2;
    }
  }
  if (config.empty() || road.empty() || out.empty() || urdf.empty()) {
    usage();
    return 2;
  }
  try {
    const PlannerConfig cfg = loadPlannerConfig(config, model::loadVehicleGeometry(urdf));
    std::string name;
    auto path = std::make_shared<const common::ReferencePath>(common::loadRoadFile(road, &name));
    MovingHorizonPlanner planner(cfg, path);
    std::ofstream log(out + "/" + name + "_log.csv"), plans(out + "/" + name + "_plans.csv");
    if (!log || !plans) throw std::runtime_error("cannot write to " + out);
    log << "t,x,y,psi,v,s,lateral,v_des,v_limit,delta,force,source,iterations,solve_ms,warm\n";
    plans << "cycle,t,x,y,v,s\n";
    // Start on the centre line at 10 m from the road's start, 8 m/s.
    const double s0 = 10.0;
    const Eigen::Vector2d p0 = path->centreLine().position(s0);
    State x{p0.x(), p0.y(), path->centreLine().heading(s0), 8.0, s0};
    const double horizon_end = path->length() - cfg.ocp.max_speed * cfg.ocp.horizon();
    double t = 0.0;
    int cycle = 0, optimal = 0, shifted = 0, braking = 0;
    for (;; ++cycle) {
      double lateral = 0.0;
      const double s = path->centreLine().project({x[0], x[1]}, &lateral);
      if ((duration > 0 && t >= duration) || (duration <= 0 && s > std::max(horizon_end, 0.5 * path->length())))
        break;
      const double v_des = demoDesiredSpeed(*path, s);
      const PlanResult r = planner.plan(t, x, v_des);
      const Input u = r.trajectory.front().u;
      (r.source == PlanSource::kOptimal ? optimal : r.source == PlanSource::kShiftedPrevious ? shifted : braking)++;
      log << t << ',' << x[0] << ',' << x[1] << ',' << x[2] << ',' << x[3] << ',' << s << ','
          << lateral << ',' << v_des << ',' << path->speedLimit(s) << ',' << u[0] << ',' << u[1]
          << ',' << toString(r.source) << ',' << r.solve.iterations << ',' << r.solve.solve_time_ms
          << ',' << (r.warm_started ? 1 : 0) << '\n';
      if (cycle % 10 == 0)
        for (const auto& p : r.trajectory)
          plans << cycle << ',' << p.t << ',' << p.x[0] << ',' << p.x[1] << ',' << p.x[3] << ',' << p.x[4] << '\n';
      // Apply the executed portion xi: each of its inputs for one step dt.
      for (std::size_t i = 0; i + 1 < r.executed.size(); ++i) {
        const Input ui = r.executed[i].u;
        auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(cfg.vehicle, z, ui.data(), dz); };
        x = rk4Step<double, 5>(f, x, cfg.ocp.step);
        t += cfg.ocp.step;
      }
    }
    std::cout << name << ": " << cycle << " cycles, " << optimal << " optimal, " << shifted
              << " shifted, " << braking << " braking\n";
    return 0;  // fallbacks are behaviour, reported above and in the log
  } catch (const std::exception& e) {
    std::cerr << "planner_demo: " << e.what() << "\n";
    return 1;
  }
}
