#include "coopdrive/infra/rsu_broadcast.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/spatem.hpp"

namespace coopdrive {
namespace infra {

namespace its = v2x::its;
namespace gn = v2x::gn;

namespace {
constexpr std::uint8_t kRoadsideUnit = 15;  // StationType

long decimetres(double m) { return std::clamp(std::lround(m * 10.0), 0L, 50000L); }

}  // namespace

RsuBroadcaster::RsuBroadcaster(const map::HdMap& net, const RsuLayout& layout, std::optional<AglosaParams> aglosa,
                               std::shared_ptr<const map::Projection> projection, const RsuBroadcastParams& params)
    : projection_(std::move(projection)), params_(params), aglosa_(std::move(aglosa)) {
  if (!projection_) throw std::invalid_argument("[RsuBroadcaster] needs a projection");
  if (!(params_.mapem_interval > 0.0) || !std::isfinite(params_.mapem_interval))
    throw std::invalid_argument("[RsuBroadcaster] mapem_interval must be > 0 [s], got " +
                                std::to_string(params_.mapem_interval));
  if (!(layout.broadcast_rate > 0.0)) throw std::invalid_argument("[RsuBroadcaster] broadcast_rate must be > 0 [Hz]");
  period_ = 1.0 / layout.broadcast_rate;
  int next_id = 1;
  for (const RsuSignal& sig : layout.signals) {
    const int intersection_id = next_id++;
    if (!sig.site) continue;  // no links from a normal lane: nothing to describe (and no site)
    Served s;
    s.id = sig.id;
    s.site = *sig.site;
    MapemParams mp = params_.mapem;
    mp.intersection_id = intersection_id;
    s.mapem = buildMapem(net, sig, *projection_, mp);
    for (const map::Connection& c : net.connections()) {
      if (c.tl != sig.id || net.edge(c.from_edge).internal) continue;
      const auto g = s.mapem.signal_group_of_link.find(c.link_index);
      if (g == s.mapem.signal_group_of_link.end()) continue;
      s.link_of_group.emplace(g->second, c.link_index);  // the first link of the group
      const std::string& lane = net.edge(c.from_edge).lanes.at(static_cast<std::size_t>(c.from_lane));
      const double limit = net.lane(lane).speed;
      auto [it, fresh] = s.limit_of_group.emplace(g->second, limit);
      if (!fresh) it->second = std::min(it->second, limit);
    }
    for (const v2x::LaneAdvice& a : layout.lam) {
      if (a.intersection_id != sig.id) continue;
      const auto from = s.mapem.lane_id.find(a.ingress_lane), to = s.mapem.lane_id.find(a.target_lane);
      const auto ingressOf = [&](const std::string& l) {
        for (const RsuIngress& in : sig.ingress)
          if (in.lane == l) return true;
        return false;
      };
      if (from == s.mapem.lane_id.end() || to == s.mapem.lane_id.end() || !ingressOf(a.ingress_lane) ||
          !ingressOf(a.target_lane))
        throw std::invalid_argument("[RsuBroadcaster] signal '" + sig.id + "': the LAM " + a.ingress_lane + " -> " +
                                    a.target_lane + " is not between two of its ingress lanes (the MAPEM's)");
      its::LaneAdviceItem item;
      item.intersection = s.mapem.intersection.id;
      item.ingressLane = from->second;
      item.targetLane = to->second;
      item.triggerDistance = decimetres(a.trigger_distance);
      item.thresholdDistance = decimetres(a.threshold_distance);
      s.lam.push_back(item);
    }
    State st{SignalPredictor(sig.phases, sig.fixed_time, params_.prediction_tolerance), -1e300, -1e300, {}};
    its::Mapem m;
    m.header = its::pduHeader(its::ItsPduHeader::kMapem, params_.station_id);
    m.map.msgIssueRevision = 1;
    m.map.intersections.emplace();
    m.map.intersections->items = {s.mapem.intersection};
    st.mapem_payload = v2x::uper::encode(m);
    index_[s.id] = served_.size();
    served_.push_back(std::move(s));
    state_.push_back(std::move(st));
  }
}

std::vector<std::uint8_t> RsuBroadcaster::frame(std::uint16_t port, const Served& s, double t,
                                                std::vector<std::uint8_t> payload) const {
  gn::Frame f;
  f.lifetime = gn::lifetimeCode(1.0);
  f.kind = gn::Kind::kSingleHopBroadcast;
  f.mobile = false;
  f.source.address.station_type = kRoadsideUnit;
  f.source.address.mid = params_.station_id;
  // TST: ms of the UTC year (the emulation's epoch), mod 2^32.
  const double ms = std::max(0.0, (params_.clock.utc_second_of_hour_at_zero + t) * 1000.0);
  f.source.timestamp = static_cast<std::uint32_t>(static_cast<std::uint64_t>(ms) & 0xFFFFFFFFu);
  const map::GeoPoint g = projection_->toGeo(s.site);
  f.source.latitude = static_cast<std::int32_t>(map::toTenthMicroDegree(g.latitude));
  f.source.longitude = static_cast<std::int32_t>(map::toTenthMicroDegree(g.longitude));
  f.source.position_accurate = true;
  f.destination_port = port;
  f.payload = std::move(payload);
  return gn::encode(f);
}

std::vector<std::uint8_t> RsuBroadcaster::spatem(const Served& s, const State& st, double t) const {
  its::Spatem m;
  m.header = its::pduHeader(its::ItsPduHeader::kSpatem, params_.station_id);
  its::IntersectionState is;
  is.id = s.mapem.intersection.id;
  is.revision = 1;
  const its::ItsStamp stamp = its::toItsStamp(t, params_.clock);
  is.moy = stamp.minute_of_year;
  is.timeStamp = stamp.dsecond;
  is.states.items.clear();
  for (const auto& [group, link] : s.link_of_group) {
    // The current state and the next one (state-time-speed): a receiver a step later than the
    // switch reads the state that is on then, not a contradiction of the light it sees.
    const std::vector<LinkTiming> states = st.predictor.linkTimings(link, 2);
    its::MovementState ms;
    ms.signalGroup = group;
    ms.stateTimeSpeed.items.clear();
    for (std::size_t k = 0; k < states.size(); ++k) {
      const LinkTiming& lt = states[k];
      its::GroupTiming g;
      g.phase = lt.phase;
      g.min_end = lt.min_end;
      g.likely_end = lt.likely_end;
      g.max_end = lt.max_end;
      g.confidence = lt.confidence;
      if (k == 0 && aglosa_) g.zones = aglosaZones(*aglosa_, st.predictor.robustTiming(link), link, s.limit_of_group.at(group));
      its::MovementEvent e = its::movementEvent(g, t, params_.clock);
      if (k > 0) e.timing->startTime = its::toTimeMark(states[k - 1].likely_end, params_.clock, its::Rounding::kNearest);
      ms.stateTimeSpeed.items.push_back(std::move(e));
    }
    is.states.items.push_back(std::move(ms));
  }
  m.spat.intersections.items = {std::move(is)};
  return v2x::uper::encode(m);
}

std::vector<std::uint8_t> RsuBroadcaster::lam(const Served& s, double t) const {
  its::Lam m;
  m.header = its::pduHeader(its::Lam::kMessageId, params_.station_id);
  const its::ItsStamp stamp = its::toItsStamp(t, params_.clock);
  m.moy = stamp.minute_of_year;
  m.timeStamp = stamp.dsecond;
  m.advice.items = s.lam;
  return v2x::uper::encode(m);
}

void RsuBroadcaster::observe(const std::string& id, double t, int phase, double next_switch,
                             std::vector<std::vector<std::uint8_t>>& out) {
  const auto it = index_.find(id);
  if (it == index_.end()) return;
  const Served& s = served_[it->second];
  State& st = state_[it->second];
  st.predictor.observe(t, phase, next_switch);  // every step: the phases' durations are learnt
  if (t - st.last_mapem >= params_.mapem_interval - 1e-6) {
    st.last_mapem = t;
    out.push_back(frame(gn::port::kMapem, s, t, st.mapem_payload));
  }
  if (t - st.last_spat < period_ - 1e-6) return;
  st.last_spat = t;
  out.push_back(frame(gn::port::kSpatem, s, t, spatem(s, st, t)));
  if (!s.lam.empty()) out.push_back(frame(gn::port::kMavenLam, s, t, lam(s, t)));
}

}  // namespace infra
}  // namespace coopdrive
