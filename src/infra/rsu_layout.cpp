#include "coopdrive/infra/rsu_layout.hpp"

// STL
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "coopdrive/common/yaml.hpp"
#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace infra {

std::vector<Eigen::Vector2d> RsuLayout::sites() const {
  std::vector<Eigen::Vector2d> out;
  for (const RsuSignal& s : signals)
    if (s.site) out.push_back(*s.site);
  return out;
}

RsuSignal rsuSignal(const map::HdMap& m, const std::string& id) {
  const map::SignalProgram& prog = m.signalPrograms().at(id);
  RsuSignal s;
  s.id = id;
  s.program_id = prog.program_id;
  s.type = prog.type;
  s.fixed_time = prog.fixedTime();
  for (const auto& ph : prog.phases) s.phases.push_back({ph.duration, ph.min_dur, ph.max_dur, ph.state});
  // One advice per ingress lane: its straight link if it has one, else its first.
  std::map<std::string, const map::Connection*> by_lane;
  Eigen::Vector2d sum(0.0, 0.0);
  int links = 0;
  for (const map::Connection& c : m.connections()) {
    if (c.tl != id || m.edge(c.from_edge).internal) continue;
    const std::string lane = m.edge(c.from_edge).lanes.at(c.from_lane);
    sum += m.lane(lane).shape.back();
    ++links;
    auto& best = by_lane[lane];
    if (best == nullptr || (c.dir == 's' && best->dir != 's')) best = &c;
  }
  if (links > 0) s.site = Eigen::Vector2d(sum / static_cast<double>(links));
  for (const auto& [lane_id, c] : by_lane) {
    RsuIngress in;
    in.lane = lane_id;
    in.link_index = c->link_index;
    in.limit = m.lane(lane_id).speed;
    in.stop_line = m.lane(lane_id).shape.back();
    for (const map::Connection& k : m.connections())
      if (k.tl == id && m.edge(k.from_edge).lanes.at(k.from_lane) == lane_id)
        in.egress.push_back(m.edge(k.to_edge).lanes.at(k.to_lane));
    s.ingress.push_back(in);
  }
  return s;
}

std::optional<RsuLayout> loadRsuLayout(const map::Scenario& sc, const map::HdMap& m) {
  if (!sc.infrastructure || sc.infrastructure.IsNull()) return std::nullopt;
  const std::string ctx = sc.folder + "/scenario.yaml:infrastructure";
  const YAML::Node inf = sc.infrastructure;
  RsuLayout out;
  out.broadcast_rate = common::requireValue<double>(inf, "broadcast_rate", ctx);
  if (!std::isfinite(out.broadcast_rate) || !(out.broadcast_rate > 0.0))
    throw std::invalid_argument(ctx + ".broadcast_rate must be > 0 [Hz]: " + std::to_string(out.broadcast_rate));
  std::set<std::string> wanted;
  const YAML::Node sig = common::requireNode(inf, "signals", ctx);
  const bool all = sig.IsScalar() && sig.as<std::string>() == "all";
  if (!all)
    for (const auto& s : sig) wanted.insert(s.as<std::string>());
  if (const YAML::Node ag = inf["aglosa"]) {
    AglosaParams a;
    a.zone_bounds = common::requireValue<std::vector<double>>(ag, "zone_bounds", ctx + ".aglosa");
    a.min_speed = common::requireValue<double>(ag, "min_speed", ctx + ".aglosa");
    out.aglosa = a;
  }
  for (const auto& [id, prog] : m.signalPrograms()) {
    if (!all && !wanted.count(id)) continue;
    out.signals.push_back(rsuSignal(m, id));
    wanted.erase(id);
  }
  if (!wanted.empty()) throw std::invalid_argument(ctx + ".signals names unknown traffic light '" + *wanted.begin() + "'");
  if (const YAML::Node lam = inf["lam"]) {
    for (std::size_t i = 0; i < lam.size(); ++i) {
      const std::string c = ctx + ".lam[" + std::to_string(i) + "]";
      v2x::LaneAdvice a;
      a.intersection_id = common::requireValue<std::string>(lam[i], "signal", c);
      a.ingress_lane = common::requireValue<std::string>(lam[i], "ingress_lane", c);
      a.target_lane = common::requireValue<std::string>(lam[i], "target_lane", c);
      a.trigger_distance = common::requireValue<double>(lam[i], "trigger_distance", c);
      a.threshold_distance = common::requireValue<double>(lam[i], "threshold_distance", c);
      if (!m.hasLane(a.ingress_lane) || !m.hasLane(a.target_lane))
        throw std::invalid_argument(c + " names a lane the network does not have");
      // What the LAM carries (its/lam.hpp: 0.1 m, 0..5000 m), the trigger before the threshold.
      if (!(a.threshold_distance >= 0.0 && a.trigger_distance > a.threshold_distance && a.trigger_distance <= 5000.0))
        throw std::invalid_argument(c + ": distances must satisfy 0 <= threshold_distance < trigger_distance <= "
                                    "5000 [m], got " + std::to_string(a.threshold_distance) + ", " +
                                    std::to_string(a.trigger_distance));
      out.lam.push_back(a);
    }
  }
  return out;
}

}  // namespace infra
}  // namespace coopdrive
